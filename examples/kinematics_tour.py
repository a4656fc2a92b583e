"""A tour of the analytic kinematics: IKP (one and all 64 branches), DKP warm
and cold, assembly modes, Jacobians and singularity margins.

    python examples/kinematics_tour.py
"""
import numpy as np
import pinocchio as pin

import urs6_pin as u

d = u.Design.default()
pose = pin.SE3(u.tilt_torsion_to_rotation(0.5, np.radians(20), np.radians(40)),
               d.home.translation + np.array([0.03, -0.02, 0.01]))
print("target pose:\n", pose)

theta = u.inverse_kinematics(d, pose)
print("IKP, working mode (deg):", np.degrees(theta).round(2))
print("IKP, all 64 branches:", u.inverse_kinematics_all(d, pose).shape)

print("DKP cold (continuation from home) error:",
      np.abs(u.forward_kinematics(d, theta).homogeneous - pose.homogeneous).max())
modes = u.assembly_modes(d, theta, n_starts=300)
print(f"{len(modes)} assembly modes for these angles; positions of P (m):")
for m in modes:
    print("   ", m.translation.round(4), "tilt/torsion (deg):",
          np.degrees(np.array(u.rotation_to_tilt_torsion(m.rotation))[1:]).round(1))

K, J = u.jacobians(d, pose)
print("K_ii:", np.diag(K).round(5))
print("singularity measures:", u.singularity_measures(d, pose))
twist = np.array([0.05, 0.0, 0.0, 0.0, 0.0, 0.5])      # [pdot (m/s), omega (rad/s)]
print("joint velocities for 5 cm/s along x and 0.5 rad/s about z:",
      u.joint_velocities(d, pose, twist).round(3), "rad/s")
