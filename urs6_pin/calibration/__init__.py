"""The robot as built (issue 18): homing on the end stops, and kinematic calibration with the fixed camera
and the platform's marker.

``build_errors``: a design with a workshop's build errors in the fixed gauge (the plant of a simulated robot
as built); ``encoders``: ``HomedRobot``, a robot whose encoders read the design's theta, and the rates from
the counts; ``motion``: slow, current-limited, guarded joint motions (``move_joints``); ``homing``: the
encoder zeros from the lower end stops (``home``).

Kinematic calibration: ``parameters`` (the identified parameter vector <-> a Design, the gauge),
``prediction`` (the predicted marker poses and their Jacobians), ``noise`` (the camera's and the encoders'
noise), ``poses`` (the calibration poses chosen for identifiability), ``identification`` (the robust least
squares, the SVD analysis, the refusals), ``report`` (the report), ``calibrate`` (the procedure on a robot:
``calibrate(homed, design, measure)``); ``lie``: batched SO(3) maps.
"""
from .build_errors import (
    align_gauge,
    axial_offsets,
    design_with_build_errors,
    gauge_transforms,
    home_of_geometry,
    rigid_fit,
)
from .calibrate import (
    CALIBRATION_TILT,
    DITHER_COUNTS,
    EDGE_VARIANCE,
    READING_VARIANCE,
    CalibrationResult,
    Capture,
    Observation,
    calibrate,
)
from .encoders import HomedRobot, RateEstimator, homed_angles, zero_counts
from .homing import HomingPlan, HomingResult, home, homing_plan, run_homing
from .identification import DEFAULT_THRESHOLD, Direction, Identification, identify, mean_pose
from .motion import MotionGains, MotionResult, minimum_jerk_path, move_joints
from .noise import NoiseModel, estimate_camera_noise
from .parameters import BLOCKS, DEFAULT_SCALES, N_PARAMETERS, Geometry, ParameterLayout
from .poses import CalibrationPoses, Candidates, candidate_poses, select_poses
from .prediction import Prediction, pose_errors, predict
from .report import AccuracyStats, CalibrationReport, ParameterChange, ResidualStats, platform_errors

__all__ = [
    # build_errors
    "design_with_build_errors", "align_gauge", "gauge_transforms", "rigid_fit", "home_of_geometry", "axial_offsets",
    # encoders
    "HomedRobot", "RateEstimator", "homed_angles", "zero_counts",
    # motion
    "move_joints", "MotionGains", "MotionResult", "minimum_jerk_path",
    # homing
    "home", "run_homing", "homing_plan", "HomingPlan", "HomingResult",
    # kinematic calibration
    "calibrate", "CalibrationResult", "Capture", "Observation", "DITHER_COUNTS", "CALIBRATION_TILT", "EDGE_VARIANCE",
    "READING_VARIANCE",
    "CalibrationReport", "ParameterChange", "ResidualStats", "AccuracyStats", "platform_errors",
    "identify", "Identification", "Direction", "DEFAULT_THRESHOLD", "mean_pose", "select_poses",
    "candidate_poses", "CalibrationPoses", "Candidates", "NoiseModel", "estimate_camera_noise",
    "ParameterLayout", "Geometry",
    "N_PARAMETERS", "BLOCKS", "DEFAULT_SCALES", "predict", "pose_errors", "Prediction",
]
