<?xml version="1.0"?>
<robot name="coupled_hand_2">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand (coupled_hand) -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0563746376" rpy="0 0 0"/>
      <mass value="0.279188632"/>
      <inertia ixx="0.000306511446" ixy="0" ixz="0" iyy="0.000550959333" iyz="0" izz="0.000265944562"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0563746376" rpy="0 0 0"/>
      <geometry>
        <box size="0.104731875 0.0214937606 0.112749275"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0563746376" rpy="0 0 0"/>
      <geometry>
        <box size="0.104731875 0.0214937606 0.112749275"/>
      </geometry>
    </collision>
  </link>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0222373337" rpy="0 0 0"/>
      <mass value="0.0217710246"/>
      <inertia ixx="4.39595054e-06" ixy="0" ixz="0" iyy="4.39595054e-06" iyz="0" izz="1.61473438e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0222373337" rpy="0 0 0"/>
      <geometry>
        <box size="0.0210953501 0.0210953501 0.0444746673"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0222373337" rpy="0 0 0"/>
      <geometry>
        <box size="0.0210953501 0.0210953501 0.0444746673"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.113966807" rpy="0 0 0"/>
    <axis xyz="0.997905803 -0.0376309926 0.0526109896"/>
    <limit lower="-0.0981740253" upper="1.89183969" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0189378289" rpy="0 0 0"/>
      <mass value="0.0160358594"/>
      <inertia ixx="2.4313809e-06" ixy="0" ixz="0" iyy="2.4313809e-06" iyz="0" izz="1.02868016e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0189378289" rpy="0 0 0"/>
      <geometry>
        <box size="0.0196186756 0.0196186756 0.0378756578"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0189378289" rpy="0 0 0"/>
      <geometry>
        <box size="0.0196186756 0.0196186756 0.0378756578"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0444746673" rpy="0 0 0"/>
    <axis xyz="0.995907445 -0.0261440117 0.0865150386"/>
    <limit lower="-0.0962551865" upper="1.85486316" effort="5" velocity="3"/>
    <mimic joint="index_j1" multiplier="0.980454721" offset="0"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.0098093378" rpy="0 0 0"/>
      <mass value="0.00434910973"/>
      <inertia ixx="1.67393942e-07" ixy="0" ixz="0" iyy="1.67393942e-07" iyz="0" izz="1.67393942e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0098093378" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0098093378"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0098093378" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0098093378"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0476849956" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00324546846"/>
      <inertia ixx="1.02770417e-07" ixy="0" ixz="0" iyy="1.02770417e-07" iyz="0" izz="1.02770417e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00889744611"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00889744611"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0435680759 -0.0225843591 0.0289131397" rpy="0 0.624595743 0"/>
    <axis xyz="0.00694000035 -0.0741890037 -0.99722005"/>
    <limit lower="-0.722320881" upper="0.722320881" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0301675314" rpy="0 0 0"/>
      <mass value="0.0148177628"/>
      <inertia ixx="2.6256141e-06" ixy="0" ixz="0" iyy="2.6256141e-06" iyz="0" izz="7.82027654e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0301675314" rpy="0 0 0"/>
      <geometry>
        <box size="0.0177948922 0.0177948922 0.0425401707"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0301675314" rpy="0 0 0"/>
      <geometry>
        <box size="0.0177948922 0.0177948922 0.0425401707"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.970921596 -0.239234901 -0.00882699633"/>
    <limit lower="-0.205041189" upper="1.81608394" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0123085853" rpy="0 0 0"/>
      <mass value="0.00773871326"/>
      <inertia ixx="5.75108347e-07" ixy="0" ixz="0" iyy="5.75108347e-07" iyz="0" izz="3.68600092e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0123085853" rpy="0 0 0"/>
      <geometry>
        <box size="0.0169051476 0.0169051476 0.0246171706"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0123085853" rpy="0 0 0"/>
      <geometry>
        <box size="0.0169051476 0.0169051476 0.0246171706"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0514376168" rpy="0 0 0"/>
    <axis xyz="0.748713482 -0.657436423 0.0848850546"/>
    <limit lower="-0.0171839865" upper="1.58208614" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00845257381" rpy="0 0 0"/>
      <mass value="0.00278258352"/>
      <inertia ixx="7.95217894e-08" ixy="0" ixz="0" iyy="7.95217894e-08" iyz="0" izz="7.95217894e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00845257381" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00845257381"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00845257381" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00845257381"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0330697444" rpy="0 0 0"/>
  </joint>
</robot>
