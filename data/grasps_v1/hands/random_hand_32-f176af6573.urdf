<?xml version="1.0"?>
<robot name="random_hand_32">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0493057374" rpy="0 0 0"/>
      <mass value="0.180093308"/>
      <inertia ixx="0.000154882267" ixy="0" ixz="0" iyy="0.000215359695" iyz="0" izz="7.83640488e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0493057374" rpy="0 0 0"/>
      <geometry>
        <box size="0.0680121415 0.0244113044 0.0986114748"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0493057374" rpy="0 0 0"/>
      <geometry>
        <box size="0.0680121415 0.0244113044 0.0986114748"/>
      </geometry>
    </collision>
  </link>
  <link name="index_j0_link">
    <inertial>
      <origin xyz="0 0 0.00476194941" rpy="0 0 0"/>
      <mass value="0.00353006488"/>
      <inertia ixx="1.21338754e-07" ixy="0" ixz="0" iyy="1.21338754e-07" iyz="0" izz="1.89311959e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00476194941" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103564921" length="0.00952389881"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00476194941" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103564921" length="0.00952389881"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="palm"/>
    <child link="index_j0_link"/>
    <origin xyz="0.0134027796 0 0.101647732" rpy="0 0.0187454205 0"/>
    <axis xyz="0.0251410015 0.99517606 -0.0948290057"/>
    <limit lower="-0.36419412" upper="0.36419412" effort="5" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0236474768" rpy="0 0 0"/>
      <mass value="0.0175300324"/>
      <inertia ixx="3.73767086e-06" ixy="0" ixz="0" iyy="3.73767086e-06" iyz="0" izz="9.4010872e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0236474768" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103564921" length="0.0472949536"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0236474768" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103564921" length="0.0472949536"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_j0_link"/>
    <child link="index_j1_link"/>
    <origin xyz="0 0 0.00952389881" rpy="0 0 0"/>
    <axis xyz="0.994839021 -0.0552460012 0.0851070018"/>
    <limit lower="-0.326667013" upper="1.30451393" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0181664617" rpy="0 0 0"/>
      <mass value="0.0116475386"/>
      <inertia ixx="1.55143358e-06" ixy="0" ixz="0" iyy="1.55143358e-06" iyz="0" izz="5.40250796e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0181664617" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00963153766" length="0.0363329235"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0181664617" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00963153766" length="0.0363329235"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0472949536" rpy="0 0 0"/>
    <axis xyz="0.990763717 0.0389839889 -0.129874963"/>
    <limit lower="-0.0264144397" upper="1.66470471" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00673208523" rpy="0 0 0"/>
      <mass value="0.00373318327"/>
      <inertia ixx="1.31278998e-07" ixy="0" ixz="0" iyy="1.31278998e-07" iyz="0" izz="1.49763668e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00673208523" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00895733003" length="0.0134641705"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00673208523" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00895733003" length="0.0134641705"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0363329235" rpy="0 0 0"/>
    <axis xyz="0.998175605 -0.0245639903 0.0551549782"/>
    <limit lower="-0.0878791782" upper="1.76616232" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00895733003" rpy="0 0 0"/>
      <mass value="0.003311441"/>
      <inertia ixx="1.06275747e-07" ixy="0" ixz="0" iyy="1.06275747e-07" iyz="0" izz="1.06275747e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00895733003" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00895733003"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00895733003" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00895733003"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j3_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0224215005" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0267673012" rpy="0 0 0"/>
      <mass value="0.0230020442"/>
      <inertia ixx="6.20854906e-06" ixy="0" ixz="0" iyy="6.20854906e-06" iyz="0" izz="1.42996606e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0267673012" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0111505078" length="0.0535346023"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0267673012" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0111505078" length="0.0535346023"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="-0.0134027796 0 0.101098408" rpy="0 -0.0187454205 0"/>
    <axis xyz="0.998836689 -0.0438819863 0.0199909938"/>
    <limit lower="-0.00315836352" upper="1.54836467" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0114123757" rpy="0 0 0"/>
      <mass value="0.0084821081"/>
      <inertia ixx="5.96276824e-07" ixy="0" ixz="0" iyy="5.96276824e-07" iyz="0" izz="4.56067367e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0114123757" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103699723" length="0.0228247513"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0114123757" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103699723" length="0.0228247513"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0535346023" rpy="0 0 0"/>
    <axis xyz="0.99552878 0.00805099822 -0.0941149792"/>
    <limit lower="-0.250002558" upper="1.7669982" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.0146678809" rpy="0 0 0"/>
      <mass value="0.00942889972"/>
      <inertia ixx="8.95440152e-07" ixy="0" ixz="0" iyy="8.95440152e-07" iyz="0" izz="4.38482343e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0146678809" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00964407422" length="0.0293357618"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0146678809" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00964407422" length="0.0293357618"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0228247513" rpy="0 0 0"/>
    <axis xyz="0.999368952 -0.00141999993 -0.0354919983"/>
    <limit lower="-0.0873774745" upper="1.31809517" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j4_link">
    <inertial>
      <origin xyz="0 0 0.00530932495" rpy="0 0 0"/>
      <mass value="0.002951881"/>
      <inertia ixx="8.7101157e-08" ixy="0" ixz="0" iyy="8.7101157e-08" iyz="0" izz="1.18728733e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00530932495" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00896898903" length="0.0106186499"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00530932495" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00896898903" length="0.0106186499"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j4" type="revolute">
    <parent link="middle_j3_link"/>
    <child link="middle_j4_link"/>
    <origin xyz="0 0 0.0293357618" rpy="0 0 0"/>
    <axis xyz="0.995526002 0.0621950001 -0.0711320001"/>
    <limit lower="-0.0709614521" upper="1.83662342" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00707909993" rpy="0 0 0"/>
      <mass value="0.00163461479"/>
      <inertia ixx="3.27666091e-08" ixy="0" ixz="0" iyy="3.27666091e-08" iyz="0" izz="3.27666091e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00707909993" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00707909993"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00707909993" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00707909993"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j4_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0176977498" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00236833761"/>
      <inertia ixx="6.07871546e-08" ixy="0" ixz="0" iyy="6.07871546e-08" iyz="0" izz="6.07871546e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0080103982"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0080103982"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0251036498 -0.0217780267 0.0238198015" rpy="0 0.524067734 0"/>
    <axis xyz="-0.028628004 0.00316000044 -0.99958514"/>
    <limit lower="-0.513188523" upper="0.513188523" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0246799074" rpy="0 0 0"/>
      <mass value="0.00739270842"/>
      <inertia ixx="8.03334564e-07" ixy="0" ixz="0" iyy="8.03334564e-07" iyz="0" izz="2.37182036e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0246799074" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0080103982" length="0.0333390183"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0246799074" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0080103982" length="0.0333390183"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.109523019 -0.993934177 -0.00997800177"/>
    <limit lower="-0.15269437" upper="1.8030929" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0146509745" rpy="0 0 0"/>
      <mass value="0.00586400712"/>
      <inertia ixx="5.04468297e-07" ixy="0" ixz="0" iyy="5.04468297e-07" iyz="0" izz="1.69793052e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0146509745" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00760987829" length="0.0293019491"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0146509745" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00760987829" length="0.0293019491"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0413494165" rpy="0 0 0"/>
    <axis xyz="0.14602203 -0.988381202 -0.0421920086"/>
    <limit lower="-0.291558623" upper="1.76008562" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.00919513109" rpy="0 0 0"/>
      <mass value="0.00332149124"/>
      <inertia ixx="1.37009781e-07" ixy="0" ixz="0" iyy="1.37009781e-07" iyz="0" izz="8.67972066e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00919513109" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00722938438" length="0.0183902622"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00919513109" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00722938438" length="0.0183902622"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0293019491" rpy="0 0 0"/>
    <axis xyz="0.899805057 -0.429176027 -0.078478005"/>
    <limit lower="-0.10955527" upper="1.35177446" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00722938438" rpy="0 0 0"/>
      <mass value="0.00174094577"/>
      <inertia ixx="3.63955149e-08" ixy="0" ixz="0" iyy="3.63955149e-08" iyz="0" izz="3.63955149e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00722938438" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00722938438"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00722938438" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00722938438"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0256196466" rpy="0 0 0"/>
  </joint>
</robot>
