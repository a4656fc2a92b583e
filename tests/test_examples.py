"""Every example runs headless in a short mode and writes its replay and
plots; one runs with its live view (served on 127.0.0.1 and stopped at the
end).  No process is left behind."""
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = {"position_control": ["position_circle", "position_pick-and-place"],
            "rcc_compliance": ["rcc_return"],
            "sensorless_wrench": ["sensorless_wrench"],
            "peg_in_hole": ["figure_14"],
            "vision_tracking": ["vision_tracking"]}


def children_of(pid: int) -> set[int]:
    """Pids whose parent is ``pid`` (from /proc)."""
    out = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                out.add(int(entry.name))
    return out


def run_example(name, *args, timeout=300):
    # this checkout's packages first: a script's own folder heads sys.path, and an editable install made
    # from another checkout would otherwise supply urs6_pin and controllers
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    return subprocess.run([sys.executable, str(ROOT / "examples" / f"{name}.py"), *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=timeout, stdin=subprocess.DEVNULL, env=env)


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_example_runs_headless_and_writes_its_replay_and_plots(name, tmp_path):
    before = children_of(os.getpid())
    r = run_example(name, "--no-viewer", "--quick", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr[-3000:]
    html = tmp_path / f"{name}.html"
    assert html.exists() and html.stat().st_size > 100_000 and "<script" in html.read_text()[:2_000_000]
    for png in EXAMPLES[name]:
        p = tmp_path / f"{png}.png"
        assert p.exists() and p.stat().st_size > 10_000, png
    assert re.search(r"\d+\.\d+ (mm|N|s|deg)", r.stdout), r.stdout      # it prints what it shows, in numbers
    assert "meshcat view" not in r.stdout                             # no server with --no-viewer
    assert children_of(os.getpid()) == before


def test_an_example_with_its_live_view_serves_on_localhost_and_stops(tmp_path):
    r = run_example("sensorless_wrench", "--quick", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr[-3000:]
    assert re.search(r"meshcat view: http://127\.0\.0\.1:\d+/static/", r.stdout), r.stdout
    assert (tmp_path / "sensorless_wrench.png").exists() and not (tmp_path / "sensorless_wrench.html").exists()


def test_the_offline_examples_run(tmp_path):
    """The two examples without a view: the kinematics tour prints its
    figures; the design trade-off, on a tiny budget, writes its plot and
    numbers (its result then means nothing: the default budget is ~35 min
    a force target)."""
    r = run_example("kinematics_tour")
    assert r.returncode == 0, r.stderr[-3000:]
    assert "K_ii" in r.stdout and "singularity measures" in r.stdout
    r = run_example("design_tradeoff", "--evaluations", "20", "--forces", "10", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr[-3000:]
    assert (tmp_path / "tradeoff.png").stat().st_size > 10_000 and (tmp_path / "tradeoff.json").exists()
