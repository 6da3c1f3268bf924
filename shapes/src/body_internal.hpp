// SPDX-License-Identifier: MIT
// The private implementation of shapes::Body: the FCL collision model and the derived data.
// Only for collmap::shapes' own .cpp files (and white-box tests).
#pragma once

#include <collmap/shapes/body.hpp>

#include <fcl/geometry/collision_geometry.h>

#include <memory>
#include <vector>

namespace collmap::shapes {

class Body::Impl {
 public:
  ShapeSpec::Type type = ShapeSpec::Type::Disc;  //!< kind of shape
  /// The FCL collision model (shape, convex polytope or OBBRSS BVH of the triangles). FCL
  /// recomputes its local AABB when a collision object is made from it; ProximityQuery does that
  /// under a lock, queries only read it.
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  /// Pose of the FCL geometry's frame in the body frame (FCL centres its primitives on their
  /// origin; collmap's stand on z = 0).
  Eigen::Isometry3d geometry_in_body = Eigen::Isometry3d::Identity();
  Bounds bounds;                     //!< in the body frame, m
  double radius_about_z = 0.0;       //!< m
  std::vector<Vec2> footprint_hull;  //!< counter-clockwise convex outline in the xy plane, m
  TriangleMesh mesh;                 //!< meshes: the loaded triangles in the body frame
  bool convex_hull_model = false;    //!< meshes: the collision model is the convex hull
  TriangleMesh hull;                 //!< meshes with convex_hull_model: the hull's triangles
  /// Meshes with the mesh model: their convex hull as an FCL convex, whose distances are lower
  /// bounds of the mesh's and ~100 times cheaper (null for every other body).
  std::shared_ptr<fcl::CollisionGeometryd> bound_geometry;
};

}  // namespace collmap::shapes
