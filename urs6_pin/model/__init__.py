"""The robot's model: the validated design and its file, the legs' equations, the analytic
IKP and DKP, the Jacobians K and J, and the statics of eqs. 30-32 (paper sections 2-3).
"""
from .design import (
    ARUCO_DICTIONARIES,
    CollisionShapes,
    Design,
    DriveData,
    Limits,
    LinkInertia,
    MarkerPlate,
    MotorData,
    default_design_path,
    load_design,
)
from .design_writer import design_yaml, write_design
from .kinematics import (
    SINGULAR_TOL,
    THETA_CLOSURE_TOL,
    DKPSolver,
    FastDKP,
    Reachability,
    SingularityMeasures,
    as_pose,
    assembly_modes,
    branch_bits,
    dimensionless_jacobian,
    dkp_residual,
    forward_kinematics,
    inverse_kinematics,
    inverse_kinematics_all,
    inverse_kinematics_batch,
    jacobian_derivatives,
    jacobians,
    jacobians_batch,
    jacobians_diag,
    joint_accelerations,
    joint_velocities,
    platform_points,
    proximal_points,
    reachability,
    singularity_measures,
    singularity_measures_batch,
)
from .legs import (
    LegConstants,
    check_serial_singularity,
    elbow_points,
    ikp_coefficients,
    ikp_root,
    ikp_root_terms,
    leg_branch_angles,
    leg_constants,
    leg_jacobian_rows,
    stretch_margin,
    unreachable_error,
)
from .statics import AXIS_DIRECTIONS, joint_torques, load_torques_along_vertical, platform_wrench

__all__ = ['Design', 'LinkInertia', 'MotorData', 'DriveData', 'Limits', 'CollisionShapes', 'MarkerPlate', 'load_design', 'default_design_path', 'ARUCO_DICTIONARIES', 'design_yaml', 'write_design', 'as_pose', 'platform_points', 'proximal_points', 'inverse_kinematics', 'inverse_kinematics_all', 'inverse_kinematics_batch', 'reachability', 'forward_kinematics', 'assembly_modes', 'DKPSolver', 'FastDKP', 'dkp_residual', 'jacobians', 'jacobians_diag', 'jacobian_derivatives', 'joint_velocities', 'joint_accelerations', 'singularity_measures', 'SingularityMeasures', 'Reachability', 'branch_bits', 'jacobians_batch', 'singularity_measures_batch', 'dimensionless_jacobian', 'SINGULAR_TOL', 'THETA_CLOSURE_TOL', 'LegConstants', 'leg_constants', 'ikp_coefficients', 'ikp_root_terms', 'ikp_root', 'leg_branch_angles', 'elbow_points', 'leg_jacobian_rows', 'check_serial_singularity', 'unreachable_error', 'stretch_margin', 'joint_torques', 'platform_wrench', 'load_torques_along_vertical', 'AXIS_DIRECTIONS']
