import numpy as np
import pinocchio as pin
import pytest

import urs6_pin
from urs6_pin.analysis.workspace import TargetWorkspace


@pytest.fixture(scope="session")
def design():
    return urs6_pin.Design.default()


@pytest.fixture(scope="session")
def target():
    """The 6D target the shipped design meets: tilt <= 30 deg at any azimuth
    and torsion <= 60 deg throughout the 10 cm sphere, interference counted
    (checked on shells: 10.0 cm, bound by the -52 deg lower stops; the 12 cm sphere is the stretch goal;
    robot_description/synthesis/report.md)."""
    return TargetWorkspace(radius=0.05)


@pytest.fixture
def rng():
    return np.random.default_rng(20261213)


def random_pose(design, rng, target=None):
    R, p = (TargetWorkspace() if target is None else target).sample(design, 1, rng)
    return pin.SE3(R[0], p[0])
