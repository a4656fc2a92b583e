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
``yokeN_motor_pin`` ``legN_yoke``   cylinder  the U-joint cross at A_i: its pin along u_i (the motor
                                              axis), centred on A_i
``yokeN_spin_pin`` ``legN_yoke``    cylinder  the cross's pin along A_i B_i (the spin axis), centred on A_i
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

The U-joint cross (the yoke, the link between the motor and the spin joints,
which carries the design's ``links.yoke`` mass): two crossed pins of radius
:data:`YOKE_PIN_RADIUS` x ``proximal_radius`` and length :data:`YOKE_PIN_LENGTH`
x ``proximal_radius`` (2.5 mm and 20 mm with the shipped 5 mm tube: about the
4 g of steel the design counts), one along each axis of the U joint, both
centred on A_i.  The motor is modelled centred on A_i too, so with the shipped
sizes the cross lies inside its motor's cylinder at every motor angle
(:func:`yoke_inside_motor`): hidden in the viewer, and whatever touches it
touches the motor as well.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np
import pinocchio as pin

from urs6_pin.conventions import N_LEGS
from urs6_pin.description.leg_frames import leg_joint_geometry, leg_names
from urs6_pin.model.design import Design

__all__ = ["Part", "robot_parts", "yoke_part_names", "yoke_inside_motor", "YOKE_PIN_RADIUS", "YOKE_PIN_LENGTH",
           "MATERIALS", "BRACKET_WIDTH", "BRACKET_THICKNESS", "lowest_motor_point",
           "platform_top", "frame_with_z", "segment_placement"]

BRACKET_WIDTH = 0.02          # m
BRACKET_THICKNESS = 0.004     # m
BRACKET_OVERLAP = 0.006       # m, the bracket's length over the platform, inside its rim
YOKE_PIN_RADIUS = 0.5         # x proximal_radius: the U-joint cross's pins
YOKE_PIN_LENGTH = 4.0         # x proximal_radius: each pin's full length (two tube diameters)

#: material name -> RGBA (0..1) of the parts
MATERIALS = {
    "base": (0.30, 0.30, 0.35, 1.0),
    "motor": (0.12, 0.12, 0.14, 1.0),
    "yoke": (0.55, 0.56, 0.60, 1.0),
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


def yoke_part_names(i: int) -> tuple[str, str]:
    """Names of the two pins of leg i's U-joint cross (0-based): along u_i, along A_i B_i."""
    return f"yoke{i + 1}_motor_pin", f"yoke{i + 1}_spin_pin"


def _yoke_pins(design: Design, spin_axis: np.ndarray) -> list[tuple[float, float, np.ndarray]]:
    """(radius, length, axis in the yoke frame) of the cross's two pins."""
    r = design.shapes.proximal_radius
    return [(YOKE_PIN_RADIUS * r, YOKE_PIN_LENGTH * r, np.array([0.0, 0.0, 1.0])),
            (YOKE_PIN_RADIUS * r, YOKE_PIN_LENGTH * r, np.asarray(spin_axis, dtype=float))]


def yoke_inside_motor(design: Design, i: int) -> bool:
    """Whether leg i's U-joint cross (both pins, at every motor angle: they
    turn about u_i) lies inside its motor's cylinder, both centred on A_i."""
    s = design.shapes
    for radius, length, axis in _yoke_pins(design, leg_joint_geometry(design, i).spin_axis):
        along = abs(axis[2])                              # the pin's axis against u_i (z of the yoke frame)
        across = float(np.hypot(axis[0], axis[1]))
        # bounds on the pin's reach from A_i along u_i and from the motor axis (its end discs, of radius r)
        reach_axial = 0.5 * length * along + radius * across
        reach_radial = 0.5 * length * across + radius
        if reach_axial > 0.5 * s.motor_length or reach_radial > s.motor_radius:
            return False
    return True


def robot_parts(design: Design) -> list[Part]:
    """Every part of the robot, in a fixed order: per leg the proximal and
    distal links, then the motors, the U-joint crosses (two pins each), the
    base plate, the platform, the tool and the marker bracket and plate."""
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
    for i, g in enumerate(geo):                    # the yoke frame: the motor joint's, at A_i
        for name, (radius, length, axis) in zip(yoke_part_names(i), _yoke_pins(design, g.spin_axis)):
            parts.append(Part(name, leg_names(i)["yoke"], "cylinder", (radius, length),
                              segment_placement(-0.5 * length * axis, 0.5 * length * axis), "yoke"))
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
