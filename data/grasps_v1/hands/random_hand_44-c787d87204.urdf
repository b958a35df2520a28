<?xml version="1.0"?>
<robot name="random_hand_44">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0171085349" rpy="0 0 0"/>
      <mass value="0.0625331727"/>
      <inertia ixx="1.43687201e-05" ixy="0" ixz="0" iyy="1.43687201e-05" iyz="0" izz="1.65350517e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0171085349" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0229965425" length="0.0342170698"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0171085349" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0229965425" length="0.0342170698"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0414528269" rpy="0 0 0"/>
      <mass value="0.250938478"/>
      <inertia ixx="0.000156695666" ixy="0" ixz="0" iyy="0.000399140203" iyz="0" izz="0.000268371312"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0414528269" rpy="0 0 0"/>
      <geometry>
        <box size="0.110515751 0.0248981024 0.0829056537"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0414528269" rpy="0 0 0"/>
      <geometry>
        <box size="0.110515751 0.0248981024 0.0829056537"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0487959275" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.246535329" upper="0.438177923" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0355504862" rpy="0 0 0"/>
      <mass value="0.0337631878"/>
      <inertia ixx="1.54383344e-05" ixy="0" ixz="0" iyy="1.54383344e-05" iyz="0" izz="2.42922316e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0355504862" rpy="0 0 0"/>
      <geometry>
        <box size="0.0207772282 0.0207772282 0.0711009725"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0355504862" rpy="0 0 0"/>
      <geometry>
        <box size="0.0207772282 0.0207772282 0.0711009725"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0425350663 0 0.0862872343" rpy="0 0.0022471607 0"/>
    <axis xyz="0.998223477 -0.0561160268 -0.0200220096"/>
    <limit lower="-0.00799593321" upper="1.39363758" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0194255366" rpy="0 0 0"/>
      <mass value="0.01595647"/>
      <inertia ixx="2.50354001e-06" ixy="0" ixz="0" iyy="2.50354001e-06" iyz="0" izz="9.9294841e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0194255366" rpy="0 0 0"/>
      <geometry>
        <box size="0.0193228222 0.0193228222 0.0388510731"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0194255366" rpy="0 0 0"/>
      <geometry>
        <box size="0.0193228222 0.0193228222 0.0388510731"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0711009725" rpy="0 0 0"/>
    <axis xyz="0.994383828 -0.103498982 0.0221079962"/>
    <limit lower="-0.0797437932" upper="1.51753357" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.0128312298" rpy="0 0 0"/>
      <mass value="0.00911586694"/>
      <inertia ixx="7.45594968e-07" ixy="0" ixz="0" iyy="7.45594968e-07" iyz="0" izz="4.90629593e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0128312298" rpy="0 0 0"/>
      <geometry>
        <box size="0.0179702246 0.0179702246 0.0256624596"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0128312298" rpy="0 0 0"/>
      <geometry>
        <box size="0.0179702246 0.0179702246 0.0256624596"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0388510731" rpy="0 0 0"/>
    <axis xyz="0.999036888 -0.0173459981 0.0403039955"/>
    <limit lower="-0.166927638" upper="1.27993686" effort="5" velocity="3"/>
  </joint>
  <link name="index_j4_link">
    <inertial>
      <origin xyz="0 0 0.00682840717" rpy="0 0 0"/>
      <mass value="0.00419580214"/>
      <inertia ixx="1.62870496e-07" ixy="0" ixz="0" iyy="1.62870496e-07" iyz="0" izz="1.95315478e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00682840717" rpy="0 0 0"/>
      <geometry>
        <box size="0.0167123089 0.0167123089 0.0136568143"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00682840717" rpy="0 0 0"/>
      <geometry>
        <box size="0.0167123089 0.0167123089 0.0136568143"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j4" type="revolute">
    <parent link="index_j3_link"/>
    <child link="index_j4_link"/>
    <origin xyz="0 0 0.0256624596" rpy="0 0 0"/>
    <axis xyz="0.992615701 -0.0617819814 -0.104388969"/>
    <limit lower="-0.277953992" upper="1.88456369" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00835615446" rpy="0 0 0"/>
      <mass value="0.002688442"/>
      <inertia ixx="7.50885264e-08" ixy="0" ixz="0" iyy="7.50885264e-08" iyz="0" izz="7.50885264e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00835615446" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00835615446"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00835615446" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00835615446"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j4_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0220129688" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0354491652" rpy="0 0 0"/>
      <mass value="0.0317131852"/>
      <inertia ixx="1.43587108e-05" ixy="0" ixz="0" iyy="1.43587108e-05" iyz="0" izz="2.14931359e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0354491652" rpy="0 0 0"/>
      <geometry>
        <box size="0.0201653417 0.0201653417 0.0708983303"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0354491652" rpy="0 0 0"/>
      <geometry>
        <box size="0.0201653417 0.0201653417 0.0708983303"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="0.0143655723 0 0.0858029104" rpy="0 0.000758944381 0"/>
    <axis xyz="0.998629898 -0.0406459959 0.0329579966"/>
    <limit lower="-0.106094869" upper="1.46818948" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0152072828" rpy="0 0 0"/>
      <mass value="0.0117666103"/>
      <inertia ixx="1.25191792e-06" ixy="0" ixz="0" iyy="1.25191792e-06" iyz="0" izz="6.8972694e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0152072828" rpy="0 0 0"/>
      <geometry>
        <box size="0.0187537678 0.0187537678 0.0304145655"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0152072828" rpy="0 0 0"/>
      <geometry>
        <box size="0.0187537678 0.0187537678 0.0304145655"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0708983303" rpy="0 0 0"/>
    <axis xyz="0.996126078 0.0504860039 -0.0720000056"/>
    <limit lower="-0.237871935" upper="1.49662453" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.0093768839" rpy="0 0 0"/>
      <mass value="0.00379889168"/>
      <inertia ixx="1.33608466e-07" ixy="0" ixz="0" iyy="1.33608466e-07" iyz="0" izz="1.33608466e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0093768839" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0093768839"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0093768839" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0093768839"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0397914494" rpy="0 0 0"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0328876803" rpy="0 0 0"/>
      <mass value="0.0401249219"/>
      <inertia ixx="1.63207133e-05" ixy="0" ixz="0" iyy="1.63207133e-05" iyz="0" izz="3.70869593e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0328876803" rpy="0 0 0"/>
      <geometry>
        <box size="0.0235493616 0.0235493616 0.0657753605"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0328876803" rpy="0 0 0"/>
      <geometry>
        <box size="0.0235493616 0.0235493616 0.0657753605"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="palm"/>
    <child link="ring_j1_link"/>
    <origin xyz="-0.0151255229 0 0.0856795229" rpy="0 -0.000799093162 0"/>
    <axis xyz="0.99997575 0.000265999934 -0.00695899826"/>
    <limit lower="-0.203641632" upper="1.62116144" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.0129893307" rpy="0 0 0"/>
      <mass value="0.0137067228"/>
      <inertia ixx="1.31874727e-06" ixy="0" ixz="0" iyy="1.31874727e-06" iyz="0" izz="1.09573758e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0129893307" rpy="0 0 0"/>
      <geometry>
        <box size="0.0219009063 0.0219009063 0.0259786614"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0129893307" rpy="0 0 0"/>
      <geometry>
        <box size="0.0219009063 0.0219009063 0.0259786614"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0657753605" rpy="0 0 0"/>
    <axis xyz="0.999451281 0.00878800247 0.031936009"/>
    <limit lower="-0.271253187" upper="1.23317358" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.0109504532" rpy="0 0 0"/>
      <mass value="0.00605030921"/>
      <inertia ixx="2.90202898e-07" ixy="0" ixz="0" iyy="2.90202898e-07" iyz="0" izz="2.90202898e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0109504532" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0109504532"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0109504532" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0109504532"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j2_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0369291146" rpy="0 0 0"/>
  </joint>
  <link name="pinky_j1_link">
    <inertial>
      <origin xyz="0 0 0.0222603925" rpy="0 0 0"/>
      <mass value="0.0160688427"/>
      <inertia ixx="3.09354357e-06" ixy="0" ixz="0" iyy="3.09354357e-06" iyz="0" izz="8.78744158e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0222603925" rpy="0 0 0"/>
      <geometry>
        <box size="0.0181140078 0.0181140078 0.044520785"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0222603925" rpy="0 0 0"/>
      <geometry>
        <box size="0.0181140078 0.0181140078 0.044520785"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j1" type="revolute">
    <parent link="palm"/>
    <child link="pinky_j1_link"/>
    <origin xyz="-0.0425350663 0 0.085640937" rpy="0 -0.0022471607 0"/>
    <axis xyz="0.998180117 -0.0581830068 -0.0158490019"/>
    <limit lower="-0.158552061" upper="1.87325496" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j2_link">
    <inertial>
      <origin xyz="0 0 0.0180028683" rpy="0 0 0"/>
      <mass value="0.0112398207"/>
      <inertia ixx="1.48009865e-06" ixy="0" ixz="0" iyy="1.48009865e-06" iyz="0" izz="5.31622228e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0180028683" rpy="0 0 0"/>
      <geometry>
        <box size="0.0168460273 0.0168460273 0.0360057366"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0180028683" rpy="0 0 0"/>
      <geometry>
        <box size="0.0168460273 0.0168460273 0.0360057366"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j2" type="revolute">
    <parent link="pinky_j1_link"/>
    <child link="pinky_j2_link"/>
    <origin xyz="0 0 0.044520785" rpy="0 0 0"/>
    <axis xyz="0.99973103 -0.0175130005 -0.0152040005"/>
    <limit lower="-0.1855111" upper="1.70187017" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_tip">
    <inertial>
      <origin xyz="0 0 -0.00842301363" rpy="0 0 0"/>
      <mass value="0.00275349191"/>
      <inertia ixx="7.8140971e-08" ixy="0" ixz="0" iyy="7.8140971e-08" iyz="0" izz="7.8140971e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00842301363" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00842301363"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00842301363" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00842301363"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_tip_joint" type="fixed">
    <parent link="pinky_j2_link"/>
    <child link="pinky_tip"/>
    <origin xyz="0 0 0.0444287502" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0258582937" rpy="0 0 0"/>
      <mass value="0.0173489987"/>
      <inertia ixx="4.30771552e-06" ixy="0" ixz="0" iyy="4.30771552e-06" iyz="0" izz="8.81810031e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0258582937" rpy="0 0 0"/>
      <geometry>
        <box size="0.0174632847 0.0174632847 0.0517165875"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0258582937" rpy="0 0 0"/>
      <geometry>
        <box size="0.0174632847 0.0174632847 0.0517165875"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0498455708 -0.0246865078 0.0288943648" rpy="0 1.04190258 0"/>
    <axis xyz="0.9926577 -0.120948963 0.00142799957"/>
    <limit lower="-0.103567333" upper="1.42812482" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0224504429" rpy="0 0 0"/>
      <mass value="0.0135939815"/>
      <inertia ixx="2.59568199e-06" ixy="0" ixz="0" iyy="2.59568199e-06" iyz="0" izz="6.23583341e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0224504429" rpy="0 0 0"/>
      <geometry>
        <box size="0.0165901205 0.0165901205 0.0449008857"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0224504429" rpy="0 0 0"/>
      <geometry>
        <box size="0.0165901205 0.0165901205 0.0449008857"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0517165875" rpy="0 0 0"/>
    <axis xyz="0.969601199 -0.237293049 0.0597120122"/>
    <limit lower="-0.137899377" upper="1.77755798" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.0126895511" rpy="0 0 0"/>
      <mass value="0.00693450128"/>
      <inertia ixx="5.15751107e-07" ixy="0" ixz="0" iyy="5.15751107e-07" iyz="0" izz="2.87084849e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0126895511" rpy="0 0 0"/>
      <geometry>
        <box size="0.0157606145 0.0157606145 0.0253791023"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0126895511" rpy="0 0 0"/>
      <geometry>
        <box size="0.0157606145 0.0157606145 0.0253791023"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0449008857" rpy="0 0 0"/>
    <axis xyz="0.764362301 -0.644773254 0.00421000166"/>
    <limit lower="-0.151993065" upper="1.53254449" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00788030723" rpy="0 0 0"/>
      <mass value="0.00225481411"/>
      <inertia ixx="5.6008899e-08" ixy="0" ixz="0" iyy="5.6008899e-08" iyz="0" izz="5.6008899e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00788030723" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00788030723"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00788030723" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00788030723"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0332594095" rpy="0 0 0"/>
  </joint>
</robot>
