"""Workspace classification on hand-checked poses."""
import math

import numpy as np
import pinocchio as pin

import urs6_pin as u
from urs6_pin.workspace import classify


def _cls(design, poses, **kw):
    R = np.array([M.rotation for M in poses])
    P = np.array([M.translation for M in poses])
    return classify(design, R, P, **kw)


def test_home_is_useful_and_far_is_out_of_reach(design):
    far = pin.SE3(design.home.rotation, design.home.translation + [0.5, 0, 0])
    c = _cls(design, [design.home, far], force_threshold=1.0)
    assert c.ok.tolist() == [True, False]
    assert not c.reachable[1] and not c.regular[1] and c.k_min[1] == 0 and c.det_sign[1] == 0
    assert c.force[0] > 1.0


def test_edge_of_a_leg_is_not_regular(design):
    """At the edge of leg reach (discriminant -> 0) K_ii -> 0: reachable, not regular."""
    lo, hi = 0.0, 0.5
    d = np.array([1.0, 0, 0])
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        try:
            u.inverse_kinematics(design, pin.SE3(design.home.rotation, design.home.translation + mid * d))
            lo = mid
        except u.UnreachablePose:
            hi = mid
    edge = pin.SE3(design.home.rotation, design.home.translation + lo * d)
    c = _cls(design, [edge])
    assert c.reachable[0] and not c.regular[0] and c.k_min[0] < 1e-3


def test_cone_and_elbow_limits(design):
    """Tilting the platform at home by 10, 40 and 60 deg: the cone criterion
    agrees with the largest angle between each distal link and its socket
    axis, and 60 deg of tilt leaves a 55 deg cone."""
    poses = [pin.SE3(u.tilt_torsion_to_rotation(az, math.radians(t), 0.0), design.home.translation)
             for t in (10, 40, 60) for az in (0.0, 2.0)]
    c = _cls(design, poses)
    for M, reach, cone in zip(poses, c.reachable, c.cone_ok):
        if not reach:
            continue
        theta = u.inverse_kinematics(design, M)
        b = u.proximal_points(design, theta)
        cpts = u.platform_points(design, M)
        dl = (M.rotation.T @ (b - cpts).T).T / design.h[:, None]
        ang = np.degrees(np.arccos(np.clip((dl * design.ball_axis).sum(1), -1, 1)))
        assert cone == (ang.max() <= math.degrees(design.limits.ball_cone))
    assert c.cone_ok[0] and c.elbow_ok[0]                 # 10 deg tilt: inside every limit
    assert c.reachable[-1] and not c.cone_ok[-1]          # 60 deg tilt: beyond the cone
