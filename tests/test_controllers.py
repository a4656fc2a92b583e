"""The controllers in the simulator, against what their gains and the model
predict: position tracking, the RCC's steady deflection and damping ratio
about a movable centre, the momentum observer against the simulator's true
wrench, a peg-in-hole trial, and failures injected into running ticks.
No timing is asserted here (benchmarks/bench_controllers.py measures it)."""
import logging
import math

import numpy as np
import pinocchio as pin
import pytest

import controllers as ctl
import urs6_pin as u
from controllers.rcc import compliance_errors, linearised_mode
from controllers.scenarios import peg_in_hole
from controllers.scenarios.free_return import free_return_mode
from urs6_pin.analysis.response import fit_damped_oscillation
from urs6_pin.dynamics.feedforward import Feedforward
from urs6_pin.sim import Simulator


# ------------------------------------------------------------------ position control
def test_position_control_tracks_a_circle_to_a_fraction_of_a_millimetre(design):
    """5 cm diameter circle at 0.1 m/s (one turn after a minimum-jerk lead-in):
    RMS error of the true platform position <= 0.5 mm with the feedforward,
    and the feedforward helps."""
    circle = ctl.trajectory.Circle(centre=design.home, radius=0.025, speed=0.1, turns=1)
    traj = ctl.trajectory.lead_in(design.home, circle)
    rms = {}
    for ff in (True, False):
        sim = Simulator(design)
        log = ctl.run(sim, ctl.PositionController(design, traj, feedforward=ff), traj.duration)
        assert log.fault is None and not log.fallback.any()
        steady = (log.t > traj.start_times[1] + 0.3) & (log.t < traj.duration - 0.3)
        rms[ff] = float(np.sqrt(np.mean(log.position_error()[steady] ** 2)))
    assert rms[True] <= 0.5e-3 and rms[True] < rms[False]


# ------------------------------------------------------------------ RCC
@pytest.mark.parametrize("offset", [0.0, 0.15, -0.15])
def test_rcc_steady_deflection_is_the_stiffness_about_the_centre(design, offset):
    """A constant external force on the platform: at rest the centre of
    compliance is deflected by what its stiffness says (5 %), in its own
    axes: e_t = K_t^-1 R_C^T F_act and e_r = K_r^-1 R_C^T (M_act - d x F_act)
    with the actuation wrench balancing the push."""
    c = ctl.Compliance.along_tool(offset, stiffness=((500, 500, 1000), (3, 3, 3)),
                                  damping=((10, 10, 10), (0.03, 0.03, 0.03)), damping_at="platform")
    sim = Simulator(design)
    push = np.array([3.0, -2.0, 4.0, 0.0, 0.0, 0.0])
    sim.external_wrench = push
    log = ctl.run(sim, ctl.RCCController(design, target=design.home, compliance=c), 2.0)
    assert log.fault is None
    errs = [compliance_errors(pin.SE3(T), design.home, c.centre) for T in log.true_pose[-800:]]   # last 0.8 s
    e_t, e_r = np.mean([e[0] for e in errs], 0), np.mean([e[1] for e in errs], 0)
    pose = pin.SE3(log.true_pose[-1])
    Rc, d = pose.rotation @ c.centre.rotation, pose.rotation @ c.centre.translation
    F, M = -push[:3], -push[3:]
    et_pred = (Rc.T @ F) / c.stiffness[0]
    assert np.abs(e_t - et_pred).max() <= 0.05 * np.abs(et_pred).max()
    if offset:
        er_pred = (Rc.T @ (M - np.cross(d, F))) / c.stiffness[1]
        assert np.abs(e_r - er_pred).max() <= 0.05 * np.abs(er_pred).max()
    else:
        # no moment about P: no rotation, to the encoders' quantisation (half a count on every motor,
        # mapped through J^-1 K: 4-9 mrad; a centre 5 cm off would turn it by d x F / k = 80 mrad)
        K, J = u.jacobians(design, design.home)[:2]
        half_count = math.pi / design.motor.encoder_counts
        quantum = (np.abs(np.linalg.solve(J, K)[3:]) * half_count).sum(1)
        assert (np.abs(e_r) <= quantum).all(), (e_r, quantum)


@pytest.mark.parametrize("offset", [0.0, 0.15])
def test_rcc_returns_with_the_predicted_damping_ratio(design, offset):
    """Push along X for 0.3 s, release: the free return is a damped
    oscillation whose damping ratio is the one the gains and the model's
    effective inertia predict, within 10 % (plant without Coulomb friction and
    no friction compensation: the impedance alone; with friction the
    measured ratio is higher, see the README)."""
    c = ctl.Compliance.along_tool(offset, stiffness=((500, 500, 1000), (10, 10, 10)),
                                  damping=((3, 3, 3), (0.03, 0.03, 0.03)), damping_at="platform")
    w_pred, z_pred = linearised_mode(design, c)
    wn, zeta = free_return_mode(design, c)
    assert abs(zeta - z_pred) <= 0.10 * z_pred
    assert abs(wn - w_pred) <= 0.10 * w_pred


def test_the_damped_oscillation_fit_recovers_a_known_response():
    """A synthetic free return (omega_n 63 rad/s, zeta 0.21, offset, phase,
    0.1 % noise) fitted back; too few samples is an error, not a guess."""
    t = np.arange(1000) * 1e-3
    wn, zeta = 63.0, 0.21
    x = 2e-3 * np.exp(-zeta * wn * t) * np.cos(wn * math.sqrt(1 - zeta ** 2) * t + 0.4) + 1e-4
    x += np.random.default_rng(1).normal(0, 2e-6, t.shape)
    w_fit, z_fit = fit_damped_oscillation(t, x)
    assert abs(w_fit - wn) <= 0.005 * wn and abs(z_fit - zeta) <= 0.005 * zeta
    with pytest.raises(u.InvalidInput, match="length"):
        fit_damped_oscillation(t[:5], x[:5])


def test_the_linearised_mode_of_a_diagonal_impedance_at_p_is_the_one_dof_formula(design):
    """Centre at P, damper at P: the mode most along X has omega_n^2 = k / m_x
    and zeta = c / (2 sqrt(k m_x)) where m_x is the Cartesian inertia's X entry
    when X is decoupled from the rest; checked against the eigen-solution of
    the 12-state model built here from the pieces (Lambda, K, D)."""
    c = ctl.Compliance.along_tool(0.0, stiffness=((500, 500, 1000), (10, 10, 10)),
                                  damping=((3, 3, 3), (0.03, 0.03, 0.03)), damping_at="platform")
    Lam = ctl.rcc.cartesian_inertia(design)
    assert np.allclose(Lam, Lam.T, atol=1e-12 * np.abs(Lam).max()) and np.linalg.eigvalsh(Lam).min() > 0
    # independent: generalised eigenproblem K v = w^2 Lam v (undamped), mode most along X
    import scipy.linalg
    K = np.diag([500.0, 500.0, 1000.0, 10.0, 10.0, 10.0])
    w2, V = scipy.linalg.eigh(K, Lam)
    i = int(np.argmax(np.abs(V[0]) / np.linalg.norm(V, axis=0)))
    v = V[:, i]
    m_modal, c_modal = v @ Lam @ v, v @ np.diag([3.0, 3, 3, 0.03, 0.03, 0.03]) @ v
    w_exp, z_exp = math.sqrt(w2[i]), c_modal / (2 * math.sqrt(w2[i]) * m_modal)
    w, z = ctl.rcc.linearised_mode(design, c)
    assert abs(w - w_exp) <= 0.02 * w_exp and abs(z - z_exp) <= 0.05 * z_exp, ((w, z), (w_exp, z_exp))


def test_the_papers_damping_at_a_far_centre_needs_the_model_based_rates(design):
    """10 Ns/m acting at a centre 15 cm beyond the effector (0.225 Nm s/rad
    about P, on a rotational inertia of 2e-4 kg m^2): with rates from an
    encoder-only observer the loop is unstable at 1 kHz, and the run ends on
    a fault with the safe action, never with a diverged simulator; with the
    default model-based rates it is stable and settles."""
    c = ctl.Compliance.along_tool(0.15, damping=((10, 10, 10), (0.02, 0.02, 0.02)), damping_at="centre")
    assert ctl.rcc.damping_stability_margin(design, c) > 1.0
    ends = {}
    for model_based in (False, True):
        sim = Simulator(design)
        est = ctl.StateEstimator(design, model_based=model_based)
        rcc = ctl.RCCController(design, target=design.home, compliance=c, estimator=est)
        sim.external_wrench = np.array([0.5, 0.3, 0.5, 0, 0, 0])
        for k in range(1200):
            if k == 100:
                sim.external_wrench = np.zeros(6)
            rcc.step(sim)
            if rcc.fault:
                break
            sim.advance()
        ends[model_based] = (rcc.fault, np.abs(pin.log6(design.home.actInv(sim.platform_pose)).vector).max())
    fault, err = ends[False]
    assert fault is not None or err > 0.05                  # encoder-only rates: unstable
    fault, err = ends[True]
    assert fault is None and err < 0.01                     # model-based rates: settled


# ------------------------------------------------------------------ observer
def test_momentum_observer_measures_a_push_at_rest_and_sees_nothing_in_motion(design):
    """The sensorless estimate against the simulator's true external wrench:
    held by the RCC with nothing pushing the estimate stays below 0.25 N; a
    2.5 N push is measured to 0.15 N, its moment to 0.01 Nm, with the
    observer's bandwidth (63 % in about 1 / gain); on a circle at 0.1 m/s
    with nothing pushing, the estimate stays below 0.15 N."""
    gain = 40.0
    sim = Simulator(design)
    obs = ctl.MomentumObserver(design, gain=gain)
    rcc = ctl.RCCController(design, target=design.home, observer=obs,
                            compliance=ctl.Compliance(stiffness=((800, 800, 1000), (5, 5, 5)),
                                                      damping=((8, 8, 8), (0.03, 0.03, 0.03))))
    push = np.array([2.0, -1.0, 1.0, 0.02, -0.01, 0.03])
    est = []
    for k in range(1500):
        sim.external_wrench = push if k >= 500 else np.zeros(6)
        rcc.step(sim)
        est.append(obs.wrench.copy())
        sim.advance()
    est = np.array(est)
    assert np.abs(est[200:500]).max() < 0.25
    held = est[1100:].mean(0)
    assert np.abs(held[:3] - push[:3]).max() < 0.15 and np.abs(held[3:] - push[3:]).max() < 0.01
    rise = int(np.argmax(np.linalg.norm(est[500:], axis=1) > 0.63 * np.linalg.norm(push[:3])))
    assert 0.5 / gain < rise * 1e-3 < 2.0 / gain
    circle = ctl.trajectory.lead_in(design.home, ctl.trajectory.Circle(centre=design.home, radius=0.025,
                                                                       speed=0.1, turns=1))
    sim = Simulator(design)
    log = ctl.run(sim, ctl.PositionController(design, circle, observer=ctl.MomentumObserver(design, gain=gain)),
                  circle.duration)
    assert np.abs(log.true_wrench).max() == 0.0
    assert np.abs(log.wrench_estimate[log.t > 0.3, :3]).max() < 0.15


# ------------------------------------------------------------------ peg in hole
def test_a_spiral_search_finds_and_enters_a_hole_off_the_peg(design):
    trial = peg_in_hole.run_trial(design, hole_offset=(0.003, -0.002), duration=6.0, seed=1)
    assert trial.log.fault is None
    assert trial.success and 0.5 < trial.time_to_insert < 6.0
    assert trial.peak_force > 1.0                                   # it did press on the block
    depth = trial.log.extra["tip_depth"]
    assert depth.max() > 0.004 and (depth[: int(0.3 / 1e-3)] < 0.001).all()   # not in the hole at the start
    # deterministic for a seed
    again = peg_in_hole.run_trial(design, hole_offset=(0.003, -0.002), duration=2.0, seed=1)
    assert np.array_equal(again.log.true_pose, trial.log.true_pose[:len(again.log)])


@pytest.mark.parametrize("offset, turns", [(0.15, "away"), (-0.15, "towards")])
def test_the_chamfers_push_turns_the_peg_as_the_lever_about_the_centre_says(design, offset, turns):
    """A peg tilted 2 deg about P lands on the chamfer with its tip offset
    towards -Y; the chamfer pushes the tip back (+Y).  About a centre beyond
    the tip (15 cm in front of the effector, the tip 5 cm) that force's moment
    turns the peg further from the hole's axis; about a centre behind the
    effector it turns it towards the axis (quasi-static lever arm, the sign of
    (tip - C) x F).  This is the README's "centre above against below" result,
    which disagrees with the paper: the test pins the physics, not the paper."""
    soft = ((500.0, 500.0, 1000.0), (1.0, 1.0, 1.0))
    r = peg_in_hole.run_trial(design, peg_tilt=math.radians(2.0), centre_offset=offset, search=False, duration=1.0,
                              push_depth=0.018, success_depth=0.012, alignment_window=0.5, stiffness=soft)
    assert r.log.fault is None and r.peak_force > 0.5
    assert math.isfinite(r.alignment_change)
    if turns == "away":
        assert r.alignment_change > math.radians(0.2)
    else:
        assert r.alignment_change < -math.radians(0.2)


# ``ctl.peg_in_hole.run_trial`` after a bare ``import controllers``: tests/test_layers.py (the 0.1 paths)


# ------------------------------------------------------------------ failures inside a tick
def _gravity_hold(design, pose, theta_dot, gravity=u.GRAVITY_DOWN):
    ff = Feedforward(design, gravity=gravity)
    tau = ff.torques(pose, None, None, friction=False) - ctl.base.SAFE_DAMPING * theta_dot
    lim = min(design.motor.continuous_torque, design.drive.continuous_current * design.motor.torque_constant)
    return np.clip(tau, -lim, lim) / design.motor.torque_constant


class _Boom:
    def __init__(self, exc):
        self.exc = exc

    def __call__(self, *a, **k):
        raise self.exc


FAILURES = {"dkp": u.NoConvergence, "singular": u.SingularConfiguration, "qp": RuntimeError,
            "nan_target": u.InvalidInput, "encoder": OSError}


@pytest.mark.parametrize("failure", list(FAILURES))
def test_a_failing_tick_commands_the_safe_action_and_run_stops(design, failure, monkeypatch, caplog):
    """A failure injected into a running RCC tick: the currents that follow
    are the damped gravity hold at the last solved pose (computed here
    independently), never the last torque; the fault keeps the exception
    (type, message, traceback) and is logged once with it; run ends."""
    sim = Simulator(design)
    rcc = ctl.RCCController(design, target=design.home)
    sim.external_wrench = np.array([4.0, -2.0, 3.0, 0.0, 0.0, 0.0])     # the RCC pushes back: not a gravity hold
    for _ in range(100):
        rcc.step(sim)
        sim.advance()
    hold = _gravity_hold(design, rcc.state.pose, rcc.state.theta_dot) * design.motor.torque_constant
    assert rcc.fault is None and np.abs(rcc.torques - hold).max() > 0.05
    if failure == "dkp":
        monkeypatch.setattr(rcc.estimator.dkp, "solve", _Boom(u.NoConvergence("injected", 10, 1.0)))
        monkeypatch.setattr(rcc.estimator.reference_dkp, "solve", _Boom(u.NoConvergence("injected", 25, 1.0)))
        monkeypatch.setattr("controllers.state.forward_kinematics", _Boom(u.NoConvergence("injected", 0, 1.0)))
    elif failure == "singular":
        monkeypatch.setattr(rcc, "control", _Boom(u.SingularConfiguration("injected: J is singular")))
    elif failure == "qp":
        monkeypatch.setattr(rcc.qp, "solve_wrench", _Boom(RuntimeError("injected: the QP layer broke")))
    elif failure == "nan_target":
        rcc.target = ctl.trajectory.Dwell(design.home, 10.0)
        monkeypatch.setattr(rcc, "target_at", lambda t: (design.home, np.full(6, np.nan)))
    elif failure == "encoder":
        monkeypatch.setattr(sim, "read_encoders", _Boom(OSError("injected: encoder bus timeout")))
    before = rcc.torques.copy()
    t_fault = sim.time
    with caplog.at_level(logging.ERROR, logger="controllers.base"):
        log = ctl.run(sim, rcc, 0.5)
    # the run ends on the failing tick: the first (the DKP's: the first with a count changed, the estimator
    # keeping the pose of unchanged counts without solving)
    assert log.fault is not None and rcc.faults == 1 and (len(log) == 1 or failure == "dkp" and len(log) < 100)
    fault = rcc.fault
    assert isinstance(fault.exception, FAILURES[failure]) and fault.kind is type(fault.exception)
    assert str(fault) == f"{type(fault.exception).__name__}: {fault.exception}"
    assert fault.t == pytest.approx(t_fault + (len(log) - 1) * sim.dt, abs=1e-12)   # the failing tick's time
    assert fault.traceback.startswith("Traceback") and "in step" in fault.traceback
    assert fault.exception.__traceback__ is not None
    if failure != "nan_target":
        assert "injected" in fault.message
    records = [r for r in caplog.records if r.name == "controllers.base"]
    assert len(records) == 1 and records[0].levelno == logging.ERROR
    assert records[0].exc_info[1] is fault.exception and str(fault) in records[0].getMessage()
    last_pose = rcc.state.pose                          # the last pose the estimator solved (this tick's or before)
    want = _gravity_hold(design, last_pose, rcc.state.theta_dot)
    assert np.allclose(sim.currents, want, atol=1e-12)
    assert not np.allclose(sim.currents * design.motor.torque_constant, before, atol=1e-3)
    # and it keeps holding: a further step repeats the safe action (logged once only)
    with caplog.at_level(logging.ERROR, logger="controllers.base"):
        rcc.step(sim)
    assert np.allclose(sim.currents, _gravity_hold(design, last_pose, rcc.state.theta_dot), atol=1e-12)
    assert len([r for r in caplog.records if r.name == "controllers.base"]) == 1 and rcc.fault is fault


def test_without_any_solved_pose_the_safe_action_is_zero_current(design, monkeypatch):
    sim = Simulator(design)
    sim.command_currents(np.full(6, 3.0))                  # what the drives hold from before
    rcc = ctl.RCCController(design, target=design.home)
    monkeypatch.setattr(rcc.estimator, "update", _Boom(u.NoConvergence("injected", 0, 1.0)))
    rcc.step(sim)
    assert rcc.fault is not None and np.array_equal(sim.currents, np.zeros(6))


# ------------------------------------------------------------------ the tick state
def test_the_tick_state_follows_the_true_motion(design):
    """Encoder angles read at the middle of their count, the DKP pose and the
    estimated rates against the simulator's truth during a circle."""
    circle = ctl.trajectory.lead_in(design.home, ctl.trajectory.Circle(centre=design.home, radius=0.02,
                                                                       speed=0.08, turns=1))
    sim = Simulator(design)
    pc = ctl.PositionController(design, circle)
    res = 2 * math.pi / design.motor.encoder_counts
    worst_angle, worst_rate, worst_pos = 0.0, 0.0, 0.0
    for k in range(int(circle.duration / sim.dt)):
        pc.step(sim)
        s = pc.state
        worst_angle = max(worst_angle, np.abs(s.theta - sim.theta).max())
        if k > 200:
            worst_rate = max(worst_rate, np.abs(s.theta_dot - sim.theta_dot).max())
        worst_pos = max(worst_pos, np.abs(s.pose.translation - sim.platform_pose.translation).max())
        sim.advance()
    assert worst_angle <= 0.5 * res + 1e-12
    assert worst_rate < 0.1                                # rad/s, against motor rates of about 1.5 rad/s
    assert worst_pos < 4e-4                               # m: the DKP of quantised angles (1.5 mrad a count)


# ------------------------------------------------------------------ one period
def test_the_periods_must_agree(design):
    """The controller's dt against its QP, estimator and observer when built
    (InvalidInput naming each that disagrees), and against the robot at the
    first tick (the fault, with zero current: no pose was solved)."""
    with pytest.raises(u.InvalidInput, match=r"dt = 0.001 s, but qp.dt = 0.002 s, observer.dt = 0.0005 s"):
        ctl.RCCController(design, target=design.home, qp=ctl.TorqueQP(design, dt=2e-3),
                          observer=ctl.MomentumObserver(design, dt=5e-4))
    with pytest.raises(u.InvalidInput, match=r"estimator.dt = 0.002 s"):
        ctl.PositionController(design, ctl.trajectory.Dwell(design.home, 1.0),
                               estimator=ctl.StateEstimator(design, dt=2e-3))
    slow = ctl.RCCController(design, target=design.home, dt=2e-3, observer=ctl.MomentumObserver(design, dt=2e-3))
    assert slow.qp.dt == slow.estimator.dt == 2e-3            # the defaults take the controller's
    sim = Simulator(design)                                   # 1 ms
    sim.command_currents(np.full(6, 1.0))
    log = ctl.run(sim, slow, 0.1)
    assert len(log) == 1 and slow.fault.kind is u.InvalidInput
    assert "robot.dt = 0.001 s" in slow.fault.message and "dt = 0.002 s" in slow.fault.message
    assert np.array_equal(sim.currents, np.zeros(6))
    ok = ctl.run(Simulator(design, dt=2e-3), ctl.RCCController(design, target=design.home, dt=2e-3), 0.1)
    assert ok.fault is None and len(ok) == 50


# ------------------------------------------------------------------ shared models
def test_one_parse_and_one_feedforward_for_a_controlled_simulator(design, monkeypatch):
    """The simulator and a position controller share one ClosedLoopModel: the
    URDF is parsed once; the controller's law and estimator share one
    Feedforward; the run is the same, bit for bit, as with models of their own."""
    from urs6_pin.dynamics import ClosedLoopModel
    from urs6_pin.dynamics import feedforward as ff_module
    traj = ctl.trajectory.lead_in(design.home, ctl.trajectory.Circle(centre=design.home, radius=0.01, speed=0.05))
    alone = ctl.run(Simulator(design), ctl.PositionController(design, traj), 0.3)
    parses, feedforwards = [], []
    real_parse, real_init = pin.buildModelFromXML, ff_module.Feedforward.__init__
    monkeypatch.setattr(pin, "buildModelFromXML", lambda *a: parses.append(1) or real_parse(*a))
    monkeypatch.setattr(ff_module.Feedforward, "__init__",
                        lambda self, *a, **k: feedforwards.append(1) or real_init(self, *a, **k))
    clm = ClosedLoopModel(design)
    sim = Simulator(design, closed_loop=clm)
    pc = ctl.PositionController(design, traj, closed_loop=clm)
    assert len(parses) == 1 and len(feedforwards) == 1 and pc.estimator.feedforward.clm is clm
    shared = ctl.run(sim, pc, 0.3)
    assert shared.fault is None and np.array_equal(shared.true_pose, alone.true_pose)
    assert np.array_equal(shared.currents, alone.currents)


def test_unchanged_counts_keep_the_pose_without_a_solve(design):
    """Under a slowly varying push the estimator runs the warm DKP on every
    tick whose counts changed, and keeps the pose otherwise; what it keeps
    is what a fresh FastDKP gives at those angles from that pose, bit for bit
    (the pose, no Newton step, K and J)."""
    from urs6_pin.model.kinematics import FastDKP
    sim = Simulator(design)
    rcc = ctl.RCCController(design, target=design.home)
    est, calls = rcc.estimator, []
    solve = est.dkp.solve
    est.dkp.solve = lambda theta, guess: calls.append(1) or solve(theta, guess)
    fresh, counts, kept = FastDKP(design), None, 0
    for k in range(800):
        sim.external_wrench = np.array([1.5 * math.sin(6.0 * k * 1e-3), 1.0, 0.0, 0.0, 0.0, 0.01])
        before = len(calls)
        rcc.step(sim)
        s, solved = rcc.state, len(calls) > before
        if counts is None or not np.array_equal(counts, s.counts):
            assert solved, k
        if not solved:
            kept += 1
            pose = fresh.solve(s.theta, s.pose)
            assert fresh.iterations == 0 and np.array_equal(pose.homogeneous, s.pose.homogeneous)
            assert np.array_equal(fresh.J, s.J) and np.array_equal(fresh.k_diagonal(), s.K_diag)
        counts = s.counts.copy()
        sim.advance()
    assert rcc.fault is None and 100 < kept < 800 - 50, kept
