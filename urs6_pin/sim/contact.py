"""Peg-in-hole contact: the hole block, the peg-block contact geometry (coal),
and the compliant contact the simulator applies.

Frames and units (see :mod:`urs6_pin.conventions`): metres, base frame B;
every point and normal returned is in the base frame.

The block (:class:`HoleBlock`) is a set of convex coal pieces in the *block
frame* K: origin at the centre of the hole on the block's top face, z_K along
the hole axis out of the block (the outward normal of the top face), the block
occupying ``|x| <= size_x / 2, |y| <= size_y / 2, -size_z <= z <= 0``.  The
pose of K in the base frame is ``block.pose``.  The peg is the tool cylinder
of ``design.shapes``.  :class:`PegContactModel` finds the contacts (point,
normal from the block into the peg, depth) and owns the coal shapes and
solver objects it needs: whoever simulates a contact owns one (the
:class:`CompliantContact` does).

Compliant contact (:class:`CompliantContact`): each contact (point, normal from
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

import math
from dataclasses import dataclass, field
from typing import NamedTuple

import coal
import numpy as np
import pinocchio as pin

from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import PoseField, read_pose
from urs6_pin.model.design import Design

__all__ = ["HoleBlock", "Contact", "PegContactModel", "peg_contacts", "CompliantContact"]


@dataclass(frozen=True, eq=False)
class HoleBlock:
    """A rectangular block with a round hole and a chamfered entry.

    ``pose``: placement (``pin.SE3``) of the block frame K in the base frame:
    origin at the centre of the hole on the top face, z_K along the hole axis
    pointing out of the block.  The block occupies ``|x| <= size[0]/2,
    |y| <= size[1]/2, -size[2] <= z <= 0`` of K.  ``hole_diameter`` (m);
    ``chamfer_size`` (m, radial width of the chamfer at the top face, 0 for a
    sharp edge) and ``chamfer_angle`` (rad, between the chamfer surface and the
    hole axis; the chamfer depth is ``chamfer_size / tan(chamfer_angle)``);
    ``hole_depth`` (m) for a blind hole, None for a through hole.

    The round hole is represented by a regular polygon of ``segments`` sides
    whose faces are tangent to the hole cylinder (the polygon contains the
    circle): wall normals deviate by at most ``pi / segments`` from the radial
    direction, and the corners of the polygon are ``r (1 / cos(pi / segments) - 1)``
    outside the circle (0.2 % of r at 24 sides)."""
    pose: pin.SE3 = PoseField(once=True, label="HoleBlock.pose")
    size: tuple[float, float, float] = (0.06, 0.06, 0.03)
    hole_diameter: float = 0.0104
    chamfer_size: float = 0.0015
    chamfer_angle: float = math.radians(45.0)
    hole_depth: float | None = None
    segments: int = 24

    def __post_init__(self):
        size = tuple(float(x) for x in np.asarray(self.size, dtype=float).ravel())
        if len(size) != 3 or not all(math.isfinite(x) and x > 0 for x in size):
            raise InvalidInput(f"block size must be 3 positive lengths (m), got {self.size!r}")
        object.__setattr__(self, "size", size)
        r = 0.5 * float(self.hole_diameter)
        if not (math.isfinite(r) and r > 0):
            raise InvalidInput(f"hole_diameter must be > 0, got {self.hole_diameter!r}")
        if not (math.isfinite(self.chamfer_size) and self.chamfer_size >= 0):
            raise InvalidInput(f"chamfer_size must be >= 0, got {self.chamfer_size!r}")
        if not (0.0 < self.chamfer_angle < 0.5 * math.pi):
            raise InvalidInput(f"chamfer_angle must be in (0, pi/2) rad, got {self.chamfer_angle!r}")
        if not (isinstance(self.segments, int) and self.segments >= 8):
            raise InvalidInput(f"segments must be an int >= 8, got {self.segments!r}")
        if (r + self.chamfer_size) / math.cos(math.pi / self.segments) >= 0.5 * min(size[0], size[1]) - 1e-4:
            raise InvalidInput("the hole and its chamfer must fit inside the block's top face")
        depth = size[2] if self.hole_depth is None else float(self.hole_depth)
        if not (math.isfinite(depth) and self.chamfer_depth < depth <= size[2]):
            raise InvalidInput(f"hole_depth must be in (chamfer depth, size[2]], got {self.hole_depth!r}")

    @property
    def hole_radius(self) -> float:
        """Radius (m) of the hole, the apothem of its polygon."""
        return 0.5 * self.hole_diameter

    @property
    def chamfer_depth(self) -> float:
        """Depth (m) of the chamfer below the top face."""
        return self.chamfer_size / math.tan(self.chamfer_angle)

    def pieces(self) -> list[tuple[np.ndarray, list[np.ndarray]]]:
        """Convex decomposition in the block frame: a list of ``(vertices (n, 3),
        internal_normals)``, one per piece; ``internal_normals`` are the outward
        unit normals of the piece's faces that are shared with a neighbour
        piece (inside the block, not on its surface).

        Pieces: one prism per polygon side (the angular sector of that side,
        from the hole wall out to the block's sides, top to bottom, cut by the
        chamfer), plus for a blind hole the polygon prism under the hole."""
        sx, sy, sz = self.size
        n, r, s = self.segments, self.hole_radius, self.chamfer_size
        rc = 1.0 / math.cos(math.pi / n)               # circumradius / apothem
        half = 0.5 * np.array([sx, sy])
        out = []
        for k in range(n):
            a0, a1 = (2 * k - 1) * math.pi / n, (2 * k + 1) * math.pi / n
            d0, d1 = np.array([math.cos(a0), math.sin(a0)]), np.array([math.cos(a1), math.sin(a1)])
            rim = [_ray_to_box(d0, half)]
            for cx, cy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):          # block corners inside the sector
                c = half * (cx, cy)
                ang = (math.atan2(c[1], c[0]) - a0) % (2 * math.pi)
                if 0.0 < ang < a1 - a0:
                    rim.append(c)
            rim.append(_ray_to_box(d1, half))
            pts = [(x, y, z) for x, y in rim for z in (0.0, -sz)]
            for d in (d0, d1):
                pts.append((*(r * rc * d), -sz))
                pts.append((*((r + s) * rc * d), 0.0))
                if s > 0:
                    pts.append((*(r * rc * d), -self.chamfer_depth))
            internal = [np.array([math.sin(a0), -math.cos(a0), 0.0]), np.array([-math.sin(a1), math.cos(a1), 0.0])]
            out.append((np.array(pts), internal))
        if self.hole_depth is not None and self.hole_depth < sz:
            ring = [(r * rc * math.cos((2 * k + 1) * math.pi / n), r * rc * math.sin((2 * k + 1) * math.pi / n))
                    for k in range(n)]
            pts = [(x, y, z) for x, y in ring for z in (-self.hole_depth, -sz)]
            # its sides are all shared with the sector prisms
            out.append((np.array(pts), [np.array([math.cos(2 * k * math.pi / n), math.sin(2 * k * math.pi / n), 0.0])
                                        for k in range(n)]))
        return out

    def extended_pieces(self) -> list[np.ndarray]:
        """Vertices (n, 3), block frame, of each piece of :meth:`pieces`
        extended across its internal faces as far as it stays block material:
        for the sector of polygon side k, the part of the block beyond the
        plane of side k (and of its chamfer face); for the piece under a blind
        hole, the whole slab under the hole's bottom.  Used where the piece's
        own penetration is an artefact of its internal faces."""
        sx, sy, sz = self.size
        n, r, s = self.segments, self.hole_radius, self.chamfer_size
        half = 0.5 * np.array([sx, sy])
        out = []
        for k in range(n):
            e = np.array([math.cos(2 * k * math.pi / n), math.sin(2 * k * math.pi / n)])
            layers = [(r, -sz), (r + s, 0.0)] + ([(r, -self.chamfer_depth)] if s > 0 else [])
            out.append(np.array([(x, y, z) for rho, z in layers for x, y in _clip_box(half, e, rho)]))
        if self.hole_depth is not None and self.hole_depth < sz:
            out.append(np.array([(cx * half[0], cy * half[1], z) for cx in (-1, 1) for cy in (-1, 1)
                                 for z in (-sz, -self.hole_depth)]))
        return out


def _clip_box(half: np.ndarray, e: np.ndarray, rho: float) -> list[np.ndarray]:
    """Vertices of the rectangle |x| <= half cut to the half-plane e . x >= rho (2D)."""
    corners = [half * c for c in ((1, 1), (-1, 1), (-1, -1), (1, -1))]
    out = []
    for p, q in zip(corners, corners[1:] + corners[:1]):
        fp, fq = e @ p - rho, e @ q - rho
        if fp >= 0:
            out.append(p)
        if fp * fq < 0:
            out.append(p + fp / (fp - fq) * (q - p))
    return out


def _ray_to_box(d: np.ndarray, half: np.ndarray) -> np.ndarray:
    """Where the ray from the origin along the unit 2D vector d leaves the box |x| <= half."""
    t = min(half[j] / abs(d[j]) for j in range(2) if abs(d[j]) > 1e-15)
    return t * d


def _convex(points: np.ndarray):
    """coal convex hull of points (n, 3)."""
    v = coal.StdVec_Vec3s()
    for p in points:
        v.append(np.asarray(p, dtype=float))
    return coal.ConvexBase.convexHull(v, False, None)


class Contact(NamedTuple):
    """One peg-block contact, base frame.

    ``point`` (3,) m: midway between the deepest points of the peg and of the
    block; ``normal`` (3,) unit, pointing from the block into the peg (the
    direction of the force the block exerts on the peg); ``depth`` m, > 0:
    the penetration along ``normal``."""
    point: np.ndarray
    normal: np.ndarray
    depth: float


class PegContactModel:
    """Contacts between the tool (the peg) and one :class:`HoleBlock`.

    The peg is the tool cylinder of ``design.shapes`` (radius ``tool_radius``,
    from P to the tip P + ``tool_length`` z_P); with ``peg_chamfer`` > 0 (m) its
    tip edge is chamfered at 45 deg (a convex polytope of ``peg_sides`` sides).

    :meth:`contacts` computes, for each convex piece of the block
    (:meth:`HoleBlock.pieces`), coal's penetration (GJK/EPA minimum
    translation: depth, normal, and the point midway between the two deepest
    points) with the peg, after a separating-plane test on the pieces' faces
    that discards most pieces in numpy.  Two corrections make the result usable
    by a penalty (spring-damper) contact model:

    * a penetration normal that leans towards an internal face of its piece
      (a face shared with a neighbour piece) more than any of the piece's
      surface faces does is the artefact of a sliver of the peg crossing that
      internal face: the penetration of that piece is then taken against the
      piece extended across its internal faces (:meth:`HoleBlock.extended_pieces`,
      still block material), whose faces are all on the block's surface;
    * contacts with nearly the same normal (within one polygon step
      ``2 pi / segments`` + 2 deg) whose points are closer than the peg
      diameter are one contact: only the deepest is kept, so a peg resting on
      the top face over several pieces is pushed once, not once per piece.

    Continuity: each depth is a continuous function of the pose, and so is the
    deepest one; on a face the normal is that face's normal.  As with any
    minimum-translation contact, the normal of one piece switches where two
    of its escape directions tie (e.g. the peg rim over the edge between the
    top face and the chamfer), and a line contact along the polygonal hole or
    chamfer is reported as a few point contacts (every other polygon face);
    the normal turns by one polygon step from one hole-wall face to the next."""

    def __init__(self, design: Design, block: HoleBlock, peg_chamfer: float = 0.0, peg_sides: int = 32):
        if not isinstance(block, HoleBlock):
            raise InvalidInput(f"block must be a HoleBlock, got {type(block).__name__}")
        s = design.shapes
        self.design, self.block = design, block
        self.radius, self.length = s.tool_radius, s.tool_length
        if not (math.isfinite(peg_chamfer) and 0.0 <= peg_chamfer < min(self.radius, self.length)):
            raise InvalidInput(f"peg_chamfer must be in [0, tool_radius), got {peg_chamfer!r}")
        if not (isinstance(peg_sides, int) and peg_sides >= 8):
            raise InvalidInput(f"peg_sides must be an int >= 8, got {peg_sides!r}")
        self.peg_chamfer = float(peg_chamfer)
        self.peg = self._peg_shape(peg_sides)
        self._K = block.pose
        self._Kinv = block.pose.inverse()
        self._peg_center = np.array([0.0, 0.0, 0.5 * self.length])   # platform frame
        self._half_length = 0.5 * self.length
        pieces = block.pieces()
        self._shapes = [_convex(v) for v, _ in pieces]
        self._functors = [coal.ComputeCollision(sh, self.peg) for sh in self._shapes]
        normals = [np.array(sh.normals()) for sh in self._shapes]
        self._internal = [self._internal_tests(nk, internal) for nk, (_, internal) in zip(normals, pieces)]
        # the functors keep raw pointers to the shapes: the shapes must live as long as they do
        self._extended_shapes = [_convex(v) for v in block.extended_pieces()]
        self._fallback = [coal.ComputeCollision(sh, self.peg) for sh in self._extended_shapes]
        self._face_n = np.vstack(normals)                                # (F, 3), block frame
        # inside a piece: n . x <= o; a peg with both end centres beyond o + radius is outside
        self._face_o_r = self.radius - np.concatenate([np.array(sh.offsets()) for sh in self._shapes])
        self._face_start = np.cumsum([0] + [len(n) for n in normals[:-1]])
        self._request = coal.CollisionRequest()
        self._request.enable_contact = True
        self._request.num_max_contacts = 1
        # EPA's defaults (1e-6, 64 iterations) leave up to ~5 deg of error on the
        # normal of a flat peg end lying on a face; these make it exact to 1e-9
        self._request.epa_tolerance = 1e-8
        self._request.epa_max_iterations = 128
        self._result = coal.CollisionResult()
        self._identity = coal.Transform3s()
        self._merge_cos = math.cos(2 * math.pi / block.segments + math.radians(2.0))
        # no real contact is deeper than the peg is wide: deeper is a failed EPA (counted in ``rejected``)
        self._max_depth = self.radius
        #: penetration queries coal answered with a failed EPA, replaced or dropped
        self.rejected = 0
        self._merge_dist2 = (2.0 * self.radius) ** 2

    _LEAN_TOL = 0.05

    @classmethod
    def _internal_tests(cls, face_normals: np.ndarray, internal: list[np.ndarray]) -> list[tuple]:
        """``(m0, m1, m2, limit)`` per internal face of a piece: a penetration
        normal n with ``n . m > limit`` leans towards that internal face more
        than any exposed face of the piece does (plus ``_LEAN_TOL``), so it
        comes from a sliver of the peg across the face, not from the surface."""
        out = []
        for m in internal:
            dots = face_normals @ m
            exposed = dots[dots < 1.0 - 1e-9]                 # the face itself has n . m = 1
            out.append((*m.tolist(), float(exposed.max()) + cls._LEAN_TOL))
        return out

    def _peg_shape(self, sides: int):
        r, L, c = self.radius, self.length, self.peg_chamfer
        if c == 0.0:
            return coal.Cylinder(r, L)
        ang = np.linspace(0.0, 2 * math.pi, sides, endpoint=False)
        ring = np.column_stack([np.cos(ang), np.sin(ang), np.zeros(sides)])
        z = np.array([0.0, 0.0, 1.0])
        pts = np.vstack([r * ring - 0.5 * L * z, r * ring + (0.5 * L - c) * z, (r - c) * ring + 0.5 * L * z])
        return _convex(pts)

    def _candidates(self, c: np.ndarray, a: np.ndarray) -> list[int]:
        """Indices of the pieces that no face plane separates from the peg of
        centre c and unit axis a (block frame).  The peg lies in the convex
        hull of its two end discs, so on the side of a face plane where both
        end centres are farther than its radius it is separated."""
        fn = self._face_n
        sep = fn @ c - self._half_length * np.abs(fn @ a) > self._face_o_r
        return np.flatnonzero(~np.logical_or.reduceat(sep, self._face_start)).tolist()

    def _raw_contacts(self, tf: coal.Transform3s, candidates: list[int]) -> list[tuple[float, list, list]]:
        """(depth, point, normal) in the block frame of every candidate piece
        the peg at ``tf`` penetrates; a piece whose normal leans into a
        neighbour is replaced by its extension (see the class docstring)."""
        res, req, I, functors, internal = self._result, self._request, self._identity, self._functors, self._internal
        out = []
        for k in candidates:
            res.clear()
            if not functors[k](I, tf, req, res):
                continue
            ct = res.getContact(0)
            n0, n1, n2 = n = ct.normal.tolist()
            if any(n0 * m0 + n1 * m1 + n2 * m2 > limit for m0, m1, m2, limit in internal[k]):
                res.clear()                                     # an artefact of an internal face:
                if not self._fallback[k](I, tf, req, res):      # use the piece extended across it
                    continue                                    # (it holds the piece: not seen to happen)
                ct = res.getContact(0)
                n = ct.normal.tolist()
            depth = -ct.penetration_depth
            if not depth < self._max_depth or not math.isfinite(sum(n)):
                # coal's EPA failed (seen: a depth of DBL_MAX with a made-up normal when the peg's end face
                # is flush with a face of the piece): the piece extended across its internal faces, then none
                res.clear()
                self.rejected += 1
                if not self._fallback[k](I, tf, req, res):
                    continue
                ct = res.getContact(0)
                n = ct.normal.tolist()
                depth = -ct.penetration_depth
                if not depth < self._max_depth or not math.isfinite(sum(n)):
                    continue
            if depth > 0.0:
                out.append((depth, ct.pos.tolist(), n))
        return out

    def _merge(self, raw: list[tuple[float, list, list]]) -> list[tuple[float, list, list]]:
        """The deepest of each group of contacts with nearly the same normal
        and nearby points."""
        raw.sort(key=lambda t: -t[0])
        kept = []
        mc, md2 = self._merge_cos, self._merge_dist2
        for d, p, n in raw:
            if not any(n[0] * n2[0] + n[1] * n2[1] + n[2] * n2[2] > mc
                       and (p[0] - p2[0]) ** 2 + (p[1] - p2[1]) ** 2 + (p[2] - p2[2]) ** 2 < md2
                       for _, p2, n2 in kept):
                kept.append((d, p, n))
        return kept

    def contacts(self, platform_pose) -> list[Contact]:
        """Contacts of the peg with the block at ``platform_pose`` (placement
        of the platform frame in the base frame), base frame, deepest first."""
        M = self._Kinv * read_pose(platform_pose)                 # platform in the block frame
        R = M.rotation
        c = M.act(self._peg_center)
        a = R[:, 2].copy()
        az = abs(a[2].item())
        if c[2].item() - self._half_length * az - self.radius * math.sqrt(max(0.0, 1.0 - az * az)) > 0.0:
            return []                                            # entirely above the top face
        raw = self._raw_contacts(coal.Transform3s(R, c), self._candidates(c, a))
        if not raw:
            return []
        kept = self._merge(raw) if len(raw) > 1 else raw
        RK, tK = self._K.rotation, self._K.translation
        pw = np.array([p for _, p, _ in kept]) @ RK.T + tK
        nw = np.array([n for _, _, n in kept]) @ RK.T
        return [Contact(pw[j], nw[j], float(kept[j][0])) for j in range(len(kept))]


def peg_contacts(design: Design, platform_pose, block: HoleBlock) -> list[Contact]:
    """Contacts (base frame) of the tool peg with ``block`` at platform pose
    ``platform_pose``: a one-off :class:`PegContactModel` (it builds the coal
    shapes each call, ~1 ms; for repeated calls keep a PegContactModel)."""
    return PegContactModel(design, block).contacts(platform_pose)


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
    peg_chamfer: float = 0.0
    _models: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def contact_model(self, design: Design) -> PegContactModel:
        """The :class:`PegContactModel` of the peg of ``design`` with this
        block, built on first use and owned by this contact."""
        m = self._models.get(id(design))
        if m is None or m.design is not design:
            m = self._models[id(design)] = PegContactModel(design, self.block, peg_chamfer=self.peg_chamfer)
        return m

    def wrench(self, sim) -> np.ndarray:
        """Wrench (6,) of the block on the platform, ``[force, moment about P]``, base frame."""
        pose = sim.platform_pose
        twist = sim.platform_twist
        model = self.contact_model(sim.design)
        if self.block_in_world:
            base = sim.base_pose
            contacts = model.contacts(base * pose)
            Rb_T = base.rotation.T
            pts = [(base.actInv(c.point), Rb_T @ c.normal, c.depth) for c in contacts]
            v_block, w_block = _block_motion_in_base(sim)
        else:
            pts = [(c.point, c.normal, c.depth) for c in model.contacts(pose)]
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
    bm, t, h = sim.base_motion, sim.time, sim.base_motion.fd_step
    M0, M1, Mm = bm.pose(t), bm.pose(t + h), bm.pose(t - h)
    w_body = pin.log3(Mm.rotation.T @ M1.rotation) / (2 * h)        # base angular velocity, base axes
    v_org = M0.rotation.T @ (M1.translation - Mm.translation) / (2 * h)
    # x_B = R^T (x_W - p): xdot_B = -w_body x x_B - R^T pdot
    return -v_org, -w_body
