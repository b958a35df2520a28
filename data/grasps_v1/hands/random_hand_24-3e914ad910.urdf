<?xml version="1.0"?>
<robot name="random_hand_24">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0245093391" rpy="0 0 0"/>
      <mass value="0.187974399"/>
      <inertia ixx="8.97866959e-05" ixy="0" ixz="0" iyy="8.97866959e-05" iyz="0" izz="0.000104294945"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0245093391" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0333117367" length="0.0490186782"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0245093391" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0333117367" length="0.0490186782"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0451294329" rpy="0 0 0"/>
      <mass value="0.230265255"/>
      <inertia ixx="0.000171122889" ixy="0" ixz="0" iyy="0.000290159583" iyz="0" izz="0.000148633572"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0451294329" rpy="0 0 0"/>
      <geometry>
        <box size="0.083514423 0.0277705429 0.0902588658"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0451294329" rpy="0 0 0"/>
      <geometry>
        <box size="0.083514423 0.0277705429 0.0902588658"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_flex" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0563718231" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.639101139" upper="0.340564088" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0257233191" rpy="0 0 0"/>
      <mass value="0.0204019277"/>
      <inertia ixx="5.08521722e-06" ixy="0" ixz="0" iyy="5.08521722e-06" iyz="0" izz="1.17061168e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0257233191" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0107123764" length="0.0514466383"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0257233191" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0107123764" length="0.0514466383"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0281206231 0 0.0917719564" rpy="0 0.00312631867 0"/>
    <axis xyz="0.997905015 0.0615540009 0.0199170003"/>
    <limit lower="-0.219997021" upper="1.23792647" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0116871343" rpy="0 0 0"/>
      <mass value="0.00801711529"/>
      <inertia ixx="5.63944767e-07" ixy="0" ixz="0" iyy="5.63944767e-07" iyz="0" izz="3.97855783e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0116871343" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00996251001" length="0.0233742686"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0116871343" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00996251001" length="0.0233742686"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0514466383" rpy="0 0 0"/>
    <axis xyz="0.999946327 -0.00480700157 -0.009178003"/>
    <limit lower="-0.190677885" upper="1.84041319" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.00701001861" rpy="0 0 0"/>
      <mass value="0.00415905978"/>
      <inertia ixx="1.57382144e-07" ixy="0" ixz="0" iyy="1.57382144e-07" iyz="0" izz="1.78512489e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00701001861" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00926513431" length="0.0140200372"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00701001861" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00926513431" length="0.0140200372"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0233742686" rpy="0 0 0"/>
    <axis xyz="0.995640207 0.0855070178 -0.0372710078"/>
    <limit lower="-0.274708558" upper="1.30201384" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00926513431" rpy="0 0 0"/>
      <mass value="0.00366468333"/>
      <inertia ixx="1.25834545e-07" ixy="0" ixz="0" iyy="1.25834545e-07" iyz="0" izz="1.25834545e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00926513431" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00926513431"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00926513431" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00926513431"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j3_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0232851715" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0204510635" rpy="0 0 0"/>
      <mass value="0.017421201"/>
      <inertia ixx="2.96557663e-06" ixy="0" ixz="0" iyy="2.96557663e-06" iyz="0" izz="1.07358821e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0204510635" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0111018363" length="0.0409021269"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0204510635" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0111018363" length="0.0409021269"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="0.00125678242 0 0.0934703097" rpy="0 0.00013972316 0"/>
    <axis xyz="0.995532279 0.0163070046 -0.0930030261"/>
    <limit lower="-0.241284309" upper="1.43289256" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0137571249" rpy="0 0 0"/>
      <mass value="0.0101357472"/>
      <inertia ixx="9.09542019e-07" ixy="0" ixz="0" iyy="9.09542019e-07" iyz="0" izz="5.40233254e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0137571249" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103247078" length="0.0275142498"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0137571249" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0103247078" length="0.0275142498"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0409021269" rpy="0 0 0"/>
    <axis xyz="0.995182861 -0.0932889869 0.0301369958"/>
    <limit lower="-0.10940784" upper="1.3759326" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.00642521614" rpy="0 0 0"/>
      <mass value="0.0040943195"/>
      <inertia ixx="1.50714483e-07" ixy="0" ixz="0" iyy="1.50714483e-07" iyz="0" izz="1.88744006e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00642521614" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00960197824" length="0.0128504323"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00642521614" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00960197824" length="0.0128504323"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0275142498" rpy="0 0 0"/>
    <axis xyz="0.998818063 0.00122000008 -0.0485900031"/>
    <limit lower="-0.263774082" upper="1.75265449" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00856695485" rpy="0 0 0"/>
      <mass value="0.00289708161"/>
      <inertia ixx="8.50498745e-08" ixy="0" ixz="0" iyy="8.50498745e-08" iyz="0" izz="8.50498745e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00856695485" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00856695485"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00856695485" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00856695485"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j3_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0214173871" rpy="0 0 0"/>
  </joint>
  <link name="ring_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00542714958"/>
      <inertia ixx="2.42117091e-07" ixy="0" ixz="0" iyy="2.42117091e-07" iyz="0" izz="2.42117091e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0105608004"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0105608004"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j0" type="revolute">
    <parent link="palm"/>
    <child link="ring_j0_link"/>
    <origin xyz="-0.0281206231 0 0.104325373" rpy="0 -0.00312631867 0"/>
    <axis xyz="0.0169099997 0.998936985 -0.0428829994"/>
    <limit lower="-0.457442988" upper="0.457442988" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.034190209" rpy="0 0 0"/>
      <mass value="0.0182145762"/>
      <inertia ixx="3.89790008e-06" ixy="0" ixz="0" iyy="3.89790008e-06" iyz="0" izz="1.01574043e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.034190209" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0105608004" length="0.0472588173"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.034190209" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0105608004" length="0.0472588173"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_j0_link"/>
    <child link="ring_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.99999957 0.000792999659 0.000479999794"/>
    <limit lower="-0.269023444" upper="1.67963898" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.0192001046" rpy="0 0 0"/>
      <mass value="0.0128007587"/>
      <inertia ixx="1.88167341e-06" ixy="0" ixz="0" iyy="1.88167341e-06" iyz="0" izz="6.17398084e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0192001046" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00982154433" length="0.0384002093"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0192001046" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00982154433" length="0.0384002093"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0578196177" rpy="0 0 0"/>
    <axis xyz="0.999320007 0.00672100004 -0.0362540002"/>
    <limit lower="-0.11781403" upper="1.69689874" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j3_link">
    <inertial>
      <origin xyz="0 0 0.00892922798" rpy="0 0 0"/>
      <mass value="0.00514886997"/>
      <inertia ixx="2.4423506e-07" ixy="0" ixz="0" iyy="2.4423506e-07" iyz="0" izz="2.14786701e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00892922798" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00913403622" length="0.017858456"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00892922798" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00913403622" length="0.017858456"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_j2_link"/>
    <child link="ring_j3_link"/>
    <origin xyz="0 0 0.0384002093" rpy="0 0 0"/>
    <axis xyz="0.995070933 0.0107529993 -0.0985809933"/>
    <limit lower="-0.193496234" upper="1.35824994" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00913403622" rpy="0 0 0"/>
      <mass value="0.0035113125"/>
      <inertia ixx="1.17180389e-07" ixy="0" ixz="0" iyy="1.17180389e-07" iyz="0" izz="1.17180389e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00913403622" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00913403622"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00913403622" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00913403622"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j3_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0269924922" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00268961769"/>
      <inertia ixx="7.51432631e-08" ixy="0" ixz="0" iyy="7.51432631e-08" iyz="0" izz="7.51432631e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00835737237"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00835737237"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0325885274 -0.0245219877 0.0318978616" rpy="0 0.741520311 0"/>
    <axis xyz="0.0685310067 0.0192580019 -0.997463097"/>
    <limit lower="-0.735905469" upper="0.735905469" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0318326754" rpy="0 0 0"/>
      <mass value="0.0113324358"/>
      <inertia ixx="2.27961052e-06" ixy="0" ixz="0" iyy="2.27961052e-06" iyz="0" izz="3.95760801e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0318326754" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00835737237" length="0.046950606"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0318326754" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00835737237" length="0.046950606"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.644973745 -0.763510698 0.0325619871"/>
    <limit lower="-0.211263348" upper="1.44607318" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0149152768" rpy="0 0 0"/>
      <mass value="0.00649816281"/>
      <inertia ixx="5.84276402e-07" ixy="0" ixz="0" iyy="5.84276402e-07" iyz="0" izz="2.04808185e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0149152768" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00793950375" length="0.0298305537"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0149152768" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00793950375" length="0.0298305537"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0553079784" rpy="0 0 0"/>
    <axis xyz="0.853748981 -0.519941988 -0.0278029994"/>
    <limit lower="-0.119726969" upper="1.45903318" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00793950375" rpy="0 0 0"/>
      <mass value="0.00230601097"/>
      <inertia ixx="5.81444246e-08" ixy="0" ixz="0" iyy="5.81444246e-08" iyz="0" izz="5.81444246e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00793950375" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00793950375"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00793950375" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00793950375"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j2_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0377700574" rpy="0 0 0"/>
  </joint>
</robot>
