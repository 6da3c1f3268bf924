// SPDX-License-Identifier: MIT
#include <collmap/paths/arc_path.hpp>

#include <collmap/core/error.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace collmap::paths {

ArcPath::ArcPath(const Vec3& center, double radius, double start_angle, double end_angle)
    : center_(center),
      radius_(radius),
      start_angle_(start_angle),
      end_angle_(end_angle),
      sweep_(end_angle - start_angle),
      length_(0.0) {
  if (!center.allFinite() || !std::isfinite(radius) || !std::isfinite(start_angle) ||
      !std::isfinite(end_angle)) {
    throw InvalidInput("arc path: center, radius and angles must be finite");
  }
  if (!(radius > 0.0)) {
    throw InvalidInput("arc path: radius must be > 0 m, got " + std::to_string(radius));
  }
  length_ = radius * std::abs(sweep_);
  if (!(length_ > 0.0)) {
    throw InvalidInput("arc path: start and end angles coincide (zero length)");
  }
}

double ArcPath::angle(double lambda) const {
  if (lambda >= 1.0) return end_angle_;
  return start_angle_ + std::clamp(lambda, 0.0, 1.0) * sweep_;
}

Vec3 ArcPath::point(double lambda) const {
  const double a = angle(lambda);
  return center_ + Vec3(radius_ * std::cos(a), radius_ * std::sin(a), 0.0);
}

Vec3 ArcPath::tangent(double lambda) const {
  const double a = angle(lambda);
  const double direction = sweep_ > 0.0 ? 1.0 : -1.0;
  return Vec3(-direction * std::sin(a), direction * std::cos(a), 0.0);
}

double ArcPath::lambda_at(double s) const { return std::clamp(s / length_, 0.0, 1.0); }

double ArcPath::s_at(double lambda) const {
  if (lambda >= 1.0) return length_;
  return std::clamp(lambda, 0.0, 1.0) * length_;
}

}  // namespace collmap::paths
