<?xml version="1.0"?>
<robot name="random_hand_14">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0163390754" rpy="0 0 0"/>
      <mass value="0.0560263272"/>
      <inertia ixx="1.19347282e-05" ixy="0" ixz="0" iyy="1.19347282e-05" iyz="0" izz="1.38980631e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0163390754" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0222738895" length="0.0326781508"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0163390754" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0222738895" length="0.0326781508"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0440236667" rpy="0 0 0"/>
      <mass value="0.294531883"/>
      <inertia ixx="0.000212287042" ixy="0" ixz="0" iyy="0.000443382553" iyz="0" izz="0.00027511806"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0440236667" rpy="0 0 0"/>
      <geometry>
        <box size="0.101549166 0.0299465682 0.0880473333"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0440236667" rpy="0 0 0"/>
      <geometry>
        <box size="0.101549166 0.0299465682 0.0880473333"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.039154737" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.212754785" upper="0.39394308" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0.00768028571" rpy="0 0 0"/>
      <mass value="0.006204792"/>
      <inertia ixx="3.0331976e-07" ixy="0" ixz="0" iyy="3.0331976e-07" iyz="0" izz="3.62639017e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00768028571" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0108115671" length="0.0153605714"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00768028571" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0108115671" length="0.0153605714"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0 0 0.088301589" rpy="0 0 0"/>
    <axis xyz="0.0890630068 0.995561076 -0.0304290023"/>
    <limit lower="-0.458750417" upper="0.458750417" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0292676774" rpy="0 0 0"/>
      <mass value="0.0236449342"/>
      <inertia ixx="7.44235679e-06" ixy="0" ixz="0" iyy="7.44235679e-06" iyz="0" izz="1.38192799e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0292676774" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0108115671" length="0.0585353549"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0292676774" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0108115671" length="0.0585353549"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0153605714" rpy="0 0 0"/>
    <axis xyz="0.99988111 -0.00190900021 0.0153010017"/>
    <limit lower="-0.202487341" upper="1.66780352" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0160035301" rpy="0 0 0"/>
      <mass value="0.0111823103"/>
      <inertia ixx="1.23727263e-06" ixy="0" ixz="0" iyy="1.23727263e-06" iyz="0" izz="5.65255423e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0160035301" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0100547574" length="0.0320070602"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0160035301" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0100547574" length="0.0320070602"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0585353549" rpy="0 0 0"/>
    <axis xyz="0.994748575 -0.0966439587 -0.0336929856"/>
    <limit lower="-0.339686606" upper="1.84847688" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.0100547574" rpy="0 0 0"/>
      <mass value="0.00468377566"/>
      <inertia ixx="1.89408416e-07" ixy="0" ixz="0" iyy="1.89408416e-07" iyz="0" izz="1.89408416e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0100547574" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0100547574"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0100547574" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0100547574"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0420618176" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0232129547" rpy="0 0 0"/>
      <mass value="0.0194521479"/>
      <inertia ixx="4.08349326e-06" ixy="0" ixz="0" iyy="4.08349326e-06" iyz="0" izz="1.17923987e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0232129547" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0110111402" length="0.0464259093"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0232129547" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0110111402" length="0.0464259093"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0390454142 -0.0293837217 0.0379221708" rpy="0 0.706648067 0"/>
    <axis xyz="0.962233623 -0.269162894 0.040715984"/>
    <limit lower="-0.120952066" upper="1.68021513" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0218596024" rpy="0 0 0"/>
      <mass value="0.0165320462"/>
      <inertia ixx="3.08548637e-06" ixy="0" ixz="0" iyy="3.08548637e-06" iyz="0" izz="9.04499668e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0218596024" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0104605832" length="0.0437192048"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0218596024" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0104605832" length="0.0437192048"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0464259093" rpy="0 0 0"/>
    <axis xyz="0.504354045 -0.859756077 -0.0802900072"/>
    <limit lower="-0.269991662" upper="1.25236466" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.0167685357" rpy="0 0 0"/>
      <mass value="0.0114452874"/>
      <inertia ixx="1.35531288e-06" ixy="0" ixz="0" iyy="1.35531288e-06" iyz="0" izz="5.65139568e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0167685357" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00993755406" length="0.0335370715"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0167685357" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00993755406" length="0.0335370715"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0437192048" rpy="0 0 0"/>
    <axis xyz="0.298734986 -0.954329955 0.00342699984"/>
    <limit lower="-0.186929376" upper="1.60666501" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j4_link">
    <inertial>
      <origin xyz="0 0 0.0063792204" rpy="0 0 0"/>
      <mass value="0.00392958221"/>
      <inertia ixx="1.40861416e-07" ixy="0" ixz="0" iyy="1.40861416e-07" iyz="0" izz="1.75114699e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0063792204" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00944067635" length="0.0127584408"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0063792204" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00944067635" length="0.0127584408"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j4" type="revolute">
    <parent link="thumb_j3_link"/>
    <child link="thumb_j4_link"/>
    <origin xyz="0 0 0.0335370715" rpy="0 0 0"/>
    <axis xyz="0.0237829998 -0.998167991 -0.0556329995"/>
    <limit lower="-0.0689502249" upper="1.67003011" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.0085056272" rpy="0 0 0"/>
      <mass value="0.00283530854"/>
      <inertia ixx="8.20489456e-08" ixy="0" ixz="0" iyy="8.20489456e-08" iyz="0" izz="8.20489456e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0085056272" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0085056272"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0085056272" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0085056272"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j4_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.021264068" rpy="0 0 0"/>
  </joint>
</robot>
