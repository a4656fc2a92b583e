"""Offline analysis: workspace and singularities, force capability, parametric geometries and
design synthesis, the paper's figures, and fits of logged responses.
"""
from .figures import (
    all_figures,
    det_sign_slice,
    force_map,
    force_ratio_slice,
    load_torques,
    orientation_failures,
    orientation_map,
    workspace_3d,
)
from .force import ForceCapability, force_capability, force_capability_batch, force_ratio, force_ratio_batch
from .geometry import LegGeometry, SymmetricGeometry, build_design, leg_points, symmetric_legs
from .response import DAMPED_FREQUENCY_GUESSES, fit_damped_oscillation
from .synthesis import (
    DaskEvaluator,
    Problem,
    ProcessEvaluator,
    SchedulerUnreachable,
    SerialEvaluator,
    SynthesisResult,
    Targets,
    Verification,
    synthesise,
    verify_design,
    write_outputs,
)
from .workspace import (
    SHELL_CRITERIA,
    VERIFIED_WORKSPACE,
    LegStateBatch,
    OrientationRange,
    OrientationSphere,
    PoseMeasures,
    ShellCheck,
    ShellFailure,
    TargetWorkspace,
    WorkspaceClassification,
    ball_grid,
    check_orientation_shell,
    classify,
    fibonacci_sphere,
    guaranteed_force_moment,
    interference_free,
    largest_orientation_sphere,
    leg_state_batch,
    orientation_ranges,
    orientation_set_holds,
    orientation_sphere_by_shells,
    plane_slice,
    pose_measures,
    shell_points,
    shutdown_pools,
    tilt_torsion_angles,
    tilt_torsion_set,
    useful_region,
)

__all__ = ['workspace_3d', 'det_sign_slice', 'load_torques', 'force_ratio_slice', 'orientation_map', 'orientation_failures', 'force_map', 'all_figures', 'ForceCapability', 'force_capability', 'force_capability_batch', 'force_ratio', 'force_ratio_batch', 'LegGeometry', 'SymmetricGeometry', 'symmetric_legs', 'leg_points', 'build_design', 'fit_damped_oscillation', 'DAMPED_FREQUENCY_GUESSES', 'Targets', 'Problem', 'synthesise', 'SynthesisResult', 'verify_design', 'Verification', 'SerialEvaluator', 'ProcessEvaluator', 'DaskEvaluator', 'SchedulerUnreachable', 'write_outputs', 'TargetWorkspace', 'VERIFIED_WORKSPACE', 'LegStateBatch', 'leg_state_batch', 'guaranteed_force_moment', 'WorkspaceClassification', 'PoseMeasures', 'classify', 'pose_measures', 'ball_grid', 'plane_slice', 'useful_region', 'interference_free', 'shutdown_pools', 'tilt_torsion_set', 'OrientationRange', 'orientation_ranges', 'orientation_set_holds', 'largest_orientation_sphere', 'fibonacci_sphere', 'shell_points', 'tilt_torsion_angles', 'SHELL_CRITERIA', 'ShellFailure', 'OrientationSphere', 'orientation_sphere_by_shells', 'ShellCheck', 'check_orientation_shell']
