"""The whole scenario of the paper on the simulator (sec. 7.3, 8, 9): the
operator brings the robot near the task on the passive arm, vision guides the
peg over the hole, an RCC spiral search inserts it.  What ``urs6 demo`` runs.

The scene (:func:`controllers.scenarios.vision_scene.default_scene`): the robot on its
side, a fixed camera, the marker on the platform, the hole block fixed in the
world.  The task was taught once as a person would: the marker pose in the
camera frame that puts the peg ``gap`` (3 mm) short of the hole, on its axis
(the image centre at 0.55 m).

Phases (each ends on what the robot can know: vision and encoders)

1. *operator*: the base moves on the passive arm from where the operator
   picked the robot up to near the task (:data:`OPERATOR_WAYPOINTS`, two
   minimum-jerk segments, 2.4 s, translations of up to 11 cm and a rotation
   of 15 deg about the arm's axis, parallel to the tool axis); the robot
   holds home (the vision-guided controller is not engaged; vision runs);
2. *approach*: engaged, the vision-guided controller
   (:class:`~controllers.vision_guided.VisionGuidedController`) brings the
   marker to its taught pose; the phase ends when the last 5 packets all saw
   the marker within ``settle_error`` (1.5 mm) of its target and the
   generator moves slower than ``settle_speed`` (5 mm/s: at rest, the vision
   target still jitters by a few tenths of a millimetre, the encoders'
   quantisation seen through the DKP, and the generator follows it);
3. *insertion*: an RCC controller (:class:`~controllers.rcc.RCCController`,
   the paper's gains, centre of compliance 15 cm beyond the effector along
   the tool axis, damping at the centre; the same state estimator and limit
   layer, so the switch is smooth) pushes the peg along the tool axis onto
   the block (``gap`` + ``push_depth``) and follows an Archimedean spiral
   (pitch 2 mm, 1 cm/s, out to 9 mm) from where vision left it.  The
   operator's final rotation differs from the taught one by 3 deg, so the
   constant-orientation vision target leaves the peg ~3.8 mm (the marker's
   73 mm lever times 3 deg) off the hole, beyond what the chamfer catches
   (1.7 mm): the search finds it.  The phase
   ends when the encoders (DKP) show the platform advanced ``gap`` +
   ``success_depth`` along the tool axis (the peg went in); the spiral then
   stops (the target keeps its depth, ``push_depth`` past the face, and takes
   the platform's place across the axis) for ``dwell`` (0.3 s).

Success (the simulator's truth): the peg tip at least ``success_depth``
(4 mm) inside the hole and within its radius of its axis.  Deterministic for
a seed (the renderer's noise, the spiral's start angle): vision runs in its
own process in lockstep (:mod:`urs6_pin.sim.vision_process`).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from controllers import trajectory as tr
from controllers.base import Fault
from controllers.observer import MomentumObserver
from controllers.rcc import Compliance, RCCController
from controllers.runner import RunLog, RunRecorder
from controllers.scenarios.peg_in_hole import SEARCH_DAMPING, SEARCH_STIFFNESS, PegInHoleTrial, figure_14, peg_tip
from controllers.scenarios.vision_scene import OperatorMotion, VisionScene, base_gravity, block_contact, default_scene
from controllers.state import StateEstimator
from controllers.vision_guided import VisionGuidedController
from urs6_pin.calibration.encoders import HomedRobot
from urs6_pin.exceptions import InvalidInput
from urs6_pin.model.design import Design
from urs6_pin.sim import BaseMotion, Simulator
from urs6_pin.sim.contact import HoleBlock
from urs6_pin.sim.vision_process import SimulatedVision
from urs6_pin.vision.frames import marker_on_platform

__all__ = ["DemoSettings", "DemoResult", "run_demo", "OPERATOR_WAYPOINTS", "summary_lines", "write_plots",
           "write_replay", "draw_scene", "operator_end_pose", "block_gap", "PHASES", "PHASE_TITLES", "LOG_EXTRAS"]

PHASES = ("operator", "approach", "insertion")
PHASE_TITLES = {"operator": "operator brings the base near the task", "approach": "vision-guided approach",
                "insertion": "RCC spiral search and insertion"}
#: (time s, translation m (world), angle about the arm axis rad) of the operator's motion
OPERATOR_WAYPOINTS = ((0.0, (-0.06, 0.04, -0.11), math.radians(-12.0)),
                      (1.3, (-0.025, 0.015, -0.045), math.radians(-3.0)),
                      (2.4, (-0.015, 0.01, -0.015), math.radians(3.0)))
REPLAY_FPS = 30.0
#: the demo's own arrays in its run log's ``extra`` (one row a tick): ``phase`` (index in :data:`PHASES`),
#: ``error`` (3,) m the true marker position minus its target (camera frame), ``vision_target`` (3,) m the
#: vision-guided controller's clamped target of P (base frame; NaN before its first packet),
#: ``measured_error`` m the marker error vision measured last, ``qp_saturated`` (the limit layer held a motor
#: at its torque or current limit), ``qp_rate`` (at the torque-rate limit only), ``drive_saturated`` (bool),
#: ``impedance_wrench`` (6,) the RCC's (zero before the insertion), ``tip`` (3,) m the peg tip (base frame)
LOG_EXTRAS = ("phase", "error", "vision_target", "measured_error", "qp_saturated", "qp_rate", "drive_saturated",
              "impedance_wrench", "tip")


@dataclass(frozen=True)
class DemoSettings:
    """The scenario's parameters (SI; see the module docstring)."""
    seed: int = 0
    max_speed: float = 0.05
    max_acceleration: float = 0.25
    max_jerk: float = 2.5
    settle_error: float = 0.0015
    settle_packets: int = 5
    settle_speed: float = 0.005
    approach_timeout: float = 5.0
    centre_offset: float = 0.15
    stiffness: tuple = SEARCH_STIFFNESS
    damping: tuple = SEARCH_DAMPING
    push_depth: float = 0.006
    push_speed: float = 0.02
    pitch: float = 0.002
    spiral_speed: float = 0.01
    spiral_radius: float = 0.009
    success_depth: float = 0.004
    insertion_timeout: float = 8.0
    dwell: float = 0.3
    friction: float = 0.3
    substeps: int = 4
    vision_mode: str = "process"


@dataclass
class DemoResult:
    """What a demo run did.  ``success`` (truth, module docstring), ``message`` (one line when it failed);
    ``phases`` ``{name: (t_start, t_end)}`` s; ``insertion_time`` (s, when the encoders saw the peg go in; NaN if
    not); ``tip_depth`` and ``tip_radial`` (m, the peg tip in the hole's frame at the end); ``marker_error`` (m,
    true, camera frame, at the end of the approach) and ``measured_marker_error`` (what vision saw then);
    ``peak_torque`` (Nm), ``peak_current`` (A); ticks with a limit hit: ``qp_saturation`` (the limit layer held a
    motor at its torque or current limit), ``qp_rate`` (at the torque-rate limit only), ``drive_saturation`` (the
    drive clipped a current), ``stop_ticks`` (a motor touched an end stop); ``fault``; ``link`` (the receiver's
    counters), ``worker`` (vision worker times); ``peak_contact_force`` (N); ``log``: the run's
    :class:`~controllers.runner.RunLog` (one row a tick: the controller's and the simulator's poses, torques,
    currents, the contact as ``true_wrench``..., and the demo's own arrays :data:`LOG_EXTRAS` in ``extra``);
    ``insertion_log``: its insertion phase, with the extras :func:`controllers.scenarios.peg_in_hole.figure_14`
    reads; ``wall_s`` the run's wall time."""
    success: bool
    message: str
    phases: dict
    insertion_time: float
    tip_depth: float
    tip_radial: float
    marker_error: float
    measured_marker_error: float
    peak_torque: float
    peak_current: float
    qp_saturation: int
    qp_rate: int
    drive_saturation: int
    stop_ticks: int
    fault: Fault | None
    link: dict
    worker: dict
    peak_contact_force: float
    log: RunLog
    settings: DemoSettings
    scene: VisionScene
    insertion_log: RunLog | None = None
    wall_s: float = 0.0
    vision_pid: int | None = None


class _Shifted:
    """A trajectory started at robot time ``t0``."""

    def __init__(self, trajectory, t0: float):
        self.trajectory, self.t0 = trajectory, float(t0)
        self.duration = trajectory.duration

    def sample(self, t: float):
        return self.trajectory.sample(t - self.t0)


def run_demo(design: Design, settings: DemoSettings = DemoSettings(), *, plant: Design | None = None,
             encoder_zero=None, zero=None, on_phase=None, on_frame=None) -> DemoResult:
    """Run the scenario (module docstring) with the controllers on ``design``.  ``on_phase(name, t)`` is
    called when a phase starts (and with ``"done"`` at the end); ``on_frame(t, platform_pose, frames)`` at
    ``REPLAY_FPS`` of simulated time (a live viewer).  Never raises for a failure of the task: ``success``
    False and ``message`` say it.

    The robot as built (:mod:`controllers.scenarios.as_built`): ``plant`` is the design the simulator runs
    (default ``design``: the robot is its model); the scene (camera, taught marker pose, hole block) is
    the plant's, the world the task was taught in.  ``encoder_zero`` goes to the simulator (None: zeroed at
    home; six counts: a robot powered up before, still powered); with ``zero`` (six counts, from homing)
    the controllers see ``HomedRobot(sim, zero)``.  The controllers' marker on the platform is ``design``'s
    (``marker_on_platform(design)``); the truth (success, the marker error) is the plant's."""
    s = settings
    if s.vision_mode not in ("process", "inprocess"):
        raise InvalidInput(f"vision_mode must be 'process' or 'inprocess', got {s.vision_mode!r}")
    wall0 = time.perf_counter()
    rng = np.random.default_rng(s.seed)
    plant = design if plant is None else plant
    scene = default_scene(plant, block=True)
    operator = OperatorMotion(OPERATOR_WAYPOINTS, reference=scene.reference_base)
    base = BaseMotion(pose=operator.pose)
    contact = block_contact(scene, friction=s.friction)
    sim = Simulator(plant, dt=1e-3, substeps=s.substeps, world_gravity=scene.world_gravity, base_motion=base,
                    environment=[contact], seed=int(rng.integers(1 << 31)), encoder_zero=encoder_zero)
    robot = sim if zero is None else HomedRobot(sim, zero)
    T_P_M = marker_on_platform(design)               # the controllers' (the scene's is the plant's)
    total = operator.end_time + s.approach_timeout + s.insertion_timeout + s.dwell + 0.1
    rec = RunRecorder(int(round(total / sim.dt)), sim, LOG_EXTRAS)
    block = scene.block
    home_R = design.home.rotation
    z_tool = home_R[:, 2]
    phases: dict = {}
    every = int(round(1.0 / (REPLAY_FPS * sim.dt)))
    result_fields = dict(insertion_time=math.nan, marker_error=math.nan, measured_marker_error=math.nan)
    message = ""
    vision_pid = None
    with SimulatedVision(scene.camera_config(seed=s.seed), mode=s.vision_mode) as vision:
        vision_pid = vision.pid
        estimator = StateEstimator(design, gravity=base_gravity(base, scene.world_gravity))
        vgc = VisionGuidedController(design, vision.receiver, scene.marker_target, marker_pose=T_P_M,
                                     max_speed=s.max_speed, max_acceleration=s.max_acceleration,
                                     max_jerk=s.max_jerk, estimator=estimator, engaged=False)
        compliance = Compliance.along_tool(s.centre_offset, stiffness=s.stiffness, damping=s.damping)
        rcc = RCCController(design, design.home, compliance, estimator=estimator, qp=vgc.qp,
                            observer=MomentumObserver(design, gain=40.0))
        ctl, phase = vgc, "operator"
        phases[phase] = [0.0, math.nan]
        if on_phase:
            on_phase(phase, 0.0)
        seen: list = []                 # measured errors of the packets since the approach began
        last_used = 0
        start = pushed = None
        t_in = math.nan
        error = None                    # the marker error of the last tick
        k = 0
        while k < rec.n:
            t = sim.time
            # ---- the sequencer: phase changes on what the robot knows
            if phase == "operator" and t >= operator.end_time:
                phase = _next(phases, "approach", t, on_phase)
                vgc.engage()
            elif phase == "approach":
                if vgc.packets_used > last_used:
                    seen.append(vgc.measured_error)
                    last_used = vgc.packets_used
                at_rest = float(np.linalg.norm(vgc.generator.velocity)) < s.settle_speed
                if len(seen) >= s.settle_packets and max(seen[-s.settle_packets:]) < s.settle_error and at_rest:
                    result_fields["marker_error"] = float(np.linalg.norm(error))
                    result_fields["measured_marker_error"] = float(seen[-1])
                    phase = _next(phases, "insertion", t, on_phase)
                    start = pin.SE3(home_R, vgc.generator.position.copy())
                    pushed = pin.SE3(home_R, start.translation + (block_gap(scene) + s.push_depth) * z_tool)
                    spiral = tr.Spiral(pushed, pitch=s.pitch, speed=s.spiral_speed, max_radius=s.spiral_radius,
                                       start_angle=float(rng.uniform(0.0, 2.0 * math.pi)))
                    rcc.target = _Shifted(tr.Sequence([tr.MinimumJerk(start, pushed, max_speed=s.push_speed),
                                                       spiral]), t)
                    ctl = rcc
                    t_phase = t
                elif t - phases["approach"][0] > s.approach_timeout:
                    message = f"the vision-guided approach did not settle within {s.approach_timeout:g} s"
                    break
            elif phase == "insertion":
                if math.isnan(t_in):
                    progress = float((estimator.state.pose.translation - start.translation) @ z_tool)
                    if progress > block_gap(scene) + s.success_depth:
                        t_in = t
                        result_fields["insertion_time"] = t
                        here = estimator.state.pose.translation
                        # stop the search, keep the push: the target's depth, the platform's place across the axis
                        rcc.target = pin.SE3(home_R, here + float((pushed.translation - here) @ z_tool) * z_tool)
                    elif t - t_phase > s.insertion_timeout:
                        message = f"the spiral search did not insert the peg within {s.insertion_timeout:g} s"
                        break
                elif t - t_in >= s.dwell:
                    break
            # ---- the tick
            vision.on_tick(k, t, lambda: scene.marker_in_camera(sim.base_pose, sim.platform_pose))
            ctl.step(robot)
            if ctl is rcc:                  # vision still watches: keep the link drained, log what it sees
                sample = vision.receiver.poll(t)
                if sample is not None and sample.visible:
                    vgc.measured_error = float(np.linalg.norm(sample.pose.translation
                                                              - scene.marker_target.translation))
            error = scene.marker_error(sim.base_pose, sim.platform_pose)
            rec.record(sim, ctl, _log_row(PHASES.index(phase), error, sim, ctl, vgc, rcc, design))
            if on_frame and k % every == 0:
                d_now = ctl.desired_pose_now
                on_frame(t, sim.platform_pose, {"target": sim.platform_pose if d_now is None else d_now})
            k += 1
            if ctl.fault is not None:
                message = f"controller fault: {ctl.fault}"
                break
            sim.advance()
        link = vision.receiver.counters.as_dict()
    t_end = float(sim.time)
    phases[phase][1] = t_end
    if on_phase:
        on_phase("done", t_end)
    log = rec.log(ctl.fault)
    x = log.extra
    worker = vision.worker_stats.summary() if vision.worker_stats else {}
    # the truth: the tip in the hole's frame
    tip_k = block.pose.actInv((sim.base_pose * sim.platform_pose).act(np.array([0.0, 0.0, plant.shapes.tool_length])))
    depth, radial = float(-tip_k[2]), float(math.hypot(tip_k[0], tip_k[1]))
    success = depth > s.success_depth and radial < block.hole_radius and not message and ctl.fault is None
    if not success and not message:
        message = (f"the peg is not in the hole at the end (tip {depth * 1e3:.1f} mm deep, "
                   f"{radial * 1e3:.1f} mm off the axis)")
    ins = x["phase"] == PHASES.index("insertion")
    res = DemoResult(success=success, message=message, phases={k_: tuple(v) for k_, v in phases.items()},
                     tip_depth=depth, tip_radial=radial,
                     peak_torque=float(np.abs(log.torques).max(initial=0.0)),
                     peak_current=float(np.abs(log.currents).max(initial=0.0)),
                     qp_saturation=int(x["qp_saturated"].sum()), qp_rate=int(x["qp_rate"].sum()),
                     drive_saturation=int(x["drive_saturated"].sum()),
                     stop_ticks=int(log.at_stop.any(axis=1).sum()), fault=ctl.fault, link=link, worker=worker,
                     peak_contact_force=float(np.linalg.norm(log.true_wrench[:, :3], axis=1).max(initial=0.0)),
                     log=log, settings=s, scene=scene,
                     insertion_log=_insertion_log(log, ins) if ins.any() else None,
                     wall_s=time.perf_counter() - wall0, vision_pid=vision_pid, **result_fields)
    return res


def block_gap(scene: VisionScene) -> float:
    """The gap (m) between the peg tip at the taught pose and the block's top face, along the tool axis."""
    W_P = scene.reference_base * scene.taught_pose
    tip = W_P.act(np.array([0.0, 0.0, scene.design.shapes.tool_length]))
    return float(scene.block.pose.actInv(tip)[2])


def _next(phases: dict, name: str, t: float, on_phase) -> str:
    for v in phases.values():
        if math.isnan(v[1]):
            v[1] = t
    phases[name] = [t, math.nan]
    if on_phase:
        on_phase(name, t)
    return name


def _log_row(phase: int, error, sim, ctl, vgc, rcc, design) -> dict:
    """This tick's values of :data:`LOG_EXTRAS`."""
    sat = ctl.saturated
    at_box = sat & (np.abs(ctl.torques) >= 0.99 * design.motor.continuous_torque)   # below it only the rate binds
    nan3 = np.full(3, np.nan)
    return {"phase": float(phase), "error": error, "vision_target": nan3 if vgc.target is None else vgc.target,
            "measured_error": vgc.measured_error, "qp_saturated": bool(np.any(at_box)),
            "qp_rate": bool(np.any(sat & ~at_box)), "drive_saturated": bool(np.any(sim.saturated)),
            "impedance_wrench": rcc.impedance_wrench if ctl is rcc else np.zeros(6),
            "tip": peg_tip(design, sim.platform_pose)}


def _insertion_log(log: RunLog, sel: np.ndarray) -> RunLog:
    """The insertion phase of the run log, with the extras :func:`controllers.scenarios.peg_in_hole.figure_14`
    reads: ``target`` (the RCC's target position, base frame) and ``contact_force`` (the simulator's)."""
    part = log.rows(sel)
    part.extra.update(target=part.desired_pose[:, :3, 3], contact_force=part.true_wrench[:, :3])
    return part


# ------------------------------------------------------------------ reporting
def summary_lines(r: DemoResult, design: Design) -> list[str]:
    """The summary ``urs6 demo`` prints."""
    m, dr = design.motor, design.drive
    ph = r.phases
    times = ", ".join(f"{name} {ph[name][1] - ph[name][0]:.2f} s" for name in PHASES if name in ph)
    total = max(v[1] for v in ph.values())
    lk = r.link
    lost = {k: lk.get(k, 0) for k in ("malformed", "unauthenticated", "out_of_order", "stale", "from_future",
                                      "marker_lost")}
    w = r.worker
    lines = [
        "summary:",
        f"  success: {'yes' if r.success else 'NO'}" + (
            f" (peg tip {r.tip_depth * 1e3:.1f} mm into the hole, {r.tip_radial * 1e3:.2f} mm from its axis)"
            if r.success else f": {r.message}"),
        f"  times (simulated): {times}; total {total:.2f} s (wall {r.wall_s:.0f} s)",
        f"  inserted at t = {r.insertion_time:.2f} s" if math.isfinite(r.insertion_time) else "  not inserted",
        f"  final marker error (camera frame, end of the approach): {r.marker_error * 1e3:.2f} mm true, "
        f"{r.measured_marker_error * 1e3:.2f} mm as vision measured it",
        f"  peak torque {r.peak_torque:.2f} Nm (motor limits {m.continuous_torque:g} Nm continuous, "
        f"{m.peak_torque:g} Nm peak); peak current {r.peak_current:.2f} A (drive {dr.continuous_current:g} A "
        f"continuous, {dr.peak_current:g} A peak)",
        f"  limit hits: torque/current limits (QP saturation) {r.qp_saturation} ticks, drive saturation "
        f"{r.drive_saturation} ticks, end stops {r.stop_ticks} ticks"
        + (" (none)" if r.qp_saturation + r.drive_saturation + r.stop_ticks == 0 else "")
        + f"; torque-rate limit binding {r.qp_rate} ticks",
        f"  faults: {r.fault or 'none'}",
        f"  peak contact force {r.peak_contact_force:.1f} N",
        f"  vision link (UDP 127.0.0.1): {lk.get('accepted', 0)} packets accepted of {lk.get('received', 0)}; "
        + ", ".join(f"{k} {v}" for k, v in lost.items()),
    ]
    if w:
        who = f"vision process (pid {r.vision_pid})" if r.vision_pid else "vision (in this process)"
        lines.append(f"  {who}: {w['frames']} frames, marker found in {w['found']}; render "
                     f"{w['render_median_s'] * 1e3:.1f} ms, detect + pose {w['detect_median_s'] * 1e3:.1f} ms median "
                     f"(wall time; the simulation models a fixed latency of 66 ms)")
    return lines


def write_plots(r: DemoResult, out) -> list:
    """PNG plots into folder ``out``: the marker error, the platform against its target, figure 14."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = Path(out)
    L = r.log.extra
    t = r.log.t
    position, desired = r.log.true_pose[:, :3, 3], r.log.desired_pose[:, :3, 3]
    paths = []
    spans = [(name, *r.phases[name]) for name in PHASES if name in r.phases]

    def shade(ax):
        for (name, t0, t1), c in zip(spans, ("0.92", "0.85", "0.92")):
            ax.axvspan(t0, t1, color=c, zorder=0)
            ax.text(0.5 * (t0 + t1), 1.0, name, transform=ax.get_xaxis_transform(), ha="center", va="bottom",
                    fontsize=8)

    fig, ax = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    e = 1e3 * np.linalg.norm(L["error"], axis=1)
    ax[0].semilogy(t, np.maximum(e, 1e-3), label="true marker error |t_CM - t_CM*|")
    ax[0].semilogy(t, np.maximum(1e3 * L["measured_error"], 1e-3), ".", ms=2, label="as vision measured it")
    ax[0].axhline(2.0, color="k", lw=0.7, ls="--", label="2 mm")
    ax[0].set_ylabel("marker error (mm), camera frame")
    for j, name in enumerate("xyz"):
        ax[1].plot(t, 1e3 * L["error"][:, j], label=f"{name}_C")
    ax[1].set_ylabel("marker error (mm)")
    ax[1].set_xlabel("t (s)")
    for a_ in ax:
        shade(a_)
        a_.legend(fontsize=8)
        a_.grid(alpha=0.3)
    fig.tight_layout()
    p = out / "marker_error.png"
    fig.savefig(p, dpi=100)
    plt.close(fig)
    paths.append(p)

    fig, ax = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    home = r.scene.design.home.translation
    for j, name in enumerate("XYZ"):
        ax[j].plot(t, 1e3 * (position[:, j] - home[j]), label="platform (true)")
        ax[j].plot(t, 1e3 * (desired[:, j] - home[j]), "--", label="commanded (generator / RCC target)")
        ax[j].plot(t, 1e3 * (L["vision_target"][:, j] - home[j]), ":", label="vision target (clamped)")
        ax[j].set_ylabel(f"P_{name} - home (mm)")
        shade(ax[j])
        ax[j].grid(alpha=0.3)
    ax[0].legend(fontsize=8)
    ax[-1].set_xlabel("t (s)")
    fig.tight_layout()
    p = out / "platform_vs_target.png"
    fig.savefig(p, dpi=100)
    plt.close(fig)
    paths.append(p)

    if r.insertion_log is not None:
        trial = PegInHoleTrial(success=r.success, time_to_insert=r.insertion_time, peak_force=r.peak_contact_force,
                               tilt_at_contact=math.nan, tilt_after=math.nan, alignment_change=math.nan,
                               log=r.insertion_log, block=r.scene.block)
        p = out / "insertion_fig14.png"
        figure_14(trial, p)
        paths.append(p)
    return paths


def operator_end_pose(scene: VisionScene):
    """The base pose (world frame) where the operator stops (:data:`OPERATOR_WAYPOINTS`)."""
    op = OperatorMotion(OPERATOR_WAYPOINTS, reference=scene.reference_base)
    return op.pose(op.end_time)


def draw_scene(view, scene: VisionScene) -> None:
    """Draw the hole block and the camera's frustum in a :class:`urs6_pin.viz.viewer.RobotViewer` (base frame:
    where they are once the operator has stopped)."""
    base = operator_end_pose(scene)
    b = scene.block
    view.show_block(HoleBlock(base.actInv(b.pose), b.size, b.hole_diameter, b.chamfer_size, b.chamfer_angle,
                              b.hole_depth, b.segments))
    cam = scene.camera
    fov = tuple(math.degrees(2.0 * math.atan(0.5 * n / f)) for n, f in zip(cam.size, (cam.K[0, 0], cam.K[1, 1])))
    view.show_camera("camera", base.actInv(scene.camera_pose), fov=fov, depth=0.1)


def write_replay(r: DemoResult, design: Design, path, view=None):
    """The HTML replay of the run (:func:`urs6_pin.viz.viewer.record_run` on its log, at
    :data:`REPLAY_FPS`), base frame: the robot at its true poses and its commanded pose (frame "target"), the
    hole block and the camera where they are once the operator has stopped (:func:`draw_scene`).  ``view``: a
    viewer to record with (the live one), else a server-less one.  Returns the path written."""
    from urs6_pin.viz.viewer import RobotViewer, record_run
    own = view is None
    view = RobotViewer(design, server=False) if own else view
    log = r.log

    def target(k):
        d = log.desired_pose[k]
        return {"target": pin.SE3(d if np.isfinite(d).all() else log.true_pose[k])}

    try:
        draw_scene(view, r.scene)
        return record_run(view, log.t, log.true_pose, fps=REPLAY_FPS, frames=target).save_html(path)
    finally:
        if own:
            view.close()
