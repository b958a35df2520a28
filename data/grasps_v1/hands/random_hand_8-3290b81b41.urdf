<?xml version="1.0"?>
<robot name="random_hand_8">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0214173689" rpy="0 0 0"/>
      <mass value="0.0717933579"/>
      <inertia ixx="1.96823147e-05" ixy="0" ixz="0" iyy="1.96823147e-05" iyz="0" izz="1.74100439e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0214173689" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0220228133" length="0.0428347379"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0214173689" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0220228133" length="0.0428347379"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0596819211" rpy="0 0 0"/>
      <mass value="0.2347567"/>
      <inertia ixx="0.000289457622" ixy="0" ixz="0" iyy="0.000392764346" iyz="0" izz="0.000124763747"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0596819211" rpy="0 0 0"/>
      <geometry>
        <box size="0.0763486138 0.0234180843 0.119363842"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0596819211" rpy="0 0 0"/>
      <geometry>
        <box size="0.0763486138 0.0234180843 0.119363842"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0518725347" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.455608801" upper="0.174450089" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0271239707" rpy="0 0 0"/>
      <mass value="0.0147285597"/>
      <inertia ixx="3.90127273e-06" ixy="0" ixz="0" iyy="3.90127273e-06" iyz="0" izz="5.78581767e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0271239707" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00886374452" length="0.0542479414"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0271239707" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00886374452" length="0.0542479414"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.120392423" rpy="0 0 0"/>
    <axis xyz="0.999733094 -0.00920000086 -0.021192002"/>
    <limit lower="-0.260427823" upper="1.613632" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0110901993" rpy="0 0 0"/>
      <mass value="0.0052084951"/>
      <inertia ixx="3.02016843e-07" ixy="0" ixz="0" iyy="3.02016843e-07" iyz="0" izz="1.76963061e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0110901993" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0082432824" length="0.0221803986"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0110901993" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0082432824" length="0.0221803986"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0542479414" rpy="0 0 0"/>
    <axis xyz="0.99449901 0.0805120008 0.0670040007"/>
    <limit lower="-0.220014505" upper="1.39923445" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.0082432824" rpy="0 0 0"/>
      <mass value="0.0025809633"/>
      <inertia ixx="7.01523424e-08" ixy="0" ixz="0" iyy="7.01523424e-08" iyz="0" izz="7.01523424e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0082432824" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0082432824"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0082432824" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0082432824"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.030423681" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00241901283"/>
      <inertia ixx="6.29703463e-08" ixy="0" ixz="0" iyy="6.29703463e-08" iyz="0" izz="6.29703463e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00806712821"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00806712821"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0359956597 -0.0222628418 0.0356095378" rpy="0 0.870036767 0"/>
    <axis xyz="0.00294900051 -0.0806370138 -0.996739171"/>
    <limit lower="-0.834031867" upper="0.834031867" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0295245012" rpy="0 0 0"/>
      <mass value="0.00965132681"/>
      <inertia ixx="1.63824122e-06" ixy="0" ixz="0" iyy="1.63824122e-06" iyz="0" izz="3.14047214e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0295245012" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00806712821" length="0.0429147459"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0295245012" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00806712821" length="0.0429147459"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.268163031 -0.960496112 -0.0744030087"/>
    <limit lower="-0.308428012" upper="1.46251523" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0174862476" rpy="0 0 0"/>
      <mass value="0.00709829926"/>
      <inertia ixx="8.27706418e-07" ixy="0" ixz="0" iyy="8.27706418e-07" iyz="0" izz="2.08453618e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0174862476" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0076637718" length="0.0349724951"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0174862476" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0076637718" length="0.0349724951"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0509818741" rpy="0 0 0"/>
    <axis xyz="0.685532612 -0.727125588 -0.0365159793"/>
    <limit lower="-0.192792193" upper="1.55698181" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.0125655848" rpy="0 0 0"/>
      <mass value="0.00460349419"/>
      <inertia ixx="3.03292148e-07" ixy="0" ixz="0" iyy="3.03292148e-07" iyz="0" izz="1.22008459e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0125655848" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00728058321" length="0.0251311697"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125655848" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00728058321" length="0.0251311697"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0349724951" rpy="0 0 0"/>
    <axis xyz="0.63420297 -0.768845964 -0.0816239962"/>
    <limit lower="-0.136135312" upper="1.52132632" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00728058321" rpy="0 0 0"/>
      <mass value="0.00177819672"/>
      <inertia ixx="3.77026724e-08" ixy="0" ixz="0" iyy="3.77026724e-08" iyz="0" izz="3.77026724e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00728058321" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00728058321"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00728058321" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00728058321"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0324117529" rpy="0 0 0"/>
  </joint>
</robot>
