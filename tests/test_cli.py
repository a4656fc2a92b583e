"""The urs6 command: workspace figures and the design synthesis end to end."""
from urs6_cli.cli import main
from urs6_pin.model.design import load_design

FIGURES = {"fig3_workspace_3d", "fig4_det_sign", "fig6_load_torques", "fig7_force_ratio_x", "orientation_map",
           "orientation_failures", "force_map"}


def test_workspace_command_writes_every_figure_and_the_targets(tmp_path, capsys):
    assert main(["workspace", "--out", str(tmp_path), "--no-coal"]) == 0
    assert {p.stem for p in tmp_path.glob("*.png")} == FIGURES
    assert all(p.stat().st_size > 10_000 for p in tmp_path.glob("*.png"))
    out = capsys.readouterr().out
    assert "12 cm sphere at home orientation" in out and "tilt +-30 deg and torsion +-60 deg" in out


def test_design_command_writes_a_design_a_report_and_figures(tmp_path, capsys):
    out = tmp_path / "syn"
    assert main(["design", "--evaluations", "12", "--restarts", "0", "--samples", "200", "--workers", "1",
                 "--out", str(out), "--name", "tiny", "--no-coal"]) == 0
    d = load_design(out / "design.yaml")
    assert d.name == "tiny" and (out / "report.md").exists() and (out / "report.json").exists()
    assert {p.stem for p in (out / "figures").glob("*.png")} == FIGURES
    assert "urs6 design --evaluations 12" in (out / "report.md").read_text()
    assert "evaluations on this process" in capsys.readouterr().out


def test_design_command_on_a_dask_cluster_gives_the_pool_result(tmp_path, capsys):
    import json

    from distributed import LocalCluster
    args = ["design", "--evaluations", "12", "--restarts", "0", "--samples", "200", "--no-coal"]
    with LocalCluster(n_workers=2, threads_per_worker=1, host="127.0.0.1", dashboard_address=None) as cluster:
        assert main(args + ["--scheduler", cluster.scheduler_address, "--out", str(tmp_path / "dask")]) == 0
    assert main(args + ["--workers", "2", "--out", str(tmp_path / "pool")]) == 0
    dask, pool = (json.loads((tmp_path / k / "report.json").read_text()) for k in ("dask", "pool"))
    assert dask["x"] == pool["x"] and dask["history"] == pool["history"]
    assert "on Dask cluster at tcp://127.0.0.1:" in capsys.readouterr().out


# ------------------------------------------------------------ user errors: one line each, before any work
import subprocess  # noqa: E402
import sys  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402
import yaml  # noqa: E402

import urs6_pin as u  # noqa: E402
from urs6_pin.model.design import default_design_path  # noqa: E402
from urs6_pin.sim import Simulator  # noqa: E402


def run_urs6(*args, timeout=60):
    """The installed command in a subprocess: (exit status, stdout, stderr)."""
    r = subprocess.run([sys.executable, "-m", "urs6_cli.cli", *args], capture_output=True, text=True,
                       timeout=timeout)
    return r.returncode, r.stdout, r.stderr


@pytest.mark.parametrize("args, says", [
    (["design", "--free-legs", "missing.json"], "missing.json: no such file"),
    (["demo", "--plot", "/no/such/dir/x.png"], "folder /no/such/dir does not exist"),
    (["workspace", "--out", "/proc/xx"], "cannot write into /proc/xx"),
    (["design", "--evaluations", "0"], "must be at least 1, got 0"),
    (["design", "--evaluations", "-5"], "must be at least 1, got -5"),
    (["check-design", "/no/such/design.yaml"], "no such file"),
    (["demo", "--no-calibration"], "--no-calibration needs --build-errors SEED"),
    (["demo", "--build-errors", "-1"], "-1"),
])
def test_a_user_error_is_one_line(args, says):
    code, out, err = run_urs6(*args)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and says in err and "Traceback" not in err


def test_a_report_that_is_not_one_is_one_line(tmp_path):
    bad = tmp_path / "report.json"
    bad.write_text("{not json")
    code, _, err = run_urs6("design", "--free-legs", str(bad), "--out", str(tmp_path / "o"))
    assert code == 2 and len(err.strip().splitlines()) == 1 and "not a report.json" in err


def test_an_unreachable_scheduler_is_one_line_after_the_connect_timeout(tmp_path):
    code, _, err = run_urs6("design", "--evaluations", "4", "--samples", "50", "--scheduler",
                            "tcp://127.0.0.1:1", "--connect-timeout", "1", "--out", str(tmp_path / "o"))
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "cannot reach the Dask scheduler at tcp://127.0.0.1:1 within 1 s" in err


def test_help_is_plain_text_and_every_option_says_what_it_is():
    code, out, _ = run_urs6("--help")
    assert code == 0 and "``" not in out
    for cmd, options in (("design", ("--seed", "--name", "--connect-timeout")), ("demo", ("--design",)),
                         ("check-design", ("FILE",))):
        code, out, _ = run_urs6(cmd, "--help")
        for opt in options:
            line = next(line for line in out.splitlines() if line.strip().startswith(opt))
            rest = line.strip()[len(opt):].strip()
            if not rest or rest.isupper():              # "--seed SEED" with its help on the next line
                rest = out.splitlines()[out.splitlines().index(line) + 1].strip()
            assert len(rest) > 5 and not rest.startswith("-"), f"{cmd} {opt} has no help text"


@pytest.mark.parametrize("call, name", [
    (lambda d: u.inverse_kinematics(d, "abc"), "pose"),
    (lambda d: u.forward_kinematics(d, "abc"), "theta"),
    (lambda d: u.forward_kinematics(d, np.zeros(6), guess=pin_nan_pose()), "guess"),
    (lambda d: Simulator(d).command_currents(["a"] * 6), "currents"),
    (lambda d: Simulator(d).advance(float("nan")), "dt"),
    (lambda d: Simulator(d).advance(-1), "dt"),
    (lambda d: u.jacobians(d, d.home, theta="x"), "theta"),
])
def test_library_input_errors_are_invalid_input_naming_the_argument(design, call, name):
    with pytest.raises(u.InvalidInput, match=name):
        call(design)


def pin_nan_pose():
    import pinocchio as pin
    return pin.SE3(np.eye(3), np.array([np.nan, 0.0, 0.5]))


def test_a_misspelt_design_key_is_named_with_the_close_match(tmp_path):
    data = yaml.safe_load(default_design_path().read_text())
    data["working_mod"] = data.pop("working_mode")
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(data))
    with pytest.raises(u.DesignError) as e:
        u.load_design(f)
    assert e.value.field == "working_mod" and "did you mean 'working_mode'" in str(e.value)
    data["working_mode"] = data.pop("working_mod")
    data["motor"]["torque_constnt"] = data["motor"].pop("torque_constant")
    f.write_text(yaml.safe_dump(data))
    with pytest.raises(u.DesignError, match=r"motor.torque_constnt.*did you mean 'torque_constant'"):
        u.load_design(f)
    data["motor"]["torque_constant"] = data["motor"].pop("torque_constnt")
    data["limits"]["twist_deg"] = data["limits"].pop("spin_deg")          # the old name of spin_deg
    f.write_text(yaml.safe_dump(data))
    with pytest.raises(u.DesignError, match=r"limits.twist_deg.*renamed to 'spin_deg'"):
        u.load_design(f)


# ------------------------------------------------------------ urs6 calibrate (issue 18), a short run
def test_calibrate_command_homes_calibrates_and_writes_the_design_and_the_report(tmp_path, capsys):
    """A short run (20 poses of one frame, no held-out validation poses, one accuracy pose): homing, calibration with the rendered camera, the
    calibrated design that loads back, the report in text and JSON, the plot, and the accuracy before and after
    printed with the times.  benchmarks/bench_calibration.py runs the full one on five robots."""
    import json
    out = tmp_path / "cal"
    assert main(["calibrate", "--build-errors", "1", "--poses", "20", "--frames", "1", "--holdout", "0",
                 "--accuracy-poses", "1", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    for says in ("homing: zero counts", "(exact against the plant's)", "accuracy on held-out poses",
                 "nominal    camera frame", "calibrated camera frame", "base frame (the plant's gauge)",
                 "robot time: calibration", "identification", "urs6 urdf --design"):
        assert says in text, says
    back = u.load_design(out / "calibrated.yaml")
    assert isinstance(back, u.Design) and np.abs(back.c_platform - u.Design.default().c_platform).max() > 1e-6
    report = json.loads((out / "report.json").read_text())
    assert report["build_errors"] == 1 and report["zero_error"] == [0] * 6 and len(report["accuracy"]) == 4
    assert "Positioning accuracy on held-out poses" in (out / "report.txt").read_text()
    assert (out / "accuracy.png").stat().st_size > 5000


def test_calibrate_command_refuses_too_few_poses_in_one_line():
    code, out, err = run_urs6("calibrate", "--poses", "5")
    assert code == 2 and out == "" and "must be at least 20, got 5" in err and len(err.strip().splitlines()) == 1


def test_demo_on_a_robot_as_built_runs_the_scenario_with_what_the_bench_gave(tmp_path, capsys, monkeypatch):
    """``urs6 demo --build-errors SEED [--no-calibration]``: the bench (controllers.scenarios.as_built.
    prepare_robot) is asked for the robot of that seed, calibrated or not, and the scenario then runs on that
    robot: the controllers on the design the bench gave, the simulator on the plant, its encoders at the
    plant's power-up counts read through homing's zero.  The bench and the run are stand-ins here (the real
    ones: tests/test_demo.py runs the scenario through a homing zero, tests/test_calibration_rendered.py the
    cell; benchmarks/RESULTS.md, section Calibration, the whole on five robots)."""
    from controllers.scenarios import as_built, demo

    counts = np.array([5, -7, 9, 11, -13, 17])
    asked, ran = [], []

    def bench(design, build_errors, *, calibrate, progress):
        asked.append((build_errors, calibrate))
        return as_built.PreparedRobot(plant="the plant", design="the design used", encoder_zero=counts,
                                      zero=counts + 1, cell=None, robot_time=7.0)

    class Stop(Exception):
        pass

    def run_demo(design, settings, **kw):
        ran.append((design, kw))
        raise Stop

    monkeypatch.setattr(as_built, "prepare_robot", bench)
    monkeypatch.setattr(demo, "run_demo", run_demo)
    with pytest.raises(Stop):
        main(["demo", "--build-errors", "3", "--no-calibration", "--no-viewer", "--out", str(tmp_path)])
    assert asked == [(3, False)]
    design, kw = ran[0]
    assert design == "the design used" and kw["plant"] == "the plant"
    assert np.array_equal(kw["encoder_zero"], counts) and np.array_equal(kw["zero"], counts + 1)
    out = capsys.readouterr().out
    assert "homing: zero counts off by [1, 1, 1, 1, 1, 1] against the plant's" in out and "robot time 7.0 s" in out
    ran.clear()
    with pytest.raises(Stop):
        main(["demo", "--build-errors", "4", "--no-viewer", "--out", str(tmp_path)])
    assert asked[-1] == (4, True)
