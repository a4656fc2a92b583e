"""Camera calibration from views of a ChArUco board: :func:`calibrate_charuco`.

    from urs6_pin.vision import calibrate_charuco
    cam, rms_px = calibrate_charuco(grey_views, cv2.aruco.CharucoBoard((7, 5), 0.03, 0.022, dictionary))

Measured (tests/test_vision.py, whose tolerances are 0.2 %, 2 px and 0.2 px): ``CharucoDetector.detectBoard``
+ ``calibrateCamera`` on 9 rendered views of a 7x5 board (30 mm squares) swept over the image at 0.4 m and
tilted 35 deg, with k3 fixed, recovers f to 0.03 %, the principal point to 0.7 px and the distortion
displacement field to 0.03 px (RMS 0.04 px).  Freeing k3 trades it against k2 (the field still within
0.08 px).  The intrinsics are those of :class:`urs6_pin.vision.camera.Camera` (pixels, OpenCV's model).
"""
from __future__ import annotations

import cv2
import numpy as np

from urs6_pin.exceptions import InvalidInput
from urs6_pin.vision.camera import Camera

__all__ = ["calibrate_charuco"]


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
