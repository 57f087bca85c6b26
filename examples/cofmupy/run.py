"""Couple RailVehicle and RailTrack with cofmupy 1.0.0 from `rail_coupled.json` beside this file.

    target/cofmupy-venv/bin/python examples/cofmupy/run.py [h_s] [stop_s] [results.csv]

No parameter and no start value is set: both FMUs run on their defaults, which describe one case
(sec. 4.3: 100 km/h, 103 kN wheels, a 50 mm flat on 1L striking at x = 30 m, the recommended model).
The connections carry x, z, zdot, a_free and the mobilities from the vehicle to the track and the
contact forces back (fmu/INTERFACE.md). Prints one JSON line (impact factor of 1L, the largest
deviation of a first-step contact force from the static load, wall time); with a CSV name, also
saves every output after each step there (cofmupy's `save_results`).

Two things cofmupy 1.0.0 cannot be told in its configuration (see README, "Shipped couplings"):
- The order of the FMUs inside an algebraic loop: cofmupy takes it from a Python set (so from
  PYTHONHASHSEED). With RailTrack first, cofmupy steps it with x = 0 (it sets every input to 0
  before the first step and propagates nothing in Initialization Mode), places the wheels at x = 0
  and the next x is refused as a jump. This script therefore sets the order vehicle -> track, the
  only one that runs, on the master cofmupy built from the configuration.
- The vehicle's contact-force inputs in the first step: cofmupy sets them to 0 (not the FMU's start
  value), so the vehicle runs its first step unloaded; the start transient and the impact factor
  carry that step input (+0.035 % at h = 2e-5 s, +0.17 % at 1e-4 s against fmpy).
cofmupy 1.0.0 pins FMPy 0.3.20, which cannot read FMI 3.0 type definitions with a `description`;
FMPy 0.3.28+ returns the default step size as a string, which cofmupy's master cannot take the
minimum of. It runs with FMPy 0.3.27 (examples/cofmupy/requirements.txt)."""
import json
import os
import sys
import time
from pathlib import Path

from cofmupy import Coordinator

WHEELS = ["1L", "1R", "2L", "2R", "3L", "3R", "4L", "4R"]


def run(h_s, stop_s, csv=None):
    config = Path(__file__).resolve().with_name("rail_coupled.json")
    os.chdir(config.parents[2])  # the configuration's FMU paths are relative to the repository root
    start = time.perf_counter()
    coordinator = Coordinator()
    coordinator.start(str(config))
    coordinator.master.sequence_order = [["vehicle", "track"]]  # see the module doc
    for _ in range(int(round(stop_s / h_s))):
        coordinator.do_step(h_s)
    wall_s = time.perf_counter() - start
    if csv:
        coordinator.save_results(csv)  # every output after each step, cofmupy's own format
    results = coordinator.get_results()
    load_n = coordinator.get_variable(("vehicle", "static_wheel_load_n"))[0]
    return {
        "tool": "cofmupy",
        "h_s": h_s,
        "impact_factor": max(results[("track", "peak_contact_force_1L_n")]) / load_n,
        "first_step_force_deviation": max(
            abs(results[("track", f"contact_force_{w}_n")][0] / load_n - 1) for w in WHEELS
        ),
        "wall_s": wall_s,
    }


if __name__ == "__main__":
    h = float(sys.argv[1]) if len(sys.argv) > 1 else 2e-5
    stop = float(sys.argv[2]) if len(sys.argv) > 2 else 0.05
    print(json.dumps(run(h, stop, sys.argv[3] if len(sys.argv) > 3 else None)))
