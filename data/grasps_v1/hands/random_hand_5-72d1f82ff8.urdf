<?xml version="1.0"?>
<robot name="random_hand_5">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.038963075" rpy="0 0 0"/>
      <mass value="0.199121513"/>
      <inertia ixx="0.000137572241" ixy="0" ixz="0" iyy="0.000137572241" iyz="0" izz="7.36174202e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.038963075" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0271923163" length="0.07792615"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.038963075" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0271923163" length="0.07792615"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0551985197" rpy="0 0 0"/>
      <mass value="0.32578412"/>
      <inertia ixx="0.000350316547" ixy="0" ixz="0" iyy="0.000603721361" iyz="0" izz="0.000292288572"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0551985197" rpy="0 0 0"/>
      <geometry>
        <box size="0.100250146 0.0267605345 0.110397039"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0551985197" rpy="0 0 0"/>
      <geometry>
        <box size="0.100250146 0.0267605345 0.110397039"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0869469953" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.699540105" upper="0.297064587" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0.00596202332" rpy="0 0 0"/>
      <mass value="0.00273979109"/>
      <inertia ixx="8.01537132e-08" ixy="0" ixz="0" iyy="8.01537132e-08" iyz="0" izz="9.53821913e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00596202332" rpy="0 0 0"/>
      <geometry>
        <box size="0.0144527519 0.0144527519 0.0119240466"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00596202332" rpy="0 0 0"/>
      <geometry>
        <box size="0.0144527519 0.0144527519 0.0119240466"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0112330225 0 0.11398775" rpy="0 0.0219293753 0"/>
    <axis xyz="0.0342650176 0.998955512 -0.0302290155"/>
    <limit lower="-0.537692415" upper="0.537692415" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0212993973" rpy="0 0 0"/>
      <mass value="0.00978793538"/>
      <inertia ixx="1.65052269e-06" ixy="0" ixz="0" iyy="1.65052269e-06" iyz="0" izz="3.40753983e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0212993973" rpy="0 0 0"/>
      <geometry>
        <box size="0.0144527519 0.0144527519 0.0425987947"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0212993973" rpy="0 0 0"/>
      <geometry>
        <box size="0.0144527519 0.0144527519 0.0425987947"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0119240466" rpy="0 0 0"/>
    <axis xyz="0.993842922 -0.0632309951 -0.0909839929"/>
    <limit lower="-0.270438516" upper="1.82681377" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0149962088" rpy="0 0 0"/>
      <mass value="0.00596034165"/>
      <inertia ixx="5.36533659e-07" ixy="0" ixz="0" iyy="5.36533659e-07" iyz="0" izz="1.79467949e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0149962088" rpy="0 0 0"/>
      <geometry>
        <box size="0.0134410593 0.0134410593 0.0299924176"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0149962088" rpy="0 0 0"/>
      <geometry>
        <box size="0.0134410593 0.0134410593 0.0299924176"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0425987947" rpy="0 0 0"/>
    <axis xyz="0.988824792 -0.147755969 0.0198419958"/>
    <limit lower="-0.173822612" upper="1.50566694" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00672052965" rpy="0 0 0"/>
      <mass value="0.00139859445"/>
      <inertia ixx="2.52672975e-08" ixy="0" ixz="0" iyy="2.52672975e-08" iyz="0" izz="2.52672975e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00672052965" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00672052965"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00672052965" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00672052965"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0367129473" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00175137275"/>
      <inertia ixx="3.67595435e-08" ixy="0" ixz="0" iyy="3.67595435e-08" iyz="0" izz="3.67595435e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00724378855"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00724378855"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="-0.0112330225 0 0.118906636" rpy="0 -0.0219293753 0"/>
    <axis xyz="0.0310929853 0.999350527 0.0182139914"/>
    <limit lower="-0.259615433" upper="0.259615433" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.023644395" rpy="0 0 0"/>
      <mass value="0.00757310729"/>
      <inertia ixx="8.11464418e-07" ixy="0" ixz="0" iyy="8.11464418e-07" iyz="0" izz="2.64919777e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.023644395" rpy="0 0 0"/>
      <geometry>
        <box size="0.0144875771 0.0144875771 0.032801213"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.023644395" rpy="0 0 0"/>
      <geometry>
        <box size="0.0144875771 0.0144875771 0.032801213"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.996869897 0.0630159935 -0.0477429951"/>
    <limit lower="-0.344912302" upper="1.85325673" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0135842962" rpy="0 0 0"/>
      <mass value="0.0054252186"/>
      <inertia ixx="4.15782507e-07" ixy="0" ixz="0" iyy="4.15782507e-07" iyz="0" izz="1.64143394e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0135842962" rpy="0 0 0"/>
      <geometry>
        <box size="0.0134734467 0.0134734467 0.0271685925"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0135842962" rpy="0 0 0"/>
      <geometry>
        <box size="0.0134734467 0.0134734467 0.0271685925"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0400450015" rpy="0 0 0"/>
    <axis xyz="0.990859955 -0.0714689968 -0.114405995"/>
    <limit lower="-0.210201158" upper="1.85550944" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00673672335" rpy="0 0 0"/>
      <mass value="0.00140872893"/>
      <inertia ixx="2.55731869e-08" ixy="0" ixz="0" iyy="2.55731869e-08" iyz="0" izz="2.55731869e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00673672335" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00673672335"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00673672335" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00673672335"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0339053158" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00492521573"/>
      <inertia ixx="2.05959213e-07" ixy="0" ixz="0" iyy="2.05959213e-07" iyz="0" izz="2.05959213e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0102246391"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0102246391"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0286735768 -0.0269584605 0.0406920649" rpy="0 0.910523127 0"/>
    <axis xyz="0.0270380114 0.00140200059 -0.999633423"/>
    <limit lower="-0.622038708" upper="0.622038708" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0257334245" rpy="0 0 0"/>
      <mass value="0.014267781"/>
      <inertia ixx="1.64110714e-06" ixy="0" ixz="0" iyy="1.64110714e-06" iyz="0" izz="9.94400083e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0257334245" rpy="0 0 0"/>
      <geometry>
        <box size="0.0204492782 0.0204492782 0.0310175709"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0257334245" rpy="0 0 0"/>
      <geometry>
        <box size="0.0204492782 0.0204492782 0.0310175709"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.946834668 -0.319553888 0.0372749869"/>
    <limit lower="-0.135618769" upper="1.85870068" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0120316686" rpy="0 0 0"/>
      <mass value="0.00998968328"/>
      <inertia ixx="7.96215477e-07" ixy="0" ixz="0" iyy="7.96215477e-07" iyz="0" izz="6.28352932e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0120316686" rpy="0 0 0"/>
      <geometry>
        <box size="0.0194268143 0.0194268143 0.0240633372"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0120316686" rpy="0 0 0"/>
      <geometry>
        <box size="0.0194268143 0.0194268143 0.0240633372"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.04124221" rpy="0 0 0"/>
    <axis xyz="0.0246900064 -0.99885626 -0.0409460107"/>
    <limit lower="-0.0533314669" upper="1.48085802" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00971340715" rpy="0 0 0"/>
      <mass value="0.00422275683"/>
      <inertia ixx="1.59367313e-07" ixy="0" ixz="0" iyy="1.59367313e-07" iyz="0" izz="1.59367313e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00971340715" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00971340715"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00971340715" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00971340715"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0337767443" rpy="0 0 0"/>
  </joint>
</robot>
