"""Reference trajectories (controllers/trajectory.py) against finite differences of their own samples,
their geometry (circle radius and speed, spiral radius law and path length) and their limits.

Finite differences, step H = 1e-5 s, central:
    twist      ~ [(p(t+H) - p(t-H)) / 2H,  log3(R(t+H) R(t-H)^T) / 2H]   (angular part in base axes)
    twist_dot  ~ (twist(t+H) - twist(t-H)) / 2H
Truncation error of a central difference is H^2/6 times the next derivative: for these paths the jerk
is below ~50 (m/s^3, rad/s^3) and the snap below ~2000, so <= 4e-10 for the twist and <= 3.4e-8 for
twist_dot; rounding adds ~eps * 0.5 m / H ~ 1e-11.  Observed maxima (h = 1e-5): 7e-10 and 2.6e-8.
Tolerances: TOL_TWIST = 1e-8, TOL_TWIST_DOT = 1e-6.  A wrong term (a missing centripetal term, a
factor in the timing, omega in the wrong axes) is off by 1e-3 or more.

The jerk of a minimum-jerk move jumps at its two ends (60 L / T^3 with the hold either side), so the
twist_dot difference over a window that straddles such an end is off by up to H/4 times the jump:
there the tolerance is H * jump (still 1e-4 of the jump, so it tests the join), and continuity at
the joins is checked separately.
"""
import math

import numpy as np
import pinocchio as pin
import pytest
from scipy.integrate import quad

import controllers.trajectory as tr
from urs6_pin.exceptions import InvalidInput

H = 1e-5
TOL_TWIST = 1e-8
TOL_TWIST_DOT = 1e-6

HOME = pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.5]))
GOAL = pin.SE3(pin.exp3(np.array([0.2, -0.3, 0.4])), np.array([0.03, -0.02, 0.52]))
TILTED = pin.SE3(pin.exp3(np.array([0.1, 0.2, 0.3])), np.array([0.01, 0.0, 0.5]))


def twist_fd(traj, t, h=H):
    """Central differences at t: (twist from the poses, twist_dot from the twists), and the sampled twist and
    twist_dot at t."""
    pm, twm, _ = traj.sample(t - h)
    _, tw, twd = traj.sample(t)
    pp, twp, _ = traj.sample(t + h)
    fd = np.concatenate([(pp.translation - pm.translation) / (2 * h), pin.log3(pp.rotation @ pm.rotation.T) / (2 * h)])
    return fd, (twp - twm) / (2 * h), tw, twd


def jerk_jumps(traj):
    """(time, size) of every jump of the jerk: the two ends of each minimum-jerk move in it."""
    if isinstance(traj, tr.MinimumJerk):
        T = traj.duration
        jump = 60.0 * max(traj.distance, traj.angle) / T ** 3 if T > 0 else 0.0
        return [(0.0, jump), (T, jump)]
    if isinstance(traj, tr.Sequence):
        return [(t0 + t, j) for t0, seg in zip(traj.start_times, traj.segments, strict=True) for t, j in jerk_jumps(seg)]
    return []


def boundaries(traj):
    """Times where the motion changes law: ends, joins, speed-ramp ends."""
    if isinstance(traj, tr.Sequence):
        return sorted({t0 + t for t0, seg in zip(traj.start_times, traj.segments, strict=True) for t in boundaries(seg)})
    ts = [0.0]
    if math.isfinite(traj.duration):
        ts.append(traj.duration)
    ramp = getattr(traj, "ramp_time", None)
    if ramp is not None:
        ts.append(ramp)
        if math.isfinite(traj.duration):
            ts.append(traj.duration - ramp)
    return ts


def check_against_fd(traj, n=600, horizon=None):
    """Assert twist and twist_dot against FD on a grid over [-0.05, duration + 0.05] and around every
    boundary; return the worst errors (twist, twist_dot) for the record."""
    D = traj.duration if math.isfinite(traj.duration) else horizon
    times = list(np.linspace(-0.05, D + 0.05, n))
    for tb in boundaries(traj):
        times += [tb + d for d in (-2 * H, -H / 2, 0.0, H / 2, 2 * H, 1e-3, -1e-3)]
    jumps = jerk_jumps(traj)
    worst = [0.0, 0.0]
    for t in times:
        if t > D + 1.0:
            continue
        fd, fdd, tw, twd = twist_fd(traj, t)
        e1, e2 = np.abs(fd - tw).max(), np.abs(fdd - twd).max()
        assert e1 <= TOL_TWIST, (t, fd, tw)
        near = [j for tj, j in jumps if abs(t - tj) < H]
        tol = max([TOL_TWIST_DOT] + [H * j for j in near])
        assert e2 <= tol, (t, fdd, twd, tol)
        worst = [max(worst[0], e1), max(worst[1], e2 if not near else 0.0)]
    return worst


def assert_pose_equal(a, b, tol=1e-12):
    assert np.abs(a.translation - b.translation).max() <= tol
    assert np.abs(a.rotation - b.rotation).max() <= tol


def assert_at_rest(sample, pose, tol=1e-12):
    p, tw, twd = sample
    assert_pose_equal(p, pose, tol)
    assert not tw.any() and not twd.any()


# --------------------------------------------------------------------------- finite differences, every type

TRAJECTORIES = {
    "minimum_jerk": lambda: tr.MinimumJerk(HOME, GOAL),
    "minimum_jerk_near_pi": lambda: tr.MinimumJerk(TILTED, pin.SE3(TILTED.rotation @ pin.exp3(np.array([0, 3.1, 0])),
                                                                   TILTED.translation), max_angular_speed=4.0,
                                                   max_angular_acceleration=20.0),
    "minimum_jerk_given_duration": lambda: tr.MinimumJerk(GOAL, HOME, duration=2.0),
    "circle_turns": lambda: tr.Circle(TILTED, 0.025, 0.1, turns=1.5, start_angle=0.7),
    "circle_clockwise_unbounded": lambda: tr.Circle(HOME, 0.02, 0.05, clockwise=True, start_angle=-2.0),
    "spiral": lambda: tr.Spiral(HOME, 0.002, 0.01, 0.006),
    "spiral_fast_clockwise": lambda: tr.Spiral(TILTED, 0.004, 0.05, 0.015, clockwise=True, start_angle=1.0),
    "dwell": lambda: tr.Dwell(GOAL, 0.3),
    "pick_and_place": lambda: tr.PickAndPlace(HOME, [GOAL, pin.SE3(np.eye(3), np.array([-0.02, 0.03, 0.49]))],
                                              dwell_time=0.3),
    "lead_in_circle": lambda: tr.lead_in(GOAL, tr.Circle(HOME, 0.025, 0.1, turns=1.0)),
    "lead_in_spiral_then_back": lambda: tr.lead_in(
        HOME, tr.Sequence([sp := tr.Spiral(GOAL, 0.003, 0.02, 0.01), tr.MinimumJerk(sp.end, GOAL)])),
}


@pytest.mark.parametrize("name", sorted(TRAJECTORIES))
def test_twist_and_twist_dot_match_finite_differences(name):
    traj = TRAJECTORIES[name]()
    check_against_fd(traj, horizon=3.0)


@pytest.mark.parametrize("name", sorted(TRAJECTORIES))
def test_starts_and_ends_at_rest_and_holds(name):
    traj = TRAJECTORIES[name]()
    for t in (-10.0, -1e-9, 0.0):
        assert_at_rest(traj.sample(t), traj.start)
    # just inside: continuous with the hold (pose, twist and twist_dot all tend to the rest values)
    p, tw, twd = traj.sample(1e-6)
    assert_pose_equal(p, traj.start, 1e-9)
    assert np.abs(tw).max() < 1e-6 and np.abs(twd).max() < 1e-3
    if math.isfinite(traj.duration):
        D = traj.duration
        for t in (D, D + 1e-9, D + 10.0, math.inf):
            assert_at_rest(traj.sample(t), traj.end)
        p, tw, twd = traj.sample(D - 1e-6)
        assert_pose_equal(p, traj.end, 1e-9)
        assert np.abs(tw).max() < 1e-6 and np.abs(twd).max() < 1e-3
    else:
        assert traj.end is None
        with pytest.raises(InvalidInput, match="unbounded"):
            traj.sample(math.inf)
    with pytest.raises(InvalidInput, match="sample time"):
        traj.sample(math.nan)


def test_samples_are_new_objects():
    traj = tr.MinimumJerk(HOME, GOAL)
    for t in (-1.0, 0.3, 5.0):
        p, tw, twd = traj.sample(t)
        p.translation[:] = 9.0
        tw[:] = 9.0
        twd[:] = 9.0
    assert_pose_equal(traj.start, HOME)
    assert_pose_equal(traj.end, GOAL)
    assert_at_rest(traj.sample(5.0), GOAL)
    assert traj.sample(0.3)[0].translation[0] != 9.0


# the same kinds of trajectory built from three poses given by the test (so that it can change them afterwards)
FROM_POSES = {
    "minimum_jerk": lambda a, b, c: tr.MinimumJerk(a, b),
    "minimum_jerk_4x4": lambda a, b, c: tr.MinimumJerk(a.homogeneous, b.homogeneous),
    "circle": lambda a, b, c: tr.Circle(c, 0.025, 0.1, turns=1.5, start_angle=0.7),
    "spiral": lambda a, b, c: tr.Spiral(a, 0.002, 0.01, 0.006),
    "dwell": lambda a, b, c: tr.Dwell(b, 0.3),
    "sequence": lambda a, b, c: tr.Sequence([tr.MinimumJerk(a, b), tr.Dwell(b, 0.2)]),
    "pick_and_place": lambda a, b, c: tr.PickAndPlace(a, [b, c], dwell_time=0.3),
    "lead_in_circle": lambda a, b, c: tr.lead_in(b, tr.Circle(a, 0.025, 0.1, turns=1.0)),
}
POSE_ATTRIBUTES = ("start", "end", "goal", "centre")


def samples_of(traj):
    """Every sample on a grid through the trajectory and its two holds, as plain lists."""
    D = traj.duration
    out = []
    for t in np.linspace(-0.1, D + 0.1, 41):
        p, tw, twd = traj.sample(float(t))
        out.append((p.homogeneous.tolist(), tw.tolist(), twd.tolist()))
    return out


@pytest.mark.parametrize("name", sorted(FROM_POSES))
def test_a_trajectory_keeps_its_own_poses_and_hands_out_copies(name):
    """Changing (in place) the poses a trajectory was built from, the samples
    it returned and the poses its attributes hand out (start, end, goal,
    centre, stations) does not change its samples, and those attributes
    cannot be reassigned: each is compared with those of a twin built from
    untouched copies of the same poses."""
    poses = [HOME.copy(), GOAL.copy(), TILTED.copy()]
    traj = FROM_POSES[name](*poses)
    twin = FROM_POSES[name](HOME.copy(), GOAL.copy(), TILTED.copy())
    expected = samples_of(twin)
    for M in poses:                                         # what was passed in
        M.translation[:] += 1.0
        M.rotation[:] = np.diag([1.0, -1.0, -1.0])
    for t in (-1.0, 0.5 * traj.duration, traj.duration + 1.0):   # what sample() returned
        p, tw, twd = traj.sample(t)
        p.setRandom()
        tw[:] = 7.0
        twd[:] = 7.0
    handed_out = [getattr(traj, a) for a in POSE_ATTRIBUTES if getattr(traj, a, None) is not None]
    handed_out += list(getattr(traj, "stations", ()))
    assert handed_out
    for M in handed_out:
        M.setRandom()
    assert samples_of(traj) == expected
    for a in POSE_ATTRIBUTES:                               # nor can they be reassigned
        if hasattr(traj, a):
            with pytest.raises(AttributeError, match="set once"):
                setattr(traj, a, HOME)
    assert samples_of(traj) == expected
    for a in POSE_ATTRIBUTES:
        if getattr(twin, a, None) is not None:
            assert_pose_equal(getattr(traj, a), getattr(twin, a), 0.0)


def test_minimum_jerk_scaling_against_finite_differences_and_at_its_ends():
    """minimum_jerk(tau) (the one definition, used by the trajectories and
    the vision scene): s(0) = 0, s(1) = 1, s(1/2) = 1/2; its two derivatives
    against central differences of s; the peaks the module docstring states;
    the holds outside [0, 1]; NaN refused."""
    h = 1e-6
    for tau in np.linspace(0.01, 0.99, 50):
        s, ds, dds = tr.minimum_jerk(tau)
        sp, dsp, _ = tr.minimum_jerk(tau + h)
        sm, dsm, _ = tr.minimum_jerk(tau - h)
        assert abs((sp - sm) / (2 * h) - ds) < 1e-8 and abs((dsp - dsm) / (2 * h) - dds) < 1e-6
    assert tr.minimum_jerk(0.0) == (0.0, 0.0, 0.0) and tr.minimum_jerk(1.0) == (1.0, 0.0, 0.0)
    assert tr.minimum_jerk(0.5)[0] == 0.5 and tr.minimum_jerk(0.5)[1] == tr.QUINTIC_PEAK_RATE
    assert abs(tr.minimum_jerk(0.5 - math.sqrt(3) / 6)[2] - tr.QUINTIC_PEAK_ACCEL) < 1e-12
    assert tr.minimum_jerk(-0.5) == (0.0, 0.0, 0.0) and tr.minimum_jerk(7.0) == (1.0, 0.0, 0.0)
    with pytest.raises(InvalidInput, match="tau"):
        tr.minimum_jerk(math.nan)


# --------------------------------------------------------------------------- minimum jerk

def test_minimum_jerk_geometry():
    traj = tr.MinimumJerk(HOME, GOAL)
    T = traj.duration
    d = GOAL.translation - HOME.translation
    phi = pin.log3(HOME.rotation.T @ GOAL.rotation)
    p, tw, _ = traj.sample(T / 2)                      # s(1/2) = 1/2, sdot = 1.875 / T
    assert np.allclose(p.translation, HOME.translation + d / 2, atol=1e-15)
    assert np.allclose(p.rotation, HOME.rotation @ pin.exp3(phi / 2), atol=1e-15)
    assert np.allclose(tw, 1.875 / T * np.concatenate([d, HOME.rotation @ phi]), atol=1e-15)
    for t in np.linspace(0.01, T - 0.01, 25):          # on the straight line, rotation about a fixed axis
        p, tw, _ = traj.sample(t)
        off = p.translation - HOME.translation
        assert np.linalg.norm(np.cross(off, d)) < 1e-15
        assert np.linalg.norm(np.cross(tw[3:], HOME.rotation @ phi)) < 1e-13
    p, _, _ = traj.sample(T * (1 - 1e-12))
    assert_pose_equal(p, GOAL, 1e-12)


def test_minimum_jerk_default_duration_meets_the_binding_limit():
    traj = tr.MinimumJerk(HOME, GOAL)   # 0.54 rad at <= 1 rad/s binds (0.036 m at 0.1 m/s would take 0.68 s)
    T = traj.duration
    assert T == pytest.approx(1.875 * traj.angle / tr.MAX_ANGULAR_SPEED, rel=1e-15)
    samples = [traj.sample(t) for t in np.linspace(0, T, 2001)]
    w = max(np.linalg.norm(s[1][3:]) for s in samples)
    v = max(np.linalg.norm(s[1][:3]) for s in samples)
    a = max(np.linalg.norm(s[2][:3]) for s in samples)
    al = max(np.linalg.norm(s[2][3:]) for s in samples)
    assert w == pytest.approx(tr.MAX_ANGULAR_SPEED, rel=1e-12)
    assert v < tr.MAX_SPEED and a < tr.MAX_ACCELERATION and al < tr.MAX_ANGULAR_ACCELERATION
    # a pure translation binds on the speed, a short one on the acceleration
    long = tr.MinimumJerk(HOME, pin.SE3(HOME.rotation, HOME.translation + [0.05, 0, 0]))
    assert long.duration == pytest.approx(1.875 * 0.05 / tr.MAX_SPEED, rel=1e-12)
    short = tr.MinimumJerk(HOME, pin.SE3(HOME.rotation, HOME.translation + [0.001, 0, 0]))
    assert short.duration == pytest.approx(math.sqrt(10 / math.sqrt(3) * 0.001 / tr.MAX_ACCELERATION), rel=1e-12)
    peak_a = max(np.linalg.norm(short.sample(t)[2][:3]) for t in np.linspace(0, short.duration, 4001))
    assert peak_a == pytest.approx(tr.MAX_ACCELERATION, rel=1e-6)
    same = tr.MinimumJerk(GOAL, GOAL)
    assert same.duration == 0.0
    assert_at_rest(same.sample(0.0), GOAL)


@pytest.mark.parametrize("kwargs, match", [
    (dict(duration=0.3), r"peak linear speed 0\.2576\d* m/s exceeds the limit 0\.1 m/s"),     # L = 0.0412 m
    (dict(duration=0.9), r"peak angular speed 1\.12\d* rad/s exceeds the limit 1 rad/s"),      # |phi| = 0.539 rad
    (dict(duration=1.5, max_speed=0.05), r"peak linear speed 0\.0515\d* m/s exceeds the limit 0\.05 m/s"),
    (dict(duration=2.0, max_acceleration=0.05), r"peak linear acceleration 0\.0595\d* m/s\^2 exceeds the limit 0\.05"),
    (dict(duration=2.0, max_angular_acceleration=0.5), r"peak angular acceleration 0\.777\d* rad/s\^2 exceeds"),
    (dict(duration=0.0), r"duration 0"),
    (dict(duration=-1.0), r"duration must be"),
    (dict(max_speed=0.0), r"max_speed must be a positive"),
])
def test_minimum_jerk_refuses_what_exceeds_the_limits(kwargs, match):
    with pytest.raises(InvalidInput, match=match):
        tr.MinimumJerk(HOME, GOAL, **kwargs)


def test_minimum_jerk_accepts_a_duration_at_the_limit_and_rejects_bad_poses():
    T = tr.MinimumJerk(HOME, GOAL).duration
    tr.MinimumJerk(HOME, GOAL, duration=T)
    tr.MinimumJerk(HOME, GOAL.homogeneous, duration=2 * T)          # 4x4 accepted
    bad = GOAL.homogeneous.copy()
    bad[0, 0] = 1.5
    with pytest.raises(InvalidInput, match="orthonormal"):
        tr.MinimumJerk(HOME, bad)
    with pytest.raises(InvalidInput, match="4x4"):
        tr.MinimumJerk(HOME, np.eye(3))


# --------------------------------------------------------------------------- circle

def test_circle_radius_speed_plane_and_turns():
    r, V, a0 = 0.025, 0.1, 0.7
    c = tr.Circle(TILTED, r, V, turns=1.5, start_angle=a0)
    centre = TILTED.translation
    assert np.allclose(c.start.translation, centre + r * np.array([math.cos(a0), math.sin(a0), 0]), atol=1e-15)
    a1 = a0 + 3 * math.pi
    assert np.allclose(c.end.translation, centre + r * np.array([math.cos(a1), math.sin(a1), 0]), atol=1e-15)
    Tr = c.ramp_time
    assert c.duration == pytest.approx(2 * math.pi * r * 1.5 / V + Tr, rel=1e-15)
    for t in np.linspace(0.0, c.duration, 501):
        p, tw, twd = c.sample(t)
        assert np.linalg.norm(p.translation - centre) == pytest.approx(r, abs=1e-15)
        assert p.translation[2] == centre[2]
        assert np.array_equal(p.rotation, TILTED.rotation)
        assert not tw[2:].any() and not twd[2:].any()
        if Tr <= t <= c.duration - Tr:                  # steady: speed V, centripetal V^2 / r towards the centre
            assert np.linalg.norm(tw[:3]) == pytest.approx(V, rel=1e-13)
            assert np.allclose(twd[:3], -(V * V / r) * (p.translation - centre) / r, atol=1e-13)
        x, y = (p.translation - centre)[:2]
        assert x * tw[1] - y * tw[0] >= 0               # counter-clockwise about +z
    # the speed ramp: peak |pddot| within the limit and, as the shortest such ramp, close to it
    peak = max(np.linalg.norm(c.sample(t)[2][:3]) for t in np.linspace(0, Tr, 2001))
    assert tr.MAX_ACCELERATION * 0.999 < peak <= tr.MAX_ACCELERATION


def test_circle_unbounded_and_clockwise():
    c = tr.Circle(HOME, 0.02, 0.05, clockwise=True, start_angle=-2.0)
    assert c.duration == math.inf and c.end is None and c.turns is None
    assert c.ramp_time == tr.MIN_RAMP_TIME                # a slow circle: the floor of the ramp
    t = 1000.0                                          # far out, still on the circle at speed V
    p, tw, _ = c.sample(t)
    arc = 0.05 * tr.MIN_RAMP_TIME / 2 + 0.05 * (t - tr.MIN_RAMP_TIME)
    a = -2.0 - arc / 0.02
    assert np.allclose(p.translation, HOME.translation + 0.02 * np.array([math.cos(a), math.sin(a), 0]), atol=1e-12)
    x, y = (p.translation - HOME.translation)[:2]
    assert x * tw[1] - y * tw[0] < 0
    assert np.linalg.norm(tw[:3]) == pytest.approx(0.05, rel=1e-13)


@pytest.mark.parametrize("args, kwargs, match", [
    ((0.025, 0.2), {}, r"circle speed 0\.2 m/s exceeds the limit 0\.1 m/s"),
    ((0.025, 0.1), dict(max_speed=0.05), r"circle speed 0\.1 m/s exceeds the limit 0\.05 m/s"),
    ((0.005, 0.1), {}, r"centripetal acceleration speed\^2/radius 2 m/s\^2 exceeds the limit 1 m/s\^2"),
    ((0.025, 0.1), dict(ramp_time=0.1), r"peak acceleration on the speed ramp .* exceeds the limit 1 m/s\^2"),
    ((0.025, 0.1), dict(turns=0.1), r"shorter than the two speed ramps"),
    ((0.0, 0.1), {}, r"radius must be a positive"),
    ((0.025, -0.1), {}, r"speed must be a positive"),
])
def test_circle_refuses(args, kwargs, match):
    with pytest.raises(InvalidInput, match=match):
        tr.Circle(HOME, *args, **kwargs)


def test_lead_in_reaches_the_circle_and_joins():
    c = tr.Circle(HOME, 0.025, 0.1, turns=1.0, start_angle=1.0)
    seq = tr.lead_in(GOAL, c)
    assert isinstance(seq.segments[0], tr.MinimumJerk) and seq.segments[1] is c
    assert_pose_equal(seq.start, GOAL)
    assert_pose_equal(seq.segments[0].end, c.start)
    t1 = seq.start_times[1]
    assert_pose_equal(seq.sample(t1)[0], c.start)
    p, tw, _ = seq.sample(t1 + 0.5)
    ref = c.sample(0.5)
    assert_pose_equal(p, ref[0], 1e-12)
    assert np.allclose(tw, ref[1], atol=1e-12)


# --------------------------------------------------------------------------- spiral

def test_spiral_radius_law_path_speed_and_arc_length():
    pitch, V, rmax, a0 = 0.002, 0.01, 0.006, 0.4
    sp = tr.Spiral(TILTED, pitch, V, rmax, start_angle=a0)
    c = TILTED.translation
    assert_pose_equal(sp.start, TILTED)
    ts = np.linspace(sp.ramp_time / 2, sp.duration, 4001)   # from 0.1 mm out: the polar angle is accurate there
    samples = [sp.sample(t) for t in ts]
    rel = np.array([s[0].translation - c for s in samples])
    assert np.abs(rel[:, 2]).max() == 0.0
    assert all(np.array_equal(s[0].rotation, TILTED.rotation) for s in samples)
    radius = np.hypot(rel[:, 0], rel[:, 1])
    polar = np.unwrap(np.arctan2(rel[:, 1], rel[:, 0]))     # counter-clockwise from a0, less than a turn at first
    assert a0 < polar[0] < a0 + math.pi
    assert np.allclose(radius, pitch * (polar - a0) / (2 * math.pi), atol=1e-14)   # r = pitch phi / 2 pi
    speed = np.array([np.linalg.norm(s[1][:3]) for s in samples])
    steady = (ts >= sp.ramp_time) & (ts <= sp.duration - sp.ramp_time)
    assert steady.sum() > 3000
    assert np.allclose(speed[steady], V, rtol=1e-12)
    b = pitch / (2 * math.pi)
    assert_pose_equal(sp.end, pin.SE3(TILTED.rotation, c + rmax * np.array(
        [math.cos(a0 + rmax / b), math.sin(a0 + rmax / b), 0.0])), 1e-15)
    # the closed-form arc length against quadrature of |dP/dphi| = b sqrt(1 + phi^2), and its inverse
    for phi in (0.0, 1e-6, 0.3, 2.0, 18.8):
        assert sp.arc_length(phi) == pytest.approx(quad(lambda x: b * math.hypot(1.0, x), 0.0, phi,
                                                        epsabs=1e-16, epsrel=1e-13)[0], rel=1e-12, abs=1e-18)
        assert sp.angle_at(sp.arc_length(phi)) == pytest.approx(phi, rel=1e-14, abs=1e-18)
    # the duration is the path to max_radius at V plus one ramp (each ramp loses V T_ramp / 2)
    assert sp.duration == pytest.approx(sp.arc_length(rmax / b) / V + sp.ramp_time, rel=1e-14)


def test_spiral_starts_at_rest_at_the_centre_and_holds_at_max_radius():
    sp = tr.Spiral(HOME, 0.002, 0.01, 0.004)
    assert_at_rest(sp.sample(0.0), HOME)
    p, _, _ = sp.sample(sp.ramp_time / 10)              # leaving along start_angle = 0 (+x)
    d = p.translation - HOME.translation
    assert d[0] > 0 and abs(d[1]) < 1e-3 * d[0]
    assert_at_rest(sp.sample(sp.duration + 5.0), sp.end)
    assert np.linalg.norm(sp.end.translation - HOME.translation) == pytest.approx(0.004, rel=1e-14)


def test_spiral_default_ramp_keeps_the_acceleration_within_the_limit():
    sp = tr.Spiral(HOME, 0.002, 0.05, 0.02)               # fast on a tight spiral: the curvature binds
    assert sp.ramp_time > tr.MIN_RAMP_TIME
    peak = max(np.linalg.norm(sp.sample(t)[2][:3]) for t in np.linspace(0, sp.duration, 20001))
    assert tr.MAX_ACCELERATION * 0.99 < peak <= tr.MAX_ACCELERATION


@pytest.mark.parametrize("args, kwargs, match", [
    ((0.002, 0.2, 0.01), {}, r"spiral speed 0\.2 m/s exceeds the limit 0\.1 m/s"),
    ((0.002, 0.05, 0.02), dict(ramp_time=0.2), r"peak acceleration on the speed ramp .* exceeds the limit"),
    ((0.002, 0.01, 1e-5), {}, r"shorter than its two speed ramps"),
    ((0.0, 0.01, 0.01), {}, r"pitch must be a positive"),
])
def test_spiral_refuses(args, kwargs, match):
    with pytest.raises(InvalidInput, match=match):
        tr.Spiral(HOME, *args, **kwargs)


# --------------------------------------------------------------------------- sequences

def test_sequence_checks_joins():
    a = tr.MinimumJerk(HOME, GOAL)
    off = pin.SE3(GOAL.rotation, GOAL.translation + [2e-9, 0, 0])
    with pytest.raises(InvalidInput, match=r"segment 0 \(MinimumJerk\) ends 2e-09 m and \S+ rad away from the start "
                                           r"of segment 1 \(Dwell\)"):
        tr.Sequence([a, tr.Dwell(off, 1.0)])
    turned = pin.SE3(GOAL.rotation @ pin.exp3(np.array([0, 0, 2e-9])), GOAL.translation)
    with pytest.raises(InvalidInput, match=r"0 m and 2e-09 rad"):
        tr.Sequence([a, tr.Dwell(turned, 1.0)])
    tr.Sequence([a, tr.Dwell(pin.SE3(GOAL.rotation, GOAL.translation + [5e-10, 0, 0]), 1.0)])   # within 1e-9
    with pytest.raises(InvalidInput, match="unbounded; only the last"):
        tr.Sequence([tr.Circle(HOME, 0.02, 0.05), tr.Dwell(HOME, 1.0)])
    with pytest.raises(InvalidInput, match="at least one"):
        tr.Sequence([])
    with pytest.raises(InvalidInput, match="not a Trajectory"):
        tr.Sequence([a, GOAL])


def test_sequence_timing_and_unbounded_tail():
    a, b = tr.MinimumJerk(HOME, GOAL), tr.Dwell(GOAL, 0.5)
    c = tr.MinimumJerk(GOAL, HOME, duration=2.0)
    seq = tr.Sequence([a, b, c, tr.MinimumJerk(HOME, tr.Circle(HOME, 0.02, 0.05).start)])
    assert seq.start_times[:3] == (0.0, a.duration, a.duration + 0.5)
    for k, seg in enumerate(seq.segments):
        for u in (0.1, 0.5, 0.9):
            t = u * seg.duration
            got, want = seq.sample(seq.start_times[k] + t), seg.sample(t)
            assert_pose_equal(got[0], want[0], 1e-12)
            assert np.allclose(got[1], want[1], atol=1e-12) and np.allclose(got[2], want[2], atol=1e-9)
    endless = tr.Sequence([seq, tr.Circle(HOME, 0.02, 0.05)])
    assert endless.duration == math.inf and endless.end is None
    p, tw, _ = endless.sample(seq.duration + 100.0)
    assert np.linalg.norm(tw[:3]) == pytest.approx(0.05, rel=1e-12)
    assert np.linalg.norm(p.translation - HOME.translation) == pytest.approx(0.02, rel=1e-12)


def test_sequence_is_continuous_at_the_joins():
    seq = TRAJECTORIES["pick_and_place"]()
    for tj in seq.start_times[1:]:
        (p0, tw0, twd0), (p1, tw1, twd1) = seq.sample(tj - 1e-9), seq.sample(tj + 1e-9)
        assert_pose_equal(p0, p1, 1e-12)
        assert np.abs(tw0 - tw1).max() < 1e-9 and np.abs(twd0 - twd1).max() < 1e-6


def test_pick_and_place_visits_the_stations_and_dwells():
    place = pin.SE3(pin.exp3(np.array([0, 0, 0.5])), np.array([-0.02, 0.03, 0.49]))
    pnp = tr.PickAndPlace(HOME, [GOAL, place], dwell_time=0.3, approach_offset=(0, 0, -0.015))
    kinds = [type(s).__name__ for s in pnp.segments]
    assert kinds == ["MinimumJerk", "MinimumJerk", "Dwell", "MinimumJerk"] * 2
    assert_pose_equal(pnp.start, HOME)
    for k, station in ((2, GOAL), (6, place)):
        dw = pnp.segments[k]
        assert dw.duration == 0.3
        for u in (0.0, 0.5, 1.0):
            assert_at_rest(pnp.sample(pnp.start_times[k] + u * 0.3), station)
        above = pnp.segments[k - 1].start
        assert np.allclose(above.translation, station.translation + [0, 0, -0.015], atol=1e-15)
        assert np.array_equal(above.rotation, station.rotation)
        assert_pose_equal(pnp.segments[k + 1].end, above)
    assert_pose_equal(pnp.end, pnp.segments[-1].end)
    slow = tr.PickAndPlace(HOME, [GOAL, place], max_speed=0.01, max_angular_speed=0.2)   # its limits reach every move
    peak_v = max(np.linalg.norm(slow.sample(t)[1][:3]) for t in np.linspace(0, slow.duration, 4001))
    peak_w = max(np.linalg.norm(slow.sample(t)[1][3:]) for t in np.linspace(0, slow.duration, 4001))
    assert peak_v <= 0.01 * (1 + 1e-12) and peak_w <= 0.2 * (1 + 1e-12)
    assert peak_v > 0.0099                          # and the linear one binds on some move
    with pytest.raises(InvalidInput, match="approach_offset"):
        tr.PickAndPlace(HOME, [GOAL], approach_offset=(0, 0))
