"""Sensorless estimate of the external wrench on the platform: a
generalized-momentum observer in motor space (De Luca and Mattone, 2003),
the standard for sensorless contact and collision detection, and what a
backdrivable robot makes possible: the motors' currents and the model are
the force sensor.

Motor-space dynamics (urs6_pin.dynamics.feedforward.Feedforward.motor_dynamics)::

    M(theta) theta_ddot + n(theta, theta_dot) = tau - tau_f(theta_dot) + tau_ext,
    n = C theta_dot + g,   tau_ext = K J^-T w_ext

so the momentum ``p = M theta_dot`` obeys ``pdot = tau - tau_f - n + Mdot
theta_dot + tau_ext``.  The observer's residual

    r(t) = K_O [p(t) - p(0) - int_0^t (tau - tau_f - n + Mdot theta_dot + r) ds]

follows ``rdot = K_O (tau_ext - r)``: a first-order filter of the external
torques of bandwidth ``K_O`` (rad/s), with no acceleration measured.
Discretely, ``Mdot theta_dot dt`` is ``(M_k - M_{k-1}) theta_dot_k`` and the
torques of the interval are those commanded at its start.  The wrench on the
platform is ``w_ext = J^T K^-1 r`` (base frame, ``[force, moment about P]``,
the environment's wrench on the platform, urs6_pin.conventions).

Friction is the design's law (urs6_pin.dynamics.friction); any error in it, in the
masses or in the rate estimate appears in ``r``: it is an estimate, and its
errors against the simulator's true wrench are measured in the tests and
reported in the README.
"""
from __future__ import annotations

import numpy as np

from controllers.state import TickState
from urs6_pin.inputs import finite_number
from urs6_pin.model.design import Design

__all__ = ["MomentumObserver"]


class MomentumObserver:
    """Generalized-momentum observer (see the module docstring).

    ``gain`` K_O (rad/s): the bandwidth of the estimate; ``dt`` the control
    period (s); ``friction``: subtract the design's friction model."""

    def __init__(self, design: Design, gain: float = 40.0, dt: float = 1e-3, friction: bool = True):
        self.design = design
        self.gain = finite_number(gain, "gain", positive=True)
        self.dt = finite_number(dt, "dt", positive=True)
        self.friction = bool(friction)
        self.reset()

    def reset(self) -> None:
        """Start again at the next update (the estimate is zero there)."""
        self.residual = np.zeros(6)          # r, Nm: the external torques at the motors
        self.wrench = np.zeros(6)            # w_ext, [N, Nm]
        self._started = False
        self._integral = np.zeros(6)
        self._p0 = np.zeros(6)
        self._M_prev = None
        self._tau_prev = np.zeros(6)

    def update(self, state: TickState, torques) -> np.ndarray:
        """One tick: ``state`` of this tick, ``torques`` (6,) Nm the motors
        apply from now until the next tick.  Returns the wrench estimate."""
        M, bias, _ = state.dynamics()
        thd = state.theta_dot
        p = M @ thd
        if not self._started:
            self._p0 = p
            self._integral[:] = 0.0
            self._started = True
        else:
            tau_f = state.friction() if self.friction else 0.0
            self._integral += (self._tau_prev - tau_f - bias + self.residual) * self.dt + (M - self._M_prev) @ thd
            self.residual = self.gain * (p - self._p0 - self._integral)
        self._M_prev = M
        self._tau_prev = np.array(torques, dtype=float)
        self.wrench = state.J.T @ (self.residual / state.K_diag)
        return self.wrench
