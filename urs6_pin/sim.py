"""Simulator of the robot with its motors, drives and encoders.

Physics: Pinocchio's constrained forward dynamics (``constraintDynamics``) on
the closed-loop model, semi-implicit Euler at ``dt / substeps``, Baumgarte
stabilisation of the six ball-joint closures and, optionally, an exact
projection of (q, v) back onto the loop every ``project_every`` physics steps.

Actuation: each drive is a current loop (ideal: the current follows the
set-point) saturated at the drive's peak current; the motor makes
``torque_constant * current``, limited to the motor's peak torque; friction
(viscous, and Coulomb smoothed as ``coulomb * tanh(theta_dot / 0.05 rad/s)``
so that the explicit integrator stays stable) opposes the motion.  Encoders
count ``counts_per_turn`` per turn, zeroed at home, with optional Gaussian
noise (in counts) from a seeded generator: runs are deterministic per seed.

Environment: an external wrench on the platform (``external_wrench``, e.g. a
person pushing it) and contact models (objects with ``wrench(sim) -> (6,)``,
see :mod:`urs6_pin.contact`) add wrenches on the platform, all as
``[force, moment about P]`` in the base frame.

Moving base: the base pose in the world follows ``base_motion`` (the passive
arm moved by a person).  The simulation runs in the base frame with the
effective gravity ``R_b^T (g_world - a_b)`` (a_b: acceleration of the base
origin); the base's angular velocity terms (centrifugal, Coriolis, Euler) are
neglected: for a hand-moved arm (|omega| < 1 rad/s) they are below 0.4 m/s^2
at the platform, against 9.8 m/s^2 of gravity.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np
import pinocchio as pin

from .closed_loop import ClosedLoopModel, STANDARD_GRAVITY
from .design import Design
from .exceptions import InvalidInput, Urs6Error
from .kinematics import as_pose
from .robot import Robot

__all__ = ["Simulator", "BaseMotion", "SimulationDiverged"]

COULOMB_SMOOTHING = 0.05   # rad/s


class SimulationDiverged(Urs6Error):
    """The physics produced a non-finite state (e.g. a singular configuration)."""


@dataclass
class BaseMotion:
    """Pose of the base frame in the world, ``pose(t) -> pin.SE3``; its
    acceleration is taken by central differences over ``h`` seconds."""
    pose: Callable[[float], pin.SE3] = field(default=lambda t: pin.SE3.Identity())
    h: float = 1e-3

    def acceleration(self, t: float) -> np.ndarray:
        """Acceleration (3,) of the base origin in the world frame, m/s^2."""
        p = [self.pose(t + k * self.h).translation for k in (-1, 0, 1)]
        return (p[2] - 2 * p[1] + p[0]) / self.h ** 2


class Simulator(Robot):
    """The robot, simulated.  Implements :class:`urs6_pin.robot.Robot`."""

    def __init__(self, design: Design, dt: float = 1e-3, substeps: int = 1, *,
                 world_gravity=(0.0, 0.0, -STANDARD_GRAVITY), base_motion: BaseMotion | None = None,
                 encoder_noise: float = 0.0, seed: int = 0, baumgarte=(400.0, 40.0),
                 project_every: int = 0, initial_pose=None, friction: bool = True,
                 environment: Sequence = ()):
        if not (dt > 0 and substeps >= 1):
            raise InvalidInput("dt must be > 0 and substeps >= 1")
        self.design = design
        self.dt = float(dt)
        self.substeps = int(substeps)
        self.h = self.dt / self.substeps
        self.counts_per_turn = design.motor.encoder_counts
        self.clm = ClosedLoopModel(design)
        self.model = self.clm.model
        self.data = self.model.createData()
        self.clm.set_baumgarte(*baumgarte)
        pin.initConstraintDynamics(self.model, self.data, self.clm.constraint_models, self.clm.constraint_datas)
        self.world_gravity = np.asarray(world_gravity, dtype=float)
        self.base_motion = base_motion or BaseMotion()
        self.encoder_noise = float(encoder_noise)
        self.rng = np.random.default_rng(seed)
        self.project_every = int(project_every)
        self.friction = friction
        self.environment = list(environment)
        self.external_wrench = np.zeros(6)
        self._kt = design.motor.torque_constant
        self._i_max = design.drive.peak_current
        self._tau_max = design.motor.peak_torque
        self._tau = np.zeros(self.model.nv)
        self.reset(design.home if initial_pose is None else initial_pose)

    # ------------------------------------------------------------- state
    def reset(self, pose, twist=None) -> None:
        """Put the robot at rest (or moving with ``twist``) at ``pose``; t = 0."""
        self.q = self.clm.q_from_pose(as_pose(pose))
        self.v = np.zeros(self.model.nv) if twist is None else self.clm.v_from_twist(self.q, twist)
        self._t = 0.0
        self._steps = 0
        self.currents = np.zeros(6)
        self.motor_torques = np.zeros(6)
        self._saturated = np.zeros(6, dtype=bool)
        self.torque_limited = np.zeros(6, dtype=bool)
        self._update_gravity()

    @property
    def time(self) -> float:
        return self._t

    @property
    def saturated(self) -> np.ndarray:
        return self._saturated.copy()

    @property
    def theta(self) -> np.ndarray:
        """True motor angles (6,), rad (what the encoders quantise)."""
        return self.q[self.clm.motor_q].copy()

    @property
    def theta_dot(self) -> np.ndarray:
        return self.v[self.clm.motor_v].copy()

    @property
    def platform_pose(self) -> pin.SE3:
        """True platform pose in the base frame."""
        return self.clm.platform_pose(self.q)

    @property
    def platform_twist(self) -> np.ndarray:
        """True platform twist [pdot, omega], base frame."""
        return self.clm.twist_from_platform_v(self.platform_pose, self.v[self.clm.platform_v])

    @property
    def base_pose(self) -> pin.SE3:
        """Pose of the base in the world at the current time."""
        return self.base_motion.pose(self._t)

    def constraint_residual(self) -> float:
        """Largest ball-joint gap, m (the drift of the closures)."""
        return float(np.abs(self.clm.constraint_residual(self.q)).max())

    # --------------------------------------------------------- Robot API
    def read_encoders(self) -> np.ndarray:
        counts = self.theta * (self.counts_per_turn / (2.0 * math.pi))
        if self.encoder_noise > 0:
            counts = counts + self.rng.normal(0.0, self.encoder_noise, 6)
        return np.floor(counts).astype(np.int64)

    def command_currents(self, currents) -> None:
        i = np.asarray(currents, dtype=float)
        if i.shape != (6,) or not np.isfinite(i).all():
            raise InvalidInput(f"currents must be 6 finite numbers (A), got {currents!r}")
        self._saturated = np.abs(i) > self._i_max
        self.currents = np.clip(i, -self._i_max, self._i_max)

    def advance(self, dt: float | None = None) -> None:
        n = self.substeps if dt is None else max(1, int(round(dt / self.h)))
        for _ in range(n):
            self._step()

    # ------------------------------------------------------------ physics
    def _update_gravity(self) -> None:
        Rb = self.base_motion.pose(self._t).rotation
        g = Rb.T @ (self.world_gravity - self.base_motion.acceleration(self._t))
        self.clm.set_gravity(g)

    def _platform_wrench(self) -> np.ndarray:
        w = self.external_wrench.copy()
        for env in self.environment:
            w += env.wrench(self)
        return w

    def _step(self) -> None:
        clm, h = self.clm, self.h
        tau_m = self._kt * self.currents
        self.torque_limited = np.abs(tau_m) > self._tau_max
        tau_m = np.clip(tau_m, -self._tau_max, self._tau_max)
        self.motor_torques = tau_m
        thd = self.v[clm.motor_v]
        if self.friction:
            m = self.design.motor
            tau_m = tau_m - m.viscous_friction * thd - m.coulomb_friction * np.tanh(thd / COULOMB_SMOOTHING)
        tau = self._tau
        tau[:] = 0.0
        tau[clm.motor_v] = tau_m
        w = self._platform_wrench()
        if w.any():
            R = pin.XYZQUATToSE3(self.q[clm.platform_q]).rotation      # free-flyer: LOCAL wrench about P
            tau[clm.platform_v] = np.concatenate([R.T @ w[:3], R.T @ w[3:]])
        if self.base_motion.pose is not BaseMotion.pose:
            self._update_gravity()
        a = pin.constraintDynamics(self.model, self.data, self.q, self.v, tau, clm.constraint_models,
                                   clm.constraint_datas)
        v = self.v + h * a
        if not np.isfinite(v).all() or np.abs(v).max() > 1e4:
            raise SimulationDiverged(f"simulation diverged at t = {self._t:.4f} s (non-finite or huge "
                                     "velocity): a singular configuration or an unstable contact")
        self.v = v
        self.q = pin.integrate(self.model, self.q, h * v)
        self._t += h
        self._steps += 1
        if self.project_every and self._steps % self.project_every == 0:
            self._project()

    def _project(self) -> None:
        """Put (q, v) back on the loop: DKP from the motor angles (warm from the
        current platform pose), closed-form passive angles, v = G theta_dot."""
        pose = self.clm.platform_pose(self.q)
        self.q = self.clm.q_from_theta(self.theta, pose)
        self.v = self.clm.velocity_map(self.q) @ self.v[self.clm.motor_v]
