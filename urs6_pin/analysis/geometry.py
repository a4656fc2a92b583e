"""Parametric families of 6-URS geometries (used to synthesise designs).

:class:`LegGeometry` gives each of the six legs its own eight parameters;
:class:`SymmetricGeometry` is the three-fold symmetric family: three
identical pairs, 120 deg apart, the two legs of a pair mirror images of each
other about the pair's bisecting plane (z and the bisector direction).
Mirrored legs get their motor axis negated, so that a positive theta moves
every proximal link the same way.  :func:`build_design` turns either into a
validated :class:`~urs6_pin.model.design.Design` (home orientation = base axes).

Parameters of leg i, lengths in m, angles in rad:

    base_radius, base_azimuth      A_i on a circle in the base plane (z = 0)
    axis_azimuth, axis_elevation   motor axis u_i in the local (radial,
                                   tangential, z) frame at A_i:
                                   u = cos(el)(cos(az) e_t + sin(az) e_r) + sin(el) e_z
    crank_length, crank_angle      B_i at home: A_i + crank_length * d, d
                                   perpendicular to u, crank_angle measured
                                   about u from the direction (u x z) x u
    platform_radius, platform_azimuth  C_i in the platform plane (platform frame)

and one for all: ``home_height``, z of P at home (P at the platform centre).
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields, replace

import numpy as np
import pinocchio as pin

from urs6_pin.exceptions import DesignError

__all__ = ["LegGeometry", "SymmetricGeometry", "symmetric_legs", "leg_points", "build_design"]

LEG_PARAMETERS = ("base_radius", "base_azimuth", "axis_azimuth", "axis_elevation", "crank_length",
                  "crank_angle", "platform_radius", "platform_azimuth")


@dataclass(frozen=True)
class LegGeometry:
    """Six legs with independent parameters (each field a length-6 tuple, see
    the module docstring) and the home height (m)."""
    base_radius: tuple
    base_azimuth: tuple
    axis_azimuth: tuple
    axis_elevation: tuple
    crank_length: tuple
    crank_angle: tuple
    platform_radius: tuple
    platform_azimuth: tuple
    home_height: float

    def __post_init__(self):
        for name in LEG_PARAMETERS:
            v = tuple(float(x) for x in np.asarray(getattr(self, name), dtype=float).ravel())
            if len(v) != 6:
                raise DesignError(name, f"expected 6 values (one per leg), got {len(v)}")
            object.__setattr__(self, name, v)
        object.__setattr__(self, "home_height", float(self.home_height))

    def to_vector(self) -> np.ndarray:
        """(49,): the eight parameters of leg 0, then leg 1 ..., then home_height."""
        return np.concatenate([np.array([getattr(self, n) for n in LEG_PARAMETERS]).T.ravel(),
                               [self.home_height]])

    @classmethod
    def from_vector(cls, x) -> "LegGeometry":
        x = np.asarray(x, dtype=float)
        per = x[:48].reshape(6, 8).T
        return cls(*[tuple(per[k]) for k in range(8)], home_height=x[48])

    def as_dict(self):
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(self).items()}


@dataclass(frozen=True)
class SymmetricGeometry:
    """Three-fold symmetric geometry with mirrored pairs; lengths in m,
    angles in rad.  A_i are at +-base_half_angle about the pair bisectors
    (0, 120, 240 deg), C_i at +-platform_half_angle; the other parameters are
    those of the first leg of each pair (module docstring)."""
    base_radius: float = 0.12
    base_half_angle: float = np.radians(20.0)
    axis_azimuth: float = 0.0
    axis_elevation: float = 0.0
    crank_length: float = 0.08
    crank_angle: float = 0.0
    platform_radius: float = 0.05
    platform_half_angle: float = np.radians(40.0)
    home_height: float = 0.18

    def to_vector(self) -> np.ndarray:
        return np.array([getattr(self, f.name) for f in fields(self)], dtype=float)

    @classmethod
    def from_vector(cls, x) -> "SymmetricGeometry":
        return cls(*[float(v) for v in x])

    def as_dict(self):
        return {k: float(v) for k, v in asdict(self).items()}

    def legs(self) -> LegGeometry:
        """The same geometry as six independent legs: leg 2k at
        gamma_k - base_half_angle, its mirror image 2k+1 at gamma_k +
        base_half_angle with the axis azimuth and elevation negated (so that
        u is the negated mirror image) and the same crank angle."""
        vals = {n: [] for n in LEG_PARAMETERS}
        for pair in range(3):
            gamma = 2 * np.pi * pair / 3
            for sgn in (1.0, -1.0):
                vals["base_radius"].append(self.base_radius)
                vals["base_azimuth"].append(gamma - sgn * self.base_half_angle)
                vals["axis_azimuth"].append(sgn * self.axis_azimuth)
                vals["axis_elevation"].append(sgn * self.axis_elevation)
                vals["crank_length"].append(self.crank_length)
                vals["crank_angle"].append(self.crank_angle)
                vals["platform_radius"].append(self.platform_radius)
                vals["platform_azimuth"].append(gamma - sgn * self.platform_half_angle)
        return LegGeometry(**vals, home_height=self.home_height)


def leg_points(g):
    """(a, u, b0, c_platform, home_position) arrays of a :class:`LegGeometry`
    or :class:`SymmetricGeometry`; h follows as |C_i(home) - b0_i|."""
    if isinstance(g, SymmetricGeometry):
        g = g.legs()
    br, baz = np.array(g.base_radius), np.array(g.base_azimuth)
    er = np.stack([np.cos(baz), np.sin(baz), np.zeros(6)], 1)
    et = np.stack([-np.sin(baz), np.cos(baz), np.zeros(6)], 1)
    ez = np.array([0.0, 0.0, 1.0])
    a = br[:, None] * er
    az, el = np.array(g.axis_azimuth)[:, None], np.array(g.axis_elevation)[:, None]
    u = np.cos(el) * (np.cos(az) * et + np.sin(az) * er) + np.sin(el) * ez
    ref = np.cross(np.cross(u, ez), u)
    n = np.linalg.norm(ref, axis=1)
    vertical = n < 1e-9                                   # u along z: measure from u x e_r
    ref[vertical] = np.cross(u[vertical], er[vertical])
    ref /= np.linalg.norm(ref, axis=1, keepdims=True)
    side = np.cross(u, ref)
    ca = np.array(g.crank_angle)[:, None]
    b0 = a + np.array(g.crank_length)[:, None] * (np.cos(ca) * ref + np.sin(ca) * side)
    paz = np.array(g.platform_azimuth)
    c = np.array(g.platform_radius)[:, None] * np.stack([np.cos(paz), np.sin(paz), np.zeros(6)], 1)
    return a, u, b0, c, np.array([0.0, 0.0, g.home_height])


def symmetric_legs(g: SymmetricGeometry):
    """(a, u, b0, c_platform, home_position) of a symmetric geometry."""
    return leg_points(g)


def build_design(g, template, *, name: str | None = None, ball_axis=None, source: str = "<geometry>"):
    """A validated Design with the geometry ``g`` and every other field
    (limits, masses, motors, shapes) from ``template``, with what depends on
    the geometry rescaled: the links' transverse inertias with the square of
    their mean lengths, the base plate radius to max |A_i| + 5 cm, the
    platform disc to max |C_i| + 1 cm (its inertia that of a disc).  The home
    orientation is the base's, the working mode the branch with theta = 0 at
    home, and ``ball_axis`` (6, 3), platform frame, the ball-joint socket
    axes (None: the home distal directions).  Raises DesignError for a
    degenerate geometry (home on a leg's reach boundary, zero-length links)."""
    a, u, b0, c, home = leg_points(g)
    h = np.linalg.norm(c + home - b0, axis=1)
    Kh = (np.cross(b0 - a, c + home - a) * u).sum(1)      # K_ii at home: its sign picks the branch
    wm = np.where(Kh > 0, 0, 1).astype(int)
    wm.setflags(write=False)

    def fixed(x):
        y = np.array(x, dtype=float)
        y.setflags(write=False)
        return y

    t = template
    bl = float(np.linalg.norm(b0 - a, axis=1).mean())
    sig = lambda x: float(f"{x:.6e}")                     # noqa: E731  (as the design file writes them)
    mm_up = lambda x: math.ceil(round(x * 1e3, 6)) / 1e3  # noqa: E731  (sizes rounded up to the mm)
    proximal = replace(t.proximal, transverse=sig(t.proximal.transverse * (bl / float(t.b_length.mean())) ** 2))
    distal = replace(t.distal, transverse=sig(t.distal.transverse * (float(h.mean()) / float(t.h.mean())) ** 2))
    pr = mm_up(float(np.linalg.norm(c, axis=1).max()) + 0.01)
    shapes = replace(t.shapes, base_plate_radius=mm_up(float(np.linalg.norm(a[:, :2], axis=1).max()) + 0.05),
                      platform_radius=pr)
    m = t.platform_mass
    inertia = np.diag([sig(m * pr ** 2 / 4), sig(m * pr ** 2 / 4), sig(m * pr ** 2 / 2)])
    return t.replace(name=name or t.name, a=fixed(a), u=fixed(u), b0=fixed(b0), h=fixed(h),
                     c_platform=fixed(c), home=pin.SE3(np.eye(3), home), working_mode=wm,
                     proximal=proximal, distal=distal, shapes=shapes, platform_inertia=fixed(inertia),
                     platform_com=fixed(np.zeros(3)),
                     ball_axis=None if ball_axis is None else fixed(ball_axis), source=source)
