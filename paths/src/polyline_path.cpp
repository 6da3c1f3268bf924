// SPDX-License-Identifier: MIT
#include <collmap/paths/polyline_path.hpp>

#include <collmap/core/error.hpp>

#include <algorithm>
#include <string>

namespace collmap::paths {

PolylinePath::PolylinePath(const std::vector<Vec3>& points) {
  if (points.size() < 2) {
    throw InvalidInput("polyline path: needs at least 2 points, got " +
                       std::to_string(points.size()));
  }
  vertices_.reserve(points.size());
  for (const Vec3& p : points) {
    if (!p.allFinite()) throw InvalidInput("polyline path: points must be finite");
    if (vertices_.empty() || p != vertices_.back()) vertices_.push_back(p);
  }
  if (vertices_.size() < 2) {
    throw InvalidInput("polyline path: all points coincide (zero length)");
  }
  cumulative_.reserve(vertices_.size());
  directions_.reserve(vertices_.size() - 1);
  cumulative_.push_back(0.0);
  for (std::size_t i = 0; i + 1 < vertices_.size(); ++i) {
    const Vec3 d = vertices_[i + 1] - vertices_[i];
    const double l = d.norm();
    directions_.push_back(d / l);
    cumulative_.push_back(cumulative_.back() + l);
  }
}

std::size_t PolylinePath::segment_at(double s) const {
  // The segment whose start is the last vertex at or before s (the last segment at the goal).
  const auto first = cumulative_.begin() + 1;
  const auto last = cumulative_.end() - 1;
  return static_cast<std::size_t>(std::upper_bound(first, last, s) - first);
}

Vec3 PolylinePath::point(double lambda) const {
  const double s = s_at(lambda);
  const std::size_t i = segment_at(s);
  const double t =
      std::clamp((s - cumulative_[i]) / (cumulative_[i + 1] - cumulative_[i]), 0.0, 1.0);
  return (1.0 - t) * vertices_[i] + t * vertices_[i + 1];
}

Vec3 PolylinePath::tangent(double lambda) const { return directions_[segment_at(s_at(lambda))]; }

double PolylinePath::lambda_at(double s) const { return std::clamp(s / length(), 0.0, 1.0); }

double PolylinePath::s_at(double lambda) const {
  if (lambda >= 1.0) return length();
  return std::clamp(lambda, 0.0, 1.0) * length();
}

}  // namespace collmap::paths
