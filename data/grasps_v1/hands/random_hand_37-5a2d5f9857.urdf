<?xml version="1.0"?>
<robot name="random_hand_37">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.051541718" rpy="0 0 0"/>
      <mass value="0.206985962"/>
      <inertia ixx="0.000189630091" ixy="0" ixz="0" iyy="0.000339641397" iyz="0" izz="0.00016269263"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.051541718" rpy="0 0 0"/>
      <geometry>
        <box size="0.0952076516 0.019172885 0.103083436"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.051541718" rpy="0 0 0"/>
      <geometry>
        <box size="0.0952076516 0.019172885 0.103083436"/>
      </geometry>
    </collision>
  </link>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0022876762"/>
      <inertia ixx="5.73759713e-08" ixy="0" ixz="0" iyy="5.73759713e-08" iyz="0" izz="5.73759713e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00791840577"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00791840577"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0353962771 0 0.112239805" rpy="0 0.0214874412 0"/>
    <axis xyz="0.00250499955 0.999423819 0.0338489939"/>
    <limit lower="-0.40256736" upper="0.40256736" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0333450411" rpy="0 0 0"/>
      <mass value="0.0140296576"/>
      <inertia ixx="3.31668089e-06" ixy="0" ixz="0" iyy="3.31668089e-06" iyz="0" izz="5.86450443e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0333450411" rpy="0 0 0"/>
      <geometry>
        <box size="0.0158368115 0.0158368115 0.0508532706"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0333450411" rpy="0 0 0"/>
      <geometry>
        <box size="0.0158368115 0.0158368115 0.0508532706"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.999169021 0.0364870007 0.0181650004"/>
    <limit lower="-0.0719113066" upper="1.46862265" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.00925172677" rpy="0 0 0"/>
      <mass value="0.00441516434"/>
      <inertia ixx="2.0578297e-07" ixy="0" ixz="0" iyy="2.0578297e-07" iyz="0" izz="1.59623569e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00925172677" rpy="0 0 0"/>
      <geometry>
        <box size="0.0147282347 0.0147282347 0.0185034535"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00925172677" rpy="0 0 0"/>
      <geometry>
        <box size="0.0147282347 0.0147282347 0.0185034535"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0587716764" rpy="0 0 0"/>
    <axis xyz="0.999803942 0.0197309989 0.0016629999"/>
    <limit lower="-0.0816863253" upper="1.58391801" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00736411737" rpy="0 0 0"/>
      <mass value="0.00184010836"/>
      <inertia ixx="3.99157959e-08" ixy="0" ixz="0" iyy="3.99157959e-08" iyz="0" izz="3.99157959e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00736411737" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00736411737"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00736411737" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00736411737"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0258675709" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00197639076"/>
      <inertia ixx="4.49635391e-08" ixy="0" ixz="0" iyy="4.49635391e-08" iyz="0" izz="4.49635391e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00754160601"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00754160601"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="0.0156015084 0 0.111548546" rpy="0 0.00947095354 0"/>
    <axis xyz="0.0193069951 0.998341745 0.0542309862"/>
    <limit lower="-0.214676506" upper="0.214676506" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0351303805" rpy="0 0 0"/>
      <mass value="0.013808381"/>
      <inertia ixx="3.76516026e-06" ixy="0" ixz="0" iyy="3.76516026e-06" iyz="0" izz="5.23575342e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0351303805" rpy="0 0 0"/>
      <geometry>
        <box size="0.015083212 0.015083212 0.0551775491"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0351303805" rpy="0 0 0"/>
      <geometry>
        <box size="0.015083212 0.015083212 0.0551775491"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.993494955 0.0280359987 0.110370995"/>
    <limit lower="-0.0992635094" upper="1.27803695" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0164000635" rpy="0 0 0"/>
      <mass value="0.00709940216"/>
      <inertia ixx="7.52901016e-07" ixy="0" ixz="0" iyy="7.52901016e-07" iyz="0" izz="2.32822044e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0164000635" rpy="0 0 0"/>
      <geometry>
        <box size="0.0140273872 0.0140273872 0.0328001269"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0164000635" rpy="0 0 0"/>
      <geometry>
        <box size="0.0140273872 0.0140273872 0.0328001269"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0627191551" rpy="0 0 0"/>
    <axis xyz="0.995972985 0.0264899996 -0.0856509987"/>
    <limit lower="-0.138356213" upper="1.35289097" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.0127107365" rpy="0 0 0"/>
      <mass value="0.00475896886"/>
      <inertia ixx="3.23782624e-07" ixy="0" ixz="0" iyy="3.23782624e-07" iyz="0" izz="1.34983622e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0127107365" rpy="0 0 0"/>
      <geometry>
        <box size="0.0130454701 0.0130454701 0.025421473"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0127107365" rpy="0 0 0"/>
      <geometry>
        <box size="0.0130454701 0.0130454701 0.025421473"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0328001269" rpy="0 0 0"/>
    <axis xyz="0.993716857 -0.0507439927 0.0997589856"/>
    <limit lower="-0.135786958" upper="1.39793074" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00652273504" rpy="0 0 0"/>
      <mass value="0.00127870542"/>
      <inertia ixx="2.17615574e-08" ixy="0" ixz="0" iyy="2.17615574e-08" iyz="0" izz="2.17615574e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00652273504" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00652273504"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00652273504" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00652273504"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j3_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.031944208" rpy="0 0 0"/>
  </joint>
  <link name="ring_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0065483794"/>
      <inertia ixx="3.3110229e-07" ixy="0" ixz="0" iyy="3.3110229e-07" iyz="0" izz="3.3110229e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.011243051"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.011243051"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j0" type="revolute">
    <parent link="palm"/>
    <child link="ring_j0_link"/>
    <origin xyz="-0.00695643926 0 0.115241912" rpy="0 -0.00422293224 0"/>
    <axis xyz="-0.0117299968 0.99976173 0.018408995"/>
    <limit lower="-0.300897808" upper="0.300897808" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0298087673" rpy="0 0 0"/>
      <mass value="0.0206520297"/>
      <inertia ixx="3.24300212e-06" ixy="0" ixz="0" iyy="3.24300212e-06" iyz="0" izz="1.740363e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0298087673" rpy="0 0 0"/>
      <geometry>
        <box size="0.0224861019 0.0224861019 0.0371314326"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0298087673" rpy="0 0 0"/>
      <geometry>
        <box size="0.0224861019 0.0224861019 0.0371314326"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_j0_link"/>
    <child link="ring_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.999673147 -0.0140420021 0.0213640031"/>
    <limit lower="-0.133737151" upper="1.21436683" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.0140514619" rpy="0 0 0"/>
      <mass value="0.0135188092"/>
      <inertia ixx="1.38239872e-06" ixy="0" ixz="0" iyy="1.38239872e-06" iyz="0" izz="9.85329385e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0140514619" rpy="0 0 0"/>
      <geometry>
        <box size="0.0209120748 0.0209120748 0.0281029237"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0140514619" rpy="0 0 0"/>
      <geometry>
        <box size="0.0209120748 0.0209120748 0.0281029237"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0483744836" rpy="0 0 0"/>
    <axis xyz="0.999205839 0.0397749936 -0.00237499962"/>
    <limit lower="-0.0326333482" upper="1.8217955" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j3_link">
    <inertial>
      <origin xyz="0 0 0.00710023896" rpy="0 0 0"/>
      <mass value="0.0059082082"/>
      <inertia ixx="2.85507863e-07" ixy="0" ixz="0" iyy="2.85507863e-07" iyz="0" izz="3.72447176e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00710023896" rpy="0 0 0"/>
      <geometry>
        <box size="0.0194482296 0.0194482296 0.0142004779"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00710023896" rpy="0 0 0"/>
      <geometry>
        <box size="0.0194482296 0.0194482296 0.0142004779"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_j2_link"/>
    <child link="ring_j3_link"/>
    <origin xyz="0 0 0.0281029237" rpy="0 0 0"/>
    <axis xyz="0.998680234 0.0501630118 -0.0110210026"/>
    <limit lower="-0.103376255" upper="1.67891854" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00946698529" rpy="0 0 0"/>
      <mass value="0.00390945664"/>
      <inertia ixx="1.4015216e-07" ixy="0" ixz="0" iyy="1.4015216e-07" iyz="0" izz="1.4015216e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00946698529" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00946698529"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00946698529" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00946698529"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j3_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0236674632" rpy="0 0 0"/>
  </joint>
  <link name="pinky_j1_link">
    <inertial>
      <origin xyz="0 0 0.028428331" rpy="0 0 0"/>
      <mass value="0.027563789"/>
      <inertia ixx="8.43774015e-06" ixy="0" ixz="0" iyy="8.43774015e-06" iyz="0" izz="2.02466204e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.028428331" rpy="0 0 0"/>
      <geometry>
        <box size="0.0209933834 0.0209933834 0.0568566619"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.028428331" rpy="0 0 0"/>
      <geometry>
        <box size="0.0209933834 0.0209933834 0.0568566619"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j1" type="revolute">
    <parent link="palm"/>
    <child link="pinky_j1_link"/>
    <origin xyz="-0.0353962771 0 0.10631375" rpy="0 -0.0214874412 0"/>
    <axis xyz="0.999501636 0.0142749948 -0.0281549898"/>
    <limit lower="-0.297770553" upper="1.68064869" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j2_link">
    <inertial>
      <origin xyz="0 0 0.00988616692" rpy="0 0 0"/>
      <mass value="0.00829051272"/>
      <inertia ixx="5.33443209e-07" ixy="0" ixz="0" iyy="5.33443209e-07" iyz="0" izz="5.26697079e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00988616692" rpy="0 0 0"/>
      <geometry>
        <box size="0.0195238465 0.0195238465 0.0197723338"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00988616692" rpy="0 0 0"/>
      <geometry>
        <box size="0.0195238465 0.0195238465 0.0197723338"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j2" type="revolute">
    <parent link="pinky_j1_link"/>
    <child link="pinky_j2_link"/>
    <origin xyz="0 0 0.0568566619" rpy="0 0 0"/>
    <axis xyz="0.993663083 -0.0899600075 -0.0673860057"/>
    <limit lower="-0.0714877748" upper="1.79967757" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_tip">
    <inertial>
      <origin xyz="0 0 -0.00976192326" rpy="0 0 0"/>
      <mass value="0.00428634835"/>
      <inertia ixx="1.63387276e-07" ixy="0" ixz="0" iyy="1.63387276e-07" iyz="0" izz="1.63387276e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00976192326" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00976192326"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00976192326" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00976192326"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_tip_joint" type="fixed">
    <parent link="pinky_j2_link"/>
    <child link="pinky_tip"/>
    <origin xyz="0 0 0.0295342571" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0227597602" rpy="0 0 0"/>
      <mass value="0.0268159329"/>
      <inertia ixx="5.82705719e-06" ixy="0" ixz="0" iyy="5.82705719e-06" iyz="0" izz="2.3935594e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0227597602" rpy="0 0 0"/>
      <geometry>
        <box size="0.0231420205 0.0231420205 0.0455195203"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0227597602" rpy="0 0 0"/>
      <geometry>
        <box size="0.0231420205 0.0231420205 0.0455195203"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0450565674 -0.0229006224 0.026115255" rpy="0 0.712634006 0"/>
    <axis xyz="0.979278294 -0.201770061 -0.0174030052"/>
    <limit lower="-0.0786705631" upper="1.25994746" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.00828567323" rpy="0 0 0"/>
      <mass value="0.00881049363"/>
      <inertia ixx="5.5649002e-07" ixy="0" ixz="0" iyy="5.5649002e-07" iyz="0" izz="7.09739131e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00828567323" rpy="0 0 0"/>
      <geometry>
        <box size="0.0219849195 0.0219849195 0.0165713465"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00828567323" rpy="0 0 0"/>
      <geometry>
        <box size="0.0219849195 0.0219849195 0.0165713465"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0455195203" rpy="0 0 0"/>
    <axis xyz="0.993504022 -0.109583002 -0.0306810007"/>
    <limit lower="-0.196427123" upper="1.51177155" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.0109924597" rpy="0 0 0"/>
      <mass value="0.00612020468"/>
      <inertia ixx="2.95811944e-07" ixy="0" ixz="0" iyy="2.95811944e-07" iyz="0" izz="2.95811944e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0109924597" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0109924597"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0109924597" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0109924597"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0275638062" rpy="0 0 0"/>
  </joint>
</robot>
