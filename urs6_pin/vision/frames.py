"""The frame algebra of vision-guided control (paper sec. 7.3, eqs. 47-50), written once: the vision-guided
controller (:mod:`controllers.vision_guided`) and the simulated scene
(:mod:`controllers.scenarios.vision_scene`) both use it.

Frames: camera C (fixed in the world W), base B (moved by the operator on the passive arm), platform P, marker
M.  Poses are ``pin.SE3`` (4x4 accepted), ``T_X_Y`` the frame Y in the frame X, m.  Known: ``T_P_M``, the
marker's fixed placement on the platform (:func:`marker_on_platform`: the design's ``marker``); measured:
``T_C_M``, the marker in the camera (the vision packet), and ``T_B_P``, the platform in the base (the DKP from
the encoders) at the capture time of that image.  The camera in the base frame closes the loop camera ->
marker -> platform -> base (eqs. 48-49, :func:`camera_in_base`)::

    T_B_C = T_B_P  T_P_M  T_C_M^-1

and, the other way round, the marker the camera sees from where it is (:func:`marker_in_camera`)::

    T_C_M = T_B_C^-1  T_B_P  T_P_M.

The target marker pose ``T_C_M*`` (camera frame) gives the target pose of the platform in the base frame
(eqs. 47, 50, :func:`target_platform_pose`)::

    T_B_P* = T_B_C  T_C_M*  T_P_M^-1.

The paper's eq. 50 is the position part of this with the orientation held constant: ``m_o = p + R_BP m_m|P +
R_BC (m_o|C - m_m|C)``, the target marker point in the base frame; with the platform at a given orientation
``R`` the target position of P is the one that puts the marker's origin on its target point,
``p* = T_B_C t_C_M* - R t_P_M`` (:func:`target_platform_position`).
"""
from __future__ import annotations

import numpy as np
import pinocchio as pin

from urs6_pin.inputs import as_float_array, as_pose
from urs6_pin.model.design import Design

__all__ = ["marker_on_platform", "camera_in_base", "marker_in_camera", "target_platform_pose",
           "target_platform_position"]


def marker_on_platform(design: Design) -> pin.SE3:
    """``T_P_M``: the marker's placement in the platform frame, ``design.marker.pose`` (the design file's
    ``marker`` section, :class:`urs6_pin.model.design.MarkerPlate`: a 72 mm plate holding the 40 mm marker on a
    bracket at the platform's -x side, its face looking along -x_P, 46 mm above P and 73 mm from the tool
    axis; the collision model checks it against the legs, tests/test_collision.py)."""
    return pin.SE3(as_pose(design.marker.pose, "design.marker.pose"))


def camera_in_base(T_B_P, T_P_M, T_C_M) -> pin.SE3:
    """``T_B_C = T_B_P T_P_M T_C_M^-1`` (eqs. 48-49): the camera in the base frame from the platform pose
    (DKP, at the capture time), the marker on the platform and the measured marker in the camera."""
    return as_pose(T_B_P, "T_B_P") * as_pose(T_P_M, "T_P_M") * as_pose(T_C_M, "T_C_M").inverse()


def marker_in_camera(T_B_C, T_B_P, T_P_M) -> pin.SE3:
    """``T_C_M = T_B_C^-1 T_B_P T_P_M``: the marker in the camera frame, seen by a camera at ``T_B_C`` with the
    platform at ``T_B_P`` (the inverse of :func:`camera_in_base`: what the camera would measure).  The camera
    and the platform may be given in any one frame: the base B, or the world W with ``T_W_C`` and
    ``T_W_B T_B_P`` (the simulated scene's truth)."""
    return as_pose(T_B_C, "T_B_C").actInv(as_pose(T_B_P, "T_B_P") * as_pose(T_P_M, "T_P_M"))


def target_platform_pose(T_B_C, T_C_M_target, T_P_M) -> pin.SE3:
    """``T_B_P* = T_B_C T_C_M* T_P_M^-1`` (eqs. 47, 50 in full): the platform pose that puts the marker at its
    target pose ``T_C_M*`` in the camera frame."""
    return as_pose(T_B_C, "T_B_C") * as_pose(T_C_M_target, "T_C_M_target") * as_pose(T_P_M, "T_P_M").inverse()


def target_platform_position(T_B_C, marker_target_in_camera, T_P_M, rotation) -> np.ndarray:
    """Position (3,) of P, base frame, m, that puts the marker origin at ``marker_target_in_camera`` (3,), m,
    camera frame, with the platform at orientation ``rotation`` (3, 3; the home orientation):
    ``p* = T_B_C m* - R t_P_M`` (eq. 50 with a constant orientation)."""
    m = as_pose(T_B_C, "T_B_C").act(as_float_array(marker_target_in_camera, "marker_target_in_camera", (3,)))
    return m - np.asarray(rotation, dtype=float) @ as_pose(T_P_M, "T_P_M").translation
