<?xml version="1.0"?>
<robot name="random_hand_35">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0213216616" rpy="0 0 0"/>
      <mass value="0.169096939"/>
      <inertia ixx="7.4133076e-05" ixy="0" ixz="0" iyy="7.4133076e-05" iyz="0" izz="9.70170122e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0213216616" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.033874358" length="0.0426433233"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0213216616" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.033874358" length="0.0426433233"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0153053582" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0153053582" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0153053582" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.0545337612" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.215252239" upper="0.38714332" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0464623889" rpy="0 0 0"/>
      <mass value="0.294452895"/>
      <inertia ixx="0.000240074641" ixy="0" ixz="0" iyy="0.000389116322" iyz="0" izz="0.000205423468"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0464623889" rpy="0 0 0"/>
      <geometry>
        <box size="0.084987388 0.0338951165 0.0929247778"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0464623889" rpy="0 0 0"/>
      <geometry>
        <box size="0.084987388 0.0338951165 0.0929247778"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0306107165" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.342992262" upper="0.449097913" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0214719755" rpy="0 0 0"/>
      <mass value="0.0230832985"/>
      <inertia ixx="4.48746799e-06" ixy="0" ixz="0" iyy="4.48746799e-06" iyz="0" izz="1.87996515e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0214719755" rpy="0 0 0"/>
      <geometry>
        <box size="0.0221055636 0.0221055636 0.042943951"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0214719755" rpy="0 0 0"/>
      <geometry>
        <box size="0.0221055636 0.0221055636 0.042943951"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0284349417 0 0.0930402639" rpy="0 0.035924707 0"/>
    <axis xyz="0.998565688 -0.0443459862 0.0299999906"/>
    <limit lower="-0.294048939" upper="1.48678921" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.00882868434" rpy="0 0 0"/>
      <mass value="0.00820895265"/>
      <inertia ixx="5.02402399e-07" ixy="0" ixz="0" iyy="5.02402399e-07" iyz="0" izz="5.78236604e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00882868434" rpy="0 0 0"/>
      <geometry>
        <box size="0.0205581741 0.0205581741 0.0176573687"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00882868434" rpy="0 0 0"/>
      <geometry>
        <box size="0.0205581741 0.0205581741 0.0176573687"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.042943951" rpy="0 0 0"/>
    <axis xyz="0.990262893 0.0198739979 -0.137783985"/>
    <limit lower="-0.0139502135" upper="1.35086037" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.0102790871" rpy="0 0 0"/>
      <mass value="0.00500431833"/>
      <inertia ixx="2.11501771e-07" ixy="0" ixz="0" iyy="2.11501771e-07" iyz="0" izz="2.11501771e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0102790871" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0102790871"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0102790871" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0102790871"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0279364557" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0.00456022448" rpy="0 0 0"/>
      <mass value="0.00532737119"/>
      <inertia ixx="2.72670061e-07" ixy="0" ixz="0" iyy="2.72670061e-07" iyz="0" izz="4.714827e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00456022448" rpy="0 0 0"/>
      <geometry>
        <box size="0.0230436902 0.0230436902 0.00912044897"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00456022448" rpy="0 0 0"/>
      <geometry>
        <box size="0.0230436902 0.0230436902 0.00912044897"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="0.00204653931 0 0.0983385738" rpy="0 0.00258559789 0"/>
    <axis xyz="0.0599869999 0.997018999 -0.0485249999"/>
    <limit lower="-0.339304614" upper="0.339304614" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0321806475" rpy="0 0 0"/>
      <mass value="0.0375942577"/>
      <inertia ixx="1.46410459e-05" ixy="0" ixz="0" iyy="1.46410459e-05" iyz="0" izz="3.32716485e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0321806475" rpy="0 0 0"/>
      <geometry>
        <box size="0.0230436902 0.0230436902 0.0643612951"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0321806475" rpy="0 0 0"/>
      <geometry>
        <box size="0.0230436902 0.0230436902 0.0643612951"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0.00912044897" rpy="0 0 0"/>
    <axis xyz="0.996004675 -0.0432949859 -0.0781039745"/>
    <limit lower="-0.138316666" upper="1.59370132" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0097294477" rpy="0 0 0"/>
      <mass value="0.00983061801"/>
      <inertia ixx="6.86439772e-07" ixy="0" ixz="0" iyy="6.86439772e-07" iyz="0" izz="7.52487903e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0097294477" rpy="0 0 0"/>
      <geometry>
        <box size="0.0214306319 0.0214306319 0.0194588954"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0097294477" rpy="0 0 0"/>
      <geometry>
        <box size="0.0214306319 0.0214306319 0.0194588954"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0643612951" rpy="0 0 0"/>
    <axis xyz="0.994467494 -0.104790947 0.00729799629"/>
    <limit lower="-0.28189697" upper="1.44245361" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.0107153159" rpy="0 0 0"/>
      <mass value="0.00566886658"/>
      <inertia ixx="2.60355159e-07" ixy="0" ixz="0" iyy="2.60355159e-07" iyz="0" izz="2.60355159e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0107153159" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0107153159"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0107153159" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0107153159"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0301742113" rpy="0 0 0"/>
  </joint>
  <link name="ring_j0_link">
    <inertial>
      <origin xyz="0 0 0.0048438839" rpy="0 0 0"/>
      <mass value="0.0052186416"/>
      <inertia ixx="2.53784805e-07" ixy="0" ixz="0" iyy="2.53784805e-07" iyz="0" izz="4.25938883e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0048438839" rpy="0 0 0"/>
      <geometry>
        <box size="0.0221294455 0.0221294455 0.00968776781"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0048438839" rpy="0 0 0"/>
      <geometry>
        <box size="0.0221294455 0.0221294455 0.00968776781"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j0" type="revolute">
    <parent link="palm"/>
    <child link="ring_j0_link"/>
    <origin xyz="-0.0284349417 0 0.0975385212" rpy="0 -0.035924707 0"/>
    <axis xyz="-0.0582779831 0.997459711 0.0409609881"/>
    <limit lower="-0.354940444" upper="0.354940444" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0295386647" rpy="0 0 0"/>
      <mass value="0.0318239882"/>
      <inertia ixx="1.05545402e-05" ixy="0" ixz="0" iyy="1.05545402e-05" iyz="0" izz="2.5974334e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0295386647" rpy="0 0 0"/>
      <geometry>
        <box size="0.0221294455 0.0221294455 0.0590773293"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0295386647" rpy="0 0 0"/>
      <geometry>
        <box size="0.0221294455 0.0221294455 0.0590773293"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_j0_link"/>
    <child link="ring_j1_link"/>
    <origin xyz="0 0 0.00968776781" rpy="0 0 0"/>
    <axis xyz="0.995874036 -0.082867003 0.0369860013"/>
    <limit lower="-0.274958047" upper="1.28178852" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.00999076274" rpy="0 0 0"/>
      <mass value="0.00930954143"/>
      <inertia ixx="6.3833476e-07" ixy="0" ixz="0" iyy="6.3833476e-07" iyz="0" izz="6.5717949e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00999076274" rpy="0 0 0"/>
      <geometry>
        <box size="0.0205803844 0.0205803844 0.0199815255"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00999076274" rpy="0 0 0"/>
      <geometry>
        <box size="0.0205803844 0.0205803844 0.0199815255"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0590773293" rpy="0 0 0"/>
    <axis xyz="0.998009375 -0.00619200233 -0.0627610236"/>
    <limit lower="-0.0612638073" upper="1.30665448" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.0102901922" rpy="0 0 0"/>
      <mass value="0.00502055526"/>
      <inertia ixx="2.12646733e-07" ixy="0" ixz="0" iyy="2.12646733e-07" iyz="0" izz="2.12646733e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0102901922" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0102901922"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0102901922" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0102901922"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j2_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0302717177" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0248312203" rpy="0 0 0"/>
      <mass value="0.026138441"/>
      <inertia ixx="6.41444458e-06" ixy="0" ixz="0" iyy="6.41444458e-06" iyz="0" izz="2.08443025e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0248312203" rpy="0 0 0"/>
      <geometry>
        <box size="0.0218740635 0.0218740635 0.0496624407"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0248312203" rpy="0 0 0"/>
      <geometry>
        <box size="0.0218740635 0.0218740635 0.0496624407"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0421221681 -0.0301015635 0.0276940404" rpy="0 0.666962775 0"/>
    <axis xyz="0.700240109 -0.713834111 0.0102300016"/>
    <limit lower="-0.239977724" upper="1.51310684" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.015937477" rpy="0 0 0"/>
      <mass value="0.0151407852"/>
      <inertia ixx="1.82678124e-06" ixy="0" ixz="0" iyy="1.82678124e-06" iyz="0" izz="1.08969083e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.015937477" rpy="0 0 0"/>
      <geometry>
        <box size="0.0207803603 0.0207803603 0.031874954"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.015937477" rpy="0 0 0"/>
      <geometry>
        <box size="0.0207803603 0.0207803603 0.031874954"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0496624407" rpy="0 0 0"/>
    <axis xyz="0.644644942 -0.764447932 0.00722899935"/>
    <limit lower="-0.00128621448" upper="1.42850077" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.0103901802" rpy="0 0 0"/>
      <mass value="0.00516833348"/>
      <inertia ixx="2.23180721e-07" ixy="0" ixz="0" iyy="2.23180721e-07" iyz="0" izz="2.23180721e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0103901802" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0103901802"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0103901802" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0103901802"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0422651341" rpy="0 0 0"/>
  </joint>
</robot>
