// SPDX-License-Identifier: MIT
// The private implementation of shapes::Body: the FCL collision model and the derived data.
// Only for collmap::shapes' own .cpp files (and white-box tests).
#pragma once

#include <collmap/shapes/body.hpp>

#include <fcl/geometry/collision_geometry.h>

#include <memory>
#include <mutex>
#include <vector>

namespace collmap::shapes {

class Body::Impl {
 public:
  /// The body of this implementation (Body's constructor is private; Impl may call it).
  static Body make(std::shared_ptr<const Impl> impl) { return Body(std::move(impl)); }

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

  /// Surface meshes: convex pieces that together hold every triangle (connected components, split
  /// in halves until each has at most kPieceTriangles triangles), each as the vertices of its
  /// convex hull, under a tree of bounding spheres. Distances between pieces bound the mesh's
  /// from below far more tightly than the whole hull's where a body has separate parts (legs).
  struct Pieces {
    static constexpr std::size_t kPieceTriangles = 256;
    struct Node {
      Vec3 centre = Vec3::Zero();  //!< m, body frame
      double radius = 0.0;         //!< m: holds the node's pieces
      int left = -1, right = -1;   //!< children (inner nodes)
      int piece = -1;              //!< leaves: index into points
    };
    std::vector<Node> nodes;               //!< nodes[0] is the root
    std::vector<std::vector<Vec3>> points; //!< per piece: its hull's vertices (body frame, m)
  };
  std::shared_ptr<const Pieces> pieces;

  /// The convex set whose distances ProximityQuery checks FCL's against: the collision model of
  /// a convex body (disc, cylinder, sphere, capsule, box, polygon, convex-hull mesh) or the
  /// convex hull of a surface mesh, in the body frame, as its support mapping.
  struct Support {
    enum class Kind { Cylinder, Sphere, Capsule, Box, Points };
    Kind kind = Kind::Points;
    double radius = 0.0;          //!< cylinder, sphere, capsule, m
    double height = 0.0;          //!< cylinder, capsule (z from 0), box (size z), m
    Vec2 half = Vec2::Zero();     //!< box: half the size in x and y, m
    std::vector<Vec3> points;     //!< points: the vertices whose hull the set is, m
    /// The point of the set farthest along dir (body frame), m.
    Vec3 farthest(const Vec3& dir) const;
  };
  Support support;

  /// Surface meshes: the parts in_z_band() made, by band (null: no triangle meets it, unless
  /// whole: all do, and the part is the body itself, not held here so as not to hold itself),
  /// the newest last; a few are kept, so that the many regions of one pair build them once.
  struct Band {
    double lo, hi;
    std::shared_ptr<const Impl> part;
    bool whole = false;
  };
  mutable std::mutex band_mutex;
  mutable std::vector<Band> bands;

  /// Composite bodies: the parts (none composite; mesh parts at the identity pose, their
  /// triangles in the composite's frame), each with a bounding sphere in the composite's frame;
  /// empty for every other body. A composite has no FCL geometry of its own.
  struct Part {
    Body body;
    Placement pose = Placement::Identity();
    Vec3 centre = Vec3::Zero();  //!< m, composite frame
    double radius = 0.0;         //!< m: the part lies within it of centre
  };
  std::vector<Part> parts;
};

namespace internal {

/// The composite body of these parts (bodies placed at poses; composite bodies flattened, mesh
/// bodies at other poses than the identity rebuilt with their triangles moved into the
/// composite's frame). Throws InvalidInput (naming `where`) for no parts or more than kMaxParts.
Body make_composite(const std::vector<Body>& bodies, const std::vector<Placement>& poses,
                    const SourceRef& where);

/// A surface-mesh (or, with convex_hull, convex-hull) body of these triangles, in its frame.
/// Throws InvalidInput naming `where` when the hull of a convex_hull body is flat.
Body mesh_body(TriangleMesh mesh, bool convex_hull, const SourceRef& where);

}  // namespace internal

}  // namespace collmap::shapes
