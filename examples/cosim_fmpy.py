"""Couple RailVehicle and RailTrack with fmpy's FMU3Slave (the reference FMI 3.0 master) on the
Sun-Dhanasekar nonlinear case and compare the impact factor with the monolithic run.

    cargo xtask fmu && python3 examples/cosim_fmpy.py [h_s]

Scheme: each communication step the vehicle's contact-point displacement z and rate zdot and the
wheel positions go to the track, which extrapolates z with zdot across the step and returns the
step-averaged contact force; the vehicle applies that force over the same step."""
import sys
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave

WHEELS = ["1L", "1R", "2L", "2R", "3L", "3R", "4L", "4R"]
ROOT = Path(__file__).resolve().parents[1] / "target" / "fmu"


def load(name):
    path = ROOT / f"{name}.fmu"
    md = read_model_description(str(path))
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return fmu, vr


SUN_DHANASEKAR = dict(sun_dhanasekar=True, speed_m_s=117 / 3.6, load_n=82e3, flat_m=(0.150, 2.15e-3))
SEC_4_3 = dict(sun_dhanasekar=False, speed_m_s=100 / 3.6, load_n=103e3, flat_m=(0.050, 0.35e-3))


def run(h=2e-5, stop=0.06, case=SUN_DHANASEKAR):
    """Returns (impact factor, peak 1L axle-box acceleration in g) of the coupled FMUs."""
    veh, vv = load("RailVehicle")
    trk, tv = load("RailTrack")
    for fmu in (veh, trk):
        fmu.instantiate()
    preset = 2 if case["sun_dhanasekar"] else 1
    # Thesis settings on both; the same track, speed and wheel loads (fmu/INTERFACE.md).
    veh.setInt64([vv["vehicle_preset"], vv["track_preset"], vv["settings"]], [preset, preset, 1])
    veh.setFloat64([vv["speed_m_s"], vv["static_wheel_load_n"], vv["flat1_length_m"], vv["flat1_depth_m"]], [case["speed_m_s"], case["load_n"], *case["flat_m"]])
    trk.setInt64([tv["track_preset"], tv["settings"]], [preset, 1])
    trk.setFloat64([tv["speed_m_s"]] + [tv[f"static_load_{w}_n"] for w in WHEELS], [case["speed_m_s"]] + [case["load_n"]] * 8)
    veh.enterInitializationMode(startTime=0.0)
    veh.exitInitializationMode()
    x = veh.getFloat64([vv[f"x_{w}_m"] for w in WHEELS])
    trk.setFloat64([tv[f"x_{w}_m"] for w in WHEELS], x)
    trk.enterInitializationMode(startTime=0.0)
    trk.exitInitializationMode()
    a0 = veh.getFloat64([vv["axlebox_accel_1L_m_s2"]])[0]
    peak, peak_a, t, n = 0.0, 0.0, 0.0, int(round(stop / h))
    for _ in range(n):
        z = veh.getFloat64([vv[f"z_{w}_m"] for w in WHEELS])
        zd = veh.getFloat64([vv[f"zdot_{w}_m_s"] for w in WHEELS])
        x = veh.getFloat64([vv[f"x_{w}_m"] for w in WHEELS])
        trk.setFloat64([tv[f"x_{w}_m"] for w in WHEELS] + [tv[f"z_{w}_m"] for w in WHEELS] + [tv[f"zdot_{w}_m_s"] for w in WHEELS], x + z + zd)
        trk.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        p = trk.getFloat64([tv[f"contact_force_{w}_n"] for w in WHEELS])
        peak = max(peak, trk.getFloat64([tv["peak_contact_force_1L_n"]])[0])
        veh.setFloat64([vv[f"contact_force_{w}_n"] for w in WHEELS], p)
        veh.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        peak_a = max(peak_a, abs(veh.getFloat64([vv["axlebox_accel_1L_m_s2"]])[0] - a0))
        t += h
    for fmu in (veh, trk):
        fmu.terminate()
        fmu.freeInstance()
    return peak / case["load_n"], peak_a / 9.80665


if __name__ == "__main__":
    h = float(sys.argv[1]) if len(sys.argv) > 1 else 2e-5
    imp, acc = run(h)
    print(f"Sun-Dhanasekar nonlinear, fmpy co-simulation at h = {h:g} s: impact factor {imp:.4f}, peak 1L acceleration {acc:.2f} g")
