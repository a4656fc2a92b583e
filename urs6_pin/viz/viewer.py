"""See the robot: Pinocchio's ``MeshcatVisualizer`` on the tree model, driven
by closed-loop configurations, with the scene around it, and replays saved as
self-contained HTML files.

API (the examples call exactly this)::

    from urs6_pin.viz.viewer import RobotViewer, ReplayRecorder
    view = RobotViewer(design, open=False)          # a meshcat server on 127.0.0.1 (free ports), or
    view = RobotViewer(design, server=False)        # no server at all: for replays only (headless, tests)
    view.display_pose(pose)                         # platform pose -> closed-loop q -> meshcat
    view.display_q(q)                               # a ClosedLoopModel q (the simulator's sim.q)
    view.show_block(block)                          # urs6_pin.sim.contact.HoleBlock
    view.show_frame(name, pose, scale=0.03)         # target / centre of compliance frames
    view.show_path(name, points, color=...)         # (N, 3) desired path as a line
    view.show_arrow(name, origin, vector, color=..., scale=...)   # wrench arrows: length |vector| * scale (m)
    view.show_camera(name, camera_pose, fov=(h_deg, v_deg), depth=...)   # a camera's frustum
    view.url                                        # http://127.0.0.1:port/static/ or None
    view.set_camera(position, target, fov=None)     # the pages' view (base frame)
    view.close()                                    # stops the server process; also a context manager
    rec = ReplayRecorder(view, fps=30)              # rec.frame(t, q=..., pose=..., arrows={...}, frames={...})
    rec = record_run(view, log.t, log.true_pose, frames=lambda k: {...})   # or a whole run's arrays at once
    rec.save_html(path)                             # self-contained HTML that plays the run (no server)

Frames and units: every position and pose in the base frame, m (the base at
meshcat's world origin, z up); poses are ``pin.SE3`` (4x4 accepted).  A
camera pose is the placement of the camera frame in the OpenCV convention
(z along the optical axis, x to the right of the image, y down).  Colours:
``0xRRGGBB`` or ``(r, g, b)`` in [0, 1].

The robot is the generated URDF's visual model (:mod:`urs6_pin.description.parts`: links,
motors, base plate, platform, tool, marker bracket and plate; the marker's
ArUco pattern is drawn on the plate's face) on the
:class:`~urs6_pin.dynamics.closed_loop.ClosedLoopModel` tree; the collision shapes are
loaded too, hidden (:meth:`RobotViewer.show_collisions`).

Server: ``RobotViewer(design)`` starts meshcat's server in a child process
bound to 127.0.0.1 only (:mod:`urs6_pin.viz.meshcat_server`: meshcat's own
listens on every interface); :meth:`RobotViewer.close`, the end of a ``with``
block, the end of the script or the death of the parent stop it.  Nothing
waits for a browser.  ``server=False`` draws into the in-process copy of the
scene only.

Every command also goes to that in-process copy of the scene (meshcat's
scene tree, as its server keeps it), so :meth:`RobotViewer.static_html` and
:meth:`ReplayRecorder.save_html` build the page here, with or without a
server: meshcat's bundled JavaScript inline, the scene's commands applied in
order when the page loads (no network).  A replay is a meshcat animation
(``meshcat.animation``: one clip per moving node, key frames at ``fps``) that
plays once on load; ``replay.html#t=1.5`` opens it paused at t = 1.5 s
(what the screenshot test uses).
"""
from __future__ import annotations

import base64
import math
import warnings
import webbrowser
from pathlib import Path

import numpy as np
import pinocchio as pin
import umsgpack

with warnings.catch_warnings():     # meshcat 0.3 imports pyzmq's deprecated zmq.eventloop.ioloop
    warnings.filterwarnings("ignore", message="zmq.eventloop.ioloop is deprecated", category=DeprecationWarning)
    import meshcat
import meshcat.geometry as mg  # noqa: E402
from meshcat.animation import Animation, AnimationClip  # noqa: E402
from meshcat.commands import SetAnimation  # noqa: E402
from meshcat.servers.tree import SceneTree, find_node, walk  # noqa: E402

from urs6_pin.collision.self_collision import robot_geometry_model
from urs6_pin.description.urdf import urdf_geometry_model
from urs6_pin.dynamics.closed_loop import ClosedLoopModel, shared_closed_loop
from urs6_pin.exceptions import InvalidInput
from urs6_pin.inputs import as_pose
from urs6_pin.model.design import Design
from urs6_pin.viz.meshcat_server import start_server

__all__ = ["RobotViewer", "ReplayRecorder", "record_run", "DEFAULT_CAMERA", "MESHCAT_JS"]

MESHCAT_JS = Path(meshcat.__file__).parent / "viewer" / "dist" / "main.min.js"
ROOT = "urs6"                        # the robot's node under /meshcat
SCENE = "scene"                      # blocks, frames, paths, arrows, cameras under /meshcat
#: default view: camera position and the point it looks at, base frame, m
DEFAULT_CAMERA = ((-0.55, -0.5, 0.55), (0.0, 0.0, 0.27))
BACKGROUND = (0.96, 0.96, 0.97)
ZMQ_TIMEOUT_MS = 10000               # a server that does not answer within this is an error, not a hang
ARROW_RADIUS = 0.003                 # m
ARROW_HEAD = 0.015                   # m, head length (radius 2.2x the shaft's)


# --------------------------------------------------------------------- helpers
def _color(c) -> int:
    """0xRRGGBB from an int or (r, g, b) in [0, 1]."""
    if isinstance(c, (int, np.integer)) and not isinstance(c, bool) and 0 <= c <= 0xFFFFFF:
        return int(c)
    try:
        r, g, b = (float(x) for x in c)
    except (TypeError, ValueError):
        raise InvalidInput(f"colour must be 0xRRGGBB or (r, g, b) in [0, 1], got {c!r}") from None
    if not all(0.0 <= x <= 1.0 for x in (r, g, b)):
        raise InvalidInput(f"colour components must be in [0, 1], got {c!r}")
    return (round(r * 255) << 16) | (round(g * 255) << 8) | round(b * 255)


def _vec(x, name: str, n: int = 3) -> np.ndarray:
    try:
        v = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(f"{name} must be {n} numbers, got {x!r}") from None
    if v.shape != (n,) or not np.isfinite(v).all():
        raise InvalidInput(f"{name} must be {n} finite numbers, got {x!r}")
    return v


def _name(name) -> str:
    if not isinstance(name, str) or not name or "/" in name:
        raise InvalidInput(f"a scene name must be a non-empty string without '/', got {name!r}")
    return name


def _quat_xyzw(R: np.ndarray) -> list:
    return pin.Quaternion(np.asarray(R, dtype=float)).normalized().coeffs().tolist()


def _rotation_y_to(d: np.ndarray) -> np.ndarray:
    """A rotation whose second column (meshcat's cylinder axis) is the unit vector d."""
    y = d / np.linalg.norm(d)
    t = np.array([0.0, 0.0, 1.0]) if abs(y[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    x = np.cross(y, t)
    x /= np.linalg.norm(x)
    return np.column_stack([x, y, np.cross(x, y)])


def _hull_mesh(points: np.ndarray) -> mg.TriangularMeshGeometry:
    """Triangles of the convex hull of points (n, 3), wound outwards."""
    from scipy.spatial import ConvexHull
    hull = ConvexHull(points)
    centre = points[hull.vertices].mean(0)
    faces = []
    for f in hull.simplices:
        a, b, c = points[f]
        faces.append(f if np.cross(b - a, c - a) @ (a - centre) >= 0 else f[::-1])
    return mg.TriangularMeshGeometry(points, np.array(faces))


class _Key(dict):
    """Placement of a node in one frame: position (3,), quaternion [x y z w], optional scale (3,)."""


# ------------------------------------------------------------ the scene window
class _SceneWindow:
    """meshcat's window interface (``send(command)``): keeps the scene in
    meshcat's scene tree (what its server keeps, the last ``set_property``
    of each property only) and forwards each command to a live server when
    given one (zmq REQ, ``zmq_url``)."""

    def __init__(self, zmq_url: str | None = None):
        self.tree = SceneTree()
        self.camera_target = [0.0, 0.0, 0.0]        # the pages' orbit target, in the camera node's (y up) frame
        self.socket = None
        if zmq_url is not None:
            import zmq
            self.socket = zmq.Context.instance().socket(zmq.REQ)
            self.socket.setsockopt(zmq.LINGER, 0)
            self.socket.setsockopt(zmq.RCVTIMEO, ZMQ_TIMEOUT_MS)
            self.socket.setsockopt(zmq.SNDTIMEO, ZMQ_TIMEOUT_MS)
            self.socket.connect(zmq_url)

    def send(self, command) -> None:
        data = command.lower()
        packed = umsgpack.packb(data)
        self._apply(data["type"], data["path"], packed, data)
        if self.socket is not None:
            self.socket.send_multipart([data["type"].encode(), data["path"].encode(), packed])
            self.socket.recv()

    def _apply(self, kind: str, path: str, packed: bytes, data: dict) -> None:
        parts = [p for p in path.split("/") if p]
        if kind == "delete":
            if parts:
                parent = find_node(self.tree, parts[:-1])
                parent.pop(parts[-1], None)
            else:
                self.tree = SceneTree()
            return
        node = find_node(self.tree, parts)
        if kind == "set_transform":
            node.transform = packed
        elif kind == "set_object":
            node.object = packed
            node.properties = []
        elif kind == "set_property":
            node.properties = [p for p in node.properties if p[0] != data["property"]] + [(data["property"], packed)]
        elif kind == "set_animation":
            node.animation = packed

    def commands(self) -> list[bytes]:
        """The scene as the packed commands that rebuild it, in meshcat's order."""
        out = []
        for node in walk(self.tree):
            if node.object is not None:
                out.append(node.object)
            out.extend(p for _, p in node.properties)
            if node.transform is not None:
                out.append(node.transform)
            if node.animation is not None:
                out.append(node.animation)
        return out

    def html(self, extra: list[bytes] = (), title: str = "urs6") -> str:
        """A self-contained page: meshcat's JavaScript inline and the scene's
        commands (then ``extra``) applied in order on load; ``#t=<seconds>``
        in the address pauses a loaded animation at that time."""
        cmds = ",\n".join(f'"{base64.b64encode(c).decode()}"' for c in [*self.commands(), *extra])
        return _PAGE.format(title=title, js=MESHCAT_JS.read_text(), commands=cmds,
                            target=", ".join(repr(float(x)) for x in self.camera_target))

    def close(self) -> None:
        if self.socket is not None:
            self.socket.close(linger=0)
            self.socket = None


_PAGE = """<!DOCTYPE html>
<html>
<head><meta charset="utf-8"><title>{title}</title>
<style>body {{margin: 0;}} #meshcat-pane {{width: 100vw; height: 100vh; overflow: hidden;}}</style>
</head>
<body>
<div id="meshcat-pane"></div>
<script>
{js}
</script>
<script>
var viewer = new MeshCat.Viewer(document.getElementById("meshcat-pane"));
var commands = [
{commands}
];
for (const c of commands) {{
  viewer.handle_command_bytearray(Uint8Array.from(atob(c), ch => ch.charCodeAt(0)));
}}
// meshcat's orbit controls place the camera in its parent node's frame but aim it at a world point:
// aim in the parent's frame too, so that the controls turn about the target given in that frame
(function (camera) {{
  var lookAt = camera.lookAt.bind(camera);
  camera.lookAt = function (t) {{ lookAt(camera.parent.localToWorld(t.clone())); }};
}})(viewer.camera);
viewer.controls.target.set({target});
viewer.controls.update();
viewer.set_dirty();
var seek = /[#&]t=([-+0-9.eE]+)/.exec(window.location.hash);
if (seek && viewer.animator.actions.length) {{
  viewer.animator.pause();
  viewer.animator.seek(parseFloat(seek[1]));
}}
</script>
</body>
</html>
"""


# ------------------------------------------------------------------ the viewer
class RobotViewer:
    """The robot and its scene in meshcat (see the module docstring).

    ``design``: the robot; ``server``: start a meshcat server on 127.0.0.1
    (else draw into the in-process scene only, for :meth:`static_html` and
    replays); ``open``: open the page in the default browser (never waited
    for); ``closed_loop``: a :class:`ClosedLoopModel` of the design to share
    (built when None).  Starts at the home pose."""

    def __init__(self, design: Design, *, server: bool = True, open: bool = False,
                 closed_loop: ClosedLoopModel | None = None):
        from pinocchio.visualize import MeshcatVisualizer
        self.design = design
        self.clm = shared_closed_loop(design, closed_loop)       # only read: its tree model and q layout
        self._server = start_server() if server else None
        try:
            self._window = _SceneWindow(self._server.zmq_url if self._server else None)
            self.vis = meshcat.Visualizer(window=self._window)
            model = self.clm.model
            self.visual_model = urdf_geometry_model(design, model, visual=True)
            self.collision_model = robot_geometry_model(design, model)
            self.robot = MeshcatVisualizer(model, self.collision_model, self.visual_model)
            self.robot.initViewer(viewer=self.vis, open=False)
            self.robot.loadViewerModel(rootNodeName=ROOT)
            self._moving = [(k, self.vis[self.robot.getViewerNodeName(o, pin.GeometryType.VISUAL)].path)
                            for k, o in enumerate(self.visual_model.geometryObjects) if o.parentJoint != 0]
            self._data = model.createData()
            self._vdata = self.visual_model.createData()
            self._arrows: dict[str, float] = {}          # name -> scale (m per unit of the vector)
            self._setup_scene()
            self.q = pin.neutral(model)
            self.display_q(self.q)
        except BaseException:
            self.close()
            raise
        if open and self.url:
            webbrowser.open(self.url, new=2)

    # ---------------------------------------------------------- lifetime
    @property
    def url(self) -> str | None:
        """The page of the live server (``http://127.0.0.1:port/static/``), or None."""
        return self._server.web_url if self._server else None

    @property
    def server_pid(self) -> int | None:
        """pid of the server process, or None."""
        return self._server.pid if self._server else None

    @property
    def zmq_url(self) -> str | None:
        """The live server's command socket (``tcp://127.0.0.1:port``: another
        ``meshcat.Visualizer(zmq_url=...)`` can draw into the same scene), or None."""
        return self._server.zmq_url if self._server else None

    def close(self) -> None:
        """Stop the server process (if any); the in-process scene stays (idempotent)."""
        if getattr(self, "_window", None) is not None:
            self._window.close()
        if getattr(self, "_server", None) is not None:
            self._server.close()
            self._server = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # ------------------------------------------------------------- scene
    def _setup_scene(self) -> None:
        v = self.vis
        v["/Background"].set_property("top_color", list(BACKGROUND))
        v["/Background"].set_property("bottom_color", list(BACKGROUND))
        v["/Grid"].set_property("visible", False)
        v["/Axes"].set_property("visible", False)
        self.set_camera(*DEFAULT_CAMERA)
        self._draw_marker()

    def set_camera(self, position, target=DEFAULT_CAMERA[1], fov: float | None = None) -> None:
        """Place meshcat's camera at ``position`` looking at ``target`` (3,),
        base frame, m, with a vertical field of view ``fov`` (deg; None keeps
        meshcat's 75).  The saved pages (:meth:`static_html`, replays) look at
        and orbit about ``target``; the live page orbits about meshcat's
        origin (meshcat 0.3 has no command for its camera target)."""
        p, t = _vec(position, "position"), _vec(target, "target")
        if np.linalg.norm(p - t) < 1e-6:
            raise InvalidInput("the camera position must differ from its target")
        if fov is not None:
            fov = float(fov)
            if not 0 < fov < 180:
                raise InvalidInput(f"fov must be in (0, 180) deg, got {fov!r}")
            self.vis["/Cameras/default/rotated/<object>"].set_property("fov", fov)
        # meshcat's camera hangs under a node turned to y up: its coordinates are (x, z, -y)
        self.vis["/Cameras/default/rotated/<object>"].set_property("position", [p[0], p[2], -p[1]])
        self._window.camera_target = [t[0], t[2], -t[1]]

    def _draw_marker(self) -> None:
        """The ArUco pattern on the marker plate's face (a child of the plate's
        node, so it moves with it)."""
        import cv2
        mk = self.design.marker
        dictionary = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, mk.dictionary))
        cells = dictionary.markerSize + 2                                  # with the black border
        img = cv2.aruco.generateImageMarker(dictionary, mk.marker_id, cells * 16)
        ok, png = cv2.imencode(".png", img)
        tex = mg.ImageTexture(image=mg.PngImage(png.tobytes()), magFilter=1003, minFilter=1003)   # NearestFilter
        plate = self.visual_model.geometryObjects[self.visual_model.getGeometryId("marker_plate")]
        node = self.robot.getViewerNodeName(plate, pin.GeometryType.VISUAL) + "/aruco"
        # a thin box: the +z face of three.js' box shows the image upright along +y, as a plane would
        self.vis[node].set_object(mg.Mesh(mg.Box([mk.marker_length, mk.marker_length, 1e-4]),
                                          mg.MeshLambertMaterial(map=tex)))
        T = np.eye(4)
        T[2, 3] = 0.5 * mk.plate_thickness + 1e-4                        # just off the face: no z-fighting
        self.vis[node].set_transform(T)

    def show_collisions(self, visible: bool = True) -> None:
        """Show the collision shapes (capsules) instead of the visuals, or back."""
        self.robot.displayCollisions(bool(visible))
        self.robot.displayVisuals(not visible)
        self.robot.display(self.q)

    # ------------------------------------------------------------- robot
    def _check_q(self, q) -> np.ndarray:
        try:
            q = np.asarray(q, dtype=float)
        except (TypeError, ValueError):
            raise InvalidInput(f"q must be {self.clm.model.nq} numbers") from None
        if q.shape != (self.clm.model.nq,) or not np.isfinite(q).all():
            raise InvalidInput(f"q must be {self.clm.model.nq} finite numbers (a ClosedLoopModel configuration), "
                               f"got shape {q.shape}")
        return q

    def display_q(self, q) -> None:
        """Draw the robot at ``q`` (nq,), a configuration of the
        :class:`ClosedLoopModel` tree (e.g. ``Simulator.q``)."""
        self.q = self._check_q(q).copy()
        self.robot.display(self.q)

    def display_pose(self, pose) -> np.ndarray:
        """Draw the robot with its platform at ``pose`` (working-mode IKP;
        :class:`~urs6_pin.exceptions.UnreachablePose` outside the workspace);
        returns the configuration drawn."""
        q = self.clm.q_from_pose(as_pose(pose))
        self.display_q(q)
        return q

    def _robot_keys(self, q) -> dict:
        """Placement of every moving visual node at ``q``: {meshcat Path: _Key}."""
        m, d, vm, vd = self.clm.model, self._data, self.visual_model, self._vdata
        pin.forwardKinematics(m, d, q)
        pin.updateGeometryPlacements(m, d, vm, vd)
        return {path: _Key(position=vd.oMg[k].translation.tolist(), quaternion=_quat_xyzw(vd.oMg[k].rotation))
                for k, path in self._moving}

    # ------------------------------------------------------------ objects
    def show_block(self, block, name: str = "block", color=0x9C8A74, opacity: float = 0.55) -> None:
        """Draw a :class:`urs6_pin.sim.contact.HoleBlock` (its convex pieces) at its pose."""
        name = _name(name)
        node = self.vis[f"{SCENE}/{name}"]
        node.delete()
        mat = mg.MeshLambertMaterial(color=_color(color), opacity=float(opacity))
        for k, (vertices, _) in enumerate(block.pieces()):
            node[f"piece{k}"].set_object(_hull_mesh(np.asarray(vertices, dtype=float)), mat)
        node.set_transform(block.pose.homogeneous)

    def show_frame(self, name: str, pose, scale: float = 0.03) -> None:
        """Draw a coordinate frame (x red, y green, z blue, ``scale`` m long) at ``pose``."""
        name = _name(name)
        scale = float(scale)
        if not (math.isfinite(scale) and scale > 0):
            raise InvalidInput(f"scale must be > 0 (m), got {scale!r}")
        node = self.vis[f"{SCENE}/frames/{name}"]
        node.set_object(mg.triad(scale))
        node.set_transform(as_pose(pose).homogeneous)

    def _frame_key(self, pose) -> _Key:
        M = as_pose(pose)
        return _Key(position=M.translation.tolist(), quaternion=_quat_xyzw(M.rotation))

    def show_path(self, name: str, points, color=0x1F77B4) -> None:
        """Draw a polyline through ``points`` (N, 3), N >= 2, base frame, m."""
        name = _name(name)
        try:
            P = np.asarray(points, dtype=float)
        except (TypeError, ValueError):
            raise InvalidInput("points must be an (N, 3) array of numbers") from None
        if P.ndim != 2 or P.shape[1] != 3 or len(P) < 2 or not np.isfinite(P).all():
            raise InvalidInput(f"points must be an (N, 3) array of finite numbers, N >= 2, got shape {P.shape}")
        self.vis[f"{SCENE}/paths/{name}"].set_object(
            mg.Line(mg.PointsGeometry(P.T.astype(np.float32)), mg.LineBasicMaterial(color=_color(color), linewidth=2)))

    def show_arrow(self, name: str, origin, vector, color=0xD62728, scale: float = 0.01) -> None:
        """Draw an arrow from ``origin`` (3,) along ``vector`` (3,), ``|vector|
        * scale`` m long (``scale`` in m per unit of the vector: m/N for a
        force); a zero vector draws nothing.  Calling it again with the same
        name moves the arrow (and changes its colour and scale)."""
        name = _name(name)
        scale = float(scale)
        if not (math.isfinite(scale) and scale > 0):
            raise InvalidInput(f"scale must be > 0, got {scale!r}")
        node = self.vis[f"{SCENE}/arrows/{name}"]
        mat = mg.MeshLambertMaterial(color=_color(color))
        node["shaft"].set_object(mg.Cylinder(1.0, ARROW_RADIUS), mat)
        node["head"].set_object(mg.Cylinder(ARROW_HEAD, radiusTop=0.0, radiusBottom=2.2 * ARROW_RADIUS), mat)
        self._arrows[name] = scale
        for path, key in self._arrow_keys(name, origin, vector).items():
            self.vis[path.lower()].set_transform(_matrix(key))

    def _arrow_keys(self, name: str, origin, vector) -> dict:
        """Placements of the arrow's nodes (the arrow, its shaft and head)."""
        o, v = _vec(origin, "origin"), _vec(vector, "vector")
        length = float(np.linalg.norm(v)) * self._arrows[name]
        R = _rotation_y_to(v) if length > 0 else np.eye(3)
        head = min(ARROW_HEAD, length)
        shaft = length - head
        tiny = 1e-9                                           # three.js cannot invert a zero scale
        base = self.vis[f"{SCENE}/arrows/{name}"].path
        return {base: _Key(position=o.tolist(), quaternion=_quat_xyzw(R)),
                base.append("shaft"): _Key(position=[0.0, 0.5 * shaft, 0.0], quaternion=[0.0, 0.0, 0.0, 1.0],
                                           scale=[1.0, max(shaft, tiny), 1.0]),
                base.append("head"): _Key(position=[0.0, shaft + 0.5 * head, 0.0], quaternion=[0.0, 0.0, 0.0, 1.0],
                                          scale=[max(head / ARROW_HEAD, tiny)] * 3)}

    def show_camera(self, name: str, camera_pose, fov=(60.0, 45.0), depth: float = 0.1, color=0x333333) -> None:
        """Draw a camera: its frustum (``fov`` = (horizontal, vertical) full
        angles, deg, out to ``depth`` m along its optical axis) and its frame,
        at ``camera_pose`` (OpenCV camera frame: z forward, x right, y down;
        a short tick marks the top edge of the image)."""
        name = _name(name)
        h, v = _vec(fov, "fov", 2)
        depth = float(depth)
        if not (0 < h < 180 and 0 < v < 180 and math.isfinite(depth) and depth > 0):
            raise InvalidInput(f"fov must be two angles in (0, 180) deg and depth > 0 m, got {fov!r}, {depth!r}")
        x, y = depth * math.tan(math.radians(h) / 2), depth * math.tan(math.radians(v) / 2)
        c = [(-x, -y, depth), (x, -y, depth), (x, y, depth), (-x, y, depth)]      # -y: the image's top edge
        seg = [p for k in range(4) for p in ((0.0, 0.0, 0.0), c[k])]
        seg += [p for k in range(4) for p in (c[k], c[(k + 1) % 4])]
        seg += [(-0.3 * x, -y, depth), (0.0, -1.3 * y, depth), (0.0, -1.3 * y, depth), (0.3 * x, -y, depth)]
        node = self.vis[f"{SCENE}/cameras/{name}"]
        node["frustum"].set_object(mg.LineSegments(mg.PointsGeometry(np.array(seg, dtype=np.float32).T),
                                                   mg.LineBasicMaterial(color=_color(color))))
        node["frame"].set_object(mg.triad(0.3 * depth))
        node.set_transform(as_pose(camera_pose).homogeneous)

    def delete(self, name: str) -> None:
        """Remove a scene object drawn by a ``show_*`` method (by its name)."""
        name = _name(name)
        for group in ("", "frames/", "paths/", "arrows/", "cameras/"):
            self.vis[f"{SCENE}/{group}{name}"].delete()
        self._arrows.pop(name, None)

    # ----------------------------------------------------------- key frames
    def placements(self, q=None, arrows: dict | None = None, frames: dict | None = None) -> dict:
        """Where the moving nodes would be in a scene state, without drawing
        it: ``{meshcat Path: {"position": [x, y, z], "quaternion": [x, y, z,
        w], ("scale": [sx, sy, sz])}}`` (meshcat's world = base frame) for the
        robot's links and platform at ``q`` (None: not included), the arrows
        ``{name: (origin, vector)}`` and the frames ``{name: pose}``.  Arrows
        and frames not drawn yet are drawn first with the default look.  What
        :class:`ReplayRecorder` keys."""
        out = {}
        if q is not None:
            out.update(self._robot_keys(self._check_q(q)))
        for name, (origin, vector) in (arrows or {}).items():
            if name not in self._arrows:
                self.show_arrow(name, origin, vector)
            out.update(self._arrow_keys(name, origin, vector))
        for name, pose in (frames or {}).items():
            path = self.vis[f"{SCENE}/frames/{_name(name)}"].path
            if find_node(self._window.tree, list(path.entries)).object is None:
                self.show_frame(name, pose)
            out[path] = self._frame_key(pose)
        return out

    # --------------------------------------------------------------- pages
    def html(self, extra_commands=(), title: str = "urs6") -> str:
        """The current scene as a self-contained HTML page (no server needed),
        then ``extra_commands`` (meshcat commands: objects with ``lower()``,
        e.g. ``meshcat.commands.SetAnimation``) applied after it."""
        return self._window.html(extra=[umsgpack.packb(c.lower()) for c in extra_commands], title=title)

    def static_html(self) -> str:
        """The current scene as a self-contained HTML page (no server needed)."""
        return self.html()

    def save_html(self, path) -> Path:
        """Write :meth:`static_html` to ``path``; returns it."""
        path = Path(path)
        path.write_text(self.static_html())
        return path


def _matrix(key: _Key) -> np.ndarray:
    x, y, z, w = key["quaternion"]
    T = np.eye(4)
    T[:3, :3] = pin.Quaternion(w, x, y, z).toRotationMatrix()
    if "scale" in key:
        T[:3, :3] = T[:3, :3] * np.asarray(key["scale"])
    T[:3, 3] = key["position"]
    return T


# ------------------------------------------------------------------ the replay
class ReplayRecorder:
    """Records a run as key frames of a :class:`RobotViewer`'s scene and saves
    it as a self-contained HTML page that plays it (meshcat's animation).

    ``fps``: key frames per second of the animation (a frame's time is
    rounded to the nearest ``1 / fps``; a later frame at the same key
    replaces the earlier one).  Only what moves is recorded: the robot's
    links and platform, and the arrows and frames named in :meth:`frame`
    (draw each once with ``show_arrow`` / ``show_frame`` first to choose its
    colour and scale; an unknown name is drawn with the defaults)."""

    def __init__(self, view: RobotViewer, fps: float = 30.0):
        fps = float(fps)
        if not (math.isfinite(fps) and fps > 0):
            raise InvalidInput(f"fps must be > 0, got {fps!r}")
        self.view = view
        self.fps = fps
        self._keys: dict[int, dict] = {}          # key frame -> {meshcat Path: _Key}

    @property
    def duration(self) -> float:
        """Time (s) of the last key frame."""
        return max(self._keys, default=0) / self.fps

    def frame(self, t: float, q=None, pose=None, arrows: dict | None = None, frames: dict | None = None) -> None:
        """Record the scene at time ``t`` (s, >= 0): the robot at ``q`` (a
        ClosedLoopModel configuration) or at the platform ``pose`` (not
        both; neither: the robot is not keyed in this frame), ``arrows``
        ``{name: (origin (3,), vector (3,))}`` and ``frames`` ``{name: pose}``."""
        t = float(t)
        if not (math.isfinite(t) and t >= 0):
            raise InvalidInput(f"t must be a time >= 0 (s), got {t!r}")
        if q is not None and pose is not None:
            raise InvalidInput("give q or pose, not both")
        if pose is not None:
            q = self.view.clm.q_from_pose(as_pose(pose))
        keys = self.view.placements(q, arrows, frames)
        self._keys.setdefault(int(round(t * self.fps)), {}).update(keys)

    def animation(self) -> Animation:
        """The recorded run as a meshcat ``Animation`` (one clip per node)."""
        anim = Animation(default_framerate=self.fps)
        for k in sorted(self._keys):
            for path, key in self._keys[k].items():
                clip = anim.clips.get(path)
                if clip is None:
                    clip = anim.clips[path] = AnimationClip(fps=self.fps)
                clip.set_property(k, "position", "vector3", key["position"])
                clip.set_property(k, "quaternion", "quaternion", key["quaternion"])
                if "scale" in key:
                    clip.set_property(k, "scale", "vector3", key["scale"])
        return anim

    def play(self, repetitions: int = 1) -> None:
        """Send the animation to the viewer (a live server plays it now)."""
        self.view.vis.set_animation(self.animation(), play=True, repetitions=int(repetitions))

    def html(self, play: bool = True, repetitions: int = 1) -> str:
        """The page: the viewer's scene and the animation, which starts on load
        when ``play`` (``#t=<s>`` in the address opens it paused at that time)."""
        if not self._keys:
            raise InvalidInput("nothing recorded: call frame() first")
        cmd = SetAnimation(self.animation(), play=bool(play), repetitions=int(repetitions))
        return self.view.html([cmd], title="urs6 replay")

    def save_html(self, path, play: bool = True, repetitions: int = 1) -> Path:
        """Write :meth:`html` to ``path`` (a self-contained file: open it in a
        browser, no server, no network); returns the path."""
        path = Path(path)
        path.write_text(self.html(play, repetitions))
        return path


def record_run(view: RobotViewer, times, poses, *, fps: float = 30.0, arrows=None, frames=None) -> ReplayRecorder:
    """The replay of a run recorded at a fixed period, from its arrays: the robot at the platform ``poses``
    ((N, 4, 4) or N ``pin.SE3``, base frame) at ``times`` ((N,) s), one row in every ``round(1 / (fps dt))``
    from the first (``dt = times[1] - times[0]``), with ``arrows(k) -> {name: (origin (3,), vector (3,))}``
    and ``frames(k) -> {name: pose}`` at those rows ``k`` (draw each once in ``view`` first to choose its
    colour and scale).  Returns the :class:`ReplayRecorder` (key frames at ``fps``): the caller may add
    frames, then saves it (``save_html``) or plays it in the live view (``play``).  The examples and the demo
    (:func:`controllers.scenarios.demo.write_replay`) make their replays with it.

    Decision: plain arrays, not a :class:`controllers.runner.RunLog`: ``urs6_pin`` may not import
    ``controllers`` (the layers in ``pyproject.toml``), and runs that are not RunLogs (the vision scene's
    tracking runs) replay the same way; a caller passes ``log.t`` and ``log.true_pose`` (``log.pose`` on
    hardware)."""
    t = np.asarray(times, dtype=float).ravel()
    if len(poses) != len(t):
        raise InvalidInput(f"{len(t)} times for {len(poses)} poses")
    rec = ReplayRecorder(view, fps=fps)
    step = 1
    if len(t) > 1:
        dt = float(t[1] - t[0])
        if not (math.isfinite(dt) and dt > 0):
            raise InvalidInput(f"times must increase, got t[0] = {t[0]!r}, t[1] = {t[1]!r}")
        step = max(1, int(round(1.0 / (rec.fps * dt))))
    for k in range(0, len(t), step):
        rec.frame(float(t[k]), pose=as_pose(poses[k], f"poses[{k}]"), arrows=arrows(k) if arrows else None,
                  frames=frames(k) if frames else None)
    return rec
