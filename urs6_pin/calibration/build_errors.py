"""The robot as built: a design with build errors, expressed in a fixed gauge.

:func:`design_with_build_errors` draws the errors a workshop makes (seeded: the same seed, the same robot)
and returns the valid :class:`~urs6_pin.model.design.Design` of that robot, the plant a simulation of it
runs on (``Simulator(design_with_build_errors(d, seed))``) while the controllers keep the nominal ``d``.
Per leg, in metres and radians:

* the base point A_i (base frame), 3D Gaussian, ``position_sigma`` each axis;
* the motor axis u_i, tilted about the two directions normal to it, ``axis_sigma`` each (the motor
  mount tilts with its crank: the nominal crank vector B_i - A_i turns with it);
* the crank: its length (the radius of B_i's circle about u_i) and the position of B_i along u_i,
  ``position_sigma`` each, and its phase about u_i, ``phase_sigma`` (b0 turned about u_i: the angle the
  crank is clamped at on its shaft);
* the distal length h_i, ``position_sigma``;
* the ball-joint centre C_i (platform frame), 3D Gaussian, ``position_sigma`` each axis;
* and the marker on the platform: its position ``position_sigma`` each axis, its orientation a rotation
  vector of ``axis_sigma`` each axis.

The ball-joint socket axes, the masses and the stop angles (``limits.theta``) keep their nominal values.
A stop angle error is no separate unknown: the kinematics after homing see only where the crank is when
it rests on its stop, so a stop off by e is a crank phase off by e; the built design carries the whole of
it as the phase of b0 and keeps the nominal stop angles.  Homing with the nominal design therefore reads
the built robot's theta (to the encoder's count), and the phase is left to the calibration.

The gauge.  Build errors are only defined up to the choice of the base and platform frames, and a
calibration with a camera cannot tell a rigid move of either frame from the camera's or the marker's
placement.  :func:`align_gauge` fixes both, the convention the calibration uses too:

* A_i is the point of its (built) motor axis at the nominal axial offset ``w_i0 = u_i0 . (b0_i0 - a_i0)``
  from B_i's circle (``u_i . (b0_i - a_i) = w_i0``): where a motor point sits along its own axis does not
  change B_i's circle, so the kinematics cannot see it, and the circle's axial position is carried by A_i
  (the parametrisation of :mod:`urs6_pin.calibration.parameters`);
* the base frame is the rigid frame that fits these A_i best to the nominal ones (least squares,
  :func:`rigid_fit`, Kabsch);
* the platform frame is the rigid frame that fits the C_i best to the nominal ones.

The home pose is then re-derived: a design has theta = 0 at home, so home is the direct kinematics of
the built geometry at theta = 0 (Newton on the six leg lengths from the nominal home in the new gauge:
the assembly mode next to it, the one a cold DKP lands in).
"""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pinocchio as pin

from urs6_pin.conventions import N_LEGS
from urs6_pin.exceptions import InvalidInput, NoConvergence
from urs6_pin.inputs import finite_number
from urs6_pin.model.design import Design

__all__ = ["design_with_build_errors", "align_gauge", "gauge_transforms", "rigid_fit", "home_of_geometry",
           "axial_offsets"]


def rigid_fit(points, reference) -> pin.SE3:
    """The rigid transform ``T`` that minimises ``sum |T p_k - r_k|^2`` over the rows of ``points`` and
    ``reference`` (n, 3), n >= 3 not on a line (Kabsch: the SVD of the centred cross-covariance, a proper
    rotation)."""
    P = np.asarray(points, dtype=float)
    Q = np.asarray(reference, dtype=float)
    if P.ndim != 2 or P.shape[1] != 3 or P.shape != Q.shape or len(P) < 3:
        raise InvalidInput(f"rigid_fit: points and reference must be (n, 3) with n >= 3, got {P.shape} and {Q.shape}")
    pc, qc = P.mean(0), Q.mean(0)
    U, s, Vt = np.linalg.svd((P - pc).T @ (Q - qc))
    if s[1] <= 1e-12 * max(s[0], 1e-300):
        raise InvalidInput("rigid_fit: the points lie on a line (the rotation about it is undetermined)")
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(Vt.T @ U.T))])
    R = Vt.T @ D @ U.T
    return pin.SE3(R, qc - R @ pc)


def axial_offsets(design: Design) -> np.ndarray:
    """``w_i = u_i . (b0_i - a_i)`` (6,), m: how far along its motor axis B_i's circle is from A_i."""
    return np.einsum("ij,ij->i", np.asarray(design.b0) - design.a, design.u)


def _slid(a, u, b0, w) -> np.ndarray:
    """The points (6, 3) of the lines ``a_i + t u_i`` at axial offset ``w_i`` from ``b0_i``."""
    return a + (np.einsum("ij,ij->i", b0 - a, u) - w)[:, None] * u


def gauge_transforms(a, u, b0, c_platform, nominal: Design) -> tuple[pin.SE3, pin.SE3]:
    """``(T_base, T_platform)``: the rigid transforms from a geometry's base and platform frames to the
    gauge of ``nominal`` (module docstring), for motor points ``a``, unit axes ``u``, elbows at theta = 0
    ``b0`` (6, 3 each, base frame, m) and ball centres ``c_platform`` (6, 3) (platform frame, m).  A point x
    of the base frame is ``T_base * x`` in the gauge, a pose X (platform in base) ``T_base * X *
    T_platform.inverse()``."""
    a, u, b0 = (np.asarray(x, dtype=float) for x in (a, u, b0))
    return (rigid_fit(_slid(a, u, b0, axial_offsets(nominal)), nominal.a),
            rigid_fit(c_platform, nominal.c_platform))


def _moved(T: pin.SE3, x: np.ndarray) -> np.ndarray:
    return x @ T.rotation.T + T.translation


def _unit(x: np.ndarray) -> np.ndarray:
    return x / np.linalg.norm(x, axis=1, keepdims=True)


def align_gauge(design: Design, nominal: Design) -> Design:
    """The same robot as ``design`` in the gauge of ``nominal`` (module docstring): each A_i slid along
    its axis to the nominal axial offset from B_i, the base frame moved so that these fit the nominal A_i
    best, the platform frame so that the C_i fit the nominal C_i best; home, the marker and the socket
    axes moved with their frames.  The kinematics are unchanged (the same platform in the world at every
    theta); a design already in the gauge comes back the same to rounding."""
    Tb, Tp = gauge_transforms(design.a, design.u, design.b0, design.c_platform, nominal)
    Tp_inv = Tp.inverse()
    u = _unit(design.u @ Tb.rotation.T)
    b0 = _moved(Tb, design.b0)
    a = _slid(_moved(Tb, design.a), u, b0, axial_offsets(nominal))
    marker = replace(design.marker, pose=Tp * design.marker.pose)
    return design.replace(a=a, u=u, b0=b0, c_platform=_moved(Tp, design.c_platform),
                          home=Tb * design.home * Tp_inv, marker=marker,
                          ball_axis=_unit(design.ball_axis @ Tp.rotation.T))


def home_of_geometry(b0, h, c_platform, guess: pin.SE3, tol: float = 1e-14, max_iter: int = 30) -> pin.SE3:
    """The platform pose at which every leg's ball centre ``X c_i`` is ``h_i`` from its elbow ``b0_i``
    (the direct kinematics at theta = 0, m, base frame): Newton on ``|X c_i - b0_i|^2 - h_i^2`` from
    ``guess``, local increments.  Raises NoConvergence if it does not reach ``tol`` (m^2)."""
    X = pin.SE3(guess)
    b0 = np.asarray(b0, dtype=float)
    c = np.asarray(c_platform, dtype=float)
    h = np.asarray(h, dtype=float)
    r = np.inf
    for _ in range(max_iter):
        R, p = X.rotation, X.translation
        d = c @ R.T + p - b0                           # C_i - B_i, base frame
        r = np.einsum("ij,ij->i", d, d) - h * h
        if np.abs(r).max() < tol:
            return X
        dl = d @ R                                     # platform axes
        J = 2.0 * np.hstack([dl, np.cross(c, dl)])     # d r / d [v, w] (local twist)
        X = X * pin.exp6(pin.Motion(np.linalg.solve(J, -r)))
    raise NoConvergence(f"home of the built geometry: Newton did not converge (residual {np.abs(r).max():.3g} m^2)",
                        iterations=max_iter, residual=float(np.abs(r).max()))


def _normals(u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors (6, 3) each, normal to the rows of ``u`` and to each other."""
    seed = np.where(np.abs(u[:, [0]]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    n1 = _unit(np.cross(u, seed))
    return n1, np.cross(u, n1)


def design_with_build_errors(design: Design, seed: int, position_sigma: float = 0.5e-3,
                             axis_sigma: float = math.radians(0.3), phase_sigma: float = math.radians(0.5),
                             *, marker: bool = True) -> Design:
    """The valid design of ``design`` as built with the errors of the module docstring, drawn from
    ``numpy.random.default_rng(seed)`` (the same seed, the same robot): ``position_sigma`` m (base points,
    crank length and elbow offset along the axis, distal lengths, ball centres, marker position),
    ``axis_sigma`` rad (each of the two tilts of a motor axis, each axis of the marker's orientation error),
    ``phase_sigma`` rad (the crank's phase about its axis).  ``marker=False`` keeps the marker's nominal
    placement.  In the gauge of ``design`` (:func:`align_gauge`), home re-derived (theta = 0 there)."""
    ps = finite_number(position_sigma, "position_sigma", nonnegative=True)
    ax = finite_number(axis_sigma, "axis_sigma", nonnegative=True)
    ph = finite_number(phase_sigma, "phase_sigma", nonnegative=True)
    rng = np.random.default_rng(seed)
    n = N_LEGS
    d_a, d_tilt = rng.normal(0.0, ps, (n, 3)), rng.normal(0.0, ax, (n, 2))
    d_len, d_axial, d_phase = rng.normal(0.0, ps, n), rng.normal(0.0, ps, n), rng.normal(0.0, ph, n)
    d_h, d_c = rng.normal(0.0, ps, n), rng.normal(0.0, ps, (n, 3))
    d_mp, d_mr = rng.normal(0.0, ps, 3), rng.normal(0.0, ax, 3)

    a0, u0 = np.asarray(design.a), np.asarray(design.u)
    n1, n2 = _normals(u0)
    a, u, b0 = np.empty((n, 3)), np.empty((n, 3)), np.empty((n, 3))
    for i in range(n):
        tilt = pin.exp3(d_tilt[i, 0] * n1[i] + d_tilt[i, 1] * n2[i])
        u[i] = tilt @ u0[i]
        u[i] /= np.linalg.norm(u[i])
        r = tilt @ (design.b0[i] - a0[i])              # the crank turns with its motor
        alpha = r @ u[i]
        radial = r - alpha * u[i]
        rho = np.linalg.norm(radial)
        e = pin.exp3(d_phase[i] * u[i]) @ (radial / rho)
        a[i] = a0[i] + d_a[i]
        b0[i] = a[i] + (alpha + d_axial[i]) * u[i] + (rho + d_len[i]) * e
    h = np.asarray(design.h) + d_h
    c = np.asarray(design.c_platform) + d_c
    mk = design.marker.pose
    if marker:
        mk = pin.SE3(pin.exp3(d_mr), d_mp) * mk

    Tb, Tp = gauge_transforms(a, u, b0, c, design)
    u = _unit(u @ Tb.rotation.T)
    b0 = _moved(Tb, b0)
    a = _slid(_moved(Tb, a), u, b0, axial_offsets(design))
    c = _moved(Tp, c)
    home = home_of_geometry(b0, h, c, Tb * design.home * Tp.inverse())
    return design.replace(name=f"{design.name}-as-built-{seed}", source=f"<{design.name} with build errors, seed {seed}>",
                          a=a, u=u, b0=b0, h=h, c_platform=c, home=home,
                          marker=replace(design.marker, pose=Tp * mk),
                          ball_axis=_unit(np.asarray(design.ball_axis) @ Tp.rotation.T))
