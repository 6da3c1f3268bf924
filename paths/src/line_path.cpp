// SPDX-License-Identifier: MIT
#include <collmap/paths/line_path.hpp>

#include <collmap/core/error.hpp>

#include <algorithm>

namespace collmap::paths {

LinePath::LinePath(const Vec3& a, const Vec3& b) : a_(a), b_(b) {
  if (!a.allFinite() || !b.allFinite()) throw InvalidInput("line path: points must be finite");
  length_ = (b - a).norm();
  if (!(length_ > 0.0)) throw InvalidInput("line path: start and end coincide (zero length)");
  direction_ = (b - a) / length_;
}

Vec3 LinePath::point(double lambda) const {
  return a_ + std::clamp(lambda, 0.0, 1.0) * (b_ - a_);
}

Vec3 LinePath::tangent(double) const { return direction_; }

double LinePath::lambda_at(double s) const { return std::clamp(s / length_, 0.0, 1.0); }

double LinePath::s_at(double lambda) const { return std::clamp(lambda, 0.0, 1.0) * length_; }

}  // namespace collmap::paths
