<?xml version="1.0"?>
<robot name="random_hand_1">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0587615924" rpy="0 0 0"/>
      <mass value="0.255903976"/>
      <inertia ixx="0.000303457986" ixy="0" ixz="0" iyy="0.000494341345" iyz="0" izz="0.000208721217"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0587615924" rpy="0 0 0"/>
      <geometry>
        <box size="0.0967948685 0.0204507134 0.117523185"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0587615924" rpy="0 0 0"/>
      <geometry>
        <box size="0.0967948685 0.0204507134 0.117523185"/>
      </geometry>
    </collision>
  </link>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0042679924"/>
      <inertia ixx="1.62222787e-07" ixy="0" ixz="0" iyy="1.62222787e-07" iyz="0" izz="1.62222787e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00974796844"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00974796844"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0356780917 0 0.128320407" rpy="0 0.0501470984 0"/>
    <axis xyz="-0.00727600007 0.99996601 -0.00387800004"/>
    <limit lower="-0.500145869" upper="0.500145869" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0325268011" rpy="0 0 0"/>
      <mass value="0.0190476922"/>
      <inertia ixx="3.89778073e-06" ixy="0" ixz="0" iyy="3.89778073e-06" iyz="0" izz="1.20664449e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0325268011" rpy="0 0 0"/>
      <geometry>
        <box size="0.0194959369 0.0194959369 0.0455576653"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0325268011" rpy="0 0 0"/>
      <geometry>
        <box size="0.0194959369 0.0194959369 0.0455576653"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.993367178 0.0819980147 -0.0806100145"/>
    <limit lower="-0.131778586" upper="1.74367818" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0112095684" rpy="0 0 0"/>
      <mass value="0.00810710295"/>
      <inertia ixx="5.61659334e-07" ixy="0" ixz="0" iyy="5.61659334e-07" iyz="0" izz="4.44189773e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0112095684" rpy="0 0 0"/>
      <geometry>
        <box size="0.0181312213 0.0181312213 0.0224191367"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0112095684" rpy="0 0 0"/>
      <geometry>
        <box size="0.0181312213 0.0181312213 0.0224191367"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0553056338" rpy="0 0 0"/>
    <axis xyz="0.999963221 -0.00614000136 0.00598800133"/>
    <limit lower="-0.189232441" upper="1.24364471" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00906561065" rpy="0 0 0"/>
      <mass value="0.00343298956"/>
      <inertia ixx="1.12856506e-07" ixy="0" ixz="0" iyy="1.12856506e-07" iyz="0" izz="1.12856506e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00906561065" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00906561065"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00906561065" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00906561065"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0314847474" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0313061214" rpy="0 0 0"/>
      <mass value="0.0140358962"/>
      <inertia ixx="4.82376961e-06" ixy="0" ixz="0" iyy="4.82376961e-06" iyz="0" izz="4.76735068e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0313061214" rpy="0 0 0"/>
      <geometry>
        <box size="0.0142755911 0.0142755911 0.0626122428"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0313061214" rpy="0 0 0"/>
      <geometry>
        <box size="0.0142755911 0.0142755911 0.0626122428"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="0.0141436691 0 0.119894949" rpy="0 0.0198795377 0"/>
    <axis xyz="0.999994665 0.000337999887 -0.00324899891"/>
    <limit lower="-0.0864394273" upper="1.30354543" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0195915374" rpy="0 0 0"/>
      <mass value="0.00759705548"/>
      <inertia ixx="1.08357656e-06" ixy="0" ixz="0" iyy="1.08357656e-06" iyz="0" izz="2.23176337e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0195915374" rpy="0 0 0"/>
      <geometry>
        <box size="0.0132762998 0.0132762998 0.0391830749"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0195915374" rpy="0 0 0"/>
      <geometry>
        <box size="0.0132762998 0.0132762998 0.0391830749"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0626122428" rpy="0 0 0"/>
    <axis xyz="0.995723572 0.0312939866 -0.0869209627"/>
    <limit lower="-0.0691725436" upper="1.33392675" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00663814988" rpy="0 0 0"/>
      <mass value="0.0013477907"/>
      <inertia ixx="2.37561771e-08" ixy="0" ixz="0" iyy="2.37561771e-08" iyz="0" izz="2.37561771e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00663814988" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00663814988"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00663814988" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00663814988"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0458212247" rpy="0 0 0"/>
  </joint>
  <link name="ring_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00575219853"/>
      <inertia ixx="2.66765035e-07" ixy="0" ixz="0" iyy="2.66765035e-07" iyz="0" izz="2.66765035e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0107675655"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0107675655"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j0" type="revolute">
    <parent link="palm"/>
    <child link="ring_j0_link"/>
    <origin xyz="-0.0107038355 0 0.130178389" rpy="0 -0.0150447029 0"/>
    <axis xyz="0.0423449829 0.999048596 0.0104309958"/>
    <limit lower="-0.309619355" upper="0.309619355" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.039970289" rpy="0 0 0"/>
      <mass value="0.0297948413"/>
      <inertia ixx="9.62114681e-06" ixy="0" ixz="0" iyy="9.62114681e-06" iyz="0" izz="2.30295189e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.039970289" rpy="0 0 0"/>
      <geometry>
        <box size="0.0215351311 0.0215351311 0.0584054469"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.039970289" rpy="0 0 0"/>
      <geometry>
        <box size="0.0215351311 0.0215351311 0.0584054469"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_j0_link"/>
    <child link="ring_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.990340976 -0.132432997 0.041063999"/>
    <limit lower="-0.297316309" upper="1.53754867" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.0230061332" rpy="0 0 0"/>
      <mass value="0.0203014588"/>
      <inertia ixx="4.26032255e-06" ixy="0" ixz="0" iyy="4.26032255e-06" iyz="0" izz="1.35717838e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0230061332" rpy="0 0 0"/>
      <geometry>
        <box size="0.0200276719 0.0200276719 0.0460122664"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0230061332" rpy="0 0 0"/>
      <geometry>
        <box size="0.0200276719 0.0200276719 0.0460122664"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0691730125" rpy="0 0 0"/>
    <axis xyz="0.989842323 0.0966940315 0.104223034"/>
    <limit lower="-0.114289039" upper="1.84336203" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j3_link">
    <inertial>
      <origin xyz="0 0 0.0139135125" rpy="0 0 0"/>
      <mass value="0.0106190655"/>
      <inertia ixx="9.92228951e-07" ixy="0" ixz="0" iyy="9.92228951e-07" iyz="0" izz="6.13990825e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0139135125" rpy="0 0 0"/>
      <geometry>
        <box size="0.0186257349 0.0186257349 0.0278270251"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0139135125" rpy="0 0 0"/>
      <geometry>
        <box size="0.0186257349 0.0186257349 0.0278270251"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_j2_link"/>
    <child link="ring_j3_link"/>
    <origin xyz="0 0 0.0460122664" rpy="0 0 0"/>
    <axis xyz="0.997087977 -0.0740389983 0.0182699996"/>
    <limit lower="-0.0810190504" upper="1.34817232" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00931286744" rpy="0 0 0"/>
      <mass value="0.00372161598"/>
      <inertia ixx="1.29109557e-07" ixy="0" ixz="0" iyy="1.29109557e-07" iyz="0" izz="1.29109557e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00931286744" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00931286744"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00931286744" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00931286744"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j3_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0371398925" rpy="0 0 0"/>
  </joint>
  <link name="pinky_j1_link">
    <inertial>
      <origin xyz="0 0 0.0342191726" rpy="0 0 0"/>
      <mass value="0.0282789942"/>
      <inertia ixx="1.19230061e-05" ixy="0" ixz="0" iyy="1.19230061e-05" iyz="0" izz="1.77045333e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0342191726" rpy="0 0 0"/>
      <geometry>
        <box size="0.0193814331 0.0193814331 0.0684383451"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0342191726" rpy="0 0 0"/>
      <geometry>
        <box size="0.0193814331 0.0193814331 0.0684383451"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j1" type="revolute">
    <parent link="palm"/>
    <child link="pinky_j1_link"/>
    <origin xyz="-0.0356780917 0 0.120825136" rpy="0 -0.0501470984 0"/>
    <axis xyz="0.998353033 -0.0573690019 -0.000135000005"/>
    <limit lower="-0.287499843" upper="1.47737931" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j2_link">
    <inertial>
      <origin xyz="0 0 0.00968216476" rpy="0 0 0"/>
      <mass value="0.00692042587"/>
      <inertia ixx="4.03615529e-07" ixy="0" ixz="0" iyy="4.03615529e-07" iyz="0" izz="3.74730672e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00968216476" rpy="0 0 0"/>
      <geometry>
        <box size="0.0180247328 0.0180247328 0.0193643295"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00968216476" rpy="0 0 0"/>
      <geometry>
        <box size="0.0180247328 0.0180247328 0.0193643295"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j2" type="revolute">
    <parent link="pinky_j1_link"/>
    <child link="pinky_j2_link"/>
    <origin xyz="0 0 0.0684383451" rpy="0 0 0"/>
    <axis xyz="0.993019778 0.114554974 0.0280869937"/>
    <limit lower="-0.128394019" upper="1.46629699" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_tip">
    <inertial>
      <origin xyz="0 0 -0.00901236641" rpy="0 0 0"/>
      <mass value="0.00337285611"/>
      <inertia ixx="1.09581057e-07" ixy="0" ixz="0" iyy="1.09581057e-07" iyz="0" izz="1.09581057e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00901236641" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00901236641"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00901236641" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00901236641"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_tip_joint" type="fixed">
    <parent link="pinky_j2_link"/>
    <child link="pinky_tip"/>
    <origin xyz="0 0 0.0283766959" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0267124306" rpy="0 0 0"/>
      <mass value="0.0279346196"/>
      <inertia ixx="7.7508288e-06" ixy="0" ixz="0" iyy="7.7508288e-06" iyz="0" izz="2.21308547e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0267124306" rpy="0 0 0"/>
      <geometry>
        <box size="0.0218023515 0.0218023515 0.0534248613"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0267124306" rpy="0 0 0"/>
      <geometry>
        <box size="0.0218023515 0.0218023515 0.0534248613"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0405510421 -0.0237045993 0.048987204" rpy="0 0.879281071 0"/>
    <axis xyz="-0.0116510003 -0.998916022 -0.045067001"/>
    <limit lower="-0.0829050136" upper="1.6885255" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0194990275" rpy="0 0 0"/>
      <mass value="0.0184030378"/>
      <inertia ixx="2.99025583e-06" ixy="0" ixz="0" iyy="2.99025583e-06" iyz="0" izz="1.31580688e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0194990275" rpy="0 0 0"/>
      <geometry>
        <box size="0.0207122339 0.0207122339 0.038998055"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0194990275" rpy="0 0 0"/>
      <geometry>
        <box size="0.0207122339 0.0207122339 0.038998055"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0534248613" rpy="0 0 0"/>
    <axis xyz="0.980593642 -0.195914928 0.00731099733"/>
    <limit lower="-0.144718586" upper="1.78777922" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.00780872059" rpy="0 0 0"/>
      <mass value="0.00665125594"/>
      <inertia ixx="3.49786186e-07" ixy="0" ixz="0" iyy="3.49786186e-07" iyz="0" izz="4.29193865e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00780872059" rpy="0 0 0"/>
      <geometry>
        <box size="0.0196766222 0.0196766222 0.0156174412"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00780872059" rpy="0 0 0"/>
      <geometry>
        <box size="0.0196766222 0.0196766222 0.0156174412"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.038998055" rpy="0 0 0"/>
    <axis xyz="0.471206913 -0.880719837 0.0479229912"/>
    <limit lower="-0.27886546" upper="1.39866454" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00983831112" rpy="0 0 0"/>
      <mass value="0.00438776087"/>
      <inertia ixx="1.69880702e-07" ixy="0" ixz="0" iyy="1.69880702e-07" iyz="0" izz="1.69880702e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00983831112" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00983831112"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00983831112" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00983831112"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0254557523" rpy="0 0 0"/>
  </joint>
</robot>
