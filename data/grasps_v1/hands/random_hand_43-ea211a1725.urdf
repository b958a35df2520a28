<?xml version="1.0"?>
<robot name="random_hand_43">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0360943831" rpy="0 0 0"/>
      <mass value="0.150120468"/>
      <inertia ixx="6.94005922e-05" ixy="0" ixz="0" iyy="0.000198112863" iyz="0" izz="0.000137128375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0360943831" rpy="0 0 0"/>
      <geometry>
        <box size="0.10307809 0.018340503 0.0721887662"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0360943831" rpy="0 0 0"/>
      <geometry>
        <box size="0.10307809 0.018340503 0.0721887662"/>
      </geometry>
    </collision>
  </link>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0251563333" rpy="0 0 0"/>
      <mass value="0.0143976674"/>
      <inertia ixx="3.33520571e-06" ixy="0" ixz="0" iyy="3.33520571e-06" iyz="0" izz="5.96120946e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0251563333" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00909988955" length="0.0503126665"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0251563333" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00909988955" length="0.0503126665"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.038259346 0 0.0755415853" rpy="0 0.000454056991 0"/>
    <axis xyz="0.999609361 0.0119310043 0.0252740091"/>
    <limit lower="-0.0199962285" upper="1.89851722" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0188101145" rpy="0 0 0"/>
      <mass value="0.00931112448"/>
      <inertia ixx="1.26487244e-06" ixy="0" ixz="0" iyy="1.26487244e-06" iyz="0" izz="3.33434302e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0188101145" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00846289728" length="0.0376202291"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0188101145" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00846289728" length="0.0376202291"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0503126665" rpy="0 0 0"/>
    <axis xyz="0.993716845 0.00797299876 -0.111638983"/>
    <limit lower="-0.230355001" upper="1.4100135" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00846289728" rpy="0 0 0"/>
      <mass value="0.00279279143"/>
      <inertia ixx="8.00085931e-08" ixy="0" ixz="0" iyy="8.00085931e-08" iyz="0" izz="8.00085931e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00846289728" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00846289728"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00846289728" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00846289728"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0460831264" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00365285688"/>
      <inertia ixx="1.25158463e-07" ixy="0" ixz="0" iyy="1.25158463e-07" iyz="0" izz="1.25158463e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00925515694"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00925515694"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="0.0155111344 0 0.0819206052" rpy="0 0.000184084145 0"/>
    <axis xyz="-0.0154680021 0.999845137 -0.00839300115"/>
    <limit lower="-0.336570034" upper="0.336570034" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0259815293" rpy="0 0 0"/>
      <mass value="0.00990243249"/>
      <inertia ixx="1.13552838e-06" ixy="0" ixz="0" iyy="1.13552838e-06" iyz="0" izz="4.24110934e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0259815293" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00925515694" length="0.0334527448"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0259815293" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00925515694" length="0.0334527448"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.99993112 -0.00888400107 -0.00767000092"/>
    <limit lower="-0.052230856" upper="1.40215738" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0177338521" rpy="0 0 0"/>
      <mass value="0.00908048629"/>
      <inertia ixx="1.12008908e-06" ixy="0" ixz="0" iyy="1.12008908e-06" iyz="0" izz="3.36366381e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0177338521" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00860729595" length="0.0354677042"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0177338521" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00860729595" length="0.0354677042"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0427079018" rpy="0 0 0"/>
    <axis xyz="0.999433919 -0.0258639979 -0.0215149983"/>
    <limit lower="-0.296963859" upper="1.20277295" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.0111750057" rpy="0 0 0"/>
      <mass value="0.00494902531"/>
      <inertia ixx="2.85291829e-07" ixy="0" ixz="0" iyy="2.85291829e-07" iyz="0" izz="1.58558324e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0111750057" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00800478523" length="0.0223500114"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0111750057" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00800478523" length="0.0223500114"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0354677042" rpy="0 0 0"/>
    <axis xyz="0.995916841 0.0722369885 0.0541429914"/>
    <limit lower="-0.0828635367" upper="1.80335385" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00800478523" rpy="0 0 0"/>
      <mass value="0.00236336254"/>
      <inertia ixx="6.05744818e-08" ixy="0" ixz="0" iyy="6.05744818e-08" iyz="0" izz="6.05744818e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00800478523" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00800478523"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00800478523" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00800478523"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j3_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0303547966" rpy="0 0 0"/>
  </joint>
  <link name="ring_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00752554693"/>
      <inertia ixx="4.17480225e-07" ixy="0" ixz="0" iyy="4.17480225e-07" iyz="0" izz="4.17480225e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0117765729"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0117765729"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j0" type="revolute">
    <parent link="palm"/>
    <child link="ring_j0_link"/>
    <origin xyz="-0.00991326691 0 0.0863913596" rpy="0 -0.000117649375 0"/>
    <axis xyz="-9.19999994e-05 0.999999993 -6.99999995e-05"/>
    <limit lower="-0.426607052" upper="0.426607052" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.029349852" rpy="0 0 0"/>
      <mass value="0.0168446972"/>
      <inertia ixx="2.31803185e-06" ixy="0" ixz="0" iyy="2.31803185e-06" iyz="0" izz="1.1680759e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.029349852" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0117765729" length="0.0351465582"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.029349852" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0117765729" length="0.0351465582"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_j0_link"/>
    <child link="ring_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.998863909 -0.0475689956 0.00284299974"/>
    <limit lower="-0.0598387584" upper="1.68092689" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.0130887451" rpy="0 0 0"/>
      <mass value="0.0108511136"/>
      <inertia ixx="9.45054135e-07" ixy="0" ixz="0" iyy="9.45054135e-07" iyz="0" izz="6.50800776e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0130887451" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0109522128" length="0.0261774903"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0130887451" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0109522128" length="0.0261774903"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0469231311" rpy="0 0 0"/>
    <axis xyz="0.993449815 -0.112026979 -0.0225259958"/>
    <limit lower="-0.125465606" upper="1.77782546" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j3_link">
    <inertial>
      <origin xyz="0 0 0.00877093609" rpy="0 0 0"/>
      <mass value="0.00628909483"/>
      <inertia ixx="3.24388392e-07" ixy="0" ixz="0" iyy="3.24388392e-07" iyz="0" izz="3.26232926e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00877093609" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0101855579" length="0.0175418722"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00877093609" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0101855579" length="0.0175418722"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_j2_link"/>
    <child link="ring_j3_link"/>
    <origin xyz="0 0 0.0261774903" rpy="0 0 0"/>
    <axis xyz="0.99829677 -0.0581699866 -0.00445099898"/>
    <limit lower="-0.27318429" upper="1.84885432" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.0101855579" rpy="0 0 0"/>
      <mass value="0.00486895499"/>
      <inertia ixx="2.02053043e-07" ixy="0" ixz="0" iyy="2.02053043e-07" iyz="0" izz="2.02053043e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0101855579" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0101855579"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0101855579" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0101855579"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j3_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0277274301" rpy="0 0 0"/>
  </joint>
  <link name="pinky_j0_link">
    <inertial>
      <origin xyz="0 0 0.00739765427" rpy="0 0 0"/>
      <mass value="0.00671426618"/>
      <inertia ixx="3.42909967e-07" ixy="0" ixz="0" iyy="3.42909967e-07" iyz="0" izz="4.4085983e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00739765427" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0114595083" length="0.0147953085"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00739765427" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0114595083" length="0.0147953085"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j0" type="revolute">
    <parent link="palm"/>
    <child link="pinky_j0_link"/>
    <origin xyz="-0.038259346 0 0.0733147715" rpy="0 -0.000454056991 0"/>
    <axis xyz="-0.0841639762 0.996249718 0.0200729943"/>
    <limit lower="-0.597290398" upper="0.597290398" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j1_link">
    <inertial>
      <origin xyz="0 0 0.0302975003" rpy="0 0 0"/>
      <mass value="0.0274986468"/>
      <inertia ixx="9.31680526e-06" ixy="0" ixz="0" iyy="9.31680526e-06" iyz="0" izz="1.8055657e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0302975003" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0114595083" length="0.0605950006"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0302975003" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0114595083" length="0.0605950006"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j1" type="revolute">
    <parent link="pinky_j0_link"/>
    <child link="pinky_j1_link"/>
    <origin xyz="0 0 0.0147953085" rpy="0 0 0"/>
    <axis xyz="0.99600377 -0.08646998 0.0223479948"/>
    <limit lower="-0.273553274" upper="1.74085146" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_j2_link">
    <inertial>
      <origin xyz="0 0 0.0114659637" rpy="0 0 0"/>
      <mass value="0.00900079734"/>
      <inertia ixx="6.500152e-07" ixy="0" ixz="0" iyy="6.500152e-07" iyz="0" izz="5.11150577e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0114659637" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0106573428" length="0.0229319274"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0114659637" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0106573428" length="0.0229319274"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_j2" type="revolute">
    <parent link="pinky_j1_link"/>
    <child link="pinky_j2_link"/>
    <origin xyz="0 0 0.0605950006" rpy="0 0 0"/>
    <axis xyz="0.99786818 -0.0257940047 -0.0599480108"/>
    <limit lower="-0.191172651" upper="1.64819646" effort="5" velocity="3"/>
  </joint>
  <link name="pinky_tip">
    <inertial>
      <origin xyz="0 0 -0.0106573428" rpy="0 0 0"/>
      <mass value="0.00557735253"/>
      <inertia ixx="2.53387948e-07" ixy="0" ixz="0" iyy="2.53387948e-07" iyz="0" izz="2.53387948e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0106573428" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0106573428"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0106573428" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0106573428"/>
      </geometry>
    </collision>
  </link>
  <joint name="pinky_tip_joint" type="fixed">
    <parent link="pinky_j2_link"/>
    <child link="pinky_tip"/>
    <origin xyz="0 0 0.0335892701" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0346441718" rpy="0 0 0"/>
      <mass value="0.0326428302"/>
      <inertia ixx="1.4172044e-05" ixy="0" ixz="0" iyy="1.4172044e-05" iyz="0" izz="2.22506591e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0346441718" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0116759583" length="0.0692883435"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0346441718" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0116759583" length="0.0692883435"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.0425688159 -0.0245451112 0.0281325991" rpy="0 0.758235425 0"/>
    <axis xyz="0.755079841 -0.655631862 0.00113799976"/>
    <limit lower="-0.0301406745" upper="1.55553616" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0138417704" rpy="0 0 0"/>
      <mass value="0.0117705424"/>
      <inertia ixx="1.11377433e-06" ixy="0" ixz="0" iyy="1.11377433e-06" iyz="0" izz="7.24100353e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0138417704" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0110921604" length="0.0276835409"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0138417704" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0110921604" length="0.0276835409"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0692883435" rpy="0 0 0"/>
    <axis xyz="0.66736499 -0.744609989 0.0134139998"/>
    <limit lower="-0.299350581" upper="1.26964667" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.0110921604" rpy="0 0 0"/>
      <mass value="0.00628824876"/>
      <inertia ixx="3.09472444e-07" ixy="0" ixz="0" iyy="3.09472444e-07" iyz="0" izz="3.09472444e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0110921604" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0110921604"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0110921604" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0110921604"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0387757012" rpy="0 0 0"/>
  </joint>
</robot>
