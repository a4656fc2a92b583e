"""The legs' joint and frame names and joint frames, as the URDF, the MJCF
twin and the parts have them: the lowest module of
:mod:`urs6_pin.description` (``parts``, ``urdf`` and ``mjcf`` import it).

Leg i (0-based; named ``leg{i+1}``) is the chain of three revolute joints
of :mod:`urs6_pin.description.urdf`: ``legN_motor`` at A_i (axis u_i),
``legN_spin`` (axis A_i B_i, the U joint's second axis) and ``legN_elbow``
at B_i; all joint angles are zero at the home pose.  Units m; frames: the
motor joint frame at A_i in the base frame, the rest in it.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from urs6_pin.model.design import Design

__all__ = ["leg_names", "LegJointGeometry", "leg_joint_geometry"]


def leg_names(i: int) -> dict:
    """Joint and frame names of leg i (0-based)."""
    n = f"leg{i + 1}"
    return dict(motor=f"{n}_motor", spin=f"{n}_spin", elbow=f"{n}_elbow", yoke=f"{n}_yoke",
                proximal=f"{n}_proximal", distal=f"{n}_distal", tip=f"{n}_tip", ball=f"{n}_ball")


def _leg_frame(u: np.ndarray, r: np.ndarray) -> np.ndarray:
    """Rotation whose z is u and x the crank direction r projected normal to u."""
    x = r - u * (u @ r)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(u, x), u])


class LegJointGeometry(NamedTuple):
    """Joint frames of one leg as the URDF has them (all joint angles zero at
    home).  ``motor_frame`` (3, 3): rotation of the motor joint frame at A_i
    in the base frame (z = u_i); in that frame: ``crank`` = B_i - A_i at
    home, ``spin_axis`` its unit vector (the U joint's second axis),
    ``distal`` = C_i - B_i at home, ``distal_axis`` its unit vector, and
    ``elbow_axis`` = spin_axis x distal_axis normalised (the elbow's axis)."""
    motor_frame: np.ndarray
    crank: np.ndarray
    spin_axis: np.ndarray
    distal: np.ndarray
    distal_axis: np.ndarray
    elbow_axis: np.ndarray


def leg_joint_geometry(design: Design, i: int) -> LegJointGeometry:
    """The :class:`LegJointGeometry` of leg i (0-based)."""
    c_home = design.home.act(design.c_platform[i])
    r = design.b0[i] - design.a[i]
    F = _leg_frame(design.u[i], r)
    r_loc = F.T @ r
    nr = r_loc / np.linalg.norm(r_loc)
    d_loc = F.T @ (c_home - design.b0[i])
    nd = d_loc / np.linalg.norm(d_loc)
    e = np.cross(nr, nd)
    e /= np.linalg.norm(e)
    return LegJointGeometry(F, r_loc, nr, d_loc, nd, e)
