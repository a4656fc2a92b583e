"""meshcat's server (zmq commands in, WebSocket and static files out) bound to
127.0.0.1 only, in a child process that ends with its parent.

meshcat's own ``meshcat.servers.zmqserver`` binds its zmq socket to the host
it is given (127.0.0.1 by default) but starts its web server with tornado's
``listen(port)``, which listens on every interface; it has no option for the
web host.  :class:`LoopbackBridge` is meshcat's ``ZMQWebSocketBridge`` whose
web application listens on 127.0.0.1 (nothing else changes: same handlers,
same free-port search from 6000 (zmq) and 7000 (http)).

:func:`start_server` runs ``python -m urs6_pin.viz.meshcat_server --parent PID``
and returns a :class:`MeshcatServer` (``zmq_url``, ``web_url``, ``pid``,
``close()``).  The child exits when asked (``close``: SIGTERM; or SIGINT) and by
itself within half a second when its parent is gone (it polls its parent's
pid), so a script that dies leaves no server behind; an ``atexit`` hook
closes what is still open when the interpreter ends.
"""
from __future__ import annotations

import atexit
import os
import subprocess
import sys
import weakref

__all__ = ["MeshcatServer", "start_server", "LOCALHOST"]

LOCALHOST = "127.0.0.1"
START_TIMEOUT = 30.0          # s, for the child to print its addresses (a loaded machine: ~1 s)


class MeshcatServer:
    """A running server process: ``zmq_url`` (``tcp://127.0.0.1:port``),
    ``web_url`` (``http://127.0.0.1:port/static/``), ``pid``.  ``close()``
    stops it and waits for it (idempotent); also a context manager."""

    def __init__(self, proc: subprocess.Popen, zmq_url: str, web_url: str):
        self._proc = proc
        self.zmq_url = zmq_url
        self.web_url = web_url
        self.pid = proc.pid
        self._finalizer = weakref.finalize(self, _stop, proc)

    @property
    def running(self) -> bool:
        return self._proc.poll() is None

    def close(self) -> None:
        self._finalizer()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:        # pragma: no cover
            proc.kill()
            proc.wait()
    for f in (proc.stdout, proc.stderr):
        if f is not None:
            f.close()


_OPEN: "weakref.WeakSet[MeshcatServer]" = weakref.WeakSet()


@atexit.register
def _close_all() -> None:                        # pragma: no cover (runs at interpreter exit)
    for s in list(_OPEN):
        s.close()


def start_server() -> MeshcatServer:
    """Start a meshcat server on 127.0.0.1 (free ports) in a child process;
    raises RuntimeError if it does not come up."""
    import select
    import time
    args = [sys.executable, "-u", "-m", "urs6_pin.viz.meshcat_server", "--parent", str(os.getpid())]
    env = dict(os.environ)
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))   # this urs6_pin, first on the path
    env["PYTHONPATH"] = here + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, stdin=subprocess.DEVNULL,
                            env=env)
    found = {}
    deadline = time.monotonic() + START_TIMEOUT
    buf = b""
    while len(found) < 2:
        left = deadline - time.monotonic()
        if left <= 0 or proc.poll() is not None:
            _stop(proc)
            raise RuntimeError("the meshcat server did not start (exit code "
                               f"{proc.returncode}, within {START_TIMEOUT:g} s)")
        ready, _, _ = select.select([proc.stdout], [], [], min(left, 0.5))
        if ready:
            chunk = os.read(proc.stdout.fileno(), 4096)
            buf += chunk
            *lines, buf = buf.split(b"\n")
            for line in lines:
                key, _, value = line.decode().strip().partition("=")
                if key in ("zmq_url", "web_url"):
                    found[key] = value
    server = MeshcatServer(proc, found["zmq_url"], found["web_url"])
    _OPEN.add(server)
    return server


# ----------------------------------------------------------------- the child process
def _loopback_bridge_class():
    import tornado.web
    from meshcat.servers.zmqserver import (
        VIEWER_HTML,
        VIEWER_ROOT,
        StaticFileHandlerNoCache,
        WebSocketHandler,
        ZMQWebSocketBridge,
    )

    class LoopbackApplication(tornado.web.Application):
        """tornado application that listens on 127.0.0.1 only, whatever it is asked."""

        def listen(self, port, address=None, **kwargs):
            return super().listen(port, address=LOCALHOST, **kwargs)

    class LoopbackBridge(ZMQWebSocketBridge):
        """meshcat's bridge with its web server on 127.0.0.1."""

        def __init__(self):
            super().__init__(zmq_url=None, host=LOCALHOST)

        def make_app(self):
            return LoopbackApplication([
                (r"/static/(.*)", StaticFileHandlerNoCache, {"path": VIEWER_ROOT, "default_filename": VIEWER_HTML}),
                (r"/", WebSocketHandler, {"bridge": self})])

    return LoopbackBridge


def main(argv=None) -> int:
    import argparse

    import tornado.ioloop
    p = argparse.ArgumentParser(description="meshcat server on 127.0.0.1 that exits with its parent")
    p.add_argument("--parent", type=int, required=True, help="pid to watch: exit when it is gone")
    a = p.parse_args(argv)
    bridge = _loopback_bridge_class()()
    print(f"zmq_url={bridge.zmq_url}", flush=True)
    print(f"web_url={bridge.web_url}", flush=True)
    sys.stdout = open(os.devnull, "w")            # nobody reads the pipe any more: never block on it
    loop = tornado.ioloop.IOLoop.current()

    def watch():
        if os.getppid() != a.parent:
            loop.stop()

    tornado.ioloop.PeriodicCallback(watch, 500).start()
    try:
        loop.start()                              # SIGTERM (close) ends the process: nothing to clean up
    except KeyboardInterrupt:
        pass
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
