"""Objects as the simulation collides with them: convex parts of meshes, shapes from point clouds, hulls, mass."""
