"""Launch the unimorph_grasp lifecycle node with config/params.yaml; remap its cloud input to your camera's topic.

  ros2 launch unimorph_grasp_ros unimorph_grasp.launch.py cloud_topic:=/segmented_object/points
  ros2 launch unimorph_grasp_ros unimorph_grasp.launch.py autostart:=false

With `autostart:=true` (default) the node configures and activates itself, as `ros2 run` does. With
`autostart:=false` this launch file manages it instead: it asks for `configure` at start and for `activate` once
the node reached inactive from configuring (a later deactivate is left alone: the user or a lifecycle manager
decides), through launch_ros lifecycle events.
"""

from launch.actions import DeclareLaunchArgument, EmitEvent, RegisterEventHandler
from launch.conditions import UnlessCondition
from launch.events import matches_action
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import LifecycleNode
from launch_ros.event_handlers import OnStateTransition
from launch_ros.events.lifecycle import ChangeState
from launch_ros.parameter_descriptions import ParameterValue
from launch_ros.substitutions import FindPackageShare
from lifecycle_msgs.msg import Transition

from launch import LaunchDescription


def generate_launch_description() -> LaunchDescription:
    default_params = PathJoinSubstitution([FindPackageShare('unimorph_grasp_ros'), 'config', 'params.yaml'])
    autostart = LaunchConfiguration('autostart')
    node = LifecycleNode(package='unimorph_grasp_ros', executable='server', name='unimorph_grasp', namespace='',
                         output='screen',
                         parameters=[LaunchConfiguration('params_file'),
                                     {'autostart': ParameterValue(autostart, value_type=bool)}],
                         remappings=[('object_cloud', LaunchConfiguration('cloud_topic')),
                                     ('robot_description', LaunchConfiguration('robot_description_topic'))])

    def change(transition: int, **kwargs) -> EmitEvent:
        return EmitEvent(event=ChangeState(lifecycle_node_matcher=matches_action(node), transition_id=transition),
                         **kwargs)

    return LaunchDescription([
        DeclareLaunchArgument('params_file', default_value=default_params, description='node parameters (YAML)'),
        DeclareLaunchArgument('cloud_topic', default_value='object_cloud', description='object PointCloud2 topic'),
        DeclareLaunchArgument('robot_description_topic', default_value='robot_description',
                              description='hand URDF topic (transient local)'),
        DeclareLaunchArgument('autostart', default_value='true',
                              description='true: the node activates itself; false: this launch file configures '
                                          'and activates it through lifecycle events'),
        node,
        RegisterEventHandler(OnStateTransition(target_lifecycle_node=node, start_state='configuring',
                                               goal_state='inactive',
                                               entities=[change(Transition.TRANSITION_ACTIVATE)]),
                             condition=UnlessCondition(autostart)),
        change(Transition.TRANSITION_CONFIGURE, condition=UnlessCondition(autostart)),
    ])
