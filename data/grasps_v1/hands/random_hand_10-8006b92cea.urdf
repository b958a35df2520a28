<?xml version="1.0"?>
<robot name="random_hand_10">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.034892067" rpy="0 0 0"/>
      <mass value="0.256991574"/>
      <inertia ixx="0.00017275857" ixy="0" ixz="0" iyy="0.00017275857" iyz="0" izz="0.000136933126"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.034892067" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0326444847" length="0.0697841339"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.034892067" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0326444847" length="0.0697841339"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0134263098" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0134263098" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0134263098" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.0821708407" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.410772504" upper="0.307757448" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0401920453" rpy="0 0 0"/>
      <mass value="0.305819015"/>
      <inertia ixx="0.000190906425" ixy="0" ixz="0" iyy="0.000460830021" iyz="0" izz="0.000322389652"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0401920453" rpy="0 0 0"/>
      <geometry>
        <box size="0.107800085 0.032083563 0.0803840905"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0401920453" rpy="0 0 0"/>
      <geometry>
        <box size="0.107800085 0.032083563 0.0803840905"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0268526196" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.564487791" upper="0.452611101" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0255483989" rpy="0 0 0"/>
      <mass value="0.0221845042"/>
      <inertia ixx="5.52355371e-06" ixy="0" ixz="0" iyy="5.52355371e-06" iyz="0" izz="1.3935842e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0255483989" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0112087386" length="0.0510967979"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0255483989" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0112087386" length="0.0510967979"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0817369518" rpy="0 0 0"/>
    <axis xyz="0.991557772 0.12948497 -0.00684299843"/>
    <limit lower="-0.299251857" upper="1.72190615" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0107682701" rpy="0 0 0"/>
      <mass value="0.00808719428"/>
      <inertia ixx="5.32278798e-07" ixy="0" ixz="0" iyy="5.32278798e-07" iyz="0" izz="4.39387059e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0107682701" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0104241269" length="0.0215365403"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0107682701" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0104241269" length="0.0215365403"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0510967979" rpy="0 0 0"/>
    <axis xyz="0.994390222 0.0970950217 0.0419600094"/>
    <limit lower="-0.242788747" upper="1.87888126" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.0104241269" rpy="0 0 0"/>
      <mass value="0.00521915705"/>
      <inertia ixx="2.26850499e-07" ixy="0" ixz="0" iyy="2.26850499e-07" iyz="0" izz="2.26850499e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0104241269" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0104241269"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0104241269" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0104241269"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0319606672" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.01684952" rpy="0 0 0"/>
      <mass value="0.0118122963"/>
      <inertia ixx="1.41739757e-06" ixy="0" ixz="0" iyy="1.41739757e-06" iyz="0" izz="5.9907139e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01684952" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0100713369" length="0.03369904"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.01684952" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0100713369" length="0.03369904"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.050030348 -0.0283192022 0.0282522948" rpy="0 0.700258674 0"/>
    <axis xyz="0.623743964 -0.781365955 -0.0202659988"/>
    <limit lower="-0.216011367" upper="1.65435534" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0114883427" rpy="0 0 0"/>
      <mass value="0.00726861037"/>
      <inertia ixx="4.86121475e-07" ixy="0" ixz="0" iyy="4.86121475e-07" iyz="0" izz="3.32692376e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0114883427" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00956777001" length="0.0229766854"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0114883427" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00956777001" length="0.0229766854"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.03369904" rpy="0 0 0"/>
    <axis xyz="0.245141057 -0.969478225 0.00422300098"/>
    <limit lower="-0.196747475" upper="1.60195231" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.00854036755" rpy="0 0 0"/>
      <mass value="0.00487660725"/>
      <inertia ixx="2.19285618e-07" ixy="0" ixz="0" iyy="2.19285618e-07" iyz="0" izz="2.0144498e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00854036755" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00908938151" length="0.0170807351"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00854036755" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00908938151" length="0.0170807351"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0229766854" rpy="0 0 0"/>
    <axis xyz="0.816630173 -0.575336122 -0.0458640097"/>
    <limit lower="-0.00450650484" upper="1.76560076" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00908938151" rpy="0 0 0"/>
      <mass value="0.00346006528"/>
      <inertia ixx="1.14343886e-07" ixy="0" ixz="0" iyy="1.14343886e-07" iyz="0" izz="1.14343886e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00908938151" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00908938151"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00908938151" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00908938151"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0261701166" rpy="0 0 0"/>
  </joint>
</robot>
