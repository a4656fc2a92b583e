"""The Pinocchio closed-loop model against the analytic kinematics."""
import numpy as np
import pinocchio as pin
import pytest

import urs6_pin as u
from urs6_pin.dynamics.closed_loop import ClosedLoopModel


@pytest.fixture(scope="module")
def clm(design):
    return ClosedLoopModel(design)


def test_index_maps_are_looked_up_by_name(clm):
    m = clm.model
    assert (m.nq, m.nv) == (25, 24)
    for i, (jq, jv) in enumerate(zip(clm.motor_q, clm.motor_v)):
        jid = m.getJointId(f"leg{i + 1}_motor")
        assert (m.joints[jid].idx_q, m.joints[jid].idx_v) == (jq, jv)
    jid = m.getJointId("platform_free")
    assert clm.platform_q.start == m.joints[jid].idx_q and m.joints[jid].nq == 7
    assert np.allclose(m.armature[clm.motor_v], clm.design.motor.rotor_inertia)
    assert np.count_nonzero(m.armature) == 6


def test_zero_configuration_is_the_assembled_home(clm, design):
    """q = 0 (Pinocchio's neutral) is home: zero motor angles, every ball joint
    closed (gap 0), the platform frame at the home pose."""
    q0 = pin.neutral(clm.model)
    assert np.abs(clm.constraint_residual(q0)).max() < 1e-15
    assert np.abs(clm.platform_pose(q0).homogeneous - design.home.homogeneous).max() < 1e-15
    assert np.abs(clm.q_from_pose(design.home) - q0).max() < 1e-12


def test_the_platform_part_of_q_is_the_pose_relative_to_home(clm, design, target, rng):
    """platform_q_from_pose and platform_pose are inverse, and agree with the
    platform frame Pinocchio's forward kinematics puts in the base frame."""
    data = clm.model.createData()
    fid = clm.model.getFrameId("platform")
    for pose in target.sample_poses(design, 10, rng):
        q = clm.q_from_pose(pose)
        assert np.allclose(q[clm.platform_q], clm.platform_q_from_pose(pose), atol=0)
        assert np.allclose(clm.platform_q_from_pose(pose.homogeneous), q[clm.platform_q], atol=0)
        pin.framesForwardKinematics(clm.model, data, q)
        assert np.abs(data.oMf[fid].homogeneous - pose.homogeneous).max() < 1e-14
        assert np.abs(clm.platform_pose(q).homogeneous - pose.homogeneous).max() < 1e-14
        rel = design.home.inverse() * pose
        assert np.abs(pin.XYZQUATToSE3(q[clm.platform_q]).homogeneous - rel.homogeneous).max() < 1e-14


def test_configurations_close_every_loop(clm, design, target, rng):
    lim = clm.model
    for pose in target.sample_poses(design, 200, rng, boundary_fraction=0.3):
        q = clm.q_from_pose(pose)
        assert np.abs(clm.constraint_residual(q)).max() < 1e-10
        assert np.allclose(q[clm.motor_q], u.inverse_kinematics(design, pose))
        assert (q >= lim.lowerPositionLimit - 1e-12).all() and (q <= lim.upperPositionLimit + 1e-12).all()
    pose = target.sample_poses(design, 1, rng)[0]
    q1 = clm.q_from_theta(u.inverse_kinematics(design, pose))
    assert np.abs(q1 - clm.q_from_pose(pose)).max() < 1e-10


def test_constraint_jacobian_and_drift_against_finite_differences(clm, design, target, rng):
    pose = target.sample_poses(design, 1, rng)[0]
    q = clm.q_from_pose(pose)
    Jc = clm.constraint_jacobian(q)
    v = rng.normal(size=clm.model.nv)
    e = 1e-6
    c = lambda t: clm.constraint_residual(pin.integrate(clm.model, q, t * v))  # noqa: E731
    assert np.abs(Jc @ v - (c(e) - c(-e)) / (2 * e)).max() < 1e-8
    e = 1e-4
    gamma = clm.constraint_drift(q, v)          # second derivative along q(t) = q (+) t v, i.e. a = 0
    assert np.abs(gamma - (c(e) - 2 * c(0) + c(-e)) / e ** 2).max() < 1e-5 * max(1, np.abs(gamma).max())


def test_velocity_map_equals_the_analytic_k_inverse_j(clm, design, target, rng):
    for pose in target.sample_poses(design, 20, rng):
        q = clm.q_from_pose(pose)
        G = clm.velocity_map(q)
        assert np.abs(clm.constraint_jacobian(q) @ G).max() < 1e-12
        assert np.allclose(G[clm.motor_v], np.eye(6), atol=1e-14)
        K, J = u.jacobians(design, pose)
        twist_per_thetadot = np.linalg.solve(J, K)           # xdot = J^-1 K thetadot
        Gff = G[clm.platform_v]
        R = pose.rotation
        assert np.abs(np.vstack([R @ Gff[:3], R @ Gff[3:]]) - twist_per_thetadot).max() < 1e-10
        tw = rng.normal(size=6)
        v = clm.v_from_twist(q, tw)
        assert np.allclose(clm.twist_from_platform_v(pose, v[clm.platform_v]), tw, atol=1e-12)


def test_bad_gravity_raises(design):
    clm = ClosedLoopModel(design)
    with pytest.raises(u.InvalidInput):
        clm.dynamics_model(gravity=(0, 0))
    with pytest.raises(u.InvalidInput):
        clm.dynamics_model(gravity=(0, 0, np.nan))
    with pytest.raises(u.InvalidInput):
        clm.dynamics_model(gravity="down")


def test_the_description_has_no_gravity_and_owners_get_their_own(design):
    clm = ClosedLoopModel(design)
    assert np.array_equal(clm.model.gravity.linear, np.zeros(3))
    m = clm.dynamics_model((1.0, 2.0, 3.0))
    assert np.array_equal(m.gravity.linear, [1.0, 2.0, 3.0]) and np.array_equal(clm.model.gravity.linear, np.zeros(3))
    assert np.array_equal(m.armature, clm.model.armature)


def test_a_rotated_home_is_the_zero_configuration_too(design, target, rng):
    """The same robot with its platform frame turned by R0 (home R0, the
    ball centres, inertia and socket axes expressed in the turned frame):
    q = 0 is still the assembled home, and a pose of the turned frame gives
    the motor angles of the original robot at the same platform."""
    R0 = pin.rpy.rpyToMatrix(0.2, -0.1, 0.7)
    turned = design.replace(home=pin.SE3(design.home.rotation @ R0, design.home.translation),
                            c_platform=design.c_platform @ R0, platform_com=R0.T @ design.platform_com,
                            platform_inertia=R0.T @ design.platform_inertia @ R0, ball_axis=design.ball_axis @ R0)
    clm = ClosedLoopModel(turned)
    q0 = pin.neutral(clm.model)
    assert np.abs(clm.constraint_residual(q0)).max() < 1e-14
    assert np.abs(clm.platform_pose(q0).homogeneous - turned.home.homogeneous).max() < 1e-15
    original = ClosedLoopModel(design)
    for pose in target.sample_poses(design, 5, rng):
        M = pose * pin.SE3(R0, np.zeros(3))
        q = clm.q_from_pose(M)
        assert np.abs(clm.platform_pose(q).homogeneous - M.homogeneous).max() < 1e-14
        assert np.abs(clm.constraint_residual(q)).max() < 1e-10
        assert np.abs(q[clm.motor_q] - original.q_from_pose(pose)[original.motor_q]).max() < 1e-10


def test_the_closure_gap_is_the_largest_tip_to_ball_distance(clm, design):
    """closure_gap (from the closures' calc) against the frames' vector residual
    (framesForwardKinematics), off the loop in random directions; None reads
    what constraintDynamics left; a NaN state is an infinite gap, never 0."""
    rng = np.random.default_rng(3)
    q0 = clm.q_from_pose(design.home)
    assert clm.closure_gap(q0) < 1e-14
    for _ in range(20):
        q = pin.integrate(clm.model, q0, rng.normal(0, 0.02, clm.model.nv))
        expected = np.linalg.norm(clm.constraint_residual(q).reshape(6, 3), axis=1).max()
        assert expected > 1e-4
        assert abs(clm.closure_gap(q) - expected) <= 1e-15 + 1e-12 * expected
    m = clm.dynamics_model()
    data = m.createData()
    pin.initConstraintDynamics(m, data, clm.constraint_models, clm.constraint_datas)
    pin.constraintDynamics(m, data, q, np.zeros(m.nv), np.zeros(m.nv), clm.constraint_models, clm.constraint_datas)
    assert abs(clm.closure_gap() - expected) <= 1e-12 * expected
    bad = q.copy()
    bad[0] = np.nan
    assert clm.closure_gap(bad) == np.inf


def test_a_shared_parse_and_own_scratch(design, rng):
    """with_own_data shares the parsed model (nothing parsed again) and owns
    its scratch: two simulators on one ClosedLoopModel with different
    Baumgarte gains move as each would alone, bit for bit; a model of another
    Design object is refused with a message naming the cause."""
    from urs6_pin.dynamics import Feedforward, shared_closed_loop
    from urs6_pin.sim import Simulator
    clm = ClosedLoopModel(design)
    own = clm.with_own_data()
    assert own.model is clm.model and own.data is not clm.data
    assert own.constraint_models is not clm.constraint_models and own.joint_frames is clm.joint_frames
    gains = [(400.0, 40.0), (50.0, 5.0)]
    shared = [Simulator(design, closed_loop=clm, baumgarte=g) for g in gains]
    alone = [Simulator(design, baumgarte=g) for g in gains]
    for sim in shared + alone:
        sim.reset(design.home, twist=[0.05, 0.0, 0.02, 0.3, -0.2, 0.4])
    for _ in range(100):
        for a, b in zip(shared, alone):
            a.command_currents(np.full(6, 0.5))
            b.command_currents(np.full(6, 0.5))
            a.advance()
            b.advance()
    for a, b in zip(shared, alone):
        assert np.array_equal(a.q, b.q) and np.array_equal(a.v, b.v)
    assert not np.array_equal(shared[0].q, shared[1].q)        # the gains differ, and each kept its own
    assert shared_closed_loop(design, clm) is clm
    other = u.Design.default()                                 # the same file, another Design object
    for build in (lambda: Feedforward(other, clm), lambda: Simulator(other, closed_loop=clm)):
        with pytest.raises(u.InvalidInput, match="another Design object"):
            build()
    with pytest.raises(u.InvalidInput, match="ClosedLoopModel"):
        shared_closed_loop(design, "not a model")
