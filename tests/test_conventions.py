"""The conventions of urs6_pin.conventions hold across modules: one meaning of
"wrench" (always on the platform; statics, inverse dynamics, feedforward and
the simulator agree on it), and no module reaching into another's private
names."""
import ast
import dataclasses
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import urs6_pin as u
from urs6_pin.dynamics import MotorDynamics
from urs6_pin.dynamics.feedforward import Feedforward
from urs6_pin.model.statics import joint_torques, platform_wrench
from urs6_pin.sim import Simulator

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("urs6_pin", "controllers", "robot_description")
SCANNED = [p for d in ("urs6_pin", "controllers", "benchmarks", "examples") for p in sorted((ROOT / d).rglob("*.py"))]


def test_one_wrench_through_statics_inverse_dynamics_feedforward_and_the_simulator(design, target, rng):
    """An external wrench w on the platform, gravity off: the motors hold it
    with tau = K J^-T (-w) (statics: the actuation wrench balances it, and it
    is what the platform pushes back with); the reference inverse dynamics
    and the feedforward at rest give the same torques; in the simulator those
    currents hold the platform still under w, and without them w pushes the
    platform along its force."""
    for pose in target.sample_poses(design, 3, rng):
        w = np.concatenate([rng.normal(0, 3.0, 3), rng.normal(0, 0.1, 3)])
        tau_statics = joint_torques(design, pose, -w)
        assert np.allclose(platform_wrench(design, pose, tau_statics), -w, atol=1e-12)
        tau_id = MotorDynamics(design, gravity=(0, 0, 0)).inverse_dynamics(pose, external_wrench=w,
                                                                           friction=False).torques
        tau_ff = Feedforward(design, gravity=(0, 0, 0)).torques(pose, None, None, w, friction=False)
        scale = np.abs(tau_statics).max()
        assert np.abs(tau_id - tau_statics).max() < 1e-10 * scale
        assert np.abs(tau_ff - tau_statics).max() < 1e-10 * scale

        sim = Simulator(design, world_gravity=(0, 0, 0), friction=False, initial_pose=pose)
        sim.external_wrench = w
        for _ in range(200):
            sim.command_currents(tau_statics / design.motor.torque_constant)
            sim.advance()
        assert np.abs(sim.platform_pose.translation - pose.translation).max() < 1e-7
        assert np.abs(pin.log3(pose.rotation.T @ sim.platform_pose.rotation)).max() < 1e-6
        sim.reset(pose)
        sim.external_wrench = np.concatenate([w[:3], np.zeros(3)])
        sim.command_currents(np.zeros(6))
        sim.advance(0.02)
        moved = sim.platform_pose.translation - pose.translation
        assert moved @ w[:3] > 0.5 * np.linalg.norm(moved) * np.linalg.norm(w[:3])   # along the push


def _imported_private_names(path: Path):
    """(line, module, name) of every underscore name this file imports from a
    module of the project, and every access to a private attribute of an
    object that is not ``self``/``cls``."""
    tree = ast.parse(path.read_text(), filename=str(path))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            mod = node.module or ""
            local = node.level > 0 or mod.split(".")[0] in PACKAGES
            for a in node.names:
                if local and a.name.startswith("_") and not a.name.startswith("__"):
                    out.append((node.lineno, mod, a.name))
        elif isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__"):
            base = node.value
            if isinstance(base, ast.Name) and base.id in ("self", "cls"):
                continue
            if node.attr in ("_replace", "_fields", "_asdict", "_make"):      # NamedTuple's public API
                continue
            out.append((node.lineno, ast.unparse(base), node.attr))
    return out


@pytest.mark.parametrize("path", SCANNED, ids=[str(p.relative_to(ROOT)) for p in SCANNED])
def test_no_module_takes_another_modules_private_names(path):
    bad = _imported_private_names(path)
    assert not bad, f"{path.relative_to(ROOT)} uses private names of other modules: {bad}"


def test_the_private_name_check_can_fail(tmp_path):
    f = tmp_path / "m.py"
    f.write_text("from urs6_pin.model.kinematics import _secret\nfrom .legs import fine\nx = other._hidden\n"
                 "y = self._mine\n")
    assert [(line, name) for line, _, name in _imported_private_names(f)] == [(1, "_secret"), (3, "_hidden")]


def _snapshot(value):
    """A comparable copy of a value the design hands out."""
    if isinstance(value, pin.SE3):
        return ("SE3", value.homogeneous.tolist())
    if isinstance(value, np.ndarray):
        return ("array", value.dtype.str, value.shape, value.tolist())
    if isinstance(value, (tuple, list)):
        return tuple(_snapshot(v) for v in value)
    if dataclasses.is_dataclass(value):
        return None                               # walked field by field
    return value


def _mutate(value) -> None:
    """Change ``value`` in place in every way it allows: an SE3 randomised,
    a writeable array changed (a read-only one must refuse), a tuple's
    elements likewise."""
    if isinstance(value, pin.SE3):
        value.setRandom()
        value.translation[0] += 1.0
    elif isinstance(value, np.ndarray):
        if value.flags.writeable:
            value[...] = value + 1
        else:
            with pytest.raises(ValueError):
                value.flat[0] = 1
    elif isinstance(value, (tuple, list)):
        for v in value:
            _mutate(v)


def _mutation_leaks(obj, path: str) -> list[str]:
    """Paths of the values ``obj`` (a dataclass) hands out through which the
    object can be changed: a field assignment that succeeds, an in-place
    change of a field's or a property's value that a fresh read shows, a
    dict, list or set in its state.  Nested dataclasses are walked."""
    leaks = []
    cls = type(obj)
    names = [f.name for f in dataclasses.fields(obj)]
    names += [n for n in dir(cls) if isinstance(getattr(cls, n, None), property)]
    for name in names:
        value = getattr(obj, name)
        where = f"{path}.{name}"
        try:
            setattr(obj, name, value)
            leaks.append(f"{where} (assignable)")
        except dataclasses.FrozenInstanceError:
            pass
        if isinstance(value, (dict, list, set)):
            leaks.append(f"{where} (a mutable {type(value).__name__})")
        if dataclasses.is_dataclass(value):
            leaks += _mutation_leaks(value, where)
            continue
        before = _snapshot(value)
        _mutate(value)
        if _snapshot(getattr(obj, name)) != before:
            leaks.append(where)
    return leaks


def test_the_design_holds_no_mutable_state():
    """Everything a design hands out (arrays, poses, the nested dataclasses'
    fields, the derived properties) is changed in every way it allows, and a
    fresh read is the same: the design is immutable (urs6_pin.inputs: copies)."""
    d = u.Design.default()                                 # not the session fixture: the test tries to change it
    fresh = u.Design.default()
    assert not hasattr(d, "_cache")
    assert _mutation_leaks(d, "design") == []
    assert _snapshot(d.home) == _snapshot(fresh.home) and _snapshot(d.marker.pose) == _snapshot(fresh.marker.pose)
    assert np.array_equal(d.legs.klm_flat, fresh.legs.klm_flat)
    # what was given to replace() is copied, not aliased
    a = np.array(d.a)
    d2 = d.replace(a=a)
    a[0, 0] += 1.0
    assert d2.a[0, 0] == d.a[0, 0] and not d2.a.flags.writeable
    home = d.home
    d3 = d.replace(home=home)
    home.translation[2] += 0.01
    assert _snapshot(d3.home) == _snapshot(fresh.home)


def test_the_mutation_walk_finds_what_leaks():
    """The walk above reports a kept SE3, a writeable array and an assignable
    field (so that its empty answer on the design means something)."""
    @dataclasses.dataclass(frozen=True)
    class Leaky:
        pose: pin.SE3
        values: np.ndarray

    @dataclasses.dataclass
    class Open:
        x: float = 1.0

    @dataclasses.dataclass(frozen=True)
    class Holder:
        leaky: Leaky
        inner: Open

    h = Holder(Leaky(pin.SE3.Identity(), np.zeros(3)), Open())
    assert sorted(_mutation_leaks(h, "h")) == ["h.inner.x (assignable)", "h.leaky.pose", "h.leaky.values"]


def test_every_owner_of_a_model_defaults_to_standard_gravity_down(design):
    """The one constant, as every owner of a model uses it by default: 9.80665
    m/s^2 (ISO 80000-3's standard acceleration of gravity) along -z of the base
    frame, the base upright (``conventions``)."""
    from urs6_pin.dynamics import Feedforward, MotorDynamics
    from urs6_pin.sim import Simulator

    iso = np.array([0.0, 0.0, -9.80665])
    assert np.array_equal(u.GRAVITY_DOWN, iso) and u.STANDARD_GRAVITY == 9.80665
    for owner in (MotorDynamics(design), Feedforward(design), Simulator(design)):
        assert np.array_equal(owner.gravity, iso), type(owner).__name__
