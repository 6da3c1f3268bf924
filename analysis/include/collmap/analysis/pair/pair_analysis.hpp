// SPDX-License-Identifier: MIT
// analysis/pair: a low robot against those above it: pair analysis and the choice of avoidance.
#pragma once

#include <collmap/analysis/avoidance/speed_reduction.hpp>
#include <collmap/analysis/avoidance/translation.hpp>
#include <collmap/analysis/certificate/certificate.hpp>
#include <collmap/analysis/map/collision_box.hpp>
#include <collmap/analysis/map/collision_region.hpp>
#include <collmap/analysis/map/tlvstc.hpp>
#include <collmap/analysis/pair/analysis_options.hpp>
#include <collmap/analysis/pair/chosen_avoidance.hpp>
#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/regions/general_region.hpp>
#include <collmap/core/scenario.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace collmap::analysis {

/// Time delay results (the paper's Fig. 3).
struct DelayAvoidance {
  double paper = 0.0;                  //!< the paper's delay, s
  std::optional<double> minimal;       //!< smallest servo-multiple delay, s
  std::optional<double> arrival_time;  //!< arrival with the minimal delay, s
  std::string reason;                  //!< why there is no minimal delay
  std::optional<Certificate> certificate;  //!< continuous check of the minimal delay
};

/// One of the four translations.
struct TranslationAvoidance {
  TranslationCase which = TranslationCase::AlongHigh;  //!< the case
  Vec2 direction = Vec2::Zero();        //!< unit xy direction
  double paper_distance = 0.0;          //!< the paper's distance, m
  std::optional<double> exact_distance; //!< smallest collision-free distance, m
  std::string reason;                   //!< why there is no exact distance
  std::optional<Certificate> certificate;  //!< continuous check at the exact distance
  /// Smallest distance found collision-free at every time, not only at samples (m): the exit
  /// from a superset of the continuous-time collision area, confirmed by the certificate.
  std::optional<double> certified_distance;
};

/// The shortest translation in any xy direction.
struct OptimalTranslation {
  bool found = false;              //!< false when none up to max_translation
  Vec2 vector = Vec2::Zero();      //!< delta, m
  double distance = 0.0;           //!< |delta|, m
  std::string reason;              //!< why none was found
  std::optional<Certificate> certificate;  //!< continuous check
  std::optional<Vec2> certified_vector;  //!< shortest delta found free at every time, m
};

/// Everything the collision map tells about one pair (high keeps its trajectory).
struct PairAnalysis {
  std::size_t high = 0, low = 0;    //!< robot indices (priority order)
  std::string high_name, low_name;  //!< robot names
  CollisionRegion region;           //!< the collision region
  std::vector<TlvstcPoint> tlvstc;  //!< the low robot's TLVSTC on the grid
  bool collides = false;            //!< the TLVSTC meets the region
  std::optional<CollisionBox> box;  //!< the region's box
  DelayAvoidance delay;             //!< time delay
  SpeedReduction speed_reduction;   //!< speed reduction
  std::optional<Certificate> speed_reduction_certificate;  //!< continuous check of it
  std::array<TranslationAvoidance, 4> translations;  //!< cases 1..4
  OptimalTranslation optimal;       //!< optimal translation
  Certificate certificate;          //!< continuous check of the original pair
  bool closed_form = false;         //!< the region came from the disc closed form
  RegionStats region_stats;         //!< queries made for the original region
  ChosenAvoidance chosen;           //!< the avoidance the low robot takes (analyze_scenario)
};

/// Analyses the pair (high, low) of built robots on grid; the low robot must also avoid the
/// static obstacles (their intervals join the region). Both robots follow their own timings
/// (Robot::motion_timing(), trapezoidal or servo): the delays shift the low robot's, the
/// translations keep it, the speed reduction replaces it within its limits from its start.
PairAnalysis analyze_pair(const std::vector<Robot>& robots, const std::vector<Obstacle>& obstacles,
                          std::size_t high, std::size_t low, const TimeGrid& grid,
                          const AnalysisOptions& options = {});

/// The optimal translation of the pair (high, low) alone, computed as analyze_pair computes it
/// (same area or ray scan, same certificates), without the region, delays, speed reduction and
/// the four cases: for callers that need only it and for timing it on its own (collmap compare).
/// Whether the pair collides is read from the translation-plane area (discs) or the sample
/// queries (other shapes) instead of the region; the two agree but for touching contacts.
OptimalTranslation optimal_translation(const std::vector<Robot>& robots,
                                       const std::vector<Obstacle>& obstacles, std::size_t high,
                                       std::size_t low, const TimeGrid& grid,
                                       const AnalysisOptions& options = {});

/// Summary of one robot of a scenario.
struct RobotSummary {
  std::string name;        //!< name
  double length = 0.0;     //!< path length, m
  double duration = 0.0;   //!< time in motion, s
  double arrival_time = 0.0;  //!< start delay + duration, s
  std::string shape;       //!< shape type as in the scenario file ("disc", "mesh", ...)
  std::vector<Vec3> path;  //!< the path sampled at up to 257 points (all vertices of lines), m
  std::vector<Vec2> footprint;  //!< convex outline in the body frame (xy), m
  /// Pose at every servo sample of the scenario grid: t (s), x, y, z (m), yaw (rad).
  std::vector<std::array<double, 5>> trajectory;
};

/// A static obstacle's outline in the world (xy), m.
struct ObstacleSummary {
  std::string name;              //!< name
  std::vector<Vec2> footprint;   //!< convex outline in the world frame (xy), m
};

/// A whole scenario's analysis: every pair (i, j), i < j, in priority order.
struct ScenarioAnalysis {
  double servo_period = 0.0;          //!< s
  std::vector<RobotSummary> robots;   //!< in priority order
  std::vector<ObstacleSummary> obstacles;  //!< static obstacles
  std::vector<PairAnalysis> pairs;    //!< (0,1), (0,2), ..., (1,2), ...
  /// Values accepted that look like a mistake ("file:line: key: ..."; see scenario_warnings).
  std::vector<std::string> warnings;
};

/// Builds the robots and analyses every pair. Throws InvalidInput for bad scenarios and for
/// scenarios beyond the work budget (check_analysis_work, before the work starts).
ScenarioAnalysis analyze_scenario(const Scenario& scenario, const AnalysisOptions& options = {});

/// The same on the scenario's robots and obstacles as built by make_world(scenario).
ScenarioAnalysis analyze_scenario(const Scenario& scenario, const World& world,
                                  const AnalysisOptions& options);

}  // namespace collmap::analysis
