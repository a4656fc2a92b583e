"""Write a Design as a commented design YAML file (the format of
``robot_description/urs6.yaml``, read back by urs6_pin.load_design).

The comments say where each value not taken from the paper comes from; they
are those of the shipped design, whose masses and shapes the synthesis keeps
(urs6_pin.analysis.geometry.build_design rescales what depends on the geometry).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin

from urs6_pin.model.design import Design, LinkInertia

__all__ = ["design_yaml", "write_design"]

TEMPLATE = """\
# urs6 design data: geometry, working mode, limits, masses, motors, drives.
# SI units (m, kg, s, N, Nm, A); angles in degrees where the key ends in _deg.
# Frames and vector orders: urs6_pin/conventions.py.  Loaded and validated by
# urs6_pin.load_design(); regenerate the URDF after editing: `urs6 urdf`.
#
{header}
name: {name}

# One entry per leg (the paper's legs 1..6 are entries 0..5):
#   a   base point A_i (base frame)            u  unit motor axis u_i (base frame)
#   b0  B_i at theta_i = 0, i.e. at home       h  distal link length |C_i - B_i|
#   c   ball-joint centre C_i (platform body frame)
#   ball_axis  (optional) unit axis of the ball-joint socket, platform frame;
#              without it the socket is centred on the home distal link
legs:
{legs}
platform:
  # reference point P (the pose's origin) in the platform body frame: the
  # centre of the ball-joint circle.  The tool point is set by the controllers.
  reference_point: [0.0, 0.0, 0.0]
  # pocketed aluminium plate with tool flange, estimate: 50 g, as a disc of
  # radius {s.platform_radius:.3f} m (I_zz = m r^2 / 2, I_xx = I_yy = m r^2 / 4)
  mass: {pm:.3f}
  com: {pcom}
  inertia: {pI}

home:
  position: {hp}
  rpy_deg: {rpy}

# IKP branch of each leg in the working mode (0: eq. 10 root, K_ii > 0;
# 1: eq. 11 root, K_ii < 0); the one that gives theta = 0 at home.
working_mode: {mode}

limits:
  # crank end stops about home, [lower, upper] (one pair for every motor, or
  # six, legs 1..6).  Homing finds each encoder's zero on the lower stops,
  # all six cranks going down together (theta(s) = s theta_lo).  The shipped
  # design's -52 deg, chosen after the synthesis, is the lowest lower stop
  # that path reaches 1 mm clear of self-collision (urs6_pin.calibration.
  # homing_plan: 1.06 mm; leg 4's distal link meets motor 4 near -53 deg),
  # and keeps the verified workspace (10 cm sphere, tilt 30 deg, torsion
  # +-60 deg), which needs -51.8 deg at the lowest; 90 deg is our choice
  # (that workspace needs up to +66 deg).  Interference with the base plate
  # is the collision checker's business, urs6_pin.collision.
  theta_deg: {theta}
  # spin: second dof of the U joint (proximal link about its axis A_i B_i),
  # typical of a cross-pin universal joint (our choice)
  spin_deg: [{sp0:.6g}, {sp1:.6g}]
  # interior angle between proximal and distal link at B_i (clevis clearance)
  elbow_deg: [{el0:.6g}, {el1:.6g}]
  # ball joint: half-angle of the cone about the home distal direction (a
  # rod-end ball joint with an extended housing reaches 40-55 deg)
  ball_cone_half_angle_deg: {cone:.6g}

links:
  # U-joint cross and pins at A_i (estimate: 4 g steel, about a point)
  yoke: {yoke}
  # aluminium tube 10/8 mm, {bl:.3f} m (12 g), plus bearing and clevis at B_i
  # (6 g): estimate 18 g; I_t = m L^2 / 12, I_a = m r^2
  proximal: {proximal}
  # carbon tube 8/6 mm, {hl:.3f} m (12 g), with an aluminium clevis and a
  # ball-joint housing at the ends (6 g): estimate 18 g
  distal: {distal}

motor:
  # Maxon EC 90 flat, 260 W, direct drive (paper sec. 6)
  continuous_torque: {m.continuous_torque:<13.15g} # Nm, paper sec. 6
  peak_torque: {m.peak_torque:<19.15g} # Nm, our software limit, below drive peak current x torque constant
  torque_constant: {m.torque_constant:<15.15g} # Nm/A, order of the catalogue value of the 48 V winding (check the datasheet)
  rotor_inertia: {m.rotor_inertia:<17.15g} # kg m^2, order of the catalogue value (check the datasheet)
  encoder_counts: {m.encoder_counts:<16d} # counts per turn, paper sec. 6
  viscous_friction: {m.viscous_friction:<14.15g} # Nm s/rad, estimate for the motor bearings and the joints (no gearbox)
  coulomb_friction: {m.coulomb_friction:<14.15g} # Nm, estimate (brushless, no gearbox)

drive:
  # Advanced Motion Controls DZEANTU-020B080 (paper sec. 6): 20 A peak, 10 A continuous
  continuous_current: {dr.continuous_current:.6g}
  peak_current: {dr.peak_current:.6g}

# Simple shapes for collision checks (urs6_pin.collision), m.
collision_shapes:
  proximal_radius: {s.proximal_radius:<15.15g} # 10 mm tube
  distal_radius: {s.distal_radius:<17.15g} # 8 mm tube
  motor_radius: {s.motor_radius:<18.15g} # Maxon EC 90 flat: 90 mm diameter (paper sec. 6)
  motor_length: {s.motor_length:<18.15g} # EC 90 flat with encoder, approximate
  base_plate_radius: {s.base_plate_radius:<13.15g} # covers the motors
  base_plate_thickness: {s.base_plate_thickness:.15g}
  platform_radius: {s.platform_radius:<15.15g} # the plate of `platform` above
  platform_thickness: {s.platform_thickness:.15g}
  tool_radius: {s.tool_radius:<19.15g} # a 10 mm peg (the peg-in-hole scenario)
  tool_length: {s.tool_length:.15g}

# The ArUco marker the vision tasks track (urs6_pin.model.design.MarkerPlate), m: a
# square plate standing on a bracket at the platform's -x side, its face
# looking along -x_P, above the ball-joint plane (no leg reaches it).
# position / rpy_deg: the marker frame (OpenCV's: origin at the marker centre
# on the face, z out of the face, x right, y up) in the platform frame.
marker:
  plate_size: {mk.plate_size:<20.15g} # white plate around the marker
  plate_thickness: {mk.plate_thickness:.15g}
  marker_length: {mk.marker_length:<17.15g} # edge of the black square (OpenCV's markerLength)
  marker_id: {mk.marker_id}
  dictionary: {mk.dictionary}
  position: {mpos}
  rpy_deg: {mrpy}
"""


def _vec(v) -> str:
    return "[" + ", ".join(f"{float(x):.15g}" for x in v) + "]"


def _link(l: LinkInertia) -> str:
    return (f"{{mass: {l.mass:.6g}, com_fraction: {l.com_fraction:.6g}, inertia_axial: {l.axial:.6e}, "
            f"inertia_transverse: {l.transverse:.6e}}}")


def design_yaml(design: Design, header: str = "") -> str:
    """The design file text of ``design``; ``header`` (plain text) becomes a
    comment block after the file's general comments."""
    d = design
    head = "\n".join("# " + line if line else "#" for line in header.strip().splitlines()) if header else "#"
    legs = []
    for i in range(6):
        e = (f"  - {{a: {_vec(d.a[i])}, u: {_vec(d.u[i])},\n     b0: {_vec(d.b0[i])}, h: {d.h[i]:.15g},\n"
             f"     c: {_vec(d.c_platform[i])}")
        e += f",\n     ball_axis: {_vec(d.ball_axis[i])}"
        legs.append(e + "}")
    th = np.degrees(d.limits.theta)
    if np.ptp(th, axis=0).max() == 0.0:          # one range for every motor, as the shipped file writes it
        theta = _vec(th[0])
    else:                                        # per-motor stop angles, legs 1..6
        theta = "[" + ", ".join(_vec(r) for r in th) + "]"
    rpy = np.degrees(pin.rpy.matrixToRpy(d.home.rotation))
    mrpy = np.degrees(pin.rpy.matrixToRpy(d.marker.pose.rotation))
    return TEMPLATE.format(
        header=head, name=d.name, legs="\n".join(legs), s=d.shapes, m=d.motor, dr=d.drive,
        pm=d.platform_mass, pcom=_vec(d.platform_com), pI="[" + ", ".join(_vec(r) for r in d.platform_inertia) + "]",
        hp=_vec(d.home.translation), rpy=_vec(np.where(np.abs(rpy) < 1e-12, 0.0, rpy)),
        mode="[" + ", ".join(str(int(m)) for m in d.working_mode) + "]",
        theta=theta, sp0=np.degrees(d.limits.spin[0]), sp1=np.degrees(d.limits.spin[1]),
        el0=np.degrees(d.limits.elbow[0]), el1=np.degrees(d.limits.elbow[1]),
        cone=np.degrees(d.limits.ball_cone), yoke=_link(d.yoke), proximal=_link(d.proximal),
        distal=_link(d.distal), bl=float(d.b_length.mean()), hl=float(d.h.mean()), mk=d.marker,
        mpos=_vec(np.where(np.abs(d.marker.pose.translation) < 1e-15, 0.0, d.marker.pose.translation)),
        mrpy=_vec(np.where(np.abs(mrpy) < 1e-12, 0.0, mrpy)))


def write_design(design: Design, path, header: str = "") -> Path:
    """Write :func:`design_yaml` to ``path``; returns the path."""
    path = Path(path)
    path.write_text(design_yaml(design, header))
    return path
