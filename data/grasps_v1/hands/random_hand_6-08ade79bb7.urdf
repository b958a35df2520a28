<?xml version="1.0"?>
<robot name="random_hand_6">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0435817717" rpy="0 0 0"/>
      <mass value="0.202270391"/>
      <inertia ixx="0.000137994209" ixy="0" ixz="0" iyy="0.00025537516" iyz="0" izz="0.00013724505"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0435817717" rpy="0 0 0"/>
      <geometry>
        <box size="0.0869082176 0.0242741431 0.0871635435"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0435817717" rpy="0 0 0"/>
      <geometry>
        <box size="0.0869082176 0.0242741431 0.0871635435"/>
      </geometry>
    </collision>
  </link>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0184379325" rpy="0 0 0"/>
      <mass value="0.0137081213"/>
      <inertia ixx="1.92203957e-06" ixy="0" ixz="0" iyy="1.92203957e-06" iyz="0" izz="7.37294692e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0184379325" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103716197" length="0.0368758651"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0184379325" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103716197" length="0.0368758651"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0871991267" rpy="0 0 0"/>
    <axis xyz="0.990823865 0.0552949925 0.123330983"/>
    <limit lower="-0.277396257" upper="1.79490594" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0111046678" rpy="0 0 0"/>
      <mass value="0.00714064078"/>
      <inertia ixx="4.59600054e-07" ixy="0" ixz="0" iyy="4.59600054e-07" iyz="0" izz="3.3217447e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0111046678" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00964560628" length="0.0222093356"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0111046678" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00964560628" length="0.0222093356"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0368758651" rpy="0 0 0"/>
    <axis xyz="0.99557591 0.0939439916 0.00176999984"/>
    <limit lower="-0.175956231" upper="1.7316266" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00999551734" rpy="0 0 0"/>
      <mass value="0.00555907827"/>
      <inertia ixx="2.96968945e-07" ixy="0" ixz="0" iyy="2.96968945e-07" iyz="0" izz="2.23664857e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00999551734" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00897041384" length="0.0199910347"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00999551734" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00897041384" length="0.0199910347"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0222093356" rpy="0 0 0"/>
    <axis xyz="0.994162705 -0.0792469765 0.0732149783"/>
    <limit lower="-0.196119785" upper="1.61079463" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00897041384" rpy="0 0 0"/>
      <mass value="0.00332597309"/>
      <inertia ixx="1.07054193e-07" ixy="0" ixz="0" iyy="1.07054193e-07" iyz="0" izz="1.07054193e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00897041384" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00897041384"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00897041384" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00897041384"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j3_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0289614485" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0202903641" rpy="0 0 0"/>
      <mass value="0.0120681269"/>
      <inertia ixx="1.91577624e-06" ixy="0" ixz="0" iyy="1.91577624e-06" iyz="0" izz="5.19262963e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0202903641" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00927659801" length="0.0405807282"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0202903641" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00927659801" length="0.0405807282"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0384374588 -0.0251310808 0.0273287279" rpy="0 0.823548268 0"/>
    <axis xyz="0.231852977 -0.970729903 -0.0626709937"/>
    <limit lower="-0.329084956" upper="1.36716392" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0184533873" rpy="0 0 0"/>
      <mass value="0.00990543004"/>
      <inertia ixx="1.31668313e-06" ixy="0" ixz="0" iyy="1.31668313e-06" iyz="0" izz="3.84652026e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0184533873" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00881276811" length="0.0369067745"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0184533873" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00881276811" length="0.0369067745"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0405807282" rpy="0 0 0"/>
    <axis xyz="0.39606898 -0.917861955 0.0256669987"/>
    <limit lower="-0.00923127092" upper="1.30546489" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.011169971" rpy="0 0 0"/>
      <mass value="0.00541123627"/>
      <inertia ixx="3.19872011e-07" ixy="0" ixz="0" iyy="3.19872011e-07" iyz="0" izz="1.8964369e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.011169971" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0083721297" length="0.0223399421"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.011169971" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0083721297" length="0.0223399421"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0369067745" rpy="0 0 0"/>
    <axis xyz="0.921937072 -0.38722403 0.00946500074"/>
    <limit lower="-0.203580009" upper="1.57991375" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j4_link">
    <inertial>
      <origin xyz="0 0 0.00555557023" rpy="0 0 0"/>
      <mass value="0.00242895966"/>
      <inertia ixx="6.34025343e-08" ixy="0" ixz="0" iyy="6.34025343e-08" iyz="0" izz="7.68262107e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00555557023" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00795352322" length="0.0111111405"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00555557023" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00795352322" length="0.0111111405"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j4" type="revolute">
    <parent link="thumb_j3_link"/>
    <child link="thumb_j4_link"/>
    <origin xyz="0 0 0.0223399421" rpy="0 0 0"/>
    <axis xyz="0.260450987 -0.965450954 -0.0083509996"/>
    <limit lower="-0.192619312" upper="1.89127687" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00740742697" rpy="0 0 0"/>
      <mass value="0.00187276563"/>
      <inertia ixx="4.11034409e-08" ixy="0" ixz="0" iyy="4.11034409e-08" iyz="0" izz="4.11034409e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00740742697" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00740742697"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00740742697" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00740742697"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j4_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0185185674" rpy="0 0 0"/>
  </joint>
</robot>
