import math

import numpy as np
import pinocchio as pin
import pytest

from urs6_pin import InvalidInput
from urs6_pin.rotations import (
    check_rotation,
    quaternion_to_rotation,
    rotation_exp,
    rotation_log,
    rotation_to_quaternion,
    rotation_to_tilt_torsion,
    roty,
    rotz,
    rpy_to_rotation,
    tilt_torsion_to_rotation,
)


def test_tilt_torsion_round_trip(rng):
    n = 5000
    az = rng.uniform(-math.pi, math.pi, n)
    tilt = rng.uniform(1e-6, math.pi - 1e-3, n)
    tor = rng.uniform(-math.pi + 1e-9, math.pi, n)
    R = tilt_torsion_to_rotation(az, tilt, tor)
    assert np.abs(np.einsum("nji,njk->nik", R, R) - np.eye(3)).max() < 1e-14
    a2, t2, s2 = rotation_to_tilt_torsion(R)
    assert np.abs(t2 - tilt).max() < 1e-9
    assert np.abs(np.angle(np.exp(1j * (a2 - az)))).max() < 1e-9
    assert np.abs(np.angle(np.exp(1j * (s2 - tor)))).max() < 1e-9
    # and back to the same matrices
    assert np.abs(tilt_torsion_to_rotation(a2, t2, s2) - R).max() < 1e-12


def test_tilt_torsion_meaning():
    # tilt is the angle of the platform z axis from the reference z axis, in the azimuth direction
    R = tilt_torsion_to_rotation(0.3, 0.4, 0.0)
    z = R[:, 2]
    assert math.isclose(math.acos(z[2]), 0.4, abs_tol=1e-12)
    assert math.isclose(math.atan2(z[1], z[0]), 0.3, abs_tol=1e-12)
    # pure torsion is a rotation about z; zero tilt returns azimuth 0
    a, t, s = rotation_to_tilt_torsion(rotz(0.7))
    assert (float(a), float(t)) == (0.0, 0.0) and math.isclose(float(s), 0.7, abs_tol=1e-12)
    # tilt = pi is handled
    a, t, s = rotation_to_tilt_torsion(roty(math.pi) @ rotz(0.2))
    assert np.allclose(tilt_torsion_to_rotation(a, t, s), roty(math.pi) @ rotz(0.2), atol=1e-12)


def test_quaternion_and_log_exp(rng):
    """Round trips on rotations drawn from the seed (uniform quaternions) and
    at angles close to pi, where the log loses digits: seen up to 4.5e-11 on
    the matrix over 200,000 uniform draws, hence 1e-10 there."""
    qs = rng.normal(size=(500, 4))
    axes = rng.normal(size=(20, 3))
    near_pi = [pin.exp3((math.pi - 10.0 ** -k) * a / np.linalg.norm(a)) for k, a in zip(range(3, 13), axes)]
    rotations = [pin.Quaternion(*(q[[3, 0, 1, 2]] / np.linalg.norm(q))).toRotationMatrix() for q in qs] + near_pi
    for R in rotations:
        q = rotation_to_quaternion(R)
        assert q[3] >= 0 and math.isclose(np.linalg.norm(q), 1.0, rel_tol=1e-12)
        assert np.abs(quaternion_to_rotation(q) - R).max() < 1e-12
        w = rotation_log(R)
        assert np.abs(rotation_exp(w) - R).max() < 1e-10
        assert np.linalg.norm(w) <= math.pi + 1e-12
    # quaternion order is [x, y, z, w]: a rotation of pi/2 about x
    q = rotation_to_quaternion(np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0.0]]))
    assert np.allclose(q, [math.sqrt(0.5), 0, 0, math.sqrt(0.5)])


@pytest.mark.parametrize("bad", [np.full((3, 3), np.nan), np.eye(3) * 1.1, np.diag([1, 1, -1.0]), np.eye(4)])
def test_bad_rotations_raise(bad):
    with pytest.raises(InvalidInput):
        rotation_to_quaternion(bad)


def test_bad_quaternion_raises():
    with pytest.raises(InvalidInput):
        quaternion_to_rotation([0, 0, 0, 2.0])
    with pytest.raises(InvalidInput):
        quaternion_to_rotation([0, 0, 1.0])


@pytest.mark.parametrize("args, name", [
    (("a", 0.0, 0.0), "azimuth"),
    ((0.0, None, 0.0), "tilt"),
    ((0.0, 0.1, [0.2, "x"]), "torsion"),
    ((0.0, math.nan, 0.0), "tilt"),
    ((0.0, 0.0, [0.1, math.inf]), "torsion"),
])
def test_tilt_torsion_refuses_what_is_not_angles_naming_the_argument(args, name):
    """Not a number, NaN or inf in one argument: InvalidInput naming it (a
    bare ValueError, or NaN rotations, before); shapes that do not broadcast
    are named with their shapes; what is accepted is unchanged."""
    with pytest.raises(InvalidInput, match=rf"^{name} "):
        tilt_torsion_to_rotation(*args)


def test_tilt_torsion_shapes_and_the_other_constructors_refuse_bad_angles():
    with pytest.raises(InvalidInput, match=r"tilt \(2,\), torsion \(3,\)"):
        tilt_torsion_to_rotation(0.0, [0.1, 0.2], [0.1, 0.2, 0.3])
    R = tilt_torsion_to_rotation([0.1, 0.2], 0.3, [[0.0, 0.5]])
    assert R.shape == (1, 2, 3, 3)
    assert np.allclose(R[0, 1], rotz(0.2) @ roty(0.3) @ rotz(0.5 - 0.2), atol=1e-15)
    for call, name in ((lambda: rotz("q"), "angle"), (lambda: rpy_to_rotation(0.0, "x", 0.0), "pitch"),
                       (lambda: rpy_to_rotation(0.0, 0.0, [1.0, 2.0]), "yaw"),
                       (lambda: check_rotation("R"), "rotation"),
                       (lambda: rotation_to_tilt_torsion("R"), "R"),
                       (lambda: rotation_to_tilt_torsion(np.full((3, 3), np.nan)), "R"),
                       (lambda: rotation_exp("w"), "rotation vector"),
                       (lambda: quaternion_to_rotation("q"), "quaternion")):
        with pytest.raises(InvalidInput, match=rf"^{name} "):
            call()
    assert np.allclose(rpy_to_rotation(0.1, 0.2, 0.3), pin.rpy.rpyToMatrix(0.1, 0.2, 0.3), atol=0)
