"""Feasibility of torques against stacked linear limits, and the scaled
saturation used as the QP's fallback and final guard.

The limits are ``lb <= x <= ub`` (6,) and ``G x <= h`` (G may be None); a point
is feasible when every inequality holds *as computed in floating point*
(no tolerance).
"""
from __future__ import annotations

import numpy as np

__all__ = ["violation", "is_feasible", "largest_step", "scaled_saturation"]


def violation(x, lb, ub, G=None, h=None) -> float:
    """Largest excess of any limit at ``x`` (<= 0 when feasible), in the
    limits' own units (Nm for the boxes, those of h for the inequalities)."""
    v = max(float((lb - x).max()), float((x - ub).max()))
    if G is not None:
        v = max(v, float((G @ x - h).max()))
    return v


def is_feasible(x, lb, ub, G=None, h=None) -> bool:
    """True if ``x`` satisfies every limit exactly as computed."""
    return violation(x, lb, ub, G, h) <= 0.0


def largest_step(x0, d, lb, ub, G=None, h=None) -> float:
    """The largest ``s`` in [0, 1] with ``x0 + s d`` inside the limits, for a
    feasible ``x0`` (the feasible set is convex, so every smaller step is
    inside too).  Ratio test over the rows where ``d`` moves towards a bound;
    slacks are clipped at zero so rounding in x0 cannot make s negative."""
    s = 1.0
    up, dn = d > 0, d < 0
    if up.any():
        s = min(s, float((np.maximum(ub[up] - x0[up], 0.0) / d[up]).min()))
    if dn.any():
        s = min(s, float((np.minimum(lb[dn] - x0[dn], 0.0) / d[dn]).min()))
    if G is not None:
        gd = G @ d
        pos = gd > 0
        if pos.any():
            s = min(s, float((np.maximum(h[pos] - G[pos] @ x0, 0.0) / gd[pos]).min()))
    return max(s, 0.0)


def scaled_saturation(x0, target, lb, ub, G=None, h=None) -> np.ndarray:
    """``x0 + s (target - x0)`` with the largest feasible ``s`` in [0, 1],
    starting from a feasible ``x0``.  Provably feasible: the boxes are
    enforced exactly by a final clip (both ends of the segment are inside
    them); for the inequalities the step is shortened until they hold as
    computed, and ``x0`` itself is returned if rounding never allows it."""
    d = target - x0
    s = largest_step(x0, d, lb, ub, G, h)
    for shrink in (0.0, 1e-12, 1e-9, 1e-6):
        x = np.clip(x0 + (s * (1.0 - shrink)) * d, lb, ub)
        if G is None or (G @ x <= h).all():
            return x
    return x0.copy()
