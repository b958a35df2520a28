<?xml version="1.0"?>
<robot name="random_hand_36">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0333752725" rpy="0 0 0"/>
      <mass value="0.224656929"/>
      <inertia ixx="0.000138115141" ixy="0" ixz="0" iyy="0.000138115141" iyz="0" izz="0.000109398726"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0333752725" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0312076611" length="0.066750545"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0333752725" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0312076611" length="0.066750545"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.044955919" rpy="0 0 0"/>
      <mass value="0.226637876"/>
      <inertia ixx="0.000173492364" ixy="0" ixz="0" iyy="0.000242682099" iyz="0" izz="0.000110812462"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.044955919" rpy="0 0 0"/>
      <geometry>
        <box size="0.0690316546 0.0331951509 0.089911838"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.044955919" rpy="0 0 0"/>
      <geometry>
        <box size="0.0690316546 0.0331951509 0.089911838"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0733671895" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.591135176" upper="0.409466272" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0067848225"/>
      <inertia ixx="3.51266402e-07" ixy="0" ixz="0" iyy="3.51266402e-07" iyz="0" izz="3.51266402e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0113767723"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0113767723"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0116588842 0 0.102155917" rpy="0 0.0166504198 0"/>
    <axis xyz="-0.0245989963 0.99964585 -0.0101519985"/>
    <limit lower="-0.311857713" upper="0.311857713" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0309288935" rpy="0 0 0"/>
      <mass value="0.0174905942"/>
      <inertia ixx="2.7947559e-06" ixy="0" ixz="0" iyy="2.7947559e-06" iyz="0" izz="1.13191209e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0309288935" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0113767723" length="0.0391042424"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0309288935" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0113767723" length="0.0391042424"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.997707059 -0.0630380037 0.0246340015"/>
    <limit lower="-0.210373335" upper="1.49755812" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0137609513" rpy="0 0 0"/>
      <mass value="0.0106469457"/>
      <inertia ixx="9.70016261e-07" ixy="0" ixz="0" iyy="9.70016261e-07" iyz="0" izz="5.95935247e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0137609513" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0105803982" length="0.0275219027"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0137609513" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0105803982" length="0.0275219027"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0504810146" rpy="0 0 0"/>
    <axis xyz="0.996121857 -0.076737989 0.0430409938"/>
    <limit lower="-0.250924173" upper="1.63013295" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.0105803982" rpy="0 0 0"/>
      <mass value="0.00545741947"/>
      <inertia ixx="2.44371951e-07" ixy="0" ixz="0" iyy="2.44371951e-07" iyz="0" izz="2.44371951e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0105803982" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0105803982"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0105803982" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0105803982"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0381023009" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00256875045"/>
      <inertia ixx="6.95999597e-08" ixy="0" ixz="0" iyy="6.95999597e-08" iyz="0" izz="6.95999597e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00823025972"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00823025972"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="-0.0116588842 0 0.0994989268" rpy="0 -0.0166504198 0"/>
    <axis xyz="0.0718430261 0.996322362 0.046694017"/>
    <limit lower="-0.361234336" upper="0.361234336" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0321002452" rpy="0 0 0"/>
      <mass value="0.0111751095"/>
      <inertia ixx="2.31167975e-06" ixy="0" ixz="0" iyy="2.31167975e-06" iyz="0" izz="3.78485176e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0321002452" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00823025972" length="0.0477399709"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0321002452" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00823025972" length="0.0477399709"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.999511006 -0.0175300001 0.0258930002"/>
    <limit lower="-0.176968102" upper="1.5842296" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0187330716" rpy="0 0 0"/>
      <mass value="0.0075853308"/>
      <inertia ixx="9.9839991e-07" ixy="0" ixz="0" iyy="9.9839991e-07" iyz="0" izz="2.2219665e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0187330716" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00765414154" length="0.0374661432"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0187330716" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00765414154" length="0.0374661432"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0559702306" rpy="0 0 0"/>
    <axis xyz="0.994108631 -0.0503269813 -0.0959959643"/>
    <limit lower="-0.303538954" upper="1.23689803" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.0116503853" rpy="0 0 0"/>
      <mass value="0.00408010854"/>
      <inertia ixx="2.36285444e-07" ixy="0" ixz="0" iyy="2.36285444e-07" iyz="0" izz="1.03371447e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0116503853" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00711835163" length="0.0233007706"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0116503853" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00711835163" length="0.0233007706"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0374661432" rpy="0 0 0"/>
    <axis xyz="0.99794193 0.000522999963 0.0641219955"/>
    <limit lower="-0.0246074945" upper="1.67642518" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00711835163" rpy="0 0 0"/>
      <mass value="0.00166195633"/>
      <inertia ixx="3.36851491e-08" ixy="0" ixz="0" iyy="3.36851491e-08" iyz="0" izz="3.36851491e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00711835163" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00711835163"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00711835163" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00711835163"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j3_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0304191222" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00718813115"/>
      <inertia ixx="3.86751893e-07" ixy="0" ixz="0" iyy="3.86751893e-07" iyz="0" izz="3.86751893e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0115978699"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0115978699"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0226657987 -0.0301482859 0.0274885241" rpy="0 0.57931187 0"/>
    <axis xyz="-0.0126339997 -0.0264619995 -0.99956998"/>
    <limit lower="-0.888817859" upper="0.888817859" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0335923718" rpy="0 0 0"/>
      <mass value="0.020447638"/>
      <inertia ixx="3.98484287e-06" ixy="0" ixz="0" iyy="3.98484287e-06" iyz="0" izz="1.37521189e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0335923718" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0115978699" length="0.0439890037"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0335923718" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0115978699" length="0.0439890037"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.610445818 -0.792057764 0.000632999812"/>
    <limit lower="-0.234758818" upper="1.82597292" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0135600925" rpy="0 0 0"/>
      <mass value="0.0113772914"/>
      <inertia ixx="1.04262621e-06" ixy="0" ixz="0" iyy="1.04262621e-06" iyz="0" izz="6.90577717e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0135600925" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0110179764" length="0.027120185"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0135600925" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0110179764" length="0.027120185"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0555868736" rpy="0 0 0"/>
    <axis xyz="0.971649217 -0.235333053 -0.0227190051"/>
    <limit lower="-0.176589153" upper="1.65255921" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.0110179764" rpy="0 0 0"/>
      <mass value="0.00616292394"/>
      <inertia ixx="2.99261243e-07" ixy="0" ixz="0" iyy="2.99261243e-07" iyz="0" izz="2.99261243e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0110179764" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0110179764"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0110179764" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0110179764"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0381381614" rpy="0 0 0"/>
  </joint>
</robot>
