<?xml version="1.0"?>
<robot name="random_hand_19">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0321895316" rpy="0 0 0"/>
      <mass value="0.164247121"/>
      <inertia ixx="8.70434461e-05" ixy="0" ixz="0" iyy="8.70434461e-05" iyz="0" izz="6.06287099e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0321895316" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0271709785" length="0.0643790632"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0321895316" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0271709785" length="0.0643790632"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0108847731" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0108847731" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0108847731" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.076118867" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.234055163" upper="0.226315821" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0581467336" rpy="0 0 0"/>
      <mass value="0.234808474"/>
      <inertia ixx="0.000274676122" ixy="0" ixz="0" iyy="0.000393074065" iyz="0" izz="0.000138485213"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0581467336" rpy="0 0 0"/>
      <geometry>
        <box size="0.0810189398 0.0226557898 0.116293467"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0581467336" rpy="0 0 0"/>
      <geometry>
        <box size="0.0810189398 0.0226557898 0.116293467"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0217695462" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.224651604" upper="0.361434388" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0.00706622613" rpy="0 0 0"/>
      <mass value="0.00739448336"/>
      <inertia ixx="4.16178342e-07" ixy="0" ixz="0" iyy="4.16178342e-07" iyz="0" izz="5.86211332e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00706622613" rpy="0 0 0"/>
      <geometry>
        <box size="0.0218096558 0.0218096558 0.0141324523"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00706622613" rpy="0 0 0"/>
      <geometry>
        <box size="0.0218096558 0.0218096558 0.0141324523"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0 0 0.118039551" rpy="0 0 0"/>
    <axis xyz="-0.0226669944 0.999573751 -0.0183989954"/>
    <limit lower="-0.363877041" upper="0.363877041" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0239458986" rpy="0 0 0"/>
      <mass value="0.0250582908"/>
      <inertia ixx="5.78279641e-06" ixy="0" ixz="0" iyy="5.78279641e-06" iyz="0" izz="1.9865423e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0239458986" rpy="0 0 0"/>
      <geometry>
        <box size="0.0218096558 0.0218096558 0.0478917972"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0239458986" rpy="0 0 0"/>
      <geometry>
        <box size="0.0218096558 0.0218096558 0.0478917972"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0141324523" rpy="0 0 0"/>
    <axis xyz="0.996923316 -0.0672780214 -0.0402190128"/>
    <limit lower="-0.189105926" upper="1.74400727" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0109343443" rpy="0 0 0"/>
      <mass value="0.00989643891"/>
      <inertia ixx="7.33688018e-07" ixy="0" ixz="0" iyy="7.33688018e-07" iyz="0" izz="6.7856463e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0109343443" rpy="0 0 0"/>
      <geometry>
        <box size="0.0202829799 0.0202829799 0.0218686887"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0109343443" rpy="0 0 0"/>
      <geometry>
        <box size="0.0202829799 0.0202829799 0.0218686887"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0478917972" rpy="0 0 0"/>
    <axis xyz="0.999220501 -0.0186429907 0.0347969826"/>
    <limit lower="-0.123544907" upper="1.58043309" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.01014149" rpy="0 0 0"/>
      <mass value="0.00480603123"/>
      <inertia ixx="1.97719776e-07" ixy="0" ixz="0" iyy="1.97719776e-07" iyz="0" izz="1.97719776e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.01014149" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.01014149"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.01014149" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.01014149"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0320101786" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00277416707"/>
      <inertia ixx="7.91213123e-08" ixy="0" ixz="0" iyy="7.91213123e-08" iyz="0" izz="7.91213123e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00844404306"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00844404306"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0384982536 -0.0233149117 0.038455377" rpy="0 0.907336968 0"/>
    <axis xyz="0.0154039982 0.0643129924 -0.997810882"/>
    <limit lower="-0.967388462" upper="0.967388462" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.023853775" rpy="0 0 0"/>
      <mass value="0.00966893485"/>
      <inertia ixx="9.95132258e-07" ixy="0" ixz="0" iyy="9.95132258e-07" iyz="0" izz="4.59608713e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.023853775" rpy="0 0 0"/>
      <geometry>
        <box size="0.0168880861 0.0168880861 0.0308194638"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.023853775" rpy="0 0 0"/>
      <geometry>
        <box size="0.0168880861 0.0168880861 0.0308194638"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.993643366 -0.101566037 0.0485510179"/>
    <limit lower="-0.300153799" upper="1.70505938" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0132405356" rpy="0 0 0"/>
      <mass value="0.00749784253"/>
      <inertia ixx="5.98981934e-07" ixy="0" ixz="0" iyy="5.98981934e-07" iyz="0" izz="3.21657102e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0132405356" rpy="0 0 0"/>
      <geometry>
        <box size="0.0160436818 0.0160436818 0.0264810713"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0132405356" rpy="0 0 0"/>
      <geometry>
        <box size="0.0160436818 0.0160436818 0.0264810713"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0392635069" rpy="0 0 0"/>
    <axis xyz="0.821589217 -0.56957715 0.0239380063"/>
    <limit lower="-0.12673456" upper="1.27193639" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.0065752866" rpy="0 0 0"/>
      <mass value="0.00336041302"/>
      <inertia ixx="1.1348138e-07" ixy="0" ixz="0" iyy="1.1348138e-07" iyz="0" izz="1.30105813e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0065752866" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152414977 0.0152414977 0.0131505732"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0065752866" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152414977 0.0152414977 0.0131505732"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0264810713" rpy="0 0 0"/>
    <axis xyz="0.994391862 -0.105504985 0.00731599898"/>
    <limit lower="-0.344600386" upper="1.60633652" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00762074886" rpy="0 0 0"/>
      <mass value="0.00203926772"/>
      <inertia ixx="4.73728523e-08" ixy="0" ixz="0" iyy="4.73728523e-08" iyz="0" izz="4.73728523e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00762074886" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00762074886"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00762074886" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00762074886"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0207713221" rpy="0 0 0"/>
  </joint>
</robot>
