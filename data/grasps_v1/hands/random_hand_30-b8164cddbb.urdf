<?xml version="1.0"?>
<robot name="random_hand_30">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0232773086" rpy="0 0 0"/>
      <mass value="0.116178673"/>
      <inertia ixx="4.19574521e-05" ixy="0" ixz="0" iyy="4.19574521e-05" iyz="0" izz="4.1948604e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0232773086" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0268726532" length="0.0465546172"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0232773086" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0268726532" length="0.0465546172"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.045727675" rpy="0 0 0"/>
      <mass value="0.141327301"/>
      <inertia ixx="0.000103015975" ixy="0" ixz="0" iyy="0.000159203751" iyz="0" izz="6.52075598e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.045727675" rpy="0 0 0"/>
      <geometry>
        <box size="0.0717899402 0.0195686413 0.0914553499"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.045727675" rpy="0 0 0"/>
      <geometry>
        <box size="0.0717899402 0.0195686413 0.0914553499"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0578935024" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4813079" upper="0.480122998" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00296385524"/>
      <inertia ixx="8.83420436e-08" ixy="0" ixz="0" iyy="8.83420436e-08" iyz="0" izz="8.83420436e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00863227428"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00863227428"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0 0 0.102664067" rpy="0 0 0"/>
    <axis xyz="0.00135200007 0.999999052 -0.000261000014"/>
    <limit lower="-0.560927328" upper="0.560927328" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0308709536" rpy="0 0 0"/>
      <mass value="0.0114533362"/>
      <inertia ixx="2.10148094e-06" ixy="0" ixz="0" iyy="2.10148094e-06" iyz="0" izz="4.26729311e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0308709536" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00863227428" length="0.0444773586"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0308709536" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00863227428" length="0.0444773586"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.992603641 -0.117836957 -0.0291969894"/>
    <limit lower="-0.0121345426" upper="1.5040794" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0101210473" rpy="0 0 0"/>
      <mass value="0.00450831617"/>
      <inertia ixx="2.26576501e-07" ixy="0" ixz="0" iyy="2.26576501e-07" iyz="0" izz="1.45278293e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0101210473" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00802801508" length="0.0202420945"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0101210473" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00802801508" length="0.0202420945"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0531096329" rpy="0 0 0"/>
    <axis xyz="0.99683824 0.0727150175 0.0320320077"/>
    <limit lower="-0.238103922" upper="1.32814117" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00802801508" rpy="0 0 0"/>
      <mass value="0.00238399771"/>
      <inertia ixx="6.14585322e-08" ixy="0" ixz="0" iyy="6.14585322e-08" iyz="0" izz="6.14585322e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00802801508" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00802801508"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00802801508" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00802801508"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0282701096" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00402594777"/>
      <inertia ixx="1.47181318e-07" ixy="0" ixz="0" iyy="1.47181318e-07" iyz="0" izz="1.47181318e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0095600966"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0095600966"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0301718128 -0.0215805766 0.025774293" rpy="0 0.657469223 0"/>
    <axis xyz="-0.0264830054 -0.0761030155 -0.996748204"/>
    <limit lower="-0.583281828" upper="0.583281828" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0318814835" rpy="0 0 0"/>
      <mass value="0.0140999733"/>
      <inertia ixx="2.66391216e-06" ixy="0" ixz="0" iyy="2.66391216e-06" iyz="0" izz="6.4433668e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0318814835" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0095600966" length="0.0446427737"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0318814835" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0095600966" length="0.0446427737"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.951133591 -0.308565867 0.0114889951"/>
    <limit lower="-0.0363161351" upper="1.47381443" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0182219824" rpy="0 0 0"/>
      <mass value="0.0103881915"/>
      <inertia ixx="1.36398317e-06" ixy="0" ixz="0" iyy="1.36398317e-06" iyz="0" izz="4.28431825e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0182219824" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00908209177" length="0.0364439647"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0182219824" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00908209177" length="0.0364439647"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0542028703" rpy="0 0 0"/>
    <axis xyz="0.768664533 -0.636352613 -0.0648859606"/>
    <limit lower="-0.126306813" upper="1.36730941" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.00751526681" rpy="0 0 0"/>
      <mass value="0.00386665959"/>
      <inertia ixx="1.44755951e-07" ixy="0" ixz="0" iyy="1.44755951e-07" iyz="0" izz="1.43921251e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00751526681" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00862798718" length="0.0150305336"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00751526681" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00862798718" length="0.0150305336"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0364439647" rpy="0 0 0"/>
    <axis xyz="0.738766963 -0.666801967 -0.0979719951"/>
    <limit lower="-0.0138617247" upper="1.51887416" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00862798718" rpy="0 0 0"/>
      <mass value="0.00295944156"/>
      <inertia ixx="8.81228921e-08" ixy="0" ixz="0" iyy="8.81228921e-08" iyz="0" izz="8.81228921e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00862798718" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00862798718"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00862798718" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00862798718"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0236585208" rpy="0 0 0"/>
  </joint>
</robot>
