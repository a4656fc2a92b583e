"""urs6 controllers: QP-based position, RCC (impedance) and vision-guided control.

Controllers talk to the robot only through the ``Robot`` interface of
``urs6_pin.robot`` (encoder counts in, motor currents out); the simulator
``urs6_pin.sim.Simulator`` is one implementation of it.  One tick, top to
bottom: :mod:`controllers.state` (encoders -> angles, rates, DKP pose, K, J),
the law (:mod:`~controllers.position`, :mod:`~controllers.rcc`,
:mod:`~controllers.vision_guided`), the limit
layer (:mod:`controllers.qp`), the currents; :mod:`controllers.base` makes a
failing tick safe, :mod:`controllers.observer` estimates the external wrench,
:mod:`controllers.runner` runs and logs.  The scenes and runs built on the controllers (peg-in-hole, the
vision scene, the whole ``urs6 demo``) are in :mod:`controllers.scenarios`,
the layer above; the simulated camera process is the plant's
(:mod:`urs6_pin.sim.vision_process`).
"""
from controllers import trajectory
from controllers.base import Controller, Demand, Fault
from controllers.observer import MomentumObserver
from controllers.position import JointGains, PositionController
from controllers.qp import TorqueQP, TorqueQPResult, TorqueQPStatus
from controllers.rcc import Compliance, RCCController
from controllers.runner import RunLog, run, run_paced
from controllers.state import StateEstimator, TickState
from controllers.vision_guided import OnlineTrajectory, VisionGuidedController
from urs6_pin import legacy_paths as _legacy_paths

__all__ = ["trajectory", "TorqueQP", "TorqueQPResult", "TorqueQPStatus", "Controller", "Demand", "Fault", "StateEstimator", "TickState",
           "JointGains", "PositionController", "Compliance", "RCCController", "MomentumObserver", "RunLog", "run",
           "run_paced", "VisionGuidedController", "OnlineTrajectory"]

# the module paths of 0.1 (controllers.peg_in_hole, .demo, ...), for one release (urs6_pin.legacy_paths)
_legacy_paths.install(__name__, _legacy_paths.CONTROLLERS_ALIASES)
__getattr__ = _legacy_paths.module_getattr(__name__, _legacy_paths.CONTROLLERS_ALIASES)
