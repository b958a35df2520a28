<?xml version="1.0"?>
<robot name="random_hand_29">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0265249505" rpy="0 0 0"/>
      <mass value="0.101516219"/>
      <inertia ixx="3.7861499e-05" ixy="0" ixz="0" iyy="3.7861499e-05" iyz="0" izz="2.8106951e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0265249505" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0235317459" length="0.0530499009"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0265249505" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0235317459" length="0.0530499009"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0476580575" rpy="0 0 0"/>
      <mass value="0.281416327"/>
      <inertia ixx="0.000229937038" ixy="0" ixz="0" iyy="0.000447809115" iyz="0" izz="0.000251627345"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0476580575" rpy="0 0 0"/>
      <geometry>
        <box size="0.100050327 0.0268269785 0.0953161149"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0476580575" rpy="0 0 0"/>
      <geometry>
        <box size="0.100050327 0.0268269785 0.0953161149"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0588631978" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.361930069" upper="0.403674686" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0257633289" rpy="0 0 0"/>
      <mass value="0.0114844522"/>
      <inertia ixx="2.73484812e-06" ixy="0" ixz="0" iyy="2.73484812e-06" iyz="0" izz="3.8783291e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0257633289" rpy="0 0 0"/>
      <geometry>
        <box size="0.0142345195 0.0142345195 0.0515266578"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0257633289" rpy="0 0 0"/>
      <geometry>
        <box size="0.0142345195 0.0142345195 0.0515266578"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.038422545 0 0.095429741" rpy="0 0.0214856899 0"/>
    <axis xyz="0.999998059 0.00158200009 -0.00117400007"/>
    <limit lower="-0.254529237" upper="1.73253897" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0102887096" rpy="0 0 0"/>
      <mass value="0.00396675257"/>
      <inertia ixx="1.97900477e-07" ixy="0" ixz="0" iyy="1.97900477e-07" iyz="0" izz="1.15860496e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0102887096" rpy="0 0 0"/>
      <geometry>
        <box size="0.0132381032 0.0132381032 0.0205774191"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0102887096" rpy="0 0 0"/>
      <geometry>
        <box size="0.0132381032 0.0132381032 0.0205774191"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0515266578" rpy="0 0 0"/>
    <axis xyz="0.996756157 0.0638310101 0.0490180077"/>
    <limit lower="-0.256167116" upper="1.46697605" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00661905158" rpy="0 0 0"/>
      <mass value="0.00133619115"/>
      <inertia ixx="2.34163992e-08" ixy="0" ixz="0" iyy="2.34163992e-08" iyz="0" izz="2.34163992e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00661905158" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00661905158"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00661905158" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00661905158"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0271964707" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00253221985"/>
      <inertia ixx="6.79581387e-08" ixy="0" ixz="0" iyy="6.79581387e-08" iyz="0" izz="6.79581387e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00819105869"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00819105869"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="0.0152002599 0 0.105753027" rpy="0 0.00849990731 0"/>
    <axis xyz="-0.0161490006 0.999498034 -0.0272560009"/>
    <limit lower="-0.586447469" upper="0.586447469" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0286019165" rpy="0 0 0"/>
      <mass value="0.0120510255"/>
      <inertia ixx="1.9430132e-06" ixy="0" ixz="0" iyy="1.9430132e-06" iyz="0" izz="5.39029859e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0286019165" rpy="0 0 0"/>
      <geometry>
        <box size="0.0163821174 0.0163821174 0.0408217157"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0286019165" rpy="0 0 0"/>
      <geometry>
        <box size="0.0163821174 0.0163821174 0.0408217157"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.999910645 -0.0095919966 0.0093109967"/>
    <limit lower="-0.124971997" upper="1.78419043" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.00669373728" rpy="0 0 0"/>
      <mass value="0.00341819873"/>
      <inertia ixx="1.17170426e-07" ixy="0" ixz="0" iyy="1.17170426e-07" iyz="0" izz="1.32236706e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00669373728" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152353692 0.0152353692 0.0133874746"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00669373728" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152353692 0.0152353692 0.0133874746"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0490127744" rpy="0 0 0"/>
    <axis xyz="0.999997638 0.00120299956 0.00180999935"/>
    <limit lower="-0.188351485" upper="1.34029376" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00761768458" rpy="0 0 0"/>
      <mass value="0.00203680876"/>
      <inertia ixx="4.72776867e-08" ixy="0" ixz="0" iyy="4.72776867e-08" iyz="0" izz="4.72776867e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00761768458" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00761768458"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00761768458" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00761768458"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0210051592" rpy="0 0 0"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0271532607" rpy="0 0 0"/>
      <mass value="0.0286010213"/>
      <inertia ixx="8.17030892e-06" ixy="0" ixz="0" iyy="8.17030892e-06" iyz="0" izz="2.28227073e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0271532607" rpy="0 0 0"/>
      <geometry>
        <box size="0.0218810639 0.0218810639 0.0543065215"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0271532607" rpy="0 0 0"/>
      <geometry>
        <box size="0.0218810639 0.0218810639 0.0543065215"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="palm"/>
    <child link="ring_j1_link"/>
    <origin xyz="-0.0112368901 0 0.0971310623" rpy="0 -0.00628361129 0"/>
    <axis xyz="0.991858454 -0.104404048 -0.0729150334"/>
    <limit lower="-0.239866465" upper="1.56255454" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.0183340296" rpy="0 0 0"/>
      <mass value="0.0167025729"/>
      <inertia ixx="2.44782359e-06" ixy="0" ixz="0" iyy="2.44782359e-06" iyz="0" izz="1.15274937e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0183340296" rpy="0 0 0"/>
      <geometry>
        <box size="0.0203493895 0.0203493895 0.0366680591"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0183340296" rpy="0 0 0"/>
      <geometry>
        <box size="0.0203493895 0.0203493895 0.0366680591"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0543065215" rpy="0 0 0"/>
    <axis xyz="0.997929544 0.0620939716 -0.0167619923"/>
    <limit lower="-0.0837618999" upper="1.3172198" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j3_link">
    <inertial>
      <origin xyz="0 0 0.00915524242" rpy="0 0 0"/>
      <mass value="0.00721375177"/>
      <inertia ixx="4.16850802e-07" ixy="0" ixz="0" iyy="4.16850802e-07" iyz="0" izz="4.30604544e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00915524242" rpy="0 0 0"/>
      <geometry>
        <box size="0.0189249322 0.0189249322 0.0183104848"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00915524242" rpy="0 0 0"/>
      <geometry>
        <box size="0.0189249322 0.0189249322 0.0183104848"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_j2_link"/>
    <child link="ring_j3_link"/>
    <origin xyz="0 0 0.0366680591" rpy="0 0 0"/>
    <axis xyz="0.99983353 0.0134739937 -0.0123029942"/>
    <limit lower="-0.17834643" upper="1.66661635" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.0094624661" rpy="0 0 0"/>
      <mass value="0.00390386063"/>
      <inertia ixx="1.39817962e-07" ixy="0" ixz="0" iyy="1.39817962e-07" iyz="0" izz="1.39817962e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0094624661" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0094624661"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0094624661" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0094624661"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j3_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0277729509" rpy="0 0 0"/>
  </joint>
  <link name="pinky_j1_link">
    <inertial>
      <origin xyz="0 0 0.0269395979" rpy="0 0 0"/>
      <mass value="0.024125812"/>
      <inertia ixx="6.65477724e-06" ixy="0" ixz="0" iyy="6.65477724e-06" iyz="0" izz="1.63681215e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0269395979" rpy="0 0 0"/>
      <geometry>
        <box size="0.0201759538 0.0201759538 0.0538791958"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0269395979" rpy="0 0 0"/>
      <geometry>
        <box size="0.0201759538 0.0201759538 0.0538791958"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j1" type="revolute">
    <parent link="palm"/>
    <child link="pinky_j1_link"/>
    <origin xyz="-0.038422545 0 0.0976262023" rpy="0 -0.0214856899 0"/>
    <axis xyz="0.997819848 -0.0351089947 0.0558829915"/>
    <limit lower="-0.223063295" upper="1.47048607" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j2_link">
    <inertial>
      <origin xyz="0 0 0.0104671309" rpy="0 0 0"/>
      <mass value="0.00810745196"/>
      <inertia ixx="5.33955025e-07" ixy="0" ixz="0" iyy="5.33955025e-07" iyz="0" izz="4.75737275e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0104671309" rpy="0 0 0"/>
      <geometry>
        <box size="0.0187636371 0.0187636371 0.0209342618"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0104671309" rpy="0 0 0"/>
      <geometry>
        <box size="0.0187636371 0.0187636371 0.0209342618"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j2" type="revolute">
    <parent link="pinky_j1_link"/>
    <child link="pinky_j2_link"/>
    <origin xyz="0 0 0.0538791958" rpy="0 0 0"/>
    <axis xyz="0.991153068 0.0664400045 0.114897008"/>
    <limit lower="-0.163137971" upper="1.53870297" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_tip">
    <inertial>
      <origin xyz="0 0 -0.00938181853" rpy="0 0 0"/>
      <mass value="0.00380489239"/>
      <inertia ixx="1.33960397e-07" ixy="0" ixz="0" iyy="1.33960397e-07" iyz="0" izz="1.33960397e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00938181853" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00938181853"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00938181853" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00938181853"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_tip_joint" type="fixed">
    <parent link="pinky_j2_link"/>
    <child link="pinky_tip"/>
    <origin xyz="0 0 0.0303160803" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00288036296"/>
      <inertia ixx="8.4233431e-08" ixy="0" ixz="0" iyy="8.4233431e-08" iyz="0" izz="8.4233431e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00855044349"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00855044349"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0426474397 -0.0246550452 0.0386272661" rpy="0 0.622085421 0"/>
    <axis xyz="-0.0205240088 -0.0519180221 -0.998440426"/>
    <limit lower="-0.511561422" upper="0.511561422" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0211737202" rpy="0 0 0"/>
      <mass value="0.00812142161"/>
      <inertia ixx="6.29294306e-07" ixy="0" ixz="0" iyy="6.29294306e-07" iyz="0" izz="3.95838543e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0211737202" rpy="0 0 0"/>
      <geometry>
        <box size="0.017100887 0.017100887 0.0252465534"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0211737202" rpy="0 0 0"/>
      <geometry>
        <box size="0.017100887 0.017100887 0.0252465534"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.245535973 -0.967962892 -0.0525349941"/>
    <limit lower="-0.161048097" upper="1.69527902" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0140396107" rpy="0 0 0"/>
      <mass value="0.00815196354"/>
      <inertia ixx="7.14906872e-07" ixy="0" ixz="0" iyy="7.14906872e-07" iyz="0" izz="3.58587761e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0140396107" rpy="0 0 0"/>
      <geometry>
        <box size="0.0162458426 0.0162458426 0.0280792213"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0140396107" rpy="0 0 0"/>
      <geometry>
        <box size="0.0162458426 0.0162458426 0.0280792213"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0337969969" rpy="0 0 0"/>
    <axis xyz="0.940344328 -0.340220119 0.00167800059"/>
    <limit lower="-0.337593777" upper="1.78146283" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00812292131" rpy="0 0 0"/>
      <mass value="0.00246955119"/>
      <inertia ixx="6.51782232e-08" ixy="0" ixz="0" iyy="6.51782232e-08" iyz="0" izz="6.51782232e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00812292131" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00812292131"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00812292131" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00812292131"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0362021426" rpy="0 0 0"/>
  </joint>
</robot>
