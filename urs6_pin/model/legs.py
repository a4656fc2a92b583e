"""The legs of a design: per-leg constants, the IKP root and the leg Jacobian rows.

This is the one home of the leg kinematics that every path uses, scalar and
batched: :mod:`urs6_pin.model.kinematics` (IKP, DKP, K and J), the fast
:mod:`urs6_pin.dynamics.feedforward`, the vectorised :mod:`urs6_pin.analysis.workspace` and the
design's own validation.  It depends on nothing but numpy and the
conventions, so :mod:`urs6_pin.model.design` builds a design's
:class:`LegConstants` once, when the design is made (``design.legs``), and
holds it as an immutable part of the design.

Leg i (0-based, see :func:`urs6_pin.conventions.leg_label`) in the base frame:
``a`` its motor point A_i, ``u`` its unit motor axis, ``b0`` the elbow B_i at
theta = 0 (home), ``h`` the distal length |C_i - B_i|, ``cp`` the ball centre
C_i in the platform frame.  The elbow turns about ``u``::

    b_i(theta) = a_i + w_i + cos(theta) v_i + sin(theta) m_i
    w = u u^T (b0 - a),  v = (I - u u^T)(b0 - a),  m = u x (b0 - a)

and eq. 3 of the paper, ``K + L cos(theta) + M sin(theta) = 0``, has the
coefficients (eqs. 4-6, ``ca = c_i - a_i``)::

    K = h^2 - b^2 - |ca|^2 + 2 w . ca,   L = 2 v . ca,   M = 2 m . ca

Its roots, without the division by ``K - L`` of eqs. 10-11::

    theta = atan2(M, L) -+ atan2(sqrt(D), -K),   D = L^2 + M^2 - K^2

written as one ``atan2`` of the root's sine and cosine (times L^2 + M^2),
:func:`ikp_root_terms`.  ``D`` is eq. 25's discriminant divided by 4.
Branch 0 (``+sqrt`` in eq. 10's numerator) has ``K_ii = +sqrt(D) / 2 > 0``,
branch 1 (eq. 11) ``K_ii < 0``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from urs6_pin.conventions import N_LEGS, leg_label
from urs6_pin.exceptions import SingularConfiguration, UnreachablePose
from urs6_pin.inputs import read_only_copy

__all__ = ["LegConstants", "leg_constants", "ikp_coefficients", "ikp_root_terms", "ikp_root",
           "leg_branch_angles", "elbow_points", "leg_jacobian_rows", "check_serial_singularity",
           "unreachable_error", "stretch_margin", "SINGULAR_TOL"]

SINGULAR_TOL = 1e-7
"""|K_ii| / (b_i h_i), and sigma_min of the dimensionless J, below which a
configuration is refused as singular (:class:`SingularConfiguration`)."""


@dataclass(frozen=True, eq=False)
class LegConstants:
    """Constants of the six legs of a design (arrays read-only; see the module
    docstring for the symbols).  Shapes: (6, 3) unless stated.

    ``blen`` (6,) proximal lengths |b0 - a|; ``h``, ``h2`` (6,) distal lengths
    and their squares; ``k0`` (6,) ``h^2 - b^2``; ``klm`` (3, 6, 3) the rows
    ``2 w, 2 v, 2 m`` of eqs. 4-6; ``klm_flat`` (18, 18) the same as one map
    of ``ca.ravel()``; ``base_b`` ``a + w``; ``uxv``, ``uxm`` ``u x v``,
    ``u x m`` (``K_ii = cos(theta) ca . uxv + sin(theta) ca . uxm``);
    ``elbow_map`` (18, 12) ``b.ravel() - base_b.ravel()`` from the interleaved
    ``[cos th_0, sin th_0, cos th_1, ...]``; ``r_aug`` (6, 4) ``[cp, 1]``, so
    that ``C = r_aug @ [q1; q2; q3; p]`` (rows); ``mode_sign`` (6,) +1 for
    branch 0 and -1 for branch 1 of the working mode; ``norm_k`` (6,)
    ``b_i h_i`` (the bound of |K_ii|); ``char_length`` mean |cp| (m, the
    length that makes J's angular columns dimensionless); ``home_det_sign``
    the sign of det J at home."""
    a: np.ndarray
    u: np.ndarray
    w: np.ndarray
    v: np.ndarray
    m: np.ndarray
    blen: np.ndarray
    h: np.ndarray
    h2: np.ndarray
    k0: np.ndarray
    klm: np.ndarray
    klm_flat: np.ndarray
    base_b: np.ndarray
    uxv: np.ndarray
    uxm: np.ndarray
    elbow_map: np.ndarray
    cp: np.ndarray
    r_aug: np.ndarray
    mode_sign: np.ndarray
    norm_k: np.ndarray
    char_length: float
    home_det_sign: float


def leg_constants(a, u, b0, h, c_platform, working_mode, home_rotation, home_translation) -> LegConstants:
    """The :class:`LegConstants` of a geometry (arrays as in
    :class:`urs6_pin.model.design.Design`: base frame, metres; ``c_platform`` in the
    platform frame; the home pose as its rotation and translation)."""
    a, u, b0 = (np.asarray(x, dtype=float) for x in (a, u, b0))
    h = np.asarray(h, dtype=float)
    cp = np.asarray(c_platform, dtype=float)
    r = b0 - a
    w = (r * u).sum(1, keepdims=True) * u
    v = r - w
    m = np.cross(u, r)
    blen = np.linalg.norm(r, axis=1)
    klm = 2.0 * np.stack([w, v, m])
    klm_flat = np.zeros((18, 18))
    elbow_map = np.zeros((18, 12))
    for i in range(N_LEGS):
        for k in range(3):
            klm_flat[k * 6 + i, 3 * i:3 * i + 3] = klm[k, i]
        elbow_map[3 * i:3 * i + 3, 2 * i] = v[i]
        elbow_map[3 * i:3 * i + 3, 2 * i + 1] = m[i]
    # J at home (theta = 0, b = b0): its sign is the one the useful workspace keeps
    R, p = np.asarray(home_rotation, dtype=float), np.asarray(home_translation, dtype=float)
    c_home = cp @ R.T + p
    dist = c_home - b0
    J_home = np.hstack([dist, np.cross(c_home - p, dist)])
    with np.errstate(all="ignore"):
        sign = float(np.sign(np.linalg.det(J_home)))
    return LegConstants(
        a=read_only_copy(a), u=read_only_copy(u), w=read_only_copy(w), v=read_only_copy(v), m=read_only_copy(m),
        blen=read_only_copy(blen),
        h=read_only_copy(h), h2=read_only_copy(h ** 2), k0=read_only_copy(h ** 2 - blen ** 2), klm=read_only_copy(klm),
        klm_flat=read_only_copy(klm_flat), base_b=read_only_copy(a + w), uxv=read_only_copy(np.cross(u, v)),
        uxm=read_only_copy(np.cross(u, m)), elbow_map=read_only_copy(elbow_map), cp=read_only_copy(cp),
        r_aug=read_only_copy(np.hstack([cp, np.ones((N_LEGS, 1))])),
        mode_sign=read_only_copy(np.where(np.asarray(working_mode) == 0, 1.0, -1.0)),
        norm_k=read_only_copy(blen * h), char_length=float(np.linalg.norm(cp, axis=1).mean()), home_det_sign=sign)


def ikp_coefficients(legs: LegConstants, c: np.ndarray):
    """K, L, M of eqs. 4-6, each (N, 6), for ball centres ``c`` (N, 6, 3) in
    the base frame."""
    ca = c - legs.a
    klm = np.einsum("nij,kij->kni", ca, legs.klm)
    K = klm[0] + legs.k0 - (ca * ca).sum(-1)
    return K, klm[1], klm[2]


def ikp_root_terms(K, L, M, s_sqrt_disc):
    """``((L^2 + M^2) cos(theta), (L^2 + M^2) sin(theta))`` of the root
    ``theta = atan2(M, L) - s atan2(sqrt(D), -K)``, with ``s_sqrt_disc`` the
    signed ``s sqrt(D)`` (``s = +1`` branch 0, ``-1`` branch 1).  Plain
    arithmetic: works on floats and on arrays alike."""
    return M * s_sqrt_disc - L * K, -M * K - L * s_sqrt_disc


def ikp_root(K, L, M, s_sqrt_disc):
    """The IKP root (rad, in (-pi, pi], no wrapping and no division) of
    :func:`ikp_root_terms`, on arrays."""
    X, Y = ikp_root_terms(K, L, M, s_sqrt_disc)
    return np.arctan2(Y, X)


def leg_branch_angles(K, L, M, disc):
    """Both IKP roots (N, 2, 6) in (-pi, pi] from eq. 3's coefficients and the
    discriminant ``disc = L^2 + M^2 - K^2`` (which must be >= 0)."""
    sq = np.sqrt(np.maximum(disc, 0.0))
    return np.stack([ikp_root(K, L, M, sq), ikp_root(K, L, M, -sq)], axis=-2)


def elbow_points(legs: LegConstants, theta) -> np.ndarray:
    """Elbow points B_i (6, 3), base frame, for motor angles theta (6,) rad;
    ``theta`` (N, 6) gives (N, 6, 3)."""
    th = np.asarray(theta, dtype=float)[..., None]
    b = np.cos(th) * legs.v
    b += np.sin(th) * legs.m
    b += legs.base_b
    return b


_NEXT, _AFTER = [1, 2, 0], [2, 0, 1]     # columns (y, z, x) and (z, x, y)


def _cross_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise ``a x b`` of two (..., 3) arrays, the same floats as
    ``np.cross`` (the same products and differences) at an eighth of its
    cost on six rows."""
    return a.take(_NEXT, -1) * b.take(_AFTER, -1) - a.take(_AFTER, -1) * b.take(_NEXT, -1)


def leg_jacobian_rows(legs: LegConstants, p, c, b):
    """K diagonal (6,) and J (6, 6) of eqs. 22-24 (twist ``[pdot, omega]``)
    from the platform point ``p`` (3,), ball centres ``c`` and elbows ``b``
    (6, 3), base frame: ``K_ii = ((b_i - a_i) x (c_i - a_i)) . u_i`` and row
    i of J ``[(c_i - b_i)^T, ((c_i - p) x (c_i - b_i))^T]``."""
    cb = c - b
    ba = b - legs.a
    ca = c - legs.a
    Kd = (_cross_rows(ba, ca) * legs.u).sum(-1)
    J = np.concatenate([cb, _cross_rows(c - p, cb)], axis=-1)
    return Kd, J


def check_serial_singularity(Kd: np.ndarray, legs: LegConstants) -> None:
    """Raise :class:`SingularConfiguration` when some |K_ii| / (b_i h_i) is below
    :data:`SINGULAR_TOL` (a leg at a serial singularity)."""
    nk = np.abs(Kd) / legs.norm_k
    if not nk.min() >= SINGULAR_TOL:
        i = int(np.argmin(nk))
        raise SingularConfiguration(f"{leg_label(i)} is at a serial singularity (K_ii = {Kd[i]:.3g}): its "
                                    "motor cannot move the distal link; move the platform away from this pose")


def unreachable_error(disc: np.ndarray, legs: LegConstants, where: str = "") -> UnreachablePose:
    """The :class:`UnreachablePose` for discriminants ``disc`` (6,) (eq. 25 / 4,
    m^4), naming every leg that cannot reach."""
    bad = np.flatnonzero(~(disc >= 0))
    margin = disc / (2 * legs.norm_k) ** 2
    detail = ", ".join(f"{leg_label(i)}: discriminant {disc[i]:.3g} m^4 (normalised {margin[i]:.3g})" for i in bad)
    return UnreachablePose(f"pose{where} is out of reach of {len(bad)} leg(s): {detail}; bring the target "
                           "closer to the workspace (urs6_pin.analysis.workspace.VERIFIED_WORKSPACE)", bad, disc)


def stretch_margin(disc, legs: LegConstants):
    """The discriminant normalised by (2 b_i h_i)^2: sin^2 of the angle by which
    the leg is away from being stretched or folded (1 is best, < 0 unreachable)."""
    return disc / (2 * legs.norm_k) ** 2
