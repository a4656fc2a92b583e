"""Force capability of the platform (paper section 5, eqs. 30-32).

With ``tau = A f``, ``A = K J^-T`` (eq. 30, ``f = [force, moment about P]``
the actuation wrench the motors apply to the platform, i.e. the wrench the
platform exerts on its environment; base frame) and every motor limited to
``|tau_i| <= tau_max``:

* the force the platform can exert in the unit direction ``d`` (no moment) is
  ``tau_max / ||A_F d||_inf`` with ``A_F = A[:, :3]``; the force it can
  *guarantee in every direction* is the worst of these,
  ``tau_max / max_i ||A_F[i]||_2`` (the row of A_F that saturates first, taken
  in its own worst direction);
* likewise for a pure moment with ``A_M = A[:, 3:]``;
* the paper's force ratio in a chosen 6D direction ``f`` (eqs. 31-32):
  ``1 / max_i |(A f)_i|`` per unit of motor torque.

``tau_max`` defaults to the motor's continuous torque (1 Nm).
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from urs6_pin.exceptions import InvalidInput, SingularConfiguration
from urs6_pin.inputs import vector6
from urs6_pin.model.design import Design
from urs6_pin.model.kinematics import jacobians, jacobians_batch

__all__ = ["ForceCapability", "force_capability", "force_capability_batch", "force_ratio", "force_ratio_batch"]


class ForceCapability(NamedTuple):
    """Guaranteed pure force (N) and pure moment (Nm) in every direction, and
    the worst force direction (unit, base frame)."""
    force: float
    moment: float
    weakest_direction: np.ndarray


def _torque_map(K_diag, J):
    """A = K J^-T, batched over leading dims."""
    try:
        JinvT = np.linalg.inv(np.swapaxes(J, -1, -2))
    except np.linalg.LinAlgError:
        raise SingularConfiguration("J is singular: no force capability") from None
    return K_diag[..., :, None] * JinvT


def force_capability(design: Design, pose, tau_max: float | None = None) -> ForceCapability:
    """Force and moment the platform can guarantee in every direction at ``pose``."""
    tau_max = design.motor.continuous_torque if tau_max is None else float(tau_max)
    K, J = jacobians(design, pose)
    A = _torque_map(np.diag(K), J)
    rows_f = np.linalg.norm(A[:, :3], axis=1)
    i = int(np.argmax(rows_f))
    return ForceCapability(tau_max / rows_f[i], tau_max / np.linalg.norm(A[:, 3:], axis=1).max(),
                           A[i, :3] / rows_f[i])


def force_capability_batch(design: Design, rotations, positions, tau_max: float | None = None):
    """Guaranteed force (N,) and moment (N,) for N poses (working-mode IKP)."""
    tau_max = design.motor.continuous_torque if tau_max is None else float(tau_max)
    Kd, J = jacobians_batch(design, rotations, positions)
    A = _torque_map(Kd, J)
    return (tau_max / np.linalg.norm(A[..., :3], axis=-1).max(-1),
            tau_max / np.linalg.norm(A[..., 3:], axis=-1).max(-1))


def force_ratio(design: Design, pose, direction) -> float:
    """The paper's force ratio (eqs. 31-32): the wrench magnitude, along the 6D
    ``direction`` (normalised here), that one unit of motor torque (1 Nm on the
    most loaded motor) produces; times the motor's torque it is the largest
    wrench in that direction."""
    f = vector6(direction, "direction")
    n = np.linalg.norm(f)
    if n == 0:
        raise InvalidInput("direction must be non-zero")
    K, J = jacobians(design, pose)
    tau = _torque_map(np.diag(K), J) @ (f / n)
    return float(1.0 / np.abs(tau).max())


def force_ratio_batch(design: Design, rotations, positions, direction) -> np.ndarray:
    """:func:`force_ratio` for N poses (working-mode IKP), (N,); poses where J
    is singular get 0."""
    f = vector6(direction, "direction")
    n = np.linalg.norm(f)
    if n == 0:
        raise InvalidInput("direction must be non-zero")
    Kd, J = jacobians_batch(design, rotations, positions)
    det = np.linalg.det(J)
    good = np.abs(det) > 0
    out = np.zeros(len(J))
    if good.any():
        y = np.linalg.solve(np.swapaxes(J[good], -1, -2), np.broadcast_to(f / n, (int(good.sum()), 6))[..., None])
        out[good] = 1.0 / np.abs(Kd[good] * y[..., 0]).max(-1)
    return out
