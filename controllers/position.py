"""Position control (paper section 7.1, fig. 10): trajectory -> IKP -> joint
PID with anti-windup + dynamic feedforward -> QP limits -> currents.

Each tick the trajectory is sampled at ``robot.time``; one pass of the
estimator's :class:`urs6_pin.dynamics.feedforward.Feedforward` (the loop's one
model, at the tick state's gravity) at the desired motion gives the
desired motor angles, rates and the feedforward torques (inertia,
Coriolis, gravity of the tick state's gravity vector, friction: the closed-loop
dynamics, not the paper's constant average inertia).  The joint PID acts on
``e = theta_d - theta`` with the estimated rates; its integral stops
growing while the QP limits the torque of that motor (conditional
integration) and is clamped to ``JointGains.integral_limit`` Nm.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from controllers.base import Controller, Demand
from controllers.state import TickState
from urs6_pin.exceptions import InvalidInput
from urs6_pin.model.design import Design

__all__ = ["JointGains", "PositionController"]


@dataclass(frozen=True)
class JointGains:
    """Joint PID gains, the same on every motor: ``kp`` Nm/rad, ``kd`` Nm s/rad,
    ``ki`` Nm/(rad s), ``integral_limit`` Nm (the integral term's largest
    torque).  Defaults: a 15 Hz, damping 0.9 loop on the 1.6e-3 kg m^2 the
    motors see at home (the diagonal of M), stiff enough that 1 mrad of
    error (less than a count) costs 16 mNm."""
    kp: float = 16.0
    kd: float = 0.27
    ki: float = 160.0
    integral_limit: float = 0.2

    def __post_init__(self):
        from urs6_pin.inputs import finite_number
        for name in ("kp", "kd", "ki", "integral_limit"):        # InvalidInput naming the gain, kept as a float
            object.__setattr__(self, name, finite_number(getattr(self, name), f"JointGains.{name}",
                                                         nonnegative=True))


class PositionController(Controller):
    """Tracks ``trajectory`` (an object with ``sample(t) -> (pose, twist,
    twist_dot)``, e.g. :mod:`controllers.trajectory`) with a joint PID and the
    dynamic feedforward (``feedforward=False`` for the PID alone).  Other
    keywords as :class:`controllers.base.Controller`."""

    def __init__(self, design: Design, trajectory, *, gains: JointGains = JointGains(), feedforward: bool = True,
                 **kw):
        if not hasattr(trajectory, "sample"):
            raise InvalidInput("trajectory must have sample(t) -> (pose, twist, twist_dot)")
        self.trajectory = trajectory
        self.gains = gains
        self.use_feedforward = bool(feedforward)
        super().__init__(design, **kw)

    def reset_law(self) -> None:
        self.integral = np.zeros(6)
        self.desired_pose = None
        self.theta_desired = np.zeros(6)
        self.feedforward_torques = np.zeros(6)

    def control(self, s: TickState) -> Demand:
        pose_d, twist_d, twist_dot_d = self.trajectory.sample(s.t)
        ff = self.estimator.feedforward          # at this tick's gravity (StateEstimator.update)
        q, v, _ = ff.tree_state(pose_d, twist_d, twist_dot_d)
        motor_q, motor_v = ff.clm.motor_q, ff.clm.motor_v
        th_d, thd_d = q[motor_q].copy(), v[motor_v].copy()
        tau_ff = ff.virtual_power(ff.rnea(), None, friction=True) if self.use_feedforward else np.zeros(6)
        g = self.gains
        e = th_d - s.theta
        # conditional integration: not while the QP holds that motor at a limit (anti-windup)
        grow = ~self.saturated | (np.sign(e) != np.sign(self.integral))
        self.integral = np.where(grow, self.integral + e * self.dt, self.integral)
        if g.ki > 0:
            lim = g.integral_limit / g.ki
            np.clip(self.integral, -lim, lim, out=self.integral)
        tau = tau_ff + g.kp * e + g.kd * (thd_d - s.theta_dot) + g.ki * self.integral
        self.desired_pose, self.theta_desired, self.feedforward_torques = pose_d, th_d, tau_ff
        return Demand(torques=tau)

