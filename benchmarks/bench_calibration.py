"""Kinematic calibration on simulated robots as built (issue 18's targets): homing, calibration with the
rendered camera, and the positioning accuracy before and after.

    python benchmarks/bench_calibration.py [--quick] [--robots 5] [--first 0] [--poses N] [--frames N]
                                           [--accuracy-poses 12]

Each robot is the shipped design with build errors (``design_with_build_errors``: positions 0.5 mm, axes 0.3 deg,
crank phases 0.5 deg, the marker's mount; seeds ``first``, ``first + 1``, ...), powered up on its lower stops
with random counts (4096 a turn), homed, calibrated by ``urs6_pin.calibration.calibrate`` with its defaults
(or ``--poses`` / ``--frames``) and the vision scene's camera rendered (the 40 mm marker at 0.55 m,
``urs6_pin.sim.RenderedCamera``), all in ``controllers.scenarios.calibration_cell.run_cell``.  Printed per robot
(a markdown table): the homing error against the plant's zero (counts), the positioning accuracy on the
held-out poses (position control, true platform vs commanded, median / max) before (the nominal design) and
after (the calibrated one) in the camera frame and, for information, in the plant's gauge base frame, the
calibration's robot time and the identification's wall time; then the medians and worst values over the
robots against the targets.  ``--quick``: one robot, 24 poses of 2 frames, 4 accuracy poses (a smoke run:
its accuracy is not the targets').
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import urs6_pin as u  # noqa: E402
from controllers.scenarios.calibration_cell import run_cell  # noqa: E402

TARGETS = dict(position_median=0.15e-3, position_max=0.4e-3, rotation_median=math.radians(0.2),
               rotation_max=math.radians(0.4), robot_time=180.0, identification_time=30.0)


def fmt(a) -> str:
    return (f"{a.position_median * 1e3:.3f} / {a.position_max * 1e3:.3f} mm, "
            f"{math.degrees(a.rotation_median):.3f} / {math.degrees(a.rotation_max):.3f} deg")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="1 robot, 24 poses of 2 frames, 4 accuracy poses")
    ap.add_argument("--robots", type=int, default=5)
    ap.add_argument("--first", type=int, default=0, help="seed of the first robot")
    ap.add_argument("--poses", type=int, default=None, help="identification poses (default calibrate's)")
    ap.add_argument("--frames", type=int, default=None, help="frames a pose (default calibrate's)")
    ap.add_argument("--accuracy-poses", type=int, default=12)
    a = ap.parse_args()
    opts = {}
    robots, n_acc = a.robots, a.accuracy_poses
    if a.quick:
        robots, n_acc = 1, 4
        opts = dict(n_poses=24, frames=2, n_holdout=4)
    if a.poses is not None:
        opts["n_poses"] = a.poses
    if a.frames is not None:
        opts["frames"] = a.frames
    design = u.Design.default()
    print(f"shipped design; {robots} robots built with errors (seeds {a.first}..{a.first + robots - 1}), random "
          f"power-up counts, {design.motor.encoder_counts}-count encoders, the rendered camera; calibrate "
          f"{opts or 'defaults'}; {n_acc} held-out accuracy poses (position control)\n")
    print("| robot (seed) | homing error (counts) | before, camera frame (median / max) | after, camera frame "
          "(median / max) | after, base frame (median / max) | calibration robot time | identification | "
          "wall |")
    print("|---|---|---|---|---|---|---|---|")
    runs = []
    for seed in range(a.first, a.first + robots):
        t0 = time.perf_counter()
        r = run_cell(design, seed, seed=seed, n_accuracy=n_acc, progress=False, calibration_options=opts)
        runs.append(r)
        print(f"| {seed} | {int(np.abs(r.zero_error).max())} | {fmt(r.before[0])} | {fmt(r.after[0])} | "
              f"{fmt(r.after[1])} | {r.calibration_time:.0f} s | {r.identification_time:.1f} s | "
              f"{time.perf_counter() - t0:.0f} s |", flush=True)
    cam = [r.after[0] for r in runs]
    worst = dict(position_median=max(c.position_median for c in cam), position_max=max(c.position_max for c in cam),
                 rotation_median=max(c.rotation_median for c in cam), rotation_max=max(c.rotation_max for c in cam),
                 robot_time=max(r.calibration_time for r in runs),
                 identification_time=max(r.identification_time for r in runs))
    print(f"\nover {len(runs)} robots, after calibration, camera frame: worst median "
          f"{worst['position_median'] * 1e3:.3f} mm / {math.degrees(worst['rotation_median']):.3f} deg, worst max "
          f"{worst['position_max'] * 1e3:.3f} mm / {math.degrees(worst['rotation_max']):.3f} deg; homing error "
          f"{max(int(np.abs(r.zero_error).max()) for r in runs)} counts; robot time up to "
          f"{worst['robot_time']:.0f} s; identification up to {worst['identification_time']:.1f} s")
    print("targets " + ", ".join(f"{k} {'met' if worst[k] <= v else 'MISSED'}" for k, v in TARGETS.items())
          + (" (--quick: a smoke run, not the targets' configuration)" if a.quick else ""))


if __name__ == "__main__":
    main()
