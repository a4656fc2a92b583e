"""Coarse search for the default geometry: a three-fold symmetric 6-URS whose
working mode covers the target workspace (12 cm sphere around home, tilt <=
30 deg, torsion <= 60 deg) with margins on every leg (|K_ii|), on the
parallel singularity (smallest singular value of the dimensionless J, sign of
det J) and the motor range; with the elbow and ball-joint cone limits over a
10 cm sphere; and with no interference between links of different legs, links
and motors, and motors (vectorised segment distances, conservative against
the coal shapes of urs6_pin.collision) over the 12 cm sphere at the home
orientation, a hard term.  See cost().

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


def segment_distance(p0, p1, q0, q1):
    """Distance between segments p0-p1 and q0-q1, broadcast over leading dims
    (Ericson, Real-Time Collision Detection, 5.1.9).  Vectorised: the coal
    checks of urs6_pin.collision are the reference, this is for the search."""
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a, e = (d1 * d1).sum(-1), (d2 * d2).sum(-1)
    f, c, b = (d2 * r).sum(-1), (d1 * r).sum(-1), (d1 * d2).sum(-1)
    den = a * e - b * b
    s = np.where(den > 1e-14, np.clip((b * f - c * e) / np.where(den > 1e-14, den, 1.0), 0, 1), 0.0)
    t = (b * s + f) / e
    s = np.where(t < 0, np.clip(-c / a, 0, 1), np.where(t > 1, np.clip((b - c) / a, 0, 1), s))
    t = np.clip(t, 0, 1)
    diff = p0 + s[..., None] * d1 - (q0 + t[..., None] * d2)
    return np.sqrt((diff * diff).sum(-1))


RP, RD = 0.005, 0.004     # link radii of the collision shapes (10 mm and 8 mm tubes)

# leg pairs (i, j), i < j, checked for interference: every pair of different legs
PAIRS = [(i, j) for i in range(6) for j in range(i + 1, 6)]
PI, PJ = np.array([p[0] for p in PAIRS]), np.array([p[1] for p in PAIRS])


def interference_margins(a, u, b, c):
    """Smallest clearances (m) over samples: proximal-proximal, distal-distal,
    proximal-distal of different legs, and links of leg i against the motor
    body of leg j (a segment of 35 mm along u_j through A_j, radius 45 mm)."""
    A = np.broadcast_to(a, b.shape)
    pp = segment_distance(A[..., PI, :], b[..., PI, :], A[..., PJ, :], b[..., PJ, :]) - 2 * RP
    dd = segment_distance(b[..., PI, :], c[..., PI, :], b[..., PJ, :], c[..., PJ, :]) - 2 * RD
    pd1 = segment_distance(A[..., PI, :], b[..., PI, :], b[..., PJ, :], c[..., PJ, :])
    pd2 = segment_distance(A[..., PJ, :], b[..., PJ, :], b[..., PI, :], c[..., PI, :])
    pd = np.minimum(pd1, pd2) - RP - RD
    m0, m1 = a - 0.0175 * u, a + 0.0175 * u
    ii, jj = np.meshgrid(np.arange(6), np.arange(6), indexing="ij")
    off = ii != jj
    ii, jj = ii[off], jj[off]
    M0, M1 = np.broadcast_to(m0, b.shape), np.broadcast_to(m1, b.shape)
    pm = segment_distance(A[..., ii, :] + 0.0 * b[..., ii, :], b[..., ii, :], M0[..., jj, :], M1[..., jj, :]) - 0.045 - RP
    dm = segment_distance(b[..., ii, :], c[..., ii, :], M0[..., jj, :], M1[..., jj, :]) - 0.045 - RD
    # the motors themselves (static): cylinders as capsules of their radius around their axis segment
    mm = segment_distance(m0[PI], m1[PI], m0[PJ], m1[PJ]) - 2 * 0.045
    return dict(clear_pp=pp.min(), clear_dd=dd.min(), clear_pd=pd.min(), clear_motor=min(pm.min(), dm.min()),
                clear_mm=mm.min())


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
    sub = slice(0, None, max(1, len(R) // 300))          # interference on a fifth of the samples: it costs
    res = interference_margins(a, u, b[sub], c[sub])
    res.update(force_home=force[home_orient].min() if home_orient.any() else np.inf, force=force.min(),
               kmin=kn.min(), sigmin=sig.min(), elbow_lo=elbow.min(), elbow_hi=elbow.max(),
               cone=cone.max(), theta=np.degrees(np.abs(th)).max(), h=h.mean(), Lc=Lc,
               zc_min=c[..., 2].min(), zb_min=b[..., 2].min())
    return res


def cost(x, sets):
    """Soft minimum of the margins (each ~1 when comfortable) over three sample
    sets: ``full`` the 6D target (12 cm sphere, tilt 30, torsion 60): the
    kinematic margins (reach, |K_ii|, dimensionless J, motor range);
    ``small`` the same orientations over a 10 cm sphere and ``home`` the 12 cm
    sphere at the home orientation: every margin, interference and ball-joint
    cone included, and the force capability at home orientation."""
    g = SymmetricGeometry(*x)
    try:
        e = {k: evaluate(g, R, P) for k, (R, P) in sets.items()}
    except Exception:
        return 10.0
    f, sm, h = e["full"], e["small"], e["home"]
    terms = [f["kmin"] / 0.3, f["sigmin"] / 0.15, (120 - f["theta"]) / 40]
    for m in (sm, h):
        terms += [m["kmin"] / 0.35, m["sigmin"] / 0.2, (m["elbow_lo"] - 15) / 25, (165 - m["elbow_hi"]) / 25,
                  (55 - m["cone"]) / 20, m["zb_min"] / 0.02 + 1.0]
    # interference at the home orientation is a hard requirement: 1 mm clearance reads 1
    terms += [h[k] / 0.001 for k in ("clear_pp", "clear_dd", "clear_pd", "clear_motor", "clear_mm")]
    terms += [h["force_home"] / 8.0]
    soft = -np.log(np.exp(-8 * np.array(terms)).sum()) / 8      # soft minimum
    return -soft + 0.3 * max(0.0, f["h"] - 0.35) / 0.05


def sample_sets(rng, n=600):
    R, P = target_samples(n, rng, home_fraction=0.0)
    Rs, Ps = target_samples(n // 2, rng, radius=0.05, home_fraction=0.0)
    Rh, Ph = target_samples(n // 2, rng, home_fraction=1.0)
    return {"full": (R, P), "small": (Rs, Ps), "home": (Rh, Ph)}


BOUNDS = [(0.08, 0.22), (np.radians(5), np.radians(55)), (-np.pi, np.pi), (-1.2, 1.2),
          (0.04, 0.20), (-np.pi, np.pi), (0.02, 0.08), (np.radians(5), np.radians(55)), (0.05, 0.45)]

if __name__ == "__main__":
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 0
    rng = np.random.default_rng(seed)
    sets = sample_sets(rng)
    r = differential_evolution(cost, BOUNDS, args=(sets,), seed=seed, maxiter=int(sys.argv[2]) if len(sys.argv) > 2 else 150,
                               popsize=15, tol=1e-8, polish=True, workers=1, updating="deferred")
    g = SymmetricGeometry(*r.x)
    print("cost", r.fun)
    print(repr(g))
    print(g.as_dict())
    for k, (R2, P2) in sample_sets(np.random.default_rng(seed + 100), 6000).items():
        print(k, {n: round(float(v), 4) for n, v in evaluate(g, R2, P2).items()})
