<!-- Generated from urs6.yaml by urs6_pin.description.mjcf; do not edit: run `urs6 urdf`.
     MuJoCo twin of urs6.urdf: same tree, joint names, frames, inertias and parts; the six ball joints
     are connect equalities between named sites; SI units (m, kg, s, rad, N, Nm). -->
<mujoco model="urs6">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <option timestep="0.0001" gravity="0 0 -9.80665" integrator="RK4" solver="Newton"
          jacobian="dense" tolerance="1e-12" iterations="100" ls_iterations="50">
    <flag contact="disable"/>
  </option>
  <default>
    <geom contype="0" conaffinity="0" group="1"/>
    <site group="2" size="0.004"/>
  </default>
  <worldbody>
    <geom name="motor1" type="cylinder" size="0.045 0.0175" pos="0.129180816902 -0.099131402881 0" quat="0.40423733499 0.436663209449 -0.720533805766 -0.356017490107" rgba="0.12 0.12 0.14 1"/>
    <geom name="motor2" type="cylinder" size="0.045 0.0175" pos="0.129180816902 0.099131402881 0" quat="0.436663209449 0.40423733499 0.356017490107 0.720533805766" rgba="0.12 0.12 0.14 1"/>
    <geom name="motor3" type="cylinder" size="0.045 0.0175" pos="0.021259904757 0.161439570559 0" quat="0.510438858119 0.842332184803 0.017894529398 0.172071056206" rgba="0.12 0.12 0.14 1"/>
    <geom name="motor4" type="cylinder" size="0.045 0.0175" pos="-0.150440721658 0.062308167678 0" quat="0.405668975354 0.106201523129 -0.528088546313 -0.738428335164" rgba="0.12 0.12 0.14 1"/>
    <geom name="motor5" type="cylinder" size="0.045 0.0175" pos="-0.150440721658 -0.062308167678 0" quat="0.106201523129 0.405668975354 0.738428335164 0.528088546313" rgba="0.12 0.12 0.14 1"/>
    <geom name="motor6" type="cylinder" size="0.045 0.0175" pos="0.021259904757 -0.161439570559 0" quat="0.842332184803 0.510438858119 -0.172071056206 -0.017894529398" rgba="0.12 0.12 0.14 1"/>
    <geom name="base_plate" type="cylinder" size="0.213 0.004" pos="0 0 -0.0521896212724" quat="1 0 0 0" rgba="0.3 0.3 0.35 1"/>
    <body name="platform" pos="0 0 0.499999580396" quat="1 0 0 0">
      <freejoint name="platform_free"/>
      <inertial pos="0 0 0" mass="0.05" fullinertia="0.00001445 0.00001445 0.0000289 0 0 0"/>
      <geom name="platform" type="cylinder" size="0.034 0.003" pos="0 0 0.003" quat="1 0 0 0" rgba="0.2 0.42 0.78 1"/>
      <geom name="tool" type="cylinder" size="0.005 0.025" pos="0 0 0.025" quat="1 0 0 0" rgba="0.92 0.55 0.1 1"/>
      <geom name="marker_bracket" type="box" size="0.0225 0.01 0.002" pos="-0.0505 0 0.008" quat="0 0 0 1" rgba="0.72 0.74 0.78 1"/>
      <geom name="marker_plate" type="box" size="0.036 0.036 0.0015" pos="-0.0715 0 0.046" quat="0.5 0.5 -0.5 -0.5" rgba="1 1 1 1"/>
      <site name="leg1_ball" pos="0.0224778549515 -0.0054402974778 0"/>
      <site name="leg2_ball" pos="0.0224778549515 0.0054402974778 0"/>
      <site name="leg3_ball" pos="-0.0065274916558 0.0221865421495 0"/>
      <site name="leg4_ball" pos="-0.0159503632957 0.0167462446717 0"/>
      <site name="leg5_ball" pos="-0.0159503632957 -0.0167462446717 0"/>
      <site name="leg6_ball" pos="-0.0065274916558 -0.0221865421495 0"/>
    </body>
    <!-- leg 1 -->
    <body name="leg1_yoke" pos="0.129180816902 -0.099131402881 0" quat="0.40423733499 0.436663209449 -0.720533805766 -0.356017490107">
      <joint name="leg1_motor" type="hinge" axis="0 0 1" range="-0.907571211037 1.570796326795" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-7 2e-7 2e-7 0 0 0"/>
      <geom name="yoke1_motor_pin" type="cylinder" size="0.0025 0.01" pos="0 0 0" quat="0.707106781187 0 0 -0.707106781187" rgba="0.55 0.56 0.6 1"/>
      <geom name="yoke1_spin_pin" type="cylinder" size="0.0025 0.01" pos="0 0 0" quat="0.707106781187 0 0.707106781187 0" rgba="0.55 0.56 0.6 1"/>
      <body name="leg1_proximal">
        <joint name="leg1_spin" type="hinge" axis="1 0 0" range="-1.570796326795 1.570796326795"/>
        <inertial pos="0.0392137561092 0 0" mass="0.018" fullinertia="4.1e-7 0.000009226311 0.000009226311 0 0 0"/>
        <geom name="leg1_proximal" type="capsule" size="0.005 0.0392137561092" pos="0.0392137561092 0 0" quat="0.707106781187 0 0.707106781187 0" rgba="0.72 0.74 0.78 1"/>
        <body name="leg1_distal" pos="0.0784275122184 0 0">
          <joint name="leg1_elbow" type="hinge" axis="0 0.193833329145 0.981034474681" range="-1.303941559543 1.314052318449"/>
          <inertial pos="0.001297773314 0.251840544688 -0.049758792836" mass="0.018" fullinertia="0.000658995961678 0.000024920576795 0.000634259061527 -0.000003267575389 6.45609336e-7 0.000125284288963"/>
          <geom name="leg1_distal" type="capsule" size="0.004 0.256712449306" pos="0.001297773314 0.251840544688 -0.049758792836" quat="0.447551580082 -0.547446420361 -0.545176891445 -0.450313398684" rgba="0.22 0.22 0.24 1"/>
          <site name="leg1_tip" pos="0.002595546627 0.503681089375 -0.099517585672"/>
        </body>
      </body>
    </body>
    <!-- leg 2 -->
    <body name="leg2_yoke" pos="0.129180816902 0.099131402881 0" quat="0.436663209449 0.40423733499 0.356017490107 0.720533805766">
      <joint name="leg2_motor" type="hinge" axis="0 0 1" range="-0.907571211037 1.570796326795" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-7 2e-7 2e-7 0 0 0"/>
      <geom name="yoke2_motor_pin" type="cylinder" size="0.0025 0.01" pos="0 0 0" quat="0.707106781187 0 0 -0.707106781187" rgba="0.55 0.56 0.6 1"/>
      <geom name="yoke2_spin_pin" type="cylinder" size="0.0025 0.01" pos="0 0 0" quat="0.707106781187 0 0.707106781187 0" rgba="0.55 0.56 0.6 1"/>
      <body name="leg2_proximal">
        <joint name="leg2_spin" type="hinge" axis="1 0 0" range="-1.570796326795 1.570796326795"/>
        <inertial pos="0.0392137561092 0 0" mass="0.018" fullinertia="4.1e-7 0.000009226311 0.000009226311 0 0 0"/>
        <geom name="leg2_proximal" type="capsule" size="0.005 0.0392137561092" pos="0.0392137561092 0 0" quat="0.707106781187 0 0.707106781187 0" rgba="0.72 0.74 0.78 1"/>
        <body name="leg2_distal" pos="0.0784275122184 0 0">
          <joint name="leg2_elbow" type="hinge" axis="0 -0.193833329145 0.981034474681" range="-1.303941559543 1.314052318449"/>
          <inertial pos="0.001297773314 0.251840544688 0.049758792836" mass="0.018" fullinertia="0.000658995961678 0.000024920576795 0.000634259061527 -0.000003267575389 -6.45609336e-7 -0.000125284288963"/>
          <geom name="leg2_distal" type="capsule" size="0.004 0.256712449306" pos="0.001297773314 0.251840544688 0.049758792836" quat="0.545176891445 -0.450313398684 -0.447551580082 -0.547446420361" rgba="0.22 0.22 0.24 1"/>
          <site name="leg2_tip" pos="0.002595546627 0.503681089375 0.099517585672"/>
        </body>
      </body>
    </body>
    <!-- leg 3 -->
    <body name="leg3_yoke" pos="0.021259904757 0.161439570559 0" quat="0.510438858119 0.842332184803 0.017894529398 0.172071056206">
      <joint name="leg3_motor" type="hinge" axis="0 0 1" range="-0.907571211037 1.570796326795" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-7 2e-7 2e-7 0 0 0"/>
      <geom name="yoke3_motor_pin" type="cylinder" size="0.0025 0.01" pos="0 0 0" quat="0.707106781187 0 0 -0.707106781187" rgba="0.55 0.56 0.6 1"/>
      <geom name="yoke3_spin_pin" type="cylinder" size="0.0025 0.01" pos="0 0 0" quat="0.707106781187 0 0.707106781187 0" rgba="0.55 0.56 0.6 1"/>
      <body name="leg3_proximal">
        <joint name="leg3_spin" type="hinge" axis="1 0 0" range="-1.570796326795 1.570796326795"/>
        <inertial pos="0.0392137561092 0 0" mass="0.018" fullinertia="4.1e-7 0.000009226311 0.000009226311 0 0 0"/>
        <geom name="leg3_proximal" type="capsule" size="0.005 0.0392137561092" pos="0.0392137561092 0 0" quat="0.707106781187 0 0.707106781187 0" rgba="0.72 0.74 0.78 1"/>
        <body name="leg3_distal" pos="0.0784275122184 0 0">
          <joint name="leg3_elbow" type="hinge" axis="0 0.193833329145 0.981034474681" range="-1.303941559543 1.314052318449"/>
          <inertial pos="0.001297773314 0.251840544688 -0.049758792836" mass="0.018" fullinertia="0.000658995961678 0.000024920576795 0.000634259061527 -0.000003267575389 6.45609336e-7 0.000125284288963"/>
          <geom name="leg3_distal" type="capsule" size="0.004 0.256712449306" pos="0.001297773314 0.251840544688 -0.049758792836" quat="0.447551580082 -0.547446420361 -0.545176891445 -0.450313398684" rgba="0.22 0.22 0.24 1"/>
          <site name="leg3_tip" pos="0.002595546627 0.503681089375 -0.099517585672"/>
        </body>
      </body>
    </body>
    <!-- leg 4 -->
    <body name="leg4_yoke" pos="-0.150440721658 0.062308167678 0" quat="0.405668975354 0.106201523129 -0.528088546313 -0.738428335164">
      <joint name="leg4_motor" type="hinge" axis="0 0 1" range="-0.907571211037 1.570796326795" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-7 2e-7 2e-7 0 0 0"/>
      <geom name="yoke4_motor_pin" type="cylinder" size="0.0025 0.01" pos="0 0 0" quat="0.707106781187 0 0 -0.707106781187" rgba="0.55 0.56 0.6 1"/>
      <geom name="yoke4_spin_pin" type="cylinder" size="0.0025 0.01" pos="0 0 0" quat="0.707106781187 0 0.707106781187 0" rgba="0.55 0.56 0.6 1"/>
      <body name="leg4_proximal">
        <joint name="leg4_spin" type="hinge" axis="1 0 0" range="-1.570796326795 1.570796326795"/>
        <inertial pos="0.0392137561092 0 0" mass="0.018" fullinertia="4.1e-7 0.000009226311 0.000009226311 0 0 0"/>
        <geom name="leg4_proximal" type="capsule" size="0.005 0.0392137561092" pos="0.0392137561092 0 0" quat="0.707106781187 0 0.707106781187 0" rgba="0.72 0.74 0.78 1"/>
        <body name="leg4_distal" pos="0.0784275122184 0 0">
          <joint name="leg4_elbow" type="hinge" axis="0 -0.193833329145 0.981034474681" range="-1.303941559543 1.314052318449"/>
          <inertial pos="0.001297773314 0.251840544688 0.049758792836" mass="0.018" fullinertia="0.000658995961678 0.000024920576795 0.000634259061527 -0.000003267575389 -6.45609336e-7 -0.000125284288963"/>
          <geom name="leg4_distal" type="capsule" size="0.004 0.256712449306" pos="0.001297773314 0.251840544688 0.049758792836" quat="0.545176891445 -0.450313398684 -0.447551580082 -0.547446420361" rgba="0.22 0.22 0.24 1"/>
          <site name="leg4_tip" pos="0.002595546627 0.503681089375 0.099517585672"/>
        </body>
      </body>
    </body>
    <!-- leg 5 -->
    <body name="leg5_yoke" pos="-0.150440721658 -0.062308167678 0" quat="0.106201523129 0.405668975354 0.738428335164 0.528088546313">
      <joint name="leg5_motor" type="hinge" axis="0 0 1" range="-0.907571211037 1.570796326795" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-7 2e-7 2e-7 0 0 0"/>
      <geom name="yoke5_motor_pin" type="cylinder" size="0.0025 0.01" pos="0 0 0" quat="0.707106781187 0 0 -0.707106781187" rgba="0.55 0.56 0.6 1"/>
      <geom name="yoke5_spin_pin" type="cylinder" size="0.0025 0.01" pos="0 0 0" quat="0.707106781187 0 0.707106781187 0" rgba="0.55 0.56 0.6 1"/>
      <body name="leg5_proximal">
        <joint name="leg5_spin" type="hinge" axis="1 0 0" range="-1.570796326795 1.570796326795"/>
        <inertial pos="0.0392137561092 0 0" mass="0.018" fullinertia="4.1e-7 0.000009226311 0.000009226311 0 0 0"/>
        <geom name="leg5_proximal" type="capsule" size="0.005 0.0392137561092" pos="0.0392137561092 0 0" quat="0.707106781187 0 0.707106781187 0" rgba="0.72 0.74 0.78 1"/>
        <body name="leg5_distal" pos="0.0784275122184 0 0">
          <joint name="leg5_elbow" type="hinge" axis="0 0.193833329145 0.981034474681" range="-1.303941559543 1.314052318449"/>
          <inertial pos="0.001297773314 0.251840544688 -0.049758792836" mass="0.018" fullinertia="0.000658995961678 0.000024920576795 0.000634259061527 -0.000003267575389 6.45609336e-7 0.000125284288963"/>
          <geom name="leg5_distal" type="capsule" size="0.004 0.256712449306" pos="0.001297773314 0.251840544688 -0.049758792836" quat="0.447551580082 -0.547446420361 -0.545176891445 -0.450313398684" rgba="0.22 0.22 0.24 1"/>
          <site name="leg5_tip" pos="0.002595546627 0.503681089375 -0.099517585672"/>
        </body>
      </body>
    </body>
    <!-- leg 6 -->
    <body name="leg6_yoke" pos="0.021259904757 -0.161439570559 0" quat="0.842332184803 0.510438858119 -0.172071056206 -0.017894529398">
      <joint name="leg6_motor" type="hinge" axis="0 0 1" range="-0.907571211037 1.570796326795" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-7 2e-7 2e-7 0 0 0"/>
      <geom name="yoke6_motor_pin" type="cylinder" size="0.0025 0.01" pos="0 0 0" quat="0.707106781187 0 0 -0.707106781187" rgba="0.55 0.56 0.6 1"/>
      <geom name="yoke6_spin_pin" type="cylinder" size="0.0025 0.01" pos="0 0 0" quat="0.707106781187 0 0.707106781187 0" rgba="0.55 0.56 0.6 1"/>
      <body name="leg6_proximal">
        <joint name="leg6_spin" type="hinge" axis="1 0 0" range="-1.570796326795 1.570796326795"/>
        <inertial pos="0.0392137561092 0 0" mass="0.018" fullinertia="4.1e-7 0.000009226311 0.000009226311 0 0 0"/>
        <geom name="leg6_proximal" type="capsule" size="0.005 0.0392137561092" pos="0.0392137561092 0 0" quat="0.707106781187 0 0.707106781187 0" rgba="0.72 0.74 0.78 1"/>
        <body name="leg6_distal" pos="0.0784275122184 0 0">
          <joint name="leg6_elbow" type="hinge" axis="0 -0.193833329145 0.981034474681" range="-1.303941559543 1.314052318449"/>
          <inertial pos="0.001297773314 0.251840544688 0.049758792836" mass="0.018" fullinertia="0.000658995961678 0.000024920576795 0.000634259061527 -0.000003267575389 -6.45609336e-7 -0.000125284288963"/>
          <geom name="leg6_distal" type="capsule" size="0.004 0.256712449306" pos="0.001297773314 0.251840544688 0.049758792836" quat="0.545176891445 -0.450313398684 -0.447551580082 -0.547446420361" rgba="0.22 0.22 0.24 1"/>
          <site name="leg6_tip" pos="0.002595546627 0.503681089375 0.099517585672"/>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <connect name="leg1_ball_joint" site1="leg1_tip" site2="leg1_ball" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg2_ball_joint" site1="leg2_tip" site2="leg2_ball" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg3_ball_joint" site1="leg3_tip" site2="leg3_ball" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg4_ball_joint" site1="leg4_tip" site2="leg4_ball" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg5_ball_joint" site1="leg5_tip" site2="leg5_ball" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg6_ball_joint" site1="leg6_tip" site2="leg6_ball" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
  </equality>
  <actuator>
    <motor name="leg1_motor" joint="leg1_motor" gear="1" ctrlrange="-2.5 2.5"/>
    <motor name="leg2_motor" joint="leg2_motor" gear="1" ctrlrange="-2.5 2.5"/>
    <motor name="leg3_motor" joint="leg3_motor" gear="1" ctrlrange="-2.5 2.5"/>
    <motor name="leg4_motor" joint="leg4_motor" gear="1" ctrlrange="-2.5 2.5"/>
    <motor name="leg5_motor" joint="leg5_motor" gear="1" ctrlrange="-2.5 2.5"/>
    <motor name="leg6_motor" joint="leg6_motor" gear="1" ctrlrange="-2.5 2.5"/>
  </actuator>
</mujoco>
