"""QP limit layer benchmark: one ``TorqueQP`` tick per backend, and the QP
solves alone against the one-shot ``qpsolvers.solve_qp`` on the same problems.

    python benchmarks/bench_qp.py [--quick] [--ticks 3000]

A 1 kHz wrench trajectory along a slow circle of poses near home (jacobians
precomputed, passed with ``jacobians=``, as a controller does):

* non-binding ticks: small wrenches, the closed-form answer passes (no QP);
* binding ticks: a 40-80 N force turning at 2 rad/s plus a moment, the motor
  and (when on) the 15 N collaborative force limits bind, a QP every tick.

Per backend (DAQP, OSQP, ProxQP, persistent and warm-started) the whole
tick of the layer is timed (``solve_wrench`` and ``applied``, the commit of
the torques), then the backend's ``solve`` alone on the
recorded binding problems (warm, in sequence), then the baseline on the same
problems: ``qpsolvers.solve_qp(P, q, G, h, lb=, ub=, solver=...)`` with the
same tolerances, set up every call.  Medians and 99th percentiles in us; the
machine is a shared 2-core VM whose other core is busy, so figures are
indicative (the load average is printed).
"""
from __future__ import annotations

import argparse
import math
import os
import platform
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pinocchio as pin
import qpsolvers

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))   # the code next to this script

import controllers as ctl  # noqa: E402
import urs6_pin  # noqa: E402
from controllers.qp import TorqueQPStatus, make_backend  # noqa: E402

BACKENDS = ("daqp", "osqp", "proxqp")
#: the persistent backends' default tolerances, given to the one-shot baseline too
BASELINE_OPTIONS = {"daqp": dict(primal_tol=1e-10, eps_prox=0.0),
                    "osqp": dict(eps_abs=1e-8, eps_rel=1e-8, polishing=True, max_iter=4000, raise_error=False),
                    "proxqp": dict(eps_abs=1e-12, eps_rel=0.0)}


def trajectory(design, n):
    """Jacobians (K_diag, J) along a 1 cm circle of poses, 0.5 Hz, with a small tilt."""
    out = []
    for k in range(n):
        t = k * 1e-3
        p = design.home.translation + 0.01 * np.array([math.cos(math.pi * t), math.sin(math.pi * t), 0.0])
        pose = pin.SE3(pin.exp3(np.array([0.05 * math.sin(math.pi * t), 0.0, 0.0])) @ design.home.rotation, p)
        theta = urs6_pin.inverse_kinematics(design, pose)
        K, J = urs6_pin.jacobians(design, pose, theta)
        out.append((np.diag(K).copy(), J))
    return out


def demands(n, binding):
    """Wrench demands [N, Nm]: small ones, or a turning 40-80 N force with a moment."""
    w = np.empty((n, 6))
    for k in range(n):
        t = k * 1e-3
        if binding:
            f = 60 + 20 * math.sin(3 * t)
            w[k] = [f * math.cos(2 * t), f * math.sin(2 * t), 20.0, 0.3 * math.sin(t), 0.2, 0.1]
        else:
            w[k] = [2 * math.cos(2 * t), 2 * math.sin(2 * t), 3.0, 0.01, 0.0, 0.01 * math.sin(t)]
    return w


def stats(ts):
    a = np.asarray(ts) * 1e6
    return float(np.median(a)), float(np.percentile(a, 99))


def run_ticks(qp, jac, wrenches, record=None):
    """Time every tick, solve_wrench and applied (s); count the statuses; optionally record the QP problems."""
    if record is not None:
        solve = qp.backend.solve

        def spy(problem):
            record.append(problem)
            return solve(problem)
        qp.backend.solve = spy
    ts, statuses = [], {}
    clock = time.perf_counter
    for (Kd, J), w in zip(jac, wrenches, strict=True):
        t0 = clock()
        r = qp.solve_wrench(w, None, None, None, jacobians=(Kd, J))
        qp.applied(r.torques)
        ts.append(clock() - t0)
        statuses[r.status] = statuses.get(r.status, 0) + 1
    if record is not None:
        qp.backend.solve = solve
    return ts, statuses


def time_backend(backend, problems):
    ts, xs = [], []
    for p in problems:
        t0 = time.perf_counter()
        r = backend.solve(p)
        ts.append(time.perf_counter() - t0)
        xs.append(r.x if r.ok else np.full(len(p.c), np.nan))
    return ts, np.array(xs)


def time_one_shot(solver, problems):
    ts, xs = [], []
    opts = BASELINE_OPTIONS[solver]
    for p in problems:
        t0 = time.perf_counter()
        x = qpsolvers.solve_qp(p.H, p.c, p.G, p.h, lb=p.lb, ub=p.ub, solver=solver, **opts)
        ts.append(time.perf_counter() - t0)
        xs.append(np.full(len(p.c), np.nan) if x is None else x)
    return ts, np.array(xs)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="300 ticks per case (seconds)")
    ap.add_argument("--ticks", type=int, default=3000)
    args = ap.parse_args(argv)
    n = 300 if args.quick else args.ticks
    warnings.simplefilter("ignore")     # qpsolvers' dense -> sparse conversion notices for OSQP
    design = urs6_pin.Design.default()
    print(f"# QP limit layer, {n} ticks per case; python {platform.python_version()}, numpy {np.__version__}, "
          f"OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', 'unset')}, load {os.getloadavg()[0]:.2f}")
    jac = trajectory(design, n)
    easy, hard = demands(n, False), demands(n, True)
    for force_limit in (None, 15.0):
        label = "box limits only" if force_limit is None else f"+ force limit {force_limit:g} N (42 rows)"
        print(f"\n## {label}")
        print("| backend | tick, no limit binds (closed form) | tick, binding (QP) | QP solve alone, warm "
              "| one-shot qpsolvers.solve_qp | one-shot / persistent | max diff to daqp |")
        print("|---|---|---|---|---|---|---|")
        problems, ref = [], None
        for name in BACKENDS:
            qp = ctl.TorqueQP(design, solver=name, force_limit=force_limit, time_budget=math.inf)
            t_easy, s_easy = run_ticks(qp, jac, easy)
            assert s_easy == {TorqueQPStatus.UNCONSTRAINED: n}, s_easy
            qp.reset()
            rec = [] if name == "daqp" else None
            t_hard, s_hard = run_ticks(qp, jac, hard, rec)
            if rec is not None:
                problems = rec
            t_alone, x_alone = time_backend(make_backend(name), problems)
            t_shot, x_shot = time_one_shot(name, problems)
            if ref is None:
                ref = x_alone
            diff = max(np.abs(x_alone - ref).max(), np.abs(x_shot - ref).max())
            (e50, e99), (h50, h99), (a50, a99), (o50, o99) = map(stats, (t_easy, t_hard, t_alone, t_shot))
            print(f"| {name} | {e50:.1f} (p99 {e99:.0f}) | {h50:.1f} (p99 {h99:.0f}) | {a50:.1f} (p99 {a99:.0f}) "
                  f"| {o50:.1f} (p99 {o99:.0f}) | {o50 / a50:.1f}x | {diff:.1e} |")
            if s_hard.get(TorqueQPStatus.OPTIMAL, 0) < 0.9 * n:
                print(f"  ({name}: statuses {({k.value: v for k, v in s_hard.items()})})")
    print(f"\nload average at the end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
