"""Limits of the torque QP: each one a small class giving per-motor bounds or
linear inequalities on the six motor torques ``tau`` (Nm, legs 0..5).

A :class:`Limit` answers :meth:`Limit.bounds` (``lb <= tau <= ub``, a
:class:`Bounds`) or :meth:`Limit.inequalities` (``G tau <= h``, a
:class:`Constraint`) for the current tick, mink's ``compute_qp_inequalities``
pattern; :func:`stack_limits` stacks a list of them.  Stateful limits (the
i^2 t budgets) are advanced by their owner with the torques actually applied
(:meth:`Limit.advance`, which ``TorqueQP.applied`` calls; computing bounds never
changes a limit) and cleared by :meth:`Limit.reset`.  :func:`default_limits`
builds the set a ``TorqueQP`` uses unless it is given one.

``relative`` limits (the torque rate) are expressed about the previous torques
``tick.previous`` and must contain ``tick.anchor``, the feasible point the
owner computes from them once the absolute limits are known (see
:mod:`controllers.qp.torque_qp`).
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np
from scipy.spatial import ConvexHull

from urs6_pin.exceptions import InvalidInput

__all__ = ["Bounds", "Constraint", "Limit", "ThermalLimit", "TorqueRateLimit", "VoltageLimit", "ForceLimit",
           "default_limits", "stack_limits", "binding", "geodesic_directions", "covering_angle",
           "DEFAULT_REVERSAL_TIME"]

#: default torque rate: a full reversal -peak -> +peak takes this long (s)
DEFAULT_REVERSAL_TIME = 0.010


class Bounds(NamedTuple):
    """Per-motor box ``lb <= tau <= ub`` (6,), Nm."""
    lb: np.ndarray
    ub: np.ndarray


class Constraint(NamedTuple):
    """Linear inequalities ``G tau <= h``: G (m, 6) in units of h per Nm."""
    G: np.ndarray
    h: np.ndarray


class Limit:
    """A limit on the motor torques.  Override :meth:`bounds` or
    :meth:`inequalities` (or both); the defaults say "nothing"."""

    #: short name reported in ``TorqueQPResult.active`` when the limit binds
    name: str = "limit"
    #: True if the limit is relative to the previous torques (evaluated after the anchor)
    relative: bool = False
    #: True if the limit reads ``tick.wrench_map`` (the owner then requires the jacobians)
    needs_jacobians: bool = False
    #: True if the limit reads ``tick.theta_dot`` (the owner then requires the motor rates)
    needs_theta_dot: bool = False
    #: the tick (s) the limit was built for, or None if it does not depend on one; its owner checks it
    dt: float | None = None

    def bounds(self, tick) -> Bounds | None:
        """Per-motor torque bounds for this tick, or None."""
        return None

    def inequalities(self, tick) -> Constraint | None:
        """Inequalities ``G tau <= h`` for this tick, or None."""
        return None

    def advance(self, torques: np.ndarray, dt: float) -> None:
        """Account for ``torques`` (6,) Nm applied during ``dt`` s."""

    def reset(self) -> None:
        """Forget any state (a cold start)."""

    def relaxed(self, tick) -> bool:
        """True if this (relative) limit was widened this tick to hold ``tick.anchor``."""
        return False


@numba.njit
def _integrate_budget(e, torques, tc, tc2, dt, empty):  # pragma: no cover  (compiled; tested through ThermalLimit)
    """``e <- max(0, e + (tau^2 - tc^2) dt)`` in place (the numpy form's arithmetic) and its largest entry;
    -1 without touching ``e`` when it is all zero (``empty``) and every |tau| <= tc (it stays zero)."""
    n = torques.shape[0]
    if empty:
        hot = False
        for i in range(n):
            if abs(torques[i]) > tc:
                hot = True
        if not hot:
            return -1.0
    most = 0.0
    for i in range(n):
        x = e[i] + (torques[i] * torques[i] - tc2) * dt
        if x < 0.0:
            x = 0.0
        e[i] = x
        if x > most:
            most = x
    return most


class ThermalLimit(Limit):
    """Continuous and peak current with an i^2 t budget per motor, as servo
    drives implement it.

    State per motor: ``E`` (A^2 s), integrated each tick with the applied
    current ``i = tau / kt``: ``E <- max(0, E + (i^2 - i_c^2) dt)``.  The
    budget is ``E_max = (i_p^2 - i_c^2) t_peak`` (peak current held from cold
    for t_peak uses it up).  The allowed current is

        ``L^2 = i_c^2 + (i_p^2 - i_c^2) g``,  ``g = clip((E_max - E) / (f E_max), 0, 1)``

    i.e. the full peak while less than ``1 - f`` of the budget is used, then a
    fold-back to the continuous current over the last fraction ``f``
    (``foldback``).  Guarantees, for ``dt <= f t_peak`` (checked here):

    * ``i_c <= L <= i_p`` always: the continuous current is allowed
      indefinitely (at ``|i| = i_c`` E does not grow), the peak never exceeded;
    * ``E`` never exceeds ``E_max``: ``L^2 - i_c^2 <= (E_max - E) / (f t_peak)``
      so one tick at ``|i| <= L`` adds at most ``(E_max - E) dt / (f t_peak)``;
    * the limit falls by at most ``(i_p - i_c) dt / (f t_peak)`` per tick
      (``L_k - L_{k+1} <= (L_k - i_c) dt / (f t_peak)``), which
      :attr:`max_drop` gives in Nm.  Held at the limit from cold, the current
      stays at the peak for ``(1 - f) t_peak`` and then decays to the
      continuous one (``L^2 - i_c^2`` exponentially, time constant
      ``f t_peak``).

    The limits are given as torques (Nm; a drive's currents times kt) and the
    state is kept as ``kt^2 E`` (Nm^2 s), so that the continuous and the peak
    torque are allowed exactly, not to within a rounding of ``kt (tau / kt)``.
    """

    def __init__(self, name: str, continuous_torque: float, peak_torque: float, peak_time: float,
                 torque_constant: float, dt: float, foldback: float = 0.1):
        tc, tpk, tp, kt, f = (float(v) for v in (continuous_torque, peak_torque, peak_time, torque_constant,
                                                  foldback))
        if not (0 < tc <= tpk and math.isfinite(tpk)):
            raise InvalidInput(f"{name}: need 0 < continuous ({tc} Nm) <= peak ({tpk} Nm)")
        if not (kt > 0 and math.isfinite(kt)):
            raise InvalidInput(f"{name}: torque constant must be positive, got {kt} Nm/A")
        if not (0 < f <= 1):
            raise InvalidInput(f"{name}: foldback fraction must be in (0, 1], got {f}")
        if not (tp > 0 and dt <= f * tp):
            raise InvalidInput(f"{name}: need peak_time * foldback >= dt ({tp} s * {f} < {dt} s): the i^2 t "
                               "budget could otherwise be overrun within one tick")
        self.name = name
        self.dt = float(dt)
        self.continuous_torque, self.peak_torque, self.peak_time, self.foldback = tc, tpk, tp, f
        self.torque_constant = kt
        self.continuous_current, self.peak_current = tc / kt, tpk / kt
        self._tc2 = tc * tc
        self._span = tpk * tpk - tc * tc                 # Nm^2
        self._budget = self._span * tp                   # Nm^2 s (= kt^2 E_max)
        self.budget = self._budget / kt ** 2             # E_max, A^2 s
        self._inv_fe = 1.0 / (f * self._budget) if self._budget > 0 else 0.0
        self.max_drop = (tpk - tc) * dt / (f * tp)       # Nm per tick, see the class docstring
        self._knee = (1.0 - f) * self._budget            # below it: the full peak
        peak = np.full(6, tpk)
        self._peak_bounds = Bounds(-peak, peak)
        for a in self._peak_bounds:
            a.flags.writeable = False
        self._e = np.zeros(6)                            # kt^2 E, Nm^2 s
        self._cool = True                                # every E <= knee
        self._empty = True                               # every E == 0
        _integrate_budget(np.zeros(6), np.zeros(6), tc, self._tc2, dt, True)   # compiled here, not in a tick

    @property
    def energy(self) -> np.ndarray:
        """E (6,), A^2 s: the i^2 t used above the continuous current."""
        return self._e / self.torque_constant ** 2

    def reset(self) -> None:
        self._e[:] = 0.0
        self._cool = self._empty = True

    def torque_limit(self) -> np.ndarray:
        """Allowed |torque| (6,), Nm, for the coming tick (kt times the current limit)."""
        if self._cool:
            return self._peak_bounds.ub.copy()
        g = np.minimum(np.maximum((self._budget - self._e) * self._inv_fe, 0.0), 1.0)
        return np.maximum(np.sqrt(self._tc2 + self._span * g), self.continuous_torque)

    def current_limit(self) -> np.ndarray:
        """Allowed |current| (6,), A, for the coming tick."""
        return self.torque_limit() / self.torque_constant

    def bounds(self, tick) -> Bounds:
        if self._cool:
            return self._peak_bounds
        ub = self.torque_limit()
        return Bounds(-ub, ub)

    def advance(self, torques: np.ndarray, dt: float) -> None:
        """(finite torques: TorqueQP.applied checks them)"""
        most = _integrate_budget(self._e, torques, self.continuous_torque, self._tc2, dt, self._empty)
        if most < 0.0:
            return                                       # nothing used, nothing used now: E stays 0
        self._cool = most <= self._knee
        self._empty = most == 0.0


class TorqueRateLimit(Limit):
    """``|tau - tau_prev| <= rate dt`` per motor (rate in Nm/s), with
    ``tau_prev = tick.previous``; each motor's interval is widened just
    enough to hold ``tick.anchor``, the feasible point the owner derives from
    the previous torques (nothing is widened when the anchor lies within
    ``tau_prev +- rate dt``, the normal case; see
    :mod:`controllers.qp.torque_qp`)."""

    name = "rate"
    relative = True

    def __init__(self, rate: float, dt: float):
        rate = float(rate)
        if not rate > 0:
            raise InvalidInput(f"torque rate must be positive (math.inf for none), got {rate} Nm/s")
        self.rate = rate
        self.dt = float(dt)
        self.step = rate * dt                               # Nm per tick

    def bounds(self, tick) -> Bounds:
        return Bounds(np.minimum(tick.previous - self.step, tick.anchor),
                      np.maximum(tick.previous + self.step, tick.anchor))

    def relaxed(self, tick) -> bool:
        return bool((np.abs(tick.anchor - tick.previous) > self.step).any())


class VoltageLimit(Limit):
    """Drive voltage: ``R |i| + k_e |theta_dot| <= V_bus`` per motor, i.e.
    ``|i| <= max(0, V_bus - k_e |theta_dot|) / R`` (A), with ``k_e = kt`` (an
    SI brushless motor: back-EMF constant in V s/rad equals the torque
    constant in Nm/A).  Symmetric and conservative: it also forbids some
    braking currents the drive could deliver, and keeps zero torque feasible
    (above the no-load speed it allows only zero).  Ignores the winding
    inductance and the drive's own voltage drop."""

    name = "voltage"
    needs_theta_dot = True

    def __init__(self, bus_voltage: float, winding_resistance: float, torque_constant: float):
        v, r, kt = float(bus_voltage), float(winding_resistance), float(torque_constant)
        if not (v > 0 and r > 0 and kt > 0 and math.isfinite(v) and math.isfinite(r)):
            raise InvalidInput(f"voltage limit needs positive bus voltage ({v} V) and winding resistance ({r} Ohm)")
        self.bus_voltage, self.winding_resistance, self.torque_constant = v, r, kt

    def bounds(self, tick) -> Bounds:
        kt = self.torque_constant
        ub = np.maximum(self.bus_voltage - kt * np.abs(tick.theta_dot), 0.0) * (kt / self.winding_resistance)
        return Bounds(-ub, ub)


def geodesic_directions(level: int = 1) -> np.ndarray:
    """Vertices of the geodesic icosphere of subdivision ``level`` (unit
    vectors, (10 * 4^level + 2, 3)): 12, 42, 162, 642 directions.  The set is
    symmetric under x -> -x."""
    t = (1 + 5 ** 0.5) / 2
    v = [np.array(p, float) / math.hypot(1, t) for p in
         [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
          (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]]
    faces = ConvexHull(np.array(v)).simplices
    for _ in range(int(level)):
        mid: dict[tuple[int, int], int] = {}
        new = []
        for a, b, c in faces:
            ab, bc, ca = (_midpoint(v, mid, i, j) for i, j in ((a, b), (b, c), (c, a)))
            new += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new
    return np.array(v)


def _midpoint(v: list, mid: dict, a: int, b: int) -> int:
    """Index in v of the unit midpoint of v[a], v[b] (added once per edge)."""
    key = (min(a, b), max(a, b))
    if key not in mid:
        m = v[a] + v[b]
        v.append(m / np.linalg.norm(m))
        mid[key] = len(v) - 1
    return mid[key]


def covering_angle(directions: np.ndarray) -> float:
    """The covering radius (rad) of unit vectors (k, 3) on the sphere: the
    smallest alpha such that every unit vector is within alpha of one of them.
    Exact: the points farthest from the set are the circumcentres of the
    spherical Delaunay triangles, i.e. of the facets of the convex hull; a
    facet with outward unit normal m and offset d (``m . x = d`` on it) has its
    vertices at angle ``acos(d)`` from m.  Raises InvalidInput if the set does
    not surround the origin (then some direction has no neighbour within 90
    degrees)."""
    n = np.asarray(directions, dtype=float)
    if n.ndim != 2 or n.shape[1] != 3 or n.shape[0] < 4 or not np.allclose(np.linalg.norm(n, axis=1), 1.0):
        raise InvalidInput("directions must be (k >= 4, 3) unit vectors")
    d = -ConvexHull(n).equations[:, 3]
    if d.min() <= 1e-9:
        raise InvalidInput("directions do not surround the origin: some force direction would be unbounded")
    return math.acos(min(1.0, d.min()))


class ForceLimit(Limit):
    """Collaborative force limit: the force part ``F`` of the actuation wrench
    ``w = J^T K^-1 tau`` stays within ``|F| <= F_max`` in every direction.

    With unit directions ``n_k`` covering the sphere to the angle ``alpha``
    (every unit vector within alpha of some n_k), the constraints
    ``n_k . F <= F_max cos(alpha)`` imply ``|F| <= F_max``: for F != 0 and
    ``u = F / |F|`` pick k with ``n_k . u >= cos(alpha)``; then
    ``|F| cos(alpha) <= n_k . F <= F_max cos(alpha)``.  The polytope contains
    the ball of radius ``F_max cos(alpha)``, so it gives away at most that
    factor.  Default directions: the 42-vertex icosphere, alpha = 20.9 deg,
    cos(alpha) = 0.934.  Needs ``tick.wrench_map`` (``J^T K^-1``, 6x6)."""

    name = "force"
    needs_jacobians = True

    def __init__(self, force_max: float, directions=None):
        fm = float(force_max)
        if not (fm > 0 and math.isfinite(fm)):
            raise InvalidInput(f"force limit must be a positive number of newtons, got {force_max}")
        n = geodesic_directions(1) if directions is None else np.asarray(directions, dtype=float)
        if n.ndim == 0:
            n = geodesic_directions(int(n))
        self.alpha = covering_angle(n)
        self.directions = n
        self.force_max = fm
        self.h = np.full(len(n), fm * math.cos(self.alpha))

    def inequalities(self, tick) -> Constraint:
        return Constraint(self.directions @ tick.wrench_map[:3], self.h)


def default_limits(design, dt: float = 1e-3, *, motor_peak_time: float = 2.0, drive_peak_time: float = 2.0,
                   foldback: float = 0.1, torque_rate: float | None = None, force_limit: float | None = None,
                   force_directions=None, bus_voltage: float | None = None,
                   winding_resistance: float | None = None) -> list[Limit]:
    """The limits a ``TorqueQP`` uses unless given ``limits=``, in this order
    (reasons and figures in :mod:`controllers.qp`):

    1. ``ThermalLimit("motor")``: the motor's continuous and peak torque
       (``design.motor``) with an i^2 t budget of ``motor_peak_time`` s and the
       fold-back over the last ``foldback`` of it;
    2. ``ThermalLimit("drive")``: the same for the drive's continuous and peak
       current (``design.drive``), ``drive_peak_time`` s;
    3. ``VoltageLimit``, only with both ``bus_voltage`` (V) and
       ``winding_resistance`` (Ohm);
    4. ``ForceLimit``, only with ``force_limit`` (N; over ``force_directions``,
       default the 42-vertex icosphere);
    5. ``TorqueRateLimit`` of ``torque_rate`` Nm/s (None: ``2 peak /
       DEFAULT_REVERSAL_TIME``, 500 Nm/s for the shipped motor), unless
       ``torque_rate`` is ``math.inf``.

    ``dt`` (s) is the tick they are built for."""
    mot, drv = design.motor, design.drive
    kt = float(mot.torque_constant)
    limits: list[Limit] = [
        ThermalLimit("motor", mot.continuous_torque, mot.peak_torque, motor_peak_time, kt, dt, foldback),
        ThermalLimit("drive", kt * drv.continuous_current, kt * drv.peak_current, drive_peak_time, kt, dt, foldback)]
    if (bus_voltage is None) != (winding_resistance is None):
        raise InvalidInput("the voltage limit needs both bus_voltage and winding_resistance (or neither)")
    if bus_voltage is not None:
        limits.append(VoltageLimit(bus_voltage, winding_resistance, kt))
    if force_limit is not None:
        limits.append(ForceLimit(force_limit, force_directions))
    rate = 2.0 * mot.peak_torque / DEFAULT_REVERSAL_TIME if torque_rate is None else float(torque_rate)
    if rate != math.inf:
        limits.append(TorqueRateLimit(rate, dt))
    return limits


def stack_limits(limits, tick, parts: list | None = None):
    """Intersect the limits: ``(lb, ub, G, h)`` with the boxes combined
    elementwise (max of lower, min of upper bounds) and the inequalities
    stacked (G, h None if there are none).  If ``parts`` is a list, each
    limit's ``(name, Bounds or None, Constraint or None)`` is appended to it.
    The arrays may be a limit's own (read-only): do not write into them."""
    lb, ub, Gs, hs = None, None, [], []
    for lim in limits:
        b = lim.bounds(tick)
        if b is not None:
            if lb is None:
                lb, ub = b.lb, b.ub
            else:
                lb, ub = np.maximum(lb, b.lb), np.minimum(ub, b.ub)
        c = lim.inequalities(tick)
        if c is not None:
            Gs.append(c.G)
            hs.append(c.h)
        if parts is not None:
            parts.append((lim.name, b, c))
    if lb is None:
        lb, ub = np.full(6, -np.inf), np.full(6, np.inf)
    if not Gs:
        return lb, ub, None, None
    if len(Gs) == 1:
        return lb, ub, Gs[0], hs[0]
    return lb, ub, np.vstack(Gs), np.concatenate(hs)


def binding(x, parts, tol: float) -> tuple[str, ...]:
    """Names of the limits in ``parts`` (as filled by :func:`stack_limits`)
    that bind at ``x`` within ``tol`` (their units)."""
    names = []
    for name, b, c in parts:
        if (b is not None and ((x >= b.ub - tol) | (x <= b.lb + tol)).any()) or \
                (c is not None and (c.G @ x >= c.h - tol).any()):
            names.append(name)
    return tuple(names)
