// SPDX-License-Identifier: MIT
// apps/report: the report: report.json written and read back, the text summary.
#pragma once

#include <collmap/core/types.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace collmap::cli {

/// One robot of a report (schema collmap.report/1) as the plots and the viewer need it.
struct ReportRobot {
  std::string name;                            //!< unique name
  double length = 0.0;                         //!< path length, m
  double duration = 0.0;                       //!< time in motion, s
  double arrival_time = 0.0;                   //!< start delay + duration, s
  std::vector<Vec2> path;                      //!< path points (x, y), m (z dropped)
  std::vector<Vec2> footprint;                 //!< outline in the body frame, m (may be empty)
  std::vector<std::array<double, 5>> trajectory;  //!< [t, x, y, z, yaw] per servo sample, t rising
};

/// One static obstacle of a report.
struct ReportObstacle {
  std::string name;              //!< name
  std::vector<Vec2> footprint;   //!< outline in the world frame, m
};

/// The collision region at one servo sample.
struct ReportRegionSample {
  double t = 0.0;                                    //!< servo time, s
  std::vector<std::array<double, 2>> intervals;      //!< [lo, hi] of traveled length, m
};

/// The collision box of a pair.
struct ReportBox {
  double t_start = 0.0;  //!< s
  double t_end = 0.0;    //!< s
  double s_min = 0.0;    //!< m
  double s_max = 0.0;    //!< m
};

/// One of the four translations of the low robot's path.
struct ReportTranslation {
  int which = 0;                              //!< case 1..4
  Vec2 direction = Vec2::Zero();              //!< unit direction, world frame
  double paper_distance = 0.0;                //!< m
  std::optional<double> exact_distance;       //!< m; none when no translation was found
  std::optional<double> certified_distance;   //!< m; none when absent
};

/// A polygon with holes of the translation plane: outer ring counter-clockwise, holes clockwise.
struct ReportPolygon {
  std::vector<Vec2> outer;               //!< m
  std::vector<std::vector<Vec2>> holes;  //!< m
};

/// A non-collision area: a component of the window minus the collision area.
struct ReportFreeArea {
  ReportPolygon polygon;      //!< m, translation plane
  std::string passes_first;   //!< "high", "low" or "undecided"
  Vec2 sample = Vec2::Zero(); //!< a translation strictly inside it, m
};

/// The collision and non-collision areas of a pair (pairs[].areas, written by `collmap areas`),
/// in the translation plane delta: the low robot starts at its start + delta.
struct ReportAreas {
  std::string status;                    //!< "computed" or "not_planar"
  std::string reason;                    //!< why nothing was computed ("" when computed)
  std::array<double, 4> window{};        //!< [xmin, ymin, xmax, ymax] of the free areas, m
  double tolerance = 0.0;                //!< m
  std::vector<ReportPolygon> collision;  //!< components of the collision area A
  std::vector<ReportFreeArea> free;      //!< the non-collision areas
  double collision_size = 0.0;           //!< m^2
  double free_size = 0.0;                //!< m^2
  Vec2 optimal = Vec2::Zero();           //!< the shortest translation out of A, m
};

/// The analysis of one pair (high robot H, low robot L).
struct ReportPair {
  std::string high;                                 //!< H's name
  std::string low;                                  //!< L's name
  std::size_t high_index = 0;                       //!< H's index in Report::robots
  std::size_t low_index = 0;                        //!< L's index in Report::robots
  bool collides = false;                            //!< L's TLVSTC meets the region
  std::optional<ReportBox> box;                     //!< none when the region is empty
  std::vector<ReportRegionSample> region;           //!< non-empty samples, time order
  /// The region's outline (region.polygons): points (t, s); rings of 1 or 2 vertices are a
  /// point or a segment of the region.
  std::vector<ReportPolygon> region_polygons;
  std::vector<std::array<double, 2>> tlvstc;        //!< [t, s] of L's original timing
  double paper_delay = 0.0;                         //!< s
  std::optional<double> minimal_delay;              //!< s
  std::optional<double> delay_arrival_time;         //!< s
  std::optional<double> speed_arrival_time;         //!< s
  std::vector<std::array<double, 3>> speed_profile; //!< [t, s, v] of the speed reduction
  std::vector<ReportTranslation> translations;      //!< cases 1..4 in order
  std::optional<Vec2> optimal;                      //!< shortest translation, m
  std::optional<Vec2> optimal_certified;            //!< certified shortest translation, m
  std::optional<ReportAreas> areas;                 //!< none when the report has no areas
};

/// What `collmap plot` and `collmap view` read from a report.json.
struct Report {
  std::string file;                       //!< the file it was read from
  std::string scenario;                   //!< the scenario's name ("" when absent)
  double servo_period = 0.0;              //!< s
  std::vector<ReportRobot> robots;        //!< priority order
  std::vector<ReportObstacle> obstacles;  //!< static obstacles
  std::vector<ReportPair> pairs;          //!< every pair in report order
};

/// Reads and checks a report (schema "collmap.report/1"). Throws IoError when the file cannot be
/// read and InvalidInput, naming the file, the JSON pointer of the key and the value, when it is
/// not JSON or lacks what the plots need.
Report read_report(const std::string& file);

/// As read_report, from text; file is used in messages only.
Report parse_report(const std::string& text, const std::string& file);

/// The index of the pair "HIGH,LOW" in report.pairs; "" picks the first pair. Throws InvalidInput
/// when the text is malformed, a name is unknown, or the report holds no such pair.
std::size_t find_pair(const Report& report, const std::string& pair);

/// One row of a velocity study: the distances at one speed factor of the high robot.
struct StudyRow {
  double factor = 1.0;                            //!< speed factor f of H
  bool collides = false;                          //!< the original pair collides at f
  std::array<double, 4> paper{};                  //!< paper distances d1..d4, m
  std::array<std::optional<double>, 4> exact{};   //!< exact distances d1..d4, m
};

/// A velocity study (schema "collmap.study/1", written by `collmap study velocity`).
struct Study {
  std::string file;             //!< the file it was read from
  std::string scenario;         //!< the scenario's name ("" when absent)
  std::string high;             //!< H's name
  std::string low;              //!< L's name
  std::vector<StudyRow> rows;   //!< in the order of the study
};

/// Reads and checks a study.json; throws IoError or InvalidInput as read_report.
Study read_study(const std::string& file);

/// As read_study, from text; file is used in messages only.
Study parse_study(const std::string& text, const std::string& file);

}  // namespace collmap::cli
