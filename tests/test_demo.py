"""`urs6 demo`, the main job: the whole scenario on the simulator, run once through the command as a user runs
it headless (``urs6 demo --no-viewer``, in this process); the tests read what the run returned (its
:class:`~controllers.scenarios.demo.DemoResult`, recorded on its way out of ``run_demo``), check its figures
against the truth recomputed from its log and the scene, and read the printed summary once; the files it
writes, and that it leaves no process or socket behind."""
import contextlib
import io
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from controllers.scenarios import demo
from urs6_cli.cli import main

ROOT = Path(__file__).resolve().parents[1]
POWER_UP_COUNTS = np.array([1234, -52011, 7, 409600, -3, 88888])


def children_of(pid: int) -> set[int]:
    """Pids whose parent is ``pid`` (from /proc)."""
    out = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                if int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1]) == pid:
                    out.add(int(entry.name))
            except OSError:
                continue
    return out


def own_sockets() -> set[str]:
    """The sockets this process holds open (``socket:[inode]``, from /proc/self/fd)."""
    out = set()
    for fd in Path("/proc/self/fd").iterdir():
        with contextlib.suppress(OSError):
            target = os.readlink(fd)
            if target.startswith("socket:"):
                out.add(target)
    return out


@pytest.fixture(scope="module")
def demo_run(tmp_path_factory):
    """``urs6 demo --no-viewer --out DIR``: (exit status, stdout, the DemoResult, DIR, the children and
    sockets of this process before the run)."""
    out = tmp_path_factory.mktemp("demo")
    before = children_of(os.getpid()), own_sockets()
    results = []
    run_demo = demo.run_demo

    def recording(*args, **kw):
        # a robot powered up with its encoders anywhere, and the zero homing would find: the controllers read
        # it through HomedRobot (the robot as built's path, controllers.scenarios.as_built); a zero not applied,
        # or counts the simulator does not use, and the run fails
        kw.setdefault("encoder_zero", POWER_UP_COUNTS)
        kw.setdefault("zero", POWER_UP_COUNTS)
        results.append(run_demo(*args, **kw))
        return results[-1]

    stdout = io.StringIO()
    with pytest.MonkeyPatch.context() as mp, contextlib.redirect_stdout(stdout):
        mp.setattr(demo, "run_demo", recording)
        status = main(["demo", "--no-viewer", "--out", str(out)])
    assert len(results) == 1
    return status, stdout.getvalue(), results[0], out, before


def test_the_demo_inserts_the_peg(demo_run, design):
    """Success as the simulator's truth says it: the peg tip, from the last logged platform pose and the base
    where the operator left it (one tick before the end: at rest, within 20 um of the reported tip), is deeper
    than success_depth in the hole and within its radius."""
    status, _, r, _, _ = demo_run
    assert status == 0 and r.success and r.message == "" and r.fault is None
    s, scene = r.settings, r.scene
    assert list(r.phases) == list(demo.PHASES)
    starts = [r.phases[p][0] for p in demo.PHASES]
    ends = [r.phases[p][1] for p in demo.PHASES]
    assert starts[0] == 0.0 and starts[1:] == ends[:-1]                     # one phase after the other
    assert r.phases["operator"][1] == pytest.approx(demo.OPERATOR_WAYPOINTS[-1][0], abs=1.5e-3)   # a tick
    assert r.phases["insertion"][0] < r.insertion_time < r.phases["insertion"][1]
    assert r.phases["insertion"][1] - r.insertion_time == pytest.approx(s.dwell, abs=2e-3)
    base = demo.operator_end_pose(scene)
    tip = scene.block.pose.actInv((base * pin.SE3(r.log.true_pose[-1])).act(
        np.array([0.0, 0.0, design.shapes.tool_length])))
    assert -tip[2] == pytest.approx(r.tip_depth, abs=2e-5) and r.tip_depth > s.success_depth
    assert math.hypot(tip[0], tip[1]) == pytest.approx(r.tip_radial, abs=2e-5)
    assert r.tip_radial < scene.block.hole_radius


def test_vision_brings_the_marker_to_its_taught_pose(demo_run):
    """The marker error at the end of the approach, recomputed from the logged platform pose and the scene's
    camera, is the one reported, within 2 mm; vision measured it within the settle threshold."""
    _, _, r, _, _ = demo_run
    log, scene = r.log, r.scene
    k = int(np.searchsorted(log.t, r.phases["insertion"][0])) - 1         # the last tick of the approach
    assert log.extra["phase"][k] == demo.PHASES.index("approach")
    true_error = scene.marker_error(demo.operator_end_pose(scene), pin.SE3(log.true_pose[k]))
    assert np.linalg.norm(true_error) == pytest.approx(r.marker_error, abs=1e-9)
    assert r.marker_error < 0.002 and r.measured_marker_error < r.settings.settle_error


def test_no_limit_was_hit_and_the_link_lost_nothing(demo_run, design):
    _, _, r, _, _ = demo_run
    assert r.qp_saturation == 0 and r.drive_saturation == 0 and r.stop_ticks == 0
    assert 0.05 < r.peak_torque < design.motor.continuous_torque             # within the continuous torque
    assert r.peak_current < design.drive.continuous_current
    lk = r.link
    assert lk["accepted"] == lk["received"] > 200                            # ~30 Hz over the run
    assert all(lk[k] == 0 for k in ("marker_lost", "stale", "malformed", "unauthenticated", "out_of_order"))
    assert 1.0 < r.peak_contact_force < 50.0                                 # the peg touched the block


def test_the_printed_summary_says_what_the_run_returned(demo_run, design):
    """The one test of the printed text: the phases as they start, then the summary of the result (also
    written to summary.txt); no meshcat server with --no-viewer."""
    _, out, r, folder, _ = demo_run
    titles = [demo.PHASE_TITLES[p] for p in demo.PHASES]
    where = [out.index(f"phase: {title}") for title in titles] + [out.index(" done\n")]
    assert where == sorted(where)
    summary = demo.summary_lines(r, design)
    assert "\n".join(summary) in out
    assert (folder / "summary.txt").read_text() == "\n".join(summary) + "\n"
    assert f"success: yes (peg tip {r.tip_depth * 1e3:.1f} mm into the hole" in out
    assert "UDP 127.0.0.1" in out and "meshcat" not in out


def test_the_insertion_log_holds_the_insertion_phase(demo_run):
    """figure 14's log: the rows from the insertion's start to the end of the run, the contact there."""
    _, _, r, _, _ = demo_run
    ins, (t0, t1) = r.insertion_log, r.phases["insertion"]
    assert ins.t[0] == t0 and ins.t[-1] < t1 and len(ins) == np.count_nonzero(r.log.t >= t0)
    assert np.linalg.norm(ins.extra["contact_force"], axis=1).max() == pytest.approx(r.peak_contact_force)


def test_the_demo_writes_its_plots_and_replay(demo_run):
    _, _, r, out, _ = demo_run
    for name in ("marker_error.png", "platform_vs_target.png", "insertion_fig14.png"):
        assert (out / name).stat().st_size > 20_000, name
    html = (out / "replay.html").read_text()
    assert len(html) > 100_000 and "<script" in html[:2_000_000]


def test_the_demo_leaves_no_process_or_socket_behind(demo_run):
    _, _, r, _, (children, sockets) = demo_run
    assert r.vision_pid is not None and r.vision_pid != os.getpid()         # vision ran in its own process ...
    assert not Path(f"/proc/{r.vision_pid}").exists()                        # ... which ended with the run
    assert children_of(os.getpid()) == children
    assert own_sockets() <= sockets                                          # the link's socket is closed


def test_a_demo_user_error_is_one_line_before_any_work(tmp_path):
    r = subprocess.run([sys.executable, "-m", "urs6_cli.cli", "demo", "--out", "/proc/xx"], cwd=ROOT,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and r.stdout == ""
    assert len(r.stderr.strip().splitlines()) == 1 and "cannot write into /proc/xx" in r.stderr
