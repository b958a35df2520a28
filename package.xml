<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>unimorph_grasp_ros</name>
  <version>0.1.0</version>
  <description>Morphology-aware diffusion grasp planning (UniMorphGrasp) for any robot hand, with pybullet-verified grasps.</description>
  <maintainer email="maintainers@unimorph-grasp.dev">unimorph_grasp_ros maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- The interfaces package of this repository (nested folder: name both paths to rosdep and colcon, see README). -->
  <build_depend>unimorph_grasp_interfaces</build_depend>
  <exec_depend>unimorph_grasp_interfaces</exec_depend>

  <!-- ROS packages the node imports (test/test_install_deps.py compares these with the code's imports). -->
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <exec_depend>shape_msgs</exec_depend>
  <exec_depend>action_msgs</exec_depend>
  <exec_depend>lifecycle_msgs</exec_depend>
  <!-- launch/unimorph_grasp.launch.py -->
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>

  <!-- Python dependencies with rosdep keys (apt on a ROS install); the pip-only ones (torch, pybullet,
       pytorch-kinematics, yourdfpy, trimesh, vhacdx, manifold3d) are in the README's recipe. Versions: requirements.txt. -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-lxml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-pil</exec_depend>
  <exec_depend>python3-skimage</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-networkx</exec_depend>
  <exec_depend>python3-rtree</exec_depend>
  <exec_depend>python3-shapely</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-pytest-timeout</test_depend>
  <test_depend>python3-pytest-xdist</test_depend>
  <test_depend>python3-hypothesis</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
