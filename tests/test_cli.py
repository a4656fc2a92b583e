"""The urs6 command: workspace figures and the design synthesis end to end."""
from urs6_pin.cli import main
from urs6_pin.design import load_design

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
