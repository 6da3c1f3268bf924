// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/scenario.hpp>
#include <collmap/core/time_grid.hpp>
#include <collmap/core/velocity_profile.hpp>
#include <collmap/paths/path.hpp>
#include <collmap/paths/trajectory.hpp>
#include <collmap/shapes/disc.hpp>

#include <memory>
#include <string>
#include <vector>

namespace collmap::analysis {

/// A robot of a scenario, built: its body, path, rest-to-rest profile and heading.
struct Robot {
  std::string name;                                //!< unique name
  shapes::Disc disc;                               //!< body (discs only, for now)
  paths::PathPtr path;                             //!< path
  std::shared_ptr<const VelocityProfile> profile;  //!< timing along the path
  paths::Heading heading;                          //!< heading

  /// Path, profile and heading as one trajectory.
  paths::Trajectory trajectory() const { return paths::Trajectory(path, profile, heading); }
};

/// Builds every robot of a scenario in priority order. Throws InvalidInput (naming file, line,
/// key) for a shape or path that cannot be built.
std::vector<Robot> make_robots(const Scenario& scenario);

/// The scenario's time grid: servo_period over the latest arrival of all robots.
TimeGrid scenario_grid(const Scenario& scenario, const std::vector<Robot>& robots);

}  // namespace collmap::analysis
