"""Peg-in-hole contact in the simulator."""
import math

import numpy as np
import pinocchio as pin

from urs6_pin.dynamics import MotorDynamics
from urs6_pin.model.statics import joint_torques
from urs6_pin.sim import Simulator
from urs6_pin.sim.contact import CompliantContact, HoleBlock


def block_above(design, gap=0.004, x=0.0):
    """Block over the robot, its face (z_K = -z_B) ``gap`` above the peg tip at home."""
    top = design.home.translation[2] + design.shapes.tool_length + gap
    return HoleBlock(pose=pin.SE3(pin.exp3(np.array([math.pi, 0, 0])), np.array([x, 0.0, top])))


def test_pressing_on_the_face_gives_the_spring_force(design):
    block = block_above(design, x=0.02)           # hole 2 cm aside: the peg meets the flat face
    contact = CompliantContact(block)
    depth = 0.001
    pose = pin.SE3(design.home.rotation, design.home.translation + [0, 0, 0.004 + depth])
    sim = Simulator(design, initial_pose=pose, environment=[contact])
    w = contact.wrench(sim)
    assert np.allclose(w[:3], [0, 0, -contact.stiffness * depth], rtol=1e-6, atol=1e-9)
    # coal returns one point for this face-on-face contact, somewhere on the
    # peg's end face: the moment about P is at most |F| r_peg (see contact.py)
    assert np.linalg.norm(w[3:]) <= np.linalg.norm(w[:3]) * design.shapes.tool_radius * (1 + 1e-9)
    # clear of the block: no force
    sim.reset(design.home)
    assert not contact.wrench(sim).any()


def test_friction_opposes_sliding(design):
    block = block_above(design, x=0.02)
    contact = CompliantContact(block, friction=0.5)
    pose = pin.SE3(design.home.rotation, design.home.translation + [0, 0, 0.005])
    sim = Simulator(design, world_gravity=(0, 0, 0))
    sim.reset(pose, twist=np.array([0.01, 0, 0, 0, 0, 0]))      # sliding along +x
    w = contact.wrench(sim)
    fn = -w[2]
    assert fn > 0 and w[0] < 0 and math.isclose(-w[0], 0.5 * fn, rel_tol=0.01)


def test_chamfered_peg_in_hole_insertion(design):
    """An impedance about P (the paper's 500/500/1000 N/m, with gravity
    compensation) raises the peg 1 mm off the hole axis: the chamfer guides it
    in, and it ends inside the hole, centred within the clearance."""
    offset = 0.001
    block = block_above(design)
    sim = Simulator(design, dt=1e-3, substeps=2, environment=[CompliantContact(block)])
    dyn = MotorDynamics(design, sim.clm)
    kt = design.motor.torque_constant
    Kp, Dp = np.array([500.0, 500.0, 1000.0]), 10.0
    Kr, Dr = 2.0, 0.05
    p0 = design.home.translation + [offset, 0, 0]
    sim.reset(pin.SE3(design.home.rotation, p0))
    for _ in range(1200):
        t = sim.time
        pd = p0 + [0, 0, min(0.016, 0.016 * t / 0.8)]
        pose, tw = sim.platform_pose, sim.platform_twist
        f = np.concatenate([Kp * (pd - pose.translation) - Dp * tw[:3],
                            Kr * pin.log3(design.home.rotation @ pose.rotation.T) - Dr * tw[3:]])
        tau = joint_torques(design, pose, f) + dyn.gravity_torques(sim.q)
        sim.command_currents(tau / kt)
        sim.advance()
    tip = sim.platform_pose.act(np.array([0, 0, design.shapes.tool_length]))
    face = block.pose.translation[2]
    assert tip[2] - face > 0.008                                   # 8 mm into the hole
    clearance = block.hole_diameter / 2 - design.shapes.tool_radius
    assert np.hypot(tip[0], tip[1]) <= clearance + 2e-4            # centred by the walls
    assert sim.constraint_residual() < 1e-5
