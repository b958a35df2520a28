# One dexterous grasp for a specific hand, in header.frame_id (the object cloud's frame).
std_msgs/Header header

# Closed (grasp) posture: the hand's own actuated joint names, mimic joints included, in URDF order.
sensor_msgs/JointState joint_state
# Pose of the hand's URDF root link (named in wrist_link) in header.frame_id.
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
