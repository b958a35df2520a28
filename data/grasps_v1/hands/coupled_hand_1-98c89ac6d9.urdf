<?xml version="1.0"?>
<robot name="coupled_hand_1">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand (coupled_hand) -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0339784804" rpy="0 0 0"/>
      <mass value="0.196804419"/>
      <inertia ixx="0.000116971222" ixy="0" ixz="0" iyy="0.000116971222" iyz="0" izz="8.24637707e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0339784804" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0289487069" length="0.0679569608"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0339784804" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0289487069" length="0.0679569608"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0502973993" rpy="0 0 0"/>
      <mass value="0.225698139"/>
      <inertia ixx="0.000203663557" ixy="0" ixz="0" iyy="0.000300665584" iyz="0" izz="0.000123677435"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0502973993" rpy="0 0 0"/>
      <geometry>
        <box size="0.0765936196 0.0266297552 0.100594799"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0502973993" rpy="0 0 0"/>
      <geometry>
        <box size="0.0765936196 0.0266297552 0.100594799"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0805171478" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.434958471" upper="0.241573699" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0216132916" rpy="0 0 0"/>
      <mass value="0.0126079724"/>
      <inertia ixx="2.2292397e-06" ixy="0" ixz="0" iyy="2.2292397e-06" iyz="0" izz="5.32067877e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0216132916" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00918704603" length="0.0432265831"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0216132916" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00918704603" length="0.0432265831"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.014012347 0 0.101770051" rpy="0 0.0156380038 0"/>
    <axis xyz="0.994021463 -0.108216942 -0.0145059922"/>
    <limit lower="-0.007465646" upper="1.51411635" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.00695325125" rpy="0 0 0"/>
      <mass value="0.00350815003"/>
      <inertia ixx="1.20559973e-07" ixy="0" ixz="0" iyy="1.20559973e-07" iyz="0" izz="1.28045949e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00695325125" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00854395281" length="0.0139065025"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00695325125" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00854395281" length="0.0139065025"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0432265831" rpy="0 0 0"/>
    <axis xyz="0.993428545 -0.0759039652 0.0856639608"/>
    <limit lower="-0.0999098243" upper="1.69655847" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00854395281" rpy="0 0 0"/>
      <mass value="0.00287380845"/>
      <inertia ixx="8.39142062e-08" ixy="0" ixz="0" iyy="8.39142062e-08" iyz="0" izz="8.39142062e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00854395281" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00854395281"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00854395281" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00854395281"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0224504553" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00750431608"/>
      <inertia ixx="4.15519101e-07" ixy="0" ixz="0" iyy="4.15519101e-07" iyz="0" izz="4.15519101e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0117654879"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0117654879"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="-0.014012347 0 0.11382084" rpy="0 -0.0156380038 0"/>
    <axis xyz="0.0251860079 0.999320312 -0.0269180084"/>
    <limit lower="-0.561839078" upper="0.561839078" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0264140276" rpy="0 0 0"/>
      <mass value="0.0140147956"/>
      <inertia ixx="1.48743578e-06" ixy="0" ixz="0" iyy="1.48743578e-06" iyz="0" izz="9.70010991e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0264140276" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0117654879" length="0.0292970794"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0264140276" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0117654879" length="0.0292970794"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.992149945 -0.114586994 -0.0500829972"/>
    <limit lower="-0.174007388" upper="1.54551393" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0132446173" rpy="0 0 0"/>
      <mass value="0.0109596768"/>
      <inertia ixx="9.68885947e-07" ixy="0" ixz="0" iyy="9.68885947e-07" iyz="0" izz="6.56075061e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0132446173" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0109419037" length="0.0264892345"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0132446173" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0109419037" length="0.0264892345"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0410625673" rpy="0 0 0"/>
    <axis xyz="0.993068285 -0.0188590054 -0.116016033"/>
    <limit lower="-0.0917085359" upper="1.86156801" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.00838995336" rpy="0 0 0"/>
      <mass value="0.00600459578"/>
      <inertia ixx="2.96335005e-07" ixy="0" ixz="0" iyy="2.96335005e-07" iyz="0" izz="3.10889073e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00838995336" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0101759705" length="0.0167799067"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00838995336" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0101759705" length="0.0167799067"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0264892345" rpy="0 0 0"/>
    <axis xyz="0.999374515 0.0353569828 -0.00067999967"/>
    <limit lower="-0.104561882" upper="1.20927584" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.0101759705" rpy="0 0 0"/>
      <mass value="0.00485521884"/>
      <inertia ixx="2.01103893e-07" ixy="0" ixz="0" iyy="2.01103893e-07" iyz="0" izz="2.01103893e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0101759705" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0101759705"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0101759705" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0101759705"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j3_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0269558772" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0217609383" rpy="0 0 0"/>
      <mass value="0.0158546887"/>
      <inertia ixx="2.92043693e-06" ixy="0" ixz="0" iyy="2.92043693e-06" iyz="0" izz="8.35670883e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0217609383" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0102672414" length="0.0435218766"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0217609383" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0102672414" length="0.0435218766"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0288975227 -0.0269169634 0.023982856" rpy="0 0.84805293 0"/>
    <axis xyz="0.881987146 -0.470307078 0.030165005"/>
    <limit lower="-0.288393858" upper="1.21974442" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.00709527827" rpy="0 0 0"/>
      <mass value="0.00466548443"/>
      <inertia ixx="1.89257857e-07" ixy="0" ixz="0" iyy="1.89257857e-07" iyz="0" izz="2.21932807e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00709527827" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00975387935" length="0.0141905565"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00709527827" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00975387935" length="0.0141905565"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0435218766" rpy="0 0 0"/>
    <axis xyz="0.779393971 -0.626523977 0.00356999987"/>
    <limit lower="-0.276158759" upper="1.67977087" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00946037102" rpy="0 0 0"/>
      <mass value="0.00390126815"/>
      <inertia ixx="1.39663246e-07" ixy="0" ixz="0" iyy="1.39663246e-07" iyz="0" izz="1.39663246e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00946037102" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00946037102"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00946037102" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00946037102"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0236509276" rpy="0 0 0"/>
  </joint>
</robot>
