"""urs6 controllers: QP-based position, RCC (impedance) and vision-guided control.

Controllers talk to the robot only through the ``Robot`` interface of
``urs6_pin.robot`` (encoder counts in, motor currents out); they arrive with the
dynamics and control issues.
"""
from .qp import TorqueQP, TorqueQPResult

__all__ = ["TorqueQP", "TorqueQPResult"]
