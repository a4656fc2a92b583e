"""Vision-guided tracking with the base moved by the operator (paper sec.
7.3 and 9): the marker brought to the image centre at 0.55 m, rendered
images (VirtualCamera, noise 3 grey levels) found by the MarkerDetector,
packets over UDP on 127.0.0.1, the platform held in the 10 cm sphere.
Prints the figures of the README's "Vision-guided control and the demo":

* settling from rest (the base held 4 cm off, the robot starting at home) for
  the two velocity limits, 0.02 and 0.05 m/s: time until the marker stays
  within 2 mm, and its final error;
* the base moving (three minimum-jerk segments of up to 3 cm and 4 deg, 2.8 s)
  for both limits: the largest error while it moves, the time to 2 mm once it
  stops, the largest error over the last 2 s of the hold, the final error;
* the base pushed 7 cm too far: where the sphere stops the robot, and how far
  short of its target the marker stays;
* with ``--hold-error``, where the hold error comes from: the largest error
  over the last 1.5 s of the step at 0.05 m/s with an ideal camera and with
  rendered images, with the shipped 4096-count encoders and with 16-bit ones.

    python examples/vision_tracking.py [--no-viewer] [--out DIR] [--quick] [--seed N] [--hold-error]
"""
import dataclasses
import math

import numpy as np
import pinocchio as pin

import urs6_pin as u
from controllers.scenarios import vision_scene as vs
from controllers.vision_guided import SPHERE_RADIUS
from urs6_pin.viz.viewer import record_run

from example_io import finish, open_view, parse_args

args = parse_args(__doc__, "vision_tracking", **{"--seed": dict(type=int, default=0, help="camera noise seed"),
                                                  "--hold-error": dict(action="store_true",
                                                                       help="the hold error's sources (4 runs)")})
d = u.Design.default()
home = d.home.translation
#: the base held still 4 cm off the reference (the operator has put it down): a step of the target
STEP = vs.OperatorMotion([(0.0, (-0.025, 0.015, -0.02), math.radians(3.0))])
scene = vs.default_scene(d, block=False)
print(f"step: the target of P lies {1e3 * np.linalg.norm(scene.target_position(STEP.pose(0.0)) - home):.1f} mm "
      f"from home (the robot starts there)")
speeds = (0.05,) if args.quick else (0.02, 0.05)
runs = {}
for v in speeds:
    r = vs.run_tracking(d, STEP, 1.5 if args.quick else 3.5, max_speed=v, seed=args.seed)
    runs[f"step, {v:g} m/s"] = r
    print(f"step, velocity limit {v:g} m/s: within 2 mm after {r.settling_time(0.002):.2f} s, final marker error "
          f"{1e3 * r.error_norm[-1]:.2f} mm, largest over the last second {1e3 * r.max_error(r.t[-1] - 1.0):.2f} mm")
if args.hold_error:
    for counts in (d.motor.encoder_counts, 65536):
        dd = d.replace(motor=dataclasses.replace(d.motor, encoder_counts=counts))
        errs = [vs.run_tracking(dd, STEP, 3.5, max_speed=0.05, seed=args.seed, render=render) for render in (False, True)]
        print(f"hold error, {counts}-count encoders: ideal camera {1e3 * errs[0].max_error(errs[0].t[-1] - 1.5):.2f} mm, "
              f"rendered images {1e3 * errs[1].max_error(errs[1].t[-1] - 1.5):.2f} mm (largest over the last 1.5 s)")
if not args.quick:
    motion = vs.moving_base_motion(start=0.2)
    for v in speeds:
        r = vs.run_tracking(d, motion, motion.end_time + 3.0, max_speed=v, seed=args.seed)
        runs[f"moving base, {v:g} m/s"] = r
        hold = motion.end_time + 1.0
        print(f"moving base, velocity limit {v:g} m/s: largest marker error while it moves "
              f"{1e3 * r.max_error(0.2, motion.end_time):.1f} mm; within 2 mm "
              f"{r.settling_time(0.002, motion.end_time):.2f} s after it stops; largest over the last 2 s of the "
              f"hold {1e3 * r.max_error(hold):.2f} mm; final {1e3 * r.error_norm[-1]:.2f} mm")
    push = vs.pushed_too_far_motion(start=0.2, push=0.07)
    r = vs.run_tracking(d, push, push.end_time + 1.5, max_speed=0.05, seed=args.seed)
    runs["pushed too far, 0.05 m/s"] = r
    print(f"pushed too far (base 7 cm along -X_W): target {1e3 * np.linalg.norm(r.raw_target[-1] - home):.1f} mm "
          f"from home, clamped to the sphere ({1e3 * SPHERE_RADIUS:.0f} mm); the platform stops "
          f"{1e3 * np.linalg.norm(r.position[-1] - home):.1f} mm from home, "
          f"{1e3 * np.linalg.norm(r.raw_target[-1] - r.position[-1]):.1f} mm short; marker error "
          f"{1e3 * r.error_norm[-1]:.1f} mm")
for name, r in runs.items():
    c = r.counters
    print(f"  {name}: {c['accepted']} packets, {c['stale']} stale, {c['marker_lost']} lost; peak torque "
          f"{np.abs(r.torques).max():.2f} Nm; QP saturation {int(r.qp_saturated.sum())} ticks; vision "
          f"render {1e3 * r.worker_stats['render_median_s']:.1f} ms, detect "
          f"{1e3 * r.worker_stats['detect_median_s']:.1f} ms median")

import matplotlib.pyplot as plt  # noqa: E402

fig, ax = plt.subplots(figsize=(9, 5))
for name, r in runs.items():
    ax.semilogy(r.t, np.maximum(1e3 * r.error_norm, 1e-3), label=name)
ax.axhline(2.0, color="k", lw=0.7, ls="--", label="2 mm")
ax.set_xlabel("t (s)")
ax.set_ylabel("marker error in the camera frame (mm)")
ax.set_title("vision-guided tracking: marker error (true), target at the image centre, 0.55 m")
ax.legend(fontsize=8)
ax.grid(alpha=0.3)
fig.tight_layout()

# the replay: the last run, in the base frame, with the controller's target
view = open_view(args, d)
name, r = list(runs.items())[-1]


def target_frame(k):
    target = r.target[k] if np.isfinite(r.target[k]).all() else r.position[k]
    return {"target": pin.SE3(d.home.rotation, target)}


rec = record_run(view, r.t, r.pose, frames=target_frame)
finish(args, view, rec, {"vision_tracking": fig})
