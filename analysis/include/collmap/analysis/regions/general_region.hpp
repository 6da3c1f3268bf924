// SPDX-License-Identifier: MIT
// analysis/regions: building collision regions: the disc closed form and the general builder.
#pragma once

#include <collmap/analysis/map/collision_region.hpp>
#include <collmap/paths/trajectory.hpp>
#include <collmap/shapes/body.hpp>

#include <vector>

namespace collmap::analysis {

/// Counters of a region build (deterministic for a given input).
struct RegionStats {
  long distance_queries = 0;   //!< FCL distance queries
  long collision_queries = 0;  //!< FCL boolean collision queries
  std::size_t samples = 0;     //!< servo samples solved
  std::vector<long> distance_queries_per_sample;  //!< distance queries of each sample solved
};

/// Options of the general region builder.
struct GeneralRegionOptions {
  double tolerance = 1e-6;      //!< m: every interval end lies within this of the true one
  /// m: where distances say nothing (inside an interval, where the convex hulls of meshes touch,
  /// or where bodies slide past each other closer than a sixteenth of the step) overlap is
  /// checked this often — at most a twentieth of the thinnest extent of the two bodies. A free
  /// gap or an overlap narrower than the step there may be missed.
  double interior_step = 5e-3;
  /// Threads that solve one region's samples (at least 1). The samples are solved in blocks of
  /// kRegionBlock, each from scratch, whatever the number of threads: the region, its stats and
  /// every answer drawn from it are the same for any value.
  unsigned jobs = 1;
};

/// Servo samples solved together by one thread of the general builder, reusing each other's
/// proofs and witnesses; a block starts from scratch.
constexpr std::size_t kRegionBlock = 32;

/// The largest GeneralRegionOptions::jobs accepted.
constexpr unsigned kMaxRegionJobs = 256;

/// A body moving along a path with a heading: where it is at each traveled length s.
struct PathBody {
  const paths::Path* path = nullptr;  //!< the path (not owned)
  paths::Heading heading;             //!< heading along it
  const shapes::Body* body = nullptr; //!< the body (not owned)
};

/// The collision region of any two bodies, from FCL distance queries: at every sample, all
/// intervals of s where the low body placed at s overlaps the high body, ends within
/// options.tolerance. Free stretches are proven by conservative advancement (a clearance d means
/// no contact within d / kappa of s, kappa bounding how fast the low body's points move per unit
/// s, turning included) and the proofs are reused at later samples, shrunk by how far the high
/// body can have moved; ends are found by bisection. `obstacles` holds time-invariant intervals
/// (from static obstacles) that are added to every sample. Throws InvalidInput for jobs outside
/// [1, kMaxRegionJobs].
CollisionRegion build_general_region(const paths::Trajectory& high, const shapes::Body& high_body,
                                     const PathBody& low, const TimeGrid& grid,
                                     const GeneralRegionOptions& options = {},
                                     RegionStats* stats = nullptr,
                                     const IntervalSet& obstacles = {});

/// The time-invariant intervals of s where the low body overlaps a static body at a placement.
IntervalSet static_overlap(const shapes::Body& body, const shapes::Placement& placement,
                           const PathBody& low, const GeneralRegionOptions& options = {},
                           RegionStats* stats = nullptr);

/// How fast the points of a body on a path move per unit traveled length (>= 1): 1 for a fixed
/// heading, 1 + r * curvature under tangent heading (curvature bounded by sampling the path's
/// tangents, with a 1.5 safety factor), r = the body's radius about z.
double point_speed_per_length(const paths::Path& path, const paths::Heading& heading,
                              const shapes::Body& body);

/// Heights of a path's points, m: lo <= z <= hi.
struct HeightRange {
  double lo = 0.0;  //!< m
  double hi = 0.0;  //!< m
};

/// The heights a path reaches: paths::Path::height_bounds().
HeightRange path_heights(const paths::Path& path);

/// The height of a body frame at a fixed placement, m, when the placement only turns it about z
/// (its points then keep their heights); nullopt for any other rotation.
std::optional<HeightRange> placement_heights(const shapes::Placement& placement);

/// The parts of two bodies that can touch while their frames keep to these heights and turn only
/// about z (as every collmap placement does): Body::in_z_band of each with the band the other
/// can reach, widened to whole millimetres (so that nearby ranges share parts). Overlap answers
/// of the parts are those of the bodies; nullopt when they can never touch.
std::optional<std::pair<shapes::Body, shapes::Body>> parts_that_can_touch(
    const shapes::Body& a, HeightRange a_heights, const shapes::Body& b, HeightRange b_heights);

/// Placement of a body on a path at traveled length s.
shapes::Placement placement_at(const paths::Path& path, const paths::Heading& heading, double s);

}  // namespace collmap::analysis
