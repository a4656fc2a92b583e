"""The calibration's parameter vector: what of the robot's geometry, its camera and its marker is identified,
how it maps to a :class:`~urs6_pin.model.design.Design` and back, and its gauge.

Parametrisation (all relative to a *nominal* design and a nominal camera pose, so that the vector is zero at
the nominal robot; SI units, m and rad).  Leg i (0-based) of the nominal design has its motor point a_i, axis
u_i, the crank's radius r_i = |v_i| with ``v_i`` the part of ``b0_i - a_i`` normal to u_i, its axial offset
``w_i = u_i . (b0_i - a_i)`` (0 in the shipped design; kept at its nominal value: it is indistinguishable from
moving a_i along u_i), the unit vectors ``e1_i = v_i / r_i`` and ``e2_i = u_i x e1_i``.  The identified leg::

    u_i   = R_i u_i0,  e1_i = R_i e1_i0,  e2_i = R_i e2_i0,  R_i = exp(alpha_i1 e1_i0 + alpha_i2 e2_i0)
    B_i(theta) = a_i + w_i u_i + r_i (cos(theta + phi_i) e1_i + sin(theta + phi_i) e2_i)
    |T_B_P c_i - B_i(theta_i)| = h_i

``theta`` is what the *homed* robot's encoders read (:mod:`urs6_pin.calibration.homing`): its zero comes from
the nominal stop angles, so ``phi_i``, the crank phase, is also the correction of motor i's stop angle and of
its encoder zero (one unknown: the three add up, see ``calibration-notes``).

The vector, :data:`N_PARAMETERS` = 78 entries in this order (:meth:`ParameterLayout.names` names each):

============  ======  =========================================================================
``da``        18      a_i - a_i0, base frame, m (leg-major: leg 0 x, y, z, leg 1 x, ...)
``alpha``     12      the axis rotation (alpha_i1, alpha_i2), rad
``dr``        6       crank radius r_i - r_i0, m
``phi``       6       crank phase = stop-angle / encoder-zero correction, rad
``dh``        6       distal length h_i - h_i0, m
``dc``        18      ball centre c_i - c_i0, platform frame, m
``camera``    6       T_B_C = (R_C0 exp(rho_C), t_C0 + dt_C): dt_C (3, m, base frame), rho_C (3, rad)
``marker``    6       T_P_M = (R_M0 exp(rho_M), t_M0 + dt_M): dt_M (3, m, platform frame), rho_M (3, rad)
============  ======  =========================================================================

Gauge (what no measurement can tell, fixed by convention): the *base frame* -- a rigid motion of every a_i,
u_i and crank together with the camera-in-base the other way -- and the *platform frame* -- a rigid motion
of every c_i with the marker-on-platform the other way -- leave every predicted marker pose unchanged, exactly.
The convention, the same as :func:`urs6_pin.calibration.build_errors.design_with_build_errors`: the base frame
is the one in which the Kabsch (least-squares rigid) fit of the a_i onto the nominal a_i0 is the identity, the
platform frame the one in which the fit of the c_i onto the c_i0 is.  For six points that is 6 + 6 *linear*
conditions on ``da`` and ``dc`` (:meth:`ParameterLayout.gauge_constraints`: the centroids agree and
``sum_i (a_i - mean a) x (a_i0 - mean a0) = 0``, the condition that the fitted rotation is the identity), so a
fit kept on that subspace stays in the convention exactly; :meth:`ParameterLayout.align` moves any vector to
it (an exact re-expression: the predicted measurements do not change).

Scales (:data:`DEFAULT_SCALES`): the size of a careful build's errors per kind of parameter; the
identifiability analysis works on the vector divided by them, so that a singular value reads "how many noise
sigmas a build error of that size in this direction moves the measurements by".
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from urs6_pin.calibration import lie
from urs6_pin.calibration.build_errors import home_of_geometry
from urs6_pin.conventions import N_LEGS, leg_label
from urs6_pin.exceptions import InvalidInput, NoConvergence
from urs6_pin.inputs import as_float_array, as_pose
from urs6_pin.model.design import Design, MarkerPlate

__all__ = ["N_PARAMETERS", "BLOCKS", "DEFAULT_SCALES", "Geometry", "ParameterLayout", "kabsch",
           "platform_poses", "closure_residuals"]

BLOCKS = {"da": (0, 18), "alpha": (18, 30), "dr": (30, 36), "phi": (36, 42), "dh": (42, 48), "dc": (48, 66),
          "camera": (66, 72), "marker": (72, 78)}
"""Name -> (start, stop) of each block of the parameter vector (module docstring)."""
N_PARAMETERS = 78
LEG_PARAMETERS = 66     # the first 66: the legs; then the camera and the marker

DEFAULT_SCALES = {"length": 0.5e-3, "axis": np.radians(0.3), "phase": np.radians(0.5),
                  "camera_position": 5e-3, "camera_rotation": np.radians(2.0),
                  "marker_position": 1e-3, "marker_rotation": np.radians(1.0)}
"""The parameters' scales (m, rad): a careful build's errors (positions 0.5 mm, axes 0.3 deg, crank phases
0.5 deg); the camera as placed by hand (5 mm, 2 deg: its first estimate comes from one image), the marker as
mounted (1 mm, 1 deg)."""


def kabsch(points: np.ndarray, targets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The rigid motion ``(R, t)`` that best maps ``points`` (n, 3) onto ``targets`` (n, 3) in least squares,
    ``targets ~ points @ R.T + t`` (Kabsch, det R = +1)."""
    P, Q = np.asarray(points, dtype=float), np.asarray(targets, dtype=float)
    pc, qc = P.mean(0), Q.mean(0)
    H = (P - pc).T @ (Q - qc)
    U, _, Vt = np.linalg.svd(H)
    D = np.diag([1.0, 1.0, float(np.sign(np.linalg.det(Vt.T @ U.T)))])
    R = Vt.T @ D @ U.T
    return R, qc - R @ pc


@dataclass(frozen=True, eq=False)
class Geometry:
    """The geometry of one parameter vector (base frame unless stated; arrays (6, 3) or (6,) per leg):
    ``a``, ``u``, ``e1``, ``e2`` (crank plane), ``w`` (axial offset), ``r``, ``phi``, ``h``, ``c`` (platform
    frame); ``axis_jacobian`` (6, 3, 2): d(rotation of the leg's frame) / d(alpha_i), the rotation's
    increment in the base frame (left Jacobian times [e1_i0 e2_i0]); the camera ``R_C``, ``t_C`` and the
    marker ``R_M``, ``t_M`` with ``Jr_C``, ``Jr_M`` the right Jacobians of exp at rho_C, rho_M."""
    a: np.ndarray
    u: np.ndarray
    e1: np.ndarray
    e2: np.ndarray
    w: np.ndarray
    r: np.ndarray
    phi: np.ndarray
    h: np.ndarray
    c: np.ndarray
    axis_jacobian: np.ndarray
    R_C: np.ndarray
    t_C: np.ndarray
    Jr_C: np.ndarray
    R_M: np.ndarray
    t_M: np.ndarray
    Jr_M: np.ndarray

    def elbows(self, theta: np.ndarray) -> np.ndarray:
        """Elbow points B_i (N, 6, 3), base frame, for the homed robot's motor angles ``theta`` (N, 6), rad."""
        psi = np.asarray(theta, dtype=float) + self.phi
        return (self.a + self.w[:, None] * self.u + self.r[:, None] * (np.cos(psi)[..., None] * self.e1
                                                                         + np.sin(psi)[..., None] * self.e2))

    @property
    def camera(self) -> pin.SE3:
        """T_B_C, the camera in the base frame."""
        return pin.SE3(self.R_C.copy(), self.t_C.copy())

    @property
    def marker(self) -> pin.SE3:
        """T_P_M, the marker in the platform frame."""
        return pin.SE3(self.R_M.copy(), self.t_M.copy())


def closure_residuals(geometry: Geometry, theta: np.ndarray, R: np.ndarray, p: np.ndarray) -> np.ndarray:
    """``|T c_i - B_i(theta)| - h_i`` (N, 6), m, for platform poses ``(R, p)`` ((N, 3, 3), (N, 3))."""
    C = np.einsum("nij,lj->nli", R, geometry.c) + p[:, None, :]
    return np.linalg.norm(C - geometry.elbows(theta), axis=-1) - geometry.h


def platform_poses(geometry: Geometry, theta: np.ndarray, R0: np.ndarray, p0: np.ndarray, *,
                   tol: float = 1e-13, max_iterations: int = 30):
    """The direct kinematics of the parametrised robot for N poses at once: Newton on the six closures
    ``|R c_i + p - B_i(theta)|^2 = h_i^2`` from the guesses ``(R0, p0)`` ((N, 3, 3), (N, 3)), increments
    ``[dp, dw]`` in the base frame (``R <- exp(dw) R``).

    Returns ``(R, p, ok)``: the poses and a (N,) bool, True where every closure is below ``tol`` m (a pose
    whose Newton diverged or met a singular Jacobian is returned as its last iterate, ``ok`` False).  The
    assembly mode is the one of the guess; the calibration starts from poses near the truth (the commanded
    ones or the nominal DKP) and then from its previous solution."""
    theta = np.asarray(theta, dtype=float)
    R, p = np.array(R0, dtype=float), np.array(p0, dtype=float)
    B = geometry.elbows(theta)
    h2 = geometry.h ** 2
    n = len(theta)
    ok = np.zeros(n, dtype=bool)
    active = np.ones(n, dtype=bool)
    for _ in range(max_iterations):
        idx = np.flatnonzero(active)
        if idx.size == 0:
            break
        Ri, pi_ = R[idx], p[idx]
        rc = np.einsum("nij,lj->nli", Ri, geometry.c)
        d = rc + pi_[:, None, :] - B[idx]
        g = (d * d).sum(-1) - h2
        err = np.abs(g).max(-1) / (2.0 * geometry.h.min())
        done = err < tol
        ok[idx[done]] = True
        active[idx[done]] = False
        bad = ~np.isfinite(err) | (err > 1.0)
        active[idx[bad]] = False
        go = ~done & ~bad
        if not go.any():
            continue
        A = 2.0 * np.concatenate([d[go], np.cross(rc[go], d[go])], axis=-1)
        try:
            step = np.linalg.solve(A, -g[go][..., None])[..., 0]
        except np.linalg.LinAlgError:
            step = np.stack([np.linalg.lstsq(Ak, -gk, rcond=None)[0] for Ak, gk in zip(A, g[go])])
        j = idx[go]
        p[j] += step[:, :3]
        R[j] = lie.exp(step[:, 3:]) @ R[j]
    return R, p, ok


class ParameterLayout:
    """The parameter vector of a nominal design and a nominal camera pose (module docstring).

    ``design``: the nominal :class:`Design`; ``camera``: the nominal T_B_C (pin.SE3 or 4x4, base frame; the
    calibration's first estimate); ``marker``: the nominal T_P_M (default: the design's ``marker.pose``);
    ``scales``: overrides of :data:`DEFAULT_SCALES`.  Arrays handed out are copies."""

    def __init__(self, design: Design, camera, marker=None, scales: dict | None = None):
        if not isinstance(design, Design):
            raise InvalidInput(f"design must be a urs6_pin Design, got {type(design).__name__}")
        self.design = design
        self._camera0 = as_pose(camera, "camera")
        self._marker0 = as_pose(design.marker.pose if marker is None else marker, "marker")
        d = design
        self.a0 = np.array(d.a)
        self.u0 = np.array(d.u)
        rel = d.b0 - d.a
        self.w0 = (rel * d.u).sum(1)
        v = rel - self.w0[:, None] * d.u
        self.r0 = np.linalg.norm(v, axis=1)
        self.e10 = v / self.r0[:, None]
        self.e20 = np.cross(d.u, self.e10)
        self.h0 = np.array(d.h)
        self.c0 = np.array(d.c_platform)
        sc = dict(DEFAULT_SCALES)
        if scales:
            unknown = set(scales) - set(sc)
            if unknown:
                raise InvalidInput(f"scales: unknown kinds {sorted(unknown)}; known: {sorted(sc)}")
            sc.update({k: float(v) for k, v in scales.items()})
        self.scale_kinds = sc
        s = np.empty(N_PARAMETERS)
        s[0:18] = sc["length"]
        s[18:30] = sc["axis"]
        s[30:36] = sc["length"]
        s[36:42] = sc["phase"]
        s[42:66] = sc["length"]
        s[66:69], s[69:72] = sc["camera_position"], sc["camera_rotation"]
        s[72:75], s[75:78] = sc["marker_position"], sc["marker_rotation"]
        s.setflags(write=False)
        self.scales = s
        for arr in (self.a0, self.u0, self.w0, self.r0, self.e10, self.e20, self.h0, self.c0):
            arr.setflags(write=False)

    # ------------------------------------------------------------------------------------------ naming
    @property
    def camera0(self) -> pin.SE3:
        """The nominal T_B_C (a copy)."""
        return pin.SE3(self._camera0)

    @property
    def marker0(self) -> pin.SE3:
        """The nominal T_P_M (a copy)."""
        return pin.SE3(self._marker0)

    @staticmethod
    def names() -> list[str]:
        """One name per entry, e.g. ``"leg 2 (index 1) a.y"``, ``"camera rho.z"``."""
        names = []
        xyz = "xyz"
        names += [f"{leg_label(i)} a.{xyz[k]}" for i in range(N_LEGS) for k in range(3)]
        names += [f"{leg_label(i)} axis.{k + 1}" for i in range(N_LEGS) for k in range(2)]
        names += [f"{leg_label(i)} crank radius" for i in range(N_LEGS)]
        names += [f"{leg_label(i)} crank phase (stop angle)" for i in range(N_LEGS)]
        names += [f"{leg_label(i)} distal length h" for i in range(N_LEGS)]
        names += [f"{leg_label(i)} c.{xyz[k]}" for i in range(N_LEGS) for k in range(3)]
        names += [f"camera t.{xyz[k]}" for k in range(3)] + [f"camera rho.{xyz[k]}" for k in range(3)]
        names += [f"marker t.{xyz[k]}" for k in range(3)] + [f"marker rho.{xyz[k]}" for k in range(3)]
        return names

    @staticmethod
    def units() -> list[str]:
        """``"m"`` or ``"rad"`` per entry."""
        u = ["m"] * 18 + ["rad"] * 12 + ["m"] * 6 + ["rad"] * 6 + ["m"] * 24 + (["m"] * 3 + ["rad"] * 3) * 2
        return u

    # ----------------------------------------------------------------------------------------- geometry
    def geometry(self, x) -> Geometry:
        """The :class:`Geometry` of parameter vector ``x`` (78,)."""
        x = np.asarray(x, dtype=float)
        alpha = x[18:30].reshape(6, 2)
        wvec = alpha[:, :1] * self.e10 + alpha[:, 1:] * self.e20
        Ra = lie.exp(wvec)
        Jl = lie.left_jacobian(wvec) @ np.stack([self.e10, self.e20], axis=-1)      # (6, 3, 2)
        cam_rho, mk_rho = x[69:72], x[75:78]
        return Geometry(
            a=self.a0 + x[0:18].reshape(6, 3), u=np.einsum("nij,nj->ni", Ra, self.u0),
            e1=np.einsum("nij,nj->ni", Ra, self.e10), e2=np.einsum("nij,nj->ni", Ra, self.e20),
            w=self.w0, r=self.r0 + x[30:36], phi=x[36:42].copy(), h=self.h0 + x[42:48],
            c=self.c0 + x[48:66].reshape(6, 3), axis_jacobian=Jl,
            R_C=self._camera0.rotation @ lie.exp(cam_rho), t_C=self._camera0.translation + x[66:69],
            Jr_C=lie.right_jacobian(cam_rho),
            R_M=self._marker0.rotation @ lie.exp(mk_rho), t_M=self._marker0.translation + x[72:75],
            Jr_M=lie.right_jacobian(mk_rho))

    def vector(self, a, u, b0, h, c, camera, marker) -> np.ndarray:
        """The parameter vector (78,) of a geometry given in the design's terms: ``a``, ``u``, ``b0`` (6, 3)
        base frame (``b0``: B_i at the homed robot's theta = 0), ``h`` (6,), ``c`` (6, 3) platform frame, the
        camera T_B_C and the marker T_P_M.  The axial offset ``u_i . (b0_i - a_i)`` must be the nominal one
        (move a_i along u_i to make it so: the same crank circle); else InvalidInput naming the leg."""
        a, u, b0, c = (as_float_array(v, n, (6, 3)) for v, n in ((a, "a"), (u, "u"), (b0, "b0"), (c, "c")))
        h = as_float_array(h, "h", (6,))
        x = np.zeros(N_PARAMETERS)
        x[0:18] = (a - self.a0).ravel()
        for i in range(N_LEGS):
            ui = u[i] / np.linalg.norm(u[i])
            axis = np.cross(self.u0[i], ui)
            s, co = np.linalg.norm(axis), float(self.u0[i] @ ui)
            wv = np.zeros(3) if s < 1e-300 else axis / s * np.arctan2(s, co)
            x[18 + 2 * i:20 + 2 * i] = [wv @ self.e10[i], wv @ self.e20[i]]
            Ri = lie.exp(wv)
            rel = b0[i] - a[i]
            w = rel @ ui
            if abs(w - self.w0[i]) > 1e-9:
                raise InvalidInput(f"{leg_label(i)}: the crank's axial offset u.(b0 - a) is {w:.6g} m, the "
                                   f"nominal one {self.w0[i]:.6g} m; move a along u by the difference (the same "
                                   "crank circle) to express it in these parameters")
            v = rel - w * ui
            x[30 + i] = np.linalg.norm(v) - self.r0[i]
            x[36 + i] = np.arctan2(v @ (Ri @ self.e20[i]), v @ (Ri @ self.e10[i]))
        x[42:48] = h - self.h0
        x[48:66] = (c - self.c0).ravel()
        cam, mk = as_pose(camera, "camera"), as_pose(marker, "marker")
        x[66:69] = cam.translation - self._camera0.translation
        x[69:72] = pin.log3(self._camera0.rotation.T @ cam.rotation)
        x[72:75] = mk.translation - self._marker0.translation
        x[75:78] = pin.log3(self._marker0.rotation.T @ mk.rotation)
        return x

    def vector_of_design(self, design: Design, camera) -> np.ndarray:
        """The parameter vector of ``design`` (its ``b0`` at the theta the homed robot reads, its
        ``marker.pose``) with the camera at T_B_C ``camera``."""
        return self.vector(design.a, design.u, design.b0, design.h, design.c_platform, camera,
                           design.marker.pose)

    # -------------------------------------------------------------------------------------------- gauge
    def gauge_constraints(self) -> np.ndarray:
        """The 12 linear conditions (12, 78) ``G x = 0`` of the gauge convention (module docstring): rows 0-2
        sum_i da_i = 0, rows 3-5 sum_i da_i x (a_i0 - mean a0) = 0, rows 6-11 the same for dc with c_i0.
        Exact (not linearised): the Kabsch fit of a onto a0 is the identity iff these hold."""
        G = np.zeros((12, N_PARAMETERS))
        for block, (start, ref) in enumerate(((0, self.a0), (48, self.c0))):
            q = ref - ref.mean(0)
            for i in range(N_LEGS):
                cols = slice(start + 3 * i, start + 3 * i + 3)
                G[6 * block:6 * block + 3, cols] = np.eye(3)
                G[6 * block + 3:6 * block + 6, cols] = -lie.skew(q[i])       # da x q = -[q]x da
        return G

    def gauge_free_basis(self) -> np.ndarray:
        """An orthonormal basis N (78, 66) of the gauge-fixed directions in *scaled* coordinates: ``x = S y``
        (S = diag(:attr:`scales`)) keeps to the convention iff ``y`` is in the span of N's columns."""
        G = self.gauge_constraints() * self.scales
        _, sv, Vt = np.linalg.svd(G)
        if not sv[-1] > 1e-9 * sv[0]:
            raise InvalidInput("the nominal motor points a_i or ball centres c_i are collinear: the Kabsch gauge "
                               "convention does not fix the frames of such a design")
        return Vt[12:].T.copy()

    def align(self, x) -> np.ndarray:
        """``x`` moved to the gauge convention (module docstring): the base frame and the platform frame
        re-chosen by the Kabsch fits of a onto a0 and of c onto c0.  Every predicted marker pose is the same
        (to rounding) before and after."""
        g = self.geometry(x)
        Rb, tb = kabsch(g.a, self.a0)
        Rp, tp = kabsch(g.c, self.c0)
        b0 = g.elbows(np.zeros((1, 6)))[0]
        cam = pin.SE3(Rb, tb) * g.camera
        mk = pin.SE3(Rp, tp) * g.marker
        # the crank's radius and phase are re-read from b0 in the rotated frame; w and r do not change
        return self.vector(g.a @ Rb.T + tb, g.u @ Rb.T, b0 @ Rb.T + tb, g.h, g.c @ Rp.T + tp, cam, mk)

    # ------------------------------------------------------------------------------------------- design
    def home_pose(self, x, guess=None) -> pin.SE3:
        """The home pose of the geometry of ``x``: its direct kinematics at theta = 0 (the Design's rule: theta
        = 0 at home), from ``guess`` (default: the nominal home)."""
        g = self.geometry(x)
        guess = self.design.home if guess is None else as_pose(guess, "guess")
        R, p, ok = platform_poses(g, np.zeros((1, 6)), guess.rotation[None], guess.translation[None], tol=1e-15)
        if not ok[0]:
            # 1e-15 m may be below rounding for some geometry: accept what Newton reaches near it
            res = np.abs(closure_residuals(g, np.zeros((1, 6)), R, p)).max()
            if not res < 1e-12:
                raise NoConvergence(f"the home pose of the calibrated geometry (DKP at theta = 0) did not converge: "
                                    f"closure residual {res:.3g} m", residual=float(res))
        Rh = R[0]
        U, _, Vt = np.linalg.svd(Rh)
        return pin.SE3(U @ Vt, p[0])

    def to_design(self, x, *, name: str | None = None) -> Design:
        """The :class:`Design` of parameter vector ``x``: a, u, b0 = B_i(0) (so the homed robot's theta is the
        design's theta: the phase correction lives in b0, the stop angles ``limits.theta`` stay the nominal
        ones, and so do the zero counts of homing), h, c, the marker's pose; home re-derived
        (:meth:`home_pose`, polished by :func:`~urs6_pin.calibration.build_errors.home_of_geometry`).  The
        convention of :func:`~urs6_pin.calibration.build_errors.design_with_build_errors` too, so a calibrated
        design and the design of the robot as built compare entry by entry (b0 and home included).
        Everything the calibration does not identify (masses, limits, shapes, the ball-joint socket axes,
        the marker plate's sizes) is the nominal design's.  Validated by the Design itself (DesignError
        naming a field if the geometry is not a valid robot)."""
        g = self.geometry(x)
        b0 = g.elbows(np.zeros((1, 6)))[0]
        home = home_of_geometry(b0, g.h, g.c, self.home_pose(x))
        mk = self.design.marker
        marker = MarkerPlate(plate_size=mk.plate_size, plate_thickness=mk.plate_thickness,
                             marker_length=mk.marker_length, marker_id=mk.marker_id, dictionary=mk.dictionary,
                             pose=g.marker)
        return self.design.replace(name=name or f"{self.design.name}-calibrated", a=g.a, u=g.u, b0=b0, h=g.h,
                                   c_platform=g.c, home=home, marker=marker, source="<calibration>")
