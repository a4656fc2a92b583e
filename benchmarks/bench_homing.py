"""Homing repeatability and time (urs6_pin.calibration.home) on simulated robots as built.

    python benchmarks/bench_homing.py [--quick] [--robots 5] [--homings 4] [--noise 0.0] [--stop-deg D]

Each robot is the design with build errors (``design_with_build_errors``: positions 0.5 mm, axes 0.3 deg,
crank phases 0.5 deg; seeds 0, 1, ...), 4096-count encoders.  Each homing is a fresh power-up: random
counts (``encoder_zero="random"``, a new seed each time) and a start taken in turn resting on the lower
stops (where a robot without brakes is after power-off), at home and halfway down.  The truth is the
simulator's ``encoder_zero``.  Printed per robot: the largest error of the zero found (counts, over the
motors and the homings), the spread of the zeros found (the largest max - min over the homings of one
motor's zero minus its truth), and the homing time in robot time (mean per start) with the wall time per
homing.  The design is the shipped one (lower stops at -52 deg, the lowest its homing path reaches 1 mm
clear of self-collision), or the shipped one with its lower stops at ``--stop-deg``.
"""
from __future__ import annotations

import argparse
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import urs6_pin as u  # noqa: E402
from urs6_pin import calibration as cal  # noqa: E402
from urs6_pin.sim import Simulator  # noqa: E402

STARTS = ("stops", "home", "halfway")


def homing_design(stop_deg: float | None):
    d = u.Design.default()
    if stop_deg is None:
        return d, cal.homing_plan(d), "shipped design"
    th = np.array(d.limits.theta)
    th[:, 0] = np.radians(stop_deg)
    d = d.replace(limits=replace(d.limits, theta=th))
    return d, cal.homing_plan(d), f"shipped design, lower stops at {stop_deg:g} deg"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="1 robot, 2 homings")
    ap.add_argument("--robots", type=int, default=5)
    ap.add_argument("--homings", type=int, default=4)
    ap.add_argument("--noise", type=float, default=0.0, help="encoder noise, counts (Gaussian sigma)")
    ap.add_argument("--stop-deg", type=float, default=None)
    a = ap.parse_args()
    robots, homings = (1, 2) if a.quick else (a.robots, a.homings)
    design, plan, what = homing_design(a.stop_deg)
    print(f"{what}; {robots} robots built with errors, {homings} homings each (random power-up counts), "
          f"encoder noise {a.noise:g} counts, {design.motor.encoder_counts} counts a turn, speed 0.3 rad/s\n")
    print("| robot (seed) | largest zero error (counts) | spread over homings (counts) | "
          "homing time, robot s (on the stops / at home / halfway) | wall s a homing |")
    print("|---|---|---|---|---|")
    all_err, times = [], {s: [] for s in STARTS}
    for seed in range(robots):
        truth = cal.design_with_build_errors(design, seed)
        errs, per_start, wall = [], {s: [] for s in STARTS}, []
        for k in range(homings):
            start = STARTS[k % len(STARTS)]
            stops = truth.limits.theta[:, 0]
            initial = {"stops": stops, "home": None, "halfway": 0.5 * stops}[start]
            sim = Simulator(truth, encoder_zero="random", seed=1000 * seed + k, encoder_noise=a.noise,
                            initial_theta=initial)
            t0 = time.perf_counter()
            r = cal.run_homing(sim, design, plan=plan, progress=False)
            wall.append(time.perf_counter() - t0)
            errs.append(r.zero - sim.encoder_zero)
            per_start[start].append(r.duration)
            times[start].append(r.duration)
        errs = np.array(errs)
        all_err.append(errs)
        spread = int((errs.max(0) - errs.min(0)).max())
        t = " / ".join(f"{np.mean(per_start[s]):.2f}" if per_start[s] else "-" for s in STARTS)
        print(f"| {seed} | {int(np.abs(errs).max())} | {spread} | {t} | {np.mean(wall):.1f} |")
    e = np.concatenate(all_err)
    print(f"\nall {len(e)} homings: largest zero error {int(np.abs(e).max())} counts "
          f"({np.count_nonzero(e)} of {e.size} motor zeros off by a count or more); homing time "
          + ", ".join(f"{s} {np.mean(v):.2f} s" for s, v in times.items() if v) + " (robot time)")


if __name__ == "__main__":
    main()
