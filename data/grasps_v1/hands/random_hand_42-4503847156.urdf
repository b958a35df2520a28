<?xml version="1.0"?>
<robot name="random_hand_42">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.01706825" rpy="0 0 0"/>
      <mass value="0.118851191"/>
      <inertia ixx="4.14768795e-05" ixy="0" ixz="0" iyy="4.14768795e-05" iyz="0" izz="5.98708644e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01706825" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0317410284" length="0.0341365"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.01706825" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0317410284" length="0.0341365"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.045971961" rpy="0 0 0"/>
      <mass value="0.325379132"/>
      <inertia ixx="0.000258030932" ixy="0" ixz="0" iyy="0.000493354509" iyz="0" izz="0.000292943338"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.045971961" rpy="0 0 0"/>
      <geometry>
        <box size="0.0986978024 0.0325961646 0.091943922"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.045971961" rpy="0 0 0"/>
      <geometry>
        <box size="0.0986978024 0.0325961646 0.091943922"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0440435699" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.231086773" upper="0.350104818" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0.0077904387" rpy="0 0 0"/>
      <mass value="0.00400217335"/>
      <inertia ixx="1.58845216e-07" ixy="0" ixz="0" iyy="1.58845216e-07" iyz="0" izz="1.55760003e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0077904387" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152811363 0.0152811363 0.0155808774"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0077904387" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152811363 0.0152811363 0.0155808774"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0381016221 0 0.0952544467" rpy="0 0.0952864743 0"/>
    <axis xyz="-0.0123160055 0.998450448 0.0542680244"/>
    <limit lower="-0.45266576" upper="0.45266576" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0226555487" rpy="0 0 0"/>
      <mass value="0.0116388097"/>
      <inertia ixx="2.21778359e-06" ixy="0" ixz="0" iyy="2.21778359e-06" iyz="0" izz="4.5296914e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0226555487" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152811363 0.0152811363 0.0453110974"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0226555487" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152811363 0.0152811363 0.0453110974"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0155808774" rpy="0 0 0"/>
    <axis xyz="0.994626569 0.0585949746 -0.0853499631"/>
    <limit lower="-0.110932866" upper="1.72133351" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0178113185" rpy="0 0 0"/>
      <mass value="0.00791399821"/>
      <inertia ixx="9.7008324e-07" ixy="0" ixz="0" iyy="9.7008324e-07" iyz="0" izz="2.6639244e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0178113185" rpy="0 0 0"/>
      <geometry>
        <box size="0.0142114568 0.0142114568 0.035622637"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0178113185" rpy="0 0 0"/>
      <geometry>
        <box size="0.0142114568 0.0142114568 0.035622637"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0453110974" rpy="0 0 0"/>
    <axis xyz="0.999958296 -0.00772900229 0.00486500144"/>
    <limit lower="-0.283685024" upper="1.29094505" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00721774141" rpy="0 0 0"/>
      <mass value="0.00277374859"/>
      <inertia ixx="8.85434009e-08" ixy="0" ixz="0" iyy="8.85434009e-08" iyz="0" izz="8.07530507e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00721774141" rpy="0 0 0"/>
      <geometry>
        <box size="0.0132166548 0.0132166548 0.0144354828"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00721774141" rpy="0 0 0"/>
      <geometry>
        <box size="0.0132166548 0.0132166548 0.0144354828"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.035622637" rpy="0 0 0"/>
    <axis xyz="0.999822265 0.0116790031 0.0148000039"/>
    <limit lower="-0.0585626314" upper="1.69018557" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.0066083274" rpy="0 0 0"/>
      <mass value="0.00132970698"/>
      <inertia ixx="2.32273168e-08" ixy="0" ixz="0" iyy="2.32273168e-08" iyz="0" izz="2.32273168e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0066083274" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0066083274"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0066083274" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0066083274"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j3_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0210438102" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0.00469876242" rpy="0 0 0"/>
      <mass value="0.00353940945"/>
      <inertia ixx="1.27037158e-07" ixy="0" ixz="0" iyy="1.27037158e-07" iyz="0" izz="2.01978059e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00469876242" rpy="0 0 0"/>
      <geometry>
        <box size="0.0185038594 0.0185038594 0.00939752484"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00469876242" rpy="0 0 0"/>
      <geometry>
        <box size="0.0185038594 0.0185038594 0.00939752484"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="-0.000156829655 0 0.0930972344" rpy="0 -0.000392207577 0"/>
    <axis xyz="0.0407890099 0.999158243 -0.00436600106"/>
    <limit lower="-0.472998202" upper="0.472998202" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0310790727" rpy="0 0 0"/>
      <mass value="0.0234107524"/>
      <inertia ixx="8.20552308e-06" ixy="0" ixz="0" iyy="8.20552308e-06" iyz="0" izz="1.33594556e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0310790727" rpy="0 0 0"/>
      <geometry>
        <box size="0.0185038594 0.0185038594 0.0621581455"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0310790727" rpy="0 0 0"/>
      <geometry>
        <box size="0.0185038594 0.0185038594 0.0621581455"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0.00939752484" rpy="0 0 0"/>
    <axis xyz="0.994167109 -0.0868500095 0.063944007"/>
    <limit lower="-0.309914474" upper="1.66788207" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0203192037" rpy="0 0 0"/>
      <mass value="0.0132379245"/>
      <inertia ixx="2.14853247e-06" ixy="0" ixz="0" iyy="2.14853247e-06" iyz="0" izz="6.53369995e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0203192037" rpy="0 0 0"/>
      <geometry>
        <box size="0.0172085892 0.0172085892 0.0406384074"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0203192037" rpy="0 0 0"/>
      <geometry>
        <box size="0.0172085892 0.0172085892 0.0406384074"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0621581455" rpy="0 0 0"/>
    <axis xyz="0.999183422 0.00788600333 -0.0396270167"/>
    <limit lower="-0.15624721" upper="1.59144501" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.0090443998" rpy="0 0 0"/>
      <mass value="0.00509634553"/>
      <inertia ixx="2.47738581e-07" ixy="0" ixz="0" iyy="2.47738581e-07" iyz="0" izz="2.17552485e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0090443998" rpy="0 0 0"/>
      <geometry>
        <box size="0.016003988 0.016003988 0.0180887996"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0090443998" rpy="0 0 0"/>
      <geometry>
        <box size="0.016003988 0.016003988 0.0180887996"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0406384074" rpy="0 0 0"/>
    <axis xyz="0.996336441 -0.0682770302 0.0514970228"/>
    <limit lower="-0.207014975" upper="1.79738215" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00800199399" rpy="0 0 0"/>
      <mass value="0.00236089111"/>
      <inertia ixx="6.04689447e-08" ixy="0" ixz="0" iyy="6.04689447e-08" iyz="0" izz="6.04689447e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00800199399" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00800199399"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00800199399" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00800199399"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j3_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0260907936" rpy="0 0 0"/>
  </joint>
  <link name="ring_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00319814679"/>
      <inertia ixx="1.00285109e-07" ixy="0" ixz="0" iyy="1.00285109e-07" iyz="0" izz="1.00285109e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00885399012"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00885399012"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j0" type="revolute">
    <parent link="palm"/>
    <child link="ring_j0_link"/>
    <origin xyz="-0.0381016221 0 0.103445578" rpy="0 -0.0952864743 0"/>
    <axis xyz="-0.0392479862 0.997782648 0.053752981"/>
    <limit lower="-0.422812861" upper="0.422812861" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0247304996" rpy="0 0 0"/>
      <mass value="0.0109525631"/>
      <inertia ixx="1.20644927e-06" ixy="0" ixz="0" iyy="1.20644927e-06" iyz="0" izz="5.72403884e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0247304996" rpy="0 0 0"/>
      <geometry>
        <box size="0.0177079802 0.0177079802 0.0317530189"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0247304996" rpy="0 0 0"/>
      <geometry>
        <box size="0.0177079802 0.0177079802 0.0317530189"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_j0_link"/>
    <child link="ring_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.999934599 -0.0108949956 0.00347799861"/>
    <limit lower="-0.293554877" upper="1.55073134" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.0150726597" rpy="0 0 0"/>
      <mass value="0.00899324716"/>
      <inertia ixx="8.84297893e-07" ixy="0" ixz="0" iyy="8.84297893e-07" iyz="0" izz="4.06508128e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0150726597" rpy="0 0 0"/>
      <geometry>
        <box size="0.0164684216 0.0164684216 0.0301453194"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0150726597" rpy="0 0 0"/>
      <geometry>
        <box size="0.0164684216 0.0164684216 0.0301453194"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0406070091" rpy="0 0 0"/>
    <axis xyz="0.999363043 0.0296320013 -0.0198860009"/>
    <limit lower="-0.244470769" upper="1.64119782" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j3_link">
    <inertial>
      <origin xyz="0 0 0.00848449767" rpy="0 0 0"/>
      <mass value="0.00437843258"/>
      <inertia ixx="1.90649867e-07" ixy="0" ixz="0" iyy="1.90649867e-07" iyz="0" izz="1.71173791e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00848449767" rpy="0 0 0"/>
      <geometry>
        <box size="0.0153156321 0.0153156321 0.0169689953"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00848449767" rpy="0 0 0"/>
      <geometry>
        <box size="0.0153156321 0.0153156321 0.0169689953"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_j2_link"/>
    <child link="ring_j3_link"/>
    <origin xyz="0 0 0.0301453194" rpy="0 0 0"/>
    <axis xyz="0.990414663 0.0931889683 -0.101953965"/>
    <limit lower="-0.0319967583" upper="1.68979499" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00765781606" rpy="0 0 0"/>
      <mass value="0.00206916958"/>
      <inertia ixx="4.85362185e-08" ixy="0" ixz="0" iyy="4.85362185e-08" iyz="0" izz="4.85362185e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00765781606" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00765781606"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00765781606" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00765781606"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j3_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0246268114" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00343056944"/>
      <inertia ixx="1.12723938e-07" ixy="0" ixz="0" iyy="1.12723938e-07" iyz="0" izz="1.12723938e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00906347985"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00906347985"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0377187847 -0.0288084394 0.0348672083" rpy="0 0.769616901 0"/>
    <axis xyz="-0.035981001 -0.0145170004 -0.999247029"/>
    <limit lower="-0.553015029" upper="0.553015029" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0320878106" rpy="0 0 0"/>
      <mass value="0.0166440739"/>
      <inertia ixx="3.39686949e-06" ixy="0" ixz="0" iyy="3.39686949e-06" iyz="0" izz="9.11503463e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0320878106" rpy="0 0 0"/>
      <geometry>
        <box size="0.0181269597 0.0181269597 0.0460486616"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0320878106" rpy="0 0 0"/>
      <geometry>
        <box size="0.0181269597 0.0181269597 0.0460486616"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.369393174 -0.929121437 -0.0167940079"/>
    <limit lower="-0.122553689" upper="1.25911102" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0140240023" rpy="0 0 0"/>
      <mass value="0.00914938292"/>
      <inertia ixx="8.2591482e-07" ixy="0" ixz="0" iyy="8.2591482e-07" iyz="0" izz="4.52207439e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0140240023" rpy="0 0 0"/>
      <geometry>
        <box size="0.0172206117 0.0172206117 0.0280480046"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0140240023" rpy="0 0 0"/>
      <geometry>
        <box size="0.0172206117 0.0172206117 0.0280480046"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0551121414" rpy="0 0 0"/>
    <axis xyz="0.816645331 -0.574166233 -0.0585110237"/>
    <limit lower="-0.313808961" upper="1.6113512" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.0126132178" rpy="0 0 0"/>
      <mass value="0.00742664961"/>
      <inertia ixx="5.59479807e-07" ixy="0" ixz="0" iyy="5.59479807e-07" iyz="0" izz="3.31273002e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0126132178" rpy="0 0 0"/>
      <geometry>
        <box size="0.0163595811 0.0163595811 0.0252264356"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0126132178" rpy="0 0 0"/>
      <geometry>
        <box size="0.0163595811 0.0163595811 0.0252264356"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0280480046" rpy="0 0 0"/>
    <axis xyz="0.968539884 -0.24874597 -0.0074789991"/>
    <limit lower="-0.342018645" upper="1.87099145" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00817979056" rpy="0 0 0"/>
      <mass value="0.00252178378"/>
      <inertia ixx="6.74919856e-08" ixy="0" ixz="0" iyy="6.74919856e-08" iyz="0" izz="6.74919856e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00817979056" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00817979056"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00817979056" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00817979056"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0334062261" rpy="0 0 0"/>
  </joint>
</robot>
