"""Coarse search for the default geometry (issue 2): a three-fold symmetric
6-URS whose working mode covers the target workspace (12 cm sphere around
home, tilt <= 30 deg, torsion <= 60 deg) with margins on every leg (|K_ii|),
on the parallel singularity (smallest singular value of the dimensionless J,
sign of det J), on the elbow angle, the ball-joint cone and the motor range.

Prints the best geometry; run:  python tools/choose_geometry.py [seed]
The design synthesis of issue 4 replaces this with a proper tool.
"""
import sys
import numpy as np
from scipy.optimize import differential_evolution

sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parent.parent))
from urs6_pin.geometry import SymmetricGeometry, symmetric_legs
from urs6_pin.rotations import tilt_torsion_to_rotation


def target_samples(n, rng, radius=0.06, tilt=np.radians(30), torsion=np.radians(60), home_fraction=0.25):
    v = rng.normal(size=(n, 3)); v /= np.linalg.norm(v, axis=1, keepdims=True)
    r = radius * rng.random(n) ** (1 / 3)
    r[: n // 3] = radius                      # a third on the sphere surface
    P = v * r[:, None]
    az = rng.uniform(-np.pi, np.pi, n)
    ti = tilt * np.sqrt(rng.random(n)); ti[: n // 2] = tilt
    to = rng.uniform(-torsion, torsion, n); to[: n // 4] = torsion * np.sign(to[: n // 4])
    R = tilt_torsion_to_rotation(az, ti, to)
    R[n - int(home_fraction * n):] = np.eye(3)      # a quarter at the home orientation (force target)
    return R, P


def evaluate(g, R, P, full=False):
    a, u, b0, cpl, home = symmetric_legs(g)
    r = b0 - a
    blen = np.linalg.norm(r, axis=1)
    c_home = cpl + home
    h = np.linalg.norm(c_home - b0, axis=1)
    w = (r * u).sum(1, keepdims=True) * u; v = r - w; m = np.cross(u, r)
    c = np.einsum("njk,ik->nij", R, cpl) + P[:, None, :] + home
    ca = c - a
    K = h**2 - blen**2 - (ca * ca).sum(-1) + 2 * (ca * w).sum(-1)
    L = 2 * (ca * v).sum(-1); M = 2 * (ca * m).sum(-1)
    D = L * L + M * M - K * K
    # working mode = branch giving theta = 0 at home; K_ii = s sqrt(D)/2 with s its sign at home
    ch = c_home - a
    Kh = (np.cross(r, ch) * u).sum(1)
    s = np.sign(Kh)
    phi = np.arctan2(M, L)
    half = np.arctan2(np.sqrt(np.maximum(D, 0)), -K)
    th = np.where(s > 0, phi - half, phi + half)
    th = np.remainder(th + np.pi, 2 * np.pi) - np.pi
    kn = np.where(D > 0, np.sqrt(np.maximum(D, 0)) / 2, -np.sqrt(np.maximum(-D, 0)) / 2) / (blen * h)
    b = a + w + np.cos(th)[..., None] * v + np.sin(th)[..., None] * m
    d = c - b
    cp = c - (P[:, None, :] + home)
    J = np.concatenate([d, np.cross(cp, d)], axis=-1)
    Jh = np.concatenate([c_home - b0, np.cross(cpl, c_home - b0)], axis=-1)
    sdet = np.sign(np.linalg.det(Jh))
    Lc = np.linalg.norm(cpl, axis=1).mean()
    Jn = J / h[:, None]; Jn[..., 3:] /= Lc
    sig = np.linalg.svd(Jn, compute_uv=False)[:, -1] * np.sign(np.linalg.det(J)) * sdet
    ba = a - b
    elbow = np.degrees(np.arccos(np.clip((ba * (c - b)).sum(-1) / (blen * h), -1, 1)))
    # ball joint: angle between distal link and its home direction, in the platform frame
    dh = (b0 - c_home) / h[:, None]
    dl = np.einsum("njk,nij->nik", R, -d) / h[:, None]         # R^T (b - c)
    cone = np.degrees(np.arccos(np.clip((dl * dh).sum(-1), -1, 1)))
    Kd = (np.cross(b - a, ca) * u).sum(-1)
    A = Kd[..., :, None] * np.linalg.inv(np.swapaxes(J, -1, -2))      # tau = K J^-T f
    force = 1.0 / np.linalg.norm(A[..., :3], axis=-1).max(-1)           # N per Nm, worst direction
    home_orient = np.abs(R - np.eye(3)).max(axis=(1, 2)) < 1e-12
    res = dict(force_home=force[home_orient].min() if home_orient.any() else np.inf, force=force.min(),
               kmin=kn.min(), sigmin=sig.min(), elbow_lo=elbow.min(), elbow_hi=elbow.max(),
               cone=cone.max(), theta=np.degrees(np.abs(th)).max(), h=h.mean(), Lc=Lc,
               zc_min=c[..., 2].min(), zb_min=b[..., 2].min())
    return res


def cost(x, R, P):
    g = SymmetricGeometry(*x)
    try:
        e = evaluate(g, R, P)
    except Exception:
        return 10.0
    # margins, each ~1 when comfortable
    terms = [e["kmin"] / 0.35, e["sigmin"] / 0.25, (e["elbow_lo"] - 15) / 25, (165 - e["elbow_hi"]) / 25,
             (55 - e["cone"]) / 20, (120 - e["theta"]) / 40, e["zb_min"] / 0.02 + 1.0,
             e["force_home"] / 12.0, e["force"] / 6.0]
    soft = -np.log(np.exp(-8 * np.array(terms)).sum()) / 8      # soft minimum
    return -soft + 0.3 * max(0.0, e["h"] - 0.35) / 0.05


BOUNDS = [(0.08, 0.22), (np.radians(5), np.radians(55)), (-np.pi, np.pi), (-1.2, 1.2),
          (0.04, 0.20), (-np.pi, np.pi), (0.02, 0.08), (np.radians(5), np.radians(55)), (0.05, 0.45)]

if __name__ == "__main__":
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 0
    rng = np.random.default_rng(seed)
    R, P = target_samples(1500, rng)
    r = differential_evolution(cost, BOUNDS, args=(R, P), seed=seed, maxiter=int(sys.argv[2]) if len(sys.argv) > 2 else 150,
                               popsize=20, tol=1e-8, polish=True, workers=1, updating="deferred")
    g = SymmetricGeometry(*r.x)
    R2, P2 = target_samples(20000, np.random.default_rng(seed + 100))
    print("cost", r.fun)
    print(repr(g))
    print(g.as_dict())
    print(evaluate(g, R2, P2))
