<?xml version="1.0"?>
<robot name="random_hand_22">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0399823845" rpy="0 0 0"/>
      <mass value="0.134371217"/>
      <inertia ixx="7.58618291e-05" ixy="0" ixz="0" iyy="0.000140283225" iyz="0" izz="7.29419691e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0399823845" rpy="0 0 0"/>
      <geometry>
        <box size="0.0783173458 0.0195054923 0.079964769"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0399823845" rpy="0 0 0"/>
      <geometry>
        <box size="0.0783173458 0.0195054923 0.079964769"/>
      </geometry>
    </collision>
  </link>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00657425509"/>
      <inertia ixx="3.33285725e-07" ixy="0" ixz="0" iyy="3.33285725e-07" iyz="0" izz="3.33285725e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0112578403"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0112578403"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0 0 0.0914231745" rpy="0 0 0"/>
    <axis xyz="0.0253290043 0.99965717 -0.00663200113"/>
    <limit lower="-0.390931181" upper="0.390931181" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0323667072" rpy="0 0 0"/>
      <mass value="0.018490457"/>
      <inertia ixx="3.33221758e-06" ixy="0" ixz="0" iyy="3.33221758e-06" iyz="0" izz="1.17173073e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0323667072" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0112578403" length="0.0422177338"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0323667072" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0112578403" length="0.0422177338"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.99156457 -0.128235944 -0.0188479918"/>
    <limit lower="-0.170739955" upper="1.66728919" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0127791503" rpy="0 0 0"/>
      <mass value="0.00968167725"/>
      <inertia ixx="7.92345511e-07" ixy="0" ixz="0" iyy="7.92345511e-07" iyz="0" izz="5.30635955e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0127791503" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0104697915" length="0.0255583007"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0127791503" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0104697915" length="0.0255583007"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0534755741" rpy="0 0 0"/>
    <axis xyz="0.996021626 -0.00743699721 0.0888009667"/>
    <limit lower="-0.152196659" upper="1.61355923" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.0104697915" rpy="0 0 0"/>
      <mass value="0.0052880481"/>
      <inertia ixx="2.31863003e-07" ixy="0" ixz="0" iyy="2.31863003e-07" iyz="0" izz="2.31863003e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0104697915" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0104697915"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0104697915" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0104697915"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0360280922" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00414058196"/>
      <inertia ixx="1.542321e-07" ixy="0" ixz="0" iyy="1.542321e-07" iyz="0" izz="1.542321e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00964998631"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00964998631"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.037842031 -0.0226642082 0.0331532618" rpy="0 0.935016896 0"/>
    <axis xyz="-0.0679040015 -0.0658400014 -0.995517022"/>
    <limit lower="-0.547909116" upper="0.547909116" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.036862558" rpy="0 0 0"/>
      <mass value="0.0175144109"/>
      <inertia ixx="4.73102614e-06" ixy="0" ixz="0" iyy="4.73102614e-06" iyz="0" izz="8.15490549e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.036862558" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00964998631" length="0.0544251434"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.036862558" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00964998631" length="0.0544251434"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-0.0146340015 -0.999758102 0.0164190017"/>
    <limit lower="-0.105226645" upper="1.86690165" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0190690395" rpy="0 0 0"/>
      <mass value="0.0110764853"/>
      <inertia ixx="1.57529915e-06" ixy="0" ixz="0" iyy="1.57529915e-06" iyz="0" izz="4.65449519e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0190690395" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00916748699" length="0.038138079"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0190690395" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00916748699" length="0.038138079"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0640751297" rpy="0 0 0"/>
    <axis xyz="0.0964139666 -0.995227655 -0.0150419948"/>
    <limit lower="-0.137766498" upper="1.61543581" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.0110225991" rpy="0 0 0"/>
      <mass value="0.00577835717"/>
      <inertia ixx="3.43589157e-07" ixy="0" ixz="0" iyy="3.43589157e-07" iyz="0" izz="2.19140275e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0110225991" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00870911264" length="0.0220451983"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0110225991" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00870911264" length="0.0220451983"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.038138079" rpy="0 0 0"/>
    <axis xyz="0.736673963 -0.675281966 0.0361349982"/>
    <limit lower="-0.142781164" upper="1.6616467" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00870911264" rpy="0 0 0"/>
      <mass value="0.00304370822"/>
      <inertia ixx="9.23444553e-08" ixy="0" ixz="0" iyy="9.23444553e-08" iyz="0" izz="9.23444553e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00870911264" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00870911264"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00870911264" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00870911264"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0307543109" rpy="0 0 0"/>
  </joint>
</robot>
