<?xml version="1.0"?>
<robot name="random_hand_28">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0385941049" rpy="0 0 0"/>
      <mass value="0.287579297"/>
      <inertia ixx="0.000220294304" ixy="0" ixz="0" iyy="0.000220294304" iyz="0" izz="0.000155021421"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0385941049" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0328346239" length="0.0771882098"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0385941049" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0328346239" length="0.0771882098"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0571223239" rpy="0 0 0"/>
      <mass value="0.408934164"/>
      <inertia ixx="0.000477563424" ixy="0" ixz="0" iyy="0.000819856082" iyz="0" izz="0.000407862325"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0571223239" rpy="0 0 0"/>
      <geometry>
        <box size="0.104911821 0.031017045 0.114244648"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0571223239" rpy="0 0 0"/>
      <geometry>
        <box size="0.104911821 0.031017045 0.114244648"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0875080553" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.670998632" upper="0.465107383" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0160606723" rpy="0 0 0"/>
      <mass value="0.0131970113"/>
      <inertia ixx="1.54545751e-06" ixy="0" ixz="0" iyy="1.54545751e-06" iyz="0" izz="8.21511266e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0160606723" rpy="0 0 0"/>
      <geometry>
        <box size="0.0193261165 0.0193261165 0.0321213446"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0160606723" rpy="0 0 0"/>
      <geometry>
        <box size="0.0193261165 0.0193261165 0.0321213446"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0390791734 0 0.116733162" rpy="0 0.0384088909 0"/>
    <axis xyz="0.996520156 -0.082968013 -0.00799300125"/>
    <limit lower="-0.138919114" upper="1.25990857" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.00827604938" rpy="0 0 0"/>
      <mass value="0.00588167248"/>
      <inertia ixx="2.9261863e-07" ixy="0" ixz="0" iyy="2.9261863e-07" iyz="0" izz="3.16668358e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00827604938" rpy="0 0 0"/>
      <geometry>
        <box size="0.0179732883 0.0179732883 0.0165520988"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00827604938" rpy="0 0 0"/>
      <geometry>
        <box size="0.0179732883 0.0179732883 0.0165520988"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0321213446" rpy="0 0 0"/>
    <axis xyz="0.990084818 0.0279209949 -0.137667975"/>
    <limit lower="-0.00519202438" upper="1.83027368" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00898664417" rpy="0 0 0"/>
      <mass value="0.00334405901"/>
      <inertia ixx="1.08026179e-07" ixy="0" ixz="0" iyy="1.08026179e-07" iyz="0" izz="1.08026179e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00898664417" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00898664417"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00898664417" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00898664417"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0255387429" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0151267921" rpy="0 0 0"/>
      <mass value="0.0158900125"/>
      <inertia ixx="1.84424629e-06" ixy="0" ixz="0" iyy="1.84424629e-06" iyz="0" izz="1.26452584e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0151267921" rpy="0 0 0"/>
      <geometry>
        <box size="0.021851304 0.021851304 0.0302535842"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0151267921" rpy="0 0 0"/>
      <geometry>
        <box size="0.021851304 0.021851304 0.0302535842"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="0.0114067524 0 0.11614445" rpy="0 0.0112111048 0"/>
    <axis xyz="0.998673872 -0.0473809939 0.0201379974"/>
    <limit lower="-0.303661463" upper="1.87616589" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0114406793" rpy="0 0 0"/>
      <mass value="0.0103942967"/>
      <inertia ixx="8.11212997e-07" ixy="0" ixz="0" iyy="8.11212997e-07" iyz="0" izz="7.15425601e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0114406793" rpy="0 0 0"/>
      <geometry>
        <box size="0.0203217128 0.0203217128 0.0228813586"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0114406793" rpy="0 0 0"/>
      <geometry>
        <box size="0.0203217128 0.0203217128 0.0228813586"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0302535842" rpy="0 0 0"/>
    <axis xyz="0.994050102 -0.058863006 0.0916490094"/>
    <limit lower="-0.0491225856" upper="1.77015139" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.00489156612" rpy="0 0 0"/>
      <mass value="0.00384376761"/>
      <inertia ixx="1.45066726e-07" ixy="0" ixz="0" iyy="1.45066726e-07" iyz="0" izz="2.2881916e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00489156612" rpy="0 0 0"/>
      <geometry>
        <box size="0.0188991929 0.0188991929 0.00978313224"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00489156612" rpy="0 0 0"/>
      <geometry>
        <box size="0.0188991929 0.0188991929 0.00978313224"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0228813586" rpy="0 0 0"/>
    <axis xyz="0.999493157 0.0301830048 0.0101200016"/>
    <limit lower="-0.163824744" upper="1.89688089" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00652208816" rpy="0 0 0"/>
      <mass value="0.00127832502"/>
      <inertia ixx="2.17507687e-08" ixy="0" ixz="0" iyy="2.17507687e-08" iyz="0" izz="2.17507687e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00652208816" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00652208816"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00652208816" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00652208816"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j3_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0163052204" rpy="0 0 0"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0230634455" rpy="0 0 0"/>
      <mass value="0.0151742008"/>
      <inertia ixx="3.06866663e-06" ixy="0" ixz="0" iyy="3.06866663e-06" iyz="0" izz="7.56333844e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0230634455" rpy="0 0 0"/>
      <geometry>
        <box size="0.0172933638 0.0172933638 0.0461268911"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0230634455" rpy="0 0 0"/>
      <geometry>
        <box size="0.0172933638 0.0172933638 0.0461268911"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="palm"/>
    <child link="ring_j1_link"/>
    <origin xyz="-0.0115291866 0 0.115024311" rpy="0 -0.0113314391 0"/>
    <axis xyz="0.995374987 -0.0179599998 0.0943719987"/>
    <limit lower="-0.103662054" upper="1.82570039" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.0161561" rpy="0 0 0"/>
      <mass value="0.00919356746"/>
      <inertia ixx="9.9806566e-07" ixy="0" ixz="0" iyy="9.9806566e-07" iyz="0" izz="3.96330661e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0161561" rpy="0 0 0"/>
      <geometry>
        <box size="0.0160828284 0.0160828284 0.0323121999"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0161561" rpy="0 0 0"/>
      <geometry>
        <box size="0.0160828284 0.0160828284 0.0323121999"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0461268911" rpy="0 0 0"/>
    <axis xyz="0.99935011 0.018450002 0.0309670034"/>
    <limit lower="-0.0407018399" upper="1.23491588" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j3_link">
    <inertial>
      <origin xyz="0 0 0.00971783968" rpy="0 0 0"/>
      <mass value="0.00478281037"/>
      <inertia ixx="2.39721785e-07" ixy="0" ixz="0" iyy="2.39721785e-07" iyz="0" izz="1.78329283e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00971783968" rpy="0 0 0"/>
      <geometry>
        <box size="0.0149570304 0.0149570304 0.0194356794"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00971783968" rpy="0 0 0"/>
      <geometry>
        <box size="0.0149570304 0.0149570304 0.0194356794"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_j2_link"/>
    <child link="ring_j3_link"/>
    <origin xyz="0 0 0.0323121999" rpy="0 0 0"/>
    <axis xyz="0.998999444 -0.0446740199 0.00208400093"/>
    <limit lower="-0.109793632" upper="1.59150011" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j4_link">
    <inertial>
      <origin xyz="0 0 0.00465720501" rpy="0 0 0"/>
      <mass value="0.00198246115"/>
      <inertia ixx="4.62982984e-08" ixy="0" ixz="0" iyy="4.62982984e-08" iyz="0" izz="6.3930792e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00465720501" rpy="0 0 0"/>
      <geometry>
        <box size="0.0139100383 0.0139100383 0.00931441002"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00465720501" rpy="0 0 0"/>
      <geometry>
        <box size="0.0139100383 0.0139100383 0.00931441002"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j4" type="revolute">
    <parent link="ring_j3_link"/>
    <child link="ring_j4_link"/>
    <origin xyz="0 0 0.0194356794" rpy="0 0 0"/>
    <axis xyz="0.992569152 -0.0287610044 0.118234018"/>
    <limit lower="-0.313886636" upper="1.27402457" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00620960668" rpy="0 0 0"/>
      <mass value="0.00110324908"/>
      <inertia ixx="1.70161674e-08" ixy="0" ixz="0" iyy="1.70161674e-08" iyz="0" izz="1.70161674e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00620960668" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00620960668"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00620960668" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00620960668"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j4_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0155240167" rpy="0 0 0"/>
  </joint>
  <link name="pinky_j1_link">
    <inertial>
      <origin xyz="0 0 0.0146109013" rpy="0 0 0"/>
      <mass value="0.0158144974"/>
      <inertia ixx="1.77373176e-06" ixy="0" ixz="0" iyy="1.77373176e-06" iyz="0" izz="1.29676072e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0146109013" rpy="0 0 0"/>
      <geometry>
        <box size="0.022180833 0.022180833 0.0292218027"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0146109013" rpy="0 0 0"/>
      <geometry>
        <box size="0.022180833 0.022180833 0.0292218027"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j1" type="revolute">
    <parent link="palm"/>
    <child link="pinky_j1_link"/>
    <origin xyz="-0.0390791734 0 0.116294005" rpy="0 -0.0384088909 0"/>
    <axis xyz="0.999754549 -0.000866999609 0.02213799"/>
    <limit lower="-0.08316759" upper="1.47020852" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j2_link">
    <inertial>
      <origin xyz="0 0 0.00820389064" rpy="0 0 0"/>
      <mass value="0.00768005172"/>
      <inertia ixx="4.44634596e-07" ixy="0" ixz="0" iyy="4.44634596e-07" iyz="0" izz="5.44671304e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00820389064" rpy="0 0 0"/>
      <geometry>
        <box size="0.0206281747 0.0206281747 0.0164077813"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00820389064" rpy="0 0 0"/>
      <geometry>
        <box size="0.0206281747 0.0206281747 0.0164077813"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j2" type="revolute">
    <parent link="pinky_j1_link"/>
    <child link="pinky_j2_link"/>
    <origin xyz="0 0 0.0292218027" rpy="0 0 0"/>
    <axis xyz="0.999919696 -0.00338299897 -0.0122129963"/>
    <limit lower="-0.103106035" upper="1.74610054" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_tip">
    <inertial>
      <origin xyz="0 0 -0.0103140873" rpy="0 0 0"/>
      <mass value="0.00505561169"/>
      <inertia ixx="2.15127193e-07" ixy="0" ixz="0" iyy="2.15127193e-07" iyz="0" izz="2.15127193e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0103140873" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0103140873"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0103140873" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0103140873"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_tip_joint" type="fixed">
    <parent link="pinky_j2_link"/>
    <child link="pinky_tip"/>
    <origin xyz="0 0 0.0267218686" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00279732063"/>
      <inertia ixx="8.02249658e-08" ixy="0" ixz="0" iyy="8.02249658e-08" iyz="0" izz="8.02249658e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0084674697"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0084674697"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0433918792 -0.0270719568 0.0409472016" rpy="0 1.03324656 0"/>
    <axis xyz="0.0615349775 -0.0468529829 -0.997004636"/>
    <limit lower="-0.67668248" upper="0.67668248" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0209886432" rpy="0 0 0"/>
      <mass value="0.00790014402"/>
      <inertia ixx="6.01669252e-07" ixy="0" ixz="0" iyy="6.01669252e-07" iyz="0" izz="3.77616577e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0209886432" rpy="0 0 0"/>
      <geometry>
        <box size="0.0169349394 0.0169349394 0.025042347"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0209886432" rpy="0 0 0"/>
      <geometry>
        <box size="0.0169349394 0.0169349394 0.025042347"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.342622094 -0.938772259 -0.03628701"/>
    <limit lower="-0.0479100018" upper="1.32582867" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0114032376" rpy="0 0 0"/>
      <mass value="0.00649329833"/>
      <inertia ixx="4.21504476e-07" ixy="0" ixz="0" iyy="4.21504476e-07" iyz="0" izz="2.80109998e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0114032376" rpy="0 0 0"/>
      <geometry>
        <box size="0.0160881924 0.0160881924 0.0228064751"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0114032376" rpy="0 0 0"/>
      <geometry>
        <box size="0.0160881924 0.0160881924 0.0228064751"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0335098167" rpy="0 0 0"/>
    <axis xyz="0.985795727 -0.164742954 -0.0326579909"/>
    <limit lower="-0.33818092" upper="1.60698862" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.00626593006" rpy="0 0 0"/>
      <mass value="0.0032201043"/>
      <inertia ixx="1.0482554e-07" ixy="0" ixz="0" iyy="1.0482554e-07" iyz="0" izz="1.25366183e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00626593006" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152837828 0.0152837828 0.0125318601"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00626593006" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152837828 0.0152837828 0.0125318601"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0228064751" rpy="0 0 0"/>
    <axis xyz="0.996197947 -0.076342996 -0.0419689978"/>
    <limit lower="-0.0646693784" upper="1.89180967" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.0076418914" rpy="0 0 0"/>
      <mass value="0.00205628771"/>
      <inertia ixx="4.80336505e-08" ixy="0" ixz="0" iyy="4.80336505e-08" iyz="0" izz="4.80336505e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0076418914" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0076418914"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0076418914" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0076418914"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0201737515" rpy="0 0 0"/>
  </joint>
</robot>
