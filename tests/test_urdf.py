"""The generated URDF and loop-closure file."""
import numpy as np
import pinocchio as pin
import pytest
import yaml

from urs6_pin.design import ROBOT_DESCRIPTION
from urs6_pin.urdf import closures_string, leg_names, urdf_string

URDF = ROBOT_DESCRIPTION / "urs6.urdf"
CLOSURES = ROBOT_DESCRIPTION / "urs6_closures.yaml"


def test_checked_in_files_equal_the_generator_output(design):
    assert URDF.read_text() == urdf_string(design), "run `urs6 urdf` to regenerate robot_description/"
    assert CLOSURES.read_text() == closures_string(design)


def test_pinocchio_loads_the_tree_and_the_home_closes_every_loop(design):
    model = pin.buildModelFromUrdf(str(URDF))
    assert (model.nq, model.nv) == (25, 24)
    data = model.createData()
    q = pin.neutral(model)
    # platform free-flyer at the home pose (its q index is looked up, not assumed)
    jid = model.getJointId("platform_free")
    iq = model.joints[jid].idx_q
    q[iq:iq + 7] = pin.SE3ToXYZQUAT(design.home)
    pin.framesForwardKinematics(model, data, q)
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
