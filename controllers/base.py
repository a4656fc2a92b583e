"""What every controller does each tick, and what it does when a tick fails.

:class:`Controller.step` is one tick: the :class:`~controllers.state.StateEstimator`
reads the robot into the shared :class:`~controllers.state.TickState`, the
controller's law turns it into a demand (motor torques, or an actuation
wrench on the platform), the :class:`~controllers.qp.TorqueQP` turns the
demand into what the motors may do, and the currents are commanded.  An
optional :class:`~controllers.observer.MomentumObserver` estimates the
external wrench from the same state and the torques applied.

A tick that fails is safe.  The robot's drives hold the last set-point until
the next command (urs6_pin.robot), so an exception escaping a tick would
leave the last torque applied.  Every failure inside :meth:`Controller.step`
(a DKP that does not converge, a singular J, a QP failure the QP's own
fallback could not absorb, a non-finite input, anything else) is caught: the
controller commands the *safe action*, records the fault (``fault``, and
``faults`` counts them) and stops acting: every later ``step`` repeats the
safe action until :meth:`Controller.reset`, and :func:`controllers.runner.run`
ends the run.

The safe action is a gravity hold with damping, ``tau = g(theta) - D
theta_dot`` at the last pose the estimator solved (at most one tick old),
clipped to the motors' continuous torque and the drives' continuous current;
where that is impossible (no pose was ever solved, or the hold itself fails)
it is zero current.  It does not obey the QP's torque-rate limit: a fault is
the one case where the torque may jump.

The fault is a :class:`Fault` record that keeps the exception itself (type,
message, traceback) with the tick's time; it is logged once, with its
traceback, on this module's ``logging`` logger (``controllers.base``, level
ERROR; the library adds no handlers: the application configures logging).

One period: the controller's ``dt`` is the robot's.  Its limit layer,
estimator and observer are checked against it when the controller is built,
the robot at the first tick (a mismatch is an ``InvalidInput`` naming both
figures: at construction it is raised, at the first tick it is the fault).

State hand-over each tick, explicit: the law and the QP compute (the QP's
solve changes nothing), the currents are commanded, then the owners of
state are told the torques applied: ``qp.applied`` (rate memory, i^2 t
budgets), ``estimator.applied`` (the rate observer's prediction),
``observer.update``.
"""
from __future__ import annotations

import logging
import math
import time
import traceback
from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np

from controllers.qp import TorqueQP, TorqueQPStatus
from controllers.state import StateEstimator, TickState
from urs6_pin.conventions import GRAVITY_DOWN
from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import finite_number
from urs6_pin.model.design import Design

__all__ = ["Controller", "Demand", "Fault", "SAFE_DAMPING", "PERIOD_RTOL"]

logger = logging.getLogger(__name__)

SAFE_DAMPING = 0.02     # Nm s/rad per motor: the joint damping of the safe action
#: two periods (s) agree within this relative tolerance
PERIOD_RTOL = 1e-9


@dataclass(frozen=True)
class Fault:
    """A tick that failed: ``exception`` the exception itself (its
    ``__traceback__`` kept), ``t`` the robot's time of that tick (s; NaN if it
    could not be read), ``traceback`` the formatted traceback (text).
    ``kind`` is the exception's type and ``message`` its message;
    ``str(fault)`` reads ``"<type name>: <message>"``."""
    exception: BaseException
    t: float
    traceback: str

    @property
    def kind(self) -> type:
        return type(self.exception)

    @property
    def message(self) -> str:
        return str(self.exception)

    def __str__(self) -> str:
        return f"{type(self.exception).__name__}: {self.exception}"


def _check_periods(dt: float, parts) -> None:
    """InvalidInput naming every part whose period (s) is not ``dt``."""
    bad = [f"{name} = {p:g} s" for name, p in parts if p is not None and not math.isclose(p, dt, rel_tol=PERIOD_RTOL)]
    if bad:
        raise InvalidInput(f"the control periods disagree: the controller's dt = {dt:g} s, but {', '.join(bad)}; "
                           "build every part with the robot's period (dt=robot.dt)")


@dataclass
class Demand:
    """What a control law asks for in one tick: ``torques`` (6,), Nm, or a
    ``wrench`` (6,) ``[force, moment about P]`` the motors should apply to
    the platform (base frame), plus ``torque_offset`` (6,) Nm added to the
    torques that wrench needs (e.g. gravity compensation; it joins the wrench
    as the wrench it applies, ``J^T K^-1 torque_offset``, so that under
    saturation the QP keeps the direction of the whole).  Exactly one of
    ``torques`` and ``wrench`` is given."""
    torques: np.ndarray | None = None
    wrench: np.ndarray | None = None
    torque_offset: np.ndarray | None = None


class Controller(ABC):
    """Base of the urs6 controllers (see the module docstring).

    ``dt``: the control period (s), the robot's ``dt`` (checked at the first
    tick); ``qp``: the limit layer (default ``TorqueQP(design, solver,
    dt=dt)``, whose late answers fall back only when ``realtime``: off real
    time a run is deterministic, whatever the machine's load);
    ``estimator``: the state estimator (default one with ``gravity``, a
    vector or a callable of time); ``observer``: an optional
    :class:`~controllers.observer.MomentumObserver` updated every tick with
    the torques applied.  The periods of the ``qp``, ``estimator`` and
    ``observer`` given must be ``dt`` (InvalidInput otherwise).
    ``closed_loop``: the design's
    :class:`~urs6_pin.dynamics.closed_loop.ClosedLoopModel` to share with the
    default estimator's dynamics (e.g. the simulator's parse; built when
    None)."""

    def __init__(self, design: Design, *, dt: float = 1e-3, qp: TorqueQP | None = None, solver: str = "daqp",
                 estimator: StateEstimator | None = None, gravity=GRAVITY_DOWN, observer=None,
                 realtime: bool = False, closed_loop=None):
        self.design = design
        self.dt = finite_number(dt, "dt", positive=True)
        # off real time (a simulation as fast as it goes) no answer is late: the run is then the same on any
        # machine and under any load; in real time a QP answer later than dt / 2 falls back (controllers.qp)
        self.qp = qp or TorqueQP(design, solver=solver, dt=self.dt, time_budget=None if realtime else math.inf)
        self.estimator = estimator or StateEstimator(design, dt=self.dt, gravity=gravity, closed_loop=closed_loop)
        self.observer = observer
        _check_periods(self.dt, [("qp.dt", self.qp.dt), ("estimator.dt", self.estimator.dt),
                                 ("observer.dt", None if observer is None else observer.dt)])
        self._kt = design.motor.torque_constant
        self._tau_safe = min(design.motor.continuous_torque, design.drive.continuous_current * self._kt)
        self.reset()

    # ------------------------------------------------------------ state
    def reset(self) -> None:
        """Back to a fresh start: estimator, QP, observer, fault cleared."""
        self.estimator.reset()
        self.qp.reset()
        if self.observer is not None:
            self.observer.reset()
        self.fault: Fault | None = None
        self.faults = 0
        self.torques = np.zeros(6)
        self.currents = np.zeros(6)
        self.saturated = np.zeros(6, dtype=bool)
        self.fallback = False
        self.qp_status: TorqueQPStatus | None = None     # of the last tick's QP; None before the first
        self.qp_reason = ""                              # why it fell back ("" unless FALLBACK)
        self.tick_s = 0.0
        self._last_good_pose = None
        self._period_checked = False                     # the robot's dt, at the first tick
        self._hold_failed = False                        # the safe hold failed (logged once)
        self.reset_law()

    def reset_law(self) -> None:  # noqa: B027 - a hook: laws without state need not override it
        """Reset the law's own state (integrators...); called by :meth:`reset`."""

    @property
    def state(self) -> TickState:
        """The tick state of the last step."""
        return self.estimator.state

    @property
    def desired_pose_now(self):
        """The pose the controller wanted this tick (pin.SE3), or None."""
        return getattr(self, "desired_pose", None)

    def record_extra(self) -> dict:
        """The law's own values worth logging each tick (name -> array)."""
        return {}

    @property
    def wrench_estimate(self) -> np.ndarray:
        """The observer's external wrench on the platform (6,), or NaN when there is none."""
        return self.observer.wrench if self.observer is not None else np.full(6, math.nan)

    # ------------------------------------------------------------ the tick
    @abstractmethod
    def control(self, state: TickState) -> Demand:
        """The law: a :class:`Demand` from the tick state."""

    def step(self, robot) -> np.ndarray:
        """One tick: read the encoders, compute, limit, command currents (A);
        returns the currents commanded.  Never raises for a failure of the
        tick: it commands the safe action and records the fault."""
        t0 = time.perf_counter()
        if self.fault is not None:
            return self._safe_action(robot)
        try:
            if not self._period_checked:
                _check_periods(self.dt, [("robot.dt", robot.dt)])
                self._period_checked = True
            s = self.estimator.update(robot)
            self._last_good_pose = s.pose
            demand = self.control(s)
            if demand.wrench is not None:
                w = demand.wrench
                if demand.torque_offset is not None:       # as the wrench those torques apply: w = J^T K^-1 tau
                    w = w + s.J.T @ (demand.torque_offset / s.K_diag)
                r = self.qp.solve_wrench(w, s.pose, s.theta, s.theta_dot, jacobians=(s.K_diag, s.J))
            else:
                r = self.qp.solve_torques(demand.torques, s.theta_dot, jacobians=(s.K_diag, s.J))
            currents = r.currents
            if not math.isfinite(currents @ currents) and not np.isfinite(currents).all():   # cheap test first
                raise FloatingPointError("the limit layer returned non-finite currents")
            robot.command_currents(currents)
            # the torques are applied from now to the next tick: the owners of state hear of them
            tau = r.torques
            self.qp.applied(tau)
            self.estimator.applied(tau)
            if self.observer is not None:
                self.observer.update(s, tau)
        except Exception as e:                 # noqa: BLE001 - every failure of a tick is made safe
            self._record_fault(e, robot)
            return self._safe_action(robot)
        self.torques, self.currents, self.saturated, self.fallback = tau, currents, r.saturated, r.fallback
        self.qp_status, self.qp_reason = r.status, r.reason
        self.tick_s = time.perf_counter() - t0
        return currents

    def _record_fault(self, e: Exception, robot) -> None:
        try:
            t = float(robot.time)
        except Exception:                      # noqa: BLE001 - the time is for the record only
            t = math.nan
        self.fault = Fault(e, t, "".join(traceback.format_exception(e)))
        self.faults += 1
        logger.error("%s: the tick at t = %.4f s failed (%s); the safe action is in force until reset()",
                     type(self).__name__, t, self.fault, exc_info=e)

    def _safe_action(self, robot) -> np.ndarray:
        """Gravity hold with damping at the last solved pose, or zero current."""
        currents = np.zeros(6)
        try:
            s = self.estimator.state
            if self._last_good_pose is not None and np.isfinite(s.theta_dot).all():
                ff = self.estimator.feedforward
                ff.gravity = s.gravity
                tau = ff.torques(self._last_good_pose, None, None, friction=False) - SAFE_DAMPING * s.theta_dot
                tau = np.clip(tau, -self._tau_safe, self._tau_safe)
                if np.isfinite(tau).all():
                    currents = tau / self._kt
        except Exception as e:                 # noqa: BLE001 - no hold possible: zero current
            currents = np.zeros(6)
            if not self._hold_failed:
                self._hold_failed = True
                logger.error("%s: the damped gravity hold failed too (%s: %s); commanding zero current",
                             type(self).__name__, type(e).__name__, e, exc_info=e)
        robot.command_currents(currents)
        self.torques, self.currents = currents * self._kt, currents
        self.saturated = np.zeros(6, dtype=bool)
        self.fallback = True
        return currents
