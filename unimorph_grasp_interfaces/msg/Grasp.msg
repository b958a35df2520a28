# One dexterous grasp for a specific hand, in header.frame_id (the object cloud's frame).
std_msgs/Header header

# Unique within the node's run: "<hand>/<request number>/<rank>".
string id

# -- MoveIt-shaped fields (moveit_msgs/Grasp layout; msg_adapters.to_moveit_grasp converts) --------------------
# Pose of pose_link (parameter pose_link: default the hand's root link; any link rigidly attached to it, e.g. the
# arm's flange) in grasp_pose.header.frame_id = header.frame_id.
geometry_msgs/PoseStamped grasp_pose
string pose_link
# Postures of the hand's actuated, non-mimic joints (one point each). pre_grasp_posture: the open posture the
# verifier started from; grasp_posture: the closing target the verifier commanded (it squeezes past the contact
# posture in joint_state); commanding these reproduces the tested grasp.
trajectory_msgs/JointTrajectory pre_grasp_posture
trajectory_msgs/JointTrajectory grasp_posture
# Final approach toward the object before closing, and the retreat after it (directions in header.frame_id).
GripperTranslation approach
GripperTranslation retreat
# Higher is better: the verifier's quality for verified grasps (the planner's score otherwise).
float64 grasp_quality

# -- the hand's own view --------------------------------------------------------------------------------------
# Contact posture found by the planner: every actuated joint of the hand, mimic joints included, URDF order.
sensor_msgs/JointState joint_state
# Pose of the hand's root link (named in wrist_link) in header.frame_id.
geometry_msgs/Pose wrist_pose
string wrist_link
# Opened posture to approach with before closing to joint_state (same joint names).
sensor_msgs/JointState pre_grasp

# Ranking score, higher is better (planner/verifier quality).
float64 score
# True when the pybullet force test passed for this grasp.
bool verified
# Object displacement [m] at the end of the simulated force test (NaN when not verified).
float64 displacement
# Which simulation profile verified it ("robust" or "paper"), empty if not verified.
string verifier_profile
