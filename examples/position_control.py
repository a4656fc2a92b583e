"""Position control (paper section 7.1, fig. 10): a 5 cm circle at 0.1 m/s
and a pick-and-place sequence, tracked with the joint PID plus the dynamic
feedforward, and without it; RMS and maximum errors of the true platform
position against the desired one.

    python examples/position_control.py [--no-viewer] [--out DIR] [--quick]
"""
import matplotlib.pyplot as plt
import numpy as np
import pinocchio as pin

import controllers as ctl
import urs6_pin as u
from urs6_pin.sim import Simulator
from urs6_pin.viz.viewer import record_run

from example_io import finish, open_view, parse_args, path_points

args = parse_args(__doc__, "position_control")
d = u.Design.default()
h = d.home
circle = ctl.trajectory.lead_in(h, ctl.trajectory.Circle(centre=h, radius=0.025, speed=0.1,
                                                         turns=1 if args.quick else 2))
stations = [pin.SE3(h.rotation, h.translation + np.array(x)) for x in ([0.03, 0, 0], [-0.03, 0.02, 0])]
pick = ctl.trajectory.PickAndPlace(h, stations, dwell_time=0.2)
figures, logs = {}, {}
for name, traj, t_steady in (("circle", circle, circle.start_times[1] + 0.3), ("pick-and-place", pick, 0.0)):
    fig, ax = plt.subplots(figsize=(8, 4))
    duration = min(traj.duration, 1.5) if args.quick else traj.duration
    for ff in (True, False):
        log = ctl.run(Simulator(d), ctl.PositionController(d, traj, feedforward=ff), duration)
        err = log.position_error()
        steady = log.t >= t_steady
        label = "with feedforward" if ff else "PID alone"
        print(f"{name:15s} {label:17s}: RMS {1e3 * np.sqrt(np.mean(err[steady] ** 2)):.3f} mm, "
              f"max {1e3 * err[steady].max():.3f} mm, QP saturation in {log.saturated.any(1).sum()} ticks")
        ax.plot(log.t, 1e3 * err, label=label)
        logs[name, ff] = log
    ax.set_xlabel("t (s)")
    ax.set_ylabel("|p_true - p_desired| (mm)")
    ax.set_title(f"Position control, {name}: tracking error with and without the dynamic feedforward")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    figures[f"position_{name}"] = fig

view = open_view(args, d)
log = logs["circle", True]
view.show_path("desired", path_points(log.desired_pose))
view.show_frame("desired", pin.SE3(log.desired_pose[0]))
rec = record_run(view, log.t, log.true_pose, frames=lambda k: {"desired": pin.SE3(log.desired_pose[k])})
finish(args, view, rec, figures)
