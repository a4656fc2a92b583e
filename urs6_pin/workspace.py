"""Target workspace of the robot (paper sections 4-5).

The target is a ball of 12 cm diameter around the home position, with the
platform tilted by up to 30 deg (any azimuth) and twisted by up to 60 deg
(Bonev's tilt-and-torsion angles relative to the home orientation).
"""
from __future__ import annotations

from dataclasses import dataclass
import math
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from .design import Design
from .force import force_capability_batch
from .kinematics import inverse_kinematics_batch, proximal_points, singularity_measures, singularity_measures_batch
from .rotations import tilt_torsion_to_rotation

__all__ = ["TargetWorkspace", "WorkspaceClassification", "classify"]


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


# ------------------------------------------------------------------ classification
class WorkspaceClassification(NamedTuple):
    """Per-pose criteria (each (N,) bool) and the values behind them.

    ``reachable``: eq. 25 holds for all legs (working mode); ``theta_ok``,
    ``elbow_ok``, ``cone_ok``: actuated range, elbow interior angle and
    ball-joint cone within the design's limits; ``regular``: det J has the
    sign it has at home, sigma_min of the dimensionless J and min |K_ii|/(b h)
    above their thresholds; ``strong``: guaranteed force above its threshold
    (True when no threshold is given).  ``ok`` is the conjunction.  Values of
    unreachable poses are 0 (their criteria are False)."""
    reachable: np.ndarray
    theta_ok: np.ndarray
    elbow_ok: np.ndarray
    cone_ok: np.ndarray
    regular: np.ndarray
    strong: np.ndarray
    sigma_min: np.ndarray
    k_min: np.ndarray
    force: np.ndarray

    @property
    def ok(self) -> np.ndarray:
        return self.reachable & self.theta_ok & self.elbow_ok & self.cone_ok & self.regular & self.strong


def classify(design: Design, rotations, positions, *, sigma_threshold: float = 0.05,
             k_threshold: float = 0.1, force_threshold: float | None = None) -> WorkspaceClassification:
    """Classify N poses (rotations (N, 3, 3), positions (N, 3), base frame),
    vectorised; interference is checked separately (urs6_pin.collision)."""
    R = np.asarray(rotations, dtype=float)
    P = np.asarray(positions, dtype=float)
    theta, reach = inverse_kinematics_batch(design, R, P, return_mask=True)
    n = len(P)
    sig = np.zeros(n)
    kmin = np.zeros(n)
    force = np.zeros(n)
    theta_ok = np.zeros(n, bool)
    elbow_ok = np.zeros(n, bool)
    cone_ok = np.zeros(n, bool)
    regular = np.zeros(n, bool)
    idx = np.flatnonzero(reach)
    if len(idx):
        Rr, Pr, th = R[idx], P[idx], theta[idx]
        m = singularity_measures_batch(design, Rr, Pr, th)
        home_sign = np.sign(singularity_measures(design, design.home).det_J)
        sig[idx], kmin[idx] = m.sigma_min, m.k_min
        regular[idx] = (np.sign(m.det_J) == home_sign) & (m.sigma_min > sigma_threshold) & (m.k_min > k_threshold)
        lo, hi = design.limits.theta[:, 0], design.limits.theta[:, 1]
        theta_ok[idx] = ((th >= lo) & (th <= hi)).all(1)
        b = proximal_points(design, th)
        c = np.einsum("njk,ik->nij", Rr, design.c_platform) + Pr[:, None, :]
        ba, bc = design.a - b, c - b
        cos_el = (ba * bc).sum(-1) / (design.b_length * design.h)
        el = np.arccos(np.clip(cos_el, -1, 1))
        elbow_ok[idx] = ((el >= design.limits.elbow[0]) & (el <= design.limits.elbow[1])).all(1)
        dl = np.einsum("njk,nij->nik", Rr, -bc) / design.h[:, None]          # C -> B in the platform frame
        cos_cone = (dl * design.ball_axis).sum(-1)
        cone_ok[idx] = (cos_cone >= np.cos(design.limits.ball_cone)).all(1)
        if force_threshold is not None:
            force[idx] = force_capability_batch(design, Rr, Pr)[0]
    strong = reach.copy() if force_threshold is None else (reach & (force > force_threshold))
    return WorkspaceClassification(reach, theta_ok, elbow_ok, cone_ok, regular, strong, sig, kmin, force)
