"""Homing: each motor's encoder zero from its mechanical end stop.

At power-up the incremental encoders read zero wherever the cranks are (``urs6_pin.sim.simulator``:
``encoder_zero``).  :func:`home` finds the *zero counts* (6,) int64, the counts each motor reads at theta
= 0, from the stop angles of the design (``limits.theta``, the lower one of each motor, rad), and drives
the robot home; ``HomedRobot(robot, zero)`` (:mod:`urs6_pin.calibration.encoders`) then reads the
design's theta.

The motion.  A single crank cannot travel to its stop with the others held: the loop blocks it or
crosses a singularity within some 20 deg.  The safe motion is the one gravity makes when the robot is
unpowered: all six cranks together down to their *lower* stops, along the straight joint-space path
between home and the stops (``theta(s) = s theta_lo``, the path the cold DKP follows).
:func:`homing_plan` checks it with the model once per design, before anything moves, and refuses with
:class:`~urs6_pin.exceptions.HomingError` what is not safe: at every point of the path (steps of at most
1 deg) the robot must be assembled (the DKP continues), regular (sigma_min of the dimensionless J and
min |K_ii| / (b_i h_i) at least ``regular``, det J of its home sign), clear of self-collision by
``clearance`` (coal, :class:`urs6_pin.collision.SelfCollisionChecker`), and gravity must pull every crank
towards its lower stop (so that the robot unpowered anywhere on the path falls onto its stops and rests
there, the state a guard that switches the drives off leaves it in).

The phases of :func:`home` (robot time; the defaults; ``k = counts_per_turn / (2 pi)``):

1. *Descent.*  Before homing the absolute angles are unknown, so the motion is checked in terms of what
   the encoders show.  Each motor follows a ramp down from where it powered up, at ``speed`` rad/s
   scaled by its stop angle (the six arrive together from anywhere on the path), with a joint PD whose
   torque is limited to ``[-push_torque, max gravity on the path + torque_margin]`` (Nm): the drive
   may brake against gravity, and push towards the stop with ``push_torque`` only.  *Contact* with a
   stop: the smoothed rate below ``contact_rate`` while the drive pushes (its torque at the push limit)
   for ``contact_time`` s; the motor then pushes with ``push_torque`` and waits for the others.
   Guards: a rate beyond ``rate_limit``; a crank that moves up (away from its stop) by more than
   ``travel_tolerance``; no contact within the time the full range takes.
2. *Travel check.*  On the path the cranks travel in proportion to their stop angles: a crank whose
   travel differs from that of the others by more than ``travel_tolerance`` (rad) stopped before its
   stop (an obstacle, a jammed joint) or did not start on the path: refused, naming it.
3. *On the stops.*  Pushing gently, the counts are averaged over ``average_time`` s (their mean must not
   drift between the window's halves by more than :data:`MOVED_COUNTS`); then the drives are switched off
   for ``rest_time`` s: a crank on its stop stays there (its mean count over the last ``average_time``
   within :data:`MOVED_COUNTS` of the pushed one), a crank held up by anything but its stop (an obstacle,
   a push on the platform) moves: refused, naming it.
4. *Zero.*  ``zero = round(mean counts on the stop - floor(theta_lo k))``: with the ideal encoder
   (counts = floor(theta k) + zero) this is exact on the stop, and the rounding absorbs encoder noise.
5. *Return.*  Along the checked path back to theta = 0 by :func:`urs6_pin.calibration.motion.move_joints`
   (joint PD + gravity feedforward, current-limited, guarded).

Every guard switches the drives off (zero currents) and raises HomingError naming the motors; the
robot's and the model's own errors are chained.  :func:`run_homing` returns a :class:`HomingResult`
(the zero, the travel, the times of the phases); :func:`home` returns its zero.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from tqdm import tqdm

from urs6_pin.calibration.encoders import RateEstimator
from urs6_pin.calibration.motion import DEFAULT_GAINS, MotionGains, legs_text, move_joints, switch_off
from urs6_pin.collision.self_collision import SelfCollisionChecker
from urs6_pin.conventions import GRAVITY_DOWN
from urs6_pin.dynamics.feedforward import Feedforward
from urs6_pin.exceptions import (
    HomingError,
    MotionError,
    NoConvergence,
    SingularConfiguration,
    UnreachablePose,
    Urs6Error,
)
from urs6_pin.inputs import finite_number
from urs6_pin.model.design import Design
from urs6_pin.model.kinematics import forward_kinematics, singularity_measures
from urs6_pin.robot import Robot

__all__ = ["HomingPlan", "HomingResult", "homing_plan", "home", "run_homing", "MOVED_COUNTS"]

MOVED_COUNTS = 1.5
"""A crank on its stop has moved when its mean count over a reading window changed by more than this
(counts): ten standard deviations of the mean of 25 readings with 0.5 counts of encoder noise."""


@dataclass(frozen=True, eq=False)
class HomingPlan:
    """The checked path of a design's homing (module docstring), from home (``s = 0``) to the lower stops
    (``s = 1``): ``s`` (n,); ``theta`` (n, 6) rad; ``poses`` (n,) platform poses (pin.SE3, base frame);
    ``gravity`` (n, 6) Nm, the motor torques that hold the robot against ``gravity_vector`` (m/s^2, base
    frame); ``clearance`` (n,) m, the smallest self-collision distance; ``sigma_min`` and ``k_min`` (n,),
    the regularity measures.  ``stops`` (6,) rad, the lower stop angles.  Built by :func:`homing_plan`."""
    design: Design
    stops: np.ndarray
    s: np.ndarray
    theta: np.ndarray
    poses: tuple
    gravity: np.ndarray
    clearance: np.ndarray
    sigma_min: np.ndarray
    k_min: np.ndarray
    gravity_vector: np.ndarray

    @property
    def gravity_range(self) -> tuple[np.ndarray, np.ndarray]:
        """(lowest, highest) holding torque (6,) of each motor along the path, Nm."""
        return self.gravity.min(0), self.gravity.max(0)

    @property
    def stop_pose(self) -> pin.SE3:
        """The platform pose with every crank on its lower stop."""
        return pin.SE3(self.poses[-1])


def homing_plan(design: Design, *, clearance: float = 1e-3, regular: float = 0.05, step: float = math.radians(1.0),
                gravity=GRAVITY_DOWN, hold_torque: float = 1e-3) -> HomingPlan:
    """Check the path of homing for ``design`` with the model (module docstring) and return it as a
    :class:`HomingPlan`; raise HomingError saying where and why it is not safe.  ``clearance`` m, the
    smallest self-collision distance allowed (a margin for the build errors); ``regular``, the smallest
    sigma_min and min |K_ii| / (b h) allowed; ``step`` rad, the largest motor step between checked points;
    ``gravity`` (3,) m/s^2, base frame; ``hold_torque`` Nm, the least torque with which gravity must pull
    each crank towards its lower stop."""
    clearance = finite_number(clearance, "clearance", nonnegative=True)
    regular = finite_number(regular, "regular", positive=True)
    step = finite_number(step, "step", positive=True)
    hold_torque = finite_number(hold_torque, "hold_torque", nonnegative=True)
    g_vec = np.array(gravity, dtype=float)
    stops = design.limits.theta[:, 0].copy()
    n = int(math.ceil(np.abs(stops).max() / step)) + 1
    s = np.linspace(0.0, 1.0, n)
    theta = s[:, None] * stops
    ff = Feedforward(design, gravity=g_vec)
    checker = SelfCollisionChecker(design)
    zeros = np.zeros(6)
    poses, grav = [], np.zeros((n, 6))
    dist, smin, kmin = np.zeros(n), np.zeros(n), np.zeros(n)
    home_sign = design.legs.home_det_sign
    pose = design.home
    for k in range(n):
        where = f"at theta = {math.degrees(theta[k].min()):.4g}..{math.degrees(theta[k].max()):.4g} deg"
        try:
            pose = forward_kinematics(design, theta[k], guess=pose)
            m = singularity_measures(design, pose, theta[k])
            grav[k] = ff.torques(pose, zeros, zeros, friction=False)
            report = checker.check(checker.q_from_pose(pose))
        except (NoConvergence, UnreachablePose, SingularConfiguration) as e:
            raise HomingError(f"homing path of {design.name} from home to the lower stops: no regular assembly "
                              f"{where} ({type(e).__name__}: {e}); the lower stops (limits.theta_deg) must lie within "
                              "the robot's assembled range") from e
        poses.append(pose)
        dist[k], smin[k], kmin[k] = report.min_distance, m.sigma_min, m.k_min
        if np.sign(m.det_J) != home_sign or m.sigma_min < regular or m.k_min < regular:
            raise HomingError(f"homing path of {design.name}: {where} the robot is near a singularity (sigma_min "
                              f"{m.sigma_min:.3g}, min |K_ii|/(b h) {m.k_min:.3g}, both must be >= {regular}, det J "
                              f"{m.det_J:.3g}); put the lower stops (limits.theta_deg) before it")
        if report.min_distance < clearance:
            a, b = report.pair
            raise HomingError(f"homing path of {design.name}: {where} {a} and {b} are {1e3 * report.min_distance:.3g} mm "
                              f"apart (at least {1e3 * clearance:.3g} mm wanted): the lower stops "
                              f"(limits.theta_deg, {np.degrees(stops).round(3).tolist()} deg) lie beyond a "
                              "self-collision, so the cranks cannot reach them (unpowered, the robot would fall "
                              "onto that collision); put the lower stops above "
                              f"{math.degrees(theta[max(k - 1, 0)].min()):.4g} deg")
    weak = np.flatnonzero(grav.min(0) < hold_torque)
    if len(weak):
        k = int(np.argmin(grav.min(1)))
        raise HomingError(f"homing path of {design.name}: gravity {g_vec.tolist()} m/s^2 does not pull "
                          f"{legs_text(weak)} towards the lower stops all the way (holding torque "
                          f"{grav[k].min():.3g} Nm at s = {s[k]:.2f}, at least {hold_torque:.3g} Nm wanted): "
                          "homing needs the base level, gravity along -z of the base", legs=weak)
    for a in (stops, s, theta, grav, dist, smin, kmin, g_vec):
        a.setflags(write=False)
    return HomingPlan(design=design, stops=stops, s=s, theta=theta, poses=tuple(poses), gravity=grav,
                      clearance=dist, sigma_min=smin, k_min=kmin, gravity_vector=g_vec)


@dataclass(frozen=True)
class HomingResult:
    """One homing: ``zero`` (6,) int64, the counts at theta = 0; ``counts_at_stop`` (6,), the mean counts
    read on the lower stops; ``travel`` (6,) rad, how far each crank went down to its stop; ``duration`` s
    of robot time, and its phases ``descent_time``, ``stop_time`` (push, average, unpowered rest) and
    ``return_time``; ``contact_time`` (6,) s, when each crank's contact was detected (from the start)."""
    zero: np.ndarray
    counts_at_stop: np.ndarray
    travel: np.ndarray
    duration: float
    descent_time: float
    stop_time: float
    return_time: float
    contact_time: np.ndarray


def _guarded(robot: Robot, currents: np.ndarray, what: str) -> None:
    """Command ``currents`` and advance one tick; a robot error becomes a HomingError (drives off)."""
    try:
        robot.command_currents(currents)
        robot.advance()
    except Urs6Error as e:
        switch_off(robot)
        raise HomingError(f"homing ({what}): the robot failed at t = {robot.time:.3f} s ({type(e).__name__}: {e})",
                          time=robot.time) from e


def _refuse(robot: Robot, message: str, legs=()) -> HomingError:
    switch_off(robot)
    return HomingError(message, legs=legs, time=robot.time)


def run_homing(robot: Robot, design: Design, *, plan: HomingPlan | None = None, speed: float = 0.3,
               push_torque: float = 0.05, torque_margin: float = 0.15, contact_rate: float = 0.02,
               contact_time: float = 0.05, travel_tolerance: float = 0.1, rate_limit: float | None = None,
               average_time: float = 0.05, rest_time: float = 0.2, return_home: bool = True,
               gains: MotionGains = DEFAULT_GAINS, progress: bool | None = None) -> HomingResult:
    """Home ``robot`` on the lower stops of ``design`` (module docstring) and return a :class:`HomingResult`.
    ``plan``: :func:`homing_plan` of ``design`` (checked here when None; pass it to home the same design
    again without checking it again).  ``speed`` rad/s, the descent's and the return's peak rate;
    ``push_torque`` Nm, how hard a drive may push towards a stop; ``torque_margin`` Nm above the largest
    gravity torque on the path, how hard it may brake; ``contact_rate`` rad/s and ``contact_time`` s, the
    contact test; ``travel_tolerance`` rad; ``rate_limit`` rad/s (default ``2 speed + 0.3``);
    ``average_time`` s, the reading on the stops; ``rest_time`` s unpowered on the stops;
    ``return_home=False`` leaves the robot on its stops, unpowered.  ``progress``: tqdm bars (None: on a
    terminal)."""
    if plan is None:
        plan = homing_plan(design)
    elif plan.design is not design:
        raise HomingError("run_homing: plan was made for another design (homing_plan(design))")
    speed = finite_number(speed, "speed", positive=True)
    push = finite_number(push_torque, "push_torque", positive=True)
    margin = finite_number(torque_margin, "torque_margin", positive=True)
    rate_limit = 2.0 * speed + 0.3 if rate_limit is None else finite_number(rate_limit, "rate_limit", positive=True)
    dt = robot.dt
    cpr = robot.counts_per_turn
    kt = design.motor.torque_constant
    stops = plan.stops
    reach = np.abs(stops)
    v = speed * reach / reach.max()                                # rad/s down, each motor
    _, g_high = plan.gravity_range
    tau_lo, tau_hi = -push, g_high + margin
    full = (design.limits.theta[:, 1] - design.limits.theta[:, 0]) / v
    timeout = float(full.max() * 1.25 + 1.0)
    n_contact = max(1, int(round(contact_time / dt)))
    t_start = robot.time
    est = RateEstimator(dt, cpr)
    c0 = np.asarray(robot.read_encoders(), dtype=np.int64)
    est.update(c0)
    rel0 = est.theta.copy()                                        # angles since power-up (zero = 0), rad
    contact = np.zeros(6, dtype=bool)
    contact_at = np.full(6, np.nan)
    travel = np.zeros(6)
    quiet = np.zeros(6, dtype=int)
    ref = np.zeros(6)
    bar = tqdm(total=round(timeout, 1), desc="homing: descent", unit="s robot time", leave=False,
               disable=None if progress is None else not progress)
    k = 0
    try:
        # ---------------------------------------------------------------- 1. descent
        while not contact.all():
            t = robot.time - t_start
            th = est.theta - rel0
            rate = est.smooth_rate
            fast = np.flatnonzero(np.abs(rate) > rate_limit)
            if len(fast):
                raise _refuse(robot, f"homing (descent): {legs_text(fast)} turning at {np.abs(rate[fast]).max():.3g} "
                                     f"rad/s, beyond the limit {rate_limit:.3g} rad/s: the robot is falling or pushed",
                              fast)
            up = np.flatnonzero(th > travel_tolerance)
            if len(up):
                raise _refuse(robot, f"homing (descent): {legs_text(up)} moved up (away from its lower stop) by "
                                     f"{th[up].max():.3g} rad while driven down: something lifts the platform or "
                                     "the crank", up)
            if t > timeout:
                late = np.flatnonzero(~contact)
                raise _refuse(robot, f"homing (descent): {legs_text(late)} did not reach a stop in {timeout:.3g} s "
                                     f"(travel so far {np.round(-th[late], 3).tolist()} rad)", late)
            ref = np.where(contact, ref, -v * t)
            tau = gains.kp * (ref - th) + gains.kd * (np.where(contact, 0.0, -v) - est.theta_dot)
            tau = np.clip(tau, tau_lo, tau_hi)
            pushing = tau <= tau_lo + 1e-12
            quiet = np.where(pushing & (np.abs(rate) < contact_rate), quiet + 1, 0)
            new = ~contact & (quiet >= n_contact)
            if new.any():
                contact |= new
                contact_at[new] = t
                travel[new] = -th[new]
            tau = np.where(contact, tau_lo, tau)
            _guarded(robot, tau / kt, "descent")
            est.update(robot.read_encoders())
            k += 1
            if k % 100 == 0:
                bar.update(round(min(100 * dt, max(0.0, timeout - bar.n)), 2))
        descent_time = robot.time - t_start
        bar.close()

        # ---------------------------------------------------------------- 2. travel check
        ratio = float(np.median(travel / reach))
        dev = travel - ratio * reach
        odd = np.flatnonzero(np.abs(dev) > travel_tolerance)
        if len(odd):
            others = np.setdiff1d(np.arange(6), odd)
            raise _refuse(robot, f"homing: {legs_text(odd)} came to rest after {np.round(travel[odd], 3).tolist()} rad, "
                                 f"the others after {np.round(travel[others], 3).tolist()} rad (tolerance "
                                 f"{travel_tolerance} rad): a crank stopped before its stop (an obstacle, a jammed "
                                 "joint) or the robot did not start near the path between home and the stops", odd)

        # ---------------------------------------------------------------- 3. on the stops
        t3 = robot.time
        n_avg = max(1, int(round(average_time / dt)))
        push_cmd = np.full(6, tau_lo / kt)
        for _ in range(n_avg):                                          # settle the push
            _guarded(robot, push_cmd, "pushing on the stops")
        counts = np.zeros((n_avg, 6))
        for j in range(n_avg):
            _guarded(robot, push_cmd, "pushing on the stops")
            counts[j] = robot.read_encoders()
        half = n_avg // 2
        drift = np.abs(counts[half:].mean(0) - counts[:max(half, 1)].mean(0))
        moving = np.flatnonzero(drift > MOVED_COUNTS)
        if len(moving):
            raise _refuse(robot, f"homing: {legs_text(moving)} moved by {drift[moving].max():.1f} counts (mean) "
                                 f"within {average_time} s while pushed onto its stop: not on a stop", moving)
        n_rest = max(n_avg, int(round(rest_time / dt)))
        rest = np.zeros((n_avg, 6))
        for j in range(n_rest):
            _guarded(robot, np.zeros(6), "resting unpowered on the stops")
            if j >= n_rest - n_avg:
                rest[j - (n_rest - n_avg)] = robot.read_encoders()
        moved = np.abs(rest.mean(0) - counts.mean(0))
        off = np.flatnonzero(moved > MOVED_COUNTS)
        if len(off):
            raise _refuse(robot, f"homing: {legs_text(off)} moved by {moved[off].max():.1f} counts (mean) when the "
                                 "drives were switched off on the stops: held up by something other than its stop (an "
                                 "obstacle, a push on the platform), not resting on it", off)
        stop_time = robot.time - t3

        # ---------------------------------------------------------------- 4. zero
        mean = counts.mean(0)
        k_cpr = cpr / (2.0 * math.pi)
        zero = np.round(mean - np.floor(stops * k_cpr)).astype(np.int64)
    finally:
        bar.close()

    # -------------------------------------------------------------------- 5. return
    t5 = robot.time
    if return_home:
        try:
            move_joints(robot, design, np.zeros(6), zero, speed, gains=gains, guess=plan.stop_pose,
                        gravity=plan.gravity_vector, progress=progress, description="homing: return")
        except MotionError as e:
            raise HomingError(f"homing (return to theta = 0 with zero {zero.tolist()}): {e}", legs=e.legs,
                              time=robot.time) from e
    zero.setflags(write=False)
    return HomingResult(zero=zero, counts_at_stop=mean, travel=travel, duration=robot.time - t_start,
                        descent_time=descent_time, stop_time=stop_time, return_time=robot.time - t5,
                        contact_time=contact_at)


def home(robot: Robot, design: Design, **options) -> np.ndarray:
    """The zero counts (6,) int64 of ``robot``: the counts each motor reads at theta = 0 of ``design``,
    found on its lower end stop; the robot is left at home (theta = 0), its drives holding it.  Options:
    those of :func:`run_homing`.  Raises HomingError (drives off) naming the motors on the first sign of
    trouble, or naming the design's problem before anything moves."""
    return run_homing(robot, design, **options).zero.copy()
