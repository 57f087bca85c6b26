"""A third-party vehicle (examples/quarter_cars/QuarterCars.py, eight quarter cars built with pythonfmu3)
coupled with RailTrack by fmpy from RailTrack's interface contract alone (fmu/INTERFACE.md): the track
applies a 50 mm flat to wheel 1L; the vehicle starts from RailTrack's rest z.

    cargo xtask fmu && python3 examples/quarter_cars_fmpy.py

Checks: the start transient (the first 2 ms) stays below 1 % of the static load, and the flat gives an
impact. (Later the wheels' response to rolling over discrete sleepers grows to ~2.6 % at 100 km/h; at
0.5 m/s the whole first 20 ms stay within 0.01 %, so the initial state itself is consistent.)"""
import subprocess
import sys
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "target" / "fmu"
WHEELS = ["1L", "1R", "2L", "2R", "3L", "3R", "4L", "4R"]
G = 9.80665


def load(path, name):
    md = read_model_description(str(path))
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    return fmu, {v.name: v.valueReference for v in md.modelVariables}


def build_vehicle():
    """Builds QuarterCars.fmu into target/examples (not target/fmu: those are railfmu's own FMUs)."""
    out = ROOT / "target" / "examples"
    out.mkdir(parents=True, exist_ok=True)
    subprocess.run([sys.executable, "-m", "pythonfmu3", "build", "-f", str(ROOT / "examples" / "quarter_cars" / "QuarterCars.py"), "-d", str(out)], check=True, capture_output=True)
    return out / "QuarterCars.fmu"


def run(h=1e-4, stop=0.08, speed=100 / 3.6):
    veh, vv = load(build_vehicle(), "vehicle")
    trk, tv = load(OUT / "RailTrack.fmu", "track")
    veh.instantiate()
    trk.instantiate()
    ms, mu = 9800.0, 703.0
    load_n = (ms + mu) * G
    veh.setFloat64([vv["speed_m_s"]], [speed])
    # Contract: same speed, the wheels' static loads, the flat the track applies (the vehicle has none).
    trk.setInt64([tv["settings"]], [1])
    trk.setFloat64([tv["speed_m_s"]] + [tv[f"static_load_{w}_n"] for w in WHEELS], [speed] + [load_n] * 8)
    trk.setFloat64([tv["flat_length_1L_m"], tv["flat_depth_1L_m"], tv["flat_x_1L_m"]], [0.05, 0.35e-3, 36.43 + 0.6])
    veh.enterInitializationMode(startTime=0.0)
    x = veh.getFloat64([vv[f"x_{w}_m"] for w in WHEELS])
    trk.setFloat64([tv[f"x_{w}_m"] for w in WHEELS], x)
    trk.enterInitializationMode(startTime=0.0)
    # The rest state the contract asks the vehicle to start from.
    rest = trk.getFloat64([tv[f"rest_z_{w}_m"] for w in WHEELS])
    rest_rate = trk.getFloat64([tv[f"rest_zdot_{w}_m_s"] for w in WHEELS])
    veh.setFloat64([vv[f"z0_{w}_m"] for w in WHEELS] + [vv[f"zdot0_{w}_m_s"] for w in WHEELS], rest + rest_rate)
    veh.exitInitializationMode()
    links = [(f"{q}_{w}_{u}", f"{q}_{w}_{u}") for q, u in [("x", "m"), ("z", "m"), ("zdot", "m_s"), ("a_free", "m_s2"), ("mobility", "1_kg")] for w in WHEELS]
    vfrom, tto = [vv[a] for a, _ in links], [tv[b] for _, b in links]
    trk.setFloat64(tto, veh.getFloat64(vfrom))
    trk.exitInitializationMode()
    t, transient, peak = 0.0, 0.0, 0.0
    for _ in range(int(round(stop / h))):
        trk.setFloat64(tto, veh.getFloat64(vfrom))
        trk.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        p = trk.getFloat64([tv[f"contact_force_{w}_n"] for w in WHEELS])
        pk = trk.getFloat64([tv[f"peak_contact_force_{w}_n"] for w in WHEELS])
        veh.setFloat64([vv[f"contact_force_{w}_n"] for w in WHEELS], p)
        veh.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        if t <= 0.002 + 1e-12:
            transient = max(transient, max(abs(f / load_n - 1) for f in pk))
        peak = max(peak, pk[0])
    for fmu in (veh, trk):
        fmu.terminate()
        fmu.freeInstance()
    return transient, peak / load_n


if __name__ == "__main__":
    transient, impact = run()
    print(f"QuarterCars + RailTrack (fmpy, h = 1e-4 s): start transient {100 * transient:.3f} % of the static load, impact factor {impact:.3f}")
    ok = transient < 0.01 and impact > 1.2
    sys.exit(0 if ok else 1)
