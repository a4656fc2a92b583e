"""Collision model of the robot and its environment, with coal.

Frames and units (see :mod:`urs6_pin.conventions`): metres; the base frame B
(origin O at the centre of the motor circle, z towards the platform) and the
platform frame P (origin at the reference point P).  Every point and normal
this module returns is in the base frame.

Robot shapes (:func:`robot_geometry_model`), sizes from ``design.shapes``:

``legN_proximal``  capsule A_i -> B_i, radius ``proximal_radius``, on joint ``legN_twist``
``legN_distal``    capsule B_i -> C_i (the distal tip), radius ``distal_radius``, on ``legN_elbow``
``motorN``         cylinder of axis u_i centred on A_i (``motor_radius``, ``motor_length``), on the universe
``base_plate``     disc (``base_plate_radius``, ``base_plate_thickness``) on the universe, axis z,
                   its top face at the lowest point of the motors
``platform``       disc (``platform_radius``, ``platform_thickness``) on ``platform_free``, axis z_P,
                   its bottom face on the ball-joint plane (the highest C_i of the platform frame)
``tool``           cylinder (``tool_radius``, ``tool_length``) on ``platform_free`` from P to
                   P + tool_length z_P: the peg of the peg-in-hole scenario

Collision pairs (:func:`collision_pairs`): every pair of shapes except

1. shapes on the same joint (the motors and the base plate; platform and tool):
   they never move relative to each other; check them once with
   :func:`static_interferences`;
2. shapes joined at a joint, which touch by construction:
   ``legN_proximal`` / ``motorN`` (the U joint at A_i lies on the motor axis, at the
   centre of the motor cylinder), ``legN_proximal`` / ``legN_distal`` (the elbow at
   B_i) and ``legN_distal`` / ``platform`` (the ball joint at C_i lies on the
   platform's bottom face).

``legN_distal`` / ``tool`` is *kept*: the distal link meets the platform from
below and the tool leaves it upwards, so they are disjoint (1 cm apart at home
in the default design) while the distal link stays inside its ball-joint cone;
a contact there means a real interference.  Every other pair (proximal or distal
link against another leg, a motor, the base plate, the platform or the tool)
is a genuine interference when it touches.

Peg-in-hole (:class:`HoleBlock`, :func:`peg_contacts`): the block is a set of
convex coal pieces in the *block frame* K: origin at the centre of the hole
on the block's top face, z_K along the hole axis out of the block (the outward
normal of the top face), the block occupying ``|x| <= size_x / 2, |y| <= size_y / 2,
-size_z <= z <= 0``.  The pose of K in the base frame is ``block.pose``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import coal
import numpy as np
import pinocchio as pin

from .conventions import N_LEGS
from .design import Design
from .exceptions import InvalidInput
from .kinematics import as_pose
from .urdf import leg_joint_geometry, leg_names, urdf_string

__all__ = ["robot_geometry_model", "collision_pairs", "excluded_pair_reason", "static_interferences",
           "SelfCollisionChecker", "CollisionReport", "HoleBlock", "Contact", "PegContactModel",
           "peg_contacts", "PLATFORM_JOINT"]

PLATFORM_JOINT = "platform_free"


# ---------------------------------------------------------------------- helpers
def _frame_with_z(z: np.ndarray) -> np.ndarray:
    """A rotation (3, 3) whose third column is the unit vector along z."""
    z = np.asarray(z, dtype=float) / np.linalg.norm(z)
    t = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(t, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def _segment_placement(p0: np.ndarray, p1: np.ndarray) -> pin.SE3:
    """Placement of a z-axis shape centred between p0 and p1 with z along p1 - p0."""
    return pin.SE3(_frame_with_z(p1 - p0), 0.5 * (p0 + p1))


def _lowest_motor_point(design: Design) -> float:
    """z (m, base frame) of the lowest point of the six motor cylinders."""
    s = design.shapes
    uz = np.abs(design.u[:, 2])
    low = design.a[:, 2] - 0.5 * s.motor_length * uz - s.motor_radius * np.sqrt(np.maximum(0.0, 1.0 - uz ** 2))
    return float(low.min())


def _tree_model(design: Design) -> pin.Model:
    """The tree model of the design's URDF (the one :mod:`urs6_pin.closed_loop` uses)."""
    return pin.buildModelFromXML(urdf_string(design))


# ------------------------------------------------------------ robot geometry
def robot_geometry_model(design: Design, model: pin.Model | None = None) -> pin.GeometryModel:
    """The robot's collision shapes (see the module docstring) attached to the
    joints of ``model``, the tree model of :func:`urs6_pin.urdf.urdf_string`
    (built here when None), with the collision pairs of :func:`collision_pairs`.

    Placements are in the frames of the parent joints, m."""
    model = _tree_model(design) if model is None else model
    s = design.shapes
    gm = pin.GeometryModel()

    def add(name, joint, placement, shape):
        jid = model.getJointId(joint) if isinstance(joint, str) else joint
        if jid >= model.njoints:
            raise InvalidInput(f"model has no joint {joint!r}: pass the tree model of urs6_pin.urdf")
        gm.addGeometryObject(pin.GeometryObject(name, jid, placement, shape))

    geo = [leg_joint_geometry(design, i) for i in range(N_LEGS)]
    for i, (_, r_loc, _, d_loc, _, _) in enumerate(geo):      # twist frame at A_i, elbow frame at B_i
        n = leg_names(i)
        add(n["proximal"], n["twist"], _segment_placement(np.zeros(3), r_loc),
            coal.Capsule(s.proximal_radius, float(np.linalg.norm(r_loc))))
        add(n["distal"], n["elbow"], _segment_placement(np.zeros(3), d_loc),
            coal.Capsule(s.distal_radius, float(np.linalg.norm(d_loc))))
    for i, (F, *_) in enumerate(geo):                          # F: z along u_i
        add(f"motor{i + 1}", 0, pin.SE3(F, design.a[i].copy()), coal.Cylinder(s.motor_radius, s.motor_length))
    z_top = _lowest_motor_point(design)
    add("base_plate", 0, pin.SE3(np.eye(3), np.array([0.0, 0.0, z_top - 0.5 * s.base_plate_thickness])),
        coal.Cylinder(s.base_plate_radius, s.base_plate_thickness))
    z_ball = float(design.c_platform[:, 2].max())
    add("platform", PLATFORM_JOINT, pin.SE3(np.eye(3), np.array([0.0, 0.0, z_ball + 0.5 * s.platform_thickness])),
        coal.Cylinder(s.platform_radius, s.platform_thickness))
    add("tool", PLATFORM_JOINT, pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.5 * s.tool_length])),
        coal.Cylinder(s.tool_radius, s.tool_length))
    for a, b in collision_pairs(gm):
        gm.addCollisionPair(pin.CollisionPair(a, b))
    return gm


def excluded_pair_reason(name1: str, joint1: int, name2: str, joint2: int) -> str | None:
    """Why the pair of shapes is not checked (None if it is): the rule of the
    module docstring, by shape names and parent-joint indices."""
    if joint1 == joint2:
        return "same joint"
    pair = {name1, name2}
    for i in range(N_LEGS):
        n = leg_names(i)
        if pair == {n["proximal"], f"motor{i + 1}"}:
            return "U joint at A_i"
        if pair == {n["proximal"], n["distal"]}:
            return "elbow at B_i"
        if pair == {n["distal"], "platform"}:
            return "ball joint at C_i"
    return None


def collision_pairs(gm: pin.GeometryModel) -> list[tuple[int, int]]:
    """Indices (i < j) of the checked pairs of geometry model ``gm``."""
    objs = list(gm.geometryObjects)
    return [(i, j) for i in range(len(objs)) for j in range(i + 1, len(objs))
            if excluded_pair_reason(objs[i].name, objs[i].parentJoint, objs[j].name, objs[j].parentJoint) is None]


def static_interferences(design: Design, margin: float = 0.0) -> list[tuple[str, str, float]]:
    """Pairs of shapes on the *same* joint (motors, base plate; platform, tool)
    that are closer than ``margin`` (m), except the designed contacts (the base
    plate under the motors, the tool on the platform): ``(name1, name2,
    distance)``, distance negative when they overlap.  These pairs are left
    out of the moving checks since their distance never changes."""
    model = _tree_model(design)
    gm = robot_geometry_model(design, model)
    data, q = model.createData(), pin.neutral(model)
    pin.framesForwardKinematics(model, data, q)
    gd = gm.createData()
    pin.updateGeometryPlacements(model, data, gm, gd, q)
    objs = list(gm.geometryObjects)
    designed = {frozenset(("tool", "platform"))} | {frozenset((f"motor{i + 1}", "base_plate")) for i in range(N_LEGS)}
    out = []
    for i in range(len(objs)):
        for j in range(i + 1, len(objs)):
            if objs[i].parentJoint != objs[j].parentJoint or frozenset((objs[i].name, objs[j].name)) in designed:
                continue
            res = coal.DistanceResult()
            d = coal.distance(objs[i].geometry, coal.Transform3s(gd.oMg[i].rotation, gd.oMg[i].translation),
                              objs[j].geometry, coal.Transform3s(gd.oMg[j].rotation, gd.oMg[j].translation),
                              coal.DistanceRequest(), res)
            if d < margin:
                out.append((objs[i].name, objs[j].name, float(d)))
    return out


# ------------------------------------------------------------ self collisions
class CollisionReport(NamedTuple):
    """Result of one self-collision check.

    ``collides``: some checked pair is closer than the checker's margin;
    ``min_distance`` (m): the smallest signed distance over the checked pairs,
    negative (minus the penetration depth) when shapes overlap, so with the
    default margin 0 it is <= 0 exactly when ``collides``; ``pair``: the names
    of that closest pair."""
    collides: bool
    min_distance: float
    pair: tuple[str, str]


class SelfCollisionChecker:
    """Self-collision checks of the robot in configurations q of the tree model.

    ``model``: the tree model of ``urs6_pin.urdf.urdf_string(design)`` (e.g.
    ``ClosedLoopModel(design).model``, whose q it then shares), or None to
    build it.  Owns the geometry model and the data objects, reused by every
    call.  ``margin`` (m): a pair counts as colliding when its distance is
    below it.  ``check(q)`` is one forward kinematics and one distance per
    pair, all in C++ (``pin.computeDistances``); ``pairs`` names the checked
    pairs in the order of :meth:`distances`."""

    def __init__(self, design: Design, model: pin.Model | None = None, margin: float = 0.0):
        self.design = design
        self.model = _tree_model(design) if model is None else model
        self.data = self.model.createData()
        self.geometry_model = robot_geometry_model(design, self.model)
        self.geometry_data = self.geometry_model.createData()
        self.margin = float(margin)
        if not math.isfinite(self.margin):
            raise InvalidInput(f"margin must be finite (m), got {margin!r}")
        names = [o.name for o in self.geometry_model.geometryObjects]
        self.pairs = [(names[p.first], names[p.second]) for p in self.geometry_model.collisionPairs]
        self._results = list(self.geometry_data.distanceResults)   # Python list: indexing a StdVec is slow
        for req in self.geometry_data.collisionRequests:
            req.security_margin = self.margin
        jid = self.model.getJointId(PLATFORM_JOINT)
        self.platform_q = slice(self.model.joints[jid].idx_q, self.model.joints[jid].idx_q + 7)
        self._closed_loop = None

    def _q(self, q) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.shape != (self.model.nq,):
            raise InvalidInput(f"q must have shape ({self.model.nq},), got {q.shape}")
        if not np.isfinite(q).all():
            raise InvalidInput("q contains NaN or inf")
        return q

    def check(self, q) -> CollisionReport:
        """Closest checked pair at configuration ``q`` (model.nq,)."""
        k = pin.computeDistances(self.model, self.data, self.geometry_model, self.geometry_data, self._q(q))
        d = self._results[k].min_distance
        return CollisionReport(d < self.margin, d, self.pairs[k])

    def collides(self, q) -> bool:
        """Whether some checked pair is closer than the margin at ``q``: the
        yes/no of :meth:`check` without the distances (GJK stops as soon as a
        pair is proven apart, and the search at the first colliding pair)."""
        return pin.computeCollisions(self.model, self.data, self.geometry_model, self.geometry_data, self._q(q), True)

    def distances(self, q) -> np.ndarray:
        """Signed distance (m) of every checked pair at ``q``, in the order of
        :attr:`pairs`."""
        pin.computeDistances(self.model, self.data, self.geometry_model, self.geometry_data, self._q(q))
        return np.array([r.min_distance for r in self._results])

    def colliding_pairs(self, q) -> list[tuple[str, str, float]]:
        """``(name1, name2, distance)`` of every checked pair closer than the margin at ``q``."""
        d = self.distances(q)
        return [(*self.pairs[k], float(d[k])) for k in np.flatnonzero(d < self.margin)]

    def q_from_pose(self, pose) -> np.ndarray:
        """Full q of the tree model with the closed loop assembled at ``pose``
        (through :class:`urs6_pin.closed_loop.ClosedLoopModel`)."""
        if self._closed_loop is None:
            from .closed_loop import ClosedLoopModel          # built on first use only
            self._closed_loop = ClosedLoopModel(self.design)
        return np.asarray(self._closed_loop.q_from_pose(as_pose(pose)), dtype=float)

    def check_pose(self, pose) -> CollisionReport:
        """:meth:`check` at the closed-loop configuration of platform ``pose``
        (base frame, working mode); raises :class:`UnreachablePose` outside
        the workspace."""
        return self.check(self.q_from_pose(pose))


# ------------------------------------------------------------------ peg in hole
@dataclass(frozen=True, eq=False)
class HoleBlock:
    """A rectangular block with a round hole and a chamfered entry.

    ``pose``: placement (``pin.SE3``) of the block frame K in the base frame:
    origin at the centre of the hole on the top face, z_K along the hole axis
    pointing out of the block.  The block occupies ``|x| <= size[0]/2,
    |y| <= size[1]/2, -size[2] <= z <= 0`` of K.  ``hole_diameter`` (m);
    ``chamfer_size`` (m, radial width of the chamfer at the top face, 0 for a
    sharp edge) and ``chamfer_angle`` (rad, between the chamfer surface and the
    hole axis; the chamfer depth is ``chamfer_size / tan(chamfer_angle)``);
    ``hole_depth`` (m) for a blind hole, None for a through hole.

    The round hole is represented by a regular polygon of ``segments`` sides
    whose faces are tangent to the hole cylinder (the polygon contains the
    circle): wall normals deviate by at most ``pi / segments`` from the radial
    direction, and the corners of the polygon are ``r (1 / cos(pi / segments) - 1)``
    outside the circle (0.2 % of r at 24 sides)."""
    pose: pin.SE3
    size: tuple[float, float, float] = (0.06, 0.06, 0.03)
    hole_diameter: float = 0.0104
    chamfer_size: float = 0.0015
    chamfer_angle: float = math.radians(45.0)
    hole_depth: float | None = None
    segments: int = 24

    def __post_init__(self):
        object.__setattr__(self, "pose", pin.SE3(as_pose(self.pose)))   # a copy: the block is immutable
        size = tuple(float(x) for x in np.asarray(self.size, dtype=float).ravel())
        if len(size) != 3 or not all(math.isfinite(x) and x > 0 for x in size):
            raise InvalidInput(f"block size must be 3 positive lengths (m), got {self.size!r}")
        object.__setattr__(self, "size", size)
        r = 0.5 * float(self.hole_diameter)
        if not (math.isfinite(r) and r > 0):
            raise InvalidInput(f"hole_diameter must be > 0, got {self.hole_diameter!r}")
        if not (math.isfinite(self.chamfer_size) and self.chamfer_size >= 0):
            raise InvalidInput(f"chamfer_size must be >= 0, got {self.chamfer_size!r}")
        if not (0.0 < self.chamfer_angle < 0.5 * math.pi):
            raise InvalidInput(f"chamfer_angle must be in (0, pi/2) rad, got {self.chamfer_angle!r}")
        if not (isinstance(self.segments, int) and self.segments >= 8):
            raise InvalidInput(f"segments must be an int >= 8, got {self.segments!r}")
        if (r + self.chamfer_size) / math.cos(math.pi / self.segments) >= 0.5 * min(size[0], size[1]) - 1e-4:
            raise InvalidInput("the hole and its chamfer must fit inside the block's top face")
        depth = size[2] if self.hole_depth is None else float(self.hole_depth)
        if not (math.isfinite(depth) and self.chamfer_depth < depth <= size[2]):
            raise InvalidInput(f"hole_depth must be in (chamfer depth, size[2]], got {self.hole_depth!r}")

    @property
    def hole_radius(self) -> float:
        """Radius (m) of the hole, the apothem of its polygon."""
        return 0.5 * self.hole_diameter

    @property
    def chamfer_depth(self) -> float:
        """Depth (m) of the chamfer below the top face."""
        return self.chamfer_size / math.tan(self.chamfer_angle)

    def pieces(self) -> list[tuple[np.ndarray, list[np.ndarray]]]:
        """Convex decomposition in the block frame: a list of ``(vertices (n, 3),
        internal_normals)``, one per piece; ``internal_normals`` are the outward
        unit normals of the piece's faces that are shared with a neighbour
        piece (inside the block, not on its surface).

        Pieces: one prism per polygon side (the angular sector of that side,
        from the hole wall out to the block's sides, top to bottom, cut by the
        chamfer), plus for a blind hole the polygon prism under the hole."""
        sx, sy, sz = self.size
        n, r, s = self.segments, self.hole_radius, self.chamfer_size
        rc = 1.0 / math.cos(math.pi / n)               # circumradius / apothem
        half = 0.5 * np.array([sx, sy])
        out = []
        for k in range(n):
            a0, a1 = (2 * k - 1) * math.pi / n, (2 * k + 1) * math.pi / n
            d0, d1 = np.array([math.cos(a0), math.sin(a0)]), np.array([math.cos(a1), math.sin(a1)])
            rim = [_ray_to_box(d0, half)]
            for cx, cy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):          # block corners inside the sector
                c = half * (cx, cy)
                ang = (math.atan2(c[1], c[0]) - a0) % (2 * math.pi)
                if 0.0 < ang < a1 - a0:
                    rim.append(c)
            rim.append(_ray_to_box(d1, half))
            pts = [(x, y, z) for x, y in rim for z in (0.0, -sz)]
            for d in (d0, d1):
                pts.append((*(r * rc * d), -sz))
                pts.append((*((r + s) * rc * d), 0.0))
                if s > 0:
                    pts.append((*(r * rc * d), -self.chamfer_depth))
            internal = [np.array([math.sin(a0), -math.cos(a0), 0.0]), np.array([-math.sin(a1), math.cos(a1), 0.0])]
            out.append((np.array(pts), internal))
        if self.hole_depth is not None and self.hole_depth < sz:
            ring = [(r * rc * math.cos((2 * k + 1) * math.pi / n), r * rc * math.sin((2 * k + 1) * math.pi / n))
                    for k in range(n)]
            pts = [(x, y, z) for x, y in ring for z in (-self.hole_depth, -sz)]
            # its sides are all shared with the sector prisms
            out.append((np.array(pts), [np.array([math.cos(2 * k * math.pi / n), math.sin(2 * k * math.pi / n), 0.0])
                                        for k in range(n)]))
        return out

    def extended_pieces(self) -> list[np.ndarray]:
        """Vertices (n, 3), block frame, of each piece of :meth:`pieces`
        extended across its internal faces as far as it stays block material:
        for the sector of polygon side k, the part of the block beyond the
        plane of side k (and of its chamfer face); for the piece under a blind
        hole, the whole slab under the hole's bottom.  Used where the piece's
        own penetration is an artefact of its internal faces."""
        sx, sy, sz = self.size
        n, r, s = self.segments, self.hole_radius, self.chamfer_size
        half = 0.5 * np.array([sx, sy])
        out = []
        for k in range(n):
            e = np.array([math.cos(2 * k * math.pi / n), math.sin(2 * k * math.pi / n)])
            layers = [(r, -sz), (r + s, 0.0)] + ([(r, -self.chamfer_depth)] if s > 0 else [])
            out.append(np.array([(x, y, z) for rho, z in layers for x, y in _clip_box(half, e, rho)]))
        if self.hole_depth is not None and self.hole_depth < sz:
            out.append(np.array([(cx * half[0], cy * half[1], z) for cx in (-1, 1) for cy in (-1, 1)
                                 for z in (-sz, -self.hole_depth)]))
        return out


def _clip_box(half: np.ndarray, e: np.ndarray, rho: float) -> list[np.ndarray]:
    """Vertices of the rectangle |x| <= half cut to the half-plane e . x >= rho (2D)."""
    corners = [half * c for c in ((1, 1), (-1, 1), (-1, -1), (1, -1))]
    out = []
    for p, q in zip(corners, corners[1:] + corners[:1]):
        fp, fq = e @ p - rho, e @ q - rho
        if fp >= 0:
            out.append(p)
        if fp * fq < 0:
            out.append(p + fp / (fp - fq) * (q - p))
    return out


def _ray_to_box(d: np.ndarray, half: np.ndarray) -> np.ndarray:
    """Where the ray from the origin along the unit 2D vector d leaves the box |x| <= half."""
    t = min(half[j] / abs(d[j]) for j in range(2) if abs(d[j]) > 1e-15)
    return t * d


def _convex(points: np.ndarray):
    """coal convex hull of points (n, 3)."""
    v = coal.StdVec_Vec3s()
    for p in points:
        v.append(np.asarray(p, dtype=float))
    return coal.ConvexBase.convexHull(v, False, None)


class Contact(NamedTuple):
    """One peg-block contact, base frame.

    ``point`` (3,) m: midway between the deepest points of the peg and of the
    block; ``normal`` (3,) unit, pointing from the block into the peg (the
    direction of the force the block exerts on the peg); ``depth`` m, > 0:
    the penetration along ``normal``."""
    point: np.ndarray
    normal: np.ndarray
    depth: float


class PegContactModel:
    """Contacts between the tool (the peg) and one :class:`HoleBlock`.

    The peg is the tool cylinder of ``design.shapes`` (radius ``tool_radius``,
    from P to the tip P + ``tool_length`` z_P); with ``peg_chamfer`` > 0 (m) its
    tip edge is chamfered at 45 deg (a convex polytope of ``peg_sides`` sides).

    :meth:`contacts` computes, for each convex piece of the block
    (:meth:`HoleBlock.pieces`), coal's penetration (GJK/EPA minimum
    translation: depth, normal, and the point midway between the two deepest
    points) with the peg, after a separating-plane test on the pieces' faces
    that discards most pieces in numpy.  Two corrections make the result usable
    by a penalty (spring-damper) contact model:

    * a penetration normal that leans towards an internal face of its piece
      (a face shared with a neighbour piece) more than any of the piece's
      surface faces does is the artefact of a sliver of the peg crossing that
      internal face: the penetration of that piece is then taken against the
      piece extended across its internal faces (:meth:`HoleBlock.extended_pieces`,
      still block material), whose faces are all on the block's surface;
    * contacts with nearly the same normal (within one polygon step
      ``2 pi / segments`` + 2 deg) whose points are closer than the peg
      diameter are one contact: only the deepest is kept, so a peg resting on
      the top face over several pieces is pushed once, not once per piece.

    Continuity: each depth is a continuous function of the pose, and so is the
    deepest one; on a face the normal is that face's normal.  As with any
    minimum-translation contact, the normal of one piece switches where two
    of its escape directions tie (e.g. the peg rim over the edge between the
    top face and the chamfer), and a line contact along the polygonal hole or
    chamfer is reported as a few point contacts (every other polygon face);
    the normal turns by one polygon step from one hole-wall face to the next."""

    def __init__(self, design: Design, block: HoleBlock, peg_chamfer: float = 0.0, peg_sides: int = 32):
        if not isinstance(block, HoleBlock):
            raise InvalidInput(f"block must be a HoleBlock, got {type(block).__name__}")
        s = design.shapes
        self.design, self.block = design, block
        self.radius, self.length = s.tool_radius, s.tool_length
        if not (math.isfinite(peg_chamfer) and 0.0 <= peg_chamfer < min(self.radius, self.length)):
            raise InvalidInput(f"peg_chamfer must be in [0, tool_radius), got {peg_chamfer!r}")
        if not (isinstance(peg_sides, int) and peg_sides >= 8):
            raise InvalidInput(f"peg_sides must be an int >= 8, got {peg_sides!r}")
        self.peg_chamfer = float(peg_chamfer)
        self.peg = self._peg_shape(peg_sides)
        self._K = block.pose
        self._Kinv = block.pose.inverse()
        self._peg_center = np.array([0.0, 0.0, 0.5 * self.length])   # platform frame
        self._half_length = 0.5 * self.length
        pieces = block.pieces()
        self._shapes = [_convex(v) for v, _ in pieces]
        self._functors = [coal.ComputeCollision(sh, self.peg) for sh in self._shapes]
        normals = [np.array(sh.normals()) for sh in self._shapes]
        self._internal = [self._internal_tests(nk, internal) for nk, (_, internal) in zip(normals, pieces)]
        # the functors keep raw pointers to the shapes: the shapes must live as long as they do
        self._extended_shapes = [_convex(v) for v in block.extended_pieces()]
        self._fallback = [coal.ComputeCollision(sh, self.peg) for sh in self._extended_shapes]
        self._face_n = np.vstack(normals)                                # (F, 3), block frame
        # inside a piece: n . x <= o; a peg with both end centres beyond o + radius is outside
        self._face_o_r = self.radius - np.concatenate([np.array(sh.offsets()) for sh in self._shapes])
        self._face_start = np.cumsum([0] + [len(n) for n in normals[:-1]])
        self._request = coal.CollisionRequest()
        self._request.enable_contact = True
        self._request.num_max_contacts = 1
        # EPA's defaults (1e-6, 64 iterations) leave up to ~5 deg of error on the
        # normal of a flat peg end lying on a face; these make it exact to 1e-9
        self._request.epa_tolerance = 1e-8
        self._request.epa_max_iterations = 128
        self._result = coal.CollisionResult()
        self._identity = coal.Transform3s()
        self._merge_cos = math.cos(2 * math.pi / block.segments + math.radians(2.0))
        self._merge_dist2 = (2.0 * self.radius) ** 2

    _LEAN_TOL = 0.05

    @classmethod
    def _internal_tests(cls, face_normals: np.ndarray, internal: list[np.ndarray]) -> list[tuple]:
        """``(m0, m1, m2, limit)`` per internal face of a piece: a penetration
        normal n with ``n . m > limit`` leans towards that internal face more
        than any exposed face of the piece does (plus ``_LEAN_TOL``), so it
        comes from a sliver of the peg across the face, not from the surface."""
        out = []
        for m in internal:
            dots = face_normals @ m
            exposed = dots[dots < 1.0 - 1e-9]                 # the face itself has n . m = 1
            out.append((*m.tolist(), float(exposed.max()) + cls._LEAN_TOL))
        return out

    def _peg_shape(self, sides: int):
        r, L, c = self.radius, self.length, self.peg_chamfer
        if c == 0.0:
            return coal.Cylinder(r, L)
        ang = np.linspace(0.0, 2 * math.pi, sides, endpoint=False)
        ring = np.column_stack([np.cos(ang), np.sin(ang), np.zeros(sides)])
        z = np.array([0.0, 0.0, 1.0])
        pts = np.vstack([r * ring - 0.5 * L * z, r * ring + (0.5 * L - c) * z, (r - c) * ring + 0.5 * L * z])
        return _convex(pts)

    def _candidates(self, c: np.ndarray, a: np.ndarray) -> list[int]:
        """Indices of the pieces that no face plane separates from the peg of
        centre c and unit axis a (block frame).  The peg lies in the convex
        hull of its two end discs, so on the side of a face plane where both
        end centres are farther than its radius it is separated."""
        fn = self._face_n
        sep = fn @ c - self._half_length * np.abs(fn @ a) > self._face_o_r
        return np.flatnonzero(~np.logical_or.reduceat(sep, self._face_start)).tolist()

    def _raw_contacts(self, tf: coal.Transform3s, candidates: list[int]) -> list[tuple[float, list, list]]:
        """(depth, point, normal) in the block frame of every candidate piece
        the peg at ``tf`` penetrates; a piece whose normal leans into a
        neighbour is replaced by its extension (see the class docstring)."""
        res, req, I, functors, internal = self._result, self._request, self._identity, self._functors, self._internal
        out = []
        for k in candidates:
            res.clear()
            if not functors[k](I, tf, req, res):
                continue
            ct = res.getContact(0)
            n0, n1, n2 = n = ct.normal.tolist()
            if any(n0 * m0 + n1 * m1 + n2 * m2 > limit for m0, m1, m2, limit in internal[k]):
                res.clear()                                     # an artefact of an internal face:
                if not self._fallback[k](I, tf, req, res):      # use the piece extended across it
                    continue                                    # (it holds the piece: not seen to happen)
                ct = res.getContact(0)
                n = ct.normal.tolist()
            depth = -ct.penetration_depth
            if depth > 0.0:
                out.append((depth, ct.pos.tolist(), n))
        return out

    def _merge(self, raw: list[tuple[float, list, list]]) -> list[tuple[float, list, list]]:
        """The deepest of each group of contacts with nearly the same normal
        and nearby points."""
        raw.sort(key=lambda t: -t[0])
        kept = []
        mc, md2 = self._merge_cos, self._merge_dist2
        for d, p, n in raw:
            if not any(n[0] * n2[0] + n[1] * n2[1] + n[2] * n2[2] > mc
                       and (p[0] - p2[0]) ** 2 + (p[1] - p2[1]) ** 2 + (p[2] - p2[2]) ** 2 < md2
                       for _, p2, n2 in kept):
                kept.append((d, p, n))
        return kept

    def contacts(self, platform_pose) -> list[Contact]:
        """Contacts of the peg with the block at ``platform_pose`` (placement
        of the platform frame in the base frame), base frame, deepest first."""
        M = self._Kinv * as_pose(platform_pose)                  # platform in the block frame
        R = M.rotation
        c = M.act(self._peg_center)
        a = R[:, 2].copy()
        az = abs(a[2].item())
        if c[2].item() - self._half_length * az - self.radius * math.sqrt(max(0.0, 1.0 - az * az)) > 0.0:
            return []                                            # entirely above the top face
        raw = self._raw_contacts(coal.Transform3s(R, c), self._candidates(c, a))
        if not raw:
            return []
        kept = self._merge(raw) if len(raw) > 1 else raw
        RK, tK = self._K.rotation, self._K.translation
        pw = np.array([p for _, p, _ in kept]) @ RK.T + tK
        nw = np.array([n for _, _, n in kept]) @ RK.T
        return [Contact(pw[j], nw[j], float(kept[j][0])) for j in range(len(kept))]


def peg_contacts(design: Design, platform_pose, block: HoleBlock) -> list[Contact]:
    """Contacts (base frame) of the tool peg with ``block`` at platform pose
    ``platform_pose``; see :class:`PegContactModel` (kept in a small cache per
    design and block object, so repeated calls do not rebuild the shapes)."""
    cache = design._cache.setdefault("peg_contact_models", {})
    entry = cache.get(id(block))
    if entry is None or entry.block is not block:
        if len(cache) >= 8:
            cache.clear()
        entry = cache[id(block)] = PegContactModel(design, block)
    return entry.contacts(platform_pose)
