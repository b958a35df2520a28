<?xml version="1.0"?>
<robot name="random_hand_34">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0568044229" rpy="0 0 0"/>
      <mass value="0.166466405"/>
      <inertia ixx="0.000185839726" ixy="0" ixz="0" iyy="0.00022932384" iyz="0" izz="5.70674215e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0568044229" rpy="0 0 0"/>
      <geometry>
        <box size="0.0602014122 0.0221266206 0.113608846"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0568044229" rpy="0 0 0"/>
      <geometry>
        <box size="0.0602014122 0.0221266206 0.113608846"/>
      </geometry>
    </collision>
  </link>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0295229104" rpy="0 0 0"/>
      <mass value="0.0269787864"/>
      <inertia ixx="8.7300274e-06" ixy="0" ixz="0" iyy="8.7300274e-06" iyz="0" izz="1.78354102e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0295229104" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.01149861" length="0.0590458209"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0295229104" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.01149861" length="0.0590458209"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0144622013 0 0.117252608" rpy="0 0.0656802419 0"/>
    <axis xyz="0.992499707 -0.0960029716 -0.0756819776"/>
    <limit lower="-0.240821385" upper="1.67000288" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0137806754" rpy="0 0 0"/>
      <mass value="0.0108917995"/>
      <inertia ixx="1.00086033e-06" ixy="0" ixz="0" iyy="1.00086033e-06" iyz="0" izz="6.22767913e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0137806754" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0106937073" length="0.0275613507"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0137806754" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0106937073" length="0.0275613507"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0590458209" rpy="0 0 0"/>
    <axis xyz="0.989131433 0.129126057 0.0703240308"/>
    <limit lower="-0.0505804315" upper="1.60801283" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.0164814491" rpy="0 0 0"/>
      <mass value="0.0112665365"/>
      <inertia ixx="1.29872234e-06" ixy="0" ixz="0" iyy="1.29872234e-06" iyz="0" izz="5.57163828e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0164814491" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00994514777" length="0.0329628981"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0164814491" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00994514777" length="0.0329628981"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0275613507" rpy="0 0 0"/>
    <axis xyz="0.999571608 -0.0104279959 -0.0273469893"/>
    <limit lower="-0.184371828" upper="1.40328414" effort="5" velocity="3"/>
  </joint>
  <link name="index_j4_link">
    <inertial>
      <origin xyz="0 0 0.00958149194" rpy="0 0 0"/>
      <mass value="0.00566492377"/>
      <inertia ixx="2.94505818e-07" ixy="0" ixz="0" iyy="2.94505818e-07" iyz="0" izz="2.42299464e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00958149194" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00924898743" length="0.0191629839"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00958149194" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00924898743" length="0.0191629839"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j4" type="revolute">
    <parent link="index_j3_link"/>
    <child link="index_j4_link"/>
    <origin xyz="0 0 0.0329628981" rpy="0 0 0"/>
    <axis xyz="0.999996049 -0.0021340001 0.00183000009"/>
    <limit lower="-0.0199870287" upper="1.21188067" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00924898743" rpy="0 0 0"/>
      <mass value="0.00364555674"/>
      <inertia ixx="1.24741865e-07" ixy="0" ixz="0" iyy="1.24741865e-07" iyz="0" izz="1.24741865e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00924898743" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00924898743"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00924898743" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00924898743"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j4_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0284119713" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0273403585" rpy="0 0 0"/>
      <mass value="0.0174328456"/>
      <inertia ixx="4.74572442e-06" ixy="0" ixz="0" iyy="4.74572442e-06" iyz="0" izz="8.04136569e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0273403585" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00960496447" length="0.0546807169"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0273403585" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00960496447" length="0.0546807169"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="-0.0144622013 0 0.11519115" rpy="0 -0.0656802419 0"/>
    <axis xyz="0.99049123 -0.101782024 -0.0925610215"/>
    <limit lower="-0.0698655861" upper="1.573497" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0168415669" rpy="0 0 0"/>
      <mass value="0.00928779178"/>
      <inertia ixx="1.06339677e-06" ixy="0" ixz="0" iyy="1.06339677e-06" iyz="0" izz="3.70544095e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0168415669" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00893261696" length="0.0336831338"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0168415669" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00893261696" length="0.0336831338"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0546807169" rpy="0 0 0"/>
    <axis xyz="0.995158893 -0.0148479984 -0.0971509895"/>
    <limit lower="-0.15766174" upper="1.34223014" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00893261696" rpy="0 0 0"/>
      <mass value="0.00328410798"/>
      <inertia ixx="1.04817752e-07" ixy="0" ixz="0" iyy="1.04817752e-07" iyz="0" izz="1.04817752e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00893261696" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00893261696"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00893261696" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00893261696"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0426157507" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00371898663"/>
      <inertia ixx="1.28957565e-07" ixy="0" ixz="0" iyy="1.28957565e-07" iyz="0" izz="1.28957565e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00931067372"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00931067372"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0183607852 -0.0226049481 0.0508599732" rpy="0 0.772446795 0"/>
    <axis xyz="-0.0692710055 -0.0332360026 -0.997044079"/>
    <limit lower="-0.86779376" upper="0.86779376" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0268277837" rpy="0 0 0"/>
      <mass value="0.0104953572"/>
      <inertia ixx="1.30095419e-06" ixy="0" ixz="0" iyy="1.30095419e-06" iyz="0" izz="4.54914149e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0268277837" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00931067372" length="0.0350342199"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0268277837" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00931067372" length="0.0350342199"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.0984809516 -0.995073511 0.0114109944"/>
    <limit lower="-0.125258891" upper="1.30462721" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0171769997" rpy="0 0 0"/>
      <mass value="0.00928815143"/>
      <inertia ixx="1.0951557e-06" ixy="0" ixz="0" iyy="1.0951557e-06" iyz="0" izz="3.6333624e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0171769997" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00884514003" length="0.0343539994"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0171769997" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00884514003" length="0.0343539994"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0443448936" rpy="0 0 0"/>
    <axis xyz="0.79176515 -0.610450116 0.0214150041"/>
    <limit lower="-0.205382187" upper="1.5296492" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.0128386179" rpy="0 0 0"/>
      <mass value="0.00626538068"/>
      <inertia ixx="4.54838322e-07" ixy="0" ixz="0" iyy="4.54838322e-07" iyz="0" izz="2.21194388e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0128386179" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00840288303" length="0.0256772358"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0128386179" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00840288303" length="0.0256772358"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0343539994" rpy="0 0 0"/>
    <axis xyz="0.863390035 -0.50238802 0.0465180019"/>
    <limit lower="-0.109528102" upper="1.33766753" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00840288303" rpy="0 0 0"/>
      <mass value="0.00273379692"/>
      <inertia ixx="7.72116578e-08" ixy="0" ixz="0" iyy="7.72116578e-08" iyz="0" izz="7.72116578e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00840288303" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00840288303"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00840288303" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00840288303"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0340801188" rpy="0 0 0"/>
  </joint>
</robot>
