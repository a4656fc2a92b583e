"""The simulated camera of the vision-guided scene, feeding the controller's
pose link in lockstep with the simulation: deterministic for a seed.

:class:`SimulatedVision` is the vision side of the paper's two-machine set-up
(sec. 7.3): every ``period_ticks`` control ticks (33: 30.3 Hz) the simulation
*captures* a frame, i.e. sends a frame request (frame number, the simulator's
time, the true marker pose in the camera frame) to the vision worker, which
renders the image (:class:`urs6_pin.vision.render.VirtualCamera`, noise from the
seed), finds the marker (:class:`urs6_pin.vision.marker.MarkerDetector`) and keeps
the result.  ``latency_ticks`` later (66: two camera periods, for the image
transfer and the detection) the simulation *releases* the frame: the worker
sends its packet (:class:`urs6_pin.vision.pose_link.PoseSender`, capture time = the
simulator's time at the capture) and the simulation waits until the datagram
is in the controller's :class:`~urs6_pin.vision.pose_link.PoseReceiver` socket
before it runs the tick.  So the controller sees frame k exactly at tick
``k period + latency``, however long the worker took in wall time: the same
seed gives the same run on any machine and under any load.  The vision
latency is thus a fixed, modelled ``latency_ticks`` of simulated time; the
worker's wall-clock times are measured and reported (``worker_stats``).

Modes (``mode``):

* ``"process"`` (the demo): the worker runs in its own process
  (``multiprocessing``: fork on Linux, spawn elsewhere; :data:`START_METHOD`),
  requests over a ``Pipe``, packets over UDP on
  127.0.0.1 with a fresh key (:func:`urs6_pin.vision.pose_link.generate_key`); the
  worker renders while the simulation runs (two cores: in parallel);
* ``"inprocess"``: the same worker object in this process (fast tests, no
  extra process), the packets through the same UDP link (``link="udp"``) or
  handed over directly (``link="direct"``: :class:`DirectLink`, the same
  checks as the receiver, no socket).

``render=False`` replaces rendering and detection by the true pose (an ideal
camera) for tests of the controller alone.  ``hidden`` (intervals (t0, t1) s
of simulated time): frames captured then show no marker (packets with
``visible`` False: "marker lost"); ``outages``: no frame is captured then
(the vision process silent: packets stop, the receiver's samples go stale).

Use as a context manager (or call :meth:`SimulatedVision.close`): it stops
the worker process (a stop message, ``join`` with a timeout, ``terminate``
if needed) and closes every socket.  A worker whose parent was killed
outright ends by itself within a second (the pipe closes, or its parent
process changes).
"""
from __future__ import annotations

import math
import multiprocessing as mp
import os
import select
import sys
import time
from collections import deque
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from urs6_pin.exceptions import InvalidInput, Urs6Error
from urs6_pin.vision.pose_link import (
    LinkCounters,
    PoseReceiver,
    PoseSender,
    decode_packet,
    encode_packet,
    generate_key,
    screen_sample,
)

__all__ = ["CameraConfig", "SimulatedVision", "DirectLink", "VisionLinkError"]

#: how the vision process starts: fork on Linux (fast; no helper process: the spawn method also starts
#: multiprocessing's resource tracker, which outlives the vision process until Python exits), spawn elsewhere
START_METHOD = "fork" if sys.platform.startswith("linux") else "spawn"
WAIT_TIMEOUT = 30.0          # s of wall time the simulation waits for the worker before it calls it dead
START_TIMEOUT = 120.0        # s for the worker process to start (imports of cv2 and pinocchio, spawn)


class VisionLinkError(Urs6Error):
    """The vision worker died, did not answer, or a packet did not arrive."""


@dataclass(frozen=True)
class CameraConfig:
    """What the vision worker needs (plain data: it crosses to the worker process).

    ``K`` (3, 3) and ``dist`` of the camera (:class:`urs6_pin.vision.camera.Camera`), ``size`` (w, h) px;
    ``marker_id``, ``marker_length`` and ``plate_size`` (m) and ``dictionary`` (OpenCV's name) of the
    marker; ``blur`` (px) and ``noise`` (grey levels) of the renderer; ``seed`` of the renderer's noise
    and background; ``render`` False: the ideal camera (the true pose is the measurement)."""
    K: tuple
    dist: tuple
    size: tuple
    marker_id: int = 0
    marker_length: float = 0.04
    plate_size: float = 0.072
    dictionary: str = "DICT_4X4_50"
    blur: float = 0.8
    noise: float = 3.0
    seed: int = 0
    render: bool = True

    @classmethod
    def of(cls, camera, **kw) -> "CameraConfig":
        """From a :class:`urs6_pin.vision.camera.Camera`."""
        return cls(K=tuple(map(tuple, np.asarray(camera.K).tolist())), dist=tuple(np.asarray(camera.dist).tolist()),
                   size=tuple(camera.size), **kw)


@dataclass
class WorkerStats:
    """Wall-clock times (s) per frame of the vision worker: ``render`` and ``detect`` lists, and counts."""
    render: list = field(default_factory=list)
    detect: list = field(default_factory=list)
    frames: int = 0
    found: int = 0

    def summary(self) -> dict:
        def med(x):
            return float(np.median(x)) if x else math.nan
        return {"frames": self.frames, "found": self.found, "render_median_s": med(self.render),
                "detect_median_s": med(self.detect),
                "detect_p99_s": float(np.percentile(self.detect, 99)) if self.detect else math.nan}


class _Worker:
    """Renders and detects frames; keeps each result until it is released."""

    def __init__(self, cfg: CameraConfig):
        import cv2

        from urs6_pin.vision import Camera, MarkerDetector, VirtualCamera, marker_target
        self.cfg = cfg
        self.camera = Camera(np.array(cfg.K), np.array(cfg.dist), cfg.size)
        if cfg.render:
            dictionary = getattr(cv2.aruco, cfg.dictionary)
            target = marker_target(cfg.marker_id, cfg.marker_length, cfg.plate_size, dictionary)
            self.vcam = VirtualCamera(self.camera, target, seed=cfg.seed)
            self.detector = MarkerDetector(self.camera, cfg.marker_id, cfg.marker_length, dictionary)
        self.results: dict = {}
        self.stats = WorkerStats()

    def process(self, k: int, t: float, T, hidden: bool) -> None:
        """Frame ``k`` captured at ``t`` (s) with the marker at ``T`` (4x4, camera frame; None: not in front)."""
        st = self.stats
        st.frames += 1
        pose, quality = None, math.nan
        if T is not None and not hidden:
            if not self.cfg.render:
                pose = pin.SE3(np.asarray(T, dtype=float))
            else:
                t0 = time.perf_counter()
                try:
                    img = self.vcam.render(np.asarray(T, dtype=float), blur=self.cfg.blur, noise=self.cfg.noise)
                except InvalidInput:              # facing away or behind the camera: nothing to see
                    img = None
                t1 = time.perf_counter()
                if img is not None:
                    pose = self.detector.estimate(img)
                    st.render.append(t1 - t0)
                    st.detect.append(time.perf_counter() - t1)
                    if pose is not None:
                        quality = float(self.detector.last.reprojection_px)
        st.found += pose is not None
        self.results[k] = (t, pose, quality)

    def take(self, k: int):
        """``(capture_time, pose or None, quality)`` of frame ``k``, forgotten."""
        return self.results.pop(k)


def _worker_main(conn, parent_end, address, key: bytes, cfg: CameraConfig) -> None:
    """The vision process: frame requests in from ``conn``, packets out over UDP to ``address``.  It ends
    on a stop message, when the pipe closes, or when its parent dies (checked every second)."""
    import signal
    signal.signal(signal.SIGINT, signal.SIG_IGN)      # Ctrl-C is the parent's to handle; it stops us
    if parent_end is not None:                        # forked: our copy of the parent's end would keep the
        parent_end.close()                            # pipe open after the parent died
    parent = os.getppid()
    try:
        worker = _Worker(cfg)
        with PoseSender(tuple(address), key, start_sequence=1) as tx:
            conn.send(("ready",))
            while True:
                try:
                    while not conn.poll(1.0):
                        if os.getppid() != parent:    # orphaned: the parent was killed
                            return
                    msg = conn.recv()
                except (EOFError, OSError):           # the parent went away
                    return
                if msg[0] == "frame":
                    worker.process(*msg[1:])
                elif msg[0] == "release":
                    t, pose, q = worker.take(msg[1])
                    seq = tx.send(pose, t, cfg.marker_id, visible=pose is not None, quality=q)
                    conn.send(("sent", msg[1], seq))
                elif msg[0] == "stop":
                    conn.send(("stats", worker.stats))
                    return
    except Exception as e:                            # noqa: BLE001 - reported to the parent, which raises
        try:
            conn.send(("error", f"{type(e).__name__}: {e}"))
        except OSError:
            pass


class DirectLink:
    """The controller's end of the link without a socket: packets handed over by :meth:`deliver` (the encoded
    bytes, decoded with :func:`urs6_pin.vision.pose_link.decode_packet`), then the checks of
    :class:`~urs6_pin.vision.pose_link.PoseReceiver` (sequence, stale, from the future) in :meth:`poll`; ``latest``,
    ``fresh``, ``age``, ``counters`` and ``max_age`` as the receiver's."""

    def __init__(self, key: bytes, *, max_age: float = 0.2, max_future: float = 0.01):
        self.key, self.max_age, self.max_future = key, float(max_age), float(max_future)
        self.counters = LinkCounters()
        self.latest = None
        self._last_seq = -1
        self._queue: deque = deque()

    def deliver(self, data: bytes) -> None:
        self._queue.append(bytes(data))

    def poll(self, now: float):
        c, newest = self.counters, None
        while self._queue:
            s = decode_packet(self.key, self._queue.popleft())
            c.received += 1
            if screen_sample(c, s, now, self._last_seq, max_age=self.max_age, max_future=self.max_future):
                self._last_seq = s.sequence
                self.latest = newest = s
        return newest

    def age(self, now: float) -> float:
        return math.inf if self.latest is None else now - self.latest.capture_time

    def fresh(self, now: float) -> bool:
        return self.latest is not None and self.latest.visible and self.age(now) <= self.max_age

    def close(self) -> None:
        self._queue.clear()


class SimulatedVision:
    """The camera of the simulated scene and its link to the controller (module docstring).

    ``camera``: a :class:`CameraConfig`; ``mode`` ``"process"`` or ``"inprocess"``; ``link`` ``"udp"`` or
    ``"direct"`` (in-process only); ``period_ticks``, ``latency_ticks`` (>= 1); ``max_age`` (s) of the
    receiver; ``hidden`` and ``outages``: lists of (t0, t1) s.  ``receiver`` is the controller's end.
    Call :meth:`on_tick` once a tick, before the controller's step, with the tick number, the simulator's
    time and a callable giving the true marker pose in the camera frame (evaluated on capture ticks only)."""

    def __init__(self, camera: CameraConfig, *, mode: str = "process", link: str = "udp", period_ticks: int = 33,
                 latency_ticks: int = 66, max_age: float = 0.2, hidden=(), outages=()):
        if mode not in ("process", "inprocess"):
            raise InvalidInput(f"mode must be 'process' or 'inprocess', got {mode!r}")
        if link not in ("udp", "direct") or (mode == "process" and link != "udp"):
            raise InvalidInput(f"link must be 'udp', or 'direct' with mode='inprocess'; got {link!r} with {mode!r}")
        for name, v in (("period_ticks", period_ticks), ("latency_ticks", latency_ticks)):
            if not (isinstance(v, int) and v >= 1):
                raise InvalidInput(f"{name} must be an integer >= 1, got {v!r}")
        self.camera, self.mode, self.link = camera, mode, link
        self.period_ticks, self.latency_ticks = period_ticks, latency_ticks
        self.hidden, self.outages = [tuple(map(float, h)) for h in hidden], [tuple(map(float, o)) for o in outages]
        self.key = generate_key()
        self._pending: deque = deque()
        self._proc = self._conn = self._worker = self._sender = None
        self.worker_stats: WorkerStats | None = None
        self.frames_captured = 0
        self._direct_seq = 0
        self.receiver = DirectLink(self.key, max_age=max_age) if link == "direct" else \
            PoseReceiver(self.key, max_age=max_age)
        try:
            if mode == "process":
                self._start_process()
            else:
                self._worker = _Worker(camera)
                if link == "udp":
                    self._sender = PoseSender(self.receiver.address, self.key, start_sequence=1)
        except BaseException:
            self.close()
            raise

    # ------------------------------------------------------------ the worker process
    def _start_process(self) -> None:
        ctx = mp.get_context(START_METHOD)
        parent, child = ctx.Pipe()
        self._conn = parent
        forked = START_METHOD == "fork"
        self._proc = ctx.Process(target=_worker_main, args=(child, parent if forked else None, self.receiver.address,
                                                            self.key, self.camera), name="urs6-vision", daemon=True)
        self._proc.start()
        child.close()
        msg = self._recv(START_TIMEOUT, "start")
        if msg[0] != "ready":
            raise VisionLinkError(f"the vision process did not start: {msg!r}")

    def _recv(self, timeout: float, what: str):
        if not self._conn.poll(timeout):
            alive = self._proc is not None and self._proc.is_alive()
            raise VisionLinkError(f"the vision process did not answer ({what}) within {timeout:g} s"
                                  + ("" if alive else f"; it exited with code {self._proc.exitcode}"))
        try:
            msg = self._conn.recv()
        except EOFError:
            raise VisionLinkError(f"the vision process closed the pipe ({what}); exit code "
                                  f"{self._proc.exitcode}") from None
        if msg[0] == "error":
            raise VisionLinkError(f"the vision process failed: {msg[1]}")
        return msg

    @property
    def pid(self) -> int | None:
        """The vision process's id (None in-process)."""
        return None if self._proc is None else self._proc.pid

    # ------------------------------------------------------------ the tick
    @staticmethod
    def _within(t: float, intervals) -> bool:
        return any(t0 <= t < t1 for t0, t1 in intervals)

    def on_tick(self, k: int, t: float, marker_in_camera) -> None:
        """Tick ``k`` at simulator time ``t`` (s): release the frames due now, then capture if due."""
        while self._pending and self._pending[0][0] <= k:
            _, frame = self._pending.popleft()
            self._release(frame)
        if k % self.period_ticks == 0 and not self._within(t, self.outages):
            T = marker_in_camera()
            M = None if T is None else np.asarray(T.homogeneous if isinstance(T, pin.SE3) else T, dtype=float)
            hidden = self._within(t, self.hidden)
            if self._proc is not None:
                self._conn.send(("frame", k, float(t), M, hidden))
            else:
                self._worker.process(k, float(t), M, hidden)
            self._pending.append((k + self.latency_ticks, k))
            self.frames_captured += 1

    def _release(self, frame: int) -> None:
        if self._proc is not None:
            self._conn.send(("release", frame))
            msg = self._recv(WAIT_TIMEOUT, f"frame {frame}")
            if msg[0] != "sent" or msg[1] != frame:
                raise VisionLinkError(f"the vision process answered {msg!r} to the release of frame {frame}")
            sent = msg[2] is not None
        else:
            t, pose, q = self._worker.take(frame)
            if self.link == "direct":
                self._direct_seq += 1
                self.receiver.deliver(encode_packet(self.key, self._direct_seq, t, pose,
                                                    marker_id=self.camera.marker_id, visible=pose is not None,
                                                    quality=q))
                return
            sent = self._sender.send(pose, t, self.camera.marker_id, visible=pose is not None,
                                     quality=q) is not None
        if not sent:
            raise VisionLinkError(f"the packet of frame {frame} was dropped by the OS")
        ready, _, _ = select.select([self.receiver.socket], [], [], WAIT_TIMEOUT)
        if not ready:
            raise VisionLinkError(f"the packet of frame {frame} did not arrive within {WAIT_TIMEOUT:g} s")

    # ------------------------------------------------------------ the end
    def close(self) -> None:
        """Stop the worker (if any) and close the sockets and the pipe; safe to call twice."""
        proc, conn = self._proc, self._conn
        self._proc = self._conn = None
        try:
            if proc is not None:
                try:
                    if proc.is_alive():
                        conn.send(("stop",))
                        if conn.poll(5.0):
                            msg = conn.recv()
                            if msg[0] == "stats":
                                self.worker_stats = msg[1]
                except (OSError, EOFError):
                    pass
                proc.join(5.0)
                if proc.is_alive():
                    proc.terminate()
                    proc.join(2.0)
                if proc.is_alive():
                    proc.kill()
                    proc.join(2.0)
                proc.close()
        finally:
            if conn is not None:
                conn.close()
            if self._worker is not None:
                self.worker_stats = self._worker.stats
                self._worker = None
            if self._sender is not None:
                self._sender.close()
                self._sender = None
            self.receiver.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

