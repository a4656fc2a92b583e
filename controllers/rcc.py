"""RCC emulation (paper section 7.2, fig. 11, eqs. 38-46): impedance about a
movable centre of compliance, with no force sensor.

The centre of compliance is any frame fixed to the platform, given in the
platform frame (``Compliance.centre``; e.g. 15 cm along the tool axis, in
front of the effector, behind it, or sideways in the effector plane); its
axes are the axes of the stiffness and damping.  Each tick, with the
measured pose T (DKP from the encoders) and the target pose T* (fixed, or
moving along a trajectory, or set each tick by a vision loop), the centre is
at ``C = T c`` and should be at ``C* = T* c``:

* position deviation (eq. 39), in the centre's axes: ``e_t = R_C^T (p_C* - p_C)``;
* angle deviation (eq. 40's quaternion-based decoupled angles): the unit
  quaternion ``q_e = [x, y, z, w]`` of ``R_C^T R_C*`` (sign with ``w >= 0``)
  gives ``e_r = 2 [x, y, z]``, three angles about the centre's own axes
  (the rotation vector to first order, decoupled, and defined for every
  deviation below 180 deg);
* the impedance (eqs. 43-44) ``f = K_t e_t + D_t (v* - v)``, ``m = K_theta e_r
  + D_theta (w* - w)``, velocities of the centre in its axes;
* the actuation wrench on the platform (base axes, moment about P):
  ``F = R_C f``, ``M_P = R_C m + (p_C - p) x F``; the motors apply it through
  the QP's wrench objective (eq. 38, ``tau = K J^-T w``), with the gravity
  torques g(theta) at the measured pose added (any base orientation: the
  tick state's gravity vector).

A translational damping ``D_t`` at a centre a distance ``d`` from P is a
rotational damping ``D_t d^2`` about P, on a platform whose rotational
inertia seen at the motors is small (1.7e-4 kg m^2 in tilt at home for the
shipped design): with the paper's 10 Ns/m at 15 cm that is 0.225 Nm s/rad,
i.e. ``D h / I = 1.5`` at 1 kHz (:func:`damping_stability_margin`), beyond
the stability limit of a sampled damper with a one-tick delay.  The README
gives the measured limits (``python examples/rcc_compliance.py --stability``).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from controllers.base import Controller, Demand
from controllers.state import TickState
from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import PoseField, as_float_array, as_pose, read_pose
from urs6_pin.model.design import Design

__all__ = ["Compliance", "RCCController", "compliance_errors", "cartesian_inertia", "damping_stability_margin",
           "linearised_mode", "stiffness_matrix", "damping_matrix", "centre_map"]


@dataclass(frozen=True)
class Compliance:
    """Stiffness and damping about a centre of compliance.

    ``centre``: pose (pin.SE3 or 4x4) of the centre's frame in the platform
    frame; ``stiffness = (kt (3,) N/m, kr (3,) Nm/rad)`` and ``damping =
    (dt (3,) N s/m, dr (3,) N m s/rad)`` along and about the centre's axes
    (each given as 3 numbers, or one number for all three).  ``damping_at``:
    ``"centre"`` (the paper's eqs. 43-44: the translational damping acts on
    the velocity of the centre) or ``"platform"`` (it acts on the velocity
    of P, still along the centre's axes: a far centre then adds no
    rotational damping about P; see the module docstring).

    Immutable: ``centre`` is kept as the compliance's own copy and read back
    as a new one, the gains as read-only arrays (urs6_pin.inputs: copies)."""
    centre: pin.SE3 = PoseField(pin.SE3.Identity())
    stiffness: tuple = ((500.0, 500.0, 1000.0), (2.0, 2.0, 2.0))
    damping: tuple = ((10.0, 10.0, 10.0), (0.02, 0.02, 0.02))
    damping_at: str = "centre"

    def __post_init__(self):
        if self.damping_at not in ("centre", "platform"):
            raise InvalidInput(f"Compliance.damping_at must be 'centre' or 'platform', got {self.damping_at!r}")
        for name in ("stiffness", "damping"):
            pair = getattr(self, name)
            try:
                lin, ang = pair
            except (TypeError, ValueError):
                raise InvalidInput(f"Compliance.{name} must be a pair (linear, angular), got {pair!r}") from None
            vals = []
            for part, x in (("linear", lin), ("angular", ang)):
                a = np.broadcast_to(as_float_array(x, f"{name} ({part})"), (3,)).astype(float)
                if (a < 0).any():
                    raise InvalidInput(f"Compliance.{name} ({part}) must be >= 0, got {x!r}")
                a.setflags(write=False)
                vals.append(a)
            object.__setattr__(self, name, tuple(vals))

    @classmethod
    def along_tool(cls, offset: float, **kw) -> "Compliance":
        """A centre ``offset`` m along the platform's z axis (the tool axis:
        > 0 in front of the effector, < 0 behind it), axes those of the platform."""
        return cls(centre=pin.SE3(np.eye(3), np.array([0.0, 0.0, float(offset)])), **kw)


def compliance_errors(pose: pin.SE3, target: pin.SE3, centre: pin.SE3):
    """``(e_t (3,) m, e_r (3,) rad)``: the deviation of the centre of
    compliance from its target, in the centre's axes (module docstring)."""
    C, Cd = pose * centre, target * centre
    R = C.rotation
    e_t = R.T @ (Cd.translation - C.translation)
    q = pin.Quaternion(R.T @ Cd.rotation)
    x, y, z, w = q.coeffs()
    s = 2.0 if w >= 0 else -2.0
    return e_t, np.array([s * x, s * y, s * z])


def cartesian_inertia(design: Design, pose=None) -> np.ndarray:
    """The platform's Cartesian inertia (6, 6) at P, base axes (twist
    ``[v_P, w]``, wrench ``[F, M_P]``), seen through the motors at ``pose``
    (default home): ``Lambda = A^T M A`` with ``theta_dot = A xdot``, ``A =
    K^-1 J`` and M the motor-space mass matrix (kg, kg m, kg m^2)."""
    from urs6_pin.dynamics.feedforward import Feedforward
    from urs6_pin.model.kinematics import jacobians_diag
    pose = design.home if pose is None else read_pose(pose)
    M = Feedforward(design).mass_matrix(pose)
    Kd, J = jacobians_diag(design, pose)
    A = J / Kd[:, None]
    return A.T @ M @ A


def _seen_at_p(compliance: Compliance, pose: pin.SE3):
    """(R, d): the centre's axes and the P -> centre vector, base axes, at ``pose``."""
    c = compliance.centre
    return pose.rotation @ c.rotation, pose.rotation @ c.translation


def damping_stability_margin(design: Design, compliance: Compliance, dt: float = 1e-3, pose=None) -> float:
    """Largest ``D h / m`` over the modes of the platform at ``pose`` (default
    home): the damping of the compliance seen about P against the Cartesian
    inertia there (:func:`cartesian_inertia`).  A sampled damper with a
    one-tick delay is unstable beyond about 1 (and an undelayed explicit
    one beyond 2)."""
    pose = design.home if pose is None else read_pose(pose)
    D = damping_matrix(compliance, *_seen_at_p(compliance, pose))
    ev = np.linalg.eigvals(np.linalg.solve(cartesian_inertia(design, pose), D))
    return float(np.max(ev.real)) * dt


def linearised_mode(design: Design, compliance: Compliance, axis: int = 0, pose=None) -> tuple[float, float]:
    """``(omega_n rad/s, zeta)`` of the continuous-time impedance linearised at
    ``pose`` (default home; the target there, no friction, no sampling): the
    oscillatory mode of ``Lambda x'' + D x' + K x = 0`` whose shape lies most
    along twist coordinate ``axis`` (0-2 translation along base X, Y, Z of P;
    3-5 rotation), with :func:`cartesian_inertia` and the compliance's
    stiffness and damping seen at P.  Raises ``InvalidInput`` if no mode is
    oscillatory (an overdamped impedance has no damping ratio to predict)."""
    pose = design.home if pose is None else read_pose(pose)
    Lam = cartesian_inertia(design, pose)
    R, d = _seen_at_p(compliance, pose)
    K, D = stiffness_matrix(compliance, R, d), damping_matrix(compliance, R, d)
    S = np.block([[np.zeros((6, 6)), np.eye(6)], [-np.linalg.solve(Lam, K), -np.linalg.solve(Lam, D)]])
    ev, vec = np.linalg.eig(S)
    modes = [(abs(e), -e.real / abs(e), vec[:6, i]) for i, e in enumerate(ev) if e.imag > 0]
    if not modes:
        raise InvalidInput("linearised_mode: every mode of this impedance is overdamped; no damping ratio")
    w, z, _ = max(modes, key=lambda m: abs(m[2][axis]) / np.linalg.norm(m[2]))
    return float(w), float(z)


def _cross(a, b) -> np.ndarray:
    """a x b of two 3-vectors, by components (np.cross costs ten times more on one pair)."""
    a0, a1, a2 = a.tolist()
    b0, b1, b2 = b.tolist()
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


def _skew(x) -> np.ndarray:
    return np.array([[0.0, -x[2], x[1]], [x[2], 0.0, -x[0]], [-x[1], x[0], 0.0]])


def centre_map(d) -> np.ndarray:
    """T (6, 6) with ``[v_c, w] = T [v_p, w]``: the twist of a point ``d`` (3,)
    away from P (base axes) from the twist at P."""
    T = np.eye(6)
    T[:3, 3:] = -_skew(d)
    return T


def stiffness_matrix(compliance: Compliance, R, d) -> np.ndarray:
    """The compliance's stiffness (6, 6) seen at P, base axes (twist
    coordinates ``[dp, dw]``, wrench ``[F, M_P]``), linearised at a pose
    whose centre axes are ``R`` and whose P -> centre vector is ``d``."""
    Kc = np.zeros((6, 6))
    Kc[:3, :3] = R @ np.diag(compliance.stiffness[0]) @ R.T
    Kc[3:, 3:] = R @ np.diag(compliance.stiffness[1]) @ R.T
    T = centre_map(d)
    return T.T @ Kc @ T


def damping_matrix(compliance: Compliance, R, d) -> np.ndarray:
    """The compliance's damping (6, 6) seen at P, base axes (as
    :func:`stiffness_matrix`), with ``damping_at`` honoured."""
    Dc = np.zeros((6, 6))
    Dc[:3, :3] = R @ np.diag(compliance.damping[0]) @ R.T
    Dc[3:, 3:] = R @ np.diag(compliance.damping[1]) @ R.T
    if compliance.damping_at == "platform":
        return Dc
    T = centre_map(d)
    return T.T @ Dc @ T


class RCCController(Controller):
    """Impedance about a movable centre of compliance (module docstring).

    ``target``: the target pose of the platform (pin.SE3 or 4x4; the
    controller keeps its own copy), or a trajectory (``sample(t) -> (pose,
    twist, twist_dot)``: the impedance then also damps the velocity relative
    to it); it can be changed between ticks (:attr:`target`, which reads a
    target pose back as a copy).  ``compliance``: a :class:`Compliance` (it
    can be changed between ticks too).
    ``gravity_compensation``: add g(theta) at the measured pose;
    ``friction_compensation``: add the design's friction law at the
    estimated rates (so that the damping is the compliance's).  Other
    keywords as :class:`controllers.base.Controller`."""

    def __init__(self, design: Design, target, compliance: Compliance = Compliance(), *,
                 gravity_compensation: bool = True, friction_compensation: bool = True, **kw):
        self.compliance = compliance
        self.gravity_compensation = bool(gravity_compensation)
        self.friction_compensation = bool(friction_compensation)
        self.target = target
        super().__init__(design, **kw)

    @property
    def compliance(self) -> Compliance:
        """The :class:`Compliance` the law applies."""
        return self._compliance

    @compliance.setter
    def compliance(self, value: Compliance) -> None:
        if not isinstance(value, Compliance):
            raise InvalidInput(f"compliance must be a controllers.Compliance, got {type(value).__name__}")
        self._compliance = value
        self._centre = value.centre                  # the controller's own copy, read each tick without copying

    @property
    def target(self):
        """The target: a pose (a copy of the controller's), or the trajectory."""
        t = self._target
        return t if hasattr(t, "sample") else t.copy()

    @target.setter
    def target(self, value) -> None:
        self._target = value if hasattr(value, "sample") else as_pose(value, "target")

    def reset_law(self) -> None:
        self.desired_pose = None
        self.deflection = (np.zeros(3), np.zeros(3))
        self.impedance_wrench = np.zeros(6)

    def target_at(self, t: float):
        """(pose, twist) of the target at time ``t`` (s): new objects, the
        caller's to keep or change."""
        if hasattr(self._target, "sample"):
            pose, twist, _ = self._target.sample(t)
            return pose, np.array(twist, dtype=float)
        return self._target.copy(), np.zeros(6)

    def control(self, s: TickState) -> Demand:
        c, centre = self._compliance, self._centre
        target, target_twist = self.target_at(s.t)                    # ours: handed out as desired_pose
        e_t, e_r = compliance_errors(s.pose, target, centre)
        Rc = s.pose.rotation @ centre.rotation
        d = s.pose.rotation @ centre.translation                      # P -> centre, base axes
        v, w = s.twist[:3], s.twist[3:]
        if c.damping_at == "centre":
            vc = v + _cross(w, d)                                     # velocity of the centre
            vcd = target_twist[:3] + _cross(target_twist[3:], target.rotation @ centre.translation)
        else:
            vc, vcd = v, target_twist[:3]                             # velocity of P
        kt, kr = c.stiffness
        dt3, dr3 = c.damping
        f = kt * e_t + dt3 * (Rc.T @ (vcd - vc))
        m = kr * e_r + dr3 * (Rc.T @ (target_twist[3:] - w))
        F = Rc @ f
        if c.damping_at == "centre":
            wrench = np.concatenate([F, Rc @ m + _cross(d, F)])
        else:                                     # the spring acts at the centre, the damper at P
            Fk = Rc @ (kt * e_t)
            wrench = np.concatenate([F, Rc @ m + _cross(d, Fk)])
        offset = s.dynamics()[2].copy() if self.gravity_compensation else np.zeros(6)
        if self.friction_compensation:
            offset += s.friction()
        self.desired_pose, self.deflection, self.impedance_wrench = target, (e_t, e_r), wrench
        return Demand(wrench=wrench, torque_offset=offset)

