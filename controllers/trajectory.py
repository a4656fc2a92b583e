"""Reference trajectories of the platform: pose, twist and twist acceleration for the feedforward.

Every trajectory
    ``pose, twist, twist_dot = traj.sample(t)`` with ``t`` in s since the
    trajectory's start (any float; NaN raises :class:`InvalidInput`):

    * ``pose``: ``pin.SE3``, the platform frame in the base frame;
    * ``twist``: (6,) ``[pdot, omega]``, m/s and rad/s, base-frame axes;
    * ``twist_dot``: (6,) ``[pddot, omegadot]``, m/s^2 and rad/s^2, the plain
      time derivatives of the two base-frame vectors of ``twist``
      (see :mod:`urs6_pin.conventions`).

    Each call returns new objects; the caller may keep or modify them.  A
    trajectory keeps its own copies of the poses it is given (validated by
    :func:`urs6_pin.inputs.as_pose`: ``pin.SE3`` or 4x4) and its pose
    attributes (``start``, ``end``, ``goal``, ``centre``, ``stations``) read
    back as new copies, so changing a pose passed in or read back does not
    change the trajectory (the copy rule of :mod:`urs6_pin.inputs`).
    ``traj.duration`` is in s (``math.inf`` when unbounded), ``traj.start``
    the pose at ``t <= 0`` and ``traj.end`` the pose at ``t >= duration``
    (``None`` when unbounded).  Before ``t = 0`` a trajectory holds its start
    at rest (zero twist and twist_dot); after its duration it holds its end at
    rest.  Every trajectory starts and ends at rest with zero acceleration, so
    pose, twist and twist_dot are continuous at ``t = 0``, at ``t = duration``
    and at the joins of a :class:`Sequence` (the jerk is not).

Trajectories
    :class:`MinimumJerk` (pose to pose: straight line, geodesic orientation,
    quintic timing), :class:`Circle` and :class:`Spiral` (in the base X-Y plane
    through a centre, constant orientation, constant speed after a smooth
    ramp), :class:`Dwell` (hold a pose for a while), :class:`Sequence` (one
    after the other, joins checked to ``JOIN_TOL``), :class:`PickAndPlace` (a
    Sequence of minimum-jerk moves and dwells) and :func:`lead_in` (a
    minimum-jerk move from a given pose onto the start of a trajectory, then
    the trajectory).  A circle starts *on* its circle, at ``start_angle``
    (use :func:`lead_in` to get there); a spiral starts at rest at its centre
    and stops and holds at ``max_radius`` (see :class:`Spiral`).

Cartesian limits (defaults of every constructor, overridable per call)
    ``MAX_SPEED = 0.1`` m/s, ``MAX_ANGULAR_SPEED = 1.0`` rad/s,
    ``MAX_ACCELERATION = 1.0`` m/s^2, ``MAX_ANGULAR_ACCELERATION = 10.0``
    rad/s^2: the robot works in a sphere of about 10 cm diameter, which it
    crosses in about 1 s at 0.1 m/s; these are also the scales the
    feedforward is tested at (tests/test_feedforward.py).  A constructor given
    a motion that exceeds a limit raises :class:`InvalidInput` naming the
    quantity, its peak value and the limit; one left to choose a duration or a
    ramp time picks the shortest that meets every limit.  The limits bound the
    *reference*; the controller still applies its own torque and current
    limits.

Minimum-jerk timing (:func:`minimum_jerk`, the package's one definition)
    ``s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5``, ``tau = t / T``: peak
    ``ds/dt = 1.875 / T`` at ``tau = 1/2``, peak ``|d2s/dt2| = (10 / sqrt 3) /
    T^2`` at ``tau = 1/2 -+ sqrt(3)/6``.  The speed ramps of the circle and the
    spiral use the same polynomial on the *speed*: ``v = V s(t / T_ramp)``, so
    the acceleration and the jerk are continuous and zero at the ramp's ends;
    a ramp covers ``V T_ramp / 2`` of path.

The hot path (``sample``) is plain float arithmetic, a few ``pin.exp3`` /
``pin.SE3`` calls and a handful of 3- and 6-element numpy arrays; see
``benchmarks/bench_trajectory.py`` for what it costs.
"""
from __future__ import annotations

import bisect
import math
from abc import ABC, abstractmethod

import numpy as np
import pinocchio as pin

from urs6_pin.exceptions import InvalidInput, NoConvergence
from urs6_pin.inputs import PoseField, as_pose

__all__ = [
    "MAX_SPEED",
    "MAX_ANGULAR_SPEED",
    "MAX_ACCELERATION",
    "MAX_ANGULAR_ACCELERATION",
    "MIN_RAMP_TIME",
    "JOIN_TOL",
    "Trajectory",
    "MinimumJerk",
    "Circle",
    "Spiral",
    "Dwell",
    "Sequence",
    "PickAndPlace",
    "lead_in",
    "minimum_jerk",
]

MAX_SPEED = 0.1                    # m/s, speed of P
MAX_ANGULAR_SPEED = 1.0            # rad/s
MAX_ACCELERATION = 1.0             # m/s^2, |pddot|
MAX_ANGULAR_ACCELERATION = 10.0    # rad/s^2
MIN_RAMP_TIME = 0.1                # s, shortest speed ramp chosen by default (bounds the jerk of slow paths)
JOIN_TOL = 1e-9                    # m and rad: largest gap allowed between consecutive segments
NO_MOVE = 1e-12                    # m and rad: a MinimumJerk shorter than this in both is no move (duration 0)

QUINTIC_PEAK_RATE = 1.875                    # max ds/dtau of the minimum-jerk polynomial
QUINTIC_PEAK_ACCEL = 10.0 / math.sqrt(3.0)   # max |d2s/dtau2|
_LIMIT_RTOL = 1e-12                          # a peak equal to its limit up to rounding passes
_RAMP_GRID = 1001                            # points of the ramp on which the peak acceleration is evaluated


# --------------------------------------------------------------------------- helpers

def _positive(value, name: str, unit: str) -> float:
    value = float(value)
    if not (value > 0.0 and math.isfinite(value)):
        raise InvalidInput(f"{name} must be a positive finite number of {unit}, got {value!r}")
    return value


def _within(what: str, value: float, limit: float, unit: str, hint: str) -> None:
    """Raise InvalidInput if ``value`` exceeds ``limit`` (beyond rounding)."""
    if value > limit * (1.0 + _LIMIT_RTOL):
        raise InvalidInput(f"{what} {value:.6g} {unit} exceeds the limit {limit:.6g} {unit}; {hint}")


def minimum_jerk(tau: float) -> tuple[float, float, float]:
    """The minimum-jerk time scaling at normalised time ``tau = t / T``:
    ``(s, ds/dtau, d2s/dtau2)`` with ``s = 10 tau^3 - 15 tau^4 + 6 tau^5``
    for ``0 <= tau <= 1`` (rest to rest: s goes from 0 to 1 with zero rate
    and acceleration at both ends).  Outside it the ends hold at rest, as
    every trajectory does: ``(0, 0, 0)`` for ``tau < 0``, ``(1, 0, 0)`` for
    ``tau > 1``.  Divide the derivatives by T and T^2 for time derivatives.
    NaN raises :class:`InvalidInput`."""
    if tau >= 1.0:
        return 1.0, 0.0, 0.0
    if tau > 0.0:
        u = 1.0 - tau
        t2 = tau * tau
        return t2 * tau * (10.0 + tau * (6.0 * tau - 15.0)), 30.0 * t2 * u * u, 60.0 * tau * u * (1.0 - 2.0 * tau)
    if tau <= 0.0:
        return 0.0, 0.0, 0.0
    raise InvalidInput(f"minimum_jerk: tau must be a number (t / T), got {tau!r}")


def _rest(pose: pin.SE3):
    """The sample of a pose held at rest (a copy of it: the caller may change it)."""
    return pose.copy(), np.zeros(6), np.zeros(6)


def _pose_gap(a: pin.SE3, b: pin.SE3):
    """(m, rad) distance between two poses: translation and rotation angle of a^-1 b."""
    return (float(np.linalg.norm(b.translation - a.translation)),
            float(np.linalg.norm(pin.log3(a.rotation.T @ b.rotation))))


class _SpeedProfile:
    """Arc length ``sigma(t)`` along a path of length ``length`` (m, may be inf): the speed rises from 0 to
    ``speed`` (m/s) as the minimum-jerk polynomial over ``ramp_time`` (s), stays there, and (finite length)
    falls back to 0 symmetrically, ending at ``sigma = length``."""

    def __init__(self, speed: float, ramp_time: float, length: float):
        self.speed, self.ramp_time, self.length = speed, ramp_time, length
        self.duration = length / speed + ramp_time          # inf for an unbounded path
        self._vt = speed * ramp_time
        self._a = speed / ramp_time

    def at(self, t: float):
        """(sigma m, sigma_dot m/s, sigma_ddot m/s^2) for 0 < t < duration."""
        V, Tr = self.speed, self.ramp_time
        if t < Tr:
            tau = t / Tr
            s, ds, _ = minimum_jerk(tau)
            t2 = tau * tau
            return self._vt * t2 * t2 * (2.5 + tau * (tau - 3.0)), V * s, self._a * ds
        tail = self.duration - t
        if tail >= Tr:
            return self._vt * 0.5 + V * (t - Tr), V, 0.0
        tau = tail / Tr
        s, ds, _ = minimum_jerk(tau)
        t2 = tau * tau
        return self.length - self._vt * t2 * t2 * (2.5 + tau * (tau - 3.0)), V * s, -self._a * ds

    def ramp_samples(self):
        """Arc length, speed and tangential acceleration on a grid of the ramp-up (arrays of _RAMP_GRID)."""
        tau = np.linspace(0.0, 1.0, _RAMP_GRID)
        t2 = tau * tau
        u = 1.0 - tau
        return (self._vt * t2 * t2 * (2.5 + tau * (tau - 3.0)),
                self.speed * t2 * tau * (10.0 + tau * (6.0 * tau - 15.0)),
                self._a * 30.0 * t2 * u * u)


def _shortest_ramp(peak_of, limit: float, what: str, hint: str) -> float:
    """Shortest ramp time >= MIN_RAMP_TIME whose ``peak_of(ramp_time)`` (decreasing in it) is within ``limit``."""
    lo = MIN_RAMP_TIME
    if peak_of(lo) <= limit:
        return lo
    hi = 2.0 * lo
    for _ in range(60):
        if peak_of(hi) <= limit:
            break
        lo, hi = hi, 2.0 * hi
    else:
        raise InvalidInput(f"no speed ramp keeps the {what} within {limit:.6g} m/s^2; {hint}")
    while hi - lo > 1e-4 * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if peak_of(mid) <= limit else (mid, hi)
    return hi


# --------------------------------------------------------------------------- base class

class Trajectory(ABC):
    """A reference motion of the platform; see the module docstring for the contract.

    Subclasses set ``duration`` (s), ``start`` and ``end`` (``pin.SE3`` or 4x4,
    ``end`` None when unbounded; kept as the trajectory's own copies, read
    back as new ones; each set once, in the constructor) and implement
    ``_inside(t)`` for ``0 < t < duration``.
    """

    duration: float
    start = PoseField(once=True)
    end = PoseField(optional=True, once=True)

    def sample(self, t: float):
        """``(pose pin.SE3, twist (6,), twist_dot (6,))`` at time ``t`` (s); base frame, linear first."""
        if t > 0.0:
            if t < self.duration:
                return self._inside(t)
            if self._end is None:
                raise InvalidInput(f"an unbounded {type(self).__name__} has no pose at t = {t!r}")
            return _rest(self._end)
        if t <= 0.0:
            return _rest(self._start)
        raise InvalidInput(f"sample time must be a number of seconds, got {t!r}")

    @abstractmethod
    def _inside(self, t: float):
        """The sample for 0 < t < duration."""


# --------------------------------------------------------------------------- pose to pose

class MinimumJerk(Trajectory):
    """Pose-to-pose move: P on the straight line, orientation on the geodesic, minimum-jerk timing.

    ``p(t) = p0 + s(t) (p1 - p0)``, ``R(t) = R0 exp3(s(t) phi)`` with
    ``phi = log3(R0^T R1)`` (rad, platform axes; the shorter way round,
    |phi| <= pi), hence ``omega = R0 phi sdot`` in base axes (a fixed axis)
    and ``omegadot = R0 phi sddot``; ``s`` the quintic of the module docstring.

    ``duration`` (s): None picks the shortest one meeting the four limits
    (peak speed ``1.875 L / T``, peak acceleration ``5.774 L / T^2``, and the
    same with the angle ``|phi|``; zero when start equals goal to ``NO_MOVE`` =
    1e-12 m and rad, so that rounding noise does not make a nanosecond move).  A given
    duration that violates a limit raises :class:`InvalidInput`.
    """

    goal = PoseField(once=True)

    def __init__(self, start, goal, duration: float | None = None, *, max_speed: float = MAX_SPEED,
                 max_angular_speed: float = MAX_ANGULAR_SPEED, max_acceleration: float = MAX_ACCELERATION,
                 max_angular_acceleration: float = MAX_ANGULAR_ACCELERATION):
        self.start = as_pose(start, "start")
        self.end = self.goal = as_pose(goal, "goal")
        vmax = _positive(max_speed, "max_speed", "m/s")
        wmax = _positive(max_angular_speed, "max_angular_speed", "rad/s")
        amax = _positive(max_acceleration, "max_acceleration", "m/s^2")
        almax = _positive(max_angular_acceleration, "max_angular_acceleration", "rad/s^2")
        R0, p0 = self._start.rotation, self._start.translation
        d = self._end.translation - p0
        phi = pin.log3(R0.T @ self._end.rotation)
        L, A = float(np.linalg.norm(d)), float(np.linalg.norm(phi))
        if duration is None and L <= NO_MOVE and A <= NO_MOVE:
            T = 0.0                                     # start equals goal up to rounding (log3 noise ~1e-17)
        elif duration is None:
            T = max(QUINTIC_PEAK_RATE * L / vmax, QUINTIC_PEAK_RATE * A / wmax,
                    math.sqrt(QUINTIC_PEAK_ACCEL * L / amax), math.sqrt(QUINTIC_PEAK_ACCEL * A / almax))
        else:
            T = float(duration)
            if not (T >= 0.0 and math.isfinite(T)):
                raise InvalidInput(f"duration must be a finite number of seconds >= 0, got {duration!r}")
            if T == 0.0 and (L > 0.0 or A > 0.0):
                raise InvalidInput(f"duration 0 for a move of {L:.6g} m and {A:.6g} rad; give a positive "
                                   f"duration or None to choose one")
            if T > 0.0:
                hint = f"for this move ({L:.6g} m, {A:.6g} rad) give a longer duration than {T:.6g} s or None"
                _within("peak linear speed", QUINTIC_PEAK_RATE * L / T, vmax, "m/s", hint)
                _within("peak angular speed", QUINTIC_PEAK_RATE * A / T, wmax, "rad/s", hint)
                _within("peak linear acceleration", QUINTIC_PEAK_ACCEL * L / T ** 2, amax, "m/s^2", hint)
                _within("peak angular acceleration", QUINTIC_PEAK_ACCEL * A / T ** 2, almax, "rad/s^2", hint)
        self.duration = T
        self.distance, self.angle = L, A
        self._R0, self._p0, self._d, self._phi = R0.copy(), p0.copy(), d, phi
        self._axis6 = np.concatenate([d, R0 @ phi])        # twist = axis6 * sdot
        self._inv_T = 1.0 / T if T > 0.0 else 0.0

    def _inside(self, t):
        k = self._inv_T
        s, ds, dds = minimum_jerk(t * k)
        pose = pin.SE3(self._R0 @ pin.exp3(self._phi * s), self._p0 + self._d * s)
        return pose, self._axis6 * (ds * k), self._axis6 * (dds * k * k)


class Dwell(Trajectory):
    """Hold ``pose`` at rest for ``duration`` s (>= 0, ``math.inf`` for ever)."""

    def __init__(self, pose, duration: float):
        self.start = self.end = as_pose(pose, "pose")
        T = float(duration)
        if not T >= 0.0:
            raise InvalidInput(f"dwell duration must be >= 0 s, got {duration!r}")
        self.duration = T

    def _inside(self, t):
        return _rest(self._start)


# --------------------------------------------------------------------------- paths in the base X-Y plane

class Circle(Trajectory):
    """P on a circle of ``radius`` (m) in the base X-Y plane through ``centre.translation``, orientation
    constant ``centre.rotation``, path speed ``speed`` (m/s) after a minimum-jerk speed ramp.

    The circle starts *on* the circle, at polar angle ``start_angle`` (rad,
    about base +z from base +x): ``start.translation = c + radius (cos a0,
    sin a0, 0)``, at rest; it runs counter-clockwise about base +z
    (``clockwise=True`` reverses).  ``turns`` (> 0, may be fractional): the
    speed ramps down over the last ``ramp_time`` and the circle ends at rest
    after that many turns; None runs for ever (``duration = inf``, ``end =
    None``).  To get there from another pose use :func:`lead_in`.

    ``ramp_time`` (s): None picks the shortest (>= ``MIN_RAMP_TIME``) whose
    peak |pddot| (tangential and centripetal, evaluated on the ramp) stays within
    ``max_acceleration``; a given one that exceeds it raises.  ``speed`` above
    ``max_speed``, a steady centripetal acceleration ``speed^2 / radius`` above
    ``max_acceleration`` or too few turns for the two ramps (``2 pi radius
    turns >= speed ramp_time``) raise :class:`InvalidInput`.
    """

    centre = PoseField(once=True)

    def __init__(self, centre, radius: float, speed: float, *, turns: float | None = None,
                 start_angle: float = 0.0, clockwise: bool = False, ramp_time: float | None = None,
                 max_speed: float = MAX_SPEED, max_acceleration: float = MAX_ACCELERATION):
        self.centre = as_pose(centre, "centre")
        self.radius = r = _positive(radius, "radius", "m")
        self.speed = V = _positive(speed, "speed", "m/s")
        vmax = _positive(max_speed, "max_speed", "m/s")
        amax = _positive(max_acceleration, "max_acceleration", "m/s^2")
        self.start_angle = float(start_angle)
        if not math.isfinite(self.start_angle):
            raise InvalidInput(f"start_angle must be finite (rad), got {start_angle!r}")
        self.turns = None if turns is None else _positive(turns, "turns", "turns")
        _within("circle speed", V, vmax, "m/s", "give a lower speed")
        _within("centripetal acceleration speed^2/radius", V * V / r, amax, "m/s^2",
                "give a lower speed or a larger radius")

        def peak(Tr):
            _, v, at = _SpeedProfile(V, Tr, math.inf).ramp_samples()
            return float(np.sqrt(at * at + (v * v / r) ** 2).max())

        hint = "give a longer ramp_time, a lower speed or a larger radius"
        if ramp_time is None:
            ramp_time = _shortest_ramp(peak, amax, "circle's acceleration", hint)
        else:
            ramp_time = _positive(ramp_time, "ramp_time", "s")
            _within("peak acceleration on the speed ramp", peak(ramp_time), amax, "m/s^2", hint)
        self.ramp_time = ramp_time
        length = math.inf if self.turns is None else 2.0 * math.pi * r * self.turns
        if length < V * ramp_time:
            raise InvalidInput(f"{self.turns} turns ({length:.6g} m) are shorter than the two speed ramps "
                               f"({V * ramp_time:.6g} m = speed * ramp_time); give more turns or a shorter ramp")
        self._profile = _SpeedProfile(V, ramp_time, length)
        self.duration = self._profile.duration
        self._sgn = -1.0 if clockwise else 1.0
        self._R = self._centre.rotation.copy()
        self._c = self._centre.translation.copy()
        self.start = self._point(0.0)
        self.end = None if self.turns is None else self._point(length)

    def _point(self, sigma: float) -> pin.SE3:
        a = self.start_angle + self._sgn * sigma / self.radius
        return pin.SE3(self._R, self._c + self.radius * np.array([math.cos(a), math.sin(a), 0.0]))

    def _inside(self, t):
        sig, v, at = self._profile.at(t)
        r, g = self.radius, self._sgn
        a = self.start_angle + g * sig / r
        c, s = math.cos(a), math.sin(a)
        an = v * v / r                                     # centripetal
        cx, cy, cz = self._c
        pose = pin.SE3(self._R, np.array([cx + r * c, cy + r * s, cz]))
        return (pose, np.array([-g * v * s, g * v * c, 0.0, 0.0, 0.0, 0.0]),
                np.array([-g * at * s - an * c, g * at * c - an * s, 0.0, 0.0, 0.0, 0.0]))


class Spiral(Trajectory):
    """Archimedean spiral search: P on ``r = pitch phi / (2 pi)`` in the base X-Y plane through
    ``centre.translation`` (as the paper's peg-in-hole: spiral in X-Y, insertion along Z), orientation
    constant ``centre.rotation``, from the centre outwards at path speed ``speed`` (m/s) after a
    minimum-jerk speed ramp.

    ``pitch`` (m): radial distance between successive turns.  The spiral
    starts at rest *at the centre* (``start = centre``) leaving it in the
    direction ``start_angle`` (rad about base +z from base +x), turning
    counter-clockwise about +z (``clockwise=True`` reverses).  At
    ``max_radius`` (m) it has ramped its speed down to stop exactly there, and
    holds that pose (``end``) from then on: coming back or restarting is a
    choice for the caller (e.g. ``Sequence([spiral, MinimumJerk(spiral.end,
    centre)])``); a jump back to the centre would be discontinuous.

    Arc length from the centre, closed form: ``sigma(phi) = (b / 2) (phi
    sqrt(1 + phi^2) + asinh phi)`` with ``b = pitch / (2 pi)``; each sample
    inverts it by Newton from ``min(sigma / b, sqrt(2 sigma / b))`` (above the
    root; sigma is convex, so the iterates decrease to it: 2-5 steps to 1e-15).

    ``ramp_time`` (s): None picks the shortest (>= ``MIN_RAMP_TIME``) whose
    peak |pddot| (tangential and normal, the spiral's curvature being largest,
    2 / b, at the centre and decreasing outwards) stays within
    ``max_acceleration``; a given one that exceeds it raises.  ``speed`` above
    ``max_speed``, or a spiral shorter than its two ramps (``sigma(max_radius /
    b) >= speed ramp_time``) raises :class:`InvalidInput`.
    """

    centre = PoseField(once=True)

    def __init__(self, centre, pitch: float, speed: float, max_radius: float, *, start_angle: float = 0.0,
                 clockwise: bool = False, ramp_time: float | None = None, max_speed: float = MAX_SPEED,
                 max_acceleration: float = MAX_ACCELERATION):
        self.centre = self.start = as_pose(centre, "centre")
        self.pitch = _positive(pitch, "pitch", "m")
        self.speed = V = _positive(speed, "speed", "m/s")
        self.max_radius = _positive(max_radius, "max_radius", "m")
        vmax = _positive(max_speed, "max_speed", "m/s")
        amax = _positive(max_acceleration, "max_acceleration", "m/s^2")
        self.start_angle = float(start_angle)
        if not math.isfinite(self.start_angle):
            raise InvalidInput(f"start_angle must be finite (rad), got {start_angle!r}")
        _within("spiral speed", V, vmax, "m/s", "give a lower speed")
        self._b = b = self.pitch / (2.0 * math.pi)
        self._sgn = -1.0 if clockwise else 1.0
        self._R = self._centre.rotation.copy()
        self._c = self._centre.translation.copy()
        self.phi_max = self.max_radius / b
        length = self.arc_length(self.phi_max)

        def peak(Tr):
            sig, v, at = _SpeedProfile(V, Tr, math.inf).ramp_samples()
            x = np.minimum(sig / b, np.sqrt(2.0 * sig / b))     # phi, Newton vectorised
            for _ in range(8):
                q = np.sqrt(1.0 + x * x)
                x -= (0.5 * (x * q + np.arcsinh(x)) - sig / b) / q
            x2 = x * x
            kappa = (x2 + 2.0) / (b * (x2 + 1.0) ** 1.5)
            return float(np.sqrt(at * at + (v * v * kappa) ** 2).max())

        hint = "give a longer ramp_time, a lower speed or a larger pitch"
        if ramp_time is None:
            ramp_time = _shortest_ramp(peak, amax, "spiral's acceleration", hint)
        else:
            ramp_time = _positive(ramp_time, "ramp_time", "s")
            _within("peak acceleration on the speed ramp", peak(ramp_time), amax, "m/s^2", hint)
        self.ramp_time = ramp_time
        if length < V * ramp_time:
            raise InvalidInput(f"the spiral to max_radius {self.max_radius:.6g} m ({length:.6g} m of path) is "
                               f"shorter than its two speed ramps ({V * ramp_time:.6g} m = speed * ramp_time); "
                               f"give a larger max_radius, a smaller pitch or a shorter ramp")
        self._profile = _SpeedProfile(V, ramp_time, length)
        self.duration = self._profile.duration
        a = self.start_angle + self._sgn * self.phi_max
        self.end = pin.SE3(self._R, self._c + self.max_radius * np.array([math.cos(a), math.sin(a), 0.0]))

    def arc_length(self, phi: float) -> float:
        """Path length (m) from the centre to spiral angle ``phi`` (rad, >= 0)."""
        q = math.sqrt(1.0 + phi * phi)
        return 0.5 * self._b * (phi * q + math.asinh(phi))

    def angle_at(self, sigma: float) -> float:
        """Spiral angle phi (rad) at path length ``sigma`` (m, >= 0) from the centre (Newton)."""
        x = sigma / self._b
        phi = min(x, math.sqrt(2.0 * x))
        for _ in range(30):
            q = math.sqrt(1.0 + phi * phi)
            step = (0.5 * (phi * q + math.asinh(phi)) - x) / q
            phi -= step
            if abs(step) <= 1e-15 * (1.0 + phi):
                return phi
        raise NoConvergence(f"spiral arc-length inversion did not converge at sigma = {sigma!r} m",
                            iterations=30, residual=abs(step))

    def _inside(self, t):
        sig, v, at = self._profile.at(t)
        b, g = self._b, self._sgn
        phi = self.angle_at(sig)
        q = math.sqrt(1.0 + phi * phi)
        phid = v / (b * q)                                  # v = |dP/dphi| phid, |dP/dphi| = b q
        phidd = (at - b * phi / q * phid * phid) / (b * q)
        a = self.start_angle + g * phi
        c, s = math.cos(a), math.sin(a)
        x1, y1 = b * (c - g * phi * s), b * (s + g * phi * c)              # dP/dphi
        x2, y2 = -b * (2.0 * g * s + phi * c), b * (2.0 * g * c - phi * s)  # d2P/dphi2
        cx, cy, cz = self._c
        pose = pin.SE3(self._R, np.array([cx + b * phi * c, cy + b * phi * s, cz]))
        p2 = phid * phid
        return (pose, np.array([x1 * phid, y1 * phid, 0.0, 0.0, 0.0, 0.0]),
                np.array([x2 * p2 + x1 * phidd, y2 * p2 + y1 * phidd, 0.0, 0.0, 0.0, 0.0]))


# --------------------------------------------------------------------------- composition

class Sequence(Trajectory):
    """The ``segments`` one after the other; segment k runs from ``start_times[k]`` (s).

    Consecutive segments must join: the end of one equals the start of the
    next to ``JOIN_TOL`` (1e-9 m in translation and 1e-9 rad in rotation), or
    :class:`InvalidInput` names the gap.  Every segment but the last must be
    bounded; an unbounded last one makes the sequence unbounded.  Since every
    trajectory starts and ends at rest, the sequence is continuous in pose,
    twist and twist_dot.
    """

    def __init__(self, segments):
        segs = list(segments)
        if not segs:
            raise InvalidInput("a Sequence needs at least one segment")
        for k, seg in enumerate(segs):
            if not isinstance(seg, Trajectory):
                raise InvalidInput(f"segment {k} is a {type(seg).__name__}, not a Trajectory")
            if k < len(segs) - 1 and not math.isfinite(seg.duration):
                raise InvalidInput(f"segment {k} ({type(seg).__name__}) is unbounded; only the last one may be")
        for k in range(len(segs) - 1):
            dp, dr = _pose_gap(segs[k].end, segs[k + 1].start)     # copies: read once here
            if dp > JOIN_TOL or dr > JOIN_TOL:
                raise InvalidInput(f"segment {k} ({type(segs[k]).__name__}) ends {dp:.3g} m and {dr:.3g} rad away "
                                   f"from the start of segment {k + 1} ({type(segs[k + 1]).__name__}); "
                                   f"they must join to {JOIN_TOL:g}")
        self.segments = tuple(segs)
        times = [0.0]
        for seg in segs[:-1]:
            times.append(times[-1] + seg.duration)
        self.start_times = tuple(times)
        self.duration = times[-1] + segs[-1].duration
        self.start, self.end = segs[0].start, segs[-1].end

    def _inside(self, t):
        k = bisect.bisect_right(self.start_times, t) - 1
        return self.segments[k].sample(t - self.start_times[k])


class PickAndPlace(Sequence):
    """Minimum-jerk moves visiting ``stations`` (poses, e.g. pick, place, pick, place, ...) from ``start``.

    At each station: move to its approach pose (the station translated by
    ``approach_offset``, m, base-frame axes, same orientation; default 1 cm
    towards the base along -z, i.e. backed off from the work, which lies beyond
    the platform along +z), go down to the station, dwell ``dwell_time`` s,
    come back up to the approach pose; then transfer to the next station's
    approach pose.  The sequence ends at rest at the last approach pose.  The
    limits are those of :class:`MinimumJerk`, whose durations are chosen
    (shortest meeting every limit).
    """

    def __init__(self, start, stations, *, dwell_time: float = 0.5, approach_offset=(0.0, 0.0, -0.01),
                 max_speed: float = MAX_SPEED, max_angular_speed: float = MAX_ANGULAR_SPEED,
                 max_acceleration: float = MAX_ACCELERATION,
                 max_angular_acceleration: float = MAX_ANGULAR_ACCELERATION):
        stations = [as_pose(s, f"stations[{k}]") for k, s in enumerate(stations)]
        if not stations:
            raise InvalidInput("PickAndPlace needs at least one station")
        off = np.asarray(approach_offset, dtype=float)
        if off.shape != (3,) or not np.isfinite(off).all():
            raise InvalidInput(f"approach_offset must be 3 finite numbers (m, base axes), got {approach_offset!r}")
        limits = dict(max_speed=max_speed, max_angular_speed=max_angular_speed, max_acceleration=max_acceleration,
                      max_angular_acceleration=max_angular_acceleration)
        segs, here = [], as_pose(start, "start")
        for st in stations:
            above = pin.SE3(st.rotation, st.translation + off)
            segs += [MinimumJerk(here, above, **limits), MinimumJerk(above, st, **limits), Dwell(st, dwell_time),
                     MinimumJerk(st, above, **limits)]
            here = segs[-1].end
        self._stations = tuple(stations)
        super().__init__(segs)

    @property
    def stations(self) -> tuple:
        """The stations (``pin.SE3``, base frame), as new copies."""
        return tuple(M.copy() for M in self._stations)


def lead_in(pose, trajectory: Trajectory, duration: float | None = None, **limits) -> Sequence:
    """``Sequence([MinimumJerk(pose, trajectory.start, duration, **limits), trajectory])``: a minimum-jerk
    move from ``pose`` (e.g. where the robot is now) onto the start of ``trajectory`` (e.g. a
    :class:`Circle`, which starts on its circle), then the trajectory.  ``limits``: those of MinimumJerk."""
    return Sequence([MinimumJerk(pose, trajectory.start, duration, **limits), trajectory])
