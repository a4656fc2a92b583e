"""The robot's design data: geometry, working mode, limits, masses, motors.

One human-editable YAML file (``robot_description/urs6.yaml``) is loaded into
an immutable, validated :class:`Design`.  Arrays use the paper's names and are
in metres and radians (see :mod:`urs6_pin.conventions`):

``a`` (6, 3)          base points A_i, base frame
``u`` (6, 3)          unit motor axes u_i, base frame
``b0`` (6, 3)         points B_i at theta = 0, base frame
``h`` (6,)            distal link lengths |C_i - B_i|
``c_platform`` (6, 3) ball-joint centres C_i, platform frame (origin at P)
``home``              ``pinocchio.SE3`` home pose; theta = 0 there
``working_mode`` (6,) IKP branch of each leg (0 or 1, see urs6_pin.model.legs)
``ball_axis`` (6, 3)  unit axes of the ball-joint sockets, platform frame
``legs``              the legs' kinematic constants (urs6_pin.model.legs), derived
``marker``            the ArUco marker plate on the platform (:class:`MarkerPlate`)

Any malformed or inconsistent entry raises :class:`DesignError` naming it.

Immutable means that nothing a design hands out can change it (the copy rule
of :mod:`urs6_pin.inputs`): the dataclasses are frozen, every array is the
design's own read-only copy (made when the design is built, so arrays passed
to ``Design(...)`` or :meth:`Design.replace` are not aliased), and the poses
(``home``, ``marker.pose``) are :class:`~urs6_pin.inputs.PoseField` s: each
read returns a new ``pin.SE3``, so ``d.home.translation[0] += 0.01`` changes
that copy only.
"""
from __future__ import annotations

import difflib
import math
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
import yaml

from urs6_pin.conventions import N_LEGS, leg_label
from urs6_pin.exceptions import DesignError
from urs6_pin.inputs import PoseField, read_only_copy
from urs6_pin.model.legs import LegConstants, ikp_coefficients, leg_branch_angles, leg_constants

__all__ = ["Design", "LinkInertia", "MotorData", "DriveData", "Limits", "CollisionShapes", "MarkerPlate",
           "load_design", "default_design_path", "ARUCO_DICTIONARIES"]

from robot_description import PATH as ROBOT_DESCRIPTION  # noqa: E402  (data package beside urs6_pin)


def default_design_path() -> Path:
    """Path of the shipped design file ``robot_description/urs6.yaml``."""
    return ROBOT_DESCRIPTION / "urs6.yaml"


# ----------------------------------------------------------------- parsing helpers
RENAMED_KEYS = {"limits.twist_deg": "limits.spin_deg"}   # old name -> new name


def _check_keys(d, allowed, where: str) -> None:
    """Refuse keys of mapping ``d`` that are not in ``allowed``, naming the
    closest allowed one (a misspelling is reported as what it is, not as the
    key it was meant to be going missing)."""
    if not isinstance(d, dict):
        return                      # _get reports the wrong type
    for key in d:
        path = f"{where}.{key}" if where else str(key)
        if key in allowed:
            continue
        if path in RENAMED_KEYS:
            raise DesignError(path, f"was renamed to '{RENAMED_KEYS[path].split('.')[-1]}'")
        close = difflib.get_close_matches(str(key), [str(a) for a in allowed], n=1, cutoff=0.6)
        hint = f"; did you mean '{close[0]}'?" if close else f"; allowed keys: {', '.join(sorted(allowed))}"
        raise DesignError(path, f"unknown key{hint}")


def _get(d: dict, key: str, where: str):
    if not isinstance(d, dict):
        raise DesignError(where, f"expected a mapping, got {type(d).__name__}")
    if key not in d:
        raise DesignError(f"{where}.{key}" if where else key, "missing")
    return d[key]


def _number(x, where: str, *, positive=False, nonnegative=False) -> float:
    if isinstance(x, str):
        # PyYAML (YAML 1.1) reads 1e-4 (no dot) as a string: accept it as the number it means
        try:
            x = float(x)
        except ValueError:
            raise DesignError(where, f"expected a number, got {x!r}") from None
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise DesignError(where, f"expected a number, got {x!r}")
    x = float(x)
    if not math.isfinite(x):
        raise DesignError(where, f"must be finite, got {x}")
    if positive and not x > 0:
        raise DesignError(where, f"must be > 0, got {x}")
    if nonnegative and x < 0:
        raise DesignError(where, f"must be >= 0, got {x}")
    return x


def _vector(x, where: str, n: int = 3) -> np.ndarray:
    if not isinstance(x, (list, tuple)) or len(x) != n:
        raise DesignError(where, f"expected a list of {n} numbers, got {x!r}")
    return np.array([_number(v, f"{where}[{k}]") for k, v in enumerate(x)])


def _own_arrays(obj) -> None:
    """Replace every array field of the frozen dataclass ``obj`` by its own
    read-only copy (same dtype): the object then shares no writeable array
    with whoever built it."""
    for f in fields(obj):
        v = getattr(obj, f.name, None)
        if isinstance(v, np.ndarray):
            a = np.array(v)
            a.setflags(write=False)
            object.__setattr__(obj, f.name, a)


# ------------------------------------------------------------------- data classes
@dataclass(frozen=True)
class LinkInertia:
    """Mass properties of a slender link: mass (kg), centre of mass at
    ``com_fraction`` of the way along the link, principal moments (kg m^2)
    about the centre of mass, ``axial`` about the link axis and
    ``transverse`` about any perpendicular axis."""
    mass: float
    com_fraction: float
    axial: float
    transverse: float


@dataclass(frozen=True)
class MotorData:
    """One direct-drive motor (all six are alike)."""
    continuous_torque: float   # Nm
    peak_torque: float         # Nm
    torque_constant: float     # Nm/A
    rotor_inertia: float       # kg m^2
    encoder_counts: int        # counts per turn
    viscous_friction: float    # Nm s/rad
    coulomb_friction: float    # Nm


@dataclass(frozen=True)
class DriveData:
    """Current-mode servo drive limits (A)."""
    continuous_current: float
    peak_current: float


@dataclass(frozen=True)
class Limits:
    """Joint limits, rad.  ``theta`` is (6, 2) [lower, upper] of the actuated
    joints, one row per motor: the angles of its mechanical end stops (the
    file's ``limits.theta_deg``, one pair for all or six pairs; homing finds
    each motor's encoder zero from them, :mod:`urs6_pin.calibration`); ``spin`` the range of the second U-joint dof (rotation of the
    proximal link about its own axis A_i B_i); ``elbow`` the range of the interior angle
    between proximal and distal link at B_i; ``ball_cone`` the half-angle of
    the cone, about the ball joint's axis fixed to the platform, in which the
    distal link must stay."""
    theta: np.ndarray
    spin: tuple[float, float]
    elbow: tuple[float, float]
    ball_cone: float

    def __post_init__(self):
        _own_arrays(self)


@dataclass(frozen=True)
class CollisionShapes:
    """Sizes (m) of the simple shapes that stand for the parts in collision
    checks: links are capsules of the given radii, motors cylinders with their
    axis along u_i centred on A_i, the base plate and the platform discs of
    the given radius and thickness (their top / bottom face at z = 0 of their
    frame), the tool a cylinder along the platform z axis from P."""
    proximal_radius: float
    distal_radius: float
    motor_radius: float
    motor_length: float
    base_plate_radius: float
    base_plate_thickness: float
    platform_radius: float
    platform_thickness: float
    tool_radius: float
    tool_length: float


#: OpenCV's predefined ArUco dictionaries (``cv2.aruco.<name>``) and their number of markers
ARUCO_DICTIONARIES = {**{f"DICT_{n}X{n}_{k}": k for n in (4, 5, 6, 7) for k in (50, 100, 250, 1000)},
                      "DICT_ARUCO_ORIGINAL": 1024, "DICT_APRILTAG_16h5": 30, "DICT_APRILTAG_25h9": 35,
                      "DICT_APRILTAG_36h10": 2320, "DICT_APRILTAG_36h11": 587, "DICT_ARUCO_MIP_36h12": 250}


def _default_marker_pose() -> pin.SE3:
    """The shipped marker placement (platform frame): see :class:`MarkerPlate`."""
    R = np.array([[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])    # x_M = -y_P, y_M = z_P, z_M = -x_P
    return pin.SE3(R, np.array([-0.073, 0.0, 0.046]))


@dataclass(frozen=True, eq=False)
class MarkerPlate:
    """The ArUco marker the vision tasks track, printed on a square plate
    fixed to the platform (sizes m).

    ``pose``: placement of the *marker frame* M in the platform frame, in
    OpenCV's ArUco convention: origin at the centre of the marker on the
    plate's face, z_M out of the face (towards a camera that sees it), x_M to
    the right and y_M up as the marker is read (its corners are at
    ``(-+L/2, +-L/2, 0)``, L = ``marker_length``, the black square's edge).
    The plate (``plate_size`` square, ``plate_thickness``) lies behind the
    face, centred on the marker, so a white border of ``(plate_size -
    marker_length) / 2`` surrounds the cells.  ``dictionary``: the name of one
    of OpenCV's predefined dictionaries (:data:`ARUCO_DICTIONARIES`);
    ``marker_id`` the marker in it.

    Placement of the shipped design (why): the peg leaves the platform along
    +z_P from P, so the plate cannot lie on the platform's top face without
    cutting the cells; it stands vertically on a bracket at the platform's
    -x_P side, its face looking along -x_P, entirely above the ball-joint
    plane: the distal links leave the platform downwards (inside their
    ball-joint cones), so no leg can reach it anywhere in the workspace, and
    -x_P is the widest gap between the legs (the leg pairs leave at azimuths
    0 and +-120 deg).  Its inner face is 70 mm from the tool axis, clear of a
    hole block ahead of the tool (the default 60 mm block, even turned 45 deg
    about its axis, reaches 42 mm).  A fixed camera beside the robot, on the
    -x side and looking along +x_B, sees the marker face on (at home, the
    marker centre is 46 mm above P)."""
    plate_size: float = 0.072
    plate_thickness: float = 0.003
    marker_length: float = 0.04
    marker_id: int = 0
    dictionary: str = "DICT_4X4_50"
    pose: pin.SE3 = PoseField(_default_marker_pose(), label="marker.pose")   # kept and handed out as copies

    def __post_init__(self):
        for name in ("plate_size", "plate_thickness", "marker_length"):
            x = getattr(self, name)
            if not (isinstance(x, (int, float)) and math.isfinite(x) and x > 0):
                raise DesignError(f"marker.{name}", f"must be a positive length (m), got {x!r}")
        if not self.marker_length < self.plate_size:
            raise DesignError("marker.marker_length", f"must be smaller than the plate ({self.plate_size} m), "
                              f"got {self.marker_length}")
        if self.dictionary not in ARUCO_DICTIONARIES:
            close = difflib.get_close_matches(str(self.dictionary), list(ARUCO_DICTIONARIES), n=1)
            hint = f"; did you mean '{close[0]}'?" if close else ""
            raise DesignError("marker.dictionary", f"unknown ArUco dictionary {self.dictionary!r}{hint}")
        n = ARUCO_DICTIONARIES[self.dictionary]
        if isinstance(self.marker_id, bool) or not isinstance(self.marker_id, int) or not 0 <= self.marker_id < n:
            raise DesignError("marker.marker_id", f"must be an integer in [0, {n}) for {self.dictionary}, "
                              f"got {self.marker_id!r}")

    @property
    def border(self) -> float:
        """Width (m) of the white border around the marker's cells on the plate."""
        return 0.5 * (self.plate_size - self.marker_length)


@dataclass(frozen=True, eq=False)
class Design:
    """Validated, immutable design of a 6-URS robot.  Build it with
    :func:`load_design` or :meth:`Design.default`."""
    name: str
    a: np.ndarray
    u: np.ndarray
    b0: np.ndarray
    h: np.ndarray
    c_platform: np.ndarray
    home: pin.SE3 = PoseField()        # each read is a new copy (module docstring)
    working_mode: np.ndarray
    limits: Limits
    yoke: LinkInertia
    proximal: LinkInertia
    distal: LinkInertia
    platform_mass: float
    platform_com: np.ndarray          # platform frame, m
    platform_inertia: np.ndarray      # about the com, platform axes, kg m^2
    motor: MotorData
    drive: DriveData
    shapes: CollisionShapes
    source: str = "<memory>"
    ball_axis: np.ndarray | None = None
    """Ball-joint socket axes (6, 3), unit, platform frame: the legs'
    ``ball_axis`` entries of the design file (the synthesis centres each
    socket on the distal directions the workspace needs); given as None, the
    direction from C_i to B_i at home, filled in when the design is made."""
    marker: MarkerPlate = field(default_factory=MarkerPlate)
    """The ArUco marker plate on the platform (the design file's optional
    ``marker`` section; its defaults when the file has none)."""
    legs: LegConstants = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        _own_arrays(self)                      # arrays passed in (Design(...), replace()) are not aliased
        home = self._home                      # the design's own pose (PoseField), read only here
        if self.ball_axis is None:
            R = home.rotation
            c = self.c_platform @ R.T + home.translation
            with np.errstate(all="ignore"):
                dl = (self.b0 - c) @ R
                axes = dl / np.linalg.norm(dl, axis=1, keepdims=True)
            object.__setattr__(self, "ball_axis", read_only_copy(axes))
        with np.errstate(all="ignore"):        # a degenerate geometry is reported by _validate
            legs = leg_constants(self.a, self.u, self.b0, self.h, self.c_platform, self.working_mode,
                                 home.rotation, home.translation)
        object.__setattr__(self, "legs", legs)

    # derived quantities -----------------------------------------------------
    @property
    def b_length(self) -> np.ndarray:
        """Proximal link lengths |B_i - A_i| (6,), m."""
        return self.legs.blen

    @property
    def moving_mass(self) -> float:
        """Platform plus the six U-joint yokes, proximal and distal links, kg."""
        return self.platform_mass + N_LEGS * (self.yoke.mass + self.proximal.mass + self.distal.mass)

    @classmethod
    def default(cls) -> "Design":
        """The shipped design, ``robot_description/urs6.yaml``."""
        return load_design(default_design_path())

    def replace(self, **changes) -> "Design":
        """A copy with some fields changed, validated again; its ``legs`` are
        derived anew.  ``ball_axis`` is kept unless changed: pass
        ``ball_axis=None`` for the home distal directions of the new geometry."""
        d = replace(self, **changes)
        _validate(d)
        return d


# -------------------------------------------------------------------- the loader
def load_design(path) -> Design:
    """Load and validate a design YAML file; see ``robot_description/urs6.yaml``
    for the format.  Raises :class:`DesignError` naming the bad field."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise DesignError("<file>", f"cannot read {path}: {e}") from e
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise DesignError("<file>", f"{path} is not valid YAML: {e}") from e
    return design_from_dict(data, source=str(path))


def design_from_dict(data: Any, source: str = "<memory>") -> Design:
    """Build a validated :class:`Design` from the parsed YAML mapping."""
    if not isinstance(data, dict):
        raise DesignError("<file>", "the top level must be a mapping")
    _check_keys(data, ("name", "legs", "platform", "home", "working_mode", "limits", "links", "motor", "drive",
                       "collision_shapes", "marker"), "")
    name = str(data.get("name", "unnamed"))

    legs = _get(data, "legs", "")
    if not isinstance(legs, list) or len(legs) != N_LEGS:
        raise DesignError("legs", f"expected a list of {N_LEGS} legs")
    platform = _get(data, "platform", "")
    _check_keys(platform, ("reference_point", "mass", "com", "inertia"), "platform")
    ref = _vector(_get(platform, "reference_point", "platform"), "platform.reference_point")
    a, u, b0, h, c, axes = [], [], [], [], [], []
    for i, leg in enumerate(legs):
        w = f"legs[{i}]"
        _check_keys(leg, ("a", "u", "b0", "h", "c", "ball_axis"), w)
        a.append(_vector(_get(leg, "a", w), f"{w}.a"))
        ui = _vector(_get(leg, "u", w), f"{w}.u")
        if abs(np.linalg.norm(ui) - 1.0) > 1e-6:
            raise DesignError(f"{w}.u", f"must be a unit vector, norm is {np.linalg.norm(ui):.9g}")
        u.append(ui if abs(np.linalg.norm(ui) - 1.0) < 1e-12 else ui / np.linalg.norm(ui))   # written digits kept
        b0.append(_vector(_get(leg, "b0", w), f"{w}.b0"))
        h.append(_number(_get(leg, "h", w), f"{w}.h", positive=True))
        c.append(_vector(_get(leg, "c", w), f"{w}.c") - ref)
        if isinstance(leg, dict) and "ball_axis" in leg:
            ax = _vector(leg["ball_axis"], f"{w}.ball_axis")
            if abs(np.linalg.norm(ax) - 1.0) > 1e-6:
                raise DesignError(f"{w}.ball_axis", f"must be a unit vector, norm is {np.linalg.norm(ax):.9g}")
            axes.append(ax if abs(np.linalg.norm(ax) - 1.0) < 1e-12 else ax / np.linalg.norm(ax))
    if axes and len(axes) != N_LEGS:
        raise DesignError("legs", "give ball_axis for every leg or for none")

    home = _get(data, "home", "")
    _check_keys(home, ("position", "rpy_deg"), "home")
    hp = _vector(_get(home, "position", "home"), "home.position")
    rpy = np.radians(_vector(_get(home, "rpy_deg", "home"), "home.rpy_deg"))
    home_pose = pin.SE3(pin.rpy.rpyToMatrix(*rpy), hp)

    wm = _get(data, "working_mode", "")
    if not isinstance(wm, list) or len(wm) != N_LEGS or any(m not in (0, 1) or isinstance(m, bool) for m in wm):
        raise DesignError("working_mode", f"expected a list of {N_LEGS} branch indices, each 0 or 1, got {wm!r}")

    lim = _get(data, "limits", "")
    _check_keys(lim, ("theta_deg", "spin_deg", "elbow_deg", "ball_cone_half_angle_deg"), "limits")
    th = _theta_limits(_get(lim, "theta_deg", "limits"))
    sp = np.radians(_vector(_get(lim, "spin_deg", "limits"), "limits.spin_deg", 2))
    el = np.radians(_vector(_get(lim, "elbow_deg", "limits"), "limits.elbow_deg", 2))
    cone = math.radians(_number(_get(lim, "ball_cone_half_angle_deg", "limits"),
                                "limits.ball_cone_half_angle_deg", positive=True))
    limits = Limits(theta=read_only_copy(th), spin=(sp[0], sp[1]),
                    elbow=(el[0], el[1]), ball_cone=cone)

    _check_keys(_get(data, "links", ""), ("yoke", "proximal", "distal"), "links")

    def link(key):
        d = _get(_get(data, "links", ""), key, "links")
        w = f"links.{key}"
        _check_keys(d, ("mass", "com_fraction", "inertia_axial", "inertia_transverse"), w)
        return LinkInertia(
            mass=_number(_get(d, "mass", w), f"{w}.mass", positive=True),
            com_fraction=_number(_get(d, "com_fraction", w), f"{w}.com_fraction"),
            axial=_number(_get(d, "inertia_axial", w), f"{w}.inertia_axial", positive=True),
            transverse=_number(_get(d, "inertia_transverse", w), f"{w}.inertia_transverse", positive=True))

    yoke, proximal, distal = link("yoke"), link("proximal"), link("distal")
    for key, l in (("yoke", yoke), ("proximal", proximal), ("distal", distal)):
        if not 0.0 <= l.com_fraction <= 1.0:
            raise DesignError(f"links.{key}.com_fraction", f"must be in [0, 1], got {l.com_fraction}")

    pm = _number(_get(platform, "mass", "platform"), "platform.mass", positive=True)
    pcom = _vector(_get(platform, "com", "platform"), "platform.com") - ref
    pin_ = _get(platform, "inertia", "platform")
    if not isinstance(pin_, list) or len(pin_) != 3:
        raise DesignError("platform.inertia", "expected a 3x3 matrix (list of 3 rows)")
    pI = np.array([_vector(r, f"platform.inertia[{k}]") for k, r in enumerate(pin_)])

    m = _get(data, "motor", "")
    _check_keys(m, [f.name for f in fields(MotorData)], "motor")
    motor = MotorData(
        continuous_torque=_number(_get(m, "continuous_torque", "motor"), "motor.continuous_torque", positive=True),
        peak_torque=_number(_get(m, "peak_torque", "motor"), "motor.peak_torque", positive=True),
        torque_constant=_number(_get(m, "torque_constant", "motor"), "motor.torque_constant", positive=True),
        rotor_inertia=_number(_get(m, "rotor_inertia", "motor"), "motor.rotor_inertia", positive=True),
        encoder_counts=int(_number(_get(m, "encoder_counts", "motor"), "motor.encoder_counts", positive=True)),
        viscous_friction=_number(_get(m, "viscous_friction", "motor"), "motor.viscous_friction", nonnegative=True),
        coulomb_friction=_number(_get(m, "coulomb_friction", "motor"), "motor.coulomb_friction", nonnegative=True))
    dr = _get(data, "drive", "")
    _check_keys(dr, [f.name for f in fields(DriveData)], "drive")
    drive = DriveData(
        continuous_current=_number(_get(dr, "continuous_current", "drive"), "drive.continuous_current", positive=True),
        peak_current=_number(_get(dr, "peak_current", "drive"), "drive.peak_current", positive=True))

    cs = _get(data, "collision_shapes", "")
    _check_keys(cs, [f.name for f in fields(CollisionShapes)], "collision_shapes")
    shapes = CollisionShapes(**{f.name: _number(_get(cs, f.name, "collision_shapes"), f"collision_shapes.{f.name}",
                                                positive=True) for f in fields(CollisionShapes)})

    marker = _marker(data.get("marker", {}))

    design = Design(name=name, a=read_only_copy(a), u=read_only_copy(u), b0=read_only_copy(b0), h=read_only_copy(h),
                    c_platform=read_only_copy(c), home=home_pose, working_mode=np.array(wm, dtype=int),
                    limits=limits, yoke=yoke, proximal=proximal, distal=distal, platform_mass=pm,
                    platform_com=read_only_copy(pcom), platform_inertia=read_only_copy(pI), motor=motor,
                    drive=drive, shapes=shapes, source=source,
                    ball_axis=read_only_copy(np.array(axes)) if axes else None, marker=marker)
    design.working_mode.setflags(write=False)
    _validate(design)
    return design


def _theta_limits(th) -> np.ndarray:
    """``limits.theta_deg``: one ``[lower, upper]`` for every motor, or six of them (one per motor, legs 1..6:
    the stop angles of each motor, e.g. refined by a calibration), degrees -> (6, 2) rad."""
    w = "limits.theta_deg"
    if isinstance(th, (list, tuple)) and len(th) == N_LEGS and all(isinstance(r, (list, tuple)) for r in th):
        return np.radians(np.array([_vector(r, f"{w}[{i}]", 2) for i, r in enumerate(th)]))
    if isinstance(th, (list, tuple)) and len(th) == 2 and not any(isinstance(r, (list, tuple)) for r in th):
        return np.radians(np.tile(_vector(th, w, 2), (N_LEGS, 1)))
    raise DesignError(w, f"expected [lower, upper] (degrees, every motor) or {N_LEGS} such pairs (one per motor), "
                      f"got {th!r}")


def _marker(m) -> MarkerPlate:
    """The optional ``marker`` section: every key optional (the
    :class:`MarkerPlate` defaults), unknown keys refused."""
    if m is None:
        m = {}
    if not isinstance(m, dict):
        raise DesignError("marker", f"expected a mapping, got {type(m).__name__}")
    keys = ("plate_size", "plate_thickness", "marker_length", "marker_id", "dictionary", "position", "rpy_deg")
    _check_keys(m, keys, "marker")
    default = MarkerPlate()
    kw = {k: _number(m[k], f"marker.{k}", positive=True) for k in ("plate_size", "plate_thickness", "marker_length")
          if k in m}
    if "marker_id" in m:
        i = m["marker_id"]
        if isinstance(i, bool) or not isinstance(i, int):
            raise DesignError("marker.marker_id", f"expected an integer, got {i!r}")
        kw["marker_id"] = i
    if "dictionary" in m:
        kw["dictionary"] = str(m["dictionary"])
    p = _vector(m["position"], "marker.position") if "position" in m else default.pose.translation
    R = (pin.rpy.rpyToMatrix(*np.radians(_vector(m["rpy_deg"], "marker.rpy_deg"))) if "rpy_deg" in m
         else default.pose.rotation)
    return MarkerPlate(pose=pin.SE3(R, p), **kw)


def _validate(d: Design) -> None:
    """Consistency checks that span several fields."""
    for i in range(N_LEGS):
        if np.linalg.norm(d.b0[i] - d.a[i]) < 1e-4:
            raise DesignError(f"legs[{i}].b0", "coincides with a (proximal link of zero length)")
        # B_i must not lie on the motor axis, or the motor does not move it
        r = d.b0[i] - d.a[i]
        if np.linalg.norm(r - d.u[i] * (d.u[i] @ r)) < 1e-4:
            raise DesignError(f"legs[{i}].b0", "lies on the motor axis u: the motor cannot move B_i")
    R, p = d.home.rotation, d.home.translation
    c_home = d.c_platform @ R.T + p
    length = np.linalg.norm(c_home - d.b0, axis=1)
    for i in range(N_LEGS):
        if abs(length[i] - d.h[i]) > 1e-9 * max(1.0, d.h[i]):
            raise DesignError(f"legs[{i}].h", f"is {d.h[i]:.12g} m but |C_i - b0_i| at the home pose is "
                              f"{length[i]:.12g} m: b0 must be B_i at home (theta = 0)")
    th = d.limits.theta
    if th.shape != (N_LEGS, 2) or not np.isfinite(th).all():
        raise DesignError("limits.theta_deg", f"expected ({N_LEGS}, 2) finite [lower, upper] stop angles, got "
                          f"shape {th.shape}")
    for i in range(N_LEGS):
        if not th[i, 0] < 0 < th[i, 1]:
            raise DesignError("limits.theta_deg", f"{leg_label(i)}: the range [{math.degrees(th[i, 0]):.6g}, "
                              f"{math.degrees(th[i, 1]):.6g}] deg must contain 0 (the home angle)")
    if not d.limits.spin[0] < 0 < d.limits.spin[1]:
        raise DesignError("limits.spin_deg", "the range must contain 0 (the home spin)")
    e0, e1 = d.limits.elbow
    if not 0 <= e0 < e1 <= math.pi:
        raise DesignError("limits.elbow_deg", "must be an increasing pair within [0, 180]")
    I = d.platform_inertia
    if np.abs(I - I.T).max() > 1e-12 or np.linalg.eigvalsh(I).min() <= 0:
        raise DesignError("platform.inertia", "must be symmetric positive definite")
    if d.motor.peak_torque < d.motor.continuous_torque:
        raise DesignError("motor.peak_torque", "must be >= motor.continuous_torque")
    if d.drive.peak_current < d.drive.continuous_current:
        raise DesignError("drive.peak_current", "must be >= drive.continuous_current")
    # the home pose must be an interior point of the working mode, with theta = 0
    K, L, M = ikp_coefficients(d.legs, c_home[None])
    disc = (L * L + M * M - K * K)[0]
    scale = (2 * d.b_length * d.h) ** 2
    for i in range(N_LEGS):
        if disc[i] <= 1e-6 * scale[i]:
            raise DesignError(f"legs[{i}]", f"the home pose is on the boundary of the workspace of {leg_label(i)} "
                              "(discriminant ~ 0): proximal and distal links are aligned")
    th = leg_branch_angles(K, L, M, disc[None])[0]   # (2, 6)
    for i in range(N_LEGS):
        if abs(th[d.working_mode[i], i]) > 1e-7:
            raise DesignError("working_mode", f"{leg_label(i)}: branch {d.working_mode[i]} gives theta = "
                              f"{th[d.working_mode[i], i]:.3g} rad at home, not 0; use branch "
                              f"{1 - d.working_mode[i]}")
