// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/paths/path.hpp>

namespace collmap::paths {

/// A circular arc in the plane z = center.z(): point(lambda) = center + radius (cos a, sin a, 0)
/// with a = start_angle + lambda (end_angle - start_angle), angles in rad measured from +x.
/// Counter-clockwise when end_angle > start_angle, clockwise otherwise; a sweep of more than
/// 2 pi winds more than once. lambda is proportional to angle and to arc length (s = lambda L).
class ArcPath final : public Path {
 public:
  /// center in m, radius in m (> 0), angles in rad. Throws InvalidInput when a value is not
  /// finite, radius <= 0, or start_angle == end_angle (zero length).
  ArcPath(const Vec3& center, double radius, double start_angle, double end_angle);

  /// radius * |end_angle - start_angle|, m.
  double length() const override { return length_; }
  /// Point at lambda in [0, 1] (clamped), m.
  Vec3 point(double lambda) const override;
  /// Unit tangent in the direction of travel (counter-clockwise or clockwise).
  Vec3 tangent(double lambda) const override;
  /// lambda = s / length(), s in m (clamped to [0, length()]).
  double lambda_at(double s) const override;
  /// s = lambda * length(), m (lambda clamped to [0, 1]).
  double s_at(double lambda) const override;

  /// The arc's height, center.z, m.
  std::pair<double, double> height_bounds() const override { return {center_.z(), center_.z()}; }

  /// Center, m.
  const Vec3& center() const { return center_; }
  /// Radius, m.
  double radius() const { return radius_; }
  /// Angle of the start point, rad.
  double start_angle() const { return start_angle_; }
  /// Angle of the end point, rad.
  double end_angle() const { return end_angle_; }
  /// end_angle() - start_angle(), rad (> 0 counter-clockwise).
  double sweep() const { return sweep_; }

 private:
  double angle(double lambda) const;

  Vec3 center_;
  double radius_, start_angle_, end_angle_, sweep_, length_;
};

}  // namespace collmap::paths
