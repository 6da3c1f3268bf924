// SPDX-License-Identifier: MIT
#include <collmap/shapes/proximity_query.hpp>

#include "body_internal.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/detail/traversal/collision/intersect.h>
#include <fcl/narrowphase/distance.h>

#include <array>
#include <cstdint>
#include <mutex>
#include <utility>

namespace collmap::shapes {
namespace {

/// GJK stops when an iteration improves the distance by less than this, m. FCL's default, 1e-6,
/// leaves distances to curved primitives up to ~1e-5 m off; at 1e-12 they are exact to ~1e-11 m
/// for little more cost.
constexpr double kGjkTolerance = 1e-12;

/// Below this distance, m, GJK may have missed a shallow overlap: the boolean query decides.
constexpr double kShallowOverlap = 1e-5;

/// FCL's CollisionObject constructor recomputes the local AABB of the (shared) geometry, a write;
/// making objects one at a time keeps bodies safe to share between threads.
std::mutex& object_creation_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

struct ProximityQuery::State {
  State(Body a, Body b) : body_a(std::move(a)), body_b(std::move(b)) {
    const std::lock_guard<std::mutex> lock(object_creation_mutex());
    object_a = std::make_unique<fcl::CollisionObjectd>(body_a.impl().geometry);
    object_b = std::make_unique<fcl::CollisionObjectd>(body_b.impl().geometry);
    const auto& ba = body_a.impl().bound_geometry;
    const auto& bb = body_b.impl().bound_geometry;
    if (ba || bb) {
      bound_a = std::make_unique<fcl::CollisionObjectd>(ba ? ba : body_a.impl().geometry);
      bound_b = std::make_unique<fcl::CollisionObjectd>(bb ? bb : body_b.impl().geometry);
    }
    // Unsigned distance with FCL's own GJK: libccd's GJK distance in FCL 0.7 is wrong (by up to
    // metres) when faces are parallel and aligned, e.g. boxes side by side at the same height,
    // which is the common case here; the independent GJK is right there and as fast. Overlap
    // tests keep libccd (exact for separated and overlapping pairs, and faster).
    distance_request.enable_signed_distance = false;
    distance_request.enable_nearest_points = false;
    distance_request.gjk_solver_type = fcl::GST_INDEP;
    distance_request.distance_tolerance = kGjkTolerance;
    collision_request.num_max_contacts = 1;
    collision_request.enable_contact = false;
    collision_request.gjk_solver_type = fcl::GST_LIBCCD;
    collision_request.gjk_tolerance = kGjkTolerance;
    // FCL's sphere-triangle distance leaves the distance unset when they intersect, so a
    // mesh-sphere distance can come back as garbage > 0 while they overlap: test overlap first.
    const auto is_mesh = [](const fcl::CollisionGeometryd& g) {
      return g.getObjectType() == fcl::OT_BVH;
    };
    const auto is_sphere = [](const fcl::CollisionGeometryd& g) {
      return g.getNodeType() == fcl::GEOM_SPHERE;
    };
    const fcl::CollisionGeometryd& ga = *body_a.impl().geometry;
    const fcl::CollisionGeometryd& gb = *body_b.impl().geometry;
    overlap_before_distance = (is_mesh(ga) && is_sphere(gb)) || (is_sphere(ga) && is_mesh(gb));
    mesh_a = dynamic_cast<const Mesh*>(&ga);
    mesh_b = dynamic_cast<const Mesh*>(&gb);
  }

  bool collide() {
    collision_result.clear();
    fcl::collide(object_a.get(), object_b.get(), collision_request, collision_result);
    const bool hit = collision_result.isCollision();
    if (hit && mesh_a != nullptr && mesh_b != nullptr) {
      const fcl::Contactd& c = collision_result.getContact(0);
      if (c.o1 == mesh_a && c.o2 == mesh_b) witness = {c.b1, c.b2};
    }
    return hit;
  }

  // True when the two triangles of the last overlap FCL found between the meshes still intersect
  // at these placements, by FCL's own triangle test in the frame of a as its traversal does it.
  bool witness_holds(const Placement& a, const Placement& b) const {
    if (witness[0] < 0) return false;
    const Placement tf1 = a * body_a.impl().geometry_in_body;
    const Placement tf2 = b * body_b.impl().geometry_in_body;
    const fcl::Matrix3d r = tf1.linear().transpose() * tf2.linear();
    const fcl::Vector3d t = tf1.linear().transpose() * (tf2.translation() - tf1.translation());
    const fcl::Triangle& p = mesh_a->tri_indices[witness[0]];
    const fcl::Triangle& q = mesh_b->tri_indices[witness[1]];
    const fcl::Vector3d* va = mesh_a->vertices;
    const fcl::Vector3d* vb = mesh_b->vertices;
    return fcl::detail::Intersect<double>::intersect_Triangle(va[p[0]], va[p[1]], va[p[2]],
                                                              vb[q[0]], vb[q[1]], vb[q[2]], r, t);
  }

  void place(const Placement& a, const Placement& b) {
    object_a->setTransform(a * body_a.impl().geometry_in_body);
    object_a->computeAABB();
    object_b->setTransform(b * body_b.impl().geometry_in_body);
    object_b->computeAABB();
  }

  Body body_a;
  Body body_b;
  std::unique_ptr<fcl::CollisionObjectd> object_a;
  std::unique_ptr<fcl::CollisionObjectd> object_b;
  // Lower-bound models (convex hulls of meshes; the exact model for other bodies), when either
  // body has one.
  std::unique_ptr<fcl::CollisionObjectd> bound_a;
  std::unique_ptr<fcl::CollisionObjectd> bound_b;
  fcl::DistanceRequestd distance_request;
  fcl::DistanceResultd distance_result;
  fcl::CollisionRequestd collision_request;
  fcl::CollisionResultd collision_result;
  bool overlap_before_distance = false;
  // Mesh-mesh pairs: both triangle models, and the pair of triangles (indices into each) that
  // overlapped last; a pair that still intersects proves an overlap without a traversal (in a
  // ray scan or a march through a collision interval, the same triangles keep crossing).
  using Mesh = fcl::BVHModel<fcl::OBBRSSd>;
  const Mesh* mesh_a = nullptr;
  const Mesh* mesh_b = nullptr;
  std::array<std::intptr_t, 2> witness{-1, -1};
};

ProximityQuery::ProximityQuery(Body a, Body b)
    : state_(std::make_unique<State>(std::move(a), std::move(b))) {}

ProximityQuery::~ProximityQuery() = default;
ProximityQuery::ProximityQuery(ProximityQuery&&) noexcept = default;
ProximityQuery& ProximityQuery::operator=(ProximityQuery&&) noexcept = default;

double ProximityQuery::clearance(const Placement& a, const Placement& b) {
  ++distance_queries_;
  State& s = *state_;
  s.place(a, b);
  if (s.overlap_before_distance && s.collide()) return 0.0;
  s.distance_result.clear();
  fcl::distance(s.object_a.get(), s.object_b.get(), s.distance_request, s.distance_result);
  // FCL reports -1 (or 0) for overlapping primitives and 0 for touching meshes; NaN never
  // counts as apart.
  const double d = s.distance_result.min_distance;
  if (!(d > 0.0)) return 0.0;
  // GJK can miss a shallow overlap and report a tiny positive distance.
  if (d < kShallowOverlap && s.collide()) return 0.0;
  return d;
}

bool ProximityQuery::has_hulls() const { return static_cast<bool>(state_->bound_a); }

double ProximityQuery::hull_clearance(const Placement& a, const Placement& b) {
  State& s = *state_;
  if (!s.bound_a) return clearance(a, b);
  ++distance_queries_;
  ++hull_queries_;
  s.bound_a->setTransform(a * s.body_a.impl().geometry_in_body);
  s.bound_a->computeAABB();
  s.bound_b->setTransform(b * s.body_b.impl().geometry_in_body);
  s.bound_b->computeAABB();
  s.distance_result.clear();
  fcl::distance(s.bound_a.get(), s.bound_b.get(), s.distance_request, s.distance_result);
  const double d = s.distance_result.min_distance;
  return d > kShallowOverlap ? d : 0.0;
}

double ProximityQuery::clearance_bound(const Placement& a, const Placement& b) {
  if (!state_->bound_a) return clearance(a, b);
  double d = hull_clearance(a, b);
  if (d > 0.0) {
    // FCL 0.7's GJK sometimes ends far from the true distance between two convex bodies (found
    // by the independent check: a box against a box mesh's hull, 0.118 m for 0.004 m). A bound
    // must never be too large, so ask again with the objects swapped (GJK then starts from
    // another direction) and keep the smaller answer.
    State& s = *state_;
    ++distance_queries_;
    s.distance_result.clear();
    fcl::distance(s.bound_b.get(), s.bound_a.get(), s.distance_request, s.distance_result);
    const double swapped = s.distance_result.min_distance;
    d = std::min(d, swapped > kShallowOverlap ? swapped : 0.0);
  }
  return d > 0.0 ? d : clearance(a, b);
}

bool ProximityQuery::overlaps(const Placement& a, const Placement& b) {
  ++collision_queries_;
  State& s = *state_;
  if (s.witness_holds(a, b)) {
    ++witness_overlaps_;
    return true;
  }
  s.place(a, b);
  return s.collide();
}

}  // namespace collmap::shapes
