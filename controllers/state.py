"""The state every controller of one tick shares: read once, computed once.

One control tick, top to bottom::

    encoder counts -> motor angles -> estimated rates -> warm DKP pose, K, J
        -> platform twist -> (on demand) motor-space dynamics M, C theta_dot + g, g
        -> control law -> QP limits -> currents -> drives

:class:`StateEstimator` does the first half each tick (``update(robot)``) into
one :class:`TickState` it owns and rewrites in place (preallocated arrays;
read-only for everyone else: copy what you keep).  Units SI, base frame,
twist ``[pdot, omega]`` (urs6_pin.conventions).

Angles: counts are turned into angles at the middle of their count interval
(``(counts + 0.5) * 2 pi / counts_per_turn``): an encoder that counts the
floor of the angle reads it without bias.

Rates: a model-based tracking observer per motor with a disturbance
state.  Each tick predicts the motor angles and rates over the period with
the acceleration the model gives for the torques applied, ``a = M^-1 (tau -
C theta_dot - g - tau_f)`` (``applied`` tells the estimator those torques;
the model is the tick's :meth:`TickState.dynamics`), plus an estimated
disturbance acceleration ``d`` (what the model does not know: an external
push, a contact), then corrects all three with the measured angle, ``e =
theta_m - theta_pred``: ``theta_hat += (2 w + w_d) dt e``, ``theta_dot_hat +=
(w^2 + 2 w w_d) dt e``, ``d += w^2 w_d dt e`` (poles at ``-w`` (twice) and
``-w_d``, ``w = velocity_bandwidth``,
default 2 pi 30 Hz, ``w_d = disturbance_bandwidth``, default 2 pi 0.5 Hz: slow, so that it takes up a steady push without taking the motion).  The disturbance state makes the rate unbiased under a
steady push (the model's acceleration is then wrong by the push's, and
without ``d`` the rate would be off by ``2 zeta a_push / w``).  Compared with
the usual encoder velocity estimator (``model_based=False``: no model, ``d``
then carries the whole acceleration), only the unmodelled part of the motion
goes through the observer's lag: that lag at the bandwidth made the
impedance about a far centre of compliance ring (the rotational mode of the
light platform sits near 40 Hz).  One count is 1.5 mrad; a plain difference
at 1 kHz would read 1.5 rad/s per count.

Pose: :class:`urs6_pin.model.kinematics.FastDKP` from the previous pose moved by
``dx = J^-1 K dtheta``, the first-order change the measured angle change
implies (K and J of the previous tick): it contains the count flips of the
encoders, which a prediction from the rates cannot know (on the shipped
design one count moves the DKP pose by up to 9 mrad about the tool), so at
most one Newton step is left (none in most ticks at rest); if it fails, the paper's 12-unknown DKP from the previous pose, then
a cold DKP from home; if all fail, :class:`~urs6_pin.exceptions.NoConvergence`
propagates to the controller, which acts safely (controllers.base).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numba
import numpy as np
import pinocchio as pin
from scipy.linalg.lapack import dgesv

from urs6_pin.conventions import GRAVITY_DOWN
from urs6_pin.dynamics.feedforward import Feedforward
from urs6_pin.dynamics.friction import motor_friction
from urs6_pin.exceptions import InvalidInput, NoConvergence, SingularConfiguration
from urs6_pin.inputs import as_float_array, as_pose, finite_number
from urs6_pin.model.design import Design
from urs6_pin.model.kinematics import DKPSolver, FastDKP, forward_kinematics, jacobians_diag
from urs6_pin.model.legs import check_serial_singularity

__all__ = ["TickState", "StateEstimator"]


@numba.njit
def _track(theta_hat, theta_dot, disturbance, accel, th, dt, w, wd):  # pragma: no cover  (compiled)
    """One tick of the rate observer (module docstring), in place, per motor:
    predict with the model's acceleration ``accel`` and the ``disturbance``,
    correct the angle, rate and disturbance with the measured angle ``th``.
    The arithmetic of the numpy form it replaces, in the same order."""
    k_angle = (2.0 * w + wd) * dt
    k_rate = (w * w + 2.0 * w * wd) * dt
    k_dist = w * w * wd * dt
    half_dt2 = 0.5 * dt * dt
    for i in range(6):
        a = accel[i] + disturbance[i]
        pred = theta_hat[i] + theta_dot[i] * dt + half_dt2 * a
        e = th[i] - pred
        theta_hat[i] = pred + k_angle * e
        theta_dot[i] += a * dt + k_rate * e
        disturbance[i] += k_dist * e


@dataclass
class TickState:
    """What one tick knows about the robot (see the module docstring).

    ``t`` s; ``counts`` (6,) int; ``theta`` (6,) rad; ``theta_dot`` (6,)
    rad/s (estimated); ``pose`` (pin.SE3, platform in the base frame, from the
    DKP); ``K_diag`` (6,) and ``J`` (6, 6) of ``K theta_dot = J xdot``;
    ``twist`` (6,) the platform twist ``J^-1 K theta_dot``; ``gravity`` (3,)
    m/s^2, base frame; ``dkp_iterations`` of the warm DKP (``-1``: it fell
    back to a full solve).  :meth:`dynamics` gives ``(M, bias, g)`` at this
    state, computed at most once a tick.

    The estimator's own scratch, as Pinocchio's ``Data``: overwritten every
    tick and handed to the law as it is (no copies in the 1 kHz tick); a law
    reads it and keeps copies of what it wants to keep (``pose.copy()``)."""
    t: float = 0.0
    counts: np.ndarray = field(default_factory=lambda: np.zeros(6, dtype=np.int64))
    theta: np.ndarray = field(default_factory=lambda: np.zeros(6))
    theta_dot: np.ndarray = field(default_factory=lambda: np.zeros(6))
    pose: pin.SE3 = field(default_factory=pin.SE3.Identity)
    K_diag: np.ndarray = field(default_factory=lambda: np.ones(6))
    J: np.ndarray = field(default_factory=lambda: np.eye(6))
    twist: np.ndarray = field(default_factory=lambda: np.zeros(6))
    gravity: np.ndarray = field(default_factory=lambda: np.array(GRAVITY_DOWN))
    dkp_iterations: int = 0
    _estimator: object = field(default=None, repr=False)
    _dynamics: tuple | None = field(default=None, repr=False)
    _friction: np.ndarray | None = field(default=None, repr=False)

    def begin_tick(self) -> None:
        """Forget the previous tick's dynamics and friction terms (the estimator calls this)."""
        self._dynamics = None
        self._friction = None

    def friction(self) -> np.ndarray:
        """The design's friction torques (6,), Nm, at the estimated rates
        (:func:`urs6_pin.dynamics.friction.motor_friction`; opposing the motion):
        computed at most once a tick, shared by the compensation, the rate
        observer and the momentum observer.  Read-only."""
        if self._friction is None:
            self._friction = motor_friction(self._estimator.design.motor, self.theta_dot)
        return self._friction

    def dynamics(self):
        """``(M (6, 6), bias (6,) = C theta_dot + g, g (6,))`` at this state
        (:meth:`urs6_pin.dynamics.feedforward.Feedforward.motor_dynamics`): computed at
        most once a tick, and with ``StateEstimator(dynamics_period=n)`` once
        every n ticks (the terms change with the pose and the rates, slowly
        at 1 kHz; the model-based rates and the gravity compensation then use
        terms at most n - 1 ticks old)."""
        if self._dynamics is None:
            self._dynamics = self._estimator.dynamics_terms(self)
        return self._dynamics


class StateEstimator:
    """Builds the :class:`TickState` of each tick from a :class:`urs6_pin.robot.Robot`.

    ``design``; ``dt`` the control period (s; default the robot's at the first
    update); ``gravity`` (3,) m/s^2 in the base frame, or a callable ``t ->
    (3,)`` (a base that moves: an accelerometer, or the passive arm's known
    pose); ``velocity_bandwidth`` rad/s of the rate observer; ``initial_pose``
    where the robot is at the first update (default home: the encoders are
    zeroed there); ``closed_loop`` the design's
    :class:`~urs6_pin.dynamics.closed_loop.ClosedLoopModel` to share (built
    when None).

    ``feedforward``: the estimator's
    :class:`~urs6_pin.dynamics.feedforward.Feedforward`, set to the tick's
    gravity by :meth:`update`; the one of the control loop, which the law may
    use between two updates too (the position controller's desired motion).
    Its results are fresh arrays; its views (``tree_state``) last until its
    next call."""

    def __init__(self, design: Design, *, dt: float | None = None, gravity=GRAVITY_DOWN,
                 velocity_bandwidth: float = 2 * math.pi * 30.0, initial_pose: pin.SE3 | None = None,
                 model_based: bool = True, disturbance_bandwidth: float = 2 * math.pi * 0.5,
                 dynamics_period: int = 4, closed_loop=None):
        self.design = design
        self.dt = None if dt is None else finite_number(dt, "dt", positive=True)
        if callable(gravity):
            self._gravity_of, self._gravity_constant = gravity, None
        else:
            g = as_float_array(gravity, "gravity", (3,), "3 numbers (base frame, m/s^2)")
            g.setflags(write=False)
            self._gravity_of, self._gravity_constant = (lambda t: g), g
        self.velocity_bandwidth = finite_number(velocity_bandwidth, "velocity_bandwidth", positive=True)
        self.disturbance_bandwidth = finite_number(disturbance_bandwidth, "disturbance_bandwidth", positive=True)
        self.model_based = bool(model_based)
        if not (isinstance(dynamics_period, (int, np.integer)) and dynamics_period >= 1):
            raise InvalidInput(f"dynamics_period must be an integer >= 1 (ticks), got {dynamics_period!r}")
        self.dynamics_period = int(dynamics_period)
        self.dkp = FastDKP(design)
        self.reference_dkp = DKPSolver(design)
        self.feedforward = Feedforward(design, closed_loop)
        self.state = TickState(_estimator=self)
        self._identity6 = np.eye(6)
        z = np.zeros(6)
        _track(z, z.copy(), z.copy(), z.copy(), z.copy(), 1e-3, 1.0, 1.0)   # compiled here, not in the first tick
        self._initial_pose = design.home if initial_pose is None else as_pose(initial_pose, "initial_pose")
        self._res = 2.0 * math.pi / design.motor.encoder_counts
        self.reset()

    def reset(self) -> None:
        """Forget the rates and the previous pose (the next update starts again)."""
        self._started = False
        self.state.pose = self._initial_pose.copy()        # the tick replaces it; never the kept one
        self.state.theta_dot[:] = 0.0
        self.state.twist[:] = 0.0
        self._disturbance = np.zeros(6)
        self._cached_dynamics = None
        self._gravity_set = None               # the gravity array last given to the feedforward
        self._jacobians_valid = False          # K, J of a previous tick, for the DKP's guess
        self._solved_here = False              # the last solve's K and J are at its pose, for these counts
        self._M_inv = None
        self._dynamics_age = 0
        self._theta_hat = np.zeros(6)
        self._accel = np.zeros(6)          # the model's motor accelerations for the coming period, rad/s^2 (ours)
        self._disturbance = np.zeros(6)    # estimated unmodelled acceleration, rad/s^2

    def angles(self, counts) -> np.ndarray:
        """Motor angles (6,), rad, at the middle of the count intervals."""
        return (np.asarray(counts, dtype=float) + 0.5) * self._res

    def update(self, robot) -> TickState:
        """Read the robot's encoders and time, and bring the tick state up to date."""
        s = self.state
        s.begin_tick()
        self._dynamics_age += 1
        t = float(robot.time)
        counts = robot.read_encoders()
        s.counts[:] = counts
        th = self.angles(counts)
        if not math.isfinite(th @ th):
            raise InvalidInput(f"encoder counts are not finite: {counts!r}")
        dt = self.dt or robot.dt
        if not self._started:
            self._theta_hat[:] = th
            s.theta_dot[:] = 0.0
            self._started = True
        else:
            # tracking observer: predict with the model's acceleration and the disturbance, correct with the angle
            _track(self._theta_hat, s.theta_dot, self._disturbance, self._accel, th, dt, self.velocity_bandwidth,
                   self.disturbance_bandwidth)
        self._accel[:] = 0.0
        dth = th - s.theta
        moved = bool(dth.any())                # a count changed (the angles are a function of the counts)
        s.theta[:] = th
        s.t = t
        # constant gravity: the same (read-only) array every tick; a callable's: a new array every tick (so the
        # owners of dynamics can tell a change by identity)
        g = self._gravity_constant
        s.gravity = g if g is not None else np.array(self._gravity_of(t), dtype=float)
        if s.gravity is not self._gravity_set:   # the same array while gravity is constant
            self.feedforward.gravity = self._gravity_set = s.gravity
        if moved or not self._solved_here:
            self._update_pose(s, th, dth, moved)
        else:
            # the same counts as the last solve, whose K and J are at its pose: the solve would return that
            # pose, K and J again, bit for bit, with no Newton step; only the rates below changed
            s.dkp_iterations = 0
        # platform twist: J xdot = K theta_dot
        _, _, tw, info = dgesv(s.J, s.K_diag * s.theta_dot, overwrite_a=0, overwrite_b=1)
        if info != 0:
            raise SingularConfiguration("J is singular at the measured pose (parallel singularity)")
        s.twist = tw
        return s

    def _update_pose(self, s: TickState, th, dth, moved: bool) -> None:
        """The warm DKP: ``s.pose``, ``s.K_diag``, ``s.J`` for the angles ``th``."""
        # warm DKP from the previous pose moved by the first-order change the measured angles imply, J dx = K
        # dtheta with the previous tick's K and J (the count flips included, which a prediction from the rates
        # cannot know): what is left for the Newton solve is second order, usually one step; no count changed:
        # the previous pose itself (what the step would give exactly)
        prev = s.pose
        guess = prev
        if self._jacobians_valid and moved:
            _, _, dx, info = dgesv(s.J, s.K_diag * dth, overwrite_a=0, overwrite_b=1)
            if info == 0:
                guess = pin.SE3(pin.exp3(dx[3:]) @ prev.rotation, prev.translation + dx[:3])
        self._solved_here = False
        try:
            dkp = self.dkp
            s.pose = dkp.solve(th, guess)
            s.dkp_iterations = dkp.iterations
            s.J = dkp.J
            s.K_diag = dkp.k_diagonal()
            # K and J at the pose returned, unless the last Newton step was accepted without evaluating the
            # residual again (FastDKP's residual is then exactly its tol): they are at the iterate before it
            at_pose = dkp.residual < dkp.tol
        except NoConvergence:
            try:
                s.pose = self.reference_dkp.solve(th, prev)
            except NoConvergence:
                s.pose = forward_kinematics(self.design, th)          # raises if nothing works
            s.dkp_iterations = -1
            K, J = jacobians_diag(self.design, s.pose, th)
            s.K_diag, s.J = K, J
            at_pose = False                    # not FastDKP's arithmetic: the next tick solves again
        self._jacobians_valid = True
        check_serial_singularity(s.K_diag, self.design.legs)
        self._solved_here = at_pose

    def dynamics_terms(self, state: TickState):
        """``(M, bias, g)`` for ``state`` (see :meth:`TickState.dynamics`),
        recomputed every ``dynamics_period`` ticks."""
        if self._cached_dynamics is None or self._dynamics_age >= self.dynamics_period:
            self._cached_dynamics = self.feedforward.motor_dynamics(state.pose, state.twist)
            self._M_inv = None                 # inverted when the rate observer first needs it
            self._dynamics_age = 0
        return self._cached_dynamics

    def applied(self, torques) -> None:
        """The motor torques (6,), Nm, applied from this tick to the next: the
        model's acceleration for them is the observer's prediction."""
        if not self.model_based:
            return
        s = self.state
        M, bias, _ = s.dynamics()
        if self._M_inv is None:                # once per dynamics update (every dynamics_period ticks)
            # LAPACK's gesv on the identity, as np.linalg.inv, without numpy's wrapper (a third of the time)
            _, _, M_inv, info = dgesv(M, self._identity6, overwrite_a=0, overwrite_b=0)
            if info != 0:
                raise SingularConfiguration("the motor-space mass matrix is singular")
            self._M_inv = np.ascontiguousarray(M_inv)     # C order as numpy's (the product below sums alike)
        tau = np.asarray(torques, dtype=float) - bias - s.friction()
        self._accel = self._M_inv @ tau
