# urs6 design data: geometry, working mode, limits, masses, motors, drives.
# SI units (m, kg, s, N, Nm, A); angles in degrees where the key ends in _deg.
# Frames and vector orders: urs6_pin/conventions.py.  Loaded and validated by
# urs6_pin.load_design(); regenerate the URDF after editing: `urs6 urdf`.
#
# The paper gives no numeric geometry.  This one is a three-fold symmetric
# 6-URS (urs6_pin.geometry.SymmetricGeometry) found by tools/choose_geometry.py
# so that the working mode covers the target workspace (12 cm sphere around
# home, tilt <= 30 deg, torsion <= 60 deg) with margins on |K_ii|, on the
# dimensionless J, the elbow angle, the ball-joint cone and the motor range:
# base_radius=8.000000e-02, base_half_angle=6.821766e-01, axis_azimuth=1.333716e+00, axis_elevation=3.459278e-01, crank_length=1.000000e-01, crank_angle=-1.147608e+00, platform_radius=3.000000e-02, platform_half_angle=7.217665e-01, home_height=2.183082e-01
name: urs6-default

# One entry per leg (the paper's legs 1..6 are entries 0..5):
#   a   base point A_i (base frame)            u  unit motor axis u_i (base frame)
#   b0  B_i at theta_i = 0, i.e. at home       h  distal link length |C_i - B_i|
#   c   ball-joint centre C_i (platform body frame)
legs:
  - {a: [0.062096180853935, -0.050438718494381, 0.000000000000000], u: [0.849102250605380, -0.405039677838005, 0.339069649767955],
     b0: [0.088784687742518, 0.037851276752287, 0.038634186149075], h: 0.199999999913444,
     c: [0.022519192163224, -0.019821351727766, 0.000000000000000]}
  - {a: [0.062096180853935, 0.050438718494381, 0.000000000000000], u: [-0.849102250605380, -0.405039677838005, -0.339069649767955],
     b0: [0.088784687742518, -0.037851276752287, 0.038634186149075], h: 0.199999999913444,
     c: [0.022519192163224, 0.019821351727766, 0.000000000000000]}
  - {a: [0.012633121123498, 0.078996229344691, 0.000000000000000], u: [-0.073776474754312, 0.937863958353802, 0.339069649767955],
     b0: [-0.077172511104415, 0.057964156675946, 0.038634186149075], h: 0.199999999913444,
     c: [0.005906198051980, 0.029412868349938, 0.000000000000000]}
  - {a: [-0.074729301977433, 0.028557510850310, 0.000000000000000], u: [0.775325775851067, -0.532824280515797, -0.339069649767955],
     b0: [-0.011612176638103, 0.095815433428233, 0.038634186149075], h: 0.199999999913444,
     c: [-0.028425390215204, 0.009591516622172, 0.000000000000000]}
  - {a: [-0.074729301977433, -0.028557510850310, 0.000000000000000], u: [-0.775325775851068, -0.532824280515797, 0.339069649767955],
     b0: [-0.011612176638103, -0.095815433428233, 0.038634186149075], h: 0.199999999913444,
     c: [-0.028425390215204, -0.009591516622172, 0.000000000000000]}
  - {a: [0.012633121123498, -0.078996229344691, 0.000000000000000], u: [0.073776474754313, 0.937863958353802, -0.339069649767955],
     b0: [-0.077172511104415, -0.057964156675945, 0.038634186149075], h: 0.199999999913444,
     c: [0.005906198051980, -0.029412868349938, 0.000000000000000]}
platform:
  # reference point P (the pose's origin) in the platform body frame: the
  # centre of the ball-joint circle.  The tool point is set by the controllers.
  reference_point: [0.0, 0.0, 0.0]
  # pocketed aluminium plate with tool flange, estimate: 60 g, as a disc of
  # radius 0.040 m (I_zz = m r^2 / 2, I_xx = I_yy = m r^2 / 4)
  mass: 0.060
  com: [0.0, 0.0, 0.0]
  inertia: [[2.400000e-05, 0.0, 0.0], [0.0, 2.400000e-05, 0.0], [0.0, 0.0, 4.800000e-05]]

home:
  position: [0.0, 0.0, 0.218308202]
  rpy_deg: [0.0, 0.0, 0.0]

# IKP branch of each leg in the working mode (0: eq. 10 root, K_ii > 0;
# 1: eq. 11 root, K_ii < 0); the one that gives theta = 0 at home.
working_mode: [0, 0, 0, 0, 0, 0]

limits:
  # actuated joint range about home; the motors turn freely, the limit keeps the
  # proximal links clear of the base plate (our choice)
  theta_deg: [-120.0, 120.0]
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
  yoke: {mass: 0.004, com_fraction: 0.0, inertia_axial: 2.0e-7, inertia_transverse: 2.0e-7}
  # aluminium crank 10 x 6 mm, 0.100 m, plus bearing and clevis at B_i
  # (estimate: 20 g; I_t = m L^2 / 12, I_a = m (w^2 + t^2) / 12)
  proximal: {mass: 0.020, com_fraction: 0.5, inertia_axial: 2.3e-7, inertia_transverse: 1.666667e-05}
  # carbon tube 8/6 mm, 0.200 m, with an aluminium clevis and a ball-joint
  # housing at the ends (estimate: 12 g; half the mass in the ends)
  distal: {mass: 0.012, com_fraction: 0.5, inertia_axial: 1.0e-7, inertia_transverse: 8.000000e-05}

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
