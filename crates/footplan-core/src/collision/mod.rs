//! Collision meshes between stances, against a BVH of obstacle edges.
