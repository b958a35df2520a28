# A set of grasps for one hand and object, best first.
std_msgs/Header header
string hand_name
Grasp[] grasps
