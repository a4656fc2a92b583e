"""Objectives of the torque QP: each gives ``(H, c)`` of
``minimise 1/2 tau^T H tau + c^T tau`` over the six motor torques (Nm) and
its unconstrained minimiser in closed form; :func:`stack_objectives` sums a
list of them (mink's ``compute_qp_objective`` pattern).

Both tracking objectives are strictly convex while J is regular, and their
unconstrained minimiser is the demand itself (``tau_d``, or ``K J^-T w_d``
for a wrench), so the QP only has to run when a limit binds.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy.linalg import lapack

from urs6_pin.exceptions import InvalidInput, SingularConfiguration

__all__ = ["Objective", "TorqueTracking", "WrenchTracking", "stack_objectives", "condition",
           "wrench_torques", "CONDITION_EPS"]

#: smallest eigenvalue of H kept at this fraction of the largest (cond(H) <= 1e10)
CONDITION_EPS = 1e-10


class Objective(NamedTuple):
    """``1/2 x^T H x + c^T x``: H (6, 6) symmetric, c (6,)."""
    H: np.ndarray
    c: np.ndarray


def wrench_torques(K_diag: np.ndarray, J: np.ndarray, wrench: np.ndarray) -> np.ndarray:
    """Motor torques (6,) Nm that apply ``wrench`` ``[force, moment about P]``
    (base axes) to the platform: ``tau = K J^-T w`` (paper eq. 30).  Raises
    SingularConfiguration if J is singular."""
    _, _, x, info = lapack.dgesv(J.T, wrench)
    if info != 0:
        raise SingularConfiguration("J is singular: no torques apply this wrench")
    return K_diag * x


class TorqueTracking:
    """Track desired joint torques: ``sum_i w_i (tau_i - tau_d,i)^2`` with
    positive per-motor weights (default all 1)."""

    name = "torque"

    def __init__(self, weights=None):
        w = np.ones(6) if weights is None else np.asarray(weights, dtype=float)
        if w.shape != (6,) or not np.all(w > 0) or not np.all(np.isfinite(w)):
            raise InvalidInput("torque weights must be 6 positive finite numbers")
        self.weights = w
        self._H = np.diag(w)
        #: H is diagonal: conditioning only matters for extreme weights
        self.well_conditioned = w.max() <= w.min() / CONDITION_EPS

    def unconstrained(self, tick) -> np.ndarray:
        """The demand itself."""
        return tick.tau_desired

    def objective(self, tick) -> Objective:
        return Objective(self._H, -self.weights * tick.tau_desired)


class WrenchTracking:
    """Track a desired actuation wrench in a weighted norm,
    ``(w(tau) - w_d)^T S (w(tau) - w_d)`` with ``w(tau) = J^T K^-1 tau``
    (``tick.wrench_map``) and S = diag(weights), so that under saturation the
    wrench keeps its direction as well as it can rather than each motor being
    clipped alone.  The default weights are 1 on the force (N) and 1/r^2 on
    the moment (Nm), r the platform radius (m): a moment r F counts like a
    force F."""

    name = "wrench"

    def __init__(self, weights):
        s = np.asarray(weights, dtype=float)
        if s.shape != (6,) or not np.all(s > 0) or not np.all(np.isfinite(s)):
            raise InvalidInput("wrench weights must be 6 positive finite numbers [force x3, moment x3]")
        self.weights = s
        #: H = M^T S M depends on the pose: checked every tick (:func:`condition`)
        self.well_conditioned = False

    def unconstrained(self, tick) -> np.ndarray:
        """``K J^-T w_d``: reproduces the demanded wrench exactly."""
        return wrench_torques(tick.K_diag, tick.J, tick.wrench_desired)

    def objective(self, tick) -> Objective:
        MS = tick.wrench_map.T * self.weights      # M^T S
        return Objective(MS @ tick.wrench_map, -(MS @ tick.wrench_desired))


def condition(obj: Objective, target: np.ndarray, eps: float = CONDITION_EPS) -> Objective:
    """Regularise only where the map is ill-conditioned, without biasing a
    feasible answer: add ``lam/2 |tau - target|^2`` with the unconstrained
    minimiser as target, so the minimiser is unchanged when nothing binds,
    and ``lam = max(0, eps e_max - e_min)`` (eigenvalues of H), zero unless
    cond(H) > 1/eps."""
    e, _, info = lapack.dsyevd(obj.H, compute_v=0)    # ascending eigenvalues; half numpy's eigvalsh call cost
    if info != 0:
        raise SingularConfiguration(f"eigenvalues of the QP Hessian failed (LAPACK info {info})")
    lam = eps * e[-1] - e[0]
    if lam <= 0:
        return obj
    return Objective(obj.H + lam * np.eye(len(target)), obj.c - lam * target)


def stack_objectives(objectives, tick) -> Objective:
    """Sum of the objectives' ``(H, c)``, scaled so that mean(diag H) = 1 (the
    minimiser does not change; the backends' tolerances then mean the same
    thing whatever the units)."""
    H, c = None, None
    for ob in objectives:
        o = ob.objective(tick)
        H, c = (o.H, o.c) if H is None else (H + o.H, c + o.c)
    scale = len(c) / np.trace(H)
    return Objective(H * scale, c * scale)
