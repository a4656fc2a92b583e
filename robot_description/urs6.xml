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
    <geom name="base_plate" type="cylinder" size="0.159 0.004" pos="0 0 -0.004" rgba="0.3 0.3 0.35 1"/>
    <body name="platform" pos="0 0 0.360817003222834" quat="1 0 0 0">
      <freejoint name="platform_free"/>
      <inertial pos="0 0 0" mass="0.05" fullinertia="1.146936e-05 1.146936e-05 2.293872e-05 0 0 0"/>
      <geom name="platform_plate" type="cylinder" size="0.03 0.003" pos="0 0 0.003"/>
      <site name="leg1_ball" pos="0.018292498029693 -0.008781344917313 0"/>
      <site name="leg2_ball" pos="0.018292498029693 0.008781344917313 0"/>
      <site name="leg3_ball" pos="-0.001541381237061 0.020232440451048 0"/>
      <site name="leg4_ball" pos="-0.016751116792633 0.011451095533735 0"/>
      <site name="leg5_ball" pos="-0.016751116792633 -0.011451095533735 0"/>
      <site name="leg6_ball" pos="-0.001541381237061 -0.020232440451048 0"/>
    </body>
    <!-- leg 1 -->
    <body name="leg1_yoke" pos="0.089368981519953 -0.062482715725858 0" quat="0.7001179598087496 0.5973233241108235 0.029070358694805905 0.3901212671359839">
      <joint name="leg1_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg1_proximal">
        <joint name="leg1_twist" type="hinge" axis="1 -3.3804332602776526e-17 -3.5173014065768256e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.048880963534206776 -1.6523883492545166e-18 -1.71929081793696e-16" mass="0.018" fullinertia="4.1e-07 1.433609e-05 1.433609e-05 4.707621782162002e-22 4.898225594511547e-20 -1.655812471603011e-36"/>
        <geom name="leg1_proximal" type="capsule" size="0.005" fromto="0 0 0 0.09776192706841355 -3.304776698509033e-18 -3.43858163587392e-16"/>
        <body name="leg1_distal" pos="0.09776192706841355 -3.304776698509033e-18 -3.43858163587392e-16">
          <joint name="leg1_elbow" type="hinge" axis="3.5072692802851894e-15 -0.06649376563394173 0.997786840528486" range="-1.2008171566206924 1.4171767213708015"/>
          <inertial pos="0.018795377469220633 0.17268074584537355 0.011507661333411476" mass="0.018" fullinertia="0.000299512386738368 5.004520365505744e-06 0.00030171969289612637 -3.243993032501874e-05 -2.1618376156080413e-06 -1.986167782323661e-05"/>
          <geom name="leg1_distal" type="capsule" size="0.004" fromto="0 0 0 0.037590754938441266 0.3453614916907471 0.023015322666822952"/>
          <site name="leg1_tip" pos="0.037590754938441266 0.3453614916907471 0.023015322666822952"/>
        </body>
      </body>
    </body>
    <!-- leg 2 -->
    <body name="leg2_yoke" pos="0.089368981519953 0.062482715725858 0" quat="0.5973233241108235 0.7001179598087497 -0.3901212671359839 -0.029070358694805863">
      <joint name="leg2_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg2_proximal">
        <joint name="leg2_twist" type="hinge" axis="1 -3.3804332602776526e-17 3.5173014065768256e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.048880963534206776 -1.6523883492545166e-18 1.71929081793696e-16" mass="0.018" fullinertia="4.1e-07 1.433609e-05 1.433609e-05 4.707621782162002e-22 -4.898225594511547e-20 1.655812471603011e-36"/>
        <geom name="leg2_proximal" type="capsule" size="0.005" fromto="0 0 0 0.09776192706841355 -3.304776698509033e-18 3.43858163587392e-16"/>
        <body name="leg2_distal" pos="0.09776192706841355 -3.304776698509033e-18 3.43858163587392e-16">
          <joint name="leg2_elbow" type="hinge" axis="-3.5072692802851894e-15 0.06649376563394173 0.997786840528486" range="-1.2008171566206924 1.4171767213708015"/>
          <inertial pos="0.018795377469220633 0.17268074584537355 -0.011507661333411476" mass="0.018" fullinertia="0.000299512386738368 5.004520365505744e-06 0.00030171969289612637 -3.243993032501874e-05 2.1618376156080413e-06 1.986167782323661e-05"/>
          <geom name="leg2_distal" type="capsule" size="0.004" fromto="0 0 0 0.037590754938441266 0.3453614916907471 -0.023015322666822952"/>
          <site name="leg2_tip" pos="0.037590754938441266 0.3453614916907471 -0.023015322666822952"/>
        </body>
      </body>
    </body>
    <!-- leg 3 -->
    <body name="leg3_yoke" pos="0.009427128356058 0.10863716616955 0" quat="0.012204052008036528 0.2734859929285847 0.5318323523003416 0.8013805724081016">
      <joint name="leg3_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg3_proximal">
        <joint name="leg3_twist" type="hinge" axis="1 -9.197322131147053e-18 -2.736549275028068e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.04888096353420651 -4.495739677049496e-19 -1.3376516532220625e-16" mass="0.018" fullinertia="4.1e-07 1.433609e-05 1.433609e-05 1.2808273575734567e-22 3.810943149347563e-20 -3.505047176803759e-37"/>
        <geom name="leg3_proximal" type="capsule" size="0.005" fromto="0 0 0 0.09776192706841302 -8.991479354098993e-19 -2.675303306444125e-16"/>
        <body name="leg3_distal" pos="0.09776192706841302 -8.991479354098993e-19 -2.675303306444125e-16">
          <joint name="leg3_elbow" type="hinge" axis="2.7298812904985264e-15 -0.0664937656339426 0.997786840528486" range="-1.2008171566206851 1.4171767213708089"/>
          <inertial pos="0.018795377469221865 0.17268074584537305 0.011507661333411608" mass="0.018" fullinertia="0.0002995123867383675 5.004520365506215e-06 0.0003017196928961263 -3.2439930325020904e-05 -2.161837615608217e-06 -1.9861677823236868e-05"/>
          <geom name="leg3_distal" type="capsule" size="0.004" fromto="0 0 0 0.03759075493844373 0.3453614916907461 0.023015322666823216"/>
          <site name="leg3_tip" pos="0.03759075493844373 0.3453614916907461 0.023015322666823216"/>
        </body>
      </body>
    </body>
    <!-- leg 4 -->
    <body name="leg4_yoke" pos="-0.098796109876011 0.046154450443692 0" quat="0.32383733118223934 0.6879139078007126 0.41125930527211685 0.5027619936055361">
      <joint name="leg4_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg4_proximal">
        <joint name="leg4_twist" type="hinge" axis="1 1.0871931338818222e-16 7.302718894064797e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.048880963534206734 5.314304793191729e-18 3.569639359613439e-16" mass="0.018" fullinertia="4.1e-07 1.433609e-05 1.433609e-05 -1.5140349429820307e-21 -1.0169832056344684e-19 -1.1056571584389194e-35"/>
        <geom name="leg4_proximal" type="capsule" size="0.005" fromto="0 0 0 0.09776192706841347 1.0628609586383458e-17 7.139278719226878e-16"/>
        <body name="leg4_distal" pos="0.09776192706841347 1.0628609586383458e-17 7.139278719226878e-16">
          <joint name="leg4_elbow" type="hinge" axis="-7.29378596912091e-15 0.06649376563394348 0.9977868405284859" range="-1.200817156620688 1.417176721370806"/>
          <inertial pos="0.018795377469221407 0.17268074584537318 -0.011507661333411683" mass="0.018" fullinertia="0.00029951238673836766 5.0045203655060134e-06 0.0003017196928961263 -3.243993032502011e-05 2.161837615608176e-06 1.986167782323699e-05"/>
          <geom name="leg4_distal" type="capsule" size="0.004" fromto="0 0 0 0.037590754938442814 0.34536149169074637 -0.023015322666823365"/>
          <site name="leg4_tip" pos="0.037590754938442814 0.34536149169074637 -0.023015322666823365"/>
        </body>
      </body>
    </body>
    <!-- leg 5 -->
    <body name="leg5_yoke" pos="-0.098796109876011 -0.046154450443692 0" quat="0.6879139078007119 0.32383733118223956 -0.5027619936055361 -0.41125930527211796">
      <joint name="leg5_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg5_proximal">
        <joint name="leg5_twist" type="hinge" axis="1 -5.755827360126979e-17 1.593076181742416e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.04888096353420665 -2.8135038729955575e-18 7.78710987469642e-17" mass="0.018" fullinertia="4.1e-07 1.433609e-05 1.433609e-05 8.015616984159072e-22 -2.2185322283801244e-20 1.2769488499433793e-36"/>
        <geom name="leg5_proximal" type="capsule" size="0.005" fromto="0 0 0 0.0977619270684133 -5.627007745991115e-18 1.557421974939284e-16"/>
        <body name="leg5_distal" pos="0.0977619270684133 -5.627007745991115e-18 1.557421974939284e-16">
          <joint name="leg5_elbow" type="hinge" axis="-1.5933777164570865e-15 -0.06649376563394004 0.9977868405284861" range="-1.2008171566206896 1.4171767213708044"/>
          <inertial pos="0.018795377469221084 0.17268074584537335 0.011507661333411261" mass="0.018" fullinertia="0.0002995123867383678 5.004520365505812e-06 0.0003017196928961264 -3.243993032501954e-05 -2.161837615608057e-06 -1.9861677823236258e-05"/>
          <geom name="leg5_distal" type="capsule" size="0.004" fromto="0 0 0 0.03759075493844217 0.3453614916907467 0.023015322666822522"/>
          <site name="leg5_tip" pos="0.03759075493844217 0.3453614916907467 0.023015322666822522"/>
        </body>
      </body>
    </body>
    <!-- leg 6 -->
    <body name="leg6_yoke" pos="0.009427128356058 -0.10863716616955 0" quat="0.2734859929285843 0.012204052008036266 -0.8013805724081017 -0.5318323523003416">
      <joint name="leg6_motor" type="hinge" axis="0 0 1" range="-1.5707963267948966 1.5707963267948966" armature="0.000506"/>
      <inertial pos="0 0 0" mass="0.004" fullinertia="2e-07 2e-07 2e-07 0 0 0"/>
      <body name="leg6_proximal">
        <joint name="leg6_twist" type="hinge" axis="1 -9.197322131147054e-18 1.8730848847211337e-15" range="-1.5707963267948966 1.5707963267948966"/>
        <inertial pos="0.048880963534206505 -4.495739677049496e-19 9.155819394652713e-17" mass="0.018" fullinertia="4.1e-07 1.433609e-05 1.433609e-05 1.280827357573457e-22 -2.6084748682266135e-20 2.399098363408153e-37"/>
        <geom name="leg6_proximal" type="capsule" size="0.005" fromto="0 0 0 0.09776192706841301 -8.991479354098993e-19 1.8311638789305425e-16"/>
        <body name="leg6_distal" pos="0.09776192706841301 -8.991479354098993e-19 1.8311638789305425e-16">
          <joint name="leg6_elbow" type="hinge" axis="-1.868327884585315e-15 0.06649376563394231 0.997786840528486" range="-1.2008171566206851 1.4171767213708089"/>
          <inertial pos="0.018795377469221854 0.17268074584537302 -0.01150766133341157" mass="0.018" fullinertia="0.0002995123867383675 5.004520365506215e-06 0.0003017196928961263 -3.243993032502089e-05 2.1618376156082094e-06 1.9861677823236807e-05"/>
          <geom name="leg6_distal" type="capsule" size="0.004" fromto="0 0 0 0.03759075493844371 0.34536149169074604 -0.02301532266682314"/>
          <site name="leg6_tip" pos="0.03759075493844371 0.34536149169074604 -0.02301532266682314"/>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <connect name="leg1_ball_joint" body1="leg1_distal" body2="platform" anchor="0.037590754938441266 0.3453614916907471 0.023015322666822952" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg2_ball_joint" body1="leg2_distal" body2="platform" anchor="0.037590754938441266 0.3453614916907471 -0.023015322666822952" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg3_ball_joint" body1="leg3_distal" body2="platform" anchor="0.03759075493844373 0.3453614916907461 0.023015322666823216" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg4_ball_joint" body1="leg4_distal" body2="platform" anchor="0.037590754938442814 0.34536149169074637 -0.023015322666823365" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg5_ball_joint" body1="leg5_distal" body2="platform" anchor="0.03759075493844217 0.3453614916907467 0.023015322666822522" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect name="leg6_ball_joint" body1="leg6_distal" body2="platform" anchor="0.03759075493844371 0.34536149169074604 -0.02301532266682314" solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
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
