"""Homing (urs6_pin.calibration): the encoder zeros of a robot powered up anywhere, from its lower end stops;
the HomedRobot every controller runs on; the guarded joint motions; the refusals, each naming what to fix."""
import math
import re
from dataclasses import replace

import numpy as np
import pinocchio as pin
import pytest

import controllers as ctl
import urs6_pin as u
from urs6_pin import calibration as cal
from urs6_pin.calibration.encoders import RateEstimator
from urs6_pin.exceptions import HomingError, MotionError
from urs6_pin.robot import Robot
from urs6_pin.sim import Simulator


def with_stops(design, lower_deg, legs=slice(None)):
    """``design`` with the lower stops of ``legs`` (all by default) at ``lower_deg``."""
    th = np.array(design.limits.theta)
    th[legs, 0] = np.radians(lower_deg)
    return design.replace(limits=replace(design.limits, theta=th))


@pytest.fixture(scope="module")
def homing_design(design):
    """The shipped design: its lower stops (-52 deg) are the ones its homing path reaches."""
    return design


@pytest.fixture(scope="module")
def plan(homing_design):
    return cal.homing_plan(homing_design)


def k_counts(design):
    return design.motor.encoder_counts / (2 * math.pi)


# ------------------------------------------------------------------ the plan
def test_the_shipped_stops_are_the_lowest_the_homing_path_reaches(design):
    """The shipped lower stops, -52 deg on every motor, pass the plan 1 mm clear of self-collision, and the
    path's smallest distance is the collision checker's at the stops; half a degree lower (and the -90 deg
    the design shipped with until issue 18) lies beyond a self-collision on the way down (leg 4's distal
    link against motor 4 near -53 deg): refused, saying where to put them."""
    assert np.array_equal(design.limits.theta[:, 0], np.full(6, math.radians(-52.0)))
    plan = cal.homing_plan(design)
    checker = u.collision.SelfCollisionChecker(design)
    at_stops = checker.check_pose(u.forward_kinematics(design, design.limits.theta[:, 0]))
    assert 1e-3 <= plan.clearance.min() < 1.2e-3
    assert plan.clearance[-1] == pytest.approx(at_stops.min_distance, abs=1e-6)      # the cold DKP's tolerance
    for lower in (-52.5, -90.0):
        with pytest.raises(HomingError) as e:
            cal.homing_plan(with_stops(design, lower))
        text = str(e.value)
        assert "limits.theta_deg" in text and "self-collision" in text
        assert re.search(r"leg(\d)_distal and motor\1 are", text), text
        assert re.search(r"above -5\d(\.\d+)? deg", text), text


def test_the_shipped_design_homes_to_a_count(design):
    """The shipped design itself, in the simulator, powered up at home with random counts: home() finds the
    simulator's encoder zero to a count (exactly, the encoder ideal) and leaves the robot at home."""
    sim = Simulator(design, encoder_zero="random", seed=21)
    assert np.abs(sim.encoder_zero).max() > 100
    zero = cal.home(sim, design, progress=False)
    assert np.abs(zero - sim.encoder_zero).max() <= 1
    assert np.abs(sim.theta).max() < 4 / k_counts(design)


def test_the_plan_is_the_checked_path_to_the_stops(homing_design, plan):
    """Independent truth: the cold DKP at the stops, the self-collision checker and the singularity measures
    at the points of the path; steps of at most 1 deg; gravity pulls every crank down all the way."""
    stops = homing_design.limits.theta[:, 0]
    assert np.array_equal(plan.stops, stops)
    assert plan.stop_pose.isApprox(u.forward_kinematics(homing_design, stops), 1e-9)
    assert np.abs(np.diff(plan.theta, axis=0)).max() <= math.radians(1.0) + 1e-15
    assert plan.clearance.min() >= 1e-3 and plan.sigma_min.min() >= 0.05 and plan.k_min.min() >= 0.05
    low, high = plan.gravity_range
    assert (low > 1e-3).all() and (high < 0.1).all()
    checker = u.collision.SelfCollisionChecker(homing_design)
    k = len(plan.s) // 2
    assert checker.check_pose(plan.poses[k]).min_distance == pytest.approx(plan.clearance[k], abs=1e-9)
    # the robot on its side: gravity does not pull the cranks down; refused, naming gravity
    with pytest.raises(HomingError, match="gravity"):
        cal.homing_plan(homing_design, gravity=(0.0, -u.STANDARD_GRAVITY, 0.0))


# ------------------------------------------------------------------ homing recovers the zero
@pytest.mark.parametrize("seed, start", [(0, "home"), (1, "stops"), (2, "halfway")])
def test_homing_recovers_the_power_up_zero_to_a_count(homing_design, plan, seed, start):
    """A robot built with errors (positions 0.5 mm, axes 0.3 deg, phases 0.5 deg), random power-up counts,
    powered up at home, resting on its stops, or halfway: the zero found is the simulator's to a count (it
    is exact here), and the robot is left at home (the plant's true theta = 0 within a few counts)."""
    truth = cal.design_with_build_errors(homing_design, seed)
    stops = truth.limits.theta[:, 0]
    initial = {"home": None, "stops": stops, "halfway": 0.5 * stops}[start]
    sim = Simulator(truth, encoder_zero="random", seed=seed, initial_theta=initial)
    assert np.abs(sim.encoder_zero).max() > 100                      # the counts are far from zeroed
    zero = cal.home(sim, homing_design, plan=plan, progress=False)
    assert zero.dtype == np.int64 and zero.shape == (6,)
    assert np.abs(zero - sim.encoder_zero).max() <= 1
    assert np.array_equal(zero, sim.encoder_zero)
    assert np.abs(sim.theta).max() < 4 / k_counts(truth)             # home, within 4 counts
    homed = cal.HomedRobot(sim, zero)
    assert np.array_equal(homed.read_encoders(), np.floor(sim.theta * k_counts(truth)))


def test_homing_with_noisy_encoders_and_the_time_it_takes(homing_design, plan):
    """Encoder noise of 0.3 counts: still the zero to a count; the phases' robot times add up."""
    truth = cal.design_with_build_errors(homing_design, 3)
    sim = Simulator(truth, encoder_zero="random", seed=3, encoder_noise=0.3,
                    initial_theta=truth.limits.theta[:, 0])
    r = cal.run_homing(sim, homing_design, plan=plan, progress=False)
    assert np.abs(r.zero - sim.encoder_zero).max() <= 1
    assert r.duration == pytest.approx(r.descent_time + r.stop_time + r.return_time, abs=2e-3)
    assert r.duration == pytest.approx(sim.time, abs=1e-9)
    assert np.abs(r.travel).max() < 0.02 and r.descent_time < 0.5     # it started on its stops
    assert 3.0 < r.return_time < 10.0                                 # 0.91 rad at 0.3 rad/s, minimum jerk: 5.7 s


def test_the_stop_angles_are_per_motor_design_data(homing_design):
    """A plant whose stops differ per motor (above the shipped -52 deg, which the homing path just reaches;
    not on a count edge): homed with its own design, the zero is
    exact; homed with the uniform stops, each zero is off by exactly the counts between the two stop
    angles, floor(theta_true k) - floor(theta_assumed k)."""
    offsets = np.array([0.13, 0.21, 0.37, 0.05, 0.44, 0.3])
    th = np.array(homing_design.limits.theta)
    th[:, 0] += np.radians(offsets)
    plant = homing_design.replace(limits=replace(homing_design.limits, theta=th))
    k = k_counts(plant)
    for used in (plant, homing_design):
        sim = Simulator(plant, encoder_zero="random", seed=11, initial_theta=plant.limits.theta[:, 0])
        zero = cal.home(sim, used, progress=False, return_home=False)
        shift = np.floor(plant.limits.theta[:, 0] * k) - np.floor(used.limits.theta[:, 0] * k)
        assert np.array_equal(zero, sim.encoder_zero + shift)
        assert (used is plant) or np.abs(shift).max() >= 4


# ------------------------------------------------------------------ refusals
def test_a_crank_blocked_before_its_stop_is_named(homing_design, plan):
    """An obstacle under crank 3 (it stops at -35 deg, its stop is at -52): refused, naming leg 3, the
    drives off."""
    sim = Simulator(with_stops(homing_design, -35.0, 2), encoder_zero="random")
    with pytest.raises(HomingError) as e:
        cal.home(sim, homing_design, plan=plan, progress=False)
    assert e.value.legs == (2,) and "leg 3 (index 2)" in str(e.value) and "before its stop" in str(e.value)
    assert not sim.currents.any()


def test_a_jammed_motor_is_named(homing_design, plan):
    """Motor 5 jammed 2 deg below home: refused, naming leg 5 (its neighbour, dragged by the loop, too)."""
    sim = Simulator(with_stops(homing_design, -2.0, 4), encoder_zero="random")
    with pytest.raises(HomingError) as e:
        cal.home(sim, homing_design, plan=plan, progress=False)
    assert 4 in e.value.legs and "leg 5 (index 4)" in str(e.value)
    assert not sim.currents.any()


@pytest.mark.parametrize("start", ["home", "stops"])
def test_a_push_that_holds_the_platform_up_is_refused(homing_design, plan, start):
    """Something pushes the platform up harder than its weight: whether the cranks seem to stop at once
    (from home) or were on their stops, they leave them when the drives are switched off: refused."""
    initial = homing_design.limits.theta[:, 0] if start == "stops" else None
    sim = Simulator(homing_design, encoder_zero="random", initial_theta=initial)
    sim.external_wrench = [0.0, 0.0, 4.0, 0.0, 0.0, 0.0]
    with pytest.raises(HomingError) as e:
        cal.home(sim, homing_design, plan=plan, progress=False)
    assert e.value.legs and ("switched off" in str(e.value) or "moved up" in str(e.value))
    assert not sim.currents.any()


def test_a_plan_of_another_design_is_refused(homing_design, plan):
    other = with_stops(homing_design, -51.0)
    with pytest.raises(HomingError, match="another design"):
        cal.run_homing(Simulator(other), other, plan=plan)


# ------------------------------------------------------------------ the homed robot
def test_homed_robot_reads_the_design_theta_and_delegates_the_rest(homing_design):
    sim = Simulator(homing_design, encoder_zero=[10, -20, 30, -40, 50, -60])
    homed = cal.HomedRobot(sim, sim.encoder_zero)
    assert isinstance(homed, Robot)
    assert np.array_equal(homed.read_encoders(), sim.read_encoders() - sim.encoder_zero)
    assert homed.dt == sim.dt and homed.counts_per_turn == 4096 and homed.robot is sim
    homed.external_wrench = [1.0, 0, 0, 0, 0, 0]                      # assigned to the simulator
    assert sim.external_wrench[0] == 1.0 and homed.platform_pose.isApprox(sim.platform_pose)
    homed.command_currents(np.full(6, 0.5))
    homed.advance()
    assert homed.time == sim.time > 0 and np.array_equal(sim.currents, np.full(6, 0.5))
    z = homed.zero
    z[0] = 0
    assert homed.zero[0] == 10
    with pytest.raises(AttributeError):
        homed.zero = np.zeros(6)
    with pytest.raises(u.InvalidInput, match="zero"):
        cal.HomedRobot(sim, [0.5] * 6)


class _From:
    """A trajectory started at robot time ``t0`` (a run after homing starts late)."""

    def __init__(self, trajectory, t0):
        self.trajectory, self.t0 = trajectory, t0

    def sample(self, t):
        return self.trajectory.sample(t - self.t0)


def _track(robot, design):
    goal = pin.SE3(pin.exp3(np.radians([5.0, -3.0, 10.0])), design.home.translation + [0.02, -0.01, 0.01])
    move = ctl.trajectory.MinimumJerk(design.home, goal, 0.5)
    log = ctl.run(robot, ctl.PositionController(design, _From(move, robot.time)), 0.8)
    assert log.fault is None
    return log.position_error()


def test_position_control_on_a_homed_robot_tracks_as_on_the_plain_simulator(homing_design, plan):
    """The same controller and move (2.4 cm and 12 deg in 0.5 s) on the zeroed simulator and on a HomedRobot
    of a simulator powered up on its stops with random counts: the same tracking of the true platform
    (largest and RMS position error within 10 um and 10 %; the homed run starts from where homing left the
    robot, a count or so from the plain run's start); with a zero off by one count on one motor the RMS
    error doubles (the comparison can fail)."""
    rms = lambda e: float(np.sqrt(np.mean(e ** 2)))  # noqa: E731
    plain = _track(Simulator(homing_design), homing_design)
    sim = Simulator(homing_design, encoder_zero="random", seed=5, initial_theta=homing_design.limits.theta[:, 0])
    zero = cal.home(sim, homing_design, plan=plan, progress=False)
    homed = _track(cal.HomedRobot(sim, zero), homing_design)
    assert plain.max() < 2e-4
    assert homed.max() < plain.max() + 1e-5 and rms(homed) < 1.1 * rms(plain)
    sim = Simulator(homing_design, encoder_zero="random", seed=5)
    off = _track(cal.HomedRobot(sim, sim.encoder_zero + [1, 0, 0, 0, 0, 0]), homing_design)
    assert rms(off) > 2 * rms(plain)


# ------------------------------------------------------------------ guarded motions and rates
def test_move_joints_reaches_its_target_within_the_current_limit(homing_design):
    sim = Simulator(homing_design, encoder_zero=[7, 7, 7, -7, -7, -7])
    target = np.radians([-20.0, -10.0, -15.0, -25.0, -12.0, -18.0])
    r = cal.move_joints(sim, homing_design, target, sim.encoder_zero, speed=0.4, progress=False)
    assert np.abs(sim.theta - target).max() < 3e-3                    # the plant's truth, settle tolerance
    assert r.path_time == pytest.approx(1.875 * math.radians(25.0) / 0.4, rel=2e-3)   # from where it read itself
    assert r.max_error.max() < math.radians(1.0)
    g = u.dynamics.Feedforward(homing_design).torques(sim.platform_pose, np.zeros(6), np.zeros(6), friction=False)
    assert (r.max_current * homing_design.motor.torque_constant < np.abs(g).max() + 0.2 + 1e-9).all()
    with pytest.raises(MotionError, match="beyond the stops"):
        cal.move_joints(sim, homing_design, np.radians([-60.0] * 6), sim.encoder_zero)


def test_move_joints_stops_on_a_blocked_motion_naming_the_motors(homing_design):
    sim = Simulator(homing_design)
    sim.external_wrench = [0.0, 0.0, 15.0, 0.0, 0.0, 0.0]               # far more than 0.2 Nm of margin holds
    with pytest.raises(MotionError) as e:
        cal.move_joints(sim, homing_design, np.radians([-30.0] * 6), progress=False)
    assert e.value.legs and not sim.currents.any()


def test_the_rate_estimator_follows_a_constant_rate_through_the_counts():
    """Counts of theta = w t (floor, 4096 a turn) at 1 kHz: the smoothed rate converges to w within 2 %, the
    filtered one on average over the last 0.2 s (it ripples between the count edges)."""
    dt, cpr, w = 1e-3, 4096, 0.3
    est = RateEstimator(dt, cpr, zero=[5] * 6)
    rates = []
    for k in range(2000):
        rates.append(est.update(np.floor(w * k * dt * cpr / (2 * math.pi)).astype(np.int64) + 5)[1])
    assert np.allclose(est.smooth_rate, w, rtol=0.02) and np.allclose(np.mean(rates[-200:], 0), w, rtol=0.02)
    assert est.theta[0] == pytest.approx(w * 1999 * dt, abs=2 * math.pi / cpr)

