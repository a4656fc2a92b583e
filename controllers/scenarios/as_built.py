"""The main job on a robot as built (issue 18): a plant with build errors whose encoders powered up
anywhere is homed and calibrated on the bench, then ``urs6 demo``'s scenario runs on it with the
calibrated design (or, to show what calibration is for, with the nominal one).

The bench is the calibration cell of :mod:`controllers.scenarios.calibration_cell` (the robot upright:
homing lets the six cranks down onto their lower stops together, which needs gravity pulling every crank
down, and :func:`urs6_pin.calibration.homing_plan` refuses the demo's robot on its side; the vision
scene's camera; the rendered images of the plant's marker).

The robot stays powered when it is put on the passive arm: the encoders keep counting, so the plant's
encoder zero (its power-up) carries over into the scenario, and the controllers read the plant through
``HomedRobot(sim, zero)`` with the zero homing found (:func:`controllers.scenarios.demo.run_demo`'s
``plant``, ``encoder_zero`` and ``zero``).  The hole block, the camera and the taught marker pose of the
scenario are the plant's: the task was taught on the robot as built.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from controllers.scenarios.calibration_cell import CellRun, make_plant, run_cell
from controllers.scenarios.demo import DemoResult, DemoSettings, run_demo
from urs6_pin import calibration as cal
from urs6_pin.model.design import Design

__all__ = ["PreparedRobot", "prepare_robot", "run_as_built"]


@dataclass(frozen=True, eq=False)
class PreparedRobot:
    """A robot as built, homed (and calibrated) on the bench.  ``plant``: the simulator's truth (the design
    with the build errors); ``design``: what the controllers use (the calibrated design, or the nominal one
    when not calibrated); ``encoder_zero`` (6,) int64: the plant's counts at theta = 0 (its power-up, the
    truth); ``zero`` (6,) int64: homing's estimate of them; ``cell``: the calibration cell's
    :class:`~controllers.scenarios.calibration_cell.CellRun` (its report, the accuracy before and after;
    None when not calibrated); ``robot_time`` s, the bench's robot time (homing, calibration, the accuracy
    test)."""
    plant: Design
    design: Design
    encoder_zero: np.ndarray
    zero: np.ndarray
    cell: CellRun | None
    robot_time: float


def prepare_robot(design: Design, build_errors: int, *, calibrate: bool = True, progress: bool | None = True,
                  cell_options: dict | None = None) -> PreparedRobot:
    """The robot of seed ``build_errors`` (:func:`controllers.scenarios.calibration_cell.make_plant`, the
    power-up counts from the same seed), homed with ``design`` and, if ``calibrate``, calibrated in the cell
    (:func:`~controllers.scenarios.calibration_cell.run_cell`, ``cell_options`` passed on).  Raises what
    homing and calibration raise (HomingError, MotionError, CalibrationError)."""
    if calibrate:
        cell = run_cell(design, build_errors, seed=build_errors, progress=progress, **(cell_options or {}))
        sim = cell.robot.robot
        return PreparedRobot(plant=cell.plant, design=cell.result.design, encoder_zero=sim.encoder_zero,
                             zero=cell.zero, cell=cell, robot_time=float(sim.time))
    plant, sim = make_plant(design, build_errors, seed=build_errors)
    zero = cal.home(sim, design, progress=progress)
    return PreparedRobot(plant=plant, design=design, encoder_zero=sim.encoder_zero, zero=zero, cell=None,
                         robot_time=float(sim.time))


def run_as_built(design: Design, build_errors: int, settings: DemoSettings | None = None, *,
                 calibrate: bool = True, progress: bool | None = True, on_phase=None, on_frame=None,
                 prepared: PreparedRobot | None = None) -> tuple[DemoResult, PreparedRobot]:
    """The demo's scenario on the robot of :func:`prepare_robot` (``prepared``, or made here): returns the
    :class:`~controllers.scenarios.demo.DemoResult` and the :class:`PreparedRobot`.  ``settings``: the
    scenario's (default ``DemoSettings()``)."""
    p = prepare_robot(design, build_errors, calibrate=calibrate, progress=progress) if prepared is None else prepared
    result = run_demo(p.design, DemoSettings() if settings is None else settings, plant=p.plant,
                      encoder_zero=p.encoder_zero, zero=p.zero, on_phase=on_phase, on_frame=on_frame)
    return result, p
