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
    <geom name="base_plate" type="cylinder" size="0.221 0.004" pos="0 0 -0.004" rgba="0.3 0.3 0.35 1"/>
    <body name="platform" pos="0 0 0.499999253905461" quat="1 0 0 0">
      <freejoint name="platform_free"/>
      <inertial pos="0 0 0" mass="0.05" fullinertia="1.62e-05 1.62e-05 3.24e-05 0 0 0"/>
      <geom name="platform_plate" type="cylinder" size="0.036 0.003" pos="0 0 0.003"/>
      <site name="leg1_ball" pos="0.0172751842993824 -0.0188496541509802 0"/>
      <site name="leg2_ball" pos="0.0172751842993824 0.0188496541509802 0"/>
      <site name="leg3_ball" pos="0.0076866871976084 0.0243855755338133 0"/>
      <site name="leg4_ball" pos="-0.0249618714969908 0.0055359213828332 0"/>
      <site name="leg5_ball" pos="-0.0249618714969908 -0.00553592138283318 0"/>
      <site name="leg6_ball" pos="0.00768668719760837 -0.0243855755338134 0"/>
    </body>
    <!-- leg 1 -->
    <body name="leg1_yoke" pos="0.156553450592571 -0.0677577140764214 0" quat="0.7304651052540432 0.49567374575213374 0.1451106328536249 0.4468458033942684">
      <joint name="leg1_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg1_proximal">
        <joint name="leg1_spin" type="hinge" axis="1 -2.1871259521453534e-18 2.443435409138695e-16" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.03857294418154231 -8.436388727010528e-20 9.425049764791088e-18" mass="0.018" fullinertia="4.1e-07 8.927231e-06 8.927231e-06 1.862825696051692e-23 -2.0811303813213776e-21 4.5516942667861406e-39"/>
        <geom name="leg1_proximal" type="capsule" size="0.005" fromto="0 0 0 0.07714588836308461 -1.6872777454021057e-19 1.8850099529582177e-17"/>
        <body name="leg1_distal" pos="0.07714588836308461 -1.6872777454021057e-19 1.8850099529582177e-17">
          <joint name="leg1_elbow" type="hinge" axis="-2.3888888838976107e-16 -0.2190410008976555 0.9757156552632295" range="-1.3099358736406088 1.3080580043508852"/>
          <inertial pos="-0.000242088974748742 0.2515722840854237 0.05647613073228219" mass="0.018" fullinertia="0.0006647816140615762 3.2038919613566125e-05 0.0006328938663248575 6.088912877854772e-07 1.3669162362513498e-07 -0.00014204622084260763"/>
          <geom name="leg1_distal" type="capsule" size="0.004" fromto="0 0 0 -0.000484177949497484 0.5031445681708474 0.11295226146456439"/>
          <site name="leg1_tip" pos="-0.000484177949497484 0.5031445681708474 0.11295226146456439"/>
        </body>
      </body>
    </body>
    <!-- leg 2 -->
    <body name="leg2_yoke" pos="0.156553450592571 0.0677577140764214 0" quat="0.49567374575213374 0.7304651052540432 -0.4468458033942684 -0.1451106328536249">
      <joint name="leg2_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg2_proximal">
        <joint name="leg2_spin" type="hinge" axis="1 -2.1871259521453534e-18 -2.443435409138695e-16" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.03857294418154231 -8.436388727010528e-20 -9.425049764791088e-18" mass="0.018" fullinertia="4.1e-07 8.927231e-06 8.927231e-06 1.862825696051692e-23 2.0811303813213776e-21 -4.5516942667861406e-39"/>
        <geom name="leg2_proximal" type="capsule" size="0.005" fromto="0 0 0 0.07714588836308461 -1.6872777454021057e-19 -1.8850099529582177e-17"/>
        <body name="leg2_distal" pos="0.07714588836308461 -1.6872777454021057e-19 -1.8850099529582177e-17">
          <joint name="leg2_elbow" type="hinge" axis="2.3888888838976107e-16 0.2190410008976555 0.9757156552632295" range="-1.3099358736406088 1.3080580043508852"/>
          <inertial pos="-0.000242088974748742 0.2515722840854237 -0.05647613073228219" mass="0.018" fullinertia="0.0006647816140615762 3.2038919613566125e-05 0.0006328938663248575 6.088912877854772e-07 -1.3669162362513498e-07 0.00014204622084260763"/>
          <geom name="leg2_distal" type="capsule" size="0.004" fromto="0 0 0 -0.000484177949497484 0.5031445681708474 -0.11295226146456439"/>
          <site name="leg2_tip" pos="-0.000484177949497484 0.5031445681708474 -0.11295226146456439"/>
        </body>
      </body>
    </body>
    <!-- leg 3 -->
    <body name="leg3_yoke" pos="-0.019596823603742 0.169458122301489 0" quat="0.021747264686883015 -0.1221673784655921 -0.5018213722371488 -0.8560242394252094">
      <joint name="leg3_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg3_proximal">
        <joint name="leg3_spin" type="hinge" axis="1 -1.75967012023737e-17 -6.299161786724661e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.03857294418154226 -6.787565732584383e-19 -2.4297721598983433e-16" mass="0.018" fullinertia="4.1e-07 8.927231e-06 8.927231e-06 1.4987516897859454e-22 5.3651416043906665e-20 -9.440879372088643e-37"/>
        <geom name="leg3_proximal" type="capsule" size="0.005" fromto="0 0 0 0.07714588836308452 -1.3575131465168767e-18 -4.859544319796687e-16"/>
        <body name="leg3_distal" pos="0.07714588836308452 -1.3575131465168767e-18 -4.859544319796687e-16">
          <joint name="leg3_elbow" type="hinge" axis="6.142336371299281e-15 -0.21904100089765696 0.9757156552632291" range="-1.3099358736406062 1.3080580043508878"/>
          <inertial pos="-0.00024208897474763445 0.2515722840854234 0.05647613073228253" mass="0.018" fullinertia="0.0006647816140615762 3.203891961356672e-05 0.000632893866324857 6.088912877826917e-07 1.3669162362451064e-07 -0.00014204622084260853"/>
          <geom name="leg3_distal" type="capsule" size="0.004" fromto="0 0 0 -0.0004841779494952689 0.5031445681708469 0.11295226146456507"/>
          <site name="leg3_tip" pos="-0.0004841779494952689 0.5031445681708469 0.11295226146456507"/>
        </body>
      </body>
    </body>
    <!-- leg 4 -->
    <body name="leg4_yoke" pos="-0.136956626988829 0.101700408225068 0" quat="0.3735063672865427 0.7522123699409252 0.40917843603094045 0.3567107393835243">
      <joint name="leg4_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg4_proximal">
        <joint name="leg4_spin" type="hinge" axis="1 -3.730534784031322e-17 8.574838166610023e-16" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.038572944181542286 -1.438977099917421e-18 3.307567539664068e-17" mass="0.018" fullinertia="4.1e-07 8.927231e-06 8.927231e-06 3.177382650912988e-22 -7.303387745263405e-21 2.7245542024973223e-37"/>
        <geom name="leg4_proximal" type="capsule" size="0.005" fromto="0 0 0 0.07714588836308457 -2.877954199834842e-18 6.615135079328136e-17"/>
        <body name="leg4_distal" pos="0.07714588836308457 -2.877954199834842e-18 6.615135079328136e-17">
          <joint name="leg4_elbow" type="hinge" axis="-8.284889833212273e-16 0.21904100089765538 0.9757156552632295" range="-1.3099358736406082 1.3080580043508858"/>
          <inertial pos="-0.000242088974748485 0.2515722840854237 -0.056476130732282165" mass="0.018" fullinertia="0.0006647816140615762 3.2038919613566125e-05 0.0006328938663248575 6.088912877848308e-07 -1.3669162362498982e-07 0.00014204622084260758"/>
          <geom name="leg4_distal" type="capsule" size="0.004" fromto="0 0 0 -0.00048417794949697 0.5031445681708474 -0.11295226146456433"/>
          <site name="leg4_tip" pos="-0.00048417794949697 0.5031445681708474 -0.11295226146456433"/>
        </body>
      </body>
    </body>
    <!-- leg 5 -->
    <body name="leg5_yoke" pos="-0.136956626988829 -0.101700408225067 0" quat="0.7522123699409241 0.37350636728654324 -0.3567107393835236 -0.40917843603094267">
      <joint name="leg5_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg5_proximal">
        <joint name="leg5_spin" type="hinge" axis="1 -6.332996912055158e-17 1.750923805352961e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.038572944181542716 -2.44282336390586e-18 6.753828621001413e-17" mass="0.018" fullinertia="4.1e-07 8.927231e-06 8.927231e-06 5.393959762226046e-22 -1.4913022513590205e-20 9.44441255279758e-37"/>
        <geom name="leg5_proximal" type="capsule" size="0.005" fromto="0 0 0 0.07714588836308543 -4.88564672781172e-18 1.3507657242002826e-16"/>
        <body name="leg5_distal" pos="0.07714588836308543 -4.88564672781172e-18 1.3507657242002826e-16">
          <joint name="leg5_elbow" type="hinge" axis="-1.722275627878935e-15 -0.21904100089765577 0.9757156552632295" range="-1.3099358736406124 1.3080580043508816"/>
          <inertial pos="-0.0002420889747496927 0.2515722840854236 0.05647613073228224" mass="0.018" fullinertia="0.0006647816140615762 3.203891961356642e-05 0.0006328938663248574 6.088912877878684e-07 1.3669162362567198e-07 -0.00014204622084260777"/>
          <geom name="leg5_distal" type="capsule" size="0.004" fromto="0 0 0 -0.0004841779494993854 0.5031445681708472 0.11295226146456448"/>
          <site name="leg5_tip" pos="-0.0004841779494993854 0.5031445681708472 0.11295226146456448"/>
        </body>
      </body>
    </body>
    <!-- leg 6 -->
    <body name="leg6_yoke" pos="-0.019596823603742 -0.169458122301489 0" quat="0.12216737846559163 -0.02174726468688334 -0.8560242394252093 -0.5018213722371493">
      <joint name="leg6_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg6_proximal">
        <joint name="leg6_spin" type="hinge" axis="1 3.015346997039326e-17 5.242306974356927e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.03857294418154225 1.1631081140477896e-18 2.0221121430437939e-16" mass="0.018" fullinertia="4.1e-07 8.927231e-06 8.927231e-06 -2.5682406918940256e-22 -4.464993947350903e-20 -1.3463506090943309e-36"/>
        <geom name="leg6_proximal" type="capsule" size="0.005" fromto="0 0 0 0.0771458883630845 2.3262162280955792e-18 4.0442242860875877e-16"/>
        <body name="leg6_distal" pos="0.0771458883630845 2.3262162280955792e-18 4.0442242860875877e-16">
          <joint name="leg6_elbow" type="hinge" axis="-5.121605830818519e-15 0.21904100089765657 0.9757156552632292" range="-1.309935873640606 1.308058004350888"/>
          <inertial pos="-0.00024208897474768502 0.2515722840854236 -0.056476130732282456" mass="0.018" fullinertia="0.0006647816140615762 3.203891961356642e-05 0.0006328938663248572 6.088912877828188e-07 -1.3669162362453886e-07 0.0001420462208426083"/>
          <geom name="leg6_distal" type="capsule" size="0.004" fromto="0 0 0 -0.00048417794949537005 0.5031445681708472 -0.11295226146456491"/>
          <site name="leg6_tip" pos="-0.00048417794949537005 0.5031445681708472 -0.11295226146456491"/>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <connect name="leg1_ball_joint" body1="leg1_distal" body2="platform" anchor="-0.000484177949497484 0.5031445681708474 0.11295226146456439" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg2_ball_joint" body1="leg2_distal" body2="platform" anchor="-0.000484177949497484 0.5031445681708474 -0.11295226146456439" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg3_ball_joint" body1="leg3_distal" body2="platform" anchor="-0.0004841779494952689 0.5031445681708469 0.11295226146456507" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg4_ball_joint" body1="leg4_distal" body2="platform" anchor="-0.00048417794949697 0.5031445681708474 -0.11295226146456433" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg5_ball_joint" body1="leg5_distal" body2="platform" anchor="-0.0004841779494993854 0.5031445681708472 0.11295226146456448" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg6_ball_joint" body1="leg6_distal" body2="platform" anchor="-0.00048417794949537005 0.5031445681708472 -0.11295226146456491" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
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
