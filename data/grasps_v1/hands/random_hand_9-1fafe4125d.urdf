<?xml version="1.0"?>
<robot name="random_hand_9">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.034959742" rpy="0 0 0"/>
      <mass value="0.138938059"/>
      <inertia ixx="7.65755299e-05" ixy="0" ixz="0" iyy="7.65755299e-05" iyz="0" izz="3.99458519e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.034959742" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0239795058" length="0.069919484"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.034959742" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0239795058" length="0.069919484"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0119192812" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0119192812" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0119192812" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.0760953422" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.401439313" upper="0.469476525" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0421704302" rpy="0 0 0"/>
      <mass value="0.271328793"/>
      <inertia ixx="0.000178888024" ixy="0" ixz="0" iyy="0.000403108896" iyz="0" izz="0.000260319418"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0421704302" rpy="0 0 0"/>
      <geometry>
        <box size="0.10351246 0.0282535186 0.0843408605"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0421704302" rpy="0 0 0"/>
      <geometry>
        <box size="0.10351246 0.0282535186 0.0843408605"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0238385624" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.543357156" upper="0.32873353" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0016721944"/>
      <inertia ixx="3.40317072e-08" ixy="0" ixz="0" iyy="3.40317072e-08" iyz="0" izz="3.40317072e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00713293867"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00713293867"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0415268753 0 0.092592788" rpy="0 0.0944303577 0"/>
    <axis xyz="0.0108269957 0.999940599 0.0012549995"/>
    <limit lower="-0.513036366" upper="0.513036366" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0338277554" rpy="0 0 0"/>
      <mass value="0.00938720878"/>
      <inertia ixx="2.34921893e-06" ixy="0" ixz="0" iyy="2.34921893e-06" iyz="0" izz="2.38805025e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0338277554" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00713293867" length="0.0533896334"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0338277554" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00713293867" length="0.0533896334"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.999494995 -0.0134109999 -0.0288079998"/>
    <limit lower="-0.182794536" upper="1.75500052" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0157450225" rpy="0 0 0"/>
      <mass value="0.00478871198"/>
      <inertia ixx="4.48398309e-07" ixy="0" ixz="0" iyy="4.48398309e-07" iyz="0" izz="1.05363842e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0157450225" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00663363297" length="0.0314900451"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0157450225" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00663363297" length="0.0314900451"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0605225721" rpy="0 0 0"/>
    <axis xyz="0.990377948 -0.00541599972 0.138282993"/>
    <limit lower="-0.303528912" upper="1.35826883" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.0132268304" rpy="0 0 0"/>
      <mass value="0.00347934194"/>
      <inertia ixx="2.3600845e-07" ixy="0" ixz="0" iyy="2.3600845e-07" iyz="0" izz="6.62118756e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0132268304" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00616927866" length="0.0264536607"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0132268304" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00616927866" length="0.0264536607"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0314900451" rpy="0 0 0"/>
    <axis xyz="0.992021454 -0.0216110099 -0.124203057"/>
    <limit lower="-0.0240668914" upper="1.73395421" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00616927866" rpy="0 0 0"/>
      <mass value="0.00108189336"/>
      <inertia ixx="1.64707442e-08" ixy="0" ixz="0" iyy="1.64707442e-08" iyz="0" izz="1.64707442e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00616927866" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00616927866"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00616927866" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00616927866"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j3_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0326229394" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0.00783233629" rpy="0 0 0"/>
      <mass value="0.00456814052"/>
      <inertia ixx="1.89784533e-07" ixy="0" ixz="0" iyy="1.89784533e-07" iyz="0" izz="1.92745849e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00783233629" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00918624" length="0.0156646726"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00783233629" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00918624" length="0.0156646726"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="0.018498732 0 0.0854107339" rpy="0 0.042065334 0"/>
    <axis xyz="-0.015345996 0.99900374 0.0419049891"/>
    <limit lower="-0.267757125" upper="0.267757125" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0228444691" rpy="0 0 0"/>
      <mass value="0.0133238336"/>
      <inertia ixx="2.59885826e-06" ixy="0" ixz="0" iyy="2.59885826e-06" iyz="0" izz="5.62179208e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0228444691" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00918624" length="0.0456889383"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0228444691" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00918624" length="0.0456889383"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0.0156646726" rpy="0 0 0"/>
    <axis xyz="0.996422511 0.0835890428 -0.0124520064"/>
    <limit lower="-0.160975688" upper="1.63169351" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0188163179" rpy="0 0 0"/>
      <mass value="0.00949180195"/>
      <inertia ixx="1.29339584e-06" ixy="0" ixz="0" iyy="1.29339584e-06" iyz="0" izz="3.46385852e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0188163179" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0085432032" length="0.0376326358"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0188163179" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0085432032" length="0.0376326358"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0456889383" rpy="0 0 0"/>
    <axis xyz="0.99781081 0.0619779882 0.0230719956"/>
    <limit lower="-0.344866717" upper="1.46405386" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.0111632153" rpy="0 0 0"/>
      <mass value="0.00487045152"/>
      <inertia ixx="2.79177167e-07" ixy="0" ixz="0" iyy="2.79177167e-07" iyz="0" izz="1.53725742e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0111632153" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00794517898" length="0.0223264306"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0111632153" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00794517898" length="0.0223264306"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0376326358" rpy="0 0 0"/>
    <axis xyz="0.999526828 -0.0307569947 0.000356999939"/>
    <limit lower="-0.0731741658" upper="1.62400379" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00794517898" rpy="0 0 0"/>
      <mass value="0.00231095958"/>
      <inertia ixx="5.83525326e-08" ixy="0" ixz="0" iyy="5.83525326e-08" iyz="0" izz="5.83525326e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00794517898" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00794517898"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00794517898" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00794517898"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j3_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0302716096" rpy="0 0 0"/>
  </joint>
  <link name="ring_j0_link">
    <inertial>
      <origin xyz="0 0 0.00571013046" rpy="0 0 0"/>
      <mass value="0.00350554582"/>
      <inertia ixx="1.15945488e-07" ixy="0" ixz="0" iyy="1.15945488e-07" iyz="0" izz="1.55690716e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00571013046" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00942472163" length="0.0114202609"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00571013046" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00942472163" length="0.0114202609"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j0" type="revolute">
    <parent link="palm"/>
    <child link="ring_j0_link"/>
    <origin xyz="-0.0121669627 0 0.086567032" rpy="0 -0.0276671585 0"/>
    <axis xyz="0.0489449922 0.998765841 -0.00843699866"/>
    <limit lower="-0.427566894" upper="0.427566894" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0315496256" rpy="0 0 0"/>
      <mass value="0.0193688496"/>
      <inertia ixx="6.85655926e-06" ixy="0" ixz="0" iyy="6.85655926e-06" iyz="0" izz="8.60222693e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0315496256" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00942472163" length="0.0630992512"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0315496256" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00942472163" length="0.0630992512"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_j0_link"/>
    <child link="ring_j1_link"/>
    <origin xyz="0 0 0.0114202609" rpy="0 0 0"/>
    <axis xyz="0.992927041 -0.0559710023 0.104705004"/>
    <limit lower="-0.234139244" upper="1.71305075" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.019097781" rpy="0 0 0"/>
      <mass value="0.0101404779"/>
      <inertia ixx="1.42759014e-06" ixy="0" ixz="0" iyy="1.42759014e-06" iyz="0" izz="3.8952146e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.019097781" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00876499112" length="0.038195562"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.019097781" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00876499112" length="0.038195562"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0630992512" rpy="0 0 0"/>
    <axis xyz="0.997590159 0.0037990006 0.069278011"/>
    <limit lower="-0.0564591002" upper="1.4180736" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j3_link">
    <inertial>
      <origin xyz="0 0 0.010380933" rpy="0 0 0"/>
      <mass value="0.00476735835"/>
      <inertia ixx="2.50442478e-07" ixy="0" ixz="0" iyy="2.50442478e-07" iyz="0" izz="1.58385952e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.010380933" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00815144174" length="0.0207618659"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.010380933" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00815144174" length="0.0207618659"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_j2_link"/>
    <child link="ring_j3_link"/>
    <origin xyz="0 0 0.038195562" rpy="0 0 0"/>
    <axis xyz="0.989434399 0.127125051 0.0697050281"/>
    <limit lower="-0.281526165" upper="1.35213931" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00815144174" rpy="0 0 0"/>
      <mass value="0.00249565519"/>
      <inertia ixx="6.63305244e-08" ixy="0" ixz="0" iyy="6.63305244e-08" iyz="0" izz="6.63305244e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00815144174" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00815144174"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00815144174" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00815144174"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j3_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0289133077" rpy="0 0 0"/>
  </joint>
  <link name="pinky_j0_link">
    <inertial>
      <origin xyz="0 0 0.0068442717" rpy="0 0 0"/>
      <mass value="0.00253867129"/>
      <inertia ixx="7.37012202e-08" ixy="0" ixz="0" iyy="7.37012202e-08" iyz="0" izz="6.81213351e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0068442717" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00732577099" length="0.0136885434"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0068442717" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00732577099" length="0.0136885434"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j0" type="revolute">
    <parent link="palm"/>
    <child link="pinky_j0_link"/>
    <origin xyz="-0.0415268753 0 0.0859104272" rpy="0 -0.0944303577 0"/>
    <axis xyz="0.0424249998 0.998761995 -0.0259729999"/>
    <limit lower="-0.400160531" upper="0.400160531" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j1_link">
    <inertial>
      <origin xyz="0 0 0.0281584078" rpy="0 0 0"/>
      <mass value="0.0104444921"/>
      <inertia ixx="2.90059602e-06" ixy="0" ixz="0" iyy="2.90059602e-06" iyz="0" izz="2.80261863e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0281584078" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00732577099" length="0.0563168157"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0281584078" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00732577099" length="0.0563168157"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j1" type="revolute">
    <parent link="pinky_j0_link"/>
    <child link="pinky_j1_link"/>
    <origin xyz="0 0 0.0136885434" rpy="0 0 0"/>
    <axis xyz="0.990792662 -5.49999812e-05 -0.135387954"/>
    <limit lower="-0.174678115" upper="1.53837174" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j2_link">
    <inertial>
      <origin xyz="0 0 0.0179997853" rpy="0 0 0"/>
      <mass value="0.00577447429"/>
      <inertia ixx="6.90636096e-07" ixy="0" ixz="0" iyy="6.90636096e-07" iyz="0" izz="1.34015499e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0179997853" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00681296702" length="0.0359995706"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0179997853" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00681296702" length="0.0359995706"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j2" type="revolute">
    <parent link="pinky_j1_link"/>
    <child link="pinky_j2_link"/>
    <origin xyz="0 0 0.0563168157" rpy="0 0 0"/>
    <axis xyz="0.999226968 -0.0249369992 0.030390999"/>
    <limit lower="-0.15623351" upper="1.65418387" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j3_link">
    <inertial>
      <origin xyz="0 0 0.00992619351" rpy="0 0 0"/>
      <mass value="0.00275418914"/>
      <inertia ixx="1.18098302e-07" ixy="0" ixz="0" iyy="1.18098302e-07" iyz="0" izz="5.52843535e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00992619351" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00633605933" length="0.019852387"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00992619351" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00633605933" length="0.019852387"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j3" type="revolute">
    <parent link="pinky_j2_link"/>
    <child link="pinky_j3_link"/>
    <origin xyz="0 0 0.0359995706" rpy="0 0 0"/>
    <axis xyz="0.993950666 0.102489966 0.0394699867"/>
    <limit lower="-0.255649683" upper="1.76694692" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_tip">
    <inertial>
      <origin xyz="0 0 -0.00633605933" rpy="0 0 0"/>
      <mass value="0.00117203073"/>
      <inertia ixx="1.88207732e-08" ixy="0" ixz="0" iyy="1.88207732e-08" iyz="0" izz="1.88207732e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00633605933" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00633605933"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00633605933" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00633605933"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_tip_joint" type="fixed">
    <parent link="pinky_j3_link"/>
    <child link="pinky_tip"/>
    <origin xyz="0 0 0.0261884463" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00447362923"/>
      <inertia ixx="1.75457703e-07" ixy="0" ixz="0" iyy="1.75457703e-07" iyz="0" izz="1.75457703e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00990207544"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00990207544"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0513359735 -0.0260232291 0.0287503393" rpy="0 0.536526634 0"/>
    <axis xyz="-0.000527999934 0.0100979987 -0.999948875"/>
    <limit lower="-0.616334757" upper="0.616334757" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.03803122" rpy="0 0 0"/>
      <mass value="0.0190625739"/>
      <inertia ixx="5.49502264e-06" ixy="0" ixz="0" iyy="5.49502264e-06" iyz="0" izz="9.34553151e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03803122" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00990207544" length="0.0562582891"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.03803122" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00990207544" length="0.0562582891"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.795904044 -0.605274034 0.0134200007"/>
    <limit lower="-0.0188071468" upper="1.45458403" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.016829857" rpy="0 0 0"/>
      <mass value="0.0102932531"/>
      <inertia ixx="1.19954972e-06" ixy="0" ixz="0" iyy="1.19954972e-06" iyz="0" izz="4.55430727e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.016829857" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00940697167" length="0.033659714"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.016829857" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00940697167" length="0.033659714"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0661603645" rpy="0 0 0"/>
    <axis xyz="0.202164013 -0.979329061 0.00665600041"/>
    <limit lower="-0.0239024292" upper="1.82006468" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.00697531314" rpy="0 0 0"/>
      <mass value="0.00385019872"/>
      <inertia ixx="1.39316127e-07" ixy="0" ixz="0" iyy="1.39316127e-07" iyz="0" izz="1.53744657e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00697531314" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00893662309" length="0.0139506263"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00697531314" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00893662309" length="0.0139506263"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.033659714" rpy="0 0 0"/>
    <axis xyz="0.930690247 -0.364914097 -0.0255610068"/>
    <limit lower="-0.0328487346" upper="1.44811338" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00893662309" rpy="0 0 0"/>
      <mass value="0.00328852857"/>
      <inertia ixx="1.05053008e-07" ixy="0" ixz="0" iyy="1.05053008e-07" iyz="0" izz="1.05053008e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00893662309" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00893662309"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00893662309" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00893662309"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0228872494" rpy="0 0 0"/>
  </joint>
</robot>
