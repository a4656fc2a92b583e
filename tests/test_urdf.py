"""The generated URDF and loop-closure file."""
import numpy as np
import pinocchio as pin
import pytest
import yaml

from urs6_pin.description.urdf import closures_string, leg_names, urdf_string
from urs6_pin.model.design import ROBOT_DESCRIPTION

URDF = ROBOT_DESCRIPTION / "urs6.urdf"
CLOSURES = ROBOT_DESCRIPTION / "urs6_closures.yaml"


def test_checked_in_files_equal_the_generator_output(design):
    assert URDF.read_text() == urdf_string(design), "run `urs6 urdf` to regenerate robot_description/"
    assert CLOSURES.read_text() == closures_string(design)


def test_pinocchio_loads_the_tree_and_its_zero_is_the_assembled_home(design):
    """q = 0 (Pinocchio's neutral: zero angles, identity free joint) puts the
    platform at home with every ball joint closed (gap 0), as MuJoCo's qpos0."""
    model = pin.buildModelFromUrdf(str(URDF))
    assert (model.nq, model.nv) == (25, 24)
    data = model.createData()
    q = pin.neutral(model)
    pin.framesForwardKinematics(model, data, q)
    platform = data.oMf[model.getFrameId("platform")]
    assert np.abs(platform.homogeneous - design.home.homogeneous).max() < 1e-15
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
    from urs6_pin.description.parts import MATERIALS, robot_parts, urdf_geometry_model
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
                assert (pshape, np.allclose(psize, size, rtol=0, atol=1e-15)) == (shape, True), el.name
                assert np.abs(obj.placement.homogeneous - el.origin).max() < 1e-14, el.name
                if kind == "visual":
                    assert np.allclose(obj.meshColor, el.material.color.rgba, atol=0)
                    part = parts[el.name.rsplit("_", 1)[0] if el.name not in parts else el.name]
                    assert tuple(el.material.color.rgba) == MATERIALS[part.material]
                seen += 1
        assert seen == gm.ngeoms
    assert {o.name for o in urdf_geometry_model(design, model).geometryObjects} == set(parts)
    T = robot.get_transform(frame_to="platform", frame_from="base")
    assert np.abs(T - design.home.homogeneous).max() < 1e-15


def test_capsules_are_drawn_as_a_cylinder_and_two_end_spheres(design):
    """The visual of a capsule part: its cylinder and spheres of its radius at
    both ends of the segment (A_i, B_i for a proximal link), in the link frame."""
    from urs6_pin.description.parts import robot_parts, urdf_geometry_model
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
                assert np.abs(vd.oMg[sph].translation - ends[k][i]).max() < 1e-14
        cyl = vis.geometryObjects[vis.getGeometryId(f"{p.name}_cylinder")]
        assert _pin_shape(cyl) == ("cylinder", p.size)
