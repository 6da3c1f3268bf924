// SPDX-License-Identifier: MIT
#include <collmap/paths/bezier_path.hpp>

#include <collmap/core/error.hpp>

#include "cubic_chain_internal.hpp"

namespace collmap::paths {

BezierPath::BezierPath(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3)
    : control_{p0, p1, p2, p3} {
  for (const Vec3& p : control_) {
    if (!p.allFinite()) throw InvalidInput("bezier path: control points must be finite");
  }
  if (p0 == p1 && p0 == p2 && p0 == p3) {
    // A cubic Bezier is constant exactly when its four control points are equal.
    throw InvalidInput("bezier path: all control points coincide (zero length)");
  }
  chain_ = std::make_shared<const internal::CubicChain>(
      std::vector<internal::CubicChain::Controls>{control_}, std::vector<double>{0.0, 1.0});
}

double BezierPath::length() const { return chain_->length(); }
Vec3 BezierPath::point(double lambda) const { return chain_->point(lambda); }
Vec3 BezierPath::tangent(double lambda) const { return chain_->tangent(lambda); }
double BezierPath::lambda_at(double s) const { return chain_->lambda_at(s); }
double BezierPath::s_at(double lambda) const { return chain_->s_at(lambda); }

}  // namespace collmap::paths
