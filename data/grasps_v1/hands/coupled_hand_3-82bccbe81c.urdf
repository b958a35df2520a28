<?xml version="1.0"?>
<robot name="coupled_hand_3">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand (coupled_hand) -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0212048696" rpy="0 0 0"/>
      <mass value="0.0685757753"/>
      <inertia ixx="1.83001128e-05" ixy="0" ixz="0" iyy="1.83001128e-05" iyz="0" izz="1.60436544e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0212048696" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0216312334" length="0.0424097391"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0212048696" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0216312334" length="0.0424097391"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0126943271" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0126943271" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0126943271" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.0492739472" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.440065074" upper="0.23281789" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0451799298" rpy="0 0 0"/>
      <mass value="0.181631409"/>
      <inertia ixx="0.000132159537" ixy="0" ixz="0" iyy="0.000212787247" iyz="0" izz="9.77796075e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0451799298" rpy="0 0 0"/>
      <geometry>
        <box size="0.0767691056 0.0238032489 0.0903598596"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0451799298" rpy="0 0 0"/>
      <geometry>
        <box size="0.0767691056 0.0238032489 0.0903598596"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0253886542" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.213947308" upper="0.274512966" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0.00645570565" rpy="0 0 0"/>
      <mass value="0.0051457179"/>
      <inertia ixx="2.19844155e-07" ixy="0" ixz="0" iyy="2.19844155e-07" iyz="0" izz="2.96719218e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00645570565" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0107390249" length="0.0129114113"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00645570565" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0107390249" length="0.0129114113"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0250496486 0 0.0914237592" rpy="0 0.0919501546 0"/>
    <axis xyz="0.0592710253 0.998234426 0.00387000165"/>
    <limit lower="-0.280232274" upper="0.280232274" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.020768306" rpy="0 0 0"/>
      <mass value="0.0165540143"/>
      <inertia ixx="2.85731959e-06" ixy="0" ixz="0" iyy="2.85731959e-06" iyz="0" izz="9.54559558e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.020768306" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0107390249" length="0.0415366121"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.020768306" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0107390249" length="0.0415366121"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0129114113" rpy="0 0 0"/>
    <axis xyz="0.999523916 0.0104859991 0.0290169975"/>
    <limit lower="-0.262009751" upper="1.59630108" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0176268571" rpy="0 0 0"/>
      <mass value="0.0121518677"/>
      <inertia ixx="1.56157824e-06" ixy="0" ixz="0" iyy="1.56157824e-06" iyz="0" izz="6.0605025e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0176268571" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00998729316" length="0.0352537143"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0176268571" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00998729316" length="0.0352537143"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0415366121" rpy="0 0 0"/>
    <axis xyz="0.999960386 -0.00882900341 0.00112900044"/>
    <limit lower="-0.139695268" upper="1.40657842" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00823700847" rpy="0 0 0"/>
      <mass value="0.00491138025"/>
      <inertia ixx="2.17002888e-07" ixy="0" ixz="0" iyy="2.17002888e-07" iyz="0" izz="2.11853214e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00823700847" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00928818264" length="0.0164740169"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00823700847" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00928818264" length="0.0164740169"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0352537143" rpy="0 0 0"/>
    <axis xyz="0.99541238 -0.028835011 -0.0912290348"/>
    <limit lower="-0.0617162479" upper="0.621415055" effort="5" velocity="3"/>
    <mimic joint="index_j2" multiplier="0.441791973" offset="0"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00928818264" rpy="0 0 0"/>
      <mass value="0.00369210067"/>
      <inertia ixx="1.27407507e-07" ixy="0" ixz="0" iyy="1.27407507e-07" iyz="0" izz="1.27407507e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00928818264" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00928818264"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00928818264" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00928818264"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j3_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0257621996" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0181543043" rpy="0 0 0"/>
      <mass value="0.012918552"/>
      <inertia ixx="1.75174508e-06" ixy="0" ixz="0" iyy="1.75174508e-06" iyz="0" izz="6.65036549e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0181543043" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0101468406" length="0.0363086086"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0181543043" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0101468406" length="0.0363086086"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="-0.000272607002 0 0.0913002155" rpy="0 -0.00100066298 0"/>
    <axis xyz="0.999999286 -0.000847000242 0.000843000241"/>
    <limit lower="-0.131452459" upper="1.21278124" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0104374856" rpy="0 0 0"/>
      <mass value="0.00642385921"/>
      <inertia ixx="3.76283183e-07" ixy="0" ixz="0" iyy="3.76283183e-07" iyz="0" izz="2.86018146e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0104374856" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00943656172" length="0.0208749713"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0104374856" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00943656172" length="0.0208749713"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0363086086" rpy="0 0 0"/>
    <axis xyz="0.99019796 -0.0690179972 -0.121426995"/>
    <limit lower="-0.0417424499" upper="0.385116114" effort="5" velocity="3"/>
    <mimic joint="middle_j1" multiplier="0.317547882" offset="0"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00943656172" rpy="0 0 0"/>
      <mass value="0.00387188677"/>
      <inertia ixx="1.37914589e-07" ixy="0" ixz="0" iyy="1.37914589e-07" iyz="0" izz="1.37914589e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00943656172" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00943656172"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00943656172" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00943656172"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.030311533" rpy="0 0 0"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0236040149" rpy="0 0 0"/>
      <mass value="0.0160888672"/>
      <inertia ixx="3.3846411e-06" ixy="0" ixz="0" iyy="3.3846411e-06" iyz="0" izz="7.93345761e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0236040149" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00993078356" length="0.0472080299"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0236040149" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00993078356" length="0.0472080299"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="palm"/>
    <child link="ring_j1_link"/>
    <origin xyz="-0.0250496486 0 0.0905280378" rpy="0 -0.0919501546 0"/>
    <axis xyz="0.996251981 -0.0282739995 0.0817469984"/>
    <limit lower="-0.0500513462" upper="1.80953322" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.0131854172" rpy="0 0 0"/>
      <mass value="0.00777319135"/>
      <inertia ixx="6.16227138e-07" ixy="0" ixz="0" iyy="6.16227138e-07" iyz="0" izz="3.3151432e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0131854172" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00923562871" length="0.0263708343"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0131854172" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00923562871" length="0.0263708343"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0472080299" rpy="0 0 0"/>
    <axis xyz="0.996026455 0.056821026 -0.0685760313"/>
    <limit lower="-0.0435848818" upper="1.57574766" effort="5" velocity="3"/>
    <mimic joint="ring_j1" multiplier="0.870803386" offset="0"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00923562871" rpy="0 0 0"/>
      <mass value="0.00362978323"/>
      <inertia ixx="1.23843613e-07" ixy="0" ixz="0" iyy="1.23843613e-07" iyz="0" izz="1.23843613e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00923562871" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00923562871"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00923562871" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00923562871"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j2_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.035606463" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00479379631"/>
      <inertia ixx="1.96881582e-07" ixy="0" ixz="0" iyy="1.96881582e-07" iyz="0" izz="1.96881582e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0101328768"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0101328768"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0374849031 -0.0238525307 0.0319278844" rpy="0 0.595288858 0"/>
    <axis xyz="0.0531350036 -0.0502530034 -0.997322068"/>
    <limit lower="-0.957656885" upper="0.957656885" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0258010246" rpy="0 0 0"/>
      <mass value="0.0111187441"/>
      <inertia ixx="1.1952548e-06" ixy="0" ixz="0" iyy="1.1952548e-06" iyz="0" izz="5.70809591e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0258010246" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0101328768" length="0.0313362957"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0258010246" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0101328768" length="0.0313362957"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.257695864 -0.96490449 0.0505189733"/>
    <limit lower="-0.224538218" upper="1.27767606" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.00968871167" rpy="0 0 0"/>
      <mass value="0.00620513618"/>
      <inertia ixx="3.379098e-07" ixy="0" ixz="0" iyy="3.379098e-07" iyz="0" izz="2.87497488e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00968871167" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00962623293" length="0.0193774233"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00968871167" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00962623293" length="0.0193774233"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0414691724" rpy="0 0 0"/>
    <axis xyz="0.72276208 -0.689943076 0.0399190044"/>
    <limit lower="-0.0244171273" upper="1.62251783" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00962623293" rpy="0 0 0"/>
      <mass value="0.00411008111"/>
      <inertia ixx="1.52343215e-07" ixy="0" ixz="0" iyy="1.52343215e-07" iyz="0" izz="1.52343215e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00962623293" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00962623293"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00962623293" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00962623293"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0290036563" rpy="0 0 0"/>
  </joint>
</robot>
