// SPDX-License-Identifier: MIT
// analysis/areas: exact plane geometry (CGAL): collision areas, mesh footprints, region outlines.
#pragma once

// Rings in the plane: a polygon's boundary as a vertex list, the last vertex joined to the first;
// an outer ring is counter-clockwise, a hole clockwise. Shared by the region outline, the
// collision area and the footprint projection.

#include <collmap/core/types.hpp>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace collmap::analysis::internal {

/// Signed area: > 0 counter-clockwise, < 0 clockwise, 0 for fewer than 3 vertices.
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
    if (on_boundary != nullptr) {
      const Vec2 ab = b - a;
      const double l2 = ab.squaredNorm();
      const double u = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
      if ((p - (a + u * ab)).norm() <= 1e-12) *on_boundary = true;
    }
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

}  // namespace collmap::analysis::internal
