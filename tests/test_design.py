"""The design file: loading, validation, and the errors that name the field."""
import copy
import math

import numpy as np
import pytest
import yaml

import urs6_pin as u
from urs6_pin.model.design import default_design_path, design_from_dict


@pytest.fixture(scope="module")
def raw():
    return yaml.safe_load(default_design_path().read_text())


def test_default_design_loads_with_the_papers_figures(design):
    assert design.a.shape == design.u.shape == design.b0.shape == design.c_platform.shape == (6, 3)
    assert design.h.shape == (6,)
    assert np.allclose(np.linalg.norm(design.u, axis=1), 1.0)
    assert 0.2 <= design.moving_mass <= 0.3                      # paper sec. 5: 200-300 g
    assert design.motor.continuous_torque == 1.0                 # paper sec. 6
    assert design.motor.encoder_counts == 4096                   # paper sec. 6
    assert design.drive.peak_current * design.motor.torque_constant >= design.motor.peak_torque
    assert not design.a.flags.writeable


def _bad(raw, path, value):
    d = copy.deepcopy(raw)
    node = d
    for k in path[:-1]:
        node = node[k]
    if value is KeyError:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return d


@pytest.mark.parametrize("path, value, field", [
    (("legs", 2, "u"), [1.0, 1.0, 0.0], "legs[2].u"),                    # non-unit axis
    (("legs", 1, "h"), -0.1, "legs[1].h"),                               # negative length
    (("legs", 3, "a"), [0.0, float("nan"), 0.0], "legs[3].a[1]"),        # NaN
    (("legs", 0, "b0"), KeyError, "legs[0].b0"),                         # missing field
    (("legs", 4, "h"), 0.3, "legs[4].h"),                                # inconsistent with b0 and home
    (("motor", "torque_constant"), "fast", "motor.torque_constant"),    # not a number
    (("motor", "peak_torque"), 0.5, "motor.peak_torque"),               # below continuous
    (("working_mode",), [0, 0, 2, 0, 0, 0], "working_mode"),
    (("limits", "theta_deg"), [10.0, 20.0], "limits.theta_deg"),
    (("platform", "inertia"), [[1, 0, 0], [0, -1, 0], [0, 0, 1]], "platform.inertia"),
    (("home", "position"), [0.0, 0.0], "home.position"),
    (("links", "distal", "mass"), 0.0, "links.distal.mass"),
])
def test_malformed_design_names_the_field(raw, path, value, field):
    with pytest.raises(u.DesignError) as e:
        design_from_dict(_bad(raw, path, value))
    assert e.value.field == field
    assert field in str(e.value)


def test_wrong_working_mode_is_caught(raw):
    d = _bad(raw, ("working_mode",), [1 - m for m in raw["working_mode"]])
    with pytest.raises(u.DesignError) as e:
        design_from_dict(d)
    assert e.value.field == "working_mode" and "use branch" in str(e.value)


def test_unreadable_files(tmp_path):
    with pytest.raises(u.DesignError):
        u.load_design(tmp_path / "missing.yaml")
    p = tmp_path / "bad.yaml"
    p.write_text("legs: [1, 2\n")
    with pytest.raises(u.DesignError):
        u.load_design(p)
    p.write_text("- just a list\n")
    with pytest.raises(u.DesignError):
        u.load_design(p)


def test_replace_revalidates(design):
    with pytest.raises(u.DesignError):
        design.replace(h=design.h * 1.1)
    assert math.isclose(design.replace(name="copy").h[0], design.h[0])


def test_a_design_pickles_and_holds_no_scratch_state(design):
    import pickle

    from urs6_pin.collision import SelfCollisionChecker
    u.inverse_kinematics(design, design.home)
    SelfCollisionChecker(design).check_pose(design.home)          # owns its coal objects: the design does not
    d = pickle.loads(pickle.dumps(design))
    assert np.array_equal(d.a, design.a) and d.home.isApprox(design.home)
    assert np.array_equal(d.legs.klm_flat, design.legs.klm_flat)
    assert np.allclose(u.inverse_kinematics(d, design.home), 0, atol=1e-12)
    # every array the design holds is read-only
    import dataclasses
    arrays = [getattr(design, f.name) for f in dataclasses.fields(design)]
    arrays += [getattr(design.legs, f.name) for f in dataclasses.fields(design.legs)]
    for a in arrays:
        if isinstance(a, np.ndarray):
            assert not a.flags.writeable


# ------------------------------------------------------------------ the marker plate
def test_the_marker_section_is_optional_and_round_trips(raw, design):
    """Without a ``marker`` section the defaults of MarkerPlate (those of the
    shipped file); the shipped file's values read back as written; the
    writer writes the section and it loads again to the same plate."""
    from urs6_pin.model.design import MarkerPlate
    from urs6_pin.model.design_writer import design_yaml
    d = copy.deepcopy(raw)
    del d["marker"]
    plain = design_from_dict(d).marker
    default = MarkerPlate()
    assert (plain.plate_size, plain.marker_length, plain.marker_id, plain.dictionary) == (0.072, 0.04, 0, "DICT_4X4_50")
    assert plain.pose.isApprox(default.pose, 1e-15)
    mk = design.marker
    assert mk.pose.isApprox(default.pose, 1e-15) and mk.border == pytest.approx(0.016)
    assert np.allclose(mk.pose.translation, raw["marker"]["position"])
    assert np.allclose(mk.pose.rotation, [[0, 0, -1], [-1, 0, 0], [0, 1, 0]], atol=1e-15)   # face along -x_P
    again = design_from_dict(yaml.safe_load(design_yaml(design))).marker
    assert again.pose.isApprox(mk.pose, 1e-15) and again.dictionary == mk.dictionary and again.marker_id == 0
    partial = copy.deepcopy(raw)
    partial["marker"] = {"marker_id": 7}
    assert design_from_dict(partial).marker.marker_id == 7 and design_from_dict(partial).marker.pose.isApprox(mk.pose)


@pytest.mark.parametrize("key, value, field", [
    ("plate_sise", 0.07, "marker.plate_sise"),                   # misspelt key
    ("plate_size", -0.07, "marker.plate_size"),
    ("marker_length", 0.08, "marker.marker_length"),             # larger than the plate
    ("marker_id", 50, "marker.marker_id"),                       # DICT_4X4_50 has 0..49
    ("marker_id", 1.5, "marker.marker_id"),
    ("dictionary", "DICT_4X4_5O", "marker.dictionary"),
    ("position", [0, 0], "marker.position"),
    ("rpy_deg", [0, 0, "x"], "marker.rpy_deg[2]"),
])
def test_a_bad_marker_section_names_the_field(raw, key, value, field):
    d = copy.deepcopy(raw)
    d["marker"][key] = value
    with pytest.raises(u.DesignError) as e:
        design_from_dict(d)
    assert e.value.field == field


# ------------------------------------------------------------------ per-motor stop angles
def test_theta_limits_per_motor_load_write_and_read_back(raw, design):
    """``limits.theta_deg`` takes one [lower, upper] for every motor or six pairs (one per motor, legs 1..6);
    the writer writes the one range as the shipped file has it, and six pairs when they differ, which load
    back to the same angles."""
    from urs6_pin.model.design_writer import design_yaml
    assert np.array_equal(design.limits.theta, np.radians(np.tile(raw["limits"]["theta_deg"], (6, 1))))
    assert "theta_deg: [{:.15g}, {:.15g}]\n".format(*raw["limits"]["theta_deg"]) in design_yaml(design)
    stops = [[-51.0 - 0.37 * i, 90.0 - 0.1 * i] for i in range(6)]
    d = copy.deepcopy(raw)
    d["limits"]["theta_deg"] = stops
    per_motor = design_from_dict(d)
    assert np.allclose(np.degrees(per_motor.limits.theta), stops, rtol=0, atol=1e-12)
    again = design_from_dict(yaml.safe_load(design_yaml(per_motor)))
    assert np.allclose(again.limits.theta, per_motor.limits.theta, rtol=0, atol=1e-14)
    replaced = design.replace(limits=per_motor.limits)           # the same through Design.replace
    assert np.array_equal(replaced.limits.theta, per_motor.limits.theta)


@pytest.mark.parametrize("value, says", [
    ([[-50, 90]] * 5, "6 such pairs"),                          # five pairs
    ([[-50, 90]] * 5 + [[10, 90]], "leg 6 (index 5)"),          # one motor's range without 0
    ([[-50, 90]] * 5 + [[-50, "x"]], "limits.theta_deg[5][1]"),  # not a number
    ([-50, 90, 3], "6 such pairs"),
])
def test_theta_limits_per_motor_errors_name_the_field(raw, value, says):
    d = copy.deepcopy(raw)
    d["limits"]["theta_deg"] = value
    with pytest.raises(u.DesignError) as e:
        design_from_dict(d)
    assert e.value.field.startswith("limits.theta_deg") and says in str(e.value)
