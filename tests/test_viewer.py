"""The meshcat viewer (urs6_pin.viz.viewer): what it draws, checked against the
kinematics; the replay page, decoded; the live server's sockets (127.0.0.1
only) and its end; and, when a Chromium is installed, the page rendered by a
real browser (tests/test_viewer.py::test_a_browser_*)."""
import base64
import os
import re
import subprocess
import sys
import time

import numpy as np
import pinocchio as pin
import pytest
import umsgpack

import urs6_pin as u
from urs6_pin.sim.contact import HoleBlock
from urs6_pin.viz.browser import find_chromium
from urs6_pin.viz.viewer import ReplayRecorder, RobotViewer, record_run

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


@pytest.fixture(scope="module")
def view(design):
    v = RobotViewer(design, server=False)
    yield v
    v.close()


def motion(design, t):
    """The test run: 4 cm along x and 0.3 rad about y, sinusoidal, period 2 s."""
    s = np.sin(np.pi * t)
    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.3 * s, 0.0), design.home.translation + np.array([0.04 * s, 0.0, 0.0]))


def page_commands(html: str) -> list[dict]:
    """The meshcat commands a saved page applies on load, decoded."""
    block = re.search(r"var commands = \[\n(.*?)\n\];", html, flags=re.S).group(1)
    return [umsgpack.unpackb(base64.b64decode(s)) for s in re.findall(r'"([A-Za-z0-9+/=]+)"', block)]


def transforms(commands) -> dict:
    """{path: 4x4} of the set_transform commands (the last one per path)."""
    return {c["path"]: np.array(c["matrix"]).reshape(4, 4).T for c in commands if c["type"] == "set_transform"}


# ------------------------------------------------------------------ drawing
def test_the_robot_is_drawn_where_the_kinematics_puts_its_parts(design, view, rng):
    """display_pose: the tool's node at pose * (tool centre), the proximal
    links' end spheres at A_i and B_i (the IKP), the distal ones' at C_i,
    the ArUco face on the marker plate; display_q of the same q draws the same."""
    from urs6_pin.analysis.workspace import TargetWorkspace
    pose = TargetWorkspace(radius=0.05).sample_poses(design, 1, rng)[0]
    q = view.display_pose(pose)
    T = transforms(page_commands(view.static_html()))
    vis = "/meshcat/urs6/visuals/"
    tool_centre = pose.act(np.array([0.0, 0.0, design.shapes.tool_length / 2]))
    assert np.abs(T[vis + "tool"][:3, 3] - tool_centre).max() < 1e-12
    assert np.abs(T[vis + "tool"][:3, :3] - pose.rotation).max() < 1e-12
    B = u.proximal_points(design, u.inverse_kinematics(design, pose))
    C = design.c_platform @ pose.rotation.T + pose.translation
    for i in range(6):
        n = f"leg{i + 1}"
        assert np.abs(T[vis + f"{n}_proximal_end0"][:3, 3] - design.a[i]).max() < 1e-12
        assert np.abs(T[vis + f"{n}_proximal_end1"][:3, 3] - B[i]).max() < 1e-12
        assert np.abs(T[vis + f"{n}_distal_end0"][:3, 3] - B[i]).max() < 1e-12
        assert np.abs(T[vis + f"{n}_distal_end1"][:3, 3] - C[i]).max() < 1e-12
    marker = pose * design.marker.pose
    face = T[vis + "marker_plate"] @ T[vis + "marker_plate/aruco"]
    assert np.abs(face[:3, :3] - marker.rotation).max() < 1e-12
    assert np.abs(face[:3, 3] - marker.translation).max() < 1e-3          # 0.1 mm off the face
    view.display_q(view.clm.q_from_pose(design.home))
    assert np.abs(transforms(page_commands(view.static_html()))[vis + "tool"] - T[vis + "tool"]).max() > 1e-3
    view.display_q(q)
    again = transforms(page_commands(view.static_html()))
    assert max(np.abs(again[k] - T[k]).max() for k in T) < 1e-15


def test_scene_objects_are_placed_in_the_base_frame(design, view):
    """Block at its pose, frames, a path, an arrow |f| * scale long along f, a camera."""
    block = HoleBlock(pin.SE3(pin.rpy.rpyToMatrix(np.pi, 0, 0), design.home.translation + [0, 0, 0.08]))
    view.show_block(block)
    view.show_frame("target", design.home, 0.05)
    pts = design.home.translation + np.column_stack([0.03 * np.cos(np.linspace(0, 6, 40)),
                                                     0.03 * np.sin(np.linspace(0, 6, 40)), np.zeros(40)])
    view.show_path("path", pts, color=(0.1, 0.4, 0.8))
    f = np.array([3.0, 0.0, 4.0])
    view.show_arrow("force", design.home.translation, f, scale=0.01)
    cam = pin.SE3(np.column_stack([[0, -1, 0], [0, 0, -1], [1, 0, 0]]), np.array([-0.6, 0, 0.55]))
    view.show_camera("camera", cam, fov=(60, 45), depth=0.1)
    cmds = page_commands(view.static_html())
    T = transforms(cmds)
    s = "/meshcat/scene/"
    assert np.abs(T[s + "block"] - block.pose.homogeneous).max() < 1e-15
    assert np.abs(T[s + "frames/target"] - design.home.homogeneous).max() < 1e-15
    assert np.abs(T[s + "cameras/camera"] - cam.homogeneous).max() < 1e-15
    pieces = [c for c in cmds if c["type"] == "set_object" and c["path"].startswith(s + "block/piece")]
    assert len(pieces) == len(block.pieces())
    # the arrow: its tip (the head's apex, meshcat cylinders along y) is origin + f * scale
    tip = T[s + "arrows/force"] @ T[s + "arrows/force/head"] @ np.array([0, 0.0075, 0, 1])
    assert np.abs(tip[:3] - (design.home.translation + 0.01 * f)).max() < 1e-12
    line = next(c for c in cmds if c["path"] == s + "paths/path")
    assert line["object"]["object"]["type"] == "Line"
    with pytest.raises(u.InvalidInput):
        view.show_path("bad", pts[:1])
    with pytest.raises(u.InvalidInput):
        view.show_arrow("bad/name", design.home.translation, f)
    with pytest.raises(u.InvalidInput):
        view.show_camera("c", cam, fov=(200, 45))
    with pytest.raises(u.InvalidInput):
        view.display_q(np.zeros(3))
    with pytest.raises(u.InvalidInput):
        view.show_frame("f", design.home, scale=-1)
    for name in ("block", "target", "path", "force", "camera"):
        view.delete(name)
    assert not [c for c in page_commands(view.static_html()) if c["path"].startswith(s)]


# ------------------------------------------------------------------ the replay
def test_a_replay_holds_the_run_key_frame_by_key_frame(design, view, tmp_path):
    """Key frames at fps: every moving visual node has one clip, one key per
    frame, whose values are the poses of the run (the tool's centre from the
    platform pose, by hand); arrows and frames too; the page is one file that
    loads nothing (no src/href) and carries meshcat's JavaScript."""
    rec = ReplayRecorder(view, fps=10)
    ts = np.arange(11) / 10
    view.show_frame("target", design.home)
    for t in ts:
        M = motion(design, t)
        rec.frame(t, pose=M, arrows={"f": (M.translation, [0, 0, 1 + t])}, frames={"target": M})
    assert rec.duration == pytest.approx(1.0)
    path = rec.save_html(tmp_path / "replay.html")
    html = path.read_text()
    assert not re.search(r"<(script|link|img)[^>]+(src|href)=", html)
    assert "MeshCat.Viewer" in html and len(html) > 5e5
    anim = next(c for c in page_commands(html) if c["type"] == "set_animation")
    clips = {a["path"]: {tr["name"]: tr for tr in a["clip"]["tracks"]} for a in anim["animations"]}
    moving = [o.name for o in view.visual_model.geometryObjects if o.parentJoint != 0]
    assert {f"/meshcat/urs6/visuals/{n}" for n in moving} <= set(clips)
    assert "/meshcat/urs6/visuals/base_plate" not in clips                     # the base does not move
    tool = clips["/meshcat/urs6/visuals/tool"][".position"]["keys"]
    assert [k["time"] for k in tool] == list(range(11))                        # key numbers at fps
    for k, t in zip(tool, ts):
        assert np.abs(np.array(k["value"]) - motion(design, t).act(np.array([0, 0, design.shapes.tool_length / 2]))).max() < 1e-12
    assert clips["/meshcat/scene/frames/target"][".position"]["keys"][5]["value"] == pytest.approx(
        motion(design, 0.5).translation.tolist(), abs=1e-15)
    assert ".scale" in clips["/meshcat/scene/arrows/f/shaft"]
    assert anim["options"] == {"play": True, "repetitions": 1}
    with pytest.raises(u.InvalidInput):
        rec.frame(-1.0, pose=design.home)
    with pytest.raises(u.InvalidInput):
        rec.frame(0.0, q=view.q, pose=design.home)
    with pytest.raises(u.InvalidInput):
        ReplayRecorder(view).html()
    view.delete("target")
    view.delete("f")


def test_a_run_s_arrays_replay_one_row_per_key_frame(design, view):
    """record_run on a 1 kHz run (1001 rows as 4x4 arrays) at 10 fps keys rows 0, 100, ..., 1000: the tool
    where the run's pose at those times puts it, the frames callback asked for exactly those rows."""
    ts = np.arange(1001) / 1000
    poses = np.array([motion(design, t).homogeneous for t in ts])
    asked = []

    def frames(k):
        asked.append(k)
        return {"target": pin.SE3(poses[k])}

    rec = record_run(view, ts, poses, fps=10, frames=frames)
    assert asked == list(range(0, 1001, 100)) and rec.duration == pytest.approx(1.0)
    clips = {path.lower(): clip for path, clip in rec.animation().clips.items()}
    track = clips["/meshcat/urs6/visuals/tool"].tracks["position"]
    keys = dict(zip(track.frames, track.values, strict=True))
    assert sorted(keys) == list(range(11))
    for k, value in keys.items():
        truth = motion(design, k / 10).act(np.array([0, 0, design.shapes.tool_length / 2]))
        assert np.abs(np.array(value) - truth).max() < 1e-12
    with pytest.raises(u.InvalidInput, match="1001 times for 3 poses"):
        record_run(view, ts, poses[:3])
    view.delete("target")


# ---------------------------------------------------------------- the server
def listening(pid: int) -> set:
    """(ip, port) of the TCP sockets process ``pid`` listens on, from /proc
    (IPv4 and IPv6), cross-checked with psutil when it is installed."""
    inodes = set()
    for fd in os.listdir(f"/proc/{pid}/fd"):
        try:
            link = os.readlink(f"/proc/{pid}/fd/{fd}")
        except OSError:
            continue
        if link.startswith("socket:["):
            inodes.add(link[8:-1])
    out = set()
    for table, size in (("tcp", 4), ("tcp6", 16)):
        with open(f"/proc/{pid}/net/{table}") as f:
            next(f)
            for line in f:
                cols = line.split()
                local, state, inode = cols[1], cols[3], cols[9]
                if state != "0A" or inode not in inodes:                   # 0A: LISTEN
                    continue
                hexip, hexport = local.split(":")
                raw = bytes.fromhex(hexip)
                raw = b"".join(raw[i:i + 4][::-1] for i in range(0, size, 4))   # per 32-bit word, host order
                import ipaddress
                out.add((str(ipaddress.ip_address(raw)), int(hexport, 16)))
    try:
        import psutil
    except ImportError:
        return out
    ps = {(c.laddr.ip, c.laddr.port) for c in psutil.Process(pid).net_connections(kind="tcp")
          if c.status == psutil.CONN_LISTEN}
    assert ps == out
    return out


def children() -> set:
    """pids of this process's children (from /proc)."""
    me, out = str(os.getpid()), set()
    for p in os.listdir("/proc"):
        if p.isdigit():
            try:
                with open(f"/proc/{p}/stat") as f:
                    if f.read().rsplit(")", 1)[1].split()[1] == me:
                        out.add(int(p))
            except OSError:
                continue
    return out


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_the_live_server_listens_on_loopback_only_and_stops_with_close(design):
    """Its zmq and web sockets are on 127.0.0.1 and nowhere else; the page is
    served there; the server's own copy of the scene has every node ours
    has; close() ends the process and leaves no child behind."""
    import urllib.parse
    import urllib.request

    import zmq
    before = children()
    with RobotViewer(design) as v:
        pid = v.server_pid
        socks = listening(pid)
        assert len(socks) == 2 and {ip for ip, _ in socks} == {"127.0.0.1"}, socks
        assert urllib.parse.urlsplit(v.url).hostname == "127.0.0.1"
        assert urllib.parse.urlsplit(v.url).port in {p for _, p in socks}
        with urllib.request.urlopen(v.url, timeout=10) as r:
            assert r.status == 200 and b"meshcat" in r.read().lower()
        v.display_pose(motion(design, 0.3))
        req = zmq.Context.instance().socket(zmq.REQ)
        req.setsockopt(zmq.LINGER, 0)
        req.setsockopt(zmq.RCVTIMEO, 10000)
        req.connect(v.zmq_url)
        req.send(b"get_scene")
        server_page = req.recv().decode()
        req.close()
        theirs = {umsgpack.unpackb(base64.b64decode(b))["path"]
                  for b in re.findall(r"base64,([A-Za-z0-9+/=]+)\"", server_page)}
        ours = {c["path"] for c in page_commands(v.static_html())}
        assert ours <= theirs and "/meshcat/urs6/visuals/tool" in ours
        assert transforms(page_commands(v.static_html()))["/meshcat/urs6/visuals/tool"] is not None
    assert not os.path.exists(f"/proc/{pid}") and v.url is None
    assert children() <= before


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_the_server_ends_when_its_parent_dies():
    """A script that starts a server and is killed (SIGKILL: no atexit) leaves
    no server: the child watches its parent."""
    code = ("from urs6_pin.viz.meshcat_server import start_server; import time; s = start_server(); "
            "print(s.pid, flush=True); time.sleep(60)")
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True, cwd=ROOT)
    try:
        pid = int(proc.stdout.readline())
        assert os.path.exists(f"/proc/{pid}")
    finally:
        proc.kill()
        proc.wait()
        proc.stdout.close()
    deadline = time.monotonic() + 20
    while os.path.exists(f"/proc/{pid}") and time.monotonic() < deadline:
        time.sleep(0.1)
    gone = not os.path.exists(f"/proc/{pid}")
    if not gone:                                   # do not leave it behind, then fail
        os.kill(pid, 9)
    assert gone


# ------------------------------------------------------------------ a real browser
chromium = find_chromium()
needs_browser = pytest.mark.skipif(chromium is None, reason="no Chromium: apt-get install chromium-headless-shell "
                                   "(.ci/run installs it when apt is available)")


def project(points, size):
    """Pixel coordinates (N, 2) of base-frame points in the saved page's
    camera (meshcat's perspective camera: vertical fov 75 deg, looking at the
    target, z up)."""
    import math

    from urs6_pin.viz.viewer import DEFAULT_CAMERA
    eye, target = (np.array(x, dtype=float) for x in DEFAULT_CAMERA)
    f = (target - eye) / np.linalg.norm(target - eye)
    r = np.cross(f, [0, 0, 1.0])
    r /= np.linalg.norm(r)
    up = np.cross(r, f)
    d = np.asarray(points) - eye
    x, y, z = d @ r, d @ up, d @ f
    t = math.tan(math.radians(75) / 2)
    w, h = size
    return np.column_stack([(1 + x / (z * t * w / h)) / 2 * w, (1 - y / (z * t)) / 2 * h])


@needs_browser
def test_a_browser_draws_the_replay_and_plays_it(design, tmp_path):
    """Headless Chromium, no network (every host unresolvable), renders the
    replay: the robot covers the pixels where it stands (the base plate's
    centre and the platform's, projected with the page's camera) and the
    picture at t = 0.5 s differs from t = 0 where the platform moves, not
    where the base stands."""
    from PIL import Image

    from urs6_pin.viz.browser import screenshot
    view = RobotViewer(design, server=False)
    rec = ReplayRecorder(view, fps=30)
    for k in range(31):
        rec.frame(k / 30, pose=motion(design, k / 30))
    html = rec.save_html(tmp_path / "replay.html")
    size = (640, 480)
    shots = [np.asarray(Image.open(screenshot(html, tmp_path / f"t{t}.png", size=size, fragment=f"t={t}"))
                        .convert("RGB")).astype(int) for t in (0.0, 0.5)]
    background = shots[0][-5, 5]                     # a corner: nothing is drawn there
    assert np.abs(background - np.round(255 * np.array([0.96, 0.96, 0.97]))).max() <= 2
    base, top0, top1 = project([[0, 0, -0.03], design.home.translation,
                                      motion(design, 0.5).translation + [0, 0, 0.003]], size).round().astype(int)

    def drawn(img, px, r=4):
        patch = img[px[1] - r:px[1] + r + 1, px[0] - r:px[0] + r + 1]
        return (np.abs(patch - background).max(-1) > 30).mean()

    for img in shots:
        assert drawn(img, base) > 0.9                                   # the base plate is drawn there
        assert (np.abs(img - background).max(-1) > 30).mean() > 0.03    # and the robot is more than a speck
    assert drawn(shots[0], top0) > 0.5 and drawn(shots[1], top1) > 0.5  # the platform, where it is at each time
    diff = np.abs(shots[0] - shots[1]).max(-1) > 30
    assert diff.sum() > 200
    assert not diff[base[1] - 10:base[1] + 11, base[0] - 10:base[0] + 11].any()
    ys, xs = np.nonzero(diff)
    assert ys.mean() < base[1]                                          # what changed is above the base
    view.close()


@needs_browser
def test_a_browser_shows_the_marker_opencv_can_read(design, tmp_path):
    """The page looking at the marker face on, from 0.3 m: OpenCV's ArUco
    detector finds the design's marker id with its first corner at the top
    left (the marker frame's (-L/2, +L/2)): the pattern is drawn the right way
    round, for the vision tasks."""
    import cv2

    from urs6_pin.viz.browser import screenshot
    view = RobotViewer(design, server=False)
    marker = design.home * design.marker.pose
    view.set_camera(marker.act(np.array([0, 0, 0.3])), marker.translation)
    html = view.save_html(tmp_path / "marker.html")
    img = cv2.imread(str(screenshot(html, tmp_path / "marker.png", size=(640, 480))))
    mk = design.marker
    det = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, mk.dictionary)))
    corners, ids, _ = det.detectMarkers(img)
    assert ids is not None and ids.ravel().tolist() == [mk.marker_id]
    c = corners[0].reshape(4, 2)
    assert np.argmin(c.sum(1)) == 0                                      # top left first
    assert abs(c[:, 0].mean() - 320) < 20 and abs(c[:, 1].mean() - 240) < 20   # at the image centre
    view.close()
