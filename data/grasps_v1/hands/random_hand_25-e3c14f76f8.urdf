<?xml version="1.0"?>
<robot name="random_hand_25">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0277636647" rpy="0 0 0"/>
      <mass value="0.103056196"/>
      <inertia ixx="4.03161987e-05" ixy="0" ixz="0" iyy="4.03161987e-05" iyz="0" izz="2.7673805e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0277636647" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0231746072" length="0.0555273295"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0277636647" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0231746072" length="0.0555273295"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0131286193" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0131286193" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0131286193" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.0658596975" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.25598898" upper="0.385912468" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0350078009" rpy="0 0 0"/>
      <mass value="0.119384605"/>
      <inertia ixx="5.34475041e-05" ixy="0" ixz="0" iyy="9.96195221e-05" iyz="0" izz="5.55261333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0350078009" rpy="0 0 0"/>
      <geometry>
        <box size="0.0714920897 0.0216821739 0.0700156018"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0350078009" rpy="0 0 0"/>
      <geometry>
        <box size="0.0714920897 0.0216821739 0.0700156018"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0262572386" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.484026568" upper="0.422715405" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0186691565" rpy="0 0 0"/>
      <mass value="0.00950531101"/>
      <inertia ixx="1.28763635e-06" ixy="0" ixz="0" iyy="1.28763635e-06" iyz="0" izz="3.66635097e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0186691565" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152128113 0.0152128113 0.0373383129"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0186691565" rpy="0 0 0"/>
      <geometry>
        <box size="0.0152128113 0.0152128113 0.0373383129"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0235257756 0 0.0724030464" rpy="0 0.0775653879 0"/>
    <axis xyz="0.999308944 -0.0286039984 0.0237369987"/>
    <limit lower="-0.301732055" upper="1.67316489" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0117926685" rpy="0 0 0"/>
      <mass value="0.00519301557"/>
      <inertia ixx="3.2734676e-07" ixy="0" ixz="0" iyy="3.2734676e-07" iyz="0" izz="1.73242015e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0117926685" rpy="0 0 0"/>
      <geometry>
        <box size="0.0141479145 0.0141479145 0.0235853371"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0117926685" rpy="0 0 0"/>
      <geometry>
        <box size="0.0141479145 0.0141479145 0.0235853371"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0373383129" rpy="0 0 0"/>
    <axis xyz="0.999501459 -0.00821200377 0.030486014"/>
    <limit lower="-0.324395341" upper="1.40982997" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00707395724" rpy="0 0 0"/>
      <mass value="0.00163105492"/>
      <inertia ixx="3.26477637e-08" ixy="0" ixz="0" iyy="3.26477637e-08" iyz="0" izz="3.26477637e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00707395724" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00707395724"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00707395724" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00707395724"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0306592943" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0217665879" rpy="0 0 0"/>
      <mass value="0.0126570341"/>
      <inertia ixx="2.27768668e-06" ixy="0" ixz="0" iyy="2.27768668e-06" iyz="0" izz="5.57570274e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0217665879" rpy="0 0 0"/>
      <geometry>
        <box size="0.0162577132 0.0162577132 0.0435331758"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0217665879" rpy="0 0 0"/>
      <geometry>
        <box size="0.0162577132 0.0162577132 0.0435331758"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="0.000206322264 0 0.0728986961" rpy="0 0.000680252445 0"/>
    <axis xyz="0.992715743 0.0509429868 -0.109179972"/>
    <limit lower="-0.264594927" upper="1.57904307" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0084784268" rpy="0 0 0"/>
      <mass value="0.00426405469"/>
      <inertia ixx="1.83403887e-07" ixy="0" ixz="0" iyy="1.83403887e-07" iyz="0" izz="1.62463695e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0084784268" rpy="0 0 0"/>
      <geometry>
        <box size="0.0151196732 0.0151196732 0.0169568536"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0084784268" rpy="0 0 0"/>
      <geometry>
        <box size="0.0151196732 0.0151196732 0.0169568536"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0435331758" rpy="0 0 0"/>
    <axis xyz="0.999215344 -0.0219110075 -0.0329940113"/>
    <limit lower="-0.0831691762" upper="1.60892335" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00755983662" rpy="0 0 0"/>
      <mass value="0.00199075825"/>
      <inertia ixx="4.5509633e-08" ixy="0" ixz="0" iyy="4.5509633e-08" iyz="0" izz="4.5509633e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00755983662" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00755983662"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00755983662" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00755983662"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0245166902" rpy="0 0 0"/>
  </joint>
  <link name="ring_j0_link">
    <inertial>
      <origin xyz="0 0 0.00441448693" rpy="0 0 0"/>
      <mass value="0.0045598569"/>
      <inertia ixx="2.08029985e-07" ixy="0" ixz="0" iyy="2.08029985e-07" iyz="0" izz="3.56819237e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00441448693" rpy="0 0 0"/>
      <geometry>
        <box size="0.0216682655 0.0216682655 0.00882897385"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00441448693" rpy="0 0 0"/>
      <geometry>
        <box size="0.0216682655 0.0216682655 0.00882897385"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j0" type="revolute">
    <parent link="palm"/>
    <child link="ring_j0_link"/>
    <origin xyz="-0.0235257756 0 0.0742261842" rpy="0 -0.0775653879 0"/>
    <axis xyz="0.0309299848 0.999192509 -0.0256449874"/>
    <limit lower="-0.249475713" upper="0.249475713" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0272815879" rpy="0 0 0"/>
      <mass value="0.0281799762"/>
      <inertia ixx="8.09388536e-06" ixy="0" ixz="0" iyy="8.09388536e-06" iyz="0" izz="2.20514763e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0272815879" rpy="0 0 0"/>
      <geometry>
        <box size="0.0216682655 0.0216682655 0.0545631758"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0272815879" rpy="0 0 0"/>
      <geometry>
        <box size="0.0216682655 0.0216682655 0.0545631758"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_j0_link"/>
    <child link="ring_j1_link"/>
    <origin xyz="0 0 0.00882897385" rpy="0 0 0"/>
    <axis xyz="0.998702104 -0.0199350021 -0.0468690049"/>
    <limit lower="-0.0358588887" upper="1.32568165" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.0131881202" rpy="0 0 0"/>
      <mass value="0.0117820204"/>
      <inertia ixx="1.08177453e-06" ixy="0" ixz="0" iyy="1.08177453e-06" iyz="0" izz="7.97411904e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0131881202" rpy="0 0 0"/>
      <geometry>
        <box size="0.0201514869 0.0201514869 0.0263762403"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0131881202" rpy="0 0 0"/>
      <geometry>
        <box size="0.0201514869 0.0201514869 0.0263762403"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0545631758" rpy="0 0 0"/>
    <axis xyz="0.996106811 -0.0354239933 0.0807239847"/>
    <limit lower="-0.114718289" upper="1.37149422" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j3_link">
    <inertial>
      <origin xyz="0 0 0.00596680571" rpy="0 0 0"/>
      <mass value="0.00461046436"/>
      <inertia ixx="1.89655974e-07" ixy="0" ixz="0" iyy="1.89655974e-07" iyz="0" izz="2.69881746e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00596680571" rpy="0 0 0"/>
      <geometry>
        <box size="0.0187408828 0.0187408828 0.0119336114"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00596680571" rpy="0 0 0"/>
      <geometry>
        <box size="0.0187408828 0.0187408828 0.0119336114"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_j2_link"/>
    <child link="ring_j3_link"/>
    <origin xyz="0 0 0.0263762403" rpy="0 0 0"/>
    <axis xyz="0.999766723 -0.0182439949 -0.0115609968"/>
    <limit lower="-0.293317121" upper="1.86083805" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00795574095" rpy="0 0 0"/>
      <mass value="0.0023201881"/>
      <inertia ixx="5.87414216e-08" ixy="0" ixz="0" iyy="5.87414216e-08" iyz="0" izz="5.87414216e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00795574095" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00795574095"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00795574095" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00795574095"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j3_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0198893524" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00543671319"/>
      <inertia ixx="2.42828598e-07" ixy="0" ixz="0" iyy="2.42828598e-07" iyz="0" izz="2.42828598e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.010567"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.010567"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.024842502 -0.0241520772 0.0274957034" rpy="0 0.795569694 0"/>
    <axis xyz="0.053621003 -0.0823000046 -0.995164055"/>
    <limit lower="-0.908618589" upper="0.908618589" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0224705701" rpy="0 0 0"/>
      <mass value="0.0116966993"/>
      <inertia ixx="9.8781148e-07" ixy="0" ixz="0" iyy="9.8781148e-07" iyz="0" izz="8.70713911e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0224705701" rpy="0 0 0"/>
      <geometry>
        <box size="0.0211340001 0.0211340001 0.0238071401"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0224705701" rpy="0 0 0"/>
      <geometry>
        <box size="0.0211340001 0.0211340001 0.0238071401"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.694169218 -0.718618225 -0.041436013"/>
    <limit lower="-0.244789844" upper="1.74505421" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.011850516" rpy="0 0 0"/>
      <mass value="0.0105092219"/>
      <inertia ixx="8.4497376e-07" ixy="0" ixz="0" iyy="8.4497376e-07" iyz="0" izz="7.0604102e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.011850516" rpy="0 0 0"/>
      <geometry>
        <box size="0.0200773001 0.0200773001 0.0237010321"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.011850516" rpy="0 0 0"/>
      <geometry>
        <box size="0.0200773001 0.0200773001 0.0237010321"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0343741402" rpy="0 0 0"/>
    <axis xyz="0.906234233 -0.422772109 -0.00180500046"/>
    <limit lower="-0.196876951" upper="1.83591853" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.01003865" rpy="0 0 0"/>
      <mass value="0.00466130197"/>
      <inertia ixx="1.8789614e-07" ixy="0" ixz="0" iyy="1.8789614e-07" iyz="0" izz="1.8789614e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.01003865" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.01003865"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.01003865" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.01003865"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0337396821" rpy="0 0 0"/>
  </joint>
</robot>
