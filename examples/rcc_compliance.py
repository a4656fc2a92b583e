"""RCC emulation (paper section 7.2, fig. 11): an impedance about a centre of
compliance 15 cm above the effector (in front of the tool) and 15 cm below
it.  A constant push gives the deflection the stiffness about the centre
predicts; after it is released the platform returns with the damping ratio
the gains and the model's inertia predict.

    python examples/rcc_compliance.py [--no-viewer] [--out DIR] [--quick]
"""
import matplotlib.pyplot as plt
import numpy as np
import pinocchio as pin

import controllers as ctl
import urs6_pin as u
from controllers.rcc import compliance_errors
from urs6_pin.sim import Simulator

from example_io import finish, open_view, parse_args, record

args = parse_args(__doc__, "rcc_compliance")
d = u.Design.default()
push = np.array([3.0, -2.0, 0.0, 0.0, 0.0, 0.0])            # N on the platform at P, base frame
t_push, t_release = (0.8, 1.6) if args.quick else (1.5, 3.0)
fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
logs = {}
for offset, name in ((0.15, "above"), (-0.15, "below")):
    c = ctl.Compliance.along_tool(offset, stiffness=((500, 500, 1000), (3, 3, 3)),
                                  damping=((10, 10, 10), (0.03, 0.03, 0.03)))
    sim = Simulator(d)
    rcc = ctl.RCCController(d, target=d.home, compliance=c)
    sim.external_wrench = push
    for _ in range(int(t_push / sim.dt)):                  # pushed until it rests
        rcc.step(sim)
        sim.advance()
    pose = sim.platform_pose
    sim.external_wrench = np.zeros(6)
    log = ctl.run(sim, rcc, t_release - t_push)            # the return, logged
    e_t, e_r = compliance_errors(pose, d.home, c.centre)
    Rc, dd = pose.rotation @ c.centre.rotation, pose.rotation @ c.centre.translation
    pred_t = (Rc.T @ -push[:3]) / c.stiffness[0]
    pred_r = (Rc.T @ -np.cross(dd, -push[:3])) / c.stiffness[1]
    print(f"centre 15 cm {name}: the centre deflected by {1e3 * np.linalg.norm(e_t):.2f} mm (its stiffness predicts "
          f"{1e3 * np.linalg.norm(pred_t):.2f} mm) and turned by {np.degrees(np.linalg.norm(e_r)):.2f} deg "
          f"(predicted {np.degrees(np.linalg.norm(pred_r)):.2f} deg)")
    x = log.true_pose[:, 0, 3] - d.home.translation[0]
    ax[0].plot(log.t + t_push, 1e3 * x, label=f"centre {name}")
    tilt = np.degrees(np.arccos(np.clip(log.true_pose[:, 2, 2], -1, 1)))
    ax[1].plot(log.t + t_push, tilt, label=f"centre {name}")
    logs[name] = log
ax[0].set_ylabel("x of P from home (mm)")
ax[1].set_ylabel("tilt of the platform (deg)")
ax[1].set_xlabel("t (s), the push released at the start")
ax[0].set_title("Return after a 3.6 N push about a centre of compliance 15 cm above and below the effector")
for a in ax:
    a.legend()
    a.grid(alpha=0.3)
fig.tight_layout()

view = open_view(args, d)
log = logs["above"]
centre = ctl.Compliance.along_tool(0.15).centre
view.show_frame("centre of compliance", pin.SE3(log.true_pose[0]) * centre, scale=0.05)
rec = record(view, log, frames=lambda k: {"centre of compliance": pin.SE3(log.true_pose[k]) * centre})
finish(args, view, rec, {"rcc_return": fig})
