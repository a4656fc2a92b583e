"""Workspace benchmark (issue 4): poses classified per second over the 12 cm
sphere at 2 mm spacing at one orientation (113,081 poses), with every
criterion of ``classify`` (force threshold included) and with or without the
coal interference check; the time of all the workspace figures.

    python benchmarks/bench_workspace.py [--quick]

The baseline, run in the same process, is the straightforward batched path:
``inverse_kinematics_batch``, ``singularity_measures_batch`` (batched SVD)
and ``force_capability_batch`` (batched inverse) on the same poses.
Prints figures to copy to RESULTS.md.
"""
from __future__ import annotations

import argparse
import math
import os
import platform
import tempfile
import time

import numpy as np

import urs6_pin as u
from urs6_pin.analysis import workspace as ws
from urs6_pin.analysis.figures import all_figures
from urs6_pin.analysis.force import force_capability_batch
from urs6_pin.model.kinematics import inverse_kinematics_batch, singularity_measures_batch


def best_of(fn, repeat):
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return min(ts)


def baseline(d, R, P):
    theta, ok = inverse_kinematics_batch(d, R, P, return_mask=True)
    m = singularity_measures_batch(d, R[ok], P[ok], theta[ok])
    f, _ = force_capability_batch(d, R[ok], P[ok])
    return m, f


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer repeats and a smaller coal sample")
    args = ap.parse_args()
    rep = 2 if args.quick else 5
    d = u.Design.default()
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs; design {d.name}")
    P, inside, _ = ws.ball_grid(d, 0.06, 0.002)
    P = P[inside]
    n = len(P)
    R = np.broadcast_to(d.home.rotation, (n, 3, 3)).copy()
    print(f"12 cm sphere at 2 mm spacing, home orientation: {n} poses")
    ws.classify(d, R[:5000], P[:5000], force_threshold=10.0)
    rows = []
    t_base = best_of(lambda: baseline(d, R, P), rep)
    rows.append(("baseline: batched IKP + SVD + inverse (1 thread)", n / t_base))
    for workers in (1, os.cpu_count() or 1):
        t = best_of(lambda workers=workers: ws.classify(d, R, P, force_threshold=10.0, workers=workers), rep)
        rows.append((f"classify, all criteria incl. force, {workers} thread(s)", n / t))
        t = best_of(lambda workers=workers: ws.classify(d, R, P, workers=workers), rep)
        rows.append((f"classify, without the force criterion, {workers} thread(s)", n / t))
    ws.classify(d, R, P, force_threshold=10.0, processes=os.cpu_count())          # starts the pool
    t = best_of(lambda: ws.classify(d, R, P, force_threshold=10.0, processes=os.cpu_count()), rep)
    rows.append((f"classify, all criteria incl. force, {os.cpu_count()} processes", n / t))
    t = best_of(lambda: ws.classify(d, R, P, processes=os.cpu_count()), rep)
    rows.append((f"classify, without the force criterion, {os.cpu_count()} processes", n / t))
    ws.shutdown_pools()
    m = 500 if args.quick else 3000
    idx = np.random.default_rng(0).choice(n, m, replace=False)
    chk = None
    from urs6_pin.collision import SelfCollisionChecker
    chk = SelfCollisionChecker(d)
    ws.interference_free(d, R[idx[:1]], P[idx[:1]], checker=chk)   # warm-up: the first check imports the dynamics
    t0 = time.perf_counter()
    ws.classify(d, R[idx], P[idx], force_threshold=10.0)
    ws.interference_free(d, R[idx], P[idx], checker=chk)
    t_coal = (time.perf_counter() - t0) / m
    rows.append((f"classify + coal interference ({m} poses sampled)", 1.0 / t_coal))
    chk = SelfCollisionChecker(d, exclude=("marker_bracket", "marker_plate"))     # the pairs before the marker
    t0 = time.perf_counter()
    ws.classify(d, R[idx], P[idx], force_threshold=10.0)
    ws.interference_free(d, R[idx], P[idx], checker=chk)
    t_coal = (time.perf_counter() - t0) / m
    rows.append((f"  the same without the marker's pairs ({len(chk.pairs)} pairs)", 1.0 / t_coal))
    print(f"{'what':66s} {'poses/s':>12s} {'vs baseline':>12s}")
    for what, rate in rows:
        print(f"{what:66s} {rate:12,.0f} {rate * t_base / n:11.1f}x")
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        paths = all_figures(d, tmp, math.radians(80), progress=False)
        t_fig = time.perf_counter() - t0
    print(f"all {len(paths)} figures (figs 3, 4, 6, 7, orientation, failure and force maps): {t_fig:.1f} s (target <= 60 s)")
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        all_figures(d, tmp, math.radians(80), progress=False, coal=False)
        t_fig = time.perf_counter() - t0
    print(f"  the same without interference in the failure map (coal=False): {t_fig:.1f} s")


if __name__ == "__main__":
    main()
