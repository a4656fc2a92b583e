"""Kinematics benchmark: IKP (batched and single), DKP warm-started from the
previous 1 ms tick against a scipy.optimize.root baseline on the same 12
equations (eq. 13), and the cold-start assembly-mode success rate.

    python benchmarks/bench_kinematics.py [--quick]

Prints medians and ratios measured in this process; copy them to RESULTS.md.
"""
from __future__ import annotations

import argparse
import os
import platform
import statistics
import time

import numpy as np
import pinocchio as pin
from scipy.optimize import root
from tqdm import tqdm

import urs6_pin as u
from urs6_pin.analysis.workspace import VERIFIED_WORKSPACE
from urs6_pin.model import kinematics as kin

from timing import median_us


def scipy_dkp(design, theta, guess: pin.SE3, analytic_jacobian: bool = False) -> pin.SE3:
    """Baseline: scipy.optimize.root (MINPACK hybrd/hybrj, its default method)
    on eq. 13, from the same guess, with MINPACK's finite-difference Jacobian
    (the plain call) or with our analytic 12x12 Jacobian."""
    b = u.proximal_points(design, theta)
    solver = u.DKPSolver(design)

    def fun(s):
        return kin.dkp_residual(design, s, b)

    def jac(s):
        return solver.jacobian(s, b)

    s0 = np.concatenate([guess.translation, guess.rotation.T.ravel()])
    r = root(fun, s0, jac=jac if analytic_jacobian else None, method="hybr", options={"xtol": 1e-13})
    if not r.success:
        raise RuntimeError(r.message)
    return u.DKPSolver.pose_from_unknowns(np.vstack([r.x[3:].reshape(3, 3), r.x[:3]]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer samples (smoke test)")
    args = ap.parse_args()
    n_batch = 100_000 if args.quick else 1_000_000
    n_ticks = 500 if args.quick else 5000
    n_cold = 1000 if args.quick else 10_000
    d = u.Design.default()
    tw = VERIFIED_WORKSPACE
    rng = np.random.default_rng(0)
    print(f"# urs6 kinematics benchmark  ({platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"numpy {np.__version__}, pin {pin.__version__}, OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE')})")

    # batched IKP
    R, p = tw.sample(d, n_batch, rng)
    u.inverse_kinematics_batch(d, R[:1000], p[:1000])
    ts = []
    for _ in range(3):
        t0 = time.perf_counter()
        u.inverse_kinematics_batch(d, R, p)
        ts.append(time.perf_counter() - t0)
    rate = n_batch / min(ts)
    print(f"batched IKP: {rate / 1e6:.2f} M poses/s ({n_batch} poses, best of 3)   target >= 1.0 M/s")

    # single-pose IKP, and numpy-per-leg baseline in the same process
    poses = tw.sample_poses(d, 5000, rng)
    t_ikp = median_us(lambda M: u.inverse_kinematics(d, M), [(M,) for M in poses])
    t_ikp_batch1 = median_us(lambda M: u.inverse_kinematics_batch(d, M.rotation[None], M.translation[None]),
                             [(M,) for M in poses])
    print(f"single-pose IKP: {t_ikp:.1f} us median (batched call with N=1: {t_ikp_batch1:.1f} us, "
          f"ratio {t_ikp_batch1 / t_ikp:.1f}x)   target <= 20 us")

    # DKP warm-started from the previous 1 ms tick along a brisk trajectory
    t = np.arange(n_ticks) * 1e-3
    # inside the verified set: within 4.1 cm of home, tilt <= 20 deg, torsion <= 46 deg; up to 0.2 m/s
    traj_p = d.home.translation + 0.025 * np.column_stack([np.sin(4.0 * t), np.sin(6.2 * t + 1), np.sin(3.4 * t)])
    traj_w = np.column_stack([0.25 * np.sin(2.6 * t), 0.25 * np.sin(4.6 * t + 2), 0.8 * np.sin(2.2 * t)])
    traj = [pin.SE3(d.home.rotation @ pin.exp3(w), pp) for w, pp in zip(traj_w, traj_p)]
    theta = [u.inverse_kinematics(d, M) for M in traj]
    speed = np.linalg.norm(np.diff(traj_p, axis=0), axis=1).max() / 1e-3
    solver = u.DKPSolver(d)
    warm = [(theta[i], traj[i - 1]) for i in range(1, n_ticks)]
    t_dkp = median_us(solver.solve, warm)
    its = []
    for a in warm[:500]:
        solver.solve(*a)
        its.append(solver.iterations)
    n_base = min(len(warm), 1000)
    t_base = median_us(lambda th, g: scipy_dkp(d, th, g), warm[:n_base])
    t_base_j = median_us(lambda th, g: scipy_dkp(d, th, g, True), warm[:n_base])
    err = max(np.abs(solver.solve(*warm[i]).homogeneous - traj[i + 1].homogeneous).max() for i in range(200))
    err_b = max(np.abs(scipy_dkp(d, *warm[i]).homogeneous - traj[i + 1].homogeneous).max() for i in range(200))
    print(f"warm DKP (12-unknown Newton, previous tick as guess, up to {speed:.2f} m/s): {t_dkp:.1f} us median, "
          f"{statistics.mean(its):.2f} iterations on average, max error {err:.1e}   target <= 40 us")
    print(f"baseline scipy.optimize.root(method='hybr') on eq. 13, same guess: {t_base:.1f} us median, max error "
          f"{err_b:.1e}; ratio {t_base / t_dkp:.1f}x   target >= 10x")
    print(f"  (the same given our analytic 12x12 Jacobian: {t_base_j:.1f} us median; ratio {t_base_j / t_dkp:.1f}x)")

    # cold DKP from home: lands in the assembly mode of the pose that produced theta
    R, p = tw.sample(d, n_cold, rng, boundary_fraction=0.2)
    th = u.inverse_kinematics_batch(d, R, p)
    good, ts = 0, []
    for i in tqdm(range(n_cold), desc="cold DKP", leave=False):
        t0 = time.perf_counter_ns()
        try:
            M = u.forward_kinematics(d, th[i])
        except u.NoConvergence:
            continue
        finally:
            ts.append(time.perf_counter_ns() - t0)
        if np.abs(M.translation - p[i]).max() < 1e-9 and np.abs(M.rotation - R[i]).max() < 1e-9:
            good += 1
    print(f"cold DKP from home: {100 * good / n_cold:.2f} % of {n_cold} target-workspace poses (20 % on its "
          f"boundary) in the right assembly mode, {statistics.median(ts) / 1e3:.0f} us median   target >= 99.9 %")


if __name__ == "__main__":
    main()
