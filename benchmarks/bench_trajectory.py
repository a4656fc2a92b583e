"""Cost of ``sample(t)`` of each trajectory (controllers/trajectory.py), called once per 1 kHz tick.

    python benchmarks/bench_trajectory.py [--quick] [--n 20000] [--passes 3]

Baseline, in the same process: the least any sample can cost, building its
result ``(pin.SE3(R, p), np.zeros(6), np.zeros(6))``.  Each pass times every
call over ``n`` times spread over the trajectory (ramps, steady part,
holds); the figure is the median over the calls, then over the passes.
Ratios are taken pass by pass against the baseline of the same pass.
"""
from __future__ import annotations

import math
import os
import platform
import statistics
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import controllers.trajectory as tr  # noqa: E402

from timing import calls_and_passes  # noqa: E402
from timing import per_value_us as per_call_us


def main():
    n, passes = calls_and_passes(__doc__)
    home = pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.5]))
    goal = pin.SE3(pin.exp3(np.array([0.2, -0.3, 0.4])), np.array([0.03, -0.02, 0.52]))
    trajs = {
        "MinimumJerk": tr.MinimumJerk(home, goal),
        "Circle (1.5 turns)": tr.Circle(home, 0.025, 0.1, turns=1.5),
        "Spiral (pitch 2 mm, to 6 mm)": tr.Spiral(home, 0.002, 0.01, 0.006),
        "PickAndPlace (2 stations, 8 segments)": tr.PickAndPlace(home, [goal, home], dwell_time=0.3),
    }
    R, p = home.rotation, home.translation

    def baseline(_t):
        return pin.SE3(R, p), np.zeros(6), np.zeros(6)

    print(f"# urs6 trajectory sample() benchmark ({platform.machine()}, {os.cpu_count()} cores, Python "
          f"{platform.python_version()}, numpy {np.__version__}, pin {pin.__version__}, "
          f"OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE')}); {n} calls x {passes} passes; "
          f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    rows = {name: [] for name in trajs}
    base = []
    for _ in range(passes):
        base.append(per_call_us(baseline, range(n)))
        for name, traj in trajs.items():
            D = traj.duration if math.isfinite(traj.duration) else 5.0
            times = np.random.default_rng(0).uniform(-0.05 * D, 1.05 * D, n).tolist()
            rows[name].append(per_call_us(traj.sample, times))
    print(f"  {'baseline: SE3 + two zeros(6)':40s} {statistics.median(base):6.2f} us")
    for name, ts in rows.items():
        ratio = statistics.median(t / b for t, b in zip(ts, base, strict=True))
        print(f"  {name:40s} {statistics.median(ts):6.2f} us   ({ratio:.1f}x baseline; passes: "
              f"{', '.join(f'{t:.2f}' for t in ts)})")


if __name__ == "__main__":
    main()
