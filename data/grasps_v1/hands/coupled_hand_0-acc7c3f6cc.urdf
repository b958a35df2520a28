<?xml version="1.0"?>
<robot name="coupled_hand_0">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand (coupled_hand) -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0286166325" rpy="0 0 0"/>
      <mass value="0.0921305521"/>
      <inertia ixx="3.58778543e-05" ixy="0" ixz="0" iyy="3.58778543e-05" iyz="0" izz="2.14578533e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0286166325" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.021582726" length="0.057233265"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0286166325" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.021582726" length="0.057233265"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0132216909" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0132216909" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0132216909" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.0720792387" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.49809828" upper="0.328162276" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0489284513" rpy="0 0 0"/>
      <mass value="0.355586574"/>
      <inertia ixx="0.000313375758" ixy="0" ixz="0" iyy="0.000607267607" iyz="0" izz="0.000353128772"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0489284513" rpy="0 0 0"/>
      <geometry>
        <box size="0.10448694 0.0316154375 0.0978569025"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0489284513" rpy="0 0 0"/>
      <geometry>
        <box size="0.10448694 0.0316154375 0.0978569025"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0264433817" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.66566622" upper="0.452967761" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.031049419" rpy="0 0 0"/>
      <mass value="0.0133944057"/>
      <inertia ixx="4.52323722e-06" ixy="0" ixz="0" iyy="4.52323722e-06" iyz="0" izz="4.37743279e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.031049419" rpy="0 0 0"/>
      <geometry>
        <box size="0.0140030824 0.0140030824 0.062098838"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.031049419" rpy="0 0 0"/>
      <geometry>
        <box size="0.0140030824 0.0140030824 0.062098838"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0982901241" rpy="0 0 0"/>
    <axis xyz="0.993764418 0.109810046 -0.0193400081"/>
    <limit lower="-0.147086057" upper="1.4202749" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0103238934" rpy="0 0 0"/>
      <mass value="0.00385193879"/>
      <inertia ixx="1.91289256e-07" ixy="0" ixz="0" iyy="1.91289256e-07" iyz="0" izz="1.08878296e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0103238934" rpy="0 0 0"/>
      <geometry>
        <box size="0.0130228666 0.0130228666 0.0206477868"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0103238934" rpy="0 0 0"/>
      <geometry>
        <box size="0.0130228666 0.0130228666 0.0206477868"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.062098838" rpy="0 0 0"/>
    <axis xyz="0.998160161 -0.0127580021 -0.0592750095"/>
    <limit lower="-0.0898702347" upper="0.867794279" effort="5" velocity="3"/>
    <mimic joint="index_j1" multiplier="0.611004447" offset="0"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00651143332" rpy="0 0 0"/>
      <mass value="0.00127207022"/>
      <inertia ixx="2.1573682e-08" ixy="0" ixz="0" iyy="2.1573682e-08" iyz="0" izz="2.1573682e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00651143332" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00651143332"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00651143332" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00651143332"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0271592201" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.031388184" rpy="0 0 0"/>
      <mass value="0.035441947"/>
      <inertia ixx="1.31552299e-05" ixy="0" ixz="0" iyy="1.31552299e-05" iyz="0" izz="3.03176143e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.031388184" rpy="0 0 0"/>
      <geometry>
        <box size="0.0226550148 0.0226550148 0.062776368"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.031388184" rpy="0 0 0"/>
      <geometry>
        <box size="0.0226550148 0.0226550148 0.062776368"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0471150659 -0.0292138585 0.0258098288" rpy="0 0.70766732 0"/>
    <axis xyz="0.147751041 -0.989017273 0.00380300105"/>
    <limit lower="-0.321415188" upper="1.85372773" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0188643001" rpy="0 0 0"/>
      <mass value="0.0192238022"/>
      <inertia ixx="3.02239041e-06" ixy="0" ixz="0" iyy="3.02239041e-06" iyz="0" izz="1.48410269e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0188643001" rpy="0 0 0"/>
      <geometry>
        <box size="0.0215222641 0.0215222641 0.0377286002"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0188643001" rpy="0 0 0"/>
      <geometry>
        <box size="0.0215222641 0.0215222641 0.0377286002"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.062776368" rpy="0 0 0"/>
    <axis xyz="0.833845701 -0.544400805 0.0912639672"/>
    <limit lower="-0.286747807" upper="1.81136883" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.0108948154" rpy="0 0 0"/>
      <mass value="0.0100199529"/>
      <inertia ixx="7.45512129e-07" ixy="0" ixz="0" iyy="7.45512129e-07" iyz="0" izz="6.9813201e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0108948154" rpy="0 0 0"/>
      <geometry>
        <box size="0.0204461509 0.0204461509 0.0217896308"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0108948154" rpy="0 0 0"/>
      <geometry>
        <box size="0.0204461509 0.0204461509 0.0217896308"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0377286002" rpy="0 0 0"/>
    <axis xyz="0.556982028 -0.830378042 -0.0155990008"/>
    <limit lower="-0.243456932" upper="1.53790295" effort="5" velocity="3"/>
    <mimic joint="thumb_j2" multiplier="0.849028053" offset="0"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.0102230754" rpy="0 0 0"/>
      <mass value="0.00492295642"/>
      <inertia ixx="2.05801774e-07" ixy="0" ixz="0" iyy="2.05801774e-07" iyz="0" izz="2.05801774e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0102230754" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0102230754"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0102230754" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0102230754"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0320127062" rpy="0 0 0"/>
  </joint>
</robot>
