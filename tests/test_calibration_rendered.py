"""Calibration with the rendered camera on the simulated robot as built (issue 18's targets): the plant built
with the issue's errors (positions 0.5 mm, axes 0.3 deg, crank phases 0.5 deg, the marker's mount), powered up
on its stops with random counts (4096 a turn), homed, calibrated with the vision scene's camera rendered and the
marker detected (urs6_pin.sim.RenderedCamera: the 40 mm marker at 0.55 m), then commanded by position control
to held-out poses across the 10 cm sphere with the calibrated design: the true platform against the commanded
one in the camera frame (controllers.scenarios.calibration_cell, the decision in urs6_pin.calibration.report).

One robot here, with calibrate()'s defaults, in one module fixture; benchmarks/bench_calibration.py runs five.
Bad measurements (none, a wrong marker, outliers) end in a CalibrationError naming what is wrong or in a robust
answer, never in a silently wrong design; the cheap ones run on the kinematic robot of test_calibration.
"""
import math
import os

import numpy as np
import pinocchio as pin
import pytest
from test_calibration import KinematicRobot, ideal_measurements, true_camera

import urs6_pin as u
from controllers.scenarios.calibration_cell import cell_camera, run_cell
from urs6_pin import calibration as cal
from urs6_pin.exceptions import CalibrationError
from urs6_pin.sim import RenderedCamera, Simulator
from urs6_pin.vision import MarkerDetector

SEED = 1                         # the robot built with errors of this seed
SHORT = dict(n_poses=40, frames=3)   # calibrate() on 40 poses of 3 frames: a run this file can afford (< 60 s)
FULL = os.environ.get("URS6_FULL_CALIBRATION") == "1"


@pytest.fixture(scope="module")
def nominal():
    return u.Design.default()


@pytest.fixture(scope="module")
def cell(nominal):
    """The short run: homing, calibration on 40 poses, the calibrated design's accuracy at 8 held-out poses."""
    return run_cell(nominal, SEED, seed=SEED, n_accuracy=8, progress=False, calibration_options=SHORT, before=False)


# ---------------------------------------------------------------------------------------- the rendered camera
def test_the_rendered_camera_measures_the_plants_true_marker(nominal):
    """At home and at a tilted pose the detected marker pose is the plant's true one (truth()) to the detector's
    precision; behind the camera nothing is seen (None), and the counters say so."""
    plant = cal.design_with_build_errors(nominal, 5)
    sim = Simulator(plant)
    camera, T_B_C = cell_camera(nominal)
    measure = RenderedCamera.of_robot(sim, camera, T_B_C, seed=1)
    assert np.allclose(measure.marker_pose.homogeneous, plant.marker.pose.homogeneous)   # the plant's marker
    m = measure()
    truth = measure.truth()
    assert truth.isApprox(T_B_C.actInv(sim.platform_pose * plant.marker.pose))
    assert np.linalg.norm(m.translation - truth.translation) < 0.5e-3
    assert np.linalg.norm(pin.log3(truth.rotation.T @ m.rotation)) < math.radians(0.3)
    assert measure.last_image.shape == (camera.size[1], camera.size[0])
    behind = RenderedCamera.of_robot(sim, camera, T_B_C * pin.SE3(pin.exp3(np.array([0.0, math.pi, 0.0])),
                                                                  np.zeros(3)))
    assert behind() is None and behind.last_image is None
    assert (measure.frames, measure.found, behind.frames, behind.found) == (1, 1, 1, 0)
    with pytest.raises(u.InvalidInput, match="true platform pose"):
        RenderedCamera(object(), camera, T_B_C, plant.marker.pose)


# ----------------------------------------------------------------------------------------- the targets
def test_homing_and_a_short_calibration_on_a_robot_as_built(cell):
    """The short run (40 poses of 3 frames, where calibrate's default is 150 of 4): the zero exact, every frame
    detected, the positioning accuracy in the camera frame within 0.25 mm / 0.4 mm and 0.3 deg / 0.5 deg
    (median / max; the targets, 0.15 / 0.4 mm and 0.2 / 0.4 deg, need the default run:
    test_the_default_calibration_meets_the_targets, benchmarks/bench_calibration.py), the nominal design's
    held-out residuals several times the calibrated one's, the times, the report."""
    r = cell
    rep = r.report
    assert not r.zero_error.any()                                    # homing: the zero to the count
    assert r.found == r.frames == (1 + 40 + 10) * 3                 # every frame of every pose detected
    assert rep.unseen == 0 and rep.fit_after.poses == 41 and rep.holdout_after.poses == 10
    cam, base = r.after
    assert cam.frame == "camera" and base.frame == "base" and cam.poses == 8 and r.before is None
    assert cam.position_median <= 0.25e-3 and cam.position_max <= 0.4e-3
    assert cam.rotation_median <= math.radians(0.3) and cam.rotation_max <= math.radians(0.5)
    assert rep.holdout_before.position_rms > 4 * rep.holdout_after.position_rms
    assert rep.holdout_before.rotation_rms > 4 * rep.holdout_after.rotation_rms
    assert r.calibration_time <= 60.0 and r.identification_time <= 30.0
    assert rep.noise["estimated"] and rep.noise["sigma_depth"] > 0
    text = rep.text()
    assert "Positioning accuracy on held-out poses" in text and "calibrated camera frame:" in text
    assert [a.design for a in rep.accuracy] == ["calibrated", "calibrated"]
    assert rep.to_dict()["accuracy"][0]["position_median"] == cam.position_median


@pytest.mark.skipif(not FULL, reason="the default calibration (150 poses, ~130 s of robot time, 1.5-4 min of wall "
                    "time here): set URS6_FULL_CALIBRATION=1")
def test_the_default_calibration_meets_the_targets(nominal):
    """calibrate()'s defaults on this file's robot: issue 18's targets on 12 held-out poses across the 10 cm sphere,
    position control, true platform vs commanded, camera frame.  Of the five robots of
    benchmarks/bench_calibration.py four meet every target and one misses the position median by 0.012 mm
    (RESULTS.md, "Calibration (issue 18)")."""
    r = run_cell(nominal, SEED, seed=SEED, n_accuracy=12, progress=False)
    cam = r.after[0]
    assert cam.position_median <= 0.15e-3 and cam.position_max <= 0.4e-3
    assert cam.rotation_median <= math.radians(0.2) and cam.rotation_max <= math.radians(0.4)
    assert r.calibration_time <= 180.0 and r.identification_time <= 30.0
    assert r.before[0].position_median > 4 * cam.position_median


def test_the_calibrated_design_regenerates_a_robot_description(cell, tmp_path):
    from urs6_cli.cli import main
    path = cell.result.save(tmp_path / "calibrated.yaml")
    assert main(["urdf", "--design", str(path), "--out", str(tmp_path)]) == 0
    assert (tmp_path / "urs6.xml").stat().st_size > 300


def test_the_noise_estimate_recovers_a_known_camera_and_quantisation():
    """Variance components on synthetic residuals drawn from a known NoiseModel (camera 0.01 mm across, 0.1 mm
    in depth, 0.02 deg; quantisation 0.7 of the model's, half the readings on a count edge): each within 15 %."""
    rng = np.random.default_rng(0)
    n = 500
    D = rng.normal(size=(n, 6, 6)) * np.array([0.05, 0.05, 0.05, 1, 1, 1])[None, :, None]
    scale = rng.choice([cal.EDGE_VARIANCE, cal.READING_VARIANCE], size=(n, 6))
    true = cal.NoiseModel(1e-5, math.radians(0.02), 4096, sigma_depth=1e-4, encoder_factor=0.7)
    e = np.array([rng.multivariate_normal(np.zeros(6), S) for S in true.covariance(D, 1, scale)])
    est = cal.estimate_camera_noise(e, D, 1, 4096, encoder_scale=scale)
    for name in ("sigma_position", "sigma_depth", "sigma_rotation", "encoder_factor"):
        assert getattr(est, name) == pytest.approx(getattr(true, name), rel=0.15), name


# ------------------------------------------------------------------------------------------ bad measure
def test_a_camera_looking_for_another_marker_is_refused_at_home(cell, nominal):
    """The plate shows marker 0, the detector looks for marker 1: nothing is ever detected, and calibrate
    stops at home saying so (before any pose is visited)."""
    sim = cell.robot
    camera, T_B_C = cell_camera(nominal)
    measure = RenderedCamera.of_robot(sim, camera, T_B_C)
    measure.detector = MarkerDetector(camera, 1, nominal.marker.marker_length)
    t0 = sim.time
    with pytest.raises(CalibrationError, match=r"saw no marker at home in 4 frames.*id 0"):
        cal.calibrate(sim, nominal, measure, progress=False)
    assert measure.frames == 4 and measure.found == 0 and sim.time - t0 < 2.0


def test_a_constant_wrong_pose_is_refused_naming_the_residual(nominal):
    """measure() returns one pose whatever the robot does (a marker on the base, a frozen image): refused by the
    residuals, never a design."""
    built = cal.design_with_build_errors(nominal, 3)
    robot = KinematicRobot(built, np.random.default_rng(1))
    cam = true_camera(nominal)
    frozen = ideal_measurements(built, cam, np.zeros((1, 6)), [built.home])[0]
    with pytest.raises(CalibrationError, match=r"times the assumed noise|beyond 8 times a build's errors|disagree") as e:
        cal.calibrate(robot, nominal, lambda: frozen, move_to=robot.move_to, progress=False, n_poses=30,
                      n_holdout=4, frames=2)
    assert "mm" in str(e.value)


def _calibrate_with_outliers(nominal, built, p_out: float):
    """calibrate() on the kinematic robot with a camera of 0.1 mm and 0.1 deg per image whose frames are, with
    probability ``p_out``, a wrong pose (centimetres and degrees off): ``(result, wrong frames)``."""
    rng = np.random.default_rng(7)
    robot = KinematicRobot(built, rng)
    cam = true_camera(nominal)
    sp, sr = 0.1e-3, math.radians(0.1)
    wrong = [0]

    def measure():
        m = cam.actInv(robot.pose * built.marker.pose)
        if rng.uniform() < p_out:
            wrong[0] += 1
            return pin.SE3(pin.exp3(rng.normal(size=3) * 0.05), rng.normal(size=3) * 0.01) * m
        return pin.SE3(m.rotation @ pin.exp3(rng.normal(size=3) * sr), m.translation + rng.normal(size=3) * sp)

    res = cal.calibrate(robot, nominal, measure, move_to=robot.move_to, progress=False, n_poses=40, n_holdout=6,
                        frames=3, noise=cal.NoiseModel(sp, sr))
    return res, wrong[0]


def test_outliers_in_a_tenth_of_the_frames_give_a_robust_answer(nominal):
    """One frame in ten replaced by a wrong pose (a reflection, another marker): the frames of a capture rest at
    different counts, so each wrong frame is an observation of its own and the robust fit rejects it; the
    calibrated model predicts the marker at fresh poses as a clean calibration does (test_calibration: the
    same bounds)."""
    built = cal.design_with_build_errors(nominal, 3)
    noisy, n_wrong = _calibrate_with_outliers(nominal, built, 0.1)
    assert n_wrong >= 10 and len(noisy.report.rejected) >= 0.8 * n_wrong
    rng = np.random.default_rng(8)
    theta = np.array([u.inverse_kinematics(nominal, p) for p in noisy.poses.holdout]) + rng.normal(size=(6, 6)) * 0.01
    truth = ideal_measurements(built, true_camera(nominal), theta, noisy.poses.holdout)
    pred = noisy.identification.predict_marker(theta, noisy.poses.holdout)
    ep = [np.linalg.norm(p.translation - t.translation) for p, t in zip(pred, truth)]
    er = [np.linalg.norm(pin.log3(p.rotation.T @ t.rotation)) for p, t in zip(pred, truth)]
    assert np.median(ep) < 0.2e-3 and max(ep) < 0.5e-3
    assert np.median(er) < math.radians(0.1) and max(er) < math.radians(0.25)
