"""Regenerate docs/replay.png, the README's picture of a replay, with headless Chromium.

    python docs/make_screenshot.py            # needs chromium-headless-shell (or chromium)

A short scripted run (no simulator): the platform circles 3 cm about home
under the hole block, its tool tilting towards the hole, with the target
frame, the desired path, a force arrow and the vision camera's frustum; the
replay page is saved beside the picture's temporary folder and rendered at
t = 0.8 s (``replay.html#t=0.8``).
"""
from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np
import pinocchio as pin

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import urs6_pin as u  # noqa: E402
from urs6_pin.sim.contact import HoleBlock  # noqa: E402
from urs6_pin.viz.browser import screenshot  # noqa: E402
from urs6_pin.viz.viewer import ReplayRecorder, RobotViewer  # noqa: E402

OUT = ROOT / "docs" / "replay.png"


def main() -> int:
    d = u.Design.default()
    home = d.home.translation
    down = pin.rpy.rpyToMatrix(np.pi, 0.0, 0.0)                     # hole axis out of the block, towards the tool
    block = HoleBlock(pin.SE3(down, home + [0.0, 0.0, d.shapes.tool_length + 0.03]))
    circle = lambda t: home + 0.03 * np.array([np.cos(np.pi * t), np.sin(np.pi * t), 0.0])   # noqa: E731
    with RobotViewer(d, server=False) as view:
        view.show_block(block)
        view.show_path("desired", np.array([circle(t) for t in np.linspace(0, 2, 81)]), color=0x1F77B4)
        view.show_frame("target", pin.SE3(np.eye(3), circle(0.8)), scale=0.05)
        view.show_arrow("force", home, [0, 0, 1], color=0xD62728, scale=0.01)
        cam_pose = pin.SE3(np.column_stack([[0, -1, 0], [0, 0, -1], [1, 0, 0]]),      # looking along +x_B at the marker
                           (d.home * d.marker.pose).translation - [0.55, 0.0, 0.0])
        view.show_camera("camera", cam_pose, fov=(60, 45), depth=0.12)
        view.set_camera((-1.1, -1.1, 0.85), (-0.24, 0.0, 0.3), fov=37)
        rec = ReplayRecorder(view, fps=30)
        for k in range(61):
            t = k / 30
            pose = pin.SE3(pin.rpy.rpyToMatrix(0.12 * np.sin(np.pi * t), -0.12 * np.cos(np.pi * t), 0.0), circle(t))
            rec.frame(t, pose=pose, arrows={"force": (pose.translation, [0.0, 0.0, 4.0 + 2.0 * np.sin(np.pi * t)])})
        with tempfile.TemporaryDirectory() as tmp:
            html = rec.save_html(Path(tmp) / "replay.html")
            screenshot(html, OUT, size=(720, 540), fragment="t=0.8")
    print(f"wrote {OUT} ({OUT.stat().st_size / 1024:.0f} kB)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
