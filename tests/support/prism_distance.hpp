// SPDX-License-Identifier: MIT
#pragma once

// An independent distance oracle for upright convex prisms: a convex outline in the xy plane (a
// polygon, or a circle) extruded over a height interval, placed by a position and a yaw about z.
// The distance of two such prisms is sqrt(dxy^2 + dz^2), with dxy the distance of the outlines in
// the plane (0 when a separating-axis test finds them overlapping) and dz the gap of the height
// intervals: the two parts live in orthogonal subspaces. Nothing here calls FCL or collmap's
// shapes and analysis code.

#include <collmap/core/types.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace collmap::test_support {

/// An upright prism in the world: outline (polygon vertices counter-clockwise, or a circle of
/// `radius` about `centre` when `vertices` is empty) and heights z in [z0, z1], m.
struct Prism {
  std::vector<Vec2> vertices;  //!< world xy, counter-clockwise (empty: a circle)
  Vec2 centre = Vec2::Zero();  //!< circle centre, m
  double radius = 0.0;         //!< circle radius, m
  double z0 = 0.0;             //!< lowest point, m
  double z1 = 0.0;             //!< highest point, m
};

/// The prism of a body-frame outline (counter-clockwise, or a circle when `outline` is empty)
/// over body-frame heights [h0, h1], placed at `position` turned by `yaw` about z.
inline Prism place_prism(const std::vector<Vec2>& outline, double radius, double h0, double h1,
                         const Vec3& position, double yaw) {
  Prism p;
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (const Vec2& v : outline) {
    p.vertices.emplace_back(position.x() + c * v.x() - s * v.y(),
                            position.y() + s * v.x() + c * v.y());
  }
  p.centre = position.head<2>();
  p.radius = radius;
  p.z0 = position.z() + h0;
  p.z1 = position.z() + h1;
  return p;
}

/// Distance from point q to segment [a, b], m.
inline double point_segment_distance(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - q).norm();
}

/// True when q lies in the convex counter-clockwise polygon (its boundary counts).
inline bool polygon_holds(const std::vector<Vec2>& poly, const Vec2& q) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 e = poly[(i + 1) % poly.size()] - poly[i];
    const Vec2 w = q - poly[i];
    if (e.x() * w.y() - e.y() * w.x() < 0.0) return false;
  }
  return true;
}

/// True when a separating-axis test (the edge normals of both) finds no gap between the convex
/// polygons.
inline bool polygons_overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  for (const std::vector<Vec2>* p : {&a, &b}) {
    for (std::size_t i = 0; i < p->size(); ++i) {
      const Vec2 e = (*p)[(i + 1) % p->size()] - (*p)[i];
      const Vec2 n(-e.y(), e.x());
      double amin = std::numeric_limits<double>::infinity(), amax = -amin;
      double bmin = amin, bmax = -amin;
      for (const Vec2& v : a) {
        amin = std::min(amin, n.dot(v));
        amax = std::max(amax, n.dot(v));
      }
      for (const Vec2& v : b) {
        bmin = std::min(bmin, n.dot(v));
        bmax = std::max(bmax, n.dot(v));
      }
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

/// Distance of the outlines in the plane, m (0 when they overlap).
inline double outline_distance(const Prism& a, const Prism& b) {
  const bool ca = a.vertices.empty(), cb = b.vertices.empty();
  if (ca && cb) return std::max(0.0, (a.centre - b.centre).norm() - a.radius - b.radius);
  if (ca || cb) {
    const Prism& circle = ca ? a : b;
    const Prism& poly = ca ? b : a;
    if (polygon_holds(poly.vertices, circle.centre)) return 0.0;
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < poly.vertices.size(); ++i) {
      d = std::min(d, point_segment_distance(circle.centre, poly.vertices[i],
                                             poly.vertices[(i + 1) % poly.vertices.size()]));
    }
    return std::max(0.0, d - circle.radius);
  }
  if (polygons_overlap(a.vertices, b.vertices)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 2; ++k) {
    const std::vector<Vec2>& p = k == 0 ? a.vertices : b.vertices;
    const std::vector<Vec2>& q = k == 0 ? b.vertices : a.vertices;
    for (const Vec2& v : p) {
      for (std::size_t i = 0; i < q.size(); ++i) {
        d = std::min(d, point_segment_distance(v, q[i], q[(i + 1) % q.size()]));
      }
    }
  }
  return d;
}

/// Distance of the prisms, m (0 when they overlap or touch).
inline double prism_distance(const Prism& a, const Prism& b) {
  const double dxy = outline_distance(a, b);
  const double dz = std::max({0.0, b.z0 - a.z1, a.z0 - b.z1});
  return std::hypot(dxy, dz);
}

}  // namespace collmap::test_support
