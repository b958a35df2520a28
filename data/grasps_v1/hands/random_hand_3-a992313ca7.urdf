<?xml version="1.0"?>
<robot name="random_hand_3">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0242070459" rpy="0 0 0"/>
      <mass value="0.152573201"/>
      <inertia ixx="6.45858821e-05" ixy="0" ixz="0" iyy="6.45858821e-05" iyz="0" izz="6.95684257e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0242070459" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0301982625" length="0.0484140918"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0242070459" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0301982625" length="0.0484140918"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0409202627" rpy="0 0 0"/>
      <mass value="0.182994618"/>
      <inertia ixx="0.000117388018" ixy="0" ixz="0" iyy="0.00016515426" iyz="0" izz="7.82632023e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0409202627" rpy="0 0 0"/>
      <geometry>
        <box size="0.0642824584 0.0316216659 0.0818405253"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0409202627" rpy="0 0 0"/>
      <geometry>
        <box size="0.0642824584 0.0316216659 0.0818405253"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0601053667" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.438475112" upper="0.344158101" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00218548098"/>
      <inertia ixx="5.31680639e-08" ixy="0" ixz="0" iyy="5.31680639e-08" iyz="0" izz="5.31680639e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00779869457"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00779869457"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0110199702 0 0.0925905711" rpy="0 0.0201205264 0"/>
    <axis xyz="0.0023940002 0.995520084 -0.0945200079"/>
    <limit lower="-0.582506902" upper="0.582506902" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0282003145" rpy="0 0 0"/>
      <mass value="0.0109192083"/>
      <inertia ixx="1.73632057e-06" ixy="0" ixz="0" iyy="1.73632057e-06" iyz="0" izz="4.42734855e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0282003145" rpy="0 0 0"/>
      <geometry>
        <box size="0.0155973891 0.0155973891 0.0408032399"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0282003145" rpy="0 0 0"/>
      <geometry>
        <box size="0.0155973891 0.0155973891 0.0408032399"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.999673659 0.00869299703 -0.0240209918"/>
    <limit lower="-0.185041617" upper="1.74129391" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0136637868" rpy="0 0 0"/>
      <mass value="0.00632504283"/>
      <inertia ixx="5.04531745e-07" ixy="0" ixz="0" iyy="5.04531745e-07" iyz="0" izz="2.21810414e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0136637868" rpy="0 0 0"/>
      <geometry>
        <box size="0.0145055719 0.0145055719 0.0273275736"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0136637868" rpy="0 0 0"/>
      <geometry>
        <box size="0.0145055719 0.0145055719 0.0273275736"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0486019344" rpy="0 0 0"/>
    <axis xyz="0.998840993 0.0318869998 0.0360539997"/>
    <limit lower="-0.0239876508" upper="1.34503382" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00725278595" rpy="0 0 0"/>
      <mass value="0.00175790692"/>
      <inertia ixx="3.69884037e-08" ixy="0" ixz="0" iyy="3.69884037e-08" iyz="0" izz="3.69884037e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00725278595" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00725278595"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00725278595" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00725278595"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0345803596" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0225425401" rpy="0 0 0"/>
      <mass value="0.0225969198"/>
      <inertia ixx="4.68567173e-06" ixy="0" ixz="0" iyy="4.68567173e-06" iyz="0" izz="1.71601748e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225425401" rpy="0 0 0"/>
      <geometry>
        <box size="0.0213457715 0.0213457715 0.0450850802"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225425401" rpy="0 0 0"/>
      <geometry>
        <box size="0.0213457715 0.0213457715 0.0450850802"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="-0.0110199702 0 0.082715387" rpy="0 -0.0201205264 0"/>
    <axis xyz="0.995393309 -0.0891830277 0.0351930109"/>
    <limit lower="-0.199999483" upper="1.73109382" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0187712316" rpy="0 0 0"/>
      <mass value="0.0162744027"/>
      <inertia ixx="2.44593597e-06" ixy="0" ixz="0" iyy="2.44593597e-06" iyz="0" izz="1.06891561e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0187712316" rpy="0 0 0"/>
      <geometry>
        <box size="0.0198515675 0.0198515675 0.0375424632"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0187712316" rpy="0 0 0"/>
      <geometry>
        <box size="0.0198515675 0.0198515675 0.0375424632"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0450850802" rpy="0 0 0"/>
    <axis xyz="0.99949372 0.0149379958 -0.0280919921"/>
    <limit lower="-0.182110627" upper="1.3024342" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.0103107031" rpy="0 0 0"/>
      <mass value="0.00773154821"/>
      <inertia ixx="4.93586081e-07" ixy="0" ixz="0" iyy="4.93586081e-07" iyz="0" izz="4.39208488e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0103107031" rpy="0 0 0"/>
      <geometry>
        <box size="0.0184619578 0.0184619578 0.0206214061"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0103107031" rpy="0 0 0"/>
      <geometry>
        <box size="0.0184619578 0.0184619578 0.0206214061"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0375424632" rpy="0 0 0"/>
    <axis xyz="0.997730326 0.0475520155 -0.0476760156"/>
    <limit lower="-0.153366598" upper="1.47975935" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00923097889" rpy="0 0 0"/>
      <mass value="0.00362430358"/>
      <inertia ixx="1.23532171e-07" ixy="0" ixz="0" iyy="1.23532171e-07" iyz="0" izz="1.23532171e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00923097889" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00923097889"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00923097889" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00923097889"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j3_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.029852385" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0308115469" rpy="0 0 0"/>
      <mass value="0.0296186248"/>
      <inertia ixx="1.04513085e-05" ixy="0" ixz="0" iyy="1.04513085e-05" iyz="0" izz="2.15696127e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0308115469" rpy="0 0 0"/>
      <geometry>
        <box size="0.0209032759 0.0209032759 0.0616230938"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0308115469" rpy="0 0 0"/>
      <geometry>
        <box size="0.0209032759 0.0209032759 0.0616230938"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0179666827 -0.0282131898 0.0316489666" rpy="0 0.951334051 0"/>
    <axis xyz="0.967452653 -0.246821912 -0.05580598"/>
    <limit lower="-0.331067185" upper="1.45850041" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0136484498" rpy="0 0 0"/>
      <mass value="0.011840824"/>
      <inertia ixx="1.12435072e-06" ixy="0" ixz="0" iyy="1.12435072e-06" iyz="0" izz="7.78227536e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0136484498" rpy="0 0 0"/>
      <geometry>
        <box size="0.0198581121 0.0198581121 0.0272968997"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0136484498" rpy="0 0 0"/>
      <geometry>
        <box size="0.0198581121 0.0198581121 0.0272968997"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0616230938" rpy="0 0 0"/>
    <axis xyz="0.996463838 -0.0721889883 0.042994993"/>
    <limit lower="-0.246134781" upper="1.54499289" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.0111668923" rpy="0 0 0"/>
      <mass value="0.00874335546"/>
      <inertia ixx="6.22741083e-07" ixy="0" ixz="0" iyy="6.22741083e-07" iyz="0" izz="5.18620898e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0111668923" rpy="0 0 0"/>
      <geometry>
        <box size="0.0188652065 0.0188652065 0.0223337845"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0111668923" rpy="0 0 0"/>
      <geometry>
        <box size="0.0188652065 0.0188652065 0.0223337845"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0272968997" rpy="0 0 0"/>
    <axis xyz="0.227425094 -0.973779401 0.00561300231"/>
    <limit lower="-0.102914335" upper="1.23631777" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00943260327" rpy="0 0 0"/>
      <mass value="0.00386701627"/>
      <inertia ixx="1.37625569e-07" ixy="0" ixz="0" iyy="1.37625569e-07" iyz="0" izz="1.37625569e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00943260327" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00943260327"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00943260327" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00943260327"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0317663878" rpy="0 0 0"/>
  </joint>
</robot>
