"""Statics of the platform (paper section 5, eqs. 26-32).

``tau = K^T J^-T f`` (eq. 30) gives the motor torques (Nm) that balance a
wrench ``f = [force, moment about P]`` (base frame, see conventions) applied by
the platform on its environment; ``f = J^T K^-T tau`` (eq. 32) is the inverse.
"""
from __future__ import annotations

import numpy as np

from .design import Design
from .exceptions import SingularConfiguration
from .kinematics import _kin, _check_k, _kj, _legs_state, _vec6, _theta6, SINGULAR_TOL

__all__ = ["joint_torques", "platform_wrench"]


def joint_torques(design: Design, pose, wrench, theta=None) -> np.ndarray:
    """Motor torques (6,), Nm, for the platform to exert ``wrench`` (eq. 30).
    Raises :class:`SingularConfiguration` where J is singular."""
    k = _kin(design)
    p, c, b, _ = _legs_state(design, pose, theta)
    Kd, J = _kj(k, p, c, b)
    Jn = J / k.h[:, None]
    Jn[:, 3:] /= k.char_length
    if np.linalg.svd(Jn, compute_uv=False)[-1] < SINGULAR_TOL:
        raise SingularConfiguration("J is singular at this pose (parallel singularity): "
                                    "no motor torques balance a general wrench")
    return Kd * np.linalg.solve(J.T, _vec6(wrench, "wrench"))


def platform_wrench(design: Design, pose, torques, theta=None) -> np.ndarray:
    """Wrench (6,) ``[force, moment]`` the platform exerts for motor torques (eq. 32)."""
    k = _kin(design)
    p, c, b, _ = _legs_state(design, pose, theta)
    Kd, J = _kj(k, p, c, b)
    _check_k(Kd, k)
    return J.T @ (_theta6(torques, "torques") / Kd)
