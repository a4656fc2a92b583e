"""The noise the calibration assumes: the camera's per-image pose noise, averaged over frames, and the
encoders' quantisation carried to the marker pose through the kinematics.

Per calibration pose k the 6-vector error ``e_k = [t - t_meas (m, camera frame), log(R_meas^T R) (rad,
measured marker frame)]`` (:func:`urs6_pin.calibration.prediction.pose_errors`) has the covariance::

    Sigma_k = diag(s_p^2, s_p^2, s_d^2, s_r^2, s_r^2, s_r^2) / n_k  +  D_k (q^2 / 12) D_k^T

with ``s_p``, ``s_r`` the per-image standard deviations of the marker's position (m) and rotation (rad),
``s_d`` that of its depth (the position along the camera's optical axis, z_C; by default ``s_p``: a single
camera measures a marker's distance far less well than its place across the image, 0.1 mm against 0.005 mm
for the 40 mm marker at 0.55 m with the shipped detector, so a noise model that knows it weighs the
measurements as they deserve),
``n_k`` the number of frames averaged at that pose, ``q = 2 pi / counts_per_turn`` one encoder count (a
uniform error within a count has variance q^2 / 12: the mean half count is a constant per motor, which the
crank phase absorbs) and ``D_k = de/dtheta`` (6 x 6) at pose k.  On the shipped design with 4096-count
encoders the second term is about 0.1 mm and 0.1 deg: as large as five averaged images of the 40 mm marker
at 0.55 m, so it is not left out.  The residuals the least squares sees are ``W_k e_k`` with
``W_k = chol(Sigma_k)^-1``: unit variance, uncorrelated, when the model and this noise are right.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from urs6_pin.exceptions import InvalidInput

__all__ = ["NoiseModel", "DEFAULT_SIGMA_POSITION", "DEFAULT_SIGMA_ROTATION", "estimate_camera_noise"]

DEFAULT_SIGMA_POSITION = 0.4e-3
"""m, per image: the 40 mm marker at 0.55 m (calibration notes; the shipped detector does better,
benchmarks/RESULTS.md "Vision": 0.08 mm median)."""
DEFAULT_SIGMA_ROTATION = math.radians(0.35)
"""rad, per image (the same source; 0.07 deg median with the shipped detector)."""


@dataclass(frozen=True)
class NoiseModel:
    """``sigma_position`` (m) and ``sigma_rotation`` (rad) per image; ``counts_per_turn`` of the encoders (0
    or None: no quantisation term); ``sigma_depth`` (m) per image along the optical axis (None: ``sigma_position``);
    ``encoder_factor``: the quantisation variance in units of q^2/12 (1: a reading uniform within its count)."""
    sigma_position: float = DEFAULT_SIGMA_POSITION
    sigma_rotation: float = DEFAULT_SIGMA_ROTATION
    counts_per_turn: int | None = 4096
    sigma_depth: float | None = None
    encoder_factor: float = 1.0

    def __post_init__(self):
        if self.sigma_depth is None:
            object.__setattr__(self, "sigma_depth", self.sigma_position)
        f = self.encoder_factor
        if isinstance(f, bool) or not isinstance(f, (int, float)) or not (math.isfinite(f) and f > 0):
            raise InvalidInput(f"encoder_factor must be a positive number, got {f!r}")
        for name in ("sigma_position", "sigma_rotation", "sigma_depth"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise InvalidInput(f"{name} must be a positive number, got {v!r}")
        c = self.counts_per_turn
        if c is not None and (isinstance(c, bool) or not isinstance(c, (int, np.integer)) or c < 0):
            raise InvalidInput(f"counts_per_turn must be a positive integer or None, got {c!r}")

    @property
    def encoder_variance(self) -> float:
        """rad^2: ``encoder_factor q^2 / 12`` of one count (0 without encoders)."""
        if not self.counts_per_turn:
            return 0.0
        q = 2.0 * math.pi / self.counts_per_turn
        return self.encoder_factor * q * q / 12.0

    def covariance(self, de_dtheta: np.ndarray, frames, encoder_scale=None) -> np.ndarray:
        """``Sigma_k`` (N, 6, 6) (module docstring) from ``de_dtheta`` (N, 6, 6) and the frames averaged per
        pose (N,) or one number; ``encoder_scale`` (N, 6), (6,) or None: each motor's reading's variance in units
        of ``q^2 / 12`` (1: a reading anywhere in its count; less for an angle known within the count, more
        for a reading at a count edge of unknown side)."""
        D = np.asarray(de_dtheta, dtype=float)
        n = np.broadcast_to(np.asarray(frames, dtype=float), (len(D),))
        if not (n >= 1).all():
            raise InvalidInput(f"frames must be >= 1 per pose, got {np.asarray(frames)!r}")
        if encoder_scale is None:
            S = self.encoder_variance * (D @ np.swapaxes(D, 1, 2))
        else:
            sc = np.broadcast_to(np.asarray(encoder_scale, dtype=float), (len(D), 6))
            if not (np.isfinite(sc).all() and (sc >= 0).all()):
                raise InvalidInput("encoder_scale must be finite and >= 0 (N, 6)")
            S = self.encoder_variance * ((D * sc[:, None, :]) @ np.swapaxes(D, 1, 2))
        idx = np.arange(3)
        S[:, idx[:2], idx[:2]] += (self.sigma_position ** 2 / n)[:, None]
        S[:, 2, 2] += self.sigma_depth ** 2 / n
        S[:, idx + 3, idx + 3] += (self.sigma_rotation ** 2 / n)[:, None]
        return S

    def whitening(self, de_dtheta: np.ndarray, frames, encoder_scale=None) -> np.ndarray:
        """``W_k = chol(Sigma_k)^-1`` (N, 6, 6): ``W_k e_k`` has unit covariance (``encoder_scale``: as
        :meth:`covariance`)."""
        return np.linalg.inv(np.linalg.cholesky(self.covariance(de_dtheta, frames, encoder_scale)))


def estimate_camera_noise(errors, de_dtheta, frames, counts_per_turn: int | None, n_fitted: int = 0,
                          floor_position: float = 2e-6, floor_rotation: float = math.radians(0.002),
                          encoder_scale=None) -> NoiseModel:
    """The noise estimated from the residuals of a fit (variance components): ``errors`` (N, 6) the residuals
    ``[dt (m, camera frame), dr (rad, marker frame)]`` of N observations, ``de_dtheta`` (N, 6, 6) their
    derivatives by the motor angles, ``frames`` (N,) or one number the images averaged in each, ``n_fitted`` the
    parameters the fit used (the residuals' variance is smaller than the noise's by the fraction
    ``n_fitted / 6N``: corrected), ``encoder_scale`` (N, 6) each reading's quantisation variance in units of
    q^2/12 (as :meth:`NoiseModel.covariance`; None: 1).  The expected squared residual of component j of
    observation k is ``c_g / n_k + f (D_k Q_k D_k^T)_jj`` with ``c_g`` the camera's per-image variance of the
    component's group (across the image: x and y; depth: z; rotation: its three) and ``f`` a factor of the
    modelled quantisation; the four unknowns are the non-negative least-squares fit of the squared residuals,
    each weighted by its predicted variance (iterated).
    Returns the :class:`NoiseModel` of ``sigma_position`` (across), ``sigma_depth``, ``sigma_rotation`` (each at
    least its floor, m and rad: a quantisation that explains everything leaves the camera a floor, not zero)
    and ``encoder_factor`` f (at least 0.05)."""
    from scipy.optimize import nnls
    e = np.asarray(errors, dtype=float).reshape(-1, 6)
    D = np.asarray(de_dtheta, dtype=float).reshape(-1, 6, 6)
    n = np.broadcast_to(np.asarray(frames, dtype=float), (len(e),))
    if len(e) == 0 or len(D) != len(e) or not np.isfinite(e).all():
        raise InvalidInput(f"estimate_camera_noise needs finite residuals (N, 6) and N derivatives (N, 6, 6), got "
                           f"{e.shape} and {D.shape}")
    base = NoiseModel(counts_per_turn=counts_per_turn)
    sc = np.ones((len(e), 6)) if encoder_scale is None else np.broadcast_to(
        np.asarray(encoder_scale, dtype=float), (len(e), 6))
    quant = base.encoder_variance * np.einsum("nij,nj,nij->ni", D, sc, D)   # diag(D Q D^T), (N, 6)
    shrink = max(1.0 - n_fitted / e.size, 0.1)
    y = (e * e / shrink).ravel()
    group = np.array([0, 0, 1, 2, 2, 2])
    A = np.zeros((e.size, 4))
    A[np.arange(e.size), np.tile(group, len(e))] = np.repeat(1.0 / n, 6)
    A[:, 3] = quant.ravel()
    # a squared residual's spread is proportional to its variance: weighted by the predicted variance (three
    # rounds from equal weights), the columns scaled to unit norm (um^2 against rad^2)
    w = np.ones(e.size)
    for _ in range(4):
        Aw, yw = A * w[:, None], y * w
        norm = np.linalg.norm(Aw, axis=0)
        norm[norm == 0] = 1.0
        sol = nnls(Aw / norm, yw)[0] / norm
        pred = A @ sol
        w = 1.0 / np.maximum(pred, 1e-6 * max(float(pred.max()), 1e-300))
    lateral = math.sqrt(max(sol[0], floor_position ** 2))
    depth = math.sqrt(max(sol[1], floor_position ** 2))
    rotation = math.sqrt(max(sol[2], floor_rotation ** 2))
    factor = max(float(sol[3]), 0.05) if counts_per_turn else 1.0
    return NoiseModel(lateral, rotation, counts_per_turn, sigma_depth=depth, encoder_factor=factor)
