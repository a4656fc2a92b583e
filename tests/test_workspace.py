"""Workspace classification on hand-checked poses."""
import math

import numpy as np
import pinocchio as pin
import pytest

import urs6_pin as u
from urs6_pin.analysis.workspace import classify


def _cls(design, poses, **kw):
    R = np.array([M.rotation for M in poses])
    P = np.array([M.translation for M in poses])
    return classify(design, R, P, **kw)


def test_home_is_useful_and_far_is_out_of_reach(design):
    far = pin.SE3(design.home.rotation, design.home.translation + [0.5, 0, 0])
    c = _cls(design, [design.home, far], force_threshold=1.0)
    assert c.ok.tolist() == [True, False]
    assert not c.reachable[1] and not c.regular[1] and c.k_min[1] == 0 and c.det_sign[1] == 0
    assert c.force[0] > 1.0


def test_edge_of_a_leg_is_not_regular(design):
    """At the edge of leg reach (discriminant -> 0) K_ii -> 0: reachable, not regular."""
    lo, hi = 0.0, 0.5
    d = np.array([1.0, 0, 0])
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        try:
            u.inverse_kinematics(design, pin.SE3(design.home.rotation, design.home.translation + mid * d))
            lo = mid
        except u.UnreachablePose:
            hi = mid
    edge = pin.SE3(design.home.rotation, design.home.translation + lo * d)
    c = _cls(design, [edge])
    assert c.reachable[0] and not c.regular[0] and c.k_min[0] < 1e-3


def test_cone_and_elbow_limits(design):
    """Tilting the platform at home by 10, 40 and 60 deg: the cone criterion
    agrees with the largest angle between each distal link and its socket
    axis, and 60 deg of tilt leaves a 55 deg cone."""
    poses = [pin.SE3(u.tilt_torsion_to_rotation(az, math.radians(t), 0.0), design.home.translation)
             for t in (10, 40, 60) for az in (0.0, 2.0)]
    c = _cls(design, poses)
    for M, reach, cone in zip(poses, c.reachable, c.cone_ok, strict=True):
        if not reach:
            continue
        theta = u.inverse_kinematics(design, M)
        b = u.proximal_points(design, theta)
        cpts = u.platform_points(design, M)
        dl = (M.rotation.T @ (b - cpts).T).T / design.h[:, None]
        ang = np.degrees(np.arccos(np.clip((dl * design.ball_axis).sum(1), -1, 1)))
        assert cone == (ang.max() <= math.degrees(design.limits.ball_cone))
    assert c.cone_ok[0] and c.elbow_ok[0]                 # 10 deg tilt: inside every limit
    assert c.reachable[-1] and not c.cone_ok[-1]          # 60 deg tilt: beyond the cone


# ------------------------------------------------------------------ fast paths against the reference functions
from urs6_pin.analysis import workspace as ws  # noqa: E402
from urs6_pin.analysis.force import force_capability_batch, force_ratio, force_ratio_batch  # noqa: E402
from urs6_pin.analysis.geometry import SymmetricGeometry, build_design  # noqa: E402


def test_classify_and_measures_agree_with_the_reference_functions(design, rng):
    """The block-wise fast path (one leg state, Cholesky sigma test, threads)
    gives what kinematics and force compute pose by pose."""
    R, P = ws.TargetWorkspace(0.08, math.radians(40), math.radians(90)).sample(design, 20000, rng,
                                                                              corner_fraction=0.3)
    c1 = ws.classify(design, R, P, force_threshold=3.0, workers=1)
    c2 = ws.classify(design, R, P, force_threshold=3.0, workers=2)
    try:
        c3 = ws.classify(design, R, P, force_threshold=3.0, processes=2)
    finally:
        ws.shutdown_pools()
    assert all(np.array_equal(a, b) for a, b in zip(c1, c2, strict=True)) and all(
        np.array_equal(a, b) for a, b in zip(c1, c3, strict=True))
    reach = c1.reachable
    assert 0.2 < reach.mean() < 0.99 and 0.05 < c1.ok.mean() < 0.95        # the set straddles every boundary
    from urs6_pin.model.kinematics import singularity_measures_batch
    m = singularity_measures_batch(design, R[reach], P[reach])
    home_sign = np.sign(u.singularity_measures(design, design.home).det_J)
    regular = (np.sign(m.det_J) == home_sign) & (m.sigma_min > 0.05) & (m.k_min > 0.1)
    assert np.array_equal(c1.regular[reach], regular)
    assert np.array_equal(c1.det_sign[reach], np.sign(m.det_J))
    f, mo = force_capability_batch(design, R[reach], P[reach])
    assert np.allclose(c1.force[reach], f, rtol=1e-9)
    pm = ws.pose_measures(design, R, P)
    assert np.array_equal(pm.reach_margin >= 0, reach)
    assert np.allclose(pm.sigma_min[reach], m.sigma_min, rtol=1e-9) and np.allclose(pm.moment[reach], mo, rtol=1e-9)
    theta = u.inverse_kinematics_batch(design, R[reach], P[reach])
    assert np.allclose(pm.theta_max[reach], np.abs(theta).max(1), atol=1e-12)
    lo, hi = design.limits.theta[:, 0], design.limits.theta[:, 1]
    assert np.array_equal(c1.theta_ok[reach], ((theta >= lo) & (theta <= hi)).all(1))
    assert ((theta < lo) & (theta > -hi)).any()     # lower stops nearer than the upper: each side binds alone
    cone_ok = pm.cone <= design.limits.ball_cone
    assert np.array_equal(c1.cone_ok[reach], cone_ok[reach])
    d = np.array([0.3, -1.0, 0.2, 0.0, 0.01, 0.0])
    fr = force_ratio_batch(design, R[reach][:50], P[reach][:50], d)
    assert np.allclose(fr, [force_ratio(design, pin.SE3(r, p), d) for r, p in zip(R[reach][:50], P[reach][:50],
                                                                                         strict=True)])


def test_a_constructed_singular_pose_is_not_regular(design):
    """Along a family of reachable poses, det J changes sign; bisection puts a
    pose on the singularity: sigma_min ~ 0, the force capability collapses,
    and classify rejects it while its two neighbours are classified by sign."""
    families = [lambda s: pin.SE3(design.home.rotation @ u.tilt_torsion_to_rotation(0.0, 0.0, s), design.home.translation),
                lambda s: pin.SE3(design.home.rotation @ u.tilt_torsion_to_rotation(0.0, 0.0, math.radians(80)),
                                  design.home.translation + [0, 0, s / 10])]
    for fam in families:
        s_grid = np.linspace(0.0, 2.0, 201)
        poses = [fam(s) for s in s_grid]
        c = _cls(design, poses)
        if not c.reachable[0]:
            continue
        run = np.flatnonzero(~c.reachable)
        last = run[0] if len(run) else len(s_grid)
        flips = np.flatnonzero(c.det_sign[1:last] != c.det_sign[:last - 1])
        if len(flips):
            break
    else:
        pytest.fail("no sign change of det J found along the families")
    lo, hi = s_grid[flips[0]], s_grid[flips[0] + 1]
    sign_lo = c.det_sign[flips[0]]
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if np.sign(u.singularity_measures(design, fam(mid)).det_J) == sign_lo:
            lo = mid
        else:
            hi = mid
    sing = fam(0.5 * (lo + hi))
    m = u.singularity_measures(design, sing)
    assert m.sigma_min < 1e-6
    cs = _cls(design, [sing, fam(lo - 0.02), fam(hi + 0.02)])
    assert cs.reachable.all() and not cs.regular[0]
    assert cs.det_sign[1] == -cs.det_sign[2]
    assert ws.pose_measures(design, sing.rotation[None], sing.translation[None]).force[0] < 1e-3


@pytest.fixture(scope="module")
def plate_crossing_design(design):
    """A constructed interference: cranks pointing down through the base plate."""
    g = SymmetricGeometry(base_radius=0.15, base_half_angle=math.radians(25), crank_length=0.08, crank_angle=-2.5,
                          platform_radius=0.05, platform_half_angle=math.radians(40), home_height=0.3)
    return build_design(g, design)


def test_a_constructed_interference_is_found_by_coal_and_the_clearances(design, plate_crossing_design):
    d = plate_crossing_design
    H = d.home
    assert ws.classify(d, H.rotation, H.translation[None]).ok[0]          # kinematically fine
    assert not ws.interference_free(d, H.rotation, H.translation[None])[0]
    assert ws.interference_free(design, design.home.rotation, design.home.translation[None])[0]
    from urs6_pin.collision.clearance import clearances
    s = ws.leg_state_batch(d, H.rotation[None], H.translation[None])
    b = d.a + s.bma
    cl = clearances(d, b, b + s.cmb, H.translation[None], H.rotation[None])
    # the base-plate clearance is exact for a capsule on a plane: the coal distance
    from urs6_pin.collision import SelfCollisionChecker
    rep = SelfCollisionChecker(d).check_pose(H)
    assert rep.pair[1] == "base_plate" or rep.pair[0] == "base_plate"
    assert math.isclose(cl["base_plate"][0], rep.min_distance, abs_tol=1e-9)


def test_clearances_are_conservative_against_coal(design, rng):
    """Capsules contain the coal shapes: the vectorised clearance never
    exceeds coal's smallest distance, over poses of the 6D target."""
    from urs6_pin.collision import SelfCollisionChecker
    from urs6_pin.collision.clearance import clearances
    R, P = ws.TargetWorkspace(0.06, math.radians(30), math.radians(60)).sample(design, 150, rng,
                                                                              corner_fraction=0.5)
    keep = ws.classify(design, R, P).reachable
    R, P = R[keep], P[keep]
    s = ws.leg_state_batch(design, R, P)
    b = design.a + s.bma
    cl = clearances(design, b, b + s.cmb, P, R)
    worst = np.minimum.reduce([cl[k] for k in ("links", "link_motor", "base_plate", "platform_tool")])
    chk = SelfCollisionChecker(design)
    coal_min = np.array([chk.check_pose(pin.SE3(r, p)).min_distance for r, p in zip(R, P, strict=True)])
    assert (worst <= coal_min + 1e-9).all()
    assert np.corrcoef(worst, coal_min)[0, 1] > 0.5                       # and it follows it


# ------------------------------------------------------------------ grids, regions, orientation workspace
def test_ball_grid_and_plane_slice(design):
    P, inside, shape = ws.ball_grid(design, 0.06, 0.002)
    assert shape == (61, 61, 61) and len(P) == 61 ** 3
    assert inside.sum() == 113081                       # lattice points in the ball of radius 30 steps
    assert np.allclose(P[len(P) // 2], design.home.translation)
    Q, U, V, plane = ws.plane_slice(design, "y", 0.1, 0.01)
    assert U.shape == (21, 21) and plane == [0, 2] and np.allclose(Q[:, 1], design.home.translation[1])
    with pytest.raises(u.InvalidInput):
        ws.ball_grid(design, 0.06, 0.0)


def test_useful_region_keeps_the_component_around_home():
    ok = np.zeros((7, 7), bool)
    ok[2:5, 2:5] = True          # around the centre
    ok[0, :] = True              # a separate strip
    reg = ws.useful_region(ok, ok.shape)
    assert reg.sum() == 9 and not reg[0].any()
    assert not ws.useful_region(ok, ok.shape, start=(6, 6)).any()


def test_orientation_ranges_are_the_first_failures(design):
    P = np.array([design.home.translation, design.home.translation + [0.03, 0.0, 0.03]])
    step = math.radians(2)
    rg = ws.orientation_ranges(design, P, step=step, n_azimuth=12)
    for i in range(len(P)):
        t = rg.tilt[i]
        assert t > math.radians(10)
        az = np.linspace(-math.pi, math.pi, 12, endpoint=False)
        ok_at = lambda tilt, az=az, p=P[i]: ws.classify(design, design.home.rotation @ u.tilt_torsion_to_rotation(  # noqa: E731
            az, np.full(12, tilt), np.zeros(12)), np.tile(p, (12, 1))).ok
        assert ok_at(t).all() and not ok_at(t + step).all()
        for side, lim in ((1, rg.torsion_max[i]), (-1, rg.torsion_min[i])):
            okt = lambda tor, p=P[i]: ws.classify(design, design.home.rotation @ u.tilt_torsion_to_rotation(  # noqa: E731
                0.0, 0.0, tor), p[None]).ok[0]
            assert okt(lim) and (abs(lim) >= math.radians(120) - 1e-9 or not okt(lim + side * step))


def test_largest_orientation_sphere_is_the_nearest_failure(design):
    rot = ws.tilt_torsion_set(math.radians(30), math.radians(60), n_azimuth=6, n_tilt=1, n_torsion=3)
    r, P, holds = ws.largest_orientation_sphere(design, rotations_rel=rot, max_radius=0.08, spacing=0.01)
    dist = np.linalg.norm(P - design.home.translation, axis=1)
    assert holds[dist < r].all()
    if r < 0.08:
        assert not holds[np.isclose(dist, r)].all()
    # the same rotations checked one position at a time
    for k in np.flatnonzero(np.isclose(dist, 0.02))[:3]:
        ok = ws.classify(design, design.home.rotation @ rot, np.tile(P[k], (len(rot), 1))).ok
        assert ok.all() == holds[k]


def test_gram_inverse_and_sigma_tests_against_lapack(rng):
    """The vector-code factorisations behind classify: the sigma_min test of
    both paths equals the SVD's, the inverse rows equal np.linalg.inv's."""
    A = rng.normal(size=(3000, 6, 6)) * rng.uniform(0.05, 1.0, size=(3000, 1, 6))
    sig = np.linalg.svd(A, compute_uv=False)[:, -1]
    t = float(np.median(sig))
    assert np.array_equal(ws._smallest_singular_above(A, t), sig > t)
    pd, ok, X = ws._gram_inverse(A, t)
    assert pd.all() and np.array_equal(ok, sig > t)
    inv = np.linalg.inv(A)[:, :3, :]
    well = sig > 1e-3
    assert np.allclose(X.transpose(2, 0, 1)[well], inv[well], rtol=0, atol=1e-9 * np.abs(inv).max())


# ------------------------------------------------------------------ orientation sphere by shells
def _failure_value(design, f):
    """The value of a ShellFailure recomputed at its pose with the pose-by-pose
    functions (kinematics, coal), not the vectorised classification."""
    from urs6_pin.collision import SelfCollisionChecker
    pose = pin.SE3(design.home.rotation @ u.tilt_torsion_to_rotation(f.azimuth, f.tilt, f.torsion), f.position)
    assert np.allclose(f.position - design.home.translation, f.offset)
    if f.criterion == "reach":
        with pytest.raises(u.UnreachablePose, match=f"leg {f.leg}:"):
            u.inverse_kinematics(design, pose)
        return f.value
    if f.criterion == "interference":
        rep = SelfCollisionChecker(design).check_pose(pose)
        assert " / ".join(rep.pair) == f.detail
        return rep.min_distance
    theta = u.inverse_kinematics(design, pose)
    b, c = u.proximal_points(design, theta), u.platform_points(design, pose)
    if f.criterion == "motor range":
        return theta[f.leg]
    if f.criterion == "elbow":
        ba, bc = design.a - b, c - b
        cos = (ba * bc).sum(1) / np.linalg.norm(ba, axis=1) / np.linalg.norm(bc, axis=1)
        return math.acos(cos[f.leg])
    if f.criterion == "cone":
        dl = (pose.rotation.T @ (b - c).T).T / design.h[:, None]
        return math.acos(float(dl[f.leg] @ design.ball_axis[f.leg]))
    m = u.singularity_measures(design, pose, theta)
    by_detail = {"min |K_ii|/(b h)": m.k_min, "sigma_min of the dimensionless J": m.sigma_min}
    return by_detail.get(f.detail, np.sign(m.det_J))


def _violates(f, value):
    """Whether ``value`` breaks the failure's limit (the limit is the bound on the side it fails)."""
    if f.criterion in ("reach", "interference"):
        return value < f.limit
    if f.criterion == "regularity":
        return value <= f.limit if f.detail != "det J sign differs from home" else value != f.limit
    upper = f.limit > 0 if f.criterion == "motor range" else f.limit > math.pi / 4     # elbow: 165 or 15 deg
    return value > f.limit if upper else value < f.limit


COARSE = dict(point_spacing=0.02, n_azimuth=6, n_tilt=1, n_torsion=3)      # cheap: 79 points x 19 orientations at 5 cm


def test_shells_bisection_against_pose_by_pose_truth(design):
    """The shells' search at a coarse resolution: every coarse shell inside
    the radius and the shell at it hold (classify pose by pose through
    orientation_set_holds, coal on every pose, no screen), the next shell
    fails, and each reported worst pose fails its criterion by the value
    the kinematics and coal give at that pose."""
    s = ws.orientation_sphere_by_shells(design, radial_resolution=2e-3, inner_step=0.01, max_radius=0.08, **COARSE)
    st = s.settings
    assert st["n_orientations"] == 6 * 1 * 3 + 1 and st["torsion_step"] == pytest.approx(math.radians(60))
    assert s.kinematic_radius >= s.radius and s.failing_radius == pytest.approx(s.radius + 2e-3)
    rot = ws.tilt_torsion_set(math.radians(30), math.radians(60), 6, 1, 3)

    def truth(r):
        P = ws.shell_points(design, r, 0.02)
        ok = ws.orientation_set_holds(design, P, rot).all()
        Rw = design.home.rotation @ rot
        free = ws.interference_free(design, np.tile(Rw, (len(P), 1, 1)), np.repeat(P, len(rot), axis=0)).all()
        return ok, ok and free

    for r in [*np.arange(0.0, s.radius, 0.01), s.radius]:
        assert truth(r) == (True, True), r
    kin, full = truth(s.failing_radius)
    assert not full and kin == (s.radius < s.kinematic_radius)
    assert s.failures and any(f is s.binding() for f in s.failures)
    for f in s.failures:
        value = _failure_value(design, f)
        tol = 1e-6 if f.criterion == "interference" else 1e-9         # coal's penetration depth: to about a micron
        assert value == pytest.approx(f.value, abs=tol) and _violates(f, value), f.describe()
    # the one-shell check agrees with the search on the failing shell
    one = ws.check_orientation_shell(design, s.failing_radius, **COARSE)
    assert not one.free and [f.describe() for f in one.failures] == [f.describe() for f in s.failures]


def test_the_capsule_screen_never_misses_a_coal_interference(design, rng):
    """smallest_clearance is a lower bound of coal's distance over every
    checked pair (the capsules hold the coal shapes), so a pose coal finds in
    interference always has a clearance below 0, below any screen margin;
    poses at the bottom and top of the 12 cm sphere with full tilt, where
    the cranks meet the base plate, give real interferences."""
    from urs6_pin.collision import SelfCollisionChecker
    from urs6_pin.collision.clearance import smallest_clearance
    n = 400
    az = rng.uniform(-math.pi, math.pi, n)
    tor = rng.choice(np.radians([-60, -30, 0, 30, 60]), n)
    R = design.home.rotation @ u.tilt_torsion_to_rotation(az, np.full(n, math.radians(30)), tor)
    v = rng.normal(size=(n, 3)) * [0.3, 0.3, 1.0]
    P = design.home.translation + 0.06 * v / np.linalg.norm(v, axis=1, keepdims=True)
    reach = ws.classify(design, R, P).reachable
    R, P = R[reach], P[reach]
    s = ws.leg_state_batch(design, R, P)
    b = design.a + s.bma
    cl = smallest_clearance(design, b, b + s.cmb, P, R)
    chk = SelfCollisionChecker(design)
    coal_min = np.array([chk.check_pose(pin.SE3(r, p)).min_distance for r, p in zip(R, P, strict=True)])
    assert (coal_min < 0).sum() >= 5                          # the set holds real interferences
    assert (cl <= coal_min + 1e-9).all()
    assert (cl[coal_min < 0] < 0).all()
    assert np.array_equal(ws.interference_free(design, R, P, screen=1e-3), coal_min >= 0)


def test_clearances_cover_the_platform_against_the_base(design, rng):
    """The platform (as a sphere) and the tool against the motors and the
    base plate, pairs coal checks: the capsule clearance never exceeds
    coal's distance of those pairs, over platform poses low over the base
    (the legs left out: these pairs do not involve them), some of them in
    contact."""
    from urs6_pin.collision import SelfCollisionChecker
    from urs6_pin.collision.clearance import clearances
    from urs6_pin.dynamics.closed_loop import ClosedLoopModel
    chk = SelfCollisionChecker(design)
    to_q = ClosedLoopModel(design).platform_q_from_pose
    base, moving = {"base_plate"} | {f"motor{i + 1}" for i in range(6)}, {"platform", "tool"}
    sel = [k for k, (a, b) in enumerate(chk.pairs) if {a, b} & base and {a, b} & moving]
    assert len(sel) == 14
    n = 60
    R = u.tilt_torsion_to_rotation(rng.uniform(-math.pi, math.pi, n), rng.uniform(0, 1.5, n), rng.uniform(-1, 1, n))
    P = np.column_stack([rng.uniform(-0.2, 0.2, (n, 2)), rng.uniform(-0.06, 0.08, n)])
    coal_min = []
    for r, p in zip(R, P, strict=True):
        q = pin.neutral(chk.model)
        q[chk.platform_q] = to_q(pin.SE3(r, p))
        coal_min.append(chk.distances(q)[sel].min())
    coal_min = np.array(coal_min)
    b = np.broadcast_to(design.b0, (n, 6, 3))
    cl = clearances(design, b, b + [0, 0, 0.01], P, R)["platform_base"]
    assert (coal_min < 0).sum() >= 5 and (coal_min > 0).sum() >= 5
    assert (cl <= coal_min + 1e-9).all() and (cl[coal_min < 0] < 0).all()
