"""The generated MJCF twin as text: the checked-in file, where it puts the
bodies, and the same tree as the URDF (no MuJoCo needed;
tests/test_mujoco_twin.py compiles it)."""
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin
from description_compare import xml_differences

from urs6_pin.description.mjcf import mjcf_string
from urs6_pin.description.urdf import urdf_string
from urs6_pin.model.design import ROBOT_DESCRIPTION

MJCF = ROBOT_DESCRIPTION / "urs6.xml"
RESOLUTION = 1e-12          # the files' numbers: 12 significant digits, at most 1e-12 (m, rad)


def test_checked_in_file_equals_the_generator_output(design):
    """As data (tests/description_compare.py: names and words exactly,
    numbers to 1e-11 + 1e-9 |x|); a changed mass is reported."""
    text = MJCF.read_text()
    assert xml_differences(text, mjcf_string(design)) == [], "run `urs6 urdf` to regenerate robot_description/"
    mass = ET.fromstring(text).find("./worldbody/body/inertial").get("mass")
    diff = xml_differences(text, text.replace(f'mass="{mass}"', f'mass="{float(mass) * (1 + 1e-6)!r}"', 1))
    assert len(diff) == 1 and "platform" in diff[0] and "@mass" in diff[0], diff


def test_the_file_puts_the_motors_at_a_and_the_platform_at_home(design):
    """Read back from the checked-in file (to its 1e-12): each yoke body at
    A_i with its hinge axis z along u_i, the platform body at the home pose,
    each ball site at C_i in the platform frame, the yoke's mass the design's."""
    root = ET.fromstring(MJCF.read_text())

    def pose(body):
        w, x, y, z = _floats(body.get("quat"))
        return pin.SE3(pin.Quaternion(w, x, y, z).normalized().toRotationMatrix(), _floats(body.get("pos")))

    bodies = {b.get("name"): b for b in root.iter("body")}
    home = pose(bodies["platform"])
    assert np.abs(home.homogeneous - design.home.homogeneous).max() < RESOLUTION
    sites = {s.get("name"): _floats(s.get("pos")) for s in bodies["platform"].findall("site")}
    for i in range(6):
        yoke = bodies[f"leg{i + 1}_yoke"]
        M = pose(yoke)
        assert np.abs(M.translation - design.a[i]).max() < RESOLUTION
        assert np.abs(M.rotation[:, 2] - design.u[i]).max() < RESOLUTION
        assert _floats(yoke.find("joint").get("axis")).tolist() == [0, 0, 1]
        assert float(yoke.find("inertial").get("mass")) == design.yoke.mass
        assert np.abs(sites[f"leg{i + 1}_ball"] - design.c_platform[i]).max() < RESOLUTION


def test_every_body_with_mass_has_a_geom():
    """The platform and, per leg, the yoke, proximal and distal bodies (19)
    each carry a geom (the base's parts are world geoms)."""
    root = ET.fromstring(MJCF.read_text())
    massive = [b for b in root.iter("body") if float(b.find("inertial").get("mass")) > 0]
    assert len(massive) == 19
    for body in massive:
        assert body.findall("geom"), body.get("name")
    assert root.findall("./worldbody/geom")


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
