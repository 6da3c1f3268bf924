// SPDX-License-Identifier: MIT
#pragma once

// A built high/low pair of a scenario with its grid and the positions of both robots sampled on
// the grid (until both rest), for the direct oracles of disc_oracle.hpp.

#include <algorithm>
#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/regions/disc_region.hpp>
#include <collmap/core/scenario.hpp>
#include <collmap/core/time_grid.hpp>
#include <collmap/paths/trajectory.hpp>
#include <optional>
#include <vector>

#include "support/disc_oracle.hpp"

namespace collmap::test_support {

/// A robot's disc, whether Robot::disc holds it directly or as an optional.
inline const shapes::Disc& disc_of(const shapes::Disc& disc) { return disc; }
inline const shapes::Disc& disc_of(const std::optional<shapes::Disc>& disc) { return disc.value(); }

/// Robots 0 (high) and 1 (low) of a scenario, built, with sampled positions.
struct PairFixture {
  std::vector<analysis::Robot> robots;  //!< all robots, priority order
  TimeGrid grid;                        //!< the scenario's grid
  paths::Trajectory high;               //!< robot 0
  paths::Trajectory low;                //!< robot 1
  std::vector<Vec3> high_positions;     //!< robot 0 at every sample until it rests
  std::vector<Vec3> low_positions;      //!< robot 1 at every sample until it rests

  const shapes::Disc& high_disc() const { return disc_of(robots[0].disc); }
  const shapes::Disc& low_disc() const { return disc_of(robots[1].disc); }
  double dt() const { return grid.period(); }
  /// The closed-form region of robot 1's path against robot 0 on the grid.
  analysis::CollisionRegion disc_region() const {
    return analysis::build_disc_region(high, high_disc(), *robots[1].path, low_disc(), grid);
  }
};

inline PairFixture make_pair_fixture(const Scenario& scenario) {
  std::vector<analysis::Robot> robots = analysis::make_robots(scenario);
  const TimeGrid grid = analysis::scenario_grid(scenario, robots);
  paths::Trajectory high = robots[0].trajectory();
  paths::Trajectory low = robots[1].trajectory();
  const double dt = grid.period();
  const std::size_t n =
      std::max(grid.size(), std::max(samples_until(high.timing()->arrival_time(), dt),
                                     samples_until(low.timing()->arrival_time(), dt)));
  std::vector<Vec3> hp = sample_positions(high, dt, n);
  std::vector<Vec3> lp = sample_positions(low, dt, n);
  return PairFixture{std::move(robots), grid,          std::move(high),
                     std::move(low),    std::move(hp), std::move(lp)};
}

}  // namespace collmap::test_support
