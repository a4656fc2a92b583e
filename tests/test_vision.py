"""Camera model, virtual camera, marker pose with tracking, ChArUco calibration, video frames.

Truth comes from outside the code under test: the distortion polynomial written out by hand, darkness
moments of rendered dots and squares against projected geometry, the poses the images were rendered at,
OpenCV's own ArUco detector, and the intrinsics the calibration views were rendered with.
"""
import math

import cv2
import numpy as np
import pinocchio as pin
import pytest
from facing_poses import facing_random_walk, sample_facing_poses

from urs6_pin.exceptions import InvalidInput, Urs6Error
from urs6_pin.vision import (
    REFINEMENTS,
    Camera,
    CameraStream,
    MarkerDetector,
    PlanarTarget,
    VirtualCamera,
    calibrate_charuco,
    camera_in_base,
    charuco_target,
    facing_angle,
    marker_bits,
    marker_in_camera,
    marker_target,
)

L = 0.04
FACING = np.diag([1.0, -1.0, -1.0])          # marker frame of a marker facing the camera squarely, upright


def rot_err_deg(R1, R2):
    return math.degrees(np.linalg.norm(pin.log3(R1.T @ R2)))


def pos_err_mm(T1, T2):
    return 1e3 * np.linalg.norm(T1.translation - T2.translation)


def marker_corners_cam(T, length=L):
    h = length / 2
    obj = np.array([[-h, h, 0], [h, h, 0], [h, -h, 0], [-h, -h, 0]])
    return obj @ T.rotation.T + T.translation


def tilted(tilt_deg, azimuth_deg=30.0, spin_deg=20.0, p=(0.0, 0.0, 0.55)):
    a = math.radians(azimuth_deg)
    R = pin.exp3(math.radians(tilt_deg) * np.array([math.cos(a), math.sin(a), 0.0])) @ FACING
    return pin.SE3(R @ pin.exp3(np.array([0, 0, math.radians(spin_deg)])), np.array(p))


@pytest.fixture(scope="module")
def cam():
    return Camera.default_webcam()


@pytest.fixture(scope="module")
def vcam(cam):
    return VirtualCamera(cam, seed=7)


# ---------------------------------------------------------------------------------------------- camera


def test_project_matches_distortion_polynomial_written_out(cam):
    rng = np.random.default_rng(1)
    K = [[790.0, 0, 330.0], [0, 810.0, 245.0], [0, 0, 1]]
    k1, k2, p1, p2, k3 = -0.2, 0.08, 0.001, -0.002, 0.01
    c = Camera(K, [k1, k2, p1, p2, k3])
    P = np.c_[rng.uniform(-0.2, 0.2, (50, 2)), rng.uniform(0.4, 1.0, 50)]
    x, y = P[:, 0] / P[:, 2], P[:, 1] / P[:, 2]
    r2 = x * x + y * y
    radial = 1 + k1 * r2 + k2 * r2 ** 2 + k3 * r2 ** 3
    xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x)
    yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y
    uv = np.c_[790 * xd + 330, 810 * yd + 245]
    assert np.abs(c.project(P) - uv).max() < 1e-9
    # and OpenCV's own projection, with the rational model too
    for d in ([k1, k2, p1, p2, k3], [k1, k2, p1, p2], [k1, k2, p1, p2, k3, 0.05, -0.02, 0.01]):
        c = Camera(K, d)
        ref, _ = cv2.projectPoints(P, np.zeros(3), np.zeros(3), c.K, c.dist)
        assert np.abs(c.project(P) - ref.reshape(-1, 2)).max() < 1e-9


def test_undistort_is_the_inverse_of_distort(cam):
    uv = np.random.default_rng(2).uniform((0, 0), cam.size, (500, 2))
    assert np.abs(cam.distort_normalized(cam.undistort_pixels(uv)) - uv).max() < 1e-8


def test_camera_from_fov_and_bad_inputs():
    c = Camera.from_fov(90.0, (640, 480))
    assert c.K[0, 0] == pytest.approx(320.0) and c.K[0, 2] == pytest.approx(319.5)
    for bad in (dict(K=np.eye(2)), dict(K=[[-1, 0, 1], [0, 1, 1], [0, 0, 1]]), dict(dist=[0.1, 0.2, 0.3]),
                dict(dist=[np.nan, 0, 0, 0]), dict(size=(8, 8)), dict(size="640x480")):
        args = dict(K=np.array([[800.0, 0, 320], [0, 800, 240], [0, 0, 1]]), dist=None, size=(640, 480)) | bad
        with pytest.raises(InvalidInput):
            Camera(args["K"], args["dist"], args["size"])
    with pytest.raises(InvalidInput):
        c.project([[0.0, 0.0, -1.0]])
    with pytest.raises(InvalidInput):
        Camera.from_fov(0.5)


def test_marker_in_camera_is_what_a_camera_facing_the_marker_sees():
    """A camera placed 0.5 m out along the marker's face normal, looking back at it with its image x along the
    marker's x (placed from the marker's axes and origin, worked out point by point, not by composing poses),
    sees the marker squarely at (0, 0, 0.5), its top-right corner right of and above the image centre where
    the pinhole puts it; camera_in_base, from that measurement, gives the camera back."""
    rng = np.random.default_rng(3)
    pinhole = Camera([[800.0, 0, 320.0], [0, 800.0, 240.0], [0, 0, 1]])
    for _ in range(5):
        T_B_P = pin.SE3(pin.exp3(rng.normal(size=3)), rng.normal(0, 0.1, 3))
        T_P_M = pin.SE3(pin.exp3(rng.normal(size=3)), rng.normal(0, 0.05, 3))
        R_BM = T_B_P.rotation @ T_P_M.rotation
        origin = T_B_P.rotation @ T_P_M.translation + T_B_P.translation          # the marker centre, base frame
        x, y, z = R_BM[:, 0], R_BM[:, 1], R_BM[:, 2]
        T_B_C = pin.SE3(np.column_stack([x, -y, -z]), origin + 0.5 * z)
        T_C_M = marker_in_camera(T_B_C.homogeneous, T_B_P, T_P_M.homogeneous)
        assert np.allclose(T_C_M.translation, [0.0, 0.0, 0.5], atol=1e-12)
        assert np.allclose(T_C_M.rotation, FACING, atol=1e-12)
        corner = pinhole.project(T_C_M.act(np.array([L / 2, L / 2, 0.0])))[0]
        assert corner == pytest.approx([320.0 + 800.0 * 0.02 / 0.5, 240.0 - 800.0 * 0.02 / 0.5], abs=1e-9)
        assert np.allclose(camera_in_base(T_B_P, T_P_M, T_C_M).homogeneous, T_B_C.homogeneous, atol=1e-12)


def test_pose_samplers_stay_in_the_cone():
    assert math.degrees(facing_angle(tilted(12.0))) == pytest.approx(12.0)
    rng = np.random.default_rng(10)
    poses = sample_facing_poses(rng, 400, distance=0.55, max_angle_deg=30)
    ang = np.degrees([facing_angle(T) for T in poses])
    assert ang.max() <= 30.0 and all(T.translation[2] == 0.55 for T in poses)
    # uniform over the cone's solid angle: P(angle < 15 deg) = (1 - cos 15) / (1 - cos 30) = 0.254
    assert np.mean(ang < 15) == pytest.approx(0.254, abs=0.06)
    walk = facing_random_walk(rng, 100)
    assert max(np.degrees([facing_angle(T) for T in walk])) <= 30.0
    steps = [rot_err_deg(a.rotation, b.rotation) for a, b in zip(walk, walk[1:], strict=False)]
    assert max(steps) < 5.0


# ---------------------------------------------------------------------------------------------- targets, renderer


def test_marker_target_is_a_real_aruco_marker_on_a_72mm_plate():
    t = marker_target()
    assert t.width == pytest.approx(0.072, abs=0.04 / 768) and t.height == t.width      # whole texels
    assert marker_target(plate_size=0.05, texels_per_cell=16).width == pytest.approx(0.05, abs=0.04 / 96)
    img = cv2.resize(t.texture, None, fx=0.125, fy=0.125, interpolation=cv2.INTER_AREA).astype(np.uint8)
    corners, ids, _ = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50)
                                              ).detectMarkers(img)
    assert ids is not None and ids.ravel().tolist() == [0]
    side = np.linalg.norm(corners[0][0][1] - corners[0][0][0]) * 8 * t.width / t.texture.shape[1]
    assert side == pytest.approx(0.04, rel=0.02)
    bits = marker_bits(cv2.aruco.DICT_4X4_50, 0)
    assert bits.shape == (6, 6) and bits[0].sum() == 0 and bits[:, 0].sum() == 0      # black border
    with pytest.raises(InvalidInput):
        marker_target(marker_id=50)
    with pytest.raises(InvalidInput):
        marker_target(marker_length=0.08)


def _dots_target():
    n, side = 1200, 0.06
    tex = np.full((n, n), 220, np.float32)
    yy, xx = np.mgrid[0:n, 0:n]
    X, Y = (xx + 0.5) / n * side - side / 2, side / 2 - (yy + 0.5) / n * side
    centres = [(i * 0.01, j * 0.01) for i in range(-2, 3) for j in range(-2, 3)]
    for cx, cy in centres:
        tex[(X - cx) ** 2 + (Y - cy) ** 2 < 0.001 ** 2] = 30
    return PlanarTarget(tex, side, side), np.array([(cx, cy, 0.0) for cx, cy in centres])


def test_rendered_dots_land_where_project_puts_them(cam):
    """Darkness centroids of 2 mm dots against Camera.project of their centres, distortion included."""
    tgt, centres = _dots_target()
    vc = VirtualCamera(cam, tgt, seed=1)
    rng = np.random.default_rng(4)
    errs = []
    for T in sample_facing_poses(rng, 4, distance=0.45, max_angle_deg=35, lateral=(0.1, 0.07)):
        img = vc.render(T, blur=0.8, noise=0.0).astype(float)
        for u, v in cam.project(centres @ T.rotation.T + T.translation):
            u0, v0 = int(round(u)), int(round(v))
            dark = 220.0 - img[v0 - 7:v0 + 8, u0 - 7:u0 + 8]
            vs, us = np.mgrid[v0 - 7:v0 + 8, u0 - 7:u0 + 8]
            errs.append(((dark * us).sum() / dark.sum() - u, (dark * vs).sum() / dark.sum() - v))
    errs = np.array(errs)
    assert np.abs(errs).max() < 0.03
    assert np.abs(errs.mean(axis=0)).max() < 0.005


def test_rendered_square_has_the_projected_area():
    """A black square seen through a camera without distortion is the quadrilateral of its projected corners:
    its darkness sum (grey levels / contrast) is that area, to the pixel-area integration of the renderer."""
    c = Camera([[700.0, 0, 319.5], [0, 700, 239.5], [0, 0, 1]], None)
    n = 1000
    tex = np.full((n, n), 220, np.float32)
    tex[250:750, 250:750] = 30
    tgt = PlanarTarget(tex, 0.08, 0.08)             # a 40 mm square on an 80 mm plate
    vc = VirtualCamera(c, tgt, seed=1)
    for T in (tilted(0, 0, 0), tilted(25, 70, 10, (0.03, -0.02, 0.5))):
        img = vc.render(T, blur=0.0, noise=0.0).astype(float)
        q = c.project(marker_corners_cam(T, 0.04))
        area = 0.5 * abs(np.dot(q[:, 0], np.roll(q[:, 1], -1)) - np.dot(q[:, 1], np.roll(q[:, 0], -1)))
        box = img[int(q[:, 1].min()) - 3:int(q[:, 1].max()) + 4, int(q[:, 0].min()) - 3:int(q[:, 0].max()) + 4]
        assert ((220.0 - box) / 190.0).sum() == pytest.approx(area, rel=5e-4)


def test_render_is_deterministic_and_has_the_requested_noise_and_lighting(cam):
    T = tilted(10)
    a, b = VirtualCamera(cam, seed=3), VirtualCamera(cam, seed=3)
    img = a.render(T)
    assert np.array_equal(img, b.render(T))
    assert not np.array_equal(img, a.render(T))                      # the generator moved on
    assert img.dtype == np.uint8 and img.shape == (480, 640)
    plain = PlanarTarget(np.full((64, 64), 100.0, np.float32), 0.3, 0.3)
    flat = VirtualCamera(cam, plain, seed=0, background=np.full((480, 640), 100.0, np.float32))
    Tf = pin.SE3(FACING, np.array([0, 0, 0.3]))
    noisy = flat.render(Tf, blur=0.0, noise=4.0).astype(float)
    assert noisy.std() == pytest.approx(4.0, rel=0.03) and noisy.mean() == pytest.approx(100.0, abs=0.05)
    lit = flat.render(Tf, blur=0.0, noise=0.0, gain=1.2, offset=5.0, gradient=(0.5, 0.0)).astype(float)
    # gain 1.2 times (1 + 0.5 x), x from -1/2 at the left edge to +1/2 at the right, plus 5
    assert lit[:, 0].mean() == pytest.approx(100 * 1.2 * (1 - 0.5 * 0.5 * 639 / 640) + 5, abs=0.6)
    assert lit[:, -1].mean() == pytest.approx(100 * 1.2 * (1 + 0.5 * 0.5 * 639 / 640) + 5, abs=0.6)


def test_texture_cache_follows_the_target_object(cam):
    """Targets made and dropped in turn (their ids get reused) each show their own texture."""
    vc = VirtualCamera(cam, seed=0)
    T = pin.SE3(FACING, np.array([0, 0, 0.3]))
    for level in (50.0, 200.0, 120.0):
        img = vc.render(T, PlanarTarget(np.full((64, 64), level, np.float32), 0.3, 0.3), blur=0.0, noise=0.0)
        assert img[240, 320] == level


def test_render_refuses_impossible_poses_and_shows_nothing_outside_the_view(cam, vcam):
    with pytest.raises(InvalidInput, match="faces away"):
        vcam.render(pin.SE3(np.eye(3), np.array([0, 0, 0.5])))
    with pytest.raises(InvalidInput, match="behind"):
        vcam.render(pin.SE3(np.eye(3), np.array([0, 0, -0.5])))
    with pytest.raises(InvalidInput):
        vcam.render(tilted(0), blur=-1)
    away = vcam.render(pin.SE3(FACING, np.array([1.0, 0, 0.5])), noise=0.0)
    assert np.abs(away.astype(float) - cv2.GaussianBlur(vcam.background, (0, 0), 0.8)).max() <= 0.6
    assert MarkerDetector(cam).estimate(away) is None


# ---------------------------------------------------------------------------------------------- detection


def test_refined_corners_land_on_the_projected_corners(cam, vcam):
    rng = np.random.default_rng(5)
    det = MarkerDetector(cam)
    cv_det = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50))
    for T in sample_facing_poses(rng, 5):
        img = vcam.render(T, blur=0.8, noise=1.0)
        truth = cam.project(marker_corners_cam(T))
        det.reset()
        assert det.estimate(img) is not None
        assert np.abs(det.last.corners - truth).max() < 0.06
        corners, ids, _ = cv_det.detectMarkers(img)                 # OpenCV alone, pixel-level corners
        assert ids.ravel().tolist() == [0] and np.abs(corners[0][0] - truth).max() < 1.5


def _errors(det, poses, images, reset_each):
    pe, re = [], []
    for T, img in zip(poses, images, strict=True):
        if reset_each:
            det.reset()
        E = det.estimate(img)
        assert E is not None
        pe.append(pos_err_mm(E, T))
        re.append(rot_err_deg(E.rotation, T.rotation))
    return np.array(pe), np.array(re)


def test_first_detection_accuracy_over_random_poses(cam, vcam):
    """60 poses at 0.55 m within 30 deg of facing the camera, blur 0.8 px, noise 3 grey levels (the issue's
    targets; benchmarks/bench_vision.py runs 200+)."""
    poses = sample_facing_poses(np.random.default_rng(6), 60)
    images = [vcam.render(T, blur=0.8, noise=3.0) for T in poses]
    det = MarkerDetector(cam)
    pe, re = _errors(det, poses, images, reset_each=True)
    assert np.median(pe) <= 1.0 and np.median(re) <= 0.4
    assert np.percentile(pe, 95) <= 3.0 and np.percentile(re, 95) <= 1.5
    assert np.mean(re > 5.0) <= 0.02
    assert det.stats.full_frame == 60 and det.stats.windowed == 0


def test_tracking_accuracy_and_window(cam, vcam):
    poses = facing_random_walk(np.random.default_rng(7), 60)
    images = [vcam.render(T, blur=0.8, noise=3.0) for T in poses]
    det = MarkerDetector(cam)
    pe, re = _errors(det, poses, images, reset_each=False)
    assert np.median(pe) <= 1.0 and np.median(re) <= 0.4
    assert np.percentile(pe, 95) <= 3.0 and np.percentile(re, 95) <= 1.5
    assert re.max() <= 5.0                                          # no flip
    assert det.stats.windowed == 59 and det.stats.window_misses == 0 and det.stats.full_frame == 1
    assert rot_err_deg(poses[0].rotation, poses[-1].rotation) > 2.0    # the walk went somewhere


def test_accuracy_does_not_depend_on_lighting(cam):
    """Dim, offset and unevenly lit: the half-way crossing of each edge profile does not move."""
    vc = VirtualCamera(cam, seed=12)
    poses = sample_facing_poses(np.random.default_rng(13), 12)
    det = MarkerDetector(cam)
    for light in (dict(), dict(gain=0.45, offset=25.0, gradient=(0.8, -0.5))):
        images = [vc.render(T, blur=0.8, noise=3.0, **light) for T in poses]
        pe, re = _errors(det, poses, images, reset_each=True)
        assert np.median(pe) < 0.3 and np.median(re) < 0.3 and re.max() < 1.5


@pytest.fixture(scope="module")
def ambiguous_view(cam, vcam):
    """A view whose two IPPE solutions stay two distinct minima after refinement on all points."""
    T = tilted(12.0, azimuth_deg=40.0, spin_deg=10.0, p=(0.02, 0.01, 0.55))
    img = vcam.render(T, blur=0.8, noise=3.0)
    det = MarkerDetector(cam, inner_points=False, flip_ratio=math.inf)
    E = det.estimate(img)
    o = det.last
    wrong = o.candidates[1 - o.chosen]
    assert rot_err_deg(E.rotation, T.rotation) < 1.0
    assert rot_err_deg(wrong.rotation, T.rotation) > 10.0           # the flipped solution
    assert max(o.errors) < det.max_reprojection_px                  # ... still explains the image
    return T, img, wrong, o.errors


def test_the_reference_pose_picks_the_ippe_solution(cam, ambiguous_view):
    T, img, wrong, _ = ambiguous_view
    det = MarkerDetector(cam, inner_points=False, flip_ratio=math.inf)
    assert rot_err_deg(det.estimate(img, prior=wrong).rotation, wrong.rotation) < 1.0
    assert det.stats.ambiguous == 1
    # tracking: the previous (flipped) estimate keeps picking its solution; reset() lets the image decide
    assert rot_err_deg(det.estimate(img).rotation, wrong.rotation) < 1.0
    assert det.stats.windowed == 1 and det.stats.ambiguous == 2
    det.reset()
    assert rot_err_deg(det.estimate(img).rotation, T.rotation) < 1.0
    assert det.stats.windowed == 1 and det.stats.full_frame == 2
    assert rot_err_deg(det.estimate(img, prior=T).rotation, T.rotation) < 1.0


def test_a_much_worse_solution_is_not_kept_by_the_reference(cam, ambiguous_view):
    T, img, wrong, errors = ambiguous_view
    ratio = max(errors) / min(errors)
    assert ratio > 1.5
    det = MarkerDetector(cam, inner_points=False, flip_ratio=0.9 * ratio)
    assert rot_err_deg(det.estimate(img, prior=wrong).rotation, T.rotation) < 1.0
    assert det.stats.flip_switches == 1 and det.stats.ambiguous == 0


def _folded_marker(T, fold_deg):
    """The marker plate folded along its vertical centre line, each half turned by fold_deg about it."""
    full = marker_target()
    n = full.texture.shape[1]
    halves = [PlanarTarget(full.texture[:, :n // 2], full.width / 2, full.height),
              PlanarTarget(full.texture[:, n // 2:], full.width / 2, full.height)]
    a, w4 = math.radians(fold_deg), full.width / 4
    poses = [T * pin.SE3(pin.exp3(np.array([0, s * a, 0])), np.array([-s * w4 * math.cos(a), 0, w4 * math.sin(a)]))
             for s in (1, -1)]
    return poses, halves


def test_reprojection_error_check_rejects_a_bent_marker(cam):
    T = tilted(20, p=(0.01, 0.0, 0.55))
    vcam = VirtualCamera(cam, seed=11)
    flat = vcam.render(*_folded_marker(T, 0.0), blur=0.8, noise=3.0)
    bent = vcam.render(*_folded_marker(T, 12.0), blur=0.8, noise=3.0)      # 24 deg between the halves
    det = MarkerDetector(cam)
    assert det.estimate(flat) is not None and det.last.reprojection_px < 0.1
    assert pos_err_mm(det.last.pose, T) < 1.0
    det.reset()
    assert det.estimate(bent) is None
    assert det.stats.rejected == 1 and det.last.accepted is False and det.last.reprojection_px > 0.33
    assert det.estimate(flat) is not None and det.stats.full_frame == 3     # no tracking after a rejection
    strict = MarkerDetector(cam, max_reprojection_px=0.3 * det.last.reprojection_px)
    assert strict.estimate(flat) is None and strict.stats.rejected == 1
    # four corners cannot see the fold: only the inner edges do
    corners_only = MarkerDetector(cam, refinement="apriltag_fixed", inner_points=False)
    assert corners_only.estimate(bent) is not None and corners_only.last.reprojection_px < 0.3


def test_no_marker_or_another_marker_gives_none(cam, vcam):
    other = VirtualCamera(cam, marker_target(marker_id=3), seed=2)
    img = other.render(tilted(10))
    det = MarkerDetector(cam, marker_id=0)
    assert det.estimate(img) is None and det.stats.not_found == 1
    assert MarkerDetector(cam, marker_id=3).estimate(img) is not None
    assert det.estimate(vcam.background.astype(np.uint8)) is None and det.stats.not_found == 2


def test_detector_bad_inputs(cam):
    det = MarkerDetector(cam)
    for bad in (np.zeros((480, 640, 3), np.uint8), np.zeros((480, 640), np.float32), np.zeros((240, 320), np.uint8)):
        with pytest.raises(InvalidInput):
            det.estimate(bad)
    with pytest.raises(InvalidInput):
        det.estimate(np.zeros((480, 640), np.uint8), prior=np.eye(3))
    for kw in (dict(refinement="magic"), dict(window_scale=1.2), dict(marker_length=0.0),
               dict(max_reprojection_px=0.0), dict(flip_ratio=0.5), dict(marker_id=99)):
        with pytest.raises(InvalidInput):
            MarkerDetector(cam, **kw)


def test_every_refinement_setting_finds_the_pose(cam, vcam):
    T = tilted(15, p=(0.01, -0.01, 0.55))
    img = vcam.render(T, blur=0.8, noise=3.0)
    for ref in REFINEMENTS:
        for inner in (False, True):
            E = MarkerDetector(cam, refinement=ref, inner_points=inner, max_reprojection_px=3.0).estimate(img)
            assert E is not None and pos_err_mm(E, T) < 20.0 and rot_err_deg(E.rotation, T.rotation) < 10.0


def test_apriltag_corners_sit_half_a_pixel_off(cam, vcam):
    """OpenCV's AprilTag refinement puts pixel centres at (0.5, 0.5); "apriltag_fixed" takes it off."""
    rng = np.random.default_rng(8)
    off, fixed = [], []
    for T in sample_facing_poses(rng, 3):
        img = vcam.render(T, blur=0.8, noise=1.0)
        truth = cam.project(marker_corners_cam(T))
        for ref, out in (("apriltag", off), ("apriltag_fixed", fixed)):
            det = MarkerDetector(cam, refinement=ref, inner_points=False)
            det.estimate(img)
            out.append(det.last.corners - truth)
    assert np.allclose(np.mean(off, axis=(0, 1)), 0.5, atol=0.1)
    assert np.abs(np.mean(fixed, axis=(0, 1))).max() < 0.1


# ---------------------------------------------------------------------------------------------- calibration


def test_charuco_calibration_recovers_the_rendering_camera():
    board = cv2.aruco.CharucoBoard((7, 5), 0.03, 0.022, cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50))
    tgt, T_target_board = charuco_target(board, texels_per_square=256)
    true = Camera([[812.0, 0, 324.0], [0, 806.0, 236.0], [0, 0, 1]], [-0.12, 0.09, 0.0008, -0.0005, 0.0])
    vc = VirtualCamera(true, tgt, seed=2, supersampling=2)
    views, k = [], 0
    for gx in (-1, 0, 1):                          # the board swept over the image, tilted 35 deg outwards
        for gy in (-1, 0, 1):
            ax = math.atan2(gy, gx) + math.pi / 2 if (gx or gy) else 0.3
            tilt = math.radians(35 if (gx or gy) else 17) * (1 if k % 2 else -1)
            R = pin.exp3(tilt * np.array([math.cos(ax), math.sin(ax), 0])) @ FACING @ pin.exp3(
                np.array([0, 0, 0.15 * (k - 4)]))
            views.append(vc.render(pin.SE3(R, np.array([gx * 0.085, gy * 0.06, 0.4])), blur=0.7, noise=2.0))
            k += 1
    cam, rms = calibrate_charuco(views, board, flags=cv2.CALIB_FIX_K3)
    assert rms < 0.1
    # measured: f within 0.03 %, principal point 0.7 px, displacement field 0.03 px, k1 0.002
    assert cam.K[0, 0] == pytest.approx(812.0, rel=0.002) and cam.K[1, 1] == pytest.approx(806.0, rel=0.002)
    assert cam.K[0, 2] == pytest.approx(324.0, abs=2.0) and cam.K[1, 2] == pytest.approx(236.0, abs=2.0)
    # distortion: the same displacement field (px, at the true focal length) where the views saw the board
    xy = np.stack(np.meshgrid(np.linspace(-0.35, 0.35, 15), np.linspace(-0.27, 0.27, 11)), -1).reshape(-1, 2)
    disp_true = true.distort_normalized(xy) - (xy * [812.0, 806.0] + [324.0, 236.0])
    disp_est = (cam.distort_normalized(xy) - (xy * cam.K[[0, 1], [0, 1]] + cam.K[[0, 1], [2, 2]])) * (
        np.array([812.0, 806.0]) / cam.K[[0, 1], [0, 1]])
    assert np.abs(disp_est - disp_true).max() < 0.2
    assert cam.dist[0] == pytest.approx(-0.12, abs=0.005)
    with pytest.raises(InvalidInput, match="views"):
        calibrate_charuco(views[:2], board)
    with pytest.raises(InvalidInput):
        calibrate_charuco([views[0], views[1][:100]], board)
    assert T_target_board.rotation[2, 2] == -1.0


# ---------------------------------------------------------------------------------------------- real camera


def test_camera_stream_refuses_a_missing_device():
    with pytest.raises(InvalidInput, match="cannot open"):
        CameraStream(57)


def test_camera_stream_frames_from_a_video_file(tmp_path, cam, vcam):
    """Frames written as MJPG and read back through cv2.VideoCapture give the poses they were rendered at."""
    poses = facing_random_walk(np.random.default_rng(9), 5)
    path = str(tmp_path / "marker.avi")
    w = cv2.VideoWriter(path, cv2.VideoWriter_fourcc(*"MJPG"), 30, cam.size)
    if not w.isOpened():
        pytest.skip("no MJPG writer in this OpenCV build")
    for T in poses:
        w.write(cv2.cvtColor(vcam.render(T), cv2.COLOR_GRAY2BGR))
    w.release()
    det = MarkerDetector(cam)
    with CameraStream(path, size=cam.size) as stream:
        frames = list(stream)
        assert stream.read() is None
    assert len(frames) == 5 and frames[0].shape == (480, 640) and frames[0].dtype == np.uint8
    for T, f in zip(poses, frames, strict=True):
        E = det.estimate(f)
        assert E is not None and pos_err_mm(E, T) < 3.0
    with CameraStream(path, size=(320, 240)) as wrong, pytest.raises(Urs6Error, match="requested"):
        wrong.read()
