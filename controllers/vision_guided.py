"""Vision-guided control (paper sec. 7.3, eqs. 47-50, fig. 12-13): a fixed
camera measures the marker on the platform; the robot brings the marker to a
target pose given in the camera frame, whatever the (moving) base does.

The frame algebra (eqs. 47-50) is :mod:`urs6_pin.vision.frames` (re-exported here):
the camera in the base frame from the DKP pose at the capture time, the marker
on the platform and the measured marker (``T_B_C = T_B_P T_P_M T_C_M^-1``,
:func:`camera_in_base`), and the platform pose that puts the marker at its
target pose in the camera frame (``T_B_P* = T_B_C T_C_M* T_P_M^-1``,
:func:`target_platform_pose`).  Here (decision, as the paper) **the
platform keeps the home orientation** ``R_h``: the target position of P is
the one that puts the marker's origin on its target point,
``p* = T_B_C t_C_M* - R_h t_P_M`` (:func:`target_platform_position`), so the
marker reaches the image point and depth it should (the paper's test: the
image centre at 0.55 m), and its orientation in the image is whatever the base
rotation makes it.  Why not follow the target orientation: the paper does not
(a constant orientation keeps the workspace a sphere); the marker's rotation is
the noisiest part of the measurement (0.07 deg median, 0.2-0.5 deg p95 near
face-on views, benchmarks/RESULTS.md), which a 6 cm lever (marker to P) would
turn into ~0.5 mm of position noise; and a round peg needs only its axis
aligned, which the passive arm's rotation about the tool axis keeps.  The full
pose is :func:`target_platform_pose`, for a caller who wants it.

Vision is not synchronised with control (paper: two machines): a packet
arrives one to a few camera periods after its image was taken, and the robot
moved in between.  The controller keeps the DKP pose of every tick for
``history`` s (:class:`PoseHistory`) and uses the one at the packet's capture
time (interpolated between ticks), so that ``T_B_C`` is consistent: with a
still base the target is then independent of the robot's own motion (no
delayed feedback through the robot).  What cannot be corrected is the base's
own motion during the latency: the target lags the base by the vision latency.

Time base: the controller works in robot time (``robot.time``); a packet's
capture time must be on the same clock.  On hardware that means the vision
machine's clock synchronised to the controller's (NTP/PTP, docs in the
README); in the simulated scene (:mod:`urs6_pin.sim.vision_process`) the
simulator's time is sent to the vision process with each frame request and
comes back as the packet's capture time.

Each tick (:meth:`VisionGuidedController.control`): record the DKP pose,
poll the receiver (non-blocking), turn a new visible sample into a target,
clamp its position into the sphere of ``sphere_radius`` (0.05 m: the paper's
10 cm diameter) around home (flag ``clamped``: the paper's "pushed too far,
the sphere stops the robot short"), hand it to the online trajectory
generator (:class:`OnlineTrajectory`, ruckig, jerk-limited, 1 ms), and track
the generator's pose, twist and acceleration with the law of
:class:`~controllers.position.PositionController` (IKP, joint PID, dynamic
feedforward).  No target to track (not engaged, marker lost: a packet with
``visible`` False, the last packet older than the receiver's ``max_age``, or
none yet) -> **hold**: the generator stops smoothly under its limits
(ruckig's velocity interface to zero velocity) and stays where it stopped.
"""
from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
from ruckig import ControlInterface, InputParameter, OutputParameter, Result, Ruckig, Synchronization

from controllers.position import PositionController
from controllers.state import TickState
from urs6_pin.exceptions import InvalidInput, Urs6Error
from urs6_pin.inputs import PoseField, as_float_array, finite_number
from urs6_pin.model.design import Design
from urs6_pin.vision.frames import camera_in_base, marker_on_platform, target_platform_pose, target_platform_position

__all__ = ["marker_on_platform", "camera_in_base", "target_platform_pose",
           "target_platform_position", "clamp_to_sphere", "PoseHistory", "OnlineTrajectory",
           "VisionGuidedController", "SPHERE_RADIUS"]

SPHERE_RADIUS = 0.05          # m: the paper's 10 cm diameter sphere around home
_ISOTROPIC = np.full(3, 1.0 / math.sqrt(3.0))


def clamp_to_sphere(p, centre, radius: float):
    """``(q, clamped)``: ``p`` (3,) if within ``radius`` of ``centre`` (3,), else the point of the sphere on
    the way from the centre to it; ``clamped`` says which."""
    d = np.asarray(p, dtype=float) - centre
    n = math.sqrt(float(d @ d))
    if n <= radius:
        return np.array(p, dtype=float), False
    return centre + d * (radius / n), True


class PoseHistory:
    """The DKP poses of the last ``capacity`` ticks (a ring of preallocated arrays), by robot time.

    :meth:`at` gives the pose at a time between two recorded ticks (translation linear, rotation on the
    geodesic), or None when the time lies outside what is recorded (older than the oldest, or later than the
    newest by more than ``tolerance`` s)."""

    def __init__(self, capacity: int, tolerance: float = 1e-6):
        if not (isinstance(capacity, int) and capacity >= 2):
            raise InvalidInput(f"PoseHistory capacity must be an integer >= 2, got {capacity!r}")
        self.capacity, self.tolerance = capacity, float(tolerance)
        self._t = np.full(capacity, -math.inf)
        self._p = np.zeros((capacity, 3))
        self._R = np.zeros((capacity, 3, 3))
        self.clear()

    def clear(self) -> None:
        self._t[:] = -math.inf
        self._n = 0
        self._k = -1

    def append(self, t: float, pose: pin.SE3) -> None:
        """Record the pose of the tick at time ``t`` (s); times must increase."""
        k = (self._k + 1) % self.capacity
        self._t[k] = t
        self._p[k] = pose.translation
        self._R[k] = pose.rotation
        self._k = k
        self._n = min(self._n + 1, self.capacity)

    def at(self, t: float) -> pin.SE3 | None:
        """The pose at time ``t`` (s), or None if ``t`` is not covered (see the class docstring)."""
        if self._n == 0:
            return None
        k = self._k
        t_new = self._t[k]
        if t > t_new + self.tolerance:
            return None
        if t >= t_new:
            return pin.SE3(self._R[k].copy(), self._p[k].copy())
        # walk back from the newest: packets are a few camera periods old, so this is a short walk
        for j in range(1, self._n):
            i = (k - j) % self.capacity
            ti = self._t[i]
            if ti <= t:
                if t - ti <= self.tolerance:
                    return pin.SE3(self._R[i].copy(), self._p[i].copy())
                i1 = (i + 1) % self.capacity
                a = (t - ti) / (self._t[i1] - ti)
                R0 = self._R[i]
                R = R0 @ pin.exp3(a * pin.log3(R0.T @ self._R[i1]))
                return pin.SE3(R, (1.0 - a) * self._p[i] + a * self._p[i1])
        return None


class OnlineTrajectory:
    """Online jerk-limited trajectory of the platform's reference point P (ruckig, position control of the
    three position DOFs), the orientation held at ``rotation``; a trajectory object of
    :mod:`controllers.trajectory`'s kind (``sample(t) -> (pose, twist, twist_dot)``, here the generator's
    current state whatever ``t``) whose target changes while it runs.

    ``max_speed`` (m/s), ``max_acceleration`` (m/s^2), ``max_jerk`` (m/s^3) are bounds on the *norms* of the
    Cartesian velocity, acceleration and jerk of P.  ruckig bounds each axis, so each new target sets the per-axis
    limits to ``limit * w_i`` with ``|w| = 1``: a box whose corner lies on the sphere of the limit, so that every
    vector in it has a norm within the limit.  ``w`` leans towards the target direction ``u`` and keeps room for the
    current state: ``w_i = sqrt(c_i^2 + beta u'_i^2)`` with ``c_i = max(|v_i| / v_max, |a_i| / a_max, |v_i + a_i
    |a_i| / (2 j_i)| / v_max)`` (the box holds the present velocity and acceleration and the velocity reached while
    the jerk limit ``j_i`` brings the acceleration to zero, so ruckig never has to brake a state beyond its limits),
    ``u'_i = max(|u_i|, min_share)`` and ``beta`` making ``|w| = 1``.  From rest ``w = u'``: each axis's limits and
    displacement are the same profile scaled by ``u_i``, so with the axes unsynchronised (ruckig's
    ``Synchronization.No``) they finish together, the move is a straight line and its speed reaches the limit; while
    moving, the box follows the new direction as the state allows (time synchronisation would stretch every axis to
    the slowest one). When the velocity and the acceleration point in different directions near both limits (``|c| >
    1``) no unit box holds both: the present box (which holds the state: ruckig keeps a state that starts within its
    limits within them) is kept until a later target (``kept_limits`` counts these).  So the norms never exceed
    their limits (to rounding).  ``min_share`` (0.1) keeps a tenth of the limits across the direction of motion for
    a target that moves sideways. A move shorter than ``straight_min`` (5 mm: corrections, the vision target's
    jitter) uses the isotropic direction ``(1, 1, 1) / sqrt 3`` instead: a box turned towards each small random step
    would leave a tenth of the limits across it and the corrections would ring (measured: 2.1 mm against 0.7 mm of
    marker error in the hold after the moving base of tests/test_vision_guided.py, seed 3).

    :meth:`set_target` (position control to rest at a point), :meth:`hold` (velocity control to zero: stop
    under the limits, stay), :meth:`step` (advance one period ``dt``).  State: ``position``, ``velocity``,
    ``acceleration``, ``jerk`` (3,), base frame."""

    def __init__(self, start_position, rotation, *, max_speed: float, max_acceleration: float, max_jerk: float,
                 dt: float = 1e-3, min_share: float = 0.1, straight_min: float = 0.005):
        self.max_speed = finite_number(max_speed, "max_speed", positive=True)
        self.max_acceleration = finite_number(max_acceleration, "max_acceleration", positive=True)
        self.max_jerk = finite_number(max_jerk, "max_jerk", positive=True)
        self.dt = finite_number(dt, "dt", positive=True)
        self.min_share = finite_number(min_share, "min_share", positive=True)
        self.straight_min = finite_number(straight_min, "straight_min", nonnegative=True)
        if self.min_share > 1.0:
            raise InvalidInput(f"min_share must be in (0, 1], got {min_share!r}")
        self.rotation = np.array(rotation, dtype=float)
        self._otg = Ruckig(3, self.dt)
        self._inp = InputParameter(3)
        self._out = OutputParameter(3)
        self.reset(start_position)

    def reset(self, position) -> None:
        """At rest at ``position`` (3,), m, holding."""
        p = as_float_array(position, "position", (3,))
        inp = self._inp
        inp.current_position = p.tolist()
        inp.current_velocity = [0.0, 0.0, 0.0]
        inp.current_acceleration = [0.0, 0.0, 0.0]
        inp.target_position = p.tolist()
        inp.target_velocity = [0.0, 0.0, 0.0]
        inp.target_acceleration = [0.0, 0.0, 0.0]
        inp.synchronization = Synchronization.No
        self.velocity, self.acceleration = np.zeros(3), np.zeros(3)
        self.kept_limits = 0
        self._set_limits(np.ones(3))
        inp.control_interface = ControlInterface.Velocity
        self._otg.reset()
        self.position, self.velocity = p.copy(), np.zeros(3)
        self.acceleration, self.jerk = np.zeros(3), np.zeros(3)
        self.target = p.copy()
        self.holding = True

    def _set_limits(self, direction: np.ndarray) -> None:
        u = np.maximum(np.abs(direction), self.min_share)
        uu = float(u @ u)
        v, a = self.velocity, self.acceleration
        coast = a * np.abs(a) * (0.5 / self.max_jerk)          # velocity gained while the jerk brings a to 0
        c = np.maximum(np.abs(v) / self.max_speed, np.abs(a) / self.max_acceleration)
        for _ in range(4):                                     # the coast depends on the axis's own jerk limit
            c2 = float(c @ c)
            if c2 > 1.0:                  # no unit box holds this state: the present one does, keep it
                self.kept_limits += 1
                return
            w = np.sqrt(c * c + ((1.0 - c2) / uu) * u * u)
            need = np.abs(v + coast / np.maximum(w, 1e-300)) / self.max_speed
            if (need <= w).all():
                break
            c = np.maximum(c, need)
        else:
            self.kept_limits += 1
            return
        w *= 1.0 + 1e-12
        inp = self._inp
        inp.max_velocity = (self.max_speed * w).tolist()
        inp.max_acceleration = (self.max_acceleration * w).tolist()
        inp.max_jerk = (self.max_jerk * w).tolist()

    def set_target(self, position) -> None:
        """Move to ``position`` (3,), m, base frame, arriving at rest."""
        p = np.asarray(position, dtype=float)
        d = p - self.position
        n = math.sqrt(float(d @ d))
        if n > self.straight_min:
            self._set_limits(d / n)
        elif n > 1e-9:
            self._set_limits(_ISOTROPIC)
        inp = self._inp
        inp.control_interface = ControlInterface.Position
        inp.target_position = p.tolist()
        inp.target_velocity = [0.0, 0.0, 0.0]
        inp.target_acceleration = [0.0, 0.0, 0.0]
        self.target = p.copy()
        self.holding = False

    def hold(self) -> None:
        """Stop as the limits allow and stay there (the target becomes where it stops)."""
        inp = self._inp
        inp.control_interface = ControlInterface.Velocity
        inp.target_velocity = [0.0, 0.0, 0.0]
        inp.target_acceleration = [0.0, 0.0, 0.0]
        self.holding = True

    def step(self) -> None:
        """Advance the generator by ``dt``; raises :class:`Urs6Error` if ruckig refuses the input."""
        res = self._otg.update(self._inp, self._out)
        if res != Result.Working and res != Result.Finished:
            raise Urs6Error(f"ruckig refused the trajectory input ({res.name}): target {self.target.tolist()}, "
                            f"state {self.position.tolist()}, {self.velocity.tolist()}")
        out = self._out
        out.pass_to_input(self._inp)
        self.position = np.array(out.new_position)
        self.velocity = np.array(out.new_velocity)
        self.acceleration = np.array(out.new_acceleration)
        self.jerk = np.array(out.new_jerk)
        if self.holding:
            self.target = self.position

    @property
    def duration(self) -> float:
        return math.inf

    def sample(self, t: float):
        """``(pose, twist, twist_dot)`` of the generator's current state (``t`` is not used: the state is the
        one of the tick :meth:`step` last advanced to)."""
        twist = np.zeros(6)
        twist[:3] = self.velocity
        twist_dot = np.zeros(6)
        twist_dot[:3] = self.acceleration
        return pin.SE3(self.rotation, self.position.copy()), twist, twist_dot


class VisionGuidedController(PositionController):
    """Brings the marker to ``marker_target`` (``T_C_M*``, pin.SE3 or 4x4, marker in the camera frame; only
    its position is used, see the module docstring) from the packets of ``receiver``.

    ``receiver``: a :class:`urs6_pin.vision.pose_link.PoseReceiver` (or an object with the same ``poll(now)``,
    ``fresh(now)``, ``latest`` and ``max_age``), polled once a tick with the robot's time, which must be the
    clock of the packets' capture times.  ``marker_pose``: ``T_P_M`` (default :func:`marker_on_platform`).
    ``max_speed``, ``max_acceleration``, ``max_jerk``: the Cartesian limits of the generator (norms, m/s,
    m/s^2, m/s^3).  ``sphere_radius`` (m) around ``centre`` (default the home position): where the target
    may lie.  ``history`` (s): how old a packet may be and still find its DKP pose.  ``engaged``: track from
    the first tick (else hold until :meth:`engage`).  Other keywords: those of
    :class:`~controllers.position.PositionController` (gains, feedforward, estimator, qp, gravity...).

    After each tick: ``tracking`` (a target is being tracked), ``target`` (3,) the clamped target of P,
    ``raw_target`` (3,) before clamping, ``clamped``, ``camera_pose`` (``T_B_C``) and ``measured_error``
    (m, the marker's distance from its target point as the last visible packet saw it),
    ``target_capture_time`` (s, the capture time of the packet behind ``target``); counters
    ``packets_used``, ``unmatched`` (packets whose capture time was outside the history) and
    ``clamped_packets``.  ``marker_target`` and ``marker_pose`` are the controller's own copies (read back as
    copies: changing what was passed in or read back does not change the controller)."""

    marker_target = PoseField()
    marker_pose = PoseField()

    def __init__(self, design: Design, receiver, marker_target, *, marker_pose=None, max_speed: float = 0.05,
                 max_acceleration: float = 0.25, max_jerk: float = 2.5, sphere_radius: float = SPHERE_RADIUS,
                 centre=None, history: float = 0.5, engaged: bool = True, dt: float = 1e-3, **kw):
        for name in ("poll", "fresh"):
            if not callable(getattr(receiver, name, None)):
                raise InvalidInput(f"receiver must have poll(now) and fresh(now) (a PoseReceiver); it has no {name}")
        self.receiver = receiver
        self.marker_target = marker_target
        self.marker_pose = marker_on_platform(design) if marker_pose is None else marker_pose
        self.sphere_radius = finite_number(sphere_radius, "sphere_radius", positive=True)
        self.centre = design.home.translation.copy() if centre is None else as_float_array(centre, "centre", (3,))
        self.rotation = design.home.rotation.copy()
        self.max_age = float(getattr(receiver, "max_age", 0.2))
        self._engaged_at_reset = bool(engaged)
        dt = finite_number(dt, "dt", positive=True)
        self.generator = OnlineTrajectory(self.centre, self.rotation, max_speed=max_speed,
                                          max_acceleration=max_acceleration, max_jerk=max_jerk, dt=dt)
        self.history = PoseHistory(max(2, int(math.ceil(finite_number(history, "history", positive=True) / dt)) + 2))
        super().__init__(design, self.generator, dt=dt, **kw)

    def reset_law(self) -> None:
        super().reset_law()
        self.history.clear()
        self.engaged = self._engaged_at_reset
        self.tracking = False
        self.target = None
        self.raw_target = None
        self.clamped = False
        self.camera_pose = None
        self.measured_error = math.nan
        self.packets_used = 0
        self.unmatched = 0
        self.clamped_packets = 0
        self.target_capture_time = -math.inf
        self._started = False

    def engage(self) -> None:
        """Start tracking (from the next tick on which a target is known)."""
        self.engaged = True

    def disengage(self) -> None:
        """Hold (stop smoothly where the limits allow)."""
        self.engaged = False

    def _use(self, sample) -> None:
        """A new visible packet -> camera in base, target of P (clamped)."""
        T_B_P = self.history.at(sample.capture_time)
        if T_B_P is None:
            self.unmatched += 1
            return
        T_P_M = self._marker_pose                  # read, not handed out: no copy (PoseField)
        T_B_C = camera_in_base(T_B_P, T_P_M, sample.pose)
        m_target = self._marker_target.translation
        raw = target_platform_position(T_B_C, m_target, T_P_M, self.rotation)
        self.target, self.clamped = clamp_to_sphere(raw, self.centre, self.sphere_radius)
        self.clamped_packets += self.clamped
        d = sample.pose.translation - m_target
        self.raw_target, self.camera_pose = raw, T_B_C
        self.measured_error = math.sqrt(float(d @ d))
        self.target_capture_time = sample.capture_time
        self.packets_used += 1
        self._new_target = True

    def control(self, s: TickState):
        if not self._started:               # the generator starts where the robot is
            self.generator.reset(s.pose.translation)
            self._started = True
        self.history.append(s.t, s.pose)
        self._new_target = False
        sample = self.receiver.poll(s.t)
        if sample is not None and sample.visible:
            self._use(sample)
        track = (self.engaged and self.target is not None and self.receiver.fresh(s.t)
                 and s.t - self.target_capture_time <= self.max_age)
        if track:
            if self._new_target or not self.tracking:
                self.generator.set_target(self.target)
        elif self.tracking or not self.generator.holding:
            self.generator.hold()
        self.tracking = track
        self.generator.step()
        return super().control(s)

    def record_extra(self) -> dict:
        nan3 = np.full(3, math.nan)
        g = self.generator
        return {"target": nan3 if self.target is None else self.target,
                "raw_target": nan3 if self.raw_target is None else self.raw_target,
                "command": g.position, "command_velocity": g.velocity, "command_acceleration": g.acceleration,
                "tracking": float(self.tracking), "clamped": float(self.clamped),
                "measured_error": self.measured_error}
