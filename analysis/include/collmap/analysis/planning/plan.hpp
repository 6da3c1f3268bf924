// SPDX-License-Identifier: MIT
// analysis/planning: many robots: resolution, prioritized plans, space-time checker and planner.
#pragma once

#include <collmap/analysis/planning/coordination.hpp>
#include <collmap/core/scenario.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace collmap::analysis {

/// Options of prioritized planning.
struct PlanOptions {
  AnalysisOptions analysis;  //!< region and certificate options
  /// Planner of last resort (may be empty); with jobs > 1 it is called from several threads
  /// at once and must allow that.
  Fallback fallback;
  /// Threads for resolution and the final check. Robots are resolved in parallel when the
  /// robots above them that are still being resolved cannot reach their swept boxes; the plan is
  /// the same, byte for byte, as with one thread.
  unsigned jobs = 1;
  double window = 1.0;       //!< s, time window of the broad phase's swept boxes
  /// Progress: robots resolved ("robots"), then pairs certified ("final check"); empty: none.
  ProgressCallback progress;
};

/// One robot's outcome in a prioritized plan.
struct PlannedRobot {
  std::string name;                  //!< the robot's name
  Resolution resolution;             //!< how its collisions were resolved
  std::vector<std::size_t> avoided;  //!< higher robots (indices) it was resolved against
};

/// The final check of a plan: every pair whose swept boxes meet in some time window, certified
/// in continuous time (certify_among on the two final trajectories).
struct PlanCertificate {
  std::size_t pairs_possible = 0;  //!< n (n - 1) / 2
  std::size_t pairs_checked = 0;   //!< pairs the broad phase kept
  std::size_t pairs_certified = 0; //!< of those, certified collision-free
  bool all_certified = false;      //!< every robot resolved and every kept pair certified
  /// m, smallest distance achieved over the kept, certified pairs (with paddings: each pair's
  /// certified margin plus its required clearance)
  double min_clearance = 0.0;
  /// m, smallest certified margin over a pair's required clearance (the sum of its robots'
  /// paddings); equal to min_clearance when no robot has a padding
  double min_margin = 0.0;
  /// "high/low" names of the pairs that were not certified.
  std::vector<std::string> failures;
};

/// A prioritized plan: robot by robot in priority order, each resolved against the higher ones
/// (with their resolved trajectories) that its swept boxes can meet, and the obstacles.
struct Plan {
  std::vector<PlannedRobot> robots;  //!< in priority order
  Scenario resolved;                 //!< the input with the resolved trajectories (a valid scenario)
  PlanCertificate certificate;       //!< the final pairwise check
  std::size_t broad_phase_pairs = 0; //!< (higher, lower) pairs resolution looked at
  /// Values accepted that look like a mistake ("file:line: key: ..."; see scenario_warnings).
  std::vector<std::string> warnings;
};

/// Plans the scenario. Robots keep their shape; a resolved robot gets a start delay, a servo
/// profile (speed reduction), a translated path or a planned path. Throws InvalidInput for bad
/// scenarios and for scenarios beyond the work budget (analysis_work_problem with no pairs,
/// before the work starts); a robot that cannot be resolved is a value
/// (resolution.resolved == false) and keeps its original trajectory.
Plan plan_scenario(const Scenario& scenario, const PlanOptions& options = {});

/// Axis-aligned xy box of the places a robot's footprint can cover while moving along `path`
/// (its body and heading): the path sampled at its vertices (or 257 points, grown by the
/// chord error bound) grown by the body's radius about z. [xmin, ymin, xmax, ymax], m.
std::array<double, 4> swept_box(const Robot& robot, const paths::Path& path);

}  // namespace collmap::analysis
