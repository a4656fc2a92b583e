"""URDF and loop-closure file generated from a :class:`~urs6_pin.model.design.Design`.

The URDF is the robot opened into a tree: the platform hangs from the base on a
``floating`` joint whose origin is the home pose, and each leg ``legN`` (N =
1..6) is a chain of three ``revolute`` joints::

    base --legN_motor (axis u_i, at A_i)--> legN_yoke
         --legN_spin (axis A_i B_i)-------> legN_proximal
         --legN_elbow (at B_i, axis normal to the home leg plane)--> legN_distal
         --legN_tip_fixed-----------------> legN_tip   (distal tip, |B_i tip| = h_i)
    platform --legN_ball_fixed------------> legN_ball  (C_i on the platform)

All joint angles are zero at the home pose, where every ``legN_tip`` frame
coincides with its ``legN_ball`` frame, and the free joint's configuration is
the platform pose relative to home: the zero configuration (Pinocchio's
``neutral``) is the assembled home pose, every ball joint closed.  (Build or
read the platform part of a configuration with
:meth:`urs6_pin.dynamics.closed_loop.ClosedLoopModel.platform_q_from_pose` /
``platform_pose``.)

Every link carries the ``<visual>`` and ``<collision>`` elements of its parts
(:mod:`urs6_pin.description.parts`, from the design's ``collision_shapes`` and ``marker``),
with their materials: capsules as a cylinder and two spheres (visual) and as
their cylinder marked a capsule for Pinocchio (collision, ``<collision_checking>``).
Element names are the part names (``legN_proximal``, ``motorN``, ...); a
capsule's visual shapes are ``<name>_cylinder`` and its end spheres
``<name>_end0`` (at the segment's start) and ``<name>_end1`` (the capsule
marker names the collision element only).

The six spherical joints are the 3D
point closures between those frame pairs, written to ``urs6_closures.yaml`` in
the "extended URDF" convention of Pinocchio's parallel-robot tooling (Gepetto's
``example-parallel-robots``): ``closed_loop`` (frame pairs), ``type`` ('3d') and
``name_mot`` (actuated joints).

Numbers are written by the rule of :mod:`urs6_pin.description.formatting`
(0 below 1e-12, else rounded to 12 significant digits of each group's
largest, at most 1e-12 m, rad), so the files are the same bytes on every
machine; the closures file holds names only.  ``urdf_string(design,
exact=True)`` is the text with every double as it is, for the models built in
memory (:mod:`urs6_pin.dynamics.closed_loop`, :mod:`urs6_pin.collision`).
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pinocchio as pin
import yaml

from urs6_pin.conventions import N_LEGS
from urs6_pin.description.formatting import EXACT_FORMAT, FILE_FORMAT, NumberFormat
from urs6_pin.description.leg_frames import leg_joint_geometry, leg_names
from urs6_pin.description.parts import MATERIALS, Part, robot_parts
from urs6_pin.exceptions import InvalidInput
from urs6_pin.model.design import Design, LinkInertia

__all__ = ["urdf_string", "closures_dict", "closures_string", "write_robot_description", "urdf_geometry_model",
           "elbow_joint_limits", "slender_inertia", "visual_elements", "URDF_NAME", "CLOSURES_NAME"]

URDF_NAME = "urs6.urdf"
CLOSURES_NAME = "urs6_closures.yaml"
MAX_JOINT_VELOCITY = 20.0   # rad/s, a URDF attribute only: the robot is slow by design


def slender_inertia(link: LinkInertia, n: np.ndarray) -> np.ndarray:
    """Inertia tensor (3, 3) about the centre of mass of a slender link along
    the unit vector ``n``, kg m^2."""
    return link.transverse * (np.eye(3) - np.outer(n, n)) + link.axial * np.outer(n, n)


def _inertial(f: NumberFormat, mass: float, com: np.ndarray, I: np.ndarray) -> str:
    xx, xy, xz, yy, yz, zz = f.group([I[0, 0], I[0, 1], I[0, 2], I[1, 1], I[1, 2], I[2, 2]])    # one tensor
    return (f'    <inertial>\n      <origin xyz="{f.numbers(com)}" rpy="0 0 0"/>\n      <mass value="{f.number(mass)}"/>\n'
            f'      <inertia ixx="{xx}" ixy="{xy}" ixz="{xz}" iyy="{yy}" iyz="{yz}" izz="{zz}"/>\n    </inertial>\n')


def elbow_joint_limits(design: Design, i: int) -> tuple[float, float]:
    """Limits (rad) of the elbow joint of leg i from the interior-angle range.

    The elbow axis is normal to the plane of A_i B_i C_i at home, so a rotation
    beta increases the exterior angle: interior = pi - (phi0 + beta)."""
    c_home = design.home.act(design.c_platform[i])
    r = design.b0[i] - design.a[i]
    d = c_home - design.b0[i]
    phi0 = math.acos(np.clip(r @ d / (np.linalg.norm(r) * np.linalg.norm(d)), -1, 1))
    lo, hi = design.limits.elbow
    return math.pi - hi - phi0, math.pi - lo - phi0


def _origin(f: NumberFormat, M) -> str:
    return f'<origin xyz="{f.numbers(M.translation)}" rpy="{f.rpy(M.rotation)}"/>'


def _geometry(f: NumberFormat, kind: str, size) -> str:
    if kind in ("cylinder", "capsule"):
        return f'<cylinder radius="{f.number(size[0])}" length="{f.number(size[1])}"/>'
    if kind == "box":
        return f'<box size="{f.numbers(size)}"/>'
    if kind == "sphere":
        return f'<sphere radius="{f.number(size[0])}"/>'
    raise ValueError(f"unknown shape kind {kind!r}")          # pragma: no cover


def _material(f: NumberFormat, name: str) -> str:
    return f'<material name="{name}"><color rgba="{f.numbers(MATERIALS[name])}"/></material>'


def visual_elements(part: Part) -> list[tuple[str, str, tuple, object]]:
    """The URDF visual shapes of a part: ``(name, kind, size, placement in
    the link frame)``; a capsule is its cylinder and two end spheres."""
    if part.kind != "capsule":
        return [(part.name, part.kind, part.size, part.placement)]
    r, length = part.size
    ends = [(f"{part.name}_end{k}", "sphere", (r,),
             part.placement * pin.SE3(np.eye(3), np.array([0.0, 0.0, (k - 0.5) * length]))) for k in (0, 1)]
    return [(f"{part.name}_cylinder", "cylinder", part.size, part.placement)] + ends


def _link_shapes(f: NumberFormat, parts: list[Part]) -> str:
    out = []
    for p in parts:
        for name, kind, size, M in visual_elements(p):
            out.append(f'    <visual name="{name}">\n      {_origin(f, M)}\n'
                       f'      <geometry>{_geometry(f, kind, size)}</geometry>\n'
                       f'      {_material(f, p.material)}\n    </visual>\n')
    for p in parts:
        out.append(f'    <collision name="{p.name}">\n      {_origin(f, p.placement)}\n'
                   f'      <geometry>{_geometry(f, p.kind, p.size)}</geometry>\n    </collision>\n')
    caps = [p.name for p in parts if p.kind == "capsule"]
    if caps:
        out.append("    <collision_checking>" + "".join(f'<capsule name="{c}"/>' for c in caps)
                   + "</collision_checking>\n")
    return "".join(out)


def urdf_string(design: Design, *, exact: bool = False) -> str:
    """The URDF text of a design: the file ``urs6 urdf`` writes, the same
    bytes on every machine (numbers by the rule of
    :mod:`urs6_pin.description.formatting`: 12 significant digits, 0 below
    1e-12).  ``exact``: every number as the double it is (``repr``) instead,
    for a model built in memory (:class:`~urs6_pin.dynamics.closed_loop.ClosedLoopModel`),
    which then matches the design to the last bit rather than to 1e-12."""
    f = EXACT_FORMAT if exact else FILE_FORMAT
    n, ns = f.number, f.numbers
    out = [f'<?xml version="1.0"?>\n<!-- Generated from {Path(design.source).name} by urs6_pin.description.urdf; '
           f'do not edit: run `urs6 urdf` -->\n<robot name="urs6">\n']
    by_link: dict[str, list[Part]] = {}
    for p in robot_parts(design):
        by_link.setdefault(p.link, []).append(p)
    out.append('  <link name="base">\n' + _link_shapes(f, by_link.pop("base", [])) + '  </link>\n')
    out.append('  <joint name="platform_free" type="floating">\n    <parent link="base"/>\n'
               f'    <child link="platform"/>\n    {_origin(f, design.home)}\n  </joint>\n')
    out.append('  <link name="platform">\n' + _inertial(f, design.platform_mass, design.platform_com,
                                                       design.platform_inertia)
               + _link_shapes(f, by_link.pop("platform", [])) + '  </link>\n')
    effort = design.motor.peak_torque
    vmax = n(MAX_JOINT_VELOCITY)
    for i in range(N_LEGS):
        nm = leg_names(i)
        a = design.a[i]
        F, r_loc, nr, d_loc, nd, e = leg_joint_geometry(design, i)
        lo, hi = design.limits.theta[i]
        slo, shi = design.limits.spin
        elo, ehi = elbow_joint_limits(design, i)
        out.append(f'  <!-- leg {i + 1} -->\n')
        out.append(f'  <joint name="{nm["motor"]}" type="revolute">\n    <parent link="base"/>\n'
                   f'    <child link="{nm["yoke"]}"/>\n    <origin xyz="{ns(a)}" rpy="{f.rpy(F)}"/>\n'
                   f'    <axis xyz="0 0 1"/>\n    <limit lower="{n(lo)}" upper="{n(hi)}" '
                   f'effort="{n(effort)}" velocity="{vmax}"/>\n  </joint>\n')
        Iy = design.yoke.transverse * np.eye(3)
        out.append(f'  <link name="{nm["yoke"]}">\n' + _inertial(f, design.yoke.mass, np.zeros(3), Iy)
                   + _link_shapes(f, by_link.pop(nm["yoke"], [])) + '  </link>\n')
        out.append(f'  <joint name="{nm["spin"]}" type="revolute">\n    <parent link="{nm["yoke"]}"/>\n'
                   f'    <child link="{nm["proximal"]}"/>\n    <origin xyz="0 0 0" rpy="0 0 0"/>\n'
                   f'    <axis xyz="{ns(nr)}"/>\n    <limit lower="{n(slo)}" upper="{n(shi)}" '
                   f'effort="0" velocity="{vmax}"/>\n  </joint>\n')
        pr = design.proximal
        out.append(f'  <link name="{nm["proximal"]}">\n'
                   + _inertial(f, pr.mass, pr.com_fraction * r_loc, slender_inertia(pr, nr))
                   + _link_shapes(f, by_link.pop(nm["proximal"], [])) + '  </link>\n')
        out.append(f'  <joint name="{nm["elbow"]}" type="revolute">\n    <parent link="{nm["proximal"]}"/>\n'
                   f'    <child link="{nm["distal"]}"/>\n    <origin xyz="{ns(r_loc)}" rpy="0 0 0"/>\n'
                   f'    <axis xyz="{ns(e)}"/>\n    <limit lower="{n(elo)}" upper="{n(ehi)}" '
                   f'effort="0" velocity="{vmax}"/>\n  </joint>\n')
        di = design.distal
        out.append(f'  <link name="{nm["distal"]}">\n'
                   + _inertial(f, di.mass, di.com_fraction * d_loc, slender_inertia(di, nd))
                   + _link_shapes(f, by_link.pop(nm["distal"], [])) + '  </link>\n')
        out.append(f'  <joint name="{nm["tip"]}_fixed" type="fixed">\n    <parent link="{nm["distal"]}"/>\n'
                   f'    <child link="{nm["tip"]}"/>\n    <origin xyz="{ns(d_loc)}" rpy="0 0 0"/>\n  </joint>\n'
                   f'  <link name="{nm["tip"]}"/>\n')
        out.append(f'  <joint name="{nm["ball"]}_fixed" type="fixed">\n    <parent link="platform"/>\n'
                   f'    <child link="{nm["ball"]}"/>\n    <origin xyz="{ns(design.c_platform[i])}" rpy="0 0 0"/>\n'
                   f'  </joint>\n  <link name="{nm["ball"]}"/>\n')
    if by_link:                                                          # pragma: no cover
        raise ValueError(f"parts on links the URDF does not have: {sorted(by_link)}")
    out.append('</robot>\n')
    return "".join(out)


def urdf_geometry_model(design: Design, model: pin.Model, visual: bool = False) -> pin.GeometryModel:
    """The URDF's ``<collision>`` (or, with ``visual``, ``<visual>``) elements
    as Pinocchio builds them (``pin.buildGeomFromUrdfString`` on
    :func:`urdf_string`, ``exact``), each object named after its element
    (Pinocchio names them ``<link>_<k>``), in the order of :func:`robot_parts`.  ``model``: the tree model of that
    URDF (its links' frames carry the shapes).  Placements in the frames of
    the parent joints, m.  Raises :class:`~urs6_pin.exceptions.InvalidInput`
    if the model lacks the URDF's links."""
    parts = robot_parts(design)
    missing = sorted({p.link for p in parts if not model.existFrame(p.link)})
    if missing:
        raise InvalidInput(f"model has no frame {missing[0]!r}: pass the tree model of urs6_pin.description.urdf")
    names: dict[str, list[str]] = {}
    order = []
    for p in parts:
        ns = [e[0] for e in visual_elements(p)] if visual else [p.name]
        names.setdefault(p.link, []).extend(ns)
        order.extend(ns)
    kind = pin.GeometryType.VISUAL if visual else pin.GeometryType.COLLISION
    gm = pin.buildGeomFromUrdfString(model, urdf_string(design, exact=True), kind)
    expected = {f"{link}_{k}": n for link, ns in names.items() for k, n in enumerate(ns)}
    for k in range(gm.ngeoms):
        obj = gm.geometryObjects[k]
        if obj.name not in expected:                                       # pragma: no cover
            raise InvalidInput(f"unexpected geometry {obj.name!r} in the URDF")
        obj.name = expected.pop(obj.name)
    if expected:                                                           # pragma: no cover
        raise InvalidInput(f"Pinocchio did not build {sorted(expected.values())}")
    out = pin.GeometryModel()                      # in the order of robot_parts (Pinocchio's is the tree's)
    for name in order:
        out.addGeometryObject(gm.geometryObjects[gm.getGeometryId(name)])
    return out


def closures_dict(design: Design) -> dict:
    """Loop closures in the extended-URDF YAML convention."""
    names = [leg_names(i) for i in range(N_LEGS)]
    return {"closed_loop": [[n["tip"], n["ball"]] for n in names],
            "type": ["3d"] * N_LEGS,
            "name_mot": [n["motor"] for n in names]}


def closures_string(design: Design) -> str:
    """The text of ``urs6_closures.yaml``: :func:`closures_dict` (names only, no numbers) under a header."""
    head = ("# Loop closures of urs6.urdf (the six spherical joints at C_i), generated by urs6_pin.description.urdf.\n"
            "# closed_loop: frame pairs that coincide; type: 3d = point contact (ball joint);\n"
            "# name_mot: actuated joints.\n")
    return head + yaml.safe_dump(closures_dict(design), default_flow_style=None, sort_keys=False)


def write_robot_description(design: Design, folder) -> tuple[Path, Path]:
    """Write ``urs6.urdf`` and ``urs6_closures.yaml`` into ``folder``."""
    folder = Path(folder)
    u = folder / URDF_NAME
    c = folder / CLOSURES_NAME
    u.write_text(urdf_string(design))
    c.write_text(closures_string(design))
    return u, c
