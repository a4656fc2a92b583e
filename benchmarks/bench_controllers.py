"""Controller benchmark: tick times (the simulator's step excluded) of the
position and RCC controllers with each QP backend, the RCC at rest and in
motion (a sinusoidal push moves the platform by millimetres each second, so
encoder counts change and the warm DKP works in most ticks), the warm DKP
against the paper's 12-unknown solver, and a 10 s run paced at 1 kHz on
absolute deadlines against the simulator (missed deadlines counted).

    python benchmarks/bench_controllers.py [--quick]

Baselines in the same process: the paper's DKPSolver for the warm DKP; for a
tick, the bare state estimate (encoders, rates, DKP, K, J) that every tick
includes.  Medians and 99th percentiles, microseconds.
"""
from __future__ import annotations

import argparse
import math
import os
import platform
import statistics
import time

import numpy as np
import pinocchio as pin

import controllers as ctl
import urs6_pin as u
from urs6_pin.model.kinematics import DKPSolver, FastDKP
from urs6_pin.sim import Simulator


def pct(ts, q):
    return float(np.percentile(ts, q))


def push(t):
    """The environment's wrench on the platform (6,) [N, Nm] at time t (s): sinusoids of 0.7-1.3 Hz, 0.2-0.3 N and
    3 mNm, which move the platform by millimetres each second against the RCC's default stiffness (7 mm/s RMS;
    encoder counts change in about half the ticks)."""
    s, w = math.sin, 2.0 * math.pi
    return np.array([0.3 * s(w * t), 0.225 * s(w * 0.7 * t + 1.0), 0.3 * s(w * 1.3 * t + 2.0),
                     0.003 * s(w * 0.9 * t), 0.003 * s(w * 1.1 * t + 0.5), 0.003 * s(w * 0.8 * t + 1.5)])


def tick_times(controller, sim, n, moving=False):
    """(median, p99) of controller.step(sim) in us over n ticks, sim.advance() between them (not timed); with
    ``moving`` the simulator's external wrench follows :func:`push` (set between ticks, not timed)."""
    ts = []
    clock = time.perf_counter_ns
    for _ in range(n):
        if moving:
            sim.external_wrench = push(sim.time)
        t0 = clock()
        controller.step(sim)
        ts.append((clock() - t0) / 1e3)
        sim.advance()
    if controller.fault:
        raise RuntimeError(f"the controller faulted: {controller.fault}")
    return statistics.median(ts), pct(ts, 99)


def pick_place(design):
    h = design.home
    stations = [pin.SE3(h.rotation, h.translation + np.array(x)) for x in ([0.03, 0, 0], [-0.03, 0.02, 0],
                                                                           [0, -0.03, 0.01])]
    return ctl.trajectory.PickAndPlace(h, stations, dwell_time=0.1)


def binding_share(controller, sim, n):
    """Share of n ticks in which the QP ran (a limit bound)."""
    k = 0
    for _ in range(n):
        controller.step(sim)
        k += controller.qp_status is not ctl.qp.TorqueQPStatus.UNCONSTRAINED
        sim.advance()
    return k / n


def estimator_times(design, sim, n):
    est = ctl.StateEstimator(design)
    ts = []
    for _ in range(n):
        t0 = time.perf_counter_ns()
        est.update(sim)
        ts.append((time.perf_counter_ns() - t0) / 1e3)
        sim.advance()
    return statistics.median(ts), pct(ts, 99)


def dkp_times(design, n):
    """The warm DKP on a smooth motion (2.5 cm, up to 0.8 rad/s) sampled at 1 kHz, exact angles: FastDKP
    and the paper's DKPSolver from the previous pose, and FastDKP from the tick's guess (the previous pose
    moved by J^-1 K dtheta, K and J of the previous solve, as controllers.state does)."""
    t = np.arange(n) * 1e-3
    p = design.home.translation + 0.025 * np.column_stack([np.sin(4.0 * t), np.sin(6.2 * t + 1), np.sin(3.4 * t)])
    w = np.column_stack([0.25 * np.sin(2.6 * t), 0.25 * np.sin(4.6 * t + 2), 0.8 * np.sin(2.2 * t)])
    poses = [pin.SE3(pin.exp3(a), b) for a, b in zip(w, p)]
    theta = [u.inverse_kinematics(design, M) for M in poses]
    fast, paper = FastDKP(design), DKPSolver(design)
    out = {}
    for name, solver, from_dtheta in (("FastDKP (6-unknown Newton on SE3), the tick's guess (J^-1 K dtheta)", fast,
                                       True),
                                      ("FastDKP, previous pose as guess", fast, False),
                                      ("DKPSolver (paper's 12 unknowns), previous pose as guess", paper, False)):
        ts, err = [], 0.0
        K, J = u.jacobians_diag(design, poses[1], theta[1])
        for i in range(2, n):
            guess = poses[i - 1]
            if from_dtheta:
                dx = np.linalg.solve(J, K * (theta[i] - theta[i - 1]))
                guess = pin.SE3(pin.exp3(dx[3:]) @ guess.rotation, guess.translation + dx[:3])
            t0 = time.perf_counter_ns()
            M = solver.solve(theta[i], guess)
            ts.append((time.perf_counter_ns() - t0) / 1e3)
            if from_dtheta:
                K, J = solver.k_diagonal().copy(), solver.J.copy()
            err = max(err, float(np.abs(M.homogeneous - poses[i].homogeneous).max()))
        out[name] = (statistics.median(ts), pct(ts, 99), err)
    return out


def dkp_in_tick_times(design, n, moving=False):
    """The warm DKP inside RCC ticks against the simulator (4096-count encoders), at rest or under :func:`push`:
    (median, p99) us of the solves, the share of ticks that solved (the estimator keeps the pose of the same
    counts), the mean us per tick, and the platform's RMS speed (m/s)."""
    rcc = ctl.RCCController(design, target=design.home)
    solve, ts = rcc.estimator.dkp.solve, []

    def timed(theta, guess):
        t0 = time.perf_counter_ns()
        M = solve(theta, guess)
        ts.append((time.perf_counter_ns() - t0) / 1e3)
        return M
    rcc.estimator.dkp.solve = timed
    sim = Simulator(design)
    v2 = 0.0
    for _ in range(n):
        if moving:
            sim.external_wrench = push(sim.time)
        rcc.step(sim)
        sim.advance()
        v2 += float(sim.platform_twist[:3] @ sim.platform_twist[:3])
    return statistics.median(ts), pct(ts, 99), len(ts) / n, sum(ts) / n, math.sqrt(v2 / n)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer ticks, a 1 s paced run (smoke test)")
    args = ap.parse_args()
    n = 600 if args.quick else 5000
    paced = 1.0 if args.quick else 10.0
    d = u.Design.default()
    print(f"# urs6 controller benchmark ({platform.machine()}, {os.cpu_count()} cores, numpy {np.__version__}, "
          f"pin {pin.__version__}; load average {' '.join(f'{x:.2f}' for x in os.getloadavg())})")

    for name, (med, p99, err) in dkp_times(d, n).items():
        print(f"warm DKP, {name}: {med:.1f} us median, {p99:.1f} us p99, max error {err:.1e}")
    for moving in (False, True):
        med, p99, share, per_tick, speed = dkp_in_tick_times(d, n, moving)
        print(f"warm DKP inside the RCC tick ({'in motion, ' if moving else 'at rest, '}{1e3 * speed:.1f} mm/s RMS; "
              f"FastDKP, the tick's guess, 4096-count encoders): solved in {100 * share:.0f} % of the ticks (a count "
              f"changed), {med:.1f} us median {p99:.1f} us p99 a solve, {per_tick:.1f} us a tick on average")
    print("  target: warm DKP <= 25 us median")

    base = estimator_times(d, Simulator(d), n)
    print(f"baseline: state estimate alone (encoders, rates, DKP, K, J, twist): {base[0]:.1f} us median, "
          f"{base[1]:.1f} us p99")
    circle = ctl.trajectory.lead_in(d.home, ctl.trajectory.Circle(centre=d.home, radius=0.025, speed=0.1))
    for solver in ("daqp", "osqp", "proxqp"):
        pos = tick_times(ctl.PositionController(d, circle, solver=solver), Simulator(d), n)
        rcc = tick_times(ctl.RCCController(d, target=d.home, solver=solver), Simulator(d), n)
        moving = tick_times(ctl.RCCController(d, target=d.home, solver=solver), Simulator(d), n, moving=True)
        # the QP binding most ticks: pick-and-place under a 2 N collaborative force limit (the robot lags)
        binding = ctl.PositionController(d, pick_place(d), qp=ctl.TorqueQP(d, solver=solver, force_limit=2.0,
                                                                          time_budget=float("inf")))
        sat = tick_times(binding, Simulator(d), n)
        binding.reset()
        share = binding_share(binding, Simulator(d), n)
        print(f"{solver:6s}: position tick (trajectory, IKP, PID, feedforward, QP) {pos[0]:6.1f} us median "
              f"{pos[1]:6.1f} p99 | RCC tick (DKP, J, gravity, wrench, QP) at rest {rcc[0]:6.1f} median {rcc[1]:6.1f} "
              f"p99, in motion {moving[0]:6.1f} median {moving[1]:6.1f} p99 | position under a 2 N force limit, QP "
              f"run in {100 * share:.0f} % of ticks {sat[0]:6.1f} median {sat[1]:6.1f} p99")
    print("  targets: RCC tick <= 150 us median and <= 500 us p99 (at rest and in motion); position tick <= 200 us "
          "median")

    for label, make in (("RCC", lambda: ctl.RCCController(d, target=d.home, realtime=True)),
                        ("position", lambda: ctl.PositionController(d, circle, realtime=True))):
        sim = Simulator(d)
        log, missed = ctl.run_paced(sim, make(), paced)
        print(f"{label} paced at 1 kHz on absolute deadlines for {paced:g} s with the simulator: {len(log)} ticks, "
              f"{missed} missed deadlines, tick {np.median(log.tick_s) * 1e6:.1f} us median, "
              f"{np.percentile(log.tick_s, 99) * 1e6:.1f} us p99, fault: {log.fault}")


if __name__ == "__main__":
    main()
