"""The urs6 command.

    urs6 demo [--seed N] [--no-viewer] [--out DIR] [--plot FILE] [--design FILE]
                                              the main job: the whole scenario on the simulator (operator,
                                              vision-guided approach, RCC spiral search and insertion)
    urs6 calibrate [--build-errors SEED] [--design FILE] [--out DIR] [--seed N] [--poses N] [--frames N]
                   [--holdout N] [--accuracy-poses N]
                                              the robot as built on the simulator: homing on the end stops,
                                              calibration with the rendered camera, the calibrated design,
                                              its report and the accuracy before and after
    urs6 kinematics [--design FILE] [--plot FILE]   kinematics demo on a circle
    urs6 loads [--load N] [--plot FILE]       the paper's figure 6: torques for a load on the effector
    urs6 urdf [--design FILE] [--out DIR]     regenerate the URDF, closures and MuJoCo twin from the design
    urs6 check-design [FILE]                  validate a design file and report its figures
    urs6 workspace [--design FILE] [--out DIR] [--torsion DEG] [--no-coal]
                                              workspace figures and the targets of the design
    urs6 design [--seed N] [--evaluations N] [--workers N | --scheduler ADDR] [--free-legs REPORT]
                [--out DIR] [--install] [--no-coal]   design synthesis (CMA-ES), design file + report

Every user error (a missing or unwritable file, a bad number, a scheduler
that cannot be reached) is reported as one line on stderr, exit status 2,
before any long work starts.
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

from urs6_pin.conventions import STANDARD_GRAVITY
from urs6_pin.exceptions import Urs6Error
from urs6_pin.model.design import ROBOT_DESCRIPTION, Design, load_design


class CommandError(Urs6Error):
    """A user error of the command line (reported as one line, exit status 2)."""


class _Parser(argparse.ArgumentParser):
    """argparse, with its errors on one line (no usage block)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def _design(path) -> Design:
    return load_design(path) if path else Design.default()


# -------------------------------------------------------- argument types (checked before any work)
def _output_file(text: str) -> str:
    """A file the command will write: its folder must exist and be writable."""
    path = Path(text)
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise argparse.ArgumentTypeError(f"cannot write {text}: folder {folder} does not exist")
    if path.is_dir():
        raise argparse.ArgumentTypeError(f"cannot write {text}: it is a folder")
    if not os.access(folder, os.W_OK):
        raise argparse.ArgumentTypeError(f"cannot write {text}: folder {folder} is not writable")
    return text


def _output_dir(text: str) -> str:
    """A folder the command will write into: created now, and checked writable."""
    path = Path(text)
    try:
        path.mkdir(parents=True, exist_ok=True)
        probe = path / f".urs6-write-test-{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as e:
        raise argparse.ArgumentTypeError(f"cannot write into {text}: {e.strerror or e}") from None
    return text


def _existing_file(text: str) -> str:
    if not Path(text).is_file():
        raise argparse.ArgumentTypeError(f"{text}: no such file")
    return text


def _int_at_least(low: int):
    """An argparse type: a whole number >= ``low``."""
    def parse(text: str) -> int:
        try:
            n = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
        if n < low:
            raise argparse.ArgumentTypeError(f"must be at least {low}, got {n}")
        return n
    return parse


_positive_int, _nonnegative_int = _int_at_least(1), _int_at_least(0)


def _positive_float(text: str) -> float:
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not x > 0 or x == float("inf"):
        raise argparse.ArgumentTypeError(f"must be a positive finite number, got {text}")
    return x


def _live_viewer(design: Design):
    """A RobotViewer serving meshcat on 127.0.0.1 (nothing waits for a browser), or None with a note when
    the server cannot start (the demo goes on without it)."""
    from urs6_pin.viz.viewer import RobotViewer
    try:
        view = RobotViewer(design, open=False)
    except Exception as e:              # noqa: BLE001 - a viewer problem must not stop the demo
        print(f"viewer: could not start meshcat ({type(e).__name__}: {e}); going on without it")
        return None
    print(f"viewer: meshcat at {view.url} (127.0.0.1 only; live while the demo runs)")
    return view


def cmd_demo(args) -> int:
    """The main job: the whole scenario on the simulator (controllers.scenarios.demo): the operator brings the base
    near the task, vision (in its own process, UDP on 127.0.0.1) guides the peg over the hole, an RCC spiral
    search inserts it; prints the phases and a summary, writes plots and the HTML replay."""
    import shutil

    from controllers.scenarios import demo
    from controllers.scenarios.vision_scene import default_scene
    d = _design(args.design)
    out = Path(args.out)
    if args.no_calibration and args.build_errors is None:
        print("urs6 demo: --no-calibration needs --build-errors SEED (the nominal robot needs no calibration)",
              file=sys.stderr)
        return 2
    print(f"urs6 demo: design {d.name!r}, seed {args.seed}; the robot on its side on a passive arm, a fixed "
          f"camera, a hole block fixed in the world (simulated)")
    prepared = None
    if args.build_errors is not None:
        prepared = _prepare_as_built(d, args, out)
    plant = d if prepared is None else prepared.plant
    used = d if prepared is None else prepared.design
    as_built = {} if prepared is None else dict(plant=prepared.plant, encoder_zero=prepared.encoder_zero,
                                                zero=prepared.zero)
    view = None if args.no_viewer else _live_viewer(plant)
    if view is not None:
        demo.draw_scene(view, default_scene(plant, block=True))
    titles = demo.PHASE_TITLES

    def on_phase(name, t):
        print(f"  t = {t:5.2f} s  " + ("done" if name == "done" else f"phase: {titles[name]}"), flush=True)

    def on_frame(t, pose, frames):
        view.display_pose(pose)

    try:
        r = demo.run_demo(used, demo.DemoSettings(seed=args.seed), on_phase=on_phase,
                          on_frame=on_frame if view is not None else None, **as_built)
        for line in demo.summary_lines(r, used):
            print(line)
        paths = demo.write_plots(r, out)
        replay = demo.write_replay(r, plant, out / "replay.html", view=view)
    finally:
        if view is not None:
            view.close()
    summary = out / "summary.txt"
    summary.write_text("\n".join(demo.summary_lines(r, used)) + "\n")
    if args.plot:
        shutil.copyfile(paths[0], args.plot)
        paths.append(Path(args.plot))
    print("wrote " + ", ".join(str(p) for p in [*paths, summary]))
    print(f"replay: {replay} (open it in a browser; no server needed)")
    if not r.success:
        print(f"urs6 demo: failed: {r.message}", file=sys.stderr)
        return 1
    return 0


def _accuracy_plot(run, path: Path) -> Path:
    """Per-pose positioning errors before and after, camera frame (PNG)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    names = {"before": "nominal design (before)", "after": "calibrated design (after)"}
    for label, (ec, _) in run.errors.items():
        k = np.arange(1, len(ec) + 1)
        ax[0].semilogy(k, 1e3 * np.linalg.norm(ec[:, :3], axis=1), "o-", label=names[label])
        ax[1].semilogy(k, np.degrees(np.linalg.norm(ec[:, 3:], axis=1)), "o-", label=names[label])
    for a, what, target in ((ax[0], "position error, mm", (0.15, 0.4)), (ax[1], "rotation error, deg", (0.2, 0.4))):
        for v, style in zip(target, (":", "--")):
            a.axhline(v, color="k", ls=style, lw=0.8)
        a.set_xlabel("held-out pose")
        a.set_ylabel(what)
        a.grid(True, which="both", alpha=0.3)
    ax[0].legend()
    fig.suptitle("true platform vs commanded, camera frame (position control); targets: median dotted, max dashed",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _prepare_as_built(d, args, out: Path):
    """``urs6 demo --build-errors``: the robot of that seed homed (and calibrated) in the calibration cell
    (controllers.scenarios.as_built); prints what the bench gave and writes the calibrated design and its
    report to ``out``.  Returns the PreparedRobot."""
    from controllers.scenarios import as_built
    what = "homing only (--no-calibration): the scenario runs on the nominal design" if args.no_calibration else \
        "homing and calibration in the calibration cell (upright, the vision scene's camera rendered)"
    print(f"robot as built: build errors of seed {args.build_errors} (positions 0.5 mm, axes 0.3 deg, crank phases "
          f"0.5 deg), encoders powered up anywhere; {what}", flush=True)
    p = as_built.prepare_robot(d, args.build_errors, calibrate=not args.no_calibration, progress=True)
    err = np.asarray(p.zero) - np.asarray(p.encoder_zero)
    print(f"  homing: zero counts {'exact' if not err.any() else 'off by ' + str(err.tolist())} against the plant's")
    if p.cell is not None:
        for a in (p.cell.before[0], p.cell.after[0]):
            print("  " + a.text())
        out.mkdir(parents=True, exist_ok=True)
        saved = p.cell.result.save(out / "calibrated.yaml")
        (out / "calibration_report.txt").write_text(p.cell.report.text() + "\n")
        print(f"  wrote {saved}, {out / 'calibration_report.txt'}")
    print(f"  bench robot time {p.robot_time:.1f} s; the robot stays powered and goes onto the passive arm", flush=True)
    return p


def cmd_calibrate(args) -> int:
    """The robot as built on the simulator (controllers.scenarios.calibration_cell): a plant with build
    errors (or the nominal one) powered up with random encoder counts, homed on its end stops, calibrated with
    the rendered camera; writes the calibrated design, the report and a plot, prints the accuracy before and
    after on held-out poses and the times."""
    import json

    from controllers.scenarios.calibration_cell import run_cell
    d = _design(args.design)
    out = Path(args.out)
    plant = ("the nominal plant" if args.build_errors is None else
             f"a plant built with errors (seed {args.build_errors}: positions 0.5 mm, axes 0.3 deg, crank phases "
             "0.5 deg)")
    print(f"urs6 calibrate: design {d.name!r}, {plant}, random power-up counts (seed {args.seed}); the vision "
          "scene's camera rendered and the marker detected (simulated)", flush=True)
    opts = {}
    if args.poses is not None:
        opts["n_poses"] = args.poses
    if args.frames is not None:
        opts["frames"] = args.frames
    if args.holdout is not None:
        opts["n_holdout"] = args.holdout
    run = run_cell(d, args.build_errors, seed=args.seed, n_accuracy=args.accuracy_poses, progress=True,
                   calibration_options=opts)
    res = run.result
    path_design = res.save(out / "calibrated.yaml")
    (out / "report.txt").write_text(run.report.text() + "\n")
    info = run.report.to_dict()
    info.update(build_errors=args.build_errors, seed=args.seed, zero=run.zero.tolist(),
                zero_error=run.zero_error.tolist(), homing_time=run.homing_time, wall_time=run.wall_time,
                camera_frames=run.frames, camera_detections=run.found)
    (out / "report.json").write_text(json.dumps(info, indent=1) + "\n")
    plot = _accuracy_plot(run, out / "accuracy.png")
    print(f"homing: zero counts {run.zero.tolist()} ({'exact' if not run.zero_error.any() else 'off by ' + str(run.zero_error.tolist())} "
          f"against the plant's), {run.homing_time:.2f} s of robot time")
    print(f"calibration: {res.report.fit_after.poses} identification poses, {res.report.holdout_after.poses} held out, "
          f"marker seen in {run.found} of {run.frames} frames; {res.report.n_kept} of {res.report.n_parameters} "
          f"directions identified")
    print("accuracy on held-out poses, true platform vs commanded (position control):")
    for a in (run.before[0], run.after[0], run.before[1], run.after[1]):
        print("  " + a.text())
    print(f"robot time: calibration {run.calibration_time:.1f} s (homing {run.homing_time:.1f} s); identification "
          f"{run.identification_time:.2f} s; wall time {run.wall_time:.0f} s")
    print(f"wrote {path_design}, {out / 'report.txt'}, {out / 'report.json'}, {plot}")
    print(f"regenerate the robot description from it: urs6 urdf --design {path_design} --out DIR")
    return 0


def cmd_kinematics(args) -> int:
    """IKP along a circle in the target workspace, DKP back from the angles
    warm-started from the previous tick, and the singularity margins."""
    from urs6_pin.model import kinematics as kin
    d = _design(args.design)
    print(f"design {d.name!r} from {d.source}; moving mass {d.moving_mass * 1e3:.0f} g")
    n, T = 1000, 1.0          # 1 kHz for one second
    t = np.arange(n) * (T / n)
    home = d.home
    radius = 0.05
    p = home.translation + radius * np.column_stack([np.cos(2 * np.pi * t), np.sin(2 * np.pi * t), 0 * t])
    tilt = np.radians(20.0) * np.sin(2 * np.pi * t)
    R = np.array([home.rotation @ pin.exp3(np.array([tl, 0.0, 0.0])) for tl in tilt])
    theta = kin.inverse_kinematics_batch(d, R, p)
    pose = kin.forward_kinematics(d, theta[0])          # cold start from home
    solver = kin.DKPSolver(d)
    err, tick = 0.0, []
    sig, kmin = [], []
    for i in range(n):
        t0 = time.perf_counter()
        pose = solver.solve(theta[i], pose)
        tick.append(time.perf_counter() - t0)
        err = max(err, float(np.abs(pose.translation - p[i]).max()))
        m = kin.singularity_measures(d, pose, theta[i])
        sig.append(m.sigma_min)
        kmin.append(m.k_min)
    print(f"circle of radius {radius * 100:.0f} cm with +-20 deg tilt, {n} ticks at 1 kHz")
    print(f"  motor range used: {np.degrees(theta.min()):.1f} .. {np.degrees(theta.max()):.1f} deg")
    print(f"  DKP from encoders: worst position error {err:.2e} m, median {np.median(tick) * 1e6:.1f} us per tick")
    print(f"  smallest sigma(J dimensionless) {min(sig):.3f}, smallest |K_ii|/(b h) {min(kmin):.3f}")
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
        ax[0].plot(t, np.degrees(theta))
        ax[0].set_ylabel("theta_i (deg)")
        ax[0].legend([f"leg {i + 1}" for i in range(6)], ncol=3, fontsize=8)
        ax[0].set_title(f"{d.name}: circle of radius {radius * 100:.0f} cm with +-20 deg tilt at 1 kHz\n"
                        "motor angles (IKP) and singularity margins along it", fontsize=10)
        ax[1].plot(t, sig, label="sigma_min(J), dimensionless J")
        ax[1].plot(t, kmin, label="min |K_ii|/(b h)")
        ax[1].set_xlabel("t (s)")
        ax[1].set_ylabel("margin (dimensionless)")
        ax[1].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=100)
        print(f"  plot saved to {args.plot}")
    return 0


def cmd_loads(args) -> int:
    """The paper's figure 6 for our design: motor torques that hold a load on
    the effector along a vertical displacement, and the gravity torques of the
    moving parts themselves (Pinocchio model) along the same path."""
    from urs6_pin.dynamics.reference import MotorDynamics
    from urs6_pin.model.statics import AXIS_DIRECTIONS, load_torques_along_vertical
    d = _design(args.design)
    z, tau = load_torques_along_vertical(d, args.load, args.span)
    dyn = MotorDynamics(d)
    print(f"{args.load:g} N on the effector at P, P moving {-args.span * 100:g} .. {args.span * 100:g} cm along z "
          f"from home (paper, fig. 6: 3 N in -X, worst torque 'a little more than 0.1 Nm')")
    print("  load dir   worst |tau| (Nm)   at z (cm)   leg   | own weight, gravity along dir: worst |tau| (Nm)")
    g_worst = {}
    for name, t in tau.items():
        k = np.unravel_index(np.argmax(np.abs(t)), t.shape)
        gvec = STANDARD_GRAVITY * np.array(AXIS_DIRECTIONS[name], dtype=float)
        g = np.array([dyn.gravity_torques(dyn.clm.q_from_pose(pin.SE3(d.home.rotation, d.home.translation
                                                                        + [0, 0, zi])), gvec) for zi in z])
        g_worst[name] = np.abs(g).max()
        print(f"  {name:>8}   {np.abs(t).max():16.4f}   {z[k[0]] * 100:9.1f}   {k[1] + 1:3d}   | {g_worst[name]:.4f}")
    if args.plot:
        from urs6_pin.analysis.figures import load_torques
        load_torques(d, args.plot, args.load, args.span)
        print(f"plot saved to {args.plot}")
    return 0


def _write_generated(d: Design, out) -> list:
    """The URDF, closures and MuJoCo twin of ``d`` into folder ``out``; their paths."""
    from urs6_pin.description.mjcf import MJCF_NAME, write_mjcf
    from urs6_pin.description.urdf import write_robot_description
    return list(write_robot_description(d, out)) + [write_mjcf(d, Path(out) / MJCF_NAME)]


def cmd_urdf(args) -> int:
    for f in _write_generated(_design(args.design), args.out or ROBOT_DESCRIPTION):
        print(f"wrote {f}")
    return 0


def cmd_check_design(args) -> int:
    from urs6_pin.model.kinematics import singularity_measures
    d = _design(args.file)
    m = singularity_measures(d, d.home)
    print(f"{d.source}: valid.  moving mass {d.moving_mass * 1e3:.0f} g; proximal {d.b_length.mean() * 1e3:.1f} mm,"
          f" distal {d.h.mean() * 1e3:.1f} mm; at home sigma_min {m.sigma_min:.3f}, min |K_ii|/(b h) {m.k_min:.3f}")
    return 0


def _print_verification(v) -> None:
    t = v.settings["targets"]
    print(f"  12 cm sphere at home orientation: {100 * v.home_useful_fraction:.2f} % of grid points useful "
          f"(coal checked: {v.settings['coal']}, {v.interference_points} in interference), connected: {v.home_connected}")
    if v.home_useful_fraction < 1:
        print("    failing criteria (share of grid points): " +
              ", ".join(f"{k} {100 * f:.2f} %" for k, f in v.home_failing.items() if f > 0))
    o = v.orientation
    st = o["settings"]
    print(f"  tilt +-{np.degrees(t['tilt']):.0f} deg and torsion +-{np.degrees(t['torsion']):.0f} deg hold throughout "
          f"a sphere of {200 * v.orientation_radius:.1f} cm diameter"
          + (" with interference counted" if o["interference"] else " (interference not counted)")
          + f", {200 * o['kinematic_radius']:.1f} cm without (target {200 * t['orientation_radius']:.0f} cm, "
          f"goal {200 * t['goal_radius']:.0f} cm)")
    print(f"    shells: {st['radial_resolution'] * 1e3:.1f} mm radial resolution, "
          f"points {st['point_spacing'] * 1e3:.0f} mm "
          f"apart, {st['n_orientations']} orientations ({st['n_azimuth']} azimuths x {st['n_tilt']} tilts x "
          f"{st['n_torsion']} torsions + home); {o['shells']} shells, {o['poses']} poses, {o['coal_poses']} with coal")
    if o["binding"] is not None:
        from urs6_pin.analysis.workspace import ShellFailure
        b = o["binding"]
        print(f"    binds at {200 * o['failing_radius']:.2f} cm: "
              + ShellFailure(**{**b, "position": np.array(b["position"]), "offset": np.array(b["offset"])}).describe())
    print(f"    over the {200 * t['goal_radius']:.0f} cm sphere, poses of the set failing: " +
          ", ".join(f"{k} {100 * f:.2f} %" for k, f in v.orientation_failing.items()))
    print(f"  guaranteed over the 12 cm sphere at home orientation: {v.min_force:.2f} N and {v.min_moment:.3f} Nm "
          f"in every direction (target {t['force']:.0f} N)")
    print("  targets: " + ", ".join(f"{k} {'met' if ok else 'NOT met'}" for k, ok in v.met.items()))


def cmd_workspace(args) -> int:
    """The paper's figures 3, 4, 6, 7, the orientation-workspace and force
    maps, and the design's targets (synthesis.verify_design)."""
    import math

    from urs6_pin.analysis.figures import all_figures
    from urs6_pin.analysis.synthesis import verify_design
    d = _design(args.design)
    out = Path(args.out)
    t0 = time.perf_counter()
    paths = all_figures(d, out, math.radians(args.torsion), coal=not args.no_coal)
    print(f"{len(paths)} figures in {time.perf_counter() - t0:.1f} s:")
    for p in paths.values():
        print(f"  {p}")
    print(f"targets of {d.source}:")
    t0 = time.perf_counter()
    ver = verify_design(d, coal=not args.no_coal, progress=True)
    _print_verification(ver)
    print(f"  checked in {time.perf_counter() - t0:.0f} s")
    return 0


def cmd_design(args) -> int:
    """Design synthesis: CMA-ES over the geometry, candidates evaluated in a
    local process pool or on a Dask cluster; writes design.yaml and a report,
    checks the result with the full tools and draws its figures."""
    import json

    from urs6_pin.analysis import synthesis as syn
    from urs6_pin.analysis.figures import all_figures
    template = _design(args.template)
    start, symmetric = None, True
    if args.free_legs:
        try:
            rep = json.loads(Path(args.free_legs).read_text())
            rep["settings"]["symmetric"], rep["x"]
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise CommandError(f"--free-legs {args.free_legs}: not a report.json of urs6 design "
                               f"({type(e).__name__}: {e})") from None
        if not rep["settings"]["symmetric"]:
            start = np.array(rep["x"])
        else:
            from urs6_pin.analysis.geometry import SymmetricGeometry
            start = SymmetricGeometry.from_vector(rep["x"]).legs().to_vector()
        symmetric = False
    targets = syn.Targets(force=args.force, max_height=args.max_height)
    problem = syn.Problem(template, symmetric=symmetric, targets=targets, seed=args.seed, n_samples=args.samples,
                          start=start)
    if args.scheduler:
        ev = syn.DaskEvaluator(problem, args.scheduler, timeout=args.connect_timeout)
        where = f"Dask cluster at {args.scheduler}"
    elif args.workers == 1:
        ev, where = syn.SerialEvaluator(problem), "this process"
    else:
        ev = syn.ProcessEvaluator(problem, args.workers)
        where = f"a pool of {ev.workers} processes"
    print(f"design synthesis, seed {args.seed}, {problem.dimension} parameters, up to {args.evaluations} "
          f"evaluations on {where}")
    t0 = time.perf_counter()
    try:
        res = syn.synthesise(problem, max_evaluations=args.evaluations, restarts=args.restarts, evaluator=ev,
                             sigma0=args.sigma0)
    finally:
        ev.close()
    print(f"  {res.evaluations} evaluations in {time.perf_counter() - t0:.0f} s, cost {res.metrics['cost']:.4f}")
    design = problem.design(res.x, name=args.name, dense=True)
    print("checking the result with the full tools (grids, coal):")
    ver = syn.verify_design(design, problem.targets, progress=True, coal=not args.no_coal)
    _print_verification(ver)
    command = "urs6 design " + " ".join(args.argv)
    paths = syn.write_outputs(res, problem, args.out, name=args.name, verification=ver, command=command,
                              design=design)
    all_figures(load_design(paths["design"]), Path(args.out) / "figures", coal=not args.no_coal)
    print(f"wrote {paths['design']}, {paths['md']}, {paths['json']} and figures/")
    if args.install:
        import shutil
        target = ROBOT_DESCRIPTION / "urs6.yaml"
        shutil.copy(paths["design"], target)
        _write_generated(load_design(target), ROBOT_DESCRIPTION)
        print(f"installed as {target} (URDF, closures and MJCF regenerated)")
    return 0


def main(argv=None) -> int:
    ap = _Parser(prog="urs6", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    design_help = "design YAML file (default: the shipped robot_description/urs6.yaml)"
    p = sub.add_parser("demo", help="the main job: operator, vision-guided approach, RCC insertion (simulated)")
    p.add_argument("--seed", type=int, default=0, help="seed of the camera noise and the search (default 0)")
    p.add_argument("--no-viewer", action="store_true", help="no meshcat server (headless runs); the replay is "
                   "still written")
    p.add_argument("--out", type=_output_dir, default="demo-output",
                   help="folder for the plots, the replay and the summary (default: demo-output/)")
    p.add_argument("--plot", type=_output_file, help="also copy the marker-error plot (PNG) to this file")
    p.add_argument("--design", type=_existing_file, help=design_help)
    p.add_argument("--build-errors", type=_nonnegative_int, metavar="SEED",
                   help="the robot as built: the plant built with errors of this seed (positions 0.5 mm, axes 0.3 "
                   "deg, crank phases 0.5 deg), its encoders powered up anywhere; it is homed and calibrated in the "
                   "calibration cell first (as urs6 calibrate), then the scenario runs with the calibrated design")
    p.add_argument("--no-calibration", action="store_true",
                   help="with --build-errors: home only, and run the scenario with the nominal design")
    p.set_defaults(func=cmd_demo)
    p = sub.add_parser("calibrate", help="the robot as built (simulated): homing, calibration with the camera, "
                       "accuracy before and after")
    p.add_argument("--build-errors", type=_nonnegative_int, metavar="SEED",
                   help="build the plant with errors of this seed (default: the nominal plant)")
    p.add_argument("--design", type=_existing_file, help=design_help + "; the nominal design calibrated")
    p.add_argument("--out", type=_output_dir, default="calibration-output",
                   help="folder for calibrated.yaml, report.txt, report.json, accuracy.png "
                   "(default: calibration-output/)")
    p.add_argument("--seed", type=_nonnegative_int, default=0,
                   help="seed of the power-up counts and the camera noise (default 0)")
    p.add_argument("--poses", type=_int_at_least(20), help="identification poses (default: calibrate's, 150)")
    p.add_argument("--frames", type=_positive_int, help="camera frames a pose (default: calibrate's, 4)")
    p.add_argument("--holdout", type=_nonnegative_int, help="held-out poses of the calibration's own validation "
                   "(default 10)")
    p.add_argument("--accuracy-poses", type=_positive_int, default=12,
                   help="held-out poses of the accuracy before and after (default 12)")
    p.set_defaults(func=cmd_calibrate)
    p = sub.add_parser("kinematics", help="kinematics demo on a circle (IKP, warm DKP, singularity margins)")
    p.add_argument("--design", type=_existing_file, help=design_help)
    p.add_argument("--plot", type=_output_file, help="save a plot (PNG) of joint angles and margins")
    p.set_defaults(func=cmd_kinematics)
    p = sub.add_parser("loads", help="the paper's figure 6: torques for a load on the effector")
    p.add_argument("--design", type=_existing_file, help=design_help)
    p.add_argument("--load", type=_positive_float, default=3.0, help="N (default 3, the paper's)")
    p.add_argument("--span", type=_positive_float, default=0.06, help="half range of the vertical displacement, m")
    p.add_argument("--plot", type=_output_file, help="save the -X curves (PNG)")
    p.set_defaults(func=cmd_loads)
    p = sub.add_parser("urdf", help="regenerate robot_description/urs6.urdf, urs6_closures.yaml and urs6.xml")
    p.add_argument("--design", type=_existing_file, help=design_help)
    p.add_argument("--out", type=_output_dir, help="output folder (default: robot_description/)")
    p.set_defaults(func=cmd_urdf)
    p = sub.add_parser("check-design", help="validate a design file")
    p.add_argument("file", nargs="?", type=_existing_file, metavar="FILE",
                   help="design YAML file to check (default: the shipped one)")
    p.set_defaults(func=cmd_check_design)
    p = sub.add_parser("workspace", help="workspace, singularity and force figures; the design's targets")
    p.add_argument("--design", type=_existing_file, help=design_help)
    p.add_argument("--out", type=_output_dir, default="workspace-figures",
                   help="output folder (default: workspace-figures/)")
    p.add_argument("--torsion", type=float, default=80.0, help="torsion of figures 3, 4, 7, deg (paper: 80)")
    p.add_argument("--no-coal", action="store_true", help="skip the coal interference check of the targets")
    p.set_defaults(func=cmd_workspace)
    p = sub.add_parser("design", help="design synthesis: optimise the geometry (CMA-ES)")
    p.add_argument("--template", type=_existing_file,
                   help="design whose masses, motors and limits are kept (default: shipped)")
    p.add_argument("--seed", type=int, default=0, help="seed of the pose samples and of CMA-ES (default 0)")
    p.add_argument("--evaluations", type=_positive_int, default=6000, help="budget of candidate evaluations")
    p.add_argument("--restarts", type=_nonnegative_int, default=3, help="IPOP restarts within the budget")
    p.add_argument("--samples", type=_positive_int, default=3000, help="pose samples per candidate")
    p.add_argument("--sigma0", type=_positive_float, default=0.25,
                   help="initial CMA step, share of each parameter's range (halved for the run from a start point)")
    p.add_argument("--workers", type=_positive_int, default=None,
                   help="local processes (default: CPUs; 1: no pool)")
    p.add_argument("--scheduler", help="Dask scheduler address, e.g. tcp://127.0.0.1:8786 (instead of the pool)")
    p.add_argument("--connect-timeout", type=_positive_float, default=10.0,
                   help="seconds to wait for the Dask scheduler (default 10)")
    p.add_argument("--free-legs", metavar="REPORT", type=_existing_file,
                   help="free per-leg search started from a report.json")
    p.add_argument("--force", type=_positive_float, default=10.0, help="force target, N in every direction (default 10)")
    p.add_argument("--max-height", type=_positive_float, default=0.50, help="home height beyond which size costs, m")
    p.add_argument("--name", default="urs6-synthesised", help="name written in the design file")
    p.add_argument("--out", type=_output_dir, default="synthesis", help="output folder (default: synthesis/)")
    p.add_argument("--install", action="store_true", help="also install the result as the shipped design")
    p.add_argument("--no-coal", action="store_true", help="check the result without coal (interference not counted)")
    p.set_defaults(func=cmd_design)
    args = ap.parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)[1:]
    try:
        return args.func(args)
    except Urs6Error as e:
        kind = "error" if isinstance(e, CommandError) else type(e).__name__
        print(f"urs6 {args.cmd}: {kind}: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
