"""Marker detection and pose: one ArUco marker found in grey images, its corners refined on its edges, its
pose in the camera frame with the flip ambiguity resolved while tracking: :class:`MarkerDetector` (with
:class:`DetectorStats` and :class:`MarkerObservation`), the corner refinements it offers
(:data:`REFINEMENTS`), and :func:`marker_bits`, the printed marker's cells.

    from urs6_pin.vision import Camera, MarkerDetector
    det = MarkerDetector(Camera.default_webcam(), marker_id=0, marker_length=0.04,
                         dictionary=cv2.aruco.DICT_4X4_50)
    T = det.estimate(gray)                          # pin.SE3 of the marker in the camera frame, or None

Marker frame (OpenCV's: SOLVEPNP_IPPE_SQUARE's object points (-L/2, L/2, 0), (L/2, L/2, 0), (L/2, -L/2, 0),
(-L/2, -L/2, 0) are the printed top-left, top-right, bottom-right and bottom-left corners): origin at the
marker centre, x right and y up in the printed marker, z out of its face towards the viewer.  The camera frame
and pixels are :mod:`urs6_pin.vision.camera`'s; poses ``pin.SE3`` (4x4 accepted), m.

Decisions (figures in benchmarks/RESULTS.md, "Vision")
    Detection: ``cv2.aruco.ArucoDetector`` without corner refinement, on the whole image for a first
    detection (~5 ms), on a window of 2x the marker's size around the previous corners while tracking
    (~0.5 ms), falling back to the whole image.
    Corners ("edges", the default): OpenCV's refinements are not good enough at this size.  Measured here
    on rendered images: SUBPIX pulls corners ~0.24 px inwards (3.3 mm of depth), CONTOUR more, AprilTag is
    accurate once its half-pixel offset is removed (it puts pixel centres at (0.5, 0.5); "apriltag_fixed")
    but costs ~40 ms on the whole frame.  Instead the homography plane -> undistorted image is fitted to
    sub-pixel edge points: five points per cell side on every edge between cells of different colour (the
    outer border and, with ``inner_points``, the inner cell edges: 230 points for DICT_4X4_50 id 0, 120 on
    the border), each located where the grey profile across the edge crosses half way between its dark and
    bright ends (exact for any symmetric blur and independent of lighting), then points of low contrast or
    far from the fit dropped and the fit repeated once.  Corners land within ~0.01 px of the truth (0.06 px
    worst) in < 1 ms.  The other refinements stay selectable (``refinement``) for comparison; with them
    ``inner_points`` adds the inner X-junctions refined by ``cv2.cornerSubPix`` (unbiased on saddles; only 3
    in marker 0).
    Pose: ``cv2.solvePnPGeneric(SOLVEPNP_IPPE_SQUARE)`` on the four corners gives the two solutions of the
    flip ambiguity; each is refined with ``cv2.solvePnPRefineLM`` on all grid points of the fitted
    homography.  Both usually converge to one pose (the flip is then resolved by the data); when they stay
    apart, the one nearest in rotation to the previous estimate (or ``prior``, e.g. from the robot's
    kinematics) is kept while tracking, unless the other explains the edges ``flip_ratio`` (3) times better,
    and the one of lower reprojection error at a first detection.  Reprojection error: RMS distance (px) of
    the edge points to the edges projected with the pose (~0.04 px at noise 3); above
    ``max_reprojection_px`` (0.3) the pose is refused: a plate bent by 2 x 12 deg gives 0.38 px.  Four
    corners alone cannot see such a bend (0.12 px).
    Works on real images as long as the marker keeps a white quiet zone of >= 3 px around its black border
    (the plate margin) and a cell spans >= 3 px; nothing depends on the renderer.
    Precision limit: near-square views (facing angle < 5 deg) determine the out-of-plane rotation weakly
    (the perspective difference between the marker's sides is ~4 px/rad here): rotation errors there are
    several times the median, noise-limited.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
import pinocchio as pin

from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import as_pose
from urs6_pin.vision.camera import Camera

__all__ = ["REFINEMENTS", "DetectorStats", "MarkerDetector", "MarkerObservation", "marker_bits"]


def marker_bits(dictionary: int, marker_id: int) -> np.ndarray:
    """Cell colours (n + 2, n + 2) of an ArUco marker with its one-cell black border, row 0 at the top of the
    printed marker: 1 white, 0 black.  ``dictionary`` is a cv2.aruco.DICT_* constant."""
    d = cv2.aruco.getPredefinedDictionary(dictionary)
    n = d.markerSize
    if not 0 <= marker_id < len(d.bytesList):
        raise InvalidInput(f"marker id {marker_id} is not in the dictionary (ids 0..{len(d.bytesList) - 1})")
    return (cv2.aruco.generateImageMarker(d, int(marker_id), n + 2, borderBits=1) > 127).astype(np.uint8)



REFINEMENTS = ("edges", "none", "subpix", "contour", "apriltag", "apriltag_fixed")
_CV_METHOD = {"edges": cv2.aruco.CORNER_REFINE_NONE, "none": cv2.aruco.CORNER_REFINE_NONE,
              "subpix": cv2.aruco.CORNER_REFINE_SUBPIX, "contour": cv2.aruco.CORNER_REFINE_CONTOUR,
              "apriltag": cv2.aruco.CORNER_REFINE_APRILTAG, "apriltag_fixed": cv2.aruco.CORNER_REFINE_APRILTAG}


@dataclass
class DetectorStats:
    """Counters of a :class:`MarkerDetector` (cumulative; ``reset()`` keeps them, ``clear()`` zeroes them).

    ``frames``: calls of ``estimate``; ``full_frame``: searches of the whole image; ``windowed``: searches of
    the tracking window; ``window_misses``: window searches that failed and fell back to the whole image;
    ``not_found``: frames without the marker; ``refine_failed``: marker found but too few usable edge points;
    ``rejected``: poses refused by the reprojection-error check; ``ambiguous``: frames where the IPPE solution
    kept (nearest the previous or prior pose) was not the one of lower reprojection error; ``flip_switches``:
    frames where the solution nearest the previous or prior pose was dropped for the other, which explained the
    image more than ``flip_ratio`` times better."""

    frames: int = 0
    full_frame: int = 0
    windowed: int = 0
    window_misses: int = 0
    not_found: int = 0
    refine_failed: int = 0
    rejected: int = 0
    ambiguous: int = 0
    flip_switches: int = 0

    def clear(self) -> None:
        for k in self.__dataclass_fields__:
            setattr(self, k, 0)


@dataclass
class MarkerObservation:
    """What the last successful (or rejected) ``estimate`` saw.

    ``corners`` (4, 2) px: refined outer corners in ArUco's order (top-left, top-right, bottom-right,
    bottom-left of the printed marker); ``candidates``: the two IPPE poses (pin.SE3, marker in camera),
    each refined on all points; ``errors`` their reprojection errors (px RMS); ``chosen``: index of the one
    returned; ``tracked``: found in the tracking window; ``n_points``: points (or edge samples) in the fit;
    ``pose``: the chosen candidate; ``reprojection_px`` its error; ``accepted``: False when the reprojection
    check refused it."""

    corners: np.ndarray
    candidates: tuple
    errors: tuple
    chosen: int
    tracked: bool
    n_points: int
    pose: pin.SE3 | None = None
    reprojection_px: float = math.nan
    accepted: bool = True


class _MarkerModel:
    """Known geometry of one printed marker (metres, marker frame): corners, grid points of its cells, the
    straight edges between cells of different colour with their dark-to-bright normals, and sample points
    on those edges away from the cell corners."""

    def __init__(self, dictionary: int, marker_id: int, length: float, samples=(0.25, 0.375, 0.5, 0.625, 0.75)):
        bits = marker_bits(dictionary, marker_id)
        n2 = bits.shape[0]
        c = length / n2
        self.bits, self.cells, self.cell, self.length = bits, n2, c, length
        h = length / 2
        self.corners = np.array([[-h, h, 0.0], [h, h, 0.0], [h, -h, 0.0], [-h, -h, 0.0]])
        self.grid = np.array([[-h + i * c, h - j * c, 0.0] for j in range(n2 + 1) for i in range(n2 + 1)])
        padded = np.ones((n2 + 2, n2 + 2), np.uint8)
        padded[1:-1, 1:-1] = bits
        pts, tan, nrm, lines, outer = [], [], [], [], []
        for r in range(1, n2 + 1):              # vertical edges: padded cells (r, q) | (r, q + 1), on x line q
            for q in range(n2 + 1):
                a, b = padded[r, q], padded[r, q + 1]
                if a != b:
                    x, ytop = -h + q * c, h - (r - 1) * c
                    for f in samples:
                        pts.append((x, ytop - f * c))
                        tan.append((0.0, -1.0))
                        nrm.append((1.0 if b > a else -1.0, 0.0))
                        lines.append((1.0, 0.0, -x))
                        outer.append(q in (0, n2))
        for r in range(n2 + 1):                 # horizontal edges: padded (r, q) above (r + 1, q), on y line r
            for q in range(1, n2 + 1):
                a, b = padded[r, q], padded[r + 1, q]
                if a != b:
                    y, xl = h - r * c, -h + (q - 1) * c
                    for f in samples:
                        pts.append((xl + f * c, y))
                        tan.append((1.0, 0.0))
                        nrm.append((0.0, -1.0 if b > a else 1.0))
                        lines.append((0.0, 1.0, -y))
                        outer.append(r in (0, n2))
        self.samples = np.array(pts)
        self.tangents = np.array(tan)
        self.normals = np.array(nrm)
        self.lines = np.array(lines)            # l . (X, Y, 1) = 0 in metres
        self.outer = np.array(outer)
        # X-junctions (saddle points) among the inner grid points: unbiased for cv2.cornerSubPix
        xj = []
        for r in range(1, n2):
            for q in range(1, n2):
                a, b, cc, d = bits[r - 1, q - 1], bits[r - 1, q], bits[r, q - 1], bits[r, q]
                if a == d and b == cc and a != b:
                    xj.append((-h + q * c, h - r * c, 0.0))
        self.xjunctions = np.array(xj).reshape(-1, 3)


def _rotation_angle(R1: np.ndarray, R2: np.ndarray) -> float:
    """Angle (rad) of R1^T R2."""
    c = (float(np.einsum("ij,ij->", R1, R2)) - 1.0) / 2.0
    return math.acos(max(-1.0, min(1.0, c)))


class MarkerDetector:
    """Pose of one ArUco marker in the camera frame, with tracking.

    ``estimate(gray)`` returns the marker frame in the camera frame (pin.SE3: OpenCV's marker frame, origin at
    the marker centre, x right and y up in the printed marker, z out of its face) or None.  First detection:
    ``cv2.aruco.ArucoDetector`` on the whole image; while tracking, on a window of ``window_scale`` (>= 1.6)
    times the marker's size around the previous detection, falling back to the whole image.  Corners are
    then refined (``refinement``, see the module docstring; "edges" by default), ``cv2.solvePnPGeneric`` with
    ``SOLVEPNP_IPPE_SQUARE`` gives the two candidate poses of the flip ambiguity, and each is refined on all
    known points (``inner_points``) with ``cv2.solvePnPRefineLM``.  If they stay two distinct poses, the one
    kept is the nearest in rotation to the previous estimate (tracking) or to ``prior`` if given, unless the
    other explains the image more than ``flip_ratio`` times better; otherwise (first detection, or one pose)
    the one of lower reprojection error.  A pose whose reprojection error exceeds ``max_reprojection_px``
    (default 0.3 px with "edges", where it is the RMS distance of the edge points to the projected edges; 1 px
    otherwise, the RMS of the corners) is refused (None, counted in ``stats.rejected``) and the tracking
    state dropped.  ``reset()`` forgets the tracking state; ``stats`` counts what happened;
    ``last`` describes the last observation.
    """

    def __init__(self, cam: Camera, marker_id: int = 0, marker_length: float = 0.04,
                 dictionary: int = cv2.aruco.DICT_4X4_50, *, refinement: str = "edges", inner_points: bool = True,
                 window: bool = True, window_scale: float = 2.0, max_reprojection_px: float | None = None,
                 flip_ratio: float = 3.0):
        if not isinstance(cam, Camera):
            raise InvalidInput("cam must be a urs6_pin.vision.Camera")
        if refinement not in REFINEMENTS:
            raise InvalidInput(f"refinement must be one of {REFINEMENTS}, got {refinement!r}")
        if not marker_length > 0:
            raise InvalidInput(f"marker_length must be > 0 m, got {marker_length}")
        if not window_scale >= 1.6:
            raise InvalidInput(f"window_scale must be >= 1.6 (times the marker's size), got {window_scale}")
        if max_reprojection_px is None:
            max_reprojection_px = 0.3 if refinement == "edges" else 1.0
        if not max_reprojection_px > 0:
            raise InvalidInput(f"max_reprojection_px must be > 0, got {max_reprojection_px}")
        if not flip_ratio >= 1:
            raise InvalidInput(f"flip_ratio must be >= 1 (math.inf: the reference always decides), got {flip_ratio}")
        self.cam = cam
        self.marker_id = int(marker_id)
        self.marker_length = float(marker_length)
        self.refinement = refinement
        self.inner_points = bool(inner_points)
        self.window = bool(window)
        self.window_scale = float(window_scale)
        self.max_reprojection_px = float(max_reprojection_px)
        self.flip_ratio = float(flip_ratio)
        self.same_pose_deg = 0.5                # candidates closer than this are one solution
        self.model = _MarkerModel(dictionary, marker_id, marker_length)
        params = cv2.aruco.DetectorParameters()
        params.cornerRefinementMethod = _CV_METHOD[refinement]
        self._detector = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(dictionary), params)
        self._f = 0.5 * (cam.K[0, 0] + cam.K[1, 1])
        self._eye = np.eye(3)
        self._sel = self.model.outer if not inner_points else np.ones(len(self.model.samples), bool)
        self._edges = self._edge_arrays()
        self._cells = np.diag([1 / self.model.cell, 1 / self.model.cell, 1.0])
        self._profile_steps = {n: np.arange(-n / 2, n / 2 + 1e-9, 0.5) for n in range(2, 7)}
        self.stats = DetectorStats()
        self.last: MarkerObservation | None = None
        self.reset()

    def reset(self) -> None:
        """Forget the tracking state (previous pose and window); ``stats`` are kept."""
        self._prev_pose = None
        self._prev_corners = None

    # -- public
    def estimate(self, gray, prior=None) -> pin.SE3 | None:
        """Marker pose in the camera frame (pin.SE3, m) from a grey uint8 image of the camera's size, or None
        when the marker is not found or its pose is refused.  ``prior`` (pin.SE3 or 4x4, optional): a
        predicted pose (e.g. from the robot's kinematics) that picks the IPPE solution like the previous
        estimate does while tracking."""
        img = self._check_image(gray)
        prior = None if prior is None else as_pose(prior, "prior")
        st = self.stats
        st.frames += 1
        corners, tracked = self._detect(img)
        if corners is None:
            st.not_found += 1
            self.reset()
            return None
        fit = self._refine(img, corners)
        if fit is None:
            st.refine_failed += 1
            self.reset()
            return None
        ref = self._prev_pose if prior is None else prior
        obs = self._solve(fit, ref, tracked)
        self.last = obs
        if not obs.reprojection_px <= self.max_reprojection_px:
            obs.accepted = False
            st.rejected += 1
            self.reset()
            return None
        self._prev_pose = obs.pose
        self._prev_corners = obs.corners
        return obs.pose

    # -- steps
    def _check_image(self, gray) -> np.ndarray:
        img = np.asarray(gray)
        w, h = self.cam.size
        if img.dtype != np.uint8 or img.ndim != 2:
            raise InvalidInput(f"need a grey uint8 image (h, w); got dtype {img.dtype}, shape {img.shape} "
                               "(convert colour frames with cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY))")
        if img.shape != (h, w):
            raise InvalidInput(f"image is {img.shape[1]}x{img.shape[0]}, the camera is {w}x{h}")
        return img

    def _find(self, img: np.ndarray, u0: int = 0, v0: int = 0):
        corners, ids, _ = self._detector.detectMarkers(img)
        if ids is None:
            return None
        ids = ids.ravel()
        hit = np.flatnonzero(ids == self.marker_id)
        if len(hit) != 1:                   # absent, or ambiguous (two markers with our id)
            return None
        c = corners[hit[0]].reshape(4, 2).astype(float)
        if self.refinement == "apriltag_fixed":
            c -= 0.5                        # AprilTag refinement puts pixel centres at (0.5, 0.5)
        c[:, 0] += u0
        c[:, 1] += v0
        return c

    def _detect(self, img: np.ndarray):
        """Outer corners (4, 2) px or None, and whether they were found in the tracking window."""
        st = self.stats
        if self.window and self._prev_corners is not None:
            pc = self._prev_corners
            centre = pc.mean(axis=0)
            size = max(np.linalg.norm(pc[0] - pc[2]), np.linalg.norm(pc[1] - pc[3])) / math.sqrt(2)
            half = 0.5 * self.window_scale * size
            h, w = img.shape
            u0, v0 = max(0, int(centre[0] - half)), max(0, int(centre[1] - half))
            u1, v1 = min(w, int(centre[0] + half) + 2), min(h, int(centre[1] + half) + 2)
            st.windowed += 1
            if u1 - u0 >= 16 and v1 - v0 >= 16:
                c = self._find(img[v0:v1, u0:u1], u0, v0)
                if c is not None:
                    return c, True
            st.window_misses += 1
        st.full_frame += 1
        return self._find(img), False

    # -- refinement: returns a dict with the points for PnP and what the reprojection check needs
    def _refine(self, img: np.ndarray, corners: np.ndarray):
        if self.refinement == "edges":
            return self._refine_edges(img, corners)
        pts, obj = corners, self.model.corners
        if self.inner_points and len(self.model.xjunctions):
            pts, obj = self._add_xjunctions(img, corners)
        return {"corners": corners, "img": pts, "obj": obj, "edges": None}

    def _add_xjunctions(self, img, corners):
        """Corners plus the X-junctions of the inner cells (predicted by the homography of the four corners,
        refined by cv2.cornerSubPix, which is unbiased on saddle points)."""
        m = self.model
        cn = self.cam.undistort_pixels(corners)
        H = cv2.getPerspectiveTransform(m.corners[:, :2].astype(np.float32), cn.astype(np.float32))
        xy = np.c_[m.xjunctions[:, :2], np.ones(len(m.xjunctions))] @ H.T
        px = self.cam.distort_normalized(xy[:, :2] / xy[:, 2:])
        cell_px = np.linalg.norm(corners[1] - corners[0]) / m.cells
        win = max(2, int(0.4 * cell_px))
        crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 30, 0.001)
        ref = cv2.cornerSubPix(img, px.astype(np.float32).reshape(-1, 1, 2), (win, win), (-1, -1), crit)
        return np.vstack([corners, ref.reshape(-1, 2)]), np.vstack([m.corners, m.xjunctions])

    def _edge_arrays(self):
        """Per-detector constants of the edge fit (the samples in use, homogeneous, with the points one
        tangent and one normal step beside them; lines in cell units)."""
        m = self.model
        sel = self._sel
        X, Tg, Nm, Lm = m.samples[sel], m.tangents[sel], m.normals[sel], m.lines[sel]
        k = len(X)
        one = np.ones((k, 1))
        P3 = np.vstack([np.hstack([X, one]), np.hstack([X + 1e-4 * Tg, one]), np.hstack([X + 1e-4 * Nm, one])])
        Lc = Lm.copy()
        Lc[:, 2] /= m.cell
        grid = np.hstack([m.grid[:, :2], np.ones((len(m.grid), 1))])
        cidx = [0, m.cells, (m.cells + 1) ** 2 - 1, (m.cells + 1) * m.cells]
        return k, P3, Lm, Lc, grid, cidx

    def _refine_edges(self, img: np.ndarray, corners: np.ndarray, iterations: int = 2):
        """Fit the plane-to-image homography (undistorted normalised coordinates) to sub-pixel edge points.

        Each sample point of a marker edge is predicted in the image, the grey profile across the edge
        (+-3 px, or 0.35 cell, in 0.5 px steps) is read with bilinear interpolation, and the edge is placed
        where the profile crosses half way between its dark and bright ends: for any symmetric blur this is
        the true edge, whatever the lighting.  The homography minimising the image distances of those points
        to their model lines (iteratively reweighted linear least squares) is then refitted, and the whole
        repeated once from the new prediction.  Points of low contrast, without a crossing, or far from the
        fit are dropped (occlusion, glare).  Returns None if fewer than a third remain or the fit degenerates."""
        m, cam = self.model, self.cam
        k, P3, Lm, Lc, grid, cidx = self._edges
        cell_px = max(math.hypot(*(corners[i] - corners[(i + 1) % 4])) for i in range(4)) / m.cells
        half = min(3.0, 0.35 * cell_px)
        if half < 1.0:
            return None
        s = self._profile_steps[int(round(half * 2))]
        ns = len(s)
        hgt, wid = img.shape
        pad = half + 3.0
        u0 = max(0, int(corners[:, 0].min() - pad))
        u1 = min(wid, int(corners[:, 0].max() + pad) + 2)
        v0 = max(0, int(corners[:, 1].min() - pad))
        v1 = min(hgt, int(corners[:, 1].max() + pad) + 2)
        crop = img[v0:v1, u0:u1].astype(np.float32)
        off = np.array([u0, v0], float)
        cn = cam.undistort_pixels(corners)
        H = cv2.getPerspectiveTransform(m.corners[:, :2].astype(np.float32), cn.astype(np.float32))
        rows = np.arange(k)
        centre = np.abs(np.arange(ns - 1) + 0.5 - (ns - 1) / 2)
        valid = np.ones(k, bool)
        nimg = None
        for it in range(iterations):
            # predicted pixel positions of the samples (and of their tangent and normal neighbours, once)
            hp = (P3 if nimg is None else P3[:k]) @ H.T
            px = cam.distort_normalized(hp[:, :2] / hp[:, 2:]) - off
            p0 = px[:k]
            if nimg is None:
                t = px[k:2 * k] - p0
                t /= np.sqrt((t * t).sum(axis=1))[:, None]
                nimg = np.empty_like(t)
                nimg[:, 0], nimg[:, 1] = -t[:, 1], t[:, 0]
                nimg *= np.sign((nimg * (px[2 * k:] - p0)).sum(axis=1))[:, None]
            prof = cv2.remap(crop, (p0[:, :1] + s * nimg[:, :1]).astype(np.float32),
                             (p0[:, 1:] + s * nimg[:, 1:]).astype(np.float32), cv2.INTER_LINEAR,
                             borderMode=cv2.BORDER_CONSTANT, borderValue=-1.0)
            lo = 0.5 * (prof[:, 0] + prof[:, 1])
            hi = 0.5 * (prof[:, -1] + prof[:, -2])
            z = prof - (0.5 * (lo + hi))[:, None]
            up = (z[:, :-1] < 0) & (z[:, 1:] >= 0)
            j = np.argmin(np.where(up, centre, np.inf), axis=1)    # the up-crossing nearest the prediction
            z0, z1 = z[rows, j], z[rows, j + 1]
            ok = valid & up[rows, j] & (hi - lo >= 20.0) & (prof.min(axis=1) >= 0)
            if ok.sum() < max(8, k // 3):
                return None
            q = p0 + (s[j] + 0.5 * z0 / np.where(ok, z0 - z1, -1.0))[:, None] * nimg + off
            qn = cam.undistort_pixels(q)
            # weighted linear least squares for G = H^-1 (image -> plane, in cells), Hartley-normalised image
            mu = qn[ok].mean(axis=0)
            sc = math.sqrt(((qn[ok] - mu) ** 2).sum(axis=1).mean())
            Q = np.hstack([(qn - mu) / sc, np.ones((k, 1))])
            Tn_inv = np.array([[sc, 0, mu[0]], [0, sc, mu[1]], [0, 0, 1.0]])
            try:
                G = self._cells @ np.linalg.inv(H) @ Tn_inv
                for _ in range(2 if it == 0 else 1):
                    ml = Lc @ G
                    wgt = np.where(ok, 1.0 / np.maximum(np.hypot(ml[:, 0], ml[:, 1]), 1e-12), 0.0)
                    A = (Lc[:, :, None] * Q[:, None, :]).reshape(k, 9) * wgt[:, None]
                    G = np.linalg.eigh(A.T @ A)[1][:, 0].reshape(3, 3)
                H = Tn_inv @ np.linalg.inv(G) @ self._cells
            except np.linalg.LinAlgError:
                return None
            if not np.isfinite(H).all() or abs(H[2, 2]) < 1e-12:
                return None
            H /= H[2, 2]
            # residuals (px) of the points to their lines under the new fit; drop outliers for the next pass
            ml = Lc @ G
            res = np.abs((ml * Q).sum(axis=1)) / np.maximum(np.hypot(ml[:, 0], ml[:, 1]), 1e-12) * sc * self._f
            valid = ok & (res <= max(4.0 * 1.4826 * np.median(res[ok]), 0.3))
        gxy = grid @ H.T
        if not np.all(gxy[:, 2] > 0):
            return None
        gxy = gxy[:, :2] / gxy[:, 2:]
        fitted = cam.distort_normalized(gxy[cidx])
        if np.abs(fitted - corners).max() > 0.5 * cell_px + 2.0:     # wandered off: not this marker's edges
            return None
        return {"corners": fitted, "img": gxy, "obj": m.grid, "edges": (qn[valid], Lm[valid]), "normalized": True}

    # -- pose
    def _reprojection(self, fit, rvec, tvec) -> float:
        """RMS reprojection error (px) of a pose: of the edge points to their projected lines for "edges",
        else of the points."""
        if fit["edges"] is not None:
            qn, Lm = fit["edges"]
            R = cv2.Rodrigues(rvec)[0]
            Hp = np.column_stack([R[:, 0], R[:, 1], tvec.ravel()])   # plane (m) -> normalised image
            mline = Lm @ np.linalg.inv(Hp)                            # image lines l^T Hp^-1
            d = np.einsum("ij,ij->i", mline[:, :2], qn) + mline[:, 2]
            return float(self._f * math.sqrt(np.mean((d / np.hypot(mline[:, 0], mline[:, 1])) ** 2)))
        K, D = (self._eye, None) if fit.get("normalized") else (self.cam.K, self.cam.dist)
        proj, _ = cv2.projectPoints(fit["obj"], rvec, tvec, K, D)
        e = math.sqrt(np.mean(np.sum((proj.reshape(-1, 2) - fit["img"]) ** 2, axis=1)))
        return e * self._f if fit.get("normalized") else e

    def _solve(self, fit, ref: pin.SE3 | None, tracked: bool) -> MarkerObservation:
        m = self.model
        normalized = fit.get("normalized", False)
        K, D = (self._eye, None) if normalized else (self.cam.K, self.cam.dist)
        img4 = fit["img"][[0, m.cells, (m.cells + 1) ** 2 - 1, (m.cells + 1) * m.cells]] if normalized else \
            fit["img"][:4]
        _, rvecs, tvecs, _ = cv2.solvePnPGeneric(m.corners, np.ascontiguousarray(img4), K, D,
                                                 flags=cv2.SOLVEPNP_IPPE_SQUARE)
        many = len(fit["obj"]) > 4
        obj, pts = fit["obj"], np.ascontiguousarray(fit["img"])
        cands, Rs = [], []
        for rv, tv in zip(rvecs, tvecs, strict=True):
            rv, tv = rv.copy(), tv.copy()
            if many:
                rv, tv = cv2.solvePnPRefineLM(obj, pts, K, D, rv, tv)
            cands.append((rv, tv))
            Rs.append(cv2.Rodrigues(rv)[0])
        errs = [self._reprojection(fit, *c) for c in cands]
        best = int(np.argmin(errs))
        i = best
        # two distinct minima (not one the refinement reached from both starts): the reference decides, unless
        # the solution it picks explains the image flip_ratio times worse than the other
        if ref is not None and len(Rs) == 2 and _rotation_angle(Rs[0], Rs[1]) > math.radians(self.same_pose_deg):
            i = int(np.argmin([_rotation_angle(ref.rotation, R) for R in Rs]))
            if i != best:
                if errs[i] > self.flip_ratio * errs[best]:
                    self.stats.flip_switches += 1
                    i = best
                else:
                    self.stats.ambiguous += 1
        poses = tuple(pin.SE3(R, c[1].ravel().copy()) for R, c in zip(Rs, cands, strict=True))
        n = len(fit["edges"][0]) if fit["edges"] is not None else len(obj)
        return MarkerObservation(corners=fit["corners"], candidates=poses, errors=tuple(errs), chosen=i,
                                 tracked=tracked, n_points=n, pose=poses[i], reprojection_px=errs[i])
