// SPDX-License-Identifier: MIT
#include <collmap/shapes/proximity_query.hpp>

#include "body_internal.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <mutex>
#include <utility>

namespace collmap::shapes {
namespace {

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
    distance_request.enable_signed_distance = false;
    distance_request.enable_nearest_points = false;
    collision_request.num_max_contacts = 1;
    collision_request.enable_contact = false;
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
  fcl::DistanceRequestd distance_request;
  fcl::DistanceResultd distance_result;
  fcl::CollisionRequestd collision_request;
  fcl::CollisionResultd collision_result;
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
  s.distance_result.clear();
  fcl::distance(s.object_a.get(), s.object_b.get(), s.distance_request, s.distance_result);
  // FCL reports -1 (or 0) for overlapping primitives and 0 for touching meshes; NaN never
  // counts as apart.
  const double d = s.distance_result.min_distance;
  return d > 0.0 ? d : 0.0;
}

bool ProximityQuery::overlaps(const Placement& a, const Placement& b) {
  ++collision_queries_;
  State& s = *state_;
  s.place(a, b);
  s.collision_result.clear();
  fcl::collide(s.object_a.get(), s.object_b.get(), s.collision_request, s.collision_result);
  return s.collision_result.isCollision();
}

}  // namespace collmap::shapes
