"""Kinematic calibration (urs6_pin.calibration, issue 18) without the simulator: the parametrisation and its
gauge, the measurement model's Jacobian against central differences, the identification on ideal and on
corrupted measurements of a robot built with errors, the pose selection, and calibrate() on a kinematic robot.

The truth is independent of the identification's own model: the robot as built is
``design_with_build_errors`` (its own Design, gauge and home), its platform poses come from the model's DKP
(``urs6_pin.forward_kinematics`` on that Design), the camera sees ``T_C_M = T_B_C^-1 T_B_P T_P_M``.
"""
import math

import numpy as np
import pinocchio as pin
import pytest

import urs6_pin as u
from urs6_pin import calibration as cal
from urs6_pin.calibration import lie
from urs6_pin.calibration.identification import identify
from urs6_pin.calibration.parameters import BLOCKS, ParameterLayout
from urs6_pin.calibration.prediction import pose_errors, predict
from urs6_pin.exceptions import CalibrationError
from urs6_pin.robot import Robot, angles_to_counts

EXACT = cal.NoiseModel(sigma_position=1e-9, sigma_rotation=1e-9, counts_per_turn=None)   # "the data are exact"


def look_at(position, target, down):
    z = target - position
    z /= np.linalg.norm(z)
    y = down - (down @ z) * z
    y /= np.linalg.norm(y)
    return pin.SE3(np.column_stack([np.cross(y, z), y, z]), position.copy())


def camera_pose(design, distance=0.55, elevation_deg=15.0):
    """The vision scene's camera (controllers.scenarios.vision_scene.default_scene), base frame: facing the
    marker at home from ``distance``, ``elevation_deg`` above its normal, image y along -y_B."""
    M = design.home * design.marker.pose
    n = M.rotation[:, 2]
    up = np.array([0.0, 1.0, 0.0])
    side = up - (up @ n) * n
    side /= np.linalg.norm(side)
    e = math.radians(elevation_deg)
    return look_at(M.translation + distance * (math.cos(e) * n + math.sin(e) * side), M.translation, -up)


def true_camera(design):
    """The camera as placed: 3 mm and 1.5 deg off the nominal placement."""
    return camera_pose(design) * pin.SE3(pin.exp3(np.radians([1.0, -0.8, 0.7])), np.array([0.002, -0.001, 0.0025]))


def ideal_measurements(true, camera, theta, guesses):
    """The marker in the camera of the robot ``true`` at motor angles ``theta``: the model's DKP of that Design."""
    return [camera.actInv(u.forward_kinematics(true, th, guess=g) * true.marker.pose) for th, g in zip(theta, guesses)]


@pytest.fixture(scope="module")
def nominal():
    return u.Design.default()


@pytest.fixture(scope="module")
def built(nominal):
    return cal.design_with_build_errors(nominal, 3)


@pytest.fixture(scope="module")
def selection(nominal):
    return cal.select_poses(nominal, camera_pose(nominal), n_poses=36, n_holdout=8)


# ------------------------------------------------------------------------------------------------------ lie
def test_so3_maps_match_pinocchio_and_finite_differences():
    rng = np.random.default_rng(0)
    for angle in (0.0, 1e-7, 1e-3, 0.09, 0.11, 1.0, 3.0):
        w = rng.normal(size=3)
        w *= angle / max(np.linalg.norm(w), 1e-300)
        assert np.allclose(lie.exp(w), pin.exp3(w), atol=1e-15)
        assert np.allclose(lie.log(lie.exp(w)), w, atol=1e-13)
        # right Jacobian: exp(w + dw) = exp(w) exp(Jr dw), central differences
        Jr = lie.right_jacobian(w)
        num = np.column_stack([pin.log3(lie.exp(w).T @ lie.exp(w + 1e-6 * e)) - pin.log3(lie.exp(w).T @ lie.exp(w - 1e-6 * e))
                               for e in np.eye(3)]) / 2e-6
        assert np.allclose(Jr, num, atol=1e-8)
        assert np.allclose(lie.right_jacobian_inverse(w) @ Jr, np.eye(3), atol=1e-12)
        assert np.allclose(lie.left_jacobian(w), lie.exp(w) @ Jr, atol=1e-12)
    # near pi the log keeps its angle and axis
    w = np.array([0.0, 3.1415, 0.0])
    assert np.allclose(lie.log(lie.exp(w)), w, atol=1e-9)
    # batched
    W = rng.normal(size=(4, 5, 3))
    assert np.allclose(lie.exp(W)[2, 3], pin.exp3(W[2, 3]), atol=1e-15)


# ------------------------------------------------------------------------------------------- parameters
def test_parameters_represent_the_robot_as_built_exactly(nominal, built):
    """The built robot's Design -> parameters -> Design gives it back, b0 and home included: the
    parametrisation and the gauge are those of design_with_build_errors."""
    L = ParameterLayout(nominal, camera_pose(nominal))
    x = L.vector_of_design(built, camera_pose(nominal))
    assert np.abs(L.gauge_constraints() @ x).max() < 1e-15      # the built robot is in the gauge already
    back = L.to_design(x)
    for name in ("a", "u", "b0", "h", "c_platform"):
        assert np.abs(getattr(back, name) - getattr(built, name)).max() < 1e-12, name
    assert np.abs(back.home.homogeneous - built.home.homogeneous).max() < 1e-12
    assert np.abs(back.marker.pose.homogeneous - built.marker.pose.homogeneous).max() < 1e-12
    assert np.allclose(L.vector_of_design(back, camera_pose(nominal)), x, atol=1e-12)
    assert np.array_equal(back.limits.theta, nominal.limits.theta)           # the stop angles stay nominal
    assert np.abs(x[slice(*BLOCKS["phi"])]).max() > 1e-4                      # and the phases carry the errors


def test_align_is_the_gauge_of_build_errors_and_changes_no_measurement(nominal, selection):
    """align() moves a vector to the gauge (12 conditions to rounding), leaves every predicted marker pose as it
    was, and gives the same Design as build_errors.align_gauge of the unaligned one."""
    cam = camera_pose(nominal)
    L = ParameterLayout(nominal, cam)
    rng = np.random.default_rng(1)
    x = rng.normal(size=78) * L.scales
    x[:18] += np.tile([0.002, -0.001, 0.003], 6)              # the base moved by a few mm ...
    x[48:66] += np.tile([0.001, 0.0, -0.002], 6)               # ... and the platform's frame
    xa = L.align(x)
    assert np.abs(L.gauge_constraints() @ x).max() > 1e-3
    assert np.abs(L.gauge_constraints() @ xa).max() < 1e-14
    assert np.allclose(L.align(xa), xa, atol=1e-13)
    R0 = np.array([p.rotation for p in selection.poses])
    p0 = np.array([p.translation for p in selection.poses])
    a, b = predict(L, x, selection.theta, R0, p0), predict(L, xa, selection.theta, R0, p0)
    assert a.ok.all() and b.ok.all()
    assert np.abs(a.t_CM - b.t_CM).max() < 1e-12 and np.abs(a.R_CM - b.R_CM).max() < 1e-12
    theirs = cal.align_gauge(L.to_design(x), nominal)
    ours = L.to_design(xa)
    for name in ("a", "u", "b0", "h", "c_platform"):
        assert np.abs(getattr(theirs, name) - getattr(ours, name)).max() < 1e-12, name
    assert np.abs(theirs.home.homogeneous - ours.home.homogeneous).max() < 1e-11


def test_axial_offset_other_than_nominal_is_refused_naming_the_leg(nominal):
    L = ParameterLayout(nominal, camera_pose(nominal))
    a = np.array(nominal.a)
    a[2] += 1e-3 * nominal.u[2]
    with pytest.raises(u.InvalidInput, match=r"leg 3 \(index 2\).*axial offset"):
        L.vector(a, nominal.u, nominal.b0, nominal.h, nominal.c_platform, camera_pose(nominal), nominal.marker.pose)


# -------------------------------------------------------------------------------------- measurement model
def test_prediction_jacobian_matches_central_differences(nominal, selection):
    """de/dx (all 78 parameters) and de/dtheta, through the DKP, against central differences of the whole
    chain, at a parameter vector away from nominal and measurements away from the prediction."""
    L = ParameterLayout(nominal, camera_pose(nominal))
    rng = np.random.default_rng(2)
    x = rng.normal(size=78) * L.scales * 2
    k = slice(0, 5)
    th = selection.theta[k]
    R0 = np.array([p.rotation for p in selection.poses[k]])
    p0 = np.array([p.translation for p in selection.poses[k]])
    pr = predict(L, x, th, R0, p0, jacobian=True)
    assert pr.ok.all()
    Rm = pr.R_CM @ lie.exp(rng.normal(size=(5, 3)) * 0.02)
    tm = pr.t_CM + rng.normal(size=(5, 3)) * 2e-3
    e, J, Jth = pose_errors(pr, Rm, tm, jacobian=True)

    def err(xx, tt):
        return pose_errors(predict(L, xx, tt, pr.R, pr.p), Rm, tm)

    num = np.empty_like(J)
    for j in range(78):
        h = 1e-4 * L.scales[j]
        dx = np.zeros(78)
        dx[j] = h
        num[:, :, j] = (err(x + dx, th) - err(x - dx, th)) / (2 * h)
    rel = np.abs(num - J).max(axis=(0, 1)) / np.abs(num).max(axis=(0, 1))
    assert rel.max() < 1e-6, (L.names()[int(np.argmax(rel))], rel.max())
    numt = np.empty_like(Jth)
    for j in range(6):
        dt = np.zeros(6)
        dt[j] = 1e-6
        numt[:, :, j] = (err(x, th + dt) - err(x, th - dt)) / 2e-6
    assert np.abs(numt - Jth).max() < 1e-6 * np.abs(numt).max()


def test_predicted_platform_poses_are_the_model_dkp(nominal, built, selection):
    """The calibration's own DKP on the built robot's parameters lands where urs6_pin.forward_kinematics of
    the built Design does."""
    cam = camera_pose(nominal)
    L = ParameterLayout(nominal, cam)
    x = L.vector_of_design(built, cam)
    R0 = np.array([p.rotation for p in selection.poses])
    p0 = np.array([p.translation for p in selection.poses])
    pr = predict(L, x, selection.theta, R0, p0)
    assert pr.ok.all()
    for k, (th, g) in enumerate(zip(selection.theta, selection.poses)):
        T = u.forward_kinematics(built, th, guess=g)
        assert np.abs(T.translation - pr.p[k]).max() < 1e-11
        assert np.abs(T.rotation - pr.R[k]).max() < 1e-11


# -------------------------------------------------------------------------------------------- identification
def test_ideal_measurements_recover_the_built_robot(nominal, built, selection):
    """Ideal data and a noise model that says so: every one of the 66 gauge-free parameters identifiable, and
    the built robot recovered parameter by parameter (gauge convention applied), its camera and its marker."""
    cam = true_camera(nominal)
    meas = ideal_measurements(built, cam, selection.theta, selection.poses)
    idf = identify(nominal, selection.theta, meas, guesses=selection.poses, noise=EXACT)
    assert idf.n_kept == 66 and not idf.dropped
    x_true = idf.layout.vector_of_design(built, cam)
    err = np.abs(idf.x - x_true)
    assert err.max() < 1e-6, (idf.layout.names()[int(np.argmax(err))], err.max())
    assert err[:66].max() < 1e-8
    got = idf.design()
    for name in ("a", "u", "b0", "h", "c_platform"):
        assert np.abs(getattr(got, name) - getattr(built, name)).max() < 1e-8, name
    assert np.abs(got.home.homogeneous - built.home.homogeneous).max() < 1e-7
    assert np.abs(idf.camera.homogeneous - cam.homogeneous).max() < 1e-7
    assert idf.errors_after[:, :3].max() < 1e-9 and idf.errors_before[:, :3].max() > 1e-3


def test_realistic_noise_model_drops_the_crank_distal_trade_offs(nominal, built, selection):
    """With 0.4 mm / 0.35 deg per image and the encoders' quantisation, 12 directions are below the
    threshold: two per leg, each mixing a leg's distal length or axis tilt with motor points; the ideal data are
    still predicted at the held-out poses to far below the noise, and what is identified is recovered to a
    small fraction of its standard deviation."""
    cam = true_camera(nominal)
    meas = ideal_measurements(built, cam, selection.theta, selection.poses)
    idf = identify(nominal, selection.theta, meas, frames=5, guesses=selection.poses)
    assert idf.n_kept == 54 and len(idf.dropped) == 12
    assert all(d.singular_value < idf.threshold for d in idf.dropped)
    for d in idf.dropped:
        names = " ".join(n for n, _ in d.components[:3])
        assert "distal length h" in names or "axis.2" in names, str(d)
    assert idf.singular_values[idf.n_kept - 1] >= idf.threshold > idf.singular_values[idf.n_kept]
    # recovered in the identified directions: well below the fit's own standard deviation
    # (the covariance's column space, in scaled units, is the identified subspace)
    x_true = idf.layout.vector_of_design(built, cam)
    y = (idf.x - x_true) / idf.layout.scales
    kept = np.linalg.svd(idf.covariance / np.outer(idf.layout.scales, idf.layout.scales))[0][:, :idf.n_kept]
    assert np.abs(kept.T @ y).max() < 0.02                      # noise-free data: 2 % of one build tolerance
    # held-out poses: the marker where the built robot puts it
    th_h, g_h = selection.holdout_theta, selection.holdout
    truth = ideal_measurements(built, cam, th_h, g_h)
    pred = idf.predict_marker(th_h, g_h)
    ep = max(np.linalg.norm(p.translation - t.translation) for p, t in zip(pred, truth))
    er = max(np.linalg.norm(pin.log3(p.rotation.T @ t.rotation)) for p, t in zip(pred, truth))
    assert ep < 30e-6 and er < math.radians(0.02)
    # the nominal model does far worse there
    before = idf.predict_marker(th_h, g_h, before=True)
    assert max(np.linalg.norm(p.translation - t.translation) for p, t in zip(before, truth)) > 0.5e-3


def test_a_camera_prior_pins_the_base_frame(nominal, built, selection):
    """The base frame is seen only through the legs: with ideal data the home pose in it is off by what the
    dropped directions hold (a few tenths of a mm); the camera's place in the base known independently (a
    marker on the base) removes most of it."""
    cam = true_camera(nominal)
    meas = ideal_measurements(built, cam, selection.theta, selection.poses)
    free = identify(nominal, selection.theta, meas, frames=5, guesses=selection.poses)
    pinned = identify(nominal, selection.theta, meas, frames=5, guesses=selection.poses,
                      camera_prior=(cam, 5e-5, math.radians(0.02)))

    def home_error(idf):
        return np.linalg.norm(idf.design().home.translation - built.home.translation)

    assert pinned.n_kept > free.n_kept
    assert home_error(pinned) < 0.1e-3 and home_error(free) > 3 * home_error(pinned)
    assert np.linalg.norm(pinned.camera.actInv(cam).translation) < 0.01e-3
    sd_free, sd_pinned = free.platform_pose_std()[0], pinned.platform_pose_std()[0]
    assert sd_pinned.max() < 0.6 * sd_free.max()
    with pytest.raises(u.InvalidInput, match=r"camera_prior must be \(pose, sigma_position, sigma_rotation\)"):
        identify(nominal, selection.theta, meas, camera_prior=(cam, 1e-4))


def noisy(meas, rng, sp=0.1e-3, sr=math.radians(0.1)):
    return [pin.SE3(m.rotation @ pin.exp3(rng.normal(size=3) * sr), m.translation + rng.normal(size=3) * sp)
            for m in meas]


def test_outliers_are_rejected_and_do_not_move_the_fit(nominal, built, selection):
    cam = true_camera(nominal)
    rng = np.random.default_rng(4)
    meas = noisy(ideal_measurements(built, cam, selection.theta, selection.poses), rng)
    noise = cal.NoiseModel(0.1e-3, math.radians(0.1))
    wild = [3, 17, 29]
    bad = list(meas)
    for k in wild:
        bad[k] = pin.SE3(pin.exp3(np.radians([4.0, -3.0, 2.0])), np.array([0.01, -0.006, 0.02])) * meas[k]
    robust = identify(nominal, selection.theta, bad, guesses=selection.poses, noise=noise)
    assert np.flatnonzero(~robust.inliers).tolist() == wild
    # the same answer as without those poses at all (to a small fraction of its standard deviation)
    keep = [k for k in range(len(meas)) if k not in wild]
    clean = identify(nominal, selection.theta[keep], [meas[k] for k in keep],
                     guesses=[selection.poses[k] for k in keep], noise=noise)
    assert clean.inliers.all()
    z = np.abs(robust.x - clean.x) / np.maximum(clean.std, 1e-12)
    assert z[:66].max() < 0.05
    assert robust.variance_factor == pytest.approx(clean.variance_factor, rel=0.05)


def test_too_many_outliers_are_refused(nominal, built, selection):
    cam = true_camera(nominal)
    meas = ideal_measurements(built, cam, selection.theta, selection.poses)
    rng = np.random.default_rng(5)
    bad = [pin.SE3(pin.exp3(rng.normal(size=3) * 0.1), rng.normal(size=3) * 0.02) * m if k % 3 == 0 else m
           for k, m in enumerate(meas)]
    with pytest.raises(CalibrationError, match=r"poses disagree with the model"):
        identify(nominal, selection.theta, bad, guesses=selection.poses)


@pytest.mark.parametrize("wrong", ["constant", "inverted", "other body"])
def test_a_wrong_marker_is_refused_naming_the_residual(nominal, built, selection, wrong):
    """Measurements that no parameter explains: a marker that does not move (on the base), the inverse
    transform (T_M_C), a marker that follows the platform's position but not its rotation."""
    cam = true_camera(nominal)
    meas = ideal_measurements(built, cam, selection.theta, selection.poses)
    if wrong == "constant":
        meas = [meas[0]] * len(meas)
    elif wrong == "inverted":
        meas = [m.inverse() for m in meas]
    else:
        meas = [pin.SE3(meas[0].rotation, m.translation) for m in meas]
    with pytest.raises(CalibrationError, match=r"times the assumed noise|beyond 8 times a build's errors") as e:
        identify(nominal, selection.theta, meas, guesses=selection.poses)
    assert "mm" in str(e.value) and "marker length" not in str(e.value)


def test_a_wrong_marker_length_is_refused_naming_it(nominal, built, selection):
    """A camera that assumes a marker 5 % larger scales every translation it reports by 1.05: a robot 5 %
    larger explains that exactly, so the residuals are no help; the change of the geometry is."""
    cam = true_camera(nominal)
    meas = [pin.SE3(m.rotation, 1.05 * m.translation)
            for m in ideal_measurements(built, cam, selection.theta, selection.poses)]
    with pytest.raises(CalibrationError, match=r"every crank \+4\.\d+ % longer.*marker length") as e:
        identify(nominal, selection.theta, meas, guesses=selection.poses)
    assert "0.04 m" in str(e.value)
    # 2 % is caught too; the built robot's own crank errors are not taken for it (the other tests)
    meas = [pin.SE3(m.rotation, 1.02 * m.translation)
            for m in ideal_measurements(built, cam, selection.theta, selection.poses)]
    with pytest.raises(CalibrationError, match=r"marker length"):
        identify(nominal, selection.theta, meas, guesses=selection.poses)


def test_too_few_poses_are_refused(nominal, built, selection):
    cam = true_camera(nominal)
    meas = ideal_measurements(built, cam, selection.theta[:12], selection.poses[:12])
    with pytest.raises(CalibrationError, match=r"12 measured poses, at least 20"):
        identify(nominal, selection.theta[:12], meas, guesses=selection.poses[:12])


# ---------------------------------------------------------------------------------------------------- poses
def test_selected_poses_are_feasible_seen_and_more_informative_than_random(nominal):
    cam = camera_pose(nominal)
    cand = cal.candidate_poses(nominal, cam, n=400, seed=7)
    assert 0.7 * 400 < len(cand) <= 400
    sel = cal.select_poses(nominal, cam, n_poses=30, n_holdout=6, candidates=cand)
    again = cal.select_poses(nominal, cam, n_poses=30, n_holdout=6, candidates=cand)
    assert np.array_equal(sel.theta, again.theta)                     # deterministic
    assert sorted(sel.order) == sorted([("fit", i) for i in range(30)] + [("holdout", j) for j in range(6)])
    home = nominal.home
    for P, th in zip(sel.poses + sel.holdout, np.vstack([sel.theta, sel.holdout_theta])):
        assert np.linalg.norm(P.translation - home.translation) <= 0.05 + 1e-12
        assert np.linalg.norm(pin.log3(home.rotation.T @ P.rotation)) <= math.radians(20 * 1.5)
        assert np.allclose(u.inverse_kinematics(nominal, P), th, atol=1e-12)
        M = cam.actInv(P * nominal.marker.pose)
        assert math.degrees(cal.poses._facing_and_view(cam, P.rotation[None], P.translation[None],
                                                       nominal.marker.pose)[0][0]) <= 40.0
        assert M.translation[2] > 0.3                                  # in front of the camera
    # the greedy D-optimal set against random sets of the same size from the same candidates
    L = ParameterLayout(nominal, cam)
    pr = predict(L, np.zeros(78), cand.theta, cand.R, cand.p, jacobian=True)
    W = cal.NoiseModel().whitening(pr.dM_dtheta, 5)
    blocks = W @ (pr.dM * L.scales) @ L.gauge_free_basis()
    chosen = [int(np.flatnonzero(np.all(np.isclose(cand.theta, th), axis=1))[0]) for th in sel.theta]

    def logdet(idx):
        A = np.eye(66) + sum(blocks[k].T @ blocks[k] for k in idx)
        return np.linalg.slogdet(A)[1]
    assert logdet(chosen) == pytest.approx(sel.log_det, rel=1e-9)
    rng = np.random.default_rng(0)
    assert all(logdet(rng.choice(len(cand), 30, replace=False)) < sel.log_det - 5 for _ in range(5))


# ------------------------------------------------------------------------------------------- calibrate()
class KinematicRobot(Robot):
    """A robot as built without dynamics: move_to sets its motor angles, its encoders read floor(theta k)
    (zeroed at the built robot's theta = 0, the homed robot), time runs with advance()."""

    def __init__(self, design, rng):
        self.design, self.dt, self.counts_per_turn = design, 1e-3, design.motor.encoder_counts
        self.theta = np.zeros(6)
        self._time = 0.0
        self.rng = rng
        self.pose = design.home

    @property
    def time(self):
        return self._time

    def read_encoders(self):
        return angles_to_counts(self.theta, self.counts_per_turn)

    def command_currents(self, currents):
        pass

    def advance(self, dt=None):
        self._time += self.dt if dt is None else dt

    @property
    def saturated(self):
        return np.zeros(6, dtype=bool)

    def move_to(self, theta):
        # a settled robot rests within a count of its target
        q = 2 * math.pi / self.counts_per_turn
        self.theta = np.asarray(theta, dtype=float) + self.rng.uniform(-q, q, 6)
        self.pose = u.forward_kinematics(self.design, self.theta, guess=self.pose)
        self._time += 1.0


def test_calibrate_on_a_kinematic_robot_and_save(nominal, built, tmp_path):
    rng = np.random.default_rng(6)
    robot = KinematicRobot(built, rng)
    cam = true_camera(nominal)
    sp, sr = 0.1e-3, math.radians(0.1)

    def measure():
        m = cam.actInv(robot.pose * built.marker.pose)
        return pin.SE3(m.rotation @ pin.exp3(rng.normal(size=3) * sr), m.translation + rng.normal(size=3) * sp)

    res = cal.calibrate(robot, nominal, measure, move_to=robot.move_to, progress=False, n_poses=30, n_holdout=6,
                        noise=cal.NoiseModel(sp, sr))
    r = res.report
    assert isinstance(res.design, u.Design) and res.design is not nominal
    assert r.fit_after.poses == 31 and r.holdout_after.poses == 6 and r.unseen == 0
    assert r.holdout_after.position_rms < 0.4 * r.holdout_before.position_rms
    assert r.holdout_after.rotation_rms < 0.3 * r.holdout_before.rotation_rms
    assert r.fit_after.normalised_rms < 1.5 < r.fit_before.normalised_rms
    assert len(r.parameters) == 78 and all(p.std >= 0 for p in r.parameters)
    assert r.n_kept + len(r.dropped) == 66 and r.condition_number > 1
    assert "held-out poses, calibrated geometry" in r.text() and "crank phase" in r.text()
    assert r.robot_time == pytest.approx(robot.time)
    # the calibrated model with its camera: the marker where the built robot puts it in the camera, free of
    # noise, at poses it did not see (the camera frame is what the data define; the base frame they tell only
    # as well as the motor points: the report's holdout is this with the noise)
    rng2 = np.random.default_rng(8)
    theta = np.array([u.inverse_kinematics(nominal, p) for p in res.poses.holdout]) + rng2.normal(size=(6, 6)) * 0.01
    truth = ideal_measurements(built, cam, theta, res.poses.holdout)
    pred = res.identification.predict_marker(theta, res.poses.holdout)
    ep = [np.linalg.norm(p.translation - t.translation) for p, t in zip(pred, truth)]
    er = [np.linalg.norm(pin.log3(p.rotation.T @ t.rotation)) for p, t in zip(pred, truth)]
    assert np.median(ep) < 0.2e-3 and max(ep) < 0.5e-3
    assert np.median(er) < math.radians(0.1) and max(er) < math.radians(0.2)
    path = res.save(tmp_path / "calibrated.yaml")
    back = u.load_design(path)
    for name in ("a", "u", "b0", "h", "c_platform"):
        assert np.abs(getattr(back, name) - getattr(res.design, name)).max() < 1e-12, name
    assert np.abs(back.home.homogeneous - res.design.home.homogeneous).max() < 1e-9
    assert "Calibrated by urs6_pin.calibration" in path.read_text()


def test_calibrate_refuses_a_camera_that_never_sees_the_marker(nominal, built):
    robot = KinematicRobot(built, np.random.default_rng(0))
    with pytest.raises(CalibrationError, match=r"saw no marker at home"):
        cal.calibrate(robot, nominal, lambda: None, move_to=robot.move_to, progress=False)


def test_calibrate_refuses_too_few_poses_seen(nominal, built):
    """A camera that sees the marker at home only."""
    rng = np.random.default_rng(0)
    robot = KinematicRobot(built, rng)
    cam = true_camera(nominal)

    def measure():
        if np.abs(robot.theta).max() > 0.01:
            return None
        return cam.actInv(robot.pose * built.marker.pose)

    with pytest.raises(CalibrationError, match=r"measured at only 1 of"):
        cal.calibrate(robot, nominal, measure, move_to=robot.move_to, progress=False, n_poses=24, n_holdout=2)


def test_calibrate_refuses_what_measure_returns_when_it_is_not_a_pose(nominal, built):
    robot = KinematicRobot(built, np.random.default_rng(0))
    with pytest.raises(CalibrationError, match=r"not a marker pose"):
        cal.calibrate(robot, nominal, lambda: np.full((4, 4), np.nan), move_to=robot.move_to, progress=False)


def test_results_keep_their_own_copies(nominal, built, selection):
    """What the poses, an identification and a capture hand out are copies: changing them changes nothing."""
    p0 = selection.poses[0].translation.copy()
    selection.poses[0].translation[0] += 1.0
    assert np.array_equal(selection.poses[0].translation, p0)
    with pytest.raises(ValueError):
        selection.theta[0, 0] = 1.0
    with pytest.raises(AttributeError):
        selection.order = ()
    kind, i, pose, th = next(selection.visits())
    pose.translation[0] += 1.0
    th[0] += 1.0
    kept = (selection.poses if kind == "fit" else selection.holdout)[i]
    assert np.array_equal(next(selection.visits())[2].translation, kept.translation)
    cam = true_camera(nominal)
    meas = ideal_measurements(built, cam, selection.theta, selection.poses)
    idf = identify(nominal, selection.theta, meas, guesses=selection.poses, noise=EXACT)
    c = idf.camera
    c.translation[0] += 1.0
    assert np.abs(idf.camera.translation - cam.translation).max() < 1e-6
    with pytest.raises(ValueError):
        idf.x[0] = 1.0
    cap = cal.Capture("fit", 0, np.zeros(6), np.zeros(6), meas[0], 1, 1, np.zeros((1, 6)), False, selection.poses[0])
    m = cap.measurement
    m.translation[0] += 1.0
    assert np.array_equal(cap.measurement.translation, meas[0].translation)
