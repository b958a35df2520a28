<?xml version="1.0"?>
<robot name="random_hand_39">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0312561065" rpy="0 0 0"/>
      <mass value="0.1497637"/>
      <inertia ixx="7.47267333e-05" ixy="0" ixz="0" iyy="7.47267333e-05" iyz="0" izz="5.19129485e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0312561065" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0263299215" length="0.062512213"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0312561065" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0263299215" length="0.062512213"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0158039881" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0158039881" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0158039881" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.0763127396" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.210375187" upper="0.399964633" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0484833852" rpy="0 0 0"/>
      <mass value="0.184322618"/>
      <inertia ixx="0.000150761233" ixy="0" ixz="0" iyy="0.000255626495" iyz="0" izz="0.000117537149"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0484833852" rpy="0 0 0"/>
      <geometry>
        <box size="0.0850855979 0.0203098614 0.0969667703"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0484833852" rpy="0 0 0"/>
      <geometry>
        <box size="0.0850855979 0.0203098614 0.0969667703"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0316079762" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.333713035" upper="0.214804411" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0188980007" rpy="0 0 0"/>
      <mass value="0.00866678379"/>
      <inertia ixx="1.17550538e-06" ixy="0" ixz="0" iyy="1.17550538e-06" iyz="0" izz="2.875395e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0188980007" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00814581933" length="0.0377960015"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0188980007" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00814581933" length="0.0377960015"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0130892034 0 0.0992261289" rpy="0 0.0352883947 0"/>
    <axis xyz="0.994389534 -0.0633709703 -0.0846969603"/>
    <limit lower="-0.252912726" upper="1.37783501" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0122625905" rpy="0 0 0"/>
      <mass value="0.00486396255"/>
      <inertia ixx="3.13585418e-07" ixy="0" ixz="0" iyy="3.13585418e-07" iyz="0" izz="1.39571155e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0122625905" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00757561198" length="0.024525181"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0122625905" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00757561198" length="0.024525181"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0377960015" rpy="0 0 0"/>
    <axis xyz="0.996672031 0.0731880023 -0.0358940011"/>
    <limit lower="-0.171123429" upper="1.32132799" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00991307082" rpy="0 0 0"/>
      <mass value="0.00340080792"/>
      <inertia ixx="1.53599037e-07" ixy="0" ixz="0" iyy="1.53599037e-07" iyz="0" izz="8.44021383e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00991307082" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00704531914" length="0.0198261416"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00991307082" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00704531914" length="0.0198261416"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.024525181" rpy="0 0 0"/>
    <axis xyz="0.996945781 0.0628729862 -0.0463259898"/>
    <limit lower="-0.0658726845" upper="1.22010885" effort="5" velocity="3"/>
  </joint>
  <link name="index_j4_link">
    <inertial>
      <origin xyz="0 0 0.00648665505" rpy="0 0 0"/>
      <mass value="0.00192468914"/>
      <inertia ixx="4.76518801e-08" ixy="0" ixz="0" iyy="4.76518801e-08" iyz="0" izz="4.13140565e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00648665505" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0065521468" length="0.0129733101"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00648665505" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0065521468" length="0.0129733101"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j4" type="revolute">
    <parent link="index_j3_link"/>
    <child link="index_j4_link"/>
    <origin xyz="0 0 0.0198261416" rpy="0 0 0"/>
    <axis xyz="0.996976974 -0.0749849981 0.0203509995"/>
    <limit lower="-0.267404703" upper="1.83289794" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.0065521468" rpy="0 0 0"/>
      <mass value="0.00129608102"/>
      <inertia ixx="2.22566288e-08" ixy="0" ixz="0" iyy="2.22566288e-08" iyz="0" izz="2.22566288e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0065521468" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0065521468"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0065521468" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0065521468"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j4_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0195254569" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0229442525" rpy="0 0 0"/>
      <mass value="0.0217144133"/>
      <inertia ixx="4.55377984e-06" ixy="0" ixz="0" iyy="4.55377984e-06" iyz="0" izz="1.48668766e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0229442525" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.01170175" length="0.045888505"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0229442525" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.01170175" length="0.045888505"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="-0.0130892034 0 0.0973603369" rpy="0 -0.0352883947 0"/>
    <axis xyz="0.998161227 0.0341050078 -0.0501100114"/>
    <limit lower="-0.102274413" upper="1.36292208" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.011018963" rpy="0 0 0"/>
      <mass value="0.00901946561"/>
      <inertia ixx="6.32087851e-07" ixy="0" ixz="0" iyy="6.32087851e-07" iyz="0" izz="5.3409479e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.011018963" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0108826275" length="0.0220379259"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.011018963" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0108826275" length="0.0220379259"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.045888505" rpy="0 0 0"/>
    <axis xyz="0.999969126 0.00756200096 -0.00213600027"/>
    <limit lower="-0.239298063" upper="1.3454109" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.0132777944" rpy="0 0 0"/>
      <mass value="0.009400088"/>
      <inertia ixx="7.93127504e-07" ixy="0" ixz="0" iyy="7.93127504e-07" iyz="0" izz="4.81432441e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0132777944" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0101208436" length="0.0265555887"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0132777944" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0101208436" length="0.0265555887"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0220379259" rpy="0 0 0"/>
    <axis xyz="0.992554693 -0.0933479711 0.0782389758"/>
    <limit lower="-0.29869401" upper="1.42000466" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j4_link">
    <inertial>
      <origin xyz="0 0 0.00712868378" rpy="0 0 0"/>
      <mass value="0.00436496965"/>
      <inertia ixx="1.70616289e-07" ixy="0" ixz="0" iyy="1.70616289e-07" iyz="0" izz="1.93352841e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00712868378" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00941238455" length="0.0142573676"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00712868378" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00941238455" length="0.0142573676"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j4" type="revolute">
    <parent link="middle_j3_link"/>
    <child link="middle_j4_link"/>
    <origin xyz="0 0 0.0265555887" rpy="0 0 0"/>
    <axis xyz="0.99689262 0.0386389853 -0.0686449739"/>
    <limit lower="-0.121089999" upper="1.63955647" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00941238455" rpy="0 0 0"/>
      <mass value="0.00384220278"/>
      <inertia ixx="1.36156882e-07" ixy="0" ixz="0" iyy="1.36156882e-07" iyz="0" izz="1.36156882e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00941238455" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00941238455"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00941238455" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00941238455"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j4_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0236697521" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0273597166" rpy="0 0 0"/>
      <mass value="0.0218607086"/>
      <inertia ixx="6.08644781e-06" ixy="0" ixz="0" iyy="6.08644781e-06" iyz="0" izz="1.26361371e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0273597166" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0107520195" length="0.0547194331"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0273597166" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0107520195" length="0.0547194331"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0285988743 -0.0233789832 0.0433921319" rpy="0 0.777959969 0"/>
    <axis xyz="0.531496269 -0.847059429 -0.00142800072"/>
    <limit lower="-0.0185806601" upper="1.73514683" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.00874845993" rpy="0 0 0"/>
      <mass value="0.00630857774"/>
      <inertia ixx="3.25493825e-07" ixy="0" ixz="0" iyy="3.25493825e-07" iyz="0" izz="3.29100667e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00874845993" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0102144185" length="0.0174969199"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00874845993" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0102144185" length="0.0174969199"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0547194331" rpy="0 0 0"/>
    <axis xyz="0.981050637 -0.193448929 0.010823996"/>
    <limit lower="-0.335941681" upper="1.35039333" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.0102144185" rpy="0 0 0"/>
      <mass value="0.00491046073"/>
      <inertia ixx="2.04931884e-07" ixy="0" ixz="0" iyy="2.04931884e-07" iyz="0" izz="2.04931884e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0102144185" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0102144185"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0102144185" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0102144185"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0277113384" rpy="0 0 0"/>
  </joint>
</robot>
