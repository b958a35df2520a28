<?xml version="1.0"?>
<robot name="random_hand_31">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0366919566" rpy="0 0 0"/>
      <mass value="0.249875316"/>
      <inertia ixx="0.000130178829" ixy="0" ixz="0" iyy="0.000342402643" iyz="0" izz="0.000248310101"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0366919566" rpy="0 0 0"/>
      <geometry>
        <box size="0.105158591 0.0294364238 0.0733839131"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0366919566" rpy="0 0 0"/>
      <geometry>
        <box size="0.105158591 0.0294364238 0.0733839131"/>
      </geometry>
    </collision>
  </link>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0230932625" rpy="0 0 0"/>
      <mass value="0.0225769942"/>
      <inertia ixx="4.81181651e-06" ixy="0" ixz="0" iyy="4.81181651e-06" iyz="0" izz="1.59677748e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0230932625" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0118933483" length="0.046186525"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0230932625" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0118933483" length="0.046186525"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0386569261 0 0.0745233415" rpy="0 0.0231629001 0"/>
    <axis xyz="0.992919363 0.10971604 -0.0455360167"/>
    <limit lower="-0.168839322" upper="1.64478467" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.00725075324" rpy="0 0 0"/>
      <mass value="0.00613097931"/>
      <inertia ixx="2.9496065e-07" ixy="0" ixz="0" iyy="2.9496065e-07" iyz="0" izz="3.75036923e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00725075324" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0110608139" length="0.0145015065"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00725075324" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0110608139" length="0.0145015065"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.046186525" rpy="0 0 0"/>
    <axis xyz="0.999728386 0.0228540088 -0.00456600176"/>
    <limit lower="-0.300341471" upper="1.68497934" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00966767099" rpy="0 0 0"/>
      <mass value="0.00416338795"/>
      <inertia ixx="1.55650527e-07" ixy="0" ixz="0" iyy="1.55650527e-07" iyz="0" izz="1.55650527e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00966767099" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00966767099"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00966767099" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00966767099"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0241691775" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.026461516" rpy="0 0 0"/>
      <mass value="0.013247296"/>
      <inertia ixx="3.3318584e-06" ixy="0" ixz="0" iyy="3.3318584e-06" iyz="0" izz="4.79774557e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.026461516" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00851079214" length="0.0529230319"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.026461516" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00851079214" length="0.0529230319"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="-0.002418777 0 0.0761034964" rpy="0 -0.00144931053 0"/>
    <axis xyz="0.999260257 -0.0380180098 0.00579400149"/>
    <limit lower="-0.0930476761" upper="1.66980934" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0149664751" rpy="0 0 0"/>
      <mass value="0.00648034229"/>
      <inertia ixx="5.85350378e-07" ixy="0" ixz="0" iyy="5.85350378e-07" iyz="0" izz="2.02989612e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0149664751" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00791503669" length="0.0299329502"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0149664751" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00791503669" length="0.0299329502"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0529230319" rpy="0 0 0"/>
    <axis xyz="0.999481174 -0.0234490041 0.0220800038"/>
    <limit lower="-0.203793856" upper="1.22915855" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00791503669" rpy="0 0 0"/>
      <mass value="0.00228475739"/>
      <inertia ixx="5.72540149e-08" ixy="0" ixz="0" iyy="5.72540149e-08" iyz="0" izz="5.72540149e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00791503669" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00791503669"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00791503669" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00791503669"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0378479869" rpy="0 0 0"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0297766337" rpy="0 0 0"/>
      <mass value="0.0203805385"/>
      <inertia ixx="6.528026e-06" ixy="0" ixz="0" iyy="6.528026e-06" iyz="0" izz="1.00914405e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0297766337" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00995139011" length="0.0595532674"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0297766337" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00995139011" length="0.0595532674"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="palm"/>
    <child link="ring_j1_link"/>
    <origin xyz="-0.0386569261 0 0.0772649269" rpy="0 -0.0231629001 0"/>
    <axis xyz="0.997141373 0.048177018 -0.0582070218"/>
    <limit lower="-0.133373537" upper="1.22184579" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.00727392981" rpy="0 0 0"/>
      <mass value="0.00430601025"/>
      <inertia ixx="1.68147472e-07" ixy="0" ixz="0" iyy="1.68147472e-07" iyz="0" izz="1.84407451e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00727392981" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0092547928" length="0.0145478596"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00727392981" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0092547928" length="0.0145478596"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0595532674" rpy="0 0 0"/>
    <axis xyz="0.999266431 0.0382900165 0.000689000297"/>
    <limit lower="-0.200162763" upper="1.63946017" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.0092547928" rpy="0 0 0"/>
      <mass value="0.00365242574"/>
      <inertia ixx="1.25133844e-07" ixy="0" ixz="0" iyy="1.25133844e-07" iyz="0" izz="1.25133844e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0092547928" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0092547928"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0092547928" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0092547928"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j2_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0238026524" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0069295864"/>
      <inertia ixx="3.63846318e-07" ixy="0" ixz="0" iyy="3.63846318e-07" iyz="0" izz="3.63846318e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0114571168"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0114571168"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0444736141 -0.0299189098 0.0301070837" rpy="0 0.801237048 0"/>
    <axis xyz="-0.0151050069 -0.0160270073 -0.999757457"/>
    <limit lower="-0.884516353" upper="0.884516353" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0358510956" rpy="0 0 0"/>
      <mass value="0.0221312465"/>
      <inertia ixx="5.1161197e-06" ixy="0" ixz="0" iyy="5.1161197e-06" iyz="0" izz="1.45253485e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0358510956" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0114571168" length="0.0487879577"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0358510956" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0114571168" length="0.0487879577"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.199265019 -0.979476095 -0.030332003"/>
    <limit lower="-0.116816647" upper="1.42235394" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0132614499" rpy="0 0 0"/>
      <mass value="0.0108582904"/>
      <inertia ixx="9.58122535e-07" ixy="0" ixz="0" iyy="9.58122535e-07" iyz="0" izz="6.43175284e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0132614499" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0108842609" length="0.0265228998"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0132614499" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0108842609" length="0.0265228998"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0602450745" rpy="0 0 0"/>
    <axis xyz="0.870034742 -0.485457856 0.0858499745"/>
    <limit lower="-0.130550464" upper="1.85939566" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.00725333305" rpy="0 0 0"/>
      <mass value="0.00535988256"/>
      <inertia ixx="2.37261067e-07" ixy="0" ixz="0" iyy="2.37261067e-07" iyz="0" izz="2.86530184e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00725333305" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103400479" length="0.0145066661"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00725333305" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103400479" length="0.0145066661"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0265228998" rpy="0 0 0"/>
    <axis xyz="0.776829138 -0.629611112 -0.011240002"/>
    <limit lower="-0.27244917" upper="1.54437088" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00967111073" rpy="0 0 0"/>
      <mass value="0.00416783351"/>
      <inertia ixx="1.55927626e-07" ixy="0" ixz="0" iyy="1.55927626e-07" iyz="0" izz="1.55927626e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00967111073" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00967111073"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00967111073" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00967111073"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0241777768" rpy="0 0 0"/>
  </joint>
</robot>
