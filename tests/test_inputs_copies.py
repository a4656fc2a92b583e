"""The copy rule of urs6_pin.inputs in the controllers: a Compliance, an
RCCController and a PositionController keep their own copies of the poses
they are given and hand out copies, so that changing (in place) what a
caller passed in or got back does not change what the controller does.
Each test runs a controller the test keeps changing things around against
an untouched twin, in two identical simulations, and asks for the same
motion to the last bit."""
import numpy as np
import pinocchio as pin
import pytest

import controllers as ctl
import controllers.trajectory as tr
from urs6_pin.sim import Simulator

TICKS = 40


def offset(pose: pin.SE3, dp, dw=(0.0, 0.0, 0.0)) -> pin.SE3:
    return pin.SE3(pose.rotation @ pin.exp3(np.asarray(dw, dtype=float)), pose.translation + np.asarray(dp))


def run_twins(design, build, meddle):
    """Run ``build(poses)`` (a controller) twice for TICKS ticks, in two
    simulations alike: once from poses the test then changes, calling
    ``meddle(controller)`` after every tick (it changes in place whatever the
    controller handed out), once from untouched poses.  Returns the two
    motions (platform poses, 4x4) and the currents commanded."""
    def poses():
        return [offset(design.home, (0.002, -0.001, 0.003), (0.01, 0.0, -0.02)), offset(design.home, (-0.004, 0.0, 0.0))]

    out = []
    for meddling in (True, False):
        given = poses()
        controller = build(design, given)
        if meddling:
            for M in given:                                      # what the caller passed in
                nudge(M)
        sim = Simulator(design)
        motion = []
        for _ in range(TICKS):
            controller.step(sim)
            if meddling:
                meddle(controller)
            motion.append((sim.platform_pose.homogeneous.tolist(), np.asarray(sim.currents).tolist()))
            sim.advance()
        assert controller.fault is None
        out.append(motion)
    return out


def nudge(M: pin.SE3) -> None:
    """Change M in place by a fixed few mm and about a degree: a change
    any controller that saw it would act on, small enough that a controller
    that does see it (the aliasing one) still has a reachable target.  Not
    M.setRandom(): its seed is the process's, and a random target far out of
    the workspace stops the DKP (a CI run failed on that)."""
    M.translation = M.translation + np.array([0.003, -0.002, 0.004])
    M.rotation = M.rotation @ pin.exp3(np.array([0.02, -0.01, 0.015]))


def scramble(M):
    if isinstance(M, pin.SE3):
        nudge(M)


def test_the_default_compliance_centre_is_not_shared():
    """ctl.Compliance().centre moved 15 cm (the issue's example) leaves every
    later Compliance at the identity; a centre given is copied, the gains
    are read-only."""
    ctl.Compliance().centre.translation[2] = 0.15
    assert ctl.Compliance().centre == pin.SE3.Identity()
    M = pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.1]))
    c = ctl.Compliance(centre=M)
    M.translation[2] = 0.3
    c.centre.translation[2] = 0.5
    assert c.centre.translation[2] == 0.1
    with pytest.raises(ValueError):
        c.stiffness[0][0] = 1.0


def test_rcc_controller_keeps_its_target_and_centre(design):
    """RCCController from a target pose and a compliance centre the test then
    randomises; after each tick it also randomises the controller's target,
    target_at(t), desired_pose and the compliance's centre as read back."""
    def build(d, given):
        return ctl.RCCController(d, target=given[0], compliance=ctl.Compliance(centre=given[1]))

    def meddle(c):
        scramble(c.target)
        scramble(c.target_at(0.0)[0])
        c.target_at(0.0)[1][:] = 3.0
        scramble(c.desired_pose)
        scramble(c.desired_pose_now)
        scramble(c.compliance.centre)

    meddled, untouched = run_twins(design, build, meddle)
    assert meddled == untouched
    moved = [m[0] for m in untouched]
    assert moved[0] != moved[-1]                             # the RCC moved the platform: the test sees the law


def test_rcc_controller_target_set_between_ticks_is_copied(design):
    """A target assigned through the setter is copied too."""
    def build(d, given):
        c = ctl.RCCController(d, target=d.home)
        c.target = given[0]
        return c

    meddled, untouched = run_twins(design, build, lambda c: scramble(c.target))
    assert meddled == untouched


def test_position_controller_trajectory_and_samples(design):
    """PositionController on a minimum-jerk move built from poses the test
    then randomises; after each tick it randomises the desired pose, a
    sample of the trajectory, and the trajectory's start and goal as read
    back."""
    def build(d, given):
        return ctl.PositionController(d, tr.MinimumJerk(d.home, given[0], duration=0.2))

    def meddle(c):
        scramble(c.desired_pose)
        p, tw, twd = c.trajectory.sample(0.05)
        scramble(p)
        tw[:] = 1.0
        twd[:] = 1.0
        scramble(c.trajectory.start)
        scramble(c.trajectory.goal)

    meddled, untouched = run_twins(design, build, meddle)
    assert meddled == untouched
    assert untouched[0][0] != untouched[-1][0]


def test_the_twin_comparison_sees_a_shared_pose(design):
    """The comparison can fail: a controller whose target is the caller's own
    object (as before the copy rule) moves differently once that object is
    changed."""
    class Aliasing(ctl.RCCController):
        @property
        def target(self):
            return self._target

        @target.setter
        def target(self, value):
            self._target = value

        def target_at(self, t):
            return self._target, np.zeros(6)

    def build(d, given):
        return Aliasing(d, target=given[0])

    meddled, untouched = run_twins(design, build, lambda c: None)
    assert meddled != untouched


def test_a_hole_block_keeps_its_pose(design):
    """The contact's block: what it was made from, and what it hands out,
    changed in place, leave its pose (and the contact it gives) unchanged."""
    from urs6_pin.sim import HoleBlock

    given = offset(design.home, (0.0, 0.0, 0.08))
    block = HoleBlock(given)
    ref = offset(design.home, (0.0, 0.0, 0.08)).homogeneous
    scramble(given)
    scramble(block.pose)
    assert np.array_equal(block.pose.homogeneous, ref)


def test_a_vision_guided_controller_keeps_its_marker_poses(design):
    """marker_target and marker_pose are the controller's own: changing what
    was passed in or read back does not move its target."""
    from urs6_pin.vision.frames import marker_on_platform

    class Silent:                                  # a receiver that never has a packet
        max_age = 0.2

        def poll(self, now):
            return 0

        def fresh(self, now):
            return False

    target = pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.55]))
    T_P_M = marker_on_platform(design)
    vgc = ctl.VisionGuidedController(design, Silent(), target, marker_pose=T_P_M)
    scramble(target)
    scramble(T_P_M)
    scramble(vgc.marker_target)
    scramble(vgc.marker_pose)
    assert np.array_equal(vgc.marker_target.translation, [0.0, 0.0, 0.55])
    assert np.array_equal(vgc.marker_pose.homogeneous, marker_on_platform(design).homogeneous)
