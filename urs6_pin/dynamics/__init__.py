"""Motor-space dynamics: the Pinocchio tree with its six ball-joint closures, the reference
inverse dynamics and M, C, g, the fast feedforward of the 1 kHz loop, and the one friction law.
"""
from .closed_loop import (
    STANDARD_GRAVITY,
    ClosedLoopModel,
    LegJointFrames,
    OwnGravity,
    gravity_motion,
    shared_closed_loop,
)
from .feedforward import Feedforward
from .friction import COULOMB_SMOOTHING, motor_friction, motor_friction_compiled, motor_friction_scalar
from .reference import InverseDynamicsResult, MotorDynamics, TreeState

__all__ = ['ClosedLoopModel', 'LegJointFrames', 'OwnGravity', 'STANDARD_GRAVITY', 'gravity_motion', 'shared_closed_loop', 'Feedforward', 'COULOMB_SMOOTHING', 'motor_friction', 'motor_friction_scalar', 'motor_friction_compiled', 'MotorDynamics', 'InverseDynamicsResult', 'TreeState']
