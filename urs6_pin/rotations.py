"""Orientation helpers: rotation matrices, quaternions, log/exp, and Bonev's
tilt-and-torsion angles (see :mod:`urs6_pin.conventions`).

Single rotations go through Pinocchio's C++ (``pin.Quaternion``, ``pin.log3``,
``pin.exp3``); the tilt-and-torsion functions are vectorised over a leading
batch dimension.
"""
from __future__ import annotations

import numpy as np
import pinocchio as pin

from urs6_pin.exceptions import InvalidInput

__all__ = [
    "check_rotation",
    "rotation_to_quaternion",
    "quaternion_to_rotation",
    "rotation_log",
    "rotation_exp",
    "rotz",
    "roty",
    "rpy_to_rotation",
    "tilt_torsion_to_rotation",
    "rotation_to_tilt_torsion",
]

ORTHONORMAL_TOL = 1e-9
"""The package's one orthonormality tolerance: ``max |R^T R - I|`` of an
accepted rotation (here and in :mod:`urs6_pin.inputs`' pose validator)."""


def _floats(x, name: str, what: str) -> np.ndarray:
    """``x`` as a float array, or InvalidInput naming it and saying ``what`` it should be."""
    try:
        return np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(f"{name} must be {what}, got {x!r}") from None


def _angles(x, name: str) -> np.ndarray:
    """``x`` as a float array of finite angles (rad), or InvalidInput naming it."""
    a = _floats(x, name, "an angle in rad (a number or an array of numbers)")
    if not np.isfinite(a).all():
        raise InvalidInput(f"{name} contains NaN or inf: {x!r}")
    return a


def check_rotation(R, name: str = "rotation") -> np.ndarray:
    """Return ``R`` as a float (3, 3) array, or raise :class:`InvalidInput`
    if it is not finite, not orthonormal to ``ORTHONORMAL_TOL`` or a
    reflection."""
    R = _floats(R, name, "a 3x3 rotation matrix")
    if R.shape != (3, 3):
        raise InvalidInput(f"{name} must be 3x3, got shape {R.shape}")
    if not np.isfinite(R).all():
        raise InvalidInput(f"{name} contains NaN or inf")
    err = np.abs(R.T @ R - np.eye(3)).max()
    if not err < ORTHONORMAL_TOL:
        raise InvalidInput(f"{name} is not orthonormal (max |R^T R - I| = {err:.3g})")
    if np.linalg.det(R) < 0:
        raise InvalidInput(f"{name} is a reflection (det = -1), not a rotation")
    return R


def rotation_to_quaternion(R) -> np.ndarray:
    """Unit quaternion ``[x, y, z, w]`` (w >= 0) of a rotation matrix."""
    q = pin.Quaternion(check_rotation(R)).coeffs().copy()
    return -q if q[3] < 0 else q


def quaternion_to_rotation(q) -> np.ndarray:
    """Rotation matrix of a quaternion ``[x, y, z, w]``; it must be unit to 1e-6."""
    q = _floats(q, "quaternion", "4 finite numbers [x, y, z, w]")
    if q.shape != (4,) or not np.isfinite(q).all():
        raise InvalidInput(f"quaternion must be 4 finite numbers [x, y, z, w], got {q!r}")
    n = np.linalg.norm(q)
    if abs(n - 1.0) > 1e-6:
        raise InvalidInput(f"quaternion is not unit (norm {n:.9g})")
    x, y, z, w = q / n
    return pin.Quaternion(w, x, y, z).toRotationMatrix()


def rotation_log(R) -> np.ndarray:
    """Rotation vector (axis * angle, rad, angle in [0, pi]) of ``R``."""
    return pin.log3(check_rotation(R))


def rotation_exp(w) -> np.ndarray:
    """Rotation matrix ``exp([w]x)`` of a rotation vector ``w`` (rad)."""
    w = _floats(w, "rotation vector", "3 finite numbers (rad)")
    if w.shape != (3,) or not np.isfinite(w).all():
        raise InvalidInput(f"rotation vector must be 3 finite numbers, got {w!r}")
    return pin.exp3(w)


def _rot(axis: int, angle, name: str = "angle") -> np.ndarray:
    angle = _angles(angle, name)
    c, s = np.cos(angle), np.sin(angle)
    R = np.zeros(angle.shape + (3, 3))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    R[..., axis, axis] = 1.0
    R[..., i, i] = c
    R[..., j, j] = c
    R[..., i, j] = -s
    R[..., j, i] = s
    return R


def rotz(angle) -> np.ndarray:
    """Rotation(s) about z by ``angle`` (rad); batched over ``angle``'s shape."""
    return _rot(2, angle)


def roty(angle) -> np.ndarray:
    """Rotation(s) about y by ``angle`` (rad); batched over ``angle``'s shape."""
    return _rot(1, angle)


def rpy_to_rotation(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """URDF convention: ``R = Rz(yaw) Ry(pitch) Rx(roll)`` (rad, three finite numbers)."""
    angles = []
    for name, x in (("roll", roll), ("pitch", pitch), ("yaw", yaw)):
        a = _angles(x, name)
        if a.ndim != 0:
            raise InvalidInput(f"{name} must be one angle in rad, got {x!r}")
        angles.append(float(a))
    return pin.rpy.rpyToMatrix(*angles)


def tilt_torsion_to_rotation(azimuth, tilt, torsion) -> np.ndarray:
    """Bonev's tilt-and-torsion angles (rad) to rotation matrices.

    ``R = Rz(azimuth) Ry(tilt) Rz(torsion - azimuth)``; broadcast over the
    inputs, result shape ``broadcast_shape + (3, 3)``.  The tilt is the angle
    between the platform z axis and the reference z axis, the azimuth the
    direction in which it tilts, the torsion the rotation about the tilted axis.
    Raises :class:`InvalidInput` naming the argument that is not finite
    numbers, or the shapes that do not broadcast.
    """
    args = {"azimuth": azimuth, "tilt": tilt, "torsion": torsion}
    arrays = [_angles(x, name) for name, x in args.items()]
    try:
        azimuth, tilt, torsion = np.broadcast_arrays(*arrays)
    except ValueError:
        raise InvalidInput("azimuth, tilt and torsion must broadcast to one shape, got shapes "
                           + ", ".join(f"{n} {a.shape}" for n, a in zip(args, arrays))) from None
    return _rot(2, azimuth) @ _rot(1, tilt) @ _rot(2, torsion - azimuth)


def rotation_to_tilt_torsion(R):
    """Inverse of :func:`tilt_torsion_to_rotation`, batched over leading dims.

    Returns ``(azimuth, tilt, torsion)`` with tilt in [0, pi], azimuth and
    torsion in (-pi, pi].  At zero tilt the azimuth is undefined and returned
    as 0 (the torsion is then the rotation about z).  At tilt = pi the
    decomposition is singular; a valid (azimuth, torsion) pair is returned.
    """
    try:
        R = np.asarray(R, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(f"R must be rotation matrices (..., 3, 3), got {R!r}") from None
    if R.shape[-2:] != (3, 3):
        raise InvalidInput(f"R must be rotation matrices (..., 3, 3), got shape {R.shape}")
    if not np.isfinite(R).all():
        raise InvalidInput("R contains NaN or inf")
    sin_tilt = np.hypot(R[..., 0, 2], R[..., 1, 2])
    tilt = np.arctan2(sin_tilt, R[..., 2, 2])
    tilted = sin_tilt > 1e-12
    azimuth = np.where(tilted, np.arctan2(R[..., 1, 2], R[..., 0, 2]), 0.0)
    # R = Rz(phi) Ry(t) Rz(psi): R[2,0] = -sin t cos psi, R[2,1] = sin t sin psi
    psi_tilted = np.arctan2(R[..., 2, 1], -R[..., 2, 0])
    # no tilt: R = Rz(phi + psi); tilt = pi: R = Rz(phi) Ry(pi) Rz(psi) with R[0,0] = -cos(phi - psi)
    psi_flat = np.where(R[..., 2, 2] > 0, np.arctan2(R[..., 1, 0], R[..., 0, 0]),
                        np.arctan2(R[..., 1, 0], -R[..., 0, 0]))
    psi = np.where(tilted, psi_tilted, psi_flat)
    torsion = np.angle(np.exp(1j * (azimuth + psi)))
    torsion = np.where(torsion <= -np.pi, torsion + 2 * np.pi, torsion)
    return azimuth, tilt, torsion
