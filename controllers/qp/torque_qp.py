"""One tick of the torque QP: what the control law wants -> what the motors may do.

:class:`TorqueQP` owns the state of the layer (the previous torques, the
i^2 t budgets, the backend's warm start) and runs one tick per call:

1. the absolute limits (motor and drive i^2 t, drive voltage, collaborative
   force) give a box and inequalities;
2. the *anchor*, a point known to satisfy every limit: the previous torques
   clipped to this tick's box, scaled towards zero if that breaks an
   inequality (zero is always feasible, the set is convex); the torque-rate
   interval ``tau_prev +- rate dt`` of each motor is widened just enough to
   hold it (not at all, normally);
3. the closed-form unconstrained answer (the demand, or ``K J^-T w``); if it
   satisfies every limit it is returned unchanged (no QP);
4. else the stacked QP (objective -> H, c; limits -> G, h and bounds) goes to
   the persistent backend; its answer is checked against every limit
   (excess <= 1e-6 is repaired by a scaled saturation from the anchor,
   more is a failure);
5. on failure, a late answer or a violation: the fallback, the largest step
   from the anchor towards the unconstrained answer that satisfies every
   limit, and ``fallback=True``;
6. the applied torques advance the i^2 t budgets.
"""
from __future__ import annotations

import math
import time

import numpy as np

import urs6_pin
from urs6_pin.exceptions import InvalidInput

from .feasibility import is_feasible, scaled_saturation
from .limits import ForceLimit, ThermalLimit, TorqueRateLimit, VoltageLimit, binding, stack_limits
from .objectives import TorqueTracking, WrenchTracking, condition, stack_objectives
from .solvers import Backend, BackendResult, QPProblem, make_backend

__all__ = ["TorqueQP", "TorqueQPResult", "TickData", "DEFAULT_REVERSAL_TIME", "ACCEPT_TOL", "ACTIVE_TOL"]

#: default torque rate: a full reversal -peak -> +peak takes this long (s)
DEFAULT_REVERSAL_TIME = 0.010
#: a backend answer exceeding a limit by more than this (Nm, or N for the force rows) is a failure
ACCEPT_TOL = 1e-6
#: the backend sees the inequalities ``G tau <= h`` tightened by this factor, so that its answers (exact to
#: rounding on the active rows) land inside the true ones without a repair step; boxes are clipped instead
_INNER = 1.0 - 1e-9
#: a limit counts as binding (``active``, ``saturated``) within this distance (Nm, or N)
ACTIVE_TOL = 1e-7


class TickData:
    """What the objectives and limits read during one tick (owned and
    overwritten by :class:`TorqueQP`): the demand (``tau_desired`` Nm or
    ``wrench_desired`` [N, Nm]), ``K_diag`` (6,) and ``J`` (6, 6),
    ``wrench_map`` = ``J^T K^-1`` (w = wrench_map @ tau) or None,
    ``theta_dot`` (6,) rad/s, ``previous`` (6,) Nm the torques of the last
    tick, ``anchor`` (6,) Nm a point satisfying every limit, ``dt`` s."""

    __slots__ = ("tau_desired", "wrench_desired", "K_diag", "J", "wrench_map", "theta_dot", "previous", "anchor",
                 "dt")

    def __init__(self, dt: float):
        self.tau_desired = self.wrench_desired = self.K_diag = self.J = self.wrench_map = None
        self.theta_dot = np.zeros(6)
        self.previous = np.zeros(6)
        self.anchor = np.zeros(6)
        self.dt = dt


class TorqueQPResult:
    """One tick's answer.

    ``torques`` (6,) Nm to apply; ``currents`` (6,) A (= torques / kt);
    ``saturated`` (6,) bool, motors sitting at a box limit (all False when
    the demand passed unchanged); ``fallback`` (the scaled saturation was
    used); ``active`` names of the binding limits (``"motor"``, ``"drive"``,
    ``"voltage"``, ``"force"``, ``"rate"``; computed when first read);
    ``status`` (``"unconstrained"``, ``"optimal"``, or ``"fallback: <why>"``);
    ``rate_relaxed`` (an absolute limit moved past the previous torques by
    more than one rate step, so a motor's rate interval was widened to reach
    the anchor; the hard limit wins);
    ``solve_time`` (s, the whole call); ``iterations`` of the backend (0
    without a QP, -1 unknown)."""

    __slots__ = ("torques", "currents", "saturated", "fallback", "status", "rate_relaxed", "solve_time",
                 "iterations", "_parts", "_active")

    def __init__(self, torques, currents, saturated, fallback, status, rate_relaxed, solve_time, iterations,
                 parts=None):
        self.torques, self.currents, self.saturated = torques, currents, saturated
        self.fallback, self.status, self.rate_relaxed = fallback, status, rate_relaxed
        self.solve_time, self.iterations = solve_time, iterations
        self._parts, self._active = parts, None if parts else ()

    @property
    def active(self) -> tuple[str, ...]:
        """Names of the limits binding at ``torques`` (within ACTIVE_TOL)."""
        if self._active is None:
            self._active = binding(self.torques, self._parts, ACTIVE_TOL)
            self._parts = None
        return self._active

    def __repr__(self) -> str:
        return (f"TorqueQPResult(torques={np.array2string(self.torques, precision=4)}, status={self.status!r}, "
                f"active={self.active}, fallback={self.fallback})")


_NONE_SATURATED = np.zeros(6, dtype=bool)
_NONE_SATURATED.flags.writeable = False


def _vec6(x, what: str) -> np.ndarray:
    v = np.array(x, dtype=float)           # a copy: the caller may reuse its array
    if v.shape != (6,):
        raise InvalidInput(f"{what} must have shape (6,), got {v.shape}")
    if not math.isfinite(v @ v) and not np.isfinite(v).all():      # the cheap test first (it may overflow)
        raise InvalidInput(f"{what} must be finite, got {v}")
    return v


class TorqueQP:
    """The QP limit layer: six motor torques per tick within every limit.

    ``solver``: ``"daqp"`` (default), ``"osqp"``, ``"proxqp"``,
    ``"qpsolvers:<name>"`` or a :class:`~controllers.qp.solvers.Backend`;
    ``solver_options`` go to the named backend.  Limits and their defaults
    (see the package docstring for the reasons):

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
      (default off): ``R |i| + kt |theta_dot| <= V_bus``;
    * ``time_budget`` (s; None: dt / 2; math.inf: none): a backend answer
      later than this is discarded for the fallback (the budget is also
      given to DAQP and OSQP as their time limit).

    ``torque_weights`` (6,) and ``wrench_weights`` (6,) weight the two
    tracking objectives (defaults: ones; forces 1, moments 1/r^2 with r the
    platform radius).  ``dt`` (1e-3 s) is the tick: every call is one tick
    whose torques are assumed applied for dt.
    """

    def __init__(self, design, solver="daqp", *, dt: float = 1e-3, motor_peak_time: float = 2.0,
                 drive_peak_time: float = 2.0, foldback: float = 0.1, torque_rate: float | None = None,
                 force_limit: float | None = None, force_directions=None, bus_voltage: float | None = None,
                 winding_resistance: float | None = None, time_budget: float | None = None,
                 torque_weights=None, wrench_weights=None, solver_options: dict | None = None):
        dt = float(dt)
        if not (dt > 0 and math.isfinite(dt)):
            raise InvalidInput(f"dt must be a positive number of seconds, got {dt}")
        self.design, self.dt = design, dt
        mot, drv = design.motor, design.drive
        kt = float(mot.torque_constant)
        self.torque_constant = kt
        self.motor_thermal = ThermalLimit("motor", mot.continuous_torque, mot.peak_torque, motor_peak_time,
                                          kt, dt, foldback)
        self.drive_thermal = ThermalLimit("drive", kt * drv.continuous_current, kt * drv.peak_current,
                                          drive_peak_time, kt, dt, foldback)
        self.limits: list = [self.motor_thermal, self.drive_thermal]
        if (bus_voltage is None) != (winding_resistance is None):
            raise InvalidInput("the voltage limit needs both bus_voltage and winding_resistance (or neither)")
        self.voltage = None if bus_voltage is None else VoltageLimit(bus_voltage, winding_resistance, kt)
        if self.voltage is not None:
            self.limits.append(self.voltage)
        self.force = None if force_limit is None else ForceLimit(force_limit, force_directions)
        if self.force is not None:
            self.limits.append(self.force)
        rate = 2.0 * mot.peak_torque / DEFAULT_REVERSAL_TIME if torque_rate is None else float(torque_rate)
        self.rate = None if rate == math.inf else TorqueRateLimit(rate, dt)
        self.relative_limits: list = [] if self.rate is None else [self.rate]     # the only one: _solve relies on it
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

    # ------------------------------------------------------------------ state
    def reset(self) -> None:
        """Cold start: previous torques zero, budgets full, no warm start."""
        self._prev = np.zeros(6)
        for lim in self.limits:
            lim.reset()
        self.backend.reset()

    @property
    def previous_torques(self) -> np.ndarray:
        """The torques (6,) Nm returned by the last tick (zero after reset)."""
        return self._prev.copy()

    # ------------------------------------------------------------------ ticks
    def solve_torques(self, tau_desired, theta_dot=None, *, jacobians=None) -> TorqueQPResult:
        """Track desired joint torques ``tau_desired`` (6,) Nm within the limits.
        ``theta_dot`` (6,) rad/s is used by the voltage limit (required then);
        ``jacobians=(K_diag (6,), J (6, 6))`` at the current pose, required by
        the force limit."""
        t0 = time.perf_counter()
        tick = self._tick
        tick.tau_desired = _vec6(tau_desired, "tau_desired")
        self._set_theta_dot(theta_dot)
        if jacobians is not None:
            self._set_jacobians(jacobians)
        elif self.force is not None:
            raise InvalidInput("the force limit needs the platform's jacobians: pass jacobians=(K_diag, J)")
        else:
            tick.K_diag = tick.J = tick.wrench_map = None
        return self._solve(self.torque_objective, t0)

    def solve_wrench(self, wrench_desired, pose=None, theta=None, theta_dot=None, *,
                     jacobians=None) -> TorqueQPResult:
        """Track a desired actuation wrench ``[force N, moment about P Nm]``
        (base axes, acting on the platform) within the limits, in the weighted
        norm of ``w = J^T K^-1 tau``.  The jacobians come from ``pose`` and
        ``theta`` (``urs6_pin.jacobians``) unless given as
        ``jacobians=(K_diag (6,), J (6, 6))``."""
        t0 = time.perf_counter()
        tick = self._tick
        tick.wrench_desired = _vec6(wrench_desired, "wrench_desired")
        self._set_theta_dot(theta_dot)
        if jacobians is None:
            if pose is None:
                raise InvalidInput("solve_wrench needs a pose (and theta) or jacobians=(K_diag, J)")
            K, J = urs6_pin.jacobians(self.design, pose, theta)
            jacobians = (np.diag(K), J)
        self._set_jacobians(jacobians)
        return self._solve(self.wrench_objective, t0)

    def _set_theta_dot(self, theta_dot):
        if theta_dot is None:
            if self.voltage is not None:
                raise InvalidInput("the voltage limit needs theta_dot (6,) rad/s")
            self._tick.theta_dot = self._zero
        else:
            self._tick.theta_dot = _vec6(theta_dot, "theta_dot")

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
        if not Kd.all():
            raise urs6_pin.SingularConfiguration("a diagonal entry of K is zero: the torque map is singular")
        M = J.T / Kd
        if not math.isfinite(M.sum()) and not np.isfinite(M).all():    # the cheap test first (it may overflow)
            raise InvalidInput("jacobians must be finite")
        tick = self._tick
        tick.K_diag, tick.J, tick.wrench_map = Kd, J, M

    def _solve(self, objective, t0) -> TorqueQPResult:
        tick = self._tick
        parts = []
        lb, ub, G, h = stack_limits(self.limits, tick, parts)
        prev = tick.previous = self._prev
        x_u = objective.unconstrained(tick)
        # the common tick: the demand within every limit and within one rate step of the previous torques (the
        # rate interval is then not widened: the anchor, clip(prev), is within a step of prev since x_u is)
        if (self.rate is None or np.abs(x_u - prev).max() <= self.rate.step) and is_feasible(x_u, lb, ub, G, h):
            return self._finish(x_u, _NONE_SATURATED, False, "unconstrained", False, t0, 0, None)
        h_in = None if h is None else h * _INNER
        anchor = np.minimum(np.maximum(prev, lb), ub)
        if G is not None:
            ga = G @ anchor
            if not (ga <= h).all():
                # scale towards zero into the backend's (tightened) inequalities, so its problem stays
                # feasible; the boxes hold all along the segment (they contain 0 and the clipped torques)
                anchor = anchor * float((h_in / np.maximum(ga, h_in)).min())
        tick.anchor = anchor
        relaxed = self.rate is not None and bool((np.abs(anchor - prev) > self.rate.step).any())
        if self.relative_limits:
            rlb, rub, _, _ = stack_limits(self.relative_limits, tick, parts)
            np.maximum(lb, rlb, out=lb)
            np.minimum(ub, rub, out=ub)
        if is_feasible(x_u, lb, ub, G, h):
            return self._finish(x_u, _NONE_SATURATED, False, "unconstrained", relaxed, t0, 0, None)

        o = stack_objectives((objective,), tick)
        if not objective.well_conditioned:
            o = condition(o, x_u)
        t1 = time.perf_counter()
        try:
            r = self.backend.solve(QPProblem(o.H, o.c, G, h_in, lb, ub))
        except Exception as e:     # whatever the backend does, the tick gets safe torques
            r = BackendResult(None, False, f"backend raised {type(e).__name__}: {e}")
        late = time.perf_counter() - t1 > self.time_budget
        x, status = self._accept(r, late, lb, ub, G, h)
        fallback = x is None
        if fallback:
            x = scaled_saturation(tick.anchor, x_u, lb, ub, G, h)
        sat = (x >= ub - ACTIVE_TOL) | (x <= lb + ACTIVE_TOL)
        return self._finish(x, sat, fallback, status, relaxed, t0, r.iterations, parts)

    def _accept(self, r, late, lb, ub, G, h):
        """``(x, "optimal")``: the backend's answer made exactly feasible, or
        ``(None, "fallback: <why>")``."""
        if not r.ok:
            return None, f"fallback: {r.status}"
        if late:
            return None, "fallback: late"
        x = r.x
        if not np.isfinite(x).all():
            return None, "fallback: non-finite solution"
        excess = max(float((lb - x).max()), float((x - ub).max()))
        if excess > ACCEPT_TOL:
            return None, f"fallback: solution exceeds a bound by {excess:.3g} Nm"
        if excess > 0:
            x = np.minimum(np.maximum(x, lb), ub)
        if G is not None:
            excess = float((G @ x - h).max())
            if excess > ACCEPT_TOL:
                return None, f"fallback: solution exceeds an inequality by {excess:.3g}"
            if excess > 0:
                x = scaled_saturation(self._tick.anchor, x, lb, ub, G, h)
        return x, "optimal"

    def _finish(self, x, saturated, fallback, status, relaxed, t0, iterations, parts) -> TorqueQPResult:
        np.copyto(self._prev, x)          # our own copy: the caller may write into r.torques
        dt = self.dt
        for lim in self.limits:
            lim.advance(x, dt)
        return TorqueQPResult(x, x / self.torque_constant, saturated, fallback, status, relaxed,
                              time.perf_counter() - t0, iterations, parts)
