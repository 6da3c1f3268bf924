// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/paths/path.hpp>

#include <vector>

namespace collmap::paths {

/// Straight segments through vertices v_0 .. v_n (m), parameterized by arc length:
/// lambda = s / length(). Consecutive duplicate points are skipped (exact equality).
class PolylinePath final : public Path {
 public:
  /// points: at least 2, finite, m. Throws InvalidInput when there are fewer than 2 points, a
  /// coordinate is not finite, or all points coincide (zero length).
  explicit PolylinePath(const std::vector<Vec3>& points);

  /// Total length, m: the sum of the segment lengths.
  double length() const override { return cumulative_.back(); }
  /// Point at lambda in [0, 1] (clamped), m.
  Vec3 point(double lambda) const override;
  /// Unit direction of the segment at lambda; at a vertex, the segment that starts there (the
  /// last segment at lambda = 1).
  Vec3 tangent(double lambda) const override;
  /// lambda = s / length(), s in m (clamped to [0, length()]).
  double lambda_at(double s) const override;
  /// s = lambda * length(), m (lambda clamped to [0, 1]).
  double s_at(double lambda) const override;
  /// The vertices with consecutive duplicates removed, m (>= 2).
  std::vector<Vec3> linear_vertices() const override { return vertices_; }

  /// The vertices with consecutive duplicates removed, m.
  const std::vector<Vec3>& vertices() const { return vertices_; }
  /// Arc length at each vertex, m (0 first, length() last).
  const std::vector<double>& vertex_lengths() const { return cumulative_; }

 private:
  std::size_t segment_at(double s) const;

  std::vector<Vec3> vertices_;
  std::vector<Vec3> directions_;    // unit direction of each segment
  std::vector<double> cumulative_;  // arc length at each vertex, m
};

}  // namespace collmap::paths
