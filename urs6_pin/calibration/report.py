"""The calibration report: what was measured, how well the nominal and the calibrated models explain it, each
parameter's change with its standard deviation, what the data could not tell, and the accuracy on poses the
identification did not use.

:class:`CalibrationReport` is plain data (SI units in its fields: m, rad, s), with :meth:`~CalibrationReport.text`
for people (mm and deg) and :meth:`~CalibrationReport.to_dict` for files (JSON-ready, SI).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from urs6_pin.calibration.identification import Identification, residual_stats

__all__ = ["CalibrationReport", "ResidualStats", "ParameterChange", "build_report"]


@dataclass(frozen=True)
class ResidualStats:
    """Marker pose errors over a set of poses (norms per pose): position RMS and max (m), rotation RMS and max
    (rad), the number of poses and, when given, the whitened RMS (1 = the assumed noise)."""
    position_rms: float
    position_max: float
    rotation_rms: float
    rotation_max: float
    poses: int
    normalised_rms: float = math.nan

    @classmethod
    def of(cls, errors, normalised=None) -> ResidualStats:
        e = np.asarray(errors, dtype=float).reshape(-1, 6)
        s = residual_stats(e)
        nr = math.nan if normalised is None or len(e) == 0 else \
            float(np.sqrt(np.mean(np.asarray(normalised, dtype=float) ** 2) / 6.0))
        return cls(s["position_rms"], s["position_max"], s["rotation_rms"], s["rotation_max"], len(e), nr)

    def text(self) -> str:
        norm = "" if math.isnan(self.normalised_rms) else f"; {self.normalised_rms:.2f} x the assumed noise"
        return (f"position RMS {self.position_rms * 1e3:.3f} mm, max {self.position_max * 1e3:.3f} mm; rotation RMS "
                f"{math.degrees(self.rotation_rms):.3f} deg, max {math.degrees(self.rotation_max):.3f} deg "
                f"({self.poses} poses{norm})")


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
        lines += ["", f"Poses: {self.fit_after.poses} identification poses used, {len(self.rejected)} rejected as "
                  f"outliers {list(self.rejected)}, {self.unseen} without a measurement, {self.moved} dropped "
                  f"(the robot moved during the capture); {self.holdout_after.poses} held out."]
        fs = self.frame_scatter
        if not (math.isnan(fs[0]) or math.isnan(fs[1])):
            lines.append(f"Per-image scatter of the frames: {fs[0] * 1e3:.3f} mm, {math.degrees(fs[1]):.3f} deg.")
        lines.append(f"Variance factor (chi^2 per degree of freedom): {self.variance_factor:.3g}.")
        hs = np.asarray(self.home_std)
        if np.isfinite(hs).all():
            lines.append("The base frame (the motor points' Kabsch frame) is seen only through the legs: the home pose in "
                         f"it is known to {', '.join(f'{v * 1e3:.2f}' for v in hs[:3])} mm and "
                         f"{', '.join(f'{math.degrees(v):.2f}' for v in hs[3:])} deg (one sigma, x y z; the dropped "
                         "directions at one build tolerance): the absolute accuracy in the base frame.  The camera "
                         "frame is what the data define (the held-out residuals).")
        lines.append(f"Robot time {self.robot_time:.1f} s; identification {self.identification_time:.2f} s.")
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
            "home_std": list(self.home_std)}


def build_report(ident: Identification, *, holdout_before=None, holdout_after=None, unseen: int = 0, moved: int = 0,
                 frame_scatter=(math.nan, math.nan), robot_time: float = math.nan, zero=None,
                 notes=()) -> CalibrationReport:
    """The :class:`CalibrationReport` of an identification and its held-out errors ((M, 6) each, or None)."""
    inl = ident.inliers
    names, units = ident.layout.names(), ident.layout.units()
    params = tuple(ParameterChange(n, u, float(c), float(s)) for n, u, c, s in zip(names, units, ident.x, ident.std))
    empty = np.zeros((0, 6))
    sv = ident.singular_values
    return CalibrationReport(
        fit_before=ResidualStats.of(ident.errors_before[inl], ident.normalised_before[inl]),
        fit_after=ResidualStats.of(ident.errors_after[inl], ident.normalised_after[inl]),
        holdout_before=ResidualStats.of(empty if holdout_before is None else holdout_before),
        holdout_after=ResidualStats.of(empty if holdout_after is None else holdout_after),
        parameters=params, condition_number=ident.condition_number, n_kept=ident.n_kept, n_parameters=sv.size,
        threshold=ident.threshold, threshold_relative=float(ident.threshold / sv[0]),
        dropped=tuple(str(d) for d in ident.dropped), rejected=tuple(int(i) for i in np.flatnonzero(~inl)),
        unseen=int(unseen), moved=int(moved), frame_scatter=tuple(float(v) for v in frame_scatter),
        variance_factor=ident.variance_factor, robot_time=float(robot_time), identification_time=ident.seconds,
        zero=None if zero is None else tuple(int(z) for z in zero), notes=tuple(notes),
        home_std=tuple(float(v) for v in np.concatenate(ident.platform_pose_std())))

