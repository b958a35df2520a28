<?xml version="1.0"?>
<robot name="random_hand_15">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.032663827" rpy="0 0 0"/>
      <mass value="0.160144094"/>
      <inertia ixx="8.53541992e-05" ixy="0" ixz="0" iyy="8.53541992e-05" iyz="0" izz="5.680051e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.032663827" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0266339544" length="0.0653276541"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.032663827" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0266339544" length="0.0653276541"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0553954278" rpy="0 0 0"/>
      <mass value="0.317341911"/>
      <inertia ixx="0.000339652916" ixy="0" ixz="0" iyy="0.000639706802" iyz="0" izz="0.000330151491"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0553954278" rpy="0 0 0"/>
      <geometry>
        <box size="0.109157344 0.0238549149 0.110790856"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0553954278" rpy="0 0 0"/>
      <geometry>
        <box size="0.109157344 0.0238549149 0.110790856"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0712750488" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.573168713" upper="0.435405438" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0183489883" rpy="0 0 0"/>
      <mass value="0.0109333442"/>
      <inertia ixx="1.46267905e-06" ixy="0" ixz="0" iyy="1.46267905e-06" iyz="0" izz="4.71293408e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0183489883" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00928504838" length="0.0366979766"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0183489883" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00928504838" length="0.0366979766"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0413266728 0 0.112928432" rpy="0 0.10099278 0"/>
    <axis xyz="0.999951972 -0.00264499993 -0.00943699974"/>
    <limit lower="-0.0114492823" upper="1.73495889" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.00643953639" rpy="0 0 0"/>
      <mass value="0.00331864956"/>
      <inertia ixx="1.07735841e-07" ixy="0" ixz="0" iyy="1.07735841e-07" iyz="0" izz="1.23727329e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00643953639" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00863509499" length="0.0128790728"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00643953639" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00863509499" length="0.0128790728"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0366979766" rpy="0 0 0"/>
    <axis xyz="0.997156123 -0.0294740036 -0.0693610086"/>
    <limit lower="-0.0699514725" upper="1.38096863" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00858604852" rpy="0 0 0"/>
      <mass value="0.00291649549"/>
      <inertia ixx="8.60018864e-08" ixy="0" ixz="0" iyy="8.60018864e-08" iyz="0" izz="8.60018864e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00858604852" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00858604852"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00858604852" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00858604852"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0214651213" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0151255582" rpy="0 0 0"/>
      <mass value="0.0147534687"/>
      <inertia ixx="1.64564014e-06" ixy="0" ixz="0" iyy="1.64564014e-06" iyz="0" izz="1.04105654e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0151255582" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0118796894" length="0.0302511164"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0151255582" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0118796894" length="0.0302511164"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="0.0143863631 0 0.111832037" rpy="0 0.0351569267 0"/>
    <axis xyz="0.999954635 -0.00922299663 -0.00237999913"/>
    <limit lower="-0.203927698" upper="1.82966674" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0108442417" rpy="0 0 0"/>
      <mass value="0.00914845622"/>
      <inertia ixx="6.37778979e-07" ixy="0" ixz="0" iyy="6.37778979e-07" iyz="0" izz="5.58333762e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0108442417" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0110481112" length="0.0216884834"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0108442417" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0110481112" length="0.0216884834"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0302511164" rpy="0 0 0"/>
    <axis xyz="0.989905154 -0.101018016 0.0994140155"/>
    <limit lower="-0.0794505242" upper="1.49540997" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.00943765008" rpy="0 0 0"/>
      <mass value="0.00688618036"/>
      <inertia ixx="3.86193069e-07" ixy="0" ixz="0" iyy="3.86193069e-07" iyz="0" izz="3.63488242e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00943765008" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0102747434" length="0.0188753002"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00943765008" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0102747434" length="0.0188753002"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0216884834" rpy="0 0 0"/>
    <axis xyz="0.999804036 -0.0189530007 0.00571600021"/>
    <limit lower="-0.231169999" upper="1.79807168" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j4_link">
    <inertial>
      <origin xyz="0 0 0.00436019836" rpy="0 0 0"/>
      <mass value="0.00275160865"/>
      <inertia ixx="8.02480778e-08" ixy="0" ixz="0" iyy="8.02480778e-08" iyz="0" izz="1.25621663e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00436019836" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00955551136" length="0.00872039672"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00436019836" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00955551136" length="0.00872039672"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j4" type="revolute">
    <parent link="middle_j3_link"/>
    <child link="middle_j4_link"/>
    <origin xyz="0 0 0.0188753002" rpy="0 0 0"/>
    <axis xyz="0.99904265 0.0216709924 0.0380019867"/>
    <limit lower="-0.0961745968" upper="1.76959669" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00581359781" rpy="0 0 0"/>
      <mass value="0.000905349458"/>
      <inertia ixx="1.22395713e-08" ixy="0" ixz="0" iyy="1.22395713e-08" iyz="0" izz="1.22395713e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00581359781" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00581359781"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00581359781" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00581359781"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j4_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0145339945" rpy="0 0 0"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.019043204" rpy="0 0 0"/>
      <mass value="0.015658476"/>
      <inertia ixx="2.3585371e-06" ixy="0" ixz="0" iyy="2.3585371e-06" iyz="0" izz="9.31443275e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.019043204" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0109073301" length="0.038086408"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.019043204" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0109073301" length="0.038086408"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="palm"/>
    <child link="ring_j1_link"/>
    <origin xyz="-0.0161087633 0 0.111076475" rpy="0 -0.0393660725 0"/>
    <axis xyz="0.988860866 -0.109561985 -0.100748986"/>
    <limit lower="-0.20885292" upper="1.34737582" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.0105035237" rpy="0 0 0"/>
      <mass value="0.00746982431"/>
      <inertia ixx="4.66855998e-07" ixy="0" ixz="0" iyy="4.66855998e-07" iyz="0" izz="3.84311346e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0105035237" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.010143817" length="0.0210070474"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0105035237" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.010143817" length="0.0210070474"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.038086408" rpy="0 0 0"/>
    <axis xyz="0.997427879 -0.0712429913 0.00787799904"/>
    <limit lower="-0.242775776" upper="1.52009503" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j3_link">
    <inertial>
      <origin xyz="0 0 0.00886415932" rpy="0 0 0"/>
      <mass value="0.00545228838"/>
      <inertia ixx="2.64108935e-07" ixy="0" ixz="0" iyy="2.64108935e-07" iyz="0" izz="2.42614936e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00886415932" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00943374984" length="0.0177283186"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00886415932" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00943374984" length="0.0177283186"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_j2_link"/>
    <child link="ring_j3_link"/>
    <origin xyz="0 0 0.0210070474" rpy="0 0 0"/>
    <axis xyz="0.989829253 -0.141997036 0.00865400221"/>
    <limit lower="-0.187151709" upper="1.63160941" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j4_link">
    <inertial>
      <origin xyz="0 0 0.00487597874" rpy="0 0 0"/>
      <mass value="0.00259399399"/>
      <inertia ixx="7.04739856e-08" ixy="0" ixz="0" iyy="7.04739856e-08" iyz="0" izz="9.98328748e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00487597874" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00877338735" length="0.00975195748"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00487597874" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00877338735" length="0.00975195748"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j4" type="revolute">
    <parent link="ring_j3_link"/>
    <child link="ring_j4_link"/>
    <origin xyz="0 0 0.0177283186" rpy="0 0 0"/>
    <axis xyz="0.99149552 0.114034945 -0.0627109696"/>
    <limit lower="-0.00143095649" upper="1.78023736" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00650130499" rpy="0 0 0"/>
      <mass value="0.00126614346"/>
      <inertia ixx="2.14064172e-08" ixy="0" ixz="0" iyy="2.14064172e-08" iyz="0" izz="2.14064172e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00650130499" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00650130499"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00650130499" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00650130499"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j4_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0162532625" rpy="0 0 0"/>
  </joint>
  <link name="pinky_j0_link">
    <inertial>
      <origin xyz="0 0 0.0054111858" rpy="0 0 0"/>
      <mass value="0.00470727361"/>
      <inertia ixx="1.94064517e-07" ixy="0" ixz="0" iyy="1.94064517e-07" iyz="0" izz="2.96240129e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0054111858" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0112189502" length="0.0108223716"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0054111858" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0112189502" length="0.0108223716"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j0" type="revolute">
    <parent link="palm"/>
    <child link="pinky_j0_link"/>
    <origin xyz="-0.0413266728 0 0.114649889" rpy="0 -0.10099278 0"/>
    <axis xyz="0.0185759914 0.998934537 0.0422459804"/>
    <limit lower="-0.399639867" upper="0.399639867" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j1_link">
    <inertial>
      <origin xyz="0 0 0.0228939677" rpy="0 0 0"/>
      <mass value="0.019915814"/>
      <inertia ixx="4.10619203e-06" ixy="0" ixz="0" iyy="4.10619203e-06" iyz="0" izz="1.25335042e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0228939677" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0112189502" length="0.0457879355"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0228939677" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0112189502" length="0.0457879355"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j1" type="revolute">
    <parent link="pinky_j0_link"/>
    <child link="pinky_j1_link"/>
    <origin xyz="0 0 0.0108223716" rpy="0 0 0"/>
    <axis xyz="0.997726353 -0.0195250069 0.0645050228"/>
    <limit lower="-0.0895622205" upper="1.21351179" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j2_link">
    <inertial>
      <origin xyz="0 0 0.00877224027" rpy="0 0 0"/>
      <mass value="0.00660014401"/>
      <inertia ixx="3.48922283e-07" ixy="0" ixz="0" iyy="3.48922283e-07" iyz="0" izz="3.59247501e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00877224027" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0104336237" length="0.0175444805"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00877224027" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0104336237" length="0.0175444805"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j2" type="revolute">
    <parent link="pinky_j1_link"/>
    <child link="pinky_j2_link"/>
    <origin xyz="0 0 0.0457879355" rpy="0 0 0"/>
    <axis xyz="0.996216273 0.0241050066 0.0834990229"/>
    <limit lower="-0.0895168274" upper="1.61580277" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_tip">
    <inertial>
      <origin xyz="0 0 -0.0104336237" rpy="0 0 0"/>
      <mass value="0.00523343463"/>
      <inertia ixx="2.27885732e-07" ixy="0" ixz="0" iyy="2.27885732e-07" iyz="0" izz="2.27885732e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0104336237" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0104336237"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0104336237" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0104336237"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_tip_joint" type="fixed">
    <parent link="pinky_j2_link"/>
    <child link="pinky_tip"/>
    <origin xyz="0 0 0.0279781042" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0201621291" rpy="0 0 0"/>
      <mass value="0.0120373142"/>
      <inertia ixx="1.89105229e-06" ixy="0" ixz="0" iyy="1.89105229e-06" iyz="0" izz="5.19900524e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0201621291" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00929416389" length="0.0403242583"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0201621291" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00929416389" length="0.0403242583"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0511494822 -0.0242737515 0.0392704082" rpy="0 1.05113017 0"/>
    <axis xyz="0.100221017 -0.99410717 -0.0413120071"/>
    <limit lower="-0.247214114" upper="1.7468288" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.00914619526" rpy="0 0 0"/>
      <mass value="0.00492811559"/>
      <inertia ixx="2.33465129e-07" ixy="0" ixz="0" iyy="2.33465129e-07" iyz="0" izz="1.92096191e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00914619526" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00882945569" length="0.0182923905"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00914619526" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00882945569" length="0.0182923905"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0403242583" rpy="0 0 0"/>
    <axis xyz="0.707258024 -0.706932024 -0.0057620002"/>
    <limit lower="-0.0217261244" upper="1.8696303" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.0069781706" rpy="0 0 0"/>
      <mass value="0.00339335433"/>
      <inertia ixx="1.14767268e-07" ixy="0" ixz="0" iyy="1.14767268e-07" iyz="0" izz="1.19375248e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0069781706" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00838798291" length="0.0139563412"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0069781706" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00838798291" length="0.0139563412"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0182923905" rpy="0 0 0"/>
    <axis xyz="0.172712028 -0.984869161 0.0142580023"/>
    <limit lower="-0.288703119" upper="1.8635323" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00838798291" rpy="0 0 0"/>
      <mass value="0.00271927985"/>
      <inertia ixx="7.65295165e-08" ixy="0" ixz="0" iyy="7.65295165e-08" iyz="0" izz="7.65295165e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00838798291" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00838798291"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00838798291" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00838798291"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0223443241" rpy="0 0 0"/>
  </joint>
</robot>
