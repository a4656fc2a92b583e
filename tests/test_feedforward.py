"""The fast feedforward (urs6_pin.dynamics.feedforward) against the reference inverse
dynamics (MotorDynamics.inverse_dynamics: linear solves on the constraint
Jacobian and a 24x24 solve) and the gravity torques.  No timing here: see
benchmarks/bench_feedforward.py."""
import numpy as np
import pinocchio as pin
import pytest

import urs6_pin as u
from urs6_pin.dynamics import MotorDynamics
from urs6_pin.dynamics.closed_loop import STANDARD_GRAVITY, ClosedLoopModel
from urs6_pin.dynamics.feedforward import Feedforward

GRAVITIES = {"down": (0.0, 0.0, -STANDARD_GRAVITY),
             # the base carried by a person, tilted by ~37 deg
             "tilted": tuple(STANDARD_GRAVITY * np.array([3.0, -4.0, -8.0]) / np.linalg.norm([3.0, -4.0, -8.0]))}


@pytest.fixture(scope="module")
def models(design):
    clm = ClosedLoopModel(design)
    return clm, MotorDynamics(design, clm), Feedforward(design, clm)


@pytest.fixture
def gravity_of(models):
    """Set the same gravity on the reference and the fast dynamics (each owns
    its model and its gravity); restored afterwards."""
    _, ref, ff = models
    old = ref.gravity

    def set_both(g):
        ref.gravity = g
        ff.gravity = g
    yield set_both
    set_both(old)


def random_motion(rng):
    """Twist ~0.1 m/s, ~1 rad/s; twist derivative ~1 m/s^2, ~10 rad/s^2."""
    return (np.concatenate([rng.normal(0, 0.1, 3), rng.normal(0, 1.0, 3)]),
            np.concatenate([rng.normal(0, 1.0, 3), rng.normal(0, 10.0, 3)]))


def random_wrench(rng):
    """~20 N, ~2 Nm on the platform."""
    return np.concatenate([rng.normal(0, 20.0, 3), rng.normal(0, 2.0, 3)])


@pytest.mark.parametrize("gravity", sorted(GRAVITIES))
@pytest.mark.parametrize("with_wrench", [False, True])
@pytest.mark.parametrize("friction", [True, False])
def test_equals_reference_on_random_target_states(models, gravity_of, design, target, rng,
                                                  gravity, with_wrench, friction):
    _, ref, ff = models
    gravity_of(GRAVITIES[gravity])
    poses = target.sample_poses(design, 60, rng, boundary_fraction=0.2)
    got, want = [], []
    for pose in poses:
        tw, twd = random_motion(rng)
        w = random_wrench(rng) if with_wrench else None
        got.append(ff.torques(pose, tw, twd, w, friction=friction))
        want.append(ref.inverse_dynamics(pose, tw, twd, external_wrench=w, friction=friction).torques)
    got, want = np.array(got), np.array(want)
    scale = max(1.0, np.abs(want).max())
    assert np.abs(got - want).max() <= 1e-9 * scale, np.abs(got - want).max()


@pytest.mark.parametrize("gravity", sorted(GRAVITIES))
def test_static_case_is_the_gravity_torques(models, gravity_of, design, target, rng, gravity):
    clm, ref, ff = models
    gravity_of(GRAVITIES[gravity])
    for pose in target.sample_poses(design, 20, rng):
        g = ref.gravity_torques(clm.q_from_pose(pose))
        for friction in (True, False):       # no motion: no friction
            tau = ff.torques(pose, np.zeros(6), np.zeros(6), friction=friction)
            assert np.abs(tau - g).max() <= 1e-10 * max(1.0, np.abs(g).max())
        assert np.abs(ff.torques(pose, None, None) - g).max() <= 1e-10 * max(1.0, np.abs(g).max())


def test_gravity_is_the_one_set_last(models, gravity_of, design):
    clm, ref, ff = models
    pose = design.home
    gravity_of((0.0, 0.0, -STANDARD_GRAVITY))
    down = ff.torques(pose, None, None)
    gravity_of((0.0, 0.0, 0.0))
    assert np.abs(ff.torques(pose, None, None)).max() < 1e-14
    gravity_of((0.0, 0.0, -2.0 * STANDARD_GRAVITY))
    assert np.allclose(ff.torques(pose, None, None), 2.0 * down, rtol=1e-12, atol=1e-14)


def test_external_wrench_is_the_statics(models, gravity_of, design, target, rng):
    """Zero gravity, no motion: the torques that hold a wrench on the platform
    are -K J^-T w (the platform is pushed by w, the motors resist)."""
    clm, ref, ff = models
    gravity_of((0.0, 0.0, 0.0))
    for pose in target.sample_poses(design, 10, rng):
        w = random_wrench(rng)
        K, J = u.jacobians(design, pose)
        want = -K @ np.linalg.solve(J.T, w)
        assert np.abs(ff.torques(pose, None, None, w) - want).max() <= 1e-10 * max(1.0, np.abs(want).max())


def test_own_closed_loop_model_and_matrix_pose(design, target, rng):
    ff = Feedforward(design)                    # builds its own ClosedLoopModel, gravity along -z
    ref = MotorDynamics(design)
    pose = target.sample_poses(design, 1, rng)[0]
    tw, twd = random_motion(rng)
    want = ref.inverse_dynamics(pose, tw, twd).torques
    assert np.abs(ff.torques(pose, tw, twd) - want).max() < 1e-10
    assert np.abs(ff.torques(pose.homogeneous, list(tw), tuple(twd)) - want).max() < 1e-10


def test_result_is_a_fresh_array(models, design, target, rng):
    _, _, ff = models
    p1, p2 = target.sample_poses(design, 2, rng)
    a = ff.torques(p1, *random_motion(rng))
    keep = a.copy()
    ff.torques(p2, *random_motion(rng))
    assert a.shape == (6,) and np.array_equal(a, keep)


def test_does_not_disturb_the_closed_loop_data(models, design, target, rng):
    clm, ref, ff = models
    pose = target.sample_poses(design, 1, rng)[0]
    q = clm.q_from_pose(pose)
    pin.forwardKinematics(clm.model, clm.data, q)
    before = clm.data.oMi[3].homogeneous.copy()
    ff.torques(design.home, *random_motion(rng))
    assert np.array_equal(clm.data.oMi[3].homogeneous, before)


@pytest.mark.parametrize("bad", [
    dict(twist=np.full(6, np.nan)),
    dict(twist=np.zeros(5)),
    dict(twist_dot=np.array([0, 0, np.inf, 0, 0, 0])),
    dict(twist_dot=np.zeros((2, 3))),
    dict(external_wrench=np.array([np.nan, 0, 0, 0, 0, 0])),
    dict(external_wrench=np.zeros(3)),
])
def test_invalid_motion_is_refused(models, design, bad):
    _, _, ff = models
    args = dict(twist=np.zeros(6), twist_dot=np.zeros(6), external_wrench=None) | bad
    with pytest.raises(u.InvalidInput):
        ff.torques(design.home, **args)


def test_invalid_pose_is_refused(models, design):
    _, _, ff = models
    R, p = design.home.rotation, design.home.translation
    bad = [pin.SE3(1.01 * R, p), pin.SE3(R, np.array([np.nan, 0.0, 0.3])),
           pin.SE3(R @ np.diag([1.0, 1.0, -1.0]), p), np.eye(3), np.full((4, 4), np.nan)]
    nan_rot = design.home.homogeneous.copy()
    nan_rot[0, 0] = np.nan
    bad.append(nan_rot)
    for pose in bad:
        with pytest.raises(u.InvalidInput):
            ff.torques(pose, np.zeros(6), np.zeros(6))


def test_unreachable_pose_names_the_legs(models, design):
    _, ref, ff = models
    far = pin.SE3(design.home.rotation, design.home.translation + np.array([0.0, 0.0, 1.0]))
    with pytest.raises(u.UnreachablePose) as got:
        ff.torques(far, np.zeros(6), np.zeros(6))
    with pytest.raises(u.UnreachablePose) as want:
        ref.inverse_dynamics(far, np.zeros(6), np.zeros(6))
    assert got.value.legs == want.value.legs
    assert np.allclose(got.value.discriminant, want.value.discriminant, rtol=1e-9, atol=1e-15)


# ------------------------------------------------------------------ the stages, each against the reference path
def test_stage_1_is_the_inverse_kinematics(models, design, target, rng):
    _, _, ff = models
    for pose in target.sample_poses(design, 20, rng, boundary_fraction=0.3):
        assert np.abs(ff.leg_angles(pose) - u.inverse_kinematics(design, pose)).max() < 1e-12


def test_stage_2_is_the_reference_tree_state(models, design, target, rng):
    clm, ref, ff = models
    for pose in target.sample_poses(design, 20, rng):
        tw, twd = random_motion(rng)
        q, v, a = ff.tree_state(pose, tw, twd)
        q_ref, v_ref, a_ref = ref.tree_state(pose, tw, twd)
        assert np.abs(q - q_ref).max() < 1e-12 or np.abs(pin.difference(clm.model, q, q_ref)).max() < 1e-12
        assert np.abs(v - v_ref).max() < 1e-10 * max(1.0, np.abs(v_ref).max())
        assert np.abs(a - a_ref).max() < 1e-9 * max(1.0, np.abs(a_ref).max())


def test_stage_3_solves_the_reference_tree_torques(models, design, target, rng):
    """From the reference's own tree state and rnea, virtual power gives the
    reference's 24x24 solve."""
    _, ref, ff = models
    for pose in target.sample_poses(design, 20, rng):
        tw, twd = random_motion(rng)
        w = random_wrench(rng)
        q, v, a = ref.tree_state(pose, tw, twd)
        want = ref.inverse_dynamics_tree(q, v, a, external_wrench=w, friction=False).torques
        ff.tree_state(pose, tw, twd)
        tau_tree = pin.rnea(ref.model, ref.data, q, v, a)
        got = ff.virtual_power(tau_tree, w, friction=False)
        assert np.abs(got - want).max() < 1e-9 * max(1.0, np.abs(want).max())


def test_fast_mass_matrix_is_the_reference(models, design, target, rng):
    clm, ref, ff = models
    for pose in target.sample_poses(design, 20, rng, boundary_fraction=0.3):
        M = ff.mass_matrix(pose)
        M_ref = ref.mass_matrix(clm.q_from_pose(pose))
        assert np.abs(M - M_ref).max() < 1e-12 * np.abs(M_ref).max()
        assert np.array_equal(M, M.T)
    # and it is the inertia of the motion: tau = M theta_ddot + bias, bias from zero motor accelerations
    pose = target.sample_poses(design, 1, rng)[0]
    tw, twd = random_motion(rng)
    _, v, a = ff.tree_state(pose, tw, twd)
    thd, thdd = v[clm.motor_v].copy(), a[clm.motor_v].copy()      # views of ff's buffers: copy them
    tau = ff.torques(pose, tw, twd, friction=False)
    assert np.abs(ff.mass_matrix(pose) @ thdd + ref.bias_torques(clm.q_from_pose(pose), thd)
                  - tau).max() < 1e-10 * max(1.0, np.abs(tau).max())


def test_motor_dynamics_terms_are_the_reference(models, design, target, rng):
    """M, the bias C theta_dot + g and g from one pass equal MotorDynamics'
    mass_matrix, bias_torques and gravity_torques."""
    clm, ref, ff = models
    for pose in target.sample_poses(design, 10, rng):
        tw, _ = random_motion(rng)
        M, bias, grav = ff.motor_dynamics(pose, tw)
        q = clm.q_from_pose(pose)
        thd = u.joint_velocities(design, pose, tw)
        assert np.abs(M - ref.mass_matrix(q)).max() < 1e-12 * np.abs(M).max()
        assert np.abs(bias - ref.bias_torques(q, thd)).max() < 1e-10 * max(1.0, np.abs(bias).max())
        assert np.abs(grav - ref.gravity_torques(q)).max() < 1e-12
