<?xml version="1.0"?>
<robot name="random_hand_7">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0230540827" rpy="0 0 0"/>
      <mass value="0.126842846"/>
      <inertia ixx="4.77155485e-05" ixy="0" ixz="0" iyy="4.77155485e-05" iyz="0" izz="5.04872322e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0230540827" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.028214528" length="0.0461081655"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0230540827" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.028214528" length="0.0461081655"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.057430345" rpy="0 0 0"/>
      <mass value="0.359574195"/>
      <inertia ixx="0.000424464922" ixy="0" ixz="0" iyy="0.000644848729" iyz="0" izz="0.000278671236"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.057430345" rpy="0 0 0"/>
      <geometry>
        <box size="0.0912547733 0.0311866567 0.11486069"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.057430345" rpy="0 0 0"/>
      <geometry>
        <box size="0.0912547733 0.0311866567 0.11486069"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0513601342" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.513907364" upper="0.160622603" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0.0079633096" rpy="0 0 0"/>
      <mass value="0.00864376047"/>
      <inertia ixx="5.38104896e-07" ixy="0" ixz="0" iyy="5.38104896e-07" iyz="0" izz="7.10784446e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0079633096" rpy="0 0 0"/>
      <geometry>
        <box size="0.0222122842 0.0222122842 0.0159266192"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0079633096" rpy="0 0 0"/>
      <geometry>
        <box size="0.0222122842 0.0222122842 0.0159266192"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.013715582 0 0.117074679" rpy="0 0.0136637217 0"/>
    <axis xyz="-0.00403599884 0.999746711 0.0221409936"/>
    <limit lower="-0.598200113" upper="0.598200113" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0186450689" rpy="0 0 0"/>
      <mass value="0.0202382574"/>
      <inertia ixx="3.17730511e-06" ixy="0" ixz="0" iyy="3.17730511e-06" iyz="0" izz="1.66421069e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0186450689" rpy="0 0 0"/>
      <geometry>
        <box size="0.0222122842 0.0222122842 0.0372901377"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0186450689" rpy="0 0 0"/>
      <geometry>
        <box size="0.0222122842 0.0222122842 0.0372901377"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0159266192" rpy="0 0 0"/>
    <axis xyz="0.999948612 -0.00776799698 -0.00651399747"/>
    <limit lower="-0.0289912794" upper="1.64045838" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0135252742" rpy="0 0 0"/>
      <mass value="0.0126975842"/>
      <inertia ixx="1.22580504e-06" ixy="0" ixz="0" iyy="1.22580504e-06" iyz="0" izz="9.0307161e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0135252742" rpy="0 0 0"/>
      <geometry>
        <box size="0.0206574243 0.0206574243 0.0270505485"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0135252742" rpy="0 0 0"/>
      <geometry>
        <box size="0.0206574243 0.0206574243 0.0270505485"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0372901377" rpy="0 0 0"/>
    <axis xyz="0.995745242 -0.0274640067 0.0879610214"/>
    <limit lower="-0.107788758" upper="1.34042471" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00677729234" rpy="0 0 0"/>
      <mass value="0.0055029699"/>
      <inertia ixx="2.53505696e-07" ixy="0" ixz="0" iyy="2.53505696e-07" iyz="0" izz="3.38504248e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00677729234" rpy="0 0 0"/>
      <geometry>
        <box size="0.0192114046 0.0192114046 0.0135545847"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00677729234" rpy="0 0 0"/>
      <geometry>
        <box size="0.0192114046 0.0192114046 0.0135545847"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0270505485" rpy="0 0 0"/>
    <axis xyz="0.994631961 0.103405996 0.00380299985"/>
    <limit lower="-0.256340243" upper="1.81623251" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00903638979" rpy="0 0 0"/>
      <mass value="0.00339990016"/>
      <inertia ixx="1.11049362e-07" ixy="0" ixz="0" iyy="1.11049362e-07" iyz="0" izz="1.11049362e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00903638979" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00903638979"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00903638979" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00903638979"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j3_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0225909745" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0.00653886118" rpy="0 0 0"/>
      <mass value="0.00694404235"/>
      <inertia ixx="3.78298829e-07" ixy="0" ixz="0" iyy="3.78298829e-07" iyz="0" izz="5.58661409e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00653886118" rpy="0 0 0"/>
      <geometry>
        <box size="0.0219706943 0.0219706943 0.0130777224"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00653886118" rpy="0 0 0"/>
      <geometry>
        <box size="0.0219706943 0.0219706943 0.0130777224"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="-0.013715582 0 0.115226672" rpy="0 -0.0136637217 0"/>
    <axis xyz="-0.0673580251 0.996117372 -0.0566840212"/>
    <limit lower="-0.416457529" upper="0.416457529" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0253181709" rpy="0 0 0"/>
      <mass value="0.0268870138"/>
      <inertia ixx="6.82650195e-06" ixy="0" ixz="0" iyy="6.82650195e-06" iyz="0" izz="2.16311138e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0253181709" rpy="0 0 0"/>
      <geometry>
        <box size="0.0219706943 0.0219706943 0.0506363418"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0253181709" rpy="0 0 0"/>
      <geometry>
        <box size="0.0219706943 0.0219706943 0.0506363418"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0.0130777224" rpy="0 0 0"/>
    <axis xyz="0.995500207 0.0294800061 0.0900570187"/>
    <limit lower="-0.21719384" upper="1.88512352" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0151042183" rpy="0 0 0"/>
      <mass value="0.013873128"/>
      <inertia ixx="1.53765905e-06" ixy="0" ixz="0" iyy="1.53765905e-06" iyz="0" izz="9.65331775e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0151042183" rpy="0 0 0"/>
      <geometry>
        <box size="0.0204327457 0.0204327457 0.0302084365"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0151042183" rpy="0 0 0"/>
      <geometry>
        <box size="0.0204327457 0.0204327457 0.0302084365"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0506363418" rpy="0 0 0"/>
    <axis xyz="0.998599256 -0.0152340039 -0.050670013"/>
    <limit lower="-0.297224193" upper="1.50821943" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.00804160733" rpy="0 0 0"/>
      <mass value="0.00638829407"/>
      <inertia ixx="3.29935709e-07" ixy="0" ixz="0" iyy="3.29935709e-07" iyz="0" izz="3.84461633e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00804160733" rpy="0 0 0"/>
      <geometry>
        <box size="0.0190024535 0.0190024535 0.0160832147"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00804160733" rpy="0 0 0"/>
      <geometry>
        <box size="0.0190024535 0.0190024535 0.0160832147"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0302084365" rpy="0 0 0"/>
    <axis xyz="0.990167275 -0.136670038 -0.0298340083"/>
    <limit lower="-0.274748587" upper="1.67023561" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00950122674" rpy="0 0 0"/>
      <mass value="0.003952031"/>
      <inertia ixx="1.42705167e-07" ixy="0" ixz="0" iyy="1.42705167e-07" iyz="0" izz="1.42705167e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00950122674" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00950122674"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00950122674" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00950122674"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j3_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0255844414" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0264200396" rpy="0 0 0"/>
      <mass value="0.0196856799"/>
      <inertia ixx="5.13592445e-06" ixy="0" ixz="0" iyy="5.13592445e-06" iyz="0" izz="1.1112031e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0264200396" rpy="0 0 0"/>
      <geometry>
        <box size="0.0184033607 0.0184033607 0.0528400793"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0264200396" rpy="0 0 0"/>
      <geometry>
        <box size="0.0184033607 0.0184033607 0.0528400793"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0347782485 -0.0279505455 0.0267515089" rpy="0 1.00704459 0"/>
    <axis xyz="0.629567373 -0.77689246 0.0091120054"/>
    <limit lower="-0.286806626" upper="1.81883983" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.012876631" rpy="0 0 0"/>
      <mass value="0.0086589736"/>
      <inertia ixx="6.99134566e-07" ixy="0" ixz="0" iyy="6.99134566e-07" iyz="0" izz="4.41119899e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.012876631" rpy="0 0 0"/>
      <geometry>
        <box size="0.0174831926 0.0174831926 0.025753262"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.012876631" rpy="0 0 0"/>
      <geometry>
        <box size="0.0174831926 0.0174831926 0.025753262"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0528400793" rpy="0 0 0"/>
    <axis xyz="0.514355738 -0.856278564 0.047171976"/>
    <limit lower="-0.33667995" upper="1.81335317" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00874159631" rpy="0 0 0"/>
      <mass value="0.00307789312"/>
      <inertia ixx="9.40795041e-08" ixy="0" ixz="0" iyy="9.40795041e-08" iyz="0" izz="9.40795041e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00874159631" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00874159631"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00874159631" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00874159631"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0344948583" rpy="0 0 0"/>
  </joint>
</robot>
