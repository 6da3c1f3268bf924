// SPDX-License-Identifier: MIT
// apps/studies: studies: generated scenarios, the OMPL comparison and its figures.
#pragma once

#include "studies/compare_scenarios.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace collmap::cli {

/// Settings of a comparison study.
struct CompareOptions {
  /// OMPL planners run on every scenario (names of analysis::space_time_planners()).
  std::vector<std::string> planners{"RRTConnect", "RRT", "RRTstar", "KPIECE1", "SST"};
  double time_limit = 1.0;       //!< s of wall-clock time per planner and scenario
  std::uint32_t seed = 1;        //!< seeds the planners (with the scenario's index)
  double match_tolerance = 0.02; //!< relative: an OMPL arrival within this of collmap's best matches
  int jobs = 1;                  //!< scenarios run in parallel (threads)
};

/// One row of results.csv: one method on one scenario.
struct MethodResult {
  std::string scenario;          //!< scenario name
  std::string method;            //!< "speed_reduction", "translation_2_exact", "RRTstar", ...
  std::string family;            //!< "collmap" or "ompl"
  bool success = false;          //!< the method produced a collision-free trajectory (at the samples)
  bool certified = false;        //!< collmap's continuous-time certificate confirms it
  double compute_time = 0.0;     //!< s of wall-clock time (see compare_scenario)
  std::optional<double> arrival_time;   //!< s, when successful
  std::optional<double> path_length;    //!< m, of the path followed, when successful
  std::optional<double> max_deviation;  //!< m, largest distance from the original path
  /// s, OMPL only: wall-clock time until its certified re-timed arrival came within
  /// match_tolerance of collmap's best arrival; when it never did, the time limit (or the
  /// planning time, when re-timing the last solution ran past the limit).
  std::optional<double> time_to_match;
  bool matched = false;  //!< OMPL only: time_to_match is a real match, not the limit
  std::optional<double> time_to_first_solution;  //!< s, OMPL only: until its first raw solution
  /// s, OMPL only: until the first solution whose re-timed trajectory was certified
  std::optional<double> time_to_first_certified;
  int rounds = 0;                //!< OMPL only: planner runs (restarts and anytime rounds)
  /// s, OMPL only: arrival of its best raw solution (piecewise-linear timing at most at vmax,
  /// no acceleration limit), before the re-timing that arrival_time reports
  std::optional<double> raw_arrival_time;
};

/// Runs every method on one scenario (robot 0 high, robot 1 low):
/// - collmap rows from analyze_pair of the pair (0, 1): paper delay, minimal delay, speed
///   reduction, the four translations with the paper's and the exact distances, the optimal
///   translation. compute_time: the delay and speed-reduction rows carry the time of their own
///   steps (the region, then the minimal delay, then the speed reduction), the translation rows
///   the time of the whole pair analysis (their searches cannot be timed apart). Paper delay and
///   paper translations are checked by collmap (samples and certificate).
/// - one row per planner: plan_space_time in anytime mode with collmap's best certified arrival
///   as its target (no target when no collmap method succeeded), seed = mix of options.seed and
///   index, match_retimed: every improving solution is shortcut, re-timed along its path with
///   the robot's acceleration limits (as the collmap rows' timings are) and certified, and only
///   a certified re-timed arrival matches. success = a re-timed trajectory, certified = its
///   certificate, arrival = its arrival (raw_arrival_time keeps OMPL's own), compute_time = the
///   whole plan_space_time call, time_to_first_solution = until OMPL's first raw solution,
///   time_to_first_certified = until the first one whose re-timing was certified.
/// Collmap rows depend only on the scenario; OMPL rows also on wall-clock time.
std::vector<MethodResult> compare_scenario(const StudyScenario& scenario, std::size_t index,
                                           const CompareOptions& options);

/// Runs compare_scenario on every scenario with options.jobs threads; the rows come in scenario
/// order whatever the number of jobs. progress(done, total) is called after each scenario (from
/// the worker threads, serialized).
std::vector<MethodResult> run_study(const std::vector<StudyScenario>& scenarios,
                                    const std::vector<std::size_t>& indices,
                                    const CompareOptions& options,
                                    const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The results.csv columns (docs/report-format.md), comma separated.
const char* results_csv_header();
/// Rows of results.csv (with the header line first when header is true). Numbers with up to 9
/// significant digits, booleans as true/false, missing values empty.
std::string results_csv(const std::vector<MethodResult>& rows, bool header);

/// The study in OMPL's benchmark log format (as ompl::tools::Benchmark writes it): one
/// experiment, one "planner" per method (collmap methods prefixed "collmap_"), one run per
/// scenario with the properties time, solved, certified, arrival_time, path_length,
/// max_deviation, time_to_match, time_to_first_solution, time_to_first_certified, rounds,
/// raw_arrival_time. ompl_benchmark_statistics turns
/// it into a Planner Arena database.
std::string benchmark_log(const std::vector<MethodResult>& rows, const CompareOptions& options,
                          const std::string& experiment, double total_seconds);

/// Medians per method and the headline ratios (OMPL best arrival / collmap best arrival, OMPL
/// time to match / collmap compute time, first-solution times), as text.
std::string compare_summary(const std::vector<MethodResult>& rows);

/// SVG: per method, median and range of compute_time_s (log scale) over the scenarios.
std::string compute_time_figure(const std::vector<MethodResult>& rows);
/// SVG: per method, median and range of arrival_time_s over the successful runs.
std::string arrival_time_figure(const std::vector<MethodResult>& rows);

}  // namespace collmap::cli
