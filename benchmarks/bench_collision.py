"""Collision benchmark: one self-collision check (the signed distance of every
checked pair, ``SelfCollisionChecker.check``) and one peg-block contact query
(``PegContactModel.contacts``), over random target-workspace configurations.

    python benchmarks/bench_collision.py [--quick]

Prints medians (microseconds per call) measured in this process, one call
timed at a time; copy them to RESULTS.md.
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

import urs6_pin as u
from urs6_pin.analysis.geometry import SymmetricGeometry, symmetric_legs
from urs6_pin.analysis.workspace import VERIFIED_WORKSPACE
from urs6_pin.collision import SelfCollisionChecker
from urs6_pin.dynamics.closed_loop import ClosedLoopModel
from urs6_pin.sim.contact import HoleBlock, PegContactModel


def median_us(fn, args_list, repeat=3):
    ts = []
    for _ in range(repeat):
        for a in args_list:
            t0 = time.perf_counter_ns()
            fn(a)
            ts.append(time.perf_counter_ns() - t0)
    return statistics.median(ts) / 1e3, np.percentile(ts, 90) / 1e3


def peg_poses(design, block, n, rng, insertion: bool):
    """Platform poses of the peg around the block (``block`` frame K).

    search: the tip anywhere within 12 mm of the hole axis, from 1 mm above to
    1 mm below the top face, tilted by up to ~5 deg (a spiral search).
    insertion: the tip within 0.3 mm of the axis, from the top face to 15 mm
    down, tilted by up to ~2 deg."""
    if insertion:
        tips = np.column_stack([rng.uniform(-3e-4, 3e-4, (n, 2)), rng.uniform(-0.015, 0.0, n)])
        tilt = 0.02
    else:
        tips = np.column_stack([rng.uniform(-0.012, 0.012, (n, 2)), rng.uniform(-0.001, 0.001, n)])
        tilt = 0.05
    poses = []
    for tip in tips:
        R = block.pose.rotation @ pin.exp3(rng.uniform(-tilt, tilt, 3)) @ pin.rpy.rpyToMatrix(math.pi, 0, 0)
        poses.append(pin.SE3(R, block.pose.act(tip) - design.shapes.tool_length * R[:, 2]))
    return poses


def clear_design(design):
    """The three-fold symmetric design of tests/test_collision.py whose legs do
    not cross (the default design's do, so every check of it collides)."""
    g = SymmetricGeometry(base_radius=0.18, base_half_angle=math.radians(20), crank_length=0.1, crank_angle=-1.0,
                          platform_radius=0.05, platform_half_angle=math.radians(40), home_height=0.3)
    a, uu, b0, c, home = symmetric_legs(g)
    return design.replace(a=a, u=uu, b0=b0, h=np.linalg.norm(c + home - b0, axis=1), c_platform=c,
                          home=pin.SE3(np.eye(3), home), working_mode=np.zeros(6, dtype=int))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer samples (smoke test)")
    args = ap.parse_args()
    n = 300 if args.quick else 3000
    rng = np.random.default_rng(0)
    d = u.Design.default()
    print(f"python {platform.python_version()}, pinocchio {pin.__version__}, "
          f"OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', '<unset>')}")

    cl = ClosedLoopModel(d)
    checker = SelfCollisionChecker(d, cl.model)
    qs = [cl.q_from_pose(p) for p in VERIFIED_WORKSPACE.sample_poses(d, n, rng)]
    med, p90 = median_us(checker.check, qs)
    reports = [checker.check(q) for q in qs]
    print(f"self-collision check, {len(checker.pairs)} pairs: median {med:.1f} us (p90 {p90:.1f}) over {len(qs)} "
          f"target-workspace poses; {sum(r.collides for r in reports)} of {len(qs)} collide (default design)")
    med, _ = median_us(lambda pose: checker.check(cl.q_from_pose(pose)), VERIFIED_WORKSPACE.sample_poses(d, n // 3, rng))
    print(f"  with q built from the pose (ClosedLoopModel.q_from_pose + check): median {med:.1f} us")

    med, _ = median_us(checker.collides, qs)
    print(f"  yes/no only (SelfCollisionChecker.collides, stops at the first collision): median {med:.1f} us")
    clear = clear_design(d)
    ccl, cchk = ClosedLoopModel(clear), SelfCollisionChecker(clear)
    cqs = []
    for p in VERIFIED_WORKSPACE.sample_poses(clear, n, rng):
        try:
            cqs.append(ccl.q_from_pose(p))
        except u.UnreachablePose:
            continue
    med, p90 = median_us(cchk.check, cqs)
    med2, _ = median_us(cchk.collides, cqs)
    print(f"a design with uncrossed legs (tests' clear_design), {len(cqs)} reachable poses, "
          f"{sum(cchk.collides(q) for q in cqs)} colliding: check median {med:.1f} us (p90 {p90:.1f}), "
          f"collides median {med2:.1f} us")

    block = HoleBlock(pin.SE3(pin.rpy.rpyToMatrix(0.3, -0.2, 0.5), np.array([0.01, 0.02, 0.5])))
    model = PegContactModel(d, block)
    for label, insertion in (("search", False), ("insertion", True)):
        poses = peg_poses(d, block, n, rng, insertion)
        counts = [len(model.contacts(p)) for p in poses]
        touching = [p for p, c in zip(poses, counts) if c]
        free = [p for p, c in zip(poses, counts) if not c]
        for sub, ps in (("all", poses), ("in contact", touching), ("no contact", free)):
            if ps:
                med, p90 = median_us(model.contacts, ps)
                print(f"PegContactModel.contacts, {label}, {sub} ({len(ps)} poses): "
                      f"median {med:.1f} us (p90 {p90:.1f})")
        print(f"  contacts per touching pose ({label}): "
              f"median {statistics.median([c for c in counts if c]) if touching else 0}, max {max(counts)}")


if __name__ == "__main__":
    main()
