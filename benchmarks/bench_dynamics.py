"""Dynamics benchmark: motor-space inverse dynamics (reference and fast
feedforward), gravity torques, one simulator step, one self-collision check,
and MuJoCo's step of the twin model, all in this process.

    python benchmarks/bench_dynamics.py [--quick]
"""
from __future__ import annotations

import argparse
import importlib.util
import math
import os
import statistics
import time

import numpy as np
import pinocchio as pin

import urs6_pin as u
from urs6_pin.analysis.workspace import VERIFIED_WORKSPACE
from urs6_pin.dynamics import MotorDynamics
from urs6_pin.sim import Simulator

from timing import median_us


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    n = 200 if args.quick else 2000
    d = u.Design.default()
    rng = np.random.default_rng(0)
    print(f"# urs6 dynamics benchmark ({os.cpu_count()} cores, numpy {np.__version__}, pin {pin.__version__})")
    poses = VERIFIED_WORKSPACE.sample_poses(d, n, rng)
    states = [(M, np.concatenate([rng.normal(0, 0.1, 3), rng.normal(0, 1, 3)]),
               np.concatenate([rng.normal(0, 1, 3), rng.normal(0, 10, 3)])) for M in poses]
    dyn = MotorDynamics(d)
    t_ref = median_us(dyn.inverse_dynamics, states)
    print(f"inverse dynamics, reference (tree state + rnea + [S^T Jc^T] solve): {t_ref:.1f} us median")
    if importlib.util.find_spec("urs6_pin.dynamics.feedforward"):
        from urs6_pin.dynamics.feedforward import Feedforward
        ff = Feedforward(d)
        t_ff = median_us(ff.torques, states)
        print(f"inverse dynamics, Feedforward.torques: {t_ff:.1f} us median ({t_ref / t_ff:.1f}x faster)   "
              "target <= 60 us")
    qs = [(dyn.clm.q_from_pose(M),) for M in poses]
    print(f"gravity torques g(theta): {median_us(dyn.gravity_torques, qs):.1f} us median")
    t_mq = median_us(dyn.mass_matrix, qs)
    t_mref = median_us(lambda M: dyn.mass_matrix(dyn.clm.q_from_pose(M)), [(M,) for M in poses])
    print(f"mass matrix M(theta), reference MotorDynamics.mass_matrix: {t_mq:.1f} us median from q, "
          f"{t_mref:.1f} us from the pose (with clm.q_from_pose)")
    if importlib.util.find_spec("urs6_pin.dynamics.feedforward"):
        t_m = median_us(ff.mass_matrix, [(M,) for M in poses])
        print(f"mass matrix M(theta), Feedforward.mass_matrix from the pose: {t_m:.1f} us median "
              f"({t_mref / t_m:.1f}x faster than the reference from the pose)")

    steps = 1000 if args.quick else 5000

    def step_us(sim):
        ts = []
        for _ in range(steps):
            # a joint PD around a slow motion keeps the robot in its workspace (not timed)
            ref = 0.05 * np.sin(2 * np.pi * 0.5 * sim.time + np.arange(6))
            tau = 20.0 * (ref - sim.theta) - 0.5 * sim.theta_dot + dyn.gravity_torques(sim.q)
            sim.command_currents(tau / kt)
            a = time.perf_counter_ns()
            sim.advance()
            ts.append(time.perf_counter_ns() - a)
        return statistics.median(ts) / 1e3

    kt = d.motor.torque_constant
    t_step = step_us(Simulator(d, dt=1e-3))
    print(f"simulator step (1 ms, constraintDynamics + drives + friction + end stops + closure guard): "
          f"{t_step:.1f} us median, i.e. {1e3 / t_step:.1f}x faster than real time at 1 kHz   target >= 5x")
    t_bare = step_us(Simulator(d, dt=1e-3, stops=False, closure_tolerance=math.inf))
    print(f"  the same without the end stops and the closure guard (the simulator before they existed): "
          f"{t_bare:.1f} us median")

    if importlib.util.find_spec("urs6_pin.collision"):
        from urs6_pin.collision import SelfCollisionChecker
        chk = SelfCollisionChecker(d)
        n_pairs = len(chk.pairs)
        t_chk = median_us(chk.check, qs)
        print(f"self-collision check (all {n_pairs} pairs, distances): {t_chk:.1f} us median, "
              f"{t_chk / n_pairs:.3f} us a pair")
        old = SelfCollisionChecker(d, exclude=("marker_bracket", "marker_plate"))   # the checks before the marker
        print(f"  the same without the marker's {n_pairs - len(old.pairs)} pairs ({len(old.pairs)} pairs): "
              f"{median_us(old.check, qs):.1f} us median")

    if importlib.util.find_spec("mujoco") and importlib.util.find_spec("urs6_pin.description.mjcf"):
        import mujoco

        from urs6_pin.description.mjcf import mjcf_string
        mj = mujoco.MjModel.from_xml_string(mjcf_string(d))
        md = mujoco.MjData(mj)
        mj.opt.timestep = 1e-3
        mujoco.mj_forward(mj, md)
        tsm = []
        for _ in range(steps):
            a = time.perf_counter_ns()
            mujoco.mj_step(mj, md)
            tsm.append(time.perf_counter_ns() - a)
        t_mj = statistics.median(tsm) / 1e3
        print(f"MuJoCo mj_step of the twin (1 ms): {t_mj:.1f} us median; our step / MuJoCo's = "
              f"{t_step / t_mj:.1f}   target <= 10")


if __name__ == "__main__":
    main()
