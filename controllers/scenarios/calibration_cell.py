"""The calibration cell (issue 18): a simulated robot as built, homed on its end stops and calibrated with the
vision scene's camera and the platform's marker, then its positioning accuracy measured on held-out poses by
position control with the nominal design (before) and with the calibrated one (after).  What ``urs6
calibrate`` and ``benchmarks/bench_calibration.py`` run.

The cell.  The robot stands upright (gravity along -z of its base): homing lets the six cranks fall onto their
lower stops together, which needs gravity pulling every crank down (the vision scene mounts the robot on its
side for the task; it is calibrated on the bench).  The camera is the vision scene's
(:func:`~controllers.scenarios.vision_scene.default_scene`: ``Camera.default_webcam()`` 0.55 m from the 40 mm
marker at the taught pose, 15 deg above its face normal), placed relative to the base as the scene places it
(:func:`cell_camera`); ``measure()`` renders its image of the marker on the plant's true platform and runs the
marker detector on it (:class:`urs6_pin.sim.RenderedCamera`).  The plant: the design with build errors of
seed ``build_errors`` (:func:`urs6_pin.calibration.design_with_build_errors`: positions 0.5 mm, axes 0.3 deg,
crank phases 0.5 deg, the marker's mount), or the design itself (None); it powers up on its stops with random
encoder counts (4096 a turn, the design's).

Positioning accuracy (the decision of :mod:`urs6_pin.calibration.report`): at each held-out pose T_B_P,cmd
(:func:`accuracy_poses`: P uniform in the 10 cm sphere about home, tilt and torsion up to 20 deg, feasible with
margins, none of them a calibration pose) the platform is commanded by
:class:`~controllers.position.PositionController` with the design under test, along minimum-jerk moves
(:class:`~controllers.trajectory.MinimumJerk` at its default limits) each followed by a ``dwell`` at rest; at
the end of the dwell the simulator's true platform pose T_B_P is compared with the commanded one in the camera
frame (``T_C_P,cmd = T_B_C,model^-1 T_B_P,cmd`` against the true ``T_C_P = T_B_C,true^-1 T_B_P``:
:func:`urs6_pin.calibration.platform_errors`) and, for information, in the plant's gauge base frame.  The
model's camera is the identified one for the calibrated design and the one fitted to the nominal geometry
(the report's "before") for the nominal design.
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from controllers.position import PositionController
from controllers.scenarios.vision_scene import default_scene
from controllers.trajectory import Dwell, MinimumJerk, Sequence
from urs6_pin import calibration as cal
from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import PoseField, as_pose, finite_number
from urs6_pin.model.design import Design
from urs6_pin.sim import RenderedCamera, Simulator
from urs6_pin.vision import Camera

__all__ = ["cell_camera", "make_plant", "accuracy_poses", "positioning_run", "positioning_accuracy", "CellRun",
           "run_cell", "ACCURACY_SEED"]

ACCURACY_SEED = 20261218
"""Seed of the held-out accuracy poses (:func:`accuracy_poses`), apart from every calibration's own."""


def cell_camera(design: Design) -> tuple[Camera, pin.SE3]:
    """The cell's camera and its pose in the base frame T_B_C: the vision scene's camera, placed as
    :func:`~controllers.scenarios.vision_scene.default_scene` places it for ``design`` (the base at the scene's
    reference pose)."""
    scene = default_scene(design, block=False)
    return scene.camera, scene.camera_in_base(scene.reference_base)


def make_plant(design: Design, build_errors: int | None, *, seed: int = 0) -> tuple[Design, Simulator]:
    """The robot as built: the plant's design (``design`` with the build errors of seed ``build_errors``, or
    ``design`` itself for None) and its simulator, powered up resting on its lower stops with random encoder
    counts (seeded with ``seed``)."""
    if not isinstance(design, Design):
        raise InvalidInput(f"design must be a urs6_pin Design, got {type(design).__name__}")
    if build_errors is None:
        plant = design
    else:
        if isinstance(build_errors, bool) or not isinstance(build_errors, (int, np.integer)) or build_errors < 0:
            raise InvalidInput(f"build_errors must be a seed (an integer >= 0) or None, got {build_errors!r}")
        plant = cal.design_with_build_errors(design, int(build_errors))
    sim = Simulator(plant, encoder_zero="random", initial_theta=plant.limits.theta[:, 0], seed=int(seed))
    return plant, sim


def accuracy_poses(design: Design, camera, n: int = 12, *, seed: int = ACCURACY_SEED, exclude=()) -> list:
    """``n`` held-out platform poses (pin.SE3, base frame) across the 10 cm sphere: the feasible candidates of
    :func:`urs6_pin.calibration.candidate_poses` (P uniform in the 5 cm ball about home, tilt and torsion up to
    their default 20 deg, reach, limits and clearance with margins, the marker seen by ``camera`` T_B_C) drawn
    with ``seed``, home and any pose within 1 um and 1 urad of one in ``exclude`` left out, in a nearest-neighbour
    order in joint space from home."""
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise InvalidInput(f"n must be a positive integer, got {n!r}")
    cand = cal.candidate_poses(design, camera, n=max(4 * int(n), 60), seed=int(seed))
    ex = [as_pose(p, "exclude") for p in exclude]
    keep = []
    for k in range(1, len(cand)):
        P = cand.pose(k)
        if any(np.linalg.norm(P.translation - e.translation) < 1e-6
               and np.linalg.norm(pin.log3(P.rotation.T @ e.rotation)) < 1e-6 for e in ex):
            continue
        keep.append(k)
        if len(keep) == n:
            break
    if len(keep) < n:
        raise InvalidInput(f"only {len(keep)} feasible held-out poses of the {n} asked for: ask for fewer")
    order = cal.poses.visiting_order(cand.theta[keep])
    return [cand.pose(keep[i]) for i in order]


def positioning_run(robot, design: Design, poses, *, dwell: float = 0.5) -> list:
    """Command ``robot`` (a simulator, or a ``HomedRobot`` of one: it must have the true ``platform_pose``) with
    :class:`~controllers.position.PositionController` on ``design``, from ``design``'s home (where the robot must
    be, at rest) through ``poses`` (T_B_P,cmd, base frame) by minimum-jerk moves, each followed by ``dwell``
    s at rest, and back home; returns the true platform poses (pin.SE3, T_B_P) at the end of each dwell.
    Raises :class:`InvalidInput` when the controller reports a fault (naming it)."""
    if not hasattr(robot, "platform_pose"):
        raise InvalidInput("robot must have the true platform pose (a simulator's platform_pose)")
    dwell = finite_number(dwell, "dwell", positive=True)
    goals = [as_pose(p, "poses") for p in poses]
    segments, ends = [], []
    prev = design.home
    t = 0.0
    for g in goals:
        move = MinimumJerk(prev, g)
        segments += [move, Dwell(g, dwell)]
        t += move.duration + dwell
        ends.append(t)
        prev = g
    back = MinimumJerk(prev, design.home)
    segments += [back, Dwell(design.home, 0.1)]
    trajectory = Sequence(segments)
    t0 = robot.time

    class _Started:                               # the trajectory's time 0 is now (robot time)
        def sample(self, t):
            return trajectory.sample(t - t0)

    controller = PositionController(design, _Started())
    dt = robot.dt
    samples = [int(round(e / dt)) - 1 for e in ends]       # the last tick of each dwell
    n = int(round((t + back.duration + 0.1) / dt))
    out, j = [], 0
    for k in range(n):
        controller.step(robot)
        if controller.fault is not None:
            raise InvalidInput(f"position control failed at t = {robot.time - t0:.3f} s of the accuracy run: "
                               f"{controller.fault}")
        if j < len(samples) and k == samples[j]:
            out.append(robot.platform_pose)
            j += 1
        robot.advance()
    return out


def positioning_accuracy(robot, design: Design, camera, true_camera, poses, *, label: str,
                         dwell: float = 0.5) -> tuple[cal.AccuracyStats, cal.AccuracyStats, np.ndarray, np.ndarray]:
    """:func:`positioning_run` and its errors: ``(camera-frame AccuracyStats, base-frame AccuracyStats, camera
    errors (N, 6), base errors (N, 6))`` (module docstring; ``camera`` the model's T_B_C, ``true_camera`` the
    plant's)."""
    true = positioning_run(robot, design, poses, dwell=dwell)
    ec = cal.platform_errors(poses, true, camera, true_camera)
    eb = cal.platform_errors(poses, true)
    note = (f"PositionController on the {label} design, minimum-jerk moves and {dwell:g} s at rest, {len(poses)} "
            "held-out poses across the 10 cm sphere (tilt and torsion up to 20 deg)")
    return (cal.AccuracyStats.of(ec, label, "camera", note), cal.AccuracyStats.of(eb, label, "base", note), ec, eb)


@dataclass(frozen=True, eq=False)
class CellRun:
    """What :func:`run_cell` did.  ``design`` the nominal design; ``plant`` the robot as built (its truth);
    ``build_errors`` the seed (None: the nominal plant); ``zero`` (6,) int64 homing's zero counts and
    ``zero_error`` (6,) int64 against the plant's truth; ``result`` the
    :class:`~urs6_pin.calibration.CalibrationResult` (its report with the positioning accuracy added:
    ``report``); ``camera`` the true T_B_C; ``before`` / ``after``: ``(camera-frame, base-frame)``
    :class:`~urs6_pin.calibration.AccuracyStats` of the nominal and the calibrated design; ``errors`` the
    per-pose errors ``{"before": (camera (N, 6), base (N, 6)), "after": (...)}``; times in s:
    ``homing_time`` and ``calibration_time`` (robot time), ``identification_time`` and ``wall_time``;
    ``frames`` / ``found``: camera frames rendered and detected; ``robot`` the homed robot
    (:class:`~urs6_pin.calibration.HomedRobot` of the plant's simulator, back at home, drives on)."""
    design: Design
    plant: Design
    build_errors: int | None
    zero: np.ndarray
    zero_error: np.ndarray
    result: cal.CalibrationResult
    report: cal.CalibrationReport
    camera: pin.SE3 = PoseField()                  # kept and handed out as copies
    before: tuple | None
    after: tuple
    errors: dict
    homing_time: float
    calibration_time: float
    identification_time: float
    wall_time: float
    frames: int
    found: int
    robot: cal.HomedRobot


def run_cell(design: Design, build_errors: int | None = None, *, seed: int = 0, n_accuracy: int = 12,
             dwell: float = 0.5, progress: bool | None = True, calibration_options: dict | None = None,
             camera_options: dict | None = None, before: bool = True) -> CellRun:
    """Build, home and calibrate the robot of :func:`make_plant` in the cell (module docstring), then measure
    the positioning accuracy at ``n_accuracy`` held-out poses (:func:`accuracy_poses`) with the nominal and the
    calibrated design (``before`` False: the calibrated one only; ``CellRun.before`` is then None).  ``seed``: the
    power-up counts and the camera's noise; ``calibration_options`` for
    :func:`urs6_pin.calibration.calibrate` (e.g. ``n_poses``, ``frames``); ``camera_options`` for
    :class:`~urs6_pin.sim.RenderedCamera` (``blur``, ``noise``).  Raises what homing, the motions and the
    calibration raise (HomingError, MotionError, CalibrationError)."""
    wall0 = time.perf_counter()
    plant, sim = make_plant(design, build_errors, seed=seed)
    camera, T_B_C = cell_camera(design)
    t0 = sim.time
    zero = cal.home(sim, design, progress=progress)
    homing_time = sim.time - t0
    homed = cal.HomedRobot(sim, zero)
    measure = RenderedCamera.of_robot(sim, camera, T_B_C, seed=seed, **(camera_options or {}))
    opts = dict(progress=progress)
    opts.update(calibration_options or {})
    result = cal.calibrate(homed, design, measure, **opts)
    ident = result.identification
    exclude = list(result.poses.poses) + list(result.poses.holdout)
    poses = accuracy_poses(design, T_B_C, n_accuracy, exclude=exclude)
    after = positioning_accuracy(homed, result.design, result.camera, T_B_C, poses, label="calibrated", dwell=dwell)
    if before:
        before = positioning_accuracy(homed, design, ident.camera_before, T_B_C, poses, label="nominal", dwell=dwell)
        report = result.report.with_accuracy(before[0], after[0], before[1], after[1])
        errors = {"before": before[2:], "after": after[2:]}
        before = before[:2]
    else:
        before = None
        report = result.report.with_accuracy(after[0], after[1])
        errors = {"after": after[2:]}
    return CellRun(design=design, plant=plant, build_errors=build_errors, zero=np.array(zero, dtype=np.int64),
                   zero_error=np.array(zero, dtype=np.int64) - sim.encoder_zero, result=result, report=report,
                   camera=T_B_C, before=before, after=after[:2], errors=errors, homing_time=float(homing_time),
                   calibration_time=float(result.report.robot_time),
                   identification_time=float(result.report.identification_time),
                   wall_time=time.perf_counter() - wall0, frames=measure.frames, found=measure.found,
                   robot=homed)
