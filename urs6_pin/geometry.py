"""Parametric families of 6-URS geometries (used to choose and synthesise designs).

:func:`symmetric_legs` places the six legs in three identical pairs, 120 deg
apart, the two legs of a pair mirror images of each other about the pair's
bisecting plane (z and the bisector direction).  Mirrored legs get their motor
axis negated, so that a positive theta moves every proximal link the same way.
"""
from __future__ import annotations

from dataclasses import dataclass, asdict

import numpy as np

__all__ = ["SymmetricGeometry", "symmetric_legs"]


@dataclass(frozen=True)
class SymmetricGeometry:
    """Three-fold symmetric geometry; lengths in m, angles in rad.

    base_radius, base_half_angle   A_i on a circle in the base plane (z = 0),
                                   at +-base_half_angle about the pair bisector
    axis_azimuth, axis_elevation   motor axis u in the local (radial, tangential,
                                   z) frame of A_i
    crank_length, crank_angle      B_i at home: A_i + crank_length * d, d
                                   perpendicular to u, crank_angle measured
                                   about u from the direction (u x z) x u
    platform_radius, platform_half_angle  C_i in the platform plane
    home_height                    z of P at home (P at the platform centre)
    """
    base_radius: float = 0.12
    base_half_angle: float = np.radians(20.0)
    axis_azimuth: float = 0.0
    axis_elevation: float = 0.0
    crank_length: float = 0.08
    crank_angle: float = 0.0
    platform_radius: float = 0.05
    platform_half_angle: float = np.radians(40.0)
    home_height: float = 0.18

    def as_dict(self):
        return {k: float(v) for k, v in asdict(self).items()}


def symmetric_legs(g: SymmetricGeometry):
    """(a, u, b0, c_platform, home_position) arrays of the geometry; h follows
    as |C_i(home) - b0_i|."""
    a, u, b0, c = [], [], [], []
    for pair in range(3):
        gamma = 2 * np.pi * pair / 3
        bis = np.array([np.cos(gamma), np.sin(gamma), 0.0])
        mirror = np.eye(3) - 2 * np.outer(np.cross([0, 0, 1.0], bis), np.cross([0, 0, 1.0], bis))
        az = gamma - g.base_half_angle
        ai = g.base_radius * np.array([np.cos(az), np.sin(az), 0.0])
        er = np.array([np.cos(az), np.sin(az), 0.0])
        et = np.array([-np.sin(az), np.cos(az), 0.0])
        ez = np.array([0.0, 0.0, 1.0])
        ui = (np.cos(g.axis_elevation) * (np.cos(g.axis_azimuth) * et + np.sin(g.axis_azimuth) * er)
              + np.sin(g.axis_elevation) * ez)
        ref = np.cross(np.cross(ui, ez), ui)
        if np.linalg.norm(ref) < 1e-9:
            ref = np.cross(ui, er)
        ref /= np.linalg.norm(ref)
        side = np.cross(ui, ref)
        di = np.cos(g.crank_angle) * ref + np.sin(g.crank_angle) * side
        bi = ai + g.crank_length * di
        azc = gamma - g.platform_half_angle
        ci = g.platform_radius * np.array([np.cos(azc), np.sin(azc), 0.0])
        for sgn in (1, -1):
            if sgn == 1:
                a.append(ai), u.append(ui), b0.append(bi), c.append(ci)
            else:
                a.append(mirror @ ai), u.append(-(mirror @ ui)), b0.append(mirror @ bi), c.append(mirror @ ci)
    home = np.array([0.0, 0.0, g.home_height])
    return np.array(a), np.array(u), np.array(b0), np.array(c), home
