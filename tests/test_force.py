"""Force capability against brute force over sampled directions (eq. 30)."""
import numpy as np
import pinocchio as pin

from urs6_pin.analysis.force import force_capability, force_capability_batch, force_ratio
from urs6_pin.model.statics import joint_torques, platform_wrench


def test_guaranteed_force_is_the_worst_sampled_direction(design, target, rng):
    for pose in target.sample_poses(design, 5, rng):
        cap = force_capability(design, pose)
        d = rng.normal(size=(20000, 3))
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        # brute force: the largest force in each direction with every |tau_i| <= 1 Nm
        per_dir = np.array([1.0 / np.abs(joint_torques(design, pose, np.r_[di, 0, 0, 0])).max() for di in d[:400]])
        A = np.column_stack([joint_torques(design, pose, e) for e in np.eye(6)])
        per_dir_all = 1.0 / np.abs(d @ A[:, :3].T).max(1)
        assert np.allclose(per_dir, per_dir_all[:400], rtol=1e-12)
        assert per_dir_all.min() >= cap.force * (1 - 1e-12)
        assert per_dir_all.min() <= cap.force * 1.01                # sampled directions get within 1 %
        # the weakest direction reaches exactly the guaranteed force, a motor at its limit
        tau = joint_torques(design, pose, np.r_[cap.force * cap.weakest_direction, 0, 0, 0])
        assert np.isclose(np.abs(tau).max(), design.motor.continuous_torque, rtol=1e-10)
        m = rng.normal(size=(20000, 3))
        m /= np.linalg.norm(m, axis=1, keepdims=True)
        per_m = 1.0 / np.abs(m @ A[:, 3:].T).max(1)
        assert cap.moment * (1 - 1e-12) <= per_m.min() <= cap.moment * 1.01


def test_force_ratio_is_eqs_31_32(design, rng):
    pose = design.home
    for f in (np.array([1.0, 0, 0, 0, 0, 0]), rng.normal(size=6)):
        r = force_ratio(design, pose, f)
        tau = joint_torques(design, pose, r * f / np.linalg.norm(f))
        assert np.isclose(np.abs(tau).max(), 1.0, rtol=1e-12)               # one motor at 1 Nm
        assert np.allclose(platform_wrench(design, pose, tau), r * f / np.linalg.norm(f), atol=1e-9)


def test_batch_equals_single(design, target, rng):
    R, P = target.sample(design, 20, rng)
    F, M = force_capability_batch(design, R, P)
    for i in range(20):
        c = force_capability(design, pin.SE3(R[i], P[i]))
        assert np.isclose(F[i], c.force, rtol=1e-12) and np.isclose(M[i], c.moment, rtol=1e-12)
