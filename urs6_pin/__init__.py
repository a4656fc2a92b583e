"""urs6_pin: model of the 6-URS backdrivable parallel robot (Landure & Gosselin).

Conventions (units, frames, twist/wrench order) are in :mod:`urs6_pin.conventions`.
"""
from .conventions import TWIST_ORDER, WRENCH_ORDER, QUATERNION_ORDER
from .exceptions import (Urs6Error, InvalidInput, DesignError, UnreachablePose, NoConvergence,
                         SingularConfiguration)
from .design import Design, load_design, default_design_path
from .kinematics import (as_pose, platform_points, proximal_points, inverse_kinematics,
                         inverse_kinematics_all, inverse_kinematics_batch, reachability,
                         forward_kinematics, assembly_modes, DKPSolver, jacobians,
                         jacobian_derivatives, joint_velocities, joint_accelerations,
                         singularity_measures)
from .rotations import (rotation_to_quaternion, quaternion_to_rotation, rotation_log, rotation_exp,
                        tilt_torsion_to_rotation, rotation_to_tilt_torsion)

__version__ = "0.1.0"
