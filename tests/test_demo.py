"""`urs6 demo`, the main job: the whole scenario on the simulator in a fresh
process, as a user runs it headless; its summary, files, exit status, and
that it leaves no process or socket behind."""
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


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


@pytest.fixture(scope="module")
def demo_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("demo")
    before = children_of(os.getpid())
    r = subprocess.run([sys.executable, "-m", "urs6_cli.cli", "demo", "--no-viewer", "--out", str(out)], cwd=ROOT,
                       capture_output=True, text=True, timeout=600, stdin=subprocess.DEVNULL)
    return r, out, before


def test_the_demo_succeeds_and_prints_its_summary(demo_run):
    r, _, _ = demo_run
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    out = r.stdout
    for phase in ("operator brings the base near the task", "vision-guided approach",
                  "RCC spiral search and insertion", "done"):
        assert phase in out
    assert re.search(r"success: yes \(peg tip \d+\.\d mm into the hole", out)
    assert re.search(r"final marker error \(camera frame, end of the approach\): (\d+\.\d+) mm true", out)
    err = float(re.search(r"end of the approach\): (\d+\.\d+) mm true", out).group(1))
    assert err < 2.0
    assert re.search(r"torque/current limits \(QP saturation\) 0 ticks, drive saturation 0 ticks, end stops 0 "
                     r"ticks \(none\)", out)
    assert "faults: none" in out and "marker_lost 0" in out and "stale 0" in out
    peak = float(re.search(r"peak torque (\d+\.\d+) Nm", out).group(1))
    assert 0.05 < peak < 1.0                                       # within the continuous torque
    assert "meshcat" not in out                                    # --no-viewer: no server


def test_the_demo_writes_its_plots_replay_and_summary(demo_run):
    r, out, _ = demo_run
    for name in ("marker_error.png", "platform_vs_target.png", "insertion_fig14.png"):
        assert (out / name).stat().st_size > 20_000, name
    html = (out / "replay.html").read_text()
    assert len(html) > 100_000 and "<script" in html[:2_000_000]
    assert "success: yes" in (out / "summary.txt").read_text()


def test_the_demo_leaves_no_process_or_socket_behind(demo_run):
    r, _, before = demo_run
    pid = int(re.search(r"vision process \(pid (\d+)\)", r.stdout).group(1))
    assert not Path(f"/proc/{pid}").exists()                       # the vision process ended with the run
    assert children_of(os.getpid()) == before
    assert "UDP 127.0.0.1" in r.stdout                              # the link was on loopback


def test_a_demo_user_error_is_one_line_before_any_work(tmp_path):
    r = subprocess.run([sys.executable, "-m", "urs6_cli.cli", "demo", "--out", "/proc/xx"], cwd=ROOT,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and r.stdout == ""
    assert len(r.stderr.strip().splitlines()) == 1 and "cannot write into /proc/xx" in r.stderr
