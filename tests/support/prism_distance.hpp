// SPDX-License-Identifier: MIT
#pragma once

// The exact distance of two upright convex prisms (support/prism_oracle.hpp's Prism: a convex
// outline in the xy plane, or a circle, extruded over a height range). It is sqrt(dxy^2 + dz^2),
// with dxy the distance of the outlines in the plane (0 when separating axes find them
// overlapping or touching) and dz the gap of the height ranges: the two parts live in orthogonal
// subspaces. Nothing here calls FCL or collmap's shapes and analysis code.

#include "support/prism_oracle.hpp"

#include <collmap/core/types.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace collmap::test_support {

/// Distance from point q to segment [a, b], m.
inline double point_segment_distance(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - q).norm();
}

/// Distance of the outlines in the plane, m (0 when they overlap or touch).
inline double outline_distance(const Prism& a, const Prism& b) {
  if (signed_overlap_xy(a, b) >= 0.0) return 0.0;
  if (a.outline.empty() && b.outline.empty()) {
    return (a.centre - b.centre).norm() - a.radius - b.radius;
  }
  // Apart: the nearest points lie on the boundaries, a vertex of one against an edge of the
  // other (or a circle's centre against the polygon's edges, less its radius).
  auto nearest_edge = [](const Vec2& q, const std::vector<Vec2>& poly) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      d = std::min(d, point_segment_distance(q, poly[i], poly[(i + 1) % poly.size()]));
    }
    return d;
  };
  if (a.outline.empty() || b.outline.empty()) {
    const Prism& circle = a.outline.empty() ? a : b;
    const Prism& poly = a.outline.empty() ? b : a;
    return nearest_edge(circle.centre, poly.outline) - circle.radius;
  }
  double d = std::numeric_limits<double>::infinity();
  for (const Vec2& v : a.outline) d = std::min(d, nearest_edge(v, b.outline));
  for (const Vec2& v : b.outline) d = std::min(d, nearest_edge(v, a.outline));
  return d;
}

/// Distance of the prisms, m (0 when they overlap or touch).
inline double prism_distance(const Prism& a, const Prism& b) {
  const double dxy = outline_distance(a, b);
  const double dz = std::max({0.0, b.z_lo - a.z_hi, a.z_lo - b.z_hi});
  return std::hypot(dxy, dz);
}

}  // namespace collmap::test_support
