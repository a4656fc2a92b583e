"""Statics of the platform (paper section 5, eqs. 26-32).

Wrenches are ``[force, moment about P]`` acting on the platform, base frame
(:mod:`urs6_pin.conventions`).  The motors, through the legs, apply the
*actuation* wrench ``w = J^T K^-1 tau`` (eq. 32) to the platform for motor
torques ``tau`` (Nm), and ``tau = K J^-T w`` (eq. 30) gives the torques for a
wanted actuation wrench.  In static balance without gravity the actuation
wrench balances the external one (``w = -external_wrench``), and it is the
wrench the platform exerts on its environment: the paper's ``f``.
"""
from __future__ import annotations

import numpy as np

from urs6_pin.exceptions import SingularConfiguration
from urs6_pin.inputs import angles6, vector6
from urs6_pin.model.design import Design
from urs6_pin.model.kinematics import dimensionless_jacobian, jacobians_diag
from urs6_pin.model.legs import SINGULAR_TOL, check_serial_singularity

__all__ = ["joint_torques", "platform_wrench", "load_torques_along_vertical", "AXIS_DIRECTIONS"]


def joint_torques(design: Design, pose, wrench, theta=None) -> np.ndarray:
    """Motor torques (6,), Nm, whose actuation wrench on the platform is
    ``wrench`` (eq. 30): what the platform then exerts on its environment.
    ``theta`` (rad): as in :func:`~urs6_pin.model.kinematics.jacobians` (default
    the working-mode IKP; given, it must close the legs at the pose).  Raises
    :class:`SingularConfiguration` where J is singular."""
    Kd, J = jacobians_diag(design, pose, theta)
    if np.linalg.svd(dimensionless_jacobian(design, J), compute_uv=False)[-1] < SINGULAR_TOL:
        raise SingularConfiguration("J is singular at this pose (parallel singularity): "
                                    "no motor torques balance a general wrench")
    return Kd * np.linalg.solve(J.T, vector6(wrench, "wrench"))


def platform_wrench(design: Design, pose, torques, theta=None) -> np.ndarray:
    """The actuation wrench (6,) ``[force, moment]`` the motor ``torques`` (Nm)
    apply to the platform (eq. 32); ``theta`` as in :func:`joint_torques`."""
    Kd, J = jacobians_diag(design, pose, theta)
    check_serial_singularity(Kd, design.legs)
    return J.T @ (angles6(torques, "torques") / Kd)


AXIS_DIRECTIONS = {"+X": (1, 0, 0), "-X": (-1, 0, 0), "+Y": (0, 1, 0), "-Y": (0, -1, 0),
                   "+Z": (0, 0, 1), "-Z": (0, 0, -1)}


def load_torques_along_vertical(design: Design, load: float = 3.0, span: float = 0.06, n: int = 121,
                                directions=AXIS_DIRECTIONS):
    """The paper's figure 6: motor torques (Nm) that hold a force of ``load``
    newtons applied on the platform at P, along a vertical displacement of the
    platform from home (z from -span to +span, home orientation), for each
    force direction.

    Returns ``z`` (n,) (m, relative to home) and a dict direction name ->
    torques (n, 6).  The motors hold the load: the load is an external
    wrench ``w`` on the platform, the actuation wrench balances it,
    ``tau = K J^-T (-w)`` (eq. 30)."""
    z = np.linspace(-span, span, n)
    out = {}
    for name, d in directions.items():
        w = np.concatenate([load * np.asarray(d, dtype=float), np.zeros(3)])
        out[name] = np.array([joint_torques(design, design.home.__class__(
            design.home.rotation, design.home.translation + [0.0, 0.0, zi]), -w) for zi in z])
    return z, out
