// SPDX-License-Identifier: MIT
// analysis/areas: exact plane geometry (CGAL): collision areas, mesh footprints, region outlines.
#pragma once

#include <collmap/analysis/map/collision_box.hpp>
#include <collmap/analysis/map/collision_region.hpp>
#include <collmap/core/types.hpp>

#include <optional>
#include <vector>

namespace collmap::analysis {

/// A polygon with holes in the plane servo time t x traveled length s of a collision region:
/// points (t, s) with t in s and s in m. The outer ring is counter-clockwise (t to the right,
/// s up), holes clockwise, no vertex repeated. A ring of one vertex is a point and a ring of two
/// vertices a segment: zero-area parts of the region (see region_outline).
struct RegionPolygon {
  std::vector<Vec2> outer;               //!< (t s, s m), counter-clockwise
  std::vector<std::vector<Vec2>> holes;  //!< (t s, s m), clockwise

  /// Area of the outer ring minus the holes, s*m (0 for points and segments).
  double size() const;
  /// True when (t, s) lies in the closed polygon: inside or on the outer ring and not strictly
  /// inside a hole. Points within 1e-12 of a ring count as on it.
  bool contains(double t, double s) const;
};

/// The outline of a sampled collision region as polygons with holes (see region_outline).
struct RegionOutline {
  /// Disjoint up to touching boundaries: 2-D components first, then points and segments.
  std::vector<RegionPolygon> polygons;

  /// True when (t, s) lies in some closed polygon.
  bool contains(double t, double s) const;
  /// The bounding box of all vertices, read as the collision box: t_start / t_end the smallest /
  /// largest t, s_min / s_max the smallest / largest s; nullopt when there is no polygon. Equals
  /// collision_box(region) for the region the outline was made from.
  std::optional<CollisionBox> box() const;
};

/// The sampled region joined into its outline. For every pair of consecutive samples t_k,
/// t_{k+1} and every interval I of region(t_k) that meets (overlaps or touches) an interval J
/// of region(t_{k+1}), the quadrilateral (t_k, I.lo), (t_{k+1}, J.lo), (t_{k+1}, J.hi),
/// (t_k, I.hi) is part of the outline: the interval ends joined by straight edges, the region
/// taken as varying linearly between the samples. An interval that meets nothing at either
/// neighbouring sample is kept as the segment {t_k} x I (a point when I is a single value), and
/// a quadrilateral between two single values as a segment. The outline is the union of these
/// pieces (exact boolean union with CGAL; its vertices at servo times are the interval ends
/// themselves, the others are crossings of the joining edges rounded to double). So:
///  - at every servo time t_k the outline's slice is region(t_k): (t_k, s) lies in the outline
///    exactly when s lies in region(t_k) (up to the 1e-12 boundary tolerance of contains);
///  - where an interval splits into two, the gap between them opens at the crossing of the
///    joining edges, and where two merge it closes, so a split followed by a merge leaves a hole;
///  - between samples the outline is this linear interpolation, not the continuous-time region,
///    and the outline ends at the last sample (the region stays as it is after it);
///  - its box() is collision_box(region).
RegionOutline region_outline(const CollisionRegion& region);

}  // namespace collmap::analysis
