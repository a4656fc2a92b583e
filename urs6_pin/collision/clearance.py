"""Vectorised clearances between the robot's parts, for searches over many
poses and designs (the design synthesis, the workspace's interference screen).

Every part is bounded by a capsule (a segment and a radius) or a sphere that
contains the coal shape of urs6_pin.collision.self_collision, so a positive clearance here
means no interference there (the converse does not hold: the motors'
cylinders are taken as capsules, the base plate as the half-space below its
top face).  The pairs are those urs6_pin.collision.self_collision checks: links of
different legs, links and the motors of the other legs (and a distal link
and its own motor), links and the base plate, proximal links and the
platform disc (as a sphere), links and the tool, the platform (sphere) and
the tool against the motors and the base plate, and the motors among
themselves.  So where :func:`smallest_clearance` is >= 0, coal finds no
interference.  Distances in m, base frame.
"""
from __future__ import annotations

import numpy as np

from urs6_pin.collision.self_collision import lowest_motor_point
from urs6_pin.model.design import Design

__all__ = ["segment_distance", "clearances", "smallest_clearance", "CLEARANCE_KEYS"]

CLEARANCE_KEYS = ("links", "link_motor", "base_plate", "platform_tool", "platform_base", "motors")

_I, _J = np.triu_indices(6, 1)                        # pairs of different legs
_OI, _OJ = np.nonzero(~np.eye(6, dtype=bool))         # ordered pairs i != j
BLOCK = 1024                                          # poses at a time: the temporaries stay in cache


def segment_distance(p0, p1, q0, q1):
    """Distance between segments p0-p1 and q0-q1, broadcast over leading
    dims (Ericson, Real-Time Collision Detection, 5.1.9)."""
    return _segment_distance(*(np.moveaxis(x, -1, 0) for x in np.broadcast_arrays(
        *(np.asarray(x, dtype=float) for x in (p0, p1, q0, q1)))))


def _segment_distance(p0, p1, q0, q1):
    """:func:`segment_distance` on component-first arrays (3, ...), which
    broadcast over their trailing dims: each operation runs on contiguous
    (...) arrays, a third of the numpy calls of the (..., 3) form."""
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0

    def dot(x, y):
        return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]

    a, e, f, c, b = dot(d1, d1), dot(d2, d2), dot(d2, r), dot(d1, r), dot(d1, d2)
    den = a * e - b * b
    safe = den > 1e-14 * np.maximum(a * e, 1e-300)
    ia, ie = 1.0 / np.where(a > 0, a, 1.0), 1.0 / np.where(e > 0, e, 1.0)
    s = np.where(safe, np.clip((b * f - c * e) / np.where(safe, den, 1.0), 0, 1), 0.0)
    t = (b * s + f) * ie
    s = np.where(t < 0, np.clip(-c * ia, 0, 1), np.where(t > 1, np.clip((b - c) * ia, 0, 1), s))
    t = np.clip((b * s + f) * ie, 0, 1)
    dx, dy, dz = (r[k] + s * d1[k] - t * d2[k] for k in range(3))
    return np.sqrt(dx * dx + dy * dy + dz * dz)


def _pair_groups(design: Design, b, c, P, R):
    """The checked pairs as ``{key: ([(p0, p1, q0, q1, radii)], [plane terms])}``:
    segment pairs whose clearance is the segment distance - radii, their end
    points component-first ((3, N, K), or broadcasting to it), and
    clearances already computed ((N,))."""
    s = design.shapes
    rp, rd = s.proximal_radius, s.distal_radius
    n = len(P)
    bT, cT = np.ascontiguousarray(np.moveaxis(b, -1, 0)), np.ascontiguousarray(np.moveaxis(c, -1, 0))  # (3, N, 6)
    aT = np.ascontiguousarray(design.a.T)[:, None, :]                                                 # (3, 1, 6)
    half = 0.5 * s.motor_length * design.u
    m0, m1 = (design.a - half).T[:, None, :], (design.a + half).T[:, None, :]                         # (3, 1, 6)
    z_plate = lowest_motor_point(design)               # top face of the base plate
    PT = np.ascontiguousarray(P.T)[:, :, None]                                                        # (3, N, 1)
    tool1 = PT + s.tool_length * np.ascontiguousarray(R[:, :, 2].T)[:, :, None]
    z_ball = float(design.c_platform[:, 2].max())
    r_disc = float(np.hypot(s.platform_radius, s.platform_thickness + z_ball))         # as synthesised
    r_plat = float(np.hypot(s.platform_radius, max(abs(z_ball), abs(z_ball + s.platform_thickness))))
    bI, bJ, cI, cJ = bT[..., _I], bT[..., _J], cT[..., _I], cT[..., _J]
    return {
        "links": ([(aT[..., _I], bI, aT[..., _J], bJ, 2 * rp), (bI, cI, bJ, cJ, 2 * rd),
                   (aT[..., _OI], bT[..., _OI], bT[..., _OJ], cT[..., _OJ], rp + rd)], []),
        # proximal i and the motors of the other legs; distal i and every motor
        "link_motor": ([(aT[..., _OI], bT[..., _OI], m0[..., _OJ], m1[..., _OJ], s.motor_radius + rp),
                        (bT[..., :, None], cT[..., :, None], m0[..., None, :], m1[..., None, :],
                         s.motor_radius + rd)], []),
        "base_plate": ([], [np.minimum((b[..., 2] - rp).min(-1), (c[..., 2] - rd).min(-1)) - z_plate]),
        "platform_tool": ([(aT, bT, PT, tool1, rp + s.tool_radius), (bT, cT, PT, tool1, rd + s.tool_radius),
                           (aT, bT, PT, PT, rp + r_disc)], []),
        # the platform (a sphere about P holding its disc) and the tool against the motors and the base plate
        "platform_base": ([(PT, PT, m0, m1, r_plat + s.motor_radius),
                           (PT, tool1, m0, m1, s.tool_radius + s.motor_radius)],
                          [P[:, 2] - r_plat - z_plate,
                           np.minimum(P[:, 2], tool1[2, :, 0]) - s.tool_radius - z_plate]),
    }, n


def _motors(design: Design) -> float:
    half = 0.5 * design.shapes.motor_length * design.u
    m0, m1 = design.a - half, design.a + half
    return float((segment_distance(m0[_I], m1[_I], m0[_J], m1[_J]) - 2 * design.shapes.motor_radius).min())


def clearances(design: Design, b, c, P, R) -> dict:
    """Smallest clearance (m) of each group of :data:`CLEARANCE_KEYS` at N
    poses: ``b`` elbows (N, 6, 3), ``c`` ball centres (N, 6, 3), ``P``
    platform positions (N, 3), ``R`` rotations (N, 3, 3).  Returns a dict of
    (N,) arrays (``motors`` is a scalar: the motors do not move)."""
    n = len(P)
    out = {k: np.empty(n) for k in CLEARANCE_KEYS[:-1]}
    for s0 in range(0, n, BLOCK):
        sl = slice(s0, s0 + BLOCK)
        groups, m = _pair_groups(design, b[sl], c[sl], P[sl], R[sl])
        for key, (segs, planes) in groups.items():
            out[key][sl] = np.minimum.reduce([(_segment_distance(p0, p1, q0, q1) - rs).reshape(m, -1).min(-1)
                                              for p0, p1, q0, q1, rs in segs] + planes)
    out["motors"] = _motors(design)
    return out


def smallest_clearance(design: Design, b, c, P, R) -> np.ndarray:
    """(N,) smallest clearance (m) over every group of :func:`clearances`
    (arguments as there): a lower bound of coal's smallest distance over the
    pairs urs6_pin.collision.self_collision checks, so where it is >= 0 coal finds no
    interference."""
    out = np.full(len(P), _motors(design))
    for s0 in range(0, len(P), BLOCK):
        sl = slice(s0, s0 + BLOCK)
        o = out[sl]
        groups, m = _pair_groups(design, b[sl], c[sl], P[sl], R[sl])
        for segs, planes in groups.values():
            for p0, p1, q0, q1, rs in segs:
                np.minimum(o, (_segment_distance(p0, p1, q0, q1) - rs).reshape(m, -1).min(-1), out=o)
            for v in planes:
                np.minimum(o, v, out=o)
    return out
