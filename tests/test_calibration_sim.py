"""calibrate() on the simulated robot as built (issue 18): powered up on its stops with random counts, homed,
then driven by the guarded joint motions through the chosen poses, the marker measured with noise by a camera
of the test's own (the true marker pose from the plant, 0.1 mm and 0.1 deg per image).

What is checked is what the data can certify: the camera-frame accuracy of the calibrated model with its
identified camera, at poses it did not use, against the truth (noise free), and the report's numbers.  (The
base frame, which the motor points define, the data tell only as well as the crank/distal trade-offs allow:
tests/test_calibration.py, the report.)
"""
import math

import numpy as np
import pinocchio as pin
import pytest
from test_calibration import true_camera

import urs6_pin as u
from urs6_pin import calibration as cal
from urs6_pin.sim import Simulator


@pytest.fixture(scope="module")
def calibrated():
    nominal = u.Design.default()             # its lower stops (-52 deg) are the ones its homing path reaches
    truth = cal.design_with_build_errors(nominal, seed=4)
    sim = Simulator(truth, encoder_zero="random", initial_theta=truth.limits.theta[:, 0], seed=4)
    homed = cal.HomedRobot(sim, cal.home(sim, nominal, progress=False))
    cam = true_camera(nominal)
    rng = np.random.default_rng(11)
    sp, sr = 0.1e-3, math.radians(0.1)

    def measure():
        T = cam.actInv(sim.platform_pose * truth.marker.pose)
        return pin.SE3(T.rotation @ pin.exp3(rng.normal(size=3) * sr), T.translation + rng.normal(size=3) * sp)

    t0 = homed.time
    res = cal.calibrate(homed, nominal, measure, progress=False, n_poses=30, n_holdout=6, frames=3,
                        noise=cal.NoiseModel(sp, sr))
    return dict(nominal=nominal, truth=truth, sim=sim, homed=homed, cam=cam, res=res, robot_time=homed.time - t0)


def test_calibration_on_the_simulated_robot_as_built(calibrated):
    res, truth, cam = calibrated["res"], calibrated["truth"], calibrated["cam"]
    r = res.report
    assert np.array_equal(res.zero, calibrated["homed"].zero)
    assert r.robot_time == pytest.approx(calibrated["robot_time"], abs=1e-9)
    assert r.robot_time < 180.0
    assert r.fit_after.poses == 31 and r.holdout_after.poses == 6 and not r.rejected and r.unseen == 0
    assert r.fit_after.normalised_rms < 1.5
    assert r.holdout_after.position_rms < 0.5 * r.holdout_before.position_rms
    assert r.holdout_after.rotation_rms < 0.35 * r.holdout_before.rotation_rms
    # the calibrated model, with its camera, against the truth at poses across the 10 cm sphere
    rng = np.random.default_rng(3)
    ep, er, ep0 = [], [], []
    for _ in range(40):
        p = rng.normal(size=3)
        p *= 0.05 * rng.uniform() ** (1 / 3) / np.linalg.norm(p)
        w = rng.normal(size=3)
        w *= math.radians(rng.uniform(0, 15)) / np.linalg.norm(w)
        P = pin.SE3(pin.exp3(w) @ res.design.home.rotation, res.design.home.translation + p)
        th = u.inverse_kinematics(res.design, P)
        seen = cam.actInv(u.forward_kinematics(truth, th, guess=P) * truth.marker.pose)
        model = res.camera.actInv(P * res.design.marker.pose)
        ep.append(np.linalg.norm(seen.translation - model.translation))
        er.append(np.linalg.norm(pin.log3(model.rotation.T @ seen.rotation)))
        nominal = res.identification.predict_marker(th[None], [P], before=True)[0]
        ep0.append(np.linalg.norm(seen.translation - nominal.translation))
    # (30 poses of 3 frames here, for a short test: calibrate()'s 60 of 5 give 0.09-0.15 mm and 0.07-0.12 deg)
    assert np.median(ep) < 0.25e-3 and max(ep) < 0.5e-3
    assert np.median(er) < math.radians(0.2) and max(er) < math.radians(0.4)
    assert np.median(ep0) > 4 * np.median(ep)


def test_the_calibrated_design_file_regenerates_the_robot_description(calibrated, tmp_path):
    """result.save() writes a design file that loads back as the calibrated design, stop angles and all, and
    `urs6 urdf --design FILE` makes the URDF, closures and MJCF from it."""
    from urs6_cli.cli import main
    res = calibrated["res"]
    path = res.save(tmp_path / "calibrated.yaml")
    back = u.load_design(path)
    for name in ("a", "u", "b0", "h", "c_platform"):
        assert np.abs(getattr(back, name) - getattr(res.design, name)).max() < 1e-12, name
    assert np.array_equal(back.limits.theta, calibrated["nominal"].limits.theta)
    assert main(["urdf", "--design", str(path), "--out", str(tmp_path)]) == 0
    for name in ("urs6.urdf", "urs6_closures.yaml", "urs6.xml"):
        assert (tmp_path / name).stat().st_size > 300, name
