"""One coupled case through four FMI 3.0 masters: the same impact factor within 0.1 % (issue 13).

    python3 fmu/tests/tools_agree.py        (after `cargo xtask fmu`; test.sh builds the cofmupy venv)

RailVehicle + RailTrack on their defaults (one case: sec. 4.3, 100 km/h, 103 kN wheels, a 50 mm
flat on 1L striking at 37 ms, the recommended model), no parameter and no start value set by any
master, coupled at h = 2e-5 s with the interface-mobility scheme of fmu/INTERFACE.md for 50 ms:
- fmpy 0.3.32, a hand-written master: vehicle outputs -> track inputs in Initialization Mode, then
  per step track doStep, force -> vehicle, vehicle doStep (the contract's Gauss-Seidel step);
- the Rust master (`fmi` crate, fmu/master/tests/cosim.rs `tools_agree_defaults`), run by cargo;
- an fmu-manipulation-toolbox FMI 3.0 container built by `fmucontainer` from
  examples/fmu_container/RailCoupled.json and simulated by fmpy;
- cofmupy 1.0.0 from examples/cofmupy/rail_coupled.json (examples/cofmupy/run.py, in its own venv).
Each impact factor (largest 1L contact force over the static wheel load) must be within 0.1 % of
fmpy's; the Rust master and the container, which do the same step in the same order, within 1e-9
(a missing a_free / mobility link moves the container by 4e-4, the FMUs listed the other way round
by 5e-7). Whether a master initialised the coupling consistently shows at the start: fmpy's first-step
contact forces must be within 1 % of the static load (fmu/INTERFACE.md), and the container's eight
contact forces must follow fmpy's within 1 % of the static load over the first 10 ms (before the flat
strikes; rolling over the sleepers moves both by up to 5 % there). cofmupy propagates nothing in
Initialization Mode and steps the vehicle unloaded first: its deviation is printed, not checked
(README, "Shipped couplings")."""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave

ROOT = Path(__file__).resolve().parents[2]
FMUS = ROOT / "target" / "fmu"
CONTAINER_JSON = ROOT / "examples" / "fmu_container" / "RailCoupled.json"
COFMUPY_PYTHON = Path(os.environ.get("COFMUPY_PYTHON", ROOT / "target" / "cofmupy-venv" / "bin" / "python"))
WHEELS = ["1L", "1R", "2L", "2R", "3L", "3R", "4L", "4R"]
H_S, STOP_S = 2e-5, 0.05
START_WINDOW_S = 0.01
TOLERANCE = 1e-3
SAME_STEP_TOLERANCE = 1e-9  # masters doing the contract's step exactly as the fmpy master does
SAME_STEP = ("Rust master", "fmu container")


def start_deviation(forces_n, reference_n, load_n):
    """Largest |P - P_ref| / P_static over the wheels in the first START_WINDOW_S (rows: steps)."""
    n = int(round(START_WINDOW_S / H_S))
    return float(np.max(np.abs(np.asarray(forces_n)[:n] - np.asarray(reference_n)[:n])) / load_n)


def load(name):
    md = read_model_description(str(FMUS / f"{name}.fmu"))
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(str(FMUS / f"{name}.fmu")),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    return fmu, {v.name: v.valueReference for v in md.modelVariables}


def fmpy_master():
    start = time.perf_counter()
    veh, vv = load("RailVehicle")
    trk, tv = load("RailTrack")
    links = [f"{q}_{w}_{u}" for w in WHEELS
             for q, u in (("x", "m"), ("z", "m"), ("zdot", "m_s"), ("a_free", "m_s2"), ("mobility", "1_kg"))]
    links += [f"mobility_cross_{k}_1_kg" for k in range(1, 5)]
    src, dst = [vv[n] for n in links], [tv[n] for n in links]
    vf, tf = [vv[f"contact_force_{w}_n"] for w in WHEELS], [tv[f"contact_force_{w}_n"] for w in WHEELS]
    for fmu in (veh, trk):
        fmu.instantiate()
        fmu.enterInitializationMode(startTime=0.0)
    trk.setFloat64(dst, veh.getFloat64(src))
    veh.setFloat64(vf, trk.getFloat64(tf))
    for fmu in (veh, trk):
        fmu.exitInitializationMode()
    load_n = veh.getFloat64([vv["static_wheel_load_n"]])[0]
    peaks, forces = [], []
    for k in range(int(round(STOP_S / H_S))):
        t = k * H_S
        trk.setFloat64(dst, veh.getFloat64(src))
        trk.doStep(currentCommunicationPoint=t, communicationStepSize=H_S)
        p = trk.getFloat64(tf)
        veh.setFloat64(vf, p)
        veh.doStep(currentCommunicationPoint=t, communicationStepSize=H_S)
        peaks.append(trk.getFloat64([tv["peak_contact_force_1L_n"]])[0])
        forces.append(p)
    for fmu in (veh, trk):
        fmu.terminate()
        fmu.freeInstance()
    return {"impact_factor": max(peaks) / load_n, "forces_n": np.array(forces), "load_n": load_n,
            "wall_s": time.perf_counter() - start}


def rust_master():
    start = time.perf_counter()
    # The flags of test.sh's workspace test run, so cargo reuses its build instead of recompiling.
    out = subprocess.run(["cargo", "test", "--release", "--workspace", "--exclude", "railfmu-cli", "--test", "cosim",
                          "tools_agree_defaults", "--", "--nocapture"], cwd=ROOT, capture_output=True, text=True)
    m = re.search(r"tools_agree: Rust master impact factor (\S+)", out.stderr)
    if out.returncode != 0 or not m:
        sys.exit(f"Rust master failed:\n{out.stdout}\n{out.stderr}")
    return {"impact_factor": float(m.group(1)), "wall_s": time.perf_counter() - start}


def container():
    start = time.perf_counter()
    step_s = json.loads(CONTAINER_JSON.read_text())["step_size"]
    assert step_s == H_S, f"{CONTAINER_JSON.name} has step_size {step_s}, this test compares at {H_S}"
    with tempfile.TemporaryDirectory() as tmp:
        for name in ("RailVehicle", "RailTrack"):
            shutil.copy(FMUS / f"{name}.fmu", tmp)
        subprocess.run([sys.executable, "-m", "fmu_manipulation_toolbox.cli.fmucontainer", "-fmu-directory", tmp,
                        "-container", str(CONTAINER_JSON), "-fmi", "3"], check=True, capture_output=True)
        r = simulate_fmu(str(Path(tmp) / "RailCoupled.fmu"), stop_time=STOP_S, step_size=H_S, output_interval=H_S,
                         output=["peak_contact_force_1L_n"] + [f"contact_force_{w}_n" for w in WHEELS])
    md = read_model_description(str(FMUS / "RailVehicle.fmu"))
    load_n = float(next(v.start for v in md.modelVariables if v.name == "static_wheel_load_n"))
    forces = np.column_stack([r[f"contact_force_{w}_n"] for w in WHEELS])[1:]  # row 0: t = 0, before any step
    return {"impact_factor": float(r["peak_contact_force_1L_n"].max()) / load_n, "forces_n": forces,
            "wall_s": time.perf_counter() - start}


def cofmupy():
    if not COFMUPY_PYTHON.exists():
        sys.exit(f"{COFMUPY_PYTHON} missing: create it as test.sh does "
                 "(venv + pip install --no-deps -r examples/cofmupy/requirements.txt)")
    with tempfile.TemporaryDirectory() as tmp:
        csv = Path(tmp) / "cofmupy.csv"
        out = subprocess.run([str(COFMUPY_PYTHON), "examples/cofmupy/run.py", str(H_S), str(STOP_S), str(csv)],
                             cwd=ROOT, capture_output=True, text=True)
        if out.returncode != 0:
            sys.exit(f"cofmupy failed:\n{out.stdout}\n{out.stderr}")
        r = json.loads(out.stdout.strip().splitlines()[-1])
        table = np.genfromtxt(csv, delimiter=",", names=True)  # header "track.contact_force_1L_n" -> trackcontact_...
    r["forces_n"] = np.column_stack([table[f"trackcontact_force_{w}_n"] for w in WHEELS])
    return r


if __name__ == "__main__":
    if not (FMUS / "RailVehicle.fmu").exists():
        sys.exit("no FMUs in target/fmu: run `cargo xtask fmu` first")
    results = {"fmpy": fmpy_master(), "Rust master": rust_master(), "fmu container": container(), "cofmupy": cofmupy()}
    ref = results["fmpy"]
    failed = False
    print(f"RailVehicle + RailTrack on their defaults, h = {H_S:g} s, {STOP_S:g} s: impact factor of 1L vs fmpy's "
          f"(limit {TOLERANCE:g}; {SAME_STEP_TOLERANCE:g} for the {' and the '.join(SAME_STEP)}); start: contact forces in the first {1e3 * START_WINDOW_S:g} ms vs fmpy's")
    for name, r in results.items():
        diff = r["impact_factor"] / ref["impact_factor"] - 1.0
        failed |= abs(diff) > (SAME_STEP_TOLERANCE if name in SAME_STEP else TOLERANCE)
        if name == "fmpy":
            first = float(np.max(np.abs(ref["forces_n"][0] / ref["load_n"] - 1.0)))
            start = f"first-step forces within {100 * first:.4f} % of the static load"
            failed |= not first < 0.01
        elif "forces_n" in r:
            dev = start_deviation(r["forces_n"], ref["forces_n"], ref["load_n"])
            start = f"start deviation {100 * dev:.4f} % of the static load"
            if name == "cofmupy":
                start += " (not checked: cofmupy steps the vehicle unloaded first)"
            else:
                failed |= not dev < 0.01
        else:
            start = "no force history"
        print(f"  {name:14s} impact factor {r['impact_factor']:.7f} (relative difference {diff:+.1e}), {start}, wall {r['wall_s']:.1f} s")
    sys.exit(1 if failed else 0)
