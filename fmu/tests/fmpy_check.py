"""FMU checks through fmpy (the reference FMI 3.0 master): schema/structure validation of every packaged
FMU, and simulations of MemsAccelerometer against the design displacement at 50 g and its reference result."""
import sys
from pathlib import Path

import numpy as np
import fmpy
from fmpy.validation import validate_fmu

root = Path(__file__).resolve().parents[2]
fmus = sorted((root / "target" / "fmu").glob("*.fmu"))
if not fmus:
    sys.exit("no FMUs in target/fmu: run `cargo xtask fmu` first")
failed = False
for f in fmus:
    problems = validate_fmu(str(f))
    print(f"{f.name}: {'OK' if not problems else problems}")
    failed |= bool(problems)

mems = root / "target" / "fmu" / "MemsAccelerometer.fmu"
t = np.arange(0.0, 0.01, 1e-5)
inp = np.zeros(len(t), dtype=[("time", np.float64), ("accel_m_s2", np.float64), ("speed_m_s", np.float64)])
inp["time"], inp["accel_m_s2"], inp["speed_m_s"] = t, np.where(t > 1e-3, 50 * 9.80665, 0.0), 100 / 3.6
r = fmpy.simulate_fmu(str(mems), start_time=0.0, stop_time=0.01, step_size=1e-5, input=inp, output=["displacement_m", "output_v"])
x = r["displacement_m"][-1]
print(f"MemsAccelerometer: displacement after a 50 g step {x:.4e} m (design 1.2446e-07 m)")
failed |= abs(x / 1.2446e-7 - 1) > 1e-3

# MemsAccelerometer through fmpy against its reference result (written by the FMU crate's test
# `reference_result`): the inputs are the CSV's own columns at each communication point.
ref = np.genfromtxt(root / "fmu" / "MemsAccelerometer" / "MemsAccelerometer_ref.csv", delimiter=",", names=True)
inp = np.zeros(len(ref), dtype=[("time", np.float64), ("accel_m_s2", np.float64), ("speed_m_s", np.float64)])
inp["time"], inp["accel_m_s2"], inp["speed_m_s"] = ref["time"], ref["accel_m_s2"], ref["speed_m_s"]
outs = ["output_v", "peak_accel_g", "velocity_change_m_s", "flat_length_estimate_mm", "flat_length_estimate_status"]
r = fmpy.simulate_fmu(str(mems), start_time=0.0, stop_time=ref["time"][-1], output_interval=1e-4, input=inp, output=outs)
worst = max(np.abs(r[c] - ref[c]).max() / max(np.abs(ref[c]).max(), 1e-12) for c in outs)
print(f"MemsAccelerometer: fmpy replay of MemsAccelerometer_ref.csv ({len(ref)} rows): largest deviation {worst:.1e} of each column's range; "
      f"final estimate {r['flat_length_estimate_mm'][-1]:.2f} mm (status {int(r['flat_length_estimate_status'][-1])})")
failed |= len(r) != len(ref) or worst > 1e-4  # the CSV's inputs carry 7 digits
# A communication step above the largest accurate one (1e-4 s) is refused, not run.
try:
    fmpy.simulate_fmu(str(mems), start_time=0.0, stop_time=0.01, output_interval=2e-4)
    print("MemsAccelerometer: a 2e-4 s step was accepted")
    failed = True
except Exception as e:
    print(f"MemsAccelerometer: a 2e-4 s step is refused ({str(e)[:60]})")

# RailTrack alone with its defaults: its z inputs start at the rest state, so it carries rolling wheels.
track = root / "target" / "fmu" / "RailTrack.fmu"
r = fmpy.simulate_fmu(str(track), output=["contact_force_1L_n", "rail_deflection_1L_m"])
p = r["contact_force_1L_n"]
print(f"RailTrack alone (defaults, {r['time'][-1]:.3f} s): contact force 1L {p[0]:.0f} N at t = 0, {p.min():.0f}..{p.max():.0f} N over the run (static 103000 N), rail deflection {r['rail_deflection_1L_m'][-1]:.3e} m")
# The first output is the rest state (< 1 % of the static load). After it the wheels, held at their rest
# height and extrapolated with the rest rate, roll over discrete sleepers with no compliance of their
# own: the force ripples at the sleeper-passing frequency (−3.8 % … +5.0 % measured with the recommended
# model on 2026-12-15), so the run is bounded at ±10 %.
failed |= not (abs(p[0] / 103e3 - 1) < 0.01 and abs(p / 103e3 - 1).max() < 0.10)

# RailVehicle alone with its defaults: the car under its rest wheel loads (contact_force inputs at their
# start values), rolling at 100 km/h; the body keeps its initial quasi-static rate (no track), so it drifts
# by that rate times the time only.
veh = root / "target" / "fmu" / "RailVehicle.fmu"
r = fmpy.simulate_fmu(str(veh), output=["x_1L_m", "z_1L_m", "car_bounce_m"])
drift = abs(r["car_bounce_m"][-1] - r["car_bounce_m"][0])
print(f"RailVehicle alone (defaults, {r['time'][-1]:.3f} s): x_1L {r['x_1L_m'][0]:.3f} -> {r['x_1L_m'][-1]:.3f} m, car bounce drift {drift:.2e} m")
failed |= not (drift < 1e-4 and abs(r["x_1L_m"][-1] - r["x_1L_m"][0] - 100 / 3.6 * r["time"][-1]) < 1e-9)

# RailVehicle + RailTrack coupled by fmpy against the monolithic run of the same case.
import json, subprocess
sys.path.insert(0, str(root / "examples"))
from cosim_fmpy import SEC_4_3, SUN_DHANASEKAR, run  # noqa: E402


def monolithic(case, quantity):
    rows = json.loads(subprocess.run([str(root / "target" / "release" / "railfmu"), "validate", "--case", case, "--json", "--thesis-only"], check=True, capture_output=True, text=True).stdout)
    return next(r["ours"] for r in rows if r["quantity"] == quantity)


for label, case, stop, quantity, index, tol in [
    ("Sun-Dhanasekar impact factor", SUN_DHANASEKAR, 0.06, ("sun-dhanasekar/nonlinear", "impact factor"), 0, 2.0),
    ("sec. 4.3 peak 1L acceleration (g)", SEC_4_3, 0.09, ("single-flat-100kmh", "peak wheel 1L acceleration"), 1, 5.0),
]:
    ours = run(2e-5, stop, case)[index]
    mono = monolithic(*quantity)
    err = 100 * (ours / mono - 1)
    print(f"RailVehicle + RailTrack (fmpy, h = 2e-5 s): {label} {ours:.4f} vs monolithic {mono:.4f} ({err:+.2f} %)")
    failed |= abs(err) > tol
sys.exit(1 if failed else 0)
