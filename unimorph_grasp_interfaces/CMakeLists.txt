cmake_minimum_required(VERSION 3.8)
project(unimorph_grasp_interfaces)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(sensor_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(trajectory_msgs REQUIRED)
find_package(shape_msgs REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(action_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Grasp.msg"
  "msg/GraspArray.msg"
  "msg/GripperTranslation.msg"
  "msg/HandStatus.msg"
  "srv/GenerateGrasps.srv"
  "action/PlanGrasps.action"
  DEPENDENCIES std_msgs sensor_msgs geometry_msgs trajectory_msgs shape_msgs builtin_interfaces action_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
