"""The calibration report: what was measured, how well the nominal and the calibrated models explain it, each
parameter's change with its standard deviation, what the data could not tell, and the accuracy on poses the
identification did not use.

:class:`CalibrationReport` is plain data (SI units in its fields: m, rad, s), with :meth:`~CalibrationReport.text`
for people (mm and deg) and :meth:`~CalibrationReport.to_dict` for files (JSON-ready, SI).

Two accuracies, on poses the identification did not use:

* the *held-out residuals* (``holdout_before`` / ``holdout_after``), which :func:`~urs6_pin.calibration.calibrate`
  computes on any robot: the model's marker pose at the encoders' reading against the camera's measurement
  (camera frame).  They contain the camera's noise and say whether the model explains the robot;
* the *positioning accuracy* (:class:`AccuracyStats`, :meth:`CalibrationReport.with_accuracy`), what the robot is
  for: the platform commanded to a pose T_B_P,cmd with a design, by position control, and the true platform
  pose it reaches against the commanded one.  It needs the truth, so it is measured where there is one (the
  simulated robot as built: ``controllers.scenarios.calibration_cell``, ``urs6 calibrate``,
  ``benchmarks/bench_calibration.py``) and handed to the report.

The decision: the positioning accuracy is measured **in the camera frame**, the frame the task is seen in.  The
error of a commanded pose is that of ``T_C_P,cmd = T_B_C^-1 T_B_P,cmd`` -- the commanded platform pose mapped to
the camera with the camera-in-base of the same model (the calibrated design's identified T_B_C, or for the
nominal design the camera fitted to it, the report's "before") -- against the true ``T_C_P``
(:func:`platform_errors`).  A built robot's base frame is a convention (the Kabsch gauge of its six motor
points), which the camera sees only through the legs: the data place it to about a millimetre (the report's
home pose sigma), and nothing the robot does depends on where it is; the camera sees the task.  The same errors
in the plant's base frame (its gauge, ``T_B_P,true`` against ``T_B_P,cmd``) are reported for information.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np
import pinocchio as pin

from urs6_pin.calibration.identification import Identification, residual_stats
from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import as_pose

__all__ = ["CalibrationReport", "ResidualStats", "ParameterChange", "AccuracyStats", "build_report",
           "platform_errors"]


@dataclass(frozen=True)
class ResidualStats:
    """Marker pose errors over a set of observations (norms per observation): position RMS and max (m),
    rotation RMS and max (rad), the number of poses, of observations (the frames of a pose grouped by their
    encoder counts, :func:`~urs6_pin.calibration.calibrate.capture`; as many as poses without dither) and,
    when given, the whitened RMS (1 = the assumed noise)."""
    position_rms: float
    position_max: float
    rotation_rms: float
    rotation_max: float
    poses: int
    normalised_rms: float = math.nan
    observations: int = -1

    def __post_init__(self):
        if self.observations < 0:
            object.__setattr__(self, "observations", int(self.poses))

    @classmethod
    def of(cls, errors, normalised=None, pose_of=None) -> ResidualStats:
        """From errors (N, 6) ``[dt m, dr rad]`` and their whitened norms (N,); ``pose_of`` (N,) the pose each
        row belongs to (None: a pose a row)."""
        e = np.asarray(errors, dtype=float).reshape(-1, 6)
        s = residual_stats(e)
        nr = math.nan if normalised is None or len(e) == 0 else \
            float(np.sqrt(np.mean(np.asarray(normalised, dtype=float) ** 2) / 6.0))
        poses = len(e) if pose_of is None else len(set(np.asarray(pose_of).tolist()))
        return cls(s["position_rms"], s["position_max"], s["rotation_rms"], s["rotation_max"], poses, nr, len(e))

    def text(self) -> str:
        if self.poses == 0:
            return "no poses"
        norm = "" if math.isnan(self.normalised_rms) else f"; {self.normalised_rms:.2f} x the assumed noise"
        obs = "" if self.observations == self.poses else f", {self.observations} observations"
        return (f"position RMS {self.position_rms * 1e3:.3f} mm, max {self.position_max * 1e3:.3f} mm; rotation RMS "
                f"{math.degrees(self.rotation_rms):.3f} deg, max {math.degrees(self.rotation_max):.3f} deg "
                f"({self.poses} poses{obs}{norm})")


def platform_errors(commanded, true, camera=None, true_camera=None) -> np.ndarray:
    """Errors (N, 6) ``[position (m), rotation (rad)]`` of the true platform poses ``true`` (N pin.SE3 or 4x4,
    T_B_P, the plant's base frame) against the ``commanded`` ones (T_B_P,cmd, the commanding design's base
    frame).  With ``camera`` (T_B_C of the commanding model) and ``true_camera`` (the camera's true T_B_C in the
    plant's base frame) both in the camera frame: ``T_C_P,cmd = camera^-1 T_B_P,cmd`` against ``T_C_P =
    true_camera^-1 T_B_P``, the position difference in camera axes and the rotation ``log(R_cmd^T R_true)``
    (the module docstring's decision); without them in the base frame."""
    cmd = [as_pose(T, "commanded") for T in commanded]
    tru = [as_pose(T, "true") for T in true]
    if len(cmd) != len(tru):
        raise InvalidInput(f"{len(cmd)} commanded poses for {len(tru)} true ones")
    if (camera is None) != (true_camera is None):
        raise InvalidInput("give both camera (the model's T_B_C) and true_camera (the true T_B_C), or neither")
    if camera is not None:
        C, Ct = as_pose(camera, "camera"), as_pose(true_camera, "true_camera")
        cmd = [C.actInv(T) for T in cmd]
        tru = [Ct.actInv(T) for T in tru]
    return np.array([np.concatenate([t.translation - c.translation, pin.log3(c.rotation.T @ t.rotation)])
                     for c, t in zip(cmd, tru)]).reshape(-1, 6)


@dataclass(frozen=True)
class AccuracyStats:
    """Positioning accuracy on held-out poses (module docstring): the true platform against the commanded one,
    norms per pose, ``position_median`` / ``position_max`` (m), ``rotation_median`` / ``rotation_max`` (rad),
    ``poses``; ``frame`` ``"camera"`` or ``"base"`` (the plant's gauge base frame), ``design`` what commanded
    (e.g. ``"nominal"``, ``"calibrated"``), ``note`` how (free text: the controller, the poses)."""
    design: str
    frame: str
    position_median: float
    position_max: float
    rotation_median: float
    rotation_max: float
    poses: int
    note: str = ""

    @classmethod
    def of(cls, errors, design: str, frame: str, note: str = "") -> AccuracyStats:
        """From :func:`platform_errors` (N, 6); refuses an empty set (no NaN statistics)."""
        e = np.asarray(errors, dtype=float).reshape(-1, 6)
        if not len(e):
            raise InvalidInput("AccuracyStats of no poses: give the errors of at least one pose")
        if frame not in ("camera", "base"):
            raise InvalidInput(f"frame must be 'camera' or 'base', got {frame!r}")
        p, r = np.linalg.norm(e[:, :3], axis=1), np.linalg.norm(e[:, 3:], axis=1)
        return cls(str(design), frame, float(np.median(p)), float(p.max()), float(np.median(r)), float(r.max()),
                   len(e), str(note))

    def text(self) -> str:
        where = "camera frame" if self.frame == "camera" else "base frame (the plant's gauge)"
        return (f"{self.design:10s} {where}: position median {self.position_median * 1e3:.3f} mm, max "
                f"{self.position_max * 1e3:.3f} mm; rotation median {math.degrees(self.rotation_median):.3f} deg, "
                f"max {math.degrees(self.rotation_max):.3f} deg ({self.poses} pose{'s' if self.poses != 1 else ''})")


@dataclass(frozen=True)
class ParameterChange:
    """One identified parameter: its name, unit (``m`` or ``rad``), change from nominal and its standard
    deviation (same unit; the camera's and the marker's from their first estimate)."""
    name: str
    unit: str
    change: float
    std: float

    def text(self) -> str:
        k, u = (1e3, "mm") if self.unit == "m" else (math.degrees(1.0), "deg")
        return f"{self.name:42s} {self.change * k:+9.3f} +- {self.std * k:7.3f} {u}"


@dataclass(frozen=True)
class CalibrationReport:
    """See the module docstring.  ``fit_before`` / ``fit_after``: the identification poses' residuals with the
    nominal geometry (camera and marker fitted) and with the calibrated one (inliers); ``holdout_before`` /
    ``holdout_after``: the same on the held-out poses; ``parameters``: the 78 :class:`ParameterChange` s;
    ``condition_number`` of the kept directions; ``n_kept``, ``n_parameters`` (66: 78 less the 12 gauge
    freedoms); ``threshold`` (scaled singular value below which a direction is dropped) and
    ``threshold_relative`` (the same divided by the largest singular value); ``dropped``: text of each dropped
    direction; ``rejected``: indices of the identification poses rejected as outliers; ``unseen``: how many
    poses gave no measurement; ``moved``: poses dropped because the robot moved during the capture;
    ``frame_scatter``: the pooled per-image standard deviation measured from the frames' scatter (position m,
    rotation rad; NaN with one frame a pose); ``variance_factor``; ``robot_time`` and ``identification_time``
    (s); ``zero``: the zero counts the calibrated design goes with."""
    fit_before: ResidualStats
    fit_after: ResidualStats
    holdout_before: ResidualStats
    holdout_after: ResidualStats
    parameters: tuple
    condition_number: float
    n_kept: int
    n_parameters: int
    threshold: float
    threshold_relative: float
    dropped: tuple
    rejected: tuple
    unseen: int
    moved: int
    frame_scatter: tuple
    variance_factor: float
    robot_time: float
    identification_time: float
    zero: tuple | None = None
    notes: tuple = field(default_factory=tuple)
    home_std: tuple = (math.nan,) * 6
    """The home pose's standard deviations in the base frame, position (3, m) then rotation (3, rad): how well
    the data place the platform relative to the motor points (:meth:`Identification.platform_pose_std`)."""
    noise: dict | None = None
    """The camera noise the final fit assumed: ``sigma_position`` (across the image), ``sigma_depth``,
    ``sigma_rotation`` per image (m, rad), ``counts_per_turn``, ``encoder_factor`` (the quantisation variance in
    units of q^2/12), ``estimated`` (from a first fit's residuals)."""
    accuracy: tuple = ()
    """:class:`AccuracyStats` of the positioning accuracy, when measured (:meth:`with_accuracy`; module
    docstring): empty from :func:`~urs6_pin.calibration.calibrate` alone, which has no truth."""

    def with_accuracy(self, *stats: AccuracyStats) -> CalibrationReport:
        """A copy with ``stats`` (:class:`AccuracyStats`) added to :attr:`accuracy`."""
        for a in stats:
            if not isinstance(a, AccuracyStats):
                raise InvalidInput(f"with_accuracy takes AccuracyStats, got {type(a).__name__}")
        return replace(self, accuracy=tuple(self.accuracy) + tuple(stats))

    def parameter(self, name: str) -> ParameterChange:
        """The :class:`ParameterChange` called ``name`` (e.g. ``"leg 1 (index 0) crank phase (stop angle)"``)."""
        for p in self.parameters:
            if p.name == name:
                return p
        raise KeyError(name)

    def text(self) -> str:
        lines = ["Kinematic calibration (urs6_pin.calibration)", ""]
        lines += ["Residuals of the marker pose (camera frame):",
                  f"  identification poses, nominal geometry:    {self.fit_before.text()}",
                  f"  identification poses, calibrated geometry: {self.fit_after.text()}",
                  f"  held-out poses, nominal geometry:          {self.holdout_before.text()}",
                  f"  held-out poses, calibrated geometry:       {self.holdout_after.text()}", ""]
        lines += [f"Identifiability: {self.n_kept} of {self.n_parameters} gauge-free directions identified, "
                  f"condition number {self.condition_number:.3g}; dropped (kept at nominal) below a scaled singular "
                  f"value of {self.threshold:.3g} ({self.threshold_relative:.2g} of the largest):"]
        lines += [f"  {d}" for d in self.dropped] or ["  none"]
        lines += ["", "Parameters (change from nominal +- one standard deviation; the camera and the marker from "
                  "their first estimate):"]
        lines += ["  " + p.text() for p in self.parameters]
        lines += ["", f"Poses: {self.fit_after.poses} identification poses used ({self.fit_after.observations} "
                  f"observations: the frames of a pose grouped by their encoder counts), {len(self.rejected)} "
                  f"observations rejected as outliers {list(self.rejected)}, {self.unseen} poses without a "
                  f"measurement, {self.moved} where the robot moved during the capture; {self.holdout_after.poses} "
                  "held out."]
        fs = self.frame_scatter
        if not (math.isnan(fs[0]) or math.isnan(fs[1])):
            lines.append(f"Per-image scatter of the frames: {fs[0] * 1e3:.3f} mm, {math.degrees(fs[1]):.3f} deg.")
        lines.append(f"Variance factor (chi^2 per degree of freedom): {self.variance_factor:.3g}.")
        if self.noise:
            n = self.noise
            lines.append(f"Camera noise assumed by the fit, per image: {n['sigma_position'] * 1e3:.4f} mm across the "
                         f"image, {n['sigma_depth'] * 1e3:.4f} mm in depth, {math.degrees(n['sigma_rotation']):.4f} deg"
                         + (" (estimated from the residuals of a first fit with the default noise)"
                            if n.get("estimated") else "") + f"; encoders {n['counts_per_turn']} counts a turn, "
                         f"the quantisation variance {n.get('encoder_factor', 1.0):.2f} times the modelled one.")
        hs = np.asarray(self.home_std)
        if np.isfinite(hs).all():
            lines.append("The base frame (the motor points' Kabsch frame) is seen only through the legs: the home pose in "
                         f"it is known to {', '.join(f'{v * 1e3:.2f}' for v in hs[:3])} mm and "
                         f"{', '.join(f'{math.degrees(v):.2f}' for v in hs[3:])} deg (one sigma, x y z; the dropped "
                         "directions at one build tolerance): the absolute accuracy in the base frame.  The camera "
                         "frame is what the data define (the held-out residuals).")
        lines.append(f"Robot time {self.robot_time:.1f} s; identification {self.identification_time:.2f} s.")
        if self.accuracy:
            lines += ["", "Positioning accuracy on held-out poses (position control to a commanded platform pose, "
                      "the true platform against it; the camera frame is the decision, the base frame for "
                      "information):"]
            lines += ["  " + a.text() for a in self.accuracy]
            lines += [f"  ({n})" for n in dict.fromkeys(a.note for a in self.accuracy if a.note)]
        if self.zero is not None:
            lines.append(f"Zero counts of the calibrated design: {list(self.zero)} (those of the homing: the "
                         "crank phases are in b0, the stop angles are the nominal ones).")
        lines += list(self.notes)
        return "\n".join(lines)

    __str__ = text

    def to_dict(self) -> dict:
        def stats(s: ResidualStats) -> dict:
            return dict(s.__dict__)
        return {
            "fit_before": stats(self.fit_before), "fit_after": stats(self.fit_after),
            "holdout_before": stats(self.holdout_before), "holdout_after": stats(self.holdout_after),
            "parameters": [dict(p.__dict__) for p in self.parameters],
            "condition_number": self.condition_number, "n_kept": self.n_kept, "n_parameters": self.n_parameters,
            "threshold": self.threshold, "threshold_relative": self.threshold_relative,
            "dropped": list(self.dropped), "rejected": list(self.rejected), "unseen": self.unseen,
            "moved": self.moved, "frame_scatter": list(self.frame_scatter),
            "variance_factor": self.variance_factor, "robot_time": self.robot_time,
            "identification_time": self.identification_time,
            "zero": None if self.zero is None else list(self.zero), "notes": list(self.notes),
            "home_std": list(self.home_std), "noise": None if self.noise is None else dict(self.noise), "accuracy": [dict(a.__dict__) for a in self.accuracy]}


def build_report(ident: Identification, *, holdout_before=None, holdout_after=None, unseen: int = 0, moved: int = 0,
                 frame_scatter=(math.nan, math.nan), robot_time: float = math.nan, zero=None,
                 notes=(), fit_pose_of=None, holdout_pose_of=None, noise: dict | None = None,
                 identification_time: float | None = None) -> CalibrationReport:
    """The :class:`CalibrationReport` of an identification and its held-out errors ((M, 6) each, or None);
    ``fit_pose_of`` (N,) / ``holdout_pose_of`` (M,): the pose each observation belongs to (None: one
    observation a pose); ``noise`` the camera noise the fit assumed (:attr:`CalibrationReport.noise`);
    ``identification_time`` s (default the identification's own)."""
    inl = ident.inliers
    names, units = ident.layout.names(), ident.layout.units()
    params = tuple(ParameterChange(n, u, float(c), float(s)) for n, u, c, s in zip(names, units, ident.x, ident.std))
    empty = np.zeros((0, 6))
    sv = ident.singular_values
    fpo = None if fit_pose_of is None else np.asarray(fit_pose_of)[inl]
    return CalibrationReport(
        fit_before=ResidualStats.of(ident.errors_before[inl], ident.normalised_before[inl], fpo),
        fit_after=ResidualStats.of(ident.errors_after[inl], ident.normalised_after[inl], fpo),
        holdout_before=ResidualStats.of(empty if holdout_before is None else holdout_before, None, holdout_pose_of),
        holdout_after=ResidualStats.of(empty if holdout_after is None else holdout_after, None, holdout_pose_of),
        parameters=params, condition_number=ident.condition_number, n_kept=ident.n_kept, n_parameters=sv.size,
        threshold=ident.threshold, threshold_relative=float(ident.threshold / sv[0]),
        dropped=tuple(str(d) for d in ident.dropped), rejected=tuple(int(i) for i in np.flatnonzero(~inl)),
        unseen=int(unseen), moved=int(moved), frame_scatter=tuple(float(v) for v in frame_scatter),
        variance_factor=ident.variance_factor, robot_time=float(robot_time),
        identification_time=ident.seconds if identification_time is None else float(identification_time),
        zero=None if zero is None else tuple(int(z) for z in zero), notes=tuple(notes),
        home_std=tuple(float(v) for v in np.concatenate(ident.platform_pose_std())),
        noise=None if noise is None else dict(noise))

