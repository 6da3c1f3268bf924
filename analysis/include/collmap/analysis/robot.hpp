// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/scenario.hpp>
#include <collmap/core/time_grid.hpp>
#include <collmap/core/velocity_profile.hpp>
#include <collmap/paths/path.hpp>
#include <collmap/paths/trajectory.hpp>
#include <collmap/shapes/body.hpp>
#include <collmap/shapes/disc.hpp>

#include <optional>

#include <memory>
#include <string>
#include <vector>

namespace collmap::analysis {

/// A robot of a scenario, built: its body, path, rest-to-rest profile and heading.
struct Robot {
  std::string name;                                //!< unique name
  std::optional<shapes::Disc> disc;                //!< the body as a disc, when it is one
  shapes::Body body;                               //!< the collision body (any shape)
  paths::PathPtr path;                             //!< path
  std::shared_ptr<const VelocityProfile> profile;  //!< rest-to-rest profile: the speed limits
  paths::Heading heading;                          //!< heading
  /// The timing the robot actually follows when it is not `profile` (e.g. a speed reduction
  /// chosen by prioritized planning); null means `profile`.
  std::shared_ptr<const Timing> timing;

  /// The timing the robot follows: `timing` when set, else `profile`.
  std::shared_ptr<const Timing> motion_timing() const {
    return timing ? timing : std::shared_ptr<const Timing>(profile);
  }
  /// Path, timing and heading as one trajectory.
  paths::Trajectory trajectory() const { return paths::Trajectory(path, motion_timing(), heading); }
};

/// A static obstacle of a scenario, built.
struct Obstacle {
  std::string name;              //!< name
  shapes::Body body;             //!< collision body
  shapes::Placement placement;   //!< where it stands
};

/// Builds every obstacle of a scenario. Throws InvalidInput like make_robots (the obstacles'
/// meshes together: WorkBudget::kMaxObstacleMeshTriangles).
std::vector<Obstacle> make_obstacles(const Scenario& scenario);

/// Builds every robot of a scenario in priority order; robots with the same mesh (file, scale,
/// frame, model) share its body. Throws InvalidInput (naming file, line, key) for a shape or path
/// that cannot be built, a path longer than WorkBudget::kMaxPathLength, a start outside the
/// workspace, or meshes of more than WorkBudget::kMaxRobotMeshTriangles triangles together.
std::vector<Robot> make_robots(const Scenario& scenario);

/// The scenario's time grid: servo_period over the latest arrival of all robots.
TimeGrid scenario_grid(const Scenario& scenario, const std::vector<Robot>& robots);

}  // namespace collmap::analysis
