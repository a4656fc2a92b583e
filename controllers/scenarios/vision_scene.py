"""The vision-guided scene in the simulator: a fixed camera, the robot on a
passive arm the operator moves, the marker on the platform; and the tracking
experiment of paper sec. 9 (the marker brought to the image centre at
0.55 m while the base moves).

World frame W (fixed; the camera and the hole block live in it): the robot
is mounted on its side as in the paper's set-up (gravity along -Y_W; at the
reference base pose the base frame is W, so gravity is along the base's -Y
and the tool points along +Z_W, horizontally, at the task).  The operator
moves the base on the passive arm (:class:`OperatorMotion`): three
translations and one rotation about an axis close to the base (the paper's
passive mechanism), the axis along Z_W (the tool axis) through a point 12 cm
below the base's centre, so that the rotation keeps the tool parallel to the
hole axis; smooth minimum-jerk segments between waypoints.

The camera (:func:`default_scene`): ``Camera.default_webcam()`` placed so
that the marker, with the platform at the *taught pose* (home + 1 cm in X
and Y, home orientation, the base at its reference pose), is at the image
centre 0.55 m from the optical centre (the paper's test target), seen 15 deg
above its face normal (a face-on view determines the marker's rotation
weakly: urs6_pin.vision.marker).  The target marker pose ``T_C_M*`` is that pose:
position (0, 0, 0.55) m exactly.  The hole block (optional) is fixed in the
world with the peg of the taught pose ``gap`` short of its top face, hole
on the peg's axis: the taught pose is "peg over the hole", as a person
teaching the task would record it.

The estimator's gravity is what an accelerometer on the base would read,
``R_WB^T (g_W - a_B)``, the simulator's effective gravity
(:mod:`urs6_pin.sim`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from controllers.base import Fault
from controllers.state import StateEstimator
from controllers.trajectory import minimum_jerk
from controllers.vision_guided import VisionGuidedController
from urs6_pin.conventions import STANDARD_GRAVITY
from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import as_float_array, as_pose
from urs6_pin.model.design import Design
from urs6_pin.sim import BaseMotion, Simulator
from urs6_pin.sim.contact import CompliantContact, HoleBlock
from urs6_pin.sim.vision_process import CameraConfig, SimulatedVision
from urs6_pin.vision import Camera
from urs6_pin.vision.frames import marker_in_camera, marker_on_platform, target_platform_position

__all__ = ["WORLD_GRAVITY", "VisionScene", "default_scene", "OperatorMotion", "ARM_AXIS", "ARM_AXIS_POINT",
           "moving_base_motion", "pushed_too_far_motion", "TrackingRun", "run_tracking", "base_gravity",
           "block_contact"]

WORLD_GRAVITY = (0.0, -STANDARD_GRAVITY, 0.0)   # the paper's set-up: the robot on its side
ARM_AXIS = (0.0, 0.0, 1.0)                     # the passive arm's rotation axis, world frame (the tool axis)
ARM_AXIS_POINT = (0.0, -0.12, 0.0)             # a point of that axis, m, world frame: 12 cm below the base centre


def _look_at(position: np.ndarray, target: np.ndarray, down: np.ndarray) -> pin.SE3:
    """Camera pose (OpenCV frame: z forward, y down) at ``position`` looking at ``target``, image y near ``down``."""
    z = target - position
    z /= np.linalg.norm(z)
    y = down - (down @ z) * z
    y /= np.linalg.norm(y)
    return pin.SE3(np.column_stack([np.cross(y, z), y, z]), position.copy())


@dataclass(frozen=True, eq=False)
class VisionScene:
    """The fixed parts of the scene (module docstring); poses are ``pin.SE3``.

    ``camera`` (:class:`urs6_pin.vision.Camera`) at ``camera_pose`` (T_W_C, world frame); ``marker_pose``
    (T_P_M); ``marker_target`` (T_C_M*, camera frame); ``taught_pose`` (platform in the base frame at the
    reference base pose ``reference_base``, T_W_B); ``block`` (a :class:`urs6_pin.sim.contact.HoleBlock`
    placed in the world, or None); ``world_gravity`` (3,) m/s^2."""
    design: Design
    camera: Camera
    camera_pose: pin.SE3
    marker_pose: pin.SE3
    marker_target: pin.SE3
    taught_pose: pin.SE3
    reference_base: pin.SE3
    block: HoleBlock | None
    world_gravity: tuple = WORLD_GRAVITY

    def marker_in_camera(self, base_pose, platform_pose) -> pin.SE3:
        """T_C_M = T_W_C^-1 T_W_B T_B_P T_P_M: the true marker pose in the camera frame, for the base at
        ``base_pose`` (T_W_B) and the platform at ``platform_pose`` (T_B_P)."""
        return marker_in_camera(self.camera_pose, base_pose * platform_pose, self.marker_pose)

    def marker_error(self, base_pose, platform_pose) -> np.ndarray:
        """(3,) m, camera frame: the true marker position minus its target position."""
        return self.marker_in_camera(base_pose, platform_pose).translation - self.marker_target.translation

    def camera_in_base(self, base_pose) -> pin.SE3:
        """The true T_B_C for the base at ``base_pose`` (T_W_B)."""
        return base_pose.actInv(self.camera_pose)

    def target_position(self, base_pose) -> np.ndarray:
        """(3,) m, base frame: the position of P (home orientation) that puts the marker on its target, for
        the base at ``base_pose`` (the truth the controller estimates; not clamped)."""
        return target_platform_position(self.camera_in_base(base_pose), self.marker_target.translation,
                                        self.marker_pose, self.design.home.rotation)

    def camera_config(self, **kw) -> CameraConfig:
        """The :class:`~urs6_pin.sim.vision_process.CameraConfig` of this camera and marker."""
        mk = self.design.marker
        return CameraConfig.of(self.camera, marker_id=mk.marker_id, marker_length=mk.marker_length,
                               plate_size=mk.plate_size, dictionary=mk.dictionary, **kw)


def default_scene(design: Design, *, taught_offset=(0.01, 0.01, 0.0), distance: float = 0.55,
                  elevation_deg: float = 15.0, block: bool = True, gap: float = 0.003) -> VisionScene:
    """The scene of the module docstring.  ``taught_offset`` (m, base frame) of the taught pose from home;
    ``distance`` (m) of the marker from the camera at the taught pose; ``elevation_deg`` of the camera above
    the marker's face normal; ``block``: place the hole block, its top face ``gap`` (m) beyond the peg tip."""
    ref = pin.SE3.Identity()
    home = design.home
    taught = pin.SE3(home.rotation, home.translation + as_float_array(taught_offset, "taught_offset", (3,)))
    T_P_M = marker_on_platform(design)
    M = ref * taught * T_P_M
    n = M.rotation[:, 2]                                   # marker face normal, world
    up = -np.asarray(WORLD_GRAVITY) / STANDARD_GRAVITY
    side = up - (up @ n) * n
    side /= np.linalg.norm(side)
    e = math.radians(elevation_deg)
    cam_pos = M.translation + distance * (math.cos(e) * n + math.sin(e) * side)
    T_W_C = _look_at(cam_pos, M.translation, -up)
    T_C_M = marker_in_camera(T_W_C, ref * taught, T_P_M)
    target = pin.SE3(T_C_M.rotation, np.array([0.0, 0.0, distance]))      # exact: image centre at `distance`
    hole = None
    if block:
        W_P = ref * taught
        axis = W_P.rotation[:, 2]
        tip = W_P.act(np.array([0.0, 0.0, design.shapes.tool_length]))
        hole = HoleBlock(pin.SE3(W_P.rotation @ pin.rpy.rpyToMatrix(math.pi, 0.0, 0.0), tip + gap * axis))
    return VisionScene(design, Camera.default_webcam(), T_W_C, T_P_M, target, taught, ref, hole)


class OperatorMotion:
    """The base pose in the world, moved by the operator on the passive arm: ``pose(t) -> pin.SE3`` (T_W_B).

    ``waypoints``: ``(time s, translation (3,) m, angle rad)`` in increasing time; between two, each
    coordinate moves on a minimum-jerk polynomial (rest to rest); before the first and after the last the
    base holds.  The base pose is ``T(d) A(phi) T_W_B_ref``: the reference pose ``reference`` turned by
    ``phi`` about the arm axis (``axis`` through ``point``, world frame), then translated by ``d`` (world
    frame).  ``end_time``: the last waypoint's time."""

    def __init__(self, waypoints, *, reference=None, axis=ARM_AXIS, point=ARM_AXIS_POINT):
        wps = [(float(t), as_float_array(d, "waypoint translation", (3,)), float(a)) for t, d, a in waypoints]
        if not wps or any(b[0] <= a[0] for a, b in zip(wps, wps[1:])):
            raise InvalidInput("waypoints must be a non-empty list of (time, translation, angle), times increasing")
        self.waypoints = wps
        self.reference = pin.SE3.Identity() if reference is None else as_pose(reference, "reference")
        a = as_float_array(axis, "axis", (3,))
        self.axis = a / np.linalg.norm(a)
        self.point = as_float_array(point, "point", (3,))
        self.end_time = wps[-1][0]
        self.start_time = wps[0][0]

    def state(self, t: float):
        """(translation (3,), angle) at time ``t``."""
        wps = self.waypoints
        if t <= wps[0][0]:
            return wps[0][1], wps[0][2]
        for (t0, d0, a0), (t1, d1, a1) in zip(wps, wps[1:]):
            if t < t1:
                s = minimum_jerk((t - t0) / (t1 - t0))[0]
                return d0 + s * (d1 - d0), a0 + s * (a1 - a0)
        return wps[-1][1], wps[-1][2]

    def pose(self, t: float) -> pin.SE3:
        d, phi = self.state(t)
        R = pin.exp3(phi * self.axis)
        A = pin.SE3(R, self.point - R @ self.point + d)
        return A * self.reference

    __call__ = pose


def moving_base_motion(start: float = 0.3) -> OperatorMotion:
    """The tracking experiment's base motion: three segments (1.0, 1.0, 0.8 s) of up to 3 cm and 4 deg, from
    the reference pose, starting at ``start`` s, then held (peak base speed ~4 cm/s)."""
    return OperatorMotion([(start, (0.0, 0.0, 0.0), 0.0),
                           (start + 1.0, (0.02, -0.015, 0.01), math.radians(4.0)),
                           (start + 2.0, (-0.01, 0.02, -0.01), math.radians(-3.0)),
                           (start + 2.8, (0.015, 0.005, 0.0), math.radians(2.0))])


def pushed_too_far_motion(start: float = 0.3, push: float = 0.07) -> OperatorMotion:
    """The base pushed ``push`` m along -X_W (towards the camera) in 1.2 s: the target of P then lies
    ``push`` + 1 cm along +X_B from home (8 cm for the default), outside the 10 cm sphere."""
    return OperatorMotion([(start, (0.0, 0.0, 0.0), 0.0), (start + 1.2, (-push, 0.0, 0.0), 0.0)])


def base_gravity(motion: BaseMotion, world_gravity=WORLD_GRAVITY):
    """``t -> R_WB(t)^T (g_W - a_B(t))`` (3,), base frame: what an accelerometer on the base reads."""
    g = np.asarray(world_gravity, dtype=float)

    def gravity(t: float) -> np.ndarray:
        return motion.pose(t).rotation.T @ (g - motion.acceleration(t))
    return gravity


@dataclass
class TrackingRun:
    """A tracking run: arrays with one row a tick (SI; ``error`` and its norm in the camera frame, positions
    in the base frame).  ``t`` (N,); ``error`` (N, 3) true marker position minus its target; ``position``
    (N, 3) true P; ``command``, ``command_velocity``, ``command_acceleration``, ``command_jerk`` (N, 3) the
    generator's; ``target`` and ``raw_target`` (N, 3) the controller's (NaN before the first packet);
    ``true_target`` (N, 3) the truth for the base's current pose; ``tracking``, ``clamped`` (N,) bool;
    ``pose`` (N, 4, 4) the true platform pose (base frame);
    ``torques``, ``currents`` (N, 6); ``qp_saturated``, ``drive_saturated``, ``at_stop`` (N,) bool (any
    motor); ``tick_s`` (N,) the controller's computing time; ``base_stop`` (s) when the operator stopped;
    ``counters`` of the link; ``worker_stats``; ``fault``."""
    t: np.ndarray
    error: np.ndarray
    position: np.ndarray
    command: np.ndarray
    command_velocity: np.ndarray
    command_acceleration: np.ndarray
    command_jerk: np.ndarray
    target: np.ndarray
    raw_target: np.ndarray
    true_target: np.ndarray
    tracking: np.ndarray
    clamped: np.ndarray
    pose: np.ndarray
    torques: np.ndarray
    currents: np.ndarray
    qp_saturated: np.ndarray
    drive_saturated: np.ndarray
    at_stop: np.ndarray
    tick_s: np.ndarray
    base_stop: float
    counters: dict = field(default_factory=dict)
    worker_stats: dict = field(default_factory=dict)
    fault: Fault | None = None

    @property
    def error_norm(self) -> np.ndarray:
        """(N,) m."""
        return np.linalg.norm(self.error, axis=1)

    def settling_time(self, threshold: float = 0.002, start: float = 0.0) -> float:
        """Time (s, from ``start``) after which the marker error stays below ``threshold`` (m) to the end of
        the run; NaN if it never does."""
        e = self.error_norm
        sel = self.t >= start
        above = np.flatnonzero(sel & (e >= threshold))
        if len(above) and above[-1] == len(e) - 1:
            return math.nan
        k = above[-1] + 1 if len(above) else int(np.argmax(sel))
        return float(self.t[k] - start)

    def max_error(self, t0: float, t1: float = math.inf) -> float:
        """Largest marker error (m) over ``t0 <= t < t1``."""
        sel = (self.t >= t0) & (self.t < t1)
        return float(self.error_norm[sel].max())


def run_tracking(design: Design, motion: OperatorMotion | None, duration: float, *, scene: VisionScene | None = None,
                 max_speed: float = 0.05, max_acceleration: float = 0.25, max_jerk: float = 2.5, seed: int = 0,
                 mode: str = "inprocess", link: str = "udp", render: bool = True, hidden=(), outages=(),
                 start_pose=None, engage_at: float = 0.0, substeps: int = 1) -> TrackingRun:
    """Vision-guided tracking in the simulator (module docstring): the base follows ``motion`` (None: held at
    the reference pose), the robot starts at rest at ``start_pose`` (default home) and tracks from
    ``engage_at`` s.  ``mode``, ``link``, ``render``, ``hidden``, ``outages``: those of
    :class:`~urs6_pin.sim.vision_process.SimulatedVision`; ``seed``: the renderer's noise.  No block (the scene's
    block is not in the simulation).  Deterministic for a seed."""
    scene = scene or default_scene(design, block=False)
    ref = scene.reference_base
    pose_of = motion.pose if motion is not None else (lambda t: ref)
    base = BaseMotion(pose=pose_of)
    start = design.home if start_pose is None else as_pose(start_pose, "start_pose")
    sim = Simulator(design, dt=1e-3, substeps=substeps, world_gravity=scene.world_gravity, base_motion=base,
                    initial_pose=start)
    n = int(round(duration / sim.dt))
    poses = np.full((n, 4, 4), np.nan)
    rows = {k: np.full((n, 3), np.nan) for k in ("error", "position", "command", "command_velocity",
                                                  "command_acceleration", "command_jerk", "target", "raw_target",
                                                  "true_target")}
    flags = {k: np.zeros(n, bool) for k in ("tracking", "clamped", "qp_saturated", "drive_saturated", "at_stop")}
    t_arr, tick_s = np.zeros(n), np.zeros(n)
    torques, currents = np.zeros((n, 6)), np.zeros((n, 6))
    with SimulatedVision(scene.camera_config(seed=seed, render=render), mode=mode, link=link, hidden=hidden,
                         outages=outages) as vision:
        estimator = StateEstimator(design, gravity=base_gravity(base, scene.world_gravity))
        ctl = VisionGuidedController(design, vision.receiver, scene.marker_target, marker_pose=scene.marker_pose,
                                     max_speed=max_speed, max_acceleration=max_acceleration, max_jerk=max_jerk,
                                     estimator=estimator, engaged=engage_at <= 0.0)
        g = ctl.generator
        k_end = n
        for k in range(n):
            t = sim.time
            if not ctl.engaged and t >= engage_at:
                ctl.engage()
            vision.on_tick(k, t, lambda: scene.marker_in_camera(sim.base_pose, sim.platform_pose))
            ctl.step(sim)
            T_WB, T_BP = sim.base_pose, sim.platform_pose
            t_arr[k] = t
            rows["error"][k] = scene.marker_error(T_WB, T_BP)
            rows["position"][k], poses[k] = T_BP.translation, T_BP.homogeneous
            rows["command"][k], rows["command_velocity"][k] = g.position, g.velocity
            rows["command_acceleration"][k], rows["command_jerk"][k] = g.acceleration, g.jerk
            if ctl.target is not None:
                rows["target"][k], rows["raw_target"][k] = ctl.target, ctl.raw_target
            rows["true_target"][k] = scene.target_position(T_WB)
            flags["tracking"][k], flags["clamped"][k] = ctl.tracking, ctl.clamped
            flags["qp_saturated"][k] = bool(np.any(ctl.saturated))
            flags["drive_saturated"][k], flags["at_stop"][k] = bool(np.any(sim.saturated)), bool(np.any(sim.at_stop))
            torques[k], currents[k], tick_s[k] = ctl.torques, ctl.currents, ctl.tick_s
            if ctl.fault is not None:
                k_end = k + 1
                break
            sim.advance()
        counters = vision.receiver.counters.as_dict()
    cut = slice(0, k_end)
    return TrackingRun(t=t_arr[cut], **{k: v[cut] for k, v in rows.items()}, **{k: v[cut] for k, v in flags.items()},
                       pose=poses[cut], torques=torques[cut], currents=currents[cut], tick_s=tick_s[cut],
                       base_stop=motion.end_time if motion is not None else 0.0, counters=counters,
                       worker_stats=vision.worker_stats.summary() if vision.worker_stats else {}, fault=ctl.fault)


def block_contact(scene: VisionScene, **kw) -> CompliantContact:
    """The scene's hole block as a simulator contact, fixed in the world."""
    if scene.block is None:
        raise InvalidInput("this scene has no hole block (default_scene(..., block=True))")
    return CompliantContact(scene.block, block_in_world=True, **kw)
