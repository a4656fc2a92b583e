"""Dynamics mapped to the six motors.

On the closed loop, ``v = G theta_dot`` and ``a = G theta_ddot + a_bias`` (see
:class:`~urs6_pin.dynamics.closed_loop.ClosedLoopModel`), so the motor torques are

    tau = M(theta) theta_ddot + C(theta, theta_dot) theta_dot + g(theta) + tau_friction(theta_dot)

with ``M = G^T M_tree G`` (motor rotor inertia included as armature),
``C theta_dot + g = G^T rnea(q, v, a_bias)``, ``g = G^T rnea(q, 0, 0)`` and
viscous plus Coulomb friction at the motor joints.  The inverse dynamics solves
``[S^T  Jc^T] [tau; lambda] = rnea(q, v, a) - J_P^T w_ext`` (Pinocchio's
convention ``M a + nle = tau + Jc^T lambda``), which also gives the closure
forces ``lambda_i`` (force on the distal tip of leg i from the platform, base
frame, N).

Signs: ``g(theta)`` is the motor torque that holds the robot against gravity
(``+dV/dtheta``, V the potential energy).  ``w_ext = [force, moment about P]``
(base frame) is the ``external_wrench``: the environment's wrench on the
platform (a person pushing it, a load), as :mod:`urs6_pin.conventions` says.

Gravity (3,), m/s^2, base frame, is the one this object was given
(``MotorDynamics(design, gravity=...)``, or the :attr:`MotorDynamics.gravity`
setter); it lives on the object's own copy of the tree model, never on a
model shared with others.  Friction is :func:`urs6_pin.dynamics.friction.motor_friction`.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np
import pinocchio as pin

from urs6_pin.conventions import GRAVITY_DOWN, N_LEGS
from urs6_pin.dynamics.closed_loop import ClosedLoopModel, OwnGravity, shared_closed_loop
from urs6_pin.dynamics.friction import motor_friction
from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import as_float_array, as_pose, vector6
from urs6_pin.model.design import Design
from urs6_pin.model.kinematics import inverse_kinematics, joint_accelerations

__all__ = ["MotorDynamics", "InverseDynamicsResult", "TreeState"]


class TreeState(NamedTuple):
    """Full tree state on the closed loop: q (nq,), v (nv,), a (nv,)."""
    q: np.ndarray
    v: np.ndarray
    a: np.ndarray


class InverseDynamicsResult(NamedTuple):
    """Motor torques (6,), Nm, friction included, and closure forces (6, 3), N
    (on each distal tip from the platform, base frame)."""
    torques: np.ndarray
    closure_forces: np.ndarray


class MotorDynamics(OwnGravity):
    """Motor-space dynamics of a design, on a :class:`ClosedLoopModel`
    (``closed_loop``: the design's, to share; built when None)."""

    def __init__(self, design: Design, closed_loop: ClosedLoopModel | None = None, gravity=GRAVITY_DOWN):
        self.design = design
        self.clm = shared_closed_loop(design, closed_loop)    # shared: its calls refill its scratch each time
        self.model = self.clm.dynamics_model(gravity)         # our own copy: its gravity is ours
        self.data = self.model.createData()
        self._ST = self.clm.S.T


    # ----------------------------------------------------------- kinematics
    def tree_state(self, pose, twist=None, twist_dot=None) -> TreeState:
        """q, v, a of the tree for a platform pose, twist [pdot, omega] and
        twist derivative [pddot, omegadot] (base frame; zero if None)."""
        pose = as_pose(pose)
        twist = np.zeros(6) if twist is None else vector6(twist, "twist")
        twist_dot = np.zeros(6) if twist_dot is None else vector6(twist_dot, "twist_dot")
        clm = self.clm
        theta = inverse_kinematics(self.design, pose)
        q = clm.q_from_pose(pose, theta)
        thd, thdd = joint_accelerations(self.design, pose, twist, twist_dot, theta)
        A = np.vstack([clm.constraint_jacobian(q), clm.S])
        v = np.linalg.solve(A, np.concatenate([np.zeros(3 * N_LEGS), thd]))
        gamma = clm.constraint_drift(q, v)
        a = np.linalg.solve(A, np.concatenate([-gamma, thdd]))
        return TreeState(q, v, a)

    def closed_loop_velocity(self, q, theta_dot) -> tuple[np.ndarray, np.ndarray]:
        """(v, A) with v on the loop for motor velocities, A = [Jc; S] at q."""
        A = np.vstack([self.clm.constraint_jacobian(q), self.clm.S])
        return np.linalg.solve(A, np.concatenate([np.zeros(3 * N_LEGS), theta_dot])), A

    # -------------------------------------------------------------- torques
    def friction_torques(self, theta_dot) -> np.ndarray:
        """Motor-joint friction (6,), Nm, opposing motion: the motors supply it
        (:func:`urs6_pin.dynamics.friction.motor_friction`)."""
        return motor_friction(self.design.motor, theta_dot)

    def inverse_dynamics(self, pose, twist=None, twist_dot=None, external_wrench=None,
                         friction: bool = True) -> InverseDynamicsResult:
        """Motor torques that make the platform follow (pose, twist, twist_dot)
        under this object's gravity and an optional ``external_wrench`` (the
        environment's wrench on the platform, [force, moment about P], base
        frame); the feedforward of the position controller."""
        q, v, a = self.tree_state(pose, twist, twist_dot)
        return self.inverse_dynamics_tree(q, v, a, external_wrench, friction)

    def inverse_dynamics_tree(self, q, v, a, external_wrench=None, friction: bool = True) -> InverseDynamicsResult:
        """Same from a tree state (q, v, a) on the loop."""
        m, d, clm = self.model, self.data, self.clm
        q = clm.check_on_loop(q)
        v, a = self._vector(v, "v"), self._vector(a, "a")
        tau_tree = pin.rnea(m, d, q, v, a).copy()
        if external_wrench is not None:
            tau_tree -= self._platform_jacobian(q).T @ vector6(external_wrench, "external_wrench")
        Jc = clm.constraint_jacobian(q)
        sol = np.linalg.solve(np.hstack([self._ST, Jc.T]), tau_tree)
        tau = sol[:N_LEGS]
        if friction:
            tau = tau + self.friction_torques(v[clm.motor_v])
        return InverseDynamicsResult(tau, sol[N_LEGS:].reshape(N_LEGS, 3))

    def _vector(self, x, name) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        if x.shape != (self.model.nv,) or not np.isfinite(x).all():
            raise InvalidInput(f"{name} must be {self.model.nv} finite numbers, got shape {x.shape}")
        return x

    def _platform_jacobian(self, q) -> np.ndarray:
        """(6, nv) LOCAL_WORLD_ALIGNED Jacobian of the platform frame at P."""
        m, d = self.model, self.data
        pin.computeJointJacobians(m, d, q)
        return pin.getJointJacobian(m, d, self.clm.platform_joint, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)

    def mass_matrix(self, q) -> np.ndarray:
        """M(theta) (6, 6), kg m^2: G^T M_tree G, rotor inertia included."""
        m, d = self.model, self.data
        q = self.clm.check_on_loop(q)
        M = pin.crba(m, d, q)
        M = np.triu(M) + np.triu(M, 1).T
        G = self.clm.velocity_map(q)
        return G.T @ M @ G

    def bias_torques(self, q, theta_dot) -> np.ndarray:
        """C(theta, theta_dot) theta_dot + g(theta) (6,), Nm (no friction)."""
        q = self.clm.check_on_loop(q)
        v, A = self.closed_loop_velocity(q, np.asarray(theta_dot, dtype=float))
        gamma = self.clm.constraint_drift(q, v)
        a0 = np.linalg.solve(A, np.concatenate([-gamma, np.zeros(N_LEGS)]))
        G = np.linalg.solve(A, np.vstack([np.zeros((3 * N_LEGS, N_LEGS)), np.eye(N_LEGS)]))
        return G.T @ pin.rnea(self.model, self.data, q, v, a0)

    def gravity_torques(self, q, gravity=None) -> np.ndarray:
        """g(theta) (6,), Nm: motor torques that hold the robot still against
        ``gravity`` (3,), m/s^2, base frame (default: this object's).  Computed
        as ``G^T (-m J_com^T gravity)`` (the potential energy is ``-m gravity .
        com``), so the argument never touches a model."""
        q = self.clm.check_on_loop(q)
        g = self.gravity if gravity is None else as_float_array(gravity, "gravity", (3,),
                                                                "3 numbers (base frame, m/s^2)")
        m, d = self.model, self.data
        Jcom = pin.jacobianCenterOfMass(m, d, q, False)
        G = self.clm.velocity_map(q)
        return G.T @ (-d.mass[0] * (Jcom.T @ g))

    def potential_energy(self, q) -> float:
        """Gravitational potential energy (J) of the moving parts (this object's gravity)."""
        return float(pin.computePotentialEnergy(self.model, self.data, q))

    def kinetic_energy(self, q, v) -> float:
        """Kinetic energy (J), rotor inertia included."""
        return float(pin.computeKineticEnergy(self.model, self.data, q, v))
