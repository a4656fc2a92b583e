"""Camera, virtual camera, ArUco marker pose with tracking, ChArUco calibration, real-camera frames
(paper sec. 7.3: a fixed camera watches one ArUco marker on the platform).

    from urs6_pin.vision.camera import Camera, MarkerDetector, VirtualCamera
    cam = Camera(K, dist, size=(640, 480))          # or Camera.default_webcam()
    det = MarkerDetector(cam, marker_id=0, marker_length=0.04, dictionary=cv2.aruco.DICT_4X4_50)
    T = det.estimate(gray)                          # pin.SE3 of the marker in the camera frame, or None
    img = VirtualCamera(cam).render(T_cam_marker, blur=0.8, noise=3.0)     # what the camera would see

Conventions (OpenCV's, stated once here)
    Camera frame: x right, y down, z forward along the optical axis.  Pixels (u, v) = (column, row), integer
    coordinates at pixel centres, (0, 0) the centre of the top-left pixel.  ``K`` and ``dist`` are OpenCV's
    intrinsic matrix and distortion vector (k1, k2, p1, p2[, k3[, k4, k5, k6]]).  Marker frame: OpenCV's
    (SOLVEPNP_IPPE_SQUARE's object points (-L/2, L/2, 0), (L/2, L/2, 0), (L/2, -L/2, 0), (-L/2, -L/2, 0) are
    the printed top-left, top-right, bottom-right and bottom-left corners): origin at the marker centre, x
    right and y up in the printed marker, z out of its face towards the viewer.  Poses are ``pin.SE3`` (4x4
    accepted); ``T_cam_marker`` is the marker frame in the camera frame, SI units.

Default camera
    ``Camera.default_webcam()``: 640x480, f = 800 px (a Logitech C270-class webcam: 55 deg diagonal field
    of view gives 768 px at this size), principal point at the centre, mild barrel distortion k1 = -0.1,
    k2 = 0.05 (2 % at the image corners).  The 40 mm marker at 0.55 m then spans 58 px, a cell 9.7 px.

Virtual camera (decisions)
    Exact geometry first: each output pixel's rays are undistorted once per camera (exactly at pixel
    corners, bilinear inside: < 1e-4 px), intersected with the target plane per pose, and the texture is
    sampled with ``supersampling``^2 rays a pixel (4x4 by default) averaged over the pixel area.  Aliasing is
    removed by a Gaussian prefilter of the texture one sub-sample wide in the image (texture pyramid at
    sqrt(2) steps, cached per target), which the optical blur then includes: a point-sampled hard edge would
    put every edge on a 1/4 px grid (up to 0.12 px wrong), a bilinear ramp still 0.02 px.  Measured: darkness
    centroids of 2 mm dots within 0.015 px of ``Camera.project`` (distortion on), a square's darkness sum
    equal to its projected area to 5e-4.  The marker is a real ``cv2.aruco.generateImageMarker`` image on a
    white plate (72 mm for 40 mm, both parameters), black 30 and white 220 grey levels; the background a
    fixed cluttered texture.  Options: blur sigma, Gaussian noise, gain, offset, linear lighting gradient; the
    noise comes from a seeded ``numpy`` Generator, so renders are reproducible.  Any planar texture renders
    (``PlanarTarget``; ChArUco boards for calibration), several in one image.  A target facing away from the
    camera or wholly behind it raises InvalidInput; one partly or wholly out of view is drawn as far as it is
    visible and detection then fails as with a real camera.  ~15 ms a frame.

Marker pose (decisions; figures in benchmarks/RESULTS.md, "Vision")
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

Calibration
    ``calibrate_charuco``: ``CharucoDetector.detectBoard`` + ``calibrateCamera``; on 9 rendered views of a
    7x5 board (30 mm squares) swept over the image at 0.4 m and tilted 35 deg, with k3 fixed, it recovers
    f to 0.03 %, the principal point to 0.7 px and the distortion displacement field to 0.03 px (RMS
    0.04 px; tests/test_vision.py, whose tolerances are 0.2 %, 2 px and 0.2 px).  Freeing k3 trades it
    against k2 (the field still within 0.08 px).

Real camera
    ``CameraStream(device_or_file)`` over ``cv2.VideoCapture``: grey frames, InvalidInput if it cannot be
    opened.
"""
from __future__ import annotations

import math
import weakref
from dataclasses import dataclass

import cv2
import numpy as np
import pinocchio as pin

from urs6_pin.exceptions import InvalidInput, Urs6Error
from urs6_pin.model.kinematics import as_pose

# ----------------------------------------------------------------------------------------------- camera


@dataclass(frozen=True, eq=False)
class Camera:
    """Pinhole camera with OpenCV's distortion model.

    ``K`` (3, 3) intrinsic matrix [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] in pixels, ``dist`` OpenCV's distortion
    vector (k1, k2, p1, p2[, k3[, k4, k5, k6]]) (4, 5 or 8 entries; empty or None = none), ``size`` (width,
    height) in pixels.  Camera frame: x right, y down, z forward (optical axis); pixel (u, v) = (column, row)
    with integer coordinates at pixel centres, (0, 0) the centre of the top-left pixel.
    """

    K: np.ndarray
    dist: np.ndarray
    size: tuple[int, int]

    def __init__(self, K, dist=None, size=(640, 480)):
        K = np.array(K, dtype=float)
        if K.shape != (3, 3) or not np.isfinite(K).all():
            raise InvalidInput(f"K must be a finite 3x3 matrix, got shape {K.shape}")
        if K[0, 0] <= 0 or K[1, 1] <= 0 or K[0, 1] != 0 or np.any(K[2] != (0, 0, 1)) or K[1, 0] != 0:
            raise InvalidInput(f"K must be [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] with fx, fy > 0, got {K.tolist()}")
        d = np.zeros(5) if dist is None else np.array(dist, dtype=float).ravel()
        if d.size == 0:
            d = np.zeros(5)
        if d.size not in (4, 5, 8) or not np.isfinite(d).all():
            raise InvalidInput(f"dist must hold 4, 5 or 8 finite OpenCV coefficients, got {d.size}")
        try:
            w, h = (int(s) for s in size)
        except (TypeError, ValueError):
            raise InvalidInput(f"size must be (width, height) in pixels, got {size!r}") from None
        if w < 16 or h < 16:
            raise InvalidInput(f"image size must be at least 16x16 pixels, got {w}x{h}")
        K.setflags(write=False)
        d.setflags(write=False)
        object.__setattr__(self, "K", K)
        object.__setattr__(self, "dist", d)
        object.__setattr__(self, "size", (w, h))

    @classmethod
    def from_fov(cls, hfov_deg: float, size=(640, 480), dist=None) -> Camera:
        """Square pixels, principal point at the image centre ((w - 1)/2, (h - 1)/2), focal length from the
        horizontal field of view (deg)."""
        if not 1.0 < hfov_deg < 170.0:
            raise InvalidInput(f"horizontal field of view must be in (1, 170) deg, got {hfov_deg}")
        w, h = size
        f = 0.5 * w / math.tan(math.radians(hfov_deg) / 2)
        return cls([[f, 0, (w - 1) / 2], [0, f, (h - 1) / 2], [0, 0, 1]], dist, size)

    @classmethod
    def default_webcam(cls) -> Camera:
        """A 640x480 webcam like the Logitech C270 class (55 deg diagonal field of view -> f = 400 px /
        tan(27.5 deg) = 768 px; we take 800 px, 43.6 deg horizontal) with mild barrel distortion (k1 = -0.1,
        k2 = 0.05: 2 % at the image corners, ~9 px).  At 0.55 m a 40 mm marker then spans 58 px."""
        return cls([[800.0, 0, 319.5], [0, 800.0, 239.5], [0, 0, 1]], [-0.1, 0.05, 0.0, 0.0, 0.0], (640, 480))

    @property
    def width(self) -> int:
        return self.size[0]

    @property
    def height(self) -> int:
        return self.size[1]

    def project(self, points_cam) -> np.ndarray:
        """Pixel coordinates (N, 2) of points (N, 3) given in the camera frame (m), distortion applied.
        Raises InvalidInput for a point at or behind the camera (z <= 0)."""
        P = np.asarray(points_cam, dtype=float).reshape(-1, 3)
        if not np.isfinite(P).all():
            raise InvalidInput("points contain NaN or inf")
        if np.any(P[:, 2] <= 0):
            raise InvalidInput("cannot project a point at or behind the camera (z <= 0)")
        return self.distort_normalized(P[:, :2] / P[:, 2:])

    def distort_normalized(self, xy) -> np.ndarray:
        """Pixel coordinates (N, 2) of normalised undistorted image points (N, 2) (x/z, y/z): OpenCV's model
        (radial k1..k3 over k4..k6, tangential p1, p2), in numpy (cv2.projectPoints costs ~0.1 ms per 300
        points here, this ~15 us)."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        x, y = xy[:, 0], xy[:, 1]
        d = self.dist
        k1, k2, p1, p2 = d[0], d[1], d[2], d[3]
        k3 = d[4] if d.size > 4 else 0.0
        r2 = x * x + y * y
        radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
        if d.size == 8:
            radial = radial / (1.0 + r2 * (d[5] + r2 * (d[6] + r2 * d[7])))
        xy2 = 2.0 * x * y
        out = np.empty_like(xy)
        out[:, 0] = self.K[0, 0] * (x * radial + p1 * xy2 + p2 * (r2 + 2.0 * x * x)) + self.K[0, 2]
        out[:, 1] = self.K[1, 1] * (y * radial + p1 * (r2 + 2.0 * y * y) + p2 * xy2) + self.K[1, 2]
        return out

    def undistort_pixels(self, uv) -> np.ndarray:
        """Normalised undistorted image points (N, 2) (x/z, y/z) of pixel coordinates (N, 2): the inverse of
        :meth:`distort_normalized`, iterated to 1e-12 (OpenCV's default of 5 iterations is not enough for
        sub-millipixel round trips)."""
        uv = np.ascontiguousarray(np.asarray(uv, dtype=float).reshape(-1, 1, 2))
        crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 50, 1e-12)
        return cv2.undistortPoints(uv, self.K, self.dist, criteria=crit).reshape(-1, 2)


# ----------------------------------------------------------------------------------------------- targets


@dataclass(frozen=True, eq=False)
class PlanarTarget:
    """A flat printed target: a grey texture covering a ``width`` x ``height`` (m) rectangle.

    Target frame: origin at the centre of the rectangle, x along the texture's columns (right), y along its
    rows towards row 0 (up in the printed image), z = x cross y out of the printed face.  For an ArUco marker
    this is OpenCV's marker frame (the one of SOLVEPNP_IPPE_SQUARE's object points).  ``texture`` is float32
    (rows, cols) in grey levels (0..255, the level of a fully lit patch); each texel covers
    ``width / cols`` x ``height / rows`` m.
    """

    texture: np.ndarray
    width: float
    height: float

    def __post_init__(self):
        t = np.asarray(self.texture, dtype=np.float32)
        if t.ndim != 2 or min(t.shape) < 2 or not np.isfinite(t).all():
            raise InvalidInput(f"texture must be a finite 2-D grey image, got shape {t.shape}")
        if not (self.width > 0 and self.height > 0):
            raise InvalidInput(f"target size must be positive, got {self.width} x {self.height} m")
        t = t.copy()
        t.setflags(write=False)
        object.__setattr__(self, "texture", t)

    def texel_size(self) -> float:
        """Largest texel side (m)."""
        rows, cols = self.texture.shape
        return max(self.width / cols, self.height / rows)


# Grey levels of printed black and white under full light (a matte print seen by a webcam).
BLACK_LEVEL = 30.0
WHITE_LEVEL = 220.0


def marker_bits(dictionary: int, marker_id: int) -> np.ndarray:
    """Cell colours (n + 2, n + 2) of an ArUco marker with its one-cell black border, row 0 at the top of the
    printed marker: 1 white, 0 black.  ``dictionary`` is a cv2.aruco.DICT_* constant."""
    d = cv2.aruco.getPredefinedDictionary(dictionary)
    n = d.markerSize
    if not 0 <= marker_id < len(d.bytesList):
        raise InvalidInput(f"marker id {marker_id} is not in the dictionary (ids 0..{len(d.bytesList) - 1})")
    return (cv2.aruco.generateImageMarker(d, int(marker_id), n + 2, borderBits=1) > 127).astype(np.uint8)


def marker_target(marker_id: int = 0, marker_length: float = 0.04, plate_size: float = 0.072,
                  dictionary: int = cv2.aruco.DICT_4X4_50, texels_per_cell: int = 128,
                  black: float = BLACK_LEVEL, white: float = WHITE_LEVEL) -> PlanarTarget:
    """The platform's marker: a real ArUco image (``cv2.aruco.generateImageMarker``, side ``marker_length``
    m, black border included) centred on a white square plate of side ``plate_size`` m (72 mm plate, 16 mm
    white margin around a 40 mm marker by default).  The plate side is rounded to whole texels
    (``texels_per_cell`` per marker cell, 128 by default: < 0.1 um)."""
    if not (0 < marker_length <= plate_size):
        raise InvalidInput(f"need 0 < marker_length <= plate_size, got {marker_length} and {plate_size} m")
    d = cv2.aruco.getPredefinedDictionary(dictionary)
    cells = d.markerSize + 2
    side = cells * texels_per_cell
    marker = cv2.aruco.generateImageMarker(d, int(marker_id), side, borderBits=1) if 0 <= marker_id < len(
        d.bytesList) else None
    if marker is None:
        raise InvalidInput(f"marker id {marker_id} is not in the dictionary (ids 0..{len(d.bytesList) - 1})")
    margin = int(round((plate_size - marker_length) / 2 / marker_length * side))
    tex = np.full((side + 2 * margin, side + 2 * margin), white, np.float32)
    tex[margin:margin + side, margin:margin + side] = np.where(marker > 127, white, black)
    plate = marker_length * (side + 2 * margin) / side
    return PlanarTarget(tex, plate, plate)


def charuco_target(board, texels_per_square: int = 64, margin_squares: float = 0.5,
                   black: float = BLACK_LEVEL, white: float = WHITE_LEVEL) -> tuple[PlanarTarget, pin.SE3]:
    """A printed ChArUco board (``board.generateImage``) with a white margin of ``margin_squares`` squares.

    Returns the target and ``T_target_board``, the placement of the board's own frame (the one of
    ``board.getChessboardCorners()``: origin at the outer top-left corner, x along columns, y along rows
    downwards, z into the print) in the target frame."""
    nx, ny = board.getChessboardSize()
    sq = board.getSquareLength()
    m = int(round(margin_squares * texels_per_square))
    img = board.generateImage((nx * texels_per_square + 2 * m, ny * texels_per_square + 2 * m), marginSize=m)
    tex = np.where(img > 127, white, black).astype(np.float32)
    w = sq * tex.shape[1] / texels_per_square
    h = sq * tex.shape[0] / texels_per_square
    # board point (bx, by, 0) -> target (bx - nx sq / 2, ny sq / 2 - by, 0): x kept, y and z reversed
    T = pin.SE3(np.diag([1.0, -1.0, -1.0]), np.array([-nx * sq / 2, ny * sq / 2, 0.0]))
    return PlanarTarget(tex, w, h), T


# ----------------------------------------------------------------------------------------------- virtual camera


def _as_transform(T, name: str) -> pin.SE3:
    try:
        return as_pose(T)
    except InvalidInput as e:
        raise InvalidInput(f"{name}: {e}") from None


def textured_background(size, seed: int = 0, low: float = 40.0, high: float = 200.0) -> np.ndarray:
    """A cluttered grey scene (float32 (h, w), grey levels in [low, high]) to put behind the target: smooth
    noise at four scales plus a few random bars and rectangles with straight edges.  Deterministic in
    ``seed``."""
    w, h = size
    rng = np.random.default_rng(seed)
    img = np.zeros((h, w), np.float32)
    for cells, weight in ((6, 1.0), (24, 0.6), (96, 0.35), (w, 0.15)):
        coarse = rng.random((max(2, cells * h // w), cells)).astype(np.float32)
        img += weight * cv2.resize(coarse, (w, h), interpolation=cv2.INTER_CUBIC)
    img = (img - img.min()) / max(float(img.max() - img.min()), 1e-6)
    for _ in range(12):
        x0, y0 = rng.integers(0, w), rng.integers(0, h)
        dx, dy = rng.integers(4, w // 4), rng.integers(4, h // 4)
        img[y0:y0 + dy, x0:x0 + dx] = rng.random()
    return (low + (high - low) * img).astype(np.float32)


class VirtualCamera:
    """Renders grey uint8 images, as ``camera`` would see them, of a :class:`PlanarTarget` (by default the
    platform's marker) at a given pose in front of a fixed textured background.

    Image formation (what the vision code sees): for each pixel, ``supersampling`` x ``supersampling`` rays
    (undistorted once per camera: exact to < 1e-4 px, bilinear between exact pixel-corner rays) hit the target
    plane; the texture is sampled there after an anti-aliasing Gaussian prefilter whose width in the image is
    one sub-sample (sigma ~ 1/supersampling px), so the box average over the pixel area (100 % fill factor)
    has no phase error; the target covers the background with its own alpha.  Then lighting (``gain``
    times a linear ``gradient`` across the image), an optical Gaussian blur (the prefilter counted in it, so
    edges have the requested sigma; blur below the prefilter's 1/supersampling px is not possible), the
    sensor ``offset``, additive Gaussian ``noise`` (grey levels, from a seeded ``numpy`` Generator), clipping
    and rounding to uint8.  Distortion is applied exactly through the rays, so pixel (u, v) shows what
    ``camera.project`` maps there.

    A target facing away from the camera (its z axis pointing away) or wholly behind it raises
    :class:`InvalidInput`; a target partly or wholly outside the field of view is rendered as far as it is
    visible (detection then fails or succeeds as it would with a real camera).
    """

    def __init__(self, camera: Camera, target: PlanarTarget | None = None, *, seed: int = 0,
                 background: np.ndarray | None = None, supersampling: int = 4):
        if not isinstance(camera, Camera):
            raise InvalidInput("camera must be a urs6_pin.vision.camera.Camera")
        if not 1 <= int(supersampling) <= 8:
            raise InvalidInput(f"supersampling must be 1..8, got {supersampling}")
        self.camera = camera
        self.target = marker_target() if target is None else target
        self.supersampling = int(supersampling)
        w, h = camera.size
        bg = textured_background(camera.size, seed) if background is None else np.asarray(background, np.float32)
        if bg.shape != (h, w):
            raise InvalidInput(f"background must be ({h}, {w}), got {bg.shape}")
        self.background = bg
        self.rng = np.random.default_rng(seed)
        self._fine_rays = None              # (h S, w S) normalised x, y of the sub-sample rays
        self._coarse = None                 # normalised rays of a 4-px grid, for the bounding box
        self._levels = weakref.WeakKeyDictionary()    # target -> {(level, sigma code): prefiltered texture}
        self._xs = (np.arange(w, dtype=np.float32) - 0.5 * (w - 1)) / w
        self._ys = (np.arange(h, dtype=np.float32) - 0.5 * (h - 1)) / h

    # -- rays
    def _rays(self):
        if self._fine_rays is None:
            cam, S = self.camera, self.supersampling
            w, h = cam.size
            gu, gv = np.meshgrid(np.arange(w + 1) - 0.5, np.arange(h + 1) - 0.5)
            xy = cam.undistort_pixels(np.stack([gu.ravel(), gv.ravel()], 1)).reshape(h + 1, w + 1, 2)
            f = (np.arange(S) + 0.5) / S                      # sub-sample offsets inside a pixel
            out = []
            for c in range(2):
                g = xy[..., c]
                # bilinear between the four corner rays of each pixel: (h, S, w, S)
                top = g[:-1, :-1, None] * (1 - f) + g[:-1, 1:, None] * f        # (h, w, S) along u
                bot = g[1:, :-1, None] * (1 - f) + g[1:, 1:, None] * f
                fine = top[:, None] * (1 - f)[None, :, None, None] + bot[:, None] * f[None, :, None, None]
                out.append(fine.reshape(h * S, w * S).astype(np.float32))
            self._fine_rays = tuple(out)
            step = 4
            cu, cv = np.meshgrid(np.arange(0, w + step, step, dtype=float), np.arange(0, h + step, step, dtype=float))
            self._coarse = (cu, cv, cam.undistort_pixels(np.stack([cu.ravel(), cv.ravel()], 1)))
        return self._fine_rays

    # -- texture pyramid
    def _texture(self, target: PlanarTarget, footprint: float):
        """Prefiltered premultiplied texture (rows, cols, 2) = (value * alpha, alpha) with a zero border, for
        a texel footprint of ``footprint`` px at full resolution; returns (texture, scale, pad) with texel
        coordinate = (target-frame coordinate in base texels) * scale + pad."""
        d = 1.0 / self.supersampling
        level = max(0, int(math.floor(2 * math.log2(d / 3 / footprint)))) if footprint < d / 3 else 0
        scale = 2.0 ** (-level / 2)
        sigma = d / (footprint / scale)                     # texels at this level
        code = int(round(4 * math.log2(sigma)))
        key = (level, code)
        cache = self._levels.setdefault(target, {})
        tex = cache.get(key)
        if tex is None:
            sigma = 2.0 ** (code / 4)
            base = target.texture
            rows, cols = base.shape
            size = (max(2, int(round(cols * scale))), max(2, int(round(rows * scale))))
            img = cv2.resize(base, size, interpolation=cv2.INTER_AREA) if level else base
            pad = int(math.ceil(4 * sigma)) + 2
            tex = np.zeros((img.shape[0] + 2 * pad, img.shape[1] + 2 * pad, 2), np.float32)
            tex[pad:-pad, pad:-pad, 0] = img
            tex[pad:-pad, pad:-pad, 1] = 1.0
            tex = cv2.GaussianBlur(tex, (0, 0), sigma, borderType=cv2.BORDER_CONSTANT)
            cache[key] = tex = (tex, (size[0] / cols, size[1] / rows), pad, sigma * footprint / scale)
        return tex

    # -- rendering
    def render(self, T_cam_target, target=None, *, blur: float = 0.8, noise: float = 3.0,
               gain: float = 1.0, offset: float = 0.0, gradient=(0.0, 0.0), rng: np.random.Generator | None = None
               ) -> np.ndarray:
        """Grey image (h, w) uint8 of ``target`` (default: the one given at construction) placed at
        ``T_cam_target`` (pin.SE3 or 4x4: target frame in the camera frame, m).

        ``blur``: optical Gaussian sigma (px); ``noise``: std of additive Gaussian noise (grey levels);
        ``gain``: illumination factor; ``gradient`` (gx, gy): illumination change across the image width and
        height as fractions of ``gain`` (0.2 = 20 % brighter at the right edge than at the left); ``offset``:
        added to every pixel (grey levels); ``rng``: noise generator (default: this camera's own, seeded at
        construction).

        Several targets: give a list of poses and a list of targets of the same length; they are drawn in
        that order, each over the previous ones (no depth test: put the nearest last)."""
        if isinstance(T_cam_target, (list, tuple)):
            targets = [self.target] * len(T_cam_target) if target is None else list(target)
            if len(targets) != len(T_cam_target) or not targets:
                raise InvalidInput(f"{len(T_cam_target)} poses for {len(targets)} targets")
            poses = [_as_transform(T, f"T_cam_target[{i}]") for i, T in enumerate(T_cam_target)]
        else:
            poses, targets = [_as_transform(T_cam_target, "T_cam_target")], [self.target if target is None else target]
        if not all(isinstance(t, PlanarTarget) for t in targets):
            raise InvalidInput("target must be a PlanarTarget (or a list of them)")
        if not (blur >= 0 and noise >= 0 and gain >= 0 and math.isfinite(blur + noise + gain + offset)):
            raise InvalidInput(f"need blur, noise, gain >= 0 and finite, got {blur}, {noise}, {gain}, {offset}")
        gx, gy = (float(g) for g in gradient)
        scene = self.background.copy()
        sigma_aa = max(self._draw(scene, T, tgt) for T, tgt in zip(poses, targets, strict=True))
        w, h = self.camera.size
        if gx or gy:
            scene *= (1.0 + gx * self._xs)[None, :] + gy * self._ys[:, None]
        if gain != 1.0:
            scene *= gain
        s = math.sqrt(max(blur ** 2 - sigma_aa ** 2, 0.0))
        if s > 0.05:
            scene = cv2.GaussianBlur(scene, (0, 0), s)
        if offset:
            scene += offset
        if noise > 0:
            g = self.rng if rng is None else rng
            scene += noise * g.standard_normal((h, w), dtype=np.float32)
        return np.clip(np.rint(scene), 0, 255).astype(np.uint8)

    def _plane(self, T: pin.SE3, tgt: PlanarTarget):
        """R, t of the pose and n.t (n the target normal); raises InvalidInput if the target faces away from
        the camera or lies wholly behind it."""
        R, t = T.rotation, T.translation
        nt = float(R[:, 2] @ t)
        if nt >= 0:
            raise InvalidInput("the target faces away from the camera (its z axis points away from it)")
        corners = np.array([[sx * tgt.width / 2, sy * tgt.height / 2, 0.0] for sx in (-1, 1) for sy in (-1, 1)])
        if np.all((corners @ R.T + t)[:, 2] <= 0):
            raise InvalidInput("the target is behind the camera")
        return R, t, nt

    def _draw(self, scene: np.ndarray, T: pin.SE3, tgt: PlanarTarget) -> float:
        """Composite the target into ``scene`` (float32, in place); return the prefilter sigma (px)."""
        fx_, fy_ = self._rays()
        R, t, nt = self._plane(T, tgt)
        S = self.supersampling
        w, h = self.camera.size
        cu, cv, cxy = self._coarse
        # target-frame coordinates of a ray (x, y, 1): X = nt * (r0 . d) / (n . d) - r0 . t
        A = R.T                                              # rows: target x, y, z axes in the camera frame
        lin = A[:, :2] @ cxy.T + A[:, 2:3]                   # (3, N): r0.d, r1.d, n.d
        hit = lin[2] < 0
        X = np.where(hit, nt * lin[0] / np.where(hit, lin[2], -1), np.inf) - A[0] @ t
        Y = np.where(hit, nt * lin[1] / np.where(hit, lin[2], -1), np.inf) - A[1] @ t
        inside = hit & (np.abs(X) <= tgt.width / 2) & (np.abs(Y) <= tgt.height / 2)
        if not inside.any():
            # a target smaller than the 4-px grid: test its centre
            c = t if t[2] > 0 else None
            if c is None:
                return 0.0
            uv = self.camera.project(c[None])[0]
            if not (0 <= uv[0] < w and 0 <= uv[1] < h):
                return 0.0
            u0, v0 = uv
            inside_u, inside_v = np.array([u0]), np.array([v0])
        else:
            inside_u, inside_v = cu.ravel()[inside], cv.ravel()[inside]
        # texel footprint (px) near the target centre, for the prefilter level
        depth = max(float(t[2]), 1e-3)
        fmean = 0.5 * (self.camera.K[0, 0] + self.camera.K[1, 1])
        rows, cols = tgt.texture.shape
        footprint = fmean * max(tgt.width / cols, tgt.height / rows) / depth
        tex, (scx, scy), pad, sigma_px = self._texture(tgt, footprint)
        m = 4 + 1
        u0 = max(0, int(inside_u.min()) - m)
        u1 = min(w, int(inside_u.max()) + m + 1)
        v0 = max(0, int(inside_v.min()) - m)
        v1 = min(h, int(inside_v.max()) + m + 1)
        if u0 >= u1 or v0 >= v1:
            return 0.0
        # texel coordinates: col = (X + W/2) cols/W * scx - 0.5 + pad, row = (H/2 - Y) rows/H * scy - 0.5 + pad
        kx = cols / tgt.width * scx
        ky = rows / tgt.height * scy
        a0 = (nt * kx) * A[0]
        a1 = (-nt * ky) * A[1]
        b0 = (tgt.width / 2 - A[0] @ t) * kx - 0.5 + pad
        b1 = (tgt.height / 2 + A[1] @ t) * ky - 0.5 + pad
        nz = A[2]
        band = max(1, 32 // S) if (u1 - u0) * (v1 - v0) > 4096 else v1 - v0
        for r0 in range(v0, v1, band):
            r1 = min(v1, r0 + band)
            x = fx_[r0 * S:r1 * S, u0 * S:u1 * S]
            y = fy_[r0 * S:r1 * S, u0 * S:u1 * S]
            den = nz[0] * x + nz[1] * y + nz[2]
            ok = den < 0
            inv = np.where(ok, 1.0 / np.where(ok, den, -1.0), 0.0).astype(np.float32)
            mc = ((a0[0] * x + a0[1] * y + a0[2]) * inv + b0).astype(np.float32)
            mr = ((a1[0] * x + a1[1] * y + a1[2]) * inv + b1).astype(np.float32)
            mc[~ok] = -10.0
            np.clip(mc, -10.0, tex.shape[1] + 10.0, out=mc)
            np.clip(mr, -10.0, tex.shape[0] + 10.0, out=mr)
            smp = cv2.remap(tex, mc, mr, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0)
            nb, nu = r1 - r0, u1 - u0
            px = cv2.resize(smp, (nu, nb), interpolation=cv2.INTER_AREA) if S > 1 else smp
            region = scene[r0:r1, u0:u1]
            region *= 1.0 - px[..., 1]
            region += px[..., 0]
        return sigma_px


def marker_in_camera(T_cam_base, platform_pose, T_platform_marker=None) -> pin.SE3:
    """Pose of the platform's marker in the camera frame, ``T_cam_base * platform_pose * T_platform_marker``:
    what :meth:`VirtualCamera.render` takes to show the marker of a simulated robot.

    ``T_cam_base``: base frame B in the camera frame; ``platform_pose``: platform frame P in B (the pose of
    :mod:`urs6_pin.conventions`); ``T_platform_marker``: marker frame in P (default identity: the marker
    centred on P, its face normal along the platform's z)."""
    Tm = pin.SE3.Identity() if T_platform_marker is None else _as_transform(T_platform_marker, "T_platform_marker")
    return _as_transform(T_cam_base, "T_cam_base") * _as_transform(platform_pose, "platform_pose") * Tm


def facing_angle(T_cam_target) -> float:
    """Angle (rad) between the target's z axis and the direction from the target to the camera: 0 when it
    faces the camera squarely."""
    T = _as_transform(T_cam_target, "T_cam_target")
    p = T.translation
    return math.acos(max(-1.0, min(1.0, float(-T.rotation[:, 2] @ p) / float(np.linalg.norm(p)))))


def sample_facing_poses(rng: np.random.Generator, n: int, distance: float = 0.55, max_angle_deg: float = 30.0,
                        lateral=(0.08, 0.06)) -> list[pin.SE3]:
    """``n`` random target poses in the camera frame: centre at depth ``distance`` (m) and lateral offsets
    uniform in +-``lateral`` (x, y; m), facing angle (:func:`facing_angle`) uniform over the solid angle of the
    cone of half-angle ``max_angle_deg``, rotation about the target normal uniform."""
    out = []
    for _ in range(int(n)):
        p = np.array([rng.uniform(-lateral[0], lateral[0]), rng.uniform(-lateral[1], lateral[1]), distance])
        v = -p / np.linalg.norm(p)
        ct = rng.uniform(math.cos(math.radians(max_angle_deg)), 1.0)
        st, ph = math.sqrt(1 - ct * ct), rng.uniform(0, 2 * math.pi)
        a = np.cross(v, [1.0, 0, 0])
        a /= np.linalg.norm(a)
        b = np.cross(v, a)
        z = ct * v + st * (math.cos(ph) * a + math.sin(ph) * b)
        x0 = np.cross([0, 1.0, 0], z)
        x0 /= np.linalg.norm(x0)
        y0 = np.cross(z, x0)
        g = rng.uniform(0, 2 * math.pi)
        x = math.cos(g) * x0 + math.sin(g) * y0
        out.append(pin.SE3(np.column_stack([x, np.cross(z, x), z]), p))
    return out


def facing_random_walk(rng: np.random.Generator, n: int, start: pin.SE3 | None = None, step_m: float = 0.001,
                       step_deg: float = 0.7, distance: float = 0.55, max_angle_deg: float = 30.0,
                       lateral=(0.08, 0.06), depth_range: float = 0.03) -> list[pin.SE3]:
    """A smooth sequence of ``n`` target poses (a tracking test): random steps of std ``step_m`` (m, per axis,
    a third of it in depth) and ``step_deg`` (deg, per axis, in the target frame), a step that would leave the
    region of :func:`sample_facing_poses` (or depth ``distance`` +- ``depth_range``) being drawn again."""
    T = sample_facing_poses(rng, 1, distance, max_angle_deg, lateral)[0] if start is None else start
    lim = math.radians(max_angle_deg)
    out = []
    while len(out) < n:
        step = np.r_[rng.normal(0, step_m, 3) * (1, 1, 1 / 3), rng.normal(0, math.radians(step_deg), 3)]
        T2 = T * pin.exp6(step)
        p = T2.translation
        if (facing_angle(T2) > lim or abs(p[0]) > lateral[0] or abs(p[1]) > lateral[1]
                or abs(p[2] - distance) > depth_range):
            continue
        T = T2
        out.append(T)
    return out


# ----------------------------------------------------------------------------------------------- detection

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
            raise InvalidInput("cam must be a urs6_pin.vision.camera.Camera")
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
        prior = None if prior is None else _as_transform(prior, "prior")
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


# ----------------------------------------------------------------------------------------------- calibration


def calibrate_charuco(images, board, *, min_corners: int = 8, flags: int = 0) -> tuple[Camera, float]:
    """Intrinsics and distortion from views of a ChArUco board (``cv2.aruco.CharucoBoard``).

    Each grey uint8 image (all of one size) goes through ``cv2.aruco.CharucoDetector.detectBoard``; views with
    at least ``min_corners`` chessboard corners enter ``cv2.calibrateCamera`` (``flags`` passed on; the 5
    coefficients k1, k2, p1, p2, k3 by default).  Returns the :class:`Camera` and the RMS reprojection error
    (px).  Raises :class:`InvalidInput` with fewer than 3 usable views."""
    detector = cv2.aruco.CharucoDetector(board)
    objs, pts, size = [], [], None
    for k, img in enumerate(images):
        img = np.asarray(img)
        if img.dtype != np.uint8 or img.ndim != 2:
            raise InvalidInput(f"view {k}: need a grey uint8 image, got dtype {img.dtype}, shape {img.shape}")
        if size is None:
            size = (img.shape[1], img.shape[0])
        elif size != (img.shape[1], img.shape[0]):
            raise InvalidInput(f"view {k} is {img.shape[1]}x{img.shape[0]}, the first was {size[0]}x{size[1]}")
        corners, ids, _, _ = detector.detectBoard(img)
        if ids is None or len(ids) < min_corners:
            continue
        o, p = board.matchImagePoints(corners, ids)
        objs.append(o.astype(np.float32))
        pts.append(p.astype(np.float32))
    if len(objs) < 3:
        raise InvalidInput(f"only {len(objs)} views show >= {min_corners} ChArUco corners; need at least 3 "
                           "(more, tilted in several directions, give better intrinsics)")
    rms, K, dist, _, _ = cv2.calibrateCamera(objs, pts, size, None, None, flags=flags)
    return Camera(K, dist.ravel(), size), float(rms)


# ----------------------------------------------------------------------------------------------- real camera


class CameraStream:
    """Grey frames from a real camera (or a video file) through ``cv2.VideoCapture``.

    ``source``: device index or file/stream URL; ``size`` (width, height): requested frame size (the driver
    may refuse it: frames of another size raise :class:`Urs6Error` when ``size`` is given).  Iterating yields
    grey uint8 frames until the stream ends; ``read()`` returns one frame or None at the end.  Raises
    :class:`InvalidInput` when the source cannot be opened.  Use as a context manager, or call ``close()``.
    """

    def __init__(self, source=0, size=None, api: int = cv2.CAP_ANY):
        self.source = source
        self.size = None if size is None else (int(size[0]), int(size[1]))
        cap = cv2.VideoCapture(source, api)
        if not cap.isOpened():
            cap.release()
            raise InvalidInput(f"cannot open video source {source!r} (no such device, in use, or no permission; "
                               "list devices with `v4l2-ctl --list-devices` on Linux)")
        if self.size is not None:
            cap.set(cv2.CAP_PROP_FRAME_WIDTH, self.size[0])
            cap.set(cv2.CAP_PROP_FRAME_HEIGHT, self.size[1])
        self._cap = cap

    def read(self) -> np.ndarray | None:
        """Next frame as grey uint8 (h, w), or None at the end of the stream."""
        if self._cap is None:
            raise Urs6Error("the camera stream is closed")
        ok, frame = self._cap.read()
        if not ok or frame is None:
            return None
        gray = frame if frame.ndim == 2 else cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY)
        if self.size is not None and (gray.shape[1], gray.shape[0]) != self.size:
            raise Urs6Error(f"camera {self.source!r} gives {gray.shape[1]}x{gray.shape[0]} frames, "
                            f"{self.size[0]}x{self.size[1]} were requested")
        return gray

    def __iter__(self):
        while True:
            f = self.read()
            if f is None:
                return
            yield f

    def close(self) -> None:
        if self._cap is not None:
            self._cap.release()
            self._cap = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False
