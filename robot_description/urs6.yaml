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
# base_radius=1.090454e-01, base_half_angle=6.101582e-01, axis_azimuth=1.974434e+00, axis_elevation=2.887138e-01, crank_length=9.776193e-02, crank_angle=-1.111054e+00, platform_radius=2.029107e-02, platform_half_angle=4.475620e-01, home_height=3.608170e-01
name: urs6-default

# One entry per leg (the paper's legs 1..6 are entries 0..5):
#   a   base point A_i (base frame)            u  unit motor axis u_i (base frame)
#   b0  B_i at theta_i = 0, i.e. at home       h  distal link length |C_i - B_i|
#   c   ball-joint centre C_i (platform body frame)
legs:
  - {a: [0.089368981519953, -0.062482715725858, 0.000000000000000], u: [0.506762424624617, -0.813711643705070, 0.284719521437103],
     b0: [0.157207998793122, -0.005683953318339, 0.041583202239783], h: 0.348162792206688,
     c: [0.018292498029693, -0.008781344917313, 0.000000000000000]}
  - {a: [0.089368981519953, 0.062482715725858, 0.000000000000000], u: [-0.506762424624617, -0.813711643705070, -0.284719521437103],
     b0: [0.157207998793122, 0.005683953318339, 0.041583202239783], h: 0.348162792206688,
     c: [0.018292498029693, 0.008781344917313, 0.000000000000000]}
  - {a: [0.009427128356058, 0.108637166169550, 0.000000000000000], u: [0.451313742491474, 0.845724955260850, 0.284719521437103],
     b0: [-0.073681551428954, 0.138988097292126, 0.041583202239783], h: 0.348162792206688,
     c: [-0.001541381237061, 0.020232440451048, 0.000000000000000]}
  - {a: [-0.098796109876011, 0.046154450443692, 0.000000000000000], u: [0.958076167116091, -0.032013311555781, -0.284719521437103],
     b0: [-0.083526447364167, 0.133304143973787, 0.041583202239783], h: 0.348162792206688,
     c: [-0.016751116792633, 0.011451095533735, 0.000000000000000]}
  - {a: [-0.098796109876011, -0.046154450443692, 0.000000000000000], u: [-0.958076167116091, -0.032013311555780, 0.284719521437103],
     b0: [-0.083526447364168, -0.133304143973787, 0.041583202239783], h: 0.348162792206688,
     c: [-0.016751116792633, -0.011451095533735, 0.000000000000000]}
  - {a: [0.009427128356058, -0.108637166169550, 0.000000000000000], u: [-0.451313742491473, 0.845724955260850, -0.284719521437103],
     b0: [-0.073681551428954, -0.138988097292126, 0.041583202239783], h: 0.348162792206688,
     c: [-0.001541381237061, -0.020232440451048, 0.000000000000000]}
platform:
  # reference point P (the pose's origin) in the platform body frame: the
  # centre of the ball-joint circle.  The tool point is set by the controllers.
  reference_point: [0.0, 0.0, 0.0]
  # pocketed aluminium plate with tool flange, estimate: 50 g, as a disc of
  # radius 0.030 m (I_zz = m r^2 / 2, I_xx = I_yy = m r^2 / 4)
  mass: 0.050
  com: [0.0, 0.0, 0.0]
  inertia: [[1.146936e-05, 0.0, 0.0], [0.0, 1.146936e-05, 0.0], [0.0, 0.0, 2.293872e-05]]

home:
  position: [0.0, 0.0, 0.360817003222834]
  rpy_deg: [0.0, 0.0, 0.0]

# IKP branch of each leg in the working mode (0: eq. 10 root, K_ii > 0;
# 1: eq. 11 root, K_ii < 0); the one that gives theta = 0 at home.
working_mode: [0, 0, 0, 0, 0, 0]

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
  yoke: {mass: 0.004, com_fraction: 0.0, inertia_axial: 2.0e-7, inertia_transverse: 2.0e-7}
  # aluminium tube 10/8 mm, 0.098 m (12 g), plus bearing and clevis at B_i
  # (6 g): estimate 18 g; I_t = m L^2 / 12, I_a = m r^2
  proximal: {mass: 0.018, com_fraction: 0.5, inertia_axial: 4.1e-7, inertia_transverse: 1.433609e-05}
  # carbon tube 8/6 mm, 0.348 m (12 g), with an aluminium clevis and a
  # ball-joint housing at the ends (6 g): estimate 18 g
  distal: {mass: 0.018, com_fraction: 0.5, inertia_axial: 1.5e-7, inertia_transverse: 3.030433e-04}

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
  base_plate_radius: 0.159       # covers the motors
  base_plate_thickness: 0.008
  platform_radius: 0.030          # the plate of `platform` above
  platform_thickness: 0.006
  tool_radius: 0.005            # a 10 mm peg (the peg-in-hole scenario)
  tool_length: 0.05
