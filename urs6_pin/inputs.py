"""Checks of the arguments that cross the public edges of urs6_pin.

Every function here either returns its argument as the type the package works
with (a float array of the expected shape, a ``pinocchio.SE3``) or raises
:class:`~urs6_pin.exceptions.InvalidInput` naming the argument and saying what
was expected: wrong types (a string, None), wrong shapes, NaN or inf, a
rotation that is not a proper orthonormal matrix.  They are written for the
1 kHz loop: the accepting path is a handful of cheap operations.

Poses: one validator, one rule
    A pose is a ``pinocchio.SE3`` or a 4x4 homogeneous matrix (last row
    ``[0, 0, 0, 1]`` to 1e-12), finite, whose rotation is orthonormal to
    :data:`ORTHONORMAL_TOL` (``max |R^T R - I|``, the one tolerance of the
    package, :mod:`urs6_pin.rotations`) with det +1.  :func:`as_pose`,
    :func:`read_pose` and :func:`check_rotation_translation` apply exactly
    this; every module validates poses through them.

Copies of poses (``pin.SE3`` is mutable: ``M.translation[0] += 1`` changes M)
    * :func:`as_pose` always returns a *new* ``pin.SE3``, which the caller
      owns: what it changes in it never reaches the object it came from.
    * An object that keeps a pose it was given keeps ``as_pose(pose)``, its own
      copy, and every attribute, property or method that hands a kept pose
      out returns a copy (:class:`PoseField` does both for an attribute).
      So neither the caller's later changes to the pose it passed in nor its
      changes to a pose it got back alter the object's behaviour.  Arrays an
      object keeps are its own copies, read-only.
    * :func:`read_pose` validates without copying an SE3: for functions that
      only read the pose during the call and neither keep it nor return it
      (the 1 kHz paths: a copy costs about 0.2 us).
"""
from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from urs6_pin.exceptions import InvalidInput
from urs6_pin.rotations import ORTHONORMAL_TOL

__all__ = ["read_only_copy", "as_float_array", "vector6", "angles6", "finite_number", "check_rotation_translation", "as_pose",
           "read_pose", "PoseField", "ORTHONORMAL_TOL"]


def read_only_copy(x) -> np.ndarray:
    """A float array copy of ``x`` that cannot be written: what an immutable
    object (the design, its leg constants, a value object) keeps and hands
    out, so nobody changes it behind its back (the copy rule above)."""
    y = np.array(x, dtype=float)
    y.setflags(write=False)
    return y


def as_float_array(x, name: str, shape: tuple | None = None, what: str = "numbers") -> np.ndarray:
    """``x`` as a float array (of ``shape`` if given), finite; else InvalidInput."""
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(f"{name} must be {what}, got {x!r}") from None
    if shape is not None and a.shape != shape:
        raise InvalidInput(f"{name} must have shape {shape} ({what}), got shape {a.shape}")
    if not np.isfinite(a).all():
        raise InvalidInput(f"{name} contains NaN or inf: {x!r}")
    return a


def vector6(x, name: str) -> np.ndarray:
    """A twist or wrench argument: 6 finite numbers ordered [linear, angular]."""
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(f"{name} must be 6 numbers ordered [linear, angular], got {x!r}") from None
    if a.shape != (6,):
        raise InvalidInput(f"{name} must have shape (6,) ordered [linear, angular], got shape {a.shape}")
    if not math.isfinite(a.sum()):
        raise InvalidInput(f"{name} contains NaN or inf: {x!r}")
    return a


def angles6(theta, name: str = "theta") -> np.ndarray:
    """Six finite motor angles (rad), or per-motor values (torques, rates)."""
    try:
        th = np.asarray(theta, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(f"{name} must be 6 numbers (one per motor), got {theta!r}") from None
    if th.shape != (6,):
        raise InvalidInput(f"{name} must have shape (6,) (one value per motor), got shape {th.shape}")
    if not math.isfinite(th @ th):
        raise InvalidInput(f"{name} contains NaN or inf: {theta!r}")
    return th


def finite_number(x, name: str, *, positive: bool = False, nonnegative: bool = False) -> float:
    """A finite real scalar (bools refused), optionally > 0 or >= 0."""
    if isinstance(x, (bool, np.bool_)) or isinstance(x, str):
        raise InvalidInput(f"{name} must be a number, got {x!r}")
    try:
        v = float(x)
    except (TypeError, ValueError):
        raise InvalidInput(f"{name} must be a number, got {x!r}") from None
    if not math.isfinite(v):
        raise InvalidInput(f"{name} must be finite, got {v}")
    if positive and not v > 0:
        raise InvalidInput(f"{name} must be > 0, got {v}")
    if nonnegative and v < 0:
        raise InvalidInput(f"{name} must be >= 0, got {v}")
    return v


def check_rotation_translation(R: np.ndarray, p: np.ndarray, name: str = "pose") -> None:
    """Raise InvalidInput unless R (3, 3) is a finite proper rotation (to
    ``rotations.ORTHONORMAL_TOL``) and p (3,) finite.  Scalar Python: cheaper
    than numpy on 3x3."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = R.ravel().tolist()
    err = max(abs(r00 * r00 + r10 * r10 + r20 * r20 - 1.0), abs(r01 * r01 + r11 * r11 + r21 * r21 - 1.0),
              abs(r02 * r02 + r12 * r12 + r22 * r22 - 1.0), abs(r00 * r01 + r10 * r11 + r20 * r21),
              abs(r00 * r02 + r10 * r12 + r20 * r22), abs(r01 * r02 + r11 * r12 + r21 * r22))
    if not err < ORTHONORMAL_TOL:                  # also catches NaN (comparisons with NaN are False)
        if not np.isfinite(R).all():
            raise InvalidInput(f"{name} rotation contains NaN or inf")
        raise InvalidInput(f"{name} rotation is not orthonormal (max |R^T R - I| = {err:.3g})")
    if r00 * (r11 * r22 - r12 * r21) - r01 * (r10 * r22 - r12 * r20) + r02 * (r10 * r21 - r11 * r20) < 0:
        raise InvalidInput(f"{name} rotation is a reflection (det = -1)")
    x, y, z = p.tolist()
    if not math.isfinite(x + y + z):
        raise InvalidInput(f"{name} translation contains NaN or inf")


def read_pose(pose, name: str = "pose") -> pin.SE3:
    """``pose`` validated as :func:`as_pose` does, for reading only: an SE3 is
    returned as the caller's own object (no copy), a 4x4 matrix as a new SE3.
    Use it where the pose is read during the call and neither kept nor handed
    back; anything kept or returned must come from :func:`as_pose`."""
    if isinstance(pose, pin.SE3):
        check_rotation_translation(pose.rotation, pose.translation, name)
        return pose
    return _pose_from_matrix(pose, name)


def as_pose(pose, name: str = "pose") -> pin.SE3:
    """``pose`` (a ``pin.SE3`` or a 4x4 homogeneous matrix) as a validated,
    *new* ``pin.SE3`` that the caller owns (module docstring: copies).
    Raises InvalidInput naming ``name`` on a wrong type or shape, NaN or inf,
    a last row other than [0, 0, 0, 1], a rotation that is not orthonormal
    to ``ORTHONORMAL_TOL`` or a reflection."""
    if isinstance(pose, pin.SE3):
        check_rotation_translation(pose.rotation, pose.translation, name)
        return pose.copy()
    return _pose_from_matrix(pose, name)


def _pose_from_matrix(pose, name: str) -> pin.SE3:
    """A new SE3 from a 4x4 homogeneous matrix, validated."""
    try:
        T = np.asarray(pose, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(f"{name} must be a pinocchio.SE3 or a 4x4 homogeneous matrix, got {pose!r}") from None
    if T.shape != (4, 4):
        raise InvalidInput(f"{name} must be a pinocchio.SE3 or a 4x4 homogeneous matrix, got shape {T.shape}")
    if not np.isfinite(T).all() or np.abs(T[3] - (0, 0, 0, 1)).max() > 1e-12:
        raise InvalidInput(f"{name}: a 4x4 pose must be finite with last row [0, 0, 0, 1], got {T.tolist()}")
    R, p = T[:3, :3], T[:3, 3]
    check_rotation_translation(R, p, name)
    return pin.SE3(R, p)                                # copies R and p into the SE3


_NO_DEFAULT = object()


class PoseField:
    """An attribute holding a pose as its owner's own copy (module docstring).

    Assigning validates with :func:`as_pose` and keeps the copy (``None`` too
    if ``optional``); reading returns a new copy, so a caller changing the
    pose it passed in or the one it read back does not change the owner.
    The kept pose is in the instance's ``__dict__`` under ``"_" + name``: the
    owner's own methods may read ``self._<name>`` without a copy where they
    neither change it nor hand it out.

    Works as a plain class attribute and as a dataclass field (frozen ones
    too: the dataclass's ``__init__`` assigns through it)::

        @dataclass(frozen=True)
        class Tool:
            tip: pin.SE3 = PoseField(pin.SE3.Identity())   # PoseField() for a required field

    ``label``: how messages name the attribute (default its name); ``once``:
    the attribute can be set only once (a value object's pose, from which it
    derives the rest when it is made), a second assignment raises
    AttributeError."""

    def __init__(self, default=_NO_DEFAULT, *, optional: bool = False, label: str | None = None,
                 once: bool = False):
        self.optional = bool(optional)
        self.once = bool(once)
        self.label = label
        if default is not _NO_DEFAULT and not (default is None and optional):
            default = as_pose(default, "default")
        self._default = default

    def __set_name__(self, owner, name: str) -> None:
        self.name, self.key = name, "_" + name
        if self.label is None:
            self.label = name

    def __get__(self, obj, owner=None):
        if obj is None:                          # class access: the default (a dataclass reads it once)
            if self._default is _NO_DEFAULT:
                raise AttributeError(f"{owner.__name__}.{self.name} has no default")
            return None if self._default is None else self._default.copy()
        try:
            M = obj.__dict__[self.key]
        except KeyError:
            raise AttributeError(f"{type(obj).__name__}.{self.name} was never set") from None
        return None if M is None else M.copy()

    def __set__(self, obj, value) -> None:
        if self.once and self.key in obj.__dict__:
            raise AttributeError(f"{type(obj).__name__}.{self.name} is set once, when the object is made; "
                                 f"make a new {type(obj).__name__} instead")
        if value is None and self.optional:
            obj.__dict__[self.key] = None
            return
        obj.__dict__[self.key] = as_pose(value, self.label)
