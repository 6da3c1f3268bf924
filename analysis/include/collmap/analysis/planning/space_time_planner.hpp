// SPDX-License-Identifier: MIT
// analysis/planning: many robots: resolution, prioritized plans, space-time checker and planner.
#pragma once

#include <collmap/analysis/certificate/certificate.hpp>
#include <collmap/analysis/pair/analysis_options.hpp>
#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/pair/surroundings.hpp>
#include <collmap/analysis/planning/coordination.hpp>
#include <collmap/analysis/planning/space_time_checker.hpp>
#include <collmap/core/timing.hpp>
#include <collmap/paths/path.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace collmap::analysis {

/// Names of the OMPL planners plan_space_time accepts: "RRTConnect", "RRT", "RRTstar",
/// "KPIECE1", "SST", "EST" (all grow trees forward in time from the start, RRTConnect also
/// backward from sampled goal states, so a directed-time motion validator suits them).
const std::vector<std::string>& space_time_planners();

/// The version of the OMPL library the planner is built with, "major.minor.patch".
std::string ompl_version();

/// Options of the space-time planner.
struct SpaceTimePlanOptions {
  std::string planner = "RRTConnect";  //!< one of space_time_planners()
  double time_limit = 1.0;  //!< s of wall-clock time for all planning rounds together, > 0
  /// Seeds every random source that shapes the result (see plan_space_time).
  std::uint32_t seed = 1;
  /// s: the latest arrival allowed; <= 0 picks max(earliest arrival, higher robots' latest
  /// arrival) + the low robot's own duration (arrival - start of its timing) + 1 s.
  double time_bound = 0.0;
  /// Keep planning after a solution, each round with the time bound lowered below the best
  /// arrival so far, until the arrival is within match_tolerance of target_arrival (when given),
  /// the bound reaches the earliest possible arrival, or the time limit runs out.
  bool anytime = false;
  std::optional<double> target_arrival;  //!< s: the arrival anytime planning tries to match
  /// s: a round that has found nothing after this long is restarted with fresh seeds and the
  /// same bound (sampling planners' run times are heavy-tailed); <= 0: time_limit / 5.
  double restart_after = 0.0;
  double match_tolerance = 0.02;  //!< relative: arrival <= target (1 + tolerance) matches
  double period = 0.01;           //!< s: servo period of the re-timing and the certificate, > 0
  /// Longest tree edge in the space-time metric |dxy| + vmax |dt| (m); <= 0 lets OMPL choose
  /// (a fifth of the space's extent, often too long for corridors).
  double range = 0.0;
  bool simplify = true;           //!< shortcut the raw solution before turning it into a path
  /// Turn the raw solution into a re-timed, certified collmap path; false stops after planning
  /// (found then stays false, raw_found says whether OMPL solved it).
  bool retime = true;
  bool spline = false;            //!< a Catmull-Rom spline through the waypoints, not a polyline
  /// With retime and anytime: judge each solution by what the robot can execute. Every solution
  /// that improves the best raw arrival is shortcut, re-timed (acceleration limits included) and
  /// certified inside the planning loop, a match (time_to_match) needs a certified re-timed
  /// arrival within match_tolerance of target_arrival, and the result is the best re-timed
  /// solution (certified first, then earliest). The re-timing counts against time_limit.
  bool match_retimed = false;
  std::optional<Vec2> bounds_min;  //!< m: lower xy corner of the planning space (else automatic)
  std::optional<Vec2> bounds_max;  //!< m: upper xy corner of the planning space (else automatic)
  SpaceTimeCheckOptions check;     //!< validity checks
  AnalysisOptions analysis;        //!< region, max_delay and certificate settings
};

/// One solution found during planning.
struct SpaceTimeSolution {
  double found_after = 0.0;  //!< s of wall-clock time since planning started
  double arrival_time = 0.0;  //!< s: the time of its last waypoint
  /// s: its certified re-timed arrival, when match_retimed re-timed it and the certificate held
  std::optional<double> retimed_arrival;
  /// s of wall-clock time since planning started when its re-timing ended (match_retimed)
  std::optional<double> retimed_after;
};

/// The outcome of plan_space_time. "No solution" is a value: found false with a reason.
struct SpaceTimePlan {
  bool found = false;        //!< a re-timed trajectory along a new path was produced
  std::string reason;        //!< why not (empty when found)
  std::string planner;       //!< OMPL planner used
  paths::PathPtr path;       //!< the new path (null when not found)
  std::shared_ptr<const Timing> timing;  //!< its timing from the speed reduction (null when not found)
  double arrival_time = 0.0;  //!< s: arrival of `timing`
  Certificate certificate;    //!< certify_among of path + timing
  double compute_time = 0.0;  //!< s of wall-clock time: planning, smoothing, re-timing, certificate
  /// s of wall-clock time of the planning rounds (with match_retimed, their re-timing included)
  double planning_time = 0.0;
  /// s: wall-clock time until OMPL's first (raw) solution, before any re-timing
  std::optional<double> time_to_first_solution;
  /// s: wall-clock time until an arrival within match_tolerance of target_arrival: the raw
  /// arrival, or with match_retimed the certified re-timed one (its re-timing included)
  std::optional<double> time_to_match;
  bool raw_found = false;     //!< OMPL found an exact solution
  double raw_arrival_time = 0.0;  //!< s: arrival of the best raw solution
  std::vector<SpaceTimePoint> raw_waypoints;  //!< the best raw OMPL solution, (x, y, t)
  /// The waypoints of `path`, after shortcutting (= raw without). With match_retimed they come
  /// from the best re-timed solution, which may be an earlier raw solution than raw_waypoints.
  std::vector<SpaceTimePoint> simplified_waypoints;
  std::vector<SpaceTimeSolution> solutions;  //!< every solution, in the order found
  int rounds = 0;                 //!< planner runs (restarts and anytime rounds)
  double earliest_arrival = 0.0;  //!< s: lower bound of any arrival (straight line at vmax, goal free)
  double time_bound = 0.0;        //!< s: the first round's time bound
};

/// Plans the low robot from its path's start (at the start time of its own timing,
/// Robot::motion_timing(), within the limits of its profile) to its path's goal in
/// (x, y) x time with an OMPL planner: the state space is a compound of a 2-D real vector space
/// (the xy bounds) and a time space [start time, bound]; samples are drawn from the space-time
/// cone that is reachable from the start and can still reach the goal by the bound; motions and
/// states are checked by a SpaceTimeChecker; the goal is the path's end at any arrival in
/// [earliest, bound] from which it stays free (goal states sampled). The best solution is
/// shortcut (each kept edge re-checked by the checker, so time only moves forward and never
/// faster than vmax), turned into a polyline (or spline) path, re-timed along that path with the
/// collision map's speed reduction (region_among + reduce_speed, acceleration limits included)
/// and certified (certify_among).
///
/// Reproducibility: ompl::RNG::setSeed can be called only once per process, before any RNG
/// exists, so it is not used. Instead every random source that shapes the result gets a local
/// seed derived from options.seed and the round: the planner's own RNG, every state sampler
/// the planner allocates and the goal sampler. The same seed and options give the same result
/// in any process and thread, as long as every round ends by finding a solution rather than by
/// restart_after or the time limit (wall-clock limits cut runs at load-dependent points).
///
/// Library rules: OMPL's console output is switched off (process-wide) on the first call.
/// Throws InvalidInput for an unknown planner name or options out of range.
SpaceTimePlan plan_space_time(const Robot& low, const Surroundings& around,
                              const SpaceTimePlanOptions& options = {});

/// The OMPL space-time planner (plan_space_time) as a Fallback: `base` with the time bound set
/// to the latest arrival allowed, the servo period of the call, the workspace (when given) as
/// the planning bounds; the motion it returns is its re-timed, certified path.
Fallback space_time_fallback(const SpaceTimePlanOptions& base = {});

}  // namespace collmap::analysis
