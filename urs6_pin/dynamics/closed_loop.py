"""The robot as a Pinocchio model: the URDF tree plus six 3D loop closures.

This is the one module that talks to Pinocchio's tree and constraint API (the
constraint API is marked as changing upstream).  The tree is the generated
``urs6.urdf``: six legs of three revolute joints (motor, spin, elbow) and the
platform on a free-flyer; the ball joint of leg i is the closure
``tip_i(q) = ball_i(q)`` between the distal tip frame and the C_i frame.

Configuration ``q`` (nq = 25) and velocity ``v`` (nv = 24) are Pinocchio's;
their layout is looked up by joint name (``motor_q``, ``platform_q``, ...),
never assumed.  The free-flyer velocity is Pinocchio's LOCAL twist of the
platform frame; :meth:`ClosedLoopModel.platform_v_from_twist` converts from the
base-frame twist ``[pdot, omega]`` of :mod:`urs6_pin.conventions`.

The free joint's origin is the home pose (see :mod:`urs6_pin.description.urdf`), so its
configuration ``q[platform_q]`` is the platform pose *relative to home*
(``home^-1 pose`` as ``[x y z qx qy qz qw]``) and ``pin.neutral(model)`` is
the assembled home pose.  Whoever builds or reads that part of ``q`` goes
through :meth:`ClosedLoopModel.platform_q_from_pose` and
:meth:`ClosedLoopModel.platform_pose`, never ``pin.SE3ToXYZQUAT`` directly.

Gravity is not part of the description: ``ClosedLoopModel.model`` has zero
gravity, and whoever computes dynamics (urs6_pin.dynamics.reference, .feedforward,
.sim) owns a copy of the model with its own gravity
(:meth:`ClosedLoopModel.dynamics_model`), set explicitly.

Sharing: parse the URDF once per design and hand the ``ClosedLoopModel`` to
every object of that design (``Feedforward(design, clm)``, ``MotorDynamics(design,
clm)``, ``Simulator(design, closed_loop=clm)``, ``RobotViewer(design,
closed_loop=clm)``, the controllers' ``closed_loop=``): they only read its tree
model and constants.  Its ``data`` and closure datas are scratch space that
each method call fills again; an owner that keeps scratch between calls, or
sets the closures' Baumgarte gains (the simulator), works on
:meth:`ClosedLoopModel.with_own_data`, which shares the parsed model and has
its own scratch.  :func:`shared_closed_loop` is the one check that a model
given to an object belongs to its design.
"""
from __future__ import annotations

import copy
import math
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from urs6_pin.conventions import GRAVITY_DOWN, N_LEGS, STANDARD_GRAVITY
from urs6_pin.description.urdf import leg_joint_geometry, leg_names, urdf_string
from urs6_pin.exceptions import InvalidInput, NoConvergence
from urs6_pin.inputs import as_float_array, as_pose
from urs6_pin.model.design import Design
from urs6_pin.model.kinematics import forward_kinematics, inverse_kinematics, joint_velocities, proximal_points

__all__ = ["ClosedLoopModel", "LegJointFrames", "OwnGravity", "STANDARD_GRAVITY", "gravity_motion", "shared_closed_loop"]


def gravity_motion(gravity) -> pin.Motion:
    """Gravity (3,), m/s^2, base frame, as the ``pin.Motion`` a model holds;
    InvalidInput unless 3 finite numbers."""
    g = as_float_array(gravity, "gravity", (3,), "3 numbers (base frame, m/s^2)")
    return pin.Motion(g, np.zeros(3))


def shared_closed_loop(design: Design, closed_loop: "ClosedLoopModel | None") -> "ClosedLoopModel":
    """``closed_loop`` if it was built for ``design`` (the same object: a
    Design compares by identity), a new :class:`ClosedLoopModel` of the design
    if None; InvalidInput otherwise (a model of another design would give
    silently wrong dynamics)."""
    if closed_loop is None:
        return ClosedLoopModel(design)
    if not isinstance(closed_loop, ClosedLoopModel):
        raise InvalidInput(f"closed_loop must be a ClosedLoopModel, got {type(closed_loop).__name__}")
    if closed_loop.design is not design:
        raise InvalidInput(f"closed_loop was built for another Design object than this one ({design.name!r}; "
                           "designs compare by identity, two loads of one file included): pass the "
                           "ClosedLoopModel(design) built from this very Design")
    return closed_loop


class OwnGravity:
    """A ``gravity`` property (3,), m/s^2, base frame, on the object's own
    ``self.model`` (a :meth:`ClosedLoopModel.dynamics_model` copy): for the
    owners of dynamics."""

    @property
    def gravity(self) -> np.ndarray:
        """Gravity (3,), m/s^2, base frame, of this object's dynamics."""
        return self.model.gravity.linear.copy()

    @gravity.setter
    def gravity(self, g) -> None:
        self.model.gravity = gravity_motion(g)


class LegJointFrames(NamedTuple):
    """The joint frames of the six legs (urdf.leg_joint_geometry), stacked:
    ``motor_frame`` (6, 3, 3) the motor joint frames at A_i (base frame, z =
    u_i); in each motor frame (the yoke frame at theta = 0): ``spin_axis``
    (6, 3) the U joint's second axis (along A_i B_i), ``elbow_axis`` (6, 3)
    the elbow axis at zero spin, ``spin_normal`` (6, 3) = spin_axis x
    elbow_axis; ``phi0`` (6,) the home angle between the spin axis and the
    distal link (rad)."""
    motor_frame: np.ndarray
    spin_axis: np.ndarray
    elbow_axis: np.ndarray
    spin_normal: np.ndarray
    phi0: np.ndarray


class ClosedLoopModel:
    """Pinocchio tree + loop closures of a design.

    Attributes: ``model``/``data`` (pin; kinematic calls; zero gravity), index
    arrays ``motor_q``, ``motor_v``, ``spin_q``, ``spin_v``, ``elbow_q``,
    ``elbow_v`` (6,) and slices ``platform_q`` (7) / ``platform_v`` (6);
    ``tip_frames``/``ball_frames`` (frame ids); ``constraint_models``/
    ``constraint_datas`` (StdVec of ``pin.RigidConstraintModel`` CONTACT_3D in
    LOCAL, for constraintDynamics; ``constraint_list``/``constraint_data_list``
    hold the same as Python lists); ``joint_frames`` (:class:`LegJointFrames`).
    The motor rotor inertia is in ``model.armature`` of the motor joints.
    """

    def __init__(self, design: Design):
        self.design = design
        self.model = pin.buildModelFromXML(urdf_string(design, exact=True))
        m = self.model
        names = [leg_names(i) for i in range(N_LEGS)]

        def idx(joint):
            jid = m.getJointId(joint)
            if jid >= m.njoints:
                raise InvalidInput(f"joint {joint!r} not in the model")
            return jid, m.joints[jid].idx_q, m.joints[jid].idx_v

        self.motor_joints, self.motor_q, self.motor_v = map(np.array, zip(*[idx(n["motor"]) for n in names]))
        _, self.spin_q, self.spin_v = map(np.array, zip(*[idx(n["spin"]) for n in names]))
        _, self.elbow_q, self.elbow_v = map(np.array, zip(*[idx(n["elbow"]) for n in names]))
        self.platform_joint, iq, iv = idx("platform_free")
        self.platform_q = slice(iq, iq + 7)
        self.platform_v = slice(iv, iv + 6)
        # the free joint's origin (the home pose, as the URDF places it) and its inverse
        self._ff_origin = pin.SE3(m.jointPlacements[self.platform_joint])
        self._ff_origin_inv = self._ff_origin.inverse()
        # a home without rotation (the usual case) is a translation: cheaper than an SE3 product (1.3 us)
        self._ff_shift = (np.concatenate([self._ff_origin.translation, np.zeros(4)])    # [x y z] of 7
                          if np.array_equal(self._ff_origin.rotation, np.eye(3)) else None)
        self.passive_v = np.sort(np.concatenate([self.spin_v, self.elbow_v]))
        self.tip_frames = [m.getFrameId(n["tip"]) for n in names]
        self.ball_frames = [m.getFrameId(n["ball"]) for n in names]
        arm = np.zeros(m.nv)
        arm[self.motor_v] = design.motor.rotor_inertia
        m.armature = arm
        m.gravity = pin.Motion.Zero()
        self._make_scratch()

        # selection of the motor velocities: S v = theta_dot
        self.S = np.zeros((N_LEGS, m.nv))
        self.S[np.arange(N_LEGS), self.motor_v] = 1.0

        # per-leg constants of the closed-form passive angles
        geo = [leg_joint_geometry(design, i) for i in range(N_LEGS)]
        spin_axis = np.array([g.spin_axis for g in geo])
        elbow_axis = np.array([g.elbow_axis for g in geo])
        nd0 = np.array([g.distal_axis for g in geo])
        self.joint_frames = LegJointFrames(
            motor_frame=np.array([g.motor_frame for g in geo]), spin_axis=spin_axis, elbow_axis=elbow_axis,
            spin_normal=np.cross(spin_axis, elbow_axis),
            phi0=np.arctan2(np.linalg.norm(np.cross(spin_axis, nd0), axis=1), (spin_axis * nd0).sum(1)))
        for a in self.joint_frames:
            a.setflags(write=False)

    def _make_scratch(self) -> None:
        """This object's own ``data`` and closures (models with their Baumgarte
        gains, and their datas)."""
        vars(self).update(self._new_scratch())

    def _new_scratch(self) -> dict:
        """A new ``data`` and new closures (models and datas) for this tree
        model and frames, by attribute name."""
        m = self.model
        s = {"data": m.createData()}
        # Pinocchio's calls take StdVec containers, which hold copies of what is appended;
        # the Python lists reference the StdVec's own elements (iterating a StdVec is slow)
        models = s["constraint_models"] = pin.StdVec_RigidConstraintModel()
        for tip, ball in zip(self.tip_frames, self.ball_frames):
            ft, fb = m.frames[tip], m.frames[ball]
            models.append(pin.RigidConstraintModel(
                pin.ContactType.CONTACT_3D, m, ft.parentJoint, ft.placement, fb.parentJoint, fb.placement,
                pin.ReferenceFrame.LOCAL))
        datas = s["constraint_datas"] = pin.StdVec_RigidConstraintData()
        for k in range(N_LEGS):
            datas.append(models[k].createData())
        s["constraint_list"] = [models[k] for k in range(N_LEGS)]
        s["constraint_data_list"] = [datas[k] for k in range(N_LEGS)]
        s["_closure_pairs"] = list(zip(s["constraint_list"], s["constraint_data_list"]))
        return s

    def with_own_data(self) -> "ClosedLoopModel":
        """A ClosedLoopModel of the same design that shares this one's parsed
        tree model and constants (nothing is parsed again: about 0.2 ms against
        20 ms) and has its own scratch: ``data``, the closures' models (their
        Baumgarte gains are its own) and datas.  For an owner that keeps
        scratch between calls or changes the closures (the simulator)."""
        other = copy.copy(self)
        vars(other).update(self._new_scratch())        # the same tree model and frames: its own scratch
        return other

    def dynamics_model(self, gravity=GRAVITY_DOWN) -> pin.Model:
        """A copy of the tree model (rotor inertia as armature) with its own
        ``gravity`` (3,), m/s^2, base frame: for an owner of dynamics."""
        m = pin.Model(self.model)
        m.gravity = gravity_motion(gravity)
        return m

    def set_baumgarte(self, kp: float, kd: float) -> None:
        """Baumgarte gains (1/s^2, 1/s) of the six closures in constraintDynamics."""
        bp = pin.BaumgarteCorrectorParameters(float(kp), float(kd))
        for cm in self.constraint_list:
            cm.setBaumgarteCorrectorParameters(bp)

    # --------------------------------------------------------- configurations
    def passive_angles(self, theta: np.ndarray, c: np.ndarray):
        """Twist and elbow angles (6,), (6,) that take each distal tip to C_i.

        ``c`` (6, 3): the C_i in the base frame (consistent with theta: the
        IKP holds).  Closed form: in the yoke frame the distal direction is
        ``cos(phi) n - sin(phi) cos(psi) w + sin(phi) sin(psi) e`` with
        ``phi = phi0 + elbow``, ``psi`` the spin, ``n`` the spin axis, ``e``
        the elbow axis at zero spin and ``w = n x e``."""
        jf = self.joint_frames
        b = proximal_points(self.design, theta)
        ct, st = np.cos(theta), np.sin(theta)
        # world -> yoke frame: (F Rz(theta))^T x = Rz(-theta) F^T x
        x = np.einsum("nji,nj->ni", jf.motor_frame, c - b)
        xl = np.column_stack([ct * x[:, 0] + st * x[:, 1], -st * x[:, 0] + ct * x[:, 1], x[:, 2]])
        tr = (xl * jf.spin_axis).sum(1)
        tw = (xl * jf.spin_normal).sum(1)
        te = (xl * jf.elbow_axis).sum(1)
        phi = np.arctan2(np.hypot(tw, te), tr)
        return np.arctan2(te, -tw), phi - jf.phi0

    def q_from_pose(self, pose, theta=None) -> np.ndarray:
        """Full closed-loop configuration (nq,) for a platform pose; theta
        defaults to the working-mode IKP."""
        pose = as_pose(pose)
        th = inverse_kinematics(self.design, pose) if theta is None else np.asarray(theta, dtype=float)
        c = self.design.c_platform @ pose.rotation.T + pose.translation
        psi, beta = self.passive_angles(th, c)
        q = pin.neutral(self.model)
        q[self.motor_q] = th
        q[self.spin_q] = psi
        q[self.elbow_q] = beta
        q[self.platform_q] = self.platform_q_from_pose(pose)
        return q

    def q_from_theta(self, theta, guess=None) -> np.ndarray:
        """Full configuration for motor angles (DKP, cold from home or from a guess pose)."""
        th = np.asarray(theta, dtype=float)
        return self.q_from_pose(forward_kinematics(self.design, th, guess), th)

    def platform_q_from_pose(self, pose) -> np.ndarray:
        """The free joint's configuration (7,) ``[x y z qx qy qz qw]`` that puts
        the platform at ``pose`` (platform frame in the base frame): the pose
        relative to the joint's origin, the home pose.  Write it into
        ``q[platform_q]``."""
        if not isinstance(pose, pin.SE3):
            pose = as_pose(pose)
        if self._ff_shift is None:
            return pin.SE3ToXYZQUAT(self._ff_origin_inv * pose)
        return pin.SE3ToXYZQUAT(pose) - self._ff_shift

    def platform_pose(self, q) -> pin.SE3:
        """Platform pose (base frame) encoded in a configuration ``q`` (nq,):
        the inverse of :meth:`platform_q_from_pose`."""
        if self._ff_shift is None:
            return self._ff_origin * pin.XYZQUATToSE3(np.asarray(q)[self.platform_q])
        return pin.XYZQUATToSE3(np.asarray(q)[self.platform_q] + self._ff_shift)

    def theta(self, q) -> np.ndarray:
        return np.asarray(q)[self.motor_q].copy()

    # -------------------------------------------------------------- closures
    def check_on_loop(self, q, tol: float = 1e-4) -> np.ndarray:
        """Return q as an array if it is finite, of size nq and on the closed
        loop (every ball-joint gap below ``tol`` m); raise InvalidInput otherwise."""
        q = np.asarray(q, dtype=float)
        if q.shape != (self.model.nq,) or not np.isfinite(q).all():
            raise InvalidInput(f"q must be {self.model.nq} finite numbers, got shape {q.shape}")
        gap = self.closure_gap(q)
        if not gap <= tol:
            raise InvalidInput(f"q is off the closed loop: a ball joint is open by {gap:.3g} m "
                               f"(> {tol:g} m); build q with q_from_pose or q_from_theta")
        return q

    def closure_gap(self, q=None) -> float:
        """The largest ball-joint gap, m: ``max_i |tip_i - ball_i|`` at ``q``
        (a distance, the same in every frame), from the closures' own
        ``RigidConstraintModel.calc``, three times cheaper than
        :meth:`constraint_residual` (which gives the vector).  ``q=None``
        reads the closures as the last ``constraintDynamics`` (or ``calc``)
        left them in ``constraint_datas``.  A non-finite state gives inf."""
        if q is not None:
            m, d = self.model, self.data
            pin.forwardKinematics(m, d, q)
            for cm, cd in self._closure_pairs:
                cm.calc(m, d, cd)
        squares = []
        for cd in self.constraint_data_list:
            x, y, z = cd.c1Mc2.translation.tolist()
            squares.append(x * x + y * y + z * z)
        if not math.isfinite(sum(squares)):         # a NaN anywhere is an open loop, never a small gap
            return math.inf
        return math.sqrt(max(squares))

    def constraint_residual(self, q) -> np.ndarray:
        """(18,) tip_i - ball_i in the base frame, m (zero on the closed loop)."""
        pin.framesForwardKinematics(self.model, self.data, q)
        oMf = self.data.oMf
        return (np.concatenate([oMf[t].translation for t in self.tip_frames])
                - np.concatenate([oMf[b].translation for b in self.ball_frames]))

    def project(self, q, v, *, locked=(), tol: float = 1e-12, max_iter: int = 20):
        """(q, v) moved onto the closed loop: the nearest configuration in the
        kinetic metric (Gauss-Newton, every joint but the ``locked`` ones (v
        indices, e.g. motors held by their end stops) free to move, so that it
        exists near a serial singularity too, where a DKP from fixed motor
        angles has no solution) and the velocity with its constraint-violating
        part removed in the same metric (what impulses at the ball joints
        would do).  Raises :class:`~urs6_pin.exceptions.NoConvergence` if the
        gap does not close."""
        m, d = self.model, self.data
        q = np.array(q, dtype=float)
        v = np.array(v, dtype=float)
        free = np.setdiff1d(np.arange(m.nv), np.asarray(locked, dtype=int))
        dq = np.zeros(m.nv)
        for it in range(max_iter + 1):
            r = self.constraint_residual(q)
            Jc = self.constraint_jacobian(q)[:, free]
            M = pin.crba(m, d, q)
            M = (np.triu(M) + np.triu(M, 1).T)[np.ix_(free, free)]
            MiJt = np.linalg.solve(M, Jc.T)
            gap = float(np.abs(r).max())
            if gap <= tol:
                break
            if it == max_iter or not np.isfinite(gap):
                raise NoConvergence(f"projection onto the closed loop stalled: gap {gap:.3g} m after {it} "
                                    "iterations", it, gap)
            dq[free] = -MiJt @ np.linalg.solve(Jc @ MiJt, r)
            q = pin.integrate(m, q, dq)
        v[free] -= MiJt @ np.linalg.solve(Jc @ MiJt, Jc @ v[free])
        return q, v

    def constraint_jacobian(self, q) -> np.ndarray:
        """(18, nv): d(tip_i - ball_i)/dt = Jc v, base-frame axes."""
        m, d = self.model, self.data
        pin.computeJointJacobians(m, d, q)
        pin.updateFramePlacements(m, d)
        W = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        return np.vstack([pin.getFrameJacobian(m, d, t, W)[:3] - pin.getFrameJacobian(m, d, b, W)[:3]
                          for t, b in zip(self.tip_frames, self.ball_frames)])

    def constraint_drift(self, q, v) -> np.ndarray:
        """(18,) gamma = dJc/dt v: the closures' acceleration at zero joint
        acceleration, so that Jc a + gamma = 0 on the loop."""
        m, d = self.model, self.data
        pin.forwardKinematics(m, d, q, v, np.zeros(m.nv))
        pin.updateFramePlacements(m, d)
        W = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        return np.concatenate([pin.getFrameClassicalAcceleration(m, d, t, W).linear
                               - pin.getFrameClassicalAcceleration(m, d, b, W).linear
                               for t, b in zip(self.tip_frames, self.ball_frames)])

    def velocity_map(self, q) -> np.ndarray:
        """G (nv, 6) with v = G theta_dot on the closed loop: [Jc; S] G = [0; I]."""
        A = np.vstack([self.constraint_jacobian(q), self.S])
        rhs = np.zeros((self.model.nv, N_LEGS))
        rhs[-N_LEGS:] = np.eye(N_LEGS)
        return np.linalg.solve(A, rhs)

    # ------------------------------------------------------ twists and v
    def platform_v_from_twist(self, pose: pin.SE3, twist) -> np.ndarray:
        """Free-flyer velocity (6,) (Pinocchio LOCAL) from the base-frame twist [pdot, omega]."""
        R = pose.rotation
        return np.concatenate([R.T @ twist[:3], R.T @ twist[3:]])

    def twist_from_platform_v(self, pose: pin.SE3, vff) -> np.ndarray:
        """Base-frame twist [pdot, omega] from the free-flyer velocity (LOCAL)."""
        R = pose.rotation
        return np.concatenate([R @ vff[:3], R @ vff[3:]])

    def v_from_twist(self, q, twist) -> np.ndarray:
        """Full v (nv,) on the loop for a platform twist [pdot, omega] (base frame)."""
        pose = self.platform_pose(q)
        thd = joint_velocities(self.design, pose, twist, self.theta(q))
        return self.velocity_map(q) @ thd
