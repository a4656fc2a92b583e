"""Analytic kinematics against independent truth: round trips, the constraint
equations themselves, finite differences, the paper's printed formulas."""
import math

import numpy as np
import pinocchio as pin
import pytest
from conftest import random_pose

import urs6_pin as u
from urs6_pin.model import kinematics as kin
from urs6_pin.model.statics import joint_torques, platform_wrench


def leg_lengths(design, pose, theta):
    c = u.platform_points(design, pose)
    b = u.proximal_points(design, theta)
    return np.linalg.norm(c - b, axis=-1)


def constraint(design, pose, theta):
    """Phi_i = |c_i - b_i|^2 - h_i^2: the truth every kinematic quantity derives from."""
    c = u.platform_points(design, pose)
    b = u.proximal_points(design, theta)
    return ((c - b) ** 2).sum(-1) - design.h ** 2


def displaced(pose, twist, eps):
    """Pose moved by eps * twist, twist = [pdot, omega] in the base frame."""
    return pin.SE3(pin.exp3(eps * twist[3:]) @ pose.rotation, pose.translation + eps * twist[:3])


# ------------------------------------------------------------------ IKP
def test_home_is_theta_zero(design):
    assert np.abs(u.inverse_kinematics(design, design.home)).max() < 1e-9


def test_ikp_dkp_round_trip_10000_target_poses(design, target, rng):
    R, p = target.sample(design, 10_000, rng, boundary_fraction=0.2)
    theta = u.inverse_kinematics_batch(design, R, p)
    assert np.abs(leg_lengths(design, pin.SE3(R[0], p[0]), theta[0]) - design.h).max() < 1e-12
    worst_p = worst_r = 0.0
    for i in range(len(R)):
        M = u.forward_kinematics(design, theta[i])      # cold start: continuation from home
        worst_p = max(worst_p, np.abs(M.translation - p[i]).max())
        worst_r = max(worst_r, np.linalg.norm(pin.log3(R[i].T @ M.rotation)))
    assert worst_p < 1e-10 and worst_r < 1e-10, (worst_p, worst_r)


def test_batch_equals_single(design, target, rng):
    R, p = target.sample(design, 200, rng)
    batch = u.inverse_kinematics_batch(design, R, p, chunk=37)
    single = np.array([u.inverse_kinematics(design, pin.SE3(R[i], p[i])) for i in range(200)])
    assert np.abs(batch - single).max() < 1e-13


def test_all_64_solutions_satisfy_the_leg_constraints(design, rng):
    for _ in range(20):
        pose = random_pose(design, rng)
        sols = u.inverse_kinematics_all(design, pose)
        assert sols.shape == (64, 6)
        for row in sols:
            assert np.abs(leg_lengths(design, pose, row) - design.h).max() < 1e-12
        # the two roots of each leg differ (the pose is not on a leg's workspace boundary)
        assert (np.abs(sols[0] - sols[63]) > 1e-6).all()
        # row k has leg i on branch (k >> i) & 1, and branch=k selects it
        k = int(rng.integers(64))
        assert np.allclose(u.inverse_kinematics(design, pose, branch=k), sols[k])
        assert np.allclose(u.inverse_kinematics(design, pose, branch=kin.branch_bits(k)), sols[k])


def test_branch_0_is_the_papers_eq_10_root(design, rng):
    pose = random_pose(design, rng)
    c = u.platform_points(design, pose)[None]
    K, L, M = [x[0] for x in u.legs.ikp_coefficients(design.legs, c)]
    # eq. 10 with the discriminant of eq. 9 (the printed M^2 + K^2 - L^2 is an erratum)
    t10 = 2 * np.arctan((-M + np.sqrt(M * M - K * K + L * L)) / (K - L))
    t11 = 2 * np.arctan((-M - np.sqrt(M * M - K * K + L * L)) / (K - L))
    wrap = lambda x: np.angle(np.exp(1j * x))  # noqa: E731
    assert np.abs(wrap(u.inverse_kinematics(design, pose, branch=0) - t10)).max() < 1e-9
    assert np.abs(wrap(u.inverse_kinematics(design, pose, branch=63) - t11)).max() < 1e-9
    # branch 0 has K_ii > 0, branch 1 K_ii < 0
    K0, _ = u.jacobians(design, pose, u.inverse_kinematics(design, pose, branch=0))
    K1, _ = u.jacobians(design, pose, u.inverse_kinematics(design, pose, branch=63))
    assert (np.diag(K0) > 0).all() and (np.diag(K1) < 0).all()


def test_ikp_roots_handle_k_equal_l(rng):
    """Eqs. 10-11 divide by K - L (K = L when theta = pi is a root); the atan2
    form must give both roots of eq. 3 there, and everywhere else."""
    M = rng.normal(size=(1, 6))
    L = rng.normal(size=(1, 6))
    K = L.copy()
    K[0, 3:] = rng.normal(size=3) * 0.5          # half the legs generic
    disc = L * L + M * M - K * K
    assert (disc > 0).all()
    th = u.legs.leg_branch_angles(K, L, M, disc)[0]
    assert np.abs(K + L * np.cos(th) + M * np.sin(th)).max() < 1e-12
    assert np.allclose(np.abs(th[:, :3]).max(0), np.pi)        # theta = pi is one root where K = L
    assert (np.abs(th) <= np.pi).all()


def test_reachability_names_the_failing_legs(design):
    far = pin.SE3(design.home.rotation, design.home.translation + [0.4, 0, 0])
    with pytest.raises(u.UnreachablePose) as e:
        u.inverse_kinematics(design, far)
    r = u.reachability(design, far)
    assert set(e.value.legs) == set(np.flatnonzero(~r.reachable)) and len(e.value.legs) > 0
    assert (r.discriminant[list(e.value.legs)] < 0).all()
    assert "leg" in str(e.value) and "discriminant" in str(e.value)
    R = np.stack([design.home.rotation, far.rotation])
    P = np.stack([design.home.translation, far.translation])
    with pytest.raises(u.UnreachablePose):
        u.inverse_kinematics_batch(design, R, P)
    th, ok = u.inverse_kinematics_batch(design, R, P, return_mask=True)
    assert ok.tolist() == [True, False] and np.isfinite(th).all()


# ------------------------------------------------------------------ DKP
def test_dkp_warm_start_and_proper_rotation(design, rng):
    pose = random_pose(design, rng)
    theta = u.inverse_kinematics(design, pose)
    guess = pin.SE3(pin.exp3(np.full(3, 2e-4)) @ pose.rotation, pose.translation + 1e-4)
    M = u.forward_kinematics(design, theta, guess=guess)
    assert np.abs(M.homogeneous - pose.homogeneous).max() < 1e-12
    R = M.rotation
    assert np.abs(R.T @ R - np.eye(3)).max() < 1e-15 and np.linalg.det(R) > 0
    solver = u.DKPSolver(design)
    solver.solve(theta, guess)
    assert solver.iterations <= 3
    # the 12 equations of eq. 13 hold at the solution
    s = np.concatenate([M.translation, M.rotation.T.ravel()])
    assert np.abs(kin.dkp_residual(design, s, u.proximal_points(design, theta))).max() < 1e-14


def test_dkp_jacobian_is_the_derivative_of_eq_13(design, rng):
    pose = random_pose(design, rng)
    theta = u.inverse_kinematics(design, pose)
    b = u.proximal_points(design, theta)
    s = np.concatenate([pose.translation + 0.003, (pose.rotation + 0.01 * rng.normal(size=(3, 3))).T.ravel()])
    J = u.DKPSolver(design).jacobian(s, b)
    Jfd = np.empty((12, 12))
    for j in range(12):
        e = np.zeros(12)
        e[j] = 1e-6
        Jfd[:, j] = (kin.dkp_residual(design, s + e, b) - kin.dkp_residual(design, s - e, b)) / 2e-6
    assert np.abs(J - Jfd).max() < 1e-8


def test_dkp_raises_on_unreachable_theta(design):
    with pytest.raises(u.NoConvergence) as e:
        u.forward_kinematics(design, np.full(6, 3.0))
    assert e.value.iterations >= 0 and "continuation" in str(e.value)


def test_dkp_iteration_cap_raises(design, rng):
    pose = random_pose(design, rng)
    theta = u.inverse_kinematics(design, pose)
    far = pin.SE3(pin.exp3(np.array([0.5, 0.0, 0.0])) @ pose.rotation, pose.translation + 0.03)
    with pytest.raises(u.NoConvergence) as e:
        u.DKPSolver(design, max_iter=2).solve(theta, far)
    assert e.value.iterations == 2 and e.value.residual > 1e-6
    nan_guess = pin.SE3(pose.rotation, np.full(3, np.nan))
    with pytest.raises(u.InvalidInput, match="guess"):
        u.forward_kinematics(design, theta, guess=nan_guess)


def test_fast_dkp_agrees_with_the_ikp_and_gives_j_and_k_at_the_solution(design, rng):
    """FastDKP (6-unknown Newton on SE3), warm from a guess 1 mm / 0.6 deg
    off, over 200 target poses: the pose the IKP started from to 1e-9 (its
    tolerance is 1e-11 m on the leg lengths; J^-1 amplifies it), a
    proper rotation, the legs' lengths to its tolerance, and J and K's
    diagonal equal to jacobians_diag's at that pose."""
    fast = kin.FastDKP(design)
    for _ in range(200):
        pose = random_pose(design, rng)
        theta = u.inverse_kinematics(design, pose)
        guess = pin.SE3(pin.exp3(rng.normal(size=3) * 0.006) @ pose.rotation, pose.translation + rng.normal(size=3) * 6e-4)
        M = fast.solve(theta, guess)
        assert np.abs(M.homogeneous - pose.homogeneous).max() < 1e-9
        R = M.rotation
        assert np.abs(R.T @ R - np.eye(3)).max() < 1e-14 and np.linalg.det(R) > 0
        assert np.abs(leg_lengths(design, M, theta) - design.h).max() <= fast.tol
        assert 1 <= fast.iterations <= 5 and fast.residual <= fast.tol
        Kd, J = u.jacobians_diag(design, M, theta)
        assert np.abs(fast.J - J).max() < 1e-8 and np.abs(fast.k_diagonal() - Kd).max() < 1e-8


def test_fast_dkp_accepts_a_small_last_step_only_when_its_error_is_within_tol(design, rng):
    """The warm solve of a control tick: a guess 1e-7 to 3e-6 off (the size
    of a tick's prediction error).  A step accepted without a second residual
    leaves leg-length errors within tol (the true ones, from the IKP's
    pose; ``residual`` is then tol itself); beyond the bound the residual is
    evaluated again after the step."""
    fast = kin.FastDKP(design)
    seen = set()
    for size in np.geomspace(1e-7, 3e-6, 40):
        pose = random_pose(design, rng)
        theta = u.inverse_kinematics(design, pose)
        d = rng.normal(size=6)
        d *= size / np.linalg.norm(d)
        guess = pin.SE3(pin.exp3(d[3:]) @ pose.rotation, pose.translation + d[:3])
        M = fast.solve(theta, guess)
        seen.add(fast.residual == fast.tol)                # accepted on the step's size
        assert fast.iterations == 1
        assert np.abs(leg_lengths(design, M, theta) - design.h).max() <= fast.tol
    assert seen == {True, False}


def test_fast_dkp_errors(design, rng):
    """A guess too far (iteration cap) raises NoConvergence with its
    iterations and residual; NaN or inf in theta or the guess, or a wrong
    shape, raise InvalidInput naming the argument; the solver still works
    afterwards."""
    pose = random_pose(design, rng)
    theta = u.inverse_kinematics(design, pose)
    far = pin.SE3(pin.exp3(np.array([0.5, 0.0, 0.0])) @ pose.rotation, pose.translation + 0.03)
    with pytest.raises(u.NoConvergence) as e:
        kin.FastDKP(design, max_iter=1).solve(theta, far)
    assert e.value.iterations == 1 and e.value.residual > 1e-6 and "forward_kinematics" in str(e.value)
    fast = kin.FastDKP(design)
    for bad in (np.full(6, np.nan), np.array([0, 0, np.inf, 0, 0, 0.0]), np.zeros(5)):
        with pytest.raises(u.InvalidInput, match="theta"):
            fast.solve(bad, pose)
    with pytest.raises(u.InvalidInput, match="guess"):
        fast.solve(theta, pin.SE3(pose.rotation, np.full(3, np.nan)))
    assert np.abs(fast.solve(theta, pose).homogeneous - pose.homogeneous).max() < 1e-10


def test_assembly_modes(design, rng):
    pose = random_pose(design, rng)
    theta = u.inverse_kinematics(design, pose)
    modes = u.assembly_modes(design, theta, n_starts=300, seed=1)
    assert len(modes) >= 2
    # the working-mode pose is among them, and every mode solves the DKP equations
    assert min(np.abs(m.homogeneous - pose.homogeneous).max() for m in modes) < 1e-9
    b = u.proximal_points(design, theta)
    for m in modes:
        s = np.concatenate([m.translation, m.rotation.T.ravel()])
        assert np.abs(kin.dkp_residual(design, s, b)).max() < 1e-10
    for i in range(len(modes)):
        for j in range(i):
            assert np.abs(modes[i].homogeneous - modes[j].homogeneous).max() > 1e-6


# ------------------------------------------------------------ Jacobians
def test_k_and_j_are_derivatives_of_the_constraints(design, rng):
    for _ in range(10):
        pose = random_pose(design, rng)
        theta = u.inverse_kinematics(design, pose)
        K, J = u.jacobians(design, pose)
        eps = 1e-6
        # dPhi = 2 (J xdot - K thetadot)
        Jfd = np.column_stack([(constraint(design, displaced(pose, e, eps), theta)
                                - constraint(design, displaced(pose, e, -eps), theta)) / (4 * eps)
                               for e in np.eye(6)])
        Kfd = np.column_stack([-(constraint(design, pose, theta + eps * e)
                                 - constraint(design, pose, theta - eps * e)) / (4 * eps) for e in np.eye(6)])
        assert np.abs(J - Jfd).max() < 1e-9
        assert np.abs(K - Kfd).max() < 1e-9
        assert np.count_nonzero(K - np.diag(np.diag(K))) == 0


class Trajectory:
    """Smooth pose trajectory with exact twist and twist derivative:
    R(t) = exp(alpha(t) n1) exp(beta(t) n2) R0, p(t) = p0 + A sin(w t + phi)."""

    def __init__(self, design, rng):
        self.R0 = random_pose(design, rng).rotation
        self.p0 = design.home.translation + rng.uniform(-0.02, 0.02, 3)
        self.A = rng.uniform(-0.02, 0.02, 3)
        self.w = rng.uniform(1, 4, 3)
        self.phi = rng.uniform(0, 6, 3)
        self.n1, self.n2 = [v / np.linalg.norm(v) for v in rng.normal(size=(2, 3))]
        self.a = rng.uniform(0.1, 0.3, 3)   # alpha = a0 sin(a1 t + a2)
        self.bb = rng.uniform(0.1, 0.3, 3)

    def _ang(self, c, t):
        return c[0] * math.sin(c[1] * t + c[2]), c[0] * c[1] * math.cos(c[1] * t + c[2]), \
            -c[0] * c[1] ** 2 * math.sin(c[1] * t + c[2])

    def pose(self, t):
        al, be = self._ang(self.a, t)[0], self._ang(self.bb, t)[0]
        R = pin.exp3(al * self.n1) @ pin.exp3(be * self.n2) @ self.R0
        return pin.SE3(R, self.p0 + self.A * np.sin(self.w * t + self.phi))

    def twist(self, t):
        al, ald, aldd = self._ang(self.a, t)
        be, bed, bedd = self._ang(self.bb, t)
        R1 = pin.exp3(al * self.n1)
        m = R1 @ self.n2
        om = ald * self.n1 + bed * m
        omd = aldd * self.n1 + bedd * m + bed * ald * np.cross(self.n1, m)
        pd = self.A * self.w * np.cos(self.w * t + self.phi)
        pdd = -self.A * self.w ** 2 * np.sin(self.w * t + self.phi)
        return np.concatenate([pd, om]), np.concatenate([pdd, omd])


def test_trajectory_twist_is_the_pose_derivative(design, rng):
    tr = Trajectory(design, rng)
    t, e = 0.3, 1e-6
    xd, xdd = tr.twist(t)
    Mp, Mm = tr.pose(t + e), tr.pose(t - e)
    assert np.abs((Mp.translation - Mm.translation) / (2 * e) - xd[:3]).max() < 1e-8
    assert np.abs(pin.log3(Mp.rotation @ Mm.rotation.T) / (2 * e) - xd[3:]).max() < 1e-8
    assert np.abs((tr.twist(t + e)[0] - tr.twist(t - e)[0]) / (2 * e) - xdd).max() < 1e-7


def test_kdot_jdot_and_eq_34_against_finite_differences(design, rng):
    for _ in range(5):
        tr = Trajectory(design, rng)
        for t in (0.0, 0.7, 1.9):
            M = tr.pose(t)
            xd, xdd = tr.twist(t)
            e = 1e-5
            Kp, Jp = u.jacobians(design, tr.pose(t + e))
            Km, Jm = u.jacobians(design, tr.pose(t - e))
            Kdot, Jdot = u.jacobian_derivatives(design, M, xd)
            assert np.abs(Kdot - (Kp - Km) / (2 * e)).max() < 1e-7
            assert np.abs(Jdot - (Jp - Jm) / (2 * e)).max() < 1e-7
            # theta(t) from the IKP: first and second differences
            th = [u.inverse_kinematics(design, tr.pose(t + k * 1e-4)) for k in (-1, 0, 1)]
            thd, thdd = u.joint_accelerations(design, M, xd, xdd)
            assert np.abs(thd - (th[2] - th[0]) / 2e-4).max() < 1e-6
            assert np.abs(thdd - (th[2] - 2 * th[1] + th[0]) / 1e-8).max() < 1e-3 * max(1, np.abs(thdd).max())
            assert np.allclose(u.joint_velocities(design, M, xd), thd, atol=1e-12)


def test_virtual_power(design, rng):
    for _ in range(20):
        pose = random_pose(design, rng)
        f = rng.normal(size=6)
        xd = rng.normal(size=6)
        c = joint_torques(design, pose, f)
        thd = u.joint_velocities(design, pose, xd)
        assert math.isclose(thd @ c, xd @ f, rel_tol=1e-10, abs_tol=1e-12)
        assert np.allclose(platform_wrench(design, pose, c), f, atol=1e-10)


def test_singularity_measures_at_home(design):
    m = u.singularity_measures(design, design.home)
    assert m.sigma_min > 0.1 and m.k_min > 0.2 and m.condition < 20
    # sigma_min is a singular value of the scaled J
    K, J = u.jacobians(design, design.home)
    k = design.legs
    Jn = J / design.h[:, None]
    Jn[:, 3:] /= k.char_length
    assert math.isclose(np.linalg.svd(Jn, compute_uv=False).min(), m.sigma_min, rel_tol=1e-12)


def test_singular_leg_raises(design):
    """Drive leg 0 to the edge of its workspace (discriminant 0): K_00 = 0."""
    pose = design.home
    d = np.array([1.0, 0, 0])
    lo, hi = 0.0, 0.4
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        try:
            u.inverse_kinematics(design, pin.SE3(pose.rotation, pose.translation + mid * d))
            lo = mid
        except u.UnreachablePose:
            hi = mid
    edge = pin.SE3(pose.rotation, pose.translation + lo * d)
    with pytest.raises(u.SingularConfiguration):
        u.joint_velocities(design, edge, np.ones(6))
    with pytest.raises(u.SingularConfiguration):
        platform_wrench(design, edge, np.ones(6))


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize("bad", [
    np.full((4, 4), np.nan),
    np.block([[np.eye(3) * 1.01, np.zeros((3, 1))], [np.zeros((1, 3)), np.ones((1, 1))]]),
    np.block([[np.diag([1, 1, -1.0]), np.zeros((3, 1))], [np.zeros((1, 3)), np.ones((1, 1))]]),
    np.eye(3),
    np.zeros((4, 4)),
])
def test_bad_poses_raise(design, bad):
    with pytest.raises(u.InvalidInput):
        u.inverse_kinematics(design, bad)
    with pytest.raises(u.InvalidInput):
        u.jacobians(design, bad)


def test_nan_in_se3_raises(design):
    M = design.home.copy()
    M.translation = np.array([0, np.nan, 0.1])
    with pytest.raises(u.InvalidInput):
        u.inverse_kinematics(design, M)
    M = design.home.copy()
    R = M.rotation.copy()
    R[0, 0] = np.nan
    M.rotation = R
    with pytest.raises(u.InvalidInput):
        u.inverse_kinematics(design, M)


@pytest.mark.parametrize("theta", [np.zeros(5), np.zeros((6, 1)), [0, 0, 0, 0, 0, np.nan], [np.inf] * 6])
def test_bad_theta_raises(design, theta):
    with pytest.raises(u.InvalidInput):
        u.forward_kinematics(design, theta)


def test_bad_branch_and_twist_raise(design):
    with pytest.raises(u.InvalidInput):
        u.inverse_kinematics(design, design.home, branch=64)
    with pytest.raises(u.InvalidInput):
        u.inverse_kinematics(design, design.home, branch=[0, 1, 2, 0, 0, 0])
    with pytest.raises(u.InvalidInput):
        u.joint_velocities(design, design.home, np.zeros(5))
    with pytest.raises(u.InvalidInput):
        u.inverse_kinematics_batch(design, np.zeros((3, 3, 3)), np.zeros((2, 3)))


def test_exceptions_share_a_base_class():
    for e in (u.UnreachablePose, u.NoConvergence, u.SingularConfiguration, u.InvalidInput, u.DesignError):
        assert issubclass(e, u.Urs6Error)


def test_batch_jacobians_equal_single(design, target, rng):
    R, p = target.sample(design, 50, rng)
    Kd, J = kin.jacobians_batch(design, R, p)
    m = kin.singularity_measures_batch(design, R, p)
    for i in range(50):
        K1, J1 = u.jacobians(design, pin.SE3(R[i], p[i]))
        assert np.abs(np.diag(K1) - Kd[i]).max() < 1e-15 and np.abs(J1 - J[i]).max() < 1e-15
        m1 = u.singularity_measures(design, pin.SE3(R[i], p[i]))
        assert np.allclose([m1.det_J, m1.sigma_min, m1.k_min], [m.det_J[i], m.sigma_min[i], m.k_min[i]],
                           rtol=1e-12, atol=0)


def _sphere_points(radius, spacing):
    g = np.arange(-radius, radius + 1e-12, spacing)
    X, Y, Z = np.meshgrid(g, g, g, indexing="ij")
    P = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
    P = P[np.linalg.norm(P, axis=1) <= radius]
    v = np.random.default_rng(0).normal(size=(2000, 3))
    return np.vstack([P, radius * v / np.linalg.norm(v, axis=1, keepdims=True)])


def test_default_design_is_sound_over_the_12cm_sphere_at_home_orientation(design):
    """Issue 2 item 3: every point of the 12 cm sphere reachable in the working
    mode, det J with the sign it has at home and away from zero, no K_ii
    changing sign (grid at 5 mm plus 2000 points on the sphere)."""
    P = design.home.translation + _sphere_points(0.06, 0.005)
    R = np.broadcast_to(design.home.rotation, (len(P), 3, 3))
    theta, ok = u.inverse_kinematics_batch(design, R, P, return_mask=True)
    assert ok.all(), f"{(~ok).sum()} unreachable points"
    m = kin.singularity_measures_batch(design, R, P, theta)
    home = u.singularity_measures(design, design.home)
    assert (np.sign(m.det_J) == np.sign(home.det_J)).all()
    assert m.sigma_min.min() > 0.1
    Kd, _ = kin.jacobians_batch(design, R, P, theta)
    Kh, _ = u.jacobians(design, design.home)
    assert (np.sign(Kd) == np.sign(np.diag(Kh))).all()
    assert m.k_min.min() > 0.3


def test_default_design_covers_the_6d_target_workspace(design, target, rng):
    """Tilt <= 30 deg and torsion <= 60 deg throughout the 10 cm sphere, no singularity."""
    R, P = target.sample(design, 20_000, rng, boundary_fraction=0.5)
    theta, ok = u.inverse_kinematics_batch(design, R, P, return_mask=True)
    assert ok.all(), f"{(~ok).sum()} unreachable poses"
    m = kin.singularity_measures_batch(design, R, P, theta)
    assert (np.sign(m.det_J) == np.sign(u.singularity_measures(design, design.home).det_J)).all()
    assert m.sigma_min.min() > 0.02 and m.k_min.min() > 0.15


def test_forward_kinematics_from_two_threads_at_once(design, rng):
    """forward_kinematics owns no shared scratch space: two threads solving
    different poses at once both get their own right answers."""
    import sys
    import threading
    poses = [random_pose(design, rng) for _ in range(40)]
    thetas = [u.inverse_kinematics(design, p) for p in poses]
    guesses = [pin.SE3(p.rotation, p.translation + 2e-3) for p in poses]
    errors = [[], []]
    barrier = threading.Barrier(2)

    def work(k):
        barrier.wait()
        for _ in range(5):
            for i in range(k, len(poses), 2):
                got = u.forward_kinematics(design, thetas[i], guess=guesses[i])
                errors[k].append(np.abs(got.homogeneous - poses[i].homogeneous).max())
    threads = [threading.Thread(target=work, args=(k,)) for k in (0, 1)]
    switch = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)               # switch threads as often as the interpreter can
    try:
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    finally:
        sys.setswitchinterval(switch)
    assert len(errors[0]) == len(errors[1]) == 100 and max(errors[0] + errors[1]) < 1e-10


# ------------------------------------------------------------ forward_kinematics: warm FastDKP, 12-unknown fallback
def _spy(monkeypatch, cls, fail: bool = False):
    """Count the calls of ``cls.solve`` (and make them raise NoConvergence if ``fail``)."""
    calls = []
    original = cls.solve

    def solve(self, *args, **kw):
        calls.append(args)
        if fail:
            raise u.NoConvergence(f"{cls.__name__} made to fail by the test", 0, math.inf)
        return original(self, *args, **kw)
    monkeypatch.setattr(cls, "solve", solve)
    return calls


def test_warm_forward_kinematics_is_fast_dkp_and_agrees_with_the_12_unknown_solver(design, rng, monkeypatch):
    """Warm (a guess 2 mm / 1 deg off), forward_kinematics solves with FastDKP
    alone, and gives the pose of the 12-unknown DKPSolver from the same guess
    to 1e-10 over 100 target poses (and the pose the IKP started from)."""
    fast_calls = _spy(monkeypatch, kin.FastDKP)
    full_calls = _spy(monkeypatch, kin.DKPSolver)
    for _ in range(100):
        pose = random_pose(design, rng)
        theta = u.inverse_kinematics(design, pose)
        guess = pin.SE3(pin.exp3(rng.normal(size=3) * 0.01) @ pose.rotation, pose.translation + rng.normal(size=3) * 1e-3)
        M = u.forward_kinematics(design, theta, guess)
        assert len(full_calls) == 0
        ref = kin.DKPSolver(design).solve(theta, guess)
        assert np.abs(M.homogeneous - ref.homogeneous).max() < 1e-10
        assert np.abs(M.homogeneous - pose.homogeneous).max() < 1e-10
        full_calls.clear()
    assert len(fast_calls) == 100


def test_warm_forward_kinematics_falls_back_to_the_12_unknown_solver(design, rng, monkeypatch):
    """When FastDKP does not converge, forward_kinematics takes the
    12-unknown DKPSolver from the same guess (same pose as that solver
    alone); when both fail, the DKPSolver's NoConvergence is raised; the
    cold path never asks FastDKP."""
    pose = random_pose(design, rng)
    theta = u.inverse_kinematics(design, pose)
    guess = pin.SE3(pose.rotation, pose.translation + 1e-3)
    fast_calls = _spy(monkeypatch, kin.FastDKP, fail=True)
    full_calls = _spy(monkeypatch, kin.DKPSolver)
    M = u.forward_kinematics(design, theta, guess)
    assert len(fast_calls) == 1 and len(full_calls) == 1
    assert M == kin.DKPSolver(design).solve(theta, guess)
    # a FastDKP that truly fails (iteration cap 1 from 3 cm away) falls back too, through the real solver
    monkeypatch.undo()
    far = pin.SE3(pin.exp3(np.array([0.3, 0.0, 0.0])) @ pose.rotation, pose.translation + 0.02)
    with pytest.raises(u.NoConvergence):
        kin.FastDKP(design, max_iter=1).solve(theta, far)
    full_calls = _spy(monkeypatch, kin.DKPSolver)
    try:
        M = u.forward_kinematics(design, theta, far, max_iter=1)
    except u.NoConvergence as e:                  # the 12-unknown Newton capped at 1 iteration fails too
        assert "DKP Newton did not converge" in str(e)
    assert len(full_calls) == 1
    monkeypatch.undo()
    _spy(monkeypatch, kin.FastDKP, fail=True)
    _spy(monkeypatch, kin.DKPSolver, fail=True)
    with pytest.raises(u.NoConvergence, match="DKPSolver made to fail"):
        u.forward_kinematics(design, theta, guess)
    monkeypatch.undo()
    fast_calls = _spy(monkeypatch, kin.FastDKP)
    cold = u.forward_kinematics(design, theta)
    assert fast_calls == [] and cold == kin.DKPSolver(design).solve(theta)


# ------------------------------------------------------------ jacobians refuse a theta of another pose
def test_jacobians_refuse_a_theta_that_does_not_close_the_legs(design, rng):
    """A theta passed with a pose must close every leg to THETA_CLOSURE_TOL
    (leg lengths computed here from proximal_points and platform_points):
    another branch's IKP closes them and is accepted; a theta moved on one leg
    so that its length is off by 0.9 tol is accepted, by 1.1 tol refused,
    naming theta, the leg and the error; so is the theta of a pose 0.1 mm
    away; every function taking (pose, theta) shares the check."""
    tol = kin.THETA_CLOSURE_TOL
    pose = random_pose(design, rng)
    theta = u.inverse_kinematics(design, pose)
    u.jacobians(design, pose, u.inverse_kinematics(design, pose, branch=63))

    def leg_error(th, i):
        return np.linalg.norm(u.platform_points(design, pose)[i] - u.proximal_points(design, th)[i]) - design.h[i]

    i = 3
    lo, hi = 0.0, 0.1                               # bisect the angle change of leg i giving an error of 1.1 tol
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        th = theta.copy()
        th[i] += mid
        lo, hi = (mid, hi) if abs(leg_error(th, i)) < 1.1 * tol else (lo, mid)
    for factor, ok in ((0.9, True), (1.1, False)):
        th = theta.copy()
        th[i] += hi * factor / 1.1                  # the error is linear in the angle at this scale
        assert abs(abs(leg_error(th, i)) / tol - factor) < 1e-3
        if ok:
            u.jacobians(design, pose, th)
        else:
            with pytest.raises(u.InvalidInput, match=r"theta does not close the legs.*leg 4 \(index 3\)"):
                u.jacobians(design, pose, th)
    moved = pin.SE3(pose.rotation, pose.translation + [1e-4, 0.0, 0.0])
    other = u.inverse_kinematics(design, moved)
    for call in (lambda: u.jacobians(design, pose, other), lambda: u.jacobians_diag(design, pose, other),
                 lambda: u.joint_velocities(design, pose, np.zeros(6), other),
                 lambda: u.singularity_measures(design, pose, other),
                 lambda: joint_torques(design, pose, np.zeros(6), other)):
        with pytest.raises(u.InvalidInput, match="theta") as e:
            call()
        assert "THETA_CLOSURE_TOL" in str(e.value)
