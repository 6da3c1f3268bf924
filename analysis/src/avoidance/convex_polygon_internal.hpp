// SPDX-License-Identifier: MIT
// analysis/avoidance: delay, speed reduction, translations, disc translation-plane areas.
#pragma once

// Small convex polygons in the plane, for the reachable sets of the speed reduction. A polygon is
// a counter-clockwise vertex list; 1 vertex is a point, 2 a segment.

#include <collmap/core/types.hpp>

#include <utility>
#include <vector>

namespace collmap::analysis::internal {

using Polygon = std::vector<Vec2>;

/// z-component of a x b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Convex hull (counter-clockwise, no collinear vertices) of points.
Polygon convex_hull(std::vector<Vec2> points);

/// (x, y) -> (x + y * dt, y) for every vertex.
void shear(Polygon& p, double dt);

/// p + { lambda g : lambda in [-1, 1] }.
Polygon minkowski_segment(const Polygon& p, const Vec2& g);

/// The part of p with n . x <= c.
Polygon clip(const Polygon& p, const Vec2& n, double c);

/// Removes repeated and collinear vertices (within a relative 1e-14).
void simplify(Polygon& p);

/// Drops vertices that lie within tol of the chord that replaces them (the polygon shrinks by at
/// most tol: the result is contained in p, and p in the result grown by tol). Returns the largest
/// distance of a dropped vertex from its chord.
double thin(Polygon& p, double tol);

/// Range [lo, hi] of u in [u_min, u_max] for which x0 + u w lies in p within distance tol;
/// returns false when it is empty.
bool segment_range(const Polygon& p, const Vec2& x0, const Vec2& w, double u_min, double u_max,
                   double tol, double& lo, double& hi);

/// True when x lies in p within distance tol.
bool contains(const Polygon& p, const Vec2& x, double tol);

/// Area (0 for points and segments).
double area(const Polygon& p);

}  // namespace collmap::analysis::internal
