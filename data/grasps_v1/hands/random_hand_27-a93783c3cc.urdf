<?xml version="1.0"?>
<robot name="random_hand_27">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0428453568" rpy="0 0 0"/>
      <mass value="0.179419985"/>
      <inertia ixx="0.000115805374" ixy="0" ixz="0" iyy="0.000244405982" iyz="0" izz="0.000140634236"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0428453568" rpy="0 0 0"/>
      <geometry>
        <box size="0.0948868108 0.0200603507 0.0856907136"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0428453568" rpy="0 0 0"/>
      <geometry>
        <box size="0.0948868108 0.0200603507 0.0856907136"/>
      </geometry>
    </collision>
  </link>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00161460509"/>
      <inertia ixx="3.21008345e-08" ixy="0" ixz="0" iyy="3.21008345e-08" iyz="0" izz="3.21008345e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00705009562"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00705009562"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0 0 0.0934680736" rpy="0 0 0"/>
    <axis xyz="0.00678100124 0.998325182 0.0574530105"/>
    <limit lower="-0.544155165" upper="0.544155165" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0312246956" rpy="0 0 0"/>
      <mass value="0.00830466016"/>
      <inertia ixx="1.72097243e-06" ixy="0" ixz="0" iyy="1.72097243e-06" iyz="0" izz="2.06386784e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0312246956" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00705009562" length="0.0483492"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0312246956" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00705009562" length="0.0483492"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.990047146 -0.0723050106 0.120742018"/>
    <limit lower="-0.229280365" upper="1.73926407" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.010556953" rpy="0 0 0"/>
      <mass value="0.00313665718"/>
      <inertia ixx="1.50236366e-07" ixy="0" ixz="0" iyy="1.50236366e-07" iyz="0" izz="6.74206556e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.010556953" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00655658893" length="0.0211139061"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.010556953" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00655658893" length="0.0211139061"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0553992956" rpy="0 0 0"/>
    <axis xyz="0.990073071 -0.013693001 -0.13988501"/>
    <limit lower="-0.345163873" upper="1.50497606" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00655658893" rpy="0 0 0"/>
      <mass value="0.0012987189"/>
      <inertia ixx="2.23321772e-08" ixy="0" ixz="0" iyy="2.23321772e-08" iyz="0" izz="2.23321772e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00655658893" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00655658893"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00655658893" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00655658893"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.027670495" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00382139682"/>
      <inertia ixx="1.3493026e-07" ixy="0" ixz="0" iyy="1.3493026e-07" iyz="0" izz="1.3493026e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00939536409"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00939536409"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0366440671 -0.0210292766 0.0354552151" rpy="0 0.634080662 0"/>
    <axis xyz="0.0578679913 -0.080047988 -0.995109851"/>
    <limit lower="-0.755514812" upper="0.755514812" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0260106449" rpy="0 0 0"/>
      <mass value="0.0101369538"/>
      <inertia ixx="1.15653252e-06" ixy="0" ixz="0" iyy="1.15653252e-06" iyz="0" izz="4.47408986e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0260106449" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00939536409" length="0.0332305617"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0260106449" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00939536409" length="0.0332305617"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.354985168 -0.933420442 -0.0520750247"/>
    <limit lower="-0.300901026" upper="1.2393342" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0159106567" rpy="0 0 0"/>
      <mass value="0.00876062514"/>
      <inertia ixx="9.13729384e-07" ixy="0" ixz="0" iyy="9.13729384e-07" iyz="0" izz="3.48963128e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0159106567" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00892559588" length="0.0318213134"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0159106567" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00892559588" length="0.0318213134"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0426259258" rpy="0 0 0"/>
    <axis xyz="0.566418861 -0.821500798 0.0656209839"/>
    <limit lower="-0.0748488621" upper="1.26662774" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.00634318847" rpy="0 0 0"/>
      <mass value="0.0031521133"/>
      <inertia ixx="9.89344775e-08" ixy="0" ixz="0" iyy="9.89344775e-08" iyz="0" izz="1.13316584e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00634318847" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00847931609" length="0.0126863769"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00634318847" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00847931609" length="0.0126863769"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0318213134" rpy="0 0 0"/>
    <axis xyz="0.643051337 -0.764928401 -0.0370070194"/>
    <limit lower="-0.190789145" upper="1.23692905" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00845758463" rpy="0 0 0"/>
      <mass value="0.00278753514"/>
      <inertia ixx="7.97577779e-08" ixy="0" ixz="0" iyy="7.97577779e-08" iyz="0" izz="7.97577779e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00845758463" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00845758463"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00845758463" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00845758463"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0211439616" rpy="0 0 0"/>
  </joint>
</robot>
