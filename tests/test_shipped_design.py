"""The shipped design is the output of the synthesis tool, and meets what its
report says it meets (issue 4: the targets, checked with the full tools).

The orientation sphere is checked at the resolution the report states on the
shells that matter (the one at the reported radius holds, the next one fails
as reported) and, for every shell inside, by a second, coarser search."""
import json
import math

import numpy as np
import pinocchio as pin
import pytest

import urs6_pin as u
from robot_description import PATH as ROBOT_DESCRIPTION
from urs6_pin.analysis.synthesis import Targets, verify_design
from urs6_pin.analysis.workspace import check_orientation_shell, classify, interference_free
from urs6_pin.model.design import default_design_path

SYN = ROBOT_DESCRIPTION / "synthesis"
COARSE = dict(point_spacing=0.02, n_azimuth=6, n_tilt=1, n_torsion=3)      # a second sampling of the shells, cheap


@pytest.fixture(scope="module")
def report():
    return json.loads((SYN / "report.json").read_text())


@pytest.fixture(scope="module")
def verification(design):
    """The home sphere and the force as the report checked them; the
    orientation sphere on coarse shells."""
    return verify_design(design, shells=COARSE)


def test_the_shipped_file_is_the_synthesis_output(report):
    assert default_design_path().read_text() == (SYN / "design.yaml").read_text()
    assert report["command"].startswith("urs6 design --seed")
    assert report["evaluations"] >= 10000 and report["settings"]["targets"] == Targets().as_dict()


def test_the_recorded_search_gives_the_shipped_design_with_its_stops(design, report):
    """The shipped lower stops (-52 deg) were chosen after the search, from the homing path of the geometry it
    found; the search bounds |theta| by the upper stop alone, so the shipped file, stops and all, as its
    template scores the recorded parameters as the run did (its metrics to 1e-9), and they build the shipped
    geometry: the documented command gives the shipped file again."""
    from urs6_pin.analysis.synthesis import Problem
    st = report["settings"]
    assert np.array_equal(np.degrees(design.limits.theta), np.tile([-52.0, 90.0], (6, 1)))
    assert report["limits"]["theta_stops_deg"] == [[-52.0, 90.0]] * 6
    problem = Problem(design, seed=st["seed"], n_samples=st["n_samples"], targets=Targets(**st["targets"]))
    x = np.array(report["x"])
    m = problem.metrics(x)
    for k, v in report["metrics"].items():
        assert m[k] == pytest.approx(v, rel=1e-9, abs=1e-12), k
    built = problem.design(x, name=design.name, dense=True)
    for name in ("a", "u", "b0", "h", "c_platform", "ball_axis"):
        assert np.allclose(getattr(built, name), getattr(design, name), rtol=0, atol=1e-14), name


def test_the_12cm_sphere_at_home_orientation_is_useful(verification):
    assert verification.home_useful_fraction == 1.0 and verification.home_connected
    assert verification.interference_points == 0


def test_the_force_target_holds_over_the_12cm_sphere(design, verification):
    assert verification.min_force >= Targets().force
    # and at hand-picked points: home and the six extreme points of the sphere

    from urs6_pin.analysis.force import force_capability
    for off in [np.zeros(3)] + [s * 0.06 * e for e in np.eye(3) for s in (1, -1)]:
        assert force_capability(design, pin.SE3(design.home.rotation, design.home.translation + off)).force >= 10.0


def test_the_report_states_what_the_tools_find(report, verification):
    rv = report["verification"]
    for name in ("home_sphere_useful", "force"):
        assert rv["met"][name] == verification.met[name]
    assert math.isclose(rv["min_force"], verification.min_force, rel_tol=1e-9)
    assert rv["interference_points"] == verification.interference_points
    md = (SYN / "report.md").read_text()
    o = rv["orientation"]
    assert f"{200 * o['radius']:.1f} cm diameter" in md and f"{200 * o['kinematic_radius']:.1f} cm without" in md
    assert f"{o['settings']['radial_resolution'] * 1e3:.1f} mm of radius" in md
    for name, ok in rv["met"].items():
        assert f"| {name} | {'yes' if ok else '**no**'} |" in md
    t = Targets()
    assert rv["met"]["orientation_sphere"] == (o["radius"] >= t.orientation_radius - 1e-9)
    assert rv["met"]["orientation_goal"] == (o["radius"] >= t.goal_radius - 1e-9)
    assert rv["orientation_radius"] == o["radius"] and o["interference"]


def test_the_orientation_sphere_holds_where_the_report_says_at_its_resolution(design, report):
    o = report["verification"]["orientation"]
    st = o["settings"]
    kw = {k: st[k] for k in ("point_spacing", "n_azimuth", "n_tilt", "n_torsion", "screen_margin",
                             "sigma_threshold", "k_threshold")}
    inside = check_orientation_shell(design, o["radius"], st["tilt"], st["torsion"], **kw)
    assert inside.useful and inside.free and not inside.failures
    if o["failing_radius"] is None:
        return
    out = check_orientation_shell(design, o["failing_radius"], st["tilt"], st["torsion"], **kw)
    assert not out.free
    assert [(f.criterion, f.leg, f.count) for f in out.failures] == [(f["criterion"], f["leg"], f["count"])
                                                                     for f in o["failures"]]
    for got, f in zip(out.failures, o["failures"], strict=True):
        assert got.value == pytest.approx(f["value"], abs=1e-9) and np.allclose(got.position, f["position"])
    # the pose that binds fails, and the same pose on the shell just inside holds
    b = o["binding"]
    R = design.home.rotation @ u.tilt_torsion_to_rotation(b["azimuth"], b["tilt"], b["torsion"])
    off = np.asarray(b["offset"])
    poses = [design.home.translation + off, design.home.translation + off * o["radius"] / o["failing_radius"]]
    ok = classify(design, R, np.array(poses)).ok & interference_free(design, R, np.array(poses))
    assert ok.tolist() == [False, True]


def test_the_orientation_target_holds_on_a_second_coarser_sampling(report, verification):
    """Every coarse shell (2 cm points, 19 orientations) up to the target
    radius holds: the target does not rest on one sampling of the shells."""
    assert verification.orientation["settings"]["point_spacing"] == COARSE["point_spacing"]
    if report["verification"]["met"]["orientation_sphere"]:
        assert verification.met["orientation_sphere"]
    assert verification.orientation_radius >= report["verification"]["orientation_radius"] - 0.0025
