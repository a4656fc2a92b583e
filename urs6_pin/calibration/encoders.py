"""Incremental encoders after homing: the robot whose counts read the design's theta, and the rates seen
through the counts.

An incremental encoder counts edges from wherever it was powered up, so its counts are the design's
motor angle plus an unknown offset per motor.  Homing (:func:`urs6_pin.calibration.homing.home`) finds
the *zero counts* ``zero`` (6,) int64: the counts each motor reads at theta = 0.  Then, with ``k =
counts_per_turn / (2 pi)``::

    counts - zero = floor(theta k)       (the ideal encoder of urs6_pin.robot.angles_to_counts)

and :class:`HomedRobot` is the :class:`~urs6_pin.robot.Robot` that reads ``counts - zero``: every
controller, which expects counts zeroed at home, runs on it unchanged.

:class:`RateEstimator` turns counts into angles and rates for the slow guarded motions of homing and
:mod:`urs6_pin.calibration.motion`, without a model (an alpha-beta tracking filter: the model-based
observer of the controllers sits in a layer above urs6_pin).
"""
from __future__ import annotations

import math

import numpy as np

from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import finite_number
from urs6_pin.robot import Robot, counts_to_angles

__all__ = ["HomedRobot", "RateEstimator", "zero_counts", "homed_angles"]


def zero_counts(zero, name: str = "zero") -> np.ndarray:
    """``zero`` as the (6,) int64 read-only array it must be (six integers, the counts at theta = 0); else
    InvalidInput naming ``name``."""
    a = np.asarray(zero)
    if (a.shape != (6,) or a.dtype == bool or not np.issubdtype(a.dtype, np.number) or not np.isfinite(a).all()
            or (a != np.round(a)).any()):
        raise InvalidInput(f"{name} must be 6 integers (the encoder counts at theta = 0, from homing), got {zero!r}")
    z = a.astype(np.int64)
    z.setflags(write=False)
    return z


def homed_angles(counts, zero, counts_per_turn: int) -> np.ndarray:
    """Motor angles (6,), rad, of encoder ``counts`` with zero counts ``zero`` (the controllers' reading:
    ``(counts - zero) 2 pi / counts_per_turn``, the lower edge of the count)."""
    return counts_to_angles(np.asarray(counts, dtype=np.int64) - zero, counts_per_turn)


_HOMED_OWN = ("_robot", "_zero")      # what a HomedRobot keeps itself; everything else is its robot's


class HomedRobot(Robot):
    """``robot`` seen through its zero counts ``zero`` (6,) (from :func:`urs6_pin.calibration.home`): its
    encoders read ``robot.read_encoders() - zero``, the counts of the design's theta, zeroed at home.
    Everything else is ``robot``'s: ``dt``, ``counts_per_turn``, ``time``, ``command_currents``, ``advance``,
    ``saturated``, and any other attribute, read or assigned (a simulator's ``platform_pose``,
    ``external_wrench``, ``at_stop``, ...), so a controller, a run log or a scene that uses a simulator's
    extras works on it unchanged.  ``robot`` and ``zero`` are read back as :attr:`robot` and :attr:`zero`."""


    def __init__(self, robot: Robot, zero):
        if not all(hasattr(robot, m) for m in ("read_encoders", "command_currents", "advance", "dt",
                                               "counts_per_turn")):
            raise InvalidInput(f"HomedRobot: robot must implement urs6_pin.robot.Robot, got {type(robot).__name__}")
        object.__setattr__(self, "_robot", robot)
        object.__setattr__(self, "_zero", zero_counts(zero))

    @property
    def robot(self) -> Robot:
        """The robot behind (its encoders read the raw counts)."""
        return self._robot

    @property
    def zero(self) -> np.ndarray:
        """The zero counts (6,) int64 (a copy)."""
        return self._zero.copy()

    @property
    def dt(self) -> float:
        return self._robot.dt

    @property
    def counts_per_turn(self) -> int:
        return self._robot.counts_per_turn

    @property
    def time(self) -> float:
        return self._robot.time

    @property
    def saturated(self) -> np.ndarray:
        return self._robot.saturated

    def read_encoders(self) -> np.ndarray:
        return self._robot.read_encoders() - self._zero

    def command_currents(self, currents) -> None:
        self._robot.command_currents(currents)

    def advance(self, dt: float | None = None) -> None:
        self._robot.advance(dt)

    def __getattr__(self, name):
        if name in _HOMED_OWN:                  # not yet set (copy, pickle): no recursion
            raise AttributeError(name)
        return getattr(self._robot, name)

    def __setattr__(self, name, value) -> None:
        if name in _HOMED_OWN or isinstance(getattr(type(self), name, None), property):
            raise AttributeError(f"HomedRobot.{name} is read-only")
        setattr(self._robot, name, value)

    def __repr__(self) -> str:
        return f"HomedRobot({self._robot!r}, zero={self._zero.tolist()})"


class RateEstimator:
    """Motor angles and rates from encoder counts, one tick at a time, for the guarded slow motions.

    Per motor an alpha-beta tracking filter of bandwidth ``bandwidth`` (rad/s, critically damped): it
    predicts the angle with the rate over ``dt`` and corrects angle and rate with the measured angle
    ``(counts - zero) 2 pi / counts_per_turn`` (plus half a count: the middle of the count, an unbiased
    reading).  Its rates lag by about ``2 / bandwidth`` s and carry a quantisation ripple of the order of
    ``bandwidth`` counts/s at low speed.  :meth:`update` returns ``(theta, theta_dot)`` (6,), rad and rad/s,
    the measured angle (not the filtered one) and the filtered rate, the loops' damping.  ``smooth_rate``:
    the rate low-passed again (first order, ``smoothing`` rad/s), what the guards and the contact tests
    compare with their thresholds (ripple about ``smoothing / bandwidth`` of the rate's)."""

    def __init__(self, dt: float, counts_per_turn: int, zero=None, bandwidth: float = 2.0 * math.pi * 40.0,
                 smoothing: float = 2.0 * math.pi * 4.0):
        self.dt = finite_number(dt, "dt", positive=True)
        self.scale = 2.0 * math.pi / int(counts_per_turn)
        self.zero = np.zeros(6, dtype=np.int64) if zero is None else zero_counts(zero)
        w = finite_number(bandwidth, "bandwidth", positive=True)
        if w * self.dt > 0.5:
            raise InvalidInput(f"bandwidth {w:.3g} rad/s is too high for dt = {self.dt:.3g} s (at most 0.5 / dt)")
        self._l1 = 2.0 * w * self.dt
        self._l2 = w * w * self.dt
        self._ls = finite_number(smoothing, "smoothing", positive=True) * self.dt
        if self._ls > 0.5:
            raise InvalidInput(f"smoothing {smoothing:.3g} rad/s is too high for dt = {self.dt:.3g} s (at most 0.5 / dt)")
        self.theta = None
        self.theta_dot = np.zeros(6)
        self.smooth_rate = np.zeros(6)
        self._x = None

    def angles(self, counts) -> np.ndarray:
        """The angles (6,), rad, of ``counts``: the middle of each count."""
        return (np.asarray(counts, dtype=np.int64) - self.zero + 0.5) * self.scale

    def update(self, counts) -> tuple[np.ndarray, np.ndarray]:
        th = self.angles(counts)
        if self._x is None:
            self._x = th.copy()
        else:
            self._x += self.dt * self.theta_dot
            e = th - self._x
            self._x += self._l1 * e
            self.theta_dot = self.theta_dot + self._l2 * e
            self.smooth_rate = self.smooth_rate + self._ls * (self.theta_dot - self.smooth_rate)
        self.theta = th
        return th, self.theta_dot.copy()
