// SPDX-License-Identifier: MIT
// apps/studies: studies: generated scenarios, the OMPL comparison and its figures.
#pragma once

#include <collmap/core/scenario.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace collmap::cli {

/// A scenario of a comparison study with the name it is written and reported under.
struct StudyScenario {
  std::string name;   //!< e.g. "crossing_007" or the file's stem
  std::string family; //!< "crossing", "head-on", "overtaking" or "file"
  Scenario scenario;  //!< two robots (high first, low second) and static obstacles
};

/// The scenario families the generator knows, and "mixed" (they take turns).
const std::vector<std::string>& scenario_families();

/// n scenarios of `family` (or "mixed") from `seed`: the same (family, n, seed) always gives the
/// same scenarios (std::mt19937 with std::seed_seq; the draws are made by hand, not by
/// std::uniform_real_distribution, whose results differ between standard libraries). Each has
/// two disc robots (radius 0.2-0.4 m, vmax 0.5-1.5 m/s, accel 0.5-1.5 m/s^2) that collide on
/// their original trajectories most of the time:
/// - crossing: the low robot's 10 m line crosses the high robot's at 60-120 degrees, its start
///   placed so that both reach the crossing at about the same time;
/// - head-on: the low robot drives against the high robot on nearly the same line; the high one
///   stops on it;
/// - overtaking: the low robot, faster, starts behind the high robot on nearly the same line; the
///   high one stops on it.
/// 0 to 2 static boxes stand beside the paths (at least 0.3 m off both robots' paths).
/// Throws InvalidInput for an unknown family or n < 1.
std::vector<StudyScenario> generate_scenarios(const std::string& family, int n,
                                              std::uint32_t seed);

}  // namespace collmap::cli
