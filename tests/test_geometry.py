"""Parametric geometries, build_design and the design writer."""
import math

import numpy as np
import pytest

import urs6_pin as u
from urs6_pin.analysis.geometry import LegGeometry, SymmetricGeometry, build_design, leg_points
from urs6_pin.exceptions import DesignError
from urs6_pin.model.design import load_design
from urs6_pin.model.design_writer import design_yaml, write_design

G = SymmetricGeometry(base_radius=0.13, base_half_angle=0.5, axis_azimuth=-1.8, axis_elevation=-0.4,
                      crank_length=0.077, crank_angle=-1.3, platform_radius=0.024, platform_half_angle=0.25,
                      home_height=0.4)


def test_symmetric_pairs_are_mirror_images_and_three_fold():
    a, uu, b0, c, home = leg_points(G)
    for pair in range(3):
        g = 2 * math.pi * pair / 3
        n = np.array([-math.sin(g), math.cos(g), 0.0])           # normal of the pair's bisecting plane
        M = np.eye(3) - 2 * np.outer(n, n)
        i, j = 2 * pair, 2 * pair + 1
        assert np.allclose(M @ a[i], a[j]) and np.allclose(M @ b0[i], b0[j]) and np.allclose(M @ c[i], c[j])
        assert np.allclose(-(M @ uu[i]), uu[j])                   # mirrored axis, negated
        Rz = np.array([[math.cos(g), -math.sin(g), 0], [math.sin(g), math.cos(g), 0], [0, 0, 1]])
        assert np.allclose(Rz @ a[0], a[i]) and np.allclose(Rz @ uu[0], uu[i]) and np.allclose(Rz @ b0[0], b0[i])
    assert np.allclose(np.linalg.norm(uu, axis=1), 1)
    assert np.allclose(np.einsum("ij,ij->i", b0 - a, uu), np.einsum("ij,ij->i", b0 - a, uu)[0])
    assert np.allclose(np.linalg.norm(b0 - a, axis=1), G.crank_length)
    assert np.allclose(np.einsum("ij,ij->i", b0 - a, uu), 0)      # the crank is perpendicular to u


def test_leg_geometry_vector_round_trip_and_expansion():
    lg = G.legs()
    x = lg.to_vector()
    assert x.shape == (49,)
    assert LegGeometry.from_vector(x) == lg
    assert all(np.allclose(p, q) for p, q in zip(leg_points(lg), leg_points(G)))
    assert SymmetricGeometry.from_vector(G.to_vector()) == G
    with pytest.raises(DesignError, match="base_radius"):
        LegGeometry(*([(1.0,) * 5] + [(0.0,) * 6] * 7), home_height=0.3)


def test_build_design_keeps_the_template_and_rescales_with_the_geometry(design):
    d = build_design(G, design, name="g")
    assert d.name == "g" and d.motor == design.motor and d.limits.ball_cone == design.limits.ball_cone
    assert np.allclose(u.inverse_kinematics(d, d.home), 0, atol=1e-9)          # theta = 0 at home
    bl = d.b_length.mean()
    assert math.isclose(d.proximal.transverse / design.proximal.transverse, (bl / design.b_length.mean()) ** 2,
                        rel_tol=1e-6)
    assert 0 <= d.shapes.platform_radius - (np.linalg.norm(d.c_platform, axis=1).max() + 0.01) < 1e-3
    axes = np.tile([0, 0, -1.0], (6, 1))
    assert np.array_equal(build_design(G, design, ball_axis=axes).ball_axis, axes)
    with pytest.raises(DesignError, match="zero length"):
        build_design(SymmetricGeometry(crank_length=1e-6), design)


def test_design_file_round_trip(design, tmp_path):
    d = build_design(G, design, name="written", ball_axis=np.tile([0.0, 0.6, -0.8], (6, 1)))
    p = write_design(d, tmp_path / "d.yaml", "a header\nover two lines")
    text = p.read_text()
    assert "# a header\n# over two lines" in text and "ball_axis" in text
    e = load_design(p)
    for f in ("a", "u", "b0", "h", "c_platform", "platform_inertia", "ball_axis"):
        assert np.allclose(getattr(e, f), getattr(d, f), rtol=0, atol=1e-14), f
    assert (e.motor, e.drive, e.shapes, e.proximal, e.distal, e.name) == (d.motor, d.drive, d.shapes, d.proximal,
                                                                          d.distal, d.name)
    assert np.array_equal(e.working_mode, d.working_mode)
    # the shipped file is what the writer makes of it (apart from its header)
    body = lambda s: s[s.index("name:"):]                                         # noqa: E731
    assert body(design_yaml(design)) == body(u.default_design_path().read_text())


def test_ball_axis_entries_are_validated(design, tmp_path):
    text = design_yaml(build_design(G, design, ball_axis=np.tile([0.0, 0.6, -0.8], (6, 1))))
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("ball_axis: [0, 0.6, -0.8]", "ball_axis: [0, 0.6, -0.9]", 1))
    with pytest.raises(DesignError, match=r"legs\[0\].ball_axis"):
        load_design(bad)
    import yaml

    from urs6_pin.model.design import design_from_dict
    data = yaml.safe_load(text)
    del data["legs"][3]["ball_axis"]
    with pytest.raises(DesignError, match="every leg or for none"):
        design_from_dict(data)
