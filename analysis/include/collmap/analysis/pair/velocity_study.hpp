// SPDX-License-Identifier: MIT
// analysis/pair: a low robot against those above it: pair analysis and the choice of avoidance.
#pragma once

#include <collmap/analysis/map/collision_box.hpp>
#include <collmap/analysis/pair/robot.hpp>

#include <array>
#include <optional>
#include <vector>

namespace collmap::analysis {

/// One row of the velocity study: the high robot's timing scaled by factor.
struct VelocityStudyRow {
  double factor = 1.0;                          //!< f: vmax * f, accel * f^2
  bool collides = false;                        //!< the scaled pair collides
  std::optional<CollisionBox> box;              //!< box of the scaled region
  std::array<double, 4> paper{};                //!< paper distances d1..d4, m
  std::array<std::optional<double>, 4> exact{}; //!< exact distances, m
  int preferred_case = 0;  //!< 1..4: smallest exact distance; 0 when none is needed or found
};

/// Runs the study for pair (high, low) at each factor (> 0; InvalidInput otherwise): a full pair
/// analysis with the high robot's own timing run f times as fast (a trapezoidal profile: vmax * f,
/// accel * f^2; a servo timing: period / f, speeds * f; a start delay / f), on a grid that spans
/// the latest arrival of the scaled pair at servo_period. Throws InvalidInput for a high timing
/// of another type.
std::vector<VelocityStudyRow> velocity_study(const std::vector<Robot>& robots, std::size_t high,
                                             std::size_t low, double servo_period,
                                             const std::vector<double>& factors,
                                             double max_translation = 10.0,
                                             const std::vector<Obstacle>& obstacles = {});

}  // namespace collmap::analysis
