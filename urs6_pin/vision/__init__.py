"""Vision (paper sec. 7.3: a fixed camera watches one ArUco marker on the platform), one idea a module:

* :mod:`~urs6_pin.vision.camera`: the camera model and its distortion (:class:`Camera`, :func:`facing_angle`);
* :mod:`~urs6_pin.vision.render`: what the camera would see (:class:`VirtualCamera`, :class:`PlanarTarget`,
  :func:`marker_target`, :func:`charuco_target`, :func:`textured_background`, :data:`BLACK_LEVEL`,
  :data:`WHITE_LEVEL`);
* :mod:`~urs6_pin.vision.marker`: marker detection and pose (:class:`MarkerDetector`, :class:`DetectorStats`,
  :class:`MarkerObservation`, :data:`REFINEMENTS`, :func:`marker_bits`);
* :mod:`~urs6_pin.vision.calibration`: ChArUco calibration (:func:`calibrate_charuco`);
* :mod:`~urs6_pin.vision.capture`: frames from a real camera (:class:`CameraStream`);
* :mod:`~urs6_pin.vision.frames`: the frame algebra of eqs. 47-50 (:func:`marker_on_platform`,
  :func:`camera_in_base`, :func:`marker_in_camera`, :func:`target_platform_pose`,
  :func:`target_platform_position`);
* :mod:`~urs6_pin.vision.pose_link`: the signed UDP link that carries the marker's pose.

::

    from urs6_pin.vision import Camera, MarkerDetector, VirtualCamera
    cam = Camera.default_webcam()
    img = VirtualCamera(cam).render(T_cam_marker, blur=0.8, noise=3.0)    # what the camera would see
    T = MarkerDetector(cam).estimate(img)           # pin.SE3 of the marker in the camera frame, or None
"""
from .calibration import calibrate_charuco
from .camera import Camera, facing_angle
from .capture import CameraStream
from .frames import (
    camera_in_base,
    marker_in_camera,
    marker_on_platform,
    target_platform_pose,
    target_platform_position,
)
from .marker import REFINEMENTS, DetectorStats, MarkerDetector, MarkerObservation, marker_bits
from .render import (
    BLACK_LEVEL,
    WHITE_LEVEL,
    PlanarTarget,
    VirtualCamera,
    charuco_target,
    marker_target,
    textured_background,
)

__all__ = ["BLACK_LEVEL", "REFINEMENTS", "WHITE_LEVEL", "Camera", "CameraStream", "DetectorStats",
           "MarkerDetector", "MarkerObservation", "PlanarTarget", "VirtualCamera", "calibrate_charuco",
           "camera_in_base", "charuco_target", "facing_angle", "marker_bits", "marker_in_camera",
           "marker_on_platform", "marker_target", "target_platform_pose", "target_platform_position",
           "textured_background"]
