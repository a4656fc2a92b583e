"""Write robot_description/urs6.yaml from a SymmetricGeometry (the output of
tools/choose_geometry.py), with the commented defaults below, then the URDF.

    python tools/write_default_design.py
"""
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
from urs6_pin.geometry import SymmetricGeometry, symmetric_legs  # noqa: E402

# result of `python tools/choose_geometry.py 14 110` (see its docstring)
GEOMETRY = SymmetricGeometry(base_radius=0.10904542458256575, base_half_angle=0.6101582151597625,
                             axis_azimuth=1.9744339289446533, axis_elevation=0.288713826905572,
                             crank_length=0.09776192706841334, crank_angle=-1.1110544998009941,
                             platform_radius=0.02029106953127782, platform_half_angle=0.4475619994258483,
                             home_height=0.3608170032228345)

TEMPLATE = """\
# urs6 design data: geometry, working mode, limits, masses, motors, drives.
# SI units (m, kg, s, N, Nm, A); angles in degrees where the key ends in _deg.
# Frames and vector orders: urs6_pin/conventions.py.  Loaded and validated by
# urs6_pin.load_design(); regenerate the URDF after editing: `urs6 urdf`.
#
# The paper gives no numeric geometry.  This one is a three-fold symmetric
# 6-URS (urs6_pin.geometry.SymmetricGeometry) found by tools/choose_geometry.py
# so that the working mode covers the target workspace (12 cm sphere around
# home, tilt <= 30 deg, torsion <= 60 deg) with margins on |K_ii|, on the
# dimensionless J and the motor range, and the links of different legs stay
# clear of each other and of the motors over the 12 cm sphere at the home
# orientation (with the elbow and ball-joint limits also over a 10 cm sphere):
# {params}
name: urs6-default

# One entry per leg (the paper's legs 1..6 are entries 0..5):
#   a   base point A_i (base frame)            u  unit motor axis u_i (base frame)
#   b0  B_i at theta_i = 0, i.e. at home       h  distal link length |C_i - B_i|
#   c   ball-joint centre C_i (platform body frame)
legs:
{legs}
platform:
  # reference point P (the pose's origin) in the platform body frame: the
  # centre of the ball-joint circle.  The tool point is set by the controllers.
  reference_point: [0.0, 0.0, 0.0]
  # pocketed aluminium plate with tool flange, estimate: 50 g, as a disc of
  # radius {pr:.3f} m (I_zz = m r^2 / 2, I_xx = I_yy = m r^2 / 4)
  mass: 0.050
  com: [0.0, 0.0, 0.0]
  inertia: [[{pIt:.6e}, 0.0, 0.0], [0.0, {pIt:.6e}, 0.0], [0.0, 0.0, {pIa:.6e}]]

home:
  position: [0.0, 0.0, {zh:.15f}]
  rpy_deg: [0.0, 0.0, 0.0]

# IKP branch of each leg in the working mode (0: eq. 10 root, K_ii > 0;
# 1: eq. 11 root, K_ii < 0); the one that gives theta = 0 at home.
working_mode: {mode}

limits:
  # actuated joint range about home (our choice; the target workspace uses
  # less than +-62 deg; interference with the base plate is the collision
  # checker's business, urs6_pin.collision)
  theta_deg: [-90.0, 90.0]
  # second dof of the U joint (proximal link about A_i B_i), typical of a
  # cross-pin universal joint (our choice)
  twist_deg: [-90.0, 90.0]
  # interior angle between proximal and distal link at B_i (clevis clearance)
  elbow_deg: [15.0, 165.0]
  # ball joint: half-angle of the cone about the home distal direction (a
  # rod-end ball joint with an extended housing reaches 40-55 deg)
  ball_cone_half_angle_deg: 55.0

links:
  # U-joint cross and pins at A_i (estimate: 4 g steel, about a point)
  yoke: {{mass: 0.004, com_fraction: 0.0, inertia_axial: 2.0e-7, inertia_transverse: 2.0e-7}}
  # aluminium tube 10/8 mm, {bl:.3f} m (12 g), plus bearing and clevis at B_i
  # (6 g): estimate 18 g; I_t = m L^2 / 12, I_a = m r^2
  proximal: {{mass: 0.018, com_fraction: 0.5, inertia_axial: 4.1e-7, inertia_transverse: {prIt:.6e}}}
  # carbon tube 8/6 mm, {hl:.3f} m (12 g), with an aluminium clevis and a
  # ball-joint housing at the ends (6 g): estimate 18 g
  distal: {{mass: 0.018, com_fraction: 0.5, inertia_axial: 1.5e-7, inertia_transverse: {diIt:.6e}}}

motor:
  # Maxon EC 90 flat, 260 W, direct drive (paper sec. 6)
  continuous_torque: 1.0        # Nm, paper sec. 6
  peak_torque: 2.5              # Nm, our software limit, below drive peak current x torque constant
  torque_constant: 0.136        # Nm/A, order of the catalogue value of the 48 V winding (check the datasheet)
  rotor_inertia: 5.06e-4        # kg m^2, order of the catalogue value (check the datasheet)
  encoder_counts: 4096          # counts per turn, paper sec. 6
  viscous_friction: 1.0e-4      # Nm s/rad, estimate for the motor bearings and the joints (no gearbox)
  coulomb_friction: 5.0e-3      # Nm, estimate (brushless, no gearbox)

drive:
  # Advanced Motion Controls DZEANTU-020B080 (paper sec. 6): 20 A peak, 10 A continuous
  continuous_current: 10.0
  peak_current: 20.0

# Simple shapes for collision checks (urs6_pin.collision), m.
collision_shapes:
  proximal_radius: 0.005        # 10 mm tube
  distal_radius: 0.004          # 8 mm tube
  motor_radius: 0.045           # Maxon EC 90 flat: 90 mm diameter (paper sec. 6)
  motor_length: 0.035           # EC 90 flat with encoder, approximate
  base_plate_radius: {bpr:.3f}       # covers the motors
  base_plate_thickness: 0.008
  platform_radius: {pr:.3f}          # the plate of `platform` above
  platform_thickness: 0.006
  tool_radius: 0.005            # a 10 mm peg (the peg-in-hole scenario)
  tool_length: 0.05
"""


def main(g: SymmetricGeometry = GEOMETRY, path: Path = ROOT / "robot_description" / "urs6.yaml"):
    a, u, b0, c, home = symmetric_legs(g)
    h = np.linalg.norm(c + home - b0, axis=1)
    f = lambda v: "[" + ", ".join(f"{x:.15f}" for x in v) + "]"  # noqa: E731
    legs = "\n".join(f"  - {{a: {f(a[i])}, u: {f(u[i])},\n     b0: {f(b0[i])}, h: {h[i]:.15f},\n"
                     f"     c: {f(c[i])}}}" for i in range(6))
    # working mode: branch whose K_ii has the sign it has at home (module kinematics)
    Kh = (np.cross(b0 - a, c + home - a) * u).sum(1)
    mode = [0 if k > 0 else 1 for k in Kh]
    params = ", ".join(f"{k}={v:.6e}" for k, v in g.as_dict().items())
    pr = g.platform_radius + 0.01
    bl, hl = g.crank_length, float(h.mean())
    text = TEMPLATE.format(params=params, bpr=g.base_radius + 0.05, legs=legs, pr=pr, pIt=0.05 * pr ** 2 / 4, pIa=0.05 * pr ** 2 / 2,
                           zh=g.home_height, mode=mode, bl=bl, prIt=0.018 * bl ** 2 / 12, hl=hl,
                           diIt=0.012 * hl ** 2 / 12 + 0.006 * (hl / 2) ** 2)
    path.write_text(text)
    from urs6_pin.design import load_design
    from urs6_pin.urdf import write_robot_description
    d = load_design(path)
    write_robot_description(d, path.parent)
    print(f"wrote {path} and the URDF; moving mass {d.moving_mass:.3f} kg")


if __name__ == "__main__":
    if len(sys.argv) > 1:          # a dict printed by choose_geometry.py
        import ast
        main(SymmetricGeometry(**ast.literal_eval(sys.argv[1])))
    else:
        main()
