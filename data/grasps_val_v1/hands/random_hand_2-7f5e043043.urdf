<?xml version="1.0"?>
<robot name="random_hand_2">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0317726079" rpy="0 0 0"/>
      <mass value="0.24795404"/>
      <inertia ixx="0.0001534298" ixy="0" ixz="0" iyy="0.0001534298" iyz="0" izz="0.000139986761"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0317726079" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0336026003" length="0.0635452158"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0317726079" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0336026003" length="0.0635452158"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0424622786" rpy="0 0 0"/>
      <mass value="0.282794887"/>
      <inertia ixx="0.000193857852" ixy="0" ixz="0" iyy="0.000382966731" iyz="0" izz="0.000236896625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0424622786" rpy="0 0 0"/>
      <geometry>
        <box size="0.0950708669 0.0318418376 0.0849245572"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0424622786" rpy="0 0 0"/>
      <geometry>
        <box size="0.0950708669 0.0318418376 0.0849245572"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0711234025" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.467202844" upper="0.436400539" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0219076493" rpy="0 0 0"/>
      <mass value="0.0106199404"/>
      <inertia ixx="1.88521163e-06" ixy="0" ixz="0" iyy="1.88521163e-06" iyz="0" izz="3.72431008e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0219076493" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00837484684" length="0.0438152987"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0219076493" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00837484684" length="0.0438152987"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0364728544 0 0.0869688211" rpy="0 0.0728741931 0"/>
    <axis xyz="0.991912667 0.117593961 0.047758984"/>
    <limit lower="-0.18518154" upper="1.68563119" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0122204688" rpy="0 0 0"/>
      <mass value="0.00512365718"/>
      <inertia ixx="3.32758757e-07" ixy="0" ixz="0" iyy="3.32758757e-07" iyz="0" izz="1.55406691e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0122204688" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00778860756" length="0.0244409376"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0122204688" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00778860756" length="0.0244409376"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0438152987" rpy="0 0 0"/>
    <axis xyz="0.993356275 -0.0561650156 -0.100443028"/>
    <limit lower="-0.112065988" upper="1.79446543" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00867509017" rpy="0 0 0"/>
      <mass value="0.00314580713"/>
      <inertia ixx="1.20177568e-07" ixy="0" ixz="0" iyy="1.20177568e-07" iyz="0" izz="8.25253998e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00867509017" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00724340503" length="0.0173501803"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00867509017" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00724340503" length="0.0173501803"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0244409376" rpy="0 0 0"/>
    <axis xyz="0.999607089 0.0143800013 0.0240600021"/>
    <limit lower="-0.0482587053" upper="1.50673032" effort="5" velocity="3"/>
  </joint>
  <link name="index_j4_link">
    <inertial>
      <origin xyz="0 0 0.00491177309" rpy="0 0 0"/>
      <mass value="0.00154050207"/>
      <inertia ixx="2.98649393e-08" ixy="0" ixz="0" iyy="2.98649393e-08" iyz="0" izz="3.49529414e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00491177309" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00673636668" length="0.00982354618"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00491177309" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00673636668" length="0.00982354618"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j4" type="revolute">
    <parent link="index_j3_link"/>
    <child link="index_j4_link"/>
    <origin xyz="0 0 0.0173501803" rpy="0 0 0"/>
    <axis xyz="0.99999983 -0.000227999961 -0.000536999909"/>
    <limit lower="-0.107618654" upper="1.43731776" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00654903078" rpy="0 0 0"/>
      <mass value="0.00129423276"/>
      <inertia ixx="2.22037559e-08" ixy="0" ixz="0" iyy="2.22037559e-08" iyz="0" izz="2.22037559e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00654903078" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00654903078"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00654903078" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00654903078"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j4_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.016372577" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00501612582"/>
      <inertia ixx="2.12334141e-07" ixy="0" ixz="0" iyy="2.12334141e-07" iyz="0" izz="2.12334141e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0102871651"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0102871651"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="0.0126476885 0 0.0980195202" rpy="0 0.0252705775 0"/>
    <axis xyz="0.0531150248 0.998586465 -0.00196600092"/>
    <limit lower="-0.382572248" upper="0.382572248" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0221414479" rpy="0 0 0"/>
      <mass value="0.00867040241"/>
      <inertia ixx="6.35521261e-07" ixy="0" ixz="0" iyy="6.35521261e-07" iyz="0" izz="4.58775985e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0221414479" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0102871651" length="0.0237085656"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0221414479" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0102871651" length="0.0237085656"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.99543018 0.0614410111 0.0731010132"/>
    <limit lower="-0.138668069" upper="1.278843" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0100175377" rpy="0 0 0"/>
      <mass value="0.0063371043"/>
      <inertia ixx="3.56985119e-07" ixy="0" ixz="0" iyy="3.56985119e-07" iyz="0" izz="2.90013473e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0100175377" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00956706352" length="0.0200350755"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0100175377" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00956706352" length="0.0200350755"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0339957306" rpy="0 0 0"/>
    <axis xyz="0.999890108 -0.0126590014 -0.00771500083"/>
    <limit lower="-0.179025499" upper="1.63419069" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.00467977197" rpy="0 0 0"/>
      <mass value="0.00256047451"/>
      <inertia ixx="6.93655146e-08" ixy="0" ixz="0" iyy="6.93655146e-08" iyz="0" izz="1.01347648e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00467977197" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00889736907" length="0.00935954394"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00467977197" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00889736907" length="0.00935954394"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0200350755" rpy="0 0 0"/>
    <axis xyz="0.999750467 0.000132000062 0.0223380104"/>
    <limit lower="-0.133954752" upper="1.55458604" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00623969596" rpy="0 0 0"/>
      <mass value="0.00111936463"/>
      <inertia ixx="1.743245e-08" ixy="0" ixz="0" iyy="1.743245e-08" iyz="0" izz="1.743245e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00623969596" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00623969596"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00623969596" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00623969596"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j3_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0155992399" rpy="0 0 0"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0248702642" rpy="0 0 0"/>
      <mass value="0.0165465924"/>
      <inertia ixx="3.8097242e-06" ixy="0" ixz="0" iyy="3.8097242e-06" iyz="0" izz="7.96405391e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0248702642" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00981132831" length="0.0497405284"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0248702642" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00981132831" length="0.0497405284"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="palm"/>
    <child link="ring_j1_link"/>
    <origin xyz="-0.0137972914 0 0.0876806657" rpy="0 -0.0275675292 0"/>
    <axis xyz="0.991800057 0.0707060041 0.106458006"/>
    <limit lower="-0.0754022999" upper="1.20898177" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.00658263317" rpy="0 0 0"/>
      <mass value="0.00378785828"/>
      <inertia ixx="1.33552204e-07" ixy="0" ixz="0" iyy="1.33552204e-07" iyz="0" izz="1.57683133e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00658263317" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00912453533" length="0.0131652663"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00658263317" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00912453533" length="0.0131652663"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0497405284" rpy="0 0 0"/>
    <axis xyz="0.993176191 -0.115365022 0.0170870033"/>
    <limit lower="-0.329890687" upper="1.88731834" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00877684423" rpy="0 0 0"/>
      <mass value="0.00311527555"/>
      <inertia ixx="9.59916019e-08" ixy="0" ixz="0" iyy="9.59916019e-08" iyz="0" izz="9.59916019e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00877684423" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00877684423"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00877684423" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00877684423"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j2_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0219421106" rpy="0 0 0"/>
  </joint>
  <link name="pinky_j0_link">
    <inertial>
      <origin xyz="0 0 0.00403392733" rpy="0 0 0"/>
      <mass value="0.00167470732"/>
      <inertia ixx="3.4232728e-08" ixy="0" ixz="0" iyy="3.4232728e-08" iyz="0" izz="5.0297595e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00403392733" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00775031132" length="0.00806785466"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00403392733" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00775031132" length="0.00806785466"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j0" type="revolute">
    <parent link="palm"/>
    <child link="pinky_j0_link"/>
    <origin xyz="-0.0364728544 0 0.0863887134" rpy="0 -0.0728741931 0"/>
    <axis xyz="0.0332750149 0.999218447 -0.0213370096"/>
    <limit lower="-0.409392315" upper="0.409392315" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j1_link">
    <inertial>
      <origin xyz="0 0 0.0180723859" rpy="0 0 0"/>
      <mass value="0.00750285131"/>
      <inertia ixx="9.29507303e-07" ixy="0" ixz="0" iyy="9.29507303e-07" iyz="0" izz="2.25338106e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0180723859" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00775031132" length="0.0361447717"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0180723859" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00775031132" length="0.0361447717"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j1" type="revolute">
    <parent link="pinky_j0_link"/>
    <child link="pinky_j1_link"/>
    <origin xyz="0 0 0.00806785466" rpy="0 0 0"/>
    <axis xyz="0.99041573 -0.115511969 -0.0757209794"/>
    <limit lower="-0.329197797" upper="1.3463418" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j2_link">
    <inertial>
      <origin xyz="0 0 0.00962612602" rpy="0 0 0"/>
      <mass value="0.00345643416"/>
      <inertia ixx="1.51652748e-07" ixy="0" ixz="0" iyy="1.51652748e-07" iyz="0" izz="8.9784731e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00962612602" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00720778952" length="0.019252252"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00962612602" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00720778952" length="0.019252252"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j2" type="revolute">
    <parent link="pinky_j1_link"/>
    <child link="pinky_j2_link"/>
    <origin xyz="0 0 0.0361447717" rpy="0 0 0"/>
    <axis xyz="0.99553264 0.0917309668 0.0223649919"/>
    <limit lower="-0.190147957" upper="1.66808353" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j3_link">
    <inertial>
      <origin xyz="0 0 0.00651517258" rpy="0 0 0"/>
      <mass value="0.0020233386"/>
      <inertia ixx="5.13574504e-08" ixy="0" ixz="0" iyy="5.13574504e-08" iyz="0" izz="4.5457826e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00651517258" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00670324426" length="0.0130303452"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00651517258" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00670324426" length="0.0130303452"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j3" type="revolute">
    <parent link="pinky_j2_link"/>
    <child link="pinky_j3_link"/>
    <origin xyz="0 0 0.019252252" rpy="0 0 0"/>
    <axis xyz="0.991011284 0.0555910159 0.121681035"/>
    <limit lower="-0.00817722735" upper="1.63023956" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_tip">
    <inertial>
      <origin xyz="0 0 -0.00670324426" rpy="0 0 0"/>
      <mass value="0.0013878305"/>
      <inertia ixx="2.49440237e-08" ixy="0" ixz="0" iyy="2.49440237e-08" iyz="0" izz="2.49440237e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00670324426" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00670324426"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00670324426" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00670324426"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_tip_joint" type="fixed">
    <parent link="pinky_j3_link"/>
    <child link="pinky_tip"/>
    <origin xyz="0 0 0.0197335894" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.023185681" rpy="0 0 0"/>
      <mass value="0.0111580737"/>
      <inertia ixx="2.19367117e-06" ixy="0" ixz="0" iyy="2.19367117e-06" iyz="0" izz="3.88468709e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.023185681" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00834446326" length="0.0463713621"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.023185681" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00834446326" length="0.0463713621"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0444762881 -0.0273172673 0.0251724905" rpy="0 0.767962085 0"/>
    <axis xyz="0.666990893 -0.74499388 -0.0103569983"/>
    <limit lower="-0.0113057061" upper="1.23079138" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0115311403" rpy="0 0 0"/>
      <mass value="0.00500828269"/>
      <inertia ixx="3.00660647e-07" ixy="0" ixz="0" iyy="3.00660647e-07" iyz="0" izz="1.57363086e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0115311403" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0079272401" length="0.0230622806"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0115311403" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0079272401" length="0.0230622806"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0463713621" rpy="0 0 0"/>
    <axis xyz="0.189530898 -0.981847471 0.00731999606"/>
    <limit lower="-0.248752727" upper="1.27383633" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.0079272401" rpy="0 0 0"/>
      <mass value="0.00229534162"/>
      <inertia ixx="5.76967495e-08" ixy="0" ixz="0" iyy="5.76967495e-08" iyz="0" izz="5.76967495e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0079272401" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0079272401"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0079272401" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0079272401"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0309895207" rpy="0 0 0"/>
  </joint>
</robot>
