// SPDX-License-Identifier: MIT
// analysis/areas: exact plane geometry (CGAL): collision areas, mesh footprints, region outlines.
#pragma once

#include <collmap/core/types.hpp>
#include <collmap/shapes/body.hpp>

#include <vector>

// The projected footprint of a mesh for the collision area (footprint_projection.cpp, CGAL kept
// there): the exact union of the projected triangles, simplified outwards, cut into few convex
// pieces.
namespace collmap::analysis::internal {

/// A planar region as rings with the region on their left: outer rings counter-clockwise, holes
/// clockwise, no closing vertex repeated, m. Rings do not cross each other.
using Rings = std::vector<std::vector<Vec2>>;

/// The union of the mesh's triangles projected on the xy plane (its outline), exact up to the
/// rounding of its vertices to double: the edges shared by neighbouring triangles cancel, the
/// remaining ones are arranged with exact constructions and the faces covered by a triangle kept.
Rings project_mesh(const shapes::TriangleMesh& mesh);

/// Drops every hole (clockwise ring) whose diameter is below width, and every ring inside such a
/// hole: a convex body of that minimal width never fits into the hole, so the Minkowski sum with
/// it does not change.
Rings fill_narrow_holes(const Rings& rings, double width);

/// Rings containing the region and within budget (m) of it: reflex and collinear vertices are
/// removed while the new edge stays within budget of the original boundary it replaces and no
/// ring is crossed. *used receives the largest distance actually introduced.
Rings simplify_outward(const Rings& rings, double budget, double* used);

/// When the region is one ring without holes and its convex hull lies within budget (m) of it,
/// the hull (counter-clockwise) and its distance in *used; otherwise empty.
std::vector<Vec2> hull_within(const Rings& rings, double budget, double* used);

/// Convex pieces (counter-clockwise) whose union is the region: a constrained triangulation whose
/// triangles are merged across diagonals while both ends stay convex (Hertel-Mehlhorn).
Rings convex_pieces(const Rings& rings);

/// Minimal width of the convex hull of points (distance between the closest pair of parallel
/// supporting lines), m; 0 for fewer than 3 points.
double minimal_width(const std::vector<Vec2>& points);

}  // namespace collmap::analysis::internal
