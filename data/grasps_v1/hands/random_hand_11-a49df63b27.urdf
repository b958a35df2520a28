<?xml version="1.0"?>
<robot name="random_hand_11">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0336627229" rpy="0 0 0"/>
      <mass value="0.142113652"/>
      <inertia ixx="7.53815679e-05" ixy="0" ixz="0" iyy="7.53815679e-05" iyz="0" izz="4.34030062e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0336627229" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0247147944" length="0.0673254459"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0336627229" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0247147944" length="0.0673254459"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0103000983" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0103000983" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0103000983" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.0729998352" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.497981206" upper="0.235782918" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0474819466" rpy="0 0 0"/>
      <mass value="0.195860529"/>
      <inertia ixx="0.000160194625" ixy="0" ixz="0" iyy="0.000219215068" iyz="0" izz="8.50267153e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0474819466" rpy="0 0 0"/>
      <geometry>
        <box size="0.0664285101 0.0282254721 0.0949638931"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0474819466" rpy="0 0 0"/>
      <geometry>
        <box size="0.0664285101 0.0282254721 0.0949638931"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0206001965" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.277387509" upper="0.409632484" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0.00656191157" rpy="0 0 0"/>
      <mass value="0.00337837283"/>
      <inertia ixx="1.14373564e-07" ixy="0" ixz="0" iyy="1.14373564e-07" iyz="0" izz="1.31768271e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00656191157" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152977395 0.0152977395 0.0131238231"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00656191157" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152977395 0.0152977395 0.0131238231"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.012749965 0 0.0981160515" rpy="0 0.0212468234 0"/>
    <axis xyz="-0.00978900259 0.999942265 -0.00443200117"/>
    <limit lower="-0.468144234" upper="0.468144234" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0209613222" rpy="0 0 0"/>
      <mass value="0.0107918494"/>
      <inertia ixx="1.79102337e-06" ixy="0" ixz="0" iyy="1.79102337e-06" iyz="0" izz="4.20919599e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0209613222" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152977395 0.0152977395 0.0419226444"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0209613222" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152977395 0.0152977395 0.0419226444"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0131238231" rpy="0 0 0"/>
    <axis xyz="0.99684872 -0.0309599913 0.0730349795"/>
    <limit lower="-0.0692290607" upper="1.80713349" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0109562223" rpy="0 0 0"/>
      <mass value="0.00487869801"/>
      <inertia ixx="2.77500282e-07" ixy="0" ixz="0" iyy="2.77500282e-07" iyz="0" izz="1.64578502e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0109562223" rpy="0 0 0"/>
      <geometry>
        <box size="0.0142268977 0.0142268977 0.0219124447"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0109562223" rpy="0 0 0"/>
      <geometry>
        <box size="0.0142268977 0.0142268977 0.0219124447"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0419226444" rpy="0 0 0"/>
    <axis xyz="0.992189631 -0.0313689883 -0.120729955"/>
    <limit lower="-0.0364194921" upper="1.50096408" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00486076795" rpy="0 0 0"/>
      <mass value="0.00187203466"/>
      <inertia ixx="4.2053389e-08" ixy="0" ixz="0" iyy="4.2053389e-08" iyz="0" izz="5.46196549e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00486076795" rpy="0 0 0"/>
      <geometry>
        <box size="0.0132310149 0.0132310149 0.0097215359"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00486076795" rpy="0 0 0"/>
      <geometry>
        <box size="0.0132310149 0.0132310149 0.0097215359"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0219124447" rpy="0 0 0"/>
    <axis xyz="0.992757083 -0.106490009 0.0556170047"/>
    <limit lower="-0.27399811" upper="1.22315228" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00648102393" rpy="0 0 0"/>
      <mass value="0.00125433104"/>
      <inertia ixx="2.10746035e-08" ixy="0" ixz="0" iyy="2.10746035e-08" iyz="0" izz="2.10746035e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00648102393" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00648102393"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00648102393" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00648102393"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j3_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0162025598" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0.0056966033" rpy="0 0 0"/>
      <mass value="0.00691124579"/>
      <inertia ixx="3.92368592e-07" ixy="0" ixz="0" iyy="3.92368592e-07" iyz="0" izz="6.3521796e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0056966033" rpy="0 0 0"/>
      <geometry>
        <box size="0.0234832845 0.0234832845 0.0113932066"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0056966033" rpy="0 0 0"/>
      <geometry>
        <box size="0.0234832845 0.0234832845 0.0113932066"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="-0.012749965 0 0.0989368661" rpy="0 -0.0212468234 0"/>
    <axis xyz="0.0079409964 0.999967546 0.00135899938"/>
    <limit lower="-0.478944435" upper="0.478944435" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0177392" rpy="0 0 0"/>
      <mass value="0.0215215918"/>
      <inertia ixx="3.24649898e-06" ixy="0" ixz="0" iyy="3.24649898e-06" iyz="0" izz="1.97806619e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0177392" rpy="0 0 0"/>
      <geometry>
        <box size="0.0234832845 0.0234832845 0.0354783999"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0177392" rpy="0 0 0"/>
      <geometry>
        <box size="0.0234832845 0.0234832845 0.0354783999"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0.0113932066" rpy="0 0 0"/>
    <axis xyz="0.994621074 -0.0558540042 0.0872310065"/>
    <limit lower="-0.144241321" upper="1.41609682" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.00742357922" rpy="0 0 0"/>
      <mass value="0.0077896798"/>
      <inertia ixx="4.52710154e-07" ixy="0" ixz="0" iyy="4.52710154e-07" iyz="0" izz="6.19229921e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00742357922" rpy="0 0 0"/>
      <geometry>
        <box size="0.0218394546 0.0218394546 0.0148471584"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00742357922" rpy="0 0 0"/>
      <geometry>
        <box size="0.0218394546 0.0218394546 0.0148471584"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0354783999" rpy="0 0 0"/>
    <axis xyz="0.989846362 0.02738201 0.139479051"/>
    <limit lower="-0.0563063031" upper="1.52641224" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00989810563" rpy="0 0 0"/>
      <mass value="0.00446825085"/>
      <inertia ixx="1.75106274e-07" ixy="0" ixz="0" iyy="1.75106274e-07" iyz="0" izz="1.75106274e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00989810563" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00989810563"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00989810563" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00989810563"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0247452641" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.023328057" rpy="0 0 0"/>
      <mass value="0.0148627462"/>
      <inertia ixx="3.05478044e-06" ixy="0" ixz="0" iyy="3.05478044e-06" iyz="0" izz="7.17373987e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.023328057" rpy="0 0 0"/>
      <geometry>
        <box size="0.0170176233 0.0170176233 0.0466561139"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.023328057" rpy="0 0 0"/>
      <geometry>
        <box size="0.0170176233 0.0170176233 0.0466561139"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0239731878 -0.0246106798 0.0204628253" rpy="0 0.859035264 0"/>
    <axis xyz="0.295368058 -0.954505187 -0.040958008"/>
    <limit lower="-0.0955108896" upper="1.54522527" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.00548348023" rpy="0 0 0"/>
      <mass value="0.00315300012"/>
      <inertia ixx="1.00275329e-07" ixy="0" ixz="0" iyy="1.00275329e-07" iyz="0" izz="1.37346552e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00548348023" rpy="0 0 0"/>
      <geometry>
        <box size="0.0161667422 0.0161667422 0.0109669605"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00548348023" rpy="0 0 0"/>
      <geometry>
        <box size="0.0161667422 0.0161667422 0.0109669605"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0466561139" rpy="0 0 0"/>
    <axis xyz="0.236926048 -0.966865197 0.0950670194"/>
    <limit lower="-0.0206479019" upper="1.43848032" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00731130698" rpy="0 0 0"/>
      <mass value="0.0018008036"/>
      <inertia ixx="3.85049337e-08" ixy="0" ixz="0" iyy="3.85049337e-08" iyz="0" izz="3.85049337e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00731130698" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00731130698"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00731130698" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00731130698"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0182782674" rpy="0 0 0"/>
  </joint>
</robot>
