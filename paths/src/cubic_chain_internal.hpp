// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/types.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace collmap::paths::internal {

/// A chain of cubic Bezier segments joined end to end, parameterized by a global lambda in [0, 1]
/// (segment k covers [breaks[k], breaks[k + 1]], its own curve parameter u in [0, 1] linear in
/// lambda), with an arc-length table built once by adaptive 16-point Gauss-Legendre quadrature.
///
/// The table splits every segment into 32 or more intervals in u on which the quadrature error
/// estimate (one 16-point rule against the two halves) is below 1e-14 of the length, weighted by
/// the interval's share of lambda; each accepted interval is stored as its two halves with their
/// own 16-point values. s_at() adds one 16-point rule from the start of its table interval, so it
/// is continuous across intervals; lambda_at() starts from the inverse of a cubic Hermite model of
/// s(u) on the interval and polishes it by Newton steps on the exact quadrature, safeguarded by
/// bisection (speed can vanish at cusps). Both agree to about 1e-14 of the length.
///
/// Used by BezierPath (one segment) and SplinePath (one segment per pair of through-points).
/// Immutable after construction; queries allocate nothing and are safe to call concurrently.
class CubicChain {
 public:
  /// One cubic Bezier segment: control points, m.
  using Controls = std::array<Vec3, 4>;

  /// segments.size() >= 1, breaks.size() == segments.size() + 1, breaks strictly increasing from
  /// 0 to 1; no segment may be a single point. These are checked by the callers (debug asserts).
  CubicChain(const std::vector<Controls>& segments, const std::vector<double>& breaks);

  /// Arc length, m.
  double length() const { return s_.back(); }
  /// Point at lambda (clamped to [0, 1]), m.
  Vec3 point(double lambda) const;
  /// Unit direction of travel at lambda; where the first derivative vanishes, the direction of the
  /// first non-vanishing higher derivative (signed as the limit from the side of travel).
  Vec3 tangent(double lambda) const;
  /// Arc length at lambda (clamped), m.
  double s_at(double lambda) const;
  /// Lambda at arc length s (clamped to [0, length()]).
  double lambda_at(double s) const;
  /// Number of intervals of the arc-length table (for diagnostics and tests).
  std::size_t table_size() const { return intervals_.size(); }

 private:
  struct Segment {
    Controls b;              // control points
    std::array<Vec3, 3> d;   // control points of the derivative (a quadratic Bezier)
    double lambda0 = 0.0;    // lambda at u = 0
    double lambda1 = 1.0;    // lambda at u = 1
    double inv_width = 1.0;  // du / dlambda
    double d_scale = 0.0;    // size of the derivative's control points, m
  };
  struct Interval {
    double u_a = 0.0, u_b = 0.0;  // range of the segment parameter
    double du_dlambda = 0.0;      // u_b - u_a over the interval's lambda width
    double dlambda_du = 0.0;      // inverse of du_dlambda
    double v_a = 0.0, v_b = 0.0;  // speed |dc/du| at u_a and u_b, m
    std::uint32_t segment = 0;    // index into segments_
  };

  std::size_t segment_index(double lambda) const;
  std::size_t interval_by_lambda(double lambda) const;
  std::size_t interval_by_length(double s) const;
  double speed(const Segment& seg, double u) const;
  double integrate(const Segment& seg, double u_a, double u_b) const;
  // Bisects [u_a, u_b] of segment k until the error estimate is below max(tol_per_u * width,
  // abs_floor) (m), then appends its two halves to the table.
  void refine(std::uint32_t k, double u_a, double u_b, double coarse, double tol_per_u,
              double abs_floor, int depth);

  std::vector<Segment> segments_;
  std::vector<double> breaks_;  // lambda at each segment start, then 1
  std::vector<double> lambda_;  // lambda at each table knot (intervals_.size() + 1 values)
  std::vector<double> s_;       // arc length at each table knot, m
  std::vector<Interval> intervals_;
  double newton_tol_ = 0.0;  // accepted error in s of lambda_at's root, m
};

}  // namespace collmap::paths::internal
