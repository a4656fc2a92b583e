"""The generated URDF and loop-closure file, and the number rule they are written by."""
import dataclasses
import math
import re
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin
import pytest
import yaml
from description_compare import xml_differences, yaml_differences

from urs6_pin.description.formatting import format_number, format_numbers, quaternion_wxyz, rpy
from urs6_pin.description.mjcf import mjcf_string
from urs6_pin.description.urdf import closures_string, leg_names, urdf_string
from urs6_pin.exceptions import InvalidInput
from urs6_pin.model.design import ROBOT_DESCRIPTION, default_design_path, design_from_dict

URDF = ROBOT_DESCRIPTION / "urs6.urdf"
CLOSURES = ROBOT_DESCRIPTION / "urs6_closures.yaml"
RESOLUTION = 1e-12          # the files' numbers: 12 significant digits, at most 1e-12 (m, rad)


# ------------------------------------------------------------- the checked-in files
def test_checked_in_files_equal_the_generator_output(design):
    """As data: same elements, names and words, numbers to 1e-11 + 1e-9 |x|
    (tests/description_compare.py), so that a last-bit difference between
    machines never fails it.  Run `urs6 urdf` to regenerate robot_description/."""
    assert xml_differences(URDF.read_text(), urdf_string(design)) == [], "run `urs6 urdf`"
    assert yaml_differences(CLOSURES.read_text(), closures_string(design)) == [], "run `urs6 urdf`"


def _bump_first(text: str, attribute: str, delta: float) -> str:
    """``text`` with the first number of the first ``attribute="..."`` changed by ``delta``."""
    m = re.search(rf'{attribute}="([^\s"]+)', text)
    return text[:m.start(1)] + repr(float(m.group(1)) + delta) + text[m.end(1):]


def _moved(word: str) -> str:
    """A number word times 1 + 1e-12 (a word that is not a number as it is)."""
    try:
        return repr(float(word) * (1 + 1e-12))
    except ValueError:
        return word


def test_the_file_comparison_reports_a_changed_number_name_or_element():
    """The comparison of the golden test can fail: one number changed by
    1e-6 (an origin, m) or by 1e-4 relative (a moment of inertia), one joint
    renamed, one element or attribute removed, each is reported where it is;
    every number moved by 1e-12 relative (a last-bit difference, magnified)
    is not."""
    text = URDF.read_text()
    assert xml_differences(text, text) == []
    moved = re.sub(r'="([^"]*)"', lambda m: '="' + " ".join(_moved(w) for w in m.group(1).split()) + '"', text)
    assert moved != text and xml_differences(text, moved) == []
    diff = xml_differences(text, _bump_first(text, "xyz", 1e-6))
    assert len(diff) == 1 and "@xyz" in diff[0], diff
    ixx = float(re.search(r'ixx="(\S+)"', text).group(1))
    assert xml_differences(text, _bump_first(text, "ixx", 1e-4 * ixx)), "a 1e-4 relative change of an inertia"
    diff = xml_differences(text, text.replace('name="leg3_elbow"', 'name="leg3_knee"'))
    assert diff and "leg3_elbow" in diff[0] and "@name" in diff[0], diff
    start = text.index("<collision ")
    removed = text[:start] + text[text.index("</collision>", start) + len("</collision>"):]
    assert xml_differences(text, removed)
    assert xml_differences(text, text.replace(' effort="0"', "", 1))
    assert xml_differences(text, text.replace("do not edit", "edit", 1)), "the header comment is compared"
    cl = CLOSURES.read_text()
    assert yaml_differences(cl, cl) == []
    assert yaml_differences(cl, cl.replace("leg2_tip", "leg2_toe"))
    assert yaml_differences(cl, cl.replace("3d", "6d", 1))


# ------------------------------------------------------------- machine independence
def _scaled(x, factor):
    """The design file's data with every float multiplied by ``factor(x)``."""
    if isinstance(x, float):
        return x * factor()
    if isinstance(x, list):
        return [_scaled(v, factor) for v in x]
    if isinstance(x, dict):
        return {k: _scaled(v, factor) for k, v in x.items()}
    return x


@pytest.mark.parametrize("how", ["all +4e-16", "all -4e-16", "each +-4 ulps"])
def test_the_generated_text_does_not_depend_on_the_last_bits(how):
    """Every float of the design perturbed by a few ulps (all by the same
    relative 4e-16, or each by a random -4..4 ulps, as another machine's
    arithmetic would): the URDF, closures and MJCF texts are the same bytes."""
    path = default_design_path()
    data = yaml.safe_load(path.read_text())
    rng = np.random.default_rng(17)
    factor = {"all +4e-16": lambda: 1 + 4e-16, "all -4e-16": lambda: 1 - 4e-16,
              "each +-4 ulps": lambda: 1 + int(rng.integers(-4, 5)) * 2.0 ** -52}[how]
    base, moved = design_from_dict(data, source=str(path)), design_from_dict(_scaled(data, factor), source=str(path))
    assert not np.array_equal(base.b0, moved.b0)                       # the perturbation reached the design
    assert urdf_string(moved) == urdf_string(base)
    assert closures_string(moved) == closures_string(base)
    assert mjcf_string(moved) == mjcf_string(base)


_NUMBER = re.compile(r"^-?(\d+)(?:\.(\d+))?(?:e(-?\d+))?$")


def test_every_number_of_the_files_is_written_by_the_rule():
    """In the checked-in URDF and MJCF: no ``-0``, nothing between 0 and
    1e-12 in magnitude (except the solver tolerance, a setting), at most 13
    significant digits (12 of a group's largest, 13 for angles above 1 rad
    at 1e-12), no trailing zero."""
    for path in (URDF, ROBOT_DESCRIPTION / "urs6.xml"):
        words = [w for e in ET.fromstring(path.read_text()).iter() for v in e.attrib.values() for w in v.split()]
        numbers = [w for w in words if _NUMBER.match(w)]
        assert len(numbers) > 500
        for w in numbers:
            whole, frac, _ = _NUMBER.match(w).groups()
            digits = (whole + (frac or "")).lstrip("0")
            assert w not in ("-0", "0.0", "-0.0") and len(digits) <= 13, (path.name, w)
            assert not (frac or "").endswith("0"), (path.name, w)
            assert float(w) == 0 or abs(float(w)) >= RESOLUTION, (path.name, w)


# ------------------------------------------------------------- the number rule
def test_format_number_rounds_snaps_and_refuses_what_no_file_can_hold():
    assert format_number(0.1 + 0.2) == "0.3"
    assert format_number(20.0) == "20"
    assert format_number(1 / 3) == "0.333333333333"
    assert format_number(math.pi) == "3.14159265359"                    # 1e-12 rad: 12 decimals
    assert format_number(1e-5) == "0.00001" and format_number(2.5e-7) == "2.5e-7"
    assert [format_number(x) for x in (0.0, -0.0, 7e-16, -2.8e-17, -9.9e-13)] == ["0"] * 5
    assert format_number(1e-12) == "1e-12" and format_number(1e-14, zero_below=0.0) == "1e-14"
    assert format_numbers([1.0, -2.8e-17, 7.1e-16]) == format_numbers([1.0, 0.0, 7.08e-16]) == "1 0 0"
    # a vector's small component keeps the absolute 1e-12 of its largest
    assert format_numbers([0.2, 0.0025955466273750, -0.1]) == "0.2 0.002595546627 -0.1"
    assert format_number(0.1, exact=True) == "0.1" and format_number(0.1 + 0.2, exact=True) == "0.30000000000000004"
    for bad in (math.nan, math.inf):
        with pytest.raises(InvalidInput, match="finite"):
            format_number(bad)


def test_rpy_and_quaternion_reproduce_the_rotation_with_one_text_at_the_branch_cuts(rng):
    """rpy: pinocchio's rpyToMatrix of it is the rotation (2e-15; 2e-12 at
    the pitch +-pi/2 singularity, where yaw is 0); +-pi is written +pi, so
    rotations that differ by noise across a branch cut print the same;
    the quaternion's sign is canonical (a half-turn, w = 0, included)."""
    for _ in range(300):
        R = pin.exp3(rng.normal(size=3))
        assert np.abs(pin.rpy.rpyToMatrix(*rpy(R)) - R).max() < 2e-15
        q = quaternion_wxyz(R)
        assert q[0] >= 0 and np.abs(pin.Quaternion(q[0], *q[1:]).toRotationMatrix() - R).max() < 2e-15
    for pitch in (np.pi / 2, -np.pi / 2):
        for noise in (1e-16, -1e-16, 0.0):
            R = pin.rpy.rpyToMatrix(0.3, pitch + noise, -1.1)
            r = rpy(R)
            assert r[2] == 0 and np.abs(pin.rpy.rpyToMatrix(*r) - R).max() < 2e-12
            assert format_numbers(r) == format_numbers(rpy(pin.rpy.rpyToMatrix(0.3, pitch, -1.1)))
    half = pin.rpy.rpyToMatrix(np.pi, 0.0, 0.0)                           # roll pi: R21 = +-noise
    for e in (1e-17, -1e-17):
        R = half.copy()
        R[2, 1], R[1, 2] = e, -e
        assert format_numbers(rpy(R)) == "3.14159265359 0 0"
        assert format_numbers(quaternion_wxyz(pin.exp3(np.array([0.0, 0.0, np.pi])) + e)) == "0 0 0 1"


def test_pinocchio_loads_the_tree_and_its_zero_is_the_assembled_home(design):
    """q = 0 (Pinocchio's neutral: zero angles, identity free joint) puts the
    platform at home with every ball joint closed (gap 0), as MuJoCo's qpos0."""
    model = pin.buildModelFromUrdf(str(URDF))
    assert (model.nq, model.nv) == (25, 24)
    data = model.createData()
    q = pin.neutral(model)
    pin.framesForwardKinematics(model, data, q)
    platform = data.oMf[model.getFrameId("platform")]
    assert np.abs(platform.homogeneous - design.home.homogeneous).max() < RESOLUTION
    cl = yaml.safe_load(CLOSURES.read_text())
    assert cl["type"] == ["3d"] * 6 and len(cl["closed_loop"]) == 6
    for tip, ball in cl["closed_loop"]:
        d = data.oMf[model.getFrameId(tip)].translation - data.oMf[model.getFrameId(ball)].translation
        assert np.linalg.norm(d) < 1e-12
    for i, name in enumerate(cl["name_mot"]):
        j = model.joints[model.getJointId(name)]
        assert (j.nq, j.nv) == (1, 1)                      # a revolute, not a (cos, sin) continuous joint
        lo, hi = model.lowerPositionLimit[j.idx_q], model.upperPositionLimit[j.idx_q]
        assert np.allclose([lo, hi], design.limits.theta[i])
        # the motor frame sits at A_i with its axis along u_i
        oMj = data.oMi[model.getJointId(name)]
        assert np.allclose(oMj.translation, design.a[i], atol=1e-12)
        assert np.allclose(oMj.rotation[:, 2], design.u[i], atol=1e-12)
        # the elbow joint sits at B_i(theta = 0)
        assert np.allclose(data.oMi[model.getJointId(leg_names(i)["elbow"])].translation, design.b0[i], atol=1e-12)


def test_motor_angle_moves_b_like_the_analytic_model(design, rng):
    """Turning each motor joint of the URDF by theta moves B_i where the
    kinematics module puts it."""
    from urs6_pin import proximal_points
    model = pin.buildModelFromUrdf(str(URDF))
    data = model.createData()
    q = pin.neutral(model)
    theta = rng.uniform(-1, 1, 6)
    for i in range(6):
        q[model.joints[model.getJointId(leg_names(i)["motor"])].idx_q] = theta[i]
    pin.forwardKinematics(model, data, q)
    b = np.array([data.oMi[model.getJointId(leg_names(i)["elbow"])].translation for i in range(6)])
    assert np.abs(b - proximal_points(design, theta)).max() < 1e-12


def test_an_independent_parser_loads_it():
    yourdfpy = pytest.importorskip("yourdfpy")
    robot = yourdfpy.URDF.load(str(URDF), load_meshes=False, build_scene_graph=True)
    assert len([j for j in robot.robot.joints if j.type == "revolute"]) == 18
    assert len([j for j in robot.robot.joints if j.type == "floating"]) == 1
    assert robot.validate()


# ----------------------------------------------------------------- the parts' shapes
def _pin_shape(obj):
    """(kind, size) of a coal shape as the URDF writes it: radius and full length, box sides."""
    import coal
    g = obj.geometry
    if isinstance(g, coal.Capsule):
        return "capsule", (g.radius, 2 * g.halfLength)
    if isinstance(g, coal.Cylinder):
        return "cylinder", (g.radius, 2 * g.halfLength)
    if isinstance(g, coal.Box):
        return "box", tuple(2 * g.halfSide)
    if isinstance(g, coal.Sphere):
        return "sphere", (g.radius,)
    raise AssertionError(f"unexpected shape {type(g).__name__}")


def _urdfpy_shape(geometry):
    if geometry.cylinder is not None:
        return "cylinder", (geometry.cylinder.radius, geometry.cylinder.length)
    if geometry.box is not None:
        return "box", tuple(geometry.box.size)
    if geometry.sphere is not None:
        return "sphere", (geometry.sphere.radius,)
    raise AssertionError(f"unexpected geometry {geometry}")


def test_yourdfpy_and_pinocchio_read_the_same_shapes_from_the_urdf(design):
    """Every visual and collision element, read by yourdfpy and by Pinocchio
    (pin.buildModelsFromUrdf on the checked-in file): same name, link (joint),
    shape, size, placement and colour; Pinocchio reads the links' collision
    cylinders as the capsules the <collision_checking> extension names; with
    yourdfpy's zero configuration the platform is at home (q = 0 is home for
    other tools too)."""
    yourdfpy = pytest.importorskip("yourdfpy")
    from urs6_pin.description.parts import MATERIALS, robot_parts
    from urs6_pin.description.urdf import urdf_geometry_model
    robot = yourdfpy.URDF.load(str(URDF), load_meshes=False, build_scene_graph=True)
    model, collision, visual = pin.buildModelsFromUrdf(str(URDF))
    parts = {p.name: p for p in robot_parts(design)}
    capsules = {n for n, p in parts.items() if p.kind == "capsule"}
    for kind, gm in (("visual", visual), ("collision", collision)):
        named = urdf_geometry_model(design, model, visual=kind == "visual")       # Pinocchio's, named
        assert named.ngeoms == gm.ngeoms
        seen = 0
        for link in robot.robot.links:
            for el in getattr(link, kind + "s"):
                obj = named.geometryObjects[named.getGeometryId(el.name)]
                assert model.frames[obj.parentFrame].name == link.name
                shape, size = _urdfpy_shape(el.geometry)
                pshape, psize = _pin_shape(obj)
                if kind == "collision" and el.name in capsules:
                    shape = "capsule"              # the extension, which yourdfpy does not read
                # the file's numbers (yourdfpy) against the exact text Pinocchio builds from: 1e-12
                assert (pshape, np.allclose(psize, size, rtol=0, atol=RESOLUTION)) == (shape, True), el.name
                assert np.abs(obj.placement.homogeneous - el.origin).max() < RESOLUTION, el.name
                if kind == "visual":
                    assert np.allclose(obj.meshColor, el.material.color.rgba, atol=0)
                    part = parts[el.name.rsplit("_", 1)[0] if el.name not in parts else el.name]
                    assert tuple(el.material.color.rgba) == MATERIALS[part.material]
                seen += 1
        assert seen == gm.ngeoms
    assert {o.name for o in urdf_geometry_model(design, model).geometryObjects} == set(parts)
    T = robot.get_transform(frame_to="platform", frame_from="base")
    assert np.abs(T - design.home.homogeneous).max() < RESOLUTION


def test_every_link_with_mass_has_a_visual_and_a_collision_element():
    """The 19 massive links (platform; per leg yoke, proximal, distal link)
    each carry a shape to see and one to check."""
    massive = [link for link in ET.fromstring(URDF.read_text()).iter("link")
               if link.find("inertial") is not None and float(link.find("inertial/mass").get("value")) > 0]
    assert len(massive) == 19
    for link in massive:
        assert link.findall("visual") and link.findall("collision"), link.get("name")


def test_the_u_joint_cross_is_two_pins_at_a_along_u_and_the_crank_inside_the_motor(design, rng):
    """Each yoke carries two cylinders (radius proximal_radius / 2, length 4
    proximal_radius) centred on A_i, along u_i and along A_i B_i at home;
    at any motor and spin angles their end discs stay inside the motor's
    cylinder (axis u_i, centred on A_i)."""
    from urs6_pin.description.parts import yoke_inside_motor, yoke_part_names
    from urs6_pin.description.urdf import urdf_geometry_model
    model = pin.buildModelFromUrdf(str(URDF))
    gm = urdf_geometry_model(design, model)
    data, gd = model.createData(), gm.createData()
    s = design.shapes
    for trial in range(6):
        q = pin.neutral(model)
        if trial:
            q[7:] = rng.uniform(-np.pi, np.pi, model.nq - 7)
        pin.forwardKinematics(model, data, q)
        pin.updateGeometryPlacements(model, data, gm, gd)
        for i in range(6):
            crank = (design.b0[i] - design.a[i]) / np.linalg.norm(design.b0[i] - design.a[i])
            for name, axis in zip(yoke_part_names(i), (design.u[i], crank)):
                k = gm.getGeometryId(name)
                cyl, M = gm.geometryObjects[k].geometry, gd.oMg[k]
                assert model.names[gm.geometryObjects[k].parentJoint] == leg_names(i)["motor"]
                assert (cyl.radius, 2 * cyl.halfLength) == pytest.approx((s.proximal_radius / 2, 4 * s.proximal_radius))
                assert np.abs(M.translation - design.a[i]).max() < RESOLUTION
                if trial == 0:
                    assert np.abs(np.cross(M.rotation[:, 2], axis)).max() < RESOLUTION, name
                ang = np.linspace(0, 2 * np.pi, 16, endpoint=False)
                rim = np.stack([cyl.radius * np.cos(ang), cyl.radius * np.sin(ang), np.zeros_like(ang)], 1)
                for end in (-cyl.halfLength, cyl.halfLength):
                    p = (rim + [0, 0, end]) @ M.rotation.T + M.translation - design.a[i]
                    along = p @ design.u[i]
                    radial = np.linalg.norm(p - np.outer(along, design.u[i]), axis=1)
                    assert np.abs(along).max() <= s.motor_length / 2 and radial.max() <= s.motor_radius
    assert all(yoke_inside_motor(design, i) for i in range(6))
    small = design.replace(shapes=dataclasses.replace(s, motor_length=0.015))
    assert not yoke_inside_motor(small, 0)                 # a 20 mm pin along u_i sticks out of a 15 mm motor


def test_capsules_are_drawn_as_a_cylinder_and_two_end_spheres(design):
    """The visual of a capsule part: its cylinder and spheres of its radius at
    both ends of the segment (A_i, B_i for a proximal link), in the link frame."""
    from urs6_pin.description.parts import robot_parts
    from urs6_pin.description.urdf import urdf_geometry_model
    model = pin.buildModelFromUrdf(str(URDF))
    vis = urdf_geometry_model(design, model, visual=True)
    data = model.createData()
    vd = vis.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))
    pin.updateGeometryPlacements(model, data, vis, vd)
    ends = {0: design.a, 1: design.b0}
    for p in robot_parts(design):
        if p.kind != "capsule":
            continue
        for k in (0, 1):
            sph = vis.getGeometryId(f"{p.name}_end{k}")
            assert vis.geometryObjects[sph].geometry.radius == p.size[0]
            if "proximal" in p.name:
                i = int(p.name[3]) - 1
                assert np.abs(vd.oMg[sph].translation - ends[k][i]).max() < RESOLUTION
        cyl = vis.geometryObjects[vis.getGeometryId(f"{p.name}_cylinder")]
        assert _pin_shape(cyl) == ("cylinder", p.size)


def test_the_description_modules_import_one_way():
    """formatting < leg_frames < parts < urdf < mjcf: no module imports one
    above it (parts used to import urdf inside its functions, a cycle)."""
    grimp = pytest.importorskip("grimp")
    graph = grimp.build_graph("urs6_pin")
    order = ["formatting", "leg_frames", "parts", "urdf", "mjcf"]
    for k, low in enumerate(order):
        for high in order[k + 1:]:
            chain = graph.find_shortest_chain(f"urs6_pin.description.{low}", f"urs6_pin.description.{high}")
            assert chain is None, f"{low} imports {high}: {chain}"
