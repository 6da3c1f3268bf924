// SPDX-License-Identifier: MIT
// The report schema (data/schema/report.schema.json) against what report_json writes, and the
// invariants docs/algorithms.md and docs/report-format.md state for the demo's report.
#include "report/report_json.hpp"

#include "apps/cli_run.hpp"
#include "support/json_schema_check.hpp"
#include "support/temp_folder.hpp"

#include <collmap/core/scenario.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace collmap::cli {
namespace {

using nlohmann::json;
using test_support::read_json_file;
using test_support::schema_errors;
using test_support::TempFolder;
using ::testing::Contains;

const json& schema() {
  static const json s = read_json_file(report_schema_file());
  return s;
}

/// The report `collmap demo` writes (the paper's colliding pair), computed once.
const json& demo_report() {
  static const json report = [] {
    const TempFolder dir("apps_report");
    const CliRun r = run_collmap({"demo", "--out", dir.file("demo")});
    if (r.code != kExitDone) throw std::runtime_error("collmap demo failed: " + r.err);
    return read_json_file(dir.file("demo/report.json"));
  }();
  return report;
}

const json& demo_pair() { return demo_report().at("pairs").at(0); }

/// The parent pointer and last key of a JSON pointer "/a/b/c" -> ("/a/b", "c").
std::pair<std::string, std::string> split_pointer(const std::string& pointer) {
  const std::size_t slash = pointer.rfind('/');
  return {pointer.substr(0, slash), pointer.substr(slash + 1)};
}

/// A copy of the schema in which every object schema with properties refuses other keys.
json closed(json s) {
  if (s.is_object()) {
    if (s.contains("properties")) s["additionalProperties"] = false;
    for (auto& [key, value] : s.items()) value = closed(value);
  } else if (s.is_array()) {
    for (auto& value : s) value = closed(value);
  }
  return s;
}

/// The region of a report pair per servo sample index (k = t / servo_period), and the number of
/// grid samples (the TLVSTC's length).
struct RegionBySample {
  std::vector<const json*> at;  //!< intervals at sample k; null when empty

  RegionBySample(const json& pair, double dt) : at(pair.at("tlvstc").size(), nullptr) {
    for (const json& sample : pair.at("region").at("samples")) {
      const auto k = static_cast<std::size_t>(std::lround(sample.at("t").get<double>() / dt));
      if (k < at.size()) at[k] = &sample.at("s");
    }
  }
  /// True when s lies in the region at sample k (the last sample's region after the grid ends).
  bool contains(std::size_t k, double s) const {
    const json* intervals = at[std::min(k, at.size() - 1)];
    if (intervals == nullptr) return false;
    return std::any_of(intervals->begin(), intervals->end(), [&](const json& iv) {
      return iv[0].get<double>() <= s && s <= iv[1].get<double>();
    });
  }
};

/// Number of samples k at which the low robot, started `shift` samples late, is in the region.
std::size_t hits_with_shift(const json& pair, const RegionBySample& region, std::size_t shift,
                            double low_length) {
  const json& curve = pair.at("tlvstc");
  const std::size_t n = curve.size();
  std::size_t hits = 0;
  for (std::size_t k = 0; k < n + shift; ++k) {
    const double s = k < shift       ? 0.0
                     : k - shift < n ? curve[k - shift][1].get<double>()
                                     : low_length;
    if (region.contains(k, s)) ++hits;
  }
  return hits;
}

// --- The schema file -----------------------------------------------------------------------------

/// Every property, item and definition of a schema carries a description (itself or through the
/// definition its $ref names).
void expect_documented(const json& node, const std::string& where) {
  ASSERT_TRUE(node.is_object()) << where;
  const bool described = node.contains("description") && node["description"].is_string() &&
                         !node["description"].get<std::string>().empty();
  if (!described) {
    ASSERT_TRUE(node.contains("$ref")) << where << " has no description";
    const std::string ref = node["$ref"].get<std::string>();
    const json& target = schema().at(json::json_pointer(ref.substr(1)));
    EXPECT_TRUE(target.contains("description")) << where << " -> " << ref;
  }
  for (const char* map : {"properties", "$defs"}) {
    if (!node.contains(map)) continue;
    for (const auto& [key, sub] : node.at(map).items()) {
      expect_documented(sub, where + "/" + map + "/" + key);
    }
  }
  if (node.contains("prefixItems")) {
    for (std::size_t i = 0; i < node["prefixItems"].size(); ++i) {
      expect_documented(node["prefixItems"][i], where + "/prefixItems/" + std::to_string(i));
    }
  }
  if (node.contains("items")) expect_documented(node["items"], where + "/items");
}

TEST(ReportSchemaTest, IsDraft202012AndDocumentsEveryProperty) {
  EXPECT_EQ(schema().at("$schema"), "https://json-schema.org/draft/2020-12/schema");
  EXPECT_EQ(schema().at("properties").at("schema").at("const"), "collmap.report/1");
  expect_documented(schema(), "#");
}

TEST(ReportSchemaTest, DemoReportValidates) {
  EXPECT_EQ(schema_errors(demo_report(), schema()), std::vector<std::string>{});
}

TEST(ReportSchemaTest, WriterAddsNoUndocumentedKey) {
  // With additional keys refused everywhere, the demo's report still validates: every key the
  // writer puts in it is documented in the schema.
  EXPECT_EQ(schema_errors(demo_report(), closed(schema())), std::vector<std::string>{});
}

TEST(ReportSchemaTest, RequiresEveryKeyDesignLists) {
  const std::vector<std::string> pointers = {
      "/schema", "/servo_period", "/robots", "/pairs",
      "/robots/0/name", "/robots/0/length", "/robots/0/duration", "/robots/0/arrival_time",
      "/pairs/0/high", "/pairs/0/low", "/pairs/0/collides", "/pairs/0/box",
      "/pairs/0/box/t_start", "/pairs/0/box/t_end", "/pairs/0/box/s_min", "/pairs/0/box/s_max",
      "/pairs/0/region", "/pairs/0/region/samples", "/pairs/0/region/samples/0/t",
      "/pairs/0/region/samples/0/s", "/pairs/0/tlvstc", "/pairs/0/avoidance",
      "/pairs/0/avoidance/time_delay", "/pairs/0/avoidance/time_delay/paper",
      "/pairs/0/avoidance/time_delay/minimal", "/pairs/0/avoidance/time_delay/arrival_time",
      "/pairs/0/avoidance/speed_reduction", "/pairs/0/avoidance/speed_reduction/arrival_time",
      "/pairs/0/avoidance/speed_reduction/profile", "/pairs/0/avoidance/translations",
      "/pairs/0/avoidance/translations/2/case", "/pairs/0/avoidance/translations/2/direction",
      "/pairs/0/avoidance/translations/2/paper_distance",
      "/pairs/0/avoidance/translations/2/exact_distance",
      "/pairs/0/avoidance/optimal_translation",
      "/pairs/0/avoidance/optimal_translation/vector",
      "/pairs/0/avoidance/optimal_translation/distance", "/pairs/0/certified",
      "/pairs/0/min_clearance"};
  for (const std::string& pointer : pointers) {
    json report = demo_report();
    const auto [parent, key] = split_pointer(pointer);
    ASSERT_EQ(report.at(json::json_pointer(parent)).erase(key), 1U) << pointer;
    EXPECT_THAT(schema_errors(report, schema()),
                Contains((parent.empty() ? "(root)" : parent) + ": missing required key '" +
                         key + "'"))
        << pointer;
  }
}

TEST(ReportSchemaTest, ExtraKeysOfTheWriterAreOptional) {
  const std::vector<std::string> pointers = {
      "/scenario",
      "/pairs/0/region/polygons",
      "/pairs/0/avoidance/time_delay/certified",
      "/pairs/0/avoidance/time_delay/min_clearance",
      "/pairs/0/avoidance/speed_reduction/lower_bound",
      "/pairs/0/avoidance/speed_reduction/method",
      "/pairs/0/avoidance/speed_reduction/certified",
      "/pairs/0/avoidance/translations/0/min_clearance",
      "/pairs/0/avoidance/optimal_translation/certified"};
  json report = demo_report();
  for (const std::string& pointer : pointers) {
    const auto [parent, key] = split_pointer(pointer);
    ASSERT_EQ(report.at(json::json_pointer(parent)).erase(key), 1U) << pointer;
  }
  EXPECT_EQ(schema_errors(report, schema()), std::vector<std::string>{});
  // And the reasons, present only when a result does not exist, are documented.
  const std::string avoidance = "/$defs/pair/properties/avoidance/properties/";
  for (const std::string& p : {avoidance + "time_delay/properties/reason",
                               avoidance + "speed_reduction/properties/reason",
                               avoidance + "optimal_translation/properties/reason",
                               std::string("/$defs/translation/properties/reason")}) {
    EXPECT_EQ(schema().at(json::json_pointer(p)).at("type"), "string") << p;
  }
}

TEST(ReportSchemaTest, AcceptsNullWhereAValueMayNotExistAndKeysAddedLater) {
  json report = demo_report();
  json& pair = report["pairs"][0];
  pair["box"] = nullptr;
  pair["avoidance"]["time_delay"]["minimal"] = nullptr;
  pair["avoidance"]["time_delay"]["arrival_time"] = nullptr;
  pair["avoidance"]["time_delay"]["reason"] = "no collision-free delay up to 3600 s";
  pair["avoidance"]["speed_reduction"]["arrival_time"] = nullptr;
  pair["avoidance"]["speed_reduction"]["lower_bound"] = nullptr;
  pair["avoidance"]["speed_reduction"]["method"] = nullptr;
  pair["avoidance"]["speed_reduction"]["profile"] = json::array();
  pair["avoidance"]["speed_reduction"]["min_clearance"] = nullptr;
  pair["avoidance"]["translations"][1]["exact_distance"] = nullptr;
  pair["avoidance"]["translations"][1]["reason"] = "no collision-free translation up to 10 m";
  pair["avoidance"]["optimal_translation"]["vector"] = nullptr;
  pair["avoidance"]["optimal_translation"]["distance"] = nullptr;
  pair["region"]["samples"] = json::array();
  pair["polygons_of_the_future"] = {{"frame", "translation"}};  // a key added later
  report["generator"] = "a future writer";
  EXPECT_EQ(schema_errors(report, schema()), std::vector<std::string>{});
}

TEST(ReportSchemaTest, RefusesWrongTypesAndShapes) {
  const auto errors_after = [](const std::string& pointer, const json& value) {
    json report = demo_report();
    report.at(json::json_pointer(pointer)) = value;
    return schema_errors(report, schema());
  };
  const std::string tr = "/pairs/0/avoidance/translations/0";
  EXPECT_EQ(errors_after("/pairs/0/collides", "yes"),
            std::vector<std::string>{"/pairs/0/collides: expected type boolean, got string"});
  EXPECT_EQ(errors_after("/pairs/0/box/t_start", "2.88"),
            std::vector<std::string>{"/pairs/0/box/t_start: expected type number, got string"});
  EXPECT_EQ(errors_after("/servo_period", nullptr),
            std::vector<std::string>{"/servo_period: expected type number, got null"});
  EXPECT_EQ(errors_after("/servo_period", 0.0),
            std::vector<std::string>{"/servo_period: expected a number > 0, got 0.0"});
  EXPECT_EQ(errors_after("/pairs/0/min_clearance", nullptr),
            std::vector<std::string>{"/pairs/0/min_clearance: expected type number, got null"});
  EXPECT_EQ(errors_after("/schema", "collmap.report/2"),
            std::vector<std::string>{
                "/schema: expected \"collmap.report/1\", got \"collmap.report/2\""});
  EXPECT_EQ(errors_after(tr + "/case", 5),
            std::vector<std::string>{tr + "/case: expected one of [1,2,3,4], got 5"});
  EXPECT_EQ(errors_after(tr + "/exact_distance", "0.78"),
            std::vector<std::string>{tr + "/exact_distance: expected type number or null, got "
                                          "string"});
  EXPECT_EQ(errors_after(tr + "/direction", json::array({1.0})),
            std::vector<std::string>{tr + "/direction: expected at least 2 items, got 1"});
  EXPECT_EQ(errors_after("/pairs/0/tlvstc/3", json::array({0.03, "0"})),
            std::vector<std::string>{"/pairs/0/tlvstc/3/1: expected type number, got string"});
  EXPECT_EQ(errors_after("/pairs/0/region/polygons/0/outer", json::array()),
            std::vector<std::string>{"/pairs/0/region/polygons/0/outer: expected at least 1 "
                                     "items, got 0"});
  EXPECT_EQ(errors_after("/pairs/0/region/polygons/0/holes", json::array({json::array({json::array({1.0, 2.0})})})),
            std::vector<std::string>{"/pairs/0/region/polygons/0/holes/0: expected at least 3 "
                                     "items, got 1"});
  EXPECT_EQ(errors_after("/pairs/0/region/samples/0/s", json::array()),
            std::vector<std::string>{"/pairs/0/region/samples/0/s: expected at least 1 items, "
                                     "got 0"});
  EXPECT_EQ(errors_after("/pairs/0/avoidance/speed_reduction/profile/0",
                         json::array({0.0, 0.0, 0.0, 0.0})),
            std::vector<std::string>{
                "/pairs/0/avoidance/speed_reduction/profile/0: expected at most 3 items, got 4"});
  EXPECT_EQ(errors_after("/pairs/0/avoidance/speed_reduction/method", "guessed"),
            std::vector<std::string>{"/pairs/0/avoidance/speed_reduction/method: expected one of "
                                     "[\"original\",\"servo_optimal\",\"minimal_delay\",null], "
                                     "got \"guessed\""});
  json three = demo_report();
  three["pairs"][0]["avoidance"]["translations"].erase(3);
  EXPECT_EQ(schema_errors(three, schema()),
            std::vector<std::string>{
                "/pairs/0/avoidance/translations: expected at least 4 items, got 3"});
}

// --- Invariants of the demo's report -------------------------------------------------------------

TEST(ReportInvariantsTest, NumbersArePlainNumbers) {
  // Strings appear only as names, reasons and labels; every other leaf is a number, a boolean or
  // null (a NaN or an infinity would have made the text unparseable or turned into null).
  const std::set<std::string> text_keys = {"schema", "scenario", "high", "low",
                                           "name",   "reason",   "method", "shape",
                                           "frame",  "status",   "passes_first"};
  std::size_t numbers = 0;
  const std::function<void(const json&, const std::string&, const std::string&)> walk =
      [&](const json& node, const std::string& key, const std::string& where) {
        if (node.is_object()) {
          for (const auto& [k, v] : node.items()) walk(v, k, where + "/" + k);
        } else if (node.is_array()) {
          for (std::size_t i = 0; i < node.size(); ++i) {
            walk(node[i], key, where + "/" + std::to_string(i));
          }
        } else if (node.is_string()) {
          EXPECT_EQ(text_keys.count(key), 1U) << where << " is the string " << node.dump();
        } else if (node.is_number()) {
          EXPECT_TRUE(std::isfinite(node.get<double>())) << where;
          ++numbers;
        }
      };
  walk(demo_report(), "", "");
  EXPECT_GT(numbers, 1000U);
}

TEST(ReportInvariantsTest, RobotsMatchTheScenario) {
  const Scenario scenario = read_scenario(scenario_file("paper_table1.yaml"));
  const json& robots = demo_report().at("robots");
  ASSERT_EQ(robots.size(), scenario.robots.size());
  EXPECT_EQ(demo_report().at("servo_period"), scenario.servo_period);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotSpec& spec = scenario.robots[i];
    EXPECT_EQ(robots[i].at("name"), spec.name);
    EXPECT_NEAR(robots[i].at("length").get<double>(),
                (spec.path.points[1] - spec.path.points[0]).norm(), 1e-12);
    // Start delay 0: arrival = duration.
    EXPECT_DOUBLE_EQ(robots[i].at("arrival_time").get<double>(),
                     robots[i].at("duration").get<double>());
  }
}

TEST(ReportInvariantsTest, TlvstcHasOnePointPerServoSample) {
  const double dt = demo_report().at("servo_period").get<double>();
  double t_end = 0.0;
  for (const json& r : demo_report().at("robots")) {
    t_end = std::max(t_end, r.at("arrival_time").get<double>());
  }
  const auto samples = static_cast<std::size_t>(std::ceil(t_end / dt - 1e-9)) + 1;
  const json& curve = demo_pair().at("tlvstc");
  ASSERT_EQ(curve.size(), samples);
  double previous = 0.0;
  for (std::size_t k = 0; k < curve.size(); ++k) {
    EXPECT_NEAR(curve[k][0].get<double>(), static_cast<double>(k) * dt, 1e-9) << k;
    const double s = curve[k][1].get<double>();
    EXPECT_GE(s, previous) << k;
    previous = s;
  }
  EXPECT_EQ(curve[0][1], 0.0);
  EXPECT_NEAR(curve.back()[1].get<double>(), demo_report()["robots"][1]["length"].get<double>(),
              1e-12);
}

TEST(ReportInvariantsTest, RegionSamplesAreSortedIntervalsThatSpanTheBox) {
  const json& pair = demo_pair();
  const json& samples = pair.at("region").at("samples");
  ASSERT_FALSE(samples.empty());
  const double length = demo_report()["robots"][1]["length"].get<double>();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double s_min = kInf, s_max = -kInf, previous_t = -1.0;
  for (const json& sample : samples) {
    const double t = sample.at("t").get<double>();
    EXPECT_GT(t, previous_t);
    previous_t = t;
    const json& intervals = sample.at("s");
    ASSERT_FALSE(intervals.empty()) << "t = " << t;
    double previous_hi = -kInf;
    for (const json& iv : intervals) {
      const double lo = iv[0].get<double>(), hi = iv[1].get<double>();
      EXPECT_LE(lo, hi) << "t = " << t;
      EXPECT_GT(lo, previous_hi) << "t = " << t;
      EXPECT_GE(lo, 0.0) << "t = " << t;
      EXPECT_LE(hi, length) << "t = " << t;
      previous_hi = hi;
      s_min = std::min(s_min, lo);
      s_max = std::max(s_max, hi);
    }
  }
  // The box (docs/algorithms.md): first and last non-empty sample, min and max of all interval
  // ends.
  const json& box = pair.at("box");
  EXPECT_EQ(box.at("t_start"), samples.front().at("t"));
  EXPECT_EQ(box.at("t_end"), samples.back().at("t"));
  EXPECT_EQ(box.at("s_min").get<double>(), s_min);
  EXPECT_EQ(box.at("s_max").get<double>(), s_max);
}

// Even-odd test of (t, s) against a JSON ring [[t, s], ...]; a point within 1e-12 of an edge
// sets *edge. Rings of 1 or 2 vertices are a point or a segment.
bool in_ring(const json& ring, double t, double s, bool* edge) {
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const double at = ring[i][0].get<double>(), as = ring[i][1].get<double>();
    const double bt = ring[j][0].get<double>(), bs = ring[j][1].get<double>();
    const double et = bt - at, es = bs - as, l2 = et * et + es * es;
    const double u = l2 > 0.0 ? std::clamp(((t - at) * et + (s - as) * es) / l2, 0.0, 1.0) : 0.0;
    if (std::hypot(t - (at + u * et), s - (as + u * es)) <= 1e-12) *edge = true;
    if ((as > s) != (bs > s) && t < et * (s - as) / es + at) inside = !inside;
  }
  return inside;
}

bool in_region_polygons(const json& polygons, double t, double s) {
  for (const json& p : polygons) {
    bool edge = false;
    if (!in_ring(p.at("outer"), t, s, &edge) && !edge) continue;
    bool in_hole = false;
    for (const json& h : p.at("holes")) {
      bool hole_edge = false;
      in_hole = in_hole || (in_ring(h, t, s, &hole_edge) && !hole_edge);
    }
    if (edge || !in_hole) return true;
  }
  return false;
}

TEST(ReportInvariantsTest, RegionPolygonsOutlineTheSamplesAndSpanTheBox) {
  const json& pair = demo_pair();
  const json& polygons = pair.at("region").at("polygons");
  ASSERT_FALSE(polygons.empty());
  // The vertices' bounding box is the collision box, exactly.
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0, s0 = t0, s1 = -t0;
  for (const json& p : polygons) {
    for (const json& v : p.at("outer")) {
      t0 = std::min(t0, v[0].get<double>());
      t1 = std::max(t1, v[0].get<double>());
      s0 = std::min(s0, v[1].get<double>());
      s1 = std::max(s1, v[1].get<double>());
    }
  }
  const json& box = pair.at("box");
  EXPECT_EQ(t0, box.at("t_start").get<double>());
  EXPECT_EQ(t1, box.at("t_end").get<double>());
  EXPECT_EQ(s0, box.at("s_min").get<double>());
  EXPECT_EQ(s1, box.at("s_max").get<double>());
  // At every servo sample the polygons hold the interval ends and middles and nothing 1e-6 m
  // beyond an end (unless another interval holds it); empty samples meet no polygon.
  const double dt = demo_report().at("servo_period").get<double>();
  const RegionBySample region(pair, dt);
  const double low_length = demo_report().at("robots").at(1).at("length").get<double>();
  std::size_t probes = 0;
  for (std::size_t k = 0; k < region.at.size(); ++k) {
    const double t = static_cast<double>(k) * dt;
    std::vector<double> ss;
    if (region.at[k] != nullptr) {
      for (const json& iv : *region.at[k]) {
        const double lo = iv[0].get<double>(), hi = iv[1].get<double>();
        ss.insert(ss.end(), {lo, hi, 0.5 * (lo + hi), lo - 1e-6, hi + 1e-6});
      }
    }
    for (int i = 0; i <= 10; ++i) ss.push_back(low_length * i / 10.0);
    for (double s : ss) {
      ASSERT_EQ(in_region_polygons(polygons, t, s), region.contains(k, s)) << "t = " << t << ", s = " << s;
      ++probes;
    }
  }
  EXPECT_GT(probes, 1000U);
}

TEST(ReportInvariantsTest, CollidesIsTheTlvstcMeetingTheRegion) {
  const json& pair = demo_pair();
  const double dt = demo_report().at("servo_period").get<double>();
  const double length = demo_report()["robots"][1]["length"].get<double>();
  const RegionBySample region(pair, dt);
  EXPECT_EQ(pair.at("collides").get<bool>(), hits_with_shift(pair, region, 0, length) > 0);
  EXPECT_TRUE(pair.at("collides").get<bool>());
  // Overlap at a sample leaves no positive clearance to certify.
  EXPECT_FALSE(pair.at("certified").get<bool>());
  EXPECT_LE(pair.at("min_clearance").get<double>(), 0.0);
}

TEST(ReportInvariantsTest, MinimalDelayIsTheSmallestCollisionFreeServoDelay) {
  const json& pair = demo_pair();
  const json& delay = pair.at("avoidance").at("time_delay");
  const double dt = demo_report().at("servo_period").get<double>();
  const double length = demo_report()["robots"][1]["length"].get<double>();
  const double minimal = delay.at("minimal").get<double>();
  const double m_real = minimal / dt;
  const auto m = static_cast<std::size_t>(std::lround(m_real));
  EXPECT_NEAR(m_real, static_cast<double>(m), 1e-6) << "a multiple of the servo period";
  ASSERT_GT(m, 0U);
  const RegionBySample region(pair, dt);
  EXPECT_EQ(hits_with_shift(pair, region, m, length), 0U) << "delayed by " << minimal << " s";
  EXPECT_GT(hits_with_shift(pair, region, m - 1, length), 0U) << "one period less";
  EXPECT_NEAR(delay.at("arrival_time").get<double>(),
              demo_report()["robots"][1]["arrival_time"].get<double>() + minimal, 1e-9);
}

TEST(ReportInvariantsTest, PaperDelayAndDistancesFollowTheirFormulas) {
  const json& pair = demo_pair();
  const json& box = pair.at("box");
  const json& curve = pair.at("tlvstc");
  const double dt = demo_report().at("servo_period").get<double>();
  const double t_start = box.at("t_start").get<double>(), t_end = box.at("t_end").get<double>();
  const double s_min = box.at("s_min").get<double>(), s_max = box.at("s_max").get<double>();
  // t_L(s_min) lies between the last sample before L reaches s_min and the first at or after.
  std::size_t k = 0;
  while (curve[k][1].get<double>() < s_min) ++k;
  ASSERT_GT(k, 0U);
  const double paper = pair["avoidance"]["time_delay"]["paper"].get<double>();
  EXPECT_LE(paper, std::max(0.0, t_end - curve[k - 1][0].get<double>()) + 1e-9);
  EXPECT_GE(paper, std::max(0.0, t_end - curve[k][0].get<double>()) - 1e-9);
  // d3 = max(0, s_max - s_L(t_start)), d4 = max(0, s_L(t_end) - s_min); t_start and t_end are
  // servo times, so s_L there is on the TLVSTC.
  const auto s_at = [&](double t) {
    return curve[static_cast<std::size_t>(std::lround(t / dt))][1].get<double>();
  };
  const json& tr = pair.at("avoidance").at("translations");
  EXPECT_NEAR(tr[2].at("paper_distance").get<double>(), std::max(0.0, s_max - s_at(t_start)),
              1e-9);
  EXPECT_NEAR(tr[3].at("paper_distance").get<double>(), std::max(0.0, s_at(t_end) - s_min),
              1e-9);
}

TEST(ReportInvariantsTest, SpeedReductionAvoidsTheRegionAndArrivesNoLaterThanTheDelay) {
  const json& pair = demo_pair();
  const json& speed = pair.at("avoidance").at("speed_reduction");
  const double dt = demo_report().at("servo_period").get<double>();
  const double length = demo_report()["robots"][1]["length"].get<double>();
  const double arrival = speed.at("arrival_time").get<double>();
  EXPECT_LE(arrival, pair["avoidance"]["time_delay"]["arrival_time"].get<double>() + 1e-9);
  EXPECT_GE(arrival, demo_report()["robots"][1]["arrival_time"].get<double>() - 1e-9)
      << "no timing beats the original, time-optimal one";
  EXPECT_LE(speed.at("lower_bound").get<double>(), arrival + 1e-9);

  const json& profile = speed.at("profile");
  ASSERT_GE(profile.size(), pair.at("tlvstc").size());
  EXPECT_EQ(profile.front(), json::array({0.0, 0.0, 0.0}));
  EXPECT_NEAR(profile.back()[1].get<double>(), length, 1e-9);
  EXPECT_NEAR(profile.back()[2].get<double>(), 0.0, 1e-9);
  EXPECT_GE(profile.back()[0].get<double>(), arrival - 1e-9);
  const RegionBySample region(pair, dt);
  double previous = 0.0;
  for (std::size_t k = 0; k < profile.size(); ++k) {
    const double t = profile[k][0].get<double>(), s = profile[k][1].get<double>();
    EXPECT_NEAR(t, static_cast<double>(k) * dt, 1e-9) << k;
    EXPECT_GE(s, previous) << "t = " << t;
    EXPECT_GE(profile[k][2].get<double>(), -1e-12) << "t = " << t;
    EXPECT_FALSE(region.contains(k, s)) << "t = " << t << ", s = " << s;
    previous = s;
  }
}

TEST(ReportInvariantsTest, TranslationDirectionsAreTheTravelDirections) {
  const Scenario scenario = read_scenario(scenario_file("paper_table1.yaml"));
  const auto unit = [](const RobotSpec& r) {
    const Vec3 d = (r.path.points[1] - r.path.points[0]).normalized();
    return std::vector<double>{d.x(), d.y()};
  };
  const std::vector<double> u_h = unit(scenario.robots[0]), u_l = unit(scenario.robots[1]);
  const std::vector<std::vector<double>> expected = {
      {u_h[0], u_h[1]}, {-u_h[0], -u_h[1]}, {u_l[0], u_l[1]}, {-u_l[0], -u_l[1]}};
  const json& tr = demo_pair().at("avoidance").at("translations");
  ASSERT_EQ(tr.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(tr[i].at("case"), static_cast<int>(i) + 1);
    EXPECT_NEAR(tr[i]["direction"][0].get<double>(), expected[i][0], 1e-9) << "case " << i + 1;
    EXPECT_NEAR(tr[i]["direction"][1].get<double>(), expected[i][1], 1e-9) << "case " << i + 1;
    EXPECT_GE(tr[i].at("paper_distance").get<double>(), 0.0);
    ASSERT_TRUE(tr[i].at("exact_distance").is_number()) << "case " << i + 1;
    EXPECT_GT(tr[i].at("exact_distance").get<double>(), 0.0) << "the pair collides";
  }
}

TEST(ReportInvariantsTest, OptimalTranslationIsNoLongerThanAnyCaseTranslation) {
  const json& avoidance = demo_pair().at("avoidance");
  const json& optimal = avoidance.at("optimal_translation");
  const double x = optimal["vector"][0].get<double>(), y = optimal["vector"][1].get<double>();
  const double distance = optimal.at("distance").get<double>();
  EXPECT_NEAR(distance, std::hypot(x, y), 1e-9);
  EXPECT_GT(distance, 0.0);
  // Each exact case translation is collision-free (within 1e-4 m); the optimum is the shortest
  // one in any direction (within 1e-3 m).
  for (const json& t : avoidance.at("translations")) {
    EXPECT_LE(distance, t.at("exact_distance").get<double>() + 1e-3 + 1e-4) << t.dump();
  }
}

}  // namespace
}  // namespace collmap::cli
