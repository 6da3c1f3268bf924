// SPDX-License-Identifier: MIT
// analysis/avoidance: delay, speed reduction, translations, disc translation-plane areas.
#pragma once

#include <collmap/core/types.hpp>

#include <optional>
#include <utility>
#include <vector>

namespace collmap::analysis {

/// The collision area of a disc pair in the translation plane: A = { delta in R^2 : the low
/// robot's path translated by delta collides }, which for discs is exactly the union over
/// samples of the discs of radius r_high + r_low around c_k = p_high(t_k) - p_low(t_k) (xy),
/// over the samples whose height ranges meet.
///
/// Static obstacles join it as rounded convex polygons: a disc of radius r on a path segment
/// [a, b] touches an upright convex prism Q (heights meeting) for some point of the segment
/// exactly when its translation lies in hull((Q - a) u (Q - b)) (+) disc(r), the Minkowski sum
/// of Q with the reflected segment and the disc — the same continuous-in-s test the region's
/// obstacle intervals make.
class DiscCollisionArea {
 public:
  /// A convex polygon (counter-clockwise vertices; one vertex is a point, two a segment) grown by
  /// a radius: { p : distance(p, polygon) <= radius }.
  struct RoundedPolygon {
    std::vector<Vec2> vertices;  //!< m, counter-clockwise, convex
    double radius = 0.0;         //!< m, > 0
  };

  /// centers: the c_k (m); radius: r_high + r_low (m, > 0); pieces: further parts of A (each
  /// radius > 0, at least one vertex).
  DiscCollisionArea(std::vector<Vec2> centers, double radius, std::vector<RoundedPolygon> pieces = {});

  /// Signed gap from p to a rounded polygon (m): distance to the polygon minus its radius.
  static double gap(const Vec2& p, const RoundedPolygon& piece);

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
  /// The rounded polygons, m.
  const std::vector<RoundedPolygon>& pieces() const { return pieces_; }

 private:
  bool strictly_inside_any(const Vec2& p, double slack) const;
  template <class F>
  void for_each_near(const Vec2& p, double reach, F&& f) const;

  std::vector<Vec2> centers_;
  double radius_;
  std::vector<RoundedPolygon> pieces_;
  std::vector<std::pair<Vec2, double>> piece_bounds_;  // a circle around each piece
  double cell_;
  Vec2 origin_;
  long nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::size_t>> cells_;
};

}  // namespace collmap::analysis
