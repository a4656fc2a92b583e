"""Compliant contact between the tool peg and a hole block, for the simulator.

Each contact of :func:`urs6_pin.collision.peg_contacts` (point, normal from
the block into the peg, depth) gives a normal force ``max(0, k depth - c vn)``
(``vn`` the separating speed of the peg point along the normal) and a
regularised Coulomb friction ``-mu fn vt / sqrt(|vt|^2 + v_slip^2)`` against
the sliding velocity ``vt``.  The wrench on the platform is the sum of the
forces and their moments about P, base frame (``[force, moment]``).

Limitation: coal returns one point for a face-on-face contact (the peg's end
face flat on the block face), somewhere on the contact patch, so such a
contact also carries a moment of up to |F| r_peg about the peg axis' normal
that a distributed pressure would not; contacts on the chamfer and the hole
wall, which guide the insertion, are line or point contacts and unaffected.

Stability with the simulator's explicit integrator needs ``sqrt(k / m) h``
well below 1 (m ~ 0.5 kg the apparent mass at the tool): the defaults
(2e4 N/m, 60 N s/m) are stable at h = 1 ms; stiffer contacts need substeps.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from .collision import HoleBlock, peg_contacts

__all__ = ["CompliantContact"]


@dataclass
class CompliantContact:
    """Spring-damper contact with friction between the tool and ``block``.

    ``block_in_world``: the block's pose is in the world frame (fixed to the
    bench while the base moves with the passive arm); otherwise in the base
    frame.  Units: N/m, N s/m, dimensionless friction coefficient, m/s."""
    block: HoleBlock
    stiffness: float = 2e4
    damping: float = 60.0
    friction: float = 0.3
    slip_velocity: float = 1e-3
    block_in_world: bool = False

    def wrench(self, sim) -> np.ndarray:
        """Wrench (6,) of the block on the platform, ``[force, moment about P]``, base frame."""
        pose = sim.platform_pose
        twist = sim.platform_twist
        if self.block_in_world:
            base = sim.base_pose
            contacts = peg_contacts(sim.design, base * pose, self.block)
            Rb_T = base.rotation.T
            pts = [(base.actInv(c.point), Rb_T @ c.normal, c.depth) for c in contacts]
            v_block, w_block = _block_motion_in_base(sim)
        else:
            pts = [(c.point, c.normal, c.depth) for c in peg_contacts(sim.design, pose, self.block)]
            v_block, w_block = np.zeros(3), np.zeros(3)
        p = pose.translation
        out = np.zeros(6)
        for x, n, depth in pts:
            r = x - p
            vrel = twist[:3] + np.cross(twist[3:], r) - (v_block + np.cross(w_block, x))
            vn = vrel @ n
            fn = self.stiffness * depth - self.damping * vn
            if fn <= 0.0:
                continue
            vt = vrel - vn * n
            f = fn * n - self.friction * fn * vt / np.sqrt(vt @ vt + self.slip_velocity ** 2)
            out[:3] += f
            out[3:] += np.cross(r, f)
        return out


def _block_motion_in_base(sim):
    """Velocity field of world-fixed points seen in the moving base frame:
    (v0, w) with xdot_B = v0 + w x x_B (central differences of the base pose)."""
    bm, t, h = sim.base_motion, sim.time, sim.base_motion.h
    M0, M1, Mm = bm.pose(t), bm.pose(t + h), bm.pose(t - h)
    w_body = pin.log3(Mm.rotation.T @ M1.rotation) / (2 * h)        # base angular velocity, base axes
    v_org = M0.rotation.T @ (M1.translation - Mm.translation) / (2 * h)
    # x_B = R^T (x_W - p): xdot_B = -w_body x x_B - R^T pdot
    return -v_org, -w_body
