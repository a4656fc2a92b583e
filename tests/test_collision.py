"""Self-collision model and peg-in-hole contacts (urs6_pin.collision), checked
against distances computed here by hand from the design's points."""
import math

import coal
import numpy as np
import pinocchio as pin
import pytest

import urs6_pin as u
from urs6_pin.closed_loop import ClosedLoopModel
from urs6_pin.collision import (Contact, HoleBlock, PegContactModel, SelfCollisionChecker, _lowest_motor_point,
                                collision_pairs, excluded_pair_reason, peg_contacts, robot_geometry_model,
                                static_interferences)
from urs6_pin.exceptions import DesignError, InvalidInput
from urs6_pin.geometry import SymmetricGeometry, symmetric_legs
from urs6_pin.urdf import leg_names
from urs6_pin.workspace import TargetWorkspace


# ------------------------------------------------------------------ helpers
def segment_distance(p0, p1, q0, q1):
    """Closest distance between segments [p0, p1] and [q0, q1] (Ericson,
    Real-Time Collision Detection, 5.1.9)."""
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a, e, f = d1 @ d1, d2 @ d2, d2 @ r
    c, b = d1 @ r, d1 @ d2
    den = a * e - b * b
    s = np.clip((b * f - c * e) / den, 0.0, 1.0) if den > 1e-300 else 0.0
    t = (b * s + f) / e
    if t < 0.0:
        t, s = 0.0, np.clip(-c / a, 0.0, 1.0)
    elif t > 1.0:
        t, s = 1.0, np.clip((b - c) / a, 0.0, 1.0)
    return float(np.linalg.norm(p0 + s * d1 - (q0 + t * d2)))


def home_q(checker, design):
    q = pin.neutral(checker.model)
    q[checker.platform_q] = pin.SE3ToXYZQUAT(design.home)
    return q


def set_joint(checker, q, name, value):
    q[checker.model.joints[checker.model.getJointId(name)].idx_q] = value


@pytest.fixture(scope="module")
def checker(design):
    return SelfCollisionChecker(design)


@pytest.fixture(scope="module")
def closed_loop(design):
    return ClosedLoopModel(design)


@pytest.fixture(scope="module")
def clear_design(design):
    """A three-fold symmetric design whose legs do not cross at home (the
    default one's do, see test_default_home_collides_only_where_the_legs_cross)."""
    g = SymmetricGeometry(base_radius=0.18, base_half_angle=math.radians(20), crank_length=0.1, crank_angle=-1.0,
                          platform_radius=0.05, platform_half_angle=math.radians(40), home_height=0.3)
    a, uu, b0, c, home = symmetric_legs(g)
    h = np.linalg.norm(c + home - b0, axis=1)
    for mode in (0, 1):
        try:
            return design.replace(a=a, u=uu, b0=b0, h=h, c_platform=c, home=pin.SE3(np.eye(3), home),
                                  working_mode=np.full(6, mode))
        except DesignError:
            continue
    raise AssertionError("no working mode gives theta = 0 at home")


# --------------------------------------------------------- the geometry model
def test_shapes_hang_on_the_right_joints_with_the_design_sizes(design, checker):
    gm, m, s = checker.geometry_model, checker.model, design.shapes
    objs = {o.name: o for o in gm.geometryObjects}
    assert len(objs) == 21
    for i in range(6):
        n = leg_names(i)
        prox, dist, mot = objs[n["proximal"]], objs[n["distal"]], objs[f"motor{i + 1}"]
        assert m.names[prox.parentJoint] == n["twist"] and m.names[dist.parentJoint] == n["elbow"]
        assert mot.parentJoint == 0
        assert isinstance(prox.geometry, coal.Capsule) and prox.geometry.radius == s.proximal_radius
        assert math.isclose(2 * prox.geometry.halfLength, design.b_length[i], rel_tol=1e-12)
        assert isinstance(dist.geometry, coal.Capsule) and dist.geometry.radius == s.distal_radius
        assert math.isclose(2 * dist.geometry.halfLength, design.h[i], rel_tol=1e-9)
        assert isinstance(mot.geometry, coal.Cylinder) and mot.geometry.radius == s.motor_radius
        assert math.isclose(2 * mot.geometry.halfLength, s.motor_length)
        assert np.allclose(mot.placement.translation, design.a[i])
        assert np.allclose(mot.placement.rotation[:, 2], design.u[i])
    assert m.names[objs["platform"].parentJoint] == "platform_free" == m.names[objs["tool"].parentJoint]
    # base plate: top face at the lowest point of the motors
    bp = objs["base_plate"]
    top = bp.placement.translation[2] + bp.geometry.halfLength
    uz = np.abs(design.u[:, 2])
    lowest = (design.a[:, 2] - s.motor_length / 2 * uz - s.motor_radius * np.sqrt(1 - uz ** 2)).min()
    assert math.isclose(top, lowest, abs_tol=1e-15) and bp.geometry.radius == s.base_plate_radius
    # platform disc just above the ball-joint plane, tool from P along z_P
    pl, tool = objs["platform"], objs["tool"]
    bottom = pl.placement.translation[2] - pl.geometry.halfLength
    assert math.isclose(bottom, design.c_platform[:, 2].max(), abs_tol=1e-15)
    assert np.allclose(tool.placement.translation, [0, 0, s.tool_length / 2]) and tool.geometry.radius == s.tool_radius


def test_geometry_model_on_the_closed_loop_model(design, closed_loop):
    """Built on ClosedLoopModel's tree (so both share q); a model without the
    robot's joints is refused."""
    gm = robot_geometry_model(design, closed_loop.model)
    assert gm.ngeoms == 21 and len(gm.collisionPairs) == 170
    ch = SelfCollisionChecker(design, closed_loop.model)
    q = closed_loop.q_from_pose(design.home)
    assert ch.check(q).min_distance == pytest.approx(SelfCollisionChecker(design).check(q).min_distance, abs=1e-12)
    with pytest.raises(InvalidInput):
        robot_geometry_model(design, pin.Model())


def test_the_pair_rule(checker):
    gm = checker.geometry_model
    objs = list(gm.geometryObjects)
    pairs = {frozenset(p) for p in checker.pairs}
    assert len(pairs) == len(checker.pairs) == 170 == len(collision_pairs(gm))
    for i in range(len(objs)):
        for j in range(i + 1, len(objs)):
            a, b = objs[i], objs[j]
            included = frozenset((a.name, b.name)) in pairs
            assert included == (excluded_pair_reason(a.name, a.parentJoint, b.name, b.parentJoint) is None)
            if a.parentJoint == b.parentJoint:
                assert not included
    for i in range(6):
        n = leg_names(i)
        for other in (f"motor{i + 1}", n["distal"]):
            assert frozenset((n["proximal"], other)) not in pairs
        assert frozenset((n["distal"], "platform")) not in pairs
        assert frozenset((n["distal"], "tool")) in pairs                    # kept on purpose
        assert frozenset((n["proximal"], "base_plate")) in pairs
        assert frozenset((n["proximal"], f"motor{(i + 1) % 6 + 1}")) in pairs
    assert frozenset(("motor1", "base_plate")) not in pairs and frozenset(("platform", "tool")) not in pairs


def test_excluded_pairs_touch_at_home_and_are_not_reported(design, checker):
    """The joined pairs really overlap (so they must be excluded) and never
    show up in a report."""
    q = home_q(checker, design)
    pin.framesForwardKinematics(checker.model, checker.data, q)
    gd = checker.geometry_model.createData()
    pin.updateGeometryPlacements(checker.model, checker.data, checker.geometry_model, gd, q)
    gm = checker.geometry_model

    def dist(n1, n2):
        i, j = gm.getGeometryId(n1), gm.getGeometryId(n2)
        T = [coal.Transform3s(gd.oMg[k].rotation, gd.oMg[k].translation) for k in (i, j)]
        return coal.distance(gm.geometryObjects[i].geometry, T[0], gm.geometryObjects[j].geometry, T[1],
                             coal.DistanceRequest(), coal.DistanceResult())

    reported = {frozenset(p[:2]) for p in checker.colliding_pairs(q)}
    for i in range(6):
        n = leg_names(i)
        for pair in ((n["proximal"], f"motor{i + 1}"), (n["proximal"], n["distal"]), (n["distal"], "platform")):
            assert dist(*pair) <= 0.0
            assert frozenset(pair) not in reported
    assert static_interferences(design) == []           # the motors do not overlap each other


def test_default_home_is_clear(design, checker):
    rep = checker.check(home_q(checker, design))
    assert not rep.collides and rep.min_distance > 0, rep


def test_capsule_distances_equal_segment_distances_on_the_closed_loop(design, checker, closed_loop, rng):
    """At closed-loop configurations the links run A_i -> B_i -> C_i, with
    B_i from the analytic kinematics and C_i from the pose: every
    capsule-capsule distance is the segment distance minus the two radii."""
    s = design.shapes
    radius = {"proximal": s.proximal_radius, "distal": s.distal_radius}
    idx = [k for k, (a, b) in enumerate(checker.pairs) if a.startswith("leg") and b.startswith("leg")]
    assert len(idx) == 60
    for pose in TargetWorkspace().sample_poses(design, 8, rng):
        theta = u.inverse_kinematics(design, pose)
        q = closed_loop.q_from_pose(pose)
        b = u.proximal_points(design, theta)
        c = design.c_platform @ pose.rotation.T + pose.translation
        seg = {f"leg{i + 1}_proximal": (design.a[i], b[i]) for i in range(6)}
        seg.update({f"leg{i + 1}_distal": (b[i], c[i]) for i in range(6)})
        d = checker.distances(q)
        for k in idx:
            n1, n2 = checker.pairs[k]
            truth = segment_distance(*seg[n1], *seg[n2]) - radius[n1.split("_")[1]] - radius[n2.split("_")[1]]
            assert d[k] == pytest.approx(truth, abs=1e-9)


def _first_angle(design, predicate, leg=0):
    """Smallest |theta| (1/4 deg steps, either sign) at which predicate(theta, B) holds for one leg."""
    for deg in np.arange(0.25, 180.0, 0.25):
        for sgn in (-1.0, 1.0):
            theta = np.zeros(6)
            theta[leg] = math.radians(sgn * deg)
            B = u.proximal_points(design, theta)[leg]
            if predicate(theta, B):
                return theta
    return None


def test_motor_turned_down_drives_the_proximal_link_into_the_base_plate(design, checker):
    """One motor alone turned (the loop open) until B_i is under the plate's
    top face, inside its rim: the link-plate pair collides (clear at home);
    when B_i is just into the plate the depth is z(B_i) - r - z_top."""
    z_top = _lowest_motor_point(design)
    r = design.shapes.proximal_radius
    inner = design.shapes.base_plate_radius - 0.01
    for leg in range(6):
        theta = _first_angle(design, lambda th, B: B[2] - r < z_top + 0.002 and np.hypot(*B[:2]) < inner, leg)
        if theta is not None:
            break
    assert theta is not None, "no motor angle brings a link to the plate"
    name = f"leg{leg + 1}_proximal"
    k = checker.pairs.index((name, "base_plate"))
    q = home_q(checker, design)
    assert checker.distances(q)[k] > 0                              # home: clear
    set_joint(checker, q, f"leg{leg + 1}_motor", theta[leg])
    B = u.proximal_points(design, theta)[leg]
    d = checker.distances(q)[k]
    assert d < 0 and (name, "base_plate") in [p[:2] for p in checker.colliding_pairs(q)]
    if z_top - (B[2] - r) < design.shapes.base_plate_thickness / 2:  # B just into the plate: depth by hand
        assert d == pytest.approx(B[2] - r - z_top, abs=1e-9)


def test_motor_turned_drives_a_proximal_link_into_another_motor(design):
    """Turn one motor alone until its link A_i B_i passes through another
    motor's cylinder (a point of the link axis inside it, checked by hand):
    the checker reports that pair.  On a more compact earlier geometry: the
    shipped design's motors are too far apart for a crank to reach another."""
    from urs6_pin.geometry import SymmetricGeometry, build_design
    design = build_design(SymmetricGeometry(0.10904542458256575, 0.6101582151597625, 1.9744339289446533,
                                            0.288713826905572, 0.09776192706841334, -1.1110544998009941,
                                            0.02029106953127782, 0.4475619994258483, 0.3608170032228345), design)
    checker = SelfCollisionChecker(design)
    s = design.shapes
    found = None
    for leg in range(6):
        def inside(th, B, leg=leg):
            pts = design.a[leg] + np.linspace(0, 1, 401)[:, None] * (B - design.a[leg])
            for j in range(6):
                if j == leg:
                    continue
                rel = pts - design.a[j]
                axial = rel @ design.u[j]
                radial = np.linalg.norm(rel - axial[:, None] * design.u[j], axis=1)
                if ((np.abs(axial) < s.motor_length / 2) & (radial < s.motor_radius - s.proximal_radius)).any():
                    inside.j = j
                    return True
            return False
        theta = _first_angle(design, inside, leg)
        if theta is not None:
            found = (leg, inside.j, theta)
            break
    assert found is not None
    leg, j, theta = found
    q = home_q(checker, design)
    set_joint(checker, q, f"leg{leg + 1}_motor", theta[leg])
    pairs = {frozenset(p[:2]): p[2] for p in checker.colliding_pairs(q)}
    assert pairs[frozenset((f"leg{leg + 1}_proximal", f"motor{j + 1}"))] < -s.proximal_radius


def test_tool_pushed_through_the_base_plate(design, checker):
    """Platform upside down, P 3 cm above the plate: the 5 cm tool goes through
    the 8 mm plate; the smallest escape lifts it by 2 cm."""
    s = design.shapes
    z_top = _lowest_motor_point(design)
    q = home_q(checker, design)
    upside_down = pin.SE3(pin.rpy.rpyToMatrix(math.pi, 0, 0), np.array([0, 0, z_top + 0.03]))
    q[checker.platform_q] = pin.SE3ToXYZQUAT(upside_down)
    d = checker.distances(q)[checker.pairs.index(("base_plate", "tool"))]
    assert d == pytest.approx(-(s.tool_length - 0.03), abs=1e-6)
    assert ("base_plate", "tool") in [p[:2] for p in checker.colliding_pairs(q)]
    assert checker.check(q).collides


def test_default_design_is_clear_over_the_sphere_at_home_orientation(design, checker):
    """No interference anywhere in the 12 cm sphere at the home orientation
    (grid at 2 cm plus 300 points on the sphere)."""
    g = np.arange(-0.06, 0.0601, 0.02)
    P = np.array([(x, y, z) for x in g for y in g for z in g if x * x + y * y + z * z <= 0.06 ** 2 + 1e-12])
    v = np.random.default_rng(5).normal(size=(300, 3))
    P = np.vstack([P, 0.06 * v / np.linalg.norm(v, axis=1, keepdims=True)])
    worst = min(checker.check_pose(pin.SE3(design.home.rotation, design.home.translation + p)).min_distance
                for p in P)
    assert worst > 0


def test_a_design_with_uncrossed_legs_is_clear_at_home_and_in_its_workspace(clear_design):
    ch = SelfCollisionChecker(clear_design)
    rep = ch.check(home_q(ch, clear_design))
    assert not rep.collides and rep.min_distance > 0.02
    rng = np.random.default_rng(7)
    reached = 0
    for pose in TargetWorkspace().sample_poses(clear_design, 60, rng):
        try:
            rep = ch.check_pose(pose)
        except u.UnreachablePose:
            continue
        reached += 1
        assert not rep.collides and np.isfinite(rep.min_distance)
    assert reached >= 10


def test_check_agrees_with_distances_and_margin(design, checker, closed_loop, rng):
    pose = TargetWorkspace().sample_poses(design, 1, rng)[0]
    q = closed_loop.q_from_pose(pose)
    d = checker.distances(q)
    rep = checker.check(q)
    assert rep.min_distance == pytest.approx(d.min(), abs=1e-12) and rep.pair == checker.pairs[int(np.argmin(d))]
    again = checker.check_pose(pose)
    assert again.pair == rep.pair and again.min_distance == pytest.approx(rep.min_distance, abs=1e-12)
    assert np.isfinite(d).all()



def test_margin_counts_near_pairs_as_colliding(clear_design):
    ch = SelfCollisionChecker(clear_design)
    q = home_q(ch, clear_design)
    d = ch.check(q).min_distance
    assert d > 0 and not ch.check(q).collides
    near = SelfCollisionChecker(clear_design, margin=d + 1e-3)
    rep = near.check(q)
    assert rep.collides and rep.min_distance == pytest.approx(d, abs=1e-12)
    assert SelfCollisionChecker(clear_design, margin=d - 1e-3).check(q).collides is False


def test_bad_inputs_raise_invalid_input(design, checker):
    q = home_q(checker, design)
    for bad in (q[:-1], np.append(q, 0.0), np.where(np.arange(q.size) == 3, np.nan, q)):
        with pytest.raises(InvalidInput):
            checker.check(bad)
    with pytest.raises(InvalidInput):
        checker.check_pose(np.full((4, 4), np.nan))
    with pytest.raises(InvalidInput):
        checker.distances(np.zeros((5, 5)))


# -------------------------------------------------------------- peg in hole
BLOCK_POSE = pin.SE3(pin.rpy.rpyToMatrix(0.3, -0.2, 0.5), np.array([0.01, 0.02, 0.5]))


def peg_pose(design, tip_k, tilt=np.eye(3)):
    """Platform pose that puts the peg tip (P + tool_length z_P) at ``tip_k``
    (block frame), the peg pointing into the block (z_P = -z_K) then tilted by
    ``tilt`` (block axes)."""
    R = BLOCK_POSE.rotation @ tilt @ pin.rpy.rpyToMatrix(math.pi, 0, 0)
    tip = BLOCK_POSE.act(np.asarray(tip_k, dtype=float))
    return pin.SE3(R, tip - design.shapes.tool_length * R[:, 2])


def in_k(v):
    return BLOCK_POSE.rotation.T @ v


@pytest.fixture(scope="module")
def block():
    return HoleBlock(BLOCK_POSE)


@pytest.fixture(scope="module")
def peg(design, block):
    return PegContactModel(design, block)


def _hull_planes(vertices):
    sv = coal.StdVec_Vec3s()
    for p in vertices:
        sv.append(np.asarray(p, dtype=float))
    h = coal.ConvexBase.convexHull(sv, False, None)
    return np.array(h.normals()), np.array(h.offsets())       # inside: n . x + o <= 0


@pytest.mark.parametrize("hole_depth", [None, 0.02])
def test_pieces_decompose_the_block_exactly(hole_depth):
    """A point is in exactly one piece iff it is block material: inside the box,
    outside the polygonal hole and its chamfer; every extended piece holds
    material only."""
    block = HoleBlock(BLOCK_POSE, hole_depth=hole_depth)
    hulls = [_hull_planes(v) for v, _ in block.pieces()]
    extended = [_hull_planes(v) for v in block.extended_pieces()]
    assert len(extended) == len(hulls) == block.segments + (hole_depth is not None)
    rng = np.random.default_rng(3)
    sx, sy, sz = block.size
    pts = rng.uniform([-0.6 * sx, -0.6 * sy, -sz * 1.1], [0.6 * sx, 0.6 * sy, 0.002], (30000, 3))
    pts[:10000] *= [0.15, 0.15, 1.0]                           # many near the hole and the chamfer
    ang = 2 * np.pi * np.arange(block.segments) / block.segments
    apothem = (pts[:, :2] @ np.column_stack([np.cos(ang), np.sin(ang)]).T).max(1)   # polygonal "radius"
    hole_r = block.hole_radius + block.chamfer_size * np.clip(1 + pts[:, 2] / block.chamfer_depth, 0, 1)
    bottom = -sz if hole_depth is None else -hole_depth
    in_hole = (apothem < hole_r) & (pts[:, 2] > bottom)
    in_box = (pts[:, 2] <= 0) & (pts[:, 2] >= -sz) & (np.abs(pts[:, 0]) <= sx / 2) & (np.abs(pts[:, 1]) <= sy / 2)
    material = in_box & ~in_hole
    count = sum(((pts @ N.T + O) <= 0).all(1).astype(int) for N, O in hulls)
    near = np.minimum.reduce([np.abs(apothem - hole_r), np.abs(pts[:, 2]), np.abs(pts[:, 2] + sz),
                              np.abs(pts[:, 2] - bottom), np.abs(np.abs(pts[:, 0]) - sx / 2),
                              np.abs(np.abs(pts[:, 1]) - sy / 2)]) < 1e-9
    assert (count[~near & material] == 1).all() and (count[~near & ~material] == 0).all()
    for N, O in extended:
        inside = ((pts @ N.T + O) <= -1e-9).all(1)
        assert inside.any() and material[inside].all()


def test_peg_above_the_block_has_no_contact(design, peg):
    for tip in ([0.02, 0.0, 0.001], [0.0, 0.0, 0.0005], [0.0, 0.0, -0.01], [0.2, 0.0, -0.01]):
        assert peg.contacts(peg_pose(design, tip)) == []


@pytest.mark.parametrize("tip_xy", [(0.02, 0.0), (0.015, 0.0031), (-0.011, 0.009), (0.0, -0.02)])
def test_peg_pushed_into_the_top_face(design, peg, tip_xy):
    """One contact: depth = how far the flat end is below the face, normal +z_K."""
    for depth in (1e-5, 3e-4, 1e-3):
        cs = peg.contacts(peg_pose(design, [*tip_xy, -depth]))
        assert len(cs) == 1
        c = cs[0]
        assert c.depth == pytest.approx(depth, abs=1e-9)
        assert np.allclose(in_k(c.normal), [0, 0, 1], atol=1e-7)
        pk = BLOCK_POSE.actInv(c.point)
        assert abs(pk[2] + depth / 2) < 1e-8                    # midway between the two deepest points
        assert np.hypot(pk[0] - tip_xy[0], pk[1] - tip_xy[1]) <= design.shapes.tool_radius + 1e-9


def test_top_face_contact_is_the_same_across_the_piece_boundaries(design, peg):
    """Sliding around the hole at a fixed depth crosses every internal face of
    the decomposition: always exactly one contact, same depth and normal."""
    for ang in np.linspace(0, 2 * np.pi, 97):
        for rad in (0.0125, 0.02):
            cs = peg.contacts(peg_pose(design, [rad * np.cos(ang), rad * np.sin(ang), -3e-4]))
            assert len(cs) == 1 and cs[0].depth == pytest.approx(3e-4, abs=1e-9)
            assert np.allclose(in_k(cs[0].normal), [0, 0, 1], atol=1e-7)


def _chamfer_truth(design, block, pose):
    """Penetration of the peg (cylinder) below the chamfer plane of face 0
    (normal in the xz plane of K), by the cylinder's support function."""
    al = block.chamfer_angle
    n = np.array([-math.cos(al), 0.0, math.sin(al)])
    p0 = np.array([block.hole_radius, 0.0, -block.chamfer_depth])
    M = BLOCK_POSE.actInv(pose)
    L, r = design.shapes.tool_length, design.shapes.tool_radius
    c, a = M.act(np.array([0, 0, L / 2])), M.rotation[:, 2]
    na = n @ a
    return n, n @ p0 - (n @ c - L / 2 * abs(na) - r * math.sqrt(1 - na * na))


@pytest.mark.parametrize("tilt_deg", [0.0, 5.0, -3.0])
def test_peg_on_the_chamfer_gets_the_chamfer_normal(design, block, peg, tilt_deg):
    tilt = pin.rpy.rpyToMatrix(0.0, math.radians(tilt_deg), 0.0)
    pose = peg_pose(design, [0.0012, 0.0, -0.0006], tilt)
    n, depth = _chamfer_truth(design, block, pose)
    cs = peg.contacts(pose)
    if depth <= 0:
        assert cs == []
        return
    deepest = cs[0]
    assert deepest.depth == pytest.approx(depth, rel=1e-6)
    assert np.allclose(in_k(deepest.normal), n, atol=1e-6)
    for c in cs[1:]:                                            # others: chamfer faces further round
        nk = in_k(c.normal)
        assert c.depth < deepest.depth and nk[2] == pytest.approx(math.sin(block.chamfer_angle), abs=1e-3)


def test_blind_hole_bottom(design):
    blk = HoleBlock(BLOCK_POSE, hole_depth=0.02)
    m = PegContactModel(design, blk)
    cs = m.contacts(peg_pose(design, [0.0, 0.0, -0.0203]))
    assert len(cs) == 1 and cs[0].depth == pytest.approx(3e-4, abs=1e-9)
    assert np.allclose(in_k(cs[0].normal), [0, 0, 1], atol=1e-7)
    assert m.contacts(peg_pose(design, [0.0, 0.0, -0.0197])) == []
    # through hole: nothing at the same depth
    assert PegContactModel(design, HoleBlock(BLOCK_POSE)).contacts(peg_pose(design, [0.0, 0.0, -0.0203])) == []


def test_tilted_peg_in_the_hole_touches_both_walls(design, block, peg):
    """Tilted 4 deg (its top towards +x) with the tip 0.4 mm towards -x, 12 mm
    deep: the tip rim presses the -x wall and the side of the peg the lower
    edge of the chamfer at +x.  Two contacts pushing opposite ways, each with
    the depth found by hand."""
    beta, xt, zt = math.radians(4.0), -0.0004, -0.012
    r, rh = design.shapes.tool_radius, block.hole_radius
    cs = peg.contacts(peg_pose(design, [xt, 0.0, zt], pin.rpy.rpyToMatrix(0.0, beta, 0.0)))
    tip = max(cs, key=lambda c: in_k(c.normal)[0])
    side = min(cs, key=lambda c: in_k(c.normal)[0])
    assert np.allclose(in_k(tip.normal), [1, 0, 0], atol=1e-6)
    assert tip.depth == pytest.approx(-rh - (xt - r * math.cos(beta)), abs=1e-9)
    assert np.allclose(in_k(side.normal), [-math.cos(beta), 0, math.sin(beta)], atol=1e-4)   # EPA on the curved side
    v = np.array([rh - xt, -block.chamfer_depth - zt])                   # axis tip -> edge, in xz
    assert side.depth == pytest.approx(r - abs(v[0] * math.cos(beta) - v[1] * math.sin(beta)), abs=1e-8)
    assert all(0 < c.depth <= tip.depth for c in cs)


def test_deepest_depth_is_continuous_along_paths(design, peg):
    """Along a slide over the hole and a descent into the chamfer the deepest
    depth changes by no more than the motion (it is 1-Lipschitz in the tip
    position for a pure translation)."""
    tilt = pin.rpy.rpyToMatrix(0.0, math.radians(8.0), 0.0)
    paths = [[(x, 0.0031, -4e-4) for x in np.linspace(-0.02, 0.02, 801)],
             [(0.002, 0.001, z) for z in np.linspace(0.001, -0.004, 501)]]
    for path in paths:
        prev, prev_tip = None, None
        for tip in path:
            cs = peg.contacts(peg_pose(design, tip, tilt))
            d = max((c.depth for c in cs), default=0.0)
            if prev is not None:
                assert abs(d - prev) <= np.linalg.norm(np.subtract(tip, prev_tip)) + 1e-8
            prev, prev_tip = d, tip


def test_contacts_are_finite_unit_and_penetrating(design, peg, rng):
    for _ in range(300):
        tip = rng.uniform([-0.012, -0.012, -0.02], [0.012, 0.012, 0.002])
        tilt = pin.exp3(rng.normal(scale=0.15, size=3))
        for c in peg.contacts(peg_pose(design, tip, tilt)):
            assert isinstance(c, Contact) and c.point.shape == (3,) and c.normal.shape == (3,)
            assert np.isfinite(c.point).all() and np.isfinite(c.normal).all() and math.isfinite(c.depth)
            assert abs(np.linalg.norm(c.normal) - 1) < 1e-9 and c.depth > 0


def test_chamfered_peg_on_the_top_face(design):
    m = PegContactModel(design, HoleBlock(BLOCK_POSE), peg_chamfer=0.001)
    cs = m.contacts(peg_pose(design, [0.02, 0.0, -2e-4]))
    assert len(cs) == 1 and cs[0].depth == pytest.approx(2e-4, abs=1e-9)
    assert np.allclose(in_k(cs[0].normal), [0, 0, 1], atol=1e-7)


def test_peg_contacts_function_reuses_one_model(design, block, peg):
    pose = peg_pose(design, [0.015, 0.0, -1e-4])
    a, b = peg_contacts(design, pose, block), peg.contacts(pose)
    assert len(a) == len(b) == 1 and a[0].depth == b[0].depth and np.array_equal(a[0].normal, b[0].normal)
    cache = design._cache["peg_contact_models"]
    model = cache[id(block)]
    peg_contacts(design, pose, block)
    assert cache[id(block)] is model


def test_peg_bad_inputs(design, block, peg):
    with pytest.raises(InvalidInput):
        peg.contacts(np.full((4, 4), np.nan))
    with pytest.raises(InvalidInput):
        peg_contacts(design, pin.SE3.Identity(), "not a block")
    with pytest.raises(InvalidInput):
        HoleBlock(np.full((4, 4), np.nan))
    for kw in (dict(hole_diameter=float("nan")), dict(size=(0.06, 0.06)), dict(hole_diameter=0.07),
               dict(chamfer_angle=0.0), dict(hole_depth=0.05), dict(chamfer_size=-1e-3)):
        with pytest.raises(InvalidInput):
            HoleBlock(BLOCK_POSE, **kw)
    with pytest.raises(InvalidInput):
        PegContactModel(design, block, peg_chamfer=1.0)
