"""Peg-in-hole contact geometry (urs6_pin.sim.contact: the hole block, coal
penetrations with the peg), checked against geometry computed here by hand."""
import math

import coal
import numpy as np
import pinocchio as pin
import pytest

from urs6_pin.exceptions import InvalidInput
from urs6_pin.sim.contact import CompliantContact, Contact, HoleBlock, PegContactModel, peg_contacts

# -------------------------------------------------------------- peg in hole
BLOCK_POSE = pin.SE3(pin.rpy.rpyToMatrix(0.3, -0.2, 0.5), np.array([0.01, 0.02, 0.5]))


def peg_pose(design, tip_k, tilt=None):
    """Platform pose that puts the peg tip (P + tool_length z_P) at ``tip_k``
    (block frame), the peg pointing into the block (z_P = -z_K) then tilted by
    ``tilt`` (block axes; None: none)."""
    tilt = np.eye(3) if tilt is None else tilt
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


def test_peg_contacts_function_is_the_model(design, block, peg):
    pose = peg_pose(design, [0.015, 0.0, -1e-4])
    a, b = peg_contacts(design, pose, block), peg.contacts(pose)
    assert len(a) == len(b) == 1 and a[0].depth == b[0].depth and np.array_equal(a[0].normal, b[0].normal)


def test_a_compliant_contact_owns_one_model_per_design(design, block):
    contact = CompliantContact(block)
    model = contact.contact_model(design)
    assert contact.contact_model(design) is model and model.block is block
    assert not hasattr(design, "_cache")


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


def test_a_failed_epa_answer_is_never_a_contact(design):
    """coal's EPA answered this pose (found in a spiral search: the peg's end
    face nearly flush with the block's top face) with a depth of DBL_MAX and
    a made-up normal; such an answer is replaced by the extended piece's or
    dropped, and counted, so it never becomes a contact force."""
    block = HoleBlock(pin.SE3(pin.rpy.rpyToMatrix(math.pi, 0, 0), np.array([0.003, -0.002, 0.551999254])))
    R = np.array([[9.99776882e-01, -8.71559682e-04, -2.11051289e-02], [1.27040867e-03, 9.99820720e-01, 1.88921749e-02],
                  [2.10848795e-02, -1.89147718e-02, 9.99598749e-01]])
    q = pin.Quaternion(R)
    q.normalize()
    pose = pin.SE3(q.matrix(), np.array([1.79615569e-03, -9.26987584e-04, 5.02356818e-01]))
    m = PegContactModel(design, block)
    contacts = m.contacts(pose)
    assert m.rejected >= 1                                   # coal did fail here
    assert contacts and all(0 < c.depth < design.shapes.tool_radius and np.isfinite(c.normal).all()
                            for c in contacts)
