<!-- Generated from urs6.yaml by urs6_pin.mjcf; do not edit: run `urs6 urdf`.
     MuJoCo twin of urs6.urdf: same tree, joint names, frames and inertias; the six ball joints
     are connect equalities; SI units (m, kg, s, rad, N, Nm). -->
<mujoco model="urs6">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <option timestep="0.0001" gravity="0 0 -9.80665" integrator="RK4" solver="Newton"
          jacobian="dense" tolerance="1e-12" iterations="100" ls_iterations="50">
    <flag contact="disable"/>
  </option>
  <default>
    <geom contype="0" conaffinity="0" group="1" rgba="0.7 0.7 0.75 1"/>
    <site group="2" size="0.004"/>
  </default>
  <worldbody>
    <geom name="base_plate" type="cylinder" size="0.213 0.004" pos="0 0 -0.004" rgba="0.3 0.3 0.35 1"/>
    <body name="platform" pos="0 0 0.499999580396068" quat="1 0 0 0">
      <freejoint name="platform_free"/>
      <inertial pos="0 0 0" mass="0.05" fullinertia="1.445e-05 1.445e-05 2.89e-05 0 0 0"/>
      <geom name="platform_plate" type="cylinder" size="0.034 0.003" pos="0 0 0.003"/>
      <site name="leg1_ball" pos="0.0224778549515201 -0.00544029747780217 0"/>
      <site name="leg2_ball" pos="0.0224778549515201 0.00544029747780217 0"/>
      <site name="leg3_ball" pos="-0.00652749165583897 0.0221865421494994 0"/>
      <site name="leg4_ball" pos="-0.0159503632956812 0.0167462446716972 0"/>
      <site name="leg5_ball" pos="-0.0159503632956812 -0.0167462446716972 0"/>
      <site name="leg6_ball" pos="-0.00652749165583899 -0.0221865421494994 0"/>
    </body>
    <!-- leg 1 -->
    <body name="leg1_yoke" pos="0.129180816901605 -0.0991314028806138 0" quat="0.4042373349900347 0.43666320944935566 -0.7205338057658748 -0.35601749010699935">
      <joint name="leg1_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg1_proximal">
        <joint name="leg1_twist" type="hinge" axis="1 -2.7998380878462285e-17 7.106300997397657e-16" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.03921375610919904 -1.0979216792204821e-18 2.786647541505096e-17" mass="0.018" fullinertia="4.1e-07 9.226311e-06 9.226311e-06 2.468424333209767e-22 -6.265135965266793e-21 1.7541366301089216e-37"/>
        <geom name="leg1_proximal" type="capsule" size="0.005" fromto="0 0 0 0.07842751221839808 -2.1958433584409642e-18 5.573295083010192e-17"/>
        <body name="leg1_distal" pos="0.07842751221839808 -2.1958433584409642e-18 5.573295083010192e-17">
          <joint name="leg1_elbow" type="hinge" axis="-6.917256072142934e-16 0.1938333291453009 0.9810344746809102" range="-1.3039415595427897 1.3140523184487043"/>
          <inertial pos="0.0012977733136870142 0.25184054468754846 -0.04975879283593063" mass="0.018" fullinertia="0.0006589959616781756 2.4920576794956123e-05 0.0006342590615268682 -3.26757538867673e-06 6.45609336029163e-07 0.00012528428896339838"/>
          <geom name="leg1_distal" type="capsule" size="0.004" fromto="0 0 0 0.0025955466273740284 0.5036810893750969 -0.09951758567186127"/>
          <site name="leg1_tip" pos="0.0025955466273740284 0.5036810893750969 -0.09951758567186127"/>
        </body>
      </body>
    </body>
    <!-- leg 2 -->
    <body name="leg2_yoke" pos="0.129180816901605 0.0991314028806138 0" quat="0.43666320944935566 0.4042373349900347 0.35601749010699935 0.7205338057658748">
      <joint name="leg2_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg2_proximal">
        <joint name="leg2_twist" type="hinge" axis="1 -2.7998380878462285e-17 -7.106300997397657e-16" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.03921375610919904 -1.0979216792204821e-18 -2.786647541505096e-17" mass="0.018" fullinertia="4.1e-07 9.226311e-06 9.226311e-06 2.468424333209767e-22 6.265135965266793e-21 -1.7541366301089216e-37"/>
        <geom name="leg2_proximal" type="capsule" size="0.005" fromto="0 0 0 0.07842751221839808 -2.1958433584409642e-18 -5.573295083010192e-17"/>
        <body name="leg2_distal" pos="0.07842751221839808 -2.1958433584409642e-18 -5.573295083010192e-17">
          <joint name="leg2_elbow" type="hinge" axis="6.917256072142934e-16 -0.1938333291453009 0.9810344746809102" range="-1.3039415595427897 1.3140523184487043"/>
          <inertial pos="0.0012977733136870142 0.25184054468754846 0.04975879283593063" mass="0.018" fullinertia="0.0006589959616781756 2.4920576794956123e-05 0.0006342590615268682 -3.26757538867673e-06 -6.45609336029163e-07 -0.00012528428896339838"/>
          <geom name="leg2_distal" type="capsule" size="0.004" fromto="0 0 0 0.0025955466273740284 0.5036810893750969 0.09951758567186127"/>
          <site name="leg2_tip" pos="0.0025955466273740284 0.5036810893750969 0.09951758567186127"/>
        </body>
      </body>
    </body>
    <!-- leg 3 -->
    <body name="leg3_yoke" pos="0.021259904756599 0.161439570558723 0" quat="0.5104388581192539 0.8423321848034078 0.017894529398250095 0.1720710562059903">
      <joint name="leg3_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg3_proximal">
        <joint name="leg3_twist" type="hinge" axis="1 -3.810014484299785e-17 -1.9878650849579784e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.03921375610919898 -1.4940497875984728e-18 -7.795165661953427e-17" mass="0.018" fullinertia="4.1e-07 9.226311e-06 9.226311e-06 3.3590272608091525e-22 1.752563681503096e-20 -6.67729301118455e-37"/>
        <geom name="leg3_proximal" type="capsule" size="0.005" fromto="0 0 0 0.07842751221839796 -2.9880995751969457e-18 -1.5590331323906855e-16"/>
        <body name="leg3_distal" pos="0.07842751221839796 -2.9880995751969457e-18 -1.5590331323906855e-16">
          <joint name="leg3_elbow" type="hinge" axis="1.95754925727411e-15 0.19383332914530038 0.9810344746809103" range="-1.3039415595427897 1.3140523184487043"/>
          <inertial pos="0.0012977733136868548 0.25184054468754863 -0.04975879283593052" mass="0.018" fullinertia="0.0006589959616781756 2.4920576794956123e-05 0.0006342590615268684 -3.267575388676327e-06 6.456093360290815e-07 0.000125284288963398"/>
          <geom name="leg3_distal" type="capsule" size="0.004" fromto="0 0 0 0.0025955466273737096 0.5036810893750973 -0.09951758567186104"/>
          <site name="leg3_tip" pos="0.0025955466273737096 0.5036810893750973 -0.09951758567186104"/>
        </body>
      </body>
    </body>
    <!-- leg 4 -->
    <body name="leg4_yoke" pos="-0.150440721658204 0.0623081676781091 0" quat="0.4056689753540529 0.10620152312921839 -0.5280885463129903 -0.738428335164124">
      <joint name="leg4_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg4_proximal">
        <joint name="leg4_twist" type="hinge" axis="1 -1.5906283473206177e-17 -2.1041153180673014e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.039213756109198784 -6.237451207220864e-19 -8.251026490832038e-17" mass="0.018" fullinertia="4.1e-07 9.226311e-06 9.226311e-06 1.4023474195394581e-22 1.855053502394525e-20 -2.950700686705127e-37"/>
        <geom name="leg4_proximal" type="capsule" size="0.005" fromto="0 0 0 0.07842751221839757 -1.2474902414441728e-18 -1.6502052981664077e-16"/>
        <body name="leg4_distal" pos="0.07842751221839757 -1.2474902414441728e-18 -1.6502052981664077e-16">
          <joint name="leg4_elbow" type="hinge" axis="2.061126497848271e-15 -0.19383332914530124 0.9810344746809101" range="-1.3039415595427866 1.3140523184487074"/>
          <inertial pos="0.001297773313687877 0.2518405446875484 0.04975879283593072" mass="0.018" fullinertia="0.0006589959616781756 2.4920576794956123e-05 0.0006342590615268682 -3.2675753886789036e-06 -6.456093360295936e-07 -0.0001252842889633986"/>
          <geom name="leg4_distal" type="capsule" size="0.004" fromto="0 0 0 0.002595546627375754 0.5036810893750968 0.09951758567186143"/>
          <site name="leg4_tip" pos="0.002595546627375754 0.5036810893750968 0.09951758567186143"/>
        </body>
      </body>
    </body>
    <!-- leg 5 -->
    <body name="leg5_yoke" pos="-0.150440721658204 -0.062308167678109 0" quat="0.10620152312921835 0.405668975354053 0.738428335164124 0.5280885463129903">
      <joint name="leg5_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg5_proximal">
        <joint name="leg5_twist" type="hinge" axis="1 7.256896848409731e-17 3.2100559675335935e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.03921375610919882 2.8457018312315278e-18 1.2587835180774057e-16" mass="0.018" fullinertia="4.1e-07 9.226311e-06 9.226311e-06 -6.397905951050005e-22 -2.830085173718206e-20 -2.053763617788676e-36"/>
        <geom name="leg5_proximal" type="capsule" size="0.005" fromto="0 0 0 0.07842751221839764 5.6914036624630556e-18 2.5175670361548115e-16"/>
        <body name="leg5_distal" pos="0.07842751221839764 5.6914036624630556e-18 2.5175670361548115e-16">
          <joint name="leg5_elbow" type="hinge" axis="-3.1632418545595523e-15 0.1938333291453016 0.98103447468091" range="-1.303941559542787 1.314052318448707"/>
          <inertial pos="0.001297773313687834 0.2518405446875484 -0.0497587928359308" mass="0.018" fullinertia="0.0006589959616781756 2.4920576794956343e-05 0.0006342590615268681 -3.267575388678794e-06 6.456093360295731e-07 0.00012528428896339878"/>
          <geom name="leg5_distal" type="capsule" size="0.004" fromto="0 0 0 0.002595546627375668 0.5036810893750968 -0.0995175856718616"/>
          <site name="leg5_tip" pos="0.002595546627375668 0.5036810893750968 -0.0995175856718616"/>
        </body>
      </body>
    </body>
    <!-- leg 6 -->
    <body name="leg6_yoke" pos="0.021259904756599 -0.161439570558723 0" quat="0.8423321848034078 0.5104388581192537 -0.17207105620599084 -0.01789452939825036">
      <joint name="leg6_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg6_proximal">
        <joint name="leg6_twist" type="hinge" axis="1 1.664808134915658e-19 1.2358254433209037e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.03921375610919892 6.528338017119295e-21 4.846135752792855e-17" mass="0.018" fullinertia="4.1e-07 9.226311e-06 9.226311e-06 -1.46774662727464e-24 -1.089542145002996e-20 -1.8138786263344432e-39"/>
        <geom name="leg6_proximal" type="capsule" size="0.005" fromto="0 0 0 0.07842751221839785 1.305667603423859e-20 9.69227150558571e-17"/>
        <body name="leg6_distal" pos="0.07842751221839785 1.305667603423859e-20 9.69227150558571e-17">
          <joint name="leg6_elbow" type="hinge" axis="-1.2123550950553076e-15 -0.19383332914530105 0.9810344746809101" range="-1.3039415595427895 1.3140523184487045"/>
          <inertial pos="0.001297773313687001 0.25184054468754835 0.04975879283593065" mass="0.018" fullinertia="0.0006589959616781756 2.4920576794956268e-05 0.0006342590615268682 -3.2675753886766984e-06 -6.456093360291572e-07 -0.00012528428896339846"/>
          <geom name="leg6_distal" type="capsule" size="0.004" fromto="0 0 0 0.002595546627374002 0.5036810893750967 0.0995175856718613"/>
          <site name="leg6_tip" pos="0.002595546627374002 0.5036810893750967 0.0995175856718613"/>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <connect name="leg1_ball_joint" body1="leg1_distal" body2="platform" anchor="0.0025955466273740284 0.5036810893750969 -0.09951758567186127" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg2_ball_joint" body1="leg2_distal" body2="platform" anchor="0.0025955466273740284 0.5036810893750969 0.09951758567186127" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg3_ball_joint" body1="leg3_distal" body2="platform" anchor="0.0025955466273737096 0.5036810893750973 -0.09951758567186104" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg4_ball_joint" body1="leg4_distal" body2="platform" anchor="0.002595546627375754 0.5036810893750968 0.09951758567186143" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg5_ball_joint" body1="leg5_distal" body2="platform" anchor="0.002595546627375668 0.5036810893750968 -0.0995175856718616" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg6_ball_joint" body1="leg6_distal" body2="platform" anchor="0.002595546627374002 0.5036810893750967 0.0995175856718613" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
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
