// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/paths/path.hpp>

#include <array>
#include <memory>

namespace collmap::paths {

namespace internal {
class CubicChain;
}  // namespace internal

/// The cubic Bezier curve with control points p0 .. p3 (m), from p0 to p3; lambda is the curve
/// parameter: point(lambda) = sum_i B_i,3(lambda) p_i. Arc length is tabulated once at
/// construction by adaptive Gauss-Legendre quadrature; s_at() and lambda_at() agree with the
/// exact arc length to about 1e-14 of length() (well within 1e-9). Queries allocate nothing.
class BezierPath final : public Path {
 public:
  /// Control points in m. Throws InvalidInput when a coordinate is not finite or all four points
  /// coincide (zero length).
  BezierPath(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3);

  /// Arc length, m.
  double length() const override;
  /// Point at lambda in [0, 1] (clamped), m.
  Vec3 point(double lambda) const override;
  /// Unit tangent in the direction of travel. Where the derivative vanishes (coincident control
  /// points, a cusp), the direction of the first non-vanishing higher derivative.
  Vec3 tangent(double lambda) const override;
  /// Curve parameter at arc length s, m (clamped to [0, length()]).
  double lambda_at(double s) const override;
  /// Arc length from p0 to the point at lambda, m (lambda clamped to [0, 1]).
  double s_at(double lambda) const override;

  /// The control points' heights, m (the curve lies in their convex hull).
  std::pair<double, double> height_bounds() const override {
    double lo = control_[0].z(), hi = lo;
    for (const Vec3& p : control_) {
      lo = std::min(lo, p.z());
      hi = std::max(hi, p.z());
    }
    return {lo, hi};
  }

  /// The control points p0 .. p3, m.
  const std::array<Vec3, 4>& control_points() const { return control_; }

 private:
  std::array<Vec3, 4> control_;
  std::shared_ptr<const internal::CubicChain> chain_;
};

}  // namespace collmap::paths
