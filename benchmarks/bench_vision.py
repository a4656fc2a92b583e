"""Vision benchmark (issue items 1 and 5): marker pose accuracy, IPPE flips and detect + pose time.

    python benchmarks/bench_vision.py [--quick] [--poses N] [--walks W --frames F]

Images come from ``VirtualCamera`` (default 640x480 webcam, f = 800 px, mild barrel distortion): a 40 mm
marker (72 mm plate) at 0.55 m, facing the camera within 30 deg, blur 0.8 px, noise 3 grey levels.
First detection: ``reset()`` before each of N random poses.  Tracking: W random walks of F frames (steps of
1 mm and 0.7 deg std per axis), reset at the start of each walk; the first frame of a walk is left out of
the tracking figures.  A flip is a rotation error above 5 deg.  The baseline, run in the same process on
the same images, is plain OpenCV: ``ArucoDetector`` with default parameters on the whole image and
``solvePnP(SOLVEPNP_IPPE_SQUARE)`` on its four corners.

Runs on one core (``sched_setaffinity`` to CPU 0, ``cv2.setNumThreads(1)``); other work on the machine makes
the times indicative.  Prints a markdown table to copy to RESULTS.md.
"""
from __future__ import annotations

import argparse
import math
import os
import platform
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import pinocchio as pin

from urs6_pin.vision import REFINEMENTS, Camera, MarkerDetector, VirtualCamera, facing_angle

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))     # the pose samplers the tests use
from facing_poses import facing_random_walk, sample_facing_poses  # noqa: E402

L = 0.04
OBJ = np.array([[-L / 2, L / 2, 0], [L / 2, L / 2, 0], [L / 2, -L / 2, 0], [-L / 2, -L / 2, 0]])


class Baseline:
    """Plain OpenCV: default ArucoDetector on the whole frame, solvePnP IPPE_SQUARE on the 4 corners."""

    def __init__(self, cam: Camera):
        self.cam = cam
        self.det = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50))

    def reset(self):
        pass

    def estimate(self, img):
        corners, ids, _ = self.det.detectMarkers(img)
        if ids is None or 0 not in ids.ravel():
            return None
        c = corners[list(ids.ravel()).index(0)].reshape(4, 2)
        ok, rv, tv = cv2.solvePnP(OBJ, c, self.cam.K, self.cam.dist, flags=cv2.SOLVEPNP_IPPE_SQUARE)
        return pin.SE3(cv2.Rodrigues(rv)[0], tv.ravel()) if ok else None


def errors(E, T):
    return (1e3 * np.linalg.norm(E.translation - T.translation),
            math.degrees(np.linalg.norm(pin.log3(E.rotation.T @ T.rotation))))


def run(det, frames, reset_each: bool):
    """frames: list of walks, each a list of (pose, image).  Returns errors (n, 2) (mm, deg; NaN without a
    pose), times (n,) in ms and the number of frames without a pose; with reset_each False the first frame of
    each walk is left out."""
    err, ts, missing = [], [], 0
    for walk in frames:
        det.reset()
        for k, (T, img) in enumerate(walk):
            if reset_each:
                det.reset()
            t0 = time.perf_counter()
            E = det.estimate(img)
            dt = 1e3 * (time.perf_counter() - t0)
            if not reset_each and k == 0:
                continue
            ts.append(dt)
            if E is None:
                missing += 1
                err.append((math.nan, math.nan))
            else:
                err.append(errors(E, T))
    return np.array(err).reshape(-1, 2), np.array(ts), missing


def summary(err, ts, missing):
    ok = np.isfinite(err[:, 0])
    pe, re = err[ok, 0], err[ok, 1]
    return (f"{np.median(pe):.3f} / {np.percentile(pe, 95):.3f} | {np.median(re):.3f} / {np.percentile(re, 95):.3f} | "
            f"{int(np.sum(re > 5))} | {missing} | {np.median(ts):.2f} / {np.percentile(ts, 99):.2f}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="40 poses, 2 walks of 20 frames, fewer settings")
    ap.add_argument("--poses", type=int, default=240)
    ap.add_argument("--walks", type=int, default=6)
    ap.add_argument("--frames", type=int, default=41)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    if args.quick:
        args.poses, args.walks, args.frames = 40, 2, 21
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {0})
    cv2.setNumThreads(1)
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, pinned to CPU 0, "
          f"cv2.setNumThreads(1); OpenCV {cv2.__version__}; OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE')}; "
          f"load average {os.getloadavg()[0]:.1f}")
    cam = Camera.default_webcam()
    vc = VirtualCamera(cam, seed=args.seed)
    rng = np.random.default_rng(args.seed)
    poses = sample_facing_poses(rng, args.poses)
    walks = [facing_random_walk(rng, args.frames) for _ in range(args.walks)]
    vc.render(poses[0])
    t0 = time.perf_counter()
    first = [[(T, vc.render(T, blur=0.8, noise=3.0))] for T in poses]
    t_render = (time.perf_counter() - t0) / len(poses)
    track = [[(T, vc.render(T, blur=0.8, noise=3.0)) for T in w] for w in walks]
    n_track = sum(len(w) - 1 for w in track)
    print(f"{len(poses)} first-detection poses, {len(walks)} walks = {n_track} tracked frames; "
          f"render {1e3 * t_render:.1f} ms/frame")

    settings = [("baseline: OpenCV defaults, whole frame, solvePnP IPPE_SQUARE on 4 corners", Baseline(cam))]
    refs = ("edges", "subpix", "apriltag_fixed") if args.quick else REFINEMENTS
    for ref in refs:
        for inner in (True, False):
            settings.append((f"{ref}, {'inner points' if inner else '4 corners'}",
                             MarkerDetector(cam, refinement=ref, inner_points=inner)))
    for ref in ("edges", "apriltag_fixed"):
        settings.append((f"{ref}, {'inner points' if ref == 'edges' else '4 corners'}, whole frame while tracking",
                         MarkerDetector(cam, refinement=ref, inner_points=ref == "edges", window=False)))

    head = ("| setting | mode | position median / p95 (mm) | rotation median / p95 (deg) | flips > 5 deg | no pose "
            "| detect + pose median / p99 (ms) |\n|---|---|---|---|---|---|---|")
    rows = []
    for name, det in settings:
        whole_only = "whole frame while tracking" in name
        if not whole_only:
            e, t, m = run(det, first, reset_each=True)
            rows.append(f"| {name} | first detection | {summary(e, t, m)} |")
            print(rows[-1], flush=True)
        e, t, m = run(det, track, reset_each=False)
        rows.append(f"| {name} | tracking | {summary(e, t, m)} |")
        print(rows[-1], flush=True)
    print()
    print(head)
    print("\n".join(rows))

    # the default detector's rotation error against the facing angle (first detection)
    det = MarkerDetector(cam)
    ang = np.degrees([facing_angle(T) for T in poses])
    e, _, _ = run(det, first, reset_each=True)
    print("\n| facing angle (deg) | poses | rotation median / p95 (deg) | position median (mm) |\n|---|---|---|---|")
    for lo, hi in ((0, 5), (5, 10), (10, 20), (20, 30)):
        sel = (ang >= lo) & (ang < hi) & np.isfinite(e[:, 1])
        if sel.any():
            r = e[sel, 1]
            print(f"| {lo}-{hi} | {sel.sum()} | {np.median(r):.3f} / {np.percentile(r, 95):.3f} | "
                  f"{np.median(e[sel, 0]):.3f} |")
    print(f"\ndefault detector stats over the first detections: {det.stats}; load average now "
          f"{os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
