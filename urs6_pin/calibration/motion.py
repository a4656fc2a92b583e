"""Slow, current-limited, guarded joint motions: how homing drives the robot back home, and how a
calibration drives it to its measurement poses.

:func:`move_joints` moves the six motors together along the straight joint-space path from where they are
to ``theta_target`` (rad, the design's motor angles), on any :class:`~urs6_pin.robot.Robot` whose zero
counts are known (``zero``: the counts at theta = 0, from homing; zeros for a robot already homed, e.g.
a :class:`~urs6_pin.calibration.encoders.HomedRobot`).

Path: ``theta(t) = theta_0 + (theta_target - theta_0) s(t / T)`` with the minimum-jerk ``s`` (rest to
rest), ``T`` such that the fastest motor peaks at ``speed`` (rad/s): ``T = 1.875 max|delta| / speed``.
The straight joint-space path is the one the cold DKP follows (continuation in joint space): a caller
checks it with the model before (homing checks its own, :func:`urs6_pin.calibration.homing.homing_plan`).

Law, each tick (period ``robot.dt``): the angles from the counts and the rates from an alpha-beta filter
(:class:`~urs6_pin.calibration.encoders.RateEstimator`), the platform pose by the warm DKP of the measured
angles, and::

    tau = g(theta) + f(theta_dot_ref) + kp e + kd e_dot + ki int(e),   e = theta_ref - theta

with ``g`` the gravity torques of the design (:class:`urs6_pin.dynamics.Feedforward`, gravity
``gravity`` in the base frame, default along -z) and ``f`` the design's friction at the reference rate.
The torque is limited to ``g +- torque_margin`` (Nm; default 0.2 Nm, a fifth of the continuous torque of
the shipped motors) and to the motors' peak torque, and commanded as ``tau / torque_constant`` (A): a
collision or a wrong model cannot make the motors push harder than that beyond gravity.

Guards, checked every tick; the first that fails switches the drives off (zero currents, the robot falls
onto its lower stops, the safe state homing checks) and raises :class:`~urs6_pin.exceptions.MotionError`
naming the motors: a tracking error beyond ``max_error`` (rad), a rate beyond ``rate_limit`` (rad/s;
default ``2 speed + 0.3``), the DKP or the robot failing (its exception chained), no settling within
``settle_timeout`` after the path (``|e| < settle_tolerance`` and ``|theta_dot| < 0.05 rad/s`` over
``settle_time``).  On return the drives hold the last command: the caller goes on with the next motion or a
controller at the next tick.
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np
from tqdm import tqdm

from urs6_pin.calibration.encoders import RateEstimator, zero_counts
from urs6_pin.conventions import GRAVITY_DOWN, leg_label
from urs6_pin.dynamics.feedforward import Feedforward
from urs6_pin.dynamics.friction import motor_friction
from urs6_pin.exceptions import MotionError, Urs6Error
from urs6_pin.inputs import angles6, finite_number
from urs6_pin.model.design import Design
from urs6_pin.model.kinematics import forward_kinematics
from urs6_pin.robot import Robot

__all__ = ["MotionGains", "DEFAULT_GAINS", "MotionResult", "move_joints", "minimum_jerk_path", "switch_off", "legs_text"]


@dataclass(frozen=True)
class MotionGains:
    """Joint PID gains of the guarded motions, the same on every motor: ``kp`` Nm/rad, ``kd`` Nm s/rad,
    ``ki`` Nm/(rad s), ``integral_limit`` Nm.  Defaults: a 10 Hz loop, damping 0.5, on the 1.6e-3 kg m^2
    the motors see at home, soft for slow motions (1 deg of error costs 0.1 Nm), its rates from the
    model-free filter (:class:`~urs6_pin.calibration.encoders.RateEstimator`, 40 Hz: the position
    controller's 15 Hz gains need its model-based observer); the gravity feedforward does most of the work."""
    kp: float = 6.0
    kd: float = 0.1
    ki: float = 30.0
    integral_limit: float = 0.1

    def __post_init__(self):
        for name in ("kp", "kd", "ki", "integral_limit"):
            object.__setattr__(self, name, finite_number(getattr(self, name), f"MotionGains.{name}",
                                                         nonnegative=True))


DEFAULT_GAINS = MotionGains()


@dataclass(frozen=True)
class MotionResult:
    """What a guarded motion did: ``theta`` (6,) rad, the angles read at the end; ``duration`` s of robot
    time; ``max_error`` (6,) rad, the largest tracking error of each motor; ``max_current`` (6,) A, the
    largest |current| commanded; ``path_time`` s, the path's duration ``T``; ``counts_low`` /
    ``counts_high`` (6,) int64, the lowest and highest counts each motor read over the last ``settle_time`` of
    the motion (the settled window, the last reading included): a motor whose counts toggled between two
    neighbours there sits on the edge between them."""
    theta: np.ndarray
    duration: float
    max_error: np.ndarray
    max_current: np.ndarray
    path_time: float
    counts_low: np.ndarray | None = None
    counts_high: np.ndarray | None = None


def minimum_jerk_path(theta0, theta1, duration: float, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(theta, theta_dot, theta_ddot)`` (6,) at time ``t`` (s) on the rest-to-rest minimum-jerk straight
    path from ``theta0`` to ``theta1`` (rad) of ``duration`` s (held at the ends outside it)."""
    d = np.asarray(theta1, dtype=float) - theta0
    if duration <= 0.0 or t >= duration:
        return np.array(theta1, dtype=float), np.zeros(6), np.zeros(6)
    x = max(t, 0.0) / duration
    s = x ** 3 * (10.0 - 15.0 * x + 6.0 * x * x)
    sd = 30.0 * x * x * (1.0 - x) ** 2 / duration
    sdd = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / duration ** 2
    return theta0 + s * d, sd * d, sdd * d


def switch_off(robot: Robot) -> None:
    """Zero currents (the drives off), best effort: what every guard does before it raises."""
    try:
        robot.command_currents(np.zeros(6))
    except Exception:   # noqa: BLE001  (the robot may be what failed; the guard's own error is the one to raise)
        pass


def _tqdm_disable(progress: bool | None) -> bool | None:
    """tqdm's ``disable`` for ``progress``: True shows the bar, False hides it, None shows it on a terminal."""
    return None if progress is None else not progress


def legs_text(legs) -> str:
    """``"leg 1 (index 0), leg 4 (index 3)"``."""
    return ", ".join(leg_label(int(i)) for i in legs)


def move_joints(robot: Robot, design: Design, theta_target, zero=None, speed: float = 0.3, *,
                gains: MotionGains = DEFAULT_GAINS, torque_margin: float = 0.2, max_error: float = 0.05,
                rate_limit: float | None = None, settle_tolerance: float = 3e-3, settle_time: float = 0.1,
                settle_timeout: float = 2.0, gravity=GRAVITY_DOWN, feedforward: Feedforward | None = None,
                guess=None, progress: bool | None = None, description: str = "move") -> MotionResult:
    """Move the motors to ``theta_target`` (6,) rad along the straight joint-space path (module docstring)
    at peak rate ``speed`` rad/s; ``zero``: the counts at theta = 0 (None: zeros); ``feedforward`` a
    :class:`Feedforward` of ``design`` to share (its gravity is used; else one is built with ``gravity``);
    ``guess``: the platform pose near the start (the first DKP's guess; default: the cold DKP).  Returns a
    :class:`MotionResult`; raises MotionError (drives off) on the first guard that fails.  ``progress``:
    a tqdm bar over robot time (None: on a terminal only)."""
    target = angles6(theta_target, "theta_target")
    speed = finite_number(speed, "speed", positive=True)
    torque_margin = finite_number(torque_margin, "torque_margin", positive=True)
    max_error = finite_number(max_error, "max_error", positive=True)
    rate_limit = 2.0 * speed + 0.3 if rate_limit is None else finite_number(rate_limit, "rate_limit", positive=True)
    lo, hi = design.limits.theta[:, 0], design.limits.theta[:, 1]
    outside = np.flatnonzero((target < lo) | (target > hi))
    if len(outside):
        raise MotionError(f"theta_target is beyond the stops of {legs_text(outside)} (design limits.theta_deg)",
                          legs=outside, time=robot.time)
    zero = np.zeros(6, dtype=np.int64) if zero is None else zero_counts(zero)
    ff = feedforward if feedforward is not None else Feedforward(design, gravity=gravity)
    dt = robot.dt
    kt = design.motor.torque_constant
    tau_peak = design.motor.peak_torque
    est = RateEstimator(dt, robot.counts_per_turn, zero)
    counts = np.asarray(robot.read_encoders())
    window = deque([counts], maxlen=max(1, int(round(settle_time / dt)) + 1))
    theta0, _ = est.update(counts)
    delta = np.abs(target - theta0).max()
    T = 1.875 * delta / speed
    t0 = robot.time
    integral = np.zeros(6)
    max_err = np.zeros(6)
    max_cur = np.zeros(6)
    zeros = np.zeros(6)
    settled_since = None
    n_total = int(math.ceil((T + settle_timeout) / dt))
    bar = tqdm(total=round(T + settle_time, 2), desc=description, unit="s robot time", leave=False,
               disable=_tqdm_disable(progress))
    pose = guess
    k = 0
    try:
        while True:
            t = robot.time - t0
            if k == 0:
                th, thd = est.theta, est.theta_dot
            else:
                counts = np.asarray(robot.read_encoders())
                window.append(counts)
                th, thd = est.update(counts)
            k += 1
            ref, ref_d, _ = minimum_jerk_path(theta0, target, T, t)
            e = ref - th
            bad = np.flatnonzero(np.abs(e) > max_error)
            if len(bad):
                i = bad[np.argmax(np.abs(e[bad]))]
                raise MotionError(f"{description}: {legs_text(bad)} off its path by {math.degrees(abs(e[i])):.3g} deg "
                                  f"at t = {t:.3f} s (limit {math.degrees(max_error):.3g} deg): blocked, pushed, or "
                                  "a wrong model or zero", legs=bad, time=robot.time)
            rate = est.smooth_rate
            fast = np.flatnonzero(np.abs(rate) > rate_limit)
            if len(fast):
                raise MotionError(f"{description}: {legs_text(fast)} turning at {np.abs(rate[fast]).max():.3g} rad/s, "
                                  f"beyond the limit {rate_limit:.3g} rad/s", legs=fast, time=robot.time)
            try:
                pose = forward_kinematics(design, th, guess=pose)
                g = ff.torques(pose, zeros, zeros, friction=False)
            except Urs6Error as err:
                raise MotionError(f"{description}: the model fails at theta = {np.degrees(th).round(2).tolist()} deg "
                                  f"({type(err).__name__}: {err})", legs=(), time=robot.time) from err
            integral = np.clip(integral + gains.ki * e * dt, -gains.integral_limit, gains.integral_limit)
            tau = g + motor_friction(design.motor, ref_d) + gains.kp * e + gains.kd * (ref_d - thd) + integral
            tau = np.clip(np.clip(tau, g - torque_margin, g + torque_margin), -tau_peak, tau_peak)
            cur = tau / kt
            max_err = np.maximum(max_err, np.abs(e))
            max_cur = np.maximum(max_cur, np.abs(cur))
            if t >= T:
                if np.abs(target - th).max() < settle_tolerance and np.abs(rate).max() < 0.05:
                    settled_since = t if settled_since is None else settled_since
                    if t - settled_since >= settle_time:
                        break
                else:
                    settled_since = None
                if t > T + settle_timeout:
                    worst = np.flatnonzero(np.abs(target - th) >= settle_tolerance)
                    raise MotionError(f"{description}: {legs_text(worst)} did not settle within "
                                      f"{math.degrees(settle_tolerance):.3g} deg of the target in {settle_timeout} s",
                                      legs=worst, time=robot.time)
            try:
                robot.command_currents(cur)
                robot.advance()
            except Urs6Error as err:
                raise MotionError(f"{description}: the robot failed at t = {t:.3f} s ({type(err).__name__}: {err})",
                                  time=robot.time) from err
            if k % 100 == 0:
                bar.update(round(min(100 * dt, max(0.0, T + settle_time - bar.n)), 2))
            if k > n_total + 10:                                       # pragma: no cover  (the timeout is above)
                raise MotionError(f"{description}: no end after {k} ticks", time=robot.time)
    except MotionError:
        switch_off(robot)
        raise
    finally:
        bar.close()
    w = np.array(window, dtype=np.int64)
    return MotionResult(theta=th.copy(), duration=robot.time - t0, max_error=max_err, max_current=max_cur,
                        path_time=T, counts_low=w.min(0), counts_high=w.max(0))
