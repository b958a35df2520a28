<?xml version="1.0"?>
<robot name="coupled_hand_4">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand (coupled_hand) -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0199558281" rpy="0 0 0"/>
      <mass value="0.0776347052"/>
      <inertia ixx="2.12303208e-05" ixy="0" ixz="0" iyy="2.12303208e-05" iyz="0" izz="2.18493999e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0199558281" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0237250317" length="0.0399116561"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0199558281" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0237250317" length="0.0399116561"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0172564696" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0172564696" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0172564696" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.052046786" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.380694772" upper="0.248591577" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0458488082" rpy="0 0 0"/>
      <mass value="0.225050807"/>
      <inertia ixx="0.000165553295" ixy="0" ixz="0" iyy="0.000380475963" iyz="0" izz="0.000230641074"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0458488082" rpy="0 0 0"/>
      <geometry>
        <box size="0.108990905 0.0204710247 0.0916976165"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0458488082" rpy="0 0 0"/>
      <geometry>
        <box size="0.108990905 0.0204710247 0.0916976165"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0345129393" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.677116398" upper="0.482960654" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0222397684" rpy="0 0 0"/>
      <mass value="0.0131171618"/>
      <inertia ixx="2.44245926e-06" ixy="0" ixz="0" iyy="2.44245926e-06" iyz="0" izz="5.5968922e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0222397684" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00923779948" length="0.0444795367"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0222397684" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00923779948" length="0.0444795367"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0942601193" rpy="0 0 0"/>
    <axis xyz="0.999900048 -0.0118420006 0.00772400037"/>
    <limit lower="-0.131942148" upper="1.70975688" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.00591725745" rpy="0 0 0"/>
      <mass value="0.00301853334"/>
      <inertia ixx="9.09281601e-08" ixy="0" ixz="0" iyy="9.09281601e-08" iyz="0" izz="1.11395832e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00591725745" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00859115352" length="0.0118345149"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00591725745" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00859115352" length="0.0118345149"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0444795367" rpy="0 0 0"/>
    <axis xyz="0.993148566 -0.0673389706 0.0955059583"/>
    <limit lower="-0.25282022" upper="1.20944521" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00788967659" rpy="0 0 0"/>
      <mass value="0.00226286632"/>
      <inertia ixx="5.6342653e-08" ixy="0" ixz="0" iyy="5.6342653e-08" iyz="0" izz="5.6342653e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00788967659" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00788967659"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00788967659" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00788967659"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0197241915" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0216882321" rpy="0 0 0"/>
      <mass value="0.0113781862"/>
      <inertia ixx="1.99993977e-06" ixy="0" ixz="0" iyy="1.99993977e-06" iyz="0" izz="4.31836525e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0216882321" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00871240721" length="0.0433764642"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0216882321" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00871240721" length="0.0433764642"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0515068552 -0.0221794348 0.0310926018" rpy="0 0.827231937 0"/>
    <axis xyz="0.935115216 -0.34875708 0.0626740145"/>
    <limit lower="-0.280393051" upper="1.25925103" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0131919268" rpy="0 0 0"/>
      <mass value="0.00624603378"/>
      <inertia ixx="4.69297483e-07" ixy="0" ixz="0" iyy="4.69297483e-07" iyz="0" izz="2.13942898e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0131919268" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00827678685" length="0.0263838536"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0131919268" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00827678685" length="0.0263838536"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0433764642" rpy="0 0 0"/>
    <axis xyz="0.420247148 -0.90737132 -0.00834400294"/>
    <limit lower="-0.135943804" upper="1.68631665" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.00939218931" rpy="0 0 0"/>
      <mass value="0.00401337872"/>
      <inertia ixx="1.80043751e-07" ixy="0" ixz="0" iyy="1.80043751e-07" iyz="0" izz="1.24065463e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00939218931" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0078629475" length="0.0187843786"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00939218931" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0078629475" length="0.0187843786"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0263838536" rpy="0 0 0"/>
    <axis xyz="0.9088304 -0.417157184 0.00268100118"/>
    <limit lower="-0.2313278" upper="1.6029711" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j4_link">
    <inertial>
      <origin xyz="0 0 0.00490477004" rpy="0 0 0"/>
      <mass value="0.00189151229"/>
      <inertia ixx="4.15535015e-08" ixy="0" ixz="0" iyy="4.15535015e-08" iyz="0" izz="5.27712199e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00490477004" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00746980013" length="0.00980954008"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00490477004" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00746980013" length="0.00980954008"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j4" type="revolute">
    <parent link="thumb_j3_link"/>
    <child link="thumb_j4_link"/>
    <origin xyz="0 0 0.0187843786" rpy="0 0 0"/>
    <axis xyz="0.998143496 0.0230280115 -0.056385028"/>
    <limit lower="-0.0974471353" upper="0.675253652" effort="5" velocity="3"/>
    <mimic joint="thumb_j3" multiplier="0.421251294" offset="0"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00653969339" rpy="0 0 0"/>
      <mass value="0.00128870483"/>
      <inertia ixx="2.20459197e-08" ixy="0" ixz="0" iyy="2.20459197e-08" iyz="0" izz="2.20459197e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00653969339" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00653969339"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00653969339" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00653969339"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j4_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0163492335" rpy="0 0 0"/>
  </joint>
</robot>
