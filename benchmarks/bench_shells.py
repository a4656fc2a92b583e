"""Orientation-sphere benchmark (the shells' check): the capsule clearances
that screen the poses for coal, per pose, against coal itself and against
the (..., 3)-array form of the segment distance they were first written in;
and the run time of ``orientation_sphere_by_shells`` for the shipped design
at the resolution the synthesis report states (``--quick``: coarse shells).

    python benchmarks/bench_shells.py [--quick]

Prints figures to copy to RESULTS.md.
"""
from __future__ import annotations

import argparse
import math
import os
import platform
import time

import numpy as np
import pinocchio as pin

import urs6_pin as u
from urs6_pin.analysis import workspace as ws
from urs6_pin.collision import SelfCollisionChecker
from urs6_pin.collision.clearance import smallest_clearance


def segment_distance_rows(p0, p1, q0, q1):
    """The baseline: segment distance on (..., 3) arrays (Ericson 5.1.9)."""
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a, e = (d1 * d1).sum(-1), (d2 * d2).sum(-1)
    f, c, b = (d2 * r).sum(-1), (d1 * r).sum(-1), (d1 * d2).sum(-1)
    den = a * e - b * b
    safe = den > 1e-14 * np.maximum(a * e, 1e-300)
    s = np.where(safe, np.clip((b * f - c * e) / np.where(safe, den, 1.0), 0, 1), 0.0)
    t = (b * s + f) / np.where(e > 0, e, 1.0)
    s = np.where(t < 0, np.clip(-c / np.where(a > 0, a, 1.0), 0, 1),
                 np.where(t > 1, np.clip((b - c) / np.where(a > 0, a, 1.0), 0, 1), s))
    t = np.clip((b * s + f) / np.where(e > 0, e, 1.0), 0, 1)
    diff = p0 + s[..., None] * d1 - (q0 + t[..., None] * d2)
    return np.sqrt((diff * diff).sum(-1))


def baseline_clearance(d, b, c):
    """The link pairs of urs6_pin.collision.clearance in the (..., 3) form (the bulk of its work)."""
    s = d.shapes
    i, j = np.triu_indices(6, 1)
    oi, oj = np.nonzero(~np.eye(6, dtype=bool))
    a = np.broadcast_to(d.a, b.shape)
    half = 0.5 * s.motor_length * d.u
    m0, m1 = np.broadcast_to(d.a - half, b.shape), np.broadcast_to(d.a + half, b.shape)
    return np.minimum.reduce([
        segment_distance_rows(a[:, i], b[:, i], a[:, j], b[:, j]).min(-1),
        segment_distance_rows(b[:, i], c[:, i], b[:, j], c[:, j]).min(-1),
        segment_distance_rows(a[:, oi], b[:, oi], b[:, oj], c[:, oj]).min(-1),
        segment_distance_rows(a[:, oi], b[:, oi], m0[:, oj], m1[:, oj]).min(-1),
        segment_distance_rows(b[:, :, None], c[:, :, None], m0[:, None, :], m1[:, None, :]).min((-1, -2))])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="coarse shells and fewer poses")
    args = ap.parse_args()
    d = u.Design.default()
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs; design {d.name}")
    rng = np.random.default_rng(0)
    n = 4096 if args.quick else 32768
    R, P = ws.TargetWorkspace(0.05, math.radians(30), math.radians(60)).sample(d, n, rng)
    keep = ws.classify(d, R, P).reachable
    R, P = R[keep], P[keep]
    s = ws.leg_state_batch(d, R, P)
    b = d.a + s.bma
    c = b + s.cmb
    t0 = time.perf_counter()
    for k in range(0, len(P), 1024):
        smallest_clearance(d, b[k:k + 1024], c[k:k + 1024], P[k:k + 1024], R[k:k + 1024])
    t_new = (time.perf_counter() - t0) / len(P)
    t0 = time.perf_counter()
    for k in range(0, len(P), 1024):
        baseline_clearance(d, b[k:k + 1024], c[k:k + 1024])
    t_old = (time.perf_counter() - t0) / len(P)
    chk = SelfCollisionChecker(d)
    m = 300
    chk.check_pose(pin.SE3(R[0], P[0]))      # warm-up: the first call compiles (about 0.5 s once per process)
    t0 = time.perf_counter()
    for r, p in zip(R[:m], P[:m], strict=True):
        chk.check_pose(pin.SE3(r, p))
    t_coal = (time.perf_counter() - t0) / m
    print(f"capsule clearances, every checked pair: {t_new * 1e6:.1f} us a pose (blocks of 1024, one thread)")
    print(f"  baseline, the link pairs alone in the (..., 3) form: {t_old * 1e6:.1f} us a pose "
          f"({t_old / t_new:.1f}x)")
    print(f"  coal, closed loop assembled and every pair: {t_coal * 1e6:.0f} us a pose ({t_coal / t_new:.0f}x)")
    kw = dict(point_spacing=0.02, n_azimuth=6, n_tilt=1, n_torsion=3) if args.quick else {}
    t0 = time.perf_counter()
    o = ws.orientation_sphere_by_shells(d, **kw)
    dt = time.perf_counter() - t0
    print(f"orientation_sphere_by_shells{' (coarse)' if args.quick else ''}: {dt:.1f} s; {o.shells} shells, "
          f"{o.poses} poses, {o.coal_poses} with coal; diameter {200 * o.radius:.1f} cm "
          f"({200 * o.kinematic_radius:.1f} cm without interference)")


if __name__ == "__main__":
    main()
