"""The QP limit layer (controllers.qp): limits are never exceeded, the demand
passes unchanged when nothing binds, the backends agree, the wrench objective
keeps direction, the i^2 t budget behaves as a drive's, the fallback is safe;
solving changes no state (only ``applied`` does), ``build_*`` is the QP the
tick solves, limits can be passed in.

Every limit is checked here independently of the package: currents and force
norms are recomputed from the torques and the jacobians, the i^2 t integrals
are integrated by the test itself, rates from consecutive answers.
"""
import math
import warnings

import numpy as np
import pinocchio as pin
import pytest
import qpsolvers
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import controllers as ctl
import urs6_pin
from controllers.qp import (
    Backend,
    BackendResult,
    Bounds,
    ForceLimit,
    Limit,
    ThermalLimit,
    TickData,
    TorqueQPStatus,
    TorqueRateLimit,
    WrenchTracking,
    covering_angle,
    default_limits,
    geodesic_directions,
    make_backend,
    stack_objectives,
)
from urs6_pin.model.design import DriveData

DET = dict(derandomize=True, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])
BACKENDS = ["daqp", "osqp", "proxqp", "qpsolvers:daqp", "qpsolvers:osqp", "qpsolvers:proxqp"]
V_BUS, R_WINDING = 48.0, 2.5      # a voltage limit that binds above ~15 rad/s at peak current

# qpsolvers converts dense matrices for OSQP and says so; not what these tests are about
pytestmark = pytest.mark.filterwarnings("ignore::UserWarning")


# ----------------------------------------------------------------- helpers
def random_pose(design, rng, radius=0.03, angle=0.26):
    """A pose near home: offset uniform in a ball (m), rotation up to ``angle`` (rad, 15 deg)."""
    u = rng.normal(size=3)
    p = design.home.translation + radius * rng.uniform() ** (1 / 3) * u / np.linalg.norm(u)
    a = rng.normal(size=3)
    R = pin.exp3(angle * rng.uniform() * a / np.linalg.norm(a)) @ design.home.rotation
    return pin.SE3(R, p)


def pose_jacobians(design, rng):
    pose = random_pose(design, rng)
    theta = urs6_pin.inverse_kinematics(design, pose)
    K, J = urs6_pin.jacobians(design, pose, theta)
    return pose, theta, (np.diag(K).copy(), J)


UNCONSTRAINED, OPTIMAL, FALLBACK = TorqueQPStatus.UNCONSTRAINED, TorqueQPStatus.OPTIMAL, TorqueQPStatus.FALLBACK


def tick(qp, r):
    """One tick of a controller: the answer ``r`` is applied (committed), and returned."""
    qp.applied(r.torques)
    return r


def actuation_wrench(jac, tau):
    """w = J^T K^-1 tau, written out again."""
    Kd, J = jac
    return J.T @ (tau / Kd)


def demand_torques(K_diag, J, w):
    """tau = K J^-T w by a generic solve (not the package's LAPACK call)."""
    return K_diag * np.linalg.solve(J.T, w)


class Budget:
    """The test's own i^2 t integral above the continuous current (A^2 s)."""

    def __init__(self, i_cont, i_peak, t_peak):
        self.ic2, self.limit = i_cont ** 2, (i_peak ** 2 - i_cont ** 2) * t_peak
        self.e = np.zeros(6)

    def add(self, i, dt):
        self.e = np.maximum(self.e + (i * i - self.ic2) * dt, 0.0)
        return self.e.max() <= self.limit * (1 + 1e-9)


def check_tick(design, r, prev, *, dt, jac=None, force_limit=None, theta_dot=None, voltage=False,
               rate_step=None, budgets=()):
    """Assert every limit at one tick's answer ``r`` (previous torques ``prev``)."""
    tau, kt = r.torques, design.motor.torque_constant
    assert tau.shape == (6,) and np.isfinite(tau).all()
    np.testing.assert_allclose(r.currents, tau / kt, rtol=1e-15, atol=0)
    i = tau / kt
    assert np.abs(tau).max() <= design.motor.peak_torque * (1 + 1e-12)
    assert np.abs(i).max() <= design.drive.peak_current * (1 + 1e-12)
    for b in budgets:
        assert b.add(i, dt), "an i^2 t budget was exceeded"
    if force_limit is not None:
        F = actuation_wrench(jac, tau)[:3]
        assert np.linalg.norm(F) <= force_limit * (1 + 1e-9), (np.linalg.norm(F), force_limit)
    if voltage:
        assert (R_WINDING * np.abs(i) + kt * np.abs(theta_dot)).max() <= V_BUS * (1 + 1e-12)
    if rate_step is not None and not r.rate_relaxed:
        assert np.abs(tau - prev).max() <= rate_step * (1 + 1e-9) + 1e-12
    if r.rate_relaxed:   # the rate yields only to a hard limit that moved past the previous torques
        assert np.abs(tau).max() <= np.abs(prev).max() + rate_step + 1e-12


# ------------------------------------------------- limits are never exceeded
TICKS = 30


@settings(max_examples=400, **DET)      # 400 episodes x 30 ticks = 12,000 demands
@given(seed=st.integers(0, 2 ** 32 - 1), objective=st.sampled_from(["torque", "wrench"]),
       force_limit=st.sampled_from([None, None, 8.0, 15.0, 40.0]), voltage=st.booleans(),
       weak_drive=st.booleans(), short_peak=st.booleans(), rate=st.sampled_from([None, 5000.0]))
def test_no_limit_is_ever_exceeded(design, seed, objective, force_limit, voltage, weak_drive, short_peak, rate):
    """Random episodes at a fixed pose: torque demands up to 10 Nm, wrenches
    0..200 N and up to 5 Nm (most of them infeasible), speeds up to 60 rad/s;
    short i^2 t budgets in half of them so that the fold-back is reached; the
    default rate limit (0.5 Nm per tick) or a loose one (5 Nm per tick) so that
    the other limits bind too."""
    rng = np.random.default_rng(seed)
    if weak_drive:   # a drive weaker than the motor, so its limits bind (12 A = 1.63 Nm)
        design = design.replace(drive=DriveData(continuous_current=5.0, peak_current=12.0))
    tp, fb = (0.02, 0.5) if short_peak else (2.0, 0.1)
    qp = ctl.TorqueQP(design, dt=1e-3, motor_peak_time=tp, drive_peak_time=tp, foldback=fb,
                      force_limit=force_limit, time_budget=math.inf, torque_rate=rate,
                      bus_voltage=V_BUS if voltage else None, winding_resistance=R_WINDING if voltage else None)
    step = qp.rate.step
    assert qp.motor_thermal.max_drop <= step and qp.drive_thermal.max_drop <= step
    mot, drv, kt = design.motor, design.drive, design.motor.torque_constant
    budgets = (Budget(mot.continuous_torque / kt, mot.peak_torque / kt, tp),
               Budget(drv.continuous_current, drv.peak_current, tp))
    pose, theta, jac = pose_jacobians(design, rng)
    prev = np.zeros(6)
    hold = None
    for _ in range(TICKS):
        theta_dot = rng.uniform(-60, 60, 6) * rng.uniform()
        if hold is not None and rng.uniform() < 0.6:
            demand = hold                                   # a held demand heats the motors
        elif objective == "torque":
            demand = rng.normal(size=6) * 10 ** rng.uniform(-2, 1)
        else:
            f = rng.normal(size=3)
            demand = np.concatenate([f / np.linalg.norm(f) * rng.uniform(0, 200) ** rng.uniform(0.5, 1),
                                     rng.normal(size=3) * 10 ** rng.uniform(-3, 0.7)])
        hold = demand
        if objective == "torque":
            r = qp.solve_torques(demand, theta_dot, jacobians=jac if force_limit else None)
        elif rng.uniform() < 0.5:
            r = qp.solve_wrench(demand, None, None, theta_dot, jacobians=jac)
        else:
            r = qp.solve_wrench(demand, pose, theta, theta_dot)
        qp.applied(r.torques)
        check_tick(design, r, prev, dt=1e-3, jac=jac, force_limit=force_limit, theta_dot=theta_dot,
                   voltage=voltage, rate_step=step, budgets=budgets)
        if r.rate_relaxed:   # the fold-back is slower than the rate: only voltage, or force after clipping
            assert voltage or force_limit, "only the voltage and force limits may move past the previous torques"
        assert not r.fallback, r.reason
        prev = r.torques


# ------------------------------------------------ nothing binds -> the demand
@settings(max_examples=150, **DET)
@given(seed=st.integers(0, 2 ** 32 - 1), force_limit=st.sampled_from([None, 40.0]))
def test_nothing_binds_gives_the_unconstrained_answer(design, seed, force_limit):
    rng = np.random.default_rng(seed)
    pose, theta, jac = pose_jacobians(design, rng)
    qp = ctl.TorqueQP(design, torque_rate=math.inf, force_limit=force_limit)
    tau_d = rng.uniform(-0.4, 0.4, 6)
    r = qp.solve_torques(tau_d, np.zeros(6), jacobians=jac)
    assert r.status is UNCONSTRAINED and not r.fallback and not r.saturated.any() and r.active == ()
    assert np.array_equal(r.torques, tau_d)
    w = np.concatenate([rng.normal(size=3) * 2.0, rng.normal(size=3) * 0.02])
    r = qp.solve_wrench(w, pose, theta, np.zeros(6))
    assert r.status is UNCONSTRAINED and r.reason == ""
    np.testing.assert_allclose(r.torques, demand_torques(*jac, w), rtol=0, atol=1e-9)
    np.testing.assert_allclose(actuation_wrench(jac, r.torques), w, rtol=0, atol=1e-9)


@pytest.mark.parametrize("solver", BACKENDS)
def test_qp_path_gives_the_unconstrained_answer_when_nothing_binds(design, solver):
    """The stacked QP itself (not the closed-form shortcut) on non-binding
    problems: the conditioning term and the scaling must not move the answer."""
    rng = np.random.default_rng(7)
    backend = make_backend(solver)
    wt = WrenchTracking(ctl.TorqueQP(design).wrench_objective.weights)
    lb, ub = np.full(6, -2.5), np.full(6, 2.5)
    for _ in range(30):
        _, _, (Kd, J) = pose_jacobians(design, rng)
        tick = TickData(1e-3)
        tick.K_diag, tick.J, tick.wrench_map = Kd, J, J.T / Kd
        tick.wrench_desired = np.concatenate([rng.normal(size=3) * 3.0, rng.normal(size=3) * 0.03])
        tau_u = demand_torques(Kd, J, tick.wrench_desired)
        assert np.abs(tau_u).max() < 2.5
        o = stack_objectives([wt], tick)
        G = geodesic_directions(1) @ tick.wrench_map[:3]
        r = backend.solve(ctl.qp.QPProblem(o.H, o.c, G, np.full(len(G), 100.0), lb, ub))
        assert r.ok, r.status
        np.testing.assert_allclose(r.x, tau_u, rtol=0, atol=1e-9)


# ------------------------------------------------------- backends agree
@settings(max_examples=120, **DET)
@given(seed=st.integers(0, 2 ** 32 - 1), objective=st.sampled_from(["torque", "wrench"]),
       force_limit=st.sampled_from([None, 10.0, 20.0]))
def test_backends_agree_on_binding_problems(design, seed, objective, force_limit):
    """Same state, same binding demands (two ticks, so the rate limit and a
    warm start are involved): every backend gives the same torques to 1e-6."""
    rng = np.random.default_rng(seed)
    pose, theta, jac = pose_jacobians(design, rng)
    if objective == "torque":
        demands = [rng.normal(size=6) * 3.0 for _ in range(2)]
    else:
        demands = [np.concatenate([rng.normal(size=3) * 60.0, rng.normal(size=3) * 1.0]) for _ in range(2)]
    answers = {}
    for solver in BACKENDS:
        qp = ctl.TorqueQP(design, solver=solver, force_limit=force_limit, torque_rate=1500.0, time_budget=math.inf)
        out = []
        for dmd in demands:
            if objective == "torque":
                r = tick(qp, qp.solve_torques(dmd, np.zeros(6), jacobians=jac))
            else:
                r = tick(qp, qp.solve_wrench(dmd, None, None, np.zeros(6), jacobians=jac))
            assert r.status in (OPTIMAL, UNCONSTRAINED), (solver, r.status, r.reason)
            out.append(r.torques)
        answers[solver] = np.array(out)
    ref = answers["daqp"]
    for solver, a in answers.items():
        np.testing.assert_allclose(a, ref, rtol=0, atol=1e-6, err_msg=solver)


# ----------------------------------------------- direction under saturation
def test_wrench_objective_keeps_direction_better_than_clipping(design):
    """Saturated wrench demands: the QP's wrench is closer to the demand in the
    weighted norm than per-motor clipping's (always: the clipped torques are
    feasible for the QP), and its mean cosine to the demand is higher."""
    rng = np.random.default_rng(11)
    qp = ctl.TorqueQP(design, torque_rate=math.inf, time_budget=math.inf)
    S = qp.wrench_objective.weights
    peak = design.motor.peak_torque
    cos_qp, cos_clip, n = [], [], 0
    while n < 400:
        _, _, jac = pose_jacobians(design, rng)
        f = rng.normal(size=3)
        w = np.concatenate([f / np.linalg.norm(f) * rng.uniform(30, 200), rng.normal(size=3) * rng.uniform(0, 3)])
        tau_u = demand_torques(*jac, w)
        if np.abs(tau_u).max() <= peak:
            continue
        n += 1
        qp.reset()
        r = qp.solve_wrench(w, None, None, np.zeros(6), jacobians=jac)
        assert r.status is OPTIMAL and "motor" in r.active and r.saturated.any()
        w_qp = actuation_wrench(jac, r.torques)
        w_clip = actuation_wrench(jac, np.clip(tau_u, -peak, peak))

        def err(v, w=w):
            return np.sqrt(((v - w) ** 2 * S).sum())

        def cos(v, w=w):
            return (v * w * S).sum() / np.sqrt((v * v * S).sum() * (w * w * S).sum())

        assert err(w_qp) <= err(w_clip) * (1 + 1e-9)
        cos_qp.append(cos(w_qp))
        cos_clip.append(cos(w_clip))
    assert np.mean(cos_qp) > np.mean(cos_clip) + 0.02, (np.mean(cos_qp), np.mean(cos_clip))


# ----------------------------------------------------------- i^2 t budget
def test_thermal_budget_peak_lasts_about_t_peak_then_continuous(design):
    """Hold 10 Nm on every motor: the peak (2.5 Nm) lasts 0.9 t_peak, the
    limit then falls smoothly to the continuous 1 Nm; the budget is never
    exceeded; 1 Nm is then allowed indefinitely; after cooling the peak is
    available again."""
    dt, tp = 1e-3, 2.0
    qp = ctl.TorqueQP(design, dt=dt, motor_peak_time=tp, time_budget=math.inf)
    mot, kt = design.motor, design.motor.torque_constant
    budget = Budget(mot.continuous_torque / kt, mot.peak_torque / kt, tp)
    demand = np.full(6, 10.0)
    tau = []
    prev = np.zeros(6)
    for k in range(int(4.0 / dt)):
        r = tick(qp, qp.solve_torques(demand))
        check_tick(design, r, prev, dt=dt, rate_step=qp.rate.step, budgets=(budget,))
        assert ("rate" if k < 4 else "motor") in r.active and r.saturated.all() and not r.fallback
        prev = r.torques
        tau.append(r.torques[0])
    tau = np.array(tau)
    t = np.arange(1, len(tau) + 1) * dt
    at_peak = t[tau >= mot.peak_torque - 1e-12]
    assert at_peak.max() == pytest.approx(0.9 * tp, abs=10 * dt)         # the peak lasts 0.9 t_peak
    assert np.all(np.diff(tau[t > 0.01]) <= 1e-12)                        # then only falls ...
    assert np.abs(np.diff(tau)).max() <= qp.rate.step                      # ... smoothly
    assert 1.2 < tau[int(tp / dt) - 1] < 2.5                               # still well above continuous at t_peak
    assert tau[-1] == pytest.approx(mot.continuous_torque, abs=1e-3)       # continuous after ~2 t_peak
    assert budget.e.max() >= 0.999 * budget.limit                          # the whole budget was usable
    for _ in range(5000):                                                  # continuous torque: indefinitely
        r = tick(qp, qp.solve_torques(np.full(6, mot.continuous_torque)))
        assert r.status is UNCONSTRAINED
        check_tick(design, r, prev, dt=dt, rate_step=qp.rate.step, budgets=(budget,))
        prev = r.torques
    for _ in range(1100):                                                  # 1.1 s at zero: 0.1 budget back
        r = tick(qp, qp.solve_torques(np.zeros(6)))
        budget.add(r.currents, dt)
    for _ in range(10):
        r = tick(qp, qp.solve_torques(demand))
    assert np.all(r.torques == mot.peak_torque)
    qp.reset()
    assert qp.motor_thermal.energy.max() == 0.0 and np.all(qp.previous_torques == 0)


def test_thermal_limits_validate_their_period(design):
    with pytest.raises(urs6_pin.InvalidInput, match="peak_time"):
        ctl.TorqueQP(design, motor_peak_time=0.005, foldback=0.1)     # dt 1 ms > 0.1 x 5 ms


# ------------------------------------------------------------- fallback
class FailingBackend(Backend):
    """Fails in one of three ways, to exercise the fallback."""
    name = "failing"

    def __init__(self, mode):
        self.mode = mode

    def _solve(self, problem):
        if self.mode == "raise":
            raise RuntimeError("solver crashed")
        if self.mode == "wrong":
            return BackendResult(problem.ub * 3.0 + 1.0, True, "optimal", 1)
        return BackendResult(None, False, "failed on purpose")

    def reset(self):
        pass


@settings(max_examples=100, **DET)
@given(seed=st.integers(0, 2 ** 32 - 1), mode=st.sampled_from(["fail", "raise", "wrong"]),
       objective=st.sampled_from(["torque", "wrench"]), force_limit=st.sampled_from([None, 12.0]),
       short_peak=st.booleans())
def test_fallback_respects_every_limit(design, seed, mode, objective, force_limit, short_peak):
    """A backend that fails, raises or answers beyond the limits: every tick
    still respects every limit; without a moving limit (long budget) the
    fallback is the farthest feasible point on the segment from the previous
    torques towards the demand."""
    rng = np.random.default_rng(seed)
    tp, fb = (0.02, 0.5) if short_peak else (2.0, 0.1)
    qp = ctl.TorqueQP(design, solver=FailingBackend(mode), force_limit=force_limit, motor_peak_time=tp,
                      drive_peak_time=tp, foldback=fb)
    mot, kt = design.motor, design.motor.torque_constant
    budgets = (Budget(mot.continuous_torque / kt, mot.peak_torque / kt, tp),)
    _, _, jac = pose_jacobians(design, rng)
    prev = np.zeros(6)
    for _ in range(20):
        if objective == "torque":
            tau_u = rng.normal(size=6) * 5.0
            r = tick(qp, qp.solve_torques(tau_u, jacobians=jac))
        else:
            w = np.concatenate([rng.normal(size=3) * 80.0, rng.normal(size=3)])
            r = tick(qp, qp.solve_wrench(w, jacobians=jac))
            tau_u = demand_torques(*jac, w)
        check_tick(design, r, prev, dt=1e-3, jac=jac, force_limit=force_limit, rate_step=qp.rate.step,
                   budgets=budgets)
        if r.status is not UNCONSTRAINED:
            assert r.fallback and r.status is FALLBACK and r.reason
        if r.status is not UNCONSTRAINED and not short_peak:
            # on the segment from the previous torques towards the demand, as far as a limit allows
            d = tau_u - prev
            s = float(d @ (r.torques - prev) / (d @ d))
            assert 0 <= s < 1
            np.testing.assert_allclose(r.torques, prev + s * d, atol=1e-9)
            assert r.active
        prev = r.torques


def test_late_answers_fall_back(design):
    """Every answer is later than 1 ps; DAQP's own time limit is lifted so the
    late check, not the solver, refuses it."""
    qp = ctl.TorqueQP(design, time_budget=1e-12, solver_options=dict(time_limit=10.0))
    r = tick(qp, qp.solve_torques(np.full(6, 0.3)))
    assert r.status is UNCONSTRAINED
    r = qp.solve_torques(np.full(6, 5.0))
    assert r.fallback and r.status is FALLBACK and r.reason == "late"
    assert np.allclose(r.torques, 0.3 + qp.rate.step)


# ------------------------------------------------ rate limit and moving limits
def test_rate_limit_yields_to_a_moved_hard_limit(design):
    """At the force limit at one pose, then at a pose where those torques
    give more force: the force limit holds, the rate limit is relaxed about
    the largest feasible scaling of the previous torques."""
    rng = np.random.default_rng(3)
    qp = ctl.TorqueQP(design, force_limit=10.0, torque_rate=5.0, time_budget=math.inf)      # 5 mNm per tick
    _, _, jac_a = pose_jacobians(design, rng)
    w = np.array([0.0, 0.0, 60.0, 0.0, 0.0, 0.0])
    for _ in range(200):
        r = tick(qp, qp.solve_wrench(w, jacobians=jac_a))
    assert "force" in r.active and not r.rate_relaxed
    prev = r.torques
    n, h = qp.force.directions, qp.force.h
    excess, jac_b = max(((n @ actuation_wrench(j, prev)[:3] / h).max(), j)
                        for j in (pose_jacobians(design, rng)[2] for _ in range(100)))
    assert excess > 1.05          # prev breaks the force polytope there by 5 %: more than 5 mNm on some motor
    r = qp.solve_wrench(w, jacobians=jac_b)
    check_tick(design, r, prev, dt=1e-3, jac=jac_b, force_limit=10.0, rate_step=qp.rate.step)
    assert r.rate_relaxed and not r.fallback


def test_voltage_limit_uses_theta_dot(design):
    qp = ctl.TorqueQP(design, bus_voltage=V_BUS, winding_resistance=R_WINDING, time_budget=math.inf)
    kt = design.motor.torque_constant
    for _ in range(5):
        r = tick(qp, qp.solve_torques(np.full(6, 2.0), np.zeros(6)))
    assert r.status is UNCONSTRAINED
    theta_dot = np.array([0, 100, 200, 300, 400, -100.0])
    r = qp.solve_torques(np.full(6, 2.0), theta_dot)
    allowed = np.maximum(V_BUS - kt * np.abs(theta_dot), 0) / R_WINDING * kt
    np.testing.assert_allclose(r.torques, np.minimum(2.0, allowed), atol=1e-12)
    assert "voltage" in r.active and r.rate_relaxed
    with pytest.raises(urs6_pin.InvalidInput, match="theta_dot"):
        qp.solve_torques(np.zeros(6))


# ------------------------------------------------ collaborative force polytope
@pytest.mark.parametrize("level", [0, 1, 2])
def test_force_directions_cover_the_sphere_to_alpha(level):
    """Every unit vector is within alpha of a direction (and alpha is tight);
    so n_k . F <= F_max cos(alpha) keeps |F| <= F_max, and reaches it."""
    n = geodesic_directions(level)
    alpha = covering_angle(n)
    u = np.random.default_rng(level).normal(size=(50_000, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    nearest = np.arccos(np.clip((u @ n.T).max(1), -1, 1))
    assert nearest.max() <= alpha + 1e-12
    assert nearest.max() >= 0.95 * alpha
    F_max = 15.0
    reach = F_max * math.cos(alpha) / (u @ n.T).max(1)      # |F| on the polytope's boundary along u
    assert reach.max() <= F_max * (1 + 1e-12) and reach.max() >= 0.99 * F_max
    assert reach.min() >= F_max * math.cos(alpha) * (1 - 1e-12)


def test_default_force_directions():
    fl = ctl.qp.ForceLimit(15.0)
    assert len(fl.directions) == 42 and math.degrees(fl.alpha) == pytest.approx(20.905, abs=1e-3)
    with pytest.raises(urs6_pin.InvalidInput):
        covering_angle(np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, 1], [0.6, 0.8, 0]]))


# ------------------------------------------------------------- interface
def test_inputs_are_checked(design):
    qp = ctl.TorqueQP(design, force_limit=15.0)
    with pytest.raises(urs6_pin.InvalidInput, match="jacobians"):
        qp.solve_torques(np.zeros(6))
    with pytest.raises(urs6_pin.InvalidInput, match="finite"):
        ctl.TorqueQP(design).solve_torques([0, 0, np.nan, 0, 0, 0])
    with pytest.raises(urs6_pin.InvalidInput, match="shape"):
        ctl.TorqueQP(design).solve_torques(np.zeros(5))
    with pytest.raises(urs6_pin.InvalidInput, match="pose"):
        ctl.TorqueQP(design).solve_wrench(np.zeros(6))
    with pytest.raises(urs6_pin.InvalidInput, match="unknown solver"):
        ctl.TorqueQP(design, solver="nope")
    with pytest.raises(urs6_pin.InvalidInput, match="both"):
        ctl.TorqueQP(design, bus_voltage=48.0)


def test_result_owns_its_arrays(design):
    qp = ctl.TorqueQP(design, torque_rate=math.inf)
    tau = np.full(6, 0.2)
    r = qp.solve_torques(tau)
    tau[:] = 9.0
    qp.applied(r.torques)
    r.torques[:] = 9.0
    assert np.all(qp.previous_torques == 0.2)


def test_solve_wrench_from_pose_matches_precomputed_jacobians(design):
    rng = np.random.default_rng(5)
    pose, theta, jac = pose_jacobians(design, rng)
    w = np.array([30.0, -10.0, 50.0, 0.3, -0.2, 0.1])
    # no time budget: on a loaded machine one of the two answers could come late and fall back
    a = ctl.TorqueQP(design, time_budget=math.inf).solve_wrench(w, pose, theta, np.zeros(6))
    b = ctl.TorqueQP(design, time_budget=math.inf).solve_wrench(w, None, None, np.zeros(6), jacobians=jac)
    assert np.array_equal(a.torques, b.torques) and a.status == b.status


def test_no_warnings_on_the_default_path(design):
    qp = ctl.TorqueQP(design)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for k in range(50):
            tick(qp, qp.solve_torques(np.full(6, 3.0 * (-1) ** (k // 10))))


# ------------------------------------------------ solving is pure; applied commits
def test_a_solve_changes_no_state_and_applied_commits_the_tick(design):
    """Hot motors (short budgets) under a demand the rate and the fold-back
    limit: two solves in a row without applied give the same answer; the
    previous torques and the i^2 t budgets move only on applied, by what was
    applied (the budget integrated here independently)."""
    dt, tp, fb = 1e-3, 0.02, 0.5
    qp = ctl.TorqueQP(design, motor_peak_time=tp, drive_peak_time=tp, foldback=fb, time_budget=math.inf)
    mot, kt = design.motor, design.motor.torque_constant
    budget = Budget(mot.continuous_torque / kt, mot.peak_torque / kt, tp)
    demand = np.full(6, 10.0)
    for k in range(30):                      # up to the peak (5 rate steps), 10 ticks there, then the fold-back
        r = qp.solve_torques(demand)
        again = qp.solve_torques(demand)
        assert np.array_equal(r.torques, again.torques) and r.status is again.status is OPTIMAL
        energy, prev = qp.motor_thermal.energy.copy(), qp.previous_torques
        assert np.array_equal(qp.motor_thermal.energy, energy) and np.array_equal(qp.previous_torques, prev)
        qp.applied(r.torques)
        budget.add(r.currents, dt)
        np.testing.assert_allclose(qp.motor_thermal.energy, budget.e, rtol=1e-12, atol=1e-15)
        assert np.array_equal(qp.previous_torques, r.torques)
        if k >= 5:
            assert budget.e.min() > 0                       # the budget is being used: the solve reads it
    assert 1.0 < r.torques[0] < mot.peak_torque             # folding back: the state did reach the answer
    # applying something else than the answer: that is what counts
    qp.applied(np.zeros(6))
    assert np.array_equal(qp.previous_torques, np.zeros(6))
    r0 = qp.solve_torques(demand)
    np.testing.assert_allclose(r0.torques, qp.rate.step, rtol=1e-12)      # one rate step from zero
    with pytest.raises(urs6_pin.InvalidInput, match="torques"):
        qp.applied(np.full(5, 0.1))
    with pytest.raises(urs6_pin.InvalidInput, match="finite"):
        qp.applied(np.full(6, np.nan))


def test_the_readme_snippet_inspects_without_using_up_anything(design):
    """The README's call, twice: the 15 N force limit binds before the first
    rate step from zero, both times, and nothing was committed."""
    qp = ctl.TorqueQP(design, solver="daqp", force_limit=15.0, time_budget=math.inf)   # never late, under any load
    jac = urs6_pin.jacobians_diag(design, design.home)
    a = qp.solve_torques(np.full(6, 4.0), np.zeros(6), jacobians=jac)
    b = qp.solve_torques(np.full(6, 4.0), np.zeros(6), jacobians=jac)
    assert a.active == ("force",) and np.array_equal(a.torques, b.torques)
    F = actuation_wrench(jac, a.torques)[:3]
    assert np.linalg.norm(F) <= 15.0 * (1 + 1e-9) and np.abs(a.torques).max() < qp.rate.step
    assert np.all(qp.previous_torques == 0) and qp.motor_thermal.energy.max() == 0


@pytest.mark.parametrize("objective", ["torque", "wrench"])
@pytest.mark.parametrize("solver", ["daqp", "proxqp"])
def test_build_is_the_qp_the_tick_solves(design, objective, solver):
    """A binding tick (force limit and rate interval about applied torques):
    the problem build_* returns, solved by qpsolvers.solve_problem, gives the
    torques solve_* returns; its bounds hold the rate interval about the
    previous torques (checked against them here) and it changes no state."""
    rng = np.random.default_rng(21)
    _, _, jac = pose_jacobians(design, rng)
    qp = ctl.TorqueQP(design, force_limit=12.0, time_budget=math.inf)
    prev = np.array([0.3, -0.2, 0.1, 0.25, -0.3, 0.05])
    qp.applied(prev)
    if objective == "torque":
        demand = np.array([2.0, -1.5, 1.0, 2.0, -2.0, 0.5])
        r = qp.solve_torques(demand, jacobians=jac)
        problem = qp.build_torques(demand, jacobians=jac)
    else:
        demand = np.array([60.0, -20.0, 40.0, 0.2, -0.1, 0.3])
        r = qp.solve_wrench(demand, jacobians=jac)
        problem = qp.build_wrench(demand, jacobians=jac)
    assert r.status is OPTIMAL and "force" in r.active
    assert isinstance(problem, qpsolvers.Problem)
    assert (problem.lb >= prev - qp.rate.step - 1e-15).all() and (problem.ub <= prev + qp.rate.step + 1e-15).all()
    assert np.array_equal(problem.lb, np.maximum(-design.motor.peak_torque, prev - qp.rate.step))
    assert problem.G.shape == (42, 6) and (problem.h > 0).all()
    sol = qpsolvers.solve_problem(problem, solver=solver, **ctl.qp.solvers.QPSOLVERS_OPTIONS[solver])
    assert sol.found
    np.testing.assert_allclose(sol.x, r.torques, rtol=0, atol=1e-6)
    F = actuation_wrench(jac, sol.x)[:3]
    assert np.linalg.norm(F) <= 12.0 * (1 + 1e-6)
    assert np.array_equal(qp.previous_torques, prev)


# ------------------------------------------------ limits passed in
class MotorZeroBox(Limit):
    """A new limit as a small class: motor 0 within +-0.3 Nm."""
    name = "motor 0 box"

    def bounds(self, tick):
        lb, ub = np.full(6, -np.inf), np.full(6, np.inf)
        lb[0], ub[0] = -0.3, 0.3
        return Bounds(lb, ub)


def test_limits_can_be_passed_in(design):
    """limits=default_limits(...) is the default; a set without the rate
    limit jumps at once; a new Limit class is honoured and reported;
    keywords and limits= together, a duplicate name, a limit built for
    another dt or a non-Limit are errors naming the problem."""
    rng = np.random.default_rng(4)
    _, _, jac = pose_jacobians(design, rng)
    demand = np.array([2.0, -1.0, 0.5, 1.5, -2.0, 0.7])
    a = ctl.TorqueQP(design, force_limit=15.0, time_budget=math.inf)
    b = ctl.TorqueQP(design, limits=default_limits(design, force_limit=15.0), time_budget=math.inf)
    assert [type(x) for x in b.limits] == [ThermalLimit, ThermalLimit, ForceLimit, TorqueRateLimit]
    for _ in range(5):
        ra, rb = tick(a, a.solve_torques(demand, jacobians=jac)), tick(b, b.solve_torques(demand, jacobians=jac))
        assert np.array_equal(ra.torques, rb.torques) and ra.active == rb.active
    kt = design.motor.torque_constant
    no_rate = ctl.TorqueQP(design, limits=[ThermalLimit("motor", 1.0, 2.5, 2.0, kt, 1e-3), MotorZeroBox()],
                           time_budget=math.inf)
    assert no_rate.rate is None and no_rate.force is None and no_rate.drive_thermal is None
    r = no_rate.solve_torques(demand)                       # from zero, no rate limit: all at once
    np.testing.assert_array_equal(r.torques, np.r_[0.3, demand[1:]])
    assert r.active == ("motor 0 box",) and r.saturated[0] and not r.saturated[1:].any()
    with pytest.raises(urs6_pin.InvalidInput, match="not both.*force_limit"):
        ctl.TorqueQP(design, limits=default_limits(design), force_limit=10.0)
    with pytest.raises(urs6_pin.InvalidInput, match="two limits are named 'motor'"):
        ctl.TorqueQP(design, limits=default_limits(design)[:1] * 2)
    with pytest.raises(urs6_pin.InvalidInput, match="'rate' limit was built for dt = 0.002 s.*dt = 0.001 s"):
        ctl.TorqueQP(design, limits=[TorqueRateLimit(500.0, 2e-3)])
    with pytest.raises(urs6_pin.InvalidInput, match="Limit objects"):
        ctl.TorqueQP(design, limits=[(-1.0, 1.0)])
    with pytest.raises(urs6_pin.InvalidInput, match="force limit needs the platform's jacobians"):
        ctl.TorqueQP(design, limits=[ForceLimit(10.0)]).solve_torques(np.zeros(6))
