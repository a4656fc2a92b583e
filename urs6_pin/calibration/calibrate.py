"""The calibration procedure on a robot: drive the homed robot through poses chosen for identifiability,
measure the marker with the fixed camera at each, identify the geometry, validate it on held-out poses, and
hand back a calibrated :class:`~urs6_pin.model.design.Design` with its report.

:func:`calibrate` works with any :class:`~urs6_pin.robot.Robot` whose encoders read the design's theta (a
:class:`~urs6_pin.calibration.encoders.HomedRobot`, or a plant zeroed at home) and any ``measure()``
callable that returns the marker's pose in the camera frame (``pin.SE3`` or 4x4, m) or None when it does not
see it (on the simulator: :class:`urs6_pin.sim.RenderedCamera`, the vision scene's camera rendered and the
marker detected).  Its steps (the defaults):

1. Home: move to theta = 0 and capture (below); the marker must be seen there.  The first camera estimate
   is ``T_B_C = T_B_P T_P_M T_C_M^-1`` with the nominal DKP.
2. Poses: :func:`urs6_pin.calibration.poses.select_poses` (150 identification poses chosen greedily for the
   log det of the information among candidates across the 10 cm sphere with tilt and torsion up to
   :data:`CALIBRATION_TILT` = 35 deg, 10 held-out poses spread over the rest, all in a nearest-neighbour order),
   or the ``poses`` given.
3. At each pose: a guarded joint move to the nominal IKP angles (:func:`urs6_pin.calibration.motion.
   move_joints` at 1 rad/s, or ``move_to(theta)`` when given), then the *capture* (:func:`capture`): ``frames``
   (4) calls of ``measure()``, each after an active hold of at least ``frame_period`` (30 Hz) at the pose's
   target moved by up to :data:`DITHER_COUNTS` encoder counts per motor (a short settling move, 0.04-0.1 s;
   a drive left on its last current lets the robot sag), the encoder counts read with each.  A motor whose
   counts toggled between two neighbours over the hold's settled window sat on the edge between them: its
   angle is that edge (to about a tenth of a count, :data:`EDGE_VARIANCE`), the others are their readings
   (half a count either way, :data:`READING_VARIANCE`).  The frames are grouped by their angles: each group
   is an *observation* (its angles as theta, the mean of its frames,
   :func:`~urs6_pin.calibration.identification.mean_pose`).  A pose where no frame sees the marker is
   skipped.  On the simulated robot as built the whole run (161 poses) takes about 130 s of robot time.
4. Back home; :func:`~urs6_pin.calibration.identification.identify` on the observations of the identification
   poses seen (home included), with the assumed noise; then (``estimate_noise``) the noise estimated from
   that fit's residuals (:func:`~urs6_pin.calibration.noise.estimate_camera_noise`: the camera's across the
   image, in depth and in rotation, and a factor of the modelled quantisation) and the identification
   repeated with it, dropping the directions the data tell less well than the build tolerance (scaled
   singular value below ``refit_threshold`` = 1).
5. Validation: the calibrated model's marker poses against the measured ones at the held-out poses; refused
   (:class:`~urs6_pin.exceptions.CalibrationError`) when their whitened RMS exceeds ``max_normalised_rms``
   (the fit explains its own poses, not the robot).
6. The calibrated design: :meth:`~urs6_pin.calibration.parameters.ParameterLayout.to_design` -- the crank
   phase corrections in b0, so the homed robot's theta is the calibrated design's theta: the stop angles
   and the zero counts stay those of the homing (``result.zero``), re-homing with the calibrated design
   gives the same zero.  ``result.save(path)`` writes it as a design file; ``urs6 urdf --design path``
   regenerates the URDF, closures and MJCF from it.

Decisions (figures: benchmarks/RESULTS.md, "Calibration (issue 18)")
    What the accuracy is.  The report's held-out residuals compare the model with the camera; what the
    robot is for, the true platform against a pose commanded with the calibrated design by position control,
    needs the truth and is measured where there is one (the simulated robot as built:
    ``controllers.scenarios.calibration_cell``) in the *camera frame*, the frame the task is seen in
    (:mod:`urs6_pin.calibration.report` says why: the base frame is the convention of the motor points'
    Kabsch fit, which the camera sees only through the legs).
    Where it is limited.  The platform frame is the Kabsch frame of the six ball centres, 23 mm from P: its
    orientation relative to the marker is seen only through how the platform moves, and a ball centre moved
    along its distal link with the distal length the other way changes that motion only when the platform
    turns well away from home.  With poses tilted up to 20 deg (the candidates' default) the data place that
    orientation to about 0.3 deg (one sigma, 60 poses; the first robot calibrated so commanded its platform
    0.68 deg off in the camera frame, median); tilts and torsions up to 35 deg (beyond the 30 deg of the
    verified workspace, so each candidate is checked: reach, limits and clearance with margins, the marker
    within 40 deg of face-on) halve it.  What is left is the encoders' and the detector's.  One count
    (1.5 mrad) moves the marker by about 0.1 mm and 0.1 deg, and a robot held by an integrating controller
    on quantised angles rests at a count edge, so a plain reading is half a count off either way (variance
    q^2/4, not q^2/12) and the frames at one count share it -- but in three readings out of four the counts
    toggle between two neighbours while the motor is held, and then the angle is the edge between them:
    the calibration uses it, and dithers each frame's hold so that the frames of a pose sit on different
    edges.  The detector's pose of the 40 mm marker at 0.55 m is 5 um across the image and 0.1 mm in depth
    per image, with per-pose biases of about 0.07 mm in depth that no number of frames removes.  Hence the
    noise estimated rather than assumed (the default 0.4 mm / 0.35 deg per image is a safe start for any
    camera; the estimate weighs depth, the image plane and the encoders as the data deserve), and many poses
    with few frames each (the errors fall as 1/sqrt(poses)): 150 poses take about 130 s of robot time against
    the 3 minutes allowed.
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
from urs6_pin.calibration.noise import NoiseModel, estimate_camera_noise
from urs6_pin.calibration.poses import CalibrationPoses, select_poses
from urs6_pin.calibration.prediction import pose_errors, predict
from urs6_pin.calibration.report import CalibrationReport, build_report
from urs6_pin.conventions import GRAVITY_DOWN
from urs6_pin.dynamics.feedforward import Feedforward
from urs6_pin.exceptions import CalibrationError, DesignError, InvalidInput
from urs6_pin.inputs import PoseField, as_pose, finite_number
from urs6_pin.model.design import Design
from urs6_pin.model.design_writer import write_design
from urs6_pin.model.kinematics import forward_kinematics, inverse_kinematics
from urs6_pin.robot import Robot, counts_to_angles

__all__ = ["calibrate", "CalibrationResult", "Capture", "Observation", "capture", "DITHER_COUNTS",
           "CALIBRATION_TILT", "EDGE_VARIANCE", "READING_VARIANCE"]


@dataclass(frozen=True, eq=False)
class Observation:
    """The frames of one capture that read the same encoder counts (and sat on the same count edges):
    ``theta`` (6,) rad the angles of those readings (:func:`capture`), ``measurement`` the mean marker pose of
    those frames (camera frame, m), ``frames`` how many, ``encoder_scale`` (6,) each angle's quantisation
    variance in units of q^2/12 (:data:`EDGE_VARIANCE`, :data:`READING_VARIANCE`; 1 when not known)."""
    theta: np.ndarray
    measurement: pin.SE3 = PoseField()
    frames: int = 1
    encoder_scale: np.ndarray = None

    def __post_init__(self):
        a = np.array(self.theta, dtype=float)
        a.setflags(write=False)
        object.__setattr__(self, "theta", a)
        sc = np.ones(6) if self.encoder_scale is None else np.array(self.encoder_scale, dtype=float)
        sc.setflags(write=False)
        object.__setattr__(self, "encoder_scale", sc)


@dataclass(frozen=True, eq=False)
class Capture:
    """One pose's measurement: ``kind`` (``"home"``, ``"fit"``, ``"holdout"``), ``index`` in its set,
    ``target`` (6,) the commanded theta, ``theta`` (6,) the encoder reading of the largest group of frames
    (rad), ``measurement`` its mean marker pose (None when no frame saw it), ``seen`` frames in that group of
    ``frames``, ``deviations`` (n, 6) each seen frame's ``[dt, dr]`` from the mean of its group (m, rad),
    ``moved`` whether some motor's counts spread over more than the dither explains plus
    ``max_count_change`` between the frames, ``pose`` the commanded platform pose, ``observations`` every
    group of seen frames with equal counts (:class:`Observation`, largest first: what the identification
    uses; the frames of a dithered capture rest a count or two apart, :func:`capture`)."""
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
    observations: tuple = ()

    def __post_init__(self):
        for name in ("target", "theta", "deviations"):
            a = np.array(getattr(self, name), dtype=float)
            a.setflags(write=False)
            object.__setattr__(self, name, a)
        obs = tuple(self.observations)
        if not obs and self.measurement is not None:
            obs = (Observation(self.theta, self.measurement, int(self.seen)),)
        object.__setattr__(self, "observations", obs)

    @property
    def usable(self) -> bool:
        return self.measurement is not None


EDGE_VARIANCE = 0.1
"""The quantisation variance (units of q^2/12, q one count) of a motor angle read on a count edge: its counts
toggled between two neighbours while it was held, so it sat on the edge between them (within about a tenth
of a count)."""

READING_VARIANCE = 3.0
"""The same for a plain reading (no toggle): a robot held by an integrating controller on quantised angles
rests at a count edge, above or below it, so its reading is half a count off either way (q^2/4)."""


def _frame_angles(counts, held, counts_per_turn: int):
    """The motor angles (6,) rad of one frame's reading ``counts`` and their variance scales (6,): a motor
    whose counts toggled between two neighbours over the hold ``held`` (a MotionResult's ``counts_low`` /
    ``counts_high``, or None) sat on the edge between them, its angle that edge less half a count (the same
    mean offset from the truth as a plain reading's, which the crank phase carries: so both kinds fit one
    model); the others read their counts."""
    c = np.asarray(counts, dtype=float)
    angle = c.copy()
    scale = np.full(6, READING_VARIANCE if held is not None else 1.0)
    low = getattr(held, "counts_low", None)
    high = getattr(held, "counts_high", None)
    if low is not None and high is not None:
        lo, hi = np.asarray(low, dtype=float), np.asarray(high, dtype=float)
        edge = (hi - lo == 1) & ((c == lo) | (c == hi))
        angle[edge] = hi[edge] - 0.5
        scale[edge] = EDGE_VARIANCE
    else:
        scale[:] = 1.0
    return counts_to_angles(angle, counts_per_turn), scale


def capture(robot: Robot, measure, frames: int, settle=None, frame_period: float = 1 / 30,
            max_count_change: int = 2, dither_counts: float = 0.0):
    """``frames`` calls of ``measure()``, each right after ``settle(k)`` for frame k (which must keep the robot
    at its pose, or dithered around it, for at least a frame period: an active hold; it may return the hold's
    :class:`~urs6_pin.calibration.motion.MotionResult`, whose counts over the settled window tell the motors
    that sat on a count edge; None: ``robot.advance(frame_period)``, for a robot that holds itself), the encoder
    counts read with each.  The seen frames are grouped by their angles (:func:`_frame_angles`): each group
    is an :class:`Observation` (its angles, the mean of its frames), largest first.  Returns ``(theta, mean
    pose or None, frames used, deviations, moved, observations)`` where the first three are the largest
    group's (see :class:`Capture`); ``moved`` when the counts of the frames spread over more than
    ``max_count_change + 2 dither_counts`` (the dither's own span, counts)."""
    counts, meas, angles = [], [], []
    for k in range(frames):
        if settle is None:
            robot.advance(frame_period)
            held = None
        else:
            held = settle(k)
        c = tuple(int(v) for v in robot.read_encoders())
        counts.append(c)
        angles.append(_frame_angles(c, held, robot.counts_per_turn))
        m = measure()
        if m is not None:
            try:
                m = as_pose(m, "measure()")
            except InvalidInput as e:
                raise CalibrationError(f"measure() returned something that is not a marker pose: {e}; it must "
                                       "return the marker's pose in the camera frame (pin.SE3 or 4x4, m) or None") from e
        meas.append(m)
    c = np.array(counts)
    moved = bool((c.max(0) - c.min(0)).max() > max_count_change + 2.0 * dither_counts)
    seen = [k for k, m in enumerate(meas) if m is not None]
    pool = seen if seen else list(range(frames))
    groups: dict = {}
    for k in pool:
        key = (counts[k], tuple(angles[k][1] == EDGE_VARIANCE))
        groups.setdefault(key, []).append(k)
    ordered = sorted(groups.values(), key=lambda ks: (-len(ks), ks[0]))     # largest, then first seen
    if not seen:
        return angles[ordered[0][0]][0], None, 0, np.zeros((0, 6)), moved, ()
    obs, dev = [], []
    for ks in ordered:
        frames_k = [meas[k] for k in ks]
        mean = mean_pose(frames_k)
        theta_k, scale_k = angles[ks[0]]
        obs.append(Observation(theta_k, mean, len(ks), scale_k))
        dev += [np.concatenate([f.translation - mean.translation, pin.log3(mean.rotation.T @ f.rotation)])
                for f in frames_k]
    first = obs[0]
    return first.theta.copy(), first.measurement, first.frames, np.array(dev).reshape(-1, 6), moved, tuple(obs)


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


def _noise_text(n: NoiseModel) -> str:
    return (f"per image {n.sigma_position * 1e3:.4f} mm across, {n.sigma_depth * 1e3:.4f} mm in depth, "
            f"{math.degrees(n.sigma_rotation):.4f} deg")


def _holdout_errors(ident: Identification, theta, meas, guesses, before: bool) -> np.ndarray:
    if not len(theta):
        return np.zeros((0, 6))
    pred = ident.predict_marker(theta, guesses, before=before)
    return np.array([np.concatenate([p.translation - m.translation, pin.log3(m.rotation.T @ p.rotation)])
                     for p, m in zip(pred, meas)])


DITHER_COUNTS = 1.5
"""Encoder counts (per motor, uniform in +- this) by which each frame's hold target is moved off the pose's
target (:func:`calibrate`'s ``dither``): the robot then rests on another count edge from frame to frame, so
the quantisation errors of the frames are independent and average out like the camera's noise (module
docstring, "Decisions")."""

CALIBRATION_TILT = math.radians(35.0)
"""rad: the tilt and torsion range of the calibration's candidate poses (``max_tilt`` and ``max_torsion`` of
:func:`~urs6_pin.calibration.poses.candidate_poses`, unless ``candidate_options`` give them; module
docstring, "Decisions")."""


def calibrate(robot: Robot, design: Design, measure, *, poses=None, holdout=None, frames: int = 4, move_to=None,
              progress: bool | None = True, n_poses: int = 150, n_holdout: int = 10, frame_period: float = 1 / 30,
              speed: float = 1.0, gravity=None, noise: NoiseModel | None = None,
              max_count_change: int = 2, max_normalised_rms: float = 3.0, name: str | None = None,
              camera_prior=None, dither: float = DITHER_COUNTS, seed: int = 0, estimate_noise: bool | None = None,
              refit_threshold: float = 1.0,
              candidate_options: dict | None = None, identify_options: dict | None = None,
              motion_options: dict | None = None) -> CalibrationResult:
    """Calibrate ``robot`` (its encoders reading ``design``'s theta) with the camera behind ``measure``
    (module docstring).

    ``poses``: a :class:`CalibrationPoses` (from :func:`select_poses`) or a sequence of platform poses for the
    identification (then ``holdout``: a sequence of poses to validate on); default: chosen here
    (``n_poses``, ``n_holdout``, ``candidate_options`` for :func:`~urs6_pin.calibration.poses.candidate_poses`,
    whose ``max_tilt`` and ``max_torsion`` default to :data:`CALIBRATION_TILT` here).
    ``frames`` per pose, ``frame_period`` s apart, each after a hold at the pose's target moved by up to
    ``dither`` encoder counts per motor (uniform, from a generator seeded with ``seed``; 0: no dither);
    ``move_to``: a callable ``move_to(theta)`` that moves the
    robot to the motor angles ``theta`` (6,) rad and returns with it settled and held (default: guarded
    joint moves at ``speed`` rad/s with gravity ``gravity`` in the base frame, ``motion_options`` passed on);
    ``noise``: the assumed :class:`NoiseModel` (default 0.4 mm, 0.35 deg per image and the design's
    encoders: a camera's noise is seldom known better before it is measured); ``estimate_noise`` (default: when
    ``noise`` is not given): the camera's per-image noise then estimated from the residuals of that first fit
    (:func:`~urs6_pin.calibration.noise.estimate_camera_noise`: lateral, depth and rotation apart) and the fit
    repeated with it, dropping the directions below ``refit_threshold`` (scaled singular value: 1, the data
    tell them less well than the build tolerance; unless ``identify_options`` give a threshold);
    ``identify_options`` for :func:`~urs6_pin.calibration.identification.identify`;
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
    dither = finite_number(dither, "dither", nonnegative=True)
    noise_given = noise
    noise = NoiseModel(counts_per_turn=design.motor.encoder_counts) if noise is None else noise
    refit_threshold = finite_number(refit_threshold, "refit_threshold", positive=True)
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
            return move_joints(robot, design, theta, speed=speed, feedforward=ff, guess=last_pose[0],
                               progress=False, description="calibration move", **kw)

        def hold(theta):
            return move_to(theta, settle_time=frame_period)  # an active hold of at least one frame period
    else:
        def hold(theta):
            return move_to(theta)
    count = 2.0 * math.pi / robot.counts_per_turn
    rng = np.random.default_rng(seed)
    lo, hi = design.limits.theta[:, 0], design.limits.theta[:, 1]

    captures: list[Capture] = []

    def visit(kind, index, pose, target):
        target = np.asarray(target, dtype=float)
        move_to(target)
        last_pose[0] = pose
        offsets = rng.uniform(-dither, dither, (int(frames), 6)) * count

        def settle(k):
            return hold(np.clip(target + offsets[k], lo, hi))   # within the stops (a pose's target is 5 deg inside)
        th, m, seen, dev, moved, obs = capture(robot, measure, int(frames), settle, frame_period,
                                               max_count_change, dither)
        c = Capture(kind, index, target, th, m, seen, int(frames), dev, moved, pose, obs)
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
        cand_opts = dict(max_tilt=CALIBRATION_TILT, max_torsion=CALIBRATION_TILT)
        cand_opts.update(candidate_options or {})
        poses = select_poses(design, camera0, n_poses=n_poses, n_holdout=n_holdout, noise=noise, frames=frames,
                             **cand_opts)
    elif not isinstance(poses, CalibrationPoses):
        fit = [as_pose(p, "poses") for p in poses]
        hold_poses = [as_pose(p, "holdout") for p in (holdout or [])]
        th_fit = np.array([inverse_kinematics(design, p) for p in fit]).reshape(-1, 6)
        th_hold = np.array([inverse_kinematics(design, p) for p in hold_poses]).reshape(-1, 6)
        order = tuple([("fit", i) for i in range(len(fit))] + [("holdout", j) for j in range(len(hold_poses))])
        poses = CalibrationPoses(fit, th_fit, hold_poses, th_hold, order, math.nan, math.nan, len(fit))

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

    # 4. identification: every observation (a group of frames at equal counts) of the poses seen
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
    fit_obs = [(k, c, o) for k, c in enumerate(usable) for o in c.observations]
    enc_fit = np.array([o.encoder_scale for _, _, o in fit_obs])
    ident = identify(design, np.array([o.theta for _, _, o in fit_obs]), [o.measurement for _, _, o in fit_obs],
                     frames=np.array([o.frames for _, _, o in fit_obs]), camera=camera0,
                     guesses=[c.pose for _, c, _ in fit_obs], noise=noise, encoder_scale=enc_fit, **id_opts)
    fit_pose_of = np.array([k for k, _, _ in fit_obs])
    ident_seconds = ident.seconds
    notes = []
    noise_estimated = False
    if estimate_noise or (estimate_noise is None and noise_given is None):
        inl = ident.inliers
        th_fit = np.array([o.theta for _, _, o in fit_obs])
        pr1 = predict(ident.layout, ident.x, th_fit[inl], ident.R[inl], ident.p[inl], jacobian=True)
        est = estimate_camera_noise(ident.errors_after[inl], pr1.dM_dtheta,
                                    np.array([o.frames for _, _, o in fit_obs])[inl], noise.counts_per_turn,
                                    ident.n_kept, encoder_scale=enc_fit[inl])
        opts2 = dict(id_opts)
        opts2.setdefault("threshold", refit_threshold)
        try:
            ident = identify(design, th_fit, [o.measurement for _, _, o in fit_obs],
                             frames=np.array([o.frames for _, _, o in fit_obs]), camera=camera0,
                             guesses=[c.pose for _, c, _ in fit_obs], noise=est, encoder_scale=enc_fit, **opts2)
            noise, noise_estimated = est, True
            ident_seconds += ident.seconds
        except CalibrationError as e:
            notes.append(f"The fit with the camera noise estimated from the first fit's residuals ({_noise_text(est)}) "
                         f"was refused ({e}); the first fit, with the assumed noise, is kept.")

    # 5. held-out validation
    hold_obs = [(k, c, o) for k, c in enumerate(c for c in hold if c.usable) for o in c.observations]
    th_h = np.array([o.theta for _, _, o in hold_obs]).reshape(-1, 6)
    meas_h = [o.measurement for _, _, o in hold_obs]
    guess_h = [c.pose for _, c, _ in hold_obs]
    hold_pose_of = np.array([k for k, _, _ in hold_obs], dtype=int)
    e_before = _holdout_errors(ident, th_h, meas_h, guess_h, before=True)
    e_after = _holdout_errors(ident, th_h, meas_h, guess_h, before=False)
    if hold_obs:
        pr = predict(ident.layout, ident.x, th_h, np.array([p.rotation for p in guess_h]),
                     np.array([p.translation for p in guess_h]), jacobian=True)
        W = noise.whitening(pr.dM_dtheta, np.array([o.frames for _, _, o in hold_obs]),
                            np.array([o.encoder_scale for _, _, o in hold_obs]))
        z = np.einsum("nij,nj->ni", W, pose_errors(pr, np.array([m.rotation for m in meas_h]),
                                                    np.array([m.translation for m in meas_h])))
        rms = float(np.sqrt(np.mean(z ** 2)))
        if rms > max_normalised_rms:
            n_hold = len(set(hold_pose_of.tolist()))
            ep, er = np.linalg.norm(e_after[:, :3], axis=1), np.linalg.norm(e_after[:, 3:], axis=1)
            raise CalibrationError(f"the calibrated model predicts the {n_hold} held-out poses to {rms:.1f} times "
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
    dof = sum(o.frames - 1 for c in captures for o in c.observations)
    if dof > 0:
        d = np.vstack([c.deviations for c in captures if len(c.deviations)])
        scatter = (float(np.sqrt((d[:, :3] ** 2).sum() / (3 * dof))), float(np.sqrt((d[:, 3:] ** 2).sum() / (3 * dof))))
    else:
        scatter = (math.nan, math.nan)
    zero = getattr(robot, "zero", None)
    zero = None if zero is None else np.array(zero, dtype=np.int64)
    report = build_report(ident, holdout_before=e_before, holdout_after=e_after, unseen=unseen, moved=moved,
                          frame_scatter=scatter, robot_time=robot_time, zero=zero, notes=notes,
                          fit_pose_of=fit_pose_of, holdout_pose_of=hold_pose_of, identification_time=ident_seconds,
                          noise=dict(sigma_position=noise.sigma_position, sigma_depth=noise.sigma_depth,
                                     sigma_rotation=noise.sigma_rotation, counts_per_turn=noise.counts_per_turn,
                                     encoder_factor=noise.encoder_factor, estimated=noise_estimated))
    return CalibrationResult(calibrated, ident, report, poses, tuple(captures), zero)
