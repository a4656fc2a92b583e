"""The paper's analysis figures for a design, saved as image files
(matplotlib, headless): figure 3 (position workspace at a prescribed
torsion), figure 4 (sign of det J over a slice, with the singularity locus),
figure 6 (motor torques along a vertical displacement with a load on the
effector), figure 7 (force ratio in X over the same slice), and maps of the
orientation workspace (tilt and torsion ranges), of where and why the
tilt/torsion set fails, and of the guaranteed force.

Slices are vertical planes through home (normal Y by default), positions in
cm relative to home in the figures; every function returns the path written.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from urs6_pin.analysis import workspace as ws
from urs6_pin.model.design import Design
from urs6_pin.rotations import tilt_torsion_to_rotation

DPI = 100        # the figures shipped with the repository stay small

__all__ = ["workspace_3d", "det_sign_slice", "load_torques", "force_ratio_slice", "orientation_map",
           "orientation_failures", "force_map", "all_figures"]


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _torsion_rotation(design: Design, torsion: float) -> np.ndarray:
    return design.home.rotation @ tilt_torsion_to_rotation(0.0, 0.0, torsion)


def workspace_3d(design: Design, path, torsion: float = math.radians(80), half_width: float = 0.15,
                 spacing: float = 0.005) -> Path:
    """Figure 3: boundary points of the reachable positions (eq. 25, all
    legs) at the orientation ``torsion`` (rad) from home, coloured by whether
    they are useful (classify: limits and regularity) or only reachable."""
    plt = _plt()
    P, _, shape = ws.ball_grid(design, half_width, spacing)
    c = ws.classify(design, _torsion_rotation(design, torsion), P)
    reach = c.reachable.reshape(shape)
    useful = ws.useful_region(c.ok, shape)

    def boundary(mask):                      # points of the set with a 6-neighbour outside it
        inner = mask.copy()
        for ax in range(3):
            inner &= np.roll(mask, 1, ax) & np.roll(mask, -1, ax)
        return (mask & ~inner).ravel()

    rel = (P - design.home.translation) * 100
    fig = plt.figure(figsize=(6.4, 5.6))
    ax = fig.add_subplot(projection="3d")
    ax.scatter(*rel[boundary(reach)].T, s=3, c="tab:blue", alpha=0.35, depthshade=False, linewidths=0,
               label="boundary of the reachable set")
    ax.scatter(*rel[boundary(useful)].T, s=5, c="tab:orange", alpha=0.9, depthshade=False, linewidths=0,
               label="boundary of the useful region around home")
    ax.set_xlabel("x (cm)"), ax.set_ylabel("y (cm)"), ax.set_zlabel("z (cm)")
    ax.set_title(f"workspace boundary at {math.degrees(torsion):.0f} deg torsion (paper fig. 3)\n"
                 f"{reach.sum() * (spacing * 100) ** 3:.0f} cm^3 reachable, {useful.sum() * (spacing * 100) ** 3:.0f}"
                 " cm^3 useful (connected to home)")
    ax.legend(loc="upper left", fontsize=8, markerscale=3)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return Path(path)


def _slice(design, torsion, half_width, spacing, normal):
    P, U, V, plane = ws.plane_slice(design, normal, half_width, spacing)
    R = _torsion_rotation(design, torsion)
    return P, U, V, plane, R


def det_sign_slice(design: Design, path, torsion: float = math.radians(80), half_width: float = 0.12,
                   spacing: float = 0.002, normal: str = "y") -> Path:
    """Figure 4: sign of det J over a plane slice through home at ``torsion``
    (yellow positive, blue negative, white out of reach), the singularity
    locus det J = 0 in black, and the home sign's useful region outlined."""
    plt = _plt()
    P, U, V, plane, R = _slice(design, torsion, half_width, spacing, normal)
    m = ws.pose_measures(design, R, P)
    c = ws.classify(design, R, P)
    reach = (m.reach_margin >= 0).reshape(U.shape)
    sgn = np.where(reach, np.sign(m.det_J).reshape(U.shape), np.nan)
    fig, ax = plt.subplots(figsize=(6.5, 5.5))
    from matplotlib.colors import ListedColormap
    ax.pcolormesh(U * 100, V * 100, sgn, cmap=ListedColormap(["#3b5bdb", "#ffd43b"]), vmin=-1, vmax=1,
                  shading="auto")
    det = np.where(reach, m.det_J.reshape(U.shape), np.nan)
    crossed = bool(np.nanmin(det) < 0 < np.nanmax(det))
    if crossed:
        ax.contour(U * 100, V * 100, det, levels=[0.0], colors="k", linewidths=1.5)
    ax.contour(U * 100, V * 100, c.ok.reshape(U.shape).astype(float), levels=[0.5], colors="tab:red",
               linewidths=1, linestyles="--")
    names = "xyz"
    ax.set_xlabel(f"{names[plane[0]]} - home (cm)"), ax.set_ylabel(f"{names[plane[1]]} - home (cm)")
    ax.set_title(f"sign of det J at {math.degrees(torsion):.0f} deg torsion (paper fig. 4)\n"
                 + ("yellow > 0, blue < 0, black: det J = 0" if crossed else
                    "det J keeps one sign: no singularity locus in this slice")
                 + ", red dashed: useful region", fontsize=9)
    ax.set_aspect("equal")
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return Path(path)


def load_torques(design: Design, path, load: float = 3.0, span: float = 0.06) -> Path:
    """Figure 6: the motor torques that hold ``load`` N on the effector in -X
    along a vertical displacement of the platform (home orientation)."""
    from urs6_pin.model.statics import load_torques_along_vertical
    plt = _plt()
    z, tau = load_torques_along_vertical(design, load, span, directions={"-X": (-1, 0, 0)})
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(z * 100, tau["-X"])
    ax.set_xlabel("vertical displacement of P from home (cm)")
    ax.set_ylabel("motor torque (Nm)")
    ax.set_title(f"{load:g} N on the effector in -X (paper fig. 6): worst {np.abs(tau['-X']).max():.3f} Nm")
    ax.legend([f"motor {i + 1}" for i in range(6)], ncol=3, fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return Path(path)


def force_ratio_slice(design: Design, path, torsion: float = math.radians(80), direction=(1, 0, 0, 0, 0, 0),
                      half_width: float = 0.12, spacing: float = 0.002, normal: str = "y") -> Path:
    """Figure 7: contours of the force ratio (eqs. 31-32, N per Nm of the
    most loaded motor) in ``direction`` over the slice of figure 4."""
    from urs6_pin.analysis.force import force_ratio_batch
    plt = _plt()
    P, U, V, plane, R = _slice(design, torsion, half_width, spacing, normal)
    c = ws.classify(design, R, P)
    ratio = np.full(len(P), np.nan)
    idx = np.flatnonzero(c.reachable)
    if len(idx):
        ratio[idx] = force_ratio_batch(design, np.broadcast_to(R, (len(idx), 3, 3)), P[idx], direction)
    Z = ratio.reshape(U.shape)
    fig, ax = plt.subplots(figsize=(6.5, 5.5))
    top = np.nanpercentile(Z, 98) if np.isfinite(Z).any() else 1.0
    cs = ax.contourf(U * 100, V * 100, np.minimum(Z, top), levels=20, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="force ratio (N per Nm)")
    names = "xyz"
    ax.set_xlabel(f"{names[plane[0]]} - home (cm)"), ax.set_ylabel(f"{names[plane[1]]} - home (cm)")
    ax.set_title(f"force ratio along {list(direction)}\nat {math.degrees(torsion):.0f} deg torsion (paper fig. 7)")
    ax.set_aspect("equal")
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return Path(path)


def orientation_map(design: Design, path, half_width: float = 0.07, spacing: float = 0.005, normal: str = "y",
                    tilt_target: float = math.radians(30), torsion_target: float = math.radians(60),
                    progress: bool = False) -> tuple[Path, ws.OrientationRange]:
    """The orientation workspace over a slice through home: the tilt reached
    at every azimuth and the torsion range (the smaller of its two sides),
    with the target contours and the 12 cm sphere."""
    plt = _plt()
    P, U, V, plane = ws.plane_slice(design, normal, half_width, spacing)
    rng = ws.orientation_ranges(design, P, progress=progress)
    tilt = np.degrees(rng.tilt).reshape(U.shape)
    tors = np.degrees(np.minimum(-rng.torsion_min, rng.torsion_max)).reshape(U.shape)
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.8))
    names = "xyz"
    for ax, Z, title, target in ((axs[0], tilt, "tilt at every azimuth (deg)", tilt_target),
                                 (axs[1], tors, "torsion range, smaller side (deg)", torsion_target)):
        cs = ax.contourf(U * 100, V * 100, Z, levels=20, cmap="magma")
        fig.colorbar(cs, ax=ax)
        if Z.min() < math.degrees(target) < Z.max():
            ax.contour(U * 100, V * 100, Z, levels=[math.degrees(target)], colors="c", linewidths=1.5)
        t = np.linspace(0, 2 * np.pi, 200)
        ax.plot(6 * np.cos(t), 6 * np.sin(t), "w--", lw=1)
        ax.set_title(f"{title}\ncyan: {math.degrees(target):.0f} deg, white dashed: 12 cm sphere", fontsize=9)
        ax.set_xlabel(f"{names[plane[0]]} - home (cm)"), ax.set_ylabel(f"{names[plane[1]]} - home (cm)")
        ax.set_aspect("equal")
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return Path(path), rng


def force_map(design: Design, path, half_width: float = 0.07, spacing: float = 0.002, normal: str = "y",
              target: float = 10.0) -> Path:
    """Guaranteed force (N) and moment (Nm) in every direction, motors at
    their continuous torque, over a slice at the home orientation."""
    plt = _plt()
    P, U, V, plane = ws.plane_slice(design, normal, half_width, spacing)
    m = ws.pose_measures(design, design.home.rotation, P)
    reach = m.reach_margin >= 0
    fig, axs = plt.subplots(1, 2, figsize=(10.5, 5.4), layout="constrained")
    names = "xyz"
    for ax, val, title in ((axs[0], m.force, "guaranteed force (N)"), (axs[1], m.moment, "guaranteed moment (Nm)")):
        Z = np.where(reach, val, np.nan).reshape(U.shape)
        cs = ax.contourf(U * 100, V * 100, Z, levels=20, cmap="viridis")
        fig.colorbar(cs, ax=ax)
        note = ""
        if ax is axs[0]:
            if np.nanmin(Z) < target < np.nanmax(Z):
                ax.contour(U * 100, V * 100, Z, levels=[target], colors="r", linewidths=1.5)
                note = f"\nred: the {target:g} N contour"
            else:
                side = "above" if np.nanmin(Z) >= target else "below"
                note = f"\nevery value {side} {target:g} N: no {target:g} N contour"
        t = np.linspace(0, 2 * np.pi, 200)
        ax.plot(6 * np.cos(t), 6 * np.sin(t), "w--", lw=1)
        ax.set_title(title + note, fontsize=9)
        ax.set_xlabel(f"{names[plane[0]]} - home (cm)"), ax.set_ylabel(f"{names[plane[1]]} - home (cm)")
        ax.set_aspect("equal")
    fig.suptitle(f"in every direction, motors at {design.motor.continuous_torque:g} Nm, home orientation, slice "
                 f"{normal} = home; white dashed: the 12 cm sphere", fontsize=10)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return Path(path)


def orientation_failures(design: Design, path, radius: float = 0.06, tilt: float = math.radians(30),
                         torsion: float = math.radians(60), spacing: float = 0.01, interference: bool = True) -> Path:
    """Where and why the orientation set (tilt <= ``tilt`` at any azimuth,
    |torsion| <= ``torsion``, workspace.tilt_torsion_set) fails inside the
    ball of ``radius``: the grid positions with a failing pose, coloured by
    the first criterion that fails (reach, motor range, elbow, cone,
    regularity, then interference, coal, on the poses that pass the others;
    without ``interference`` that one is left out), and the share of the
    set's poses failing each criterion."""
    plt = _plt()
    P, inside, _ = ws.ball_grid(design, radius, spacing)
    P = P[inside]
    rot = design.home.rotation @ ws.tilt_torsion_set(tilt, torsion)
    m = len(rot)
    Rs, Ps = np.tile(rot, (len(P), 1, 1)), np.repeat(P, m, axis=0)
    c = ws.classify(design, Rs, Ps)
    names = ["reachable", "theta_ok", "elbow_ok", "cone_ok", "regular", "interference"]
    labels = ["out of reach", "motor range", "elbow", "ball-joint cone", "singularity margin", "interference (coal)"]
    reach = c.reachable.reshape(len(P), m)
    collide = np.zeros(len(Ps), dtype=bool)
    if interference:
        idx = np.flatnonzero(c.ok)                 # interference where the set is otherwise useful
        collide[idx] = ~ws.interference_free(design, Rs[idx], Ps[idx], screen=1e-3)
    else:
        names, labels = names[:-1], labels[:-1]
    fail = np.stack([~reach] + [~getattr(c, k).reshape(len(P), m) & reach for k in names[1:5]]
                    + ([collide.reshape(len(P), m)] if interference else []))                         # (6, N, m)
    first = np.full(len(P), -1)
    for k in range(len(names) - 1, -1, -1):                                       # the first in the list wins
        first[fail[k].any(1)] = k
    rel = (P - design.home.translation) * 100
    fig = plt.figure(figsize=(11, 4.8))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    colours = ["tab:red", "tab:purple", "tab:orange", "tab:blue", "k", "tab:green"][:len(names)]
    ax.scatter(*rel[first < 0].T, s=1, c="0.8", alpha=0.15, label="the whole set holds")
    for k in range(len(names)):
        sel = first == k
        if sel.any():
            ax.scatter(*rel[sel].T, s=12, c=colours[k], label=labels[k])
    ax.set_xlabel("x (cm)"), ax.set_ylabel("y (cm)"), ax.set_zlabel("z (cm)")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title(f"positions of the {200 * radius:.0f} cm sphere where some pose of the set fails", fontsize=9)
    ax2 = fig.add_subplot(1, 2, 2)
    share = [100 * f.mean() for f in fail]
    ax2.barh(labels, share, color=colours)
    ax2.set_xlabel("share of the set's poses failing (%)\nlimits: on the reachable poses; "
                   "interference: on the poses\nthat pass every other criterion", fontsize=9)
    dist = np.linalg.norm(rel, axis=1)
    bad = first >= 0
    ax2.set_title(f"tilt {math.degrees(tilt):.0f} / torsion {math.degrees(torsion):.0f} deg on a "
                  f"{spacing * 100:g} cm grid:\n" + (f"nearest failing point {dist[bad].min():.2f} cm from home"
                                                     if bad.any() else "holds at every point")
                  + "\n(the sphere it holds in: report.md, checked on shells)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return Path(path)


def all_figures(design: Design, out_dir, torsion: float = math.radians(80), progress: bool = True,
                coal: bool = True) -> dict:
    """Every figure of this module into ``out_dir`` (``coal``: count
    interference in the failure map); returns name -> path."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    steps = [("fig3_workspace_3d", lambda p: workspace_3d(design, p, torsion)),
             ("fig4_det_sign", lambda p: det_sign_slice(design, p, torsion)),
             ("fig6_load_torques", lambda p: load_torques(design, p)),
             ("fig7_force_ratio_x", lambda p: force_ratio_slice(design, p, torsion)),
             ("orientation_map", lambda p: orientation_map(design, p)[0]),
             ("orientation_failures", lambda p: orientation_failures(design, p, interference=coal)),
             ("force_map", lambda p: force_map(design, p))]
    it = steps
    bar = None
    if progress:
        from tqdm import tqdm
        bar = it = tqdm(steps, desc="figures", unit="figure")
    paths = {}
    for name, f in it:
        if bar is not None:
            bar.set_postfix_str(name)
        paths[name] = f(out / f"{name}.png")
    return paths
