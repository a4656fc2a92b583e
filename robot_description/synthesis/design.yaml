# urs6 design data: geometry, working mode, limits, masses, motors, drives.
# SI units (m, kg, s, N, Nm, A); angles in degrees where the key ends in _deg.
# Frames and vector orders: urs6_pin/conventions.py.  Loaded and validated by
# urs6_pin.load_design(); regenerate the URDF after editing: `urs6 urdf`.
#
# Geometry from the design synthesis (urs6_pin.analysis.synthesis, CMA-ES), seed 0:
#   urs6 design --seed 0 --evaluations 12000 --name urs6-default --out robot_description/synthesis --install
# three-fold symmetric parameters (m, rad):
#   base_radius = 0.16283340717569145
#   base_half_angle = 0.6545348926475236
#   axis_azimuth = -2.0481137173960775
#   axis_elevation = -0.4331009461585714
#   crank_length = 0.07842751221839786
#   crank_angle = -1.2668967213157887
#   platform_radius = 0.023126841545454475
#   platform_half_angle = 0.2374627885704197
#   home_height = 0.49999958039606796
# See report.md beside the synthesis output for the targets and what was reached.
name: urs6-default

# One entry per leg (the paper's legs 1..6 are entries 0..5):
#   a   base point A_i (base frame)            u  unit motor axis u_i (base frame)
#   b0  B_i at theta_i = 0, i.e. at home       h  distal link length |C_i - B_i|
#   c   ball-joint centre C_i (platform body frame)
#   ball_axis  (optional) unit axis of the ball-joint socket, platform frame;
#              without it the socket is centred on the home distal link
legs:
  - {a: [0.129180816901605, -0.0991314028806138, 0], u: [-0.893452810526502, 0.160014129980016, -0.419687447476134],
     b0: [0.106292936654909, -0.171056672883857, 0.0213019986278388], h: 0.513424898611604,
     c: [0.0224778549515201, -0.00544029747780217, 0],
     ball_axis: [0.111559256592026, -0.213844774264256, -0.970476658549037]}
  - {a: [0.129180816901605, 0.0991314028806138, 0], u: [0.893452810526502, 0.160014129980016, 0.419687447476134],
     b0: [0.106292936654909, 0.171056672883857, 0.0213019986278388], h: 0.513424898611604,
     c: [0.0224778549515201, 0.00544029747780217, 0],
     ball_axis: [0.110857284481592, 0.213038507931009, -0.970734390353972]}
  - {a: [0.021259904756599, 0.161439570558723, 0], u: [0.308150103736092, -0.853759895988564, -0.419687447476134],
     b0: [0.0949929558768103, 0.17758071982793, 0.0213019986278388], h: 0.513424898611604,
     c: [-0.00652749165583897, 0.0221865421494994, 0],
     ball_axis: [0.128764840807174, 0.202023368459509, -0.970879072989101]}
  - {a: [-0.150440721658204, 0.0623081676781091, 0], u: [-0.58530270679041, 0.693745766008548, 0.419687447476134],
     b0: [-0.201285892531719, 0.00652404694407302, 0.0213019986278388], h: 0.513424898611604,
     c: [-0.0159503632956812, 0.0167462446716972, 0],
     ball_axis: [-0.240429566781829, -0.0105013538296049, -0.970609779975891]}
  - {a: [-0.150440721658204, -0.062308167678109, 0], u: [0.58530270679041, 0.693745766008548, -0.419687447476134],
     b0: [-0.201285892531719, -0.00652404694407279, 0.0213019986278388], h: 0.513424898611604,
     c: [-0.0159503632956812, -0.0167462446716972, 0],
     ball_axis: [-0.239185111612249, 0.0105349890489648, -0.970916832889807]}
  - {a: [0.021259904756599, -0.161439570558723, 0], u: [-0.308150103736093, -0.853759895988563, 0.419687447476134],
     b0: [0.0949929558768102, -0.17758071982793, 0.0213019986278388], h: 0.513424898611604,
     c: [-0.00652749165583899, -0.0221865421494994, 0],
     ball_axis: [0.12823434818121, -0.201174744764326, -0.971125467700003]}
platform:
  # reference point P (the pose's origin) in the platform body frame: the
  # centre of the ball-joint circle.  The tool point is set by the controllers.
  reference_point: [0.0, 0.0, 0.0]
  # pocketed aluminium plate with tool flange, estimate: 50 g, as a disc of
  # radius 0.034 m (I_zz = m r^2 / 2, I_xx = I_yy = m r^2 / 4)
  mass: 0.050
  com: [0, 0, 0]
  inertia: [[1.445e-05, 0, 0], [0, 1.445e-05, 0], [0, 0, 2.89e-05]]

home:
  position: [0, 0, 0.499999580396068]
  rpy_deg: [0, 0, 0]

# IKP branch of each leg in the working mode (0: eq. 10 root, K_ii > 0;
# 1: eq. 11 root, K_ii < 0); the one that gives theta = 0 at home.
working_mode: [0, 0, 0, 0, 0, 0]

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
  theta_deg: [-52, 90]
  # spin: second dof of the U joint (proximal link about its axis A_i B_i),
  # typical of a cross-pin universal joint (our choice)
  spin_deg: [-90, 90]
  # interior angle between proximal and distal link at B_i (clevis clearance)
  elbow_deg: [15, 165]
  # ball joint: half-angle of the cone about the home distal direction (a
  # rod-end ball joint with an extended housing reaches 40-55 deg)
  ball_cone_half_angle_deg: 55

links:
  # U-joint cross and pins at A_i (estimate: 4 g steel, about a point)
  yoke: {mass: 0.004, com_fraction: 0, inertia_axial: 2.000000e-07, inertia_transverse: 2.000000e-07}
  # aluminium tube 10/8 mm, 0.078 m (12 g), plus bearing and clevis at B_i
  # (6 g): estimate 18 g; I_t = m L^2 / 12, I_a = m r^2
  proximal: {mass: 0.018, com_fraction: 0.5, inertia_axial: 4.100000e-07, inertia_transverse: 9.226311e-06}
  # carbon tube 8/6 mm, 0.513 m (12 g), with an aluminium clevis and a
  # ball-joint housing at the ends (6 g): estimate 18 g
  distal: {mass: 0.018, com_fraction: 0.5, inertia_axial: 1.500000e-07, inertia_transverse: 6.590128e-04}

motor:
  # Maxon EC 90 flat, 260 W, direct drive (paper sec. 6)
  continuous_torque: 1             # Nm, paper sec. 6
  peak_torque: 2.5                 # Nm, our software limit, below drive peak current x torque constant
  torque_constant: 0.136           # Nm/A, order of the catalogue value of the 48 V winding (check the datasheet)
  rotor_inertia: 0.000506          # kg m^2, order of the catalogue value (check the datasheet)
  encoder_counts: 4096             # counts per turn, paper sec. 6
  viscous_friction: 0.0001         # Nm s/rad, estimate for the motor bearings and the joints (no gearbox)
  coulomb_friction: 0.005          # Nm, estimate (brushless, no gearbox)

drive:
  # Advanced Motion Controls DZEANTU-020B080 (paper sec. 6): 20 A peak, 10 A continuous
  continuous_current: 10
  peak_current: 20

# Simple shapes for collision checks (urs6_pin.collision), m.
collision_shapes:
  proximal_radius: 0.005           # 10 mm tube
  distal_radius: 0.004             # 8 mm tube
  motor_radius: 0.045              # Maxon EC 90 flat: 90 mm diameter (paper sec. 6)
  motor_length: 0.035              # EC 90 flat with encoder, approximate
  base_plate_radius: 0.213         # covers the motors
  base_plate_thickness: 0.008
  platform_radius: 0.034           # the plate of `platform` above
  platform_thickness: 0.006
  tool_radius: 0.005               # a 10 mm peg (the peg-in-hole scenario)
  tool_length: 0.05

# The ArUco marker the vision tasks track (urs6_pin.model.design.MarkerPlate), m: a
# square plate standing on a bracket at the platform's -x side, its face
# looking along -x_P, above the ball-joint plane (no leg reaches it).
# position / rpy_deg: the marker frame (OpenCV's: origin at the marker centre
# on the face, z out of the face, x right, y up) in the platform frame.
marker:
  plate_size: 0.072                # white plate around the marker
  plate_thickness: 0.003
  marker_length: 0.04              # edge of the black square (OpenCV's markerLength)
  marker_id: 0
  dictionary: DICT_4X4_50
  position: [-0.073, 0, 0.046]
  rpy_deg: [90, 0, -90]
