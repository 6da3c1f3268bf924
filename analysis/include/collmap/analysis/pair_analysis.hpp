// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/analysis/certificate.hpp>
#include <collmap/analysis/collision_box.hpp>
#include <collmap/analysis/collision_region.hpp>
#include <collmap/analysis/general_region.hpp>
#include <collmap/analysis/robot.hpp>
#include <collmap/analysis/speed_reduction.hpp>
#include <collmap/analysis/tlvstc.hpp>
#include <collmap/analysis/translation.hpp>
#include <collmap/core/scenario.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace collmap::analysis {

/// Options of a pair analysis.
struct AnalysisOptions {
  double max_translation = 10.0;  //!< m, largest translation searched
  double max_delay = 3600.0;      //!< s, largest delay searched
  double certificate_tolerance = 1e-6;  //!< m, accuracy of min_clearance (disc pairs)
  /// m, accuracy of min_clearance for pairs checked with FCL distance queries (meshes, boxes...)
  double query_certificate_tolerance = 1e-4;
  /// Clearance evaluations one certificate may make with FCL queries.
  long query_certificate_evaluations = 6000;
  int certified_substeps = 8;  //!< sub-samples per period for the certified translations
  /// s: first step of the continuous-time checks of several robots (certify_among), refined
  /// where the clearance bound needs it (the result does not depend on it, only the work
  /// does); 0 = the servo period.
  double certificate_step = 0.0;
  GeneralRegionOptions region;  //!< the general region builder's options (non-disc pairs)
  /// m: step of the translation searches of non-disc pairs (a free pocket of A narrower than
  /// this along a search ray may be missed; the ends found are refined to 1e-4 m).
  double translation_step = 5e-3;
};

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

}  // namespace collmap::analysis
