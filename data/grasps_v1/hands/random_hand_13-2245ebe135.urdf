<?xml version="1.0"?>
<robot name="random_hand_13">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0222800097" rpy="0 0 0"/>
      <mass value="0.06455127"/>
      <inertia ixx="1.74459627e-05" ixy="0" ixz="0" iyy="1.74459627e-05" iyz="0" izz="1.35298087e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0222800097" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0204742702" length="0.0445600194"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0222800097" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0204742702" length="0.0445600194"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0563825629" rpy="0 0 0"/>
      <mass value="0.424434674"/>
      <inertia ixx="0.000485497109" ixy="0" ixz="0" iyy="0.000859590829" iyz="0" izz="0.000445571254"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0563825629" rpy="0 0 0"/>
      <geometry>
        <box size="0.107643643 0.0317873978 0.112765126"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0563825629" rpy="0 0 0"/>
      <geometry>
        <box size="0.107643643 0.0317873978 0.112765126"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0522985542" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.643015984" upper="0.464235583" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00710324645"/>
      <inertia ixx="3.79169969e-07" ixy="0" ixz="0" iyy="3.79169969e-07" iyz="0" izz="3.79169969e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0115520359"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0115520359"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0395116506 0 0.125310278" rpy="0 0.0450088688 0"/>
    <axis xyz="0.00319800025 0.999804079 -0.0195340015"/>
    <limit lower="-0.510674462" upper="0.510674462" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0231774299" rpy="0 0 0"/>
      <mass value="0.01365235"/>
      <inertia ixx="1.2223373e-06" ixy="0" ixz="0" iyy="1.2223373e-06" iyz="0" izz="1.21459982e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0231774299" rpy="0 0 0"/>
      <geometry>
        <box size="0.0231040718 0.0231040718 0.0232507881"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0231774299" rpy="0 0 0"/>
      <geometry>
        <box size="0.0231040718 0.0231040718 0.0232507881"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.999886469 0.0114800054 0.00976000458"/>
    <limit lower="-0.0971854412" upper="1.58692669" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0168169236" rpy="0 0 0"/>
      <mass value="0.0170809562"/>
      <inertia ixx="2.26737975e-06" ixy="0" ixz="0" iyy="2.26737975e-06" iyz="0" izz="1.31432835e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0168169236" rpy="0 0 0"/>
      <geometry>
        <box size="0.0214867868 0.0214867868 0.0336338471"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0168169236" rpy="0 0 0"/>
      <geometry>
        <box size="0.0214867868 0.0214867868 0.0336338471"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0348028239" rpy="0 0 0"/>
    <axis xyz="0.991843223 -0.0499100112 0.117286026"/>
    <limit lower="-0.0145360882" upper="1.66176992" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00687416218" rpy="0 0 0"/>
      <mass value="0.00603880908"/>
      <inertia ixx="2.96065291e-07" ixy="0" ixz="0" iyy="2.96065291e-07" iyz="0" izz="4.01891567e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00687416218" rpy="0 0 0"/>
      <geometry>
        <box size="0.0199827117 0.0199827117 0.0137483244"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00687416218" rpy="0 0 0"/>
      <geometry>
        <box size="0.0199827117 0.0199827117 0.0137483244"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0336338471" rpy="0 0 0"/>
    <axis xyz="0.993669161 -0.101876017 -0.0473590077"/>
    <limit lower="-0.138397039" upper="1.7228555" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00916554957" rpy="0 0 0"/>
      <mass value="0.00354778118"/>
      <inertia ixx="1.19215806e-07" ixy="0" ixz="0" iyy="1.19215806e-07" iyz="0" izz="1.19215806e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00916554957" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00916554957"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00916554957" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00916554957"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j3_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0229138739" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0223857189" rpy="0 0 0"/>
      <mass value="0.0280090848"/>
      <inertia ixx="6.00610568e-06" ixy="0" ixz="0" iyy="6.00610568e-06" iyz="0" izz="2.65492868e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0223857189" rpy="0 0 0"/>
      <geometry>
        <box size="0.0238480348 0.0238480348 0.0447714377"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0223857189" rpy="0 0 0"/>
      <geometry>
        <box size="0.0238480348 0.0238480348 0.0447714377"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="0.0126235576 0 0.116264604" rpy="0 0.0143798611 0"/>
    <axis xyz="0.99892868 -0.0412099868 0.0210529933"/>
    <limit lower="-0.293792356" upper="1.59162517" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0177624389" rpy="0 0 0"/>
      <mass value="0.0192219023"/>
      <inertia ixx="2.80945794e-06" ixy="0" ixz="0" iyy="2.80945794e-06" iyz="0" izz="1.57585482e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0177624389" rpy="0 0 0"/>
      <geometry>
        <box size="0.0221786723 0.0221786723 0.0355248778"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0177624389" rpy="0 0 0"/>
      <geometry>
        <box size="0.0221786723 0.0221786723 0.0355248778"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0447714377" rpy="0 0 0"/>
    <axis xyz="0.999549134 0.029975004 0.00174000023"/>
    <limit lower="-0.0128137603" upper="1.23816037" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.00917715409" rpy="0 0 0"/>
      <mass value="0.00858949617"/>
      <inertia ixx="5.45661575e-07" ixy="0" ixz="0" iyy="5.45661575e-07" iyz="0" izz="6.09050671e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00917715409" rpy="0 0 0"/>
      <geometry>
        <box size="0.0206261653 0.0206261653 0.0183543082"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00917715409" rpy="0 0 0"/>
      <geometry>
        <box size="0.0206261653 0.0206261653 0.0183543082"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0355248778" rpy="0 0 0"/>
    <axis xyz="0.995601086 0.0916480079 -0.0194710017"/>
    <limit lower="-0.0730434831" upper="1.31306518" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.0103130826" rpy="0 0 0"/>
      <mass value="0.0050541344"/>
      <inertia ixx="2.15022433e-07" ixy="0" ixz="0" iyy="2.15022433e-07" iyz="0" izz="2.15022433e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0103130826" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0103130826"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0103130826" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0103130826"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j3_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0286673908" rpy="0 0 0"/>
  </joint>
  <link name="ring_j0_link">
    <inertial>
      <origin xyz="0 0 0.0041861864" rpy="0 0 0"/>
      <mass value="0.00261884126"/>
      <inertia ixx="7.73553877e-08" ixy="0" ixz="0" iyy="7.73553877e-08" iyz="0" izz="1.24115452e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0041861864" rpy="0 0 0"/>
      <geometry>
        <box size="0.016862966 0.016862966 0.0083723728"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0041861864" rpy="0 0 0"/>
      <geometry>
        <box size="0.016862966 0.016862966 0.0083723728"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j0" type="revolute">
    <parent link="palm"/>
    <child link="ring_j0_link"/>
    <origin xyz="-0.0129233431 0 0.114667937" rpy="0 -0.0147213554 0"/>
    <axis xyz="0.0310879967 0.996491893 -0.0777009916"/>
    <limit lower="-0.32126289" upper="0.32126289" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0237031866" rpy="0 0 0"/>
      <mass value="0.0148285043"/>
      <inertia ixx="3.12847316e-06" ixy="0" ixz="0" iyy="3.12847316e-06" iyz="0" izz="7.02771317e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0237031866" rpy="0 0 0"/>
      <geometry>
        <box size="0.016862966 0.016862966 0.0474063732"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0237031866" rpy="0 0 0"/>
      <geometry>
        <box size="0.016862966 0.016862966 0.0474063732"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_j0_link"/>
    <child link="ring_j1_link"/>
    <origin xyz="0 0 0.0083723728" rpy="0 0 0"/>
    <axis xyz="0.989307276 0.0243210068 0.14380404"/>
    <limit lower="-0.0667677589" upper="1.55488541" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.00968547775" rpy="0 0 0"/>
      <mass value="0.0052405583"/>
      <inertia ixx="2.71275996e-07" ixy="0" ixz="0" iyy="2.71275996e-07" iyz="0" izz="2.14812789e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00968547775" rpy="0 0 0"/>
      <geometry>
        <box size="0.0156825584 0.0156825584 0.0193709555"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00968547775" rpy="0 0 0"/>
      <geometry>
        <box size="0.0156825584 0.0156825584 0.0193709555"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0474063732" rpy="0 0 0"/>
    <axis xyz="0.996426006 0.000185000001 -0.0844700005"/>
    <limit lower="-0.0946517711" upper="1.71613999" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00784127921" rpy="0 0 0"/>
      <mass value="0.00222147817"/>
      <inertia ixx="5.46356202e-08" ixy="0" ixz="0" iyy="5.46356202e-08" iyz="0" izz="5.46356202e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00784127921" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00784127921"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00784127921" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00784127921"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j2_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0272122347" rpy="0 0 0"/>
  </joint>
  <link name="pinky_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00624776551"/>
      <inertia ixx="3.06158976e-07" ixy="0" ixz="0" iyy="3.06158976e-07" iyz="0" izz="3.06158976e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0110683056"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0110683056"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j0" type="revolute">
    <parent link="palm"/>
    <child link="pinky_j0_link"/>
    <origin xyz="-0.0395116506 0 0.1268861" rpy="0 -0.0450088688 0"/>
    <axis xyz="0.017252996 0.999798769 0.0102349976"/>
    <limit lower="-0.392801334" upper="0.392801334" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j1_link">
    <inertial>
      <origin xyz="0 0 0.0294542552" rpy="0 0 0"/>
      <mass value="0.0198212492"/>
      <inertia ixx="3.04289561e-06" ixy="0" ixz="0" iyy="3.04289561e-06" iyz="0" izz="1.61883299e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0294542552" rpy="0 0 0"/>
      <geometry>
        <box size="0.0221366112 0.0221366112 0.0367718992"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0294542552" rpy="0 0 0"/>
      <geometry>
        <box size="0.0221366112 0.0221366112 0.0367718992"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j1" type="revolute">
    <parent link="pinky_j0_link"/>
    <child link="pinky_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.999973219 0.0018420004 -0.00708300155"/>
    <limit lower="-0.250670165" upper="1.69632839" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j2_link">
    <inertial>
      <origin xyz="0 0 0.0170093084" rpy="0 0 0"/>
      <mass value="0.0158597928"/>
      <inertia ixx="2.08965042e-06" ixy="0" ixz="0" iyy="2.08965042e-06" iyz="0" izz="1.12030025e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0170093084" rpy="0 0 0"/>
      <geometry>
        <box size="0.0205870484 0.0205870484 0.0340186168"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0170093084" rpy="0 0 0"/>
      <geometry>
        <box size="0.0205870484 0.0205870484 0.0340186168"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j2" type="revolute">
    <parent link="pinky_j1_link"/>
    <child link="pinky_j2_link"/>
    <origin xyz="0 0 0.0478402048" rpy="0 0 0"/>
    <axis xyz="0.998512567 -0.00970699579 0.0536509767"/>
    <limit lower="-0.240343039" upper="1.45032946" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j3_link">
    <inertial>
      <origin xyz="0 0 0.00609495489" rpy="0 0 0"/>
      <mass value="0.0049152685"/>
      <inertia ixx="2.11013089e-07" ixy="0" ixz="0" iyy="2.11013089e-07" iyz="0" izz="3.00296359e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00609495489" rpy="0 0 0"/>
      <geometry>
        <box size="0.0191459551 0.0191459551 0.0121899098"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00609495489" rpy="0 0 0"/>
      <geometry>
        <box size="0.0191459551 0.0191459551 0.0121899098"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j3" type="revolute">
    <parent link="pinky_j2_link"/>
    <child link="pinky_j3_link"/>
    <origin xyz="0 0 0.0340186168" rpy="0 0 0"/>
    <axis xyz="0.995291745 -0.0920279764 -0.0304169922"/>
    <limit lower="-0.163400766" upper="1.38177548" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_tip">
    <inertial>
      <origin xyz="0 0 -0.00812660652" rpy="0 0 0"/>
      <mass value="0.00247291388"/>
      <inertia ixx="6.53262077e-08" ixy="0" ixz="0" iyy="6.53262077e-08" iyz="0" izz="6.53262077e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00812660652" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00812660652"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00812660652" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00812660652"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_tip_joint" type="fixed">
    <parent link="pinky_j3_link"/>
    <child link="pinky_tip"/>
    <origin xyz="0 0 0.0203165163" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0227648989" rpy="0 0 0"/>
      <mass value="0.0222703522"/>
      <inertia ixx="4.67238178e-06" ixy="0" ixz="0" iyy="4.67238178e-06" iyz="0" izz="1.65049614e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0227648989" rpy="0 0 0"/>
      <geometry>
        <box size="0.0210872205 0.0210872205 0.0455297978"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0227648989" rpy="0 0 0"/>
      <geometry>
        <box size="0.0210872205 0.0210872205 0.0455297978"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0497577284 -0.0303161323 0.0348697849" rpy="0 0.849605088 0"/>
    <axis xyz="0.00750699701 -0.996482603 0.0834629668"/>
    <limit lower="-0.287157425" upper="1.72563369" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.00850370046" rpy="0 0 0"/>
      <mass value="0.0075078662"/>
      <inertia ixx="4.32057144e-07" ixy="0" ixz="0" iyy="4.32057144e-07" iyz="0" izz="5.02170461e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00850370046" rpy="0 0 0"/>
      <geometry>
        <box size="0.0200328595 0.0200328595 0.0170074009"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00850370046" rpy="0 0 0"/>
      <geometry>
        <box size="0.0200328595 0.0200328595 0.0170074009"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0455297978" rpy="0 0 0"/>
    <axis xyz="0.0681529691 -0.997590547 0.0129719941"/>
    <limit lower="-0.203125208" upper="1.38048813" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.0100164297" rpy="0 0 0"/>
      <mass value="0.0046304174"/>
      <inertia ixx="1.85825808e-07" ixy="0" ixz="0" iyy="1.85825808e-07" iyz="0" izz="1.85825808e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0100164297" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0100164297"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0100164297" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0100164297"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0270238307" rpy="0 0 0"/>
  </joint>
</robot>
