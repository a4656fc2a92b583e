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
    <geom name="base_plate" type="cylinder" size="0.154 0.004" pos="0 0 -0.004" rgba="0.3 0.3 0.35 1"/>
    <body name="platform" pos="0 0 0.406070750707477" quat="1 0 0 0">
      <freejoint name="platform_free"/>
      <inertial pos="0 0 0" mass="0.05" fullinertia="1.125e-05 1.125e-05 2.25e-05 0 0 0"/>
      <geom name="platform_plate" type="cylinder" size="0.03 0.003" pos="0 0 0.003"/>
      <site name="leg1_ball" pos="0.01871000726014 -0.007066514581143 0"/>
      <site name="leg2_ball" pos="0.01871000726014 0.007066514581143 0"/>
      <site name="leg3_ball" pos="-0.003235222486587 0.019736598882844 0"/>
      <site name="leg4_ball" pos="-0.015474784773553 0.012670084301701 0"/>
      <site name="leg5_ball" pos="-0.015474784773553 -0.012670084301701 0"/>
      <site name="leg6_ball" pos="-0.003235222486587 -0.019736598882844 0"/>
    </body>
    <!-- leg 1 -->
    <body name="leg1_yoke" pos="0.098306837875778 -0.033560956881007 0" quat="0.17529459662947422 -0.12945772144307113 -0.6520609381779952 -0.7261742460688834">
      <joint name="leg1_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg1_proximal">
        <joint name="leg1_twist" type="hinge" axis="1 -3.708676682625867e-18 -6.167997290364503e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.07570338824387819 -2.807593907758442e-19 -4.669382935596527e-16" mass="0.018" fullinertia="4.1e-07 3.438602e-05 3.438602e-05 1.2600607314243012e-22 2.0956399929737018e-19 -7.772051177119803e-37"/>
        <geom name="leg1_proximal" type="capsule" size="0.006" fromto="0 0 0 0.15140677648775638 -5.615187815516884e-19 -9.338765871193053e-16"/>
        <body name="leg1_distal" pos="0.15140677648775638 -5.615187815516884e-19 -9.338765871193053e-16">
          <joint name="leg1_elbow" type="hinge" axis="6.007201181178912e-15 -0.22626137008728872 0.9740666262665111" range="-1.0562081575370759 1.561785720454418"/>
          <inertial pos="0.043768345390270094 0.1650440027542236 0.038337297655903164" mass="0.018" fullinertia="0.00028710210185947665 3.3987583612587766e-05 0.0002915591145279355 -7.22016493623947e-05 -1.6771382641363147e-05 -6.32424209362189e-05"/>
          <geom name="leg1_distal" type="capsule" size="0.005" fromto="0 0 0 0.08753669078054019 0.3300880055084472 0.07667459531180633"/>
          <site name="leg1_tip" pos="0.08753669078054019 0.3300880055084472 0.07667459531180633"/>
        </body>
      </body>
    </body>
    <!-- leg 2 -->
    <body name="leg2_yoke" pos="0.098306837875778 0.033560956881007 0" quat="0.12945772144307113 -0.17529459662947422 -0.7261742460688834 -0.6520609381779952">
      <joint name="leg2_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg2_proximal">
        <joint name="leg2_twist" type="hinge" axis="1 -3.708676682625867e-18 6.167997290364503e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.07570338824387819 -2.807593907758442e-19 4.669382935596527e-16" mass="0.018" fullinertia="4.1e-07 3.438602e-05 3.438602e-05 1.2600607314243012e-22 -2.0956399929737018e-19 7.772051177119803e-37"/>
        <geom name="leg2_proximal" type="capsule" size="0.006" fromto="0 0 0 0.15140677648775638 -5.615187815516884e-19 9.338765871193053e-16"/>
        <body name="leg2_distal" pos="0.15140677648775638 -5.615187815516884e-19 9.338765871193053e-16">
          <joint name="leg2_elbow" type="hinge" axis="-6.007201181178912e-15 0.22626137008728872 0.9740666262665111" range="-1.0562081575370759 1.561785720454418"/>
          <inertial pos="0.043768345390270094 0.1650440027542236 -0.038337297655903164" mass="0.018" fullinertia="0.00028710210185947665 3.3987583612587766e-05 0.0002915591145279355 -7.22016493623947e-05 1.6771382641363147e-05 6.32424209362189e-05"/>
          <geom name="leg2_distal" type="capsule" size="0.005" fromto="0 0 0 0.08753669078054019 0.3300880055084472 -0.07667459531180633"/>
          <site name="leg2_tip" pos="0.08753669078054019 0.3300880055084472 -0.07667459531180633"/>
        </body>
      </body>
    </body>
    <!-- leg 3 -->
    <body name="leg3_yoke" pos="-0.020088777703622 0.101916697406645 0" quat="0.7165326429844022 0.49997247655612204 -0.43814414457474715 -0.21127754920717023">
      <joint name="leg3_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg3_proximal">
        <joint name="leg3_twist" type="hinge" axis="1 -6.683616776211187e-18 -3.607487565622864e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.0757033882438778 -5.059724356828105e-19 -2.730990317653093e-16" mass="0.018" fullinertia="4.1e-07 3.438602e-05 3.438602e-05 2.270826972608868e-22 1.2256806967935373e-19 -8.191980067367505e-37"/>
        <geom name="leg3_proximal" type="capsule" size="0.006" fromto="0 0 0 0.1514067764877556 -1.011944871365621e-18 -5.461980635306186e-16"/>
        <body name="leg3_distal" pos="0.1514067764877556 -1.011944871365621e-18 -5.461980635306186e-16">
          <joint name="leg3_elbow" type="hinge" axis="3.512420998055729e-15 -0.2262613700872881 0.9740666262665112" range="-1.0562081575370734 1.5617857204544205"/>
          <inertial pos="0.04376834539027043 0.1650440027542235 0.03833729765590315" mass="0.018" fullinertia="0.0002871021018594764 3.398758361258804e-05 0.0002915591145279355 -7.220164936239522e-05 -1.6771382641363265e-05 -6.324242093621883e-05"/>
          <geom name="leg3_distal" type="capsule" size="0.005" fromto="0 0 0 0.08753669078054085 0.330088005508447 0.0766745953118063"/>
          <site name="leg3_tip" pos="0.08753669078054085 0.330088005508447 0.0766745953118063"/>
        </body>
      </body>
    </body>
    <!-- leg 4 -->
    <body name="leg4_yoke" pos="-0.078218060172155 0.068355740525638 0" quat="0.6294301979991938 0.5412380463549274 -0.5148966968617128 -0.21391679360324822">
      <joint name="leg4_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg4_proximal">
        <joint name="leg4_twist" type="hinge" axis="1 8.625031846102535e-17 5.721372351642347e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.07570338824387797 6.529441344613118e-18 4.3312727242416976e-16" mass="0.018" fullinertia="4.1e-07 3.438602e-05 3.438602e-05 -2.9304425450381664e-21 -1.9438946144684743e-19 -1.6766152955257798e-35"/>
        <geom name="leg4_proximal" type="capsule" size="0.006" fromto="0 0 0 0.15140677648775594 1.3058882689226235e-17 8.662545448483395e-16"/>
        <body name="leg4_distal" pos="0.15140677648775594 1.3058882689226235e-17 8.662545448483395e-16">
          <joint name="leg4_elbow" type="hinge" axis="-5.592512979404212e-15 0.2262613700872885 0.9740666262665111" range="-1.0562081575370745 1.5617857204544194"/>
          <inertial pos="0.04376834539027027 0.16504400275422357 -0.03833729765590314" mass="0.018" fullinertia="0.00028710210185947655 3.398758361258797e-05 0.0002915591145279355 -7.220164936239495e-05 1.6771382641363194e-05 6.32424209362188e-05"/>
          <geom name="leg4_distal" type="capsule" size="0.005" fromto="0 0 0 0.08753669078054054 0.33008800550844714 -0.07667459531180627"/>
          <site name="leg4_tip" pos="0.08753669078054054 0.33008800550844714 -0.07667459531180627"/>
        </body>
      </body>
    </body>
    <!-- leg 5 -->
    <body name="leg5_yoke" pos="-0.078218060172156 -0.068355740525638 0" quat="0.5412380463549282 0.6294301979991938 0.21391679360324853 0.514896696861712">
      <joint name="leg5_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg5_proximal">
        <joint name="leg5_twist" type="hinge" axis="1 -2.8586937987443575e-18 -7.490862179190926e-16" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.07570338824387816 -2.16412806516711e-19 -5.670836478326739e-17" mass="0.018" fullinertia="4.1e-07 3.438602e-05 3.438602e-05 9.712703768001427e-23 2.545096832174345e-20 -7.275652531340708e-38"/>
        <geom name="leg5_proximal" type="capsule" size="0.006" fromto="0 0 0 0.15140677648775633 -4.32825613033422e-19 -1.1341672956653479e-16"/>
        <body name="leg5_distal" pos="0.15140677648775633 -4.32825613033422e-19 -1.1341672956653479e-16">
          <joint name="leg5_elbow" type="hinge" axis="7.290130730956273e-16 -0.22626137008728728 0.9740666262665113" range="-1.0562081575370752 1.5617857204544188"/>
          <inertial pos="0.04376834539027 0.16504400275422362 0.03833729765590315" mass="0.018" fullinertia="0.00028710210185947676 3.398758361258769e-05 0.0002915591145279355 -7.220164936239455e-05 -1.6771382641363103e-05 -6.324242093621887e-05"/>
          <geom name="leg5_distal" type="capsule" size="0.005" fromto="0 0 0 0.08753669078054 0.33008800550844725 0.0766745953118063"/>
          <site name="leg5_tip" pos="0.08753669078054 0.33008800550844725 0.0766745953118063"/>
        </body>
      </body>
    </body>
    <!-- leg 6 -->
    <body name="leg6_yoke" pos="-0.020088777703622 -0.101916697406645 0" quat="0.49997247655612254 0.7165326429844022 0.21127754920716985 0.4381441445747469">
      <joint name="leg6_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg6_proximal">
        <joint name="leg6_twist" type="hinge" axis="1 -5.208810578997765e-17 2.31837405601537e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.07570338824387782 -3.943246095506858e-18 1.755087712570653e-16" mass="0.018" fullinertia="4.1e-07 3.438602e-05 3.438602e-05 1.7697465240823963e-21 -7.876912329465933e-20 4.102934427156008e-36"/>
        <geom name="leg6_proximal" type="capsule" size="0.006" fromto="0 0 0 0.15140677648775563 -7.886492191013716e-18 3.510175425141306e-16"/>
        <body name="leg6_distal" pos="0.15140677648775563 -7.886492191013716e-18 3.510175425141306e-16">
          <joint name="leg6_elbow" type="hinge" axis="-2.2464652689854074e-15 0.22626137008728758 0.9740666262665113" range="-1.0562081575370734 1.5617857204544205"/>
          <inertial pos="0.04376834539027037 0.16504400275422354 -0.038337297655903116" mass="0.018" fullinertia="0.0002871021018594765 3.398758361258797e-05 0.0002915591145279355 -7.220164936239512e-05 1.677138264136323e-05 6.324242093621879e-05"/>
          <geom name="leg6_distal" type="capsule" size="0.005" fromto="0 0 0 0.08753669078054074 0.3300880055084471 -0.07667459531180623"/>
          <site name="leg6_tip" pos="0.08753669078054074 0.3300880055084471 -0.07667459531180623"/>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <connect name="leg1_ball_joint" body1="leg1_distal" body2="platform" anchor="0.08753669078054019 0.3300880055084472 0.07667459531180633" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg2_ball_joint" body1="leg2_distal" body2="platform" anchor="0.08753669078054019 0.3300880055084472 -0.07667459531180633" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg3_ball_joint" body1="leg3_distal" body2="platform" anchor="0.08753669078054085 0.330088005508447 0.0766745953118063" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg4_ball_joint" body1="leg4_distal" body2="platform" anchor="0.08753669078054054 0.33008800550844714 -0.07667459531180627" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg5_ball_joint" body1="leg5_distal" body2="platform" anchor="0.08753669078054 0.33008800550844725 0.0766745953118063" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg6_ball_joint" body1="leg6_distal" body2="platform" anchor="0.08753669078054074 0.3300880055084471 -0.07667459531180623" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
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
