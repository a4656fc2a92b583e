"""Vision-guided control in real time: detect + pose per frame, packet-to-command latency through the UDP
link, and the vision-guided controller's tick against the position controller's (all in this process but the
sender).

    python benchmarks/bench_vision_link.py [--quick] [--frames N] [--packets N]

1. Detect + pose: ``MarkerDetector.estimate`` on frames rendered by ``VirtualCamera`` for the demo's scene
   (the marker near its target, the image centre at 0.55 m, 15 deg off its normal; a random walk of 1 mm and
   0.7 deg steps), tracking and first detection (``reset()`` before each), against plain OpenCV in the same
   process (``ArucoDetector.detectMarkers`` on the whole frame + ``solvePnP(SOLVEPNP_IPPE_SQUARE)`` on its
   corners).  ``benchmarks/bench_vision.py`` has every refinement and the accuracy.
2. Packet-to-command latency: a sender in its own process (forked) sends a packet at 30 Hz with
   ``PoseSender.send`` over UDP on 127.0.0.1, its capture time the moment just before ``send`` on
   ``time.monotonic`` (shared by the two processes); the ``VisionGuidedController`` runs ticks paced at
   1 kHz on absolute deadlines, on a robot that stands still at home (encoders fixed: the tick's cost without
   the simulator's); the latency of a packet is from ``send`` to the end of the tick that used it (its
   command), split into the wait for that tick to start and the tick itself.
3. Tick: the same controller's tick time (median, p99) against ``PositionController``'s on the same robot
   in the same process (the baseline: the vision tick adds the poll, the history, the target and ruckig).
"""
from __future__ import annotations

import argparse
import math
import multiprocessing as mp
import os
import platform
import statistics
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import pinocchio as pin

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import urs6_pin as u  # noqa: E402
from controllers import PositionController, VisionGuidedController  # noqa: E402
from controllers import trajectory as tr  # noqa: E402
from controllers.scenarios.vision_scene import default_scene  # noqa: E402
from urs6_pin.robot import Robot  # noqa: E402
from urs6_pin.vision import MarkerDetector, VirtualCamera, marker_target  # noqa: E402
from urs6_pin.vision.pose_link import PoseReceiver, PoseSender, generate_key  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))     # the pose samplers the tests use
from facing_poses import facing_random_walk  # noqa: E402


class StillRobot(Robot):
    """A robot standing at home: encoders fixed at zero, currents accepted and dropped; ``time`` is
    ``time.monotonic() - t0`` (s), the clock the packets carry."""

    def __init__(self, design, t0: float):
        self.dt, self.counts_per_turn, self.t0 = 1e-3, design.motor.encoder_counts, t0
        self._counts = np.zeros(6, dtype=np.int64)

    @property
    def time(self) -> float:
        return time.monotonic() - self.t0

    def read_encoders(self):
        return self._counts

    def command_currents(self, currents) -> None:
        pass

    def advance(self, dt=None) -> None:
        pass

    @property
    def saturated(self):
        return np.zeros(6, dtype=bool)


def pct(x, q):
    return float(np.percentile(np.asarray(x), q))


def bench_detection(scene, n: int, rng):
    cam, mk = scene.camera, scene.design.marker
    dictionary = getattr(cv2.aruco, mk.dictionary)
    vcam = VirtualCamera(cam, marker_target(mk.marker_id, mk.marker_length, mk.plate_size, dictionary), seed=1)
    walk = facing_random_walk(rng, n, start=scene.marker_target, distance=0.55, max_angle_deg=30.0,
                              lateral=(0.03, 0.03), depth_range=0.02)
    frames = [vcam.render(T, blur=0.8, noise=3.0) for T in walk]
    det = MarkerDetector(cam, mk.marker_id, mk.marker_length, dictionary)
    cv = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(dictionary))
    L = mk.marker_length
    obj = np.array([[-L / 2, L / 2, 0], [L / 2, L / 2, 0], [L / 2, -L / 2, 0], [-L / 2, -L / 2, 0]])
    rows = {"tracking": [], "first detection": [], "baseline: OpenCV detectMarkers + solvePnP": []}
    errors = []
    for img, T in zip(frames, walk):
        t0 = time.perf_counter()
        pose = det.estimate(img)
        rows["tracking"].append(time.perf_counter() - t0)
        if pose is not None:
            errors.append(np.linalg.norm(pose.translation - T.translation))
    for img in frames:
        det.reset()
        t0 = time.perf_counter()
        det.estimate(img)
        rows["first detection"].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        corners, ids, _ = cv.detectMarkers(img)
        if ids is not None:
            cv2.solvePnP(obj, corners[0].reshape(4, 2), cam.K, cam.dist, flags=cv2.SOLVEPNP_IPPE_SQUARE)
        rows["baseline: OpenCV detectMarkers + solvePnP"].append(time.perf_counter() - t0)
    rows["tracking"] = rows["tracking"][1:]                        # the first frame of the walk is a detection
    return rows, errors


def _sender(address, key, t0: float, pose_h, n: int, period: float, ready) -> None:
    pose = pin.SE3(pose_h)
    with PoseSender(tuple(address), key, start_sequence=1) as tx:
        ready.set()
        start = time.monotonic()
        for i in range(n):
            deadline = start + i * period
            now = time.monotonic()
            if deadline > now:
                time.sleep(deadline - now)
            tx.send(pose, time.monotonic() - t0)


def paced_ticks(ctl, robot, n_ticks: int, on_tick=None):
    """``n_ticks`` ticks on absolute 1 kHz deadlines; returns (tick times s, missed deadlines)."""
    dt = robot.dt
    ticks, missed = [], 0
    start = time.monotonic()
    for k in range(n_ticks):
        deadline = start + k * dt
        now = time.monotonic()
        if now < deadline:
            time.sleep(deadline - now)
        elif now > deadline + dt:
            missed += 1
        ctl.step(robot)
        ticks.append(ctl.tick_s)
        if on_tick is not None:
            on_tick()
    return ticks, missed


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="20 frames, 1 s of packets (a few seconds)")
    ap.add_argument("--frames", type=int, default=200, help="rendered frames for detect + pose (default 200)")
    ap.add_argument("--packets", type=int, default=900, help="packets for the latency, 30 Hz (default 900)")
    args = ap.parse_args()
    n_frames, n_packets = (20, 30) if args.quick else (args.frames, args.packets)
    d = u.Design.default()
    scene = default_scene(d, block=False)
    print(f"# urs6 vision link benchmark ({platform.machine()}, {os.cpu_count()} cores, Python "
          f"{platform.python_version()}, OpenCV {cv2.__version__}); load average "
          f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}")

    rows, errors = bench_detection(scene, n_frames, np.random.default_rng(0))
    print(f"detect + pose per frame ({n_frames} rendered frames, marker at ~0.55 m; position error median "
          f"{1e3 * statistics.median(errors):.3f} mm while tracking):")
    for name, ts in rows.items():
        print(f"  {name:44s} median {1e3 * statistics.median(ts):6.2f} ms  p99 {1e3 * pct(ts, 99):6.2f} ms")

    # ---- latency through the UDP link, the vision controller at 1 kHz
    key = generate_key()
    t0 = time.monotonic()
    robot = StillRobot(d, t0)
    target = scene.marker_target
    T_C_M = target                 # the marker seen at its target with the platform at home: the target is home
    with PoseReceiver(key, max_age=0.2) as rx:
        ctl = VisionGuidedController(d, rx, target, marker_pose=scene.marker_pose)
        ctx = mp.get_context("fork" if sys.platform.startswith("linux") else "spawn")
        ready = ctx.Event()
        period = 1.0 / 30.0
        proc = ctx.Process(target=_sender, args=(rx.address, key, t0, T_C_M.homogeneous, n_packets, period, ready),
                           daemon=True)
        latencies, waits, used = [], [], [0]
        try:
            warm = int(0.5 / robot.dt)
            paced_ticks(ctl, robot, warm)                                # settle the caches before timing
            proc.start()
            ready.wait(10.0)

            def on_tick():
                if ctl.packets_used > used[0]:
                    used[0] = ctl.packets_used
                    end = robot.time
                    latencies.append(end - ctl.target_capture_time)
                    waits.append(end - ctl.tick_s - ctl.target_capture_time)

            n_ticks = int(math.ceil((n_packets * period + 0.3) / robot.dt))
            ticks, missed = paced_ticks(ctl, robot, n_ticks, on_tick)
        finally:
            proc.join(5.0)
            if proc.is_alive():
                proc.terminate()
                proc.join(2.0)
        counters = rx.counters
    print(f"packet-to-command latency through UDP on 127.0.0.1 ({len(latencies)} of {n_packets} packets used, "
          f"30 Hz, controller paced at 1 kHz, {missed} of {n_ticks} deadlines missed; receiver: "
          f"{counters.accepted} accepted, {counters.stale} stale):")
    print(f"  send -> end of the tick that used it      median {1e3 * statistics.median(latencies):6.3f} ms  "
          f"p99 {1e3 * pct(latencies, 99):6.3f} ms")
    print(f"  send -> start of that tick (the wait)     median {1e3 * statistics.median(waits):6.3f} ms  "
          f"p99 {1e3 * pct(waits, 99):6.3f} ms")
    base = PositionController(d, tr.Dwell(d.home, math.inf))
    base_ticks, base_missed = paced_ticks(base, robot, len(ticks))
    print(f"controller tick ({len(ticks)} paced ticks each, same robot, same process):")
    print(f"  VisionGuidedController (poll + target + ruckig + position law)  median "
          f"{1e6 * statistics.median(ticks):6.1f} us  p99 {1e6 * pct(ticks, 99):7.1f} us")
    print(f"  baseline: PositionController on a Dwell                           median "
          f"{1e6 * statistics.median(base_ticks):6.1f} us  p99 {1e6 * pct(base_ticks, 99):7.1f} us")
    print(f"  ratio of medians {statistics.median(ticks) / statistics.median(base_ticks):.2f}x; "
          f"deadlines missed {missed} and {base_missed}")


if __name__ == "__main__":
    main()
