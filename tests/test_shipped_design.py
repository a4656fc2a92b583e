"""The shipped design is the output of the synthesis tool, and meets what its
report says it meets (issue 4: the targets, checked with the full tools)."""
import json
import math

import numpy as np
import pytest

from robot_description import PATH as ROBOT_DESCRIPTION
from urs6_pin.design import default_design_path
from urs6_pin.synthesis import Targets, verify_design

SYN = ROBOT_DESCRIPTION / "synthesis"


@pytest.fixture(scope="module")
def report():
    return json.loads((SYN / "report.json").read_text())


@pytest.fixture(scope="module")
def verification(design):
    return verify_design(design)


def test_the_shipped_file_is_the_synthesis_output(report):
    assert default_design_path().read_text() == (SYN / "design.yaml").read_text()
    assert report["command"].startswith("urs6 design --seed 0")
    assert report["evaluations"] >= 10000 and report["settings"]["targets"] == Targets().as_dict()


def test_the_12cm_sphere_at_home_orientation_is_useful(verification):
    assert verification.home_useful_fraction == 1.0 and verification.home_connected
    assert verification.interference_points == 0


def test_the_force_target_holds_over_the_12cm_sphere(design, verification):
    assert verification.min_force >= Targets().force
    # and at hand-picked points: home and the six extreme points of the sphere
    import pinocchio as pin

    from urs6_pin.force import force_capability
    for off in [np.zeros(3)] + [s * 0.06 * e for e in np.eye(3) for s in (1, -1)]:
        assert force_capability(design, pin.SE3(design.home.rotation, design.home.translation + off)).force >= 10.0


def test_the_report_states_what_the_tools_find(report, verification):
    rv = report["verification"]
    assert rv["met"] == verification.met
    assert math.isclose(rv["orientation_radius"], verification.orientation_radius, rel_tol=1e-12)
    assert math.isclose(rv["min_force"], verification.min_force, rel_tol=1e-9)
    md = (SYN / "report.md").read_text()
    assert f"{200 * verification.orientation_radius:.1f} cm diameter" in md
    for name, ok in verification.met.items():
        assert f"| {name} | {'yes' if ok else '**no**'} |" in md
