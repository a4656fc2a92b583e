"""The simulator: conservation, closure drift, motors, drives, encoders, base motion."""
import math

import numpy as np
import pinocchio as pin
import pytest

import urs6_pin as u
from urs6_pin.dynamics import MotorDynamics
from urs6_pin.model.statics import joint_torques
from urs6_pin.robot import Robot, counts_to_angles
from urs6_pin.sim import BaseMotion, Simulator

TWIST = np.array([0.05, 0.02, -0.03, 0.2, -0.1, 0.3])


def test_energy_is_conserved_without_friction_and_torque(design):
    """Zero gravity, motors unpowered, friction off, set moving: over 1 s at
    1 kHz the kinetic energy (the total energy) stays within 0.1 %."""
    sim = Simulator(design, dt=1e-3, friction=False, world_gravity=(0, 0, 0))
    sim.reset(design.home, twist=TWIST)
    dyn = MotorDynamics(design, sim.clm)
    e0 = dyn.kinetic_energy(sim.q, sim.v)
    worst = 0.0
    for _ in range(1000):
        sim.advance()
        worst = max(worst, abs(dyn.kinetic_energy(sim.q, sim.v) - e0))
    assert worst < 1e-3 * e0
    assert np.abs(sim.platform_pose.translation - design.home.translation).max() > 0.01   # it did move


def test_energy_with_gravity_over_a_short_fall(design):
    """Gravity on, motors unpowered: kinetic + potential energy is constant
    within 1 % of the energy exchanged over 0.1 s (at 10 kHz)."""
    sim = Simulator(design, dt=1e-3, substeps=10, friction=False)
    dyn = MotorDynamics(design, sim.clm)
    energy = lambda: dyn.kinetic_energy(sim.q, sim.v) + dyn.potential_energy(sim.q)  # noqa: E731
    e0 = energy()
    for _ in range(100):
        sim.advance()
    exchanged = dyn.kinetic_energy(sim.q, sim.v)
    assert exchanged > 1e-4
    assert abs(energy() - e0) < 0.01 * exchanged


def test_closure_drift_is_bounded(design):
    """Baumgarte keeps the ball joints within 1e-5 m over 1 s of motion at
    1 kHz; projection every 10 steps keeps them at round-off."""
    sim = Simulator(design, dt=1e-3, world_gravity=(0, 0, 0))
    sim.reset(design.home, twist=TWIST)
    drift = 0.0
    for _ in range(1000):
        sim.advance()
        drift = max(drift, sim.constraint_residual())
    assert drift < 1e-5
    sim = Simulator(design, dt=1e-3, world_gravity=(0, 0, 0), project_every=10)
    sim.reset(design.home, twist=TWIST)
    for _ in range(100):
        sim.advance()
    assert sim.constraint_residual() < 1e-10


def test_encoders_quantise_and_noise_is_seeded(design):
    sim = Simulator(design, world_gravity=(0, 0, 0))
    assert isinstance(sim, Robot)
    sim.reset(design.home, twist=TWIST)
    sim.advance(0.05)
    counts = sim.read_encoders()
    assert counts.dtype == np.int64
    step = 2 * math.pi / design.motor.encoder_counts
    err = sim.theta - counts_to_angles(counts, sim.counts_per_turn)
    assert ((err >= 0) & (err < step)).all() and np.abs(sim.theta).max() > 5 * step
    a = Simulator(design, encoder_noise=2.0, seed=7)
    b = Simulator(design, encoder_noise=2.0, seed=7)
    c = Simulator(design, encoder_noise=2.0, seed=8)
    ra = [a.read_encoders() for _ in range(20)]
    assert all((x == y).all() for x, y in zip(ra, [b.read_encoders() for _ in range(20)]))
    assert any((x != y).any() for x, y in zip(ra, [c.read_encoders() for _ in range(20)]))


def test_drive_saturation_is_flagged_and_bad_currents_raise(design):
    sim = Simulator(design)
    i_max = design.drive.peak_current
    sim.command_currents([0, 2 * i_max, -3 * i_max, 1.0, 0, 0])
    assert sim.saturated.tolist() == [False, True, True, False, False, False]
    assert np.allclose(sim.currents, [0, i_max, -i_max, 1.0, 0, 0])
    sim.advance()
    assert np.abs(sim.motor_torques).max() <= design.motor.peak_torque
    assert sim.torque_limited[1] == (design.motor.torque_constant * i_max > design.motor.peak_torque)
    with pytest.raises(u.InvalidInput):
        sim.command_currents([np.nan] * 6)
    with pytest.raises(u.InvalidInput):
        sim.command_currents([0.0] * 5)


def test_static_currents_hold_the_platform_against_a_push(design, target, rng):
    """Currents from eq. 30 (plus gravity) hold the robot still while a person
    pushes with a constant wrench."""
    pose = target.sample_poses(design, 1, rng)[0]
    sim = Simulator(design, initial_pose=pose, friction=False)
    dyn = MotorDynamics(design, sim.clm)
    push = np.array([2.0, -1.0, 1.5, 0.05, 0.02, -0.03])
    sim.external_wrench = push
    tau = dyn.gravity_torques(sim.q) + joint_torques(design, pose, -push)
    sim.command_currents(tau / design.motor.torque_constant)
    sim.advance(0.2)
    assert np.abs(sim.platform_pose.translation - pose.translation).max() < 1e-6
    # without the currents it moves
    sim.reset(pose)
    sim.external_wrench = push
    sim.advance(0.2)
    assert np.abs(sim.platform_pose.translation - pose.translation).max() > 1e-3


def test_gravity_follows_the_moving_base(design):
    tilt = lambda t: pin.SE3(pin.exp3(np.array([0.5 * t, 0.0, 0.0])), np.zeros(3))  # noqa: E731
    sim = Simulator(design, base_motion=BaseMotion(tilt))
    sim.advance(0.5)
    R = pin.exp3(np.array([0.5 * (sim.time - sim.physics_dt), 0.0, 0.0]))     # gravity of the last step's start
    assert np.allclose(sim.gravity, R.T @ np.array([0, 0, -9.80665]), atol=1e-9)
    # a base accelerating upwards at 2 m/s^2 weighs the robot more
    lift = lambda t: pin.SE3(np.eye(3), np.array([0.0, 0.0, t * t]))  # noqa: E731
    sim = Simulator(design, base_motion=BaseMotion(lift))
    sim.advance(0.01)
    assert np.allclose(sim.gravity, [0, 0, -9.80665 - 2.0], atol=1e-6)


def test_simulation_is_deterministic(design):
    def run(seed):
        sim = Simulator(design, encoder_noise=1.0, seed=seed)
        out = []
        for k in range(50):
            sim.command_currents(0.5 * np.sin(0.1 * k + np.arange(6)))
            sim.advance()
            out.append(sim.read_encoders())
        return np.array(out), sim.q
    (c1, q1), (c2, q2) = run(3), run(3)
    assert (c1 == c2).all() and (q1 == q2).all()


# ------------------------------------------------------------------ end stops and the closure guard
def test_unpowered_robot_comes_to_rest_on_its_stops_with_the_loop_closed(design):
    """Zero current from home for 3 s: the cranks fall (at about 7 rad/s) onto
    their lower stops and stay there, inside the motor range, every ball
    joint closed to 1e-5 m at every tick; the stops are flagged."""
    sim = Simulator(design, dt=1e-3)
    lo, hi = design.limits.theta[:, 0], design.limits.theta[:, 1]
    worst_gap, worst_out, fastest = 0.0, -np.inf, 0.0
    sim.command_currents(np.zeros(6))
    for _ in range(3000):
        sim.advance()
        worst_gap = max(worst_gap, sim.constraint_residual())
        worst_out = max(worst_out, float(np.max(np.maximum(lo - sim.theta, sim.theta - hi))))
        fastest = max(fastest, float(np.abs(sim.theta_dot).max()))
    assert fastest > 5.0                                    # a real fall, not a creep
    assert worst_gap <= 1e-5
    assert worst_out <= 1e-9                                # never past a stop
    assert np.allclose(sim.theta, lo, atol=1e-9)            # resting on the lower stops
    assert np.abs(sim.theta_dot).max() < 1e-9 and sim.at_stop.all()
    assert (sim.stop_torques > 0).all()                     # the stops hold the weight, pushing up
    # no stop without need: at home with gravity compensation, none touched
    still = Simulator(design)
    still.command_currents(MotorDynamics(design).gravity_torques(still.q) / design.motor.torque_constant)
    still.advance(0.05)
    assert not still.at_stop.any()


@pytest.mark.parametrize("signs", [(1, 1, 1, 1, 1, 1), (-1, -1, -1, -1, -1, -1), (1, -1, -1, -1, -1, 1)])
def test_a_huge_current_demand_saturates_and_no_state_leaves_the_limits(design, signs):
    """1e6 A demanded on every motor: the drives saturate (flagged), the motors
    make at most their peak torque, the cranks are stopped at their limits
    and the loop stays closed; no divergence."""
    sim = Simulator(design, dt=1e-3)
    lo, hi = design.limits.theta[:, 0], design.limits.theta[:, 1]
    worst_gap, worst_out = 0.0, -np.inf
    for _ in range(400):
        sim.command_currents(1e6 * np.array(signs, dtype=float))
        assert sim.saturated.all()
        sim.advance()
        assert np.abs(sim.motor_torques).max() <= design.motor.peak_torque
        worst_gap = max(worst_gap, sim.constraint_residual())
        worst_out = max(worst_out, float(np.max(np.maximum(lo - sim.theta, sim.theta - hi))))
    assert worst_gap <= 1e-5 and worst_out <= 1e-9
    assert sim.at_stop.any()
    assert np.isfinite(sim.q).all() and np.isfinite(sim.v).all()


def test_the_closure_guard_projects_when_the_gap_exceeds_its_bound(design):
    """Without Baumgarte stabilisation the closures drift in a fast motion; the
    guard puts the state back whenever the gap exceeds its bound, so the gap
    seen after every tick stays below it, and the projection is counted."""
    sim = Simulator(design, dt=1e-3, baumgarte=(0.0, 0.0), world_gravity=(0, 0, 0), closure_tolerance=1e-7,
                    stops=False)
    sim.reset(design.home, twist=5 * TWIST)
    for _ in range(200):
        sim.advance()
        assert sim.constraint_residual() <= 1e-7
    assert sim.projections > 0 and sim.max_closure_gap > 1e-7
    # and with the guard off (an infinite bound) the same run drifts past it
    free = Simulator(design, dt=1e-3, baumgarte=(0.0, 0.0), world_gravity=(0, 0, 0), closure_tolerance=np.inf,
                     stops=False)
    free.reset(design.home, twist=5 * TWIST)
    free.advance(0.2)
    assert free.constraint_residual() > 1e-7 and free.projections == 0


def test_a_broken_state_raises_simulation_diverged_naming_the_cause(design):
    sim = Simulator(design)
    sim.q = sim.q.copy()
    sim.q[sim.clm.motor_q[0]] += 2.5            # one crank turned by 143 deg alone: no assembly near
    sim.clm.project = lambda *a, **k: (_ for _ in ()).throw(u.NoConvergence("stalled", 20, 0.1))
    with pytest.raises(u.SimulationDiverged) as e:
        sim.advance()
    assert e.value.cause == "closure" and "ball joint" in str(e.value)


def test_the_plant_applies_the_one_friction_law(design):
    """One step with friction and no current equals one step without friction
    commanded the currents that make exactly ``-motor_friction(theta_dot)``;
    and friction is not negligible there (it changes the step)."""
    from urs6_pin.dynamics.friction import motor_friction
    kt = design.motor.torque_constant

    def moving(**kw):
        sim = Simulator(design, dt=1e-3, world_gravity=(0, 0, 0), **kw)
        sim.reset(design.home, twist=3 * TWIST)
        return sim

    with_friction, commanded, free = moving(), moving(friction=False), moving(friction=False)
    thd = with_friction.theta_dot
    assert np.abs(motor_friction(design.motor, thd)).min() > 1e-3      # every motor turning, every law term at work
    with_friction.command_currents(np.zeros(6))
    commanded.command_currents(-motor_friction(design.motor, thd) / kt)
    free.command_currents(np.zeros(6))
    for sim in (with_friction, commanded, free):
        sim.advance()
    assert np.abs(with_friction.v - commanded.v).max() < 1e-12
    assert np.abs(with_friction.v - free.v).max() > 1e-4


# ------------------------------------------------------------ incremental encoders at power-up
def _moved(sim):
    """The same motion on every simulator: set moving from home without gravity, 50 ms."""
    sim.reset(sim.design.home, twist=TWIST)
    sim.advance(0.05)


def test_encoder_zero_offsets_the_counts_and_nothing_else(design):
    """``encoder_zero`` given: every reading is the zeroed reading plus it (noise included, the same
    generator), the physics the same; a reset keeps it; read back as a copy."""
    zero = np.array([5, -7, 4096, -4096, 0, 123456])
    a = Simulator(design, world_gravity=(0, 0, 0), encoder_noise=0.7, seed=3)
    b = Simulator(design, world_gravity=(0, 0, 0), encoder_noise=0.7, seed=3, encoder_zero=zero)
    assert np.array_equal(a.encoder_zero, np.zeros(6)) and a.encoder_zero.dtype == np.int64
    for sim in (a, b):
        _moved(sim)
    assert np.array_equal(a.theta, b.theta) and np.abs(a.theta).max() > 0.01
    for _ in range(5):
        assert np.array_equal(b.read_encoders() - zero, a.read_encoders())
    z = b.encoder_zero
    z[0] = 99
    assert np.array_equal(b.encoder_zero, zero)
    with pytest.raises(u.InvalidInput, match="encoder_zero"):
        Simulator(design, encoder_zero=[0.5] * 6)
    with pytest.raises(u.InvalidInput, match="encoder_zero"):
        Simulator(design, encoder_zero="anywhere")


def test_power_up_counts_read_zero_where_the_cranks_are(design):
    """``encoder_zero="power_up"``: the counts read 0 at the initial configuration, and from there they
    count the encoder's edges: counts = floor(theta cpr / 2 pi) + zero, with zero = -floor(theta_0 cpr / 2 pi)."""
    theta0 = np.radians([-40.3, -35.0, -41.7, -38.2, -36.6, -39.9])
    sim = Simulator(design, initial_theta=theta0, encoder_zero="power_up")
    assert np.array_equal(sim.read_encoders(), np.zeros(6))
    k = design.motor.encoder_counts / (2 * math.pi)
    assert np.array_equal(sim.encoder_zero, -np.floor(theta0 * k))
    sim.command_currents(np.full(6, 0.5))
    sim.advance(0.05)
    assert np.abs(sim.read_encoders()).min() > 10                                     # it moved
    assert np.array_equal(sim.read_encoders(), np.floor(sim.theta * k) - np.floor(theta0 * k))


def test_random_power_up_counts_are_seeded_and_leave_the_noise_alone(design):
    cpr = design.motor.encoder_counts
    z = [Simulator(design, encoder_zero="random", seed=s).encoder_zero for s in (1, 1, 2)]
    assert np.array_equal(z[0], z[1]) and not np.array_equal(z[0], z[2])
    assert all(((-cpr <= x) & (x < cpr)).all() for x in z)
    a = Simulator(design, encoder_noise=2.0, seed=4)
    b = Simulator(design, encoder_noise=2.0, seed=4, encoder_zero="random")
    assert all(np.array_equal(a.read_encoders(), b.read_encoders() - b.encoder_zero) for _ in range(10))


def test_the_simulator_starts_at_given_motor_angles(design):
    """``initial_theta``: at rest at those motor angles (the cold DKP's pose); on the lower stops it stays
    there under gravity; beyond the stops, or with initial_pose too, InvalidInput naming the leg."""
    pose = pin.SE3(pin.exp3(np.radians([8.0, -5.0, 20.0])), design.home.translation + [0.02, -0.03, 0.01])
    theta0 = u.inverse_kinematics(design, pose)
    sim = Simulator(design, initial_theta=theta0)
    assert np.allclose(sim.theta, theta0, atol=1e-10) and not sim.theta_dot.any()
    assert sim.platform_pose.isApprox(pose, 1e-9)
    assert sim.constraint_residual() < 1e-9
    low = design.limits.theta[:, 0]
    rest = Simulator(design, initial_theta=low)
    rest.command_currents(np.zeros(6))
    rest.advance(0.1)
    assert np.abs(rest.theta - low).max() < 1e-12 and rest.at_stop.all()
    bad = low.copy()
    bad[3] -= 0.01
    with pytest.raises(u.InvalidInput, match=r"leg 4 \(index 3\).*beyond its stops"):
        Simulator(design, initial_theta=bad)
    with pytest.raises(u.InvalidInput, match="not both"):
        Simulator(design, initial_theta=theta0, initial_pose=design.home)
