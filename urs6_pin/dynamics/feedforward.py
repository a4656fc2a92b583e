"""Fast dynamic feedforward of the position controller: inverse dynamics to the motors.

:class:`Feedforward` returns the torques of the reference
:meth:`urs6_pin.dynamics.reference.MotorDynamics.inverse_dynamics` (tree state by linear
solves on the constraint Jacobian, ``pin.rnea``, a 24x24 solve of
``[S^T Jc^T] [tau; lambda] = tau_tree``, about 0.6 ms) an order of magnitude
faster: the tree state in closed form, one ``pin.rnea`` and one 6x6 solve.

Notation, leg ``i`` (base frame): ``A, B, C`` its motor, elbow and ball points,
``u`` the motor axis, ``n`` the spin axis (``B - A = |B - A| n``), ``w, e0``
the rest of the yoke-frame triad turned by theta (``e0`` is the elbow axis at
zero spin, ``n x e0 = w``), ``e`` the elbow axis, ``d = C - B`` the distal link
(``|d| = h``) and ``ub = u x (B - A)``.  Components of ``d``: ``tr, tw, te``
along ``n, w, e0``; ``rho = hypot(tw, te) = h sin(elbow interior angle)``.

Tree state (analytic)
    theta by the IKP; spin and elbow angles in closed form (as
    :meth:`ClosedLoopModel.passive_angles`).  The tip-velocity columns of the
    three joints are ``a0 = u x (C - A)``, ``g = n x d = te w - tw e0 = rho e``
    and ``k / rho`` with ``k = rho (e x d) = tr d - h^2 n``; ``d, g, k`` are
    mutually orthogonal, so projecting ``Cdot = pdot + omega x (C - P)`` on
    them gives the rates without a solve (``ddot = Cdot - thetadot ub``)::

        thetadot = (Cdot . d) / K,     K = ub . d   (the K_ii of eq. 22)
        psidot   = (ddot . g + thetadot u . k) / rho^2
        betadot  = -(Cdot . n + thetadot u . g) / rho

    The accelerations follow from ``d . dddot = -|ddot|^2`` (theta_ddot) and
    from ``alpha_distal x d = dddot - omega_distal x ddot`` projected on ``g``
    and ``k`` (spin and elbow).  Every cross product reduces to dot products of
    ``d, Cdot, Cddot`` with ``d, n, w, e0, ub, u, Cdot`` (one batched Gram
    product per call) and constants (``u . n``, ``u . w``, ``u . e0`` do not
    change as the leg turns about ``u``); the per-leg scalar algebra (and the
    IKP's) is compiled with numba (``_ikp_kernel``, ``_leg_kernel``: 0.1 us a
    leg where CPython took 3 us and numpy on 6-vectors more).  The free-flyer velocity is
    Pinocchio's LOCAL one: ``v = R^T pdot``, ``w = R^T omega``,
    ``a = R^T pddot - w x v``, ``alpha = R^T omegadot``.

Torques by virtual power (no 24x24 solve)
    ``tau_tree = rnea(q, v, a)`` (this object's gravity; rotor inertia as
    armature).  On the loop ``v = G theta_dot`` with ``G = G_x J^-1 K``
    (``G_x = dv/dxdot``, the rate formulas above; ``K theta_dot = J xdot``).
    Multiplying the reference's ``[S^T Jc^T] [tau; lambda] = tau_tree - J_P^T
    w_ext`` by ``G^T`` (``S G = I``, ``Jc G = 0``) eliminates the 18 closure
    forces::

        tau = G^T (tau_tree - J_P^T w_ext) = K J^-T (G_x^T tau_tree - w_ext)

    Each tree joint rate is ``x_ij . Cdot_i`` (``x_i0 = d / K``, ``x_i1 = g / rho^2
    - (a0 . g / rho^2) d / K``, ``x_i2 = -n / rho - (u . e) d / K``), so
    ``G_x^T tau_tree`` is a sum of wrenches: in platform axes (``x_l = R^T x``,
    ``c_i`` the ball centres in the platform frame), ``Q @ tau_tree`` with
    column ``3 i + j`` of ``Q`` (6 x 24) the Pluecker coordinates ``[x_l; c_i x
    x_l]`` and the free-flyer columns the identity (its LOCAL velocity is
    ``blkdiag(R^T, R^T) xdot``).  The motor columns of ``Q`` are ``J_l^T K^-1``
    (``J_l`` the ``J`` of eq. 24 in platform axes), so one 6x6 LAPACK solve

        (J_l^T K^-1) (tau - friction) = Q tau_tree - [R^T force; R^T moment]

    gives the torques.  (Equivalently, per leg the two passive-joint equations
    fix the closure force up to the distal-link direction, ``lambda_i =
    lambda_p,i + mu_i d_i``, and the six free-flyer rows give ``mu``: the same
    6x6 system.)

Stages (each a method, each tested against the reference path)
    1. :meth:`Feedforward.leg_angles`: the IKP of the working mode (the root of
       :mod:`urs6_pin.model.legs`), with cos and sin of each angle in closed form;
    2. :meth:`Feedforward.tree_state`: per-leg joint rates and accelerations,
       i.e. the tree's ``q, v, a``, and the map ``Q`` of tree torques to a
       platform wrench;
    3. :meth:`Feedforward.virtual_power`: ``rnea`` and the 6x6 solve.

    :meth:`Feedforward.torques` runs the three; :meth:`Feedforward.mass_matrix`
    uses the first two and ``crba``: ``M = A^-1 (Q M_tree Q^T) A^-T``;
    :meth:`Feedforward.motor_dynamics` gives M, the bias ``C theta_dot + g``
    and ``g`` from one pass (what an observer and an impedance law need).

Gravity (3,), m/s^2, base frame: the one given (``Feedforward(design,
gravity=...)`` or the :attr:`Feedforward.gravity` setter), held on the
object's own copy of the tree model.  Friction: :func:`urs6_pin.dynamics.friction.motor_friction`.

Use one :class:`Feedforward` per control loop: it owns preallocated buffers and
its own model and ``pin.Data`` (not thread-safe).
"""
from __future__ import annotations

import math

import numba
import numpy as np
import pinocchio as pin
from scipy.linalg.lapack import dgesv

from urs6_pin.conventions import GRAVITY_DOWN, N_LEGS, leg_label
from urs6_pin.dynamics.closed_loop import ClosedLoopModel, OwnGravity, shared_closed_loop
from urs6_pin.dynamics.friction import motor_friction_compiled
from urs6_pin.exceptions import InvalidInput, SingularConfiguration
from urs6_pin.inputs import as_pose, check_rotation_translation
from urs6_pin.model.design import Design
from urs6_pin.model.legs import SINGULAR_TOL, ikp_root_terms, unreachable_error
from urs6_pin.rotations import ORTHONORMAL_TOL

__all__ = ["Feedforward"]

# slots of the per-leg vector stack (8, 6, 3); its Gram product is rows [CDD, CD, D] x columns [CD .. U]
_CDD, _CD, _D, _N, _W, _E0, _UB, _U = range(8)
_NSLOT = 8
_TURNING = (_D, _N, _W, _E0, _UB, _U)      # one matmul: X = P + cos(theta) Q + sin(theta) S (+ C for d)


# ---- the per-leg scalar algebra, compiled (numba): the arithmetic CPython ran at ~3 us a leg runs in
# ~0.1 us.  The IKP root and the friction law are the one definitions of urs6_pin.model.legs and
# urs6_pin.dynamics.friction, compiled from the same function objects.  Compiled on the first call of each
# process (about 1 s), not cached on disk: numba's cache does not notice a change in a function
# called from another module, and a kernel still running an edited friction law would be a silent bug.
_root_jit = numba.njit(ikp_root_terms)


@numba.njit
def _ikp_kernel(klm, pp, sign, th, cos_sin):  # pragma: no cover  (compiled; tested through Feedforward)
    """Working-mode IKP of the six legs from ``klm`` = [K + |p|^2 (6), L (6),
    M (6)] and ``pp = |p|^2``: angles into ``th`` (6,), rad, cos then sin
    into ``cos_sin`` (12,).  Returns -1, or the first leg whose discriminant
    is negative (out of reach; nothing is trusted then)."""
    for i in range(6):
        K = klm[i] - pp
        L = klm[6 + i]
        M = klm[12 + i]
        l2m2 = L * L + M * M
        disc = l2m2 - K * K
        if not disc >= 0.0:
            return i
        X, Y = _root_jit(K, L, M, sign[i] * math.sqrt(disc))       # (L^2 + M^2) (cos, sin) theta
        th[i] = math.atan2(Y, X)
        cos_sin[i] = X / l2m2
        cos_sin[6 + i] = Y / l2m2
    return -1


@numba.njit
def _leg_kernel(gram, th, legs, visc, coul, basis, cp, H, qva, nq, nv, Q):  # pragma: no cover  (compiled)
    """Per leg, from its Gram row ``gram[i]`` (3, 7) (rows Cddot, Cdot, d; columns
    Cdot, d, n, w, e0, ub, u) and its constants ``legs[i]``: the tree's joint
    angles, rates and accelerations into ``qva`` ([q (nq), v (nv), a (nv),
    friction (6)], legs first, [motor, spin, elbow] each), and the Pluecker
    columns (platform axes) of the three joint rates into ``Q[:, 3 i + j]``.
    Returns -1, or the first leg at a serial singularity (``|K| < tol``)."""
    for i in range(6):
        g = gram[i]
        cdd_d, cdd_n, cdd_w, cdd_e = g[0, 1], g[0, 2], g[0, 3], g[0, 4]
        cd_cd, cd_d, cd_n, cd_w, cd_e, cd_ub = g[1, 0], g[1, 1], g[1, 2], g[1, 3], g[1, 4], g[1, 5]
        tr, tw, te, K, u_d = g[2, 2], g[2, 3], g[2, 4], g[2, 5], g[2, 6]
        c = legs[i]
        h2, ih2, un, uw, ue, ub_w, ub_e, bl = c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]
        cw, bpn, ub2, h2un, phi0, ktol = c[8], c[9], c[10], c[11], c[12], c[13]
        if not abs(K) >= ktol:
            return i
        rho2 = tw * tw + te * te
        ir2 = 1.0 / rho2
        rho = math.sqrt(rho2)
        ir = rho * ir2
        iK = 1.0 / K
        u_g = te * uw - tw * ue                  # u . g
        u_k = tr * u_d - h2un                    # u . k
        ub_g = te * ub_w - tw * ub_e             # ub . g
        ab1 = (ub_g - u_k) * ir2                 # (u x (C - A)) . g / rho^2
        # rates
        thd = cd_d * iK
        psd = (te * cd_w - tw * cd_e) * ir2 - thd * ab1
        bed = -(cd_n + thd * u_g) * ir
        # accelerations: theta_ddot from d . dddot = -|ddot|^2, then alpha_distal x d = dddot - omega_d x ddot
        # on e = g / rho (z_e, x_e) and on e x d = k / rho (z_a, x_a)
        thd2 = thd * thd
        bp_d = bl * tr - cw * u_d                # (B - A)_perp . d
        thdd = (cdd_d + cd_cd - 2.0 * thd * cd_ub + thd2 * (ub2 + bp_d)) * iK
        wd_d = thd * u_d + psd * tr              # omega_distal . d
        pt = psd * thd
        z_e = (te * cdd_w - tw * cdd_e - thdd * ub_g - thd2 * cw * u_g - (thd * u_g + bed * rho) * wd_d) * ir
        z_a = (tr * (cdd_d - thdd * K + thd2 * bp_d) - h2 * (cdd_n + thd2 * bpn)
               - (thd * u_k - psd * rho2) * wd_d) * ir
        x_a = (thdd * u_k + pt * tr * u_g) * ir - bed * wd_d
        x_e = (thdd * u_g + pt * (tr * un - u_d)) * ir
        j = 3 * i
        qva[j], qva[j + 1], qva[j + 2] = th[i], math.atan2(te, -tw), math.atan2(rho, tr) - phi0
        j += nq
        qva[j], qva[j + 1], qva[j + 2] = thd, psd, bed
        j += nv
        qva[j], qva[j + 1], qva[j + 2] = thdd, (z_e + x_a) * ir, z_a * ih2 - x_e
        qva[nq + 2 * nv + i] = motor_friction_compiled(visc, coul, thd)
        # d(thetadot, psidot, betadot)/d(C_dot) on the basis [d, n, w, e0] (base frame), each
        # rotated to platform axes (x_l = R^T x) and put in Pluecker coordinates [x_l; c_i x x_l]
        s0, s2, s3 = -ab1 * iK, te * ir2, -tw * ir2
        e0c, e1c = -u_g * ir * iK, -ir
        b = basis[i]
        cx, cy, cz = cp[i, 0], cp[i, 1], cp[i, 2]
        for jj in range(3):
            if jj == 0:
                x, y, z = iK * b[0, 0], iK * b[0, 1], iK * b[0, 2]
            elif jj == 1:
                x = s0 * b[0, 0] + s2 * b[2, 0] + s3 * b[3, 0]
                y = s0 * b[0, 1] + s2 * b[2, 1] + s3 * b[3, 1]
                z = s0 * b[0, 2] + s2 * b[2, 2] + s3 * b[3, 2]
            else:
                x = e0c * b[0, 0] + e1c * b[1, 0]
                y = e0c * b[0, 1] + e1c * b[1, 1]
                z = e0c * b[0, 2] + e1c * b[1, 2]
            lx = H[0, 0] * x + H[1, 0] * y + H[2, 0] * z
            ly = H[0, 1] * x + H[1, 1] * y + H[2, 1] * z
            lz = H[0, 2] * x + H[1, 2] * y + H[2, 2] * z
            col = 3 * i + jj
            Q[0, col], Q[1, col], Q[2, col] = lx, ly, lz
            Q[3, col], Q[4, col], Q[5, col] = cy * lz - cz * ly, cz * lx - cx * lz, cx * ly - cy * lx
    return -1


def _vec6(x, name) -> list:
    """Validated (6,) vector as a list of floats; None is zero."""
    if x is None:
        return [0.0] * 6
    try:
        x = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(f"{name} must be 6 numbers ordered [linear, angular], got {x!r}") from None
    if x.shape != (6,):
        raise InvalidInput(f"{name} must have shape (6,) ordered [linear, angular], got {x.shape}")
    lst = x.tolist()
    if not math.isfinite(sum(lst)):
        raise InvalidInput(f"{name} contains NaN or inf")
    return lst


def _checked_homogeneous(pose) -> tuple:
    """(H (4, 4), its first three rows as a list of lists) of a validated pose."""
    if not isinstance(pose, pin.SE3):
        pose = as_pose(pose)
    H = pose.homogeneous
    rows = H.tolist()
    (r00, r01, r02, ox), (r10, r11, r12, oy), (r20, r21, r22, oz), _ = rows
    if not (max(abs(r00 * r00 + r10 * r10 + r20 * r20 - 1.0), abs(r01 * r01 + r11 * r11 + r21 * r21 - 1.0),
                abs(r02 * r02 + r12 * r12 + r22 * r22 - 1.0), abs(r00 * r01 + r10 * r11 + r20 * r21),
                abs(r00 * r02 + r10 * r12 + r20 * r22), abs(r01 * r02 + r11 * r12 + r21 * r22)) < ORTHONORMAL_TOL
            and r00 * (r11 * r22 - r12 * r21) - r01 * (r10 * r22 - r12 * r20) + r02 * (r10 * r21 - r11 * r20) > 0
            and math.isfinite(ox + oy + oz)):
        check_rotation_translation(pose.rotation, pose.translation)      # raises the detailed InvalidInput
    return pose, H, rows


class Feedforward(OwnGravity):
    """Inverse dynamics to the six motors, for the position controller's feedforward.

    ``torques(pose, twist, twist_dot, external_wrench=None, friction=True)``
    returns what ``MotorDynamics(design, gravity=g).inverse_dynamics(...).torques``
    returns (to rounding), with this object's gravity ``g`` (3,), m/s^2,
    base frame (default: along -z).  ``closed_loop``: the design's
    :class:`ClosedLoopModel` to share (only read; built when None).
    """

    def __init__(self, design: Design, closed_loop: ClosedLoopModel | None = None, gravity=GRAVITY_DOWN):
        self.design = design
        self.clm = clm = shared_closed_loop(design, closed_loop)     # read only: shared, never parsed again
        self.model = clm.dynamics_model(gravity)    # our own copy: its gravity is ours
        self.data = self.model.createData()         # our own: calls on clm.data do not interfere
        # Pinocchio 4 fills the whole of crba's mass matrix, earlier versions only its upper triangle
        M0 = pin.crba(self.model, self.data, pin.neutral(self.model))
        self._crba_symmetric = bool(np.array_equal(M0, M0.T))
        k = self._k = design.legs
        n6 = N_LEGS
        nq, nv = self.model.nq, self.model.nv
        u = np.asarray(design.u, dtype=float)
        a = np.asarray(design.a, dtype=float)
        cp = np.asarray(design.c_platform, dtype=float)

        # ---- IKP: [K + |p|^2, L, M] (18,) = _klm @ Z.ravel(), Z = [[C_i, 1] (6 rows), [R^T p, 0]],
        # from K = 2 w.(C - A) + k0 - |C - A|^2 (kinematics.ikp_coefficients) with
        # |C - A|^2 = |C|^2 - 2 A.C + |A|^2 and |C|^2 = |c_i|^2 + 2 c_i.(R^T p) + |p|^2
        klm = np.zeros((3, n6, 7, 4))
        for i in range(n6):
            klm[0, i, i, :3] = 2.0 * (k.w[i] + a[i])
            klm[0, i, i, 3] = k.k0[i] - 2.0 * k.w[i] @ a[i] - a[i] @ a[i] - cp[i] @ cp[i]
            klm[0, i, 6, :3] = -2.0 * cp[i]
            for r, x in ((1, k.v[i]), (2, k.m[i])):
                klm[r, i, i, :3] = 2.0 * x
                klm[r, i, i, 3] = -2.0 * x @ a[i]
        self._klm = klm.reshape(3 * n6, 28)
        # one input buffer U = [Z (28), cos theta (6), sin theta (6), M2 (24)] and views of it
        self._U = np.zeros(64)
        Z = self._U[:28].reshape(7, 4)
        Z[:6, 3] = 1.0
        self._Z = self._U[:28]
        self._c_aug = Z[:6]                         # [C_i, 1]
        self._c = Z[:6, :3]
        self._rtp = Z[6, :3]
        self._cos_sin = self._U[28:40]              # written by the IKP kernel
        self._M2_in = self._U[40:]                  # written once per call from a list
        self._M2 = self._U[40:].reshape(2, 4, 3)
        self._cp_aug = np.hstack([cp, np.ones((n6, 1))])
        self._sign = np.ascontiguousarray(k.mode_sign, dtype=float)
        self._klm_out = np.zeros(3 * n6)
        self._th = np.zeros(n6)
        self._cp = np.ascontiguousarray(cp)

        # ---- vectors that turn with the motor: X(theta) = P + cos(theta) Q + sin(theta) S
        jf = clm.joint_frames
        F = jf.motor_frame
        n0 = np.einsum("nij,nj->ni", F, jf.spin_axis)     # spin axis at theta = 0 (base frame)
        w0 = np.einsum("nij,nj->ni", F, jf.spin_normal)   # n x e0
        e0 = np.einsum("nij,nj->ni", F, jf.elbow_axis)    # elbow axis at zero spin

        def turning(x):
            par = (x * u).sum(1, keepdims=True) * u
            return par, x - par, np.cross(u, x)

        zero = np.zeros((n6, 3))
        pqs = {_D: (-a - k.w, -k.v, -k.m),           # d = C - B, B = A + w + cos v + sin m
               _N: turning(n0), _W: turning(w0), _E0: turning(e0),
               _UB: (zero, k.m, -k.v),              # u x (B - A) = cos m - sin v
               _U: (u, zero, zero)}
        # Wt @ U[:40]; U[3] = Z[0, 3] = 1 is the constant, U[4 i + c] = C_i[c], U[28 + i] = cos theta_i, ...
        Wt = np.zeros((len(_TURNING), n6, 3, 40))
        for s, slot in enumerate(_TURNING):
            P, Q, S = pqs[slot]
            for i in range(n6):
                Wt[s, i, :, 3] = P[i]
                Wt[s, i, :, 28 + i] = Q[i]
                Wt[s, i, :, 34 + i] = S[i]
                if slot == _D:
                    Wt[s, i, :, 4 * i:4 * i + 3] = np.eye(3)
        self._Wt = Wt.reshape(-1, 40)
        self._U40 = self._U[:40]

        self._vec = np.zeros((_NSLOT, n6, 3))
        flat = self._vec.reshape(-1)
        self._turn_out = flat[_TURNING[0] * 3 * n6:(_TURNING[-1] + 1) * 3 * n6]
        self._cc_out = self._vec[_CDD:_CD + 1]
        self._gram_rows = self._vec[_CDD:_D + 1].transpose(1, 0, 2)     # (6, 3, 3) views
        self._gram_cols = self._vec[_CD:_U + 1].transpose(1, 2, 0)      # (6, 3, 7)
        self._gram = np.zeros((n6, 3, _U - _CD + 1))
        self._basis = self._vec[_D:_E0 + 1].transpose(1, 0, 2)          # (6, 4, 3): d, n, w, e0

        # ---- per-leg constants (6, 14) for the leg kernel (the order it unpacks them in)
        un = (n0 * u).sum(1)                        # u . n, u . w, u . e0: constant as the leg turns about u
        uw = (w0 * u).sum(1)
        ue = (e0 * u).sum(1)
        bl = k.blen
        self._legs = np.ascontiguousarray(np.column_stack([
            k.h2, 1.0 / k.h2, un, uw, ue, -bl * ue, bl * uw, bl, bl * un, bl * (1.0 - un * un),
            bl ** 2 * (1.0 - un * un), k.h2 * un, jf.phi0, SINGULAR_TOL * k.norm_k]))

        # wrench = Q @ tau_tree: Q[:, 3 i + j] the Pluecker coordinates [x_l; c_i x x_l] (platform axes)
        # of the rate of joint j of leg i as a function of C_i dot (written by the leg kernel); then the
        # identity on the free-flyer's LOCAL torques
        self._Q = np.zeros((6, 3 * n6 + 6))
        self._Q[:, 3 * n6:] = np.eye(6)
        self._A = self._Q[:, 0:3 * n6:3]            # motor columns: J_l^T K^-1 (view)

        # ---- layout: canonical [leg i: motor, spin, elbow] * 6 + platform, for q and for v
        jq = np.concatenate([np.column_stack([clm.motor_q, clm.spin_q, clm.elbow_q]).ravel(),
                             np.arange(nq)[clm.platform_q]])
        jv = np.concatenate([np.column_stack([clm.motor_v, clm.spin_v, clm.elbow_v]).ravel(),
                             np.arange(nv)[clm.platform_v]])
        if sorted(jq) != list(range(nq)) or sorted(jv) != list(range(nv)):
            raise InvalidInput("unexpected joint layout of the Pinocchio model")  # pragma: no cover
        self._identity = bool((jq == np.arange(nq)).all() and (jv == np.arange(nv)).all())
        # the motor entries of v and a: every third from 0 in the canonical layout (a slice: cheaper)
        stride = slice(0, 3 * n6, 3)
        self._motor_v_take = (stride if self._identity and np.array_equal(clm.motor_v, np.arange(nv)[stride])
                              else clm.motor_v)
        self._q_take = np.argsort(jq)               # q = q_canonical[_q_take]
        self._v_take = np.argsort(jv)
        self._v_from_tree = jv                      # tau_canonical = tau_tree[jv]
        # the tree state buffer [q, v, a, motor rates] written once per call from a list
        self._qva = np.zeros(nq + 2 * nv + n6)
        self._q, self._v = self._qva[:nq], self._qva[nq:nq + nv]
        self._a = self._qva[nq + nv:nq + 2 * nv]
        self._fric = self._qva[nq + 2 * nv:]          # motor friction at the last tree_state's rates (a view)
        self._visc, self._coul = float(design.motor.viscous_friction), float(design.motor.coulomb_friction)
        self._zero_nv = np.zeros(nv)
        self._R = [0.0] * 9                         # rotation of the last tree_state, row major
        self._nq, self._nv = nq, nv
        self._ff_q = self._q[3 * n6:]               # the free flyer's q, v, a (views)
        self._ff_v = self._v[3 * n6:]
        self._ff_a = self._a[3 * n6:]
        self._compile_kernels()

    def _compile_kernels(self) -> None:
        """Call the compiled kernels once on harmless inputs (their first call
        compiles them, about 1 s once per process): here, not in a control
        loop's first tick."""
        klm = np.concatenate([np.zeros(N_LEGS), np.ones(N_LEGS), np.zeros(N_LEGS)])      # K = 0, L = 1, M = 0
        _ikp_kernel(klm, 0.0, self._sign, np.zeros(N_LEGS), np.zeros(2 * N_LEGS))
        _leg_kernel(np.zeros_like(self._gram), self._th, self._legs, self._visc, self._coul, self._basis,
                    self._cp, pin.SE3.Identity().homogeneous, self._qva.copy(), self._nq, self._nv, self._Q.copy())   # K = 0: returns at once

    # ------------------------------------------------------------------ gravity

    # ---------------------------------------------------------------- main call
    def torques(self, pose, twist, twist_dot, external_wrench=None, friction: bool = True) -> np.ndarray:
        """Motor torques (6,), Nm, that make the platform follow ``pose``
        (``pin.SE3`` or 4x4), ``twist = [pdot, omega]`` and ``twist_dot =
        [pddot, omegadot]`` (base frame; None for zero) under this object's
        gravity and an optional ``external_wrench = [force, moment about P]``
        (base frame): the environment's wrench on the platform; motor
        friction included unless ``friction=False``.  Raises
        :class:`InvalidInput`, :class:`UnreachablePose` or
        :class:`SingularConfiguration` as the reference does."""
        self.tree_state(pose, twist, twist_dot)
        return self.virtual_power(self.rnea(), external_wrench, friction)

    # ------------------------------------------------------------ stage 1: IKP
    def _ikp(self, H: np.ndarray, rows) -> np.ndarray:
        """Angles (6,) of the working mode at the validated pose of homogeneous
        matrix ``H`` (this object's buffer, valid until the next call); cos and
        sin of each written into the turning-vector input."""
        (r00, r01, r02, ox), (r10, r11, r12, oy), (r20, r21, r22, oz), _ = rows
        np.matmul(self._cp_aug, H[:3].T, out=self._c)                     # C_i
        self._rtp[:] = (r00 * ox + r10 * oy + r20 * oz, r01 * ox + r11 * oy + r21 * oz,
                        r02 * ox + r12 * oy + r22 * oz)
        klm = np.matmul(self._klm, self._Z, out=self._klm_out)
        pp = ox * ox + oy * oy + oz * oz
        bad = _ikp_kernel(klm, pp, self._sign, self._th, self._cos_sin)
        if bad >= 0:
            kk = klm[:6] - pp
            raise unreachable_error(klm[6:12] ** 2 + klm[12:] ** 2 - kk * kk, self._k)
        return self._th

    def leg_angles(self, pose) -> np.ndarray:
        """Stage 1: the working-mode motor angles (6,), rad, at ``pose``."""
        _, H, rows = _checked_homogeneous(pose)
        return self._ikp(H, rows).copy()

    # ------------------------------------------------- stage 2: the tree state
    def tree_state(self, pose, twist, twist_dot) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Stages 1 and 2: the tree's ``q`` (nq,), ``v``, ``a`` (nv,) on the
        closed loop for the platform motion (Pinocchio's layout; views of
        this object's buffers, valid until the next call), and the map from
        tree torques to the platform wrench that :meth:`virtual_power` uses."""
        pose, H, rows = _checked_homogeneous(pose)
        px, py, pz, wx, wy, wz = _vec6(twist, "twist")
        ax, ay, az, bx, by, bz = _vec6(twist_dot, "twist_dot")
        self._ikp(H, rows)
        (r00, r01, r02, ox), (r10, r11, r12, oy), (r20, r21, r22, oz), _ = rows
        self._R[:] = (r00, r01, r02, r10, r11, r12, r20, r21, r22)

        # ---- the vector stack and its Gram product
        # [C, 1] times M2 gives Cddot = pddot + Lambda (C - P) and Cdot = pdot + omega x (C - P),
        # Lambda = [omegadot]x + [omega]x^2
        xx, yy, zz, xy, xz, yz = wx * wx, wy * wy, wz * wz, wx * wy, wx * wz, wy * wz
        l00, l01, l02 = -yy - zz, xy - bz, xz + by
        l10, l11, l12 = xy + bz, -xx - zz, yz - bx
        l20, l21, l22 = xz - by, yz + bx, -xx - yy
        self._M2_in[:] = (l00, l10, l20, l01, l11, l21, l02, l12, l22,
                          ax - (l00 * ox + l01 * oy + l02 * oz), ay - (l10 * ox + l11 * oy + l12 * oz),
                          az - (l20 * ox + l21 * oy + l22 * oz),
                          0.0, wz, -wy, -wz, 0.0, wx, wy, -wx, 0.0,
                          px - (wy * oz - wz * oy), py - (wz * ox - wx * oz), pz - (wx * oy - wy * ox))
        np.matmul(self._Wt, self._U40, out=self._turn_out)
        np.matmul(self._c_aug, self._M2, out=self._cc_out)
        np.matmul(self._gram_rows, self._gram_cols, out=self._gram)

        # ---- per leg (compiled): joint angles, rates, accelerations, friction, and the map Q (6, 24)
        # of tree torques to the platform wrench (platform axes)
        bad = _leg_kernel(self._gram, self._th, self._legs, self._visc, self._coul, self._basis, self._cp, H,
                          self._qva, self._nq, self._nv, self._Q)
        if bad >= 0:
            K = float(self._gram[bad, 2, 5])
            raise SingularConfiguration(f"{leg_label(bad)} is at a serial singularity (K_ii = {K:.3g}): "
                                        "its motor cannot move the distal link")

        # ---- free flyer (LOCAL velocity)
        vx, vy, vz = r00 * px + r10 * py + r20 * pz, r01 * px + r11 * py + r21 * pz, r02 * px + r12 * py + r22 * pz
        lx, ly, lz = r00 * wx + r10 * wy + r20 * wz, r01 * wx + r11 * wy + r21 * wz, r02 * wx + r12 * wy + r22 * wz
        self._ff_q[:] = self.clm.platform_q_from_pose(pose)
        self._ff_v[:] = (vx, vy, vz, lx, ly, lz)
        self._ff_a[:] = (r00 * ax + r10 * ay + r20 * az - (ly * vz - lz * vy),
                         r01 * ax + r11 * ay + r21 * az - (lz * vx - lx * vz),
                         r02 * ax + r12 * ay + r22 * az - (lx * vy - ly * vx),
                         r00 * bx + r10 * by + r20 * bz, r01 * bx + r11 * by + r21 * bz,
                         r02 * bx + r12 * by + r22 * bz)
        if self._identity:
            return self._q, self._v, self._a
        return self._q[self._q_take], self._v[self._v_take], self._a[self._v_take]   # pragma: no cover

    # --------------------------------------------------- stage 3: virtual power
    def rnea(self) -> np.ndarray:
        """``rnea(q, v, a)`` of the last :meth:`tree_state` (this object's
        gravity), in the canonical [motor, spin, elbow] * 6 + platform order."""
        q, v, a = self._q, self._v, self._a
        if self._identity:
            return pin.rnea(self.model, self.data, q, v, a)
        return pin.rnea(self.model, self.data, q[self._q_take], v[self._v_take],   # pragma: no cover
                        a[self._v_take])[self._v_from_tree]

    def virtual_power(self, tau_tree, external_wrench=None, friction: bool = True) -> np.ndarray:
        """Stage 3: motor torques (6,), Nm, from tree torques ``tau_tree`` (canonical
        order, see :meth:`rnea`) at the last :meth:`tree_state`, by virtual
        power: ``(J_l^T K^-1) (tau - friction) = Q tau_tree - R^T external_wrench``."""
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = self._R
        wrench = self._Q @ tau_tree
        if external_wrench is not None:
            fx, fy, fz, mx, my, mz = _vec6(external_wrench, "external_wrench")
            wrench -= (r00 * fx + r10 * fy + r20 * fz, r01 * fx + r11 * fy + r21 * fz, r02 * fx + r12 * fy + r22 * fz,
                       r00 * mx + r10 * my + r20 * mz, r01 * mx + r11 * my + r21 * mz, r02 * mx + r12 * my + r22 * mz)
        _, _, tau, info = dgesv(self._A, wrench, overwrite_a=0, overwrite_b=1)   # A = J_l^T K^-1: Q's motor columns
        if info != 0:
            raise SingularConfiguration("the platform is at a parallel singularity (J is singular)")
        if friction:
            tau += self._fric
        return tau

    # ------------------------------------------------------------ motor-space terms
    def motor_dynamics(self, pose, twist=None):
        """``(M, bias, gravity)`` at the platform motion (``pose``, ``twist =
        [pdot, omega]``, base frame): M(theta) (6, 6), kg m^2; ``bias`` (6,) =
        C(theta, theta_dot) theta_dot + g(theta), Nm; ``gravity`` (6,) = g(theta),
        Nm, the torques that hold the robot against this object's gravity.
        Motor-space dynamics: ``tau = M theta_ddot + bias + friction -
        K J^-T external_wrench``.  No friction in any of them."""
        q, v, a = self.tree_state(pose, twist, None)
        thdd0 = a[self._motor_v_take].copy()               # motor accelerations at zero platform acceleration
        tau0 = self.virtual_power(self.rnea(), None, friction=False)
        qq = q if self._identity else q[self._q_take]
        tg = pin.computeGeneralizedGravity(self.model, self.data, qq)       # rnea(q, 0, 0), cheaper
        if not self._identity:                                               # pragma: no cover
            tg = tg[self._v_from_tree]
        grav = self.virtual_power(tg, None, friction=False)
        M = self._motor_mass()
        return M, tau0 - M @ thdd0, grav

    def _motor_mass(self) -> np.ndarray:
        """M (6, 6) at the last tree_state: ``A^-1 (Q M_tree Q^T) A^-T``.  (gesv, not
        getrf once and getrs: OpenBLAS runs getrs on several right-hand sides in
        threads, which took milliseconds on a loaded machine.)"""
        q = self._q if self._identity else self._q[self._q_take]
        Mt = pin.crba(self.model, self.data, q)
        if not self._crba_symmetric:
            Mt = np.triu(Mt) + np.triu(Mt, 1).T
        if not self._identity:                                               # pragma: no cover
            Mt = Mt[np.ix_(self._v_from_tree, self._v_from_tree)]
        QM = self._Q @ Mt @ self._Q.T
        _, _, Y, info = dgesv(self._A, QM, overwrite_a=0, overwrite_b=1)
        if info != 0:
            raise SingularConfiguration("the platform is at a parallel singularity (J is singular)")
        _, _, M, _ = dgesv(self._A, Y.T.copy(), overwrite_a=0, overwrite_b=1)
        return 0.5 * (M + M.T)

    # ------------------------------------------------------------ mass matrix
    def mass_matrix(self, pose) -> np.ndarray:
        """M(theta) (6, 6), kg m^2, at ``pose`` (rotor inertia included): what
        :meth:`urs6_pin.dynamics.reference.MotorDynamics.mass_matrix` returns, from stages
        1-2 and one ``crba``: ``M = A^-1 (Q M_tree Q^T) A^-T``."""
        self.tree_state(pose, None, None)
        return self._motor_mass()
