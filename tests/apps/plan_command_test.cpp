// SPDX-License-Identifier: MIT
// `collmap plan` and `collmap generate warehouse` run in-process.
#include "cli/plan_command.hpp"

#include "apps/cli_run.hpp"
#include "cli/cli.hpp"
#include "studies/warehouse_generator.hpp"
#include "support/json_schema_check.hpp"
#include "support/temp_folder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>

namespace collmap::cli {
namespace {

using nlohmann::json;
using test_support::read_json_file;
using test_support::read_text_file;
using test_support::schema_errors;
using test_support::TempFolder;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

TEST(PlanCommandTest, PlanWritesAResolvedScenarioAReportAndTrajectories) {
  const TempFolder dir("apps_plan");
  const std::string scenario = dir.file("w.yaml");
  const CliRun g =
      run_collmap({"generate", "warehouse", "--robots", "6", "--seed", "2", "-o", scenario});
  ASSERT_EQ(g.code, kExitDone) << g.err;
  EXPECT_EQ(g.out, "warehouse of 6 robots (seed 2): " + scenario + "\n");
  const std::string out = dir.file("out");
  const CliRun r = run_collmap({"plan", scenario, "--out", out, "--jobs", "2"});
  ASSERT_EQ(r.code, kExitDone) << r.err << r.out;
  EXPECT_THAT(r.out, HasSubstr("plan of 6 robots in "));
  EXPECT_THAT(r.out, HasSubstr("pairs that can meet certified collision-free (15 pairs in all)"));

  // resolved.yaml is a valid scenario of the same robots.
  const Scenario resolved = read_scenario((fs::path(out) / "resolved.yaml").string());
  ASSERT_EQ(resolved.robots.size(), 6u);
  // report.json: a valid collmap report with every robot's plan and the final check.
  const json report = read_json_file((fs::path(out) / "report.json").string());
  EXPECT_EQ(schema_errors(report, read_json_file(report_schema_file())), std::vector<std::string>{});
  EXPECT_EQ(report["plan"]["all_certified"], true);
  EXPECT_EQ(report["plan"]["pairs_possible"], 15);
  EXPECT_EQ(report["pairs"].size(), 15u);  // <= kPlanPairsLimit robots: full pair analyses
  for (const json& p : report["pairs"]) EXPECT_EQ(p["collides"], false) << p["high"] << p["low"];
  for (const json& robot : report["robots"]) {
    EXPECT_EQ(robot["plan"]["resolved"], true);
    EXPECT_TRUE(robot["plan"]["chosen"]["method"].is_string());
  }
  // trajectories.csv: a row per robot and servo sample from 0 to the latest arrival.
  const std::string csv = read_text_file((fs::path(out) / "trajectories.csv").string());
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "robot,t,x,y,z,yaw");
  double latest = 0.0;
  for (const json& robot : report["robots"]) latest = std::max(latest, robot["arrival_time"].get<double>());
  const std::size_t per_robot = static_cast<std::size_t>(std::ceil(latest / 0.01 - 1e-9)) + 1;
  std::size_t rows = 0;
  std::set<std::string> names;
  while (std::getline(lines, line)) {
    ++rows;
    names.insert(line.substr(0, line.find(',')));
  }
  EXPECT_EQ(rows, 6 * per_robot);
  EXPECT_EQ(names.size(), 6u);
  // Planning the resolved scenario again changes nothing.
  const CliRun again = run_collmap({"plan", (fs::path(out) / "resolved.yaml").string(), "--out",
                                    dir.file("again")});
  ASSERT_EQ(again.code, kExitDone) << again.err;
  EXPECT_THAT(again.out, HasSubstr(": 0 changed, 0 unresolved\n"));
}

TEST(PlanCommandTest, UnresolvableRobotsExitOneWithTheReasons) {
  const TempFolder dir("apps_plan_fail");
  // r2 must cross r1's parking place after r1 parked there: only a new path could help, and
  // the limits forbid any translation and any late arrival (so also every detour).
  const std::string file = dir.write("s.yaml",
                                     "collmap: 1\n"
                                     "robots:\n"
                                     "  - name: r1\n"
                                     "    shape: {type: disc, radius: 0.3}\n"
                                     "    path: {type: line, points: [[0, 0], [2, 0]]}\n"
                                     "    profile: {vmax: 1, accel: 0.5}\n"
                                     "  - name: r2\n"
                                     "    shape: {type: disc, radius: 0.3}\n"
                                     "    path: {type: line, points: [[2, -1], [2, 1]]}\n"
                                     "    profile: {vmax: 1, accel: 0.5, start_delay: 5}\n"
                                     "    limits: {max_translation: 0, max_delay: 0}\n");
  const CliRun r = run_collmap({"plan", file, "--out", dir.file("out")});
  EXPECT_EQ(r.code, kExitFailed) << r.err;
  EXPECT_THAT(r.out, HasSubstr("  r2: UNRESOLVED (no method was accepted)\n"));
  EXPECT_THAT(r.out, HasSubstr("NOT all certified"));
}

TEST(PlanCommandTest, AServoProfileIsAnalysedPlannedAndWrittenFromItsOwnTiming) {
  // The low robot waits 2 s on its servo profile, then crosses the high robot at t = 3.5 s.
  const TempFolder dir("apps_plan_servo");
  const std::string scenario = scenario_file("servo_waits_then_crosses.yaml");
  const CliRun a = run_collmap({"analyze", scenario, "--out", dir.file("analysis")});
  ASSERT_EQ(a.code, kExitDone) << a.err;
  EXPECT_THAT(a.out, HasSubstr("  low: path 2.500 m, travel time 3.00 s, arrival 5.00 s\n"));
  EXPECT_THAT(a.out, HasSubstr("COLLIDES"));
  EXPECT_THAT(a.out, HasSubstr("time delay           paper 0.85 s, minimal 0.70 s -> arrival "
                               "5.70 s, certified"));
  const json report = read_json_file(dir.file("analysis") + "/report.json");
  EXPECT_EQ(schema_errors(report, read_json_file(report_schema_file())),
            std::vector<std::string>{});
  EXPECT_NEAR(report["robots"][1]["arrival_time"].get<double>(), 5.0, 1e-12);
  EXPECT_NE(report["pairs"][0]["avoidance"]["speed_reduction"]["method"], "original");
  EXPECT_NEAR(report["pairs"][0]["avoidance"]["time_delay"]["minimal"].get<double>(), 0.7, 1e-9);

  // plan: the robot keeps a servo profile (delayed, or on a moved path, or a servo speed
  // reduction) and arrives no earlier than its own timing does.
  const std::string out = dir.file("out");
  const CliRun p = run_collmap({"plan", scenario, "--out", out});
  ASSERT_EQ(p.code, kExitDone) << p.err << p.out;
  EXPECT_THAT(p.out, ::testing::Not(HasSubstr("low: none")));
  const std::string resolved_file = (fs::path(out) / "resolved.yaml").string();
  const Scenario resolved = read_scenario(resolved_file);
  EXPECT_EQ(resolved.robots[1].profile.type, ProfileSpec::Type::Servo);
  const json plan = read_json_file((fs::path(out) / "report.json").string());
  EXPECT_GE(plan["robots"][1]["arrival_time"].get<double>(), 5.0);
  EXPECT_EQ(plan["pairs"][0]["collides"], false);

  // Planned again, the resolved scenario changes nothing: the same resolved.yaml.
  const std::string again = dir.file("again");
  const CliRun q = run_collmap({"plan", resolved_file, "--out", again});
  ASSERT_EQ(q.code, kExitDone) << q.err << q.out;
  EXPECT_THAT(q.out, HasSubstr("  low: none ("));
  EXPECT_THAT(q.out, HasSubstr(": 0 changed, 0 unresolved\n"));
  EXPECT_EQ(read_text_file((fs::path(again) / "resolved.yaml").string()),
            read_text_file(resolved_file));
}

TEST(PlanCommandTest, BadValuesExitTwo) {
  const CliRun r = run_collmap({"generate", "warehouse", "--robots", "0"});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_EQ(r.err, "collmap: --robots: expected 1 to 100000 robots, got 0\n");
  const CliRun p = run_collmap({"generate", "warehouse", "--policy", "fast"});
  EXPECT_EQ(p.code, kExitBadInput);
  EXPECT_EQ(p.err,
            "collmap: --policy: expected auto, delay, speed, translate or optimal, got 'fast'\n");
  const CliRun j = run_collmap({"plan", "x.yaml", "--jobs", "0"});
  EXPECT_EQ(j.code, kExitBadInput);
  EXPECT_THAT(j.err, HasSubstr("--jobs"));
}

TEST(WarehouseGeneratorTest, SameSeedSameScenarioAndStationsApart) {
  WarehouseOptions o;
  o.robots = 200;
  o.seed = 9;
  const Scenario a = generate_warehouse(o);
  EXPECT_EQ(format_scenario(a), format_scenario(generate_warehouse(o)));
  o.seed = 10;
  EXPECT_NE(format_scenario(a), format_scenario(generate_warehouse(o)));
  // Every start and end station is at least 1 m from every other (parked robots never touch).
  std::vector<Vec3> stations;
  for (const RobotSpec& r : a.robots) {
    stations.push_back(r.path.points.front());
    stations.push_back(r.path.points.back());
  }
  for (std::size_t i = 0; i < stations.size(); ++i) {
    for (std::size_t j = i + 1; j < stations.size(); ++j) {
      EXPECT_GE((stations[i] - stations[j]).norm(), 1.0 - 1e-9) << i << " " << j;
    }
  }
  // Inside the workspace.
  ASSERT_TRUE(a.workspace);
  for (const RobotSpec& r : a.robots) {
    for (const Vec3& p : r.path.points) {
      EXPECT_GT(p.x() - 0.3, a.workspace->min.x());
      EXPECT_GT(p.y() - 0.3, a.workspace->min.y());
      EXPECT_LT(p.x() + 0.3, a.workspace->max.x());
      EXPECT_LT(p.y() + 0.3, a.workspace->max.y());
    }
  }
}

}  // namespace
}  // namespace collmap::cli
