"""The generated MJCF twin as text: checked-in file, determinism, and the same
tree as the URDF (no MuJoCo needed; tests/test_mujoco_twin.py compiles it)."""
import xml.etree.ElementTree as ET

import numpy as np

from urs6_pin.description.mjcf import mjcf_string
from urs6_pin.description.urdf import urdf_string
from urs6_pin.model.design import ROBOT_DESCRIPTION

MJCF = ROBOT_DESCRIPTION / "urs6.xml"


def test_checked_in_file_equals_the_generator_output(design):
    assert MJCF.read_text() == mjcf_string(design), "run `urs6 urdf` to regenerate robot_description/"


def test_deterministic(design):
    assert mjcf_string(design) == mjcf_string(design)


def _floats(s):
    return np.array([float(x) for x in s.split()])


def test_same_joints_axes_origins_and_inertials_as_the_urdf(design):
    """Every URDF revolute joint is an MJCF hinge of the same name in a body
    placed at the joint's origin, with the same axis; every URDF inertial is
    the MJCF inertial of that body (fullinertia = ixx iyy izz ixy ixz iyz)."""
    urdf = ET.fromstring(urdf_string(design))
    mj = ET.fromstring(mjcf_string(design))
    bodies = {b.get("name"): b for b in mj.iter("body")}
    hinge_parent = {j.get("name"): b for b in mj.iter("body") for j in b.findall("joint")}
    links = {l.get("name"): l for l in urdf.iter("link")}
    revolute = [j for j in urdf.iter("joint") if j.get("type") == "revolute"]
    assert len(revolute) == 18 == len(hinge_parent)
    for j in revolute:
        name, child = j.get("name"), j.find("child").get("link")
        body = hinge_parent[name]
        assert body.get("name") == child
        hinge = body.find("joint")
        assert np.abs(_floats(hinge.get("axis")) - _floats(j.find("axis").get("xyz"))).max() < 1e-15
        assert np.abs(_floats(body.get("pos", "0 0 0")) - _floats(j.find("origin").get("xyz"))).max() < 1e-15
        lim = j.find("limit")
        assert np.abs(_floats(hinge.get("range")) - [float(lim.get("lower")), float(lim.get("upper"))]).max() < 1e-15
    for name, link in links.items():
        ui = link.find("inertial")
        if ui is None:
            continue
        mi = bodies[name].find("inertial")
        assert float(mi.get("mass")) == float(ui.find("mass").get("value"))
        assert np.abs(_floats(mi.get("pos")) - _floats(ui.find("origin").get("xyz"))).max() < 1e-15
        I = {k: float(v) for k, v in ui.find("inertia").attrib.items()}
        full = [I["ixx"], I["iyy"], I["izz"], I["ixy"], I["ixz"], I["iyz"]]
        assert np.abs(_floats(mi.get("fullinertia")) - full).max() < 1e-20
    assert mj.find("./worldbody/body[@name='platform']/freejoint").get("name") == "platform_free"
    connects = mj.findall("./equality/connect")
    assert [(c.get("site1"), c.get("site2")) for c in connects] == [(f"leg{i}_tip", f"leg{i}_ball")
                                                                    for i in range(1, 7)]
    assert all(c.get("anchor") is None and c.get("body1") is None for c in connects)
    sites = {s.get("name"): (b.get("name"), s) for b in mj.iter("body") for s in b.findall("site")}
    frames = {j.find("child").get("link"): j for j in urdf.iter("joint") if j.get("type") == "fixed"}
    for i in range(1, 7):          # the sites are the URDF's tip and ball frames, on the same links
        for name in (f"leg{i}_tip", f"leg{i}_ball"):
            body, site = sites[name]
            assert body == frames[name].find("parent").get("link")
            assert np.abs(_floats(site.get("pos")) - _floats(frames[name].find("origin").get("xyz"))).max() < 1e-15
    assert [a.get("joint") for a in mj.findall("./actuator/motor")] == [f"leg{i}_motor" for i in range(1, 7)]
    assert mj.find("./option/flag").get("contact") == "disable"
