"""Screenshots of saved pages (:mod:`urs6_pin.viz.viewer`) with a headless Chromium.

:func:`find_chromium` looks for Debian's ``chromium-headless-shell`` (``apt-get
install chromium-headless-shell``), then ``chromium``, ``chromium-browser``,
``google-chrome``; the ``URS6_CHROMIUM`` environment variable names another.
:func:`screenshot` renders a local HTML file to a PNG: software WebGL
(SwiftShader through ANGLE), no sandbox (CI containers run as root), a fresh
empty profile, background networking, component updates, sync and first-run
pages off, no network at all (every host name unresolvable, every connection
to a dead proxy: a saved page must need none), and a virtual time budget so the page's scripts and first frames
run before the picture is taken (nothing waits on the wall clock).  A
fragment (``#t=1.5``) is passed on: replays open paused at that time.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

__all__ = ["find_chromium", "screenshot", "CHROMIUM_NAMES"]

CHROMIUM_NAMES = ("chromium-headless-shell", "chromium", "chromium-browser", "google-chrome")


def find_chromium() -> str | None:
    """Path of a Chromium executable, or None."""
    env = os.environ.get("URS6_CHROMIUM")
    if env:
        return shutil.which(env) or (env if os.access(env, os.X_OK) else None)
    for name in CHROMIUM_NAMES:
        path = shutil.which(name)
        if path:
            return path
    return None


def screenshot(html, png, *, size=(800, 600), fragment: str = "", budget_ms: int = 3000,
               chromium: str | None = None, timeout: float = 120.0) -> Path:
    """Render the local page ``html`` to ``png`` (``size`` = (width, height)
    px) and return the PNG's path; ``fragment``: appended to the page's
    address after '#' (e.g. ``"t=1.5"``).  Raises RuntimeError without a
    Chromium or if it writes no picture."""
    exe = chromium or find_chromium()
    if exe is None:
        raise RuntimeError("no Chromium found: apt-get install chromium-headless-shell (or set URS6_CHROMIUM)")
    html, png = Path(html).resolve(), Path(png).resolve()
    url = html.as_uri() + (f"#{fragment}" if fragment else "")
    if png.exists():
        png.unlink()
    with tempfile.TemporaryDirectory(prefix="urs6-chromium-") as profile:
        args = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
                "--enable-unsafe-swiftshader", "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--no-first-run", "--no-default-browser-check", "--disable-extensions",
                "--hide-scrollbars", "--mute-audio", f"--user-data-dir={profile}",
                "--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=127.0.0.1:9",      # no network at all
                f"--window-size={int(size[0])},{int(size[1])}", f"--virtual-time-budget={int(budget_ms)}",
                f"--screenshot={png}", url]
        r = subprocess.run(args, capture_output=True, text=True, timeout=timeout, stdin=subprocess.DEVNULL)
    if not png.exists():
        raise RuntimeError(f"{Path(exe).name} wrote no screenshot (exit code {r.returncode}):\n{r.stderr[-2000:]}")
    return png
