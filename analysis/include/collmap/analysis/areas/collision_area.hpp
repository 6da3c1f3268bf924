// SPDX-License-Identifier: MIT
// analysis/areas: exact plane geometry (CGAL): collision areas, mesh footprints, region outlines.
#pragma once

#include <collmap/analysis/pair/robot.hpp>
#include <collmap/core/time_grid.hpp>
#include <collmap/core/types.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace collmap::analysis {

/// A polygon with holes in the translation plane (m): outer ring counter-clockwise, holes
/// clockwise, each ring without its closing vertex repeated.
struct AreaPolygon {
  std::vector<Vec2> outer;               //!< counter-clockwise, m
  std::vector<std::vector<Vec2>> holes;  //!< clockwise, m

  /// Area of the outer ring minus the holes, m^2.
  double size() const;
  /// True when p lies in the closed polygon (on the outer ring or inside it and not strictly
  /// inside a hole).
  bool contains(const Vec2& p) const;
};

/// Which robot reaches the crossing of the paths first when the low robot's path is translated
/// by a delta of a non-collision area.
enum class PassOrder {
  High,       //!< the high robot passes first (the paper's area below the TLVSTC)
  Low,        //!< the low robot passes first
  Undecided,  //!< the paths never cross at an angle near that delta (parallel motion)
};

/// "high", "low" or "undecided".
const char* to_string(PassOrder order);

/// A connected non-collision area (a component of the window minus A).
struct FreeArea {
  AreaPolygon polygon;               //!< the component, m
  PassOrder passes_first = PassOrder::Undecided;  //!< its label (see compute_collision_area)
  Vec2 sample = Vec2::Zero();        //!< a delta strictly inside the component, m
};

/// How the footprints of non-round bodies are modelled.
enum class FootprintModel {
  /// Body::footprint_hull(): contains the body's projection; A is conservative (not within the
  /// tolerance) for a mesh whose outline is not convex. Faster (one convex piece per body).
  ConvexHull,
  /// The union of the mesh's projected triangles (holes no partner fits into filled), simplified
  /// outwards within area_tolerance / 16 and cut into convex pieces: A within the tolerance also
  /// for non-convex outlines (the default).
  MeshProjection,
};

/// Options of compute_collision_area.
struct AreaOptions {
  /// m, > 0: the polygons contain A and every point of them is within this of A.
  double area_tolerance = 1e-3;
  FootprintModel footprint = FootprintModel::MeshProjection;  //!< model of non-round footprints
  /// [xmin, ymin, xmax, ymax] (m) of the non-collision areas; default A's bounding box grown by
  /// 1 m on every side.
  std::optional<std::array<double, 4>> window;
  bool free_areas = true;  //!< also compute the non-collision areas
};

/// Whether an area could be computed.
enum class AreaStatus {
  Computed,   //!< collision (possibly empty) and free areas are set
  NotPlanar,  //!< a robot's path leaves its plane (z varies): no polygons, see reason
};

/// The collision area A = { delta in R^2 : the low robot's path translated by delta (xy, its
/// timing unchanged) collides with the high robot at some servo sample } and its complement, in
/// the translation plane (the low robot starts at its start + delta).
struct CollisionArea {
  AreaStatus status = AreaStatus::Computed;  //!< Computed or NotPlanar
  std::string reason;                        //!< why nothing was computed
  double tolerance = 1e-3;                   //!< the area_tolerance used, m
  std::array<double, 4> window{};            //!< [xmin, ymin, xmax, ymax] of `free`, m
  std::vector<AreaPolygon> collision;        //!< components of A (outer approximation), m
  std::vector<FreeArea> free;                //!< components of window minus A, labelled
  std::size_t sums = 0;  //!< convex Minkowski sums joined (after merging samples)

  /// True when delta lies in the closed collision polygons.
  bool contains(const Vec2& delta) const;
  /// Sum of the collision polygons' sizes, m^2.
  double collision_size() const;
  /// Sum of the free polygons' sizes, m^2.
  double free_size() const;
  /// Smallest d >= 0 with d * direction outside the collision polygons (d = 0 when the origin is
  /// outside; otherwise the exit point on the boundary plus 1e-9 m). direction must be a unit
  /// vector; nullopt when the exit lies beyond max_distance (m).
  std::optional<double> ray_exit(const Vec2& direction, double max_distance) const;
  /// The shortest delta outside the interior of A: zero when the origin is outside the collision
  /// polygons, else the nearest point of their boundary (plus 1e-9 m outwards).
  Vec2 nearest_free() const;
};

/// Most vertices of the polygon that replaces a round footprint (a circle of the two bodies'
/// summed radius) within area_tolerance / 2: finer tolerances are refused (InvalidInput).
constexpr std::size_t kMaxRoundVertices = 8192;

/// Vertices of the regular polygon circumscribing a circle of this radius (m) within
/// area_tolerance / 2 of it (m, both > 0).
std::size_t round_footprint_vertices(double radius, double area_tolerance);

/// The smallest area tolerance (m) for which a circle of this radius (m) needs at most
/// kMaxRoundVertices vertices.
double finest_area_tolerance(double radius);

/// Computes the collision area of the pair (high, low) on grid, with the static obstacles the low
/// robot must also avoid, exactly with CGAL up to options.area_tolerance. For each sample t_k
/// whose height ranges meet,
///   A_k = F_H(t_k) (+) (-F_L(t_k)) = { delta : F_L(t_k) + delta meets F_H(t_k) },
/// F the footprints placed at the robots' poses, and for each obstacle O whose height range meets
/// the low body's, A_O,k = F_O (+) (-F_L(t_k)) (the low robot hitting O; time-invariant except
/// for the low robot's heading, taken at every distinct low pose); A = union of all of them, so
/// A = { delta : the low robot translated by delta overlaps the high robot or an obstacle at some
/// sample } for planar footprints. Round bodies (discs, cylinders, spheres, capsules) are
/// circles, replaced by circumscribed regular polygons at most area_tolerance / 2 from them;
/// other bodies use options.footprint. Without circles, the sum of the two bodies M is formed
/// once per run of samples (grown by the reach of the headings' turning over the run) and swept
/// along it: the parts of M whose chords along the run are at least one sample step long as one
/// convex sum each, the thin rest (where A is notched between the samples) at every sample,
/// unless a bound of its notches stays within the tolerance left. With circles, runs of samples
/// are replaced by the hull of their sums while a bound of its excess over their union (the
/// sample gaps, the boundary's turning within a gap, the rotation of turning footprints) stays
/// within what the circles and mesh simplifications leave of area_tolerance. The footprint model
/// is planar: the result is exact for upright prisms and contains A for other bodies.
/// The non-collision areas are the components of window minus A, cut along the two rays that
/// extend the curve c(t) = p_H(t) - p_L(t) beyond its ends (so that the areas on either side of
/// A's band stay apart). Label rule: from a delta inside the component, take the nearest segment
/// [c_a, c_b] of that curve over which both robots move at an angle (|sin| >= 0.05); the low
/// robot passes first when delta lies on the side of the segment's direction c_b - c_a that u_L +
/// u_H points to (u the robots' unit displacements over the segment): shifting the low path
/// along u_H moves the crossing to where the high robot arrives later, shifting along u_L puts
/// the low robot ahead. Undecided when no such segment exists.
/// Returns status NotPlanar (and no polygons) when a robot's z varies over the samples. Throws
/// InvalidInput for area_tolerance <= 0 or not finite, or finer than finest_area_tolerance of the
/// pair's round footprints (or a round obstacle's with the low robot's), or a window with
/// xmin >= xmax or ymin >= ymax.
CollisionArea compute_collision_area(const Robot& high, const Robot& low,
                                     const std::vector<Obstacle>& obstacles, const TimeGrid& grid,
                                     const AreaOptions& options = {});

/// The collision area of the pair (high, low) without static obstacles.
CollisionArea compute_collision_area(const Robot& high, const Robot& low, const TimeGrid& grid,
                                     const AreaOptions& options = {});

}  // namespace collmap::analysis
