"""Simulator of the robot with its motors, drives, encoders and end stops.

Physics: Pinocchio's constrained forward dynamics (``constraintDynamics``) on
the closed-loop model, semi-implicit Euler at ``dt / substeps`` (the physics
step ``physics_dt``), Baumgarte stabilisation of the six ball-joint closures,
and a *closure guard*: after every physics step the largest ball-joint gap is
measured, and whenever it exceeds ``closure_tolerance`` (default 1e-6 m) the
state is projected back onto the loop (DKP from the motor angles, warm from
the current pose; passive angles in closed form; ``v = G theta_dot``).  If the
projection fails (the motor angles have no assembly near the current pose: a
singularity was crossed) the simulator raises :class:`SimulationDiverged`
naming the cause.  ``project_every`` > 0 also projects every that many steps.

Actuation: each drive is a current loop (ideal: the current follows the
set-point) saturated at the drive's peak current; the motor makes
``torque_constant * current``, limited to the motor's peak torque; friction
(:func:`urs6_pin.dynamics.friction.motor_friction`, compiled with the drive's
bookkeeping in ``_joint_torques``) opposes the motion.

Encoders: incremental, ``counts_per_turn`` a turn in the positive theta
direction, with optional Gaussian noise (in counts) from a seeded generator
(runs are deterministic per seed).  The count of motor i is::

    counts_i = floor(theta_i * counts_per_turn / (2 pi) + noise) + encoder_zero_i

``encoder_zero`` (6,) int64, the counts that theta = 0 reads, is set when the
simulator is made (a power-up) and kept by :meth:`Simulator.reset` (a reset
moves the robot, not the counters): ``encoder_zero=None`` (the default) is 0,
counts zeroed at home (theta = 0) as every controller on the design's theta
expects; ``"power_up"`` makes the counts read 0 wherever the cranks are at
construction, as an incremental encoder does at power-up (``-floor(theta_0 *
counts_per_turn / (2 pi))``: the count edges stay where the disc has them);
``"random"`` draws it uniformly in ``[-counts_per_turn, counts_per_turn)``
from a generator of its own seeded by ``seed`` (a power-up anywhere, the noise
sequence unchanged); six integers give it.  A robot whose counts are not
zeroed at home is homed first (:func:`urs6_pin.calibration.home`) and run
through :class:`urs6_pin.calibration.HomedRobot`.

Initial configuration: at rest at the design's home, at ``initial_pose``, or
at the motor angles ``initial_theta`` (rad, within the stops: e.g. the
design's lower stops, where the robot rests after it fell unpowered), the
platform pose then by the cold DKP (continuation from home in joint space).

End stops: every motor has a rigid mechanical stop at each end of its range
(the design's ``limits.theta``), a unilateral constraint: when a step would
carry a motor past a stop, the stops touched push back with the torques
(>= 0 inwards, found by a small complementarity solve on the motor-space
inverse inertia) that put each of them exactly on its stop at the end of the
step: a perfectly inelastic impact, then contact for as long as the motor
is pushed outwards.  ``at_stop`` (6,) flags the motors that touched a stop
during the last :meth:`Simulator.advance`; ``stop_torques`` are the stops'
torques of the last physics step (Nm).

Environment: an ``external_wrench`` (the environment's wrench on the
platform, e.g. a person pushing it) and contact models (objects with
``wrench(sim) -> (6,)``, see :mod:`urs6_pin.sim.contact`) add wrenches on the
platform, all as ``[force, moment about P]`` in the base frame.  The
``external_wrench`` is checked when it is assigned (any sequence of 6 finite
numbers, N and Nm; else InvalidInput naming it) and reads back as the
simulator's own read-only array.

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

import numba
import numpy as np
import pinocchio as pin

from urs6_pin.conventions import GRAVITY_DOWN, leg_label
from urs6_pin.dynamics.closed_loop import ClosedLoopModel, gravity_motion, shared_closed_loop
from urs6_pin.dynamics.friction import motor_friction_compiled
from urs6_pin.exceptions import InvalidInput, NoConvergence, SimulationDiverged, UnreachablePose
from urs6_pin.inputs import angles6, as_float_array, as_pose, finite_number
from urs6_pin.model.design import Design
from urs6_pin.model.kinematics import forward_kinematics
from urs6_pin.robot import Robot

__all__ = ["Simulator", "BaseMotion", "SimulationDiverged", "MAX_SUBDIVISIONS"]

MAX_SUBDIVISIONS = 50        # parts a physics step may be split in (see Simulator._step)


@numba.njit
def _joint_torques(tau_m, v, motor_v, visc, coul, tau):  # pragma: no cover  (compiled; tested through Simulator)
    """``tau`` (nv,) = the motor torques ``tau_m`` (6,), Nm, less the friction
    (:func:`urs6_pin.dynamics.friction.motor_friction_scalar`, coefficients ``visc``, ``coul``;
    zero for none) at the motor rates ``v[motor_v]``, at the motor joints; zero elsewhere."""
    tau[:] = 0.0
    for i in range(6):
        j = motor_v[i]
        tau[j] = tau_m[i] - motor_friction_compiled(visc, coul, v[j])


@numba.njit
def _passes_a_stop(q, v, motor_q, motor_v, h, lo, hi):  # pragma: no cover  (compiled; tested through Simulator)
    """True if a step of ``h`` s at rates ``v`` carries a motor angle past its stop."""
    for i in range(6):
        nxt = q[motor_q[i]] + h * v[motor_v[i]]
        if nxt < lo[i] or nxt > hi[i]:
            return True
    return False


@dataclass
class BaseMotion:
    """Pose of the base frame in the world, ``pose(t) -> pin.SE3``; its
    acceleration is taken by central differences over ``fd_step`` seconds."""
    pose: Callable[[float], pin.SE3] = field(default=lambda t: pin.SE3.Identity())
    fd_step: float = 1e-3

    def acceleration(self, t: float) -> np.ndarray:
        """Acceleration (3,) of the base origin in the world frame, m/s^2."""
        p = [self.pose(t + k * self.fd_step).translation for k in (-1, 0, 1)]
        return (p[2] - 2 * p[1] + p[0]) / self.fd_step ** 2


class Simulator(Robot):
    """The robot, simulated.  Implements :class:`urs6_pin.robot.Robot`.

    ``closed_loop``: the design's :class:`ClosedLoopModel` to share (its
    parsed model is not built again; the simulator works on
    :meth:`ClosedLoopModel.with_own_data`, with its own scratch and Baumgarte
    gains), or None to build one."""

    def __init__(self, design: Design, dt: float = 1e-3, substeps: int = 1, *,
                 world_gravity=GRAVITY_DOWN, base_motion: BaseMotion | None = None,
                 encoder_noise: float = 0.0, seed: int = 0, baumgarte=(400.0, 40.0),
                 project_every: int = 0, closure_tolerance: float = 1e-6, initial_pose=None,
                 friction: bool = True, environment: Sequence = (), stops: bool = True,
                 max_step_angle: float = 0.01, closed_loop: ClosedLoopModel | None = None,
                 initial_theta=None, encoder_zero=None):
        dt = finite_number(dt, "dt", positive=True)
        if not (isinstance(substeps, (int, np.integer)) and substeps >= 1):
            raise InvalidInput(f"substeps must be an integer >= 1, got {substeps!r}")
        self.design = design
        self.dt = dt
        self.substeps = int(substeps)
        self.physics_dt = self.dt / self.substeps
        self.counts_per_turn = design.motor.encoder_counts
        # our own scratch and closures (their Baumgarte gains are set below), on a shared parse if given one
        self.clm = (ClosedLoopModel(design) if closed_loop is None
                    else shared_closed_loop(design, closed_loop).with_own_data())
        self.world_gravity = as_float_array(world_gravity, "world_gravity", (3,), "3 numbers (m/s^2)")
        self.model = self.clm.dynamics_model(self.world_gravity)    # our own: its gravity follows the base
        self.data = self.model.createData()
        self.clm.set_baumgarte(*baumgarte)
        pin.initConstraintDynamics(self.model, self.data, self.clm.constraint_models, self.clm.constraint_datas)
        self.base_motion = base_motion or BaseMotion()
        self.encoder_noise = finite_number(encoder_noise, "encoder_noise", nonnegative=True)
        self.rng = np.random.default_rng(seed)
        self.project_every = int(project_every)
        ct = math.inf if closure_tolerance == math.inf else finite_number(closure_tolerance, "closure_tolerance",
                                                                           positive=True)
        self.closure_tolerance = ct                # m; math.inf turns the closure guard off
        self.friction = friction
        self.environment = list(environment)
        self.external_wrench = np.zeros(6)
        self.stops = bool(stops)
        self.max_step_angle = finite_number(max_step_angle, "max_step_angle", positive=True)
        self._stop_lo, self._stop_hi = design.limits.theta[:, 0].copy(), design.limits.theta[:, 1].copy()
        self._kt = design.motor.torque_constant
        self._i_max = design.drive.peak_current
        self._tau_max = design.motor.peak_torque
        self._tau = np.zeros(self.model.nv)
        self._friction_coefficients = (float(design.motor.viscous_friction), float(design.motor.coulomb_friction))
        # the compiled kernels' first calls compile them (once per process): here, not in the first tick
        _joint_torques(np.zeros(6), np.zeros(self.model.nv), self.clm.motor_v, 0.0, 0.0, np.zeros(self.model.nv))
        _passes_a_stop(np.zeros(self.model.nq), np.zeros(self.model.nv), self.clm.motor_q, self.clm.motor_v, 0.0,
                       self._stop_lo, self._stop_hi)
        #: number of projections the closure guard made since the last reset
        self.projections = 0
        #: largest ball-joint gap seen since the last reset (before the guard's projections), m;
        #: measured only while the guard is on (a finite ``closure_tolerance``)
        self.max_closure_gap = 0.0
        if initial_theta is not None:
            if initial_pose is not None:
                raise InvalidInput("give initial_pose or initial_theta, not both")
            initial_pose = self._pose_of_theta(initial_theta)
        self.reset(design.home if initial_pose is None else initial_pose)
        self._encoder_zero = self._make_encoder_zero(encoder_zero, seed)

    def _pose_of_theta(self, theta) -> pin.SE3:
        """The platform pose (cold DKP) of motor angles ``theta`` (6,), rad, checked against the stops."""
        th = angles6(theta, "initial_theta")
        lo, hi = self._stop_lo, self._stop_hi
        out = np.flatnonzero((th < lo) | (th > hi))
        if len(out):
            i = int(out[0])
            raise InvalidInput(f"initial_theta: {leg_label(i)} at {math.degrees(th[i]):.6g} deg is beyond its stops "
                               f"[{math.degrees(lo[i]):.6g}, {math.degrees(hi[i]):.6g}] deg (design limits.theta_deg)")
        try:
            return forward_kinematics(self.design, th)
        except (NoConvergence, UnreachablePose) as e:
            raise InvalidInput(f"initial_theta {np.degrees(th).round(3).tolist()} deg: the robot has no assembly "
                               f"connected to home there ({e})") from None

    def _make_encoder_zero(self, zero, seed) -> np.ndarray:
        """The counts theta = 0 reads (module docstring), from the ``encoder_zero`` argument."""
        cpr = self.counts_per_turn
        if zero is None:
            z = np.zeros(6, dtype=np.int64)
        elif isinstance(zero, str) and zero == "power_up":
            z = -np.floor(self.theta * (cpr / (2.0 * math.pi))).astype(np.int64)
        elif isinstance(zero, str) and zero == "random":
            z = np.random.default_rng([int(seed), 18]).integers(-cpr, cpr, 6).astype(np.int64)
        else:
            a = np.asarray(zero)
            if (a.shape != (6,) or a.dtype == bool or not np.issubdtype(a.dtype, np.number)
                    or not np.isfinite(a).all() or (a != np.round(a)).any()):
                raise InvalidInput(f"encoder_zero must be None, 'power_up', 'random' or 6 integers (the counts that "
                                   f"theta = 0 reads), got {zero!r}")
            z = a.astype(np.int64)
        z.setflags(write=False)
        return z

    @property
    def encoder_zero(self) -> np.ndarray:
        """The counts (6,) int64 that theta = 0 reads (module docstring): what homing must find."""
        return self._encoder_zero.copy()

    # ------------------------------------------------------------- state
    def reset(self, pose, twist=None) -> None:
        """Put the robot at rest (or moving with ``twist``) at ``pose``; t = 0.  The encoders keep their
        ``encoder_zero`` (a reset moves the robot; only a new simulator is a power-up)."""
        self.q = self.clm.q_from_pose(as_pose(pose))
        self.v = np.zeros(self.model.nv) if twist is None else self.clm.v_from_twist(self.q, twist)
        self._checked_q = None                     # the q the closure guard last checked (see advance)
        self._vmax_of, self._vmax = None, 0.0      # max |v| of the v it was computed for (see _step)
        self._t = 0.0
        self._steps = 0
        self.currents = np.zeros(6)
        self.motor_torques = np.zeros(6)
        self.stop_torques = np.zeros(6)
        self._saturated = np.zeros(6, dtype=bool)
        self.torque_limited = np.zeros(6, dtype=bool)
        self.at_stop = np.zeros(6, dtype=bool)
        self.projections = 0
        self.max_closure_gap = 0.0
        self._update_gravity()

    @property
    def time(self) -> float:
        return self._t

    @property
    def saturated(self) -> np.ndarray:
        return self._saturated.copy()

    @property
    def gravity(self) -> np.ndarray:
        """Gravity (3,), m/s^2, in the base frame at the last physics step."""
        return self.model.gravity.linear.copy()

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

    @property
    def external_wrench(self) -> np.ndarray:
        """The environment's wrench on the platform (6,), ``[force N, moment
        about P Nm]``, base frame: the simulator's own read-only copy (assign
        a new value to change it)."""
        return self._external_wrench

    @external_wrench.setter
    def external_wrench(self, value) -> None:
        w = np.array(as_float_array(value, "external_wrench", (6,),
                                    "6 numbers [fx, fy, fz, mx, my, mz] (N, Nm; base frame, moment about P)"))
        w.setflags(write=False)
        self._external_wrench = w

    def constraint_residual(self) -> float:
        """Largest ball-joint gap, m: the distance between a link's tip and its
        ball centre (the drift of the closures; :meth:`ClosedLoopModel.closure_gap`)."""
        return self.clm.closure_gap(self.q)

    # --------------------------------------------------------- Robot API
    def read_encoders(self) -> np.ndarray:
        counts = self.theta * (self.counts_per_turn / (2.0 * math.pi))
        if self.encoder_noise > 0:
            counts = counts + self.rng.normal(0.0, self.encoder_noise, 6)
        return np.floor(counts).astype(np.int64) + self._encoder_zero

    def command_currents(self, currents) -> None:
        i = angles6(currents, "currents")
        self._saturated = np.abs(i) > self._i_max
        self.currents = np.clip(i, -self._i_max, self._i_max)

    def advance(self, dt: float | None = None) -> None:
        if dt is None:
            n = self.substeps
        else:
            dt = finite_number(dt, "dt", positive=True)
            n = max(1, int(round(dt / self.physics_dt)))
        self.at_stop[:] = False
        for _ in range(n):
            self._step()
        if self.closure_tolerance != math.inf:     # the state handed back satisfies the closure bound
            gap = self.constraint_residual()
            if gap > self.max_closure_gap:
                self.max_closure_gap = gap
            if gap > self.closure_tolerance:
                self._project(gap)
        self.q.setflags(write=False)               # replaced by the next step, never written in place
        self._checked_q = self.q

    # ------------------------------------------------------------ physics
    def _update_gravity(self) -> None:
        Rb = self.base_motion.pose(self._t).rotation
        g = Rb.T @ (self.world_gravity - self.base_motion.acceleration(self._t))
        self.model.gravity = gravity_motion(g)

    def _platform_wrench(self) -> np.ndarray:
        w = self._external_wrench                  # float (6,), read-only (the property's setter)
        if not self.environment:
            return w
        w = np.array(w, dtype=float)
        for env in self.environment:
            w += env.wrench(self)
        return w

    def _apply_stops(self, v: np.ndarray, h: float) -> np.ndarray:
        """The velocity ``v`` after the step, corrected by the end stops: the
        motors it would carry past a stop are put on it by stop torques
        ``tau_s`` (lower stop >= 0, upper <= 0), ``theta_dot += h M^-1 tau_s``
        on the loop (``M`` the motor-space inertia, ``v += h G M^-1 tau_s``)."""
        clm = self.clm
        if not _passes_a_stop(self.q, v, clm.motor_q, clm.motor_v, h,
                              self._stop_lo, self._stop_hi):
            if self.stop_torques.any():
                self.stop_torques = np.zeros(6)
            return v
        self.stop_torques = np.zeros(6)
        th = self.q[clm.motor_q]
        thd = v[clm.motor_v]
        nxt = th + h * thd
        engaged = (nxt < self._stop_lo) | (nxt > self._stop_hi)
        G = clm.velocity_map(self.q)
        Mt = pin.crba(self.model, self.data, self.q)
        Mt = np.triu(Mt) + np.triu(Mt, 1).T
        Minv = np.linalg.inv(G.T @ Mt @ G)
        upper = nxt > self._stop_hi
        face = np.where(upper, self._stop_hi, self._stop_lo)
        tau = np.zeros(6)
        for _ in range(12):                      # active set on at most six motors
            E = np.flatnonzero(engaged)
            tau[:] = 0.0
            if len(E):
                target = (face[E] - th[E]) / h                                # land exactly on the stop
                tau[E] = np.linalg.solve(h * Minv[np.ix_(E, E)], target - thd[E])
            pulling = engaged & np.where(upper, tau > 0, tau < 0)            # a stop cannot pull
            new = th + h * (thd + h * Minv @ tau)
            crossing = ~engaged & ((new < self._stop_lo - 1e-12) | (new > self._stop_hi + 1e-12))
            if not pulling.any() and not crossing.any():
                break
            engaged = (engaged & ~pulling) | crossing
            upper = np.where(crossing, new > self._stop_hi, upper)
            face = np.where(upper, self._stop_hi, self._stop_lo)
        self.stop_torques = tau
        self.at_stop |= tau != 0
        return v + h * (G @ (Minv @ tau))

    def _step(self) -> None:
        """One physics step of ``physics_dt``: the drive and motor torques are
        held over it; it is integrated in as many equal parts as keep every
        joint's turn per part below ``max_step_angle`` (fast motions: a stop
        impact, a fall through the workspace), so that the closures stay
        consistent."""
        tau_m = self._kt * self.currents
        self.torque_limited = np.abs(tau_m) > self._tau_max
        tau_m = np.minimum(np.maximum(tau_m, -self._tau_max), self._tau_max)
        self.motor_torques = tau_m
        if self.base_motion.pose is not BaseMotion.pose:
            self._update_gravity()
        vmax = self._vmax if self.v is self._vmax_of else np.abs(self.v).max()
        n = min(MAX_SUBDIVISIONS, 1 + int(vmax * self.physics_dt / self.max_step_angle))
        h = self.physics_dt / n
        for _ in range(n):
            self._integrate(h, tau_m)
        self._steps += 1
        if self.project_every and self._steps % self.project_every == 0:
            self._project(self.constraint_residual())

    def _integrate(self, h: float, tau_m: np.ndarray) -> None:
        """Semi-implicit Euler over ``h`` with motor torques ``tau_m`` (6,), Nm,
        friction, the environment's wrench, the end stops and the closure guard."""
        clm = self.clm
        tau = self._tau
        visc, coul = self._friction_coefficients if self.friction else (0.0, 0.0)
        _joint_torques(tau_m, self.v, clm.motor_v, visc, coul, tau)
        w = self._platform_wrench()
        if w.any():
            R = clm.platform_pose(self.q).rotation                   # free-flyer: LOCAL wrench about P
            tau[clm.platform_v] = np.concatenate([R.T @ w[:3], R.T @ w[3:]])
        a = pin.constraintDynamics(self.model, self.data, self.q, self.v, tau, clm.constraint_models,
                                   clm.constraint_datas)
        # the closure gap of the state at the start of the step, computed by constraintDynamics (unless it is
        # the state the last advance checked and handed back: q is replaced, never written in place)
        gap = 0.0 if self.q is self._checked_q else clm.closure_gap()
        if gap > self.max_closure_gap:
            self.max_closure_gap = gap
        if gap > self.closure_tolerance:
            self._project(gap)
            a = pin.constraintDynamics(self.model, self.data, self.q, self.v, tau, clm.constraint_models,
                                       clm.constraint_datas)
        v = self.v + h * a
        vmax = np.abs(v).max()                     # NaN if any is NaN
        if self.stops and math.isfinite(vmax):
            v_stopped = self._apply_stops(v, h)
            if v_stopped is not v:
                v = v_stopped
                vmax = np.abs(v).max()
        if not vmax <= 1e4:                        # non-finite or huge
            raise SimulationDiverged(f"simulation diverged at t = {self._t:.4f} s: non-finite or huge velocity "
                                     f"(max |v| = {vmax:.3g}); a singular configuration or an "
                                     "unstable contact", cause="velocity", time=self._t)
        self.v = v
        self._vmax, self._vmax_of = vmax, v        # the next step's subdivision reads it
        self.q = pin.integrate(self.model, self.q, h * v)
        self._t += h

    def _project(self, gap: float) -> None:
        """Put (q, v) back on the loop (:meth:`ClosedLoopModel.project`), the
        motors on a stop held where they are."""
        th = self.q[self.clm.motor_q]
        on_stop = (th <= self._stop_lo) | (th >= self._stop_hi) if self.stops else np.zeros(6, dtype=bool)
        try:
            q, v = self.clm.project(self.q, self.v, locked=self.clm.motor_v[on_stop], tol=1e-12)
        except NoConvergence as e:
            worst = int(np.argmax(np.abs(self.clm.constraint_residual(self.q)).reshape(6, 3).max(1)))
            raise SimulationDiverged(
                f"closure guard at t = {self._t:.4f} s: a ball joint is open by {gap:.3g} m ({leg_label(worst)}) "
                f"and the projection onto the loop failed ({e}): the robot is at a singularity",
                cause="closure", time=self._t) from None
        self.q, self.v = q, v
        self.projections += 1
