"""Analytic kinematics of the 6-URS robot (paper sections 2-3, eqs. 1-36).

Twist order ``[pdot, omega]`` and wrench order ``[force, moment]`` as stated in
:mod:`urs6_pin.conventions`; so ``J`` here is the paper's eq. 24 with its two
column blocks swapped.  Leg ``i`` is 0-based.

Inverse kinematics
    Each leg obeys eq. 3, ``K_i + L_i cos(theta_i) + M_i sin(theta_i) = 0``
    (eqs. 4-6; the coefficients and the root live in :mod:`urs6_pin.model.legs`).
    Writing ``L cos + M sin = R cos(theta - phi)`` with ``phi = atan2(M, L)``
    gives the two roots without the division by ``K_i - L_i`` of eqs. 10-11::

        theta = atan2(M, L) -+ atan2(sqrt(D), -K),   D = L^2 + M^2 - K^2

    ``D`` is eq. 25's discriminant (divided by 4).  Erratum: eqs. 10-11 print
    ``sqrt(M^2 + K^2 - L^2)``; the discriminant of eq. 9 is ``M^2 - K^2 + L^2``
    as eq. 25 has it.  Branch 0 is eq. 10's root (``+sqrt`` in the numerator)
    and has ``K_ii = +sqrt(D)/2 > 0``; branch 1 is eq. 11's root with
    ``K_ii < 0``.  Branch index ``k`` of the 64 combinations sets leg ``i`` on
    branch ``(k >> i) & 1``.

Direct kinematics
    The paper's Newton-Raphson on ``s = [p, q1, q2, q3]`` (eqs. 12-15) with the
    analytic 12x12 Jacobian of eq. 13, followed by a projection of ``Q`` on
    SO(3).  A cold start (no guess) follows a path in joint space from the home
    pose (predictor-corrector continuation) so that it lands in the assembly
    mode connected to home.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import pinocchio as pin
from scipy.linalg.lapack import dgesv

from urs6_pin.conventions import N_LEGS, leg_label
from urs6_pin.exceptions import InvalidInput, NoConvergence, UnreachablePose
from urs6_pin.inputs import angles6, as_pose, check_rotation_translation, read_pose, vector6
from urs6_pin.model.design import Design
from urs6_pin.model.legs import (
    SINGULAR_TOL,
    check_serial_singularity,
    elbow_points,
    ikp_coefficients,
    ikp_root,
    leg_branch_angles,
    leg_jacobian_rows,
    stretch_margin,
    unreachable_error,
)

__all__ = [
    "as_pose", "platform_points", "proximal_points",
    "inverse_kinematics", "inverse_kinematics_all", "inverse_kinematics_batch", "reachability",
    "forward_kinematics", "assembly_modes", "DKPSolver", "FastDKP", "dkp_residual",
    "jacobians", "jacobians_diag", "jacobian_derivatives", "joint_velocities", "joint_accelerations",
    "singularity_measures", "SingularityMeasures", "Reachability", "branch_bits",
    "jacobians_batch", "singularity_measures_batch", "dimensionless_jacobian", "SINGULAR_TOL",
    "THETA_CLOSURE_TOL",
]

THETA_CLOSURE_TOL = 1e-5
"""Largest leg-length error ``| |c_i - b_i(theta)| - h_i |`` (m) with which a
``theta`` passed with a pose (:func:`jacobians` and the functions built on
it) is accepted as the motor angles of that pose: 10 um, ten times the
simulator's closure guard and three times the half-count error of the
encoders, while a theta of a pose 0.1 mm away, or one leg on its other
branch, is far beyond it.  J's rows are ``c_i - b_i``, so an error within it
moves J by at most about ``THETA_CLOSURE_TOL / h_i`` (1e-4) relative."""


def branch_bits(branch) -> np.ndarray:
    """Per-leg branch (6,) of 0/1 from an index 0..63 or a sequence of six 0/1."""
    if isinstance(branch, (int, np.integer)) and not isinstance(branch, bool):
        if not 0 <= branch < 64:
            raise InvalidInput(f"branch index must be in 0..63, got {branch}")
        return (int(branch) >> np.arange(N_LEGS)) & 1
    b = np.asarray(branch)
    if b.shape != (N_LEGS,) or not np.isin(b, (0, 1)).all():
        raise InvalidInput(f"branch must be an index 0..63 or six 0/1 values, got {branch!r}")
    return b.astype(int)


# ------------------------------------------------------------- geometry of a pose
def platform_points(design: Design, pose) -> np.ndarray:
    """Ball-joint centres C_i (6, 3) in the base frame for a pose."""
    pose = read_pose(pose)
    return design.c_platform @ pose.rotation.T + pose.translation


def proximal_points(design: Design, theta) -> np.ndarray:
    """Elbow points B_i (6, 3) in the base frame for actuated angles theta
    (rad); ``theta`` may also be (N, 6), giving (N, 6, 3)."""
    return elbow_points(design.legs, theta)


class Reachability(NamedTuple):
    """Eq. 25 diagnostics for one pose: ``discriminant`` (6,) in m^4 (the
    paper's Delta_i / 4), ``reachable`` (6,) bool and ``margin`` (6,) the
    discriminant normalised by (2 b_i h_i)^2, i.e. sin^2 of the angle by which
    the leg is away from being stretched or folded (1 is best, < 0 unreachable)."""
    discriminant: np.ndarray
    reachable: np.ndarray
    margin: np.ndarray


def reachability(design: Design, pose) -> Reachability:
    """Which legs can reach a pose, and by how much (eq. 25)."""
    c = platform_points(design, pose)[None]
    K, L, M = ikp_coefficients(design.legs, c)
    disc = (L * L + M * M - K * K)[0]
    return Reachability(disc, disc >= 0, stretch_margin(disc, design.legs))


def inverse_kinematics(design: Design, pose, branch=None) -> np.ndarray:
    """Actuated angles theta (6,), rad, that place the platform at ``pose``.

    ``branch``: None for the design's working mode, an index 0..63, or six
    0/1 values (see the module docstring).  Raises :class:`UnreachablePose`
    naming the legs whose discriminant (eq. 25) is negative, and
    :class:`InvalidInput` for a bad pose.
    """
    if isinstance(pose, pin.SE3):
        R, p = pose.rotation, pose.translation
        check_rotation_translation(R, p)
    else:
        pose = read_pose(pose)                         # validates
        R, p = pose.rotation, pose.translation
    k = design.legs
    ca = k.cp @ R.T
    ca += p - k.a
    klm = k.klm_flat @ ca.ravel()                     # [2 w.ca, 2 v.ca, 2 m.ca], (18,)
    K = klm[:6] + k.k0
    K -= np.einsum("ij,ij->i", ca, ca)
    L, M = klm[6:12], klm[12:]
    disc = L * L + M * M - K * K
    if not disc.min() >= 0:
        raise unreachable_error(disc, k)
    s = k.mode_sign if branch is None else 1.0 - 2.0 * branch_bits(branch)
    return ikp_root(K, L, M, s * np.sqrt(disc))


def inverse_kinematics_all(design: Design, pose) -> np.ndarray:
    """All 64 IKP solutions (64, 6); row k has leg i on branch (k >> i) & 1."""
    pose = read_pose(pose)
    c = platform_points(design, pose)[None]
    K, L, M = ikp_coefficients(design.legs, c)
    disc = L * L + M * M - K * K
    if disc.min() < 0:
        raise unreachable_error(disc[0], design.legs)
    both = leg_branch_angles(K, L, M, disc)[0]          # (2, 6)
    bits = (np.arange(64)[:, None] >> np.arange(N_LEGS)) & 1
    return both[bits, np.arange(N_LEGS)]


def inverse_kinematics_batch(design: Design, rotations, positions, branch=None, *,
                             return_mask: bool = False, chunk: int = 16384):
    """Vectorised IKP for N poses: ``rotations`` (N, 3, 3), ``positions`` (N, 3).

    Returns theta (N, 6).  If any pose is unreachable, raises
    :class:`UnreachablePose` (``legs`` of the first one), unless
    ``return_mask=True``: then returns ``(theta, reachable)`` where
    ``reachable`` (N,) is True for poses all six legs reach and the rows of
    theta for the others are set to 0 (do not use them).  Rotations are not
    checked for orthonormality here (the caller builds them); non-finite
    inputs raise :class:`InvalidInput`.
    """
    R, P = _batch(rotations, positions)
    k = design.legs
    sign = k.mode_sign if branch is None else 1.0 - 2.0 * branch_bits(branch)
    n = R.shape[0]
    theta = np.empty((n, N_LEGS))
    ok = np.empty(n, dtype=bool)
    # c_i - a_i = R c_i^P + p - a_i, computed as one GEMM per chunk
    cpT = k.cp.T
    for s in range(0, n, chunk):
        e = min(n, s + chunk)
        m = e - s
        ca = (R[s:e].reshape(3 * m, 3) @ cpT).reshape(m, 3, N_LEGS).transpose(0, 2, 1)
        ca = ca + (P[s:e, None, :] - k.a)
        K = np.einsum("nij,ij->ni", ca, k.klm[0])
        K += k.k0
        K -= np.einsum("nij,nij->ni", ca, ca)
        L = np.einsum("nij,ij->ni", ca, k.klm[1])
        M = np.einsum("nij,ij->ni", ca, k.klm[2])
        disc = L * L + M * M - K * K
        good = disc >= 0
        ok[s:e] = good.all(1)
        np.maximum(disc, 0.0, out=disc)
        np.sqrt(disc, out=disc)
        disc *= sign
        theta[s:e] = ikp_root(K, L, M, disc)
    if not ok.all():
        if not return_mask:
            i = int(np.flatnonzero(~ok)[0])
            pose_i = pin.SE3(R[i], P[i])
            try:
                inverse_kinematics(design, pose_i, branch)
            except UnreachablePose as err:
                raise UnreachablePose(f"{(~ok).sum()} of {n} poses unreachable; first is #{i}: {err}",
                                      err.legs, err.discriminant) from None
        theta[~ok] = 0.0
    return (theta, ok) if return_mask else theta


# ------------------------------------------------------------------ Jacobians
def _batch(rotations, positions):
    """Validated float arrays (N, 3, 3) and (N, 3) of a batch of poses."""
    try:
        R = np.asarray(rotations, dtype=float)
        P = np.asarray(positions, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput("rotations and positions must be arrays of numbers") from None
    if R.ndim != 3 or R.shape[1:] != (3, 3) or P.shape != (R.shape[0], 3):
        raise InvalidInput(f"expected rotations (N, 3, 3) and positions (N, 3), got {R.shape} and {P.shape}")
    if not (np.isfinite(R).all() and np.isfinite(P).all()):
        raise InvalidInput("rotations or positions contain NaN or inf")
    return R, P


def _legs_state(design: Design, pose, theta):
    """(p, c, b, theta) of a pose: platform point, ball centres, elbows, angles.
    A given ``theta`` must close the legs at the pose (``_check_closure``)."""
    pose = read_pose(pose)
    R, p = pose.rotation, pose.translation
    c = design.c_platform @ R.T + p
    if theta is None:
        th = inverse_kinematics(design, pose)
        b = elbow_points(design.legs, th)
    else:
        th = angles6(theta)
        b = elbow_points(design.legs, th)
        _check_closure(design.legs, c, b)
    return p, c, b, th


def _check_closure(k, c: np.ndarray, b: np.ndarray) -> None:
    """InvalidInput unless every leg closes, ``| |c_i - b_i| - h_i | <=
    THETA_CLOSURE_TOL``.  Cheap test first: with ``e = |cb| - h``,
    ``|cb|^2 - h^2 = e (2 h + e)``, and ``|e (2 h + e)| <= tol (2 h_min - tol)``
    implies ``|e| <= tol``; past it the exact errors decide (and name the leg)."""
    cb = c - b
    f = np.vecdot(cb, cb)
    f -= k.h2
    tol = THETA_CLOSURE_TOL
    if not max(map(abs, f.tolist())) <= tol * (2.0 * min(k.h.tolist()) - tol):   # NaN fails too
        err = np.sqrt(np.vecdot(cb, cb)) - k.h
        i = int(np.argmax(np.nan_to_num(np.abs(err), nan=np.inf)))
        if abs(err[i]) <= tol:
            return
        raise InvalidInput(f"theta does not close the legs at this pose: |C_i - B_i(theta)| - h_i is "
                           f"{err[i]:.3g} m at {leg_label(i)} (largest of the six; tolerance "
                           f"THETA_CLOSURE_TOL = {THETA_CLOSURE_TOL:g} m), so J and K would be those of no "
                           "configuration; pass theta=None for the working-mode IKP of the pose, or the angles "
                           "of this pose (inverse_kinematics(design, pose, branch))")


def jacobians_diag(design: Design, pose, theta=None):
    """K's diagonal (6,) and J (6, 6) of eqs. 22-24 (see :func:`jacobians`):
    the form the controllers and statics use."""
    p, c, b, _ = _legs_state(design, pose, theta)
    return leg_jacobian_rows(design.legs, p, c, b)


def jacobians(design: Design, pose, theta=None):
    """K (6, 6, diagonal) and J (6, 6) of eqs. 22-24 with ``K theta_dot = J xdot``
    and ``xdot = [pdot, omega]`` (base frame).  Row i of J is
    ``[(c_i - b_i)^T, ((c_i - p) x (c_i - b_i))^T]``; ``K_ii = ((b_i - a_i) x
    (c_i - a_i)) . u_i``.  ``theta`` (rad) defaults to the working-mode IKP;
    pass it to evaluate another branch: it must close every leg at the pose
    to :data:`THETA_CLOSURE_TOL` (m of leg length), else :class:`InvalidInput`
    names theta, the leg and the error (the same for every function here that
    takes a pose and a theta)."""
    Kd, J = jacobians_diag(design, pose, theta)
    return np.diag(Kd), J


def jacobian_derivatives(design: Design, pose, twist, theta=None, theta_dot=None):
    """Time derivatives (Kdot, Jdot) along a motion with twist ``[pdot, omega]``
    (eqs. 35-36 with eq. 19 corrected: bdot_i = thetadot_i u_i x (b_i - a_i)).
    ``theta_dot`` defaults to ``K^-1 J twist``."""
    k = design.legs
    p, c, b, th = _legs_state(design, pose, theta)
    xd = vector6(twist, "twist")
    pd, w = xd[:3], xd[3:]
    Kd, J = leg_jacobian_rows(k, p, c, b)
    if theta_dot is None:
        check_serial_singularity(Kd, k)
        thd = (J @ xd) / Kd
    else:
        thd = angles6(theta_dot, "theta_dot")
    ba, ca, cp, cb = b - k.a, c - k.a, c - p, c - b
    bd = thd[:, None] * np.cross(k.u, ba)
    cd = pd + np.cross(w, cp)
    Kdot = (np.cross(bd, ca) + np.cross(ba, cd)) * k.u
    cbd = cd - bd
    Jdot = np.hstack([cbd, np.cross(cd - pd, cb) + np.cross(cp, cbd)])
    return np.diag(Kdot.sum(1)), Jdot


def joint_velocities(design: Design, pose, twist, theta=None) -> np.ndarray:
    """theta_dot = K^-1 J xdot (the paper's eq. 33), rad/s."""
    Kd, J = jacobians_diag(design, pose, theta)
    check_serial_singularity(Kd, design.legs)
    return (J @ vector6(twist, "twist")) / Kd


def joint_accelerations(design: Design, pose, twist, twist_dot, theta=None):
    """(theta_dot, theta_ddot) from eq. 34:
    ``theta_ddot = K^-1 (J xddot + Jdot xdot - Kdot theta_dot)`` with
    ``xddot = [pddot, omegadot]`` (rad/s, rad/s^2)."""
    p, c, b, th = _legs_state(design, pose, theta)
    xd = vector6(twist, "twist")
    xdd = vector6(twist_dot, "twist_dot")
    Kd, J = leg_jacobian_rows(design.legs, p, c, b)
    check_serial_singularity(Kd, design.legs)
    thd = (J @ xd) / Kd
    Kdot, Jdot = jacobian_derivatives(design, pose, xd, th, thd)
    thdd = (J @ xdd + Jdot @ xd - np.diag(Kdot) * thd) / Kd
    return thd, thdd


class SingularityMeasures(NamedTuple):
    """Distances to singularity at one pose.

    ``det_J``: det of J (units m^9; its sign is what the paper maps).
    ``sigma_min``: smallest singular value of the dimensionless J (rows divided
    by h_i, angular columns by the characteristic length = mean |c_i^P|).
    ``k_min``: smallest |K_ii| / (b_i h_i), in [0, 1] (0: serial singularity).
    ``condition``: condition number of the dimensionless J.
    """
    det_J: float
    sigma_min: float
    k_min: float
    condition: float


def singularity_measures(design: Design, pose, theta=None) -> SingularityMeasures:
    """Singularity measures of a pose (see :class:`SingularityMeasures`)."""
    k = design.legs
    Kd, J = jacobians_diag(design, pose, theta)
    s = np.linalg.svd(dimensionless_jacobian(design, J), compute_uv=False)
    return SingularityMeasures(float(np.linalg.det(J)), float(s[-1]),
                               float((np.abs(Kd) / k.norm_k).min()),
                               float(s[0] / s[-1]) if s[-1] > 0 else math.inf)


def dimensionless_jacobian(design: Design, J: np.ndarray) -> np.ndarray:
    """J (..., 6, 6) made dimensionless: rows divided by h_i, angular columns
    by the characteristic length mean |c_i^P| (a new array)."""
    k = design.legs
    Jn = J / k.h[:, None]
    Jn[..., 3:] /= k.char_length
    return Jn


def jacobians_batch(design: Design, rotations, positions, theta=None):
    """K diagonals (N, 6) and J (N, 6, 6) for N poses (working-mode IKP unless
    ``theta`` (N, 6) is given).  Raises :class:`UnreachablePose` like
    :func:`inverse_kinematics_batch`."""
    k = design.legs
    R, P = _batch(rotations, positions)
    th = inverse_kinematics_batch(design, R, P) if theta is None else np.asarray(theta, dtype=float)
    c = np.einsum("njk,ik->nij", R, k.cp) + P[:, None, :]
    b = elbow_points(k, th)
    cb = c - b
    Kd = (np.cross(b - k.a, c - k.a) * k.u).sum(-1)
    J = np.concatenate([cb, np.cross(c - P[:, None, :], cb)], axis=-1)
    return Kd, J


def singularity_measures_batch(design: Design, rotations, positions, theta=None) -> SingularityMeasures:
    """:class:`SingularityMeasures` of N poses, each field an (N,) array."""
    k = design.legs
    Kd, J = jacobians_batch(design, rotations, positions, theta)
    s = np.linalg.svd(dimensionless_jacobian(design, J), compute_uv=False)
    with np.errstate(divide="ignore"):
        cond = np.where(s[:, -1] > 0, s[:, 0] / np.where(s[:, -1] > 0, s[:, -1], 1.0), np.inf)
    return SingularityMeasures(np.linalg.det(J), s[:, -1], (np.abs(Kd) / k.norm_k).min(-1), cond)


# ------------------------------------------------------------ direct kinematics
def dkp_residual(design: Design, s: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Eq. 13: the 12 DKP equations at ``s = [p, q1, q2, q3]`` (columns of Q)
    for elbow points ``b`` (6, 3).  Reference implementation for tests."""
    k = design.legs
    s = np.asarray(s, dtype=float)
    p, q1, q2, q3 = s[:3], s[3:6], s[6:9], s[9:12]
    cb = k.cp[:, :1] * q1 + k.cp[:, 1:2] * q2 + k.cp[:, 2:] * q3 + p - b
    Q = np.column_stack([q1, q2, q3])
    return np.concatenate([(cb * cb).sum(1) - k.h2,
                           [q1 @ q2, q1 @ q3, q2 @ q3, q1 @ q1 - 1, q2 @ q2 - 1, np.linalg.det(Q) - 1]])


def _orthonormality_map() -> np.ndarray:
    """(45, 9): the 5 orthonormality rows of eq. 13's Jacobian are linear in
    q = [q1, q2, q3]: ``J[6 + r, 3 a + j] = sum_v T[9 r + 3 a + j, v] q_v``."""
    T = np.zeros((5, 9, 9))
    for r, pairs in enumerate([((0, 1), (1, 0)), ((0, 2), (2, 0)), ((1, 2), (2, 1)), ((0, 0, 2.0),), ((1, 1, 2.0),)]):
        for pr in pairs:
            blk, src, w = pr[0], pr[1], (pr[2] if len(pr) > 2 else 1.0)   # d/d q_blk of (q_blk . q_src)
            for j in range(3):
                T[r, 3 * blk + j, 3 * src + j] = w
    T = T.reshape(45, 9)
    T.setflags(write=False)
    return T


_T_ORTH = _orthonormality_map()


def _check_finite_guess(guess: pin.SE3) -> None:
    """InvalidInput if a DKP guess holds NaN or inf (then the cause of a failed iteration)."""
    if not (np.isfinite(guess.rotation).all() and np.isfinite(guess.translation).all()):
        raise InvalidInput(f"guess contains NaN or inf: {guess}")


class DKPSolver:
    """The paper's 12-unknown Newton-Raphson (eqs. 12-15) with preallocated
    buffers, for one design.  Reuse one instance in a control loop; an
    instance is scratch space: do not share it between threads.

    Internally the unknowns are ``X`` (4, 3) with rows ``[q1; q2; q3; p]``
    (``X = pose.homogeneous[:3].T``, so that ``C = r_aug @ X``); the public
    :func:`dkp_residual` and :meth:`jacobian` keep the paper's order
    ``s = [p, q1, q2, q3]``.

    ``tol`` is on the leg-length error |c_i - b_i| - h_i (m) and on the
    orthonormality equations; ``max_iter`` caps the iterations of one solve.
    """

    def __init__(self, design: Design, tol: float = 1e-12, max_iter: int = 25, step_tol: float = 1e-7):
        self.design = design
        self.k = design.legs
        self.tol = tol
        self.step_tol = step_tol
        self.max_iter = max_iter
        self._J = np.zeros((12, 12))                         # C order: the top rows are written in place
        self._top = self._J[:6].reshape(6, 4, 3)             # a view of J's six leg rows
        self._r_aug2_3d = 2.0 * self.k.r_aug[:, :, None]
        self._inv_ftol = (1.0 / (tol * 2.0 * self.k.h)).tolist()   # |f_i| = ||d|^2 - h^2| ~ 2 h err
        self.iterations = 0
        self.residual = math.inf

    # -- one Newton solve from s (modified in place) --------------------------
    def newton(self, X: np.ndarray, b: np.ndarray, max_iter: int | None = None) -> bool:
        """Newton iterations on X (4, 3) = [q1; q2; q3; p] (rows) in place for
        elbow points ``b`` (6, 3); True if converged.

        Converged means every leg-length error |c_i - b_i| - h_i below ``tol``
        (m) and every orthonormality equation below ``tol``; or a last step
        of norm below ``step_tol`` taken from a residual below 1e-6, after
        which (quadratic convergence, error ~ 10 step^2) the error is two
        orders of magnitude below ``tol``."""
        k = self.k
        J, top = self._J, self._top
        tol, step_tol2 = self.tol, self.step_tol ** 2
        inv_ftol = self._inv_ftol
        r_aug, r_aug2, h2, T_orth = k.r_aug, self._r_aug2_3d, k.h2, _T_ORTH
        max_iter = self.max_iter if max_iter is None else max_iter
        Xf = X.reshape(12)                                     # a view: X is C-contiguous
        for it in range(max_iter + 1):
            cb = r_aug @ X
            cb -= b
            f6 = np.vecdot(cb, cb)
            f6 -= h2
            l0, l1, l2, l3, l4, l5 = fl = f6.tolist()
            x1, x2, x3, y1, y2, y3, z1, z2, z3, _, _, _ = X.ravel().tolist()   # q1 = x, q2 = y, q3 = z
            c23 = (y2 * z3 - y3 * z2, y3 * z1 - y1 * z3, y1 * z2 - y2 * z1)   # q2 x q3
            g = (x1 * y1 + x2 * y2 + x3 * y3, x1 * z1 + x2 * z2 + x3 * z3, y1 * z1 + y2 * z2 + y3 * z3,
                 x1 * x1 + x2 * x2 + x3 * x3 - 1.0, y1 * y1 + y2 * y2 + y3 * y3 - 1.0,
                 x1 * c23[0] + x2 * c23[1] + x3 * c23[2] - 1.0)
            gmax = max(abs(g[0]), abs(g[1]), abs(g[2]), abs(g[3]), abs(g[4]), abs(g[5]))
            lmax = max(abs(l0) * inv_ftol[0], abs(l1) * inv_ftol[1], abs(l2) * inv_ftol[2],
                       abs(l3) * inv_ftol[3], abs(l4) * inv_ftol[4], abs(l5) * inv_ftol[5])
            self.iterations = it
            self.residual = max(lmax * tol, gmax)
            if lmax < 1.0 and gmax < tol:
                return True
            if it == max_iter or not self.residual < 1e6:      # diverging, or NaN
                return False
            c31 = (z2 * x3 - z3 * x2, z3 * x1 - z1 * x3, z1 * x2 - z2 * x1)   # q3 x q1
            c12 = (x2 * y3 - x3 * y2, x3 * y1 - x1 * y3, x1 * y2 - x2 * y1)   # q1 x q2
            np.multiply(r_aug2, cb[:, None, :], out=top)          # rows 0-5: 2 r_aug[i, k] (c_i - b_i)
            J[6:11, :9] = (T_orth @ Xf[:9]).reshape(5, 9)     # rows of q1.q2, q1.q3, q2.q3, |q1|^2, |q2|^2
            J[11, :9] = (c23[0], c23[1], c23[2], c31[0], c31[1], c31[2], c12[0], c12[1], c12[2])   # det Q
            _, _, step, info = dgesv(J, fl + list(g), overwrite_a=0, overwrite_b=1)
            if info != 0:
                self.residual = math.inf
                return False
            Xf -= step
            if step @ step < step_tol2 and self.residual < 1e-6:
                self.iterations = it + 1
                return True
        return False  # pragma: no cover

    def jacobian(self, s: np.ndarray, b: np.ndarray) -> np.ndarray:
        """The 12x12 Jacobian d f / d s of eq. 13 that the Newton step uses, at
        ``s = [p, q1, q2, q3]`` (paper order) for elbow points ``b``."""
        s = np.asarray(s, dtype=float)
        X = np.vstack([s[3:].reshape(3, 3), s[:3]])
        self.newton(X, b, max_iter=1)                  # the first iteration builds J at s
        return np.roll(np.asarray(self._J), 3, axis=1)  # columns [q1 q2 q3 p] -> [p q1 q2 q3]

    @staticmethod
    def pose_from_unknowns(X: np.ndarray) -> pin.SE3:
        """Pose of converged unknowns X (4, 3) = [q1; q2; q3; p]: Q
        (orthonormal to the solver tolerance) is made an exact proper
        rotation through its unit quaternion."""
        q = pin.Quaternion(X[:3].T)
        q.normalize()
        return pin.SE3(q.matrix(), X[3].copy())

    @staticmethod
    def unknowns_from_pose(pose: pin.SE3) -> np.ndarray:
        """The unknowns X (4, 3) = [q1; q2; q3; p] of a pose (a new array)."""
        return pose.homogeneous[:3].T.copy()

    def solve(self, theta, guess=None) -> pin.SE3:
        """Platform pose for actuated angles ``theta`` (6,), rad.

        With ``guess`` (a pose): Newton from it.  Without: continuation from
        the home pose along the straight joint-space path from theta = 0, which
        keeps the assembly mode connected to home.  Raises
        :class:`NoConvergence` with the iteration count and residual.
        """
        th = angles6(theta)
        if guess is None:
            return self._continuation(th)
        if not isinstance(guess, pin.SE3):     # only a seed: Newton copes with a poor one
            guess = read_pose(guess, "guess")
        X = self.unknowns_from_pose(guess)
        b = (self.k.elbow_map @ np.exp(1j * th).view(np.float64)).reshape(6, 3)
        b += self.k.base_b
        if not self.newton(X, b):
            _check_finite_guess(guess)         # NaN or inf in the guess always fails Newton: looked for only then
            raise NoConvergence(f"DKP Newton did not converge from the given guess in {self.iterations} "
                                f"iterations (residual {self.residual:.3g}); theta may be unreachable "
                                "or the guess in another assembly mode: retry without a guess",
                                self.iterations, self.residual)
        return self.pose_from_unknowns(X)

    def _continuation(self, th: np.ndarray) -> pin.SE3:
        """Predictor-corrector from home (theta = 0) to ``th``."""
        k = self.k
        X = self.unknowns_from_pose(self.design.home)
        t, dt = 0.0, 1.0
        total_iter = 0
        while t < 1.0:
            dt = min(dt, 1.0 - t)
            t1 = t + dt
            # predictor: first-order step along the tangent (K dtheta = J dx)
            b = elbow_points(k, t * th)
            c = k.r_aug @ X
            p = X[3]
            Kd, J = leg_jacobian_rows(k, p, c, b)
            try:
                dx = np.linalg.solve(J, Kd * (dt * th))
            except np.linalg.LinAlgError:
                raise NoConvergence("DKP continuation met a singular J on the path from home", total_iter,
                                    math.inf) from None
            Xp = X.copy()
            Xp[3] += dx[:3]
            Xp[:3] = (pin.exp3(dx[3:]) @ X[:3].T).T
            Xc = Xp.copy()
            b1 = elbow_points(k, t1 * th)
            ok = self.newton(Xc, b1, max_iter=6)
            total_iter += self.iterations
            if ok:
                corr = np.abs(Xc - Xp).max()
                pred = np.abs(dx).max()
                ok = corr <= 0.3 * pred + 1e-9
            if ok:
                X, t = Xc, t1
                dt = min(2.0 * dt, 1.0)
            else:
                dt *= 0.5
                if dt < 1e-4:
                    raise NoConvergence(f"DKP continuation from home stalled at {t:.4f} of the path "
                                        f"(step {dt:.2g}): theta is out of the workspace or the path "
                                        "crosses a singularity", total_iter, self.residual)
        self.iterations = total_iter
        return self.pose_from_unknowns(X)


class FastDKP:
    """Warm direct kinematics for the control loop: Newton on SE3 with six
    unknowns, the platform twist ``dx = [dp, dw]`` of a correction, whose
    Jacobian is the J of eq. 24.

    The six leg equations ``f_i = |c_i - b_i|^2 - h_i^2`` (eq. 13, first rows)
    change with a correction ``c_i -> c_i + dp + dw x (c_i - p)`` by
    ``df_i = 2 J_i dx`` (``J_i = [(c_i - b_i)^T, ((c_i - p) x (c_i - b_i))^T]``),
    so one iteration is one 6x6 solve ``J dx = -f / 2`` and the update
    ``p += dp``, ``R = exp3(dw) R``: the rotation stays exactly orthonormal,
    and no orthonormality equations are needed.  The paper's 12-unknown
    :class:`DKPSolver` is the reference it is tested against.

    After :meth:`solve`, ``J`` (6, 6) holds J of eq. 24 at the last iterate
    (within the solver tolerance of the solution) and :meth:`k_diagonal`
    gives K's diagonal there, so a control tick need not recompute them.
    ``tol`` (m) bounds the leg-length errors |c_i - b_i| - h_i.  Scratch space
    of one loop: do not share an instance between threads.
    """

    def __init__(self, design: Design, tol: float = 1e-11, max_iter: int = 10):
        self.design = design
        self.k = k = design.legs
        self.tol = float(tol)
        self.max_iter = int(max_iter)
        self._inv_2h_tol = 1.0 / (2.0 * self.tol * k.h)        # |f_i| / (2 h_i) ~ leg-length error
        self._cpT = np.ascontiguousarray(k.cp.T)                # (3, 6)
        self._JT = np.zeros((6, 6))                             # J transposed: rows are J's columns
        self.J = self._JT.T                                     # a view
        self._r5 = np.zeros((5, 6))                             # rows x y z x y of c - p: rolled views
        self._c5 = np.zeros((5, 6))                             # the same of c - b
        self._caT = np.zeros((3, 6))
        self._uxvT = np.ascontiguousarray(k.uxv.T)
        self._uxmT = np.ascontiguousarray(k.uxm.T)
        self._aT = np.ascontiguousarray(k.a.T)
        self._z = np.zeros(6, dtype=complex)                   # exp(i theta)
        self._cs = self._z.view(np.float64)                     # [cos th_0, sin th_0, ...], a view of it
        self._b18 = np.zeros(18)                                # b, leg-major [b_0x, b_0y, b_0z, b_1x, ...]
        self._bT = self._b18.reshape(6, 3).T                    # (3, 6), a view
        self._base_b18 = np.ascontiguousarray(k.base_b).ravel().copy()
        self._g = np.zeros(6)
        # the error a Newton step leaves: with c - p = r (|r_i| = r), c - b (|.| ~ h) and the step dx = [dp, dw]
        # (rotation by exp3), f_i after it is |dp + dw x r|^2 + (c - b).(dw x (dw x r)) + O(|dx|^3), at most
        # (1 + r^2 + h r) |dx|^2, i.e. a leg-length error of kappa |dx|^2 with kappa = max (1 + r^2 + h r) / (2 h)
        # (1/m; about 1 for the shipped design).  A step with kappa |dx|^2 <= tol / 2 is accepted without
        # evaluating the residual again (tests/test_kinematics.py checks the true error after it).
        r = np.linalg.norm(k.cp, axis=1)
        kappa = float(((1.0 + r * r + k.h * r) / (2.0 * k.h)).max())
        self._accept_step2 = 0.5 * self.tol / kappa
        self.iterations = 0
        self.residual = math.inf

    def solve(self, theta, guess: pin.SE3) -> pin.SE3:
        """Platform pose for motor angles ``theta`` (6,), rad, by Newton from
        the pose ``guess`` (the previous tick's); raises :class:`NoConvergence`
        (then retry with :class:`DKPSolver` or a cold :func:`forward_kinematics`)
        and :class:`InvalidInput` for a theta or guess that is not finite.

        After it, ``iterations`` is the number of Newton steps taken and
        ``residual`` (m) a bound of the largest leg-length error (the root
        of the sum of their squares) at the last evaluated iterate, or
        ``tol`` when the last step was accepted by the quadratic-convergence
        test (its error is then far below tol).

        Written for the 1 kHz loop (one warm solve is typically one step):
        every array is preallocated, and NaN or inf in the guess is looked
        for only when the iteration fails (a non-finite guess makes the
        residual non-finite, so it always does)."""
        th = angles6(theta)
        if not isinstance(guess, pin.SE3):
            guess = read_pose(guess, "guess")
        k = self.k
        z = self._z
        np.multiply(th, 1j, out=z)
        np.exp(z, out=z)                                      # cs = [cos th_0, sin th_0, cos th_1, ...]
        np.matmul(k.elbow_map, self._cs, out=self._b18)
        self._b18 += self._base_b18                           # b, leg-major; bT is its (3, 6) view
        bT = self._bT
        R = guess.rotation
        p = guess.translation.copy()
        JT, cpT, h2, inv2ht = self._JT, self._cpT, k.h2, self._inv_2h_tol
        r5, c5 = self._r5, self._c5
        r, cbT = r5[:3], c5[:3]                                # c - p and c - b, (3, 6)
        g = self._g
        for it in range(self.max_iter + 1):
            np.matmul(R, cpT, out=r)
            np.subtract(p[:, None], bT, out=cbT)
            cbT += r
            f = np.vecdot(cbT, cbT, axis=0)
            f -= h2
            np.multiply(f, inv2ht, out=g)                     # leg-length errors in units of tol
            worst2 = float(g @ g)                             # >= the largest squared: a bound of it
            self.iterations, self.residual = it, math.sqrt(worst2) * self.tol
            # J^T: rows [c - b; (c - p) x (c - b)], the cross product from the rolled rows
            JT[:3] = cbT
            r5[3:] = r5[:2]
            c5[3:] = c5[:2]
            np.multiply(r5[1:4], c5[2:5], out=JT[3:])
            JT[3:] -= r5[2:5] * c5[1:4]
            if worst2 < 1.0:
                break
            if it == self.max_iter or not worst2 < 1e24:
                _check_finite_guess(guess)
                raise NoConvergence(f"warm DKP (Newton on SE3) did not converge from the guess in {it} iterations "
                                    f"(leg-length error {self.residual:.3g} m): the motors moved too far since the "
                                    "guess, or the robot is near a singularity; retry with a cold "
                                    "forward_kinematics", it, self.residual)
            f *= -0.5
            _, _, step, info = dgesv(self.J, f, overwrite_a=0, overwrite_b=1)
            if info != 0:
                raise NoConvergence("warm DKP (Newton on SE3) met a singular J (parallel singularity)", it,
                                    self.residual)
            p += step[:3]
            R = pin.exp3(step[3:]) @ R
            if worst2 < 1e10 and step @ step < self._accept_step2:
                # quadratic convergence: the error after this step is ~ |f''| |step|^2, far below tol
                self.iterations, self.residual = it + 1, self.tol
                break
        return pin.SE3(R, p)

    def k_diagonal(self) -> np.ndarray:
        """K's diagonal (6,) at the last solve: ``K_ii = ca . (cos th u x v + sin th u x m)``."""
        caT = self._caT
        np.add(self.J.T[:3], self._bT, out=caT)               # c = (c - b) + b
        caT -= self._aT
        cs = self._cs
        return cs[0::2] * np.vecdot(caT, self._uxvT, axis=0) + cs[1::2] * np.vecdot(caT, self._uxmT, axis=0)


def forward_kinematics(design: Design, theta, guess=None, *, tol: float | None = None,
                       max_iter: int | None = None) -> pin.SE3:
    """Direct kinematics: the platform pose for actuated angles theta (rad).

    ``guess``: a pose to start from (e.g. the previous control tick's pose):
    the warm path, :class:`FastDKP` (Newton on SE3, six unknowns), and if it
    does not converge the paper's 12-unknown :class:`DKPSolver` from the same
    guess, whose :class:`NoConvergence` is raised if it fails too.  ``None``:
    the cold start, :class:`DKPSolver`'s continuation from home (the assembly
    mode connected to home).  ``tol`` (m, on the leg lengths; default 1e-12)
    and ``max_iter`` (default 25) apply to either solver.  In a loop, keep a
    ``FastDKP`` (and a ``DKPSolver`` as its fallback) instead: this function
    builds its solver each call (~10 us; it keeps no state between calls, so
    calls from several threads are independent).  Raises :class:`InvalidInput`
    for a bad theta or guess.
    """
    tol = 1e-12 if tol is None else tol
    max_iter = 25 if max_iter is None else max_iter
    if guess is not None:
        try:
            return FastDKP(design, tol=tol, max_iter=max_iter).solve(theta, guess)
        except NoConvergence:
            pass                                  # the 12-unknown Newton from the same guess, below
    return DKPSolver(design, tol=tol, max_iter=max_iter).solve(theta, guess)


def assembly_modes(design: Design, theta, n_starts: int = 500, seed: int = 0,
                   radius: float | None = None, dedupe_tol: float = 1e-6) -> list[pin.SE3]:
    """Distinct DKP solutions (assembly modes) for ``theta``, found by Newton
    from ``n_starts`` random poses (positions uniform in a ball of ``radius``
    around home, default the reach h + b of the legs; orientations uniform).
    Sorted by distance to the home pose."""
    th = angles6(theta)
    k = design.legs
    rng = np.random.default_rng(seed)
    radius = float((k.h + k.blen).max()) if radius is None else radius
    b = elbow_points(k, th)
    solver = DKPSolver(design, max_iter=40)
    found: list[np.ndarray] = []
    home = design.home
    for _ in range(n_starts):
        v = rng.normal(size=3)
        pos = home.translation + radius * rng.random() ** (1 / 3) * v / np.linalg.norm(v)
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        X = DKPSolver.unknowns_from_pose(pin.SE3(pin.Quaternion(q[3], q[0], q[1], q[2]).toRotationMatrix(), pos))
        if not solver.newton(X, b):
            continue
        if not any(np.abs(X - Y).max() < dedupe_tol for Y in found):
            found.append(X.copy())
    poses = [DKPSolver.pose_from_unknowns(X) for X in found]
    return sorted(poses, key=lambda M: np.linalg.norm(pin.log6(home.actInv(M)).vector))
