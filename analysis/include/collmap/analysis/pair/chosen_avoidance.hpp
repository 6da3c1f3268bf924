// SPDX-License-Identifier: MIT
// analysis/pair: a low robot against those above it: pair analysis and the choice of avoidance.
#pragma once

#include <collmap/analysis/certificate/certificate.hpp>
#include <collmap/analysis/pair/robot.hpp>
#include <collmap/core/scenario.hpp>
#include <collmap/core/timing.hpp>
#include <collmap/paths/path.hpp>

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace collmap::analysis {

struct PairAnalysis;

/// An avoidance method of a low robot; reports spell it as to_string does.
enum class Method {
  None,                //!< "none": no change needed (no collision, certified)
  Delay,               //!< "delay": the minimal start delay
  SpeedReduction,      //!< "speed_reduction": slower along the same path
  TranslationCase1,    //!< "translation_case1": the paper's translation case 1
  TranslationCase2,    //!< "translation_case2"
  TranslationCase3,    //!< "translation_case3"
  TranslationCase4,    //!< "translation_case4"
  OptimalTranslation,  //!< "optimal_translation": the shortest translation
  SpaceTimePlan,       //!< "space_time_plan": the fallback's planned path and timing
};

/// "none", "delay", "speed_reduction", "translation_case1".."4", "optimal_translation",
/// "space_time_plan".
const char* to_string(Method method);

/// Writes to_string(method).
std::ostream& operator<<(std::ostream& out, Method method);

/// TranslationCase1..4 for the paper's case 1..4.
Method translation_case(int which);

/// One avoidance method as considered for a robot.
struct MethodOutcome {
  Method method = Method::None;  //!< the method
  bool accepted = false; //!< found, within the limits and certified
  double cost = 0.0;     //!< s, see Resolution (meaningful when accepted)
  std::string reason;    //!< why it was rejected, or what it is when accepted
};

/// Which avoidance of a pair analysis the low robot takes: the same methods, costs, limits and
/// policy rules as resolve_robot (coordination.hpp), read from the results analyze_pair computed (only certified
/// results count: the certified delay, speed reduction, certified translation distances and
/// the certified optimal vector). `method` is Method::None when the pair does not collide and is
/// certified, empty when nothing is accepted (then a fallback must plan).
struct ChosenAvoidance {
  std::optional<Method> method;         //!< the chosen method; empty when none is accepted
  std::string reason;                   //!< why
  double cost = 0.0;                    //!< s, its cost
  std::vector<MethodOutcome> outcomes;  //!< every method considered
  /// The new path and timing when the method is SpaceTimePlan (null otherwise).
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
