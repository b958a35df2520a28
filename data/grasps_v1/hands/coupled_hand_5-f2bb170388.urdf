<?xml version="1.0"?>
<robot name="coupled_hand_5">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand (coupled_hand) -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0291160576" rpy="0 0 0"/>
      <mass value="0.18164234"/>
      <inertia ixx="9.23179475e-05" ixy="0" ixz="0" iyy="9.23179475e-05" iyz="0" izz="8.19783279e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0291160576" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0300438775" length="0.0582321152"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0291160576" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0300438775" length="0.0582321152"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0116870376" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0116870376" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0116870376" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.066006079" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.357513911" upper="0.441930295" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0467680671" rpy="0 0 0"/>
      <mass value="0.302961142"/>
      <inertia ixx="0.000243349378" ixy="0" ixz="0" iyy="0.00046688114" iyz="0" izz="0.000268462256"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0467680671" rpy="0 0 0"/>
      <geometry>
        <box size="0.098710209 0.0298299659 0.0935361342"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0467680671" rpy="0 0 0"/>
      <geometry>
        <box size="0.098710209 0.0298299659 0.0935361342"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0233740753" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.635787026" upper="0.3533496" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00382714876"/>
      <inertia ixx="1.35268924e-07" ixy="0" ixz="0" iyy="1.35268924e-07" iyz="0" izz="1.35268924e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00940007567"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00940007567"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0359664946 0 0.104226465" rpy="0 0.00646093855 0"/>
    <axis xyz="0.010577001 0.999694099 -0.0223570022"/>
    <limit lower="-0.330519477" upper="0.330519477" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0322756551" rpy="0 0 0"/>
      <mass value="0.0139703523"/>
      <inertia ixx="2.74546854e-06" ixy="0" ixz="0" iyy="2.74546854e-06" iyz="0" izz="6.172201e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0322756551" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00940007567" length="0.0457511589"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0322756551" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00940007567" length="0.0457511589"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.996495879 -0.0269299967 -0.0791879904"/>
    <limit lower="-0.00369930521" upper="1.89489322" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0106295985" rpy="0 0 0"/>
      <mass value="0.00561458954"/>
      <inertia ixx="3.18733157e-07" ixy="0" ixz="0" iyy="3.18733157e-07" iyz="0" izz="2.14544119e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0106295985" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00874207038" length="0.0212591971"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0106295985" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00874207038" length="0.0212591971"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0551512346" rpy="0 0 0"/>
    <axis xyz="0.9997845 -0.0204600102 0.00351300176"/>
    <limit lower="-0.00172502634" upper="0.883609359" effort="5" velocity="3"/>
    <mimic joint="index_j1" multiplier="0.466310899" offset="0"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00874207038" rpy="0 0 0"/>
      <mass value="0.0030783939"/>
      <inertia ixx="9.4105017e-08" ixy="0" ixz="0" iyy="9.4105017e-08" iyz="0" izz="9.4105017e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00874207038" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00874207038"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00874207038" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00874207038"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0300012675" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0272625574" rpy="0 0 0"/>
      <mass value="0.0269659235"/>
      <inertia ixx="7.64556794e-06" ixy="0" ixz="0" iyy="7.64556794e-06" iyz="0" izz="1.92957406e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0272625574" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0119629442" length="0.0545251148"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0272625574" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0119629442" length="0.0545251148"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="-0.000450688433 0 0.0937235815" rpy="0 -8.09606357e-05 0"/>
    <axis xyz="0.999692805 0.0247179952 -0.00182099965"/>
    <limit lower="-0.137053652" upper="1.73509754" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0143351919" rpy="0 0 0"/>
      <mass value="0.0122636038"/>
      <inertia ixx="1.21953742e-06" ixy="0" ixz="0" iyy="1.21953742e-06" iyz="0" izz="7.58979706e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0143351919" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0111255381" length="0.0286703837"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0143351919" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0111255381" length="0.0286703837"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0545251148" rpy="0 0 0"/>
    <axis xyz="0.993702765 -0.103890975 0.0419699901"/>
    <limit lower="-0.273735633" upper="1.59919342" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.0117531456" rpy="0 0 0"/>
      <mass value="0.00869630204"/>
      <inertia ixx="6.33171561e-07" ixy="0" ixz="0" iyy="6.33171561e-07" iyz="0" izz="4.65492368e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0117531456" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103467504" length="0.0235062912"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0117531456" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103467504" length="0.0235062912"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0286703837" rpy="0 0 0"/>
    <axis xyz="0.995503149 -0.060332009 0.0730310109"/>
    <limit lower="-0.201803082" upper="1.17895561" effort="5" velocity="3"/>
    <mimic joint="middle_j2" multiplier="0.737218896" offset="0"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.0103467504" rpy="0 0 0"/>
      <mass value="0.00510379488"/>
      <inertia ixx="2.18555202e-07" ixy="0" ixz="0" iyy="2.18555202e-07" iyz="0" izz="2.18555202e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0103467504" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0103467504"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0103467504" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0103467504"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j3_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0338530416" rpy="0 0 0"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0334829633" rpy="0 0 0"/>
      <mass value="0.0299545607"/>
      <inertia ixx="1.21634327e-05" ixy="0" ixz="0" iyy="1.21634327e-05" iyz="0" izz="1.93865028e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0334829633" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.011377144" length="0.0669659267"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0334829633" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.011377144" length="0.0669659267"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="palm"/>
    <child link="ring_j1_link"/>
    <origin xyz="-0.0359664946 0 0.0962385633" rpy="0 -0.00646093855 0"/>
    <axis xyz="0.993598842 0.0750999881 0.0843879866"/>
    <limit lower="-0.187855082" upper="1.21062773" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.0156895867" rpy="0 0 0"/>
      <mass value="0.012139938"/>
      <inertia ixx="1.33590807e-06" ixy="0" ixz="0" iyy="1.33590807e-06" iyz="0" izz="6.79546035e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0156895867" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.010580744" length="0.0313791734"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0156895867" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.010580744" length="0.0313791734"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0669659267" rpy="0 0 0"/>
    <axis xyz="0.999709083 0.0187110015 -0.0152200013"/>
    <limit lower="-0.176194842" upper="1.32233591" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.010580744" rpy="0 0 0"/>
      <mass value="0.00545795449"/>
      <inertia ixx="2.4441188e-07" ixy="0" ixz="0" iyy="2.4441188e-07" iyz="0" izz="2.4441188e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.010580744" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.010580744"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.010580744" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.010580744"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j2_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0419599174" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00432093164"/>
      <inertia ixx="1.6559026e-07" ixy="0" ixz="0" iyy="1.6559026e-07" iyz="0" izz="1.6559026e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00978810683"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00978810683"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.040817592 -0.0263828701 0.0250544403" rpy="0 0.986106317 0"/>
    <axis xyz="-0.010485 -0.00201300001 -0.999943005"/>
    <limit lower="-0.694149597" upper="0.694149597" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0337592604" rpy="0 0 0"/>
      <mass value="0.0158729953"/>
      <inertia ixx="3.42047958e-06" ixy="0" ixz="0" iyy="3.42047958e-06" iyz="0" izz="7.60372311e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0337592604" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00978810683" length="0.0479423071"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0337592604" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00978810683" length="0.0479423071"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.897835346 -0.434104167 -0.0737920284"/>
    <limit lower="-0.247920834" upper="1.84865369" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0164658524" rpy="0 0 0"/>
      <mass value="0.0098401424"/>
      <inertia ixx="1.10200963e-06" ixy="0" ixz="0" iyy="1.10200963e-06" iyz="0" izz="4.25418135e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0164658524" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00929870148" length="0.0329317048"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0164658524" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00929870148" length="0.0329317048"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0577304139" rpy="0 0 0"/>
    <axis xyz="0.546589164 -0.837331251 -0.0108010032"/>
    <limit lower="-0.325772979" upper="1.81177923" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.00828691571" rpy="0 0 0"/>
      <mass value="0.00446948308"/>
      <inertia ixx="1.89505403e-07" ixy="0" ixz="0" iyy="1.89505403e-07" iyz="0" izz="1.74389015e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00828691571" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00883376641" length="0.0165738314"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00828691571" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00883376641" length="0.0165738314"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0329317048" rpy="0 0 0"/>
    <axis xyz="0.73759504 -0.672143036 0.0646320035"/>
    <limit lower="-0.256613269" upper="1.41850422" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00883376641" rpy="0 0 0"/>
      <mass value="0.00317628181"/>
      <inertia ixx="9.91450055e-08" ixy="0" ixz="0" iyy="9.91450055e-08" iyz="0" izz="9.91450055e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00883376641" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00883376641"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00883376641" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00883376641"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0254075978" rpy="0 0 0"/>
  </joint>
</robot>
