// SPDX-License-Identifier: MIT
// analysis/pair: a low robot against those above it: pair analysis and the choice of avoidance.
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

/// A robot of a scenario, built: its body, path, limits, timing and heading.
///
/// Its own timing is motion_timing(): every avoidance method starts from it (a delay shifts it,
/// a translation keeps it on the moved path, a speed reduction or a planned path replaces it
/// within the limits of `profile`, starting no earlier than it starts).
struct Robot {
  std::string name;                                //!< unique name
  std::optional<shapes::Disc> disc;                //!< the body as a disc, when it is one
  shapes::Body body;                               //!< the collision body (any shape)
  paths::PathPtr path;                             //!< path
  /// The speed limits (vmax, accel) as the fastest rest-to-rest profile from the start time of
  /// the robot's timing; also its timing when `timing` is null (a trapezoidal profile).
  std::shared_ptr<const VelocityProfile> profile;
  paths::Heading heading;                          //!< heading
  /// The timing the robot actually follows when it is not `profile`: a servo profile of the
  /// scenario (a ServoTiming, delayed by its start delay), or one chosen by prioritized planning.
  std::shared_ptr<const Timing> timing;

  /// The timing the robot follows (its own timing): `timing` when set, else `profile`.
  std::shared_ptr<const Timing> motion_timing() const {
    return timing ? timing : std::shared_ptr<const Timing>(profile);
  }
  /// Path, timing and heading as one trajectory.
  paths::Trajectory trajectory() const { return paths::Trajectory(path, motion_timing(), heading); }
};

/// A timing written as a scenario profile: trapezoidal for a VelocityProfile (its vmax, accel and
/// start delay), servo for a ServoTiming (its period and samples, vmax and accel from `limits`),
/// either one delayed (DelayedTiming) with the delay added to its start delay. nullopt for any
/// other timing (e.g. piecewise-linear): a scenario cannot hold it.
std::optional<ProfileSpec> profile_spec(const Timing& timing, const ProfileSpec& limits);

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

/// A scenario's robots and static obstacles, built once (make_world): every analysis of the
/// scenario can take them, so that a command loads each mesh once.
struct World {
  std::vector<Robot> robots;        //!< in priority order
  std::vector<Obstacle> obstacles;  //!< the static obstacles
};

/// make_robots and make_obstacles of the scenario, with their errors.
World make_world(const Scenario& scenario);

/// The scenario's time grid: servo_period over the latest arrival of all robots.
TimeGrid scenario_grid(const Scenario& scenario, const std::vector<Robot>& robots);

}  // namespace collmap::analysis
