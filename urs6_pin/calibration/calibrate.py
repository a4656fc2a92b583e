"""The calibration procedure on a robot: drive the homed robot through poses chosen for identifiability,
measure the marker with the fixed camera at each, identify the geometry, validate it on held-out poses, and
hand back a calibrated :class:`~urs6_pin.model.design.Design` with its report.

:func:`calibrate` works with any :class:`~urs6_pin.robot.Robot` whose encoders read the design's theta (a
:class:`~urs6_pin.calibration.encoders.HomedRobot`, or a plant zeroed at home) and any ``measure()``
callable that returns the marker's pose in the camera frame (``pin.SE3`` or 4x4, m) or None when it does not
see it.  Its steps (robot time in brackets, the defaults):

1. Home: move to theta = 0 and capture (below); the marker must be seen there.  The first camera estimate
   is ``T_B_C = T_B_P T_P_M T_C_M^-1`` with the nominal DKP.
2. Poses: :func:`urs6_pin.calibration.poses.select_poses` (60 identification poses chosen greedily for the
   log det of the information, 10 held-out poses spread over the rest, all in a nearest-neighbour order), or
   the ``poses`` given.
3. At each pose: a guarded joint move to the nominal IKP angles (:func:`urs6_pin.calibration.motion.
   move_joints` at 0.5 rad/s, or ``move_to(theta)`` when given; about 1 s), then the *capture* (:func:`capture`):
   ``frames`` calls of ``measure()``, each after an active hold of at least ``frame_period`` (5 at 30 Hz: a
   short settling move to the same target, about 0.05 s each; a drive left on its last current lets the
   robot sag), the encoder counts read with each; the observation is the mean of the frames seen
   (:func:`~urs6_pin.calibration.identification.mean_pose`) at the most frequent counts, theta those counts.
   A pose where no frame sees the marker is skipped.  On the simulated robot as built the whole run (71
   poses) takes about 80 s of robot time.
4. Back home; :func:`~urs6_pin.calibration.identification.identify` on the identification poses seen (home
   included), with the frames each averaged.
5. Validation: the calibrated model's marker poses against the measured ones at the held-out poses; refused
   (:class:`~urs6_pin.exceptions.CalibrationError`) when their whitened RMS exceeds ``max_normalised_rms``
   (the fit explains its own poses, not the robot).
6. The calibrated design: :meth:`~urs6_pin.calibration.parameters.ParameterLayout.to_design` -- the crank
   phase corrections in b0, so the homed robot's theta is the calibrated design's theta: the stop angles
   and the zero counts stay those of the homing (``result.zero``), re-homing with the calibrated design
   gives the same zero.  ``result.save(path)`` writes it as a design file; ``urs6 urdf --design path``
   regenerates the URDF, closures and MJCF from it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin
from tqdm import tqdm

from urs6_pin.calibration.identification import Identification, identify, mean_pose
from urs6_pin.calibration.motion import move_joints
from urs6_pin.calibration.noise import NoiseModel
from urs6_pin.calibration.poses import CalibrationPoses, select_poses
from urs6_pin.calibration.prediction import pose_errors, predict
from urs6_pin.calibration.report import CalibrationReport, build_report
from urs6_pin.conventions import GRAVITY_DOWN
from urs6_pin.dynamics.feedforward import Feedforward
from urs6_pin.exceptions import CalibrationError, DesignError, InvalidInput
from urs6_pin.inputs import PoseField, as_pose
from urs6_pin.model.design import Design
from urs6_pin.model.design_writer import write_design
from urs6_pin.model.kinematics import forward_kinematics, inverse_kinematics
from urs6_pin.robot import Robot, counts_to_angles

__all__ = ["calibrate", "CalibrationResult", "Capture", "capture"]


@dataclass(frozen=True, eq=False)
class Capture:
    """One pose's measurement: ``kind`` (``"home"``, ``"fit"``, ``"holdout"``), ``index`` in its set,
    ``target`` (6,) the commanded theta, ``theta`` (6,) the mean encoder reading (rad), ``measurement`` the
    mean marker pose (None when no frame saw it), ``seen`` frames seen of ``frames``, ``deviations`` (seen, 6)
    each frame's ``[dt, dr]`` from the mean (m, rad), ``moved`` whether some motor's counts spread over more
    than ``max_count_change`` between the frames (only the frames at the most frequent counts are used),
    ``pose`` the commanded platform pose."""
    kind: str
    index: int
    target: np.ndarray
    theta: np.ndarray
    measurement: pin.SE3 | None = PoseField(optional=True)       # kept and handed out as copies
    seen: int
    frames: int
    deviations: np.ndarray
    moved: bool
    pose: pin.SE3 = PoseField()

    def __post_init__(self):
        for name in ("target", "theta", "deviations"):
            a = np.array(getattr(self, name), dtype=float)
            a.setflags(write=False)
            object.__setattr__(self, name, a)

    @property
    def usable(self) -> bool:
        return self.measurement is not None


def capture(robot: Robot, measure, frames: int, settle=None, frame_period: float = 1 / 30,
            max_count_change: int = 2):
    """``frames`` calls of ``measure()``, each right after ``settle()`` (which must keep the robot at its pose
    for at least a frame period: an active hold; None: ``robot.advance(frame_period)``, for a robot that holds
    itself), the encoder counts read with each.  The frames whose counts are the most frequent ones are the
    observation (the robot may rest a count or two apart between holds): returns ``(theta, mean pose or None,
    frames used, deviations, moved)`` (see :class:`Capture`; ``moved`` when the counts of the frames spread
    over more than ``max_count_change``)."""
    counts, meas = [], []
    for _ in range(frames):
        if settle is None:
            robot.advance(frame_period)
        else:
            settle()
        counts.append(tuple(int(c) for c in robot.read_encoders()))
        m = measure()
        if m is not None:
            try:
                m = as_pose(m, "measure()")
            except InvalidInput as e:
                raise CalibrationError(f"measure() returned something that is not a marker pose: {e}; it must "
                                       "return the marker's pose in the camera frame (pin.SE3 or 4x4, m) or None") from e
        meas.append(m)
    c = np.array(counts)
    moved = bool((c.max(0) - c.min(0)).max() > max_count_change)
    seen = [k for k, m in enumerate(meas) if m is not None]
    pool = seen if seen else list(range(frames))
    modal = max(set(counts[k] for k in pool), key=lambda v: sum(counts[k] == v for k in pool))
    theta = counts_to_angles(np.array(modal, dtype=float), robot.counts_per_turn)
    use = [meas[k] for k in seen if counts[k] == modal]
    if not use:
        return theta, None, 0, np.zeros((0, 6)), moved
    mean = mean_pose(use)
    dev = np.array([np.concatenate([s.translation - mean.translation, pin.log3(mean.rotation.T @ s.rotation)])
                    for s in use])
    return theta, mean, len(use), dev, moved


@dataclass(frozen=True, eq=False)
class CalibrationResult:
    """What :func:`calibrate` hands back: ``design`` the calibrated, validated :class:`Design`;
    ``identification`` (:class:`~urs6_pin.calibration.identification.Identification`); ``report``
    (:class:`~urs6_pin.calibration.report.CalibrationReport`); ``poses`` the :class:`CalibrationPoses`
    visited; ``captures`` every :class:`Capture`; ``zero`` the zero counts the design goes with (the robot's
    ``zero`` when it has one, else None: its encoders already read the design's theta)."""
    design: Design
    identification: Identification
    report: CalibrationReport
    poses: CalibrationPoses
    captures: tuple
    zero: np.ndarray | None

    def __post_init__(self):
        object.__setattr__(self, "captures", tuple(self.captures))
        if self.zero is not None:
            z = np.array(self.zero, dtype=np.int64)
            z.setflags(write=False)
            object.__setattr__(self, "zero", z)

    @property
    def camera(self) -> pin.SE3:
        """T_B_C identified: the camera in the base frame (a copy)."""
        return self.identification.camera

    def save(self, path, header: str | None = None) -> Path:
        """Write the calibrated design as a design file (``robot_description/urs6.yaml``'s format, read back by
        :func:`urs6_pin.load_design`; ``urs6 urdf --design path`` regenerates the URDF and MJCF from it),
        with a header of the calibration's results; returns the path."""
        r = self.report
        text = header if header is not None else (
            f"Calibrated by urs6_pin.calibration from {self.identification.layout.design.name} "
            f"({self.identification.layout.design.source}).\n"
            f"Identification: {r.fit_after.poses} poses, {r.n_kept} of {r.n_parameters} directions, condition "
            f"number {r.condition_number:.3g}.\n"
            f"Held-out poses ({r.holdout_after.poses}): before {r.holdout_before.text()}\n"
            f"  after {r.holdout_after.text()}\n"
            "The crank phases (stop-angle corrections) are in b0; the stop angles are the nominal ones, so the "
            f"zero counts of the homing hold{'' if self.zero is None else ': ' + str(self.zero.tolist())}.")
        return write_design(self.design, path, header=text)


def _holdout_errors(ident: Identification, theta, meas, guesses, before: bool) -> np.ndarray:
    if not len(theta):
        return np.zeros((0, 6))
    pred = ident.predict_marker(theta, guesses, before=before)
    return np.array([np.concatenate([p.translation - m.translation, pin.log3(m.rotation.T @ p.rotation)])
                     for p, m in zip(pred, meas)])


def calibrate(robot: Robot, design: Design, measure, *, poses=None, holdout=None, frames: int = 5, move_to=None,
              progress: bool | None = True, n_poses: int = 60, n_holdout: int = 10, frame_period: float = 1 / 30,
              speed: float = 0.5, gravity=None, noise: NoiseModel | None = None,
              max_count_change: int = 2, max_normalised_rms: float = 3.0, name: str | None = None,
              camera_prior=None,
              candidate_options: dict | None = None, identify_options: dict | None = None,
              motion_options: dict | None = None) -> CalibrationResult:
    """Calibrate ``robot`` (its encoders reading ``design``'s theta) with the camera behind ``measure``
    (module docstring).

    ``poses``: a :class:`CalibrationPoses` (from :func:`select_poses`) or a sequence of platform poses for the
    identification (then ``holdout``: a sequence of poses to validate on); default: chosen here
    (``n_poses``, ``n_holdout``, ``candidate_options`` for :func:`~urs6_pin.calibration.poses.candidate_poses`).
    ``frames`` per pose, ``frame_period`` s apart; ``move_to``: a callable ``move_to(theta)`` that moves the
    robot to the motor angles ``theta`` (6,) rad and returns with it settled and held (default: guarded
    joint moves at ``speed`` rad/s with gravity ``gravity`` in the base frame, ``motion_options`` passed on);
    ``noise``: the assumed :class:`NoiseModel` (default 0.4 mm, 0.35 deg per image and the design's
    encoders); ``identify_options`` for :func:`~urs6_pin.calibration.identification.identify`;
    ``max_normalised_rms`` of the held-out poses; ``progress``: a bar over the poses (None: on a terminal);
    ``camera_prior``: ``(T_B_C, sigma_position, sigma_rotation)`` when the camera's place in the base frame is
    known independently (a marker fixed to the base at a machined place, seen by the same camera): it pins the
    base frame, which the platform's motion alone gives only to about 1 mm (the report's home pose sigma).
    Raises :class:`CalibrationError` naming what is wrong (the marker unseen, too few poses, a fit or a
    validation the data refuse), and the motion's own errors (MotionError) if a move fails."""
    if not isinstance(design, Design):
        raise InvalidInput(f"design must be a urs6_pin Design, got {type(design).__name__}")
    if not callable(measure):
        raise InvalidInput(f"measure must be a callable returning the marker pose (pin.SE3) or None, got {measure!r}")
    if not (isinstance(frames, (int, np.integer)) and frames >= 1):
        raise InvalidInput(f"frames must be a positive integer, got {frames!r}")
    noise = NoiseModel(counts_per_turn=design.motor.encoder_counts) if noise is None else noise
    t_robot0 = robot.time
    last_pose = [design.home]
    if move_to is None:
        if gravity is None:
            gravity = getattr(robot, "gravity", None)
            gravity = GRAVITY_DOWN if gravity is None else np.array(gravity, dtype=float)
        ff = Feedforward(design, gravity=gravity)
        opts = dict(motion_options or {})

        def move_to(theta, settle_time=None):
            kw = dict(opts) if settle_time is None else dict(opts, settle_time=settle_time)
            move_joints(robot, design, theta, speed=speed, feedforward=ff, guess=last_pose[0], progress=False,
                        description="calibration move", **kw)

        def hold(theta):
            move_to(theta, settle_time=frame_period)        # an active hold of at least one frame period
    else:
        def hold(theta):
            move_to(theta)

    captures: list[Capture] = []

    def visit(kind, index, pose, target):
        target = np.asarray(target, dtype=float)
        move_to(target)
        last_pose[0] = pose
        th, m, seen, dev, moved = capture(robot, measure, int(frames), lambda: hold(target), frame_period,
                                          max_count_change)
        c = Capture(kind, index, target, th, m, seen, int(frames), dev, moved, pose)
        captures.append(c)
        return c

    # 1. home and the first camera estimate
    home = design.home
    c_home = visit("home", 0, home, np.zeros(6))
    if c_home.measurement is None:
        raise CalibrationError(f"measure() saw no marker at home in {frames} frames: the camera must see the marker "
                               f"(id {design.marker.marker_id}, {design.marker.dictionary}, "
                               f"{design.marker.marker_length} m) with the platform at home, and measure() return its "
                               "pose in the camera frame")
    T_B_P = forward_kinematics(design, c_home.theta, guess=home)
    camera0 = T_B_P * design.marker.pose * c_home.measurement.inverse()
    id_opts = dict(identify_options or {})
    if camera_prior is not None:
        id_opts["camera_prior"] = camera_prior
        camera0 = as_pose(tuple(camera_prior)[0], "camera_prior pose")

    # 2. the poses
    if poses is None:
        poses = select_poses(design, camera0, n_poses=n_poses, n_holdout=n_holdout, noise=noise, frames=frames,
                             **(candidate_options or {}))
    elif not isinstance(poses, CalibrationPoses):
        fit = [as_pose(p, "poses") for p in poses]
        hold = [as_pose(p, "holdout") for p in (holdout or [])]
        th_fit = np.array([inverse_kinematics(design, p) for p in fit]).reshape(-1, 6)
        th_hold = np.array([inverse_kinematics(design, p) for p in hold]).reshape(-1, 6)
        order = tuple([("fit", i) for i in range(len(fit))] + [("holdout", j) for j in range(len(hold))])
        poses = CalibrationPoses(fit, th_fit, hold, th_hold, order, math.nan, math.nan, len(fit))

    # 3. the visits
    bar = tqdm(total=len(poses.order), desc="calibration poses", unit="pose", leave=False,
               disable=None if progress is None else not progress)
    try:
        for kind, i, pose, th in poses.visits():
            visit(kind, i, pose, th)
            bar.update(1)
        move_to(np.zeros(6))                          # back home
    finally:
        bar.close()
    robot_time = robot.time - t_robot0

    # 4. identification
    fit = [c for c in captures if c.kind in ("home", "fit")]
    hold = [c for c in captures if c.kind == "holdout"]
    usable = [c for c in fit if c.usable]
    unseen = sum(c.measurement is None for c in captures)
    moved = sum(c.moved for c in captures)
    if len(usable) < id_opts.get("min_poses", 20):
        raise CalibrationError(f"the marker was measured at only {len(usable)} of {len(fit)} identification poses "
                               f"({unseen} poses without a detection, {moved} with the robot moving during the "
                               "capture): check the camera sees the marker across the workspace, or choose poses "
                               "it sees (candidate_options max_facing / max_view)")
    ident = identify(design, np.array([c.theta for c in usable]), [c.measurement for c in usable],
                     frames=np.array([c.seen for c in usable]), camera=camera0, guesses=[c.pose for c in usable],
                     noise=noise, **id_opts)

    # 5. held-out validation
    hold_ok = [c for c in hold if c.usable]
    th_h = np.array([c.theta for c in hold_ok]).reshape(-1, 6)
    meas_h = [c.measurement for c in hold_ok]
    guess_h = [c.pose for c in hold_ok]
    e_before = _holdout_errors(ident, th_h, meas_h, guess_h, before=True)
    e_after = _holdout_errors(ident, th_h, meas_h, guess_h, before=False)
    notes = []
    if hold_ok:
        pr = predict(ident.layout, ident.x, th_h, np.array([p.rotation for p in guess_h]),
                     np.array([p.translation for p in guess_h]), jacobian=True)
        W = noise.whitening(pr.dM_dtheta, np.array([c.seen for c in hold_ok]))
        z = np.einsum("nij,nj->ni", W, pose_errors(pr, np.array([m.rotation for m in meas_h]),
                                                    np.array([m.translation for m in meas_h])))
        rms = float(np.sqrt(np.mean(z ** 2)))
        if rms > max_normalised_rms:
            ep, er = np.linalg.norm(e_after[:, :3], axis=1), np.linalg.norm(e_after[:, 3:], axis=1)
            raise CalibrationError(f"the calibrated model predicts the {len(hold_ok)} held-out poses to {rms:.1f} times "
                                   f"the assumed noise (position RMS {1e3 * np.sqrt(np.mean(ep ** 2)):.3f} mm, rotation "
                                   f"RMS {math.degrees(np.sqrt(np.mean(er ** 2))):.3f} deg): it fits its own poses but "
                                   "not the robot; measure more poses, or check that the robot is still between "
                                   "the frames of a capture")
    else:
        notes.append("No held-out pose was measured: the calibrated model is not validated on poses it did not fit.")

    # 6. the design
    try:
        calibrated = ident.design(name=name)
    except DesignError as e:
        raise CalibrationError(f"the identified geometry is not a valid design: {e}") from e
    dev = [c.deviations for c in captures if c.seen > 1]
    if dev:
        d = np.vstack(dev)
        dof = sum(c.seen - 1 for c in captures if c.seen > 1)
        scatter = (float(np.sqrt((d[:, :3] ** 2).sum() / (3 * dof))), float(np.sqrt((d[:, 3:] ** 2).sum() / (3 * dof))))
    else:
        scatter = (math.nan, math.nan)
    zero = getattr(robot, "zero", None)
    zero = None if zero is None else np.array(zero, dtype=np.int64)
    report = build_report(ident, holdout_before=e_before, holdout_after=e_after, unseen=unseen, moved=moved,
                          frame_scatter=scatter, robot_time=robot_time, zero=zero, notes=notes)
    return CalibrationResult(calibrated, ident, report, poses, tuple(captures), zero)
