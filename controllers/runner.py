"""Running a controller on a robot, and what the run leaves behind.

:func:`run` alternates ``controller.step(robot)`` and ``robot.advance()`` for
a duration (simulated time: as fast as the machine goes) and returns a
:class:`RunLog` of arrays, one row a tick.  It stops early, cleanly, when the
controller reports a fault (the safe action is then in force: see
controllers.base).  :func:`run_paced` paces the same loop at the control
period on absolute deadlines (``t_k = t_0 + k dt``: no drift) and counts the
deadlines it missed.  Both write the rows with a :class:`RunRecorder`, which a
scenario with its own loop (:mod:`controllers.scenarios.demo`) uses too.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field, fields

import numpy as np

from controllers.base import Fault
from urs6_pin.inputs import finite_number

__all__ = ["RunLog", "RunRecorder", "run", "run_paced"]


@dataclass
class RunLog:
    """Arrays of a run, row k the tick at ``t[k]`` (SI, base frame):
    ``t`` (N,) s; ``pose`` (N, 4, 4) the controller's pose (DKP from the
    encoders); ``true_pose`` (N, 4, 4) the simulator's, or None on hardware;
    ``desired_pose`` (N, 4, 4) (NaN where the controller has none);
    ``theta`` (N, 6) rad (encoders); ``theta_dot`` (N, 6) rad/s (estimated);
    ``torques`` (N, 6) Nm and ``currents`` (N, 6) A commanded; ``saturated``
    (N, 6) bool (a limit held that motor); ``fallback`` (N,) bool;
    ``wrench_estimate`` (N, 6) the observer's external wrench (NaN without
    one); ``true_wrench`` (N, 6) the simulator's external plus contact wrench
    on the platform (None on hardware); ``at_stop`` (N, 6) bool (simulator);
    ``tick_s`` (N,) s, the controller's computing time (the simulator step
    excluded); ``extra`` a dict of the controller's own arrays; ``fault``
    the fault that ended the run, or None."""
    t: np.ndarray
    pose: np.ndarray
    true_pose: np.ndarray | None
    desired_pose: np.ndarray
    theta: np.ndarray
    theta_dot: np.ndarray
    torques: np.ndarray
    currents: np.ndarray
    saturated: np.ndarray
    fallback: np.ndarray
    wrench_estimate: np.ndarray
    true_wrench: np.ndarray | None
    at_stop: np.ndarray | None
    tick_s: np.ndarray
    extra: dict = field(default_factory=dict)
    fault: Fault | None = None

    def __len__(self) -> int:
        return len(self.t)

    def rows(self, sel) -> RunLog:
        """The log of the rows ``sel`` picks (a boolean mask (N,) or row indices), the extra arrays too."""
        picked = {f.name: (None if getattr(self, f.name) is None else getattr(self, f.name)[sel])
                  for f in fields(self) if f.name not in ("extra", "fault")}
        return RunLog(**picked, extra={k: v[sel] for k, v in self.extra.items()}, fault=self.fault)

    def position_error(self) -> np.ndarray:
        """|p_true - p_desired| (N,), m (simulator runs)."""
        ref = self.true_pose if self.true_pose is not None else self.pose
        return np.linalg.norm(ref[:, :3, 3] - self.desired_pose[:, :3, 3], axis=1)


class RunRecorder:
    """The rows of a :class:`RunLog`, preallocated, one a tick: what :func:`run`, :func:`run_paced` and the
    scenarios (:mod:`controllers.scenarios.demo`) record.

    ``n``: the most rows the run can have; ``robot``: a simulator (its true pose, true wrench and end stops
    are recorded) or hardware (those arrays are None); ``extra_keys``: the names of the log's ``extra``
    arrays.  :meth:`record` writes the row of one tick, after the controller's step; :meth:`log` returns
    the rows written."""

    def __init__(self, n: int, robot, extra_keys=()):
        self.n = n
        self.sim = _is_sim(robot)
        sim = self.sim
        nan44 = np.full((n, 4, 4), np.nan)
        self.a = dict(t=np.zeros(n), pose=nan44.copy(), true_pose=nan44.copy() if sim else None,
                      desired_pose=nan44.copy(), theta=np.zeros((n, 6)), theta_dot=np.zeros((n, 6)),
                      torques=np.zeros((n, 6)), currents=np.zeros((n, 6)), saturated=np.zeros((n, 6), bool),
                      fallback=np.zeros(n, bool), wrench_estimate=np.full((n, 6), np.nan),
                      true_wrench=np.zeros((n, 6)) if sim else None, at_stop=np.zeros((n, 6), bool) if sim else None,
                      tick_s=np.zeros(n))
        self.extra: dict[str, np.ndarray | None] = dict.fromkeys(extra_keys)    # allocated at the first row
        self.k = 0

    def record(self, robot, c, extra: dict | None = None) -> None:
        """Row ``k`` (then ``k + 1``): controller ``c``'s tick on ``robot``.  ``extra``: this tick's values of
        the extra arrays (default ``c.record_extra()``; a missing name records NaN).  Each extra array takes
        the shape of its first value and its kind: bool values make a bool array, any other a float one."""
        a, k, s = self.a, self.k, c.state
        a["t"][k] = s.t
        a["pose"][k] = s.pose.homogeneous
        if c.desired_pose_now is not None:
            a["desired_pose"][k] = c.desired_pose_now.homogeneous
        a["theta"][k], a["theta_dot"][k] = s.theta, s.theta_dot
        a["torques"][k], a["currents"][k], a["saturated"][k] = c.torques, c.currents, c.saturated
        a["fallback"][k], a["tick_s"][k] = c.fallback, c.tick_s
        a["wrench_estimate"][k] = c.wrench_estimate
        if self.sim:
            a["true_pose"][k] = robot.platform_pose.homogeneous
            a["true_wrench"][k] = robot.external_wrench + sum((e.wrench(robot) for e in robot.environment),
                                                              np.zeros(6))
            a["at_stop"][k] = robot.at_stop
        if self.extra:
            values = c.record_extra() if extra is None else extra
            for key, arr in self.extra.items():
                v = np.asarray(values.get(key, np.nan))
                if arr is None:
                    boolean = v.dtype == bool
                    arr = self.extra[key] = np.full((self.n, *v.shape), False if boolean else np.nan,
                                                    dtype=bool if boolean else float)
                arr[k] = v
        self.k += 1

    def log(self, fault=None) -> RunLog:
        """The rows recorded, as a :class:`RunLog` (views of the preallocated arrays, not copies); ``fault``: the
        fault that ended the run, or None."""
        n = self.k
        a = {key: (None if v is None else v[:n]) for key, v in self.a.items()}
        extra = {key: (np.zeros(0) if v is None else v[:n]) for key, v in self.extra.items()}
        return RunLog(**a, extra=extra, fault=fault)


def _is_sim(robot) -> bool:
    return hasattr(robot, "platform_pose") and hasattr(robot, "environment")


def run(robot, controller, duration: float, *, progress: bool = False) -> RunLog:
    """Run ``controller`` on ``robot`` for ``duration`` s of robot time; one
    tick each ``robot.dt``; stops after a tick that reported a fault."""
    duration = finite_number(duration, "duration", nonnegative=True)
    n = int(round(duration / robot.dt))
    rec = RunRecorder(n, robot, controller.record_extra().keys())
    it = range(n)
    if progress:
        from tqdm import tqdm
        it = tqdm(it, desc=type(controller).__name__, unit="tick")
    for _ in it:
        controller.step(robot)
        rec.record(robot, controller)
        if controller.fault is not None:
            break
        robot.advance()
    return rec.log(controller.fault)


def run_paced(robot, controller, duration: float, *, clock=time.perf_counter, sleep=time.sleep):
    """As :func:`run`, each tick started on its absolute deadline ``t0 + k dt``
    of ``clock`` (s).  Returns ``(log, missed)``: ``missed`` the number of
    ticks that started later than their deadline plus one period (the tick
    before them overran)."""
    duration = finite_number(duration, "duration", nonnegative=True)
    dt = robot.dt
    n = int(round(duration / dt))
    rec = RunRecorder(n, robot, controller.record_extra().keys())
    missed = 0
    t0 = clock()
    for k in range(n):
        deadline = t0 + k * dt
        now = clock()
        if now < deadline:
            sleep(deadline - now)
        elif now > deadline + dt:
            missed += 1
        controller.step(robot)
        rec.record(robot, controller)
        if controller.fault is not None:
            break
        robot.advance()
    return rec.log(controller.fault), missed
