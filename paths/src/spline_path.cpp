// SPDX-License-Identifier: MIT
#include <collmap/paths/spline_path.hpp>

#include <collmap/core/error.hpp>

#include "cubic_chain_internal.hpp"

#include <cmath>
#include <string>

namespace collmap::paths {
namespace {

/// Consecutive points closer than this fraction of the chord length are merged.
constexpr double kMergeDistance = 1e-12;

/// The centripetal Catmull-Rom segment from p1 to p2 (neighbours p0, p3) as a cubic Bezier in
/// its normalized knot parameter: the Hermite form with the Barry-Goldman end derivatives
///   m1 = (p1 - p0) / d01 - (p2 - p0) / (d01 + d12) + (p2 - p1) / d12   (and m2 alike),
/// knot spacings d_ij = |p_j - p_i|^(1/2), scaled by d12 to the unit parameter interval.
internal::CubicChain::Controls catmull_rom_segment(const Vec3& p0, const Vec3& p1, const Vec3& p2,
                                                   const Vec3& p3) {
  const double d01 = std::sqrt((p1 - p0).norm());
  const double d12 = std::sqrt((p2 - p1).norm());
  const double d23 = std::sqrt((p3 - p2).norm());
  const Vec3 m1 = (p1 - p0) / d01 - (p2 - p0) / (d01 + d12) + (p2 - p1) / d12;
  const Vec3 m2 = (p2 - p1) / d12 - (p3 - p1) / (d12 + d23) + (p3 - p2) / d23;
  return {p1, p1 + m1 * (d12 / 3.0), p2 - m2 * (d12 / 3.0), p2};
}

}  // namespace

SplinePath::SplinePath(const std::vector<Vec3>& points) {
  if (points.size() < 2) {
    throw InvalidInput("spline path: needs at least 2 points, got " +
                       std::to_string(points.size()));
  }
  double chord = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) throw InvalidInput("spline path: points must be finite");
    if (i > 0) chord += (points[i] - points[i - 1]).norm();
  }
  if (!(chord > 0.0)) throw InvalidInput("spline path: all points coincide (zero length)");
  // Points (nearly) on top of the previous one are skipped; the last point is always kept.
  const double merge = kMergeDistance * chord;
  points_.reserve(points.size());
  points_.push_back(points.front());
  for (std::size_t i = 1; i < points.size(); ++i) {
    if ((points[i] - points_.back()).norm() > merge) {
      points_.push_back(points[i]);
    } else if (i + 1 == points.size() && points_.size() > 1) {
      points_.back() = points[i];
    }
  }
  if (points_.size() < 2) points_.push_back(points.back());

  const std::size_t n = points_.size();
  // lambda at each point: chord length so far over the total chord length.
  point_lambdas_.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    point_lambdas_[i] = point_lambdas_[i - 1] + (points_[i] - points_[i - 1]).norm();
  }
  const double total = point_lambdas_.back();
  for (double& l : point_lambdas_) l /= total;
  point_lambdas_.back() = 1.0;

  const Vec3 before = 2.0 * points_[0] - points_[1];
  const Vec3 after = 2.0 * points_[n - 1] - points_[n - 2];
  std::vector<internal::CubicChain::Controls> segments;
  segments.reserve(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec3& p0 = i == 0 ? before : points_[i - 1];
    const Vec3& p3 = i + 2 == n ? after : points_[i + 2];
    segments.push_back(catmull_rom_segment(p0, points_[i], points_[i + 1], p3));
  }
  chain_ = std::make_shared<const internal::CubicChain>(segments, point_lambdas_);
}

double SplinePath::length() const { return chain_->length(); }
Vec3 SplinePath::point(double lambda) const { return chain_->point(lambda); }
Vec3 SplinePath::tangent(double lambda) const { return chain_->tangent(lambda); }
double SplinePath::lambda_at(double s) const { return chain_->lambda_at(s); }
double SplinePath::s_at(double lambda) const { return chain_->s_at(lambda); }

}  // namespace collmap::paths
