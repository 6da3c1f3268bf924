// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/types.hpp>

#include <optional>
#include <vector>

namespace collmap::analysis {

/// The collision area of a disc pair in the translation plane: A = { delta in R^2 : the low
/// robot's path translated by delta collides }, which for discs is exactly the union over
/// samples of the discs of radius r_high + r_low around c_k = p_high(t_k) - p_low(t_k) (xy),
/// over the samples whose height ranges meet.
class DiscCollisionArea {
 public:
  /// centers: the c_k (m); radius: r_high + r_low (m, > 0).
  DiscCollisionArea(std::vector<Vec2> centers, double radius);

  /// True when the low path translated by delta collides (touching counts).
  bool contains(const Vec2& delta) const;
  /// Smallest d >= 0 (plus a 1e-7 m margin when d > 0) such that d * direction is outside A;
  /// direction must be a unit vector. nullopt when the exit lies beyond max_distance (m).
  std::optional<double> ray_exit(const Vec2& direction, double max_distance) const;
  /// The shortest delta outside A (exact up to a 1e-7 m push off the boundary): the nearest
  /// point of the complement of the union of discs. Zero when the origin is outside A.
  Vec2 nearest_free() const;

  /// Disc centers, m.
  const std::vector<Vec2>& centers() const { return centers_; }
  /// Disc radius, m.
  double radius() const { return radius_; }

 private:
  bool strictly_inside_any(const Vec2& p, double slack) const;
  template <class F>
  void for_each_near(const Vec2& p, double reach, F&& f) const;

  std::vector<Vec2> centers_;
  double radius_;
  double cell_;
  Vec2 origin_;
  long nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::size_t>> cells_;
};

}  // namespace collmap::analysis
