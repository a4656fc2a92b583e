"""Motor-space dynamics against independent truth: Pinocchio's constrained
forward dynamics, the potential energy, the analytic statics."""
import numpy as np
import pinocchio as pin
import pytest

import urs6_pin as u
from urs6_pin.dynamics import MotorDynamics
from urs6_pin.model.statics import joint_torques


@pytest.fixture(scope="module")
def dyn(design):
    return MotorDynamics(design)


def random_motion(rng):
    return np.concatenate([rng.normal(0, 0.1, 3), rng.normal(0, 1.0, 3)]), \
        np.concatenate([rng.normal(0, 1.0, 3), rng.normal(0, 10.0, 3)])


def test_inverse_then_forward_dynamics_reproduces_the_acceleration(dyn, design, target, rng):
    clm = dyn.clm
    m = dyn.model                   # MotorDynamics' own model: its gravity is dyn.gravity
    d = pin.Data(m)
    pin.initConstraintDynamics(m, d, clm.constraint_models, clm.constraint_datas)
    try:
        for gravity in ([0, 0, -9.81], [3.0, -4.0, -8.0]):
            dyn.gravity = gravity
            for pose in target.sample_poses(design, 10, rng):
                tw, twd = random_motion(rng)
                q, v, a = dyn.tree_state(pose, tw, twd)
                res = dyn.inverse_dynamics(pose, tw, twd, friction=False)
                tau = np.zeros(m.nv)
                tau[clm.motor_v] = res.torques
                ddq = pin.constraintDynamics(m, d, q, v, tau, clm.constraint_models, clm.constraint_datas)
                assert np.abs(ddq - a).max() < 1e-9 * max(1.0, np.abs(a).max())
                # Pinocchio's constraint forces (LOCAL: tip frame axes) are the closure forces
                pin.framesForwardKinematics(m, d, q)
                lam = np.array([d.oMf[f].rotation @ d.lambda_c[3 * i:3 * i + 3]
                                for i, f in enumerate(clm.tip_frames)])
                assert np.abs(lam - res.closure_forces).max() < 1e-8 * max(1.0, np.abs(lam).max())
    finally:
        dyn.gravity = [0, 0, -9.80665]


def test_mass_matrix_and_bias_split(dyn, design, target, rng):
    for pose in target.sample_poses(design, 5, rng):
        tw, twd = random_motion(rng)
        q, v, a = dyn.tree_state(pose, tw, twd)
        M = dyn.mass_matrix(q)
        assert np.allclose(M, M.T, atol=1e-15) and np.linalg.eigvalsh(M).min() > 0
        # rotor inertia is in it: M >= armature
        assert (np.diag(M) > design.motor.rotor_inertia).all()
        thd, thdd = v[dyn.clm.motor_v], a[dyn.clm.motor_v]
        tau = dyn.inverse_dynamics(pose, tw, twd, friction=False).torques
        assert np.abs(M @ thdd + dyn.bias_torques(q, thd) - tau).max() < 1e-12
        # kinetic energy of the loop = 1/2 thd^T M thd
        assert np.isclose(dyn.kinetic_energy(q, v), 0.5 * thd @ M @ thd, rtol=1e-12)


@pytest.mark.parametrize("gravity", [(0, 0, -9.80665), (6.0, 0.0, -7.0), (0.0, -9.80665, 0.0)])
def test_gravity_torques_are_the_derivative_of_the_potential_energy(dyn, design, target, rng, gravity):
    clm = dyn.clm
    pose = target.sample_poses(design, 1, rng)[0]
    theta = u.inverse_kinematics(design, pose)
    dyn.gravity = gravity
    try:
        g = dyn.gravity_torques(clm.q_from_pose(pose, theta))
        e = 1e-6
        dV = np.array([(dyn.potential_energy(clm.q_from_theta(theta + e * k, pose))
                        - dyn.potential_energy(clm.q_from_theta(theta - e * k, pose))) / (2 * e) for k in np.eye(6)])
    finally:
        dyn.gravity = (0, 0, -9.80665)
    # g is what the motors apply to hold still: the torque of gravity on them, -dV/dtheta, is -g
    assert np.abs(g - dV).max() < 1e-7
    assert np.abs(g).max() > 1e-3


def test_gravity_argument_leaves_the_model_gravity_alone(dyn, design):
    q = dyn.clm.q_from_pose(design.home)
    g1 = dyn.gravity_torques(q, gravity=(0, 0, -2 * 9.80665))
    assert np.allclose(dyn.gravity, (0, 0, -9.80665))
    assert np.allclose(g1, 2 * dyn.gravity_torques(q))


def test_external_wrench_matches_the_analytic_statics(dyn, design, target, rng):
    dyn.gravity = (0, 0, 0)
    try:
        for pose in target.sample_poses(design, 10, rng):
            w = rng.normal(size=6)
            tau = dyn.inverse_dynamics(pose, external_wrench=w, friction=False).torques
            # the platform pushes back with -w: eq. 30
            assert np.abs(tau - joint_torques(design, pose, -w)).max() < 1e-10
    finally:
        dyn.gravity = (0, 0, -9.80665)


def test_friction_is_added_at_the_motors(dyn, design, rng):
    tw, twd = random_motion(rng)
    pose = design.home
    with_f = dyn.inverse_dynamics(pose, tw, twd).torques
    without = dyn.inverse_dynamics(pose, tw, twd, friction=False).torques
    thd = u.joint_velocities(design, pose, tw)
    m = design.motor
    # the one friction law (urs6_pin.dynamics.friction): viscous + Coulomb smoothed over 0.05 rad/s
    assert np.allclose(with_f - without, m.viscous_friction * thd + m.coulomb_friction * np.tanh(thd / 0.05),
                       atol=1e-14)


def test_the_friction_law_has_one_meaning_in_both_its_forms(design, rng):
    """motor_friction (arrays) and motor_friction_scalar (one float, the
    feedforward's leg loop) agree, and the fast feedforward adds exactly it."""
    from urs6_pin.dynamics.feedforward import Feedforward
    from urs6_pin.dynamics.friction import motor_friction, motor_friction_scalar
    m = design.motor
    thd = np.concatenate([rng.normal(size=50) * 2.0, [0.0, 1e-4, -1e-4, 0.05, -0.05]])
    scalar = [motor_friction_scalar(m.viscous_friction, m.coulomb_friction, x) for x in thd]
    assert np.abs(np.array(scalar) - motor_friction(m, thd)).max() < 1e-16
    ff = Feedforward(design)
    tw, twd = random_motion(rng)
    diff = ff.torques(design.home, tw, twd) - ff.torques(design.home, tw, twd, friction=False)
    assert np.abs(diff - motor_friction(m, u.joint_velocities(design, design.home, tw))).max() < 1e-13


def test_bad_inputs_raise(dyn, design):
    with pytest.raises(u.InvalidInput):
        dyn.inverse_dynamics(np.full((4, 4), np.nan))
    with pytest.raises(u.InvalidInput):
        dyn.inverse_dynamics(design.home, twist=np.zeros(5))
    with pytest.raises(u.InvalidInput):
        dyn.inverse_dynamics(design.home, external_wrench=[np.nan] * 6)
    with pytest.raises(u.InvalidInput):
        dyn.gravity_torques(dyn.clm.q_from_pose(design.home), gravity=(1, 2))
    q = dyn.clm.q_from_pose(design.home)
    off = q.copy()
    off[dyn.clm.motor_q[2]] += 0.01                 # one motor moved without the rest: a ball joint opens
    for call in (lambda: dyn.gravity_torques(off), lambda: dyn.mass_matrix(off),
                 lambda: dyn.inverse_dynamics_tree(off, np.zeros(24), np.zeros(24)),
                 lambda: dyn.inverse_dynamics_tree(q, np.full(24, np.nan), np.zeros(24))):
        with pytest.raises(u.InvalidInput):
            call()


def test_figure_6_loads_equal_the_pinocchio_route(dyn, design):
    from urs6_pin.model.statics import load_torques_along_vertical
    z, tau = load_torques_along_vertical(design, load=3.0, span=0.06, n=5, directions={"-X": (-1, 0, 0)})
    dyn.gravity = (0, 0, 0)
    try:
        for zi, t in zip(z, tau["-X"]):
            pose = pin.SE3(design.home.rotation, design.home.translation + [0, 0, zi])
            ref = dyn.inverse_dynamics(pose, external_wrench=[-3.0, 0, 0, 0, 0, 0], friction=False).torques
            assert np.abs(t - ref).max() < 1e-10
    finally:
        dyn.gravity = (0, 0, -9.80665)


def test_the_compiled_friction_law_is_the_same_law(design, rng):
    """motor_friction_compiled (numba, the compiled loops' form) equals motor_friction."""
    from urs6_pin.dynamics.friction import motor_friction, motor_friction_compiled
    m = design.motor
    thd = np.concatenate([rng.normal(size=50) * 2.0, [0.0, 1e-4, -1e-4, 0.05, -0.05]])
    compiled = [motor_friction_compiled(m.viscous_friction, m.coulomb_friction, x) for x in thd]
    assert np.abs(np.array(compiled) - motor_friction(m, thd)).max() < 1e-15


def test_owners_sharing_one_parse_keep_their_own_gravity(design, target, rng):
    """Two Feedforwards, a MotorDynamics and a simulator on one
    ClosedLoopModel, each with another gravity (one of them changed midway):
    each gives what the same owner on its own model gives, bit for bit, and
    the gravity torques match the centre-of-mass route (the argument's
    gravity, no model touched); the shared model keeps zero gravity."""
    from urs6_pin.dynamics import ClosedLoopModel, Feedforward
    from urs6_pin.sim import Simulator
    down, side, tilted = (0.0, 0.0, -9.80665), (0.0, -9.80665, 0.0), (3.0, -4.0, -8.0)
    clm = ClosedLoopModel(design)
    ff_down, ff_side = Feedforward(design, clm, gravity=down), Feedforward(design, clm, gravity=side)
    md = MotorDynamics(design, clm, gravity=side)
    sim = Simulator(design, closed_loop=clm, world_gravity=tilted)
    alone = {g: Feedforward(design, gravity=g) for g in (down, side)}
    alone_sim = Simulator(design, world_gravity=tilted)
    poses = target.sample_poses(design, 6, rng)
    for k, pose in enumerate(poses):
        if k == 3:
            ff_down.gravity = tilted                     # one owner changes its gravity: nobody else's moves
            alone[down].gravity = tilted
        a = ff_down.torques(pose, None, None, friction=False)
        b = ff_side.torques(pose, None, None, friction=False)
        assert np.array_equal(a, alone[down].torques(pose, None, None, friction=False))
        assert np.array_equal(b, alone[side].torques(pose, None, None, friction=False))
        q = clm.q_from_pose(pose)
        np.testing.assert_allclose(b, md.gravity_torques(q), rtol=0, atol=1e-10)
        np.testing.assert_allclose(a, md.gravity_torques(q, gravity=down if k < 3 else tilted), rtol=0, atol=1e-10)
        sim.command_currents(np.full(6, 0.2))
        alone_sim.command_currents(np.full(6, 0.2))
        sim.advance(0.01)
        alone_sim.advance(0.01)
        assert np.array_equal(sim.q, alone_sim.q)
    assert np.array_equal(clm.model.gravity.linear, np.zeros(3))
    assert np.array_equal(sim.gravity, tilted) and np.array_equal(md.gravity, side)
    assert np.array_equal(ff_side.gravity, side) and np.array_equal(ff_down.gravity, tilted)
