"""Target workspace of the robot (paper sections 4-5).

The target is a ball of 12 cm diameter around the home position, with the
platform tilted by up to 30 deg (any azimuth) and twisted by up to 60 deg
(Bonev's tilt-and-torsion angles relative to the home orientation).
"""
from __future__ import annotations

from dataclasses import dataclass
import math

import numpy as np
import pinocchio as pin

from .design import Design
from .rotations import tilt_torsion_to_rotation

__all__ = ["TargetWorkspace"]


@dataclass(frozen=True)
class TargetWorkspace:
    """Ball of ``radius`` (m) around home; tilt up to ``tilt`` and torsion up to
    +-``torsion`` (rad) relative to the home orientation."""
    radius: float = 0.06
    tilt: float = math.radians(30.0)
    torsion: float = math.radians(60.0)

    def sample(self, design: Design, n: int, rng: np.random.Generator, boundary_fraction: float = 0.0,
               corner_fraction: float = 0.0):
        """``n`` poses as arrays ``(R (n, 3, 3), p (n, 3))`` in the base frame.

        Positions are uniform in the ball, tilt azimuth uniform, tilt uniform
        over the spherical cap, torsion uniform.  The first
        ``boundary_fraction`` of the samples have their position on the sphere
        surface (orientation drawn as the others), and the first
        ``corner_fraction`` are at the corners of the 6D set: on the surface
        with full tilt and full torsion of random sign together."""
        v = rng.normal(size=(n, 3))
        v /= np.linalg.norm(v, axis=1, keepdims=True)
        r = self.radius * rng.random(n) ** (1.0 / 3.0)
        az = rng.uniform(-math.pi, math.pi, n)
        tilt = np.arccos(1.0 - rng.random(n) * (1.0 - math.cos(self.tilt)))
        tor = rng.uniform(-self.torsion, self.torsion, n)
        nb = int(round(boundary_fraction * n))
        r[:nb] = self.radius
        nc = int(round(corner_fraction * n))
        r[:nc] = self.radius
        tilt[:nc] = self.tilt
        tor[:nc] = self.torsion * np.where(rng.random(nc) < 0.5, -1.0, 1.0)
        R = design.home.rotation @ tilt_torsion_to_rotation(az, tilt, tor)
        p = design.home.translation + v * r[:, None]
        return R, p

    def sample_poses(self, design: Design, n: int, rng: np.random.Generator, boundary_fraction: float = 0.0):
        """Same as :meth:`sample`, as a list of ``pin.SE3``."""
        R, p = self.sample(design, n, rng, boundary_fraction)
        return [pin.SE3(R[i], p[i]) for i in range(n)]
