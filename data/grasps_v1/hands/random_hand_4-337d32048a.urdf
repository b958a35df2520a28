<?xml version="1.0"?>
<robot name="random_hand_4">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0275082428" rpy="0 0 0"/>
      <mass value="0.141804488"/>
      <inertia ixx="6.22093875e-05" ixy="0" ixz="0" iyy="6.22093875e-05" iyz="0" izz="5.28828139e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0275082428" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0273103513" length="0.0550164856"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0275082428" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0273103513" length="0.0550164856"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0144809938" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0144809938" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0144809938" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.0693652696" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.405567517" upper="0.182718897" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0477831888" rpy="0 0 0"/>
      <mass value="0.389698773"/>
      <inertia ixx="0.000335460032" ixy="0" ixz="0" iyy="0.000669458853" iyz="0" izz="0.000411736784"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0477831888" rpy="0 0 0"/>
      <geometry>
        <box size="0.107152805 0.034596143 0.0955663776"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0477831888" rpy="0 0 0"/>
      <geometry>
        <box size="0.107152805 0.034596143 0.0955663776"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0289619876" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.626765386" upper="0.392862594" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0.00884466435" rpy="0 0 0"/>
      <mass value="0.00378873817"/>
      <inertia ixx="1.57500273e-07" ixy="0" ixz="0" iyy="1.57500273e-07" iyz="0" izz="1.17410052e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00884466435" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00787263908" length="0.0176893287"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00884466435" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00787263908" length="0.0176893287"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0124752612 0 0.0995029896" rpy="0 0.0315121068 0"/>
    <axis xyz="-0.0790230036 0.996081045 0.0397230018"/>
    <limit lower="-0.347890317" upper="0.347890317" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0191372943" rpy="0 0 0"/>
      <mass value="0.00819773305"/>
      <inertia ixx="1.1277891e-06" ixy="0" ixz="0" iyy="1.1277891e-06" iyz="0" izz="2.54041378e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0191372943" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00787263908" length="0.0382745885"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0191372943" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00787263908" length="0.0382745885"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0176893287" rpy="0 0 0"/>
    <axis xyz="0.999998168 0.00190900032 0.000142000024"/>
    <limit lower="-0.174920834" upper="1.8710076" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0114780675" rpy="0 0 0"/>
      <mass value="0.00425253513"/>
      <inertia ixx="2.43741001e-07" ixy="0" ixz="0" iyy="2.43741001e-07" iyz="0" izz="1.13978909e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0114780675" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00732155435" length="0.0229561351"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0114780675" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00732155435" length="0.0229561351"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0382745885" rpy="0 0 0"/>
    <axis xyz="0.999103314 0.00678200213 -0.0417920131"/>
    <limit lower="-0.0213125313" upper="1.60741106" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00732155435" rpy="0 0 0"/>
      <mass value="0.00180838612"/>
      <inertia ixx="3.87755295e-08" ixy="0" ixz="0" iyy="3.87755295e-08" iyz="0" izz="3.87755295e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00732155435" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00732155435"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00732155435" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00732155435"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0302776894" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0.00508490013" rpy="0 0 0"/>
      <mass value="0.00453390272"/>
      <inertia ixx="1.85304136e-07" ixy="0" ixz="0" iyy="1.85304136e-07" iyz="0" izz="2.92455248e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00508490013" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0113581764" length="0.0101698003"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00508490013" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0113581764" length="0.0101698003"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="-0.0124752612 0 0.0994579572" rpy="0 -0.0315121068 0"/>
    <axis xyz="-0.00495299932 0.999967863 0.00630399914"/>
    <limit lower="-0.390415564" upper="0.390415564" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0243571016" rpy="0 0 0"/>
      <mass value="0.0217177774"/>
      <inertia ixx="4.99526638e-06" ixy="0" ixz="0" iyy="4.99526638e-06" iyz="0" izz="1.40088537e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0243571016" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0113581764" length="0.0487142033"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0243571016" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0113581764" length="0.0487142033"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0.0101698003" rpy="0 0 0"/>
    <axis xyz="0.990389284 0.110059032 -0.083762024"/>
    <limit lower="-0.0405219319" upper="1.46760428" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.00774092657" rpy="0 0 0"/>
      <mass value="0.00596964651"/>
      <inertia ixx="2.85759654e-07" ixy="0" ixz="0" iyy="2.85759654e-07" iyz="0" izz="3.33044091e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00774092657" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.010563104" length="0.0154818531"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00774092657" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.010563104" length="0.0154818531"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0487142033" rpy="0 0 0"/>
    <axis xyz="0.999937827 0.00552299905 -0.00968699833"/>
    <limit lower="-0.0629062688" upper="1.39315678" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.0103212354" rpy="0 0 0"/>
      <mass value="0.00506613022"/>
      <inertia ixx="2.15873687e-07" ixy="0" ixz="0" iyy="2.15873687e-07" iyz="0" izz="2.15873687e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0103212354" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0103212354"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0103212354" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0103212354"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0258030886" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.024079225" rpy="0 0 0"/>
      <mass value="0.0150339525"/>
      <inertia ixx="3.24513201e-06" ixy="0" ixz="0" iyy="3.24513201e-06" iyz="0" izz="6.79049283e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.024079225" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00950449525" length="0.04815845"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.024079225" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00950449525" length="0.04815845"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0323822804 -0.0307336659 0.0293737569" rpy="0 0.799815644 0"/>
    <axis xyz="0.993331682 -0.115279963 -0.00164299947"/>
    <limit lower="-0.322447947" upper="1.75140925" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0121735349" rpy="0 0 0"/>
      <mass value="0.00685953354"/>
      <inertia ixx="4.78659955e-07" ixy="0" ixz="0" iyy="4.78659955e-07" iyz="0" izz="2.79621084e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0121735349" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00902927049" length="0.0243470697"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0121735349" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00902927049" length="0.0243470697"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.04815845" rpy="0 0 0"/>
    <axis xyz="0.57877179 -0.814845704 0.0323989882"/>
    <limit lower="-0.16564609" upper="1.69325351" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.00932685386" rpy="0 0 0"/>
      <mass value="0.00474307796"/>
      <inertia ixx="2.24781235e-07" ixy="0" ixz="0" iyy="2.24781235e-07" iyz="0" izz="1.74494927e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00932685386" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00857780697" length="0.0186537077"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00932685386" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00857780697" length="0.0186537077"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0243470697" rpy="0 0 0"/>
    <axis xyz="0.986502906 -0.162268985 0.0219269979"/>
    <limit lower="-0.128069716" upper="1.59778265" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j4_link">
    <inertial>
      <origin xyz="0 0 0.0060395929" rpy="0 0 0"/>
      <mass value="0.00277191537"/>
      <inertia ixx="7.97205761e-08" ixy="0" ixz="0" iyy="7.97205761e-08" iyz="0" izz="9.20343012e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0060395929" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00814891662" length="0.0120791858"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0060395929" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00814891662" length="0.0120791858"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j4" type="revolute">
    <parent link="thumb_j3_link"/>
    <child link="thumb_j4_link"/>
    <origin xyz="0 0 0.0186537077" rpy="0 0 0"/>
    <axis xyz="0.548210099 -0.836283152 0.00980700178"/>
    <limit lower="-0.181647027" upper="1.27863936" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00805279053" rpy="0 0 0"/>
      <mass value="0.00240613783"/>
      <inertia ixx="6.24127469e-08" ixy="0" ixz="0" iyy="6.24127469e-08" iyz="0" izz="6.24127469e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00805279053" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00805279053"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00805279053" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00805279053"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j4_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0201319763" rpy="0 0 0"/>
  </joint>
</robot>
