"""Friction at the motor joints: the one law the simulator's plant and every
compensation (reference inverse dynamics, fast feedforward, observers) use.

    tau_friction(theta_dot) = viscous * theta_dot + coulomb * tanh(theta_dot / COULOMB_SMOOTHING)

in Nm, opposing the motion (the motors supply it; the plant subtracts it);
``viscous`` (Nm s/rad) and ``coulomb`` (Nm) are the design's
``motor.viscous_friction`` and ``motor.coulomb_friction``.  The Coulomb term is
smoothed over ``COULOMB_SMOOTHING`` rad/s (0.05 rad/s, 3 deg/s): the
simulator's explicit integrator stays stable with it, and a compensation
through it does not chatter around zero speed, where the encoders cannot tell
the sign of the motion anyway (one count per 1.5 mrad: at 1 kHz a rate below
1.5 rad/s reads as zero or one count per tick).

Three forms of the one law, tested equal: :func:`motor_friction` (arrays),
:func:`motor_friction_scalar` (floats) and :data:`motor_friction_compiled`
(that same function compiled by numba, for compiled per-motor loops).
"""
from __future__ import annotations

import math

import numba
import numpy as np

from urs6_pin.model.design import MotorData

__all__ = ["COULOMB_SMOOTHING", "motor_friction", "motor_friction_scalar", "motor_friction_compiled"]

COULOMB_SMOOTHING = 0.05   # rad/s
_INV_SMOOTHING = 1.0 / COULOMB_SMOOTHING


def motor_friction(motor: MotorData, theta_dot) -> np.ndarray:
    """Friction torques (6,), Nm, at motor rates ``theta_dot`` (6,), rad/s
    (see the module docstring); also works on (N, 6)."""
    thd = np.asarray(theta_dot, dtype=float)
    return motor.viscous_friction * thd + motor.coulomb_friction * np.tanh(thd * _INV_SMOOTHING)


def motor_friction_scalar(viscous: float, coulomb: float, rate: float) -> float:
    """The same law for one motor, on floats: ``viscous`` Nm s/rad,
    ``coulomb`` Nm, ``rate`` rad/s -> Nm.  For per-motor scalar code, where
    six numpy calls would cost more than the arithmetic; compiled loops call
    it as :data:`motor_friction_compiled`.  tests/test_dynamics.py checks
    both equal :func:`motor_friction`."""
    return viscous * rate + coulomb * math.tanh(rate * _INV_SMOOTHING)


#: :func:`motor_friction_scalar` compiled by numba (the same function object), for compiled
#: per-motor loops (the feedforward's leg kernel, the simulator's drive kernel)
motor_friction_compiled = numba.njit(motor_friction_scalar)
