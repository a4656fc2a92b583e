# urs6 design data: geometry, working mode, limits, masses, motors, drives.
# SI units (m, kg, s, N, Nm, A); angles in degrees where the key ends in _deg.
# Frames and vector orders: urs6_pin/conventions.py.  Loaded and validated by
# urs6_pin.load_design(); regenerate the URDF after editing: `urs6 urdf`.
#
# Geometry from the design synthesis (urs6_pin.synthesis, CMA-ES), seed 0:
#   urs6 design --seed 0 --evaluations 12000 --name urs6-default --out robot_description/synthesis
# three-fold symmetric parameters (m, rad):
#   base_radius = 0.17058748696578702
#   base_half_angle = 0.4084661515585908
#   axis_azimuth = 1.899332024413586
#   axis_elevation = 0.48533068649390865
#   crank_length = 0.07714588836308453
#   crank_angle = -1.306594252798315
#   platform_radius = 0.025568368234777764
#   platform_half_angle = 0.8289547331054287
#   home_height = 0.4999992539054612
# See report.md beside the synthesis output for the targets and what was reached.
name: urs6-default

# One entry per leg (the paper's legs 1..6 are entries 0..5):
#   a   base point A_i (base frame)            u  unit motor axis u_i (base frame)
#   b0  B_i at theta_i = 0, i.e. at home       h  distal link length |C_i - B_i|
#   c   ball-joint centre C_i (platform body frame)
#   ball_axis  (optional) unit axis of the ball-joint socket, platform frame;
#              without it the socket is centred on the home distal link
legs:
  - {a: [0.156553450592571, -0.0677577140764214, 0], u: [0.654975973685925, -0.594460595087939, 0.466500884009739],
     b0: [0.19964278234646, -0.00629823898423385, 0.0178193855597096], h: 0.515667435735547,
     c: [0.0172751842993824, -0.0188496541509802, 0],
     ball_axis: [0.251967470044998, 0.0119302014673067, -0.967662164359066]}
  - {a: [0.156553450592571, 0.0677577140764214, 0], u: [-0.654975973685925, -0.594460595087939, -0.466500884009739],
     b0: [0.19964278234646, 0.00629823898423385, 0.0178193855597096], h: 0.515667435735547,
     c: [0.0172751842993824, 0.0188496541509802, 0],
     ball_axis: [0.251967470044998, -0.0119302014673069, -0.967662164359066]}
  - {a: [-0.019596823603742, 0.169458122301489, 0], u: [0.187329990052008, 0.864456129624428, 0.466500884009739],
     b0: [-0.0943669562137778, 0.176044840686358, 0.0178193855597096], h: 0.515667435735547,
     c: [0.0076866871976084, 0.0243855755338133, 0],
     ball_axis: [-0.137829817688048, 0.215186655478121, -0.966797623424996]}
  - {a: [-0.136956626988829, 0.101700408225068, 0], u: [0.842305963737932, -0.26999553453649, -0.466500884009739],
     b0: [-0.105275826132682, 0.169746601702125, 0.0178193855597096], h: 0.515667435735547,
     c: [-0.0249618714969908, 0.0055359213828332, 0],
     ball_axis: [-0.113193183116252, 0.220224230544174, -0.968859428182044]}
  - {a: [-0.136956626988829, -0.101700408225067, 0], u: [-0.842305963737932, -0.269995534536489, 0.466500884009739],
     b0: [-0.105275826132682, -0.169746601702125, 0.0178193855597096], h: 0.515667435735547,
     c: [-0.0249618714969908, -0.00553592138283318, 0],
     ball_axis: [-0.113193183116252, -0.220224230544173, -0.968859428182044]}
  - {a: [-0.019596823603742, -0.169458122301489, 0], u: [-0.187329990052007, 0.864456129624429, -0.466500884009739],
     b0: [-0.0943669562137778, -0.176044840686358, 0.0178193855597096], h: 0.515667435735547,
     c: [0.00768668719760837, -0.0243855755338134, 0],
     ball_axis: [-0.137829817688048, -0.21518665547812, -0.966797623424996]}
platform:
  # reference point P (the pose's origin) in the platform body frame: the
  # centre of the ball-joint circle.  The tool point is set by the controllers.
  reference_point: [0.0, 0.0, 0.0]
  # pocketed aluminium plate with tool flange, estimate: 50 g, as a disc of
  # radius 0.036 m (I_zz = m r^2 / 2, I_xx = I_yy = m r^2 / 4)
  mass: 0.050
  com: [0, 0, 0]
  inertia: [[1.62e-05, 0, 0], [0, 1.62e-05, 0], [0, 0, 3.24e-05]]

home:
  position: [0, 0, 0.499999253905461]
  rpy_deg: [0, 0, 0]

# IKP branch of each leg in the working mode (0: eq. 10 root, K_ii > 0;
# 1: eq. 11 root, K_ii < 0); the one that gives theta = 0 at home.
working_mode: [0, 0, 0, 0, 0, 0]

limits:
  # actuated joint range about home (our choice; the target workspace uses
  # less than +-62 deg; interference with the base plate is the collision
  # checker's business, urs6_pin.collision)
  theta_deg: [-90, 90]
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
  # aluminium tube 10/8 mm, 0.077 m (12 g), plus bearing and clevis at B_i
  # (6 g): estimate 18 g; I_t = m L^2 / 12, I_a = m r^2
  proximal: {mass: 0.018, com_fraction: 0.5, inertia_axial: 4.100000e-07, inertia_transverse: 8.927231e-06}
  # carbon tube 8/6 mm, 0.516 m (12 g), with an aluminium clevis and a
  # ball-joint housing at the ends (6 g): estimate 18 g
  distal: {mass: 0.018, com_fraction: 0.5, inertia_axial: 1.500000e-07, inertia_transverse: 6.647822e-04}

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
  base_plate_radius: 0.221         # covers the motors
  base_plate_thickness: 0.008
  platform_radius: 0.036           # the plate of `platform` above
  platform_thickness: 0.006
  tool_radius: 0.005               # a 10 mm peg (the peg-in-hole scenario)
  tool_length: 0.05

# The ArUco marker the vision tasks track (urs6_pin.design.MarkerPlate), m: a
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
