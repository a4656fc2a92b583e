"""The robot's parts as simple shapes: the one description behind the URDF's
``<visual>`` and ``<collision>`` elements, the MJCF twin's geoms and (through
the URDF) the collision checker's coal shapes.

Units m; each part hangs on a URDF link and is placed in that link's frame
(= the frame of the joint that carries it in Pinocchio's tree, see
:mod:`urs6_pin.description.urdf`).  Sizes from ``design.shapes`` and ``design.marker``:

================  ================  ========  ===================================================
part              link              kind      where
================  ================  ========  ===================================================
``legN_proximal`` ``legN_proximal`` capsule   A_i -> B_i, radius ``proximal_radius``
``legN_distal``   ``legN_distal``   capsule   B_i -> C_i (the distal tip), radius ``distal_radius``
``motorN``        ``base``          cylinder  axis u_i centred on A_i (``motor_radius``, ``motor_length``)
``base_plate``    ``base``          cylinder  axis z, its top face at the lowest point of the motors
``platform``      ``platform``      cylinder  axis z_P, its bottom face on the ball-joint plane
``tool``          ``platform``      cylinder  from P to P + ``tool_length`` z_P: the peg
``marker_bracket`` ``platform``     box       on the platform's top face, from 6 mm inside its rim
                                              to under the marker plate
``marker_plate``  ``platform``      box       the ArUco plate behind the marker face
                                              (:class:`urs6_pin.model.design.MarkerPlate`)
================  ================  ========  ===================================================

A capsule ("a cylinder with sphere ends") is not a URDF primitive: the URDF
draws it as a cylinder and two spheres (visual) and gives its cylinder as the
collision, marked a capsule by Pinocchio's ``<collision_checking><capsule
name=.../>`` extension (the HPP convention), so that Pinocchio builds a
``coal.Capsule``; a tool that ignores the extension sees the cylinder (the
capsule without its end caps, which lie inside the joints).  MJCF has
capsules.

The marker bracket: :data:`BRACKET_WIDTH` x :data:`BRACKET_THICKNESS`, lying
on the platform's top face along the direction of the plate's centre.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np
import pinocchio as pin

from urs6_pin.conventions import N_LEGS
from urs6_pin.description.leg_frames import leg_joint_geometry, leg_names
from urs6_pin.model.design import Design

__all__ = ["Part", "robot_parts", "MATERIALS", "BRACKET_WIDTH", "BRACKET_THICKNESS", "lowest_motor_point",
           "platform_top", "frame_with_z", "segment_placement"]

BRACKET_WIDTH = 0.02          # m
BRACKET_THICKNESS = 0.004     # m
BRACKET_OVERLAP = 0.006       # m, the bracket's length over the platform, inside its rim

#: material name -> RGBA (0..1) of the parts
MATERIALS = {
    "base": (0.30, 0.30, 0.35, 1.0),
    "motor": (0.12, 0.12, 0.14, 1.0),
    "proximal": (0.72, 0.74, 0.78, 1.0),
    "distal": (0.22, 0.22, 0.24, 1.0),
    "platform": (0.20, 0.42, 0.78, 1.0),
    "tool": (0.92, 0.55, 0.10, 1.0),
    "bracket": (0.72, 0.74, 0.78, 1.0),
    "marker": (1.0, 1.0, 1.0, 1.0),
}


class Part(NamedTuple):
    """One part as a simple shape.

    ``name`` unique; ``link`` the URDF link that carries it; ``kind`` one of
    ``capsule``, ``cylinder``, ``box``; ``size``: (radius, length) of a
    capsule's segment or a cylinder, (x, y, z) full sides of a box, m;
    ``placement``: the shape's frame in the link frame (centred on the
    shape, a capsule's or cylinder's axis along its z); ``material`` a key
    of :data:`MATERIALS`."""
    name: str
    link: str
    kind: str
    size: tuple
    placement: pin.SE3
    material: str


def frame_with_z(z) -> np.ndarray:
    """A rotation (3, 3) whose third column is the unit vector along ``z``."""
    z = np.asarray(z, dtype=float) / np.linalg.norm(z)
    t = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(t, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def segment_placement(p0, p1) -> pin.SE3:
    """Placement of a z-axis shape centred between ``p0`` and ``p1`` (3,) with z along p1 - p0."""
    p0, p1 = np.asarray(p0, dtype=float), np.asarray(p1, dtype=float)
    return pin.SE3(frame_with_z(p1 - p0), 0.5 * (p0 + p1))


def lowest_motor_point(design: Design) -> float:
    """z (m, base frame) of the lowest point of the six motor cylinders: the base plate's top face."""
    s = design.shapes
    uz = np.abs(design.u[:, 2])
    low = design.a[:, 2] - 0.5 * s.motor_length * uz - s.motor_radius * np.sqrt(np.maximum(0.0, 1.0 - uz ** 2))
    return float(low.min())


def platform_top(design: Design) -> float:
    """z (m, platform frame) of the platform disc's top face."""
    return float(design.c_platform[:, 2].max()) + design.shapes.platform_thickness


def _marker_parts(design: Design) -> list[Part]:
    mk, s = design.marker, design.shapes
    # the plate: centred on the marker, behind its face (along -z_M)
    plate = mk.pose * pin.SE3(np.eye(3), np.array([0.0, 0.0, -0.5 * mk.plate_thickness]))
    # the bracket: on the top face, from inside the rim along the plate centre's azimuth to under it
    c = plate.translation
    r_end = float(np.hypot(c[0], c[1]))
    e = np.array([c[0] / r_end, c[1] / r_end, 0.0]) if r_end > 1e-9 else np.array([-1.0, 0.0, 0.0])
    r0 = s.platform_radius - BRACKET_OVERLAP
    # reach the far side of the plate's footprint on the bracket's axis
    half = 0.5 * np.array([mk.plate_size, mk.plate_size, mk.plate_thickness])
    reach = float(np.abs(plate.rotation.T @ e) @ half)
    r1 = max(r_end + reach, r0 + BRACKET_WIDTH)
    z0 = platform_top(design)
    R = np.column_stack([e, np.cross([0.0, 0.0, 1.0], e), [0.0, 0.0, 1.0]])
    bracket = pin.SE3(R, np.array([*(0.5 * (r0 + r1) * e[:2]), z0 + 0.5 * BRACKET_THICKNESS]))
    return [Part("marker_bracket", "platform", "box", (r1 - r0, BRACKET_WIDTH, BRACKET_THICKNESS), bracket,
                 "bracket"),
            Part("marker_plate", "platform", "box", (mk.plate_size, mk.plate_size, mk.plate_thickness), plate,
                 "marker")]


def robot_parts(design: Design) -> list[Part]:
    """Every part of the robot, in a fixed order: per leg the proximal and
    distal links, then the motors, the base plate, the platform, the tool
    and the marker bracket and plate."""
    s = design.shapes
    parts = []
    geo = [leg_joint_geometry(design, i) for i in range(N_LEGS)]
    for i, g in enumerate(geo):                    # spin frame at A_i, elbow frame at B_i
        n = leg_names(i)
        parts.append(Part(n["proximal"], n["proximal"], "capsule",
                          (s.proximal_radius, float(np.linalg.norm(g.crank))),
                          segment_placement(np.zeros(3), g.crank), "proximal"))
        parts.append(Part(n["distal"], n["distal"], "capsule", (s.distal_radius, float(np.linalg.norm(g.distal))),
                          segment_placement(np.zeros(3), g.distal), "distal"))
    for i, g in enumerate(geo):                    # the motor joint frame: z along u_i
        parts.append(Part(f"motor{i + 1}", "base", "cylinder", (s.motor_radius, s.motor_length),
                          pin.SE3(g.motor_frame, design.a[i].copy()), "motor"))
    z_top = lowest_motor_point(design)
    parts.append(Part("base_plate", "base", "cylinder", (s.base_plate_radius, s.base_plate_thickness),
                      pin.SE3(np.eye(3), np.array([0.0, 0.0, z_top - 0.5 * s.base_plate_thickness])), "base"))
    z_ball = float(design.c_platform[:, 2].max())
    parts.append(Part("platform", "platform", "cylinder", (s.platform_radius, s.platform_thickness),
                      pin.SE3(np.eye(3), np.array([0.0, 0.0, z_ball + 0.5 * s.platform_thickness])), "platform"))
    parts.append(Part("tool", "platform", "cylinder", (s.tool_radius, s.tool_length),
                      pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.5 * s.tool_length])), "tool"))
    parts.extend(_marker_parts(design))
    return parts
