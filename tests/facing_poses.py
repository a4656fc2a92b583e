"""Random target poses that face a camera, for the vision tests and benchmarks (not library code): the
tests import this module from their own folder, ``benchmarks/bench_vision*.py`` put ``tests/`` on
``sys.path`` for it.

Frames and units: poses ``pin.SE3`` of the target (marker) frame in the camera frame
(:mod:`urs6_pin.vision.camera`), m and deg as named.
"""
from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from urs6_pin.vision import facing_angle

__all__ = ["sample_facing_poses", "facing_random_walk"]


def sample_facing_poses(rng: np.random.Generator, n: int, distance: float = 0.55, max_angle_deg: float = 30.0,
                        lateral=(0.08, 0.06)) -> list[pin.SE3]:
    """``n`` random target poses in the camera frame: centre at depth ``distance`` (m) and lateral offsets
    uniform in +-``lateral`` (x, y; m), facing angle (:func:`facing_angle`) uniform over the solid angle of the
    cone of half-angle ``max_angle_deg``, rotation about the target normal uniform."""
    out = []
    for _ in range(int(n)):
        p = np.array([rng.uniform(-lateral[0], lateral[0]), rng.uniform(-lateral[1], lateral[1]), distance])
        v = -p / np.linalg.norm(p)
        ct = rng.uniform(math.cos(math.radians(max_angle_deg)), 1.0)
        st, ph = math.sqrt(1 - ct * ct), rng.uniform(0, 2 * math.pi)
        a = np.cross(v, [1.0, 0, 0])
        a /= np.linalg.norm(a)
        b = np.cross(v, a)
        z = ct * v + st * (math.cos(ph) * a + math.sin(ph) * b)
        x0 = np.cross([0, 1.0, 0], z)
        x0 /= np.linalg.norm(x0)
        y0 = np.cross(z, x0)
        g = rng.uniform(0, 2 * math.pi)
        x = math.cos(g) * x0 + math.sin(g) * y0
        out.append(pin.SE3(np.column_stack([x, np.cross(z, x), z]), p))
    return out


def facing_random_walk(rng: np.random.Generator, n: int, start: pin.SE3 | None = None, step_m: float = 0.001,
                       step_deg: float = 0.7, distance: float = 0.55, max_angle_deg: float = 30.0,
                       lateral=(0.08, 0.06), depth_range: float = 0.03) -> list[pin.SE3]:
    """A smooth sequence of ``n`` target poses (a tracking test): random steps of std ``step_m`` (m, per axis,
    a third of it in depth) and ``step_deg`` (deg, per axis, in the target frame), a step that would leave the
    region of :func:`sample_facing_poses` (or depth ``distance`` +- ``depth_range``) being drawn again."""
    T = sample_facing_poses(rng, 1, distance, max_angle_deg, lateral)[0] if start is None else start
    lim = math.radians(max_angle_deg)
    out = []
    while len(out) < n:
        step = np.r_[rng.normal(0, step_m, 3) * (1, 1, 1 / 3), rng.normal(0, math.radians(step_deg), 3)]
        T2 = T * pin.exp6(step)
        p = T2.translation
        if (facing_angle(T2) > lim or abs(p[0]) > lateral[0] or abs(p[1]) > lateral[1]
                or abs(p[2] - distance) > depth_range):
            continue
        T = T2
        out.append(T)
    return out

