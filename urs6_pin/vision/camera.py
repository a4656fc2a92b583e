"""The camera model (paper sec. 7.3: a fixed camera watches one ArUco marker on the platform): a pinhole
with OpenCV's distortion, :class:`Camera`, and :func:`facing_angle`, how squarely a target faces it.

    from urs6_pin.vision import Camera
    cam = Camera(K, dist, size=(640, 480))          # or Camera.default_webcam()
    uv = cam.project(points_in_camera)              # (N, 2) px, distortion applied

Conventions (OpenCV's, stated once here)
    Camera frame: x right, y down, z forward along the optical axis.  Pixels (u, v) = (column, row), integer
    coordinates at pixel centres, (0, 0) the centre of the top-left pixel.  ``K`` and ``dist`` are OpenCV's
    intrinsic matrix and distortion vector (k1, k2, p1, p2[, k3[, k4, k5, k6]]).  Poses are ``pin.SE3`` (4x4
    accepted); ``T_cam_target`` is a target frame in the camera frame, SI units.  The marker frame is
    :mod:`urs6_pin.vision.marker`'s.

Default camera
    ``Camera.default_webcam()``: 640x480, f = 800 px (a Logitech C270-class webcam: 55 deg diagonal field
    of view gives 768 px at this size), principal point at the centre, mild barrel distortion k1 = -0.1,
    k2 = 0.05 (2 % at the image corners).  The 40 mm marker at 0.55 m then spans 58 px, a cell 9.7 px.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import as_pose

__all__ = ["Camera", "facing_angle"]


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



def facing_angle(T_cam_target) -> float:
    """Angle (rad) between the z axis of a target at ``T_cam_target`` (pin.SE3 or 4x4, camera frame, m) and the
    direction from the target to the camera: 0 when it faces the camera squarely, pi/2 edge-on."""
    T = as_pose(T_cam_target, "T_cam_target")
    p = T.translation
    return math.acos(max(-1.0, min(1.0, float(-T.rotation[:, 2] @ p) / float(np.linalg.norm(p)))))

