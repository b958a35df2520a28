<?xml version="1.0"?>
<robot name="random_hand_0">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0206467357" rpy="0 0 0"/>
      <mass value="0.158445607"/>
      <inertia ixx="6.64966215e-05" ixy="0" ixz="0" iyy="6.64966215e-05" iyz="0" izz="8.79643012e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0206467357" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0333217748" length="0.0412934714"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0206467357" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0333217748" length="0.0412934714"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0417446678" rpy="0 0 0"/>
      <mass value="0.15770856"/>
      <inertia ixx="9.62026179e-05" ixy="0" ixz="0" iyy="0.0002024786" iyz="0" izz="0.000115464109"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0417446678" rpy="0 0 0"/>
      <geometry>
        <box size="0.0918480844 0.0186965499 0.0834893357"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0417446678" rpy="0 0 0"/>
      <geometry>
        <box size="0.0918480844 0.0186965499 0.0834893357"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0521547021" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.422954749" upper="0.433398772" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0159030417" rpy="0 0 0"/>
      <mass value="0.0103804865"/>
      <inertia ixx="1.12018667e-06" ixy="0" ixz="0" iyy="1.12018667e-06" iyz="0" izz="4.90176708e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0159030417" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00971812496" length="0.0318060834"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0159030417" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00971812496" length="0.0318060834"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0325253458 0 0.0851800846" rpy="0 0.00356800839 0"/>
    <axis xyz="0.999025226 0.0193210044 0.039690009"/>
    <limit lower="-0.134615211" upper="1.46857429" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.0151544786" rpy="0 0 0"/>
      <mass value="0.00855548052"/>
      <inertia ixx="8.29654476e-07" ixy="0" ixz="0" iyy="8.29654476e-07" iyz="0" izz="3.49417994e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0151544786" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00903785621" length="0.0303089572"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0151544786" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00903785621" length="0.0303089572"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0318060834" rpy="0 0 0"/>
    <axis xyz="0.998981452 0.0200690091 -0.0404140183"/>
    <limit lower="-0.109043644" upper="1.472245" effort="5" velocity="3"/>
  </joint>
  <link name="index_j3_link">
    <inertial>
      <origin xyz="0 0 0.0103273093" rpy="0 0 0"/>
      <mass value="0.0050426229"/>
      <inertia ixx="2.68332987e-07" ixy="0" ixz="0" iyy="2.68332987e-07" iyz="0" izz="1.78124332e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0103273093" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00840520628" length="0.0206546187"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0103273093" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00840520628" length="0.0206546187"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j3" type="revolute">
    <parent link="index_j2_link"/>
    <child link="index_j3_link"/>
    <origin xyz="0 0 0.0303089572" rpy="0 0 0"/>
    <axis xyz="0.99838006 0.0209890013 -0.0528840032"/>
    <limit lower="-0.179957624" upper="1.82264148" effort="5" velocity="3"/>
  </joint>
  <link name="index_j4_link">
    <inertial>
      <origin xyz="0 0 0.00460169549" rpy="0 0 0"/>
      <mass value="0.0019433592"/>
      <inertia ixx="4.34035437e-08" ixy="0" ixz="0" iyy="4.34035437e-08" iyz="0" izz="5.93725543e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00460169549" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00781684184" length="0.00920339099"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00460169549" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.00781684184" length="0.00920339099"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j4" type="revolute">
    <parent link="index_j3_link"/>
    <child link="index_j4_link"/>
    <origin xyz="0 0 0.0206546187" rpy="0 0 0"/>
    <axis xyz="0.998572471 -0.0344290163 -0.0408370193"/>
    <limit lower="-0.141994989" upper="1.43653786" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00613559399" rpy="0 0 0"/>
      <mass value="0.00106426832"/>
      <inertia ixx="1.6025971e-08" ixy="0" ixz="0" iyy="1.6025971e-08" iyz="0" izz="1.6025971e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00613559399" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00613559399"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00613559399" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00613559399"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j4_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.015338985" rpy="0 0 0"/>
  </joint>
  <link name="middle_j0_link">
    <inertial>
      <origin xyz="0 0 0.00816322074" rpy="0 0 0"/>
      <mass value="0.00769085835"/>
      <inertia ixx="4.32927987e-07" ixy="0" ixz="0" iyy="4.32927987e-07" iyz="0" izz="5.24186142e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00816322074" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0116753621" length="0.0163264415"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00816322074" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0116753621" length="0.0163264415"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="palm"/>
    <child link="middle_j0_link"/>
    <origin xyz="0.00336578651 0 0.0859820843" rpy="0 0.000369224499 0"/>
    <axis xyz="0.0010990003 0.996105276 0.0881650244"/>
    <limit lower="-0.233606137" upper="0.233606137" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0231156656" rpy="0 0 0"/>
      <mass value="0.0217780844"/>
      <inertia ixx="4.62108851e-06" ixy="0" ixz="0" iyy="4.62108851e-06" iyz="0" izz="1.48432977e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0231156656" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0116753621" length="0.0462313313"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0231156656" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0116753621" length="0.0462313313"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_j0_link"/>
    <child link="middle_j1_link"/>
    <origin xyz="0 0 0.0163264415" rpy="0 0 0"/>
    <axis xyz="0.996051238 -0.0653630156 0.0600800143"/>
    <limit lower="-0.269275227" upper="1.23641491" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.00631953102" rpy="0 0 0"/>
      <mass value="0.00514948763"/>
      <inertia ixx="2.20329425e-07" ixy="0" ixz="0" iyy="2.20329425e-07" iyz="0" izz="3.03557271e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00631953102" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0108580868" length="0.012639062"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00631953102" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0108580868" length="0.012639062"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0462313313" rpy="0 0 0"/>
    <axis xyz="0.999709614 -0.0199959923 -0.0134479948"/>
    <limit lower="-0.245456354" upper="1.67039641" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00842604136" rpy="0 0 0"/>
      <mass value="0.00275646228"/>
      <inertia ixx="7.82815144e-08" ixy="0" ixz="0" iyy="7.82815144e-08" iyz="0" izz="7.82815144e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00842604136" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00842604136"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00842604136" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00842604136"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j2_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0210651034" rpy="0 0 0"/>
  </joint>
  <link name="ring_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.00626634744"/>
      <inertia ixx="3.07678096e-07" ixy="0" ixz="0" iyy="3.07678096e-07" iyz="0" izz="3.07678096e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0110792678"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0110792678"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j0" type="revolute">
    <parent link="palm"/>
    <child link="ring_j0_link"/>
    <origin xyz="-0.0325253458 0 0.0949905846" rpy="0 -0.00356800839 0"/>
    <axis xyz="-0.0812149805 0.99597176 0.0380049909"/>
    <limit lower="-0.451643261" upper="0.451643261" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j1_link">
    <inertial>
      <origin xyz="0 0 0.0291785064" rpy="0 0 0"/>
      <mass value="0.0153551823"/>
      <inertia ixx="2.14790886e-06" ixy="0" ixz="0" iyy="2.14790886e-06" iyz="0" izz="9.42425655e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0291785064" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0110792678" length="0.0361984773"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0291785064" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0110792678" length="0.0361984773"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_j0_link"/>
    <child link="ring_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.999961335 -0.00879100295 0.000215000072"/>
    <limit lower="-0.0749750048" upper="1.49025909" effort="5" velocity="3"/>
  </joint>
  <link name="ring_j2_link">
    <inertial>
      <origin xyz="0 0 0.00692102662" rpy="0 0 0"/>
      <mass value="0.00507844891"/>
      <inertia ixx="2.15877379e-07" ixy="0" ixz="0" iyy="2.15877379e-07" iyz="0" izz="2.69580892e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00692102662" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.010303719" length="0.0138420532"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00692102662" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.010303719" length="0.0138420532"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_j1_link"/>
    <child link="ring_j2_link"/>
    <origin xyz="0 0 0.0472777451" rpy="0 0 0"/>
    <axis xyz="0.993334973 0.0510009986 0.103365997"/>
    <limit lower="-0.094844709" upper="1.84919675" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 -0.00922803549" rpy="0 0 0"/>
      <mass value="0.00362083773"/>
      <inertia ixx="1.23335349e-07" ixy="0" ixz="0" iyy="1.23335349e-07" iyz="0" izz="1.23335349e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00922803549" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00922803549"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00922803549" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00922803549"/>
      </geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_j2_link"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0230700887" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0077093996"/>
      <inertia ixx="4.34617014e-07" ixy="0" ixz="0" iyy="4.34617014e-07" iyz="0" izz="4.34617014e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0118717048"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.0118717048"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j0_link"/>
    <origin xyz="0.0457475665 -0.0248790799 0.0371776977" rpy="0 1.07432611 0"/>
    <axis xyz="0.0515849929 0.014184998 -0.998567862"/>
    <limit lower="-1.03494585" upper="1.03494585" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0281593625" rpy="0 0 0"/>
      <mass value="0.0158656315"/>
      <inertia ixx="1.96200124e-06" ixy="0" ixz="0" iyy="1.96200124e-06" iyz="0" izz="1.11803022e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0281593625" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0118717048" length="0.0325753155"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0281593625" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0118717048" length="0.0325753155"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_j0_link"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.695371688 -0.718546677 -0.0122019945"/>
    <limit lower="-0.134969364" upper="1.21985576" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0155930472" rpy="0 0 0"/>
      <mass value="0.0137080896"/>
      <inertia ixx="1.5469127e-06" ixy="0" ixz="0" iyy="1.5469127e-06" iyz="0" izz="8.71806942e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0155930472" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0112781195" length="0.0311860944"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0155930472" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0112781195" length="0.0311860944"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0444470202" rpy="0 0 0"/>
    <axis xyz="0.351687933 -0.935733823 0.0267919949"/>
    <limit lower="-0.326871126" upper="1.7889221" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.00526267304" rpy="0 0 0"/>
      <mass value="0.00417541396"/>
      <inertia ixx="1.58375548e-07" ixy="0" ixz="0" iyy="1.58375548e-07" iyz="0" izz="2.39657011e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00526267304" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0107142135" length="0.0105253461"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00526267304" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0107142135" length="0.0105253461"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0311860944" rpy="0 0 0"/>
    <axis xyz="0.993745926 -0.111167992 0.0105219992"/>
    <limit lower="-0.259397392" upper="1.369173" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00701689739" rpy="0 0 0"/>
      <mass value="0.00159190326"/>
      <inertia ixx="3.13521201e-08" ixy="0" ixz="0" iyy="3.13521201e-08" iyz="0" izz="3.13521201e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00701689739" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00701689739"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00701689739" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00701689739"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j3_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0175422435" rpy="0 0 0"/>
  </joint>
</robot>
