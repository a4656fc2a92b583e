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


AXIS_DIRECTIONS = {"+X": (1, 0, 0), "-X": (-1, 0, 0), "+Y": (0, 1, 0), "-Y": (0, -1, 0),
                   "+Z": (0, 0, 1), "-Z": (0, 0, -1)}


def load_torques_along_vertical(design: Design, load: float = 3.0, span: float = 0.06, n: int = 121,
                                directions=AXIS_DIRECTIONS):
    """The paper's figure 6: motor torques (Nm) that hold a force of ``load``
    newtons applied on the platform at P, along a vertical displacement of the
    platform from home (z from -span to +span, home orientation), for each
    force direction.

    Returns ``z`` (n,) (m, relative to home) and a dict direction name ->
    torques (n, 6).  The motors hold the load: the platform exerts ``-load``
    on its environment, ``tau = K^T J^-T (-w)`` (eq. 30)."""
    z = np.linspace(-span, span, n)
    out = {}
    for name, d in directions.items():
        w = np.concatenate([load * np.asarray(d, dtype=float), np.zeros(3)])
        out[name] = np.array([joint_torques(design, design.home.__class__(
            design.home.rotation, design.home.translation + [0.0, 0.0, zi]), -w) for zi in z])
    return z, out
