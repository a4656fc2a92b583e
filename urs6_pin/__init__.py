"""urs6_pin: model of the 6-URS backdrivable parallel robot (Landure & Gosselin).

Conventions (units, frames, twist/wrench order) are in :mod:`urs6_pin.conventions`.
"""
from urs6_pin.conventions import GRAVITY_DOWN, QUATERNION_ORDER, STANDARD_GRAVITY, TWIST_ORDER, WRENCH_ORDER, leg_label
from urs6_pin.exceptions import (
                         DesignError,
                         InvalidInput,
                         NoConvergence,
                         SimulationDiverged,
                         SingularConfiguration,
                         UnreachablePose,
                         Urs6Error,
)
from urs6_pin.model import legs
from urs6_pin.model.design import Design, default_design_path, load_design
from urs6_pin.model.kinematics import (
                         DKPSolver,
                         as_pose,
                         assembly_modes,
                         forward_kinematics,
                         inverse_kinematics,
                         inverse_kinematics_all,
                         inverse_kinematics_batch,
                         jacobian_derivatives,
                         jacobians,
                         jacobians_diag,
                         joint_accelerations,
                         joint_velocities,
                         platform_points,
                         proximal_points,
                         reachability,
                         singularity_measures,
)
from urs6_pin.rotations import (
                         quaternion_to_rotation,
                         rotation_exp,
                         rotation_log,
                         rotation_to_quaternion,
                         rotation_to_tilt_torsion,
                         tilt_torsion_to_rotation,
)

__version__ = "0.1.0"

__all__ = [
    "TWIST_ORDER", "WRENCH_ORDER", "QUATERNION_ORDER", "STANDARD_GRAVITY", "GRAVITY_DOWN", "leg_label",
    "Urs6Error", "InvalidInput", "DesignError", "UnreachablePose", "NoConvergence", "SingularConfiguration",
    "SimulationDiverged", "Design", "load_design", "default_design_path", "as_pose", "platform_points",
    "proximal_points", "inverse_kinematics", "inverse_kinematics_all", "inverse_kinematics_batch", "reachability",
    "forward_kinematics", "assembly_modes", "DKPSolver", "jacobians", "jacobians_diag", "jacobian_derivatives",
    "joint_velocities", "joint_accelerations", "singularity_measures", "legs", "rotation_to_quaternion",
    "quaternion_to_rotation", "rotation_log", "rotation_exp", "tilt_torsion_to_rotation", "rotation_to_tilt_torsion",
]

# the flat module paths of 0.1, for one release (urs6_pin.legacy_paths)
from urs6_pin import legacy_paths as _legacy_paths  # noqa: E402

_legacy_paths.install(__name__, _legacy_paths.URS6_PIN_ALIASES)
__getattr__ = _legacy_paths.module_getattr(__name__, _legacy_paths.URS6_PIN_ALIASES)
