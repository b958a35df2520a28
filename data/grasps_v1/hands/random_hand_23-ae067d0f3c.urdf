<?xml version="1.0"?>
<robot name="random_hand_23">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0164144993" rpy="0 0 0"/>
      <mass value="0.0476406847"/>
      <inertia ixx="9.28015033e-06" ixy="0" ixz="0" iyy="9.28015033e-06" iyz="0" izz="1.00028971e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0164144993" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0204922149" length="0.0328289985"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0164144993" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0204922149" length="0.0328289985"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0510364555" rpy="0 0 0"/>
      <mass value="0.214638965"/>
      <inertia ixx="0.000193647135" ixy="0" ixz="0" iyy="0.000346755249" iyz="0" izz="0.000167686143"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0510364555" rpy="0 0 0"/>
      <geometry>
        <box size="0.094696654 0.0201869518 0.102072911"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0510364555" rpy="0 0 0"/>
      <geometry>
        <box size="0.094696654 0.0201869518 0.102072911"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0461209397" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.478647478" upper="0.237215186" effort="20" velocity="3"/>
  </joint>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00546132756"/>
      <inertia ixx="2.4466368e-07" ixy="0" ixz="0" iyy="2.4466368e-07" iyz="0" izz="2.4466368e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0105829232"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0105829232"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0345188106 0 0.115154844" rpy="0 0.0497204535 0"/>
    <axis xyz="-0.0710549683 0.996147556 -0.0513929771"/>
    <limit lower="-0.497081782" upper="0.497081782" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0243265365" rpy="0 0 0"/>
      <mass value="0.0106386071"/>
      <inertia ixx="9.67707579e-07" ixy="0" ixz="0" iyy="9.67707579e-07" iyz="0" izz="5.95752758e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0243265365" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0105829232" length="0.0274872267"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0243265365" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0105829232" length="0.0274872267"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.999300219 -0.00145100032 -0.0373760082"/>
    <limit lower="-0.0824535739" upper="1.79289736" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0135018158" rpy="0 0 0"/>
      <mass value="0.00903944813"/>
      <inertia ixx="7.68200936e-07" ixy="0" ixz="0" iyy="7.68200936e-07" iyz="0" izz="4.37813456e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0135018158" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00984211856" length="0.0270036316"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0135018158" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00984211856" length="0.0270036316"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0380701499" rpy="0 0 0"/>
    <axis xyz="0.999999762 0.000689999836 1.09999974e-05"/>
    <limit lower="-0.268323703" upper="1.31204049" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00715688315" rpy="0 0 0"/>
      <mass value="0.00414418908"/>
      <inertia ixx="1.57557055e-07" ixy="0" ixz="0" iyy="1.57557055e-07" iyz="0" izz="1.7360117e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00715688315" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00915317026" length="0.0143137663"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00715688315" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00915317026" length="0.0143137663"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0270036316" rpy="0 0 0"/>
    <axis xyz="0.99852159 0.0278799886 0.0466619808"/>
    <limit lower="-0.306139591" upper="1.88019788" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00915317026" rpy="0 0 0"/>
      <mass value="0.00353342532"/>
      <inertia ixx="1.18412892e-07" ixy="0" ixz="0" iyy="1.18412892e-07" iyz="0" izz="1.18412892e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00915317026" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00915317026"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00915317026" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00915317026"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j3_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0234669366" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00377053969"/>
      <inertia ixx="1.31950687e-07" ixy="0" ixz="0" iyy="1.31950687e-07" iyz="0" izz="1.31950687e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00935349835"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00935349835"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="-0.00218072809 0 0.114549143" rpy="0 -0.00314109286 0"/>
    <axis xyz="-0.025503992 0.999270688 -0.0284189911"/>
    <limit lower="-0.353305114" upper="0.353305114" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0283694135" rpy="0 0 0"/>
      <mass value="0.0114984138"/>
      <inertia ixx="1.63745453e-06" ixy="0" ixz="0" iyy="1.63745453e-06" iyz="0" izz="5.02986218e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0283694135" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00935349835" length="0.0380318303"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0283694135" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00935349835" length="0.0380318303"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.998942765 -0.0455219893 -0.00641099849"/>
    <limit lower="-0.265167045" upper="1.47483875" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0105974262" rpy="0 0 0"/>
      <mass value="0.00554226131"/>
      <inertia ixx="3.12318757e-07" ixy="0" ixz="0" iyy="3.12318757e-07" iyz="0" izz="2.09686779e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0105974262" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00869875347" length="0.0211948523"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0105974262" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00869875347" length="0.0211948523"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0473853287" rpy="0 0 0"/>
    <axis xyz="0.995855166 -0.0110620018 0.0902780151"/>
    <limit lower="-0.173703161" upper="1.27883639" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00869875347" rpy="0 0 0"/>
      <mass value="0.00303285999"/>
      <inertia ixx="9.17965584e-08" ixy="0" ixz="0" iyy="9.17965584e-08" iyz="0" izz="9.17965584e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00869875347" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00869875347"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00869875347" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00869875347"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0298936058" rpy="0 0 0"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0162907256" rpy="0 0 0"/>
      <mass value="0.00927496864"/>
      <inertia ixx="1.01149582e-06" ixy="0" ixz="0" iyy="1.01149582e-06" iyz="0" izz="3.82016325e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0162907256" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00907610965" length="0.0325814512"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0162907256" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00907610965" length="0.0325814512"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="palm"/>
    <child link="ring_j1_link"/>
    <origin xyz="-0.0345188106 0 0.103940068" rpy="0 -0.0497204535 0"/>
    <axis xyz="0.996403928 0.00530499962 0.0845639939"/>
    <limit lower="-0.239103968" upper="1.7223121" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.01064612" rpy="0 0 0"/>
      <mass value="0.00524238939"/>
      <inertia ixx="2.91433114e-07" ixy="0" ixz="0" iyy="2.91433114e-07" iyz="0" izz="1.86751735e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01064612" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00844078198" length="0.02129224"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.01064612" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00844078198" length="0.02129224"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0325814512" rpy="0 0 0"/>
    <axis xyz="0.998054266 -0.0549890147 -0.0293920078"/>
    <limit lower="-0.197943544" upper="1.69963399" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00844078198" rpy="0 0 0"/>
      <mass value="0.00277095417"/>
      <inertia ixx="7.89686474e-08" ixy="0" ixz="0" iyy="7.89686474e-08" iyz="0" izz="7.89686474e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00844078198" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00844078198"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00844078198" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00844078198"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j2_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.029733022" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0165866787" rpy="0 0 0"/>
      <mass value="0.0164562148"/>
      <inertia ixx="2.09969842e-06" ixy="0" ixz="0" iyy="2.09969842e-06" iyz="0" izz="1.18113058e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0165866787" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0119811631" length="0.0331733573"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0165866787" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0119811631" length="0.0331733573"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.041984326 -0.0252554418 0.0328072092" rpy="0 0.899737141 0"/>
    <axis xyz="0.983912318 -0.171005055 0.0517090167"/>
    <limit lower="-0.0876230677" upper="1.26745383" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0112861051" rpy="0 0 0"/>
      <mass value="0.0101055933"/>
      <inertia ixx="7.56371337e-07" ixy="0" ixz="0" iyy="7.56371337e-07" iyz="0" izz="6.54601499e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0112861051" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.011382105" length="0.0225722103"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0112861051" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.011382105" length="0.0225722103"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0331733573" rpy="0 0 0"/>
    <axis xyz="0.879110952 -0.476600974 0.00392999979"/>
    <limit lower="-0.105546829" upper="1.6706948" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.011382105" rpy="0 0 0"/>
      <mass value="0.00679436782"/>
      <inertia ixx="3.52090428e-07" ixy="0" ixz="0" iyy="3.52090428e-07" iyz="0" izz="3.52090428e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.011382105" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.011382105"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.011382105" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.011382105"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0339543152" rpy="0 0 0"/>
  </joint>
</robot>
