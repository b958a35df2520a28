<?xml version="1.0"?>
<robot name="random_hand_26">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0228417279" rpy="0 0 0"/>
      <mass value="0.136294967"/>
      <inertia ixx="5.31207019e-05" ixy="0" ixz="0" iyy="5.31207019e-05" iyz="0" izz="5.88339676e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0228417279" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0293825278" length="0.0456834558"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0228417279" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0293825278" length="0.0456834558"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0122034656" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0122034656" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0122034656" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.0590280632" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.213461925" upper="0.472156163" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0408599881" rpy="0 0 0"/>
      <mass value="0.145593486"/>
      <inertia ixx="8.54737066e-05" ixy="0" ixz="0" iyy="0.000167819809" iyz="0" izz="9.12442163e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0408599881" rpy="0 0 0"/>
      <geometry>
        <box size="0.0845799459 0.0191493319 0.0817199762"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0408599881" rpy="0 0 0"/>
      <geometry>
        <box size="0.0845799459 0.0191493319 0.0817199762"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0244069311" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.533365844" upper="0.194361672" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0.0067519713" rpy="0 0 0"/>
      <mass value="0.00287276236"/>
      <inertia ixx="8.786717e-08" ixy="0" ixz="0" iyy="8.786717e-08" iyz="0" izz="8.84232081e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0067519713" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00784599958" length="0.0135039426"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0067519713" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00784599958" length="0.0135039426"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0107483591 0 0.0825294209" rpy="0 0.0193123095 0"/>
    <axis xyz="-0.0379289874 0.996519669 0.0742289754"/>
    <limit lower="-0.30292168" upper="0.30292168" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0330970688" rpy="0 0 0"/>
      <mass value="0.0140818154"/>
      <inertia ixx="5.35853325e-06" ixy="0" ixz="0" iyy="5.35853325e-06" iyz="0" izz="4.33436232e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0330970688" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00784599958" length="0.0661941376"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0330970688" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00784599958" length="0.0661941376"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0135039426" rpy="0 0 0"/>
    <axis xyz="0.994805844 0.0753859882 -0.0683979893"/>
    <limit lower="-0.104275882" upper="1.36783019" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0139233674" rpy="0 0 0"/>
      <mass value="0.0051236481"/>
      <inertia ixx="3.99290002e-07" ixy="0" ixz="0" iyy="3.99290002e-07" iyz="0" izz="1.36399179e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0139233674" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00729677961" length="0.0278467348"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0139233674" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00729677961" length="0.0278467348"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0661941376" rpy="0 0 0"/>
    <axis xyz="0.999482349 0.0321610112 0.000839000293"/>
    <limit lower="-0.327295872" upper="1.63839068" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00729677961" rpy="0 0 0"/>
      <mass value="0.00179009047"/>
      <inertia ixx="3.81239096e-08" ixy="0" ixz="0" iyy="3.81239096e-08" iyz="0" izz="3.81239096e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00729677961" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00729677961"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00729677961" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00729677961"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0351435144" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0319336737" rpy="0 0 0"/>
      <mass value="0.021074536"/>
      <inertia ixx="7.66673008e-06" ixy="0" ixz="0" iyy="7.66673008e-06" iyz="0" izz="1.00615435e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0319336737" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00977165875" length="0.0638673475"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0319336737" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00977165875" length="0.0638673475"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="-0.0107483591 0 0.0836003769" rpy="0 -0.0193123095 0"/>
    <axis xyz="0.996153729 0.0628609829 -0.0610429834"/>
    <limit lower="-0.242265398" upper="1.39342121" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0195207035" rpy="0 0 0"/>
      <mass value="0.0111421884"/>
      <inertia ixx="1.64531795e-06" ixy="0" ixz="0" iyy="1.64531795e-06" iyz="0" izz="4.60090202e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0195207035" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00908764264" length="0.039041407"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0195207035" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00908764264" length="0.039041407"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0638673475" rpy="0 0 0"/>
    <axis xyz="0.997414851 -0.0644339904 -0.0318099952"/>
    <limit lower="-0.110896834" upper="1.539758" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.0115868792" rpy="0 0 0"/>
      <mass value="0.00572014989"/>
      <inertia ixx="3.58132397e-07" ixy="0" ixz="0" iyy="3.58132397e-07" iyz="0" izz="2.04289381e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0115868792" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00845150765" length="0.0231737583"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0115868792" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00845150765" length="0.0231737583"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.039041407" rpy="0 0 0"/>
    <axis xyz="0.98892701 0.137696001 -0.0553460006"/>
    <limit lower="-0.133903058" upper="1.55727221" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j4_link">
    <inertial>
      <origin xyz="0 0 0.00851194385" rpy="0 0 0"/>
      <mass value="0.00363442389"/>
      <inertia ixx="1.43907115e-07" ixy="0" ixz="0" iyy="1.43907115e-07" iyz="0" izz="1.12263831e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00851194385" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00785990212" length="0.0170238877"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00851194385" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00785990212" length="0.0170238877"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j4" type="revolute">
    <parent link="middle_j3_link"/>
    <child link="middle_j4_link"/>
    <origin xyz="0 0 0.0231737583" rpy="0 0 0"/>
    <axis xyz="0.988851021 -0.147866003 -0.0175870004"/>
    <limit lower="-0.273654732" upper="1.87631003" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00785990212" rpy="0 0 0"/>
      <mass value="0.00223734371"/>
      <inertia ixx="5.52875028e-08" ixy="0" ixz="0" iyy="5.52875028e-08" iyz="0" izz="5.52875028e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00785990212" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00785990212"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00785990212" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00785990212"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j4_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0248837898" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00429852733"/>
      <inertia ixx="1.64161741e-07" ixy="0" ixz="0" iyy="1.64161741e-07" iyz="0" izz="1.64161741e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00977116017"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00977116017"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0321272436 -0.0217449785 0.0313254442" rpy="0 0.918730548 0"/>
    <axis xyz="-0.0473559954 -0.0359509965 -0.998230903"/>
    <limit lower="-0.545485475" upper="0.545485475" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0290220752" rpy="0 0 0"/>
      <mass value="0.0127032895"/>
      <inertia ixx="1.87248355e-06" ixy="0" ixz="0" iyy="1.87248355e-06" iyz="0" izz="6.06426912e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0290220752" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00977116017" length="0.0385018301"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0290220752" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00977116017" length="0.0385018301"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.99897753 -0.0387379818 -0.023307989"/>
    <limit lower="-0.329303766" upper="1.51944033" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0155579329" rpy="0 0 0"/>
      <mass value="0.00926539464"/>
      <inertia ixx="9.47152812e-07" ixy="0" ixz="0" iyy="9.47152812e-07" iyz="0" izz="3.99184254e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0155579329" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00928260216" length="0.0311158657"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0155579329" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00928260216" length="0.0311158657"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0482729903" rpy="0 0 0"/>
    <axis xyz="0.91872874 -0.393656889 -0.0311729912"/>
    <limit lower="-0.078311011" upper="1.47675471" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00928260216" rpy="0 0 0"/>
      <mass value="0.00368544987"/>
      <inertia ixx="1.27025226e-07" ixy="0" ixz="0" iyy="1.27025226e-07" iyz="0" izz="1.27025226e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00928260216" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00928260216"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00928260216" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00928260216"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0403984679" rpy="0 0 0"/>
  </joint>
</robot>
