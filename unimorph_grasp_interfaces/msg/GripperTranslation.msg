# A straight hand motion before or after a grasp: the same layout as moveit_msgs/GripperTranslation, so a
# MoveIt pick stack takes it field by field.
# Unit direction of the motion, in direction.header.frame_id (the grasp's frame: the object cloud's frame).
geometry_msgs/Vector3Stamped direction
# Distance [m] the motion should cover, and the least distance that still counts as done.
float32 desired_distance
float32 min_distance
