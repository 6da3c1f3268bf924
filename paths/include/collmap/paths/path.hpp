// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/types.hpp>

#include <algorithm>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace collmap::paths {

/// A path in space parameterized by lambda in [0, 1] (lambda = 0 at the start, 1 at the goal),
/// with an arc-length parameterization s in [0, length()]. Lengths in metres. Implementations are
/// immutable and safe to share between threads. Arguments outside their range are clamped.
class Path {
 public:
  virtual ~Path() = default;

  /// Total arc length, m (> 0).
  virtual double length() const = 0;
  /// Point at parameter lambda in [0, 1].
  virtual Vec3 point(double lambda) const = 0;
  /// Unit tangent (direction of travel) at parameter lambda in [0, 1].
  virtual Vec3 tangent(double lambda) const = 0;
  /// Parameter lambda at arc length s in [0, length()].
  virtual double lambda_at(double s) const = 0;
  /// Arc length s at parameter lambda in [0, 1].
  virtual double s_at(double lambda) const = 0;
  /// When the path is made of straight segments: its vertices in order (>= 2); otherwise empty.
  /// Lets closed-form region builders treat the path segment by segment.
  virtual std::vector<Vec3> linear_vertices() const { return {}; }
  /// Heights of the path's points, m: {lo, hi} with lo <= z <= hi at every point. Exact for
  /// straight segments, arcs and splines whose points share one height; a Bezier curve gives its
  /// control points' range (the curve lies in their hull). The default, for curves that may
  /// climb past their points, takes 1025 points evenly spaced in s and widens their range by two
  /// spacings (|dz/ds| <= 1, with room for the arc-length table's error).
  virtual std::pair<double, double> height_bounds() const {
    const std::vector<Vec3> vertices = linear_vertices();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    if (!vertices.empty()) {
      for (const Vec3& v : vertices) {
        lo = std::min(lo, v.z());
        hi = std::max(hi, v.z());
      }
      return {lo, hi};
    }
    constexpr int kSamples = 1024;
    const double l = length();
    for (int i = 0; i <= kSamples; ++i) {
      const double z = point_at(l * i / kSamples).z();
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
    const double margin = 2.0 * l / kSamples;
    return {lo - margin, hi + margin};
  }

  /// Point at arc length s, m.
  Vec3 point_at(double s) const { return point(lambda_at(s)); }
  /// Unit tangent at arc length s.
  Vec3 tangent_at(double s) const { return tangent(lambda_at(s)); }
  /// First point.
  Vec3 start() const { return point(0.0); }
  /// Last point.
  Vec3 goal() const { return point(1.0); }
};

/// Shared handle to an immutable path.
using PathPtr = std::shared_ptr<const Path>;

}  // namespace collmap::paths
