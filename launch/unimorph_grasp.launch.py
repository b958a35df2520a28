"""Launch the unimorph_grasp node with config/params.yaml; remap its cloud input to your camera's topic.

  ros2 launch unimorph_grasp_ros unimorph_grasp.launch.py cloud_topic:=/segmented_object/points
"""

from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.substitutions import FindPackageShare

from launch import LaunchDescription


def generate_launch_description() -> LaunchDescription:
    default_params = PathJoinSubstitution([FindPackageShare('unimorph_grasp_ros'), 'config', 'params.yaml'])
    return LaunchDescription([
        DeclareLaunchArgument('params_file', default_value=default_params, description='node parameters (YAML)'),
        DeclareLaunchArgument('cloud_topic', default_value='object_cloud', description='object PointCloud2 topic'),
        DeclareLaunchArgument('robot_description_topic', default_value='robot_description',
                              description='hand URDF topic (transient local)'),
        Node(package='unimorph_grasp_ros', executable='server', name='unimorph_grasp', output='screen',
             parameters=[LaunchConfiguration('params_file')],
             remappings=[('object_cloud', LaunchConfiguration('cloud_topic')),
                         ('robot_description', LaunchConfiguration('robot_description_topic'))]),
    ])
