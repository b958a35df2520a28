# What the node made of the last robot_description (published latched on ~/hand_status).
uint8 LOADED=0
uint8 REJECTED=1

std_msgs/Header header
uint8 state
# LOADED: the hand now in service. REJECTED: the description's problem in error/error_type; kept_hand is the
# hand still in service ("" = none).
string hand_name
# sha1 of the robot_description text this status is about.
string sha1
# Root link of the hand's subtree inside the description (parameter hand_root_link, or the URDF root).
string hand_root_link
# The hand's actuated joints (mimic joints included, URDF order) and its independent ones (what postures carry).
string[] joint_names
string[] dof_names
# Actuated joints of the description outside the hand's subtree (an arm): ignored everywhere.
string[] ignored_joints
# Link whose pose grasps report in grasp_pose (parameter pose_link, or the hand root).
string pose_link
# Seconds spent parsing, mapping and building FK and surface samples.
float64 seconds
string error
string error_type
string kept_hand
