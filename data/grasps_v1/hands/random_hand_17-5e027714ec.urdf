<?xml version="1.0"?>
<robot name="random_hand_17">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0390243273" rpy="0 0 0"/>
      <mass value="0.241257168"/>
      <inertia ixx="0.000137653981" ixy="0" ixz="0" iyy="0.000332681969" iyz="0" izz="0.000225395892"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0390243273" rpy="0 0 0"/>
      <geometry>
        <box size="0.10225374 0.0274816573 0.0780486546"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0390243273" rpy="0 0 0"/>
      <geometry>
        <box size="0.10225374 0.0274816573 0.0780486546"/>
      </geometry>
    </collision>
  </link>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0179093691" rpy="0 0 0"/>
      <mass value="0.0159395219"/>
      <inertia ixx="2.24153793e-06" ixy="0" ixz="0" iyy="2.24153793e-06" iyz="0" izz="1.07472256e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0179093691" rpy="0 0 0"/>
      <geometry>
        <box size="0.0201134311 0.0201134311 0.0358187382"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0179093691" rpy="0 0 0"/>
      <geometry>
        <box size="0.0201134311 0.0201134311 0.0358187382"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0119075466 0 0.078195764" rpy="0 0.00887499282 0"/>
    <axis xyz="0.995369123 0.00148800018 -0.0961150118"/>
    <limit lower="-0.292277225" upper="1.52337054" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0192932842" rpy="0 0 0"/>
      <mass value="0.0148513887"/>
      <inertia ixx="2.27575088e-06" ixy="0" ixz="0" iyy="2.27575088e-06" iyz="0" izz="8.66072073e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0192932842" rpy="0 0 0"/>
      <geometry>
        <box size="0.0187054909 0.0187054909 0.0385865685"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0192932842" rpy="0 0 0"/>
      <geometry>
        <box size="0.0187054909 0.0187054909 0.0385865685"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0358187382" rpy="0 0 0"/>
    <axis xyz="0.995540376 0.0527810199 -0.0781890295"/>
    <limit lower="-0.209591881" upper="1.34221309" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00996790065" rpy="0 0 0"/>
      <mass value="0.00663636859"/>
      <inertia ixx="3.87155068e-07" ixy="0" ixz="0" iyy="3.87155068e-07" iyz="0" izz="3.34721313e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00996790065" rpy="0 0 0"/>
      <geometry>
        <box size="0.0173961065 0.0173961065 0.0199358013"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00996790065" rpy="0 0 0"/>
      <geometry>
        <box size="0.0173961065 0.0173961065 0.0199358013"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0385865685" rpy="0 0 0"/>
    <axis xyz="0.989168037 0.101492004 -0.106047004"/>
    <limit lower="-0.151980906" upper="1.3657921" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00869805327" rpy="0 0 0"/>
      <mass value="0.00303212767"/>
      <inertia ixx="9.17596191e-08" ixy="0" ixz="0" iyy="9.17596191e-08" iyz="0" izz="9.17596191e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00869805327" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00869805327"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00869805327" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00869805327"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j3_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0286338546" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0248678604" rpy="0 0 0"/>
      <mass value="0.0249701123"/>
      <inertia ixx="6.09698642e-06" ixy="0" ixz="0" iyy="6.09698642e-06" iyz="0" izz="1.89945338e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0248678604" rpy="0 0 0"/>
      <geometry>
        <box size="0.0213638587 0.0213638587 0.0497357208"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0248678604" rpy="0 0 0"/>
      <geometry>
        <box size="0.0213638587 0.0213638587 0.0497357208"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="-0.0119075466 0 0.0799654179" rpy="0 -0.00887499282 0"/>
    <axis xyz="0.992491356 0.120756043 0.019465007"/>
    <limit lower="-0.343975359" upper="1.41753244" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.015094308" rpy="0 0 0"/>
      <mass value="0.0131087469"/>
      <inertia ixx="1.42678376e-06" ixy="0" ixz="0" iyy="1.42678376e-06" iyz="0" izz="8.62452568e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.015094308" rpy="0 0 0"/>
      <geometry>
        <box size="0.0198683886 0.0198683886 0.030188616"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.015094308" rpy="0 0 0"/>
      <geometry>
        <box size="0.0198683886 0.0198683886 0.030188616"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0497357208" rpy="0 0 0"/>
    <axis xyz="0.999883713 0.00887699745 -0.0123999964"/>
    <limit lower="-0.0993666523" upper="1.54261761" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.0105772393" rpy="0 0 0"/>
      <mass value="0.00794485906"/>
      <inertia ixx="5.22330597e-07" ixy="0" ixz="0" iyy="5.22330597e-07" iyz="0" izz="4.52091285e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0105772393" rpy="0 0 0"/>
      <geometry>
        <box size="0.0184776014 0.0184776014 0.0211544785"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0105772393" rpy="0 0 0"/>
      <geometry>
        <box size="0.0184776014 0.0184776014 0.0211544785"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.030188616" rpy="0 0 0"/>
    <axis xyz="0.999999113 0.00100200011 -0.000877000099"/>
    <limit lower="-0.342280515" upper="1.35958525" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j4_link">
    <inertial>
      <origin xyz="0 0 0.00647040382" rpy="0 0 0"/>
      <mass value="0.00420350097"/>
      <inertia ixx="1.62101071e-07" ixy="0" ixz="0" iyy="1.62101071e-07" iyz="0" izz="2.06879276e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00647040382" rpy="0 0 0"/>
      <geometry>
        <box size="0.0171841693 0.0171841693 0.0129408076"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00647040382" rpy="0 0 0"/>
      <geometry>
        <box size="0.0171841693 0.0171841693 0.0129408076"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j4" type="revolute">
    <parent link="middle_j3_link"/>
    <child link="middle_j4_link"/>
    <origin xyz="0 0 0.0211544785" rpy="0 0 0"/>
    <axis xyz="0.998076317 -0.00482800154 0.0618090197"/>
    <limit lower="-0.219139461" upper="1.6527765" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00859208465" rpy="0 0 0"/>
      <mass value="0.00292265085"/>
      <inertia ixx="8.63046152e-08" ixy="0" ixz="0" iyy="8.63046152e-08" iyz="0" izz="8.63046152e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00859208465" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00859208465"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00859208465" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00859208465"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j4_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0215328923" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0067814418"/>
      <inertia ixx="3.50974739e-07" ixy="0" ixz="0" iyy="3.50974739e-07" iyz="0" izz="3.50974739e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0113748824"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0113748824"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0319362474 -0.0281948822 0.0257514774" rpy="0 0.638436256 0"/>
    <axis xyz="0.0340470039 0.0309750035 -0.998940114"/>
    <limit lower="-0.748757983" upper="0.748757983" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0300850222" rpy="0 0 0"/>
      <mass value="0.0213036262"/>
      <inertia ixx="3.40472623e-06" ixy="0" ixz="0" iyy="3.40472623e-06" iyz="0" izz="1.83762167e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0300850222" rpy="0 0 0"/>
      <geometry>
        <box size="0.0227497648 0.0227497648 0.0374202796"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0300850222" rpy="0 0 0"/>
      <geometry>
        <box size="0.0227497648 0.0227497648 0.0374202796"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.750821789 -0.660483814 0.00526999852"/>
    <limit lower="-0.346380872" upper="1.59351718" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0076470259" rpy="0 0 0"/>
      <mass value="0.00785807688"/>
      <inertia ixx="4.59041687e-07" ixy="0" ixz="0" iyy="4.59041687e-07" iyz="0" izz="6.11738839e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0076470259" rpy="0 0 0"/>
      <geometry>
        <box size="0.0216122765 0.0216122765 0.0152940518"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0076470259" rpy="0 0 0"/>
      <geometry>
        <box size="0.0216122765 0.0216122765 0.0152940518"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0487951619" rpy="0 0 0"/>
    <axis xyz="0.683953933 -0.729322928 0.0171779983"/>
    <limit lower="-0.0480602635" upper="1.5189701" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.0101960345" rpy="0 0 0"/>
      <mass value="0.00488399473"/>
      <inertia ixx="2.03094318e-07" ixy="0" ixz="0" iyy="2.03094318e-07" iyz="0" izz="2.03094318e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0101960345" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0101960345"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0101960345" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0101960345"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0254900863" rpy="0 0 0"/>
  </joint>
</robot>
