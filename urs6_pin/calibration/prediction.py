"""The measurement model of the calibration: the marker pose the camera should see at each calibration pose,
its error against the measurement, and the analytic Jacobian of that error with respect to the parameters and
to the motor angles.

For pose k with the homed robot's motor angles ``theta_k`` and the parameters ``x``
(:mod:`urs6_pin.calibration.parameters`), the platform pose ``T_k = (R_k, p_k)`` solves the six closures
``g_i = |R_k c_i + p_k - B_i(theta_k)|^2 - h_i^2 = 0`` (:func:`~urs6_pin.calibration.parameters.platform_poses`)
and the predicted marker pose is::

    T_C_M = T_B_C^-1 T_k T_P_M:   t = R_C^T (R_k t_M + p_k - t_C),   R = R_C^T R_k R_M.

Its error against a measurement ``(R_meas, t_meas)`` is the 6-vector ``e = [t - t_meas, log(R_meas^T R)]``:
position in the camera frame (m), rotation in the measured marker frame (rad).

Derivatives (implicit function theorem on the closures): with ``A = dg/d[dp, dw]`` (6 x 6, the closures'
rows ``2 [d_i, (R c_i) x d_i]``, ``d_i = C_i - B_i``), a parameter change moves the platform by
``[dp, dw] = -A^-1 dg/dx dx``, and ``de = E_T [dp, dw] + E_x dx`` with the camera's and marker's own terms
``E_x``.  The same for the motor angles: ``dg_i/dtheta_i = dg_i/dphi_i``.  Tested against central differences
of the whole chain (DKP included).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from urs6_pin.calibration import lie
from urs6_pin.calibration.parameters import N_PARAMETERS, Geometry, ParameterLayout, platform_poses

__all__ = ["Prediction", "predict", "pose_errors"]


@dataclass(frozen=True, eq=False)
class Prediction:
    """The model at N poses: platform poses ``R`` (N, 3, 3), ``p`` (N, 3) (base frame), ``ok`` (N,) where the
    direct kinematics converged; predicted marker poses in the camera ``R_CM`` (N, 3, 3), ``t_CM`` (N, 3);
    with ``jacobian``: ``dT`` (N, 6, 78) d[dp, dw]/dx, ``dT_dtheta`` (N, 6, 6), and the marker pose's
    derivatives as a right increment ``[dt (camera frame), dr (marker frame)]``: ``dM`` (N, 6, 78) wrt x and
    ``dM_dtheta`` (N, 6, 6) wrt theta (None without ``jacobian``)."""
    R: np.ndarray
    p: np.ndarray
    ok: np.ndarray
    R_CM: np.ndarray
    t_CM: np.ndarray
    dT: np.ndarray | None = None
    dT_dtheta: np.ndarray | None = None
    dM: np.ndarray | None = None
    dM_dtheta: np.ndarray | None = None


def _closure_jacobians(g: Geometry, theta, R, p):
    """``A`` (N, 6, 6), dg/dx (N, 6, 66, legs' parameters only) and dg/dtheta (N, 6) (diagonal)."""
    n = len(theta)
    psi = theta + g.phi
    cs, sn = np.cos(psi)[..., None], np.sin(psi)[..., None]
    radial = cs * g.e1 + sn * g.e2                         # (N, 6, 3)
    tangent = -sn * g.e1 + cs * g.e2
    arm = g.w[:, None] * g.u + g.r[:, None] * radial       # B - a
    B = g.a + arm
    rc = np.einsum("nij,lj->nli", R, g.c)
    d = rc + p[:, None, :] - B
    A = 2.0 * np.concatenate([d, np.cross(rc, d)], axis=-1)
    G = np.zeros((n, 6, 66))
    legs = np.arange(6)
    for k in range(3):
        G[:, legs, 3 * legs + k] = -2.0 * d[..., k]                                    # a_i
        G[:, legs, 48 + 3 * legs + k] = 2.0 * (d * R[:, None, :, k]).sum(-1)          # c_i: 2 d . R e_k
    # axis: dB = (J dalpha) x (B - a), so dg = -2 d . ((J dalpha) x arm) = -2 (arm x d) . J dalpha
    dd = np.einsum("nli,lij->nlj", np.cross(arm, d), g.axis_jacobian)
    G[:, legs, 18 + 2 * legs] = -2.0 * dd[..., 0]
    G[:, legs, 19 + 2 * legs] = -2.0 * dd[..., 1]
    G[:, legs, 30 + legs] = -2.0 * (d * radial).sum(-1)
    dphi = -2.0 * g.r * (d * tangent).sum(-1)
    G[:, legs, 36 + legs] = dphi
    G[:, legs, 42 + legs] = -2.0 * g.h
    return A, G, dphi


def predict(layout: ParameterLayout, x, theta, R0, p0, *, jacobian: bool = False, tol: float = 1e-13) -> Prediction:
    """The model at the motor angles ``theta`` (N, 6), rad, from the platform guesses ``(R0, p0)``; with
    ``jacobian`` its derivatives (:class:`Prediction`)."""
    g = layout.geometry(x)
    theta = np.asarray(theta, dtype=float)
    R, p, ok = platform_poses(g, theta, R0, p0, tol=tol)
    RtM = np.einsum("nij,j->ni", R, g.t_M)
    t_CM = (RtM + p - g.t_C) @ g.R_C                       # R_C^T (...) row-wise
    R_CM = np.einsum("ji,njk,kl->nil", g.R_C, R, g.R_M)
    if not jacobian:
        return Prediction(R, p, ok, R_CM, t_CM)
    n = len(theta)
    A, G, dphi = _closure_jacobians(g, theta, R, p)
    with np.errstate(all="ignore"):
        try:
            Ainv = np.linalg.inv(A)
        except np.linalg.LinAlgError:
            Ainv = np.linalg.pinv(A)
    dT = np.zeros((n, 6, N_PARAMETERS))
    dT[:, :, :66] = -Ainv @ G
    dT_dtheta = -Ainv * dphi[:, None, :]                   # -A^-1 diag(dg/dtheta)
    # marker pose increments [dt in camera, dr right in marker] from the platform's [dp, dw]
    RCt = g.R_C.T
    ET = np.zeros((n, 6, 6))
    ET[:, :3, :3] = RCt
    ET[:, :3, 3:] = -RCt @ lie.skew(RtM)
    ET[:, 3:, 3:] = np.einsum("ji,njk->nik", g.R_M, np.swapaxes(R, 1, 2))       # R_M^T R^T
    dM = ET @ dT
    dM[:, :3, 66:69] = -RCt
    eta = g.Jr_C                                             # camera: R_C -> R_C exp(eta)
    dM[:, :3, 69:72] = lie.skew(t_CM) @ eta
    dM[:, 3:, 69:72] = -np.swapaxes(R_CM, 1, 2) @ eta
    dM[:, :3, 72:75] = RCt @ R
    dM[:, 3:, 75:78] = g.Jr_M
    return Prediction(R, p, ok, R_CM, t_CM, dT, dT_dtheta, dM, ET @ dT_dtheta)


def pose_errors(pred: Prediction, R_meas: np.ndarray, t_meas: np.ndarray, *, jacobian: bool = False):
    """The errors ``e`` (N, 6) = ``[t - t_meas (m, camera frame), log(R_meas^T R) (rad, measured marker
    frame)]`` of the prediction against the measurements ``R_meas`` (N, 3, 3), ``t_meas`` (N, 3); with
    ``jacobian`` also ``de/dx`` (N, 6, 78) and ``de/dtheta`` (N, 6, 6)."""
    er = lie.log(np.swapaxes(R_meas, 1, 2) @ pred.R_CM)
    e = np.concatenate([pred.t_CM - t_meas, er], axis=-1)
    if not jacobian:
        return e
    Jl = lie.right_jacobian_inverse(er)                    # log(R_err exp(d)) ~ log(R_err) + Jr^-1 d
    dx = pred.dM.copy()
    dx[:, 3:] = Jl @ pred.dM[:, 3:]
    dth = pred.dM_dtheta.copy()
    dth[:, 3:] = Jl @ pred.dM_dtheta[:, 3:]
    return e, dx, dth
