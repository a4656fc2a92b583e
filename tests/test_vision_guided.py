"""Vision-guided control (controllers.vision_guided, vision_link, vision_scene):
eqs. 47-50 against a direct computation and the paper's own form, the 10 cm
sphere, the DKP history, the jerk-limited generator against finite
differences, tracking with a moving base through the simulated camera and
the UDP link, holding on lost and stale packets, and the lockstep's
determinism across the in-process and the separate-process camera."""
import math
import os
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from controllers import vision_guided as vg
from controllers.scenarios import vision_scene as vs
from urs6_pin.sim.vision_process import SimulatedVision


def random_se3(rng, scale=0.1):
    return pin.SE3(pin.exp3(rng.normal(0, 0.6, 3)), rng.normal(0, scale, 3))


def udp_sockets() -> int:
    """UDP sockets this process holds (from /proc: inodes of our fds found in /proc/net/udp)."""
    inodes = set()
    for fd in Path("/proc/self/fd").iterdir():
        try:
            link = os.readlink(fd)
        except OSError:
            continue
        if link.startswith("socket:["):
            inodes.add(link[8:-1])
    udp = {line.split()[9] for line in Path("/proc/net/udp").read_text().splitlines()[1:]}
    return len(inodes & udp)


def children() -> set[int]:
    """Pids whose parent is this process."""
    out = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                if int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1]) == os.getpid():
                    out.add(int(entry.name))
            except OSError:
                continue
    return out


# ------------------------------------------------------------------ the algebra (eqs. 47-50)
def test_camera_in_base_and_target_pose_round_trip(design, rng):
    T_P_M = vg.marker_on_platform(design)
    for _ in range(20):
        T_B_C = random_se3(rng, 0.4)                     # the camera, truth
        T_B_P = random_se3(rng)                          # the platform now
        T_C_M = T_B_C.inverse() * T_B_P * T_P_M          # what the camera sees, directly
        assert np.allclose(vg.camera_in_base(T_B_P, T_P_M, T_C_M).homogeneous, T_B_C.homogeneous, atol=1e-12)
        T_B_P_goal = random_se3(rng)                     # a platform pose -> its marker in the camera -> back
        T_C_M_goal = T_B_C.inverse() * T_B_P_goal * T_P_M
        back = vg.target_platform_pose(vg.camera_in_base(T_B_P, T_P_M, T_C_M), T_C_M_goal, T_P_M)
        assert np.allclose(back.homogeneous, T_B_P_goal.homogeneous, atol=1e-12)
        p = vg.target_platform_position(T_B_C, T_C_M_goal.translation, T_P_M, T_B_P_goal.rotation)
        assert np.allclose(p, T_B_P_goal.translation, atol=1e-12)


def test_the_target_marker_point_is_the_papers_eq_50(design, rng):
    """[m_o]_B = p + R_BP [m_m]_P + R_BC ([m_o]_C - [m_m]_C), written as the paper writes it."""
    T_P_M = vg.marker_on_platform(design)
    for _ in range(20):
        T_B_C, T_B_P = random_se3(rng, 0.4), random_se3(rng)
        T_C_M = T_B_C.inverse() * T_B_P * T_P_M
        m_o_C = rng.normal(0, 0.05, 3) + np.array([0, 0, 0.55])
        R_BC = T_B_P.rotation @ T_P_M.rotation @ T_C_M.rotation.T          # eq. 48, rotations only
        m_o_B = T_B_P.translation + T_B_P.rotation @ T_P_M.translation + R_BC @ (m_o_C - T_C_M.translation)
        assert np.allclose(vg.camera_in_base(T_B_P, T_P_M, T_C_M).act(m_o_C), m_o_B, atol=1e-12)


def test_targets_are_clamped_into_the_sphere(rng):
    c = np.array([0.0, 0.0, 0.5])
    for _ in range(200):
        p = c + rng.normal(0, 0.05, 3)
        q, clamped = vg.clamp_to_sphere(p, c, 0.05)
        if np.linalg.norm(p - c) <= 0.05:
            assert not clamped and np.array_equal(q, p)
        else:
            assert clamped and math.isclose(np.linalg.norm(q - c), 0.05, rel_tol=1e-12)
            assert np.allclose(np.cross(q - c, p - c), 0.0, atol=1e-15) and (q - c) @ (p - c) > 0


def test_the_pose_history_interpolates_between_ticks_and_refuses_what_it_never_saw():
    h = vg.PoseHistory(10)
    poses = [pin.SE3(pin.exp3(np.array([0.0, 0.0, 0.01 * k])), np.array([0.001 * k, 0.0, 0.5])) for k in range(15)]
    for k, P in enumerate(poses):
        h.append(k * 1e-3, P)
    assert h.at(3e-3) is None and h.at(15e-3) is None          # forgotten (ring of 10), and not yet recorded
    assert np.allclose(h.at(14e-3).homogeneous, poses[14].homogeneous)
    mid = h.at(10.25e-3)
    assert np.allclose(mid.translation, [0.01025, 0.0, 0.5], atol=1e-15)
    assert math.isclose(pin.log3(mid.rotation)[2], 0.1025, rel_tol=1e-12)


# ------------------------------------------------------------------ the generator
def test_the_generator_keeps_its_limits_by_finite_differences(rng):
    """Targets jumping about (a new one every 33 ticks, sometimes a hold): the finite differences of the
    positions stay within the speed, acceleration and jerk limits (norms) and match the reported state."""
    vmax, amax, jmax, dt = 0.05, 0.25, 2.5, 1e-3
    g = vg.OnlineTrajectory(np.zeros(3), np.eye(3), max_speed=vmax, max_acceleration=amax, max_jerk=jmax, dt=dt)
    P, V, A = [], [], []
    for k in range(3000):
        if k % 33 == 0:
            if rng.random() < 0.2:
                g.hold()
            else:
                g.set_target(rng.normal(0, 0.02, 3))
        g.step()
        P.append(g.position)
        V.append(g.velocity)
        A.append(g.acceleration)
    P, V, A = np.array(P), np.array(V), np.array(A)
    v = np.diff(P, axis=0) / dt
    a = np.diff(v, axis=0) / dt
    j = np.diff(a, axis=0) / dt
    tol = 1.0 + 1e-6
    assert np.linalg.norm(v, axis=1).max() <= vmax * tol and np.linalg.norm(V, axis=1).max() <= vmax * tol
    assert np.linalg.norm(a, axis=1).max() <= amax * tol and np.linalg.norm(A, axis=1).max() <= amax * tol
    assert np.linalg.norm(j, axis=1).max() <= jmax * tol
    # the reported velocity is the derivative of the reported position (midpoints, to the jerk's order)
    assert np.abs(0.5 * (V[1:] + V[:-1]) - v).max() < jmax * dt ** 2
    # the speed limit is reached on a long move (the box turns towards it as the packets repeat the target)
    goal = g.position + np.array([0.05, 0.03, 0.0])
    peak = 0.0
    for k in range(3000):
        if k % 33 == 0:
            g.set_target(goal)
        g.step()
        peak = max(peak, float(np.linalg.norm(g.velocity)))
    assert 0.98 * vmax < peak <= vmax * tol


def test_a_hold_stops_under_the_limits_and_stays():
    g = vg.OnlineTrajectory(np.zeros(3), np.eye(3), max_speed=0.05, max_acceleration=0.25, max_jerk=2.5)
    g.set_target(np.array([0.04, 0.0, 0.0]))
    for _ in range(300):
        g.step()
    assert np.linalg.norm(g.velocity) > 0.04                      # moving at speed
    g.hold()
    for _ in range(600):
        g.step()
    stop = g.position.copy()
    assert stop[0] < 0.04 and np.linalg.norm(g.velocity) < 1e-12   # stopped short of the old target
    for _ in range(200):
        g.step()
    assert np.abs(g.position - stop).max() < 1e-15


# ------------------------------------------------------------------ the scene
def test_the_target_is_the_image_centre_at_055_m_and_the_marker_faces_the_camera(design):
    from urs6_pin.vision import facing_angle
    sc = vs.default_scene(design)
    t = sc.marker_target.translation
    assert np.allclose(t, [0.0, 0.0, 0.55], atol=1e-15)
    assert np.allclose(sc.camera.project(t[None])[0], sc.camera.K[:2, 2], atol=1e-9)
    T = sc.marker_in_camera(sc.reference_base, sc.taught_pose)
    assert np.allclose(T.homogeneous, sc.marker_target.homogeneous, atol=1e-12)
    assert math.isclose(math.degrees(facing_angle(T)), 15.0, abs_tol=1e-9)
    # the taught pose puts the peg on the hole's axis, gap short of its face
    tip = (sc.reference_base * sc.taught_pose).act(np.array([0, 0, design.shapes.tool_length]))
    k = sc.block.pose.actInv(tip)
    assert np.allclose(k, [0.0, 0.0, 0.003], atol=1e-12)


# ------------------------------------------------------------------ tracking in the simulator
@pytest.fixture(scope="module")
def moving_run(design):
    """The moving base (3 segments up to 3 cm and 4 deg), rendered images, in-process vision over UDP."""
    motion = vs.moving_base_motion(start=0.2)
    return motion, vs.run_tracking(design, motion, motion.end_time + 1.2, seed=3)


def test_with_a_moving_base_the_marker_reaches_its_target_and_stays_within_2_mm(moving_run, design):
    motion, r = moving_run
    assert r.fault is None and r.counters["accepted"] > 0 and r.counters["stale"] == 0
    assert r.max_error(0.0, motion.end_time) > 0.01                 # the base really moved the target away
    settle = r.settling_time(0.002, motion.end_time)
    assert settle < 0.6                                               # within 2 mm 0.6 s after it stops
    assert r.max_error(motion.end_time + 0.5) < 0.002 and r.error_norm[-1] < 0.001
    # the controller's target is the truth to the encoders' and camera's precision
    assert np.linalg.norm(r.target[-1] - r.true_target[-1]) < 0.001
    assert not r.clamped.any() and not r.qp_saturated.any() and not r.drive_saturated.any() and not r.at_stop.any()
    # the command keeps the generator's limits (finite differences of what the controller tracked)
    v = np.diff(r.command, axis=0) / 1e-3
    j = np.diff(v, n=2, axis=0) / 1e-6
    assert np.linalg.norm(v, axis=1).max() <= 0.05 * (1 + 1e-6)
    assert np.linalg.norm(j, axis=1).max() <= 2.5 * (1 + 1e-6)
    assert np.linalg.norm(r.command - design.home.translation, axis=1).max() <= vg.SPHERE_RADIUS + 1e-3


def test_pushed_too_far_the_sphere_stops_the_robot_short(design):
    motion = vs.pushed_too_far_motion(start=0.1, push=0.07)
    r = vs.run_tracking(design, motion, motion.end_time + 1.0, render=False)
    home = design.home.translation
    raw = np.linalg.norm(r.raw_target[-1] - home)
    assert raw > 0.07 and r.clamped[-1]
    reached = np.linalg.norm(r.position[-1] - home)
    assert abs(reached - vg.SPHERE_RADIUS) < 0.001                   # on the sphere, not at the target
    short = np.linalg.norm(r.raw_target[-1] - r.position[-1])
    assert abs(r.error_norm[-1] - short) < 0.002                     # the marker is off by what the sphere cut


@pytest.mark.parametrize("kind", ["lost", "stale"])
def test_lost_or_stale_packets_hold_smoothly_and_tracking_resumes(design, kind):
    """Marker hidden (packets say lost) or camera silent (packets go stale) from 0.25 s to 0.9 s while the
    robot moves towards a target 14 mm away at 0.02 m/s: the command stops within the limits, short of the
    target, stays; tracking resumes when the packets come back and the marker reaches its target."""
    gap = [(0.25, 0.9)]
    r = vs.run_tracking(design, None, 1.9, max_speed=0.02, render=False,
                        hidden=gap if kind == "lost" else (), outages=gap if kind == "stale" else ())
    t = r.t
    # the last image before the gap is captured at 0.231 s and arrives 66 ms later; lost: the first lost
    # packet arrives at 0.264 + 0.066 s; stale: 0.2 s after the last capture
    hold_from = 0.330 if kind == "lost" else 0.431
    k0 = int(np.searchsorted(t, hold_from))
    assert r.tracking[k0 - 2] and not r.tracking[k0 + 1:k0 + 400].any()
    speed = np.linalg.norm(r.command_velocity, axis=1)
    assert speed[k0] > 0.015                                        # it was moving when it had to stop
    stopped = k0 + int(np.argmax(speed[k0:] < 1e-12))
    assert stopped - k0 < 300                                        # 0.02 m/s stops within 0.3 s at 0.25 m/s^2
    assert np.abs(r.command[stopped:k0 + 400] - r.command[stopped]).max() < 1e-15
    assert np.linalg.norm(r.error[k0 + 400]) > 0.003                  # held short of the target
    jerk = np.diff(r.command, n=3, axis=0) / 1e-9
    assert np.linalg.norm(jerk, axis=1).max() <= 2.5 * (1 + 1e-6)
    assert r.tracking[-1] and r.error_norm[-1] < 0.001               # back on track


def test_the_camera_in_its_own_process_gives_the_same_run_and_leaves_nothing_behind(design):
    before_children, before_udp = children(), udp_sockets()
    motion = vs.moving_base_motion(start=0.1)
    a = vs.run_tracking(design, motion, 0.6, seed=5, mode="process")
    assert children() == before_children and udp_sockets() == before_udp
    b = vs.run_tracking(design, motion, 0.6, seed=5, mode="inprocess")
    c = vs.run_tracking(design, motion, 0.6, seed=5, mode="inprocess", link="direct")
    assert a.counters["accepted"] == 17 and a.worker_stats["found"] == a.worker_stats["frames"]
    for x in (b, c):
        assert np.array_equal(a.position, x.position) and np.array_equal(a.target, x.target, equal_nan=True)
    assert udp_sockets() == before_udp


def test_a_vision_process_is_stopped_even_when_the_run_fails(design):
    before = children()
    with pytest.raises(RuntimeError, match="boom"):
        with SimulatedVision(vs.default_scene(design).camera_config(render=False), mode="process") as v:
            assert v.pid in children()
            raise RuntimeError("boom")
    assert children() == before


def test_the_marker_plate_clears_the_hole_block_around_the_insertion(design):
    """The plate (design.marker, behind the marker face) against the block (a box of its outer size) for the
    peg anywhere within 6 mm of the hole's axis, from 10 mm short of the face to 15 mm inside, the base
    turned by up to 5 deg about the arm's axis (coal distances)."""
    import coal
    sc = vs.default_scene(design)
    mk, b = design.marker, sc.block
    plate = coal.Box(mk.plate_size, mk.plate_size, mk.plate_thickness)
    block = coal.Box(*b.size)
    T_K_box = pin.SE3(np.eye(3), np.array([0.0, 0.0, -0.5 * b.size[2]]))
    T_M_plate = pin.SE3(np.eye(3), np.array([0.0, 0.0, -0.5 * mk.plate_thickness]))
    W_block = b.pose * T_K_box
    req, res = coal.DistanceRequest(), coal.DistanceResult()
    smallest = np.inf
    for angle in np.radians([-5.0, 0.0, 5.0]):
        base = vs.OperatorMotion([(0.0, (0.0, 0.0, 0.0), angle)]).pose(0.0)
        for dx in (-0.006, 0.0, 0.006):
            for dy in (-0.006, 0.0, 0.006):
                for dz in (-0.010, 0.003, 0.018):           # along the tool axis from the taught pose
                    # the platform whose peg tip is at the hole axis + (dx, dy), dz past the taught pose
                    tip_W = b.pose.act(np.array([dx, dy, 0.003 - dz]))
                    R_W = base.rotation @ design.home.rotation
                    P_W = pin.SE3(R_W, tip_W - R_W @ np.array([0.0, 0.0, design.shapes.tool_length]))
                    W_plate = P_W * vg.marker_on_platform(design) * T_M_plate
                    res.clear()
                    d = coal.distance(plate, coal.Transform3s(W_plate.rotation, W_plate.translation), block,
                                      coal.Transform3s(W_block.rotation, W_block.translation), req, res)
                    smallest = min(smallest, d)
    assert smallest > 0.02                                              # 31 mm measured


def test_the_vision_process_ends_when_its_parent_is_killed(tmp_path):
    """A parent killed outright (no clean-up) does not leave its vision process running."""
    import signal
    import subprocess
    import sys
    import time
    script = tmp_path / "parent.py"
    script.write_text(
        "import os, signal, sys\n"
        "import urs6_pin as u\n"
        "from controllers.scenarios import vision_scene as vs\n"
        "from urs6_pin.sim.vision_process import SimulatedVision\n"
        "v = SimulatedVision(vs.default_scene(u.Design.default()).camera_config(render=False), mode='process')\n"
        "print(v.pid, flush=True)\n"
        "os.kill(os.getpid(), signal.SIGKILL)\n")
    root = Path(__file__).resolve().parents[1]
    r = subprocess.run([sys.executable, str(script)], cwd=root, capture_output=True, text=True, timeout=120,
                       env={**os.environ, "PYTHONPATH": str(root)})
    assert r.returncode == -signal.SIGKILL
    pid = int(r.stdout.split()[0])

    def running():
        try:
            return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] not in ("Z", "X")
        except OSError:
            return False
    deadline = time.monotonic() + 10.0
    while running() and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not running()
