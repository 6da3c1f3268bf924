// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/shapes/body.hpp>

#include <memory>

namespace collmap::shapes {

/// Distance and overlap queries between two bodies, through FCL. One object per pair and per
/// thread (not thread-safe: it keeps FCL request/result state and counters).
///
/// FCL 0.7 limits and what collmap does about them: a mesh-mesh distance is 0 once the surfaces
/// touch (there is no penetration depth), so clearance() returns 0 for any overlap; a body fully
/// inside a mesh is not seen by a surface-mesh query, so a mesh body may be given a convex-hull
/// collision model (see Body); signed distance is not used (it is slow or unreliable in FCL 0.7).
class ProximityQuery {
 public:
  /// Both bodies are kept by value (their FCL objects are shared, not copied).
  ProximityQuery(Body a, Body b);
  ~ProximityQuery();
  ProximityQuery(ProximityQuery&&) noexcept;
  ProximityQuery& operator=(ProximityQuery&&) noexcept;

  /// Distance between the bodies at these placements, m: > 0 when apart, 0 when they touch or
  /// overlap. Counts one distance query.
  double clearance(const Placement& a, const Placement& b);
  /// True when the bodies touch or overlap. Counts one collision query.
  bool overlaps(const Placement& a, const Placement& b);

  /// Distance queries made so far.
  long distance_queries() const { return distance_queries_; }
  /// Collision queries made so far.
  long collision_queries() const { return collision_queries_; }

 private:
  struct State;
  std::unique_ptr<State> state_;
  long distance_queries_ = 0;
  long collision_queries_ = 0;
};

}  // namespace collmap::shapes
