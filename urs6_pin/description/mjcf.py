"""MJCF (MuJoCo) twin of the robot, generated from a :class:`~urs6_pin.model.design.Design`.

The twin mirrors :mod:`urs6_pin.description.urdf` one to one, so that MuJoCo and the
Pinocchio :class:`~urs6_pin.dynamics.closed_loop.ClosedLoopModel` simulate the same
rigid-body system::

    worldbody
      platform  (freejoint platform_free; body frame = platform frame P, placed at
                 the home pose, so qpos0 is home; sites legN_ball at C_i)
      legN_yoke     (at A_i, axes F_i of leg_frames.leg_joint_geometry; hinge legN_motor about z)
        legN_proximal (hinge legN_spin about A_i B_i)
          legN_distal   (at B_i; hinge legN_elbow about the home leg-plane normal;
                         site legN_tip at the distal tip)
    equality  connect legN_ball_joint: site1 legN_tip, site2 legN_ball (the two sites coincide)
    actuator  motor legN_motor on joint legN_motor, gear 1 (ctrl = torque, Nm)

Each closure names its two sites, so a wrong site reads as a residual: an
anchor computed from qpos0 would read zero whatever it is.  The bodies carry
the geoms of :mod:`urs6_pin.description.parts` (the parts the URDF's visual and collision
elements describe; capsules are MJCF capsules) with their materials' colours;
the base's parts are world geoms.

Same joint names, axes, positions and zero configuration (home) as the URDF;
same masses, centres of mass and inertias (``fullinertia`` in the body frame,
taken from the same numbers as the URDF ``<inertial>``); the motor rotor inertia
is the ``armature`` of the motor joints (Pinocchio: ``model.armature``).  Joint
damping and friction are off unless ``friction=True``; contacts are disabled
(the geoms are visual only); gravity is ``gravity`` (base frame, m/s^2).

MuJoCo's equality constraints are soft: ``eq_solref`` (time constant s, damping
ratio) and ``eq_solimp`` set how stiff.  The impedance is capped by MuJoCo at
0.9999, so MuJoCo's constraint-space acceleration keeps a fraction ~1e-4 of the
unconstrained one: expect relative differences of 1e-4 to a few 1e-3 in
instantaneous accelerations against Pinocchio's rigid ``constraintDynamics``
(a constraint-force error only; trajectories agree far better, see
tests/test_mujoco_twin.py).  MuJoCo >= 3.7 is needed for the twin to match:
earlier versions omit the J_dot v term of connect constraints.  The default
integrator is RK4: ``implicitfast``/``Euler`` are first order (at 1 ms, over a
0.2 s free fall, 4e-3 rad of motor-angle error against 5e-8 rad for RK4).

State maps (:class:`StateMap`), looked up by joint name, verified for MuJoCo
4.0.1 (tests/test_mujoco_twin.py checks them by finite differences):

* revolute joints: the same angle (rad) and rate (rad/s) in both;
* free joint: Pinocchio ``q = [x y z qx qy qz qw]`` the platform pose relative to
  home (:meth:`~urs6_pin.dynamics.closed_loop.ClosedLoopModel.platform_q_from_pose`),
  ``v = [v_P, omega]`` both in the platform (LOCAL) frame; MuJoCo ``qpos = [x y z
  qw qx qy qz]`` the platform pose in the world (= base) frame,
  ``qvel = [v_P in the world frame, omega in the body (local) frame]``.  Hence
  ``qvel_lin = R v_lin``, ``qvel_ang = v_ang``, and for accelerations
  ``qacc_lin = R (a_lin + omega x v_lin)``, ``qacc_ang = a_ang``.

Numbers are written by the rule of :mod:`urs6_pin.description.formatting`
(the same bytes on every machine; ``exact=True`` for a twin compiled in memory
that matches the Pinocchio model to the last bit).

This module does not import ``mujoco``: generating the text needs nothing, and
the :class:`StateMap` only reads a compiled ``mujoco.MjModel`` it is given.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin

from urs6_pin.conventions import N_LEGS, STANDARD_GRAVITY
from urs6_pin.description.formatting import EXACT_FORMAT, FILE_FORMAT, NumberFormat
from urs6_pin.description.leg_frames import leg_joint_geometry, leg_names
from urs6_pin.description.parts import MATERIALS, Part, robot_parts
from urs6_pin.description.urdf import elbow_joint_limits, slender_inertia
from urs6_pin.model.design import Design

__all__ = ["mjcf_string", "write_mjcf", "StateMap", "MJCF_NAME", "DEFAULT_TIMESTEP", "DEFAULT_EQ_SOLREF",
           "DEFAULT_EQ_SOLIMP", "equality_names"]

MJCF_NAME = "urs6.xml"
DEFAULT_TIMESTEP = 1e-4                       # s
DEFAULT_EQ_SOLREF = (2e-4, 1.0)               # (time constant s, damping ratio): stiff, >= 2 timesteps
DEFAULT_EQ_SOLIMP = (0.9999, 0.9999, 0.001, 0.5, 2.0)   # impedance at MuJoCo's maximum 0.9999


def equality_names(i: int) -> str:
    """Name of the connect (ball-joint) equality of leg i (0-based)."""
    return f"leg{i + 1}_ball_joint"


def _inertial(f: NumberFormat, mass: float, com: np.ndarray, I: np.ndarray, indent: str) -> str:
    # MuJoCo's fullinertia order is ixx iyy izz ixy ixz iyz (body frame, about the com)
    full = [I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]]
    return f'{indent}<inertial pos="{f.numbers(com)}" mass="{f.number(mass)}" fullinertia="{f.numbers(full)}"/>\n'


def _geom(f: NumberFormat, p: Part, indent: str) -> str:
    """The MJCF geom of a part (in its body's frame = the URDF link frame)."""
    if p.kind in ("capsule", "cylinder"):
        size = f.numbers([p.size[0], 0.5 * p.size[1]])              # radius, half-length
    elif p.kind == "box":
        size = f.numbers(0.5 * np.asarray(p.size))                  # half-sides
    else:                                                           # pragma: no cover
        raise ValueError(f"unknown shape kind {p.kind!r}")
    return (f'{indent}<geom name="{p.name}" type="{p.kind}" size="{size}" '
            f'pos="{f.numbers(p.placement.translation)}" quat="{f.quaternion_wxyz(p.placement.rotation)}" '
            f'rgba="{f.numbers(MATERIALS[p.material])}"/>\n')


def mjcf_string(design: Design, *, gravity=(0.0, 0.0, -STANDARD_GRAVITY), timestep: float = DEFAULT_TIMESTEP,
                integrator: str = "RK4", eq_solref=DEFAULT_EQ_SOLREF, eq_solimp=DEFAULT_EQ_SOLIMP,
                friction: bool = False, limits: bool = True, tolerance: float = 1e-12, exact: bool = False) -> str:
    """The MJCF text of a design: with the default options, the file ``urs6
    urdf`` writes, the same bytes on every machine (numbers by the rule of
    :mod:`urs6_pin.description.formatting`: 12 significant digits, 0 below
    1e-12; the options ``timestep``, ``tolerance``, ``eq_solref`` and
    ``eq_solimp`` are written as given, never set to 0).

    ``gravity`` (3,) m/s^2 in the base frame (= MuJoCo world frame);
    ``timestep`` s; ``integrator`` one of MuJoCo's (``RK4``, ``implicitfast``,
    ``Euler``, ...); ``eq_solref``/``eq_solimp`` the softness of the six ball
    joints; ``friction`` adds the design's motor viscous friction (``damping``,
    Nm s/rad) and Coulomb friction (``frictionloss``, Nm; MuJoCo's soft dry
    friction constraint, not a sign() law) on the motor joints; ``limits``
    writes the joint ranges (MuJoCo enforces them as limit constraints,
    Pinocchio's dynamics does not); ``tolerance`` the Newton solver's;
    ``exact``: every number as the double it is (``repr``), for a twin
    compiled in memory that matches the design (and
    ``urdf_string(design, exact=True)``) to the last bit rather than to 1e-12."""
    f = EXACT_FORMAT if exact else FILE_FORMAT
    n, ns = f.number, f.numbers
    g = np.asarray(gravity, dtype=float)
    by_link: dict[str, list[Part]] = {}
    for p in robot_parts(design):
        by_link.setdefault(p.link, []).append(p)

    def geoms(link: str, indent: str) -> str:
        return "".join(_geom(f, p, indent) for p in by_link.get(link, []))

    out = [f'<!-- Generated from {Path(design.source).name} by urs6_pin.description.mjcf; do not edit: run `urs6 urdf`.\n'
           '     MuJoCo twin of urs6.urdf: same tree, joint names, frames, inertias and parts; the six ball joints\n'
           '     are connect equalities between named sites; SI units (m, kg, s, rad, N, Nm). -->\n'
           '<mujoco model="urs6">\n'
           '  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>\n'
           f'  <option timestep="{n(timestep, 0.0)}" gravity="{ns(g)}" integrator="{integrator}" solver="Newton"\n'
           f'          jacobian="dense" tolerance="{n(tolerance, 0.0)}" iterations="100" ls_iterations="50">\n'
           '    <flag contact="disable"/>\n'
           '  </option>\n'
           '  <default>\n'
           '    <geom contype="0" conaffinity="0" group="1"/>\n'
           '    <site group="2" size="0.004"/>\n'
           '  </default>\n'
           '  <worldbody>\n' + geoms("base", "    ")]
    # platform: body frame = platform frame (origin P), at the home pose so that qpos0 = home
    home = design.home
    out.append(f'    <body name="platform" pos="{ns(home.translation)}" quat="{f.quaternion_wxyz(home.rotation)}">\n'
               '      <freejoint name="platform_free"/>\n'
               + _inertial(f, design.platform_mass, design.platform_com, design.platform_inertia, "      ")
               + geoms("platform", "      "))
    for i in range(N_LEGS):
        nm = leg_names(i)
        out.append(f'      <site name="{nm["ball"]}" pos="{ns(design.c_platform[i])}"/>\n')
    out.append('    </body>\n')
    arm = design.motor.rotor_inertia
    fr = (f' damping="{n(design.motor.viscous_friction)}" frictionloss="{n(design.motor.coulomb_friction)}"'
          if friction else '')
    for i in range(N_LEGS):
        nm = leg_names(i)
        F, r_loc, nr, d_loc, nd, e = leg_joint_geometry(design, i)
        lo, hi = design.limits.theta[i]
        slo, shi = design.limits.spin
        elo, ehi = elbow_joint_limits(design, i)
        rng = (lambda a, b: f' range="{n(a)} {n(b)}"') if limits else (lambda a, b: '')
        pr, di = design.proximal, design.distal
        out.append(
            f'    <!-- leg {i + 1} -->\n'
            f'    <body name="{nm["yoke"]}" pos="{ns(design.a[i])}" quat="{f.quaternion_wxyz(F)}">\n'
            f'      <joint name="{nm["motor"]}" type="hinge" axis="0 0 1"{rng(lo, hi)} armature="{n(arm)}"{fr}/>\n'
            + _inertial(f, design.yoke.mass, np.zeros(3), design.yoke.transverse * np.eye(3), "      ")
            + geoms(nm["yoke"], "      ")
            + f'      <body name="{nm["proximal"]}">\n'
            f'        <joint name="{nm["spin"]}" type="hinge" axis="{ns(nr)}"{rng(slo, shi)}/>\n'
            + _inertial(f, pr.mass, pr.com_fraction * r_loc, slender_inertia(pr, nr), "        ")
            + geoms(nm["proximal"], "        ") +
            f'        <body name="{nm["distal"]}" pos="{ns(r_loc)}">\n'
            f'          <joint name="{nm["elbow"]}" type="hinge" axis="{ns(e)}"{rng(elo, ehi)}/>\n'
            + _inertial(f, di.mass, di.com_fraction * d_loc, slender_inertia(di, nd), "          ")
            + geoms(nm["distal"], "          ")
            + f'          <site name="{nm["tip"]}" pos="{ns(d_loc)}"/>\n'
            '        </body>\n      </body>\n    </body>\n')
    out.append('  </worldbody>\n  <equality>\n')
    sref, simp = ns(eq_solref, 0.0), ns(eq_solimp, 0.0)          # settings: as given
    for i in range(N_LEGS):
        nm = leg_names(i)
        out.append(f'    <connect name="{equality_names(i)}" site1="{nm["tip"]}" site2="{nm["ball"]}" '
                   f'solref="{sref}" solimp="{simp}"/>\n')
    out.append('  </equality>\n  <actuator>\n')
    tp = design.motor.peak_torque
    for i in range(N_LEGS):
        nm = leg_names(i)
        out.append(f'    <motor name="{nm["motor"]}" joint="{nm["motor"]}" gear="1" ctrlrange="{n(-tp)} {n(tp)}"/>\n')
    out.append('  </actuator>\n</mujoco>\n')
    return "".join(out)


def write_mjcf(design: Design, path, **options) -> Path:
    """Write :func:`mjcf_string` (same keyword options) to ``path`` (a file,
    or a folder to put ``urs6.xml`` in); returns the file written."""
    path = Path(path)
    if path.is_dir():
        path = path / MJCF_NAME
    path.write_text(mjcf_string(design, **options))
    return path


class StateMap:
    """Maps between the Pinocchio state of a
    :class:`~urs6_pin.dynamics.closed_loop.ClosedLoopModel` (``q`` (25,), ``v`` (24,),
    ``a`` (24,)) and MuJoCo's ``qpos`` (nq,), ``qvel``/``qacc`` (nv,) of the
    twin, joint by joint, indices looked up by name in both models.

    ``clm``: the ClosedLoopModel; ``mj_model``: a compiled ``mujoco.MjModel``
    of :func:`mjcf_string` for the same design.  Units: rad, rad/s, rad/s^2, m,
    m/s, m/s^2.  Frames: see the module docstring."""

    def __init__(self, clm, mj_model):
        self.clm = clm
        pm = clm.model
        self.nq, self.nv = mj_model.nq, mj_model.nv
        pin_q, pin_v, mj_q, mj_v = [], [], [], []
        for i in range(N_LEGS):
            n = leg_names(i)
            for key in ("motor", "spin", "elbow"):
                jp = pm.joints[pm.getJointId(n[key])]
                jm = mj_model.joint(n[key])
                pin_q.append(jp.idx_q)
                pin_v.append(jp.idx_v)
                mj_q.append(int(jm.qposadr[0]))
                mj_v.append(int(jm.dofadr[0]))
        self.pin_q, self.pin_v = np.array(pin_q), np.array(pin_v)     # revolute joints, Pinocchio
        self.mj_q, self.mj_v = np.array(mj_q), np.array(mj_v)         # the same joints, MuJoCo
        jf = mj_model.joint("platform_free")
        a, b = int(jf.qposadr[0]), int(jf.dofadr[0])
        self.mj_pos, self.mj_quat = slice(a, a + 3), slice(a + 3, a + 7)
        self.mj_lin, self.mj_ang = slice(b, b + 3), slice(b + 3, b + 6)
        self.pin_ff_q, self.pin_ff_v = clm.platform_q, clm.platform_v
        iv = clm.platform_v.start
        self.pin_lin, self.pin_ang = slice(iv, iv + 3), slice(iv + 3, iv + 6)
        self.mj_motor_q = np.array([int(mj_model.joint(leg_names(i)["motor"]).qposadr[0]) for i in range(N_LEGS)])
        self.mj_motor_v = np.array([int(mj_model.joint(leg_names(i)["motor"]).dofadr[0]) for i in range(N_LEGS)])
        self.actuators = np.array([mj_model.actuator(leg_names(i)["motor"]).id for i in range(N_LEGS)])

    # ------------------------------------------------------------- helpers
    def platform_rotation_pin(self, q) -> np.ndarray:
        """Platform rotation (3, 3), base frame, in a Pinocchio q."""
        return self.clm.platform_pose(q).rotation

    def platform_rotation_mj(self, qpos) -> np.ndarray:
        """Platform rotation (3, 3) in a MuJoCo qpos."""
        w, x, y, z = np.asarray(qpos)[self.mj_quat]
        return pin.Quaternion(w, x, y, z).normalized().toRotationMatrix()

    # ------------------------------------------------------- Pinocchio -> MuJoCo
    def qpos_from_q(self, q) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        qpos = np.zeros(self.nq)
        qpos[self.mj_q] = q[self.pin_q]
        pose = self.clm.platform_pose(q)
        qpos[self.mj_pos] = pose.translation
        x, y, z, w = pin.Quaternion(pose.rotation).normalized().coeffs()
        qpos[self.mj_quat] = [w, x, y, z]
        return qpos

    def qvel_from_v(self, q, v) -> np.ndarray:
        v = np.asarray(v, dtype=float)
        qvel = np.zeros(self.nv)
        qvel[self.mj_v] = v[self.pin_v]
        qvel[self.mj_lin] = self.platform_rotation_pin(q) @ v[self.pin_lin]
        qvel[self.mj_ang] = v[self.pin_ang]
        return qvel

    def qacc_from_a(self, q, v, a) -> np.ndarray:
        v, a = np.asarray(v, dtype=float), np.asarray(a, dtype=float)
        qacc = np.zeros(self.nv)
        qacc[self.mj_v] = a[self.pin_v]
        qacc[self.mj_lin] = self.platform_rotation_pin(q) @ (a[self.pin_lin] + np.cross(v[self.pin_ang], v[self.pin_lin]))
        qacc[self.mj_ang] = a[self.pin_ang]
        return qacc

    # ------------------------------------------------------- MuJoCo -> Pinocchio
    def q_from_qpos(self, qpos) -> np.ndarray:
        qpos = np.asarray(qpos, dtype=float)
        q = pin.neutral(self.clm.model)
        q[self.pin_q] = qpos[self.mj_q]
        q[self.pin_ff_q] = self.clm.platform_q_from_pose(pin.SE3(self.platform_rotation_mj(qpos), qpos[self.mj_pos]))
        return q

    def v_from_qvel(self, qpos, qvel) -> np.ndarray:
        qvel = np.asarray(qvel, dtype=float)
        v = np.zeros(self.clm.model.nv)
        v[self.pin_v] = qvel[self.mj_v]
        v[self.pin_lin] = self.platform_rotation_mj(qpos).T @ qvel[self.mj_lin]
        v[self.pin_ang] = qvel[self.mj_ang]
        return v

    def a_from_qacc(self, qpos, qvel, qacc) -> np.ndarray:
        qvel, qacc = np.asarray(qvel, dtype=float), np.asarray(qacc, dtype=float)
        R = self.platform_rotation_mj(qpos)
        a = np.zeros(self.clm.model.nv)
        a[self.pin_v] = qacc[self.mj_v]
        w = qvel[self.mj_ang]
        v_lin = R.T @ qvel[self.mj_lin]
        a[self.pin_lin] = R.T @ qacc[self.mj_lin] - np.cross(w, v_lin)
        a[self.pin_ang] = qacc[self.mj_ang]
        return a

    def ctrl_from_torques(self, tau) -> np.ndarray:
        """MuJoCo ``ctrl`` (nu,) from motor torques (6,), Nm, leg order (gear 1)."""
        ctrl = np.zeros(len(self.actuators))
        ctrl[self.actuators] = np.asarray(tau, dtype=float)
        return ctrl
