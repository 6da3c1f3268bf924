// SPDX-License-Identifier: MIT
// analysis/areas: exact plane geometry (CGAL): collision areas, mesh footprints, region outlines.
#pragma once

// The exact union of simple polygons, for code that must not include CGAL itself. Defined in
// collision_area.cpp, the one translation unit that instantiates CGAL's boolean operations.

#include <collmap/core/types.hpp>

#include <vector>

namespace collmap::analysis::internal {

/// A polygon with holes: outer ring counter-clockwise, holes clockwise, no vertex repeated.
struct PolygonWithHoles {
  std::vector<Vec2> outer;               //!< counter-clockwise
  std::vector<std::vector<Vec2>> holes;  //!< clockwise
};

/// The union of the closed polygons, computed exactly (CGAL Epeck, Polygon_set_2) and rounded
/// to double. Each ring must be simple with at least 3 vertices, in either orientation.
std::vector<PolygonWithHoles> polygon_union(const std::vector<std::vector<Vec2>>& rings);

}  // namespace collmap::analysis::internal
