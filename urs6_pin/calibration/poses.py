"""Calibration poses chosen for identifiability: candidates the robot reaches and the camera sees, and the
greedy D-optimal selection among them.

Candidates (:func:`candidate_poses`): platform poses with P uniform in the ball of ``radius`` around the
design's home (0.05 m: the 10 cm sphere of the verified workspace), the orientation at tilt up to
``max_tilt`` (any azimuth) and torsion up to ``max_torsion`` from home (tilt-and-torsion angles,
:mod:`urs6_pin.conventions`), drawn from a seeded generator (the same seed, the same poses).  Kept where the
*nominal* model says, with margins for a robot as built (the build errors move the limits by a few tenths of a
degree): every leg reaches (normalised discriminant >= ``reach_margin``), the motor angles, elbow angles and
ball-joint cones are ``angle_margin`` inside their limits, the capsule clearance of every checked pair of parts
(:func:`urs6_pin.collision.clearance.smallest_clearance`, a lower bound of the coal distance) is at least
``clearance_margin``, and the camera at ``camera`` (T_B_C, the first estimate from one image) sees the marker:
its face within ``max_facing`` of the direction to the camera and its centre within ``max_view`` of the optical
axis.

Selection (:func:`select_poses`): the information matrix of the scaled, gauge-reduced identification
Jacobian (:mod:`urs6_pin.calibration.parameters`, whitened by :class:`~urs6_pin.calibration.noise.NoiseModel`)
starts at the identity (the build tolerance as a prior: one unit of each scaled parameter) and grows by one
pose at a time, the pose that increases ``log det`` the most (``log det(I + J_k A^-1 J_k^T)``, the matrix
determinant lemma on the pose's 6 rows).  The held-out poses are then spread over what is left (farthest
point in the poses' scaled 6D distance), and all are visited in a nearest-neighbour order in joint space
from home.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from urs6_pin.calibration.noise import NoiseModel
from urs6_pin.calibration.parameters import ParameterLayout
from urs6_pin.calibration.prediction import predict
from urs6_pin.collision.clearance import smallest_clearance
from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import as_pose, read_only_copy
from urs6_pin.model.design import Design
from urs6_pin.model.kinematics import inverse_kinematics_batch
from urs6_pin.model.legs import elbow_points, ikp_coefficients, stretch_margin
from urs6_pin.rotations import tilt_torsion_to_rotation

__all__ = ["Candidates", "CalibrationPoses", "candidate_poses", "select_poses", "visiting_order",
           "information_gain"]


@dataclass(frozen=True, eq=False)
class Candidates:
    """Feasible candidate poses: rotations ``R`` (M, 3, 3), positions ``p`` (M, 3) (platform in the base
    frame), nominal motor angles ``theta`` (M, 6) rad (read-only arrays); ``drawn`` how many were drawn,
    ``rejected`` a dict reason -> count."""
    R: np.ndarray
    p: np.ndarray
    theta: np.ndarray
    drawn: int
    rejected: dict

    def __post_init__(self):
        for name in ("R", "p", "theta"):
            object.__setattr__(self, name, read_only_copy(getattr(self, name)))
        object.__setattr__(self, "rejected", dict(self.rejected))

    def __len__(self) -> int:
        return len(self.p)

    def pose(self, k: int) -> pin.SE3:
        return pin.SE3(self.R[k].copy(), self.p[k].copy())


class CalibrationPoses:
    """The chosen poses.  ``poses`` / ``theta`` (N, 6): the identification poses (platform in the base frame,
    each read a tuple of new ``pin.SE3``) and their nominal motor angles (rad, read-only); ``holdout`` /
    ``holdout_theta``: the validation poses; ``order``: the visiting order, a tuple of ``("fit", i)`` and
    ``("holdout", j)``; ``log_det`` and ``sigma_min``: the observability of the identification set (the
    information matrix with the unit prior, and the smallest singular value of the scaled, gauge-reduced,
    whitened Jacobian without it; NaN for poses given by hand); ``candidates``: how many feasible candidates
    there were."""

    def __init__(self, poses, theta, holdout, holdout_theta, order, log_det: float, sigma_min: float,
                 candidates: int):
        fit = [as_pose(q, "poses") for q in poses]
        hold = [as_pose(q, "holdout") for q in holdout]
        self._R = read_only_copy(np.array([q.rotation for q in fit]).reshape(-1, 3, 3))
        self._p = read_only_copy(np.array([q.translation for q in fit]).reshape(-1, 3))
        self._hR = read_only_copy(np.array([q.rotation for q in hold]).reshape(-1, 3, 3))
        self._hp = read_only_copy(np.array([q.translation for q in hold]).reshape(-1, 3))
        self.theta = read_only_copy(np.asarray(theta, dtype=float).reshape(-1, 6))
        self.holdout_theta = read_only_copy(np.asarray(holdout_theta, dtype=float).reshape(-1, 6))
        if len(self.theta) != len(fit) or len(self.holdout_theta) != len(hold):
            raise InvalidInput("CalibrationPoses: one row of motor angles per pose")
        self.order = tuple((str(k), int(i)) for k, i in order)
        self.log_det, self.sigma_min, self.candidates = float(log_det), float(sigma_min), int(candidates)

    def __setattr__(self, name, value):
        if name in self.__dict__:
            raise AttributeError(f"CalibrationPoses.{name} is read-only")
        object.__setattr__(self, name, value)

    @property
    def poses(self) -> tuple:
        return tuple(pin.SE3(R.copy(), p.copy()) for R, p in zip(self._R, self._p))

    @property
    def holdout(self) -> tuple:
        return tuple(pin.SE3(R.copy(), p.copy()) for R, p in zip(self._hR, self._hp))

    def visits(self):
        """``(kind, index, pose, theta)`` in the visiting order (poses as new ``pin.SE3``, theta copies)."""
        for kind, i in self.order:
            if kind == "fit":
                yield kind, i, pin.SE3(self._R[i].copy(), self._p[i].copy()), self.theta[i].copy()
            else:
                yield kind, i, pin.SE3(self._hR[i].copy(), self._hp[i].copy()), self.holdout_theta[i].copy()


def _facing_and_view(camera: pin.SE3, R: np.ndarray, p: np.ndarray, marker: pin.SE3):
    """Facing angle (marker face vs the direction to the camera) and view angle (off the optical axis), rad."""
    RM = R @ marker.rotation                                     # (M, 3, 3) marker axes, base frame
    tM = p + R @ marker.translation
    to_cam = camera.translation - tM
    dist = np.linalg.norm(to_cam, axis=1)
    facing = np.arccos(np.clip((RM[:, :, 2] * to_cam).sum(1) / dist, -1, 1))
    view = np.arccos(np.clip(-(to_cam @ camera.rotation[:, 2]) / dist, -1, 1))
    return facing, view


def candidate_poses(design: Design, camera, *, n: int = 800, radius: float = 0.05,
                    max_tilt: float = math.radians(20), max_torsion: float = math.radians(20),
                    max_facing: float = math.radians(40), max_view: float = math.radians(15),
                    reach_margin: float = 0.05, angle_margin: float = math.radians(5),
                    clearance_margin: float = 0.002, seed: int = 0, marker=None) -> Candidates:
    """Draw ``n`` poses and keep the feasible ones (module docstring; angles rad, lengths m).  ``camera``:
    T_B_C; ``marker``: T_P_M (default the design's).  The first candidate is home itself."""
    if not (isinstance(n, (int, np.integer)) and n >= 1):
        raise InvalidInput(f"n must be a positive integer, got {n!r}")
    cam = as_pose(camera, "camera")
    mk = as_pose(design.marker.pose if marker is None else marker, "marker")
    rng = np.random.default_rng(seed)
    u = rng.normal(size=(n, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    pos = u * (radius * rng.uniform(0, 1, n) ** (1 / 3))[:, None]
    tilt = max_tilt * np.sqrt(rng.uniform(0, 1, n))              # uniform over the tilt disc
    az = rng.uniform(-math.pi, math.pi, n)
    tor = rng.uniform(-max_torsion, max_torsion, n)
    pos[0], tilt[0], tor[0] = 0.0, 0.0, 0.0
    Rrel = tilt_torsion_to_rotation(az, tilt, tor)
    home = design.home
    R = home.rotation @ Rrel
    p = home.translation + pos
    rejected = {}
    theta, ok = inverse_kinematics_batch(design, R, p, return_mask=True)
    rejected["out of reach"] = int((~ok).sum())
    c = np.einsum("nij,lj->nli", R, design.c_platform) + p[:, None, :]
    K, L, M = ikp_coefficients(design.legs, c)
    margin = stretch_margin(L * L + M * M - K * K, design.legs).min(1)
    keep = ok & (margin >= reach_margin)
    rejected["reach margin"] = int((ok & ~keep).sum())
    lim = design.limits
    th_ok = ((theta >= lim.theta[:, 0] + angle_margin) & (theta <= lim.theta[:, 1] - angle_margin)).all(1)
    rejected["motor range"] = int((keep & ~th_ok).sum())
    keep &= th_ok
    b = elbow_points(design.legs, theta)
    ba, cb = design.a - b, c - b                                  # interior angle at B between B->A and B->C
    elbow = np.arccos(np.clip((ba * cb).sum(-1) / (np.linalg.norm(ba, axis=-1) * np.linalg.norm(cb, axis=-1)),
                              -1, 1))
    el_ok = ((elbow >= lim.elbow[0] + angle_margin) & (elbow <= lim.elbow[1] - angle_margin)).all(1)
    rejected["elbow"] = int((keep & ~el_ok).sum())
    keep &= el_ok
    axes = np.einsum("nij,lj->nli", R, design.ball_axis)
    cone = np.arccos(np.clip((axes * (b - c)).sum(-1) / np.linalg.norm(b - c, axis=-1), -1, 1))
    cone_ok = (cone <= lim.ball_cone - angle_margin).all(1)
    rejected["ball-joint cone"] = int((keep & ~cone_ok).sum())
    keep &= cone_ok
    facing, view = _facing_and_view(cam, R, p, mk)
    seen = (facing <= max_facing) & (view <= max_view)
    rejected["not seen by the camera"] = int((keep & ~seen).sum())
    keep &= seen
    idx = np.flatnonzero(keep)
    if idx.size:
        clear = smallest_clearance(design, b[idx], c[idx], p[idx], R[idx])
        free = clear >= clearance_margin
        rejected["clearance"] = int((~free).sum())
        idx = idx[free]
    return Candidates(R[idx], p[idx], theta[idx], n, rejected)


def information_gain(A_inv: np.ndarray, blocks: np.ndarray) -> np.ndarray:
    """``log det(I + J_k A^-1 J_k^T)`` (M,) for the candidates' blocks ``J_k`` (M, 6, n) and ``A^-1`` (n, n)."""
    G = (blocks @ A_inv) @ np.swapaxes(blocks, 1, 2) + np.eye(blocks.shape[1])
    sign, logdet = np.linalg.slogdet(G)
    return np.where(sign > 0, logdet, -np.inf)


def _pose_vectors(R, p, length: float = 0.05):
    """6D points (position, rotation vector x ``length``) for distances between poses, m."""
    return np.hstack([p, np.array([pin.log3(r) for r in R]) * length])


def visiting_order(theta_list: np.ndarray, start=None) -> list[int]:
    """Nearest-neighbour tour (indices) through the motor-angle rows ``theta_list`` (N, 6) from ``start``
    (default 0 = home), by the largest joint move (what a joint-space move's duration follows)."""
    th = np.asarray(theta_list, dtype=float)
    cur = np.zeros(th.shape[1]) if start is None else np.asarray(start, dtype=float)
    left = list(range(len(th)))
    order = []
    while left:
        d = np.abs(th[left] - cur).max(1)
        k = left.pop(int(np.argmin(d)))
        order.append(k)
        cur = th[k]
    return order


def select_poses(design: Design, camera, *, n_poses: int = 40, n_holdout: int = 10,
                 candidates: Candidates | None = None, noise: NoiseModel | None = None, frames: int = 5,
                 layout: ParameterLayout | None = None, **candidate_kw) -> CalibrationPoses:
    """Choose ``n_poses`` identification poses and ``n_holdout`` validation poses (module docstring).
    ``camera``: T_B_C (first estimate); ``candidates`` (default :func:`candidate_poses` with
    ``candidate_kw``); ``noise``: the assumed :class:`NoiseModel` (default: the design's encoders);
    ``frames`` averaged per pose.  Raises InvalidInput when fewer feasible candidates than poses asked for
    are left (naming the rejection reasons)."""
    if not (isinstance(n_poses, (int, np.integer)) and n_poses >= 1):
        raise InvalidInput(f"n_poses must be a positive integer, got {n_poses!r}")
    if not (isinstance(n_holdout, (int, np.integer)) and n_holdout >= 0):
        raise InvalidInput(f"n_holdout must be a non-negative integer, got {n_holdout!r}")
    cam = as_pose(camera, "camera")
    cand = candidate_poses(design, cam, **candidate_kw) if candidates is None else candidates
    if len(cand) < n_poses + n_holdout:
        raise InvalidInput(f"only {len(cand)} of {cand.drawn} candidate poses are feasible and seen by the camera "
                           f"(rejected: {cand.rejected}); {n_poses} + {n_holdout} are asked for: draw more "
                           "candidates, or check the camera pose (the marker must face it)")
    noise = NoiseModel(counts_per_turn=design.motor.encoder_counts) if noise is None else noise
    layout = ParameterLayout(design, cam) if layout is None else layout
    pred = predict(layout, np.zeros(layout.scales.size), cand.theta, cand.R, cand.p, jacobian=True)
    W = noise.whitening(pred.dM_dtheta, frames)
    basis = layout.gauge_free_basis()
    blocks = W @ (pred.dM * layout.scales) @ basis                  # (M, 6, 66)
    n = blocks.shape[2]
    A = np.eye(n)
    A_inv = np.eye(n)
    chosen: list[int] = []
    free = np.ones(len(cand), dtype=bool)
    for _ in range(n_poses):
        gain = information_gain(A_inv, blocks)
        gain[~free] = -np.inf
        k = int(np.argmax(gain))
        chosen.append(k)
        free[k] = False
        Jk = blocks[k]
        A += Jk.T @ Jk
        X = A_inv @ Jk.T                                            # Woodbury: (A + J^T J)^-1, 6 x 6 solve
        A_inv = A_inv - X @ np.linalg.solve(np.eye(len(Jk)) + Jk @ X, X.T)
    log_det = float(np.linalg.slogdet(A)[1])
    sigma_min = float(np.linalg.svd(blocks[chosen].reshape(-1, n), compute_uv=False)[-1])
    # held-out: farthest-point spread over what is left, starting farthest from the chosen ones
    vec = _pose_vectors(cand.R, cand.p)
    hold: list[int] = []
    if n_holdout:
        dist = np.full(len(cand), np.inf)
        for k in chosen:
            dist = np.minimum(dist, np.linalg.norm(vec - vec[k], axis=1))
        for _ in range(n_holdout):
            dd = np.where(free, dist, -np.inf)
            k = int(np.argmax(dd))
            hold.append(k)
            free[k] = False
            dist = np.minimum(dist, np.linalg.norm(vec - vec[k], axis=1))
    allk = chosen + hold
    tour = visiting_order(cand.theta[allk])
    order = tuple(("fit", t) if t < len(chosen) else ("holdout", t - len(chosen)) for t in tour)
    return CalibrationPoses(tuple(cand.pose(k) for k in chosen), cand.theta[chosen].copy(),
                            tuple(cand.pose(k) for k in hold), cand.theta[hold].copy(), order, log_det, sigma_min,
                            len(cand))
