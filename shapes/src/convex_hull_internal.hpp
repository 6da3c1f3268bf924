// SPDX-License-Identifier: MIT
// Convex hulls in the plane and in space, written for collmap (footprints, convex-hull collision
// models of meshes).
#pragma once

#include <collmap/shapes/body.hpp>

#include <vector>

namespace collmap::shapes::internal {

/// The convex hull of points in the plane: counter-clockwise, no repeated or collinear vertices,
/// starting at the lowest-x (then lowest-y) point. Fewer than 3 vertices when the points are all
/// on one line (1 when they coincide, none for no points).
std::vector<Vec2> convex_hull_2d(std::vector<Vec2> points);

/// The convex hull of points in space (quickhull): vertices that are input points, triangles
/// counter-clockwise seen from outside. Points within about 1e-10 of the extent of the points
/// from the hull may be left out of it. Empty when the points do not span a volume (fewer than
/// 4 points, or all within that tolerance of one plane).
TriangleMesh convex_hull_3d(const std::vector<Vec3>& points);

}  // namespace collmap::shapes::internal
