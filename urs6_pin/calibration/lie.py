"""Batched SO(3) maps for the calibration's least squares: exp, log, their Jacobians, skew matrices.

Every function takes arrays with any leading shape (``(..., 3)`` vectors, ``(..., 3, 3)`` matrices) and works
on all of them at once (the calibration evaluates tens to hundreds of poses per call; a Python loop over
``pin.exp3`` would cost more than the rest of the model).  Rotation vectors in rad.  Conventions, the same as
Pinocchio's (``pin.exp3``, ``pin.log3``, ``pin.Jexp3``, ``pin.Jlog3``, against which the tests check them):

* ``exp(w + dw) ~= exp(w) exp(right_jacobian(w) dw)`` and ``exp(w + dw) ~= exp(left_jacobian(w) dw) exp(w)``;
* ``log(R exp(d)) ~= log(R) + right_jacobian_inverse(log(R)) d`` (Pinocchio's ``Jlog3``).
"""
from __future__ import annotations

import numpy as np

__all__ = ["skew", "exp", "log", "right_jacobian", "left_jacobian", "right_jacobian_inverse"]

_SMALL = 0.1       # rad: below it the coefficients' series to theta^8 (truncation < 3e-16; the closed forms lose
                   # 1e-16 / theta^2 to cancellation there)


def skew(w: np.ndarray) -> np.ndarray:
    """``[w]x`` (..., 3, 3) with ``[w]x v = w x v``."""
    w = np.asarray(w, dtype=float)
    S = np.zeros(w.shape + (3,))
    S[..., 0, 1], S[..., 0, 2] = -w[..., 2], w[..., 1]
    S[..., 1, 0], S[..., 1, 2] = w[..., 2], -w[..., 0]
    S[..., 2, 0], S[..., 2, 1] = -w[..., 1], w[..., 0]
    return S


def _coefficients(t: np.ndarray):
    """``sin(t)/t``, ``(1 - cos t)/t^2``, ``(t - sin t)/t^3`` with their series near 0."""
    small = t < _SMALL
    ts = np.where(small, 1.0, t)
    t2 = t * t
    A = np.where(small, 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0))), np.sin(ts) / ts)
    B = np.where(small, 0.5 * (1.0 - t2 / 12.0 * (1.0 - t2 / 30.0 * (1.0 - t2 / 56.0 * (1.0 - t2 / 90.0)))),
                 (1.0 - np.cos(ts)) / (ts * ts))
    C = np.where(small, (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0 * (1.0 - t2 / 110.0)))) / 6.0,
                 (ts - np.sin(ts)) / (ts * ts * ts))
    return A, B, C


def exp(w: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 3, 3) of rotation vectors ``w`` (..., 3), rad (Rodrigues)."""
    w = np.asarray(w, dtype=float)
    A, B, _ = _coefficients(np.linalg.norm(w, axis=-1))
    S = skew(w)
    return np.eye(3) + A[..., None, None] * S + B[..., None, None] * (S @ S)


def right_jacobian(w: np.ndarray) -> np.ndarray:
    """Right Jacobian (..., 3, 3) of exp at ``w``: ``I - B [w]x + C [w]x^2`` (Pinocchio's ``Jexp3``)."""
    w = np.asarray(w, dtype=float)
    _, B, C = _coefficients(np.linalg.norm(w, axis=-1))
    S = skew(w)
    return np.eye(3) - B[..., None, None] * S + C[..., None, None] * (S @ S)


def left_jacobian(w: np.ndarray) -> np.ndarray:
    """Left Jacobian (..., 3, 3) of exp at ``w``: the transpose of the right one."""
    return np.swapaxes(right_jacobian(w), -1, -2)


def log(R: np.ndarray) -> np.ndarray:
    """Rotation vectors (..., 3), rad, of rotation matrices ``R`` (..., 3, 3), angle in [0, pi].

    Accurate near 0 (from the skew part) and near pi (from the symmetric part); the calibration's residual
    rotations are small, the branch near pi is there so that a wild measurement gives a large residual, not
    NaN."""
    R = np.asarray(R, dtype=float)
    v = np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]], -1)
    s = 0.5 * np.linalg.norm(v, axis=-1)                       # sin(angle)
    c = np.clip(0.5 * (np.trace(R, axis1=-2, axis2=-1) - 1.0), -1.0, 1.0)
    t = np.arctan2(s, c)
    small = s < 1e-12
    factor = np.where(small, 0.5, 0.5 * t / np.where(small, 1.0, s))
    w = factor[..., None] * v
    near_pi = c < -0.99
    if np.any(near_pi):
        # R = I + sin [n] + (1 - cos) [n]^2: n n^T = (R + R^T - 2 c I) / (2 (1 - c)) + ... take the largest column
        Rp, tp, vp = R[near_pi], t[near_pi], v[near_pi]
        M = 0.5 * (Rp + np.swapaxes(Rp, -1, -2)) - c[near_pi][:, None, None] * np.eye(3)
        M /= (1.0 - c[near_pi])[:, None, None]                  # n n^T
        k = np.argmax(np.diagonal(M, axis1=-2, axis2=-1), axis=-1)
        n = M[np.arange(len(k)), :, k]
        n /= np.linalg.norm(n, axis=-1, keepdims=True)
        sign = np.where((n * vp).sum(-1) < 0, -1.0, 1.0)        # the skew part gives the axis' sign
        w[near_pi] = (sign * tp)[:, None] * n
    return w


def right_jacobian_inverse(w: np.ndarray) -> np.ndarray:
    """Inverse (..., 3, 3) of :func:`right_jacobian` at ``w`` (Pinocchio's ``Jlog3`` of ``exp(w)``):
    ``I + [w]x / 2 + (1/t^2 - (1 + cos t) / (2 t sin t)) [w]x^2``."""
    w = np.asarray(w, dtype=float)
    t = np.linalg.norm(w, axis=-1)
    small = t < _SMALL
    ts = np.where(small, 1.0, t)
    t2 = t * t
    with np.errstate(divide="ignore", invalid="ignore"):
        D = np.where(small, 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0 + t2 * t2 * t2 / 1209600.0,
                     1.0 / (ts * ts) - (1.0 + np.cos(ts)) / (2.0 * ts * np.sin(ts)))
    S = skew(w)
    return np.eye(3) + 0.5 * S + D[..., None, None] * (S @ S)
