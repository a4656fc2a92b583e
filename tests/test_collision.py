"""Self-collision model (urs6_pin.collision), checked against distances
computed here by hand from the design's points."""
import math

import coal
import numpy as np
import pinocchio as pin
import pytest

import urs6_pin as u
from urs6_pin.analysis.geometry import SymmetricGeometry, symmetric_legs
from urs6_pin.analysis.workspace import TargetWorkspace
from urs6_pin.collision import (
    SelfCollisionChecker,
    collision_pairs,
    excluded_pair_reason,
    lowest_motor_point,
    robot_geometry_model,
    static_interferences,
)
from urs6_pin.description.parts import yoke_part_names
from urs6_pin.description.urdf import leg_names
from urs6_pin.dynamics.closed_loop import ClosedLoopModel
from urs6_pin.exceptions import DesignError, InvalidInput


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
    """The home configuration: the tree's zero (its free joint's origin is home)."""
    return pin.neutral(checker.model)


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
    assert len(objs) == 35                                  # 23 + the six U-joint crosses' two pins
    for i in range(6):
        n = leg_names(i)
        prox, dist, mot = objs[n["proximal"]], objs[n["distal"]], objs[f"motor{i + 1}"]
        assert m.names[prox.parentJoint] == n["spin"] and m.names[dist.parentJoint] == n["elbow"]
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
    # the marker plate: behind the marker face, centred on it, on the platform; its bracket under it
    mk, plate, bracket = design.marker, objs["marker_plate"], objs["marker_bracket"]
    assert m.names[plate.parentJoint] == "platform_free" == m.names[bracket.parentJoint]
    assert isinstance(plate.geometry, coal.Box)
    assert np.allclose(2 * plate.geometry.halfSide, [mk.plate_size, mk.plate_size, mk.plate_thickness])
    face = plate.placement.act(np.array([0, 0, plate.geometry.halfSide[2]]))
    assert np.allclose(face, mk.pose.translation, atol=1e-15)
    assert np.allclose(plate.placement.rotation, mk.pose.rotation, atol=1e-15)
    top = bottom + 2 * pl.geometry.halfLength
    assert math.isclose(bracket.placement.translation[2] - bracket.geometry.halfSide[2], top, abs_tol=1e-15)


def test_the_checker_shapes_are_the_urdf_parts_shape_by_shape(design, checker):
    """One description: the checker's coal shapes (built by Pinocchio from the
    URDF's <collision> elements) are the parts of urs6_pin.description.parts, in their
    order: shape type, size, placement and parent joint (the joint that moves
    the part's link)."""
    from urs6_pin.description.parts import robot_parts
    joint_of = {"base": "universe", "platform": "platform_free"}
    joint_of.update({leg_names(i)[k]: leg_names(i)[j] for i in range(6) for k, j in (("proximal", "spin"),
                                                                                     ("distal", "elbow"),
                                                                                     ("yoke", "motor"))})
    kinds = {"capsule": coal.Capsule, "cylinder": coal.Cylinder, "box": coal.Box}
    parts = robot_parts(design)
    objs = list(checker.geometry_model.geometryObjects)
    assert [o.name for o in objs] == [p.name for p in parts]
    for o, p in zip(objs, parts):
        assert type(o.geometry) is kinds[p.kind], p.name
        g = o.geometry
        size = (g.radius, 2 * g.halfLength) if p.kind != "box" else tuple(2 * g.halfSide)
        assert np.allclose(size, p.size, rtol=1e-15, atol=0), p.name
        assert np.abs(o.placement.homogeneous - p.placement.homogeneous).max() < 1e-15, p.name
        assert checker.model.names[o.parentJoint] == joint_of[p.link], p.name


def test_geometry_model_on_the_closed_loop_model(design, closed_loop):
    """Built on ClosedLoopModel's tree (so both share q); a model without the
    robot's joints is refused."""
    gm = robot_geometry_model(design, closed_loop.model)
    assert gm.ngeoms == 35 and len(gm.collisionPairs) == 208
    ch = SelfCollisionChecker(design, closed_loop.model)
    q = closed_loop.q_from_pose(design.home)
    assert ch.check(q).min_distance == pytest.approx(SelfCollisionChecker(design).check(q).min_distance, abs=1e-12)
    with pytest.raises(InvalidInput):
        robot_geometry_model(design, pin.Model())


def test_excluded_shapes_leave_every_check(design, checker, closed_loop, rng):
    """``exclude`` drops exactly the pairs of the named shapes; the other
    pairs keep their distances; an unknown name is refused, naming the shapes."""
    marker = ("marker_bracket", "marker_plate")
    without = SelfCollisionChecker(design, exclude=marker)
    kept = [p for p in checker.pairs if not set(p) & set(marker)]
    assert without.pairs == kept and len(checker.pairs) - len(kept) == 38
    for _ in range(5):
        pose = design.home * pin.SE3(pin.exp3(rng.normal(0, 0.1, 3)), rng.normal(0, 0.01, 3))
        q = closed_loop.q_from_pose(pose)
        full = dict(zip(checker.pairs, checker.distances(q)))
        assert np.allclose(without.distances(q), [full[p] for p in kept], atol=1e-12)
    with pytest.raises(InvalidInput, match="marker_plate"):
        SelfCollisionChecker(design, exclude=("marker",))


def test_the_pair_rule(checker):
    gm = checker.geometry_model
    objs = list(gm.geometryObjects)
    pairs = {frozenset(p) for p in checker.pairs}
    assert len(pairs) == len(checker.pairs) == 208 == len(collision_pairs(gm))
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
        for part in yoke_part_names(i):             # the cross, inside its motor: covered by the motor's pairs
            assert not any(part in p for p in pairs)
    assert frozenset(("motor1", "base_plate")) not in pairs and frozenset(("platform", "tool")) not in pairs
    for part in ("marker_plate", "marker_bracket"):
        assert frozenset((part, "tool")) not in pairs and frozenset((part, "platform")) not in pairs
        for i in range(6):
            assert {frozenset((part, leg_names(i)[k])) for k in ("proximal", "distal")} <= pairs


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
        cross = [(part, other) for part in yoke_part_names(i) for other in (f"motor{i + 1}", n["proximal"])]
        for pair in [(n["proximal"], f"motor{i + 1}"), (n["proximal"], n["distal"]), (n["distal"], "platform")] + cross:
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
    z_top = lowest_motor_point(design)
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
    from urs6_pin.analysis.geometry import SymmetricGeometry, build_design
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


def test_tool_pushed_through_the_base_plate(design, checker, closed_loop):
    """Platform upside down, P 3 cm above the plate: the 5 cm tool goes through
    the 8 mm plate; the smallest escape lifts it by 2 cm."""
    s = design.shapes
    z_top = lowest_motor_point(design)
    q = home_q(checker, design)
    upside_down = pin.SE3(pin.rpy.rpyToMatrix(math.pi, 0, 0), np.array([0, 0, z_top + 0.03]))
    q[checker.platform_q] = closed_loop.platform_q_from_pose(upside_down)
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


def test_the_marker_plate_is_clear_of_the_legs_over_the_workspace(design, checker, closed_loop):
    """The marker plate and its bracket against every leg, motor and the base
    plate: more than 1 mm apart over the 12 cm sphere at the home orientation
    (2 cm grid and 300 points on the sphere) and at 60 poses of the 6D
    target (tilt 30 deg, torsion 60 deg, 10 cm sphere); at home 3.8 mm,
    between the bracket's underside and a ball joint (the distal links leave
    the platform downwards, the marker parts stand above it)."""
    from urs6_pin.analysis.workspace import TargetWorkspace
    idx = [k for k, p in enumerate(checker.pairs) if {"marker_plate", "marker_bracket"} & set(p)]
    assert len(idx) == 38
    g = np.arange(-0.06, 0.0601, 0.02)
    P = np.array([(x, y, z) for x in g for y in g for z in g if x * x + y * y + z * z <= 0.06 ** 2 + 1e-12])
    v = np.random.default_rng(5).normal(size=(300, 3))
    P = np.vstack([P, 0.06 * v / np.linalg.norm(v, axis=1, keepdims=True)])
    poses = [pin.SE3(design.home.rotation, design.home.translation + p) for p in P]
    poses += list(TargetWorkspace(radius=0.05).sample_poses(design, 60, np.random.default_rng(11)))
    worst = min(checker.distances(closed_loop.q_from_pose(M))[idx].min() for M in poses)
    assert worst > 1e-3
    # at home the closest is a distal link's end sphere at C_i and the bracket's underside: by hand,
    # point-to-box distance (box axes: the bracket's) minus the link radius
    objs = {o.name: o for o in checker.geometry_model.geometryObjects}
    br = objs["marker_bracket"]
    local = (design.c_platform - br.placement.translation) @ br.placement.rotation
    outside = np.maximum(np.abs(local) - br.geometry.halfSide, 0.0)
    by_hand = (np.linalg.norm(outside, axis=1) - design.shapes.distal_radius).min()
    d_home = checker.distances(home_q(checker, design))
    near = [k for k in idx if "marker_bracket" in checker.pairs[k] and any("distal" in n for n in checker.pairs[k])]
    assert d_home[near].min() == pytest.approx(by_hand, abs=1e-9)
    assert d_home[idx].min() == pytest.approx(by_hand, abs=1e-12) and by_hand > 3e-3


def test_a_design_with_uncrossed_legs_is_clear_at_home_and_in_its_workspace(clear_design):
    """Its links and motors are 2 cm apart at home (the marker bracket, on the
    platform's top face, is nearer the ball joints: 5 mm)."""
    ch = SelfCollisionChecker(clear_design)
    rep = ch.check(home_q(ch, clear_design))
    legs = [k for k, p in enumerate(ch.pairs) if not any(n.startswith("marker") for n in p)]
    assert not rep.collides and ch.distances(home_q(ch, clear_design))[legs].min() > 0.02 and rep.min_distance > 0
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


def test_a_cross_outside_its_motor_is_refused_since_its_pairs_are_left_out(design):
    """The crosses' pairs are not checked because each lies inside its motor's
    cylinder; a design where it would not is refused, naming the field."""
    import dataclasses

    small = design.replace(shapes=dataclasses.replace(design.shapes, motor_length=0.015))
    with pytest.raises(DesignError, match="collision_shapes.*leg 1 "):
        SelfCollisionChecker(small)
