"""Arguments checked where they enter, with InvalidInput naming them: the
joint gains of the position controller and the simulator's external wrench
(refused on assignment instead of failing later inside advance)."""
import math

import numpy as np
import pytest

import controllers as ctl
from urs6_pin.exceptions import InvalidInput
from urs6_pin.sim import Simulator


@pytest.mark.parametrize("kwargs, match", [
    ({"kp": "a"}, r"JointGains.kp must be a number, got 'a'"),
    ({"kd": None}, r"JointGains.kd must be a number, got None"),
    ({"ki": [1.0, 2.0]}, r"JointGains.ki must be a number"),
    ({"integral_limit": math.nan}, r"JointGains.integral_limit must be finite"),
    ({"kp": -1.0}, r"JointGains.kp must be >= 0"),
    ({"kd": True}, r"JointGains.kd must be a number, got True"),
])
def test_joint_gains_refuse_what_is_not_a_gain_naming_it(kwargs, match):
    with pytest.raises(InvalidInput, match=match):
        ctl.JointGains(**kwargs)


def test_joint_gains_keep_numbers_as_floats():
    g = ctl.JointGains(kp=np.float32(8.0), kd=1, ki=0.0)
    assert (g.kp, g.kd, g.ki) == (8.0, 1.0, 0.0) and all(type(x) is float for x in (g.kp, g.kd, g.ki))


@pytest.mark.parametrize("bad, match", [
    ([1, 2, 3], r"shape \(6,\)"),
    ("abcdef", "must be 6 numbers"),
    (None, r"shape \(6,\)"),
    ([1, 2, 3, 4, 5, math.nan], "NaN or inf"),
    (np.zeros((2, 3)), r"shape \(6,\)"),
])
def test_the_external_wrench_is_checked_on_assignment(design, bad, match):
    """A bad wrench is refused when assigned (it used to fail inside
    advance), naming external_wrench, and the wrench in force is kept."""
    sim = Simulator(design)
    sim.external_wrench = (1.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    with pytest.raises(InvalidInput, match=f"^external_wrench.*{match}"):
        sim.external_wrench = bad
    assert sim.external_wrench.tolist() == [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]


def test_the_external_wrench_is_the_simulators_own_copy(design):
    """Any sequence of 6 numbers is accepted and acts as the same wrench (a
    list, a tuple, an int array give the motion of the float array); the
    simulator keeps its own read-only copy, so changing the caller's array
    afterwards changes nothing; and the wrench does act (the platform moves
    the way its force pushes, which a zero wrench does not do)."""
    def motion(w, change_after=False):
        sim = Simulator(design, world_gravity=(0.0, 0.0, 0.0), friction=False)
        sim.external_wrench = w
        if change_after:
            w[:] = 0.0
        for _ in range(20):
            sim.command_currents(np.zeros(6))
            sim.advance()
        return sim.platform_pose.translation - design.home.translation

    push = np.array([2.0, -1.0, 3.0, 0.0, 0.0, 0.0])
    ref = motion(push.copy())
    assert ref @ push[:3] > 0.5 * np.linalg.norm(ref) * np.linalg.norm(push[:3])
    assert np.abs(motion(np.zeros(6))).max() < 1e-12
    for same in (push.tolist(), tuple(push), push.astype(int)):
        assert np.array_equal(motion(same), ref)
    assert np.array_equal(motion(push.copy(), change_after=True), ref)
    sim = Simulator(design)
    sim.external_wrench = push
    with pytest.raises(ValueError):
        sim.external_wrench[0] = 5.0
