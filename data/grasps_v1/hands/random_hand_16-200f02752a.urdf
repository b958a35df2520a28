<?xml version="1.0"?>
<robot name="random_hand_16">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0170834436" rpy="0 0 0"/>
      <mass value="0.0968092393"/>
      <inertia ixx="2.92615704e-05" ixy="0" ixz="0" iyy="2.92615704e-05" iyz="0" izz="3.96876742e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0170834436" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0286341581" length="0.0341668871"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0170834436" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0286341581" length="0.0341668871"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0457686036" rpy="0 0 0"/>
      <mass value="0.174347619"/>
      <inertia ixx="0.000127320126" ixy="0" ixz="0" iyy="0.000235137522" iyz="0" izz="0.000118979444"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0457686036" rpy="0 0 0"/>
      <geometry>
        <box size="0.0883458419 0.019599255 0.0915372073"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0457686036" rpy="0 0 0"/>
      <geometry>
        <box size="0.0883458419 0.019599255 0.0915372073"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0421812833" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.204009863" upper="0.271022627" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0250593607" rpy="0 0 0"/>
      <mass value="0.0219993303"/>
      <inertia ixx="5.30356496e-06" ixy="0" ixz="0" iyy="5.30356496e-06" iyz="0" izz="1.39716077e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0250593607" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0112702477" length="0.0501187214"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0250593607" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0112702477" length="0.0501187214"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0127519368 0 0.0943036863" rpy="0 0.00800206155 0"/>
    <axis xyz="0.994911541 0.0457189789 -0.0897819586"/>
    <limit lower="-0.211781273" upper="1.39459665" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.00711450174" rpy="0 0 0"/>
      <mass value="0.00540194129"/>
      <inertia ixx="2.39503799e-07" ixy="0" ixz="0" iyy="2.39503799e-07" iyz="0" izz="2.96724004e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00711450174" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0104813303" length="0.0142290035"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00711450174" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0104813303" length="0.0142290035"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0501187214" rpy="0 0 0"/>
    <axis xyz="0.999613864 -0.0232119968 -0.0152749979"/>
    <limit lower="-0.301445357" upper="1.46931906" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00948600233" rpy="0 0 0"/>
      <mass value="0.00393306365"/>
      <inertia ixx="1.41565498e-07" ixy="0" ixz="0" iyy="1.41565498e-07" iyz="0" izz="1.41565498e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00948600233" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00948600233"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00948600233" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00948600233"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0237150058" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0259417513" rpy="0 0 0"/>
      <mass value="0.00935037892"/>
      <inertia ixx="2.21942848e-06" ixy="0" ixz="0" iyy="2.21942848e-06" iyz="0" izz="2.43812845e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0259417513" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00722152108" length="0.0518835025"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0259417513" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00722152108" length="0.0518835025"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="-0.0127519368 0 0.0942544656" rpy="0 -0.00800206155 0"/>
    <axis xyz="0.998638254 0.047250012 0.0221150056"/>
    <limit lower="-0.0693235392" upper="1.30425202" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.010725962" rpy="0 0 0"/>
      <mass value="0.0033437367"/>
      <inertia ixx="1.65932823e-07" ixy="0" ixz="0" iyy="1.65932823e-07" iyz="0" izz="7.54093748e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.010725962" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0067160146" length="0.0214519241"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.010725962" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0067160146" length="0.0214519241"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0518835025" rpy="0 0 0"/>
    <axis xyz="0.990412719 0.0198869944 -0.136700961"/>
    <limit lower="-0.132590847" upper="1.45982608" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.0067160146" rpy="0 0 0"/>
      <mass value="0.00139577749"/>
      <inertia ixx="2.51825349e-08" ixy="0" ixz="0" iyy="2.51825349e-08" iyz="0" izz="2.51825349e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0067160146" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0067160146"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0067160146" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0067160146"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0281679387" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0213694645" rpy="0 0 0"/>
      <mass value="0.0100083458"/>
      <inertia ixx="1.69300067e-06" ixy="0" ixz="0" iyy="1.69300067e-06" iyz="0" izz="3.39100487e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0213694645" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00823186148" length="0.0427389291"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0213694645" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00823186148" length="0.0427389291"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0313441341 -0.0211104689 0.0331601962" rpy="0 0.503970373 0"/>
    <axis xyz="0.662402033 -0.748969038 -0.0163990008"/>
    <limit lower="-0.23832336" upper="1.6687487" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0111278461" rpy="0 0 0"/>
      <mass value="0.00470356321"/>
      <inertia ixx="2.66059261e-07" ixy="0" ixz="0" iyy="2.66059261e-07" iyz="0" izz="1.43826962e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0111278461" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00782026841" length="0.0222556923"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0111278461" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00782026841" length="0.0222556923"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0427389291" rpy="0 0 0"/>
    <axis xyz="0.97869184 -0.204983966 0.011993998"/>
    <limit lower="-0.173913569" upper="1.73919609" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.015233871" rpy="0 0 0"/>
      <mass value="0.00581130081"/>
      <inertia ixx="5.29731446e-07" ixy="0" ixz="0" iyy="5.29731446e-07" iyz="0" izz="1.60373974e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.015233871" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00742925499" length="0.030467742"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.015233871" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00742925499" length="0.030467742"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0222556923" rpy="0 0 0"/>
    <axis xyz="0.066868972 -0.997329583 0.0293639877"/>
    <limit lower="-0.121205423" upper="1.25298972" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j4_link">
    <inertial>
      <origin xyz="0 0 0.00764346202" rpy="0 0 0"/>
      <mass value="0.00263148201"/>
      <inertia ixx="8.40160586e-08" ixy="0" ixz="0" iyy="8.40160586e-08" iyz="0" izz="6.55402584e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00764346202" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00705779224" length="0.015286924"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00764346202" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00705779224" length="0.015286924"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j4" type="revolute">
    <parent link="thumb_j3_link"/>
    <child link="thumb_j4_link"/>
    <origin xyz="0 0 0.030467742" rpy="0 0 0"/>
    <axis xyz="0.955540044 -0.292364014 0.0382950018"/>
    <limit lower="-0.269521958" upper="1.25648093" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00705779224" rpy="0 0 0"/>
      <mass value="0.00161989887"/>
      <inertia ixx="3.22764406e-08" ixy="0" ixz="0" iyy="3.22764406e-08" iyz="0" izz="3.22764406e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00705779224" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00705779224"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00705779224" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00705779224"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j4_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0223447163" rpy="0 0 0"/>
  </joint>
</robot>
