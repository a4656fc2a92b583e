"""Robot descriptions generated from the design: the parts as simple shapes, the URDF (six legs
as a tree, the six ball joints as loop closures) and the MuJoCo twin (MJCF).

Modules, lowest first (each imports only those before it): ``formatting`` (the
one number rule of the files), ``leg_frames`` (the legs' names and joint
frames), ``parts``, ``urdf``, ``mjcf``.
"""
from .formatting import (
    SIGNIFICANT_DIGITS,
    ZERO_BELOW,
    format_group,
    format_number,
    format_numbers,
)
from .leg_frames import LegJointGeometry, leg_joint_geometry, leg_names
from .mjcf import (
    DEFAULT_EQ_SOLIMP,
    DEFAULT_EQ_SOLREF,
    DEFAULT_TIMESTEP,
    MJCF_NAME,
    StateMap,
    equality_names,
    mjcf_string,
    write_mjcf,
)
from .parts import (
    BRACKET_THICKNESS,
    BRACKET_WIDTH,
    MATERIALS,
    Part,
    frame_with_z,
    lowest_motor_point,
    platform_top,
    robot_parts,
    segment_placement,
)
from .urdf import (
    CLOSURES_NAME,
    URDF_NAME,
    closures_dict,
    closures_string,
    elbow_joint_limits,
    slender_inertia,
    urdf_geometry_model,
    urdf_string,
    visual_elements,
    write_robot_description,
)

__all__ = ['format_number', 'format_numbers', 'format_group', 'SIGNIFICANT_DIGITS', 'ZERO_BELOW', 'mjcf_string', 'write_mjcf', 'StateMap', 'MJCF_NAME', 'DEFAULT_TIMESTEP', 'DEFAULT_EQ_SOLREF', 'DEFAULT_EQ_SOLIMP', 'equality_names', 'Part', 'robot_parts', 'urdf_geometry_model', 'MATERIALS', 'BRACKET_WIDTH', 'BRACKET_THICKNESS', 'lowest_motor_point', 'platform_top', 'frame_with_z', 'segment_placement', 'urdf_string', 'closures_dict', 'write_robot_description', 'closures_string', 'leg_names', 'leg_joint_geometry', 'LegJointGeometry', 'elbow_joint_limits', 'slender_inertia', 'visual_elements', 'URDF_NAME', 'CLOSURES_NAME']
