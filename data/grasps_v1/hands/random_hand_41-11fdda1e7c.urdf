<?xml version="1.0"?>
<robot name="random_hand_41">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0352076334" rpy="0 0 0"/>
      <mass value="0.256725854"/>
      <inertia ixx="0.000173789847" ixy="0" ixz="0" iyy="0.000173789847" iyz="0" izz="0.000135425308"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0352076334" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0324810537" length="0.0704152667"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0352076334" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0324810537" length="0.0704152667"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0541983023" rpy="0 0 0"/>
      <mass value="0.258670201"/>
      <inertia ixx="0.000262022222" ixy="0" ixz="0" iyy="0.000503345079" iyz="0" izz="0.000258812417"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0541983023" rpy="0 0 0"/>
      <geometry>
        <box size="0.107707555 0.0201415027 0.108396605"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0541983023" rpy="0 0 0"/>
      <geometry>
        <box size="0.107707555 0.0201415027 0.108396605"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0757540044" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.388572813" upper="0.343002748" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0296231192" rpy="0 0 0"/>
      <mass value="0.0205252454"/>
      <inertia ixx="6.51824869e-06" ixy="0" ixz="0" iyy="6.51824869e-06" iyz="0" izz="1.02882943e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0296231192" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0100124995" length="0.0592462383"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0296231192" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0100124995" length="0.0592462383"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.111840958" rpy="0 0 0"/>
    <axis xyz="0.989835162 0.100798016 -0.100330016"/>
    <limit lower="-0.0252457891" upper="1.24093773" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0159649806" rpy="0 0 0"/>
      <mass value="0.00956735445"/>
      <inertia ixx="1.02023197e-06" ixy="0" ixz="0" iyy="1.02023197e-06" iyz="0" izz="4.14775202e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0159649806" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00931162457" length="0.0319299612"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0159649806" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00931162457" length="0.0319299612"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0592462383" rpy="0 0 0"/>
    <axis xyz="0.999685206 -0.00833400172 -0.0236650049"/>
    <limit lower="-0.077211088" upper="1.32138424" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00931162457" rpy="0 0 0"/>
      <mass value="0.00372012616"/>
      <inertia ixx="1.29023428e-07" ixy="0" ixz="0" iyy="1.29023428e-07" iyz="0" izz="1.29023428e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00931162457" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00931162457"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00931162457" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00931162457"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0412415858" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00739246519"/>
      <inertia ixx="4.05248369e-07" ixy="0" ixz="0" iyy="4.05248369e-07" iyz="0" izz="4.05248369e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0117067407"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0117067407"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0496727966 -0.0253711558 0.0459875862" rpy="0 0.636745562 0"/>
    <axis xyz="-0.010591002 -0.00809000152 -0.999911187"/>
    <limit lower="-0.983088979" upper="0.983088979" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0315222234" rpy="0 0 0"/>
      <mass value="0.0187693488"/>
      <inertia ixx="3.09969031e-06" ixy="0" ixz="0" iyy="3.09969031e-06" iyz="0" izz="1.28614877e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0315222234" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0117067407" length="0.0396309654"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0315222234" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0117067407" length="0.0396309654"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.850395257 -0.525636159 -0.023120007"/>
    <limit lower="-0.0484138675" upper="1.59001682" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0203748921" rpy="0 0 0"/>
      <mass value="0.0174175505"/>
      <inertia ixx="2.94879386e-06" ixy="0" ixz="0" iyy="2.94879386e-06" iyz="0" izz="1.07715025e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0203748921" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0111214036" length="0.0407497842"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0203748921" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0111214036" length="0.0407497842"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0513377061" rpy="0 0 0"/>
    <axis xyz="0.191207073 -0.981548373 -0.00162700062"/>
    <limit lower="-0.0587186259" upper="1.70904268" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.0124862897" rpy="0 0 0"/>
      <mass value="0.00963323996"/>
      <inertia ixx="7.69461896e-07" ixy="0" ixz="0" iyy="7.69461896e-07" iyz="0" izz="5.37661327e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0124862897" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0105653335" length="0.0249725795"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0124862897" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0105653335" length="0.0249725795"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0407497842" rpy="0 0 0"/>
    <axis xyz="0.99905004 -0.0408750016 -0.0151080006"/>
    <limit lower="-0.248471334" upper="1.4752925" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.0105653335" rpy="0 0 0"/>
      <mass value="0.00543414121"/>
      <inertia ixx="2.42637168e-07" ixy="0" ixz="0" iyy="2.42637168e-07" iyz="0" izz="2.42637168e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0105653335" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0105653335"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0105653335" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0105653335"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0355379129" rpy="0 0 0"/>
  </joint>
</robot>
