"""A robot as built (urs6_pin.calibration.build_errors): valid, of the requested error sizes, in the fixed gauge,
the same for the same seed."""
import math

import numpy as np
import pinocchio as pin
import pytest

import urs6_pin as u
from urs6_pin.calibration.build_errors import align_gauge, axial_offsets, design_with_build_errors, rigid_fit

SEEDS = range(30)


def _phase(design, built, i):
    """Signed angle (rad) about u_i from the nominal crank to the built one (projected normal to u_i)."""
    uu = built.u[i]
    r0, r1 = design.b0[i] - design.a[i], built.b0[i] - built.a[i]
    r0, r1 = r0 - (r0 @ uu) * uu, r1 - (r1 @ uu) * uu
    return math.atan2(np.cross(r0, r1) @ uu, r0 @ r1)


def _rms(x):
    return float(np.sqrt(np.mean(np.square(x))))


def test_a_built_robot_is_a_valid_design_with_home_at_theta_zero(design):
    built = design_with_build_errors(design, 3)
    assert isinstance(built, u.Design) and built.name.endswith("as-built-3")
    assert np.allclose(np.linalg.norm(built.u, axis=1), 1.0, atol=1e-15)
    # home is where theta = 0 puts the platform: the cold DKP (continuation from home) and the IKP agree
    assert u.forward_kinematics(built, np.zeros(6)).isApprox(built.home, 1e-10)
    assert np.abs(u.inverse_kinematics(built, built.home)).max() < 1e-9
    moved = pin.log6(design.home.inverse() * built.home).vector
    assert np.abs(moved[:3]).max() > 1e-4 and np.abs(moved[3:]).max() > math.radians(0.1)   # it did move
    assert np.array_equal(built.limits.theta, design.limits.theta)      # stop angles: nominal (the phase carries them)
    assert np.allclose(built.ball_axis @ built.ball_axis.T, design.ball_axis @ design.ball_axis.T, atol=1e-12)


def test_the_same_seed_gives_the_same_robot(design):
    a, b, c = (design_with_build_errors(design, s) for s in (7, 7, 8))
    for name in ("a", "u", "b0", "h", "c_platform"):
        assert np.array_equal(getattr(a, name), getattr(b, name))
        assert not np.allclose(getattr(a, name), getattr(c, name), rtol=0, atol=1e-6)
    assert a.home.isApprox(b.home, 0.0) and a.marker.pose.isApprox(b.marker.pose, 0.0)


def test_the_gauge_is_fixed(design):
    """Kabsch of the built A_i to the nominal ones and of the built C_i to the nominal ones: the identity;
    each A_i on its axis at the nominal axial offset from B_i's circle."""
    for seed in (0, 1, 2):
        built = design_with_build_errors(design, seed)
        assert np.abs(pin.log6(rigid_fit(built.a, design.a)).vector).max() < 1e-12
        assert np.abs(pin.log6(rigid_fit(built.c_platform, design.c_platform)).vector).max() < 1e-12
        assert np.abs(axial_offsets(built) - axial_offsets(design)).max() < 1e-15
        assert np.abs(built.a - design.a).max() > 1e-5                       # not aligned by having no errors


def test_align_gauge_undoes_a_change_of_frames_and_a_motor_slid_along_its_axis(design, rng):
    """The same robot in other base and platform frames, with its motor points moved along their axes, is
    brought back to the built design by align_gauge; the kinematics are those of the built robot."""
    built = design_with_build_errors(design, 5)
    Tb = pin.SE3(pin.exp3(rng.normal(0, 0.05, 3)), rng.normal(0, 0.01, 3))
    Tp = pin.SE3(pin.exp3(rng.normal(0, 0.05, 3)), rng.normal(0, 0.01, 3))
    slide = rng.normal(0, 0.002, (6, 1))
    other = built.replace(a=(built.a + slide * built.u) @ Tb.rotation.T + Tb.translation, u=built.u @ Tb.rotation.T,
                          b0=built.b0 @ Tb.rotation.T + Tb.translation,
                          c_platform=built.c_platform @ Tp.rotation.T + Tp.translation,
                          home=Tb * built.home * Tp.inverse(), ball_axis=built.ball_axis @ Tp.rotation.T)
    theta = np.radians([10.0, -5.0, 3.0, 7.0, -12.0, 4.0])
    assert not u.forward_kinematics(other, theta).isApprox(u.forward_kinematics(built, theta), 1e-3)
    back = align_gauge(other, design)
    for name in ("a", "u", "b0", "h", "c_platform", "ball_axis"):
        assert np.abs(getattr(back, name) - getattr(built, name)).max() < 1e-12, name
    assert back.home.isApprox(built.home, 1e-12)
    assert u.forward_kinematics(back, theta).isApprox(u.forward_kinematics(built, theta), 1e-10)
    again = align_gauge(built, design)                                      # in the gauge already: unchanged
    assert np.abs(again.a - built.a).max() < 1e-14 and again.home.isApprox(built.home, 1e-13)


@pytest.mark.parametrize("kind", ["position", "axis", "phase"])
def test_the_errors_have_the_requested_size(design, kind):
    """One kind of error at a time, 30 robots (180 legs): the RMS of what was drawn, seen through the gauge.
    Positions: h exactly (no gauge), C_i after the platform fit (12 of its 18 coordinates are left, RMS
    sqrt(2/3) sigma); axes: the angle between u_i and the nominal axis (two tilts: sqrt(2) sigma); phases:
    the crank's angle about u_i (sigma).  A band of 15 % (about 3 standard deviations of the estimate)."""
    sigma = {"position": 0.5e-3, "axis": math.radians(0.3), "phase": math.radians(0.5)}[kind]
    kw = dict(position_sigma=0.0, axis_sigma=0.0, phase_sigma=0.0)
    kw[f"{kind}_sigma"] = sigma
    robots = [design_with_build_errors(design, s, **kw) for s in SEEDS]
    if kind == "position":
        measured = [(_rms([b.h - design.h for b in robots]), sigma),
                    (_rms([b.c_platform - design.c_platform for b in robots]), math.sqrt(2 / 3) * sigma)]
    elif kind == "axis":
        angles = [np.arccos(np.clip(np.einsum("ij,ij->i", b.u, design.u), -1, 1)) for b in robots]
        measured = [(_rms(angles), math.sqrt(2) * sigma)]
        assert np.abs([b.h - design.h for b in robots]).max() == 0.0
    else:
        measured = [(_rms([[_phase(design, b, i) for i in range(6)] for b in robots]), sigma)]
        assert np.abs([b.u - design.u for b in robots]).max() < 1e-15
    for got, want in measured:
        assert 0.85 * want < got < 1.15 * want, (kind, got, want)


def test_no_errors_give_the_nominal_robot(design):
    same = design_with_build_errors(design, 0, position_sigma=0.0, axis_sigma=0.0, phase_sigma=0.0)
    for name in ("a", "u", "b0", "h", "c_platform"):
        assert np.abs(getattr(same, name) - getattr(design, name)).max() < 1e-15
    assert same.home.isApprox(design.home, 1e-14) and same.marker.pose.isApprox(design.marker.pose, 1e-15)


def test_bad_sigmas_are_refused(design):
    with pytest.raises(u.InvalidInput, match="position_sigma"):
        design_with_build_errors(design, 0, position_sigma=-1e-3)
    with pytest.raises(u.InvalidInput, match="axis_sigma"):
        design_with_build_errors(design, 0, axis_sigma=float("nan"))
