// SPDX-License-Identifier: MIT
#pragma once

// Points, segments and rings in the plane. A ring is a polygon's boundary as a vertex list, the
// last vertex joined to the first; an outer ring is counter-clockwise, a hole clockwise.

#include <collmap/core/types.hpp>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace collmap {

/// Distance from p to the segment [a, b] (to a when a == b), in the unit of the coordinates.
inline double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

/// Signed area of a ring: > 0 counter-clockwise, < 0 clockwise, 0 for fewer than 3 vertices.
inline double ring_area(const std::vector<Vec2>& r) {
  double a = 0.0;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
    a += r[j].x() * r[i].y() - r[j].y() * r[i].x();
  }
  return 0.5 * a;
}

/// True when p crosses the ring's edges an odd number of times on its way to x = +inf. When
/// on_boundary is given, it is set to true if p lies within 1e-12 of an edge (and left alone
/// otherwise).
inline bool ring_contains(const std::vector<Vec2>& r, const Vec2& p, bool* on_boundary = nullptr) {
  bool inside = false;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
    const Vec2& a = r[i];
    const Vec2& b = r[j];
    if (on_boundary != nullptr && segment_distance(p, a, b) <= 1e-12) *on_boundary = true;
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

/// Area of an outer ring less its holes (the holes clockwise, so their areas are negative).
inline double holed_area(const std::vector<Vec2>& outer,
                         const std::vector<std::vector<Vec2>>& holes) {
  double a = ring_area(outer);
  for (const std::vector<Vec2>& h : holes) a += ring_area(h);
  return a;
}

/// True when p lies in the closed polygon with holes: inside the outer ring or on it, and not
/// strictly inside a hole (a hole's boundary belongs to the polygon).
inline bool holed_contains(const std::vector<Vec2>& outer,
                           const std::vector<std::vector<Vec2>>& holes, const Vec2& p) {
  bool boundary = false;
  if (!ring_contains(outer, p, &boundary)) return boundary;
  for (const std::vector<Vec2>& h : holes) {
    bool hole_boundary = false;
    if (ring_contains(h, p, &hole_boundary) && !hole_boundary) return false;
    if (hole_boundary) return true;
  }
  return true;
}

}  // namespace collmap
