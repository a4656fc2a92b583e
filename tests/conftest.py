import numpy as np
import pinocchio as pin
import pytest

import urs6_pin
from urs6_pin.workspace import TargetWorkspace


@pytest.fixture(scope="session")
def design():
    return urs6_pin.Design.default()


@pytest.fixture(scope="session")
def target():
    return TargetWorkspace()


@pytest.fixture
def rng():
    return np.random.default_rng(20261213)


def random_pose(design, rng, target=TargetWorkspace()):
    R, p = target.sample(design, 1, rng)
    return pin.SE3(R[0], p[0])
