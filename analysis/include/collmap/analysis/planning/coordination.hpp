// SPDX-License-Identifier: MIT
// analysis/planning: many robots: resolution, prioritized plans, space-time checker and planner.
#pragma once

#include <collmap/analysis/certificate/certificate.hpp>
#include <collmap/analysis/pair/analysis_options.hpp>
#include <collmap/analysis/pair/chosen_avoidance.hpp>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/pair/surroundings.hpp>
#include <collmap/core/scenario.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace collmap::analysis {

/// A motion proposed by a fallback planner for a low robot: a new path from its start to its
/// goal and a timing along it.
struct FallbackMotion {
  paths::PathPtr path;                   //!< the new path
  std::shared_ptr<const Timing> timing;  //!< the timing along it
  std::string planner;                   //!< who produced it (e.g. "ompl RRTConnect")
};

/// A planner of last resort: given the low robot, what it must avoid, the servo period and the
/// latest arrival allowed (s), a motion or nullopt with the reason in `why`. The motion is
/// certified by the caller.
using Fallback = std::function<std::optional<FallbackMotion>(
    const Robot& low, const Surroundings& around, double period, double latest_arrival,
    std::string& why)>;

/// How one robot's collisions with the robots above it (and the obstacles) were resolved.
///
/// Cost of a method, in seconds: the lateness of the arrival (new arrival - original arrival)
/// plus the extra distance the robot is moved or travels divided by its vmax: |delta| / vmax
/// for a translation (the time to reach the translated path at full speed), (new length -
/// original length) / vmax for a planned path. Policy `auto` takes the accepted method of least
/// cost (ties: the first in the order delay, speed reduction, cases 1-4, optimal translation);
/// the space-time plan is tried only when no collision-map method is accepted. A fixed policy
/// tries its own method and then the fallback.
struct Resolution {
  bool collided = false;  //!< the original motion met something at a sample
  bool resolved = false;  //!< the final motion is certified collision-free
  std::optional<Method> method;  //!< Method::None (no change needed) or the chosen method; empty if unresolved
  std::string reason;     //!< why this method (or why nothing worked)
  std::vector<MethodOutcome> outcomes;  //!< every method considered, in the order tried
  paths::PathPtr path;                   //!< the final path (the original when not moved)
  std::shared_ptr<const Timing> timing;  //!< the final timing
  double delay = 0.0;                    //!< s, start delay (method "delay")
  Vec2 translation = Vec2::Zero();       //!< m, path translation (translation methods)
  double cost = 0.0;                     //!< s, cost of the chosen method
  Certificate certificate;               //!< continuous-time check of the final motion
};

/// Resolves the low robot against `around` (higher robots on their final trajectories,
/// obstacles, workspace) with its own timing (Robot::motion_timing(): trapezoidal or servo) as
/// the starting point: a delay shifts that timing, a translation keeps it, a speed reduction or
/// a planned path replaces it within the limits and starts no earlier; lateness is measured from
/// its arrival. Methods whose result exceeds `limits` (delay or lateness > max_delay, |delta| >
/// max_translation, footprint outside the workspace), that cannot be certified between samples,
/// whose timing a scenario cannot hold (see profile_spec) or, for the fallback, that start before
/// the own timing are rejected with the reason. `fallback` may be empty (then no space-time plan
/// is tried).
Resolution resolve_robot(const Robot& low, const Surroundings& around, double period,
                         Policy policy, const LimitsSpec& limits,
                         const AnalysisOptions& options = {}, const Fallback& fallback = {});

/// analyze_scenario, then, for every pair whose low robot accepts no collision-map method,
/// the fallback against that pair's high robot, the obstacles and the workspace (accepted when
/// within the limits and certified; chosen.method "space_time_plan" with its path and timing).
ScenarioAnalysis analyze_scenario(const Scenario& scenario, const AnalysisOptions& options,
                                  const Fallback& fallback);

/// The same on the scenario's robots and obstacles as built by make_world(scenario).
ScenarioAnalysis analyze_scenario(const Scenario& scenario, const World& world,
                                  const AnalysisOptions& options, const Fallback& fallback);

}  // namespace collmap::analysis
