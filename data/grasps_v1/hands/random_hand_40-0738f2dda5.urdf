<?xml version="1.0"?>
<robot name="random_hand_40">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0296349694" rpy="0 0 0"/>
      <mass value="0.23513529"/>
      <inertia ixx="0.000136318055" ixy="0" ixz="0" iyy="0.000136318055" iyz="0" izz="0.000134967311"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0296349694" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0338821054" length="0.0592699389"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0296349694" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0338821054" length="0.0592699389"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0123577851" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0123577851" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0123577851" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.0719336802" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.638533818" upper="0.199261221" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0523353739" rpy="0 0 0"/>
      <mass value="0.377887953"/>
      <inertia ixx="0.000381440929" ixy="0" ixz="0" iyy="0.000638228693" iyz="0" izz="0.000329648395"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0523353739" rpy="0 0 0"/>
      <geometry>
        <box size="0.0964949248 0.0340126573 0.104670748"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0523353739" rpy="0 0 0"/>
      <geometry>
        <box size="0.0964949248 0.0340126573 0.104670748"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0247155702" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.202078701" upper="0.437117137" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0220211945" rpy="0 0 0"/>
      <mass value="0.0133866652"/>
      <inertia ixx="2.45823358e-06" ixy="0" ixz="0" iyy="2.45823358e-06" iyz="0" izz="5.88709957e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0220211945" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00937841589" length="0.044042389"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0220211945" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00937841589" length="0.044042389"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.107219793" rpy="0 0 0"/>
    <axis xyz="0.99624923 -0.073875017 0.0450550104"/>
    <limit lower="-0.0783139529" upper="1.75806893" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.00993068999" rpy="0 0 0"/>
      <mass value="0.0052212784"/>
      <inertia ixx="2.70936677e-07" ixy="0" ixz="0" iyy="2.70936677e-07" iyz="0" izz="1.98596563e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00993068999" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00872192678" length="0.01986138"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00993068999" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00872192678" length="0.01986138"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.044042389" rpy="0 0 0"/>
    <axis xyz="0.999960459 -0.00888800408 0.000288000132"/>
    <limit lower="-0.160172239" upper="1.46608682" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00484219254" rpy="0 0 0"/>
      <mass value="0.00220193947"/>
      <inertia ixx="5.34284741e-08" ixy="0" ixz="0" iyy="5.34284741e-08" iyz="0" izz="7.243795e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00484219254" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0081113919" length="0.00968438508"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00484219254" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0081113919" length="0.00968438508"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.01986138" rpy="0 0 0"/>
    <axis xyz="0.999344573 0.0230569901 -0.0279069881"/>
    <limit lower="-0.255743922" upper="1.49303194" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00645625672" rpy="0 0 0"/>
      <mass value="0.00124000566"/>
      <inertia ixx="2.06749867e-08" ixy="0" ixz="0" iyy="2.06749867e-08" iyz="0" izz="2.06749867e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00645625672" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00645625672"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00645625672" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00645625672"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j3_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0161406418" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0046776916"/>
      <inertia ixx="1.88998535e-07" ixy="0" ixz="0" iyy="1.88998535e-07" iyz="0" izz="1.88998535e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0100504019"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0100504019"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0446002588 -0.0293923455 0.0272845958" rpy="0 0.658472369 0"/>
    <axis xyz="-0.000133999994 0.000256999989 -0.999999958"/>
    <limit lower="-0.660772634" upper="0.660772634" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0214595557" rpy="0 0 0"/>
      <mass value="0.0079651296"/>
      <inertia ixx="5.46744346e-07" ixy="0" ixz="0" iyy="5.46744346e-07" iyz="0" izz="4.02281176e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0214595557" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0100504019" length="0.0228183075"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0214595557" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0100504019" length="0.0228183075"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.914873758 -0.403736893 0.00158999958"/>
    <limit lower="-0.331261888" upper="1.53621438" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0115325022" rpy="0 0 0"/>
      <mass value="0.00726624726"/>
      <inertia ixx="4.87735084e-07" ixy="0" ixz="0" iyy="4.87735084e-07" iyz="0" izz="3.31202989e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0115325022" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00954788184" length="0.0230650045"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0115325022" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00954788184" length="0.0230650045"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0328687094" rpy="0 0 0"/>
    <axis xyz="0.826722047 -0.562570032 0.00675400038"/>
    <limit lower="-0.0231426927" upper="1.59994469" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.00561508949" rpy="0 0 0"/>
      <mass value="0.00319293823"/>
      <inertia ixx="9.92307102e-08" ixy="0" ixz="0" iyy="9.92307102e-08" iyz="0" izz="1.31347498e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00561508949" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00907048775" length="0.011230179"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00561508949" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00907048775" length="0.011230179"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0230650045" rpy="0 0 0"/>
    <axis xyz="0.611948104 -0.789748134 -0.0426310072"/>
    <limit lower="-0.105519318" upper="1.81777378" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00748678598" rpy="0 0 0"/>
      <mass value="0.00193360406"/>
      <inertia ixx="4.33529224e-08" ixy="0" ixz="0" iyy="4.33529224e-08" iyz="0" izz="4.33529224e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00748678598" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00748678598"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00748678598" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00748678598"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.018716965" rpy="0 0 0"/>
  </joint>
</robot>
