"""Workspace of the robot (paper sections 4-5): classification of poses,
grids and slices, the useful (connected) region, the orientation workspace.

A pose is *useful* when all of these hold (:func:`classify`):

* reachable: eq. 25 for all six legs, in the working mode;
* motor range, elbow and ball-joint cone within the design's limits;
* regular: det J has the sign it has at home, the smallest singular value of
  the dimensionless J (rows / h_i, angular columns / mean |c_i^P|) and the
  normalised min |K_ii| / (b_i h_i) above thresholds;
* strong (optional): the force the platform guarantees in every direction
  (urs6_pin.analysis.force) above a threshold;
* no interference (optional, separate because it costs 60 us a pose):
  :func:`interference_free`, coal distances of urs6_pin.collision.self_collision.

The *useful workspace* at one orientation is the connected region of useful
grid points around home (:func:`useful_region`).  The *orientation sphere*
is the largest ball around home throughout which the tilt/torsion set is
useful and free of interference, found by bisection on spherical shells
(:func:`orientation_sphere_by_shells`, with its radial and angular
resolution; :func:`largest_orientation_sphere` is the older, coarser grid
version).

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

from urs6_pin.exceptions import InvalidInput
from urs6_pin.model.design import Design
from urs6_pin.model.kinematics import dimensionless_jacobian
from urs6_pin.model.legs import ikp_root
from urs6_pin.rotations import tilt_torsion_to_rotation

__all__ = ["TargetWorkspace", "VERIFIED_WORKSPACE", "LegStateBatch", "leg_state_batch", "guaranteed_force_moment",
           "WorkspaceClassification", "PoseMeasures", "classify", "pose_measures",
           "ball_grid", "plane_slice", "useful_region", "interference_free", "shutdown_pools", "tilt_torsion_set",
           "OrientationRange", "orientation_ranges", "orientation_set_holds", "largest_orientation_sphere",
           "fibonacci_sphere", "shell_points", "tilt_torsion_angles", "SHELL_CRITERIA", "ShellFailure",
           "OrientationSphere", "orientation_sphere_by_shells", "ShellCheck", "check_orientation_shell"]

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
with torsion up to +-60 deg throughout the 10 cm sphere around home (its
motor angles span -51.8..+65.8 deg, within the -52 deg lower stops by 0.2
deg).  Tests and benchmarks sample it; the 12 cm sphere of
:class:`TargetWorkspace`'s default is the stretch goal, reached only at the
home orientation."""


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
    urs6_pin.model.legs, as kinematics.jacobians_batch, fused).  The values of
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
    """Guaranteed force (m,) and moment (m,) (urs6_pin.analysis.force) of a block of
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
               for a, b in zip(cuts[:-1], cuts[1:], strict=True)]
    parts = [f.result() for f in futures]
    return WorkspaceClassification(*[np.concatenate(c) for c in zip(*parts, strict=True)])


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
    return PoseMeasures(*[np.concatenate(c) for c in zip(*parts, strict=True)])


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
                      checker=None, screen: float | None = None) -> np.ndarray:
    """(N,) bool: no pair of parts of urs6_pin.collision.self_collision closer than ``margin``
    (m), with coal, at each pose (poses out of reach are False).  About 60 us
    a pose; ``progress`` shows a bar.  With ``screen`` (m, > 0) coal runs
    only where the capsule clearance of urs6_pin.collision.clearance (a lower bound of
    coal's distance over every pair it checks) is below ``margin +
    screen``: the others are free by that bound."""
    from urs6_pin.collision.self_collision import SelfCollisionChecker
    from urs6_pin.exceptions import UnreachablePose
    R, P = _as_poses(rotations, positions)
    chk = checker or SelfCollisionChecker(design, margin=margin)
    free = np.zeros(len(P), dtype=bool)
    todo = np.arange(len(P))
    if screen is not None:
        if not screen > 0:
            raise InvalidInput(f"screen must be > 0 (m), got {screen!r}")
        from urs6_pin.collision.clearance import smallest_clearance
        near = []
        for s0 in range(0, len(P), 1024):
            st = leg_state_batch(design, R[s0:s0 + 1024], P[s0:s0 + 1024])
            b = design.a + st.bma
            cl = smallest_clearance(design, b, b + st.cmb, P[s0:s0 + 1024], R[s0:s0 + 1024])
            reach = st.reach_margin >= 0
            free[s0:s0 + 1024] = reach & (cl >= margin + screen)
            near.append(s0 + np.flatnonzero(reach & (cl < margin + screen)))
        todo = np.concatenate(near) if near else todo[:0]
    it = todo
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


# ------------------------------------------------------------------ orientation sphere by shells
SHELL_CRITERIA = ("reach", "motor range", "elbow", "cone", "regularity", "interference")


def fibonacci_sphere(k: int, phase: float = 0.0) -> np.ndarray:
    """``k`` unit vectors (k, 3) spread evenly over the sphere (Fibonacci
    lattice), turned by ``phase`` (rad) about z."""
    i = np.arange(k) + 0.5
    zf, phi = 1 - 2 * i / k, math.pi * (1 + 5 ** 0.5) * i + phase
    return np.stack([np.sqrt(1 - zf ** 2) * np.cos(phi), np.sqrt(1 - zf ** 2) * np.sin(phi), zf], 1)


def shell_points(design: Design, radius: float, spacing: float, center=None) -> np.ndarray:
    """Points (k, 3) on the sphere of ``radius`` (m) around ``center``
    (default home), base frame: a Fibonacci lattice of k = ceil(4 pi r^2 /
    spacing^2) points, so each holds about spacing^2 of the surface (its
    neighbours are about ``spacing`` away); the centre alone at radius 0."""
    c = design.home.translation if center is None else np.asarray(center, dtype=float)
    if radius <= 0:
        return c[None].copy()
    k = max(1, math.ceil(4 * math.pi * radius ** 2 / spacing ** 2))
    return c + radius * fibonacci_sphere(k)


def tilt_torsion_angles(tilt: float, torsion: float, n_azimuth: int = 12, n_tilt: int = 3,
                        n_torsion: int = 5) -> np.ndarray:
    """(M, 3) ``[azimuth, tilt, torsion]`` (rad) of :func:`tilt_torsion_set`,
    in its order (the identity first)."""
    az = np.linspace(-math.pi, math.pi, n_azimuth, endpoint=False)
    ti = np.linspace(tilt / n_tilt, tilt, n_tilt)
    to = np.linspace(-torsion, torsion, n_torsion)
    A, T, S = np.meshgrid(az, ti, to, indexing="ij")
    return np.concatenate([np.zeros((1, 3)), np.stack([A.ravel(), T.ravel(), S.ravel()], 1)])


class ShellFailure(NamedTuple):
    """The worst pose of one criterion on a failing shell.

    ``criterion``: one of :data:`SHELL_CRITERIA`; ``leg``: the leg index
    (0..5) it fails on (None when no leg stands out: sigma_min, the sign of
    det J, an interference between parts of no leg); ``position`` (3,) base
    frame (m) and ``offset`` from home; ``azimuth``, ``tilt``, ``torsion``
    (rad) relative to the home orientation; ``value`` against ``limit``:
    reach the normalised discriminant of eq. 25 (limit 0), motor range,
    elbow and cone the angle (rad), regularity the measure that fails
    (k_min, sigma_min, or det J's sign against the home sign), interference
    coal's smallest distance (m, negative: the penetration; limit 0);
    ``detail`` says which limit or which pair of parts; ``count`` the poses
    of the shell that fail the criterion."""
    criterion: str
    leg: int | None
    position: np.ndarray
    offset: np.ndarray
    azimuth: float
    tilt: float
    torsion: float
    value: float
    limit: float
    detail: str
    count: int

    def describe(self) -> str:
        """One line: what fails, where, by how much."""
        o = self.offset * 100
        if self.criterion in ("motor range", "elbow", "cone"):
            val = f"{math.degrees(self.value):.2f} deg against {math.degrees(self.limit):.1f} deg"
        elif self.criterion == "interference":
            val = f"{self.value * 1e3:.2f} mm"
        else:
            val = f"{self.value:.4g} against {self.limit:.4g}"
        leg = "" if self.leg is None else f"leg index {self.leg}, "
        return (f"{self.criterion} ({self.detail}): {leg}{val}, at offset ({o[0]:.2f}, {o[1]:.2f}, {o[2]:.2f}) cm "
                f"from home, azimuth {math.degrees(self.azimuth):.0f} deg, tilt {math.degrees(self.tilt):.0f} deg, "
                f"torsion {math.degrees(self.torsion):+.0f} deg ({self.count} poses of the shell)")


@dataclass(frozen=True)
class OrientationSphere:
    """Result of :func:`orientation_sphere_by_shells`.

    ``radius`` (m): every shell checked up to it holds (the set is useful
    and, if interference was counted, free of interference); the shell at
    ``failing_radius`` = radius + the radial resolution fails (None when
    none fails up to the search's maximum), and ``failures`` holds its
    worst pose per failing criterion (:class:`ShellFailure`, in the order
    of :data:`SHELL_CRITERIA`).  ``kinematic_*``: the same without
    interference.  ``settings`` the resolutions and the orientation set;
    ``shells``, ``poses``, ``coal_poses``: shells, poses classified and
    poses the capsule screen sent to coal."""
    radius: float
    failing_radius: float | None
    failures: tuple
    kinematic_radius: float
    kinematic_failing_radius: float | None
    kinematic_failures: tuple
    interference: bool
    settings: dict
    shells: int
    poses: int
    coal_poses: int

    def as_dict(self) -> dict:
        """Plain data (lists, floats, str) for JSON; failures as dicts."""
        def fail(f):
            return {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in f._asdict().items()}
        out = {k: getattr(self, k) for k in ("radius", "failing_radius", "kinematic_radius",
                                              "kinematic_failing_radius", "interference", "shells", "poses",
                                              "coal_poses")}
        out["settings"] = dict(self.settings)
        out["failures"] = [fail(f) for f in self.failures]
        out["kinematic_failures"] = [fail(f) for f in self.kinematic_failures]
        b = self.binding()
        out["binding"] = None if b is None else fail(b)
        return out

    def binding(self) -> ShellFailure | None:
        """The failure that sets ``radius``: interference when the kinematic
        radius is larger, else the first failing criterion of the shell."""
        if not self.failures:
            return None
        if self.radius < self.kinematic_radius:
            return next(f for f in self.failures if f.criterion == "interference")
        return self.failures[0]


class _ShellCheck:
    """Evaluates the tilt/torsion set on shells (owns the coal checker and
    the closed-loop model it needs, and the counters)."""

    def __init__(self, design, angles, point_spacing, screen_margin, classify_kw, block=120_000):
        self.design = design
        self.angles = angles
        a = angles[1:]
        self.R = design.home.rotation @ np.concatenate([np.eye(3)[None], tilt_torsion_to_rotation(*a.T)])
        self.spacing = point_spacing
        self.screen_margin = screen_margin
        self.kw = classify_kw
        self.block = max(1, block // len(angles))           # points per block
        self.shells = self.poses = self.coal_poses = 0
        self._coal = None
        self._cache = {}
        self.workers = os.cpu_count() or 1

    def _coal_checker(self):
        if self._coal is None:
            from urs6_pin.collision.self_collision import SelfCollisionChecker
            from urs6_pin.dynamics.closed_loop import ClosedLoopModel
            clm = ClosedLoopModel(self.design)
            self._coal = (clm, SelfCollisionChecker(self.design, model=clm.model))
        return self._coal

    def holds(self, radius: float, interference: bool) -> tuple[bool, bool]:
        """(the set is useful on the shell, and also free of interference
        when ``interference``; else the first again), stopping at the first
        failure; cached by radius."""
        key = round(radius * 1e9)
        got = self._cache.get(key)
        if got is None or (interference and got[1] is None):
            kin, full, _ = self.evaluate(radius, interference, stop_early=True)
            got = self._cache[key] = (kin, full if interference else None)
        return got[0], (got[1] if interference else got[0])

    def evaluate(self, radius: float, interference: bool, stop_early: bool):
        """(useful, useful and free of interference, failures): with
        ``stop_early`` the first failure ends the check (failures then
        empty, and interference is not looked at once a pose is not
        useful)."""
        d = self.design
        pts = shell_points(d, radius, self.spacing)
        m = len(self.R)
        self.shells += 1
        worst = {}                                      # criterion -> (violation, ShellFailure fields)
        counts = dict.fromkeys(SHELL_CRITERIA, 0)
        kin = free = True
        for s0 in range(0, len(pts), self.block):
            Pb = pts[s0:s0 + self.block]
            R = np.tile(self.R, (len(Pb), 1, 1))
            P = np.repeat(Pb, m, axis=0)
            c = classify(d, R, P, **self.kw)
            self.poses += len(P)
            ok = c.ok
            if not ok.all():
                kin = False
                if stop_early:
                    return False, False, ()
                self._kinematic_failures(c, R, P, worst, counts)
            if not interference or not ok.any() or (stop_early and not free):
                continue
            cand = self._screen(R, P, np.flatnonzero(ok))
            if not cand:
                continue
            clm, chk = self._coal_checker()
            self.coal_poses += len(cand)
            for i, th in cand:
                rep = chk.check(clm.q_from_pose(pin.SE3(R[i], P[i]), th))
                if rep.min_distance < 0.0:
                    free = False
                    if stop_early:
                        break
                    counts["interference"] += 1
                    leg = next((int(n[3]) - 1 for n in rep.pair if n.startswith("leg")), None)
                    self._keep(worst, "interference", -rep.min_distance, i, P, leg, rep.min_distance, 0.0,
                               " / ".join(rep.pair))
        fails = tuple(ShellFailure(k, *worst[k][1:], counts[k]) for k in SHELL_CRITERIA if k in worst)
        return kin, kin and free, fails

    def _screen(self, R, P, idx):
        """(pose index, theta) of the poses ``idx`` whose capsule clearance is
        below the screen margin, in blocks spread over the CPUs."""
        from urs6_pin.collision.clearance import smallest_clearance
        d = self.design

        def block(ib):
            st = leg_state_batch(d, R[ib], P[ib])
            b = d.a + st.bma
            sel = smallest_clearance(d, b, b + st.cmb, P[ib], R[ib]) < self.screen_margin
            return list(zip(ib[sel], st.theta[sel], strict=True))

        blocks = [idx[s0:s0 + 1024] for s0 in range(0, len(idx), 1024)]      # the temporaries stay in cache
        if self.workers > 1 and len(blocks) > 1:
            with ThreadPoolExecutor(max_workers=self.workers) as ex:
                parts = list(ex.map(block, blocks))
        else:
            parts = [block(ib) for ib in blocks]
        return [c for part in parts for c in part]

    def _keep(self, worst, crit, violation, i, P, leg, value, limit, detail):
        if crit in worst and worst[crit][0] >= violation:
            return
        az, ti, to = self.angles[i % len(self.angles)]
        p = P[i].copy()
        worst[crit] = (violation, leg, p, p - self.design.home.translation, float(az), float(ti), float(to),
                       float(value), float(limit), detail)

    def _kinematic_failures(self, c, R, P, worst, counts):
        """Worst pose and leg of each kinematic criterion failing in a block."""
        d = self.design
        k = d.legs
        lim = d.limits
        reach = c.reachable
        groups = {"reach": ~reach, "motor range": reach & ~c.theta_ok, "elbow": reach & ~c.elbow_ok,
                  "cone": reach & ~c.cone_ok, "regularity": reach & ~c.regular}
        for crit, mask in groups.items():
            idx = np.flatnonzero(mask)
            if not len(idx):
                continue
            counts[crit] += len(idx)
            st = leg_state_batch(d, R[idx], P[idx])
            if crit == "reach":
                ca = st.bma + st.cmb                                    # C - A
                Kq = np.einsum("nij,ij->ni", ca, k.klm[0]) + k.k0 - np.einsum("nij,nij->ni", ca, ca)
                Lq = np.einsum("nij,ij->ni", ca, k.klm[1])
                Mq = np.einsum("nij,ij->ni", ca, k.klm[2])
                v = (Lq * Lq + Mq * Mq - Kq * Kq) / (2 * k.norm_k) ** 2
                viol, lim_v, det = -v, np.zeros(6), "eq. 25 discriminant < 0"
            elif crit == "motor range":
                v = st.theta
                viol = np.maximum(v - lim.theta[:, 1], lim.theta[:, 0] - v)
                lim_v, det = None, "motor angle"
            elif crit == "elbow":
                v = np.arccos(np.clip(-np.einsum("nij,nij->ni", st.bma, st.cmb) / (k.blen * k.h), -1, 1))
                viol = np.maximum(v - lim.elbow[1], lim.elbow[0] - v)
                lim_v, det = None, "elbow interior angle"
            elif crit == "cone":
                v = np.arccos(np.clip(-np.einsum("nij,nij->ni", st.Rax, st.cmb) / k.h, -1, 1))
                viol, lim_v, det = v - lim.ball_cone, np.full(6, lim.ball_cone), "ball-joint cone"
            else:
                self._regularity(st, idx, P, worst)
                continue
            n, leg = np.unravel_index(np.argmax(viol), viol.shape)
            if crit == "motor range":
                lim_v = np.where(v[n] > 0, lim.theta[:, 1], lim.theta[:, 0])
            elif crit == "elbow":
                lim_v = np.where(v[n] > lim.elbow[1], lim.elbow[1], lim.elbow[0])
                det = "elbow above its limit" if v[n, leg] > lim.elbow[1] else "elbow below its limit"
            self._keep(worst, crit, float(viol[n, leg]), int(idx[n]), P, int(leg), v[n, leg], lim_v[leg], det)

    def _regularity(self, st, idx, P, worst):
        d = self.design
        k = d.legs
        sig_t, k_t = self.kw.get("sigma_threshold", 0.05), self.kw.get("k_threshold", 0.1)
        flip = np.sign(np.linalg.det(st.J)) != d.legs.home_det_sign
        km = np.abs(st.Kd) / k.norm_k
        sig = np.linalg.svd(dimensionless_jacobian(d, st.J), compute_uv=False)[:, -1]
        # violation as a share of the threshold; a flipped det J counts most
        viol = np.where(flip, 2.0, np.maximum((k_t - km.min(1)) / k_t, (sig_t - sig) / sig_t))
        n = int(np.argmax(viol))
        if flip[n]:
            self._keep(worst, "regularity", float(viol[n]), int(idx[n]), P, None, -d.legs.home_det_sign,
                       d.legs.home_det_sign, "det J sign differs from home")
        elif km[n].min() <= k_t:
            leg = int(np.argmin(km[n]))
            self._keep(worst, "regularity", float(viol[n]), int(idx[n]), P, leg, km[n, leg], k_t,
                       "min |K_ii|/(b h)")
        else:
            self._keep(worst, "regularity", float(viol[n]), int(idx[n]), P, None, sig[n], sig_t,
                       "sigma_min of the dimensionless J")


class ShellCheck(NamedTuple):
    """One shell of :func:`check_orientation_shell`: ``useful`` every pose of
    the set is useful, ``free`` and free of interference (False when
    interference was not looked at), ``failures`` the worst pose per
    failing criterion (:class:`ShellFailure`), ``poses`` and ``coal_poses``
    the poses classified and checked with coal."""
    useful: bool
    free: bool
    failures: tuple
    poses: int
    coal_poses: int


def check_orientation_shell(design: Design, radius: float, tilt: float = math.radians(30),
                            torsion: float = math.radians(60), *, point_spacing: float = 5e-3, n_azimuth: int = 24,
                            n_tilt: int = 3, n_torsion: int = 5, interference: bool = True,
                            screen_margin: float = 1e-3, sigma_threshold: float = 0.05,
                            k_threshold: float = 0.1) -> ShellCheck:
    """The tilt/torsion set on one shell of :func:`orientation_sphere_by_shells`
    (same points, orientations and criteria; arguments as there), every pose
    looked at."""
    if screen_margin <= 0:
        raise InvalidInput(f"screen_margin must be > 0 (m) for the screen to be safe, got {screen_margin!r}")
    chk = _ShellCheck(design, tilt_torsion_angles(tilt, torsion, n_azimuth, n_tilt, n_torsion), point_spacing,
                      screen_margin, dict(sigma_threshold=sigma_threshold, k_threshold=k_threshold))
    useful, free, fails = chk.evaluate(float(radius), interference, stop_early=False)
    return ShellCheck(useful, free and interference, fails, chk.poses, chk.coal_poses)


def _bisect(holds, lo: int, hi: int) -> int:
    """Largest i in [lo, hi) with ``holds(i)``, given holds(lo) and not holds(hi)."""
    while hi - lo > 1:
        mid = (lo + hi) // 2
        lo, hi = (mid, hi) if holds(mid) else (lo, mid)
    return lo


def orientation_sphere_by_shells(design: Design, tilt: float = math.radians(30), torsion: float = math.radians(60),
                                 *, max_radius: float = 0.07, radial_resolution: float = 0.5e-3,
                                 point_spacing: float = 5e-3, inner_step: float | None = None,
                                 n_azimuth: int = 24, n_tilt: int = 3, n_torsion: int = 5,
                                 interference: bool = True, screen_margin: float = 1e-3,
                                 sigma_threshold: float = 0.05, k_threshold: float = 0.1) -> OrientationSphere:
    """Largest sphere around home throughout which the tilt/torsion set
    (tilt <= ``tilt`` at any azimuth, |torsion| <= ``torsion``, rad) is
    useful (:func:`classify`) and, with ``interference``, free of
    interference (coal), by bisection on spherical shells.

    Resolution: radii are multiples of ``radial_resolution`` (m) up to
    ``max_radius``; each shell carries :func:`shell_points` about
    ``point_spacing`` apart, and every point the :func:`tilt_torsion_set`
    of ``n_azimuth`` azimuths x ``n_tilt`` tilts (tilt/n_tilt .. tilt) x
    ``n_torsion`` torsions (-torsion .. torsion, both ends: the corners full
    tilt x full torsion are in), plus the identity: steps of 360/n_azimuth,
    tilt/n_tilt and 2 torsion/(n_torsion - 1).  The shells ``inner_step``
    apart (default ``point_spacing``: the ball sampled about as densely
    along the radius as on the shells) are checked from the centre out
    until one fails; between it and the last one that holds, bisection to
    the radial resolution (assuming the set does not fail and hold again
    within that one step).  So every coarse shell inside the radius holds,
    and the bisection's shells too.

    Interference: :func:`classify` first; on the poses that pass, the
    capsule clearances of urs6_pin.collision.clearance (lower bounds of coal's
    distance over every pair it checks), and coal
    (urs6_pin.collision.self_collision.SelfCollisionChecker, margin 0) only where they are
    below ``screen_margin`` (m): a pose the screen passes has every coal
    distance >= its clearance >= ``screen_margin`` > 0, so the screen cannot
    miss an interference (the margin covers coal's GJK tolerance).  Both
    radii come from the same outward scan: interference is looked at until
    a shell has one, the set's usefulness until it fails.  Returns an
    :class:`OrientationSphere`."""
    if not (radial_resolution > 0 and point_spacing > 0 and max_radius >= radial_resolution):
        raise InvalidInput("radial_resolution and point_spacing must be > 0 and max_radius >= radial_resolution")
    if screen_margin <= 0:
        raise InvalidInput(f"screen_margin must be > 0 (m) for the screen to be safe, got {screen_margin!r}")
    if n_torsion < 2 or n_azimuth < 1 or n_tilt < 1:
        raise InvalidInput("need n_azimuth >= 1, n_tilt >= 1 and n_torsion >= 2 (the two torsion ends)")
    inner_step = point_spacing if inner_step is None else float(inner_step)
    angles = tilt_torsion_angles(tilt, torsion, n_azimuth, n_tilt, n_torsion)
    chk = _ShellCheck(design, angles, point_spacing, screen_margin,
                      dict(sigma_threshold=sigma_threshold, k_threshold=k_threshold))
    res = float(radial_resolution)
    upper = int(math.floor(max_radius / res + 1e-9))
    inner = max(1, int(round(inner_step / res)))

    # from the centre out, every inner-th shell (both criteria while interference has not failed)
    coarse = list(range(0, upper + 1, inner)) + ([upper] if upper % inner else [])
    fail_k = fail_i = None
    good_k = good_i = None
    for j in coarse:
        look = interference and fail_i is None
        kin, full = chk.holds(j * res, look)
        if look and not full:
            fail_i = j
        if not kin:
            fail_k = j
            break
        good_k = j
        if look and full:
            good_i = j

    def finish(good, fail, with_coal):
        if fail is None:
            return good * res, None, ()
        if good is None:                               # home itself fails
            lo = None
        else:
            lo = _bisect(lambda i: chk.holds(i * res, with_coal)[1 if with_coal else 0], good, fail)
        hi = fail if lo is None else lo + 1
        return (0.0 if lo is None else lo * res), hi * res, chk.evaluate(hi * res, with_coal, stop_early=False)[2]

    r_k, f_k, fails_k = finish(good_k, fail_k, False)
    r, f, fails = r_k, f_k, fails_k
    if interference:
        if fail_i is None or fail_i == fail_k:          # free of interference wherever the set is useful
            good_i, fail_i = (good_k, fail_k)
        r, f, fails = finish(good_i, fail_i, True)
    settings = {"radial_resolution": res, "point_spacing": float(point_spacing), "inner_step": inner * res,
                "max_radius": upper * res, "n_azimuth": n_azimuth, "n_tilt": n_tilt, "n_torsion": n_torsion,
                "n_orientations": len(angles), "azimuth_step": 2 * math.pi / n_azimuth,
                "tilt_step": tilt / n_tilt, "torsion_step": 2 * torsion / (n_torsion - 1),
                "tilt": float(tilt), "torsion": float(torsion), "screen_margin": float(screen_margin),
                "sigma_threshold": float(sigma_threshold), "k_threshold": float(k_threshold)}
    return OrientationSphere(float(r), f, fails, float(r_k), f_k, fails_k, bool(interference), settings,
                             chk.shells, chk.poses, chk.coal_poses)
