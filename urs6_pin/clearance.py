"""Vectorised clearances between the robot's parts, for searches over many
poses and designs (the design synthesis).

Every part is bounded by a capsule (a segment and a radius) that contains the
coal shape of urs6_pin.collision, so a positive clearance here means no
interference there (the converse does not hold: the motors' cylinders are
taken as capsules).  The pairs are those urs6_pin.collision checks: links of
different legs, links and the motors of the other legs (and a distal link
and its own motor), links and the base plate, links of other legs and the
platform disc (as a sphere), links and the tool, and the motors among
themselves; not the marker plate and its bracket, which stand above the
ball-joint plane where no link reaches (the coal check includes them).
Distances in m, base frame.
"""
from __future__ import annotations

import numpy as np

from .collision import lowest_motor_point
from .design import Design

__all__ = ["segment_distance", "clearances", "CLEARANCE_KEYS"]

CLEARANCE_KEYS = ("links", "link_motor", "base_plate", "platform_tool", "motors")

_I, _J = np.triu_indices(6, 1)                        # pairs of different legs
_OI, _OJ = np.nonzero(~np.eye(6, dtype=bool))         # ordered pairs i != j


def segment_distance(p0, p1, q0, q1):
    """Distance between segments p0-p1 and q0-q1, broadcast over leading
    dims (Ericson, Real-Time Collision Detection, 5.1.9)."""
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a, e = (d1 * d1).sum(-1), (d2 * d2).sum(-1)
    f, c, b = (d2 * r).sum(-1), (d1 * r).sum(-1), (d1 * d2).sum(-1)
    den = a * e - b * b
    safe = den > 1e-14 * np.maximum(a * e, 1e-300)
    s = np.where(safe, np.clip((b * f - c * e) / np.where(safe, den, 1.0), 0, 1), 0.0)
    t = (b * s + f) / np.where(e > 0, e, 1.0)
    s = np.where(t < 0, np.clip(-c / np.where(a > 0, a, 1.0), 0, 1),
                 np.where(t > 1, np.clip((b - c) / np.where(a > 0, a, 1.0), 0, 1), s))
    t = np.clip((b * s + f) / np.where(e > 0, e, 1.0), 0, 1)
    diff = p0 + s[..., None] * d1 - (q0 + t[..., None] * d2)
    return np.sqrt((diff * diff).sum(-1))


def clearances(design: Design, b, c, P, R) -> dict:
    """Smallest clearance (m) of each group of :data:`CLEARANCE_KEYS` at N
    poses: ``b`` elbows (N, 6, 3), ``c`` ball centres (N, 6, 3), ``P``
    platform positions (N, 3), ``R`` rotations (N, 3, 3).  Returns a dict of
    (N,) arrays (``motors`` is a scalar: the motors do not move)."""
    s = design.shapes
    rp, rd = s.proximal_radius, s.distal_radius
    a = np.broadcast_to(design.a, b.shape)
    half = 0.5 * s.motor_length * design.u
    m0, m1 = design.a - half, design.a + half
    M0, M1 = np.broadcast_to(m0, b.shape), np.broadcast_to(m1, b.shape)
    links = np.minimum.reduce([
        (segment_distance(a[:, _I], b[:, _I], a[:, _J], b[:, _J]) - 2 * rp).min(-1),
        (segment_distance(b[:, _I], c[:, _I], b[:, _J], c[:, _J]) - 2 * rd).min(-1),
        (segment_distance(a[:, _OI], b[:, _OI], b[:, _OJ], c[:, _OJ]) - rp - rd).min(-1)])
    lm = np.minimum(   # proximal i and the motors of the other legs; distal i and every motor
        (segment_distance(a[:, _OI], b[:, _OI], M0[:, _OJ], M1[:, _OJ]) - s.motor_radius - rp).min(-1),
        (segment_distance(b[:, :, None], c[:, :, None], M0[:, None, :], M1[:, None, :])
         - s.motor_radius - rd).min((-1, -2)))
    z_plate = lowest_motor_point(design)               # top face of the base plate
    plate = np.minimum((b[..., 2] - rp).min(-1), (c[..., 2] - rd).min(-1)) - z_plate
    z_axis = R[:, :, 2]
    tool0, tool1 = P, P + s.tool_length * z_axis
    T0, T1 = tool0[:, None, :], tool1[:, None, :]
    pt = np.minimum.reduce([
        (segment_distance(a, b, T0, T1) - rp - s.tool_radius).min(-1),
        (segment_distance(b, c, T0, T1) - rd - s.tool_radius).min(-1),
        (segment_distance(a, b, P[:, None, :], P[:, None, :]) - rp
         - np.hypot(s.platform_radius, s.platform_thickness + float(design.c_platform[:, 2].max()))).min(-1)])
    motors = float((segment_distance(m0[_I], m1[_I], m0[_J], m1[_J]) - 2 * s.motor_radius).min())
    return {"links": links, "link_motor": lm, "base_plate": plate, "platform_tool": pt, "motors": motors}
