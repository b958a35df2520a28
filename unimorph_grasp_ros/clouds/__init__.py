"""Object point clouds as numpy arrays (no ROS, no torch): preprocessing, normals, farthest-point sampling."""
