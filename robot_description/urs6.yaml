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
# base_radius=1.038777e-01, base_half_angle=3.289838e-01, axis_azimuth=-3.698594e-01, axis_elevation=1.163770e-01, crank_length=1.514068e-01, crank_angle=-1.137945e+00, platform_radius=2.000000e-02, platform_half_angle=3.611238e-01, home_height=4.060708e-01
name: urs6-default

# One entry per leg (the paper's legs 1..6 are entries 0..5):
#   a   base point A_i (base frame)            u  unit motor axis u_i (base frame)
#   b0  B_i at theta_i = 0, i.e. at home       h  distal link length |C_i - B_i|
#   c   ball-joint centre C_i (platform body frame)
legs:
  - {a: [0.098306837875778, -0.033560956881007, 0.000000000000000], u: [-0.040587791738061, 0.992406198466616, 0.116114462522402],
     b0: [-0.038720080848178, -0.046545631783667, 0.063079582505784], h: 0.349999653113516,
     c: [0.018710007260140, -0.007066514581143, 0.000000000000000]}
  - {a: [0.098306837875778, 0.033560956881007, 0.000000000000000], u: [0.040587791738061, 0.992406198466616, -0.116114462522402],
     b0: [-0.038720080848178, 0.046545631783667, 0.063079582505784], h: 0.349999653113516,
     c: [0.018710007260140, 0.007066514581143, 0.000000000000000]}
  - {a: [-0.020088777703622, 0.101916697406645, 0.000000000000000], u: [-0.839155082876201, -0.531353157961981, 0.116114462522402],
     b0: [0.059669739983941, -0.010259757759276, 0.063079582505784], h: 0.349999653113516,
     c: [-0.003235222486587, 0.019736598882844, 0.000000000000000]}
  - {a: [-0.078218060172155, 0.068355740525638, 0.000000000000000], u: [-0.879742874614262, -0.461053040504635, -0.116114462522402],
     b0: [-0.020949659135763, -0.056805389542943, 0.063079582505784], h: 0.349999653113516,
     c: [-0.015474784773553, 0.012670084301701, 0.000000000000000]}
  - {a: [-0.078218060172156, -0.068355740525638, 0.000000000000000], u: [0.879742874614262, -0.461053040504636, 0.116114462522402],
     b0: [-0.020949659135763, 0.056805389542943, 0.063079582505784], h: 0.349999653113516,
     c: [-0.015474784773553, -0.012670084301701, 0.000000000000000]}
  - {a: [-0.020088777703622, -0.101916697406645, 0.000000000000000], u: [0.839155082876200, -0.531353157961982, -0.116114462522402],
     b0: [0.059669739983941, 0.010259757759276, 0.063079582505784], h: 0.349999653113516,
     c: [-0.003235222486587, -0.019736598882844, 0.000000000000000]}
platform:
  # reference point P (the pose's origin) in the platform body frame: the
  # centre of the ball-joint circle.  The tool point is set by the controllers.
  reference_point: [0.0, 0.0, 0.0]
  # pocketed aluminium plate with tool flange, estimate: 50 g, as a disc of
  # radius 0.030 m (I_zz = m r^2 / 2, I_xx = I_yy = m r^2 / 4)
  mass: 0.050
  com: [0.0, 0.0, 0.0]
  inertia: [[1.125000e-05, 0.0, 0.0], [0.0, 1.125000e-05, 0.0], [0.0, 0.0, 2.250000e-05]]

home:
  position: [0.0, 0.0, 0.406070750707477]
  rpy_deg: [0.0, 0.0, 0.0]

# IKP branch of each leg in the working mode (0: eq. 10 root, K_ii > 0;
# 1: eq. 11 root, K_ii < 0); the one that gives theta = 0 at home.
working_mode: [0, 0, 0, 0, 0, 0]

limits:
  # actuated joint range about home; the motors turn freely, the limit keeps the
  # proximal links clear of the base plate (our choice)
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
  yoke: {mass: 0.004, com_fraction: 0.0, inertia_axial: 2.0e-7, inertia_transverse: 2.0e-7}
  # aluminium tube 10/8 mm, 0.151 m (12 g), plus bearing and clevis at B_i
  # (6 g): estimate 18 g; I_t = m L^2 / 12, I_a = m r^2
  proximal: {mass: 0.018, com_fraction: 0.5, inertia_axial: 4.1e-7, inertia_transverse: 3.438602e-05}
  # carbon tube 8/6 mm, 0.350 m (12 g), with an aluminium clevis and a
  # ball-joint housing at the ends (6 g): estimate 18 g
  distal: {mass: 0.018, com_fraction: 0.5, inertia_axial: 1.5e-7, inertia_transverse: 3.062494e-04}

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
  proximal_radius: 0.006        # 10 mm tube plus clearance
  distal_radius: 0.005          # 8 mm tube plus clearance
  motor_radius: 0.045           # Maxon EC 90 flat: 90 mm diameter (paper sec. 6)
  motor_length: 0.035           # EC 90 flat with encoder, approximate
  base_plate_radius: 0.154       # covers the motors
  base_plate_thickness: 0.008
  platform_radius: 0.030          # the plate of `platform` above
  platform_thickness: 0.006
  tool_radius: 0.005            # a 10 mm peg (the peg-in-hole scenario)
  tool_length: 0.05
