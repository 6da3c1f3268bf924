// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/paths/path.hpp>

#include <memory>
#include <vector>

namespace collmap::paths {

namespace internal {
class CubicChain;
}  // namespace internal

/// The centripetal Catmull-Rom spline (knot spacing |p_{i+1} - p_i|^(1/2)) through points
/// p_0 .. p_n (m), consecutive duplicates skipped (points within 1e-12 of the chord length of the
/// previous one; the last point is always kept). The ends use mirrored phantom points
/// (p_-1 = 2 p_0 - p_1, p_{n+1} = 2 p_n - p_{n-1}), so two points give the straight segment.
///
/// Parameterization: lambda in [0, 1] is split over the segments in proportion to their chord
/// lengths |p_{i+1} - p_i| (segment i covers [c_i / C, c_{i+1} / C], c_i the chord length up to
/// p_i, C the total), and within a segment it is linear in the spline's own centripetal knot
/// parameter. The curve passes p_i at lambda = point_lambdas()[i]. Chord proportions keep lambda
/// close to s / length() on gently curved paths while keeping every segment a polynomial in lambda.
/// Arc length is tabulated by adaptive Gauss-Legendre quadrature; s_at() and lambda_at() agree
/// with the exact arc length to about 1e-14 of length() (well within 1e-9).
class SplinePath final : public Path {
 public:
  /// points: at least 2, finite, m. Throws InvalidInput when there are fewer than 2 points, a
  /// coordinate is not finite, or all points coincide (zero length).
  explicit SplinePath(const std::vector<Vec3>& points);

  /// Arc length, m.
  double length() const override;
  /// Point at lambda in [0, 1] (clamped), m.
  Vec3 point(double lambda) const override;
  /// Unit tangent in the direction of travel.
  Vec3 tangent(double lambda) const override;
  /// lambda at arc length s, m (clamped to [0, length()]).
  double lambda_at(double s) const override;
  /// Arc length from the first point to the point at lambda, m (lambda clamped to [0, 1]).
  double s_at(double lambda) const override;

  /// Their common height when all points share one (each segment is an affine combination of
  /// points), else the sampled bound of Path::height_bounds (the curve may climb past them), m.
  std::pair<double, double> height_bounds() const override {
    const double z = points_.front().z();
    for (const Vec3& p : points_) {
      if (p.z() != z) return Path::height_bounds();
    }
    return {z, z};
  }

  /// The interpolated points with consecutive duplicates removed, m.
  const std::vector<Vec3>& points() const { return points_; }
  /// lambda at which the curve passes each of points() (0 first, 1 last).
  const std::vector<double>& point_lambdas() const { return point_lambdas_; }

 private:
  std::vector<Vec3> points_;
  std::vector<double> point_lambdas_;
  std::shared_ptr<const internal::CubicChain> chain_;
};

}  // namespace collmap::paths
