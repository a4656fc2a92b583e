"""Peg-in-hole with a spiral search under the RCC impedance (paper section 8,
fig. 14): the robot on its side (gravity along the base's -Y), a chamfered
hole block ahead along Z, the paper's 500/500/1000 N/m and 10 Ns/m about a
centre of compliance 15 cm above the effector.  Draws figure 14 for one
trial; with --trials N, the success rate over N random hole offsets within
the spiral's reach; with --coc, the centre above against below with a
tilted peg.

    python examples/peg_in_hole.py [--no-viewer] [--out DIR] [--quick] [--trials N] [--coc]
"""
import math
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pinocchio as pin
from tqdm import tqdm

import urs6_pin as u
from controllers.scenarios import peg_in_hole as ph
from urs6_pin.viz.viewer import record_run

from example_io import finish, open_view, parse_args

args = parse_args(__doc__, "peg_in_hole", **{"--trials": dict(type=int, default=0, help="random hole offsets"),
                                             "--coc": dict(action="store_true", help="centre above vs below")})
d = u.Design.default()


def trial(offset_seed):
    (dx, dy), seed = offset_seed
    r = ph.run_trial(d, hole_offset=(dx, dy), seed=seed, duration=25.0)
    return r.success, r.time_to_insert, r.peak_force


one = ph.run_trial(d, hole_offset=(0.0015, 0.001) if args.quick else (0.004, 0.002), duration=4.0 if args.quick else 12.0)
print(f"one trial, hole {1e3 * np.hypot(*one.block.pose.translation[:2] - ph.peg_tip(d, d.home)[:2]):.1f} mm off the peg: success {one.success}, inserted after {one.time_to_insert:.2f} s, "
      f"peak contact force {one.peak_force:.1f} N")
ph.figure_14(one, args.out / "figure_14.png")
print(f"wrote {args.out / 'figure_14.png'}")

if args.trials:
    rng = np.random.default_rng(2026)
    radius = 0.008 * np.sqrt(rng.random(args.trials))          # uniform over the 8 mm disc the spiral covers
    angle = rng.uniform(0, 2 * math.pi, args.trials)
    jobs = [((r * math.cos(a), r * math.sin(a)), k) for k, (r, a) in enumerate(zip(radius, angle))]
    with ProcessPoolExecutor(max_workers=2) as pool:
        results = list(tqdm(pool.map(trial, jobs), total=len(jobs), desc="peg-in-hole trials", unit="trial"))
    ok = [r for r in results if r[0]]
    missed = [f"({1e3 * dx:.1f}, {1e3 * dy:.1f})" for ((dx, dy), _), r in zip(jobs, results, strict=True) if not r[0]]
    times = np.array([r[1] for r in ok])
    print(f"{len(ok)} of {len(results)} random holes within 8 mm entered; time to insert median {np.median(times):.1f} s, "
          f"max {times.max():.1f} s; peak contact force median {np.median([r[2] for r in results]):.1f} N")
    if missed:
        print(f"not entered within 25 s, hole offsets (mm): {', '.join(missed)}")

#: the centre-of-compliance experiment: rotation about the centre soft (1 Nm/rad), so the peg can turn on contact
SOFT_ROTATION = ((500.0, 500.0, 1000.0), (1.0, 1.0, 1.0))
if args.coc:
    for tilt in (2.0, 4.0):
        for offset, name in ((0.15, "15 cm above"), (-0.15, "15 cm below"), (d.shapes.tool_length, "at the peg tip")):
            r = ph.run_trial(d, peg_tilt=math.radians(tilt), centre_offset=offset, search=False, duration=2.0,
                             push_depth=0.018, success_depth=0.012, alignment_window=0.5,
                             stiffness=SOFT_ROTATION)
            print(f"peg tilted {tilt:.0f} deg, centre {name}: success {r.success}, tilt at contact "
                  f"{math.degrees(r.tilt_at_contact):.2f} deg, 0.5 s later {math.degrees(r.tilt_after):.2f} deg "
                  f"(change {math.degrees(r.alignment_change):+.2f} deg), peak force {r.peak_force:.1f} N")

view = open_view(args, d)
view.show_block(one.block)
log = one.log
view.show_arrow("contact", log.true_pose[0][:3, 3], log.extra["contact_force"][0], scale=0.005)
rec = record_run(view, log.t, log.true_pose, arrows=lambda k: {"contact": (ph.peg_tip(d, pin.SE3(log.true_pose[k])),
                                                                          log.extra["contact_force"][k])})
finish(args, view, rec, {})
