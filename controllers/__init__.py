"""urs6 controllers: QP-based position, RCC (impedance) and vision-guided control.

Controllers talk to the robot only through the ``Robot`` interface of
``urs6_pin.robot`` (encoder counts in, motor currents out); the simulator
``urs6_pin.sim.Simulator`` is one implementation of it.
"""
from . import trajectory
from .qp import TorqueQP, TorqueQPResult

__all__ = ["trajectory", "TorqueQP", "TorqueQPResult"]
