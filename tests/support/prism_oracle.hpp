// SPDX-License-Identifier: MIT
#pragma once

// An independent overlap oracle for upright convex prisms — discs, boxes and convex polygon
// prisms turned only about z, as collmap places robots — written out from the definitions with
// separating axes: two such bodies overlap exactly when their xy outlines overlap and their
// height ranges meet. Nothing here calls collmap's shapes or analysis code (no FCL).
//
// signed_overlap() returns one number with a sign that tells both what and how much:
//   > 0: the bodies overlap, and the value is their penetration depth (the shortest translation
//        that separates them). Along a unit axis u the translation that separates the
//        projections [alo, ahi] and [blo, bhi] is min(ahi - blo, bhi - alo); the depth is the
//        least of these over all directions, and for convex outlines that least is attained at
//        an edge normal of either outline (for a circle and a polygon: or at the axis from the
//        centre to the polygon's nearest vertex; for two circles: the axis between the centres).
//   < 0: the bodies are apart, and minus the value is a separation along one axis (xy or z): a
//        lower bound on their distance.
// Either way the sign cannot change while one body moves by less than |value| (each point of it
// moving at most that far), which lets a dense scan decide a whole stretch of samples from one
// evaluation without losing rigour.

#include <collmap/core/scenario.hpp>
#include <collmap/core/types.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace collmap::test_support {

/// An upright prism in some frame: a convex counter-clockwise xy outline, or a circle when
/// `outline` is empty, extruded over z in [z_lo, z_hi]. Metres.
struct Prism {
  std::vector<Vec2> outline;      //!< convex, counter-clockwise; empty for a circle
  Vec2 centre = Vec2::Zero();     //!< circle centre
  double radius = 0.0;            //!< circle radius
  double z_lo = 0.0, z_hi = 0.0;  //!< height range
};

/// The body of a disc, box or polygon spec in its own frame, as documented in shapes/body.hpp
/// (discs and boxes centred on the frame's z axis, everything standing on z = 0); nullopt for
/// other shapes.
inline std::optional<Prism> prism_of(const ShapeSpec& spec) {
  Prism p;
  switch (spec.type) {
    case ShapeSpec::Type::Disc:
      p.radius = spec.radius;
      p.z_hi = spec.height;
      return p;
    case ShapeSpec::Type::Box: {
      const double x = spec.size.x() / 2, y = spec.size.y() / 2;
      p.outline = {{-x, -y}, {x, -y}, {x, y}, {-x, y}};
      p.z_hi = spec.size.z();
      return p;
    }
    case ShapeSpec::Type::Polygon:
      p.outline = spec.points;
      p.z_hi = spec.height;
      return p;
    default:
      return std::nullopt;
  }
}

/// The prism with its frame at `origin` turned by `yaw` (rad) about z.
inline Prism placed(const Prism& local, const Vec3& origin, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  auto move = [&](const Vec2& q) {
    return Vec2(origin.x() + c * q.x() - s * q.y(), origin.y() + s * q.x() + c * q.y());
  };
  Prism out;
  out.outline.reserve(local.outline.size());
  for (const Vec2& q : local.outline) out.outline.push_back(move(q));
  out.centre = move(local.centre);
  out.radius = local.radius;
  out.z_lo = local.z_lo + origin.z();
  out.z_hi = local.z_hi + origin.z();
  return out;
}

/// Largest distance of a point of the prism from its frame's z axis (local prisms), m.
inline double reach_about_z(const Prism& local) {
  double r = local.centre.norm() + local.radius;
  for (const Vec2& q : local.outline) r = std::max(r, q.norm());
  return r;
}

/// Smallest extent of the prism along its frame's axes (x, y or height), m.
inline double thinnest_extent(const Prism& local) {
  double x = 2.0 * local.radius, y = 2.0 * local.radius;
  if (!local.outline.empty()) {
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const Vec2& q : local.outline) {
      x0 = std::min(x0, q.x());
      x1 = std::max(x1, q.x());
      y0 = std::min(y0, q.y());
      y1 = std::max(y1, q.y());
    }
    x = x1 - x0;
    y = y1 - y0;
  }
  return std::min({x, y, local.z_hi - local.z_lo});
}

namespace prism_detail {

/// [min, max] of the prism's xy outline projected on the unit axis u.
inline std::pair<double, double> project(const Prism& p, const Vec2& u) {
  if (p.outline.empty()) {
    const double c = p.centre.dot(u);
    return {c - p.radius, c + p.radius};
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec2& q : p.outline) {
    const double d = q.dot(u);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return {lo, hi};
}

/// How far b must move along u or -u for the projections [lo, hi] on u to separate (negative:
/// minus the gap between them).
inline double penetration(double alo, double ahi, double blo, double bhi) {
  return std::min(ahi - blo, bhi - alo);
}

/// penetration() of the two outlines projected on the unit axis u.
inline double overlap_along(const Prism& a, const Prism& b, const Vec2& u) {
  const auto [alo, ahi] = project(a, u);
  const auto [blo, bhi] = project(b, u);
  return penetration(alo, ahi, blo, bhi);
}

/// Unit outward normals of a counter-clockwise outline's edges.
inline void add_edge_normals(const Prism& p, std::vector<Vec2>& axes) {
  const std::size_t n = p.outline.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = p.outline[(i + 1) % n] - p.outline[i];
    const double len = e.norm();
    if (len > 0.0) axes.emplace_back(e.y() / len, -e.x() / len);
  }
}

/// The axis from a circle's centre to the nearest vertex of a polygon.
inline void add_centre_axis(const Prism& circle, const Prism& polygon, std::vector<Vec2>& axes) {
  double best = std::numeric_limits<double>::infinity();
  Vec2 axis = Vec2::Zero();
  for (const Vec2& q : polygon.outline) {
    const Vec2 d = q - circle.centre;
    if (d.norm() < best) {
      best = d.norm();
      axis = d;
    }
  }
  if (best > 0.0 && std::isfinite(best)) axes.push_back(axis / best);
}

}  // namespace prism_detail

/// Signed xy overlap of the two outlines (see the header comment), m.
inline double signed_overlap_xy(const Prism& a, const Prism& b) {
  using namespace prism_detail;
  if (a.outline.empty() && b.outline.empty()) {
    return a.radius + b.radius - (a.centre - b.centre).norm();
  }
  std::vector<Vec2> axes;
  axes.reserve(a.outline.size() + b.outline.size() + 1);
  add_edge_normals(a, axes);
  add_edge_normals(b, axes);
  if (a.outline.empty()) add_centre_axis(a, b, axes);
  if (b.outline.empty()) add_centre_axis(b, a, axes);
  double least = std::numeric_limits<double>::infinity();
  for (const Vec2& u : axes) least = std::min(least, overlap_along(a, b, u));
  return least;
}

/// Signed overlap of the two upright prisms in 3-D (see the header comment), m: the smaller of
/// the xy overlap and the overlap of the height ranges.
inline double signed_overlap(const Prism& a, const Prism& b) {
  const double z = prism_detail::penetration(a.z_lo, a.z_hi, b.z_lo, b.z_hi);
  if (z < 0.0) return z;  // apart in height: no need for the outlines
  return std::min(z, signed_overlap_xy(a, b));
}

}  // namespace collmap::test_support
