"""The robot as a Pinocchio model: the URDF tree plus six 3D loop closures.

This is the one module that talks to Pinocchio's tree and constraint API (the
constraint API is marked as changing upstream).  The tree is the generated
``urs6.urdf``: six legs of three revolute joints (motor, twist, elbow) and the
platform on a free-flyer; the ball joint of leg i is the closure
``tip_i(q) = ball_i(q)`` between the distal tip frame and the C_i frame.

Configuration ``q`` (nq = 25) and velocity ``v`` (nv = 24) are Pinocchio's;
their layout is looked up by joint name (``motor_q``, ``platform_q``, ...),
never assumed.  The free-flyer velocity is Pinocchio's LOCAL twist of the
platform frame; :meth:`ClosedLoopModel.platform_v_from_twist` converts from the
base-frame twist ``[pdot, omega]`` of :mod:`urs6_pin.conventions`.
"""
from __future__ import annotations

import numpy as np
import pinocchio as pin

from .conventions import N_LEGS
from .design import Design
from .exceptions import InvalidInput
from .kinematics import as_pose, forward_kinematics, inverse_kinematics, joint_velocities, proximal_points
from .urdf import leg_joint_geometry, leg_names, urdf_string

__all__ = ["ClosedLoopModel", "STANDARD_GRAVITY"]

STANDARD_GRAVITY = 9.80665


class ClosedLoopModel:
    """Pinocchio tree + loop closures of a design.

    Attributes: ``model``/``data`` (pin), index arrays ``motor_q``, ``motor_v``,
    ``twist_q``, ``twist_v``, ``elbow_q``, ``elbow_v`` (6,) and slices
    ``platform_q`` (7) / ``platform_v`` (6); ``tip_frames``/``ball_frames``
    (frame ids); ``constraint_models``/``constraint_datas`` (StdVec of
    ``pin.RigidConstraintModel`` CONTACT_3D in LOCAL, for constraintDynamics;
    ``constraint_list``/``constraint_data_list`` hold the same as Python lists).
    The motor rotor inertia is in ``model.armature`` of the motor joints.
    """

    def __init__(self, design: Design, gravity=(0.0, 0.0, -STANDARD_GRAVITY)):
        self.design = design
        self.model = pin.buildModelFromXML(urdf_string(design))
        m = self.model
        names = [leg_names(i) for i in range(N_LEGS)]

        def idx(joint):
            jid = m.getJointId(joint)
            if jid >= m.njoints:
                raise InvalidInput(f"joint {joint!r} not in the model")
            return jid, m.joints[jid].idx_q, m.joints[jid].idx_v

        self.motor_joints, self.motor_q, self.motor_v = map(np.array, zip(*[idx(n["motor"]) for n in names]))
        _, self.twist_q, self.twist_v = map(np.array, zip(*[idx(n["twist"]) for n in names]))
        _, self.elbow_q, self.elbow_v = map(np.array, zip(*[idx(n["elbow"]) for n in names]))
        self.platform_joint, iq, iv = idx("platform_free")
        self.platform_q = slice(iq, iq + 7)
        self.platform_v = slice(iv, iv + 6)
        self.passive_v = np.sort(np.concatenate([self.twist_v, self.elbow_v]))
        self.tip_frames = [m.getFrameId(n["tip"]) for n in names]
        self.ball_frames = [m.getFrameId(n["ball"]) for n in names]
        arm = np.zeros(m.nv)
        arm[self.motor_v] = design.motor.rotor_inertia
        m.armature = arm
        self.set_gravity(gravity)
        self.data = m.createData()

        # Pinocchio's calls take StdVec containers, which hold copies of what is appended;
        # the Python lists reference the StdVec's own elements (iterating a StdVec is slow)
        self.constraint_models = pin.StdVec_RigidConstraintModel()
        for tip, ball in zip(self.tip_frames, self.ball_frames):
            ft, fb = m.frames[tip], m.frames[ball]
            self.constraint_models.append(pin.RigidConstraintModel(
                pin.ContactType.CONTACT_3D, m, ft.parentJoint, ft.placement, fb.parentJoint, fb.placement,
                pin.ReferenceFrame.LOCAL))
        self.constraint_datas = pin.StdVec_RigidConstraintData()
        for k in range(N_LEGS):
            self.constraint_datas.append(self.constraint_models[k].createData())
        self.constraint_list = [self.constraint_models[k] for k in range(N_LEGS)]
        self.constraint_data_list = [self.constraint_datas[k] for k in range(N_LEGS)]

        # selection of the motor velocities: S v = theta_dot
        self.S = np.zeros((N_LEGS, m.nv))
        self.S[np.arange(N_LEGS), self.motor_v] = 1.0

        # per-leg constants of the closed-form passive angles (urdf.leg_joint_geometry)
        geo = [leg_joint_geometry(design, i) for i in range(N_LEGS)]
        self._F = np.array([g[0] for g in geo])                  # (6, 3, 3) motor joint frames
        self._nr = np.array([g[2] for g in geo])                 # twist axes (yoke frame)
        self._e = np.array([g[5] for g in geo])                  # elbow axes at zero twist
        self._w = np.cross(self._nr, self._e)
        nd0 = np.array([g[4] for g in geo])
        self._phi0 = np.arctan2(np.linalg.norm(np.cross(self._nr, nd0), axis=1), (self._nr * nd0).sum(1))

    def set_baumgarte(self, kp: float, kd: float) -> None:
        """Baumgarte gains (1/s^2, 1/s) of the six closures in constraintDynamics."""
        bp = pin.BaumgarteCorrectorParameters(float(kp), float(kd))
        for cm in self.constraint_list:
            cm.setBaumgarteCorrectorParameters(bp)

    # --------------------------------------------------------------- gravity
    def set_gravity(self, gravity) -> None:
        """Gravity (3,), m/s^2, in the base frame (the base may be tilted)."""
        g = np.asarray(gravity, dtype=float)
        if g.shape != (3,) or not np.isfinite(g).all():
            raise InvalidInput(f"gravity must be 3 finite numbers (base frame, m/s^2), got {gravity!r}")
        self.model.gravity = pin.Motion(g, np.zeros(3))

    @property
    def gravity(self) -> np.ndarray:
        return self.model.gravity.linear.copy()

    # --------------------------------------------------------- configurations
    def passive_angles(self, theta: np.ndarray, c: np.ndarray):
        """Twist and elbow angles (6,), (6,) that take each distal tip to C_i.

        ``c`` (6, 3): the C_i in the base frame (consistent with theta: the
        IKP holds).  Closed form: in the yoke frame the distal direction is
        ``cos(phi) nr - sin(phi) cos(psi) w + sin(phi) sin(psi) e`` with
        ``phi = phi0 + elbow`` and ``psi`` the twist (``w = nr x e``)."""
        b = proximal_points(self.design, theta)
        ct, st = np.cos(theta), np.sin(theta)
        # world -> yoke frame: (F Rz(theta))^T x = Rz(-theta) F^T x
        x = np.einsum("nji,nj->ni", self._F, c - b)
        xl = np.column_stack([ct * x[:, 0] + st * x[:, 1], -st * x[:, 0] + ct * x[:, 1], x[:, 2]])
        tr = (xl * self._nr).sum(1)
        tw = (xl * self._w).sum(1)
        te = (xl * self._e).sum(1)
        phi = np.arctan2(np.hypot(tw, te), tr)
        return np.arctan2(te, -tw), phi - self._phi0

    def q_from_pose(self, pose, theta=None) -> np.ndarray:
        """Full closed-loop configuration (nq,) for a platform pose; theta
        defaults to the working-mode IKP."""
        pose = as_pose(pose)
        th = inverse_kinematics(self.design, pose) if theta is None else np.asarray(theta, dtype=float)
        c = self.design.c_platform @ pose.rotation.T + pose.translation
        psi, beta = self.passive_angles(th, c)
        q = pin.neutral(self.model)
        q[self.motor_q] = th
        q[self.twist_q] = psi
        q[self.elbow_q] = beta
        q[self.platform_q] = pin.SE3ToXYZQUAT(pose)
        return q

    def q_from_theta(self, theta, guess=None) -> np.ndarray:
        """Full configuration for motor angles (DKP, cold from home or from a guess pose)."""
        th = np.asarray(theta, dtype=float)
        return self.q_from_pose(forward_kinematics(self.design, th, guess), th)

    def platform_pose(self, q) -> pin.SE3:
        """Platform pose encoded in q."""
        return pin.XYZQUATToSE3(np.asarray(q)[self.platform_q])

    def theta(self, q) -> np.ndarray:
        return np.asarray(q)[self.motor_q].copy()

    # -------------------------------------------------------------- closures
    def check_on_loop(self, q, tol: float = 1e-4) -> np.ndarray:
        """Return q as an array if it is finite, of size nq and on the closed
        loop (every ball-joint gap below ``tol`` m); raise InvalidInput otherwise."""
        q = np.asarray(q, dtype=float)
        if q.shape != (self.model.nq,) or not np.isfinite(q).all():
            raise InvalidInput(f"q must be {self.model.nq} finite numbers, got shape {q.shape}")
        gap = np.abs(self.constraint_residual(q)).max()
        if not gap <= tol:
            raise InvalidInput(f"q is off the closed loop: a ball joint is open by {gap:.3g} m "
                               f"(> {tol:g} m); build q with q_from_pose or q_from_theta")
        return q

    def constraint_residual(self, q) -> np.ndarray:
        """(18,) tip_i - ball_i in the base frame, m (zero on the closed loop)."""
        m, d = self.model, self.data
        pin.framesForwardKinematics(m, d, q)
        return np.concatenate([d.oMf[t].translation - d.oMf[b].translation
                               for t, b in zip(self.tip_frames, self.ball_frames)])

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
