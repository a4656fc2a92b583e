"""One tick of the torque QP: what the control law wants -> what the motors may do.

:class:`TorqueQP` owns the state of the layer (the torques last applied,
the i^2 t budgets, the backend's warm start).  Solving and committing are
separate, as ruckig's ``update`` and ``pass_to_input`` are:

* :meth:`TorqueQP.solve_torques` / :meth:`TorqueQP.solve_wrench` read the
  state and never change it (only the backend's warm start moves): a solve
  called to inspect an answer uses up nothing, and two solves in a row give
  the same answer;
* :meth:`TorqueQP.applied` is told the torques actually applied this tick
  (normally the answer just solved; the controller calls it after
  commanding them): they become the previous torques of the rate limit and
  advance the i^2 t budgets by ``dt``;
* :meth:`TorqueQP.build_torques` / :meth:`TorqueQP.build_wrench` return the
  tick's QP as a ``qpsolvers.Problem`` without solving it (mink's
  ``build_ik``).

One solve, on the limits given (``limits=[...]``, default
:func:`~controllers.qp.limits.default_limits`):

1. the absolute limits (motor and drive i^2 t, drive voltage, collaborative
   force) give a box and inequalities;
2. the *anchor*, a point known to satisfy every limit: the previous torques
   clipped to this tick's box, scaled towards zero if that breaks an
   inequality (zero is always feasible, the set is convex); the relative
   limits (the torque-rate interval ``tau_prev +- rate dt`` of each motor)
   are widened just enough to hold it (not at all, normally);
3. the closed-form unconstrained answer (the demand, or ``K J^-T w``); if it
   satisfies every limit it is returned unchanged (no QP);
4. else the stacked QP (objective -> H, c; limits -> G, h and bounds) goes to
   the persistent backend; its answer is checked against every limit
   (excess <= 1e-6 is repaired by a scaled saturation from the anchor,
   more is a failure);
5. on failure, a late answer or a violation: the fallback, the largest step
   from the anchor towards the unconstrained answer that satisfies every
   limit (``status`` FALLBACK, ``reason`` says why).
"""
from __future__ import annotations

import enum
import math
import time

import numba
import numpy as np
import qpsolvers

import urs6_pin
from urs6_pin.exceptions import InvalidInput

from .feasibility import is_feasible, scaled_saturation
from .limits import (
    DEFAULT_REVERSAL_TIME,
    ForceLimit,
    Limit,
    ThermalLimit,
    TorqueRateLimit,
    VoltageLimit,
    binding,
    default_limits,
    stack_limits,
)
from .objectives import TorqueTracking, WrenchTracking, condition, stack_objectives
from .solvers import Backend, BackendResult, QPProblem, make_backend

__all__ = ["TorqueQP", "TorqueQPResult", "TorqueQPStatus", "TickData", "DEFAULT_REVERSAL_TIME", "ACCEPT_TOL",
           "ACTIVE_TOL"]

#: a backend answer exceeding a limit by more than this (Nm, or N for the force rows) is a failure
ACCEPT_TOL = 1e-6
#: the backend sees the inequalities ``G tau <= h`` tightened by this factor, so that its answers (exact to
#: rounding on the active rows) land inside the true ones without a repair step; boxes are clipped instead
_INNER = 1.0 - 1e-9
#: a limit counts as binding (``active``, ``saturated``) within this distance (Nm, or N)
ACTIVE_TOL = 1e-7
#: the keywords that build the default limits (TorqueQP passes them to default_limits)
_LIMIT_KEYWORDS = ("motor_peak_time", "drive_peak_time", "foldback", "torque_rate", "force_limit", "force_directions",
                   "bus_voltage", "winding_resistance")


class TorqueQPStatus(enum.Enum):
    """How a tick's torques were found (``TorqueQPResult.status``)."""
    #: no limit binds: the demand itself, in closed form, without a QP
    UNCONSTRAINED = "unconstrained"
    #: a limit binds: the backend's answer, checked against every limit
    OPTIMAL = "optimal"
    #: the backend failed, was late or answered beyond a limit (``TorqueQPResult.reason``): the scaled
    #: saturation from the anchor, within every limit
    FALLBACK = "fallback"


class TickData:
    """What the objectives and limits read during one tick (owned and
    overwritten by :class:`TorqueQP`): the demand (``tau_desired`` Nm or
    ``wrench_desired`` [N, Nm]), ``K_diag`` (6,) and ``J`` (6, 6),
    ``wrench_map`` = ``J^T K^-1`` (w = wrench_map @ tau; computed when first
    read, None without jacobians), ``theta_dot`` (6,) rad/s, ``previous``
    (6,) Nm the torques last applied (:meth:`TorqueQP.applied`), ``anchor``
    (6,) Nm a point satisfying every limit, ``dt`` s.  Read-only for the
    objectives and limits."""

    __slots__ = ("tau_desired", "wrench_desired", "K_diag", "J", "_wrench_map", "theta_dot", "previous", "anchor",
                 "dt")

    def __init__(self, dt: float):
        self.tau_desired = self.wrench_desired = self.K_diag = self.J = self._wrench_map = None
        self.theta_dot = np.zeros(6)
        self.previous = np.zeros(6)
        self.anchor = np.zeros(6)
        self.dt = dt

    def set_jacobians(self, K_diag, J) -> None:
        """This tick's ``K_diag`` (6,) and ``J`` (6, 6), or None and None."""
        self.K_diag, self.J, self._wrench_map = K_diag, J, None

    @property
    def wrench_map(self):
        """``J^T K^-1`` (6, 6) of this tick's jacobians, or None."""
        M = self._wrench_map
        if M is None and self.J is not None:
            M = self._wrench_map = self.J.T / self.K_diag
        return M

    @wrench_map.setter
    def wrench_map(self, M) -> None:
        self._wrench_map = M


class TorqueQPResult:
    """One tick's answer.

    ``torques`` (6,) Nm to apply; ``currents`` (6,) A (= torques / kt);
    ``saturated`` (6,) bool, motors sitting at a box limit (all False when
    the demand passed unchanged); ``status`` a :class:`TorqueQPStatus`;
    ``reason`` why it fell back, for a person ("late", the backend's own
    word, "solution exceeds a bound by 2e-05 Nm"...; "" unless FALLBACK);
    ``fallback`` (``status is TorqueQPStatus.FALLBACK``); ``active`` names
    of the binding limits (``"motor"``, ``"drive"``, ``"voltage"``,
    ``"force"``, ``"rate"``; computed when first read); ``rate_relaxed`` (an
    absolute limit moved past the previous torques by more than one rate
    step, so a motor's rate interval was widened to reach the anchor; the
    hard limit wins); ``solve_time`` (s, the whole call); ``iterations`` of
    the backend (0 without a QP, -1 unknown)."""

    __slots__ = ("torques", "currents", "saturated", "status", "reason", "fallback", "rate_relaxed", "solve_time",
                 "iterations", "_parts", "_active")

    def __init__(self, torques, currents, saturated, status: TorqueQPStatus, reason: str, rate_relaxed, solve_time,
                 iterations, parts=None):
        self.torques, self.currents, self.saturated = torques, currents, saturated
        self.status, self.reason, self.fallback = status, reason, status is TorqueQPStatus.FALLBACK
        self.rate_relaxed, self.solve_time, self.iterations = rate_relaxed, solve_time, iterations
        self._parts, self._active = parts, None if parts else ()

    @property
    def active(self) -> tuple[str, ...]:
        """Names of the limits binding at ``torques`` (within ACTIVE_TOL)."""
        if self._active is None:
            self._active = binding(self.torques, self._parts, ACTIVE_TOL)
            self._parts = None
        return self._active

    def __repr__(self) -> str:
        why = f", reason={self.reason!r}" if self.reason else ""
        return (f"TorqueQPResult(torques={np.array2string(self.torques, precision=4)}, status={self.status.name}"
                f"{why}, active={self.active})")


@numba.njit
def _within(x, lb, ub, prev, step):  # pragma: no cover  (compiled; tested through TorqueQP)
    """True if ``lb <= x <= ub`` and ``|x - prev| <= step`` for every motor (the
    boxes and one rate step; NaN fails): the common tick's test in one call."""
    for i in range(x.shape[0]):
        xi = x[i]
        if not (lb[i] <= xi and xi <= ub[i] and abs(xi - prev[i]) <= step):
            return False
    return True


@numba.njit
def _jacobians_fault(K_diag, J):  # pragma: no cover  (compiled; tested through TorqueQP)
    """0 if K_diag and J are usable, 1 if an entry of K_diag is zero, 2 if an entry is not finite."""
    for i in range(K_diag.shape[0]):
        if K_diag[i] == 0.0:
            return 1
    for i in range(K_diag.shape[0]):
        if not math.isfinite(K_diag[i]):
            return 2
    for i in range(J.shape[0]):
        for j in range(J.shape[1]):
            if not math.isfinite(J[i, j]):
                return 2
    return 0


_NONE_SATURATED = np.zeros(6, dtype=bool)
_NONE_SATURATED.flags.writeable = False
_UNCONSTRAINED, _OPTIMAL, _FALLBACK = TorqueQPStatus.UNCONSTRAINED, TorqueQPStatus.OPTIMAL, TorqueQPStatus.FALLBACK


def _vec6(x, what: str, copy: bool = True) -> np.ndarray:
    """``x`` as a finite (6,) float array: a copy unless ``copy=False`` (for
    what is only read during the call)."""
    v = np.array(x, dtype=float) if copy else np.asarray(x, dtype=float)
    if v.shape != (6,):
        raise InvalidInput(f"{what} must have shape (6,), got {v.shape}")
    if not math.isfinite(v @ v) and not np.isfinite(v).all():      # the cheap test first (it may overflow)
        raise InvalidInput(f"{what} must be finite, got {v}")
    return v


def _checked_limits(limits, dt: float) -> list:
    """The limits as a list, each a :class:`Limit`, names unique, built for ``dt``."""
    try:
        out = list(limits)
    except TypeError:
        raise InvalidInput(f"limits must be a list of controllers.qp.Limit, got {type(limits).__name__}") from None
    names = set()
    for lim in out:
        if not isinstance(lim, Limit):
            raise InvalidInput(f"limits must be controllers.qp.Limit objects, got {type(lim).__name__}")
        if lim.name in names:
            raise InvalidInput(f"two limits are named {lim.name!r}: TorqueQPResult.active could not tell them apart")
        names.add(lim.name)
        if lim.dt is not None and not math.isclose(lim.dt, dt, rel_tol=1e-9):
            raise InvalidInput(f"the {lim.name!r} limit was built for dt = {lim.dt:g} s but this TorqueQP ticks at "
                               f"dt = {dt:g} s: build the limits with the TorqueQP's dt")
    return out


class TorqueQP:
    """The QP limit layer: six motor torques per tick within every limit.

    ``solver``: ``"daqp"`` (default), ``"osqp"``, ``"proxqp"``,
    ``"qpsolvers:<name>"`` or a :class:`~controllers.qp.solvers.Backend`;
    ``solver_options`` go to the named backend.

    ``limits``: a list of :class:`~controllers.qp.limits.Limit` (each with
    its own name; those built for a tick, the thermal and rate limits, for
    this ``dt``), or None for :func:`~controllers.qp.limits.default_limits`
    built from these keywords (giving both is an error; the reasons for the
    defaults are in the package docstring):

    * ``motor_peak_time`` (2 s) and ``drive_peak_time`` (2 s): i^2 t budgets
      between the continuous and the peak current of the motor
      (``design.motor``: 1 Nm / 2.5 Nm at ``kt``) and of the drive
      (``design.drive``: 10 A / 20 A); ``foldback`` (0.1) the last fraction
      of a budget over which the limit folds back to continuous;
    * ``torque_rate`` (Nm/s; None: ``2 peak / DEFAULT_REVERSAL_TIME``,
      500 Nm/s = 0.5 Nm per 1 ms tick for the shipped motor; math.inf: none);
    * ``force_limit`` (N; None: off): ``|F| <= force_limit`` for the force part
      of ``J^T K^-1 tau``, over ``force_directions`` (icosphere level or (k, 3)
      unit vectors; default the 42 directions, alpha 20.9 deg);
    * ``bus_voltage`` (V) and ``winding_resistance`` (Ohm), both or neither
      (default off): ``R |i| + kt |theta_dot| <= V_bus``.

    ``time_budget`` (s; None: dt / 2; math.inf: none): a backend answer
    later than this is discarded for the fallback (the budget is also given
    to DAQP and OSQP as their time limit).  ``torque_weights`` (6,) and
    ``wrench_weights`` (6,) weight the two tracking objectives (defaults:
    ones; forces 1, moments 1/r^2 with r the platform radius).  ``dt`` (1e-3
    s) is the tick: :meth:`applied` accounts for torques held for dt.

    The limits are reachable as ``qp.limits`` (all, in order) and by kind:
    ``qp.motor_thermal``, ``qp.drive_thermal``, ``qp.voltage``, ``qp.force``,
    ``qp.rate`` (None when absent).
    """

    def __init__(self, design, solver="daqp", *, limits=None, dt: float = 1e-3,
                 motor_peak_time: float | None = None, drive_peak_time: float | None = None,
                 foldback: float | None = None, torque_rate: float | None = None, force_limit: float | None = None,
                 force_directions=None, bus_voltage: float | None = None, winding_resistance: float | None = None,
                 time_budget: float | None = None, torque_weights=None, wrench_weights=None,
                 solver_options: dict | None = None):
        dt = float(dt)
        if not (dt > 0 and math.isfinite(dt)):
            raise InvalidInput(f"dt must be a positive number of seconds, got {dt}")
        self.design, self.dt = design, dt
        self.torque_constant = float(design.motor.torque_constant)
        values = (motor_peak_time, drive_peak_time, foldback, torque_rate, force_limit, force_directions, bus_voltage,
                  winding_resistance)
        given = {k: v for k, v in zip(_LIMIT_KEYWORDS, values) if v is not None}
        if limits is None:
            limits = default_limits(design, dt, **given)
        elif given:
            raise InvalidInput(f"give the limits either as limits=[...] or by keywords, not both (got limits= and "
                               f"{', '.join(sorted(given))})")
        self.limits: list = _checked_limits(limits, dt)
        self._absolute = [lim for lim in self.limits if not lim.relative]
        self._relative = [lim for lim in self.limits if lim.relative]
        # the common tick's test needs no anchor when the only relative limits are torque-rate intervals: a demand
        # within a rate step of the previous torques is inside them whatever the anchor (None: no such shortcut)
        if not self._relative:
            self._quick_step = math.inf
        elif all(isinstance(lim, TorqueRateLimit) for lim in self._relative):
            self._quick_step = min(lim.step for lim in self._relative)
        else:
            self._quick_step = None
        self._needing_jacobians = [lim.name for lim in self.limits if lim.needs_jacobians]
        self._needing_theta_dot = [lim.name for lim in self.limits if lim.needs_theta_dot]

        def first(kind, name=None):
            return next((lim for lim in self.limits if isinstance(lim, kind) and name in (None, lim.name)), None)
        self.motor_thermal = first(ThermalLimit, "motor")
        self.drive_thermal = first(ThermalLimit, "drive")
        self.voltage, self.force, self.rate = first(VoltageLimit), first(ForceLimit), first(TorqueRateLimit)

        self.time_budget = dt / 2 if time_budget is None else float(time_budget)
        if not self.time_budget > 0:
            raise InvalidInput(f"time_budget must be positive (math.inf for none), got {time_budget}")
        opts = dict(solver_options or {})
        if isinstance(solver, str) and solver in ("daqp", "osqp") and math.isfinite(self.time_budget):
            opts.setdefault("time_limit", self.time_budget)
        self.backend: Backend = make_backend(solver, **opts)
        if wrench_weights is None:
            r = float(np.linalg.norm(design.c_platform, axis=1).mean())
            wrench_weights = [1.0, 1.0, 1.0, 1 / r ** 2, 1 / r ** 2, 1 / r ** 2]
        self.torque_objective = TorqueTracking(torque_weights)
        self.wrench_objective = WrenchTracking(wrench_weights)
        self._tick = TickData(dt)
        self._prev = np.zeros(6)
        self._zero = np.zeros(6)
        # compiled here, not in the first tick: for the boxes as a limit's own read-only arrays and as computed ones
        frozen = self._zero.copy()
        frozen.flags.writeable = False
        for box in (self._zero, frozen):
            _within(self._zero, box, box, self._zero, 0.0)
        eye = np.eye(6)
        for J in (eye, eye.T):                 # J as the estimator's DKP holds it (its transpose's view) and as given
            _jacobians_fault(self._zero + 1.0, J)

    # ------------------------------------------------------------------ state
    def reset(self) -> None:
        """Cold start: previous torques zero, budgets full, no warm start."""
        self._prev[:] = 0.0
        for lim in self.limits:
            lim.reset()
        self.backend.reset()

    @property
    def previous_torques(self) -> np.ndarray:
        """The torques (6,) Nm last given to :meth:`applied` (zero after reset)."""
        return self._prev.copy()

    def applied(self, torques) -> None:
        """Commit one tick: ``torques`` (6,) Nm were applied (normally the
        ``torques`` of this tick's solve, once the drives were commanded) and
        are held for ``dt``.  They become the previous torques of the rate
        limit, and every limit accounts for them (the i^2 t budgets advance).
        The one call that changes the layer's state; call it once a tick."""
        x = np.asarray(torques, dtype=float)
        if x.shape != (6,):
            raise InvalidInput(f"torques must have shape (6,), got {x.shape}")
        if not math.isfinite(x @ x) and not np.isfinite(x).all():      # the cheap test first (it may overflow)
            raise InvalidInput(f"torques must be finite, got {x}")
        prev = self._prev
        np.copyto(prev, x)                 # our own copy: the caller may write into its array
        dt = self.dt
        for lim in self.limits:
            lim.advance(prev, dt)

    # ------------------------------------------------------------------ ticks
    def solve_torques(self, tau_desired, theta_dot=None, *, jacobians=None) -> TorqueQPResult:
        """Track desired joint torques ``tau_desired`` (6,) Nm within the limits.
        ``theta_dot`` (6,) rad/s is used by the voltage limit (required then);
        ``jacobians=(K_diag (6,), J (6, 6))`` at the current pose, required by
        the force limit.  Changes no state (see :meth:`applied`)."""
        t0 = time.perf_counter()
        self._torque_tick(tau_desired, theta_dot, jacobians)
        return self._solve(self.torque_objective, t0)

    def solve_wrench(self, wrench_desired, pose=None, theta=None, theta_dot=None, *,
                     jacobians=None) -> TorqueQPResult:
        """Track a desired actuation wrench ``[force N, moment about P Nm]``
        (base axes, acting on the platform) within the limits, in the weighted
        norm of ``w = J^T K^-1 tau``.  The jacobians come from ``pose`` and
        ``theta`` (``urs6_pin.jacobians``) unless given as
        ``jacobians=(K_diag (6,), J (6, 6))``.  Changes no state (see
        :meth:`applied`)."""
        t0 = time.perf_counter()
        self._wrench_tick(wrench_desired, pose, theta, theta_dot, jacobians)
        return self._solve(self.wrench_objective, t0)

    def build_torques(self, tau_desired, theta_dot=None, *, jacobians=None) -> qpsolvers.Problem:
        """The QP :meth:`solve_torques` would hand its backend for these
        arguments, not solved, as a ``qpsolvers.Problem`` (P, q the objective,
        scaled to mean(diag P) = 1 and conditioned; G, h the inequalities
        tightened by 1e-9 as the backend sees them; lb, ub the boxes of every
        limit, the torque-rate interval about the previous torques included).
        Built even when nothing binds (``solve_torques`` then returns the
        demand without a QP: the problem's minimiser).  Changes no state."""
        self._torque_tick(tau_desired, theta_dot, jacobians)
        return self._build(self.torque_objective)

    def build_wrench(self, wrench_desired, pose=None, theta=None, theta_dot=None, *,
                     jacobians=None) -> qpsolvers.Problem:
        """The QP of :meth:`solve_wrench`, as :meth:`build_torques` gives that of :meth:`solve_torques`."""
        self._wrench_tick(wrench_desired, pose, theta, theta_dot, jacobians)
        return self._build(self.wrench_objective)

    # ------------------------------------------------------------------ one tick's data
    def _torque_tick(self, tau_desired, theta_dot, jacobians) -> None:
        tick = self._tick
        tick.tau_desired = _vec6(tau_desired, "tau_desired")     # a copy: it may be returned as the torques
        self._set_theta_dot(theta_dot)
        if jacobians is not None:
            self._set_jacobians(jacobians)
        elif self._needing_jacobians:
            raise InvalidInput(f"the {' and '.join(self._needing_jacobians)} limit needs the platform's jacobians: "
                               "pass jacobians=(K_diag, J)")
        else:
            tick.set_jacobians(None, None)

    def _wrench_tick(self, wrench_desired, pose, theta, theta_dot, jacobians) -> None:
        self._tick.wrench_desired = _vec6(wrench_desired, "wrench_desired", copy=False)    # only read
        self._set_theta_dot(theta_dot)
        if jacobians is None:
            if pose is None:
                raise InvalidInput("solve_wrench needs a pose (and theta) or jacobians=(K_diag, J)")
            K, J = urs6_pin.jacobians(self.design, pose, theta)
            jacobians = (np.diag(K), J)
        self._set_jacobians(jacobians)

    def _set_theta_dot(self, theta_dot):
        if theta_dot is None:
            if self._needing_theta_dot:
                raise InvalidInput(f"the {' and '.join(self._needing_theta_dot)} limit needs theta_dot (6,) rad/s")
            self._tick.theta_dot = self._zero
        else:
            self._tick.theta_dot = _vec6(theta_dot, "theta_dot", copy=False)

    def _set_jacobians(self, jacobians):
        try:
            Kd, J = jacobians
        except (TypeError, ValueError):
            raise InvalidInput("jacobians must be a pair (K_diag (6,), J (6, 6))") from None
        Kd, J = np.asarray(Kd, dtype=float), np.asarray(J, dtype=float)
        if Kd.shape == (6, 6):
            Kd = np.diag(Kd).copy()
        if Kd.shape != (6,) or J.shape != (6, 6):
            raise InvalidInput(f"jacobians must be K_diag (6,) and J (6, 6), got {Kd.shape}, {J.shape}")
        fault = _jacobians_fault(Kd, J)
        if fault == 1:
            raise urs6_pin.SingularConfiguration("a diagonal entry of K is zero: the torque map is singular")
        if fault:
            raise InvalidInput("jacobians must be finite")
        self._tick.set_jacobians(Kd, J)

    # ------------------------------------------------------------------ the solve (pure)
    def _stack(self, objective, quick: bool):
        """Steps 1-3 on this tick's data: ``(x_u, lb, ub, G, h, h_in, relaxed,
        parts, passes)``; ``passes``: ``quick`` and the unconstrained answer
        ``x_u`` satisfies every limit (then the anchor and the relative limits
        are only computed if that needs them)."""
        tick = self._tick
        parts = []
        lb, ub, G, h = stack_limits(self._absolute, tick, parts)
        prev = tick.previous = self._prev
        x_u = objective.unconstrained(tick)
        h_in = None if h is None else h * _INNER
        # the common tick: the demand within every limit and within one rate step of the previous torques (the
        # rate interval is then not widened: the anchor, clip(prev), is within a step of prev since x_u is)
        step = self._quick_step
        if (quick and step is not None and _within(x_u, lb, ub, prev, step)
                and (G is None or float((G @ x_u - h).max()) <= 0.0)):
            return x_u, lb, ub, G, h, h_in, False, parts, True
        anchor = np.minimum(np.maximum(prev, lb), ub)
        if G is not None:
            ga = G @ anchor
            if not (ga <= h).all():
                # scale towards zero into the backend's (tightened) inequalities, so its problem stays
                # feasible; the boxes hold all along the segment (they contain 0 and the clipped torques)
                anchor = anchor * float((h_in / np.maximum(ga, h_in)).min())
        tick.anchor = anchor
        relaxed = False
        if self._relative:
            relaxed = any(lim.relaxed(tick) for lim in self._relative)
            rlb, rub, rG, rh = stack_limits(self._relative, tick, parts)
            lb, ub = np.maximum(lb, rlb), np.minimum(ub, rub)
            if rG is not None:         # relative inequalities (none by default) hold the anchor by contract
                G, h = (rG, rh) if G is None else (np.vstack([G, rG]), np.concatenate([h, rh]))
                h_in = h * _INNER
        return x_u, lb, ub, G, h, h_in, relaxed, parts, quick and is_feasible(x_u, lb, ub, G, h)

    def _objective(self, objective, x_u):
        o = stack_objectives((objective,), self._tick)
        return o if objective.well_conditioned else condition(o, x_u)

    def _build(self, objective) -> qpsolvers.Problem:
        x_u, lb, ub, G, h, h_in, _, _, _ = self._stack(objective, False)
        o = self._objective(objective, x_u)
        return qpsolvers.Problem(o.H, o.c, G, h_in, None, None, lb, ub)

    def _solve(self, objective, t0) -> TorqueQPResult:
        x_u, lb, ub, G, h, h_in, relaxed, parts, passes = self._stack(objective, True)
        if passes:
            return self._result(x_u, _NONE_SATURATED, _UNCONSTRAINED, "", relaxed, t0, 0, None)
        o = self._objective(objective, x_u)
        t1 = time.perf_counter()
        try:
            r = self.backend.solve(QPProblem(o.H, o.c, G, h_in, lb, ub))
        except Exception as e:     # whatever the backend does, the tick gets safe torques
            r = BackendResult(None, False, f"backend raised {type(e).__name__}: {e}")
        late = time.perf_counter() - t1 > self.time_budget
        x, reason = self._accept(r, late, lb, ub, G, h)
        status = _OPTIMAL
        if x is None:
            x, status = scaled_saturation(self._tick.anchor, x_u, lb, ub, G, h), _FALLBACK
        sat = (x >= ub - ACTIVE_TOL) | (x <= lb + ACTIVE_TOL)
        return self._result(x, sat, status, reason, relaxed, t0, r.iterations, parts)

    def _accept(self, r, late, lb, ub, G, h):
        """``(x, "")``: the backend's answer made exactly feasible, or
        ``(None, why)`` (the reason of the fallback, for a person)."""
        if not r.ok:
            return None, r.status
        if late:
            return None, "late"
        x = r.x
        if not np.isfinite(x).all():
            return None, "non-finite solution"
        excess = max(float((lb - x).max()), float((x - ub).max()))
        if excess > ACCEPT_TOL:
            return None, f"solution exceeds a bound by {excess:.3g} Nm"
        if excess > 0:
            x = np.minimum(np.maximum(x, lb), ub)
        if G is not None:
            excess = float((G @ x - h).max())
            if excess > ACCEPT_TOL:
                return None, f"solution exceeds an inequality by {excess:.3g}"
            if excess > 0:
                x = scaled_saturation(self._tick.anchor, x, lb, ub, G, h)
        return x, ""

    def _result(self, x, saturated, status, reason, relaxed, t0, iterations, parts) -> TorqueQPResult:
        return TorqueQPResult(x, x / self.torque_constant, saturated, status, reason, relaxed,
                              time.perf_counter() - t0, iterations, parts)
