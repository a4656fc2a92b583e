"""MuJoCo twin benchmark: median time of one ``mj_step`` on the twin
(robot_description/urs6.xml options: RK4, 0.1 ms, Newton; and the same model
with ``implicitfast``), of one ``mj_forward`` (a single dynamics evaluation),
and of one Pinocchio ``constraintDynamics`` call on the same state, with the
ratios.  The state: a target-workspace pose moving at 0.2 m/s, 1 rad/s
(rms per axis), motor torques = gravity torques + 0.2 Nm rms.

    python benchmarks/bench_mujoco.py [--quick]

Each call is timed alone (perf_counter_ns) with the state restored before it,
so every call sees the same state; prints medians in microseconds.
"""
from __future__ import annotations

import argparse
import platform

import mujoco
import numpy as np
import pinocchio as pin

import urs6_pin as u
from urs6_pin.analysis.workspace import VERIFIED_WORKSPACE
from urs6_pin.description.mjcf import StateMap, mjcf_string
from urs6_pin.dynamics import MotorDynamics
from urs6_pin.dynamics.closed_loop import ClosedLoopModel

from timing import calls_us


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer samples (smoke test)")
    args = ap.parse_args()
    n = 2_000 if args.quick else 20_000

    design = u.Design.default()
    clm = ClosedLoopModel(design)
    md = MotorDynamics(design, clm)
    rng = np.random.default_rng(20261213)
    pose = VERIFIED_WORKSPACE.sample_poses(design, 1, rng)[0]
    q = clm.q_from_pose(pose)
    v = clm.v_from_twist(q, np.concatenate([0.2 * rng.normal(size=3), rng.normal(size=3)]))
    tau = md.gravity_torques(q) + 0.2 * rng.normal(size=6)

    pm, pd = clm.model, clm.data
    cms, cds = clm.constraint_models, clm.constraint_datas
    pin.initConstraintDynamics(pm, pd, cms, cds)
    tf = np.zeros(pm.nv)
    tf[clm.motor_v] = tau
    t_pin = calls_us(lambda: pin.constraintDynamics(pm, pd, q, v, tf, cms, cds), n)

    print(f"python {platform.python_version()}, numpy {np.__version__}, pin {pin.__version__}, "
          f"mujoco {mujoco.__version__}; {n} calls each")
    print(f"pinocchio constraintDynamics (nv = {pm.nv}, 6 x 3D closures): {t_pin:8.2f} us")
    for integrator in ("RK4", "implicitfast"):
        m = mujoco.MjModel.from_xml_string(mjcf_string(design, integrator=integrator))
        d = mujoco.MjData(m)
        sm = StateMap(clm, m)
        qpos, qvel, ctrl = sm.qpos_from_q(q), sm.qvel_from_v(q, v), sm.ctrl_from_torques(tau)

        def reset(qpos=qpos, qvel=qvel, ctrl=ctrl, m=m, d=d):
            d.qpos[:], d.qvel[:], d.ctrl[:] = qpos, qvel, ctrl

        reset()
        mujoco.mj_forward(m, d)            # warm start of the solver from this state
        t_step = calls_us(lambda m=m, d=d: mujoco.mj_step(m, d), n, prepare=reset)
        t_fwd = calls_us(lambda m=m, d=d: mujoco.mj_forward(m, d), n, prepare=reset)
        print(f"mujoco {integrator:12s} mj_step {t_step:8.2f} us  ({t_step / t_pin:5.2f} x constraintDynamics);"
              f"  mj_forward {t_fwd:8.2f} us  ({t_fwd / t_pin:5.2f} x)")


if __name__ == "__main__":
    main()
