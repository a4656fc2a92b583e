"""QP limit layer: each tick one small QP over the six motor torques turns
what the control law wants into what the motors may do.

    import controllers as ctl
    qp = ctl.TorqueQP(design, solver="daqp")            # "osqp", "proxqp", "qpsolvers:<name>"; limits=[...]
    r = qp.solve_torques(tau_desired, theta_dot)        # r.torques, r.currents, r.saturated, r.status
    r = qp.solve_wrench(wrench_desired, pose, theta, theta_dot)   # or jacobians=(K_diag, J)
    qp.applied(r.torques)                               # the tick's torques were applied: budgets, rate memory
    problem = qp.build_wrench(wrench_desired, jacobians=(K_diag, J))   # the QP itself: a qpsolvers.Problem

Composed the way mink and pink are: objectives (:mod:`.objectives`) each
return ``(H, c)``, limits (:mod:`.limits`) each return bounds or ``(G, h)``,
one function stacks each kind, backends (:mod:`.solvers`) share one signature,
and :class:`TorqueQP` (:mod:`.torque_qp`) runs the tick.  A new limit is a
new small :class:`~.limits.Limit` class, passed in with the others
(``TorqueQP(design, limits=[...])``; :func:`~.limits.default_limits` builds the
default set).

Conventions
    Torques ``tau`` (6,) Nm, legs 0..5; currents ``i = tau / kt`` (A).  The
    actuation wrench the motors apply to the platform through the legs is
    ``w = J^T K^-1 tau`` ([force N, moment about P Nm], base axes), K
    diagonal and J from ``urs6_pin.jacobians(design, pose, theta)``
    (``K theta_dot = J xdot``); the torques for a wrench are
    ``tau = K J^-T w`` (paper eqs. 30, 32).  In statics this is also the
    wrench the platform exerts on what it pushes against.

Solve path
    Six motors and a 6x6 J: the unconstrained answer has a closed form (the
    demand, or ``K J^-T w``).  If it satisfies every limit it is returned
    unchanged, bit for bit, without a QP.  Otherwise the stacked QP goes to a
    persistent, warm-started backend, and its answer is checked against
    every limit before it is applied.

Objectives
    * torque tracking ``sum_i (tau_i - tau_d,i)^2`` (weights optional);
    * wrench tracking ``(w(tau) - w_d)^T S (w(tau) - w_d)``, S = diag(1, 1, 1,
      1/r^2, 1/r^2, 1/r^2) with r the platform radius (mean |c_platform|,
      25.6 mm for the shipped design): under saturation the wrench keeps its
      direction better than per-motor clipping would (tested: mean cosine);
    * conditioning: ``lam/2 |tau - tau_u|^2`` with tau_u the unconstrained
      answer and ``lam = max(0, 1e-10 e_max(H) - e_min(H))``: zero unless
      cond(H) > 1e10, and it never moves the minimiser when nothing binds.
      The objective is scaled to mean(diag H) = 1 so tolerances are unitless.

Limits (absolute) and their defaults
    * motor: continuous 1 Nm, peak 2.5 Nm (``design.motor``, kt 0.136 Nm/A:
      7.35 A / 18.4 A) with an i^2 t budget ``(i_p^2 - i_c^2) t_peak``,
      ``motor_peak_time`` = 2 s.  Choice: the 2.5 Nm peak is our software
      limit; a motor's own overload time is set by its winding's thermal time
      constant (tens of seconds for a motor of this size: check the
      datasheet) and would allow longer, so 2 s, the drive's figure, is the
      conservative choice;
    * drive: 10 A continuous, 20 A peak (``design.drive``, AMC DZEANTU: peak
      for 2 s), ``drive_peak_time`` = 2 s.  With the shipped data the motor
      limits bind first (20 A = 2.72 Nm > 2.5 Nm);
    * budget dynamics (:class:`~.limits.ThermalLimit`): ``E += (i^2 - i_c^2)
      dt``, clipped at >= 0; the allowed current is the peak until all but the
      last ``foldback`` = 10 % of the budget is used, then folds back to the
      continuous current.  Proven there: the peak is never exceeded, the
      continuous current is allowed indefinitely, E never exceeds the budget
      (needs ``dt <= foldback t_peak``, checked), and the limit falls by at
      most ``(tau_p - tau_c) dt / (foldback t_peak)`` per tick (7.5 mNm per
      1 ms tick for the motor, 6.8 mNm for the drive, against the rate
      limit's 500 mNm): the fold-back never conflicts with the rate limit.
      Held at the limit from cold, the peak lasts 0.9 t_peak = 1.8 s, then
      decays to continuous (time constant 0.2 s; tested by simulated ticks);
    * voltage (optional, ``bus_voltage`` and ``winding_resistance``, default
      off): ``R |i| + kt |theta_dot| <= V_bus`` (k_e = kt, SI brushless), the
      one place ``theta_dot`` is used; it is otherwise accepted and reserved.
      For this robot (no-load speed ~ V_bus / kt = 350 rad/s at 48 V, joint
      speeds of a few rad/s) it hardly ever binds, hence off;
    * collaborative force (``force_limit`` N, default None = off): the force
      part F of w satisfies ``n_k . F <= F_max cos(alpha)`` over unit
      directions n_k covering the sphere to the angle alpha, which implies
      ``|F| <= F_max`` exactly (proof in :class:`~.limits.ForceLimit`) and
      gives away at most the factor cos(alpha).  Directions: the 42-vertex
      geodesic icosphere, alpha = 20.9 deg (cos 0.934); level 2 gives 162,
      10.8 deg (``force_directions=2``); alpha is computed exactly from the
      convex hull.  ISO/TS 15066 (power and force limiting) sets quasi-static
      contact limits by body region, 65 N (face) up to about 210 N; this
      robot's actuation force is ~10-30 N at continuous torque (guaranteed
      10.35 N over the shipped workspace), up to 2.5 times that at peak.
      Default off because the right value depends on the application's risk
      assessment (body region, tool, transient or quasi-static contact) that
      this layer cannot know; a collaborative set-up passes e.g.
      ``force_limit=15.0``.  It bounds the actuation force only (not the
      platform's inertia or gravity), and needs the jacobians: in
      ``solve_torques`` pass ``jacobians=(K_diag, J)``.

Limit (relative): torque rate
    ``|tau_k - tau_{k-1}| <= rate dt``, default rate = 2 peak / 10 ms =
    500 Nm/s (0.5 Nm per 1 ms tick): a full -peak -> +peak reversal in 10 ms,
    well above what normal control asks (torques of ~1 Nm varying at ~10 Hz
    need ~60 Nm/s); math.inf switches it off.  Priority: a hard limit
    (motor, drive, voltage, force) is never exceeded; the rate limit yields
    when it must.  Each tick starts from the *anchor*, a point known to
    satisfy every limit: the previous torques clipped to this tick's box,
    scaled towards zero if that breaks the force inequalities (zero is always
    feasible: every box contains 0 and the force polytope a ball about 0;
    the set is convex).  Each motor's rate interval ``tau_prev +- rate dt``
    is widened just enough to contain the anchor, so the QP is always
    feasible.  Normally nothing is widened: the motor and drive fold-back
    moves a box by less than a rate step per tick (above), so the anchor
    stays within the interval.  Only a pose-dependent (force) or
    speed-dependent (voltage) limit that moves past the previous torques by
    more than a step widens it; ``r.rate_relaxed`` says so.

Solvers
    DAQP (``daqp.Model``, dense active set, warm-started from the previous
    active set) is the default; OSQP through its own persistent object
    (``setup`` once, ``update`` and warm start; eps 1e-8 with polishing);
    ProxQP (``proxsuite.proxqp.dense.QP``, init once, update; eps_abs 1e-12:
    its stopping test is on residuals, and with 1e-10 its torques were seen
    1e-5 away from the exact answer on ill-conditioned wrench problems); and
    ``"qpsolvers:<name>"``, the one-shot ``qpsolvers.solve_problem`` path,
    for generality and cross-checks (it sets the solver up every call: too
    slow for the 1 kHz loop).  The backends agree to 1e-6 Nm (tested).  The
    backend sees the force inequalities tightened by 1e-9 (relative), so its
    answers land inside the true limits.  A warm-started attempt that fails
    is retried once from cold.  Timings: benchmarks/RESULTS.md.

Fallback
    If the backend fails, answers later than ``time_budget`` (default dt/2)
    or beyond a limit by more than 1e-6: the largest s in [0, 1] such that
    ``anchor + s (tau_u - anchor)`` satisfies every linear limit (box and
    polyhedral), from the anchor (feasible by construction; it is the
    previous torques unless a limit moved past them), with ``fallback=True``.
    Boxes hold exactly (final clip), the inequalities as computed
    (:func:`~.feasibility.scaled_saturation`).  A slightly infeasible QP
    answer (<= 1e-6) is repaired the same way.

State
    The torques last applied, the two i^2 t budgets
    (``qp.motor_thermal.energy``, ``qp.drive_thermal.energy``, A^2 s) and the
    backend's warm start live in the TorqueQP; ``reset()`` clears them.
    Solving reads that state and never changes it (bar the warm start):
    ``qp.applied(torques)`` commits a tick, with the torques actually applied
    for ``dt`` (default 1e-3 s); the controllers call it after commanding
    them.  ``r.status`` is a :class:`~.torque_qp.TorqueQPStatus`
    (UNCONSTRAINED, OPTIMAL, FALLBACK; ``r.reason`` says why it fell back).
"""
from .feasibility import is_feasible, largest_step, scaled_saturation, violation
from .limits import (
                     Bounds,
                     Constraint,
                     ForceLimit,
                     Limit,
                     ThermalLimit,
                     TorqueRateLimit,
                     VoltageLimit,
                     binding,
                     covering_angle,
                     default_limits,
                     geodesic_directions,
                     stack_limits,
)
from .objectives import Objective, TorqueTracking, WrenchTracking, condition, stack_objectives, wrench_torques
from .solvers import (
                     Backend,
                     BackendResult,
                     DaqpBackend,
                     OsqpBackend,
                     ProxqpBackend,
                     QPProblem,
                     QpsolversBackend,
                     make_backend,
)
from .torque_qp import TickData, TorqueQP, TorqueQPResult, TorqueQPStatus

__all__ = ["TorqueQP", "TorqueQPResult", "TorqueQPStatus", "TickData",
           "Objective", "TorqueTracking", "WrenchTracking", "condition", "stack_objectives", "wrench_torques",
           "Limit", "Bounds", "Constraint", "ThermalLimit", "TorqueRateLimit", "VoltageLimit", "ForceLimit",
           "default_limits", "stack_limits", "binding", "geodesic_directions", "covering_angle",
           "violation", "is_feasible", "largest_step", "scaled_saturation",
           "QPProblem", "BackendResult", "Backend", "DaqpBackend", "OsqpBackend", "ProxqpBackend",
           "QpsolversBackend", "make_backend"]
