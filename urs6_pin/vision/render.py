"""Rendering: what a camera would see of flat printed targets (the platform's marker, ChArUco boards) at
given poses, in front of a cluttered background: :class:`VirtualCamera`, :class:`PlanarTarget`,
:func:`marker_target`, :func:`charuco_target`, :func:`textured_background`, the printed grey levels
:data:`BLACK_LEVEL` and :data:`WHITE_LEVEL`.

    from urs6_pin.vision import Camera, VirtualCamera
    img = VirtualCamera(Camera.default_webcam()).render(T_cam_marker, blur=0.8, noise=3.0)   # grey uint8

Frames and units: the camera frame and pixels of :mod:`urs6_pin.vision.camera`; a target's frame is given in
:class:`PlanarTarget` (for the marker, OpenCV's marker frame); poses ``pin.SE3`` (4x4 accepted), m.

Decisions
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
"""
from __future__ import annotations

import math
import weakref
from dataclasses import dataclass

import cv2
import numpy as np
import pinocchio as pin

from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import as_pose
from urs6_pin.vision.camera import Camera

__all__ = ["BLACK_LEVEL", "WHITE_LEVEL", "PlanarTarget", "VirtualCamera", "charuco_target", "marker_target",
           "textured_background"]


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
            raise InvalidInput("camera must be a urs6_pin.vision.Camera")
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
            poses = [as_pose(T, f"T_cam_target[{i}]") for i, T in enumerate(T_cam_target)]
        else:
            poses, targets = [as_pose(T_cam_target, "T_cam_target")], [self.target if target is None else target]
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

