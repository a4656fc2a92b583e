"""RCC emulation (paper section 7.2, fig. 11): an impedance about a centre of
compliance 15 cm above the effector (in front of the tool) and 15 cm below
it.  A constant push gives the deflection the stiffness about the centre
predicts; after it is released the platform returns with the damping ratio
the gains and the model's inertia predict.  Prints, for the README:

* the steady deflection of the centre against its stiffness (centre at P,
  15 cm above, 15 cm below), error in % of the predicted deflection;
* the damping ratio and natural frequency of the free return (a plant
  without Coulomb friction, no friction compensation: the impedance alone)
  fitted to the motion, against the linearised model (the Cartesian inertia
  J^T K^-1 M K^-1 J at P with the compliance's stiffness and damping);
* with ``--stability``, the largest stable translational damping at a centre
  15 cm above / below (the paper's formulation, damping at the centre), with
  encoder-only rates and with the model-based rates (bisection, ~2 min).

    python examples/rcc_compliance.py [--no-viewer] [--out DIR] [--quick] [--stability]
"""

import contextlib
import logging

import matplotlib.pyplot as plt
import numpy as np
import pinocchio as pin

import controllers as ctl
import urs6_pin as u
from controllers.rcc import compliance_errors, linearised_mode
from controllers.scenarios.free_return import free_return_mode
from urs6_pin.sim import Simulator
from urs6_pin.viz.viewer import record_run

from example_io import finish, open_view, parse_args

args = parse_args(__doc__, "rcc_compliance",
                  **{"--stability": dict(action="store_true", help="measure the damping stability limits")})
d = u.Design.default()


def steady_deflection_error(offset):
    """Relative error (max over axes / largest predicted) of the centre's deflection under a constant push
    (the mean over the last second of 3 s: the encoders' quantisation makes the rest wander slowly)."""
    c = ctl.Compliance.along_tool(offset, stiffness=((500, 500, 1000), (3, 3, 3)),
                                  damping=((10, 10, 10), (0.03, 0.03, 0.03)), damping_at="platform")
    sim = Simulator(d)
    force = np.array([3.0, -2.0, 4.0, 0.0, 0.0, 0.0])
    sim.external_wrench = force
    log = ctl.run(sim, ctl.RCCController(d, target=d.home, compliance=c), 1.0 if args.quick else 3.0)
    errs = [compliance_errors(pin.SE3(T), d.home, c.centre) for T in log.true_pose[-300 if args.quick else -1000:]]
    e_t = np.mean([e[0] for e in errs], 0)
    pose = pin.SE3(log.true_pose[-1])
    Rc = pose.rotation @ c.centre.rotation
    pred = (Rc.T @ -force[:3]) / c.stiffness[0]
    return float(np.abs(e_t - pred).max() / np.abs(pred).max())


@contextlib.contextmanager
def expected_faults():
    """Mute the controllers' fault log (``logging``, module ``controllers.base``): the bisection drives the RCC
    into instability on purpose, and a fault is how an unstable run ends."""
    log = logging.getLogger("controllers")
    level = log.level
    log.setLevel(logging.CRITICAL)
    try:
        yield
    finally:
        log.setLevel(level)


def settles(offset, damping, model_based):
    """True if the RCC about a centre ``offset`` m along the tool, with ``damping`` N s/m at the centre,
    settles after a push (no fault, within 1e-2 of home after 1.1 s)."""
    with expected_faults():
        return _settles(offset, damping, model_based)


def _settles(offset, damping, model_based):
    c = ctl.Compliance.along_tool(offset, damping=((damping,) * 3, (0.02,) * 3), damping_at="centre")
    sim = Simulator(d)
    rcc = ctl.RCCController(d, target=d.home, compliance=c,
                            estimator=ctl.StateEstimator(d, model_based=model_based))
    sim.external_wrench = np.array([0.5, 0.3, 0.5, 0, 0, 0])
    for k in range(1200):
        if k == 100:
            sim.external_wrench = np.zeros(6)
        rcc.step(sim)
        if rcc.fault:
            return False
        sim.advance()
    return bool(np.abs(pin.log6(d.home.actInv(sim.platform_pose)).vector).max() < 1e-2)


def stability_limit(offset, model_based, hi=40.0, tol=0.1):
    """The largest stable damping (N s/m) by bisection on [0, hi], to ``tol``; 0 if even ``tol`` is unstable."""
    lo = 0.0
    if settles(offset, hi, model_based):
        return hi
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if settles(offset, mid, model_based) else (lo, mid)
    return lo


for offset, name in ((0.0, "at P"), (0.15, "15 cm above"), (-0.15, "15 cm below")):
    print(f"steady deflection, centre {name}: {100 * steady_deflection_error(offset):.2f} % off its stiffness's "
          f"prediction")
for offset, name in ((0.0, "at P"), (0.15, "15 cm above")):
    c = ctl.Compliance.along_tool(offset, stiffness=((500, 500, 1000), (10, 10, 10)),
                                  damping=((3, 3, 3), (0.03, 0.03, 0.03)), damping_at="platform")
    (wp, zp), (wm, zm) = linearised_mode(d, c), free_return_mode(d, c)
    print(f"free return, centre {name}: damping ratio {zm:.3f} (predicted {zp:.3f}, {100 * (zm / zp - 1):+.1f} %), "
          f"natural frequency {wm:.1f} rad/s (predicted {wp:.1f}, {100 * (wm / wp - 1):+.1f} %)")
if args.stability:
    for model_based in (False, True):
        rates = "model-based rates" if model_based else "encoder-only rates"
        lims = [stability_limit(off, model_based) for off in (0.15, -0.15)]
        shown = [f"{lim:.2f}" if lim > 0 else "< 0.1" for lim in lims]
        print(f"largest stable damping at a centre 15 cm above / below, {rates}: {shown[0]} / {shown[1]} Ns/m")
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
rec = record_run(view, log.t, log.true_pose,
                 frames=lambda k: {"centre of compliance": pin.SE3(log.true_pose[k]) * centre})
finish(args, view, rec, {"rcc_return": fig})
