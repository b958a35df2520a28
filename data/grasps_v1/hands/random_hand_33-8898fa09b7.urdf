<?xml version="1.0"?>
<robot name="random_hand_33">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0358683687" rpy="0 0 0"/>
      <mass value="0.285909565"/>
      <inertia ixx="0.000205046647" ixy="0" ixz="0" iyy="0.000205046647" iyz="0" izz="0.000164870591"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0358683687" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0339603575" length="0.0717367373"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0358683687" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0339603575" length="0.0717367373"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0109520263" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0109520263" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0109520263" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.0783493013" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.345323285" upper="0.198937443" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0492122798" rpy="0 0 0"/>
      <mass value="0.297516251"/>
      <inertia ixx="0.000267900442" ixy="0" ixz="0" iyy="0.000407629332" iyz="0" izz="0.000195170254"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0492122798" rpy="0 0 0"/>
      <geometry>
        <box size="0.0821821118 0.0334377642 0.0984245596"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0492122798" rpy="0 0 0"/>
      <geometry>
        <box size="0.0821821118 0.0334377642 0.0984245596"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0219040526" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.41453031" upper="0.276964694" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0.00801820978" rpy="0 0 0"/>
      <mass value="0.00523072503"/>
      <inertia ixx="2.35525418e-07" ixy="0" ixz="0" iyy="2.35525418e-07" iyz="0" izz="2.46856074e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00801820978" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00971529431" length="0.0160364196"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00801820978" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00971529431" length="0.0160364196"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0116531215 0 0.0984863049" rpy="0 0.0102967908 0"/>
    <axis xyz="0.055899014 0.996337249 0.0647100162"/>
    <limit lower="-0.509048927" upper="0.509048927" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0172928901" rpy="0 0 0"/>
      <mass value="0.0112811158"/>
      <inertia ixx="1.39071437e-06" ixy="0" ixz="0" iyy="1.39071437e-06" iyz="0" izz="5.32395022e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0172928901" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00971529431" length="0.0345857803"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0172928901" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00971529431" length="0.0345857803"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0160364196" rpy="0 0 0"/>
    <axis xyz="0.99958126 0.0212660055 0.0196230051"/>
    <limit lower="-0.276653348" upper="1.3757818" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.00836197044" rpy="0 0 0"/>
      <mass value="0.00471801157"/>
      <inertia ixx="2.06254167e-07" ixy="0" ixz="0" iyy="2.06254167e-07" iyz="0" izz="1.92578068e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00836197044" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00903522371" length="0.0167239409"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00836197044" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00903522371" length="0.0167239409"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0345857803" rpy="0 0 0"/>
    <axis xyz="0.995723684 -0.0438449861 -0.0813139742"/>
    <limit lower="-0.256788821" upper="1.40704637" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00903522371" rpy="0 0 0"/>
      <mass value="0.00339858412"/>
      <inertia ixx="1.1097773e-07" ixy="0" ixz="0" iyy="1.1097773e-07" iyz="0" izz="1.1097773e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00903522371" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00903522371"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00903522371" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00903522371"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0257591646" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00236835897"/>
      <inertia ixx="6.07880684e-08" ixy="0" ixz="0" iyy="6.07880684e-08" iyz="0" izz="6.07880684e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00801042229"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00801042229"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="-0.0116531215 0 0.109494607" rpy="0 -0.0102967908 0"/>
    <axis xyz="0.00655399679 0.99997051 -0.00400299804"/>
    <limit lower="-0.405783514" upper="0.405783514" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0281439152" rpy="0 0 0"/>
      <mass value="0.00892899342"/>
      <inertia ixx="1.34971464e-06" ixy="0" ixz="0" iyy="1.34971464e-06" iyz="0" izz="2.86472759e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0281439152" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00801042229" length="0.0402669858"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0281439152" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00801042229" length="0.0402669858"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.992346958 0.110061995 -0.0559809976"/>
    <limit lower="-0.323304829" upper="1.40959465" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0158741432" rpy="0 0 0"/>
      <mass value="0.00608891019"/>
      <inertia ixx="5.95925426e-07" ixy="0" ixz="0" iyy="5.95925426e-07" iyz="0" izz="1.68960931e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0158741432" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00744969273" length="0.0317482865"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0158741432" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00744969273" length="0.0317482865"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0482774081" rpy="0 0 0"/>
    <axis xyz="0.995451408 -0.0424170174 -0.085307035"/>
    <limit lower="-0.208891129" upper="1.33781578" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.0101578915" rpy="0 0 0"/>
      <mass value="0.00336991339"/>
      <inertia ixx="1.56344743e-07" ixy="0" ixz="0" iyy="1.56344743e-07" iyz="0" izz="8.08781784e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0101578915" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00692821424" length="0.0203157829"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0101578915" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00692821424" length="0.0203157829"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0317482865" rpy="0 0 0"/>
    <axis xyz="0.998021868 -0.0624549917 0.00719199905"/>
    <limit lower="-0.187455849" upper="1.60200506" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00692821424" rpy="0 0 0"/>
      <mass value="0.00153230501"/>
      <inertia ixx="2.94203496e-08" ixy="0" ixz="0" iyy="2.94203496e-08" iyz="0" izz="2.94203496e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00692821424" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00692821424"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00692821424" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00692821424"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j3_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0272439972" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0239399049" rpy="0 0 0"/>
      <mass value="0.0238071904"/>
      <inertia ixx="5.40448786e-06" ixy="0" ixz="0" iyy="5.40448786e-06" iyz="0" izz="1.71273953e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0239399049" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0119951749" length="0.0478798098"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0239399049" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0119951749" length="0.0478798098"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0294218809 -0.0312766558 0.0294033936" rpy="0 1.01094752 0"/>
    <axis xyz="0.626415393 -0.776444488 -0.0688310432"/>
    <limit lower="-0.292487257" upper="1.49219023" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0113778099" rpy="0 0 0"/>
      <mass value="0.0102115486"/>
      <inertia ixx="7.72150302e-07" ixy="0" ixz="0" iyy="7.72150302e-07" iyz="0" izz="6.63012926e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0113778099" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0113954162" length="0.0227556198"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0113778099" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0113954162" length="0.0227556198"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0478798098" rpy="0 0 0"/>
    <axis xyz="0.755098257 -0.655319223 -0.0195790067"/>
    <limit lower="-0.216148317" upper="1.85236917" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.0110693596" rpy="0 0 0"/>
      <mass value="0.00896608066"/>
      <inertia ixx="6.28900832e-07" ixy="0" ixz="0" iyy="6.28900832e-07" iyz="0" izz="5.25388107e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0110693596" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0108256454" length="0.0221387192"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0110693596" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0108256454" length="0.0221387192"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0227556198" rpy="0 0 0"/>
    <axis xyz="0.762200017 -0.646990015 -0.0213320005"/>
    <limit lower="-0.334909521" upper="1.5858346" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j4_link">
    <inertial>
      <origin xyz="0 0 0.00443570038" rpy="0 0 0"/>
      <mass value="0.00324257149"/>
      <inertia ixx="1.07006514e-07" ixy="0" ixz="0" iyy="1.07006514e-07" iyz="0" izz="1.71480352e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00443570038" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0102843631" length="0.00887140077"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00443570038" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0102843631" length="0.00887140077"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j4" type="revolute">
    <parent link="thumb_j3_link"/>
    <child link="thumb_j4_link"/>
    <origin xyz="0 0 0.0221387192" rpy="0 0 0"/>
    <axis xyz="0.118239999 -0.992880991 0.0143749999"/>
    <limit lower="-0.217184429" upper="1.32683124" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00591426718" rpy="0 0 0"/>
      <mass value="0.000953200177"/>
      <inertia ixx="1.33366264e-08" ixy="0" ixz="0" iyy="1.33366264e-08" iyz="0" izz="1.33366264e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00591426718" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00591426718"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00591426718" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00591426718"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j4_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0147856679" rpy="0 0 0"/>
  </joint>
</robot>
