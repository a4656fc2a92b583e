"""What every example shares: its command line, the viewer (live on
127.0.0.1, or a replay HTML with --no-viewer), and writing its outputs.

    python examples/<name>.py [--no-viewer] [--out DIR] [--quick]

By default an example serves the live meshcat view on 127.0.0.1 (the URL is
printed), plays its run there, and waits for Enter before it stops the
server (when stdin is not a terminal it stops at once).  ``--no-viewer``
serves nothing: the run is written as ``<out>/<name>.html`` (a replay that
plays in any browser, no server), beside the example's PNG plots.  The
replays are :func:`urs6_pin.viz.viewer.record_run`'s.
``--quick`` shortens the runs (the test suite runs every example so).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib
import numpy as np

from urs6_pin.viz.viewer import ReplayRecorder, RobotViewer

matplotlib.use("Agg")


def parse_args(description: str, name: str, **extra):
    """The common options, plus ``extra`` (option -> dict of add_argument kwargs)."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--no-viewer", action="store_true", help="no live view: write the HTML replay and the plots")
    ap.add_argument("--out", default=f"example-output/{name}", help="folder for the replay and plots")
    ap.add_argument("--quick", action="store_true", help="short runs (a smoke test)")
    for opt, kw in extra.items():
        ap.add_argument(opt, **kw)
    args = ap.parse_args()
    args.out = Path(args.out)
    args.out.mkdir(parents=True, exist_ok=True)
    args.name = name
    return args


def open_view(args, design) -> RobotViewer:
    """The live viewer (127.0.0.1), or a server-less one for the replay file."""
    view = RobotViewer(design, server=not args.no_viewer)
    if view.url:
        print(f"meshcat view: {view.url}")
    return view


def finish(args, view: RobotViewer, rec: ReplayRecorder, figures: dict) -> None:
    """Save the figures (name -> matplotlib Figure) as PNG; then either write
    the replay (--no-viewer) or play it live and wait for Enter; stop the viewer."""
    import matplotlib.pyplot as plt
    for fname, fig in figures.items():
        path = args.out / f"{fname}.png"
        fig.savefig(path, dpi=100)
        plt.close(fig)
        print(f"wrote {path}")
    try:
        if args.no_viewer:
            print(f"wrote {rec.save_html(args.out / f'{args.name}.html')} (open it in a browser)")
        else:
            rec.play()
            if sys.stdin.isatty():
                input("playing in the meshcat view; press Enter to stop the server ")
    finally:
        view.close()


def path_points(poses) -> np.ndarray:
    """(N, 3) positions of a sequence of 4x4 poses."""
    return np.asarray(poses)[:, :3, 3]
