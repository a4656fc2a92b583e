"""Why the orientation target and the force target pull against each other:
the same synthesis (three-fold symmetric, same seed and budget) for a range
of force targets, each result checked with the full tools; plots the largest
sphere where tilt +-30 deg / torsion +-60 deg hold (on shells, interference
not counted: coal is left out for speed) against the guaranteed force, and
saves the numbers.

    python examples/design_tradeoff.py [--evaluations 12000] [--forces 6 8 10 12] [--out DIR]

About 35 minutes per force target on 2 cores at the default budget (the
shipped design's); a smaller budget leaves the searches unconverged and the
curve noisy.
"""
import argparse
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from urs6_pin.analysis import synthesis as syn  # noqa: E402
from urs6_pin.model.design import Design  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("--evaluations", type=int, default=12000)
ap.add_argument("--forces", type=float, nargs="+", default=[6.0, 8.0, 10.0, 12.0])
ap.add_argument("--seed", type=int, default=0)
ap.add_argument("--out", default="tradeoff")
args = ap.parse_args()

rows = []
for f in args.forces:
    problem = syn.Problem(Design.default(), targets=syn.Targets(force=f), seed=args.seed)
    ev = syn.ProcessEvaluator(problem)
    try:
        res = syn.synthesise(problem, max_evaluations=args.evaluations, restarts=1, evaluator=ev)
    finally:
        ev.close()
    v = syn.verify_design(problem.design(res.x), problem.targets, coal=False)
    rows.append({"force_target": f, "min_force": v.min_force, "orientation_diameter_cm": 200 * v.orientation_radius,
                 "home_sphere_useful": v.met["home_sphere_useful"], "cone_deg_on_samples":
                 float(res.metrics["orient_cone"]) * 57.29577951308232, "geometry": res.geometry.as_dict()})
    print(rows[-1])

out = Path(args.out)
out.mkdir(parents=True, exist_ok=True)
(out / "tradeoff.json").write_text(json.dumps({"command": "python examples/design_tradeoff.py", "evaluations":
                                               args.evaluations, "seed": args.seed, "rows": rows}, indent=1))
fig, ax = plt.subplots(figsize=(6.5, 4.5))
ax.plot([r["min_force"] for r in rows], [r["orientation_diameter_cm"] for r in rows], "o-")
for r in rows:
    ax.annotate(f"target {r['force_target']:g} N", (r["min_force"], r["orientation_diameter_cm"]), fontsize=8,
                xytext=(4, 4), textcoords="offset points")
ax.axhline(10, color="r", ls="--", lw=1, label="orientation target: 10 cm sphere")
ax.axvline(10, color="g", ls="--", lw=1, label="force target: 10 N")
ax.set_xlabel("guaranteed force over the 12 cm sphere, home orientation (N)")
ax.set_ylabel("sphere where tilt 30 / torsion 60 hold (cm, no interference)")
ax.set_title("force against orientation workspace (same synthesis, varied force target)", fontsize=9)
ax.grid(True, alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out / "tradeoff.png", dpi=110)
print(f"wrote {out / 'tradeoff.png'} and tradeoff.json")
