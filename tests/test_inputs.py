"""urs6_pin.inputs: the one pose validator (its tolerance at both sides, the
4x4 form, the errors naming the argument), its copy rule (as_pose always a
new SE3, read_pose none, PoseField an owner's own copy) and the modules that
use it (trajectories, vision) applying the same rule."""
import dataclasses
import math

import numpy as np
import pinocchio as pin
import pytest

import controllers.trajectory as tr
from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import ORTHONORMAL_TOL, PoseField, as_pose, read_pose
from urs6_pin.vision import facing_angle

M0 = pin.SE3(pin.exp3(np.array([0.3, -0.2, 0.5])), np.array([0.01, -0.02, 0.45]))


def scaled(M: pin.SE3, err: float) -> np.ndarray:
    """The 4x4 of M with its rotation scaled so that max |R^T R - I| = err
    (the diagonal of R^T R is (1 + e)^2, its off-diagonal stays 0)."""
    T = M.homogeneous.copy()
    T[:3, :3] *= math.sqrt(1.0 + err)
    R = T[:3, :3]
    assert abs(np.abs(R.T @ R - np.eye(3)).max() - err) < 1e-15
    return T


# ------------------------------------------------------------------ copies
def test_as_pose_returns_a_new_pose_the_caller_owns():
    """as_pose(SE3) is a new object equal to it: changing either leaves the
    other; a 4x4 gives an SE3 that does not follow later changes to the array."""
    M = M0.copy()
    N = as_pose(M)
    assert N is not M and N == M
    N.translation[0] += 1.0
    N.rotation[:] = np.eye(3)
    assert M == M0
    M.setRandom()
    assert N != M
    T = M0.homogeneous.copy()
    P = as_pose(T)
    T[:3, 3] += 1.0
    T[:3, :3] = np.eye(3)
    assert P == M0


def test_read_pose_validates_without_copying_an_se3():
    M = M0.copy()
    assert read_pose(M) is M
    assert read_pose(M0.homogeneous) == M0
    with pytest.raises(InvalidInput, match="guess rotation is not orthonormal"):
        read_pose(scaled(M0, 2 * ORTHONORMAL_TOL), "guess")


def test_pose_field_keeps_its_own_copy_and_hands_out_copies():
    """Assignment copies (and validates); every read is a new copy; the
    default is not shared between instances; a frozen dataclass refuses
    assignment after construction; optional fields take None."""
    @dataclasses.dataclass(frozen=True)
    class Tool:
        tip: pin.SE3 = PoseField(pin.SE3.Identity())

    class Holder:
        pose = PoseField()
        maybe = PoseField(optional=True, label="Holder.maybe")

    M = M0.copy()
    t = Tool(M)
    M.setRandom()
    assert t.tip == M0
    got = t.tip
    got.translation[:] = 5.0
    assert t.tip == M0 and t.tip is not t.tip
    Tool().tip.translation[2] = 0.15
    assert Tool().tip == pin.SE3.Identity()
    with pytest.raises(dataclasses.FrozenInstanceError):
        t.tip = pin.SE3.Identity()
    with pytest.raises(InvalidInput, match="tip must be a pinocchio.SE3"):
        Tool("home")
    h = Holder()
    with pytest.raises(AttributeError, match="never set"):
        _ = h.pose
    h.pose = M0.homogeneous
    h.maybe = None
    assert h.pose == M0 and h.maybe is None
    with pytest.raises(InvalidInput, match="Holder.maybe rotation is a reflection"):
        h.maybe = np.diag([1.0, 1.0, -1.0, 1.0])
    with pytest.raises(InvalidInput, match="pose must be"):
        h.pose = None

    class Once:
        pose = PoseField(once=True)

    o = Once()
    o.pose = M0
    with pytest.raises(AttributeError, match="set once"):
        o.pose = pin.SE3.Identity()
    assert o.pose == M0


# ------------------------------------------------------------------ the one validator
def test_the_orthonormality_tolerance_at_both_sides():
    """ORTHONORMAL_TOL is max |R^T R - I|: just within it accepted, just
    beyond refused, for an SE3 and a 4x4 alike."""
    for err, ok in ((0.8 * ORTHONORMAL_TOL, True), (1.25 * ORTHONORMAL_TOL, False)):
        T = scaled(M0, err)
        for pose in (T, pin.SE3(T)):
            if ok:
                as_pose(pose, "target")
            else:
                with pytest.raises(InvalidInput, match=r"target rotation is not orthonormal \(max \|R\^T R - I\| = 1.25e-09\)"):
                    as_pose(pose, "target")


BAD = {
    "a string": ("home", "must be a pinocchio.SE3 or a 4x4"),
    "None": (None, "must be a pinocchio.SE3 or a 4x4"),
    "3x3": (np.eye(3), "got shape \\(3, 3\\)"),
    "last row": (np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1e-9, 1.0]]), "last row"),
    "NaN in a 4x4": (np.where(np.eye(4) > 0, np.nan, 0.0), "finite"),
    "NaN translation": (pin.SE3(np.eye(3), np.array([0.0, np.nan, 0.0])), "translation contains NaN"),
    "NaN rotation": (pin.SE3(np.full((3, 3), np.nan), np.zeros(3)), "rotation contains NaN"),
    "reflection": (np.diag([1.0, -1.0, 1.0, 1.0]), "reflection"),
    "scaled rotation": (np.diag([2.0, 2.0, 2.0, 1.0]), "not orthonormal"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_poses_are_refused_naming_the_argument_by_every_module(case):
    """as_pose, a trajectory and a vision function refuse the same bad pose
    with the same message, each naming its own argument."""
    bad, match = BAD[case]
    with pytest.raises(InvalidInput, match=match) as direct:
        as_pose(bad, "goal")
    assert str(direct.value).startswith("goal")
    with pytest.raises(InvalidInput) as traj:
        tr.MinimumJerk(M0, bad)
    assert str(traj.value) == str(direct.value)
    with pytest.raises(InvalidInput) as vision:
        facing_angle(bad)
    assert str(vision.value) == str(direct.value).replace("goal", "T_cam_target", 1)
