// SPDX-License-Identifier: MIT
// analysis/pair: a low robot against those above it: pair analysis and the choice of avoidance.
#pragma once

#include <collmap/analysis/certificate/certificate.hpp>
#include <collmap/analysis/pair/robot.hpp>
#include <collmap/core/scenario.hpp>
#include <collmap/core/timing.hpp>
#include <collmap/paths/path.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace collmap::analysis {

struct PairAnalysis;

/// One avoidance method as considered for a robot.
struct MethodOutcome {
  std::string method;    //!< "delay", "speed_reduction", "translation_case1".."4",
                         //!< "optimal_translation", "space_time_plan"
  bool accepted = false; //!< found, within the limits and certified
  double cost = 0.0;     //!< s, see Resolution (meaningful when accepted)
  std::string reason;    //!< why it was rejected, or what it is when accepted
};

/// Which avoidance of a pair analysis the low robot takes: the same methods, costs, limits and
/// policy rules as resolve_robot (coordination.hpp), read from the results analyze_pair computed (only certified
/// results count: the certified delay, speed reduction, certified translation distances and
/// the certified optimal vector). `method` is "none" when the pair does not collide and is
/// certified, "" when nothing is accepted (then a fallback must plan).
struct ChosenAvoidance {
  std::string method;                   //!< chosen method, see MethodOutcome::method
  std::string reason;                   //!< why
  double cost = 0.0;                    //!< s, its cost
  std::vector<MethodOutcome> outcomes;  //!< every method considered
  /// The new path and timing when the method is "space_time_plan" (null otherwise).
  paths::PathPtr path;
  std::shared_ptr<const Timing> timing;  //!< see path
  std::optional<Certificate> certificate;  //!< continuous check of path + timing
};

/// Chooses the avoidance of `pair` for `low` (the pair's low robot) under its policy, limits and
/// the workspace (translations whose path leaves it are rejected).
ChosenAvoidance choose_avoidance(const PairAnalysis& pair, const Robot& low, Policy policy,
                                 const LimitsSpec& limits,
                                 const std::optional<WorkspaceSpec>& workspace);

}  // namespace collmap::analysis
