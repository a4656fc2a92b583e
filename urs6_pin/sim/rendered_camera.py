"""The fixed camera of a simulated robot as a ``measure()`` callable: it renders what the camera sees of the
marker on the plant's *true* platform and finds the marker in that image, as the camera and
:class:`~urs6_pin.vision.marker.MarkerDetector` do on the real robot.

    from urs6_pin.sim import RenderedCamera
    measure = RenderedCamera.of_robot(sim, Camera.default_webcam(), T_W_C)
    T_C_M = measure()              # pin.SE3 of the marker in the camera frame (m), or None when not found

Frames (m, ``pin.SE3``): the camera C is fixed in the world W at ``camera_pose`` (T_W_C); the robot's base B
is at ``robot.base_pose`` (T_W_B; the identity for a robot whose base does not move, a :class:`~urs6_pin.sim.
Simulator` without a base motion, so that ``camera_pose`` is then T_B_C); its platform P at
``robot.platform_pose`` (T_B_P, the simulator's truth, not the encoders' DKP); the marker M on the platform at
``marker_pose`` (T_P_M: the plant's, with its build errors, ``robot.design.marker.pose`` by default).  The
true marker pose each image is rendered at is ``T_C_M = T_W_C^-1 T_W_B T_B_P T_P_M`` (:meth:`truth`).

Decisions
    Where it lives: it needs the plant (a simulator's truth) and the vision package's renderer and detector,
    and nothing of the controllers, so it sits in :mod:`urs6_pin.sim`, beside the vision process of the
    vision-guided scene (which renders and detects the same way, in lockstep with the control ticks); the
    scene (:meth:`controllers.scenarios.vision_scene.VisionScene.rendered_camera`) hands one out with its own
    camera and placement, and :mod:`urs6_pin.calibration` (a layer above) takes it as any ``measure``.
    Image and detector: :class:`~urs6_pin.vision.render.VirtualCamera` of the marker's printed plate
    (:func:`~urs6_pin.vision.render.marker_target`: the design's id, dictionary, marker length and plate size),
    blur 0.8 px and noise 3 grey levels (the vision process's defaults), a seeded noise generator (the same
    seed, the same images); :class:`~urs6_pin.vision.marker.MarkerDetector` with its defaults (edge-refined
    corners, reprojection check), knowing the same intrinsics (a camera calibrated exactly).  The detector
    tracks between calls as on the robot (its window, its flip choice); a marker facing away from the camera
    or behind it gives None, as one wholly or partly out of the image usually does.  One call: ~15 ms to
    render plus 1-5 ms to detect.
"""
from __future__ import annotations

import cv2
import pinocchio as pin

from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import as_pose, finite_number
from urs6_pin.vision.camera import Camera
from urs6_pin.vision.marker import MarkerDetector
from urs6_pin.vision.render import VirtualCamera, marker_target

__all__ = ["RenderedCamera"]


class RenderedCamera:
    """``measure()`` of the module docstring.  ``robot``: anything with ``platform_pose`` (T_B_P, the truth:
    a :class:`~urs6_pin.sim.Simulator`, or a :class:`~urs6_pin.calibration.HomedRobot` of one) and optionally
    ``base_pose`` (T_W_B); ``camera`` a :class:`~urs6_pin.vision.Camera` (intrinsics and image size);
    ``camera_pose`` T_W_C; ``marker_pose`` T_P_M; the marker's ``marker_id``, ``marker_length`` and
    ``plate_size`` (m) and ``dictionary`` (a ``cv2.aruco.DICT_*`` constant or its name); ``blur`` (px) and
    ``noise`` (grey levels) of the renderer; ``seed`` of its noise and background.

    Counters: ``frames`` (calls), ``found`` (calls that returned a pose); ``last_image`` the last grey image
    (None before the first call or when the marker faced away)."""

    def __init__(self, robot, camera: Camera, camera_pose, marker_pose, *, marker_id: int = 0,
                 marker_length: float = 0.04, plate_size: float = 0.072, dictionary=cv2.aruco.DICT_4X4_50,
                 blur: float = 0.8, noise: float = 3.0, seed: int = 0):
        if not hasattr(robot, "platform_pose"):
            raise InvalidInput("robot must have the true platform pose (platform_pose, a simulator's): a rendered "
                               "camera shows the plant's truth")
        if not isinstance(camera, Camera):
            raise InvalidInput(f"camera must be a urs6_pin.vision.Camera, got {type(camera).__name__}")
        if isinstance(dictionary, str):
            if not dictionary.startswith("DICT_") or not hasattr(cv2.aruco, dictionary):
                raise InvalidInput(f"dictionary {dictionary!r} is not one of OpenCV's predefined ArUco dictionaries")
            dictionary = getattr(cv2.aruco, dictionary)
        self.robot = robot
        self.camera = camera
        self._camera_pose = as_pose(camera_pose, "camera_pose")
        self._marker_pose = as_pose(marker_pose, "marker_pose")
        self.blur = finite_number(blur, "blur", nonnegative=True)
        self.noise = finite_number(noise, "noise", nonnegative=True)
        target = marker_target(int(marker_id), float(marker_length), float(plate_size), dictionary)
        self.vcam = VirtualCamera(camera, target, seed=int(seed))
        self.detector = MarkerDetector(camera, int(marker_id), float(marker_length), dictionary)
        self.frames = 0
        self.found = 0
        self.last_image = None

    @classmethod
    def of_robot(cls, robot, camera: Camera, camera_pose, *, marker_pose=None, **kw) -> RenderedCamera:
        """The camera at ``camera_pose`` (T_W_C) watching the marker of ``robot.design`` (the plant's design: its
        ``marker`` section gives the placement T_P_M, unless ``marker_pose`` is given, and the id, dictionary and
        sizes); other keywords as the constructor's."""
        design = getattr(robot, "design", None)
        mk = getattr(design, "marker", None)
        if mk is None:
            raise InvalidInput("robot has no design with a marker (robot.design.marker): give the marker's "
                               "placement and sizes to RenderedCamera(...) directly")
        return cls(robot, camera, camera_pose, mk.pose if marker_pose is None else marker_pose,
                   marker_id=mk.marker_id, marker_length=mk.marker_length, plate_size=mk.plate_size,
                   dictionary=mk.dictionary, **kw)

    @property
    def camera_pose(self) -> pin.SE3:
        """T_W_C (a copy)."""
        return pin.SE3(self._camera_pose)

    @property
    def marker_pose(self) -> pin.SE3:
        """T_P_M (a copy)."""
        return pin.SE3(self._marker_pose)

    def truth(self) -> pin.SE3:
        """The true marker pose in the camera frame now, T_C_M (m): what the image is rendered at."""
        base = getattr(self.robot, "base_pose", None)
        T_W_P = self.robot.platform_pose if base is None else base * self.robot.platform_pose
        return self._camera_pose.actInv(T_W_P * self._marker_pose)

    def __call__(self) -> pin.SE3 | None:
        """Render the marker where the plant has it now and detect it: its pose in the camera frame (pin.SE3,
        m), or None when the detector does not find it (or the marker faces away from the camera)."""
        self.frames += 1
        try:
            img = self.vcam.render(self.truth(), blur=self.blur, noise=self.noise)
        except InvalidInput:              # facing away or behind the camera: nothing to see
            self.last_image = None
            self.detector.reset()
            return None
        self.last_image = img
        pose = self.detector.estimate(img)
        self.found += pose is not None
        return pose
