// SPDX-License-Identifier: MIT
// analysis/pair: a low robot against those above it: pair analysis and the choice of avoidance.
#pragma once

#include <collmap/analysis/certificate/certificate.hpp>
#include <collmap/analysis/map/collision_region.hpp>
#include <collmap/analysis/pair/analysis_options.hpp>
#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/regions/general_region.hpp>
#include <collmap/core/scenario.hpp>

#include <optional>
#include <string>
#include <vector>

namespace collmap::analysis {

/// What a low robot must avoid: robots of higher priority on the trajectories they follow
/// (Robot::trajectory(), so resolved timings count), static obstacles and a workspace boundary.
/// Pointers are not owned and must outlive the calls that use them.
struct Surroundings {
  std::vector<const Robot*> higher;              //!< robots of higher priority
  const std::vector<Obstacle>* obstacles = nullptr;  //!< static obstacles (may be null)
  std::optional<WorkspaceSpec> workspace;        //!< boundary its footprint must stay in
};

/// The low robot's collision region along `low_path` (its body and heading, the path may be a
/// moved copy of its own): the union over the higher robots of their regions (disc closed form
/// for disc pairs on piecewise-linear paths, the general builder otherwise) plus the obstacles'
/// time-invariant intervals. The grid must cover every higher robot's arrival.
CollisionRegion region_among(const Robot& low, const paths::Path& low_path,
                             const Surroundings& around, const TimeGrid& grid,
                             const AnalysisOptions& options = {}, RegionStats* stats = nullptr);

/// Continuous-time check of `motion` (the low robot's body and heading on any path and timing)
/// against every higher robot and obstacle, from t = 0 to the latest arrival, at `period`
/// steps subdivided where needed (tolerance and evaluation budget from `options`: the disc
/// values when every pair is a disc pair without obstacles, the FCL-query values otherwise).
/// look_first (s): where a nearby motion touched, looked at before anything else (see
/// certify_clearance; used with FCL queries only).
Certificate certify_among(const Robot& low, const paths::Trajectory& motion,
                          const Surroundings& around, double period,
                          const AnalysisOptions& options = {},
                          std::optional<double> look_first = std::nullopt);

/// Why the low robot's footprint, moved along `path` with its heading, leaves the workspace
/// (the first place found, in words with coordinates), or nullopt when it stays inside. Exact
/// for piecewise-linear paths with a fixed heading; other paths are checked every 5 mm of s
/// plus the footprint's extent times the heading change between checks.
std::optional<std::string> workspace_violation(const Robot& low, const paths::Path& path,
                                               const WorkspaceSpec& workspace);

}  // namespace collmap::analysis
