<?xml version="1.0"?>
<robot name="random_hand_20">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0302600708" rpy="0 0 0"/>
      <mass value="0.232453209"/>
      <inertia ixx="0.000135540784" ixy="0" ixz="0" iyy="0.000135540784" iyz="0" izz="0.000129180989"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0302600708" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0333385361" length="0.0605201416"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0302600708" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0333385361" length="0.0605201416"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0465286677" rpy="0 0 0"/>
      <mass value="0.152029589"/>
      <inertia ixx="0.000114813276" ixy="0" ixz="0" iyy="0.000179093768" iyz="0" izz="7.44860904e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0465286677" rpy="0 0 0"/>
      <geometry>
        <box size="0.0740037981 0.0200692348 0.0930573355"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0465286677" rpy="0 0 0"/>
      <geometry>
        <box size="0.0740037981 0.0200692348 0.0930573355"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0670681183" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.467326631" upper="0.20939826" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0216155778" rpy="0 0 0"/>
      <mass value="0.0212679318"/>
      <inertia ixx="4.06928331e-06" ixy="0" ixz="0" iyy="4.06928331e-06" iyz="0" izz="1.51384398e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0216155778" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0119314418" length="0.0432311557"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0216155778" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0119314418" length="0.0432311557"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0138226118 0 0.0933507038" rpy="0 0.0358721405 0"/>
    <axis xyz="0.988992769 0.08581598 0.120535972"/>
    <limit lower="-0.23448063" upper="1.2623608" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.00865121898" rpy="0 0 0"/>
      <mass value="0.00736209829"/>
      <inertia ixx="4.10286084e-07" ixy="0" ixz="0" iyy="4.10286084e-07" iyz="0" izz="4.53234925e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00865121898" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0110962409" length="0.017302438"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00865121898" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0110962409" length="0.017302438"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0432311557" rpy="0 0 0"/>
    <axis xyz="0.993980074 -0.0770180057 -0.0779220058"/>
    <limit lower="-0.104145007" upper="1.62907858" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.0110962409" rpy="0 0 0"/>
      <mass value="0.00629519118"/>
      <inertia ixx="3.10042099e-07" ixy="0" ixz="0" iyy="3.10042099e-07" iyz="0" izz="3.10042099e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0110962409" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0110962409"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0110962409" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0110962409"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0283986788" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0241638716" rpy="0 0 0"/>
      <mass value="0.01830883"/>
      <inertia ixx="4.06525414e-06" ixy="0" ixz="0" iyy="4.06525414e-06" iyz="0" izz="1.00358028e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0241638716" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0104703394" length="0.0483277431"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0241638716" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0104703394" length="0.0483277431"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="-0.0138226118 0 0.096730911" rpy="0 -0.0358721405 0"/>
    <axis xyz="0.997392337 -0.00865700292 0.0716490242"/>
    <limit lower="-0.134326629" upper="1.68618807" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.00928640748" rpy="0 0 0"/>
      <mass value="0.00608566031"/>
      <inertia ixx="3.19193515e-07" ixy="0" ixz="0" iyy="3.19193515e-07" iyz="0" izz="2.88512829e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00928640748" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00973741565" length="0.018572815"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00928640748" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00973741565" length="0.018572815"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0483277431" rpy="0 0 0"/>
    <axis xyz="0.997271038 0.0632010024 0.0381590015"/>
    <limit lower="-0.263882889" upper="1.57520171" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00973741565" rpy="0 0 0"/>
      <mass value="0.0042541463"/>
      <inertia ixx="1.61346604e-07" ixy="0" ixz="0" iyy="1.61346604e-07" iyz="0" izz="1.61346604e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00973741565" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00973741565"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00973741565" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00973741565"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0283102306" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0271399676" rpy="0 0 0"/>
      <mass value="0.0148068725"/>
      <inertia ixx="3.92767451e-06" ixy="0" ixz="0" iyy="3.92767451e-06" iyz="0" izz="5.84406182e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0271399676" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0088846583" length="0.0542799353"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0271399676" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0088846583" length="0.0542799353"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0275165506 -0.0206890119 0.0286346224" rpy="0 0.88023111 0"/>
    <axis xyz="0.099770971 -0.993589711 0.0531529845"/>
    <limit lower="-0.264413381" upper="1.42890092" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.00805521047" rpy="0 0 0"/>
      <mass value="0.00396623201"/>
      <inertia ixx="1.56424226e-07" ixy="0" ixz="0" iyy="1.56424226e-07" iyz="0" izz="1.41278732e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00805521047" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00844042538" length="0.0161104209"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00805521047" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00844042538" length="0.0161104209"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0542799353" rpy="0 0 0"/>
    <axis xyz="0.623114884 -0.782126855 0.00232899957"/>
    <limit lower="-0.225313365" upper="1.45156884" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00844042538" rpy="0 0 0"/>
      <mass value="0.00277060299"/>
      <inertia ixx="7.8951968e-08" ixy="0" ixz="0" iyy="7.8951968e-08" iyz="0" izz="7.8951968e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00844042538" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00844042538"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00844042538" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00844042538"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0245508463" rpy="0 0 0"/>
  </joint>
</robot>
