<?xml version="1.0"?>
<robot name="random_hand_38">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0354234603" rpy="0 0 0"/>
      <mass value="0.102376791"/>
      <inertia ixx="5.35238927e-05" ixy="0" ixz="0" iyy="5.35238927e-05" iyz="0" izz="2.14047172e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0354234603" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0204488547" length="0.0708469205"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0354234603" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0204488547" length="0.0708469205"/>
      </geometry>
    </collision>
  </link>
  <link name="wrist_dev_link">
    <inertial>
      <origin xyz="0 0 0.0172464506" rpy="0 0 0"/>
      <mass value="0.0199051311"/>
      <inertia ixx="1.43316944e-06" ixy="0" ixz="0" iyy="3.37060219e-06" iyz="0" izz="3.37060219e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0172464506" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0172464506" rpy="0 1.57079633 0"/>
      <geometry>
        <cylinder radius="0.012" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_dev_link"/>
    <origin xyz="0 0 0.0794369563" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.408883478" upper="0.248827476" effort="20" velocity="3"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0412433965" rpy="0 0 0"/>
      <mass value="0.231322544"/>
      <inertia ixx="0.000148796695" ixy="0" ixz="0" iyy="0.000268113368" iyz="0" izz="0.000154587561"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0412433965" rpy="0 0 0"/>
      <geometry>
        <box size="0.0842880522 0.0302464798 0.082486793"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0412433965" rpy="0 0 0"/>
      <geometry>
        <box size="0.0842880522 0.0302464798 0.082486793"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="wrist_dev_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0344929012" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.318195419" upper="0.151242358" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.025573267" rpy="0 0 0"/>
      <mass value="0.0158945749"/>
      <inertia ixx="3.82231276e-06" ixy="0" ixz="0" iyy="3.82231276e-06" iyz="0" izz="7.14675789e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025573267" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00948298524" length="0.0511465341"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.025573267" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00948298524" length="0.0511465341"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.0827811172" rpy="0 0 0"/>
    <axis xyz="0.999972599 0.00377499848 0.00636799744"/>
    <limit lower="-0.211598815" upper="1.48451308" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.00885080063" rpy="0 0 0"/>
      <mass value="0.00475785451"/>
      <inertia ixx="2.1675211e-07" ixy="0" ixz="0" iyy="2.1675211e-07" iyz="0" izz="1.85027895e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00885080063" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00881917627" length="0.0177016013"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00885080063" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00881917627" length="0.0177016013"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0511465341" rpy="0 0 0"/>
    <axis xyz="0.999305545 -0.00875699601 -0.0362179835"/>
    <limit lower="-0.127534434" upper="1.33585366" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00881917627" rpy="0 0 0"/>
      <mass value="0.00316056964"/>
      <inertia ixx="9.832895e-08" ixy="0" ixz="0" iyy="9.832895e-08" iyz="0" izz="9.832895e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00881917627" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00881917627"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00881917627" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00881917627"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0265207775" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00285773284"/>
      <inertia ixx="8.3133329e-08" ixy="0" ixz="0" iyy="8.3133329e-08" iyz="0" izz="8.3133329e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00852799186"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00852799186"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0351376203 -0.0265005436 0.0307382428" rpy="0 0.706428583 0"/>
    <axis xyz="-0.00386899964 -0.0797559927 -0.996806908"/>
    <limit lower="-0.928093396" upper="0.928093396" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0306590112" rpy="0 0 0"/>
      <mass value="0.0111241677"/>
      <inertia ixx="2.01839494e-06" ixy="0" ixz="0" iyy="2.01839494e-06" iyz="0" izz="4.04511697e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0306590112" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00852799186" length="0.0442620387"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0306590112" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00852799186" length="0.0442620387"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.744232995 -0.667919995 0.000358999998"/>
    <limit lower="-0.0393753208" upper="1.35833545" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0209015343" rpy="0 0 0"/>
      <mass value="0.00948181518"/>
      <inertia ixx="1.53637323e-06" ixy="0" ixz="0" iyy="1.53637323e-06" iyz="0" izz="3.1117325e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0209015343" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00810159227" length="0.0418030686"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0209015343" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00810159227" length="0.0418030686"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0527900305" rpy="0 0 0"/>
    <axis xyz="0.818031701 -0.572550791 -0.05486098"/>
    <limit lower="-0.325798024" upper="1.36313482" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.012119589" rpy="0 0 0"/>
      <mass value="0.00496190474"/>
      <inertia ixx="3.16423425e-07" ixy="0" ixz="0" iyy="3.16423425e-07" iyz="0" izz="1.46962456e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.012119589" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00769651265" length="0.0242391781"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.012119589" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00769651265" length="0.0242391781"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0418030686" rpy="0 0 0"/>
    <axis xyz="0.944223838 -0.329189943 0.00867899851"/>
    <limit lower="-0.32634968" upper="1.5247015" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00769651265" rpy="0 0 0"/>
      <mass value="0.00210069624"/>
      <inertia ixx="4.97749949e-08" ixy="0" ixz="0" iyy="4.97749949e-08" iyz="0" izz="4.97749949e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00769651265" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00769651265"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00769651265" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00769651265"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0319356907" rpy="0 0 0"/>
  </joint>
</robot>
