"""Collisions between the robot's parts: the self-collision checker (coal) and the vectorised
capsule clearances that screen it.
"""
from .clearance import CLEARANCE_KEYS, clearances, segment_distance, smallest_clearance
from .self_collision import (
    PLATFORM_JOINT,
    CollisionReport,
    SelfCollisionChecker,
    collision_pairs,
    excluded_pair_reason,
    lowest_motor_point,
    robot_geometry_model,
    static_interferences,
)

__all__ = ['segment_distance', 'clearances', 'smallest_clearance', 'CLEARANCE_KEYS', 'robot_geometry_model', 'collision_pairs', 'excluded_pair_reason', 'static_interferences', 'SelfCollisionChecker', 'CollisionReport', 'lowest_motor_point', 'PLATFORM_JOINT']
