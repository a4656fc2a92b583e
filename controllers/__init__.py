"""urs6 controllers: QP-based position, RCC (impedance) and vision-guided control.

Controllers talk to the robot only through the ``Robot`` interface of
``urs6_pin.robot`` (encoder counts in, motor currents out); the simulator
``urs6_pin.sim.Simulator`` is one implementation of it.  One tick, top to
bottom: :mod:`controllers.state` (encoders -> angles, rates, DKP pose, K, J),
the law (:mod:`~controllers.position`, :mod:`~controllers.rcc`,
:mod:`~controllers.vision_guided`), the limit
layer (:mod:`controllers.qp`), the currents; :mod:`controllers.base` makes a
failing tick safe, :mod:`controllers.observer` estimates the external wrench,
:mod:`controllers.runner` runs and logs.  The vision-guided scene
(:mod:`~controllers.vision_scene`, :mod:`~controllers.vision_link`: the
camera in its own process) and the whole scenario of ``urs6 demo``
(:mod:`~controllers.demo`) are imported on demand, as is the peg-in-hole scene
(:mod:`~controllers.peg_in_hole`): ``controllers.peg_in_hole.run_trial`` works after
``import controllers``.
"""
import importlib as _importlib

from . import trajectory
from .base import Controller, Demand
from .observer import MomentumObserver
from .position import JointGains, PositionController
from .qp import TorqueQP, TorqueQPResult
from .rcc import Compliance, RCCController
from .runner import RunLog, run, run_paced
from .state import StateEstimator, TickState
from .vision_guided import OnlineTrajectory, VisionGuidedController

__all__ = ["trajectory", "TorqueQP", "TorqueQPResult", "Controller", "Demand", "StateEstimator", "TickState",
           "JointGains", "PositionController", "Compliance", "RCCController", "MomentumObserver", "RunLog", "run",
           "run_paced", "VisionGuidedController", "OnlineTrajectory"]

_ON_DEMAND = ("peg_in_hole", "vision_scene", "vision_link", "demo")


def __getattr__(name):
    """The on-demand submodules (``_ON_DEMAND``), imported at first use."""
    if name in _ON_DEMAND:
        return _importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
