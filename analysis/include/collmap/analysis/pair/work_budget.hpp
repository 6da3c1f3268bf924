// SPDX-License-Identifier: MIT
// analysis/pair: a low robot against those above it: pair analysis and the choice of avoidance.
#pragma once

#include <collmap/analysis/pair/robot.hpp>
#include <collmap/core/scenario.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace collmap::analysis {

/// How much work one analysis may take, set by what fits this kind of machine (2 cores, 2 GB for
/// one command, about a minute): an analysis holds every robot's pose and every pair's region,
/// TLVSTC and speed profile at every servo sample, and writes them to its report (~300-600 bytes
/// per sample and row, report included; ~30 us of work per sample and row). A pair checked by FCL
/// queries costs ~25 times a disc pair per sample (its region, and certificates that evaluate the
/// clearance at every sample), more with obstacles and meshes; the region builders visit every
/// piece of the low robot's path near the high robot at every sample. Inputs beyond the budget
/// are refused before the work starts (InvalidInput naming the value to change); docs/limits.md
/// lists the limits.
struct WorkBudget {
  /// Servo samples x rows of one analysis (`analyze`, `areas`, `demo`, `study`) or plan: a row
  /// per robot, kDiscPairRows per disc pair (closed form, no obstacles), kQueryPairRows per other
  /// pair (times its pairs of parts when a body is composite, Body::part_count()) plus
  /// kObstacleRows per static obstacle and one per kTrianglesPerRow mesh triangles of its two
  /// bodies. A plan holds one pair at a time: 2 robots and its heaviest possible pair.
  static constexpr double kMaxSampleRows = 1.5e6;
  static constexpr double kDiscPairRows = 1.0;      //!< rows per sample of a disc pair
  static constexpr double kQueryPairRows = 25.0;    //!< rows per sample of any other pair
  static constexpr double kObstacleRows = 5.0;      //!< rows per sample of a pair per obstacle
  static constexpr double kTrianglesPerRow = 200.0;  //!< mesh triangles that add one row
  /// Servo samples x robots of a plan: the poses it writes (trajectories.csv, ~50 bytes each,
  /// written as they are formed: disk, not memory).
  static constexpr double kMaxTrajectoryRows = 1e8;
  /// Servo samples x pieces of the low robot's path, for one pair.
  static constexpr double kMaxPieceSamples = 2e7;
  /// Triangles of the distinct meshes of a scenario's robots together (~800 bytes each once
  /// built); meshes of the same file, scale and frame are loaded once and shared.
  static constexpr double kMaxRobotMeshTriangles = 1e6;
  /// Triangles of the distinct meshes of a scenario's static obstacles together.
  static constexpr double kMaxObstacleMeshTriangles = 5e5;
  /// Path length, m: region boundaries are found to `tolerance` >= 1e-9 m along it, which double
  /// precision holds up to ~1e6 m.
  static constexpr double kMaxPathLength = 1e6;
};

/// Pieces of a path as written: segments of a line, polyline or spline, 1 for a Bezier curve,
/// quarter turns of an arc.
std::size_t path_pieces(const PathSpec& path);

/// Rows per sample of the pair (high, low) with this many static obstacles (see WorkBudget).
double pair_rows(const Robot& high, const Robot& low, std::size_t obstacles);

/// The pairs (high, low) of an analysis of every pair of n robots, in priority order.
std::vector<std::pair<std::size_t, std::size_t>> all_pairs(std::size_t robots);

/// Why an analysis of these pairs (high, low) of the scenario's robots (built by make_robots) on
/// the scenario's grid (servo_period over the latest arrival: computed, not built) exceeds
/// WorkBudget (samples x rows, or a low robot's path pieces x samples), naming file, line and
/// the value to change; nullopt when it fits. A plan passes no pairs (it holds one at a time):
/// its rows are those of 2 robots and the heaviest pair it may resolve, and every robot but the
/// first is a low robot.
std::optional<std::string> analysis_work_problem(
    const Scenario& scenario, const std::vector<Robot>& robots,
    const std::vector<std::pair<std::size_t, std::size_t>>& pairs);

/// analysis_work_problem(scenario, robots, all_pairs(robots.size())) without listing the pairs:
/// time quadratic in the robots, memory constant (10 000 robots make 5e7 pairs).
std::optional<std::string> all_pairs_work_problem(const Scenario& scenario,
                                                  const std::vector<Robot>& robots);

/// Throws InvalidInput with analysis_work_problem's message when there is one.
void check_analysis_work(const Scenario& scenario, const std::vector<Robot>& robots,
                         const std::vector<std::pair<std::size_t, std::size_t>>& pairs);

/// Warnings about values that are accepted but look like a mistake (each "file:line: key: ..."),
/// for the command to print: a body larger than 20 m or a path longer than 10 km (a file in
/// millimetres), a tolerance larger than the smallest body, a servo period longer than 1 s.
std::vector<std::string> scenario_warnings(const Scenario& scenario,
                                           const std::vector<Robot>& robots,
                                           const std::vector<Obstacle>& obstacles);

}  // namespace collmap::analysis
