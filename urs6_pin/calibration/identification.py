"""The identification: nonlinear least squares of the parameters on the measured marker poses, with a robust
loss, outlier rejection, the SVD analysis of what the data can tell, and the checks that refuse a wrong fit.

Data: per pose k the homed robot's motor angles ``theta_k`` (6,) rad and the measured marker pose in the camera
frame ``T_C_M,k`` (averaged over ``frames_k`` images).  Model: :mod:`urs6_pin.calibration.prediction` (the
explicit DKP of the parametrised robot, analytic Jacobian); residuals ``W_k e_k`` whitened by
:class:`~urs6_pin.calibration.noise.NoiseModel` (camera noise and encoder quantisation), so that they have unit
variance when the model is right.

Steps of :func:`identify`:

1. First estimates: the platform poses by the nominal DKP (or the guesses given), the camera T_B_C as the
   robust mean of ``T_B_P T_P_M T_C_M^-1`` over the poses.
2. *Before*: the nominal geometry with only the camera and the marker fitted (12 parameters): the best the
   nominal model explains; its residuals are the report's "before".
3. Identifiability: the SVD of the whitened Jacobian in scaled (build-tolerance) units
   (:data:`~urs6_pin.calibration.parameters.DEFAULT_SCALES`), restricted to the gauge-fixed subspace
   (:meth:`~urs6_pin.calibration.parameters.ParameterLayout.gauge_free_basis`: the 12 gauge freedoms are
   exactly removed, not merely small).  A direction is *dropped* -- kept at its nominal value -- when its
   singular value is below ``threshold`` (default :data:`DEFAULT_THRESHOLD` = 0.25): a build error of the
   tolerance's size along it moves all the measurements together by less than a quarter of one noise standard
   deviation, so the data tell it less well than the build tolerance does (and it changes the platform's pose
   at the measured poses by as little).  On the shipped design these are 12 directions, two per leg: the
   crank circle moved along the distal link with the distal length (the legs are long and hardly turn in a
   10 cm sphere) and the axis tilted with the motor point.  Relative to the largest singular value the
   threshold is reported too (``threshold / sigma_max``).
4. The fit: ``scipy.optimize.least_squares`` (trust region reflective, analytic Jacobian, steps by LSMR,
   ``loss`` default ``soft_l1``) over the kept directions, from the "before" solution.  The loss's scale
   starts at ``f_scale`` (default 3) times the residuals' robust scale and comes down with them to
   ``f_scale``: quadratic within 3 sigma, linear beyond, once near the solution.  Then step 3 again at that
   solution (the robot as built has a Jacobian a build's errors away from the nominal one, enough to move a
   direction near the threshold across it) and, if the kept directions changed, the fit again on the new ones
   from where it is: the kept and dropped directions are those of the solution.
5. Outliers: a pose whose whitened residual norm exceeds the 1e-4 quantile of chi(6) (5.3) times the robust
   noise scale (at least 1) is rejected and steps 1-4 repeated from the start on the others (so the answer
   is that of the inliers alone), until the inliers no longer change.
6. Refusals (:class:`~urs6_pin.exceptions.CalibrationError`, the message names what is wrong): fewer than
   ``min_poses`` usable poses; more than ``max_outlier_fraction`` of them rejected; inlier residuals larger than
   ``max_normalised_rms`` times the assumed noise (RMS of the whitened residuals, also given in mm and deg); a
   parameter changed by more than a build could (:data:`MAX_SIGMAS` times its scale); cranks all longer or
   shorter by one factor (:data:`UNIFORM_SCALE_SIGMAS`), the sign of a marker length other than the one the
   camera assumes (the fit would follow it with a robot of another size and small residuals).
7. Statistics at the solution: the covariance ``S B (J_k^T J_k)^-1 B^T S`` of the gauge-fixed parameters
   (times the a-posteriori variance factor when it exceeds 1), the singular values, the condition number of
   the kept directions, the dropped directions with the parameters they mix: the complement of the kept ones
   (chosen in step 3), with their singular values at the solution, so that kept + dropped = 66 always.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin
from scipy.optimize import least_squares

from urs6_pin.calibration.noise import NoiseModel
from urs6_pin.calibration.parameters import N_PARAMETERS, ParameterLayout, kabsch
from urs6_pin.calibration.prediction import pose_errors, predict
from urs6_pin.exceptions import CalibrationError, InvalidInput, NoConvergence, SingularConfiguration
from urs6_pin.inputs import as_pose
from urs6_pin.model.design import Design
from urs6_pin.model.kinematics import forward_kinematics

__all__ = ["Identification", "Direction", "identify", "mean_pose", "DEFAULT_THRESHOLD", "MAX_SIGMAS",
           "OUTLIER_CHI"]

DEFAULT_THRESHOLD = 0.25
"""Singular value (scaled, whitened units: module docstring, step 3) below which a direction is dropped."""
OUTLIER_CHI = 5.3
"""chi(6) at the 1e-4 upper quantile (chi^2 = 27.86): a pose beyond it (times the robust noise scale) is an
outlier."""
MAX_SIGMAS = 8.0
"""The largest change of a geometric parameter from nominal a build could have, in units of its scale (the
build's errors, :data:`~urs6_pin.calibration.parameters.DEFAULT_SCALES`: 4 mm, 2.4 deg on the axes, 4 deg on
the crank phases); beyond, the fit is refused."""
UNIFORM_SCALE_SIGMAS = 5.0
"""The mean relative change of the six crank radii beyond which the fit is refused as the sign of a wrong
marker length (in standard deviations of that mean for independent build errors; 1.3 % by default), when the
six agree (their spread below 30 % of the mean) and stay below 30 % (beyond, the geometry is simply wrong)."""
_MEDIAN_CHI2_6 = 5.348120627447122         # median of chi^2 with 6 degrees of freedom


@dataclass(frozen=True)
class Direction:
    """One direction of the parameter space the data cannot tell: its singular value (scaled, whitened
    units), the same relative to the largest, and its largest components ``(name, weight)`` in scaled units
    (the unit vector's entries: parameter change = weight x the parameter's scale)."""
    singular_value: float
    relative: float
    components: tuple

    def __str__(self) -> str:
        mix = ", ".join(f"{w:+.2f} {n}" for n, w in self.components)
        return f"sigma {self.singular_value:.3g} ({self.relative:.2g} of the largest): {mix}"


def mean_pose(poses) -> pin.SE3:
    """The mean of poses (pin.SE3 or 4x4): translations averaged, rotation the projection of the mean
    rotation matrix on SO(3) (the chordal mean; for rotations a few tenths of a degree apart it equals the
    geodesic mean to far below their spread)."""
    Ps = [as_pose(p, "pose") for p in poses]
    if not Ps:
        raise InvalidInput("mean_pose needs at least one pose")
    t = np.mean([p.translation for p in Ps], axis=0)
    U, _, Vt = np.linalg.svd(np.mean([p.rotation for p in Ps], axis=0))
    R = U @ np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt))]) @ Vt
    return pin.SE3(R, t)


def _robust_mean_pose(poses: list[pin.SE3]) -> pin.SE3:
    """Mean pose after dropping those far from the median (translations beyond 5x their median distance)."""
    t = np.array([p.translation for p in poses])
    med = np.median(t, axis=0)
    dist = np.linalg.norm(t - med, axis=1)
    keep = dist <= 5.0 * max(np.median(dist), 1e-4)
    return mean_pose([p for p, k in zip(poses, keep) if k])


@dataclass(frozen=True, eq=False)
class Identification:
    """The result of :func:`identify` (every array is the object's own, read-only).

    ``layout``: the :class:`ParameterLayout` (nominal design, nominal camera); ``x`` (78,) the identified
    parameters (gauge convention); ``x_before`` the nominal geometry with its fitted camera and marker;
    ``std`` (78,) and ``covariance`` (78, 78) of ``x`` (m, rad); ``inliers`` (N,) bool; ``errors_before``,
    ``errors_after`` (N, 6): ``[position (m, camera frame), rotation (rad)]`` errors of the model against each
    measurement; ``normalised_before`` / ``normalised_after`` (N,) the whitened residual norms (about sqrt(6) =
    2.45 for a pose that fits to the assumed noise); ``singular_values`` (66,) at the solution (scaled,
    whitened, gauge-reduced, inliers); ``threshold`` and ``n_kept`` the directions fitted; ``dropped`` the
    :class:`Direction` s kept at nominal; ``condition_number`` of the kept ones; ``variance_factor`` chi^2 per
    degree of freedom of the inliers; ``R``, ``p`` the platform poses at the solution; ``iterations``,
    ``seconds``."""
    layout: ParameterLayout
    x: np.ndarray
    x_before: np.ndarray
    std: np.ndarray
    covariance: np.ndarray
    inliers: np.ndarray
    errors_before: np.ndarray
    errors_after: np.ndarray
    normalised_before: np.ndarray
    normalised_after: np.ndarray
    singular_values: np.ndarray
    threshold: float
    n_kept: int
    dropped: tuple
    condition_number: float
    variance_factor: float
    R: np.ndarray
    p: np.ndarray
    iterations: int
    seconds: float
    noise: NoiseModel = field(default_factory=NoiseModel)
    dropped_basis: np.ndarray = field(default_factory=lambda: np.zeros((N_PARAMETERS, 0)))
    """(78, n_dropped): the dropped directions in parameter units (m, rad) for one unit of their scaled
    coordinate, i.e. a build error of the tolerance's size along each (their prior)."""

    def __post_init__(self):
        for name in ("x", "x_before", "std", "covariance", "inliers", "errors_before", "errors_after",
                     "normalised_before", "normalised_after", "singular_values", "R", "p", "dropped_basis"):
            a = np.array(getattr(self, name))
            a.setflags(write=False)
            object.__setattr__(self, name, a)

    @property
    def camera(self) -> pin.SE3:
        """T_B_C identified (a copy)."""
        return self.layout.geometry(self.x).camera

    @property
    def camera_before(self) -> pin.SE3:
        """T_B_C fitted to the nominal geometry (the "before" of the report; a copy)."""
        return self.layout.geometry(self.x_before).camera

    @property
    def marker(self) -> pin.SE3:
        """T_P_M identified (a copy)."""
        return self.layout.geometry(self.x).marker

    def design(self, name: str | None = None) -> Design:
        """The calibrated :class:`Design` (:meth:`ParameterLayout.to_design`)."""
        return self.layout.to_design(self.x, name=name)

    def predict_marker(self, theta, guesses=None, *, before: bool = False) -> list[pin.SE3]:
        """The marker poses T_C_M the identified model (``before``: the nominal one with its fitted camera and
        marker) predicts at the motor angles ``theta`` (N, 6), rad; ``guesses``: platform poses to start the
        DKP from (default: the nominal DKP)."""
        theta = np.atleast_2d(np.asarray(theta, dtype=float))
        R0, p0 = _platform_guesses(self.layout.design, theta, guesses)
        pr = predict(self.layout, self.x_before if before else self.x, theta, R0, p0)
        if not pr.ok.all():
            k = int(np.flatnonzero(~pr.ok)[0])
            raise CalibrationError(f"the {'nominal' if before else 'calibrated'} model has no platform pose at "
                                   f"theta {np.degrees(theta[k]).round(3).tolist()} deg (pose {k})")
        return [pin.SE3(R, t) for R, t in zip(pr.R_CM, pr.t_CM)]

    def change(self) -> np.ndarray:
        """``x`` (78,): the parameters' changes from nominal (the camera and marker from their first estimate)."""
        return self.x.copy()

    def platform_pose_std(self, theta=None, guess=None) -> tuple[np.ndarray, np.ndarray]:
        """How well the data place the platform *in the base frame* at motor angles ``theta`` (default home):
        the standard deviations (3,) of its position (m) and (3,) of its rotation (rad, base axes), from the
        fit's covariance and the dropped directions at their prior (one build tolerance each).  The base frame
        is the motor points' (the gauge), which the camera sees only through the legs: this is the absolute
        accuracy in that frame.  In the camera frame the model does far better (the held-out residuals)."""
        th = np.zeros((1, 6)) if theta is None else np.atleast_2d(np.asarray(theta, dtype=float))
        R0, p0 = _platform_guesses(self.layout.design, th, None if guess is None else [guess])
        if theta is None and guess is None:
            h = self.design().home
            R0, p0 = h.rotation[None], h.translation[None]
        pr = predict(self.layout, self.x, th, R0, p0, jacobian=True)
        dT = pr.dT[0]
        cov = dT @ (self.covariance + self.dropped_basis @ self.dropped_basis.T) @ dT.T
        sd = np.sqrt(np.maximum(np.diag(cov), 0.0))
        return sd[:3], sd[3:]


# ------------------------------------------------------------------------------------------------- helpers
def _platform_guesses(design: Design, theta: np.ndarray, guesses):
    """(R0, p0) for the DKP: the guesses given, else the nominal DKP (cold: the assembly mode of home)."""
    if guesses is not None:
        G = [as_pose(g, "guesses") for g in guesses]
        if len(G) != len(theta):
            raise InvalidInput(f"guesses: {len(G)} poses for {len(theta)} motor angle rows")
    else:
        G = []
        for k, th in enumerate(theta):
            try:
                G.append(forward_kinematics(design, th))
            except (NoConvergence, SingularConfiguration) as e:
                raise CalibrationError(f"the nominal design has no platform pose at the motor angles of pose {k} "
                                       f"({np.degrees(th).round(3).tolist()} deg): {e}") from e
    return np.array([g.rotation for g in G]), np.array([g.translation for g in G])


class _Problem:
    """The whitened residuals and their Jacobian on a subspace ``x = x_ref + S B z`` (warm DKP)."""

    def __init__(self, layout, theta, R_meas, t_meas, W, R0, p0, x_ref, basis, rows, prior=None):
        self.layout, self.theta, self.R_meas, self.t_meas, self.W = layout, theta, R_meas, t_meas, W
        self.R, self.p = R0.copy(), p0.copy()
        self.x_ref, self.SB = x_ref, layout.scales[:, None] * basis
        self.rows = rows
        self.prior = np.zeros((0, N_PARAMETERS)) if prior is None else prior    # rows P: residuals P x
        self._z, self._r, self._J = None, None, None

    def x_of(self, z):
        return self.x_ref + self.SB @ z

    def evaluate(self, z):
        if self._z is not None and np.array_equal(z, self._z):
            return self._r, self._J
        x = self.x_of(z)
        rows = self.rows
        pr = predict(self.layout, x, self.theta[rows], self.R[rows], self.p[rows], jacobian=True)
        n = rows.size
        m = 6 * n + len(self.prior)
        if not pr.ok.all():
            self._z, self._r, self._J = z.copy(), np.full(m, np.inf), np.zeros((m, z.size))
            return self._r, self._J
        self.R[rows], self.p[rows] = pr.R, pr.p
        e, de, _ = pose_errors(pr, self.R_meas[rows], self.t_meas[rows], jacobian=True)
        W = self.W[rows]
        r = np.concatenate([np.einsum("nij,nj->ni", W, e).ravel(), self.prior @ x])
        J = np.vstack([(W @ de).reshape(6 * n, -1), self.prior]) @ self.SB
        self._z, self._r, self._J = z.copy(), r, J
        return r, J

    def data_residuals(self, z):
        """The whitened measurement residuals (n, 6), the priors' rows left out."""
        return self.evaluate(z)[0][:6 * self.rows.size].reshape(-1, 6)

    def fun(self, z):
        return self.evaluate(z)[0]

    def jac(self, z):
        return self.evaluate(z)[1]


def _whitened_jacobian(layout, x, theta, R_meas, t_meas, W, R0, p0):
    """(6N, 78) whitened de/dx at x, the errors (N, 6) and the platform poses."""
    pr = predict(layout, x, theta, R0, p0, jacobian=True)
    if not pr.ok.all():
        k = int(np.flatnonzero(~pr.ok)[0])
        raise CalibrationError(f"the model has no platform pose at the motor angles of pose {k} "
                               f"({np.degrees(theta[k]).round(3).tolist()} deg)")
    e, de, _ = pose_errors(pr, R_meas, t_meas, jacobian=True)
    return (W @ de).reshape(-1, N_PARAMETERS), e, pr


def _solve(problem: _Problem, n: int, loss: str, f_scale: float, max_nfev: int, tol: float = 1e-14, z0=None):
    z0 = np.zeros(n) if z0 is None else np.asarray(z0, dtype=float)
    r0 = problem.fun(z0)
    if not np.isfinite(r0).all():
        raise CalibrationError("the model has no platform pose at some calibration pose from the first estimate")
    # the trust-region steps by LSMR: the basis makes the columns near orthonormal, so it converges in a few
    # iterations, and it needs no dense SVD of the (6N x k) Jacobian per step (LAPACK's threaded SVD of such
    # thin matrices costs 20-500 ms on a loaded 2-core machine, against a few ms for everything else)
    sol = least_squares(problem.fun, z0, jac=problem.jac, method="trf", loss=loss, f_scale=f_scale,
                        x_scale=1.0, xtol=tol, ftol=tol, gtol=1e-12, max_nfev=max_nfev, tr_solver="lsmr")
    problem.evaluate(sol.x)               # leave the cached poses at the solution
    return sol


def _svd(J: np.ndarray):
    """Singular values (descending) and right singular vectors (rows of Vt) of a tall J (m, n), from the
    eigen-decomposition of J^T J (n x n): the same to ~1e-8 relative for the condition numbers here (below
    1e5), and free of the threaded LAPACK SVD of thin matrices (see :func:`_solve`)."""
    w, V = np.linalg.eigh(J.T @ J)
    order = np.argsort(w)[::-1]
    return np.sqrt(np.maximum(w[order], 0.0)), V[:, order].T


def _pose_prior(prior, name: str, *, with_pose: bool):
    """``(pose, sigma_p, sigma_r)`` or ``(sigma_p, sigma_r)`` checked: positive sigmas (m, rad)."""
    try:
        items = tuple(prior)
    except TypeError:
        items = ()
    if len(items) != (3 if with_pose else 2):
        form = "(pose, sigma_position, sigma_rotation)" if with_pose else "(sigma_position, sigma_rotation)"
        raise InvalidInput(f"{name} must be {form}, got {prior!r}")
    sig = items[-2:]
    for v, what in zip(sig, ("sigma_position", "sigma_rotation")):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise InvalidInput(f"{name}: {what} must be a positive number (m or rad), got {v!r}")
    if with_pose:
        return as_pose(items[0], f"{name} pose"), float(sig[0]), float(sig[1])
    return float(sig[0]), float(sig[1])


def _prior_rows(priors: dict) -> np.ndarray:
    """The rows (k, 78) of the pose priors: ``{"camera": (sigma_p, sigma_r), "marker": (...)}`` on the
    parameters' camera and marker blocks, which are zero at the prior poses (the layout's references)."""
    rows = []
    for name, start in (("camera", 66), ("marker", 72)):
        if priors.get(name) is None:
            continue
        sp, sr = priors[name]
        P = np.zeros((6, N_PARAMETERS))
        P[0:3, start:start + 3] = np.eye(3) / sp
        P[3:6, start + 3:start + 6] = np.eye(3) / sr
        rows.append(P)
    return np.vstack(rows) if rows else np.zeros((0, N_PARAMETERS))


def _robust_scale(r6: np.ndarray) -> float:
    """The noise scale (1 = as assumed) from whitened residuals (N, 6): the median of the per-pose chi^2 over
    its expected value; inf if not finite."""
    c2 = (np.asarray(r6) ** 2).sum(-1)
    if not np.isfinite(c2).all() or not len(c2):
        return math.inf
    return math.sqrt(float(np.median(c2)) / _MEDIAN_CHI2_6)


def _directions(layout: ParameterLayout, basis, Vt, sv, idx, n_components: int = 6, smax: float | None = None) -> tuple:
    names = layout.names()
    out = []
    if smax is None:
        smax = float(sv[0]) if sv.size else 1.0
    for j in idx:
        v = basis @ Vt[j]
        top = np.argsort(-np.abs(v))[:n_components]
        out.append(Direction(float(sv[j]), float(sv[j] / smax), tuple((names[t], float(v[t])) for t in top)))
    return tuple(out)


def _stats(e: np.ndarray) -> tuple[float, float, float, float]:
    """(position RMS, max (m); rotation RMS, max (rad)) of errors (N, 6), norms per pose."""
    if len(e) == 0:
        return (math.nan,) * 4
    ep, er = np.linalg.norm(e[:, :3], axis=1), np.linalg.norm(e[:, 3:], axis=1)
    return (float(np.sqrt(np.mean(ep ** 2))), float(ep.max()), float(np.sqrt(np.mean(er ** 2))), float(er.max()))


def _check_changes(layout: ParameterLayout, x: np.ndarray, max_sigmas: float) -> None:
    """Refuse a geometry no build could have (module docstring, step 6)."""
    names, units = layout.names(), layout.units()
    marker = layout.design.marker
    # a camera that assumes a wrong marker length scales every measured translation by one factor, and the fit
    # follows with the crank radii (the data cannot tell): their mean relative change is a build's 0.64 % /
    # sqrt(6) = 0.26 % (one sigma) for 0.5 mm errors on 78 mm cranks
    g = layout.geometry(x)
    rel = g.r / layout.r0 - 1.0
    sigma_mean = layout.scale_kinds["length"] / layout.r0.mean() / math.sqrt(len(rel))
    if UNIFORM_SCALE_SIGMAS * sigma_mean < abs(rel.mean()) < 0.3 and rel.std() < 0.3 * abs(rel.mean()):
        raise CalibrationError(
            f"the fit makes every crank {100 * rel.mean():+.2f} % longer (from {100 * rel.min():+.2f} to "
            f"{100 * rel.max():+.2f} %; a build's errors would give {100 * sigma_mean:.2f} % on average): the camera "
            f"measures lengths {100 * rel.mean():+.1f} % off -- is the marker length it assumes the design's "
            f"({marker.marker_length} m, id {marker.marker_id})?  A wrong length scales every translation measure() "
            "reports, and a robot of another size explains that as well")
    y = x[:66] / layout.scales[:66]
    bad = np.flatnonzero(np.abs(y) > max_sigmas)
    if not bad.size:
        return
    worst = bad[np.argsort(-np.abs(y[bad]))][:4]
    detail = "; ".join(f"{names[j]} changed by {x[j] * 1e3:+.2f} mm" if units[j] == "m" else
                       f"{names[j]} changed by {math.degrees(x[j]):+.2f} deg" for j in worst)
    raise CalibrationError(
        f"the fit moves {bad.size} geometric parameter(s) beyond {max_sigmas:g} times a build's errors "
        f"({layout.scale_kinds['length'] * 1e3:.2f} mm, {math.degrees(layout.scale_kinds['axis']):.2f} deg on the "
        f"axes, {math.degrees(layout.scale_kinds['phase']):.2f} deg on the crank phases): {detail}; check that "
        f"measure() reports this robot's marker (id {marker.marker_id}) in the camera frame, and that the nominal "
        "design is this robot's (or pass larger scales for a rougher build)")


@dataclass(frozen=True, eq=False)
class _Fit:
    layout: ParameterLayout
    W: np.ndarray
    x_before: np.ndarray
    x: np.ndarray
    basis: np.ndarray
    k_keep: int
    R: np.ndarray
    p: np.ndarray
    nfev: int
    rows: np.ndarray
    z: np.ndarray
    scale: float
    converged: bool
    prior: np.ndarray


def _fit_rows(design, theta, R_meas, t_meas, frames, noise, R0, p0, rows, camera, *, loss, f_scale, threshold,
              max_nfev, scales, max_passes, priors, encoder_scale=None, previous: _Fit | None = None) -> _Fit:
    """Steps 1-4 of :func:`identify` on the poses ``rows``: the camera's first estimate, the whitening, the
    "before" fit, the kept directions (SVD there), the robust fit with the loss's scale coming down to
    ``f_scale``.  The whitening and the platform poses are for every pose (the rejected ones too).
    ``previous``: a fit of the same rows to go on from (its budget ran out)."""
    if previous is not None and np.array_equal(previous.rows, rows):
        layout, W, x_before, basis, k_keep = previous.layout, previous.W, previous.x_before, previous.basis, \
            previous.k_keep
        prob = _Problem(layout, theta, R_meas, t_meas, W, previous.R, previous.p, x_before, basis, rows,
                        previous.prior)
        return _robust_passes(prob, layout, W, x_before, basis, k_keep, rows, previous.z, previous.scale, 0,
                              loss=loss, f_scale=f_scale, max_nfev=max_nfev, max_passes=max_passes)
    # 1. first camera estimate: T_B_C = T_B_P T_P_M T_C_M^-1 at every pose, robust mean
    if camera is None:
        T_P_M = design.marker.pose
        camera = _robust_mean_pose([pin.SE3(R0[k], p0[k]) * T_P_M * pin.SE3(R_meas[k], t_meas[k]).inverse()
                                    for k in rows])
    layout = ParameterLayout(design, camera, scales=scales)
    prior = _prior_rows(priors)
    x0 = np.zeros(N_PARAMETERS)
    pr0 = predict(layout, x0, theta, R0, p0, jacobian=True)
    if not pr0.ok.all():
        k = int(np.flatnonzero(~pr0.ok)[0])
        raise CalibrationError(f"the nominal design has no platform pose near the guess of pose {k}")
    R0, p0 = pr0.R, pr0.p
    W = noise.whitening(pr0.dM_dtheta, frames, encoder_scale)
    # 2. before: nominal geometry, camera and marker fitted
    before = _Problem(layout, theta, R_meas, t_meas, W, R0, p0, x0, np.eye(N_PARAMETERS)[:, 66:78], rows, prior)
    scale = _robust_scale(before.data_residuals(np.zeros(12)))
    sol_b = _solve(before, 12, loss, f_scale * min(max(1.0, scale), 1e12), max_nfev, tol=1e-8)
    nfev = int(sol_b.nfev)
    x_before = before.x_of(sol_b.x)
    Rb, pb = before.R.copy(), before.p.copy()
    # 3. identifiability at the "before" solution, gauge-reduced: the kept directions, per unit of noise
    basis_g = layout.gauge_free_basis()
    Jw, _, _ = _whitened_jacobian(layout, x_before, theta[rows], R_meas[rows], t_meas[rows], W[rows], Rb[rows],
                                  pb[rows])
    sv0, Vt0 = _svd((np.vstack([Jw, prior]) * layout.scales) @ basis_g)
    if not sv0[0] > 0:
        raise CalibrationError("the measurements carry no information on the parameters (zero Jacobian)")
    keep = sv0 >= max(threshold, 1e-9 * sv0[0])
    basis = basis_g @ Vt0[keep].T / sv0[keep]
    k_keep = int(keep.sum())
    # 4. the robust fit; the loss's scale follows the residuals down to f_scale (whitened units): far from the
    # solution nearly quadratic (Gauss-Newton steps), near it the outliers weigh linearly
    scale = _robust_scale(before.data_residuals(sol_b.x))
    prob = _Problem(layout, theta, R_meas, t_meas, W, Rb, pb, x_before, basis, rows, prior)
    fit = _robust_passes(prob, layout, W, x_before, basis, k_keep, rows, np.zeros(k_keep), scale, nfev, loss=loss,
                         f_scale=f_scale, max_nfev=max_nfev, max_passes=max_passes)
    # 3 again, at the solution: the Jacobian of the robot as built differs from the nominal one's by its build
    # errors, enough to move a direction near the threshold across it; the kept directions are chosen again
    # there and the fit goes on from where it is (the dropped ones stay at their "before" values)
    try:
        Jw1, _, _ = _whitened_jacobian(layout, fit.x, theta[rows], R_meas[rows], t_meas[rows], W[rows],
                                       fit.R[rows], fit.p[rows])
    except CalibrationError:              # a fit gone where the model fails (data no geometry explains): the
        return fit                        # checks after the fit refuse it, naming the residuals
    sv1, Vt1 = _svd((np.vstack([Jw1, prior]) * layout.scales) @ basis_g)
    keep1 = sv1 >= max(threshold, 1e-9 * sv1[0])
    k1 = int(keep1.sum())
    P0 = Vt0[keep].T @ Vt0[keep]
    P1 = Vt1[keep1].T @ Vt1[keep1]
    if k1 == k_keep and np.abs(P1 - P0).max() < 1e-9:
        return fit
    basis1 = basis_g @ Vt1[keep1].T / sv1[keep1]
    SB1 = layout.scales[:, None] * basis1
    z1 = np.linalg.lstsq(SB1, fit.x - x_before, rcond=None)[0]
    prob1 = _Problem(layout, theta, R_meas, t_meas, W, fit.R, fit.p, x_before, basis1, rows, prior)
    try:
        return _robust_passes(prob1, layout, W, x_before, basis1, k1, rows, z1, fit.scale, fit.nfev, loss=loss,
                              f_scale=f_scale, max_nfev=max_nfev, max_passes=max_passes)
    except CalibrationError:
        return fit


def _robust_passes(prob, layout, W, x_before, basis, k_keep, rows, z, scale, nfev, *, loss, f_scale, max_nfev,
                   max_passes) -> _Fit:
    """Step 4's passes: least squares with the loss's scale at ``f_scale`` times the residuals' robust scale
    (at least 1), until that scale no longer comes down; ``converged`` when the last solve met its tolerances
    within ``max_nfev``."""
    converged = False
    for _ in range(max_passes):
        fs = f_scale * min(max(1.0, scale), 1e12)
        sol = _solve(prob, k_keep, loss, fs, max_nfev, z0=z)
        nfev += int(sol.nfev)
        z = sol.x
        converged = sol.status > 0
        scale = _robust_scale(prob.data_residuals(z))
        if fs <= 1.05 * f_scale * max(1.0, scale):
            break
    else:
        converged = False
    return _Fit(layout, W, x_before, prob.x_of(z), basis, k_keep, prob.R.copy(), prob.p.copy(), nfev, rows, z, scale,
                converged, prob.prior)


# ---------------------------------------------------------------------------------------------- identify
def identify(design: Design, theta, measured, *, frames=1, camera=None, guesses=None,
             noise: NoiseModel | None = None, threshold: float = DEFAULT_THRESHOLD, loss: str = "soft_l1",
             f_scale: float = 3.0, min_poses: int = 20, max_outlier_fraction: float = 0.25,
             max_normalised_rms: float = 3.0, max_sigmas: float = MAX_SIGMAS, max_nfev: int = 100,
             scales: dict | None = None, max_passes: int = 4, camera_prior=None,
             marker_prior=None, encoder_scale=None) -> Identification:
    """Identify the geometry, the camera and the marker from ``measured`` marker poses (N pin.SE3 or 4x4,
    camera frame, m) at the homed robot's motor angles ``theta`` (N, 6), rad (module docstring).

    ``frames``: images averaged per pose (N,) or one number (the noise scales as 1/sqrt); ``encoder_scale``
    (N, 6) or None: each reading's quantisation variance in units of q^2/12
    (:meth:`~urs6_pin.calibration.noise.NoiseModel.covariance`); ``camera``: a first
    T_B_C (default: from the data); ``guesses``: platform poses near the truth (e.g. the commanded ones;
    default the nominal DKP); ``noise``: the assumed :class:`NoiseModel` (default 0.4 mm and 0.35 deg per
    image, the design's encoder counts); ``threshold``: see step 3; ``loss``, ``f_scale``: as in
    ``least_squares`` (whitened units); ``min_poses``, ``max_outlier_fraction``, ``max_normalised_rms``,
    ``max_sigmas`` (default :data:`MAX_SIGMAS`): the refusals
    of step 6; ``scales``: overrides of the parameters' scales.

    Pose priors, for what the camera cannot tell from the platform's motion (the base frame is seen only
    through the legs, and the platform frame through six ball centres 23 mm from P): ``camera_prior``
    ``(T_B_C, sigma_position, sigma_rotation)``, the camera in the base frame known independently (e.g. from
    a marker fixed to the base, machined at a known place), m and rad; ``marker_prior`` ``(sigma_position,
    sigma_rotation)``, the marker known to sit at the design's ``marker.pose`` to within these.  Each adds six
    residuals ``(its block of x) / sigma``.

    Raises :class:`CalibrationError` naming what is wrong, :class:`InvalidInput` for malformed arguments."""
    t_start = time.perf_counter()
    if not isinstance(design, Design):
        raise InvalidInput(f"design must be a urs6_pin Design, got {type(design).__name__}")
    theta = np.asarray(theta, dtype=float)
    if theta.ndim != 2 or theta.shape[1] != 6 or not np.isfinite(theta).all():
        raise InvalidInput(f"theta must be finite motor angles (N, 6), got shape {theta.shape}")
    meas = [as_pose(m, f"measured[{k}]") for k, m in enumerate(measured)]
    n = len(meas)
    if n != len(theta):
        raise InvalidInput(f"{n} measured poses for {len(theta)} rows of theta")
    if n < min_poses:
        raise CalibrationError(f"{n} measured poses, at least {min_poses} are needed to identify the "
                               f"{N_PARAMETERS - 12} gauge-free parameters with a check of the fit (each pose "
                               "gives 6 equations): measure more poses (the marker must be seen at each)")
    frames = np.broadcast_to(np.asarray(frames, dtype=float), (n,)).copy()
    noise = NoiseModel(counts_per_turn=design.motor.encoder_counts) if noise is None else noise
    R_meas = np.array([m.rotation for m in meas])
    t_meas = np.array([m.translation for m in meas])
    R0, p0 = _platform_guesses(design, theta, guesses)

    priors = {}
    if camera_prior is not None:
        camera, sp, sr = _pose_prior(camera_prior, "camera_prior", with_pose=True)
        priors["camera"] = (sp, sr)
    if marker_prior is not None:
        priors["marker"] = _pose_prior(marker_prior, "marker_prior", with_pose=False)
    if camera is not None:
        camera = as_pose(camera, "camera")
    if encoder_scale is not None:
        encoder_scale = np.broadcast_to(np.asarray(encoder_scale, dtype=float), (n, 6)).copy()
        if not (np.isfinite(encoder_scale).all() and (encoder_scale >= 0).all()):
            raise InvalidInput("encoder_scale must be finite and >= 0, one row of six a pose")
    fit_kw = dict(loss=loss, f_scale=f_scale, threshold=threshold, max_nfev=max_nfev, scales=scales,
                  max_passes=max_passes, priors=priors, encoder_scale=encoder_scale)

    # the whole fit on the inliers (rows), again from the start each time they change, so that the result is
    # that of the inliers alone, whatever was rejected on the way
    # the first round on a small budget: enough to see the gross outliers, which slow a robust fit down
    inliers = np.ones(n, dtype=bool)
    iterations = 0
    fit = None
    for round_ in range(6):
        rows = np.flatnonzero(inliers)
        kw = dict(fit_kw, max_nfev=min(max_nfev, 30), max_passes=2) if round_ == 0 else fit_kw
        fit = _fit_rows(design, theta, R_meas, t_meas, frames, noise, R0, p0, rows, camera, previous=fit, **kw)
        iterations += fit.nfev
        # residuals of every pose (the rejected ones included) at this solution
        pr = predict(fit.layout, fit.x, theta, fit.R, fit.p)
        e_all = pose_errors(pr, R_meas, t_meas)
        W_all = fit.W
        norms = np.linalg.norm(np.einsum("nij,nj->ni", W_all, e_all), axis=1)
        good = pr.ok & inliers
        scale = math.sqrt(np.median(norms[good] ** 2) / _MEDIAN_CHI2_6) if good.any() else math.inf
        new_inliers = pr.ok & (norms <= OUTLIER_CHI * max(1.0, scale))
        if np.array_equal(new_inliers, inliers) and round_ > 0:
            break
        inliers = new_inliers
        if inliers.sum() < min_poses or (~inliers).sum() > max_outlier_fraction * n:
            break
    layout, x_hat, x_before, basis, k_keep, W = fit.layout, fit.x, fit.x_before, fit.basis, fit.k_keep, fit.W
    Rc, pc = np.where(pr.ok[:, None, None], pr.R, fit.R), np.where(pr.ok[:, None], pr.p, fit.p)
    basis_g = layout.gauge_free_basis()
    n_in = int(inliers.sum())
    n_out = n - n_in
    if n_out > max_outlier_fraction * n or n_in < min_poses:
        raise CalibrationError(
            f"{n_out} of {n} poses disagree with the model by more than {OUTLIER_CHI:.1f} times the noise "
            f"({_fmt_stats(e_all[~inliers])} at those poses): the measurements do not follow the platform as "
            "a marker fixed to it would (a wrong marker id, a marker that is not on the platform, stale "
            "images, or a camera that moved during the run); "
            + (f"{n_in} usable poses are left, {min_poses} are needed" if n_in < min_poses else
               f"at most {max_outlier_fraction:.0%} of the poses may be rejected"))
    before_pr = predict(layout, x_before, theta, Rc, pc)
    e_before = pose_errors(before_pr, R_meas, t_meas) if before_pr.ok.all() else np.full((n, 6), np.nan)

    # 6. the fit must explain the inliers to the assumed noise
    rows = np.flatnonzero(inliers)
    Jw_hat, e_hat, pr_hat = _whitened_jacobian(layout, x_hat, theta[rows], R_meas[rows], t_meas[rows],
                                              W[rows], Rc[rows], pc[rows])
    r_hat = np.einsum("nij,nj->ni", W[rows], e_hat)
    dof = max(1, r_hat.size - k_keep)
    variance_factor = float((r_hat ** 2).sum() / dof)
    rms_norm = math.sqrt(variance_factor)
    if rms_norm > max_normalised_rms:
        raise CalibrationError(
            f"the calibrated model leaves residuals of {rms_norm:.1f} times the assumed noise (whitened RMS; "
            f"{_fmt_stats(e_hat)}; assumed per image {noise.sigma_position * 1e3:.2f} mm and "
            f"{math.degrees(noise.sigma_rotation):.2f} deg, averaged over the frames, plus the encoders' "
            "quantisation): the measurements are not those of a marker fixed to this robot's platform (a wrong "
            "marker or frame, a camera that moved), or they are noisier than assumed (pass a NoiseModel with "
            "larger sigmas)")
    _check_changes(layout, x_hat, max_sigmas)

    # 7. statistics at the solution
    Jz_hat = (np.vstack([Jw_hat, fit.prior]) * layout.scales) @ basis_g
    sv, Vt = _svd(Jz_hat)
    Jk = (np.vstack([Jw_hat, fit.prior]) * layout.scales) @ basis
    cov_z = np.linalg.inv(Jk.T @ Jk) * max(1.0, variance_factor)
    SB = layout.scales[:, None] * basis
    cov = SB @ cov_z @ SB.T
    # the dropped directions: the complement of the kept ones (chosen at the "before" solution, step 3) in the
    # gauge-free coordinates, ordered by their singular values at the solution, so that kept + dropped = 66
    K, _ = np.linalg.qr(basis_g.T @ basis)                  # (66, k) orthonormal, the span of the kept directions
    Dc = np.linalg.svd(K, full_matrices=True)[0][:, k_keep:].T       # (66 - k, 66) the complement, orthonormal
    if len(Dc):
        sd, Vd = _svd(Jz_hat @ Dc.T)
        Vt_d = Vd @ Dc
    else:
        sd, Vt_d = np.zeros(0), np.zeros((0, basis_g.shape[1]))
    kept_sv = np.linalg.svd(Jz_hat @ K, compute_uv=False)
    dropped = _directions(layout, basis_g, Vt_d, sd, range(len(sd)), smax=float(sv[0]))
    dropped_basis = layout.scales[:, None] * (basis_g @ Vt_d.T)
    e_after = pose_errors(predict(layout, x_hat, theta, Rc, pc), R_meas, t_meas)
    nb = np.linalg.norm(np.einsum("nij,nj->ni", W, e_before), axis=1)
    na = np.linalg.norm(np.einsum("nij,nj->ni", W, e_after), axis=1)
    return Identification(
        layout=layout, x=x_hat, x_before=x_before, std=np.sqrt(np.maximum(np.diag(cov), 0.0)), covariance=cov,
        inliers=inliers, errors_before=e_before, errors_after=e_after, normalised_before=nb, normalised_after=na,
        singular_values=sv, threshold=float(threshold), n_kept=k_keep, dropped=dropped,
        condition_number=float(kept_sv[0] / kept_sv[-1]), variance_factor=variance_factor, R=Rc, p=pc,
        iterations=iterations, seconds=time.perf_counter() - t_start, noise=noise, dropped_basis=dropped_basis)


def _fmt_stats(e: np.ndarray) -> str:
    pr, pm, rr, rm = _stats(e)
    return (f"position RMS {pr * 1e3:.3f} mm, max {pm * 1e3:.3f} mm; rotation RMS {math.degrees(rr):.3f} deg, "
            f"max {math.degrees(rm):.3f} deg")


def residual_stats(e: np.ndarray) -> dict:
    """``{"position_rms", "position_max"}`` (m) and ``{"rotation_rms", "rotation_max"}`` (rad) of errors
    (N, 6), norms per pose."""
    pr, pm, rr, rm = _stats(np.asarray(e, dtype=float).reshape(-1, 6))
    return {"position_rms": pr, "position_max": pm, "rotation_rms": rr, "rotation_max": rm}


def kabsch_residual(points, targets) -> float:
    """Largest distance (m) left by the Kabsch fit of ``points`` onto ``targets`` (a check of a gauge)."""
    R, t = kabsch(points, targets)
    return float(np.linalg.norm(np.asarray(points) @ R.T + t - np.asarray(targets), axis=1).max())
