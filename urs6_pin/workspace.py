"""Workspace of the robot (paper sections 4-5): classification of poses,
grids and slices, the useful (connected) region, the orientation workspace.

A pose is *useful* when all of these hold (:func:`classify`):

* reachable: eq. 25 for all six legs, in the working mode;
* motor range, elbow and ball-joint cone within the design's limits;
* regular: det J has the sign it has at home, the smallest singular value of
  the dimensionless J (rows / h_i, angular columns / mean |c_i^P|) and the
  normalised min |K_ii| / (b_i h_i) above thresholds;
* strong (optional): the force the platform guarantees in every direction
  (urs6_pin.force) above a threshold;
* no interference (optional, separate because it costs 60 us a pose):
  :func:`interference_free`, coal distances of urs6_pin.collision.

The *useful workspace* at one orientation is the connected region of useful
grid points around home (:func:`useful_region`).

The target is a ball of 12 cm diameter around the home position, with the
platform tilted by up to 30 deg (any azimuth) and twisted by up to 60 deg
(Bonev's tilt-and-torsion angles relative to the home orientation,
urs6_pin.rotations).  Positions in m, base frame; angles in rad.
"""
from __future__ import annotations

import math
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from .design import Design
from .exceptions import InvalidInput
from .kinematics import dimensionless_jacobian
from .legs import ikp_root
from .rotations import tilt_torsion_to_rotation

__all__ = ["TargetWorkspace", "VERIFIED_WORKSPACE", "LegStateBatch", "leg_state_batch", "guaranteed_force_moment",
           "WorkspaceClassification", "PoseMeasures", "classify", "pose_measures",
           "ball_grid", "plane_slice", "useful_region", "interference_free", "shutdown_pools", "tilt_torsion_set",
           "OrientationRange", "orientation_ranges", "orientation_set_holds", "largest_orientation_sphere"]

CHUNK = 4096          # poses per vectorised block: the temporaries stay in cache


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


VERIFIED_WORKSPACE = TargetWorkspace(radius=0.05)
"""The 6D set the shipped design is verified to reach (its synthesis report,
``robot_description/synthesis/report.md``): tilt up to 30 deg at any azimuth
with torsion up to +-60 deg throughout the 10 cm sphere around home.  Tests
and benchmarks sample it; the 12 cm sphere of :class:`TargetWorkspace`'s
default is the stretch goal, reached only at the home orientation."""


# ------------------------------------------------------------------ shared leg state
def _as_poses(rotations, positions):
    P = np.asarray(positions, dtype=float)
    if P.ndim != 2 or P.shape[1] != 3:
        raise InvalidInput(f"positions must be (N, 3), got {P.shape}")
    R = np.asarray(rotations, dtype=float)
    if R.shape == (3, 3):
        R = np.broadcast_to(R, (len(P), 3, 3))
    if R.shape != (len(P), 3, 3):
        raise InvalidInput(f"rotations must be (3, 3) or (N, 3, 3) with N = {len(P)}, got {R.shape}")
    if not (np.isfinite(R).all() and np.isfinite(P).all()):
        raise InvalidInput("rotations or positions contain NaN or inf")
    return R, P


class LegStateBatch(NamedTuple):
    """The legs at a block of m poses (working mode), each quantity computed
    once: base frame, metres."""
    reach_margin: np.ndarray     # (m,) min normalised discriminant (< 0: a leg cannot reach)
    theta: np.ndarray            # (m, 6) motor angles, rad
    cos_t: np.ndarray            # (m, 6)
    sin_t: np.ndarray            # (m, 6)
    bma: np.ndarray              # (m, 6, 3) b - a
    cmb: np.ndarray              # (m, 6, 3) c - b, the distal links
    Kd: np.ndarray               # (m, 6) K_ii
    J: np.ndarray                # (m, 6, 6)
    Rax: np.ndarray              # (m, 6, 3) socket axes in the base frame


def leg_state_batch(design: Design, R: np.ndarray, P: np.ndarray) -> LegStateBatch:
    """IKP in the working mode and the Jacobians of one block of poses
    (rotations (m, 3, 3), positions (m, 3); the formulas of
    urs6_pin.legs, as kinematics.jacobians_batch, fused).  The values of
    unreachable poses are those of the clamped IKP and mean nothing."""
    k = design.legs
    m = len(P)
    Rf = np.ascontiguousarray(R).reshape(3 * m, 3)
    cp = (Rf @ k.cp.T).reshape(m, 3, 6).transpose(0, 2, 1)           # R c_i^P
    Rax = (Rf @ design.ball_axis.T).reshape(m, 3, 6).transpose(0, 2, 1)
    ca = cp + (P[:, None, :] - k.a)
    K = np.einsum("nij,ij->ni", ca, k.klm[0]) + k.k0 - np.einsum("nij,nij->ni", ca, ca)
    L = np.einsum("nij,ij->ni", ca, k.klm[1])
    M = np.einsum("nij,ij->ni", ca, k.klm[2])
    disc = L * L + M * M - K * K
    margin = (disc / (2 * k.norm_k) ** 2).min(1)
    sq = np.sqrt(np.maximum(disc, 0.0)) * k.mode_sign
    th = ikp_root(K, L, M, sq)
    cs, sn = np.cos(th), np.sin(th)
    bma = k.w + cs[..., None] * k.v + sn[..., None] * k.m
    cmb = ca - bma
    Kd = cs * np.einsum("nij,ij->ni", ca, k.uxv) + sn * np.einsum("nij,ij->ni", ca, k.uxm)
    J = np.empty((m, 6, 6))
    J[..., :3] = cmb
    x, y, z = cp[..., 0], cp[..., 1], cp[..., 2]
    dx, dy, dz = cmb[..., 0], cmb[..., 1], cmb[..., 2]
    J[..., 3] = y * dz - z * dy
    J[..., 4] = z * dx - x * dz
    J[..., 5] = x * dy - y * dx
    return LegStateBatch(margin, th, cs, sn, bma, cmb, Kd, J, Rax)


def _smallest_singular_above(Jn: np.ndarray, t: float) -> np.ndarray:
    """sigma_min(Jn) > t for each (6, 6) block, exactly: J^T J - t^2 I is
    positive definite iff every pivot of its Cholesky factorisation is
    positive (a fifth of the cost of a batched SVD)."""
    G = (np.swapaxes(Jn, 1, 2) @ Jn).transpose(1, 2, 0).copy()        # (6, 6, N)
    G[range(6), range(6)] -= t * t
    return _cholesky_pivots_positive(G)[0]


def _cholesky_pivots_positive(A) -> tuple[np.ndarray, list]:
    """Column-wise Cholesky of (6, 6, N) symmetric blocks, entry by entry on
    (N,) vectors: (all pivots > 0, the lower factor as nested lists)."""
    L = [[None] * 6 for _ in range(6)]
    ok = np.ones(A.shape[2], dtype=bool)
    for j in range(6):
        piv = A[j, j].copy()
        for q in range(j):
            piv -= L[j][q] * L[j][q]
        ok &= piv > 0
        r = np.sqrt(np.where(piv > 0, piv, 1.0))
        inv_r = 1.0 / r
        for i in range(j + 1, 6):
            v = A[i, j].copy()
            for q in range(j):
                v -= L[i][q] * L[j][q]
            L[i][j] = v * inv_r
        L[j][j] = r
    return ok, L


def _gram_inverse(Jn: np.ndarray, t: float):
    """From the Gram matrix G = Jn^T Jn of (N, 6, 6) blocks: whether G is
    positive definite, whether sigma_min(Jn) > t (I/t^2 - G^-1 positive
    definite), and rows 0..2 of Jn^-1 = G^-1 Jn^T, (3, 6, N).  Vector code
    (matmul, einsum, whole-vector arithmetic), which numpy runs without the
    GIL, unlike its batched inv and det; the normal equations cost
    precision only near singularities (cond(Jn)^2 eps), where the poses are
    not regular anyway."""
    G = (np.swapaxes(Jn, 1, 2) @ Jn).transpose(1, 2, 0)
    pd, L = _cholesky_pivots_positive(G)
    n = G.shape[2]
    Li = np.zeros((6, 6, n))                          # L^-1, lower triangular
    for i in range(6):
        Li[i, i] = 1.0 / L[i][i]
        for j in range(i):
            v = L[i][j] * Li[j, j]
            for k in range(j + 1, i):
                v = v + L[i][k] * Li[k, j]
            Li[i, j] = -v * Li[i, i]
    H = np.einsum("kin,kjn->ijn", Li, Li)             # G^-1 = L^-T L^-1
    A = -H
    A[range(6), range(6)] += 1.0 / (t * t)
    sigma_ok = _cholesky_pivots_positive(A)[0] & pd
    JnT = np.ascontiguousarray(Jn.transpose(1, 2, 0))
    return pd, sigma_ok, np.einsum("rkn,ckn->rcn", H[:3], JnT)


def guaranteed_force_moment(s: LegStateBatch, tau_max: float):
    """Guaranteed force (m,) and moment (m,) (urs6_pin.force) of a block of
    poses with every motor limited to ``tau_max`` (Nm): row i of A = K J^-T is
    K_ii times column i of J^-1."""
    Jinv = np.linalg.inv(s.J)
    rf = np.abs(s.Kd) * np.sqrt(np.einsum("nki,nki->ni", Jinv[:, :3, :], Jinv[:, :3, :]))
    rm = np.abs(s.Kd) * np.sqrt(np.einsum("nki,nki->ni", Jinv[:, 3:, :], Jinv[:, 3:, :]))
    return tau_max / rf.max(1), tau_max / rm.max(1)


# ------------------------------------------------------------------ classification
class WorkspaceClassification(NamedTuple):
    """Per-pose criteria (each (N,) bool) and values behind them.

    ``reachable``: eq. 25 holds for all legs (working mode); ``theta_ok``,
    ``elbow_ok``, ``cone_ok``: actuated range, elbow interior angle and
    ball-joint cone within the design's limits; ``regular``: det J has the
    sign it has at home, sigma_min of the dimensionless J and min |K_ii|/(b h)
    above their thresholds; ``strong``: guaranteed force above its threshold
    (True when no threshold is given).  ``ok`` is the conjunction.
    ``det_sign`` is the sign of det J (the paper's fig. 4), ``k_min`` the
    normalised min |K_ii|, ``force`` the guaranteed force (N; 0 when not
    asked for).  Values of unreachable poses are 0."""
    reachable: np.ndarray
    theta_ok: np.ndarray
    elbow_ok: np.ndarray
    cone_ok: np.ndarray
    regular: np.ndarray
    strong: np.ndarray
    det_sign: np.ndarray
    k_min: np.ndarray
    force: np.ndarray

    @property
    def ok(self) -> np.ndarray:
        return self.reachable & self.theta_ok & self.elbow_ok & self.cone_ok & self.regular & self.strong

    def failing(self) -> dict:
        """Fraction of poses failing each criterion (a pose may fail several)."""
        n = max(1, len(self.reachable))
        return {name: float((~getattr(self, name)).sum() / n)
                for name in ("reachable", "theta_ok", "elbow_ok", "cone_ok", "regular", "strong")}


def classify(design: Design, rotations, positions, *, sigma_threshold: float = 0.05,
             k_threshold: float = 0.1, force_threshold: float | None = None,
             tau_max: float | None = None, workers: int | None = None,
             processes: int | None = None) -> WorkspaceClassification:
    """Classify N poses: ``rotations`` (N, 3, 3) or one (3, 3) for all,
    ``positions`` (N, 3), base frame.  ``force_threshold`` (N) with motors
    limited to ``tau_max`` (default: the continuous torque).  Vectorised in
    blocks of CHUNK poses, spread over ``workers`` threads (default: the
    number of CPUs; numpy releases the GIL in most of these loops, not in
    all).  ``processes`` > 1 splits large batches over that many worker
    processes instead (a pool kept for the next calls; for sweeps of
    100,000 poses and more, where it is about 1.5x faster than threads on
    2 cores).  Interference is :func:`interference_free`."""
    kw = dict(sigma_threshold=sigma_threshold, k_threshold=k_threshold, force_threshold=force_threshold,
              tau_max=tau_max)
    if processes is not None and processes > 1 and len(positions) >= 4 * CHUNK:
        return _classify_in_processes(design, rotations, positions, int(processes), kw)
    R, P = _as_poses(rotations, positions)
    n = len(P)
    tau_max = design.motor.continuous_torque if tau_max is None else float(tau_max)
    out = {f: np.zeros(n, bool) for f in ("reachable", "theta_ok", "elbow_ok", "cone_ok", "regular", "strong")}
    vals = {f: np.zeros(n) for f in ("det_sign", "k_min", "force")}
    blocks = [(s0, min(n, s0 + CHUNK)) for s0 in range(0, n, CHUNK)]
    run = lambda blk: _classify_block(design, R, P, blk, out, vals, sigma_threshold, k_threshold,  # noqa: E731
                                      force_threshold, tau_max)
    workers = (os.cpu_count() or 1) if workers is None else int(workers)
    if workers > 1 and len(blocks) > 1:
        with ThreadPoolExecutor(max_workers=workers) as ex:
            list(ex.map(run, blocks))
    else:
        for blk in blocks:
            run(blk)
    return WorkspaceClassification(**out, **vals)


_POOLS: dict = {}


def _process_pool(n: int):
    pool = _POOLS.get(n)
    if pool is None:
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor
        methods = mp.get_all_start_methods()
        ctx = mp.get_context("fork" if "fork" in methods else methods[0])
        pool = _POOLS[n] = ProcessPoolExecutor(max_workers=n, mp_context=ctx)
    return pool


def shutdown_pools() -> None:
    """Stop the worker processes of ``classify(..., processes=n)``."""
    while _POOLS:
        _POOLS.popitem()[1].shutdown()


def _classify_part(design, R, P, kw):
    return tuple(classify(design, R, P, workers=1, **kw))


def _classify_in_processes(design, rotations, positions, n, kw) -> WorkspaceClassification:
    R = np.asarray(rotations, dtype=float)
    P = np.asarray(positions, dtype=float)
    _as_poses(R, P)                                             # validate here, not in the workers
    cuts = np.linspace(0, len(P), n + 1).astype(int)
    one = R.shape == (3, 3)
    futures = [_process_pool(n).submit(_classify_part, design, R if one else R[a:b], P[a:b], kw)
               for a, b in zip(cuts[:-1], cuts[1:])]
    parts = [f.result() for f in futures]
    return WorkspaceClassification(*[np.concatenate(c) for c in zip(*parts)])


def _classify_block(design, R, P, blk, out, vals, sigma_threshold, k_threshold, force_threshold, tau_max):
    s0, e = blk
    k = design.legs
    lo, hi = design.limits.theta[:, 0], design.limits.theta[:, 1]
    cos_el_hi, cos_el_lo = math.cos(design.limits.elbow[0]), math.cos(design.limits.elbow[1])
    s = leg_state_batch(design, R[s0:e], P[s0:e])
    reach = s.reach_margin >= 0
    out["reachable"][s0:e] = reach
    out["theta_ok"][s0:e] = reach & ((s.theta >= lo) & (s.theta <= hi)).all(1)
    cos_el = -np.einsum("nij,nij->ni", s.bma, s.cmb) / (k.blen * k.h)
    out["elbow_ok"][s0:e] = reach & ((cos_el <= cos_el_hi) & (cos_el >= cos_el_lo)).all(1)
    cc = -np.einsum("nij,nij->ni", s.Rax, s.cmb) / k.h
    out["cone_ok"][s0:e] = reach & (cc >= math.cos(design.limits.ball_cone)).all(1)
    ds = np.sign(np.linalg.det(s.J))
    km = (np.abs(s.Kd) / k.norm_k).min(1)
    reg = reach & (ds == k.home_det_sign) & (km > k_threshold)
    vals["det_sign"][s0:e] = np.where(reach, ds, 0.0)
    vals["k_min"][s0:e] = np.where(reach, km, 0.0)
    if force_threshold is None:
        if reg.any():
            idx = np.flatnonzero(reg)
            reg[idx] = _smallest_singular_above(dimensionless_jacobian(design, s.J[idx]), sigma_threshold)
        out["regular"][s0:e] = reg
        out["strong"][s0:e] = reach
        return
    # the force needs rows 0..2 of J^-1: one Gram-matrix factorisation gives them and the sigma test
    f = np.zeros(e - s0)
    good = reach & (ds != 0)
    if good.any():
        idx = np.flatnonzero(good)
        pd, sig_ok, X = _gram_inverse(dimensionless_jacobian(design, s.J[idx]), sigma_threshold)
        reg[idx] &= sig_ok
        col = np.sqrt(np.einsum("rcn,rcn->nc", X, X)) / k.h              # |(J^-1)[:3, i]|
        f[idx] = np.where(pd, tau_max / (np.abs(s.Kd[idx]) * col).max(1), 0.0)
    out["regular"][s0:e] = reg & good
    vals["force"][s0:e] = f
    out["strong"][s0:e] = reach & (f > force_threshold)


class PoseMeasures(NamedTuple):
    """Continuous measures of N poses (each (N,)), for maps and synthesis.

    ``reach_margin``: min over legs of the discriminant / (2 b h)^2 (< 0: out
    of reach; the other values of such poses are those of the clamped IKP and
    mean nothing); ``theta_max``: largest |theta_i - theta_i(home)| (rad);
    ``elbow_min`` / ``elbow_max``: extreme elbow interior angles (rad);
    ``cone``: largest angle between a distal link and its socket axis (rad);
    ``det_J`` (m^9); ``sigma_min`` of the dimensionless J; ``k_min``
    normalised min |K_ii|; ``force`` (N) and ``moment`` (Nm) guaranteed in
    every direction with |tau_i| <= tau_max."""
    reach_margin: np.ndarray
    theta_max: np.ndarray
    elbow_min: np.ndarray
    elbow_max: np.ndarray
    cone: np.ndarray
    det_J: np.ndarray
    sigma_min: np.ndarray
    k_min: np.ndarray
    force: np.ndarray
    moment: np.ndarray


def pose_measures(design: Design, rotations, positions, *, tau_max: float | None = None) -> PoseMeasures:
    """:class:`PoseMeasures` of N poses (rotations (N, 3, 3) or (3, 3))."""
    R, P = _as_poses(rotations, positions)
    tau_max = design.motor.continuous_torque if tau_max is None else float(tau_max)
    k = design.legs
    parts = []
    for s0 in range(0, len(P), CHUNK):
        e = min(len(P), s0 + CHUNK)
        s = leg_state_batch(design, R[s0:e], P[s0:e])
        cos_el = np.clip(-np.einsum("nij,nij->ni", s.bma, s.cmb) / (k.blen * k.h), -1, 1)
        cc = np.clip(-np.einsum("nij,nij->ni", s.Rax, s.cmb) / k.h, -1, 1)
        sig = np.linalg.svd(dimensionless_jacobian(design, s.J), compute_uv=False)[:, -1]
        with np.errstate(divide="ignore", invalid="ignore"):
            try:
                f, mo = guaranteed_force_moment(s, tau_max)
            except np.linalg.LinAlgError:         # an exactly singular J in the block: one by one
                f, mo = np.zeros(len(s.J)), np.zeros(len(s.J))
                for i in range(len(s.J)):
                    try:
                        f[i], mo[i] = (x[0] for x in guaranteed_force_moment(
                            s._replace(J=s.J[i:i + 1], Kd=s.Kd[i:i + 1]), tau_max))
                    except np.linalg.LinAlgError:
                        pass
        parts.append((s.reach_margin, np.abs(s.theta).max(1), np.arccos(cos_el.max(1)), np.arccos(cos_el.min(1)),
                      np.arccos(cc.min(1)), np.linalg.det(s.J), sig, (np.abs(s.Kd) / k.norm_k).min(1), f, mo))
    if not parts:
        return PoseMeasures(*[np.zeros(0)] * len(PoseMeasures._fields))
    return PoseMeasures(*[np.concatenate(c) for c in zip(*parts)])


# ------------------------------------------------------------------ grids and regions
def ball_grid(design: Design, radius: float, spacing: float, center=None):
    """Cubic grid of ``spacing`` (m) over the cube around ``center`` (default
    the home position) that holds the ball of ``radius``: returns
    ``(positions (N, 3), inside (N,) bool, shape (nx, ny, nz))``, the points
    in C order of the (x, y, z) index; ``inside`` marks |p - center| <= radius."""
    if spacing <= 0 or radius <= 0:
        raise InvalidInput("radius and spacing must be positive")
    c = design.home.translation if center is None else np.asarray(center, dtype=float)
    n = int(math.floor(radius / spacing + 1e-9))
    s = np.arange(-n, n + 1) * spacing
    X, Y, Z = np.meshgrid(s, s, s, indexing="ij")
    off = np.stack([X.ravel(), Y.ravel(), Z.ravel()], 1)
    return c + off, np.linalg.norm(off, axis=1) <= radius + 1e-12, X.shape


def plane_slice(design: Design, normal: str = "y", half_width: float = 0.1, spacing: float = 0.002,
                offset: float = 0.0, center=None):
    """Square grid in a plane through ``center`` (default home) + offset along
    the axis ``normal`` ('x', 'y' or 'z'): returns ``(positions (N, 3), u, v,
    axes)`` with ``u, v`` the (nv, nu) in-plane coordinate grids (m, relative
    to the centre) and ``axes`` the indices of the two in-plane axes."""
    ax = "xyz".index(normal)
    plane = [i for i in range(3) if i != ax]
    c = design.home.translation if center is None else np.asarray(center, dtype=float)
    n = int(math.floor(half_width / spacing + 1e-9))
    s = np.arange(-n, n + 1) * spacing
    U, V = np.meshgrid(s, s)
    P = np.tile(c, (U.size, 1))
    P[:, plane[0]] += U.ravel()
    P[:, plane[1]] += V.ravel()
    P[:, ax] += offset
    return P, U, V, plane


def useful_region(ok: np.ndarray, shape, start=None) -> np.ndarray:
    """The connected (6-neighbour in 3D, 4 in 2D) component of ``ok``
    (reshaped to ``shape``) that holds ``start`` (an index tuple; default the
    centre of the grid, i.e. home for :func:`ball_grid`).  Returns a bool
    array of ``shape``, all False when ``start`` itself is not ok."""
    from scipy import ndimage
    grid = np.asarray(ok, dtype=bool).reshape(shape)
    start = tuple(s // 2 for s in shape) if start is None else tuple(start)
    labels, _ = ndimage.label(grid)
    lab = labels[start]
    return labels == lab if lab else np.zeros(shape, dtype=bool)


def interference_free(design: Design, rotations, positions, *, margin: float = 0.0, progress: bool = False,
                      checker=None) -> np.ndarray:
    """(N,) bool: no pair of parts of urs6_pin.collision closer than ``margin``
    (m), with coal, at each pose (poses out of reach are False).  About 60 us
    a pose; ``progress`` shows a bar."""
    from .collision import SelfCollisionChecker
    from .exceptions import UnreachablePose
    R, P = _as_poses(rotations, positions)
    chk = checker or SelfCollisionChecker(design, margin=margin)
    free = np.zeros(len(P), dtype=bool)
    it = range(len(P))
    if progress:
        from tqdm import tqdm
        it = tqdm(it, desc="interference (coal)", unit="pose")
    for i in it:
        try:
            free[i] = not chk.check_pose(pin.SE3(R[i], P[i])).collides
        except UnreachablePose:
            free[i] = False
    return free


# ------------------------------------------------------------------ orientation workspace
def tilt_torsion_set(tilt: float, torsion: float, n_azimuth: int = 12, n_tilt: int = 3, n_torsion: int = 5):
    """Rotations (M, 3, 3), relative to home, that stand for the set "tilt <=
    ``tilt`` at any azimuth, |torsion| <= ``torsion``": a grid of
    ``n_azimuth`` azimuths x ``n_tilt`` tilt levels in (0, tilt] x
    ``n_torsion`` torsions in [-torsion, torsion], plus the identity."""
    az = np.linspace(-math.pi, math.pi, n_azimuth, endpoint=False)
    ti = np.linspace(tilt / n_tilt, tilt, n_tilt)
    to = np.linspace(-torsion, torsion, n_torsion)
    A, T, S = np.meshgrid(az, ti, to, indexing="ij")
    R = tilt_torsion_to_rotation(A.ravel(), T.ravel(), S.ravel())
    return np.concatenate([np.eye(3)[None], R])


def orientation_set_holds(design: Design, positions, rotations_rel, **classify_kw) -> np.ndarray:
    """(N,) bool: every rotation of ``rotations_rel`` (M, 3, 3), relative to
    the home orientation, is useful (:func:`classify`) at each position."""
    P = np.asarray(positions, dtype=float)
    Rw = design.home.rotation @ np.asarray(rotations_rel)
    m = len(Rw)
    ok = classify(design, np.tile(Rw, (len(P), 1, 1)), np.repeat(P, m, axis=0), **classify_kw).ok
    return ok.reshape(len(P), m).all(1)


class OrientationRange(NamedTuple):
    """Per position (N,): ``tilt`` the largest tilt (rad) useful at every
    azimuth (torsion 0), ``torsion_min`` / ``torsion_max`` the torsion range
    (rad) reachable from 0 without leaving the useful set (tilt 0); each is
    resolved to the step it was computed with and capped at its search bound."""
    tilt: np.ndarray
    torsion_min: np.ndarray
    torsion_max: np.ndarray


def _first_failure(ok: np.ndarray, levels: np.ndarray) -> np.ndarray:
    """Largest level reached before the first failure along the last axis."""
    bad = ~ok
    first = np.where(bad.any(-1), bad.argmax(-1), len(levels))
    return np.concatenate([[0.0], levels])[first]


def orientation_ranges(design: Design, positions, *, max_tilt: float = math.radians(60),
                       max_torsion: float = math.radians(120), step: float = math.radians(2.0),
                       n_azimuth: int = 24, progress: bool = False, **classify_kw) -> OrientationRange:
    """Tilt range over all azimuths and torsion range at each position (see
    :class:`OrientationRange`), by scanning levels of ``step``."""
    P = np.asarray(positions, dtype=float)
    R0 = design.home.rotation
    tl = np.arange(1, int(round(max_tilt / step)) + 1) * step
    tq = np.arange(1, int(round(max_torsion / step)) + 1) * step
    az = np.linspace(-math.pi, math.pi, n_azimuth, endpoint=False)
    A, T = np.meshgrid(az, tl, indexing="ij")
    Rt = R0 @ tilt_torsion_to_rotation(A.ravel(), T.ravel(), 0.0 * A.ravel())       # (naz * nt)
    Rq = R0 @ tilt_torsion_to_rotation(0.0 * np.r_[tq, -tq], 0.0 * np.r_[tq, -tq], np.r_[tq, -tq])
    rot = np.concatenate([Rt, Rq])
    m = len(rot)
    out = np.zeros((len(P), 3))
    block = max(1, 200_000 // m)
    it = range(0, len(P), block)
    if progress:
        from tqdm import tqdm
        it = tqdm(it, desc="orientation workspace", unit="block")
    for s in it:
        Pb = P[s:s + block]
        ok = classify(design, np.tile(rot, (len(Pb), 1, 1)), np.repeat(Pb, m, axis=0), **classify_kw).ok
        ok = ok.reshape(len(Pb), m)
        nt = len(az) * len(tl)
        tilt_ok = ok[:, :nt].reshape(len(Pb), len(az), len(tl)).all(1)
        out[s:s + block, 0] = _first_failure(tilt_ok, tl)
        out[s:s + block, 2] = _first_failure(ok[:, nt:nt + len(tq)], tq)
        out[s:s + block, 1] = -_first_failure(ok[:, nt + len(tq):], tq)
    return OrientationRange(out[:, 0], out[:, 1], out[:, 2])


def largest_orientation_sphere(design: Design, tilt: float = math.radians(30), torsion: float = math.radians(60),
                               *, max_radius: float = 0.08, spacing: float = 0.005,
                               rotations_rel=None, **classify_kw) -> tuple[float, np.ndarray, np.ndarray]:
    """Largest ball around home throughout which the orientation set (tilt
    <= ``tilt`` at any azimuth, |torsion| <= ``torsion``, sampled by
    :func:`tilt_torsion_set` unless ``rotations_rel`` is given) is useful,
    on a grid of ``spacing`` up to ``max_radius``.  Returns ``(radius,
    positions, holds)``: ``radius`` is the distance from home to the nearest
    failing grid point (``max_radius`` if none fails), so every grid point
    strictly inside it holds."""
    rot = tilt_torsion_set(tilt, torsion) if rotations_rel is None else rotations_rel
    P, inside, _ = ball_grid(design, max_radius, spacing)
    P = P[inside]
    holds = orientation_set_holds(design, P, rot, **classify_kw)
    dist = np.linalg.norm(P - design.home.translation, axis=1)
    radius = float(dist[~holds].min()) if (~holds).any() else float(max_radius)
    return radius, P, holds
