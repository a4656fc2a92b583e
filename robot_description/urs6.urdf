<?xml version="1.0"?>
<!-- Generated from urs6.yaml by urs6_pin.urdf; do not edit: run `urs6 urdf` -->
<robot name="urs6">
  <link name="base"/>
  <joint name="platform_free" type="floating">
    <parent link="base"/>
    <child link="platform"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.050000000000000003"/>
      <inertia ixx="1.146936e-05" ixy="0" ixz="0" iyy="1.146936e-05" iyz="0" izz="2.2938719999999999e-05"/>
    </inertial>
  </link>
  <!-- leg 1 -->
  <joint name="leg1_motor" type="revolute">
    <parent link="base"/>
    <child link="leg1_yoke"/>
    <origin xyz="0.089368981519952997 -0.062482715725858 0" rpy="1.2507638115146733 -0.43935046097649516 0.69705002829421026"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg1_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg1_twist" type="revolute">
    <parent link="leg1_yoke"/>
    <child link="leg1_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -3.3804332602776526e-17 -3.5173014065768256e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg1_proximal">
    <inertial>
      <origin xyz="0.048880963534206776 -1.6523883492545166e-18 -1.7192908179369601e-16" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="4.7076217821620016e-22" ixz="4.898225594511547e-20" iyy="1.4336090000000001e-05" iyz="-1.6558124716030111e-36" izz="1.4336090000000001e-05"/>
    </inertial>
  </link>
  <joint name="leg1_elbow" type="revolute">
    <parent link="leg1_proximal"/>
    <child link="leg1_distal"/>
    <origin xyz="0.097761927068413551 -3.3047766985090332e-18 -3.4385816358739202e-16" rpy="0 0 0"/>
    <axis xyz="3.5072692802851894e-15 -0.066493765633941729 0.99778684052848599"/>
    <limit lower="-1.2008171566206924" upper="1.4171767213708015" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg1_distal">
    <inertial>
      <origin xyz="0.018795377469220633 0.17268074584537355 0.011507661333411476" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00029951238673836799" ixy="-3.2439930325018742e-05" ixz="-2.1618376156080413e-06" iyy="5.0045203655057441e-06" iyz="-1.9861677823236611e-05" izz="0.00030171969289612637"/>
    </inertial>
  </link>
  <joint name="leg1_tip_fixed" type="fixed">
    <parent link="leg1_distal"/>
    <child link="leg1_tip"/>
    <origin xyz="0.037590754938441266 0.34536149169074709 0.023015322666822952" rpy="0 0 0"/>
  </joint>
  <link name="leg1_tip"/>
  <joint name="leg1_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg1_ball"/>
    <origin xyz="0.018292498029692999 -0.0087813449173129998 0" rpy="0 0 0"/>
  </joint>
  <link name="leg1_ball"/>
  <!-- leg 2 -->
  <joint name="leg2_motor" type="revolute">
    <parent link="base"/>
    <child link="leg2_yoke"/>
    <origin xyz="0.089368981519952997 0.062482715725858 0" rpy="1.89082884207512 -0.43935046097649488 -0.69705002829421048"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg2_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg2_twist" type="revolute">
    <parent link="leg2_yoke"/>
    <child link="leg2_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -3.3804332602776526e-17 3.5173014065768256e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg2_proximal">
    <inertial>
      <origin xyz="0.048880963534206776 -1.6523883492545166e-18 1.7192908179369601e-16" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="4.7076217821620016e-22" ixz="-4.898225594511547e-20" iyy="1.4336090000000001e-05" iyz="1.6558124716030111e-36" izz="1.4336090000000001e-05"/>
    </inertial>
  </link>
  <joint name="leg2_elbow" type="revolute">
    <parent link="leg2_proximal"/>
    <child link="leg2_distal"/>
    <origin xyz="0.097761927068413551 -3.3047766985090332e-18 3.4385816358739202e-16" rpy="0 0 0"/>
    <axis xyz="-3.5072692802851894e-15 0.066493765633941729 0.99778684052848599"/>
    <limit lower="-1.2008171566206924" upper="1.4171767213708015" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg2_distal">
    <inertial>
      <origin xyz="0.018795377469220633 0.17268074584537355 -0.011507661333411476" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00029951238673836799" ixy="-3.2439930325018742e-05" ixz="2.1618376156080413e-06" iyy="5.0045203655057441e-06" iyz="1.9861677823236611e-05" izz="0.00030171969289612637"/>
    </inertial>
  </link>
  <joint name="leg2_tip_fixed" type="fixed">
    <parent link="leg2_distal"/>
    <child link="leg2_tip"/>
    <origin xyz="0.037590754938441266 0.34536149169074709 -0.023015322666822952" rpy="0 0 0"/>
  </joint>
  <link name="leg2_tip"/>
  <joint name="leg2_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg2_ball"/>
    <origin xyz="0.018292498029692999 0.0087813449173129998 0" rpy="0 0 0"/>
  </joint>
  <link name="leg2_ball"/>
  <!-- leg 3 -->
  <joint name="leg3_motor" type="revolute">
    <parent link="base"/>
    <child link="leg3_yoke"/>
    <origin xyz="0.0094271283560580007 0.10863716616955001 0" rpy="1.2507638115146729 -0.43935046097649755 2.7914451306874066"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg3_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg3_twist" type="revolute">
    <parent link="leg3_yoke"/>
    <child link="leg3_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -9.1973221311470528e-18 -2.7365492750280681e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg3_proximal">
    <inertial>
      <origin xyz="0.048880963534206512 -4.4957396770494963e-19 -1.3376516532220625e-16" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="1.2808273575734567e-22" ixz="3.8109431493475632e-20" iyy="1.4336090000000001e-05" iyz="-3.505047176803759e-37" izz="1.4336090000000001e-05"/>
    </inertial>
  </link>
  <joint name="leg3_elbow" type="revolute">
    <parent link="leg3_proximal"/>
    <child link="leg3_distal"/>
    <origin xyz="0.097761927068413024 -8.9914793540989925e-19 -2.6753033064441251e-16" rpy="0 0 0"/>
    <axis xyz="2.7298812904985264e-15 -0.066493765633942603 0.99778684052848599"/>
    <limit lower="-1.2008171566206851" upper="1.4171767213708089" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg3_distal">
    <inertial>
      <origin xyz="0.018795377469221865 0.17268074584537305 0.011507661333411608" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.0002995123867383675" ixy="-3.2439930325020904e-05" ixz="-2.1618376156082171e-06" iyy="5.004520365506215e-06" iyz="-1.9861677823236868e-05" izz="0.00030171969289612631"/>
    </inertial>
  </link>
  <joint name="leg3_tip_fixed" type="fixed">
    <parent link="leg3_distal"/>
    <child link="leg3_tip"/>
    <origin xyz="0.03759075493844373 0.34536149169074609 0.023015322666823216" rpy="0 0 0"/>
  </joint>
  <link name="leg3_tip"/>
  <joint name="leg3_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg3_ball"/>
    <origin xyz="-0.001541381237061 0.020232440451047998 0" rpy="0 0 0"/>
  </joint>
  <link name="leg3_ball"/>
  <!-- leg 4 -->
  <joint name="leg4_motor" type="revolute">
    <parent link="base"/>
    <child link="leg4_yoke"/>
    <origin xyz="-0.098796109876011007 0.046154450443691999 0" rpy="1.8908288420751203 -0.43935046097649677 1.3973450740989837"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg4_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg4_twist" type="revolute">
    <parent link="leg4_yoke"/>
    <child link="leg4_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 1.0871931338818222e-16 7.3027188940647974e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg4_proximal">
    <inertial>
      <origin xyz="0.048880963534206734 5.3143047931917291e-18 3.5696393596134388e-16" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="-1.5140349429820307e-21" ixz="-1.0169832056344684e-19" iyy="1.4336090000000001e-05" iyz="-1.1056571584389194e-35" izz="1.4336090000000001e-05"/>
    </inertial>
  </link>
  <joint name="leg4_elbow" type="revolute">
    <parent link="leg4_proximal"/>
    <child link="leg4_distal"/>
    <origin xyz="0.097761927068413468 1.0628609586383458e-17 7.1392787192268776e-16" rpy="0 0 0"/>
    <axis xyz="-7.2937859691209104e-15 0.066493765633943477 0.99778684052848587"/>
    <limit lower="-1.200817156620688" upper="1.417176721370806" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg4_distal">
    <inertial>
      <origin xyz="0.018795377469221407 0.17268074584537318 -0.011507661333411683" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00029951238673836766" ixy="-3.2439930325020111e-05" ixz="2.161837615608176e-06" iyy="5.0045203655060134e-06" iyz="1.986167782323699e-05" izz="0.00030171969289612631"/>
    </inertial>
  </link>
  <joint name="leg4_tip_fixed" type="fixed">
    <parent link="leg4_distal"/>
    <child link="leg4_tip"/>
    <origin xyz="0.037590754938442814 0.34536149169074637 -0.023015322666823365" rpy="0 0 0"/>
  </joint>
  <link name="leg4_tip"/>
  <joint name="leg4_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg4_ball"/>
    <origin xyz="-0.016751116792633001 0.011451095533735 0" rpy="0 0 0"/>
  </joint>
  <link name="leg4_ball"/>
  <!-- leg 5 -->
  <joint name="leg5_motor" type="revolute">
    <parent link="base"/>
    <child link="leg5_yoke"/>
    <origin xyz="-0.098796109876011007 -0.046154450443691999 0" rpy="1.2507638115146733 -0.43935046097649444 -1.3973450740989855"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg5_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg5_twist" type="revolute">
    <parent link="leg5_yoke"/>
    <child link="leg5_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -5.7558273601269787e-17 1.593076181742416e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg5_proximal">
    <inertial>
      <origin xyz="0.048880963534206651 -2.8135038729955575e-18 7.78710987469642e-17" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="8.015616984159072e-22" ixz="-2.2185322283801244e-20" iyy="1.4336090000000001e-05" iyz="1.2769488499433793e-36" izz="1.4336090000000001e-05"/>
    </inertial>
  </link>
  <joint name="leg5_elbow" type="revolute">
    <parent link="leg5_proximal"/>
    <child link="leg5_distal"/>
    <origin xyz="0.097761927068413301 -5.6270077459911151e-18 1.557421974939284e-16" rpy="0 0 0"/>
    <axis xyz="-1.5933777164570865e-15 -0.066493765633940036 0.9977868405284861"/>
    <limit lower="-1.2008171566206896" upper="1.4171767213708044" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg5_distal">
    <inertial>
      <origin xyz="0.018795377469221084 0.17268074584537335 0.011507661333411261" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.00029951238673836783" ixy="-3.2439930325019542e-05" ixz="-2.161837615608057e-06" iyy="5.0045203655058118e-06" iyz="-1.9861677823236258e-05" izz="0.00030171969289612642"/>
    </inertial>
  </link>
  <joint name="leg5_tip_fixed" type="fixed">
    <parent link="leg5_distal"/>
    <child link="leg5_tip"/>
    <origin xyz="0.037590754938442168 0.3453614916907467 0.023015322666822522" rpy="0 0 0"/>
  </joint>
  <link name="leg5_tip"/>
  <joint name="leg5_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg5_ball"/>
    <origin xyz="-0.016751116792633001 -0.011451095533735 0" rpy="0 0 0"/>
  </joint>
  <link name="leg5_ball"/>
  <!-- leg 6 -->
  <joint name="leg6_motor" type="revolute">
    <parent link="base"/>
    <child link="leg6_yoke"/>
    <origin xyz="0.0094271283560580007 -0.10863716616955001 0" rpy="1.8908288420751203 -0.4393504609764971 -2.7914451306874075"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="2.5" velocity="20.0"/>
  </joint>
  <link name="leg6_yoke">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0040000000000000001"/>
      <inertia ixx="1.9999999999999999e-07" ixy="0" ixz="0" iyy="1.9999999999999999e-07" iyz="0" izz="1.9999999999999999e-07"/>
    </inertial>
  </link>
  <joint name="leg6_twist" type="revolute">
    <parent link="leg6_yoke"/>
    <child link="leg6_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 -9.1973221311470543e-18 1.8730848847211337e-15"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg6_proximal">
    <inertial>
      <origin xyz="0.048880963534206505 -4.4957396770494963e-19 9.1558193946527125e-17" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="4.0999999999999999e-07" ixy="1.2808273575734569e-22" ixz="-2.6084748682266135e-20" iyy="1.4336090000000001e-05" iyz="2.3990983634081529e-37" izz="1.4336090000000001e-05"/>
    </inertial>
  </link>
  <joint name="leg6_elbow" type="revolute">
    <parent link="leg6_proximal"/>
    <child link="leg6_distal"/>
    <origin xyz="0.09776192706841301 -8.9914793540989925e-19 1.8311638789305425e-16" rpy="0 0 0"/>
    <axis xyz="-1.8683278845853149e-15 0.066493765633942312 0.99778684052848599"/>
    <limit lower="-1.2008171566206851" upper="1.4171767213708089" effort="0" velocity="20.0"/>
  </joint>
  <link name="leg6_distal">
    <inertial>
      <origin xyz="0.018795377469221854 0.17268074584537302 -0.01150766133341157" rpy="0 0 0"/>
      <mass value="0.017999999999999999"/>
      <inertia ixx="0.0002995123867383675" ixy="-3.243993032502089e-05" ixz="2.1618376156082094e-06" iyy="5.004520365506215e-06" iyz="1.9861677823236807e-05" izz="0.00030171969289612631"/>
    </inertial>
  </link>
  <joint name="leg6_tip_fixed" type="fixed">
    <parent link="leg6_distal"/>
    <child link="leg6_tip"/>
    <origin xyz="0.037590754938443709 0.34536149169074604 -0.02301532266682314" rpy="0 0 0"/>
  </joint>
  <link name="leg6_tip"/>
  <joint name="leg6_ball_fixed" type="fixed">
    <parent link="platform"/>
    <child link="leg6_ball"/>
    <origin xyz="-0.001541381237061 -0.020232440451047998 0" rpy="0 0 0"/>
  </joint>
  <link name="leg6_ball"/>
</robot>
