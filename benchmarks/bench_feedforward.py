"""Feedforward benchmark: ``Feedforward.torques`` (urs6_pin.dynamics.feedforward) against
the reference ``MotorDynamics.inverse_dynamics(...).torques`` on the same
target-workspace states (twists ~0.1 m/s and ~1 rad/s, accelerations ~1 m/s^2
and ~10 rad/s^2, gravity along -z or tilted).

    python benchmarks/bench_feedforward.py [--n 2000] [--passes 3] [--tilted] [--quick]

Each pass times every call: ``Feedforward.torques`` over the ``n`` states back
to back, the reference over the same states, then both on each state in turn
(fast one, then the reference: each call runs with caches the other has
used, slower for both).  Ratios are taken pass by pass, since the machine's
speed changes during a run (it is a shared 2-core VM: the medians of one
process were seen to shift by ~40 % with nothing else running in it; a sleep
before each call makes every call much slower).  The load average is printed
before and after.  Target: <= 60 us median per call.
"""
from __future__ import annotations

import argparse
import os
import platform
import statistics
import time

import numpy as np
import pinocchio as pin

import urs6_pin as u
from urs6_pin.analysis.workspace import VERIFIED_WORKSPACE
from urs6_pin.conventions import STANDARD_GRAVITY
from urs6_pin.dynamics import MotorDynamics
from urs6_pin.dynamics.closed_loop import ClosedLoopModel
from urs6_pin.dynamics.feedforward import Feedforward


def states(design, n, rng, wrench: bool):
    poses = VERIFIED_WORKSPACE.sample_poses(design, n, rng, boundary_fraction=0.2)
    tw = np.concatenate([rng.normal(0, 0.1, (n, 3)), rng.normal(0, 1.0, (n, 3))], axis=1)
    twd = np.concatenate([rng.normal(0, 1.0, (n, 3)), rng.normal(0, 10.0, (n, 3))], axis=1)
    w = np.concatenate([rng.normal(0, 20.0, (n, 3)), rng.normal(0, 2.0, (n, 3))], axis=1) if wrench else [None] * n
    return list(zip(poses, tw, twd, w))


def alone_pass(fn, sts):
    """Median time (us) per call of fn over the states, called back to back."""
    ts = []
    clock = time.perf_counter_ns
    for pose, tw, twd, w in sts:
        t0 = clock()
        fn(pose, tw, twd, w)
        t1 = clock()
        ts.append(t1 - t0)
    return statistics.median(ts) / 1e3


def interleaved_pass(ff, ref, sts):
    t_ff, t_ref, err, scale = [], [], 0.0, 0.0
    clock = time.perf_counter_ns
    f, g = ff.torques, ref.inverse_dynamics
    for pose, tw, twd, w in sts:
        t0 = clock()
        a = f(pose, tw, twd, w)
        t1 = clock()
        b = g(pose, tw, twd, w).torques
        t2 = clock()
        t_ff.append(t1 - t0)
        t_ref.append(t2 - t1)
        err = max(err, float(np.abs(a - b).max()))
        scale = max(scale, float(np.abs(b).max()))
    return statistics.median(t_ff) / 1e3, statistics.median(t_ref) / 1e3, err, scale


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=2000, help="states per pass (default 2000)")
    ap.add_argument("--passes", type=int, default=3, help="timed passes (default 3)")
    ap.add_argument("--tilted", action="store_true", help="gravity tilted 37 deg from -z (default -z)")
    ap.add_argument("--quick", action="store_true", help="200 states, one pass (smoke test)")
    args = ap.parse_args()
    if args.quick:
        args.n, args.passes = 200, 1
    d = u.Design.default()
    clm = ClosedLoopModel(d)
    gravity = np.array([0.0, 0.0, -STANDARD_GRAVITY])
    if args.tilted:
        g = np.array([3.0, -4.0, -8.0])
        gravity = STANDARD_GRAVITY * g / np.linalg.norm(g)
    ff = Feedforward(d, clm, gravity=gravity)
    ref = MotorDynamics(d, clm, gravity=gravity)
    rng = np.random.default_rng(0)
    print(f"# urs6 feedforward benchmark  ({platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"Python {platform.python_version()}, numpy {np.__version__}, pin {pin.__version__}, "
          f"OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE')})")
    print(f"gravity {np.round(ff.gravity, 3).tolist()} m/s^2; load average before: "
          f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    fmt = lambda ts: ", ".join(f"{t:.1f}" for t in ts)              # noqa: E731
    for label, wrench in (("no external wrench", False), ("with an external wrench", True)):
        sts = states(d, args.n, rng, wrench)
        interleaved_pass(ff, ref, sts[:200])                           # warm-up
        a_ff, a_ref, rows = [], [], []
        for _ in range(args.passes):
            a_ff.append(alone_pass(ff.torques, sts))
            a_ref.append(alone_pass(lambda *x: ref.inverse_dynamics(*x).torques, sts))
            rows.append(interleaved_pass(ff, ref, sts))
        t_ff = [r[0] for r in rows]
        t_ref = [r[1] for r in rows]
        ratio = [b / a for a, b in zip(a_ff, a_ref)]
        ratio_i = [b / a for a, b in zip(t_ff, t_ref)]
        print(f"{label}, friction on, {args.n} target-workspace states (20 % on its boundary), "
              f"{args.passes} passes:")
        print(f"  Feedforward.torques        {statistics.median(a_ff):6.1f} us median per call "
              f"(passes: {fmt(a_ff)})   target <= 60 us")
        print(f"  MotorDynamics reference    {statistics.median(a_ref):6.1f} us median per call "
              f"(passes: {fmt(a_ref)})")
        print(f"  ratio reference / fast     {statistics.median(ratio):6.1f}x (per pass: {fmt(ratio)})")
        print(f"  interleaved state by state (each call after the other's, colder caches): "
              f"fast {statistics.median(t_ff):.1f} us (passes: {fmt(t_ff)}), reference "
              f"{statistics.median(t_ref):.1f} us; ratio {statistics.median(ratio_i):.1f}x")
        print(f"  max |difference|           {max(r[2] for r in rows):.1e} Nm "
              f"(torque scale {max(r[3] for r in rows):.3g} Nm)")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
