<?xml version="1.0"?>
<robot name="random_hand_12">
  <!-- random morphology from unimorph_grasp_ros.morphology.random_hand -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.0324188799" rpy="0 0 0"/>
      <mass value="0.10478985"/>
      <inertia ixx="4.8962836e-05" ixy="0" ixz="0" iyy="4.8962836e-05" iyz="0" izz="2.45040507e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0324188799" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0216259069" length="0.0648377598"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0324188799" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.0216259069" length="0.0648377598"/>
      </geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0586688236" rpy="0 0 0"/>
      <mass value="0.198668274"/>
      <inertia ixx="0.00023539452" ixy="0" ixz="0" iyy="0.000315060606" iyz="0" izz="9.45735731e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0586688236" rpy="0 0 0"/>
      <geometry>
        <box size="0.0725412229 0.0212184465 0.117337647"/>
      </geometry>
      <material name="unimorph_palm">
        <color rgba="0.25 0.25 0.28 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0586688236" rpy="0 0 0"/>
      <geometry>
        <box size="0.0725412229 0.0212184465 0.117337647"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_dev" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0 0 0.0744493526" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.302704305" upper="0.450850609" effort="20" velocity="3"/>
  </joint>
  <link name="index_j1_link">
    <inertial>
      <origin xyz="0 0 0.0213726578" rpy="0 0 0"/>
      <mass value="0.0107932438"/>
      <inertia ixx="1.84987975e-06" ixy="0" ixz="0" iyy="1.84987975e-06" iyz="0" izz="4.12925321e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0213726578" rpy="0 0 0"/>
      <geometry>
        <box size="0.0151507938 0.0151507938 0.0427453156"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0213726578" rpy="0 0 0"/>
      <geometry>
        <box size="0.0151507938 0.0151507938 0.0427453156"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/>
    <child link="index_j1_link"/>
    <origin xyz="0.0131737981 0 0.118369467" rpy="0 0.000154020362 0"/>
    <axis xyz="0.991786618 -0.057156978 0.114421956"/>
    <limit lower="-0.259430119" upper="1.33152315" effort="5" velocity="3"/>
  </joint>
  <link name="index_j2_link">
    <inertial>
      <origin xyz="0 0 0.00701185003" rpy="0 0 0"/>
      <mass value="0.00306261195"/>
      <inertia ixx="1.00861759e-07" ixy="0" ixz="0" iyy="1.00861759e-07" iyz="0" izz="1.01339182e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00701185003" rpy="0 0 0"/>
      <geometry>
        <box size="0.0140902383 0.0140902383 0.0140237001"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00701185003" rpy="0 0 0"/>
      <geometry>
        <box size="0.0140902383 0.0140902383 0.0140237001"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_j2" type="revolute">
    <parent link="index_j1_link"/>
    <child link="index_j2_link"/>
    <origin xyz="0 0 0.0427453156" rpy="0 0 0"/>
    <axis xyz="0.993500505 0.0935819533 -0.0648009677"/>
    <limit lower="-0.327475506" upper="1.85568729" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 -0.00704511913" rpy="0 0 0"/>
      <mass value="0.00161118837"/>
      <inertia ixx="3.19876983e-08" ixy="0" ixz="0" iyy="3.19876983e-08" iyz="0" izz="3.19876983e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00704511913" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00704511913"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00704511913" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00704511913"/>
      </geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_j2_link"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0210688192" rpy="0 0 0"/>
  </joint>
  <link name="middle_j1_link">
    <inertial>
      <origin xyz="0 0 0.0250064547" rpy="0 0 0"/>
      <mass value="0.02900919"/>
      <inertia ixx="7.32142348e-06" ixy="0" ixz="0" iyy="7.32142348e-06" iyz="0" izz="2.54944208e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0250064547" rpy="0 0 0"/>
      <geometry>
        <box size="0.0229630937 0.0229630937 0.0500129095"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0250064547" rpy="0 0 0"/>
      <geometry>
        <box size="0.0229630937 0.0229630937 0.0500129095"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/>
    <child link="middle_j1_link"/>
    <origin xyz="-0.0131737981 0 0.119984185" rpy="0 -0.000154020362 0"/>
    <axis xyz="0.996874176 0.00838800148 -0.0785590139"/>
    <limit lower="-0.342919947" upper="1.86192048" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j2_link">
    <inertial>
      <origin xyz="0 0 0.0129221341" rpy="0 0 0"/>
      <mass value="0.0129653313"/>
      <inertia ixx="1.2144098e-06" ixy="0" ixz="0" iyy="1.2144098e-06" iyz="0" izz="9.85505522e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0129221341" rpy="0 0 0"/>
      <geometry>
        <box size="0.0213556772 0.0213556772 0.0258442682"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0129221341" rpy="0 0 0"/>
      <geometry>
        <box size="0.0213556772 0.0213556772 0.0258442682"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_j1_link"/>
    <child link="middle_j2_link"/>
    <origin xyz="0 0 0.0500129095" rpy="0 0 0"/>
    <axis xyz="0.998604721 0.0115799968 -0.0515219856"/>
    <limit lower="-0.290413805" upper="1.74626796" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j3_link">
    <inertial>
      <origin xyz="0 0 0.00927861825" rpy="0 0 0"/>
      <mass value="0.00805190383"/>
      <inertia ixx="4.95743372e-07" ixy="0" ixz="0" iyy="4.95743372e-07" iyz="0" izz="5.29346347e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00927861825" rpy="0 0 0"/>
      <geometry>
        <box size="0.0198607798 0.0198607798 0.0185572365"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00927861825" rpy="0 0 0"/>
      <geometry>
        <box size="0.0198607798 0.0198607798 0.0185572365"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_j2_link"/>
    <child link="middle_j3_link"/>
    <origin xyz="0 0 0.0258442682" rpy="0 0 0"/>
    <axis xyz="0.997988593 0.0341049861 0.0534379782"/>
    <limit lower="-0.162368988" upper="1.59078574" effort="5" velocity="3"/>
  </joint>
  <link name="middle_j4_link">
    <inertial>
      <origin xyz="0 0 0.00632233081" rpy="0 0 0"/>
      <mass value="0.00474524222"/>
      <inertia ixx="1.98132752e-07" ixy="0" ixz="0" iyy="1.98132752e-07" iyz="0" izz="2.6981471e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00632233081" rpy="0 0 0"/>
      <geometry>
        <box size="0.0184705252 0.0184705252 0.0126446616"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00632233081" rpy="0 0 0"/>
      <geometry>
        <box size="0.0184705252 0.0184705252 0.0126446616"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_j4" type="revolute">
    <parent link="middle_j3_link"/>
    <child link="middle_j4_link"/>
    <origin xyz="0 0 0.0185572365" rpy="0 0 0"/>
    <axis xyz="0.991023312 -0.121999038 0.0546720172"/>
    <limit lower="-0.0199091632" upper="1.53319799" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 -0.00842977441" rpy="0 0 0"/>
      <mass value="0.00276012755"/>
      <inertia ixx="7.84550762e-08" ixy="0" ixz="0" iyy="7.84550762e-08" iyz="0" izz="7.84550762e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00842977441" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00842977441"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00842977441" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00842977441"/>
      </geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_j4_link"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.021074436" rpy="0 0 0"/>
  </joint>
  <link name="thumb_j1_link">
    <inertial>
      <origin xyz="0 0 0.0203543396" rpy="0 0 0"/>
      <mass value="0.0224810734"/>
      <inertia ixx="4.04516087e-06" ixy="0" ixz="0" iyy="4.04516087e-06" iyz="0" izz="1.88106213e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0203543396" rpy="0 0 0"/>
      <geometry>
        <box size="0.022406224 0.022406224 0.0407086792"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0203543396" rpy="0 0 0"/>
      <geometry>
        <box size="0.022406224 0.022406224 0.0407086792"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/>
    <child link="thumb_j1_link"/>
    <origin xyz="0.026222745 -0.0256855006 0.0258642474" rpy="0 1.03889432 0"/>
    <axis xyz="0.88993194 -0.455981969 0.0100789993"/>
    <limit lower="-0.0828092427" upper="1.81534154" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j2_link">
    <inertial>
      <origin xyz="0 0 0.0151308426" rpy="0 0 0"/>
      <mass value="0.0150823964"/>
      <inertia ixx="1.72047368e-06" ixy="0" ixz="0" iyy="1.72047368e-06" iyz="0" izz="1.13894738e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0151308426" rpy="0 0 0"/>
      <geometry>
        <box size="0.0212859128 0.0212859128 0.0302616851"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0151308426" rpy="0 0 0"/>
      <geometry>
        <box size="0.0212859128 0.0212859128 0.0302616851"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_j1_link"/>
    <child link="thumb_j2_link"/>
    <origin xyz="0 0 0.0407086792" rpy="0 0 0"/>
    <axis xyz="0.0972060374 -0.992255382 -0.0773320298"/>
    <limit lower="-0.276279905" upper="1.33208439" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j3_link">
    <inertial>
      <origin xyz="0 0 0.0117265668" rpy="0 0 0"/>
      <mass value="0.010549341"/>
      <inertia ixx="8.43035879e-07" ixy="0" ixz="0" iyy="8.43035879e-07" iyz="0" izz="7.18961852e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0117265668" rpy="0 0 0"/>
      <geometry>
        <box size="0.0202216172 0.0202216172 0.0234531335"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0117265668" rpy="0 0 0"/>
      <geometry>
        <box size="0.0202216172 0.0202216172 0.0234531335"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_j2_link"/>
    <child link="thumb_j3_link"/>
    <origin xyz="0 0 0.0302616851" rpy="0 0 0"/>
    <axis xyz="0.996821369 -0.0580360215 -0.0545800202"/>
    <limit lower="-0.0450765426" upper="1.6869012" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_j4_link">
    <inertial>
      <origin xyz="0 0 0.00538061736" rpy="0 0 0"/>
      <mass value="0.00436851436"/>
      <inertia ixx="1.76505774e-07" ixy="0" ixz="0" iyy="1.76505774e-07" iyz="0" izz="2.68696183e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00538061736" rpy="0 0 0"/>
      <geometry>
        <box size="0.0192105363 0.0192105363 0.0107612347"/>
      </geometry>
      <material name="unimorph_finger">
        <color rgba="0.85 0.85 0.82 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.00538061736" rpy="0 0 0"/>
      <geometry>
        <box size="0.0192105363 0.0192105363 0.0107612347"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_j4" type="revolute">
    <parent link="thumb_j3_link"/>
    <child link="thumb_j4_link"/>
    <origin xyz="0 0 0.0234531335" rpy="0 0 0"/>
    <axis xyz="0.251082016 -0.967957061 0.00411700026"/>
    <limit lower="-0.299094793" upper="1.56493912" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 -0.00717415648" rpy="0 0 0"/>
      <mass value="0.00170135064"/>
      <inertia ixx="3.50264006e-08" ixy="0" ixz="0" iyy="3.50264006e-08" iyz="0" izz="3.50264006e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00717415648" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00717415648"/>
      </geometry>
      <material name="unimorph_tip">
        <color rgba="0.15 0.35 0.75 1"/>
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00717415648" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.00717415648"/>
      </geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_j4_link"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0179353912" rpy="0 0 0"/>
  </joint>
</robot>
