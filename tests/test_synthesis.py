"""Design synthesis: reproducible from a seed, the same on every evaluator
(serial, local process pool, Dask LocalCluster), outputs that load."""
import json
import math
from dataclasses import replace

import numpy as np
import pytest

import urs6_pin as u
from urs6_pin.analysis import synthesis as syn
from urs6_pin.analysis import workspace as ws
from urs6_pin.model.design import load_design


@pytest.fixture(scope="module")
def problem(design):
    return syn.Problem(design, seed=3, n_samples=200, shell_samples=6)


def _run(problem, evaluator, n=36):
    return syn.synthesise(problem, max_evaluations=n, popsize=6, restarts=1, evaluator=evaluator, progress=False)


def test_the_metrics_are_the_worst_values_over_the_samples(problem, design):
    x = np.array([0.1277, 0.5076, -1.794, -0.4348, 0.0766, -1.308, 0.02366, 0.2526, 0.4])
    m = problem.metrics(x)
    d = problem.design(x)
    R, P = problem.poses(d, ("home",))
    c = ws.classify(d, R, P, force_threshold=0.0)
    assert math.isclose(m["home_force"], c.force.min(), rel_tol=1e-9)
    pm = ws.pose_measures(d, R, P)
    assert math.isclose(m["home_cone"], pm.cone.max(), rel_tol=1e-9)
    assert math.isclose(m["home_k_signed"], pm.k_min.min(), rel_tol=1e-9)
    # sockets centred on the sampled distal directions: a smaller worst cone than the home-centred ones
    Ro, Po = problem.poses(d, ("orient",))
    home_axes = d.replace(ball_axis=None)
    assert ws.pose_measures(d, Ro, Po).cone.max() < ws.pose_measures(home_axes, Ro, Po).cone.max()
    assert problem.metrics(np.array([0.1, 0.5, 0, 0, 1e-7, 0, 0.02, 0.3, 0.3]))["cost"] == syn.BAD


def test_the_orientation_samples_hold_the_hardest_poses_of_the_dense_check(problem, design):
    """Structured orientation samples: full tilt at 24 azimuths x 5 torsions
    (-60..60 deg, so +-30 deg too) at Fibonacci points on the sphere the
    targets' orientation margin beyond the orientation radius (a third at
    0.8 of it), after the random part."""
    t = problem.targets
    R, P = problem.samples["orient"]
    k = problem.shell_samples
    Rs, Ps = R[-120 * k:], P[-120 * k:]
    az, tilt, tor = u.rotation_to_tilt_torsion(Rs)
    assert np.allclose(tilt, t.tilt)
    assert set(np.round(np.degrees(tor)).astype(int)) == {-60, -30, 0, 30, 60}
    assert len(set(np.round(np.degrees(az)).astype(int) % 360)) == 24
    r = np.linalg.norm(Ps, axis=1)
    R_s = t.orientation_radius + t.orientation_margin
    assert np.isclose(r, R_s).sum() == 120 * (k - k // 3) and np.isclose(r, 0.8 * R_s).sum() == 120 * (k // 3)
    assert len(R) == 120 * k + problem.n_samples // 6


def test_a_run_is_reproducible_from_its_seed(problem, design):
    a = _run(problem, syn.SerialEvaluator(problem))
    b = _run(problem, syn.SerialEvaluator(problem))
    assert np.array_equal(a.x, b.x) and a.history == b.history and a.evaluations == 36
    other = syn.Problem(design, seed=4, n_samples=200, shell_samples=6)
    assert not np.array_equal(_run(other, syn.SerialEvaluator(other)).x, a.x)
    assert all(h1 >= h2 for h1, h2 in zip(a.history, a.history[1:], strict=False))           # best so far


def test_process_pool_and_dask_cluster_give_the_serial_result(problem):
    from distributed import LocalCluster
    ref = _run(problem, syn.SerialEvaluator(problem))
    pool = syn.ProcessEvaluator(problem, workers=2)
    try:
        local = _run(problem, pool)
    finally:
        pool.close()
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        ev = syn.DaskEvaluator(problem, cluster.scheduler_address)      # as `urs6 design --scheduler ADDR`
        try:
            dask = _run(problem, ev)
            assert len(ev.client.scheduler_info()["workers"]) == 2
        finally:
            ev.close()
    for r in (local, dask):
        assert np.array_equal(r.x, ref.x) and r.history == ref.history


def test_free_legs_search_needs_a_start_and_keeps_its_bounds(design):
    with pytest.raises(u.InvalidInput, match="start"):
        syn.Problem(design, symmetric=False, n_samples=100)
    start = syn.SymmetricGeometry(0.1277, 0.5076, -1.794, -0.4348, 0.0766, -1.308, 0.02366, 0.2526, 0.4).legs()
    p = syn.Problem(design, symmetric=False, n_samples=100, shell_samples=6, start=start.to_vector())
    assert p.dimension == 49
    assert np.allclose(p.to_physical(np.full(49, 0.5)), start.to_vector())
    r = syn.synthesise(p, max_evaluations=16, popsize=8, restarts=0, progress=False)
    assert (r.x >= p.bounds[:, 0] - 1e-12).all() and (r.x <= p.bounds[:, 1] + 1e-12).all()


def test_outputs_load_and_report_the_verification(problem, tmp_path):
    r = _run(problem, syn.SerialEvaluator(problem), n=12)
    ver = syn.verify_design(problem.design(r.x), spacing=0.01, orientation_spacing=0.02, coal=False)
    paths = syn.write_outputs(r, problem, tmp_path, verification=ver, command="urs6 design --test")
    d = load_design(paths["design"])
    assert np.allclose(d.a, problem.design(r.x).a, atol=1e-14)
    assert not np.allclose(d.ball_axis, d.replace(ball_axis=None).ball_axis)      # the synthesis' own sockets
    text = paths["md"].read_text()
    assert "urs6 design --test" in text and "Checked with the full tools" in text
    assert "the lower stops (-52 deg, chosen after the search) bind only in the check" in text
    assert json.loads(paths["json"].read_text())["limits"]["theta_stops_deg"] == [[-52.0, 90.0]] * 6
    assert set(ver.met) == {"home_sphere_useful", "orientation_sphere", "orientation_goal", "force"}


def test_the_search_bounds_the_motor_range_by_the_upper_stop_alone(problem, design):
    """The same candidate scores the same with the shipped lower stops (-52 deg) and with symmetric ones at
    +-90 deg: the lower stops, chosen after the search, do not steer it; a lower upper stop does."""
    x = np.array([0.1277, 0.5076, -1.794, -0.4348, 0.0766, -1.308, 0.02366, 0.2526, 0.4])

    def with_theta(lo, hi):
        th = np.radians(np.tile([lo, hi], (6, 1)))
        return syn.Problem(design.replace(limits=replace(design.limits, theta=th)), seed=3, n_samples=200,
                           shell_samples=6)
    assert problem.metrics(x) == with_theta(-90.0, 90.0).metrics(x)
    assert problem.metrics(x)["cost"] < with_theta(-52.0, 52.0).metrics(x)["cost"]
