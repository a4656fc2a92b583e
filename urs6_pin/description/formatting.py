"""The one way the generated robot descriptions write numbers and rotations,
so that the files are the same bytes on every machine.

The URDF, closures and MJCF writers (:mod:`urs6_pin.description.urdf`,
:mod:`urs6_pin.description.mjcf`) compute their numbers from the design with
numpy, BLAS, libm and Eigen, whose last bits depend on the machine (SIMD
width, FMA, library versions).  Printed in full (``repr``), that noise reaches
the files: an axis ``1 -2.8e-17 7.1e-16`` on one machine is ``1 0 7.08e-16``
on another.

The rule (:func:`format_group`).  The numbers are written by groups, a group
being what one attribute holds (a position, an axis, roll-pitch-yaw angles,
a quaternion, a size) or one inertia tensor; SI units (m, rad, kg, kg m^2,
N m, s):

1. a number of magnitude below :data:`ZERO_BELOW` = 1e-12 is written ``0``:
   no physical quantity of this robot is that small (the smallest, products
   and moments of inertia, are above 1e-8 kg m^2 or exactly zero), so the
   arithmetic noise about zero prints the same everywhere, and ``-0`` never
   appears;
2. every other number is rounded (exactly, half to even, by :mod:`decimal`
   on the double's exact value) to the group's *quantum*: the last of
   :data:`SIGNIFICANT_DIGITS` = 12 significant digits of the group's largest
   magnitude, but never coarser than 1e-12.  Lengths (below 1 m), angles
   (up to pi) and unit vectors are thus written to 1e-12 m, rad; a small
   component of a vector to the same 1e-12 as its largest (its noise is the
   noise of the largest, not of its own size); an inertia tensor to 12
   significant digits of its largest moment.

A number read back from a file is within half a quantum (5e-13 m, rad;
5e-12 relative to an inertia tensor's largest entry) of the design's.  Two
machines whose results differ in the last bits print the same text unless a
number falls within those few ulps of a rounding boundary (a chance of order
1e-4 per number, noise of 1e-16 against a quantum of 1e-12): the tests perturb
every input of the design by a few ulps and check the files do not change
(``tests/test_urdf.py``).

Rotations are written through :func:`rpy` (URDF) and :func:`quaternion_wxyz`
(MJCF), which pick one representation where the usual conversions switch
branch on noise: at the roll-pitch-yaw singularity (pitch +-pi/2) the yaw is
0, an angle of +-pi is +pi, and the quaternion's sign makes its first
component of magnitude >= :data:`ZERO_BELOW` positive.

A model built in memory (not a file) can take every double as it is:
:data:`EXACT_FORMAT` (``repr``, the shortest text that reads back as the same
double), so that it matches the design to the last bit.
"""
from __future__ import annotations

import math
from decimal import Decimal
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from urs6_pin.exceptions import InvalidInput

__all__ = ["SIGNIFICANT_DIGITS", "ZERO_BELOW", "format_group", "format_numbers", "format_number", "NumberFormat",
           "FILE_FORMAT", "EXACT_FORMAT", "rpy", "quaternion_wxyz"]

SIGNIFICANT_DIGITS = 12
ZERO_BELOW = 1e-12


def _finite(values) -> np.ndarray:
    v = np.ravel(np.asarray(values, dtype=float))
    if not np.isfinite(v).all():
        raise InvalidInput(f"cannot write {v.tolist()} into a robot description: every number must be finite "
                           "(check the design for a degenerate geometry)")
    return v


def _decimal_text(d: Decimal) -> str:
    """Plain text of a decimal: no trailing zeros, no exponent above 1, ``0`` for either zero."""
    if d == 0:
        return "0"
    d = d.normalize()
    if d.as_tuple().exponent > 0:
        d = d.quantize(Decimal(1))
    return format(d, "g").replace("E", "e")


def _repr_text(x: float) -> str:
    if x == 0.0:
        return "0"
    r = repr(float(x))
    return r[:-2] if r.endswith(".0") else r


def format_group(values, zero_below: float = ZERO_BELOW, *, exact: bool = False) -> list[str]:
    """The texts of a group of numbers (any shape, read row-major) by the
    module's rule: 0 below ``zero_below``, the rest rounded to the group's
    quantum (12 significant digits of the largest magnitude, at most 1e-12).
    ``zero_below=0`` keeps small numbers (solver settings such as a
    tolerance, which are given, not computed: written as given, to 12
    significant digits).  ``exact``: every double as it is (``repr``), for
    a description built in memory (not for a file).  Raises
    :class:`~urs6_pin.exceptions.InvalidInput` for a NaN or an infinity,
    which no description can hold."""
    v = _finite(values)
    if exact:
        return [_repr_text(x) for x in v]
    kept = np.abs(v) >= zero_below if zero_below > 0 else v != 0
    if not kept.any():
        return ["0"] * len(v)
    top = float(np.abs(v[kept]).max())
    exponent = math.floor(math.log10(top)) - (SIGNIFICANT_DIGITS - 1)
    if zero_below > 0:
        exponent = min(exponent, round(math.log10(ZERO_BELOW)))
    quantum = Decimal(1).scaleb(exponent)
    return [_decimal_text(Decimal(float(x)).quantize(quantum)) if k else "0" for x, k in zip(v, kept)]


def format_numbers(values, zero_below: float = ZERO_BELOW, *, exact: bool = False) -> str:
    """:func:`format_group` of ``values``, separated by single spaces (one attribute's text)."""
    return " ".join(format_group(values, zero_below, exact=exact))


def format_number(x, zero_below: float = ZERO_BELOW, *, exact: bool = False) -> str:
    """The text of one number, a group of its own (:func:`format_group`):
    ``0.1``, ``20``, ``1e-12``."""
    return format_group([x], zero_below, exact=exact)[0]


def _canonical_angle(a: float) -> float:
    """``a`` (rad, in [-pi, pi]) with -pi (to :data:`ZERO_BELOW`) written as +pi."""
    return a + 2.0 * math.pi if a < -math.pi + ZERO_BELOW else a


def rpy(R, zero_below: float = ZERO_BELOW) -> np.ndarray:
    """Roll, pitch, yaw (3,), rad, of a rotation matrix (3, 3) in the URDF
    convention ``R = Rz(yaw) Ry(pitch) Rx(roll)`` (fixed axes x, y, z):
    pitch in [-pi/2, pi/2], roll and yaw in (-pi, pi].  At the singularity
    (``hypot(R00, R10) < zero_below``, pitch +-pi/2, where only yaw - roll or
    yaw + roll is defined) yaw is 0; ``zero_below=0`` for a model built in
    memory (:data:`EXACT_FORMAT`: the yaw of the noise, which represents ``R``
    exactly).  Roll comes from the second row of ``Rz(yaw)^T R`` (Eigen's
    formula, exact to rounding even near the singularity), so
    ``pinocchio.rpy.rpyToMatrix`` of the result is ``R`` to 2e-15 (to 2e-12
    within ``zero_below`` of the singularity).  (Pinocchio's ``matrixToRpy``
    uses Eigen's Euler angles, whose branch at the singularity depends on
    noise and on the Eigen version.)"""
    R = np.asarray(R, dtype=float)
    c = math.hypot(R[0, 0], R[1, 0])
    pitch = math.atan2(-R[2, 0], c)
    yaw = math.atan2(R[1, 0], R[0, 0]) if c >= zero_below else 0.0
    sy, cy = math.sin(yaw), math.cos(yaw)
    roll = math.atan2(sy * R[0, 2] - cy * R[1, 2], cy * R[1, 1] - sy * R[0, 1])
    return np.array([_canonical_angle(roll), pitch, _canonical_angle(yaw)])


def quaternion_wxyz(R, zero_below: float = ZERO_BELOW) -> np.ndarray:
    """The unit quaternion ``(w, x, y, z)`` (4,) of a rotation matrix (3, 3),
    the MJCF order, its components of magnitude below ``zero_below`` set to 0
    and its sign making the first nonzero component positive (so ``w >=
    0``, and a half-turn, ``w = 0``, has one representation).  ``zero_below=0``
    for a model built in memory (:data:`EXACT_FORMAT`)."""
    x, y, z, w = pin.Quaternion(np.asarray(R, dtype=float)).normalized().coeffs()
    q = np.array([w, x, y, z])
    q[np.abs(q) < zero_below] = 0.0
    if q[np.flatnonzero(q)[0]] < 0:
        q = -q
    return q + 0.0                                  # no -0.0


class NumberFormat(NamedTuple):
    """The module's functions, as text, with ``exact`` fixed: what the
    writers take (:data:`FILE_FORMAT` for files, :data:`EXACT_FORMAT` for a
    model built in memory)."""
    exact: bool = False

    def number(self, x, zero_below: float = ZERO_BELOW) -> str:
        """:func:`format_number` of ``x``."""
        return format_number(x, zero_below, exact=self.exact)

    def numbers(self, values, zero_below: float = ZERO_BELOW) -> str:
        """:func:`format_numbers` of ``values`` (one group)."""
        return format_numbers(values, zero_below, exact=self.exact)

    def group(self, values, zero_below: float = ZERO_BELOW) -> list[str]:
        """:func:`format_group` of ``values``."""
        return format_group(values, zero_below, exact=self.exact)

    def rpy(self, R) -> str:
        """The text of :func:`rpy` of the rotation ``R`` (3, 3)."""
        return self.numbers(rpy(R, 0.0 if self.exact else ZERO_BELOW))

    def quaternion_wxyz(self, R) -> str:
        """The text of :func:`quaternion_wxyz` of the rotation ``R`` (3, 3)."""
        return self.numbers(quaternion_wxyz(R, 0.0 if self.exact else ZERO_BELOW))


FILE_FORMAT = NumberFormat(exact=False)
"""The rule of the module: the same text on every machine."""
EXACT_FORMAT = NumberFormat(exact=True)
"""Every double as it is (``repr``): for models built in memory, not for files."""
