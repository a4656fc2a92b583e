"""Collision model of the robot and its environment, with coal.

Frames and units (see :mod:`urs6_pin.conventions`): metres; the base frame B
(origin O at the centre of the motor circle, z towards the platform) and the
platform frame P (origin at the reference point P).  Every point and normal
this module returns is in the base frame.

Robot shapes (:func:`robot_geometry_model`): the ``<collision>`` elements
of the generated URDF, built by Pinocchio (``pin.buildGeomFromUrdfString``):
the one description of the parts is :mod:`urs6_pin.description.parts`, sizes from
``design.shapes`` and ``design.marker``:

``legN_proximal``  capsule A_i -> B_i, radius ``proximal_radius``, on joint ``legN_spin``
``legN_distal``    capsule B_i -> C_i (the distal tip), radius ``distal_radius``, on ``legN_elbow``
``motorN``         cylinder of axis u_i centred on A_i (``motor_radius``, ``motor_length``), on the universe
``yokeN_motor_pin`` the U-joint cross at A_i: two crossed cylinders (pins along u_i and A_i B_i),
``yokeN_spin_pin``  on ``legN_motor``; inside the motor cylinder (:mod:`urs6_pin.description.parts`)
``base_plate``     disc (``base_plate_radius``, ``base_plate_thickness``) on the universe, axis z,
                   its top face at the lowest point of the motors
``platform``       disc (``platform_radius``, ``platform_thickness``) on ``platform_free``, axis z_P,
                   its bottom face on the ball-joint plane (the highest C_i of the platform frame)
``tool``           cylinder (``tool_radius``, ``tool_length``) on ``platform_free`` from P to
                   P + tool_length z_P: the peg of the peg-in-hole scenario
``marker_bracket`` box on the platform's top face, on ``platform_free``, carrying
``marker_plate``   the ArUco marker plate (box), on ``platform_free``

(The URDF has no capsule primitive: its link collisions are cylinders marked
as capsules with Pinocchio's ``<collision_checking>`` extension, so these are
``coal.Capsule`` as before.)

Collision pairs (:func:`collision_pairs`): every pair of shapes except

1. shapes on the same joint (the motors and the base plate; platform, tool and marker;
   a cross's two pins): they never move relative to each other; check them once with
   :func:`static_interferences`;
2. shapes joined at a joint, which touch by construction:
   ``legN_proximal`` / ``motorN`` (the U joint at A_i lies on the motor axis, at the
   centre of the motor cylinder),
   ``legN_proximal`` / ``legN_distal`` (the elbow at
   B_i) and ``legN_distal`` / ``platform`` (the ball joint at C_i lies on the
   platform's bottom face);
3. the pins of the U-joint cross ``yokeN`` against anything: the cross lies
   inside its motor's cylinder at every joint angle
   (:func:`urs6_pin.description.parts.yoke_inside_motor`, tested), so whatever
   touches it touches ``motorN`` first, whose pairs are checked (checking them
   would add 312 pairs, 2.5 times the work, and never change a result).

``legN_distal`` / ``tool`` is *kept*: the distal link meets the platform from
below and the tool leaves it upwards, so they are disjoint (1 cm apart at home
in the default design) while the distal link stays inside its ball-joint cone;
a contact there means a real interference.  Every other pair (proximal or distal
link against another leg, a motor, the base plate, the platform, the tool or
the marker bracket and plate) is a genuine interference when it touches.

The peg-in-hole contact geometry is :mod:`urs6_pin.sim.contact`.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import coal
import numpy as np
import pinocchio as pin

from urs6_pin.conventions import N_LEGS, leg_label
from urs6_pin.description.leg_frames import leg_names
from urs6_pin.description.parts import lowest_motor_point, yoke_inside_motor, yoke_part_names
from urs6_pin.description.urdf import urdf_geometry_model, urdf_string
from urs6_pin.exceptions import DesignError, InvalidInput
from urs6_pin.model.design import Design
from urs6_pin.model.kinematics import as_pose

__all__ = ["robot_geometry_model", "collision_pairs", "excluded_pair_reason", "static_interferences",
           "SelfCollisionChecker", "CollisionReport", "lowest_motor_point", "PLATFORM_JOINT"]

PLATFORM_JOINT = "platform_free"


def _tree_model(design: Design) -> pin.Model:
    """The tree model of the design's URDF (the one :mod:`urs6_pin.dynamics.closed_loop` uses)."""
    return pin.buildModelFromXML(urdf_string(design, exact=True))


# ------------------------------------------------------------ robot geometry
def robot_geometry_model(design: Design, model: pin.Model | None = None) -> pin.GeometryModel:
    """The robot's collision shapes: the ``<collision>`` elements of the
    design's URDF as Pinocchio builds them (:func:`urs6_pin.description.urdf.urdf_geometry_model`;
    the shapes of the module docstring), attached to the joints of
    ``model``, the tree model of :func:`urs6_pin.description.urdf.urdf_string` (built
    here when None), with the collision pairs of :func:`collision_pairs`.

    Placements are in the frames of the parent joints, m.  Raises
    ``DesignError`` (naming ``collision_shapes``) if a U-joint cross does not
    fit inside its motor's cylinder: the pairs leave the crosses out on that
    condition (rule 3 of the module docstring)."""
    outside = [i for i in range(N_LEGS) if not yoke_inside_motor(design, i)]
    if outside:
        raise DesignError("collision_shapes", f"the U-joint cross of {', '.join(leg_label(i) for i in outside)} "
                          f"(pins of radius proximal_radius / 2, length 4 proximal_radius) sticks out of the motor "
                          f"cylinder (motor_radius, motor_length); the collision checker assumes it lies inside: "
                          f"make the motor larger or the proximal radius smaller")
    model = _tree_model(design) if model is None else model
    gm = urdf_geometry_model(design, model)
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
        if pair & set(yoke_part_names(i)):
            return "U-joint cross inside motor_i's cylinder: its contacts are the motor's"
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
    """Pairs of shapes on the *same* joint (motors, base plate; platform, tool,
    marker bracket and plate; the pins of a cross) that are closer than
    ``margin`` (m), except the designed contacts (the base plate under the
    motors, the tool and the marker bracket on the platform, the plate on its
    bracket, the crossed pins of a U joint): ``(name1, name2, distance)``,
    distance negative when they overlap.  These pairs are left out of the
    moving checks since their distance never changes."""
    model = _tree_model(design)
    gm = robot_geometry_model(design, model)
    data, q = model.createData(), pin.neutral(model)
    pin.framesForwardKinematics(model, data, q)
    gd = gm.createData()
    pin.updateGeometryPlacements(model, data, gm, gd, q)
    objs = list(gm.geometryObjects)
    designed = ({frozenset(("tool", "platform")), frozenset(("marker_bracket", "platform")),
                 frozenset(("marker_plate", "marker_bracket"))}
                | {frozenset((f"motor{i + 1}", "base_plate")) for i in range(N_LEGS)}
                | {frozenset(yoke_part_names(i)) for i in range(N_LEGS)})          # the crossed pins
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

    ``model``: the tree model of ``urs6_pin.description.urdf.urdf_string(design)`` (e.g.
    ``ClosedLoopModel(design).model``, whose q it then shares), or None to
    build it.  Owns the geometry model and the data objects, reused by every
    call.  ``margin`` (m): a pair counts as colliding when its distance is
    below it.  ``exclude``: names of shapes left out of every check (e.g.
    ``("marker_bracket", "marker_plate")`` for a robot without its marker);
    an unknown name raises :class:`InvalidInput`.  ``check(q)`` is one
    forward kinematics and one distance per pair, all in C++
    (``pin.computeDistances``); ``pairs`` names the checked pairs in the
    order of :meth:`distances`."""

    def __init__(self, design: Design, model: pin.Model | None = None, margin: float = 0.0, exclude=()):
        self.design = design
        self.model = _tree_model(design) if model is None else model
        self.data = self.model.createData()
        self.geometry_model = robot_geometry_model(design, self.model)
        self._remove_shapes(exclude)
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

    def _remove_shapes(self, names) -> None:
        """Drop every collision pair that involves one of the shapes ``names``."""
        names = (names,) if isinstance(names, str) else tuple(names)
        gm = self.geometry_model
        known = {o.name for o in gm.geometryObjects}
        unknown = sorted(set(names) - known)
        if unknown:
            raise InvalidInput(f"exclude names no shape of the robot: {unknown}; its shapes are {sorted(known)}")
        objs = list(gm.geometryObjects)
        drop = [(p.first, p.second) for p in gm.collisionPairs      # indices first: removing shifts the vector
                if objs[p.first].name in names or objs[p.second].name in names]
        for a, b in drop:
            gm.removeCollisionPair(pin.CollisionPair(a, b))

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
        (through :class:`urs6_pin.dynamics.closed_loop.ClosedLoopModel`)."""
        if self._closed_loop is None:
            from urs6_pin.dynamics.closed_loop import ClosedLoopModel  # built on first use only
            self._closed_loop = ClosedLoopModel(self.design)
        return np.asarray(self._closed_loop.q_from_pose(as_pose(pose)), dtype=float)

    def check_pose(self, pose) -> CollisionReport:
        """:meth:`check` at the closed-loop configuration of platform ``pose``
        (base frame, working mode); raises :class:`UnreachablePose` outside
        the workspace."""
        return self.check(self.q_from_pose(pose))
