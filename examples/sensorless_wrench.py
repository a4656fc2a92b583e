"""The sensorless estimate of the external wrench (a generalized-momentum
observer on the motor currents and the model): a person pushes the platform
held by the RCC impedance; the push is detected and measured, against the
simulator's true wrench.  Prints: the estimate at rest with nothing
pushing and the detection threshold (3 times its largest value); the delay to
detect a push that rises like a hand's; the error (mean and noise) while it is
held; the observer's bandwidth from a step push (63 % rise time); the estimate
in motion (the 5 cm circle at 0.1 m/s, nothing pushing), RMS and largest.

    python examples/sensorless_wrench.py [--no-viewer] [--out DIR] [--quick]
"""
import matplotlib.pyplot as plt
import numpy as np

import controllers as ctl
import urs6_pin as u
from urs6_pin.sim import Simulator
from urs6_pin.viz.viewer import record_run

from example_io import finish, open_view, parse_args

args = parse_args(__doc__, "sensorless_wrench")
d = u.Design.default()
sim = Simulator(d)
observer = ctl.MomentumObserver(d, gain=40.0)
rcc = ctl.RCCController(d, target=d.home, observer=observer)
duration = 1.5 if args.quick else 3.0
push = np.array([1.5, -1.0, 2.0, 0.0, 0.0, 0.0])

# a push from 0.5 s to 0.5 + duration / 3, rising over 50 ms like a hand's
def external(t):
    s = np.clip((t - 0.5) / 0.05, 0, 1) * np.clip((0.5 + duration / 3 - t) / 0.05, 0, 1)
    return s * push

log_t, est, true = [], [], []
for _ in range(int(duration / sim.dt)):
    sim.external_wrench = external(sim.time)
    rcc.step(sim)
    log_t.append(sim.time)
    est.append(observer.wrench.copy())
    true.append(sim.external_wrench.copy())
    sim.advance()
t, est, true = np.array(log_t), np.array(est), np.array(true)
quiet = t < 0.5
threshold = 3 * np.linalg.norm(est[quiet][:, :3], axis=1).max()
detected = t[np.linalg.norm(est[:, :3], axis=1) > max(threshold, 0.1)]
held = (t > 0.5 + 0.2) & (t < 0.5 + duration / 3 - 0.05)         # before the release ramp
err = est[held][:, :3] - push[:3]
print(f"no push: estimate below {np.linalg.norm(est[quiet][:, :3], axis=1).max():.3f} N; detection threshold "
      f"{max(threshold, 0.1):.3f} N")
print(f"push of {np.linalg.norm(push[:3]):.2f} N detected {1e3 * (detected[0] - 0.5):.0f} ms after it began; "
      f"held, estimated {est[held].mean(0)[:3].round(3)} N against {push[:3]} N "
      f"(mean error {np.abs(err.mean(0)).max():.3f} N, noise {err.std(0).max():.3f} N)")

# a step push: the time to 63 % of it is the observer's time constant
sim = Simulator(d)
observer_step = ctl.MomentumObserver(d, gain=40.0)
rcc = ctl.RCCController(d, target=d.home, observer=observer_step)
step_est = []
for k in range(700):
    sim.external_wrench = push if k >= 300 else np.zeros(6)
    rcc.step(sim)
    step_est.append(observer_step.wrench[:3] @ push[:3] / (push[:3] @ push[:3]))    # share of the push seen
    sim.advance()
rise = int(np.argmax(np.array(step_est[300:]) > 0.63)) * sim.dt
print(f"step push: 63 % seen after {1e3 * rise:.0f} ms, bandwidth {1 / rise:.0f} rad/s (gain 40 rad/s)")

# in motion, nothing pushing: what the model misses shows up as a false wrench
circle = ctl.trajectory.lead_in(d.home, ctl.trajectory.Circle(centre=d.home, radius=0.025, speed=0.1,
                                                              turns=0.5 if args.quick else 1))
mlog = ctl.run(Simulator(d), ctl.PositionController(d, circle, observer=ctl.MomentumObserver(d, gain=40.0)),
               circle.duration)
f = np.linalg.norm(mlog.wrench_estimate[mlog.t > 0.3, :3], axis=1)
print(f"in motion (5 cm circle at 0.1 m/s), nothing pushing: estimate {np.sqrt(np.mean(f ** 2)):.3f} N RMS, "
      f"{f.max():.3f} N largest")

fig, ax = plt.subplots(figsize=(8, 4))
for k, name in enumerate("XYZ"):
    ax.plot(t, true[:, k], color=f"C{k}", lw=3, alpha=0.35, label=f"true F{name}")
    ax.plot(t, est[:, k], color=f"C{k}", label=f"estimated F{name}")
ax.set_xlabel("t (s)")
ax.set_ylabel("force on the platform (N)")
ax.set_title("Sensorless estimate of a push (momentum observer, bandwidth 40 rad/s)")
ax.legend(ncol=2)
ax.grid(alpha=0.3)
fig.tight_layout()

view = open_view(args, d)
log = ctl.run(Simulator(d), ctl.RCCController(d, target=d.home), 0.01)      # the pose, for the replay's start
view.show_arrow("estimated", d.home.translation, est[0, :3], color=0x1F77B4, scale=0.02)
view.show_arrow("true", d.home.translation, true[0, :3], color=0xD62728, scale=0.02)
rec = record_run(view, log.t, log.true_pose)
rec.frame(0.0, pose=d.home)
for k in range(0, len(t), 33):
    rec.frame(float(t[k]), pose=d.home, arrows={"estimated": (d.home.translation, est[k, :3]),
                                                "true": (d.home.translation, true[k, :3])})
finish(args, view, rec, {"sensorless_wrench": fig})
