<?xml version="1.0"?>
<robot name="random_hand_18">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.052935367" rpy="0 0 0"/>
      <mass value="0.212084714"/>
      <inertia ixx="0.00020726451" ixy="0" ixz="0" iyy="0.000311111657" iyz="0" izz="0.000122180277"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.052935367" rpy="0 0 0"/>
      <geometry>
        <box size="0.0799652885 0.0227739966 0.105870734"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.052935367" rpy="0 0 0"/>
      <geometry>
        <box size="0.0799652885 0.0227739966 0.105870734"/>
      </geometry>
    </collision>
  </link>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0149173191" rpy="0 0 0"/>
      <mass value="0.0090651102"/>
      <inertia ixx="8.71670057e-07" ixy="0" ixz="0" iyy="8.71670057e-07" iyz="0" izz="3.98522501e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0149173191" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00937680485" length="0.0298346382"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0149173191" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00937680485" length="0.0298346382"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0280102515 0 0.108371485" rpy="0 0.093377881 0"/>
    <axis xyz="0.996293295 -0.0555370164 0.0656910195"/>
    <limit lower="-0.347409636" upper="1.84473068" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0147706356" rpy="0 0 0"/>
      <mass value="0.00776331824"/>
      <inertia ixx="7.12170796e-07" ixy="0" ixz="0" iyy="7.12170796e-07" iyz="0" izz="2.95184158e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0147706356" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00872042851" length="0.0295412712"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0147706356" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00872042851" length="0.0295412712"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0298346382" rpy="0 0 0"/>
    <axis xyz="0.99947267 -0.0324639893 -0.000686999773"/>
    <limit lower="-0.157699987" upper="1.47140391" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00742186557" rpy="0 0 0"/>
      <mass value="0.003373861"/>
      <inertia ixx="1.17425146e-07" ixy="0" ixz="0" iyy="1.17425146e-07" iyz="0" izz="1.10952921e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00742186557" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00810999851" length="0.0148437311"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00742186557" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00810999851" length="0.0148437311"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0295412712" rpy="0 0 0"/>
    <axis xyz="0.998697981 0.0499009991 0.0105939998"/>
    <limit lower="-0.130998167" upper="1.79487248" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00810999851" rpy="0 0 0"/>
      <mass value="0.00245778347"/>
      <inertia ixx="6.46614083e-08" ixy="0" ixz="0" iyy="6.46614083e-08" iyz="0" izz="6.46614083e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00810999851" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00810999851"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00810999851" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00810999851"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j3_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0229537296" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0.00495329077" rpy="0 0 0"/>
      <mass value="0.00198365011"/>
      <inertia ixx="4.49575196e-08" ixy="0" ixz="0" iyy="4.49575196e-08" iyz="0" izz="5.74690172e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00495329077" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00761200995" length="0.00990658154"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00495329077" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00761200995" length="0.00990658154"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="2.78277297e-05 0 0.106373459" rpy="0 9.27694075e-05 0"/>
    <axis xyz="-0.056319016 0.998367284 -0.00953600271"/>
    <limit lower="-0.206812272" upper="0.206812272" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0164399623" rpy="0 0 0"/>
      <mass value="0.0065837308"/>
      <inertia ixx="6.88503262e-07" ixy="0" ixz="0" iyy="6.88503262e-07" iyz="0" izz="1.90739554e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0164399623" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00761200995" length="0.0328799245"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0164399623" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00761200995" length="0.0328799245"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0.00990658154" rpy="0 0 0"/>
    <axis xyz="0.994004095 -0.0766850073 0.0779440075"/>
    <limit lower="-0.0868389207" upper="1.43821893" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0111573954" rpy="0 0 0"/>
      <mass value="0.00386455923"/>
      <inertia ixx="2.08780815e-07" ixy="0" ixz="0" iyy="2.08780815e-07" iyz="0" izz="9.68354921e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0111573954" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00707916925" length="0.0223147907"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0111573954" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00707916925" length="0.0223147907"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0328799245" rpy="0 0 0"/>
    <axis xyz="0.991243869 -0.0265069965 0.129355983"/>
    <limit lower="-0.0206248166" upper="1.85271887" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00707916925" rpy="0 0 0"/>
      <mass value="0.00163466281"/>
      <inertia ixx="3.27682135e-08" ixy="0" ixz="0" iyy="3.27682135e-08" iyz="0" izz="3.27682135e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00707916925" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00707916925"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00707916925" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00707916925"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.02939396" rpy="0 0 0"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0214702198" rpy="0 0 0"/>
      <mass value="0.0108934638"/>
      <inertia ixx="1.87377764e-06" ixy="0" ixz="0" iyy="1.87377764e-06" iyz="0" izz="3.99846176e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0214702198" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00856798061" length="0.0429404396"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0214702198" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00856798061" length="0.0429404396"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="palm"/>
    <child link="ring_j1_link"/>
    <origin xyz="-0.0280102515 0 0.108658716" rpy="0 -0.093377881 0"/>
    <axis xyz="0.999371094 0.0354540033 0.000656000062"/>
    <limit lower="-0.179484375" upper="1.70816501" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.0135366679" rpy="0 0 0"/>
      <mass value="0.00594028353"/>
      <inertia ixx="4.57126201e-07" ixy="0" ixz="0" iyy="4.57126201e-07" iyz="0" izz="1.88581908e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0135366679" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00796822196" length="0.0270733358"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0135366679" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00796822196" length="0.0270733358"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0429404396" rpy="0 0 0"/>
    <axis xyz="0.997241379 0.0238260091 -0.0702990267"/>
    <limit lower="-0.114830915" upper="1.67973933" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j3_link">
    <inertial>
      <origin xyz="0 0 0.00622902259" rpy="0 0 0"/>
      <mass value="0.00236418362"/>
      <inertia ixx="6.30344623e-08" ixy="0" ixz="0" iyy="6.30344623e-08" iyz="0" izz="6.49142362e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00622902259" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00741044643" length="0.0124580452"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00622902259" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00741044643" length="0.0124580452"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_j2_link"/>
    <child link="ring_j3_link"/>
    <origin xyz="0 0 0.0270733358" rpy="0 0 0"/>
    <axis xyz="0.991758818 -0.0975379821 -0.0830709848"/>
    <limit lower="-0.171336627" upper="1.43245335" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00741044643" rpy="0 0 0"/>
      <mass value="0.00187505672"/>
      <inertia ixx="4.11872831e-08" ixy="0" ixz="0" iyy="4.11872831e-08" iyz="0" izz="4.11872831e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00741044643" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00741044643"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00741044643" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00741044643"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j3_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0198684916" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0024298592"/>
      <inertia ixx="6.34416265e-08" ixy="0" ixz="0" iyy="6.34416265e-08" iyz="0" izz="6.34416265e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00807916736"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00807916736"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0318235589 -0.0210866732 0.0222134851" rpy="0 0.656274958 0"/>
    <axis xyz="-0.0938870028 0.0211100006 -0.99535903"/>
    <limit lower="-0.901906511" upper="0.901906511" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0247317261" rpy="0 0 0"/>
      <mass value="0.00751253893"/>
      <inertia ixx="8.17019711e-07" ixy="0" ixz="0" iyy="8.17019711e-07" iyz="0" izz="2.45182771e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0247317261" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00807916736" length="0.0333051174"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0247317261" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00807916736" length="0.0333051174"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.93910108 -0.343641029 7.1000006e-05"/>
    <limit lower="-0.237521285" upper="1.89078135" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0142423802" rpy="0 0 0"/>
      <mass value="0.00579876554"/>
      <inertia ixx="4.77483923e-07" ixy="0" ixz="0" iyy="4.77483923e-07" iyz="0" izz="1.70799256e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0142423802" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00767520899" length="0.0284847605"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0142423802" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00767520899" length="0.0284847605"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0413842848" rpy="0 0 0"/>
    <axis xyz="0.978698232 -0.205304049 0.000136000032"/>
    <limit lower="-0.0376559093" upper="1.40588436" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.0089269996" rpy="0 0 0"/>
      <mass value="0.0032802406"/>
      <inertia ixx="1.3073425e-07" ixy="0" ixz="0" iyy="1.3073425e-07" iyz="0" izz="8.71973595e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0089269996" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00729144854" length="0.0178539992"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0089269996" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00729144854" length="0.0178539992"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0284847605" rpy="0 0 0"/>
    <axis xyz="0.632763318 -0.773006388 0.0455160228"/>
    <limit lower="-0.05747149" upper="1.22817828" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00729144854" rpy="0 0 0"/>
      <mass value="0.00178616979"/>
      <inertia ixx="3.79848453e-08" ixy="0" ixz="0" iyy="3.79848453e-08" iyz="0" izz="3.79848453e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00729144854" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00729144854"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00729144854" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00729144854"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0251454477" rpy="0 0 0"/>
  </joint>
</robot>
