<?xml version="1.0"?>
<robot name="random_hand_21">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0501461757" rpy="0 0 0"/>
      <mass value="0.32856808"/>
      <inertia ixx="0.000300162203" ixy="0" ixz="0" iyy="0.000544071037" iyz="0" izz="0.000293413182"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0501461757" rpy="0 0 0"/>
      <geometry>
        <box size="0.0990558794 0.0300666202 0.100292351"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0501461757" rpy="0 0 0"/>
      <geometry>
        <box size="0.0990558794 0.0300666202 0.100292351"/>
      </geometry>
    </collision>
  </link>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0220410306" rpy="0 0 0"/>
      <mass value="0.0211802071"/>
      <inertia ixx="4.16603142e-06" ixy="0" ixz="0" iyy="4.16603142e-06" iyz="0" izz="1.47240051e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0220410306" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0117913322" length="0.0440820612"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0220410306" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0117913322" length="0.0440820612"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0366392918 0 0.101654102" rpy="0 0.0232456653 0"/>
    <axis xyz="0.988782952 -0.144481993 -0.0378579982"/>
    <limit lower="-0.258910445" upper="1.53056485" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0109170853" rpy="0 0 0"/>
      <mass value="0.00907341774"/>
      <inertia ixx="6.33238708e-07" ixy="0" ixz="0" iyy="6.33238708e-07" iyz="0" izz="5.45547487e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0109170853" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.010965939" length="0.0218341706"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0109170853" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.010965939" length="0.0218341706"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0440820612" rpy="0 0 0"/>
    <axis xyz="0.995707229 -0.0406410093 -0.0831590191"/>
    <limit lower="-0.0753705582" upper="1.33098644" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00864742581" rpy="0 0 0"/>
      <mass value="0.006216085"/>
      <inertia ixx="3.16569297e-07" ixy="0" ixz="0" iyy="3.16569297e-07" iyz="0" izz="3.23254437e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00864742581" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0101983232" length="0.0172948516"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00864742581" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0101983232" length="0.0172948516"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0218341706" rpy="0 0 0"/>
    <axis xyz="0.999394443 0.015821007 -0.0309910137"/>
    <limit lower="-0.278953162" upper="1.31882656" effort="5" velocity="3"/>
  </joint>
  <link name="index_j4_link">
    <inertial>
      <origin xyz="0 0 0.00643719632" rpy="0 0 0"/>
      <mass value="0.00400214437"/>
      <inertia ixx="1.45282452e-07" ixy="0" ixz="0" iyy="1.45282452e-07" iyz="0" izz="1.80005676e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00643719632" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00948444062" length="0.0128743926"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00643719632" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00948444062" length="0.0128743926"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j4" type="revolute">
    <parent link="index_j3_link"/>
    <child link="index_j4_link"/>
    <origin xyz="0 0 0.0172948516" rpy="0 0 0"/>
    <axis xyz="0.995751675 0.0274229911 0.0879009713"/>
    <limit lower="-0.0275797393" upper="1.69819492" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00858292843" rpy="0 0 0"/>
      <mass value="0.00291331716"/>
      <inertia ixx="8.58457385e-08" ixy="0" ixz="0" iyy="8.58457385e-08" iyz="0" izz="8.58457385e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00858292843" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00858292843"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00858292843" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00858292843"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j4_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0214573211" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0207950527" rpy="0 0 0"/>
      <mass value="0.0154853074"/>
      <inertia ixx="2.64923222e-06" ixy="0" ixz="0" iyy="2.64923222e-06" iyz="0" izz="8.3421326e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0207950527" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103799109" length="0.0415901053"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0207950527" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103799109" length="0.0415901053"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="-0.00147058847 0 0.103564045" rpy="0 -0.000933009502 0"/>
    <axis xyz="0.999045085 0.0405840034 0.0161820014"/>
    <limit lower="-0.00960438372" upper="1.69586618" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.00745102631" rpy="0 0 0"/>
      <mass value="0.00479890111"/>
      <inertia ixx="2.00606371e-07" ixy="0" ixz="0" iyy="2.00606371e-07" iyz="0" izz="2.23596476e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00745102631" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00965331716" length="0.0149020526"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00745102631" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00965331716" length="0.0149020526"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0415901053" rpy="0 0 0"/>
    <axis xyz="0.992083983 0.103773998 0.0707129988"/>
    <limit lower="-0.34366145" upper="1.20831377" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00965331716" rpy="0 0 0"/>
      <mass value="0.00414487101"/>
      <inertia ixx="1.54498462e-07" ixy="0" ixz="0" iyy="1.54498462e-07" iyz="0" izz="1.54498462e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00965331716" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00965331716"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00965331716" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00965331716"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0245553698" rpy="0 0 0"/>
  </joint>
  <link name="ring_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00234673087"/>
      <inertia ixx="5.98656827e-08" ixy="0" ixz="0" iyy="5.98656827e-08" iyz="0" izz="5.98656827e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00798596368"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00798596368"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j0" type="revolute">
    <parent link="palm"/>
    <child link="ring_j0_link"/>
    <origin xyz="-0.0366392918 0 0.110536897" rpy="0 -0.0232456653 0"/>
    <axis xyz="0.000982000227 0.998735231 -0.0502690116"/>
    <limit lower="-0.464945823" upper="0.464945823" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0222576784" rpy="0 0 0"/>
      <mass value="0.00629076367"/>
      <inertia ixx="5.27404105e-07" ixy="0" ixz="0" iyy="5.27404105e-07" iyz="0" izz="2.00598664e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0222576784" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00798596368" length="0.0285434294"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0222576784" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00798596368" length="0.0285434294"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_j0_link"/>
    <child link="ring_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.999723434 -0.0210950092 0.0103950045"/>
    <limit lower="-0.260444909" upper="1.73194422" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.0121993059" rpy="0 0 0"/>
      <mass value="0.0046508061"/>
      <inertia ixx="2.94849809e-07" ixy="0" ixz="0" iyy="2.94849809e-07" iyz="0" izz="1.2826814e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0121993059" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00742694622" length="0.0243986118"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0121993059" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00742694622" length="0.0243986118"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.036529393" rpy="0 0 0"/>
    <axis xyz="0.99629022 -0.0806190178 0.0301060066"/>
    <limit lower="-0.344713858" upper="1.29463652" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00742694622" rpy="0 0 0"/>
      <mass value="0.0018876094"/>
      <inertia ixx="4.16478591e-08" ixy="0" ixz="0" iyy="4.16478591e-08" iyz="0" izz="4.16478591e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00742694622" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00742694622"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00742694622" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00742694622"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j2_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.031825558" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0242898371" rpy="0 0 0"/>
      <mass value="0.0195929593"/>
      <inertia ixx="4.42492384e-06" ixy="0" ixz="0" iyy="4.42492384e-06" iyz="0" izz="1.14333349e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0242898371" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0108031757" length="0.0485796742"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0242898371" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0108031757" length="0.0485796742"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0456604706 -0.0294042524 0.0373193647" rpy="0 0.884165849 0"/>
    <axis xyz="0.753683249 -0.656121217 -0.0382950127"/>
    <limit lower="-0.0980565913" upper="1.20723891" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0155329455" rpy="0 0 0"/>
      <mass value="0.0113077569"/>
      <inertia ixx="1.20717668e-06" ixy="0" ixz="0" iyy="1.20717668e-06" iyz="0" izz="5.95520288e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0155329455" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.010263017" length="0.031065891"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0155329455" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.010263017" length="0.031065891"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0485796742" rpy="0 0 0"/>
    <axis xyz="0.912106249 -0.406892111 -0.0500100136"/>
    <limit lower="-0.310445213" upper="1.72340216" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.00773377803" rpy="0 0 0"/>
      <mass value="0.00508114466"/>
      <inertia ixx="2.22056589e-07" ixy="0" ixz="0" iyy="2.22056589e-07" iyz="0" izz="2.41506524e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00773377803" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00974986611" length="0.0154675561"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00773377803" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00974986611" length="0.0154675561"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.031065891" rpy="0 0 0"/>
    <axis xyz="0.849670979 -0.527304987 0.00294599993"/>
    <limit lower="-0.109431022" upper="1.44387515" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j4_link">
    <inertial>
      <origin xyz="0 0 0.00651425027" rpy="0 0 0"/>
      <mass value="0.00386261575"/>
      <inertia ixx="1.37482235e-07" ixy="0" ixz="0" iyy="1.37482235e-07" iyz="0" izz="1.65689896e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00651425027" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0092623728" length="0.0130285005"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00651425027" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0092623728" length="0.0130285005"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j4" type="revolute">
    <parent link="thumb_j3_link"/>
    <child link="thumb_j4_link"/>
    <origin xyz="0 0 0.0154675561" rpy="0 0 0"/>
    <axis xyz="0.590376012 -0.806936017 -0.0176190004"/>
    <limit lower="-0.144351802" upper="1.24071984" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00868566702" rpy="0 0 0"/>
      <mass value="0.00301919263"/>
      <inertia ixx="9.1108137e-08" ixy="0" ixz="0" iyy="9.1108137e-08" iyz="0" izz="9.1108137e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00868566702" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00868566702"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00868566702" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00868566702"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j4_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0217141676" rpy="0 0 0"/>
  </joint>
</robot>
