"""QP backends behind one signature: ``backend.solve(problem) -> BackendResult``.

The problem is ``minimise 1/2 x^T H x + c^T x`` subject to ``lb <= x <= ub``
and ``G x <= h`` (a :class:`QPProblem`; G, h None when there are none).  Each
persistent backend is set up once, at its first solve, and warm-started
afterwards (the size of G must then stay the same; it is set up again if it
changes):

* :class:`DaqpBackend` (``"daqp"``, the default): DAQP's dense active-set
  ``daqp.Model``, ``update`` + ``solve`` each tick, warm-started from the
  previous active set;
* :class:`OsqpBackend` (``"osqp"``): ``osqp.OSQP().setup`` once, then
  ``update(q, l, u, Px, Ax)`` and a warm-started ``solve``; the matrices keep
  a dense sparsity pattern so their values can be updated in place;
* :class:`ProxqpBackend` (``"proxqp"``): ``proxsuite.proxqp.dense.QP`` with
  box constraints, ``init`` once then ``update``, warm start from the previous
  result;
* :class:`QpsolversBackend` (``"qpsolvers:<solver>"``): the one-shot
  ``qpsolvers.solve_problem`` path, set up every call; general, and the
  cross-check of the adapters (too slow for the 1 kHz loop).

Default tolerances are tight (DAQP 1e-10, OSQP 1e-8 with polishing, ProxQP
1e-12) so that the backends agree to 1e-6 Nm on the torques; the owner still
checks every answer against the limits.
"""
from __future__ import annotations

from abc import ABC, abstractmethod
from typing import NamedTuple

import daqp
import numpy as np
import osqp
import qpsolvers
import scipy.sparse as spa
from proxsuite import proxqp

from urs6_pin.exceptions import InvalidInput

__all__ = ["QPProblem", "BackendResult", "Backend", "DaqpBackend", "OsqpBackend", "ProxqpBackend",
           "QpsolversBackend", "make_backend", "BACKENDS", "QPSOLVERS_OPTIONS"]

_INF = 1e20   # what stands for an absent bound in the backends that want finite numbers


class QPProblem(NamedTuple):
    """``min 1/2 x^T H x + c^T x``, ``lb <= x <= ub``, ``G x <= h``."""
    H: np.ndarray
    c: np.ndarray
    G: np.ndarray | None
    h: np.ndarray | None
    lb: np.ndarray
    ub: np.ndarray


class BackendResult(NamedTuple):
    """``x`` (n,) or None, ``ok`` (the solver reports an optimum), ``status``
    (the solver's own word), ``iterations`` (-1 if unknown)."""
    x: np.ndarray | None
    ok: bool
    status: str
    iterations: int = -1


class Backend(ABC):
    """A QP solver behind the common signature.  Subclasses implement
    :meth:`_solve` (one attempt, warm-started if set up) and :meth:`reset`;
    :meth:`solve` retries a failed warm-started attempt once from cold (a warm
    start can mislead an iterative solver: ProxQP has been seen to report a
    feasible problem infeasible after a long chain of updates)."""

    name: str = "backend"

    def solve(self, problem: QPProblem) -> BackendResult:
        """Solve ``problem`` (warm-started from the previous call if any)."""
        warm = self.is_warm
        r = self._solve(problem)
        if not r.ok and warm:
            self.reset()
            r = self._solve(problem)
        return r

    @property
    def is_warm(self) -> bool:
        """True if the next solve starts from the previous one."""
        return False

    @abstractmethod
    def _solve(self, problem: QPProblem) -> BackendResult:
        """One attempt; on failure leave the backend so that reset() restarts it."""

    @abstractmethod
    def reset(self) -> None:
        """Drop the warm start (the next solve starts cold)."""


def _rows(problem: QPProblem) -> int:
    return 0 if problem.G is None else problem.G.shape[0]


class DaqpBackend(Backend):
    """Persistent ``daqp.Model``.  Settings: ``primal_tol`` (1e-10),
    ``iter_limit`` (1000), ``time_limit`` (s, None for none), ``eps_prox``
    (0: H is positive definite here) and any other DAQP setting."""

    name = "daqp"

    def __init__(self, primal_tol: float = 1e-10, iter_limit: int = 1000, time_limit: float | None = None,
                 **settings):
        self.settings = dict(primal_tol=primal_tol, iter_limit=iter_limit, eps_prox=0.0,
                             time_limit=0.0 if time_limit is None else float(time_limit), **settings)
        self._model, self._m = None, -1

    def reset(self) -> None:
        self._model, self._m = None, -1

    @property
    def is_warm(self) -> bool:
        return self._model is not None

    def _solve(self, problem: QPProblem) -> BackendResult:
        m = _rows(problem)
        A = problem.G if m else np.zeros((0, len(problem.c)))
        bu = problem.ub if not m else np.concatenate([problem.ub, problem.h])
        bl = problem.lb if not m else np.concatenate([problem.lb, np.full(m, -_INF)])
        if self._model is None or m != self._m:
            self._model, self._m = daqp.Model(), m
            self._model.settings = self.settings
            flag, _ = self._model.setup(problem.H, problem.c, A, bu, bl)
            if flag < 0:
                self.reset()
                return BackendResult(None, False, f"daqp setup exitflag {flag}")
        else:
            flag = self._model.update(H=problem.H, f=problem.c, A=A if m else None, bupper=bu, blower=bl)
            if flag < 0:
                self.reset()
                return BackendResult(None, False, f"daqp update exitflag {flag}")
        x, _, flag, info = self._model.solve()
        if flag != 1:
            self.reset()      # a failed active set is no warm start
            return BackendResult(None, False, f"daqp exitflag {flag}", int(info.get("iterations", -1)))
        return BackendResult(np.asarray(x, dtype=float), True, "optimal", int(info["iterations"]))


class OsqpBackend(Backend):
    """Persistent ``osqp.OSQP``: bounds as the first 6 rows of ``A = [I; G]``.
    Settings: ``eps_abs``/``eps_rel`` (1e-8; the polishing step, which solves
    the KKT system of the active set ADMM found, then makes the answer exact
    to rounding on these small problems: 1e-6 agreement and the 1e-9
    non-binding test pass with it, not with 1e-6), ``polishing`` (True),
    ``max_iter`` (4000), ``time_limit`` (s, None for none), others passed to
    OSQP."""

    name = "osqp"

    def __init__(self, eps_abs: float = 1e-8, eps_rel: float = 1e-8, polishing: bool = True,
                 max_iter: int = 4000, time_limit: float | None = None, **settings):
        self.settings = dict(eps_abs=eps_abs, eps_rel=eps_rel, polishing=polishing, max_iter=max_iter,
                             verbose=False, warm_starting=True, **settings)
        if time_limit is not None:
            self.settings["time_limit"] = float(time_limit)
        self._solver, self._m = None, -1

    def reset(self) -> None:
        self._solver, self._m = None, -1

    @property
    def is_warm(self) -> bool:
        return self._solver is not None

    def _setup(self, problem: QPProblem, n: int, m: int):
        pr, pc = np.triu_indices(n)
        order = np.lexsort((pr, pc))                      # CSC order: by column, then row
        self._pr, self._pc = pr[order], pc[order]
        P = spa.csc_matrix((problem.H[self._pr, self._pc], (self._pr, self._pc)), shape=(n, n))
        self._Ax = np.ones((n, 1 + m))                    # column j: [1 (row j), G[:, j]]
        ar = np.column_stack([np.arange(n), np.tile(np.arange(n, n + m), (n, 1))]).ravel()
        ac = np.repeat(np.arange(n), 1 + m)
        if m:
            self._Ax[:, 1:] = problem.G.T
        A = spa.csc_matrix((self._Ax.ravel(), (ar, ac)), shape=(n + m, n))
        self._l, self._u = np.empty(n + m), np.empty(n + m)
        self._fill_bounds(problem, n, m)
        s = osqp.OSQP()
        s.setup(P, problem.c, A, self._l, self._u, **self.settings)
        self._solver, self._m = s, m

    def _fill_bounds(self, problem, n, m):
        self._l[:n], self._u[:n] = problem.lb, problem.ub
        if m:
            self._l[n:], self._u[n:] = -_INF, problem.h

    def _solve(self, problem: QPProblem) -> BackendResult:
        n, m = len(problem.c), _rows(problem)
        if self._solver is None or m != self._m:
            self._setup(problem, n, m)
        else:
            self._fill_bounds(problem, n, m)
            if m:
                self._Ax[:, 1:] = problem.G.T
            self._solver.update(q=problem.c, l=self._l, u=self._u, Px=problem.H[self._pr, self._pc],
                                Ax=self._Ax.ravel())
        r = self._solver.solve(raise_error=False)
        st = r.info.status_val
        if st != 1:       # OSQP_SOLVED
            self.reset()
            return BackendResult(None, False, f"osqp {r.info.status}", int(r.info.iter))
        return BackendResult(np.array(r.x, dtype=float), True, "optimal", int(r.info.iter))


class ProxqpBackend(Backend):
    """Persistent ``proxsuite.proxqp.dense.QP`` with box constraints.
    Settings: ``eps_abs`` (1e-12: the stopping test is on residuals, and at
    1e-10 the torques were seen 1e-5 Nm away from the exact answer on
    ill-conditioned wrench problems), ``eps_rel`` (0), ``max_iter`` (1000);
    infeasibility thresholds 1e-9 (our problems are feasible by construction,
    and the default 1e-4 has reported some of them infeasible)."""

    name = "proxqp"

    def __init__(self, eps_abs: float = 1e-12, eps_rel: float = 0.0, max_iter: int = 1000):
        self.eps_abs, self.eps_rel, self.max_iter = eps_abs, eps_rel, max_iter
        self._qp, self._m = None, -1

    def reset(self) -> None:
        self._qp, self._m = None, -1

    @property
    def is_warm(self) -> bool:
        return self._qp is not None

    def _solve(self, problem: QPProblem) -> BackendResult:
        n, m = len(problem.c), _rows(problem)
        C = problem.G if m else np.zeros((0, n))
        u = problem.h if m else np.zeros(0)
        if self._qp is None or m != self._m:
            px = proxqp
            qp = px.dense.QP(n, 0, m, True)
            st = qp.settings
            st.eps_abs, st.eps_rel, st.max_iter, st.verbose = self.eps_abs, self.eps_rel, self.max_iter, False
            st.eps_primal_inf = st.eps_dual_inf = 1e-9   # the default 1e-4 has flagged feasible problems
            st.initial_guess = px.InitialGuess.WARM_START_WITH_PREVIOUS_RESULT
            self._lin = np.full(m, -_INF)
            qp.init(problem.H, problem.c, None, None, C, self._lin, u, problem.lb, problem.ub)
            self._qp, self._m = qp, m
        else:
            self._qp.update(H=problem.H, g=problem.c, C=C, l=self._lin, u=u, l_box=problem.lb, u_box=problem.ub)
        self._qp.solve()
        res = self._qp.results
        if res.info.status != proxqp.QPSolverOutput.PROXQP_SOLVED:
            self.reset()
            return BackendResult(None, False, f"proxqp {res.info.status.name}", int(res.info.iter))
        return BackendResult(np.array(res.x, dtype=float), True, "optimal", int(res.info.iter))


#: tolerances given to qpsolvers' one-shot path, per solver, to reach 1e-6 agreement (OSQP tighter than its
#: persistent adapter: started cold every call, its polishing did not always reach 1e-9 at 1e-8; 4000
#: iterations left an ill-conditioned wrench problem (cond J 147) "solved inaccurate", 20000 solve it)
QPSOLVERS_OPTIONS = {
    "daqp": dict(primal_tol=1e-10, eps_prox=0.0),
    "osqp": dict(eps_abs=1e-10, eps_rel=1e-10, polishing=True, max_iter=20000, raise_error=False),
    "proxqp": dict(eps_abs=1e-12, eps_rel=0.0),
}


class QpsolversBackend(Backend):
    """One-shot ``qpsolvers.solve_problem(problem, solver=...)`` each call (set
    up every time).  ``options`` go to the solver (defaults: tight tolerances
    for daqp, osqp and proxqp)."""

    def __init__(self, solver: str, **options):
        if solver not in qpsolvers.available_solvers:
            raise InvalidInput(f"qpsolvers has no solver {solver!r}; available: {qpsolvers.available_solvers}")
        self.solver = solver
        self.name = f"qpsolvers:{solver}"
        self.options = {**QPSOLVERS_OPTIONS.get(solver, {}), **options}

    def reset(self) -> None:
        """Nothing to drop: every call starts cold."""

    def _solve(self, problem: QPProblem) -> BackendResult:
        qs = qpsolvers
        p = qs.Problem(problem.H, problem.c, problem.G, problem.h, None, None, problem.lb, problem.ub)
        try:
            sol = qs.solve_problem(p, solver=self.solver, **self.options)
        except Exception as e:   # a backend error is a failed solve, handled by the caller's fallback
            return BackendResult(None, False, f"{self.name} raised {type(e).__name__}: {e}")
        if not sol.found or sol.x is None:
            return BackendResult(None, False, f"{self.name} found no solution")
        return BackendResult(np.asarray(sol.x, dtype=float), True, "optimal")


BACKENDS = {"daqp": DaqpBackend, "osqp": OsqpBackend, "proxqp": ProxqpBackend}


def make_backend(solver="daqp", **options) -> Backend:
    """A backend from its name (``"daqp"``, ``"osqp"``, ``"proxqp"``,
    ``"qpsolvers:<solver>"``) with its settings, or ``solver`` itself if it
    is already a :class:`Backend`."""
    if isinstance(solver, Backend):
        if options:
            raise InvalidInput("solver options apply to a solver given by name, not to a Backend instance")
        return solver
    if not isinstance(solver, str):
        raise InvalidInput(f"solver must be a name or a Backend, got {type(solver).__name__}")
    if solver.startswith("qpsolvers:"):
        return QpsolversBackend(solver.split(":", 1)[1], **options)
    if solver not in BACKENDS:
        raise InvalidInput(f"unknown solver {solver!r}: use one of {sorted(BACKENDS)} or 'qpsolvers:<name>'")
    return BACKENDS[solver](**options)
