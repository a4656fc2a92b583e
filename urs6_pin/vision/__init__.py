"""Vision: the camera model, rendering of planar targets, ArUco marker detection and pose,
ChArUco calibration, capture, and the signed UDP link that carries the marker's pose
(:mod:`urs6_pin.vision.pose_link`).
"""
from .camera import (
    BLACK_LEVEL,
    REFINEMENTS,
    WHITE_LEVEL,
    Camera,
    CameraStream,
    DetectorStats,
    MarkerDetector,
    MarkerObservation,
    PlanarTarget,
    VirtualCamera,
    calibrate_charuco,
    charuco_target,
    facing_angle,
    facing_random_walk,
    marker_bits,
    marker_in_camera,
    marker_target,
    sample_facing_poses,
    textured_background,
)

__all__ = ["BLACK_LEVEL", "REFINEMENTS", "WHITE_LEVEL", "Camera", "CameraStream", "DetectorStats", "MarkerDetector", "MarkerObservation", "PlanarTarget",
           "VirtualCamera", "calibrate_charuco", "charuco_target", "facing_angle", "facing_random_walk", "marker_bits",
           "marker_in_camera", "marker_target", "sample_facing_poses", "textured_background"]
