// SPDX-License-Identifier: MIT
// The collmap command run in-process: subcommands, outputs, exit codes and error messages.
#include "cli/cli.hpp"
#include "cli/default_scenario.hpp"

#include "apps/cli_run.hpp"
#include "support/json_schema_check.hpp"
#include "support/temp_folder.hpp"
#include "support/two_robots.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace collmap::cli {
namespace {

using nlohmann::json;
using test_support::read_json_file;
using test_support::read_text_file;
using test_support::schema_errors;
using test_support::TempFolder;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

namespace fs = std::filesystem;

const char* const kRunWithHelp = "Run with --help for more information.\n";

/// The lines of a text.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream is(text);
  for (std::string line; std::getline(is, line);) out.push_back(line);
  return out;
}

/// The comma-separated fields of a CSV line (no quoting in collmap's CSV).
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    const std::size_t count = comma == std::string::npos ? std::string::npos : comma - begin;
    out.push_back(line.substr(begin, count));
    if (comma == std::string::npos) return out;
    begin = comma + 1;
  }
}

using test_support::two_robots;

json report_schema() { return read_json_file(report_schema_file()); }

/// Writes yaml as a scenario file, runs `analyze` and `study velocity` on it, and expects exit
/// code 2, nothing on stdout, nothing written, and exactly "collmap: <file><message>" on stderr.
void expect_bad_scenario(const std::string& yaml, const std::string& message) {
  const TempFolder dir("apps_bad_scenario");
  const std::string file = dir.write("bad.yaml", yaml);
  const std::string expected = "collmap: " + file + message + "\n";
  {
    SCOPED_TRACE("analyze");
    const CliRun r = run_collmap({"analyze", file, "--out", dir.file("out")});
    EXPECT_EQ(r.code, kExitBadInput);
    EXPECT_EQ(r.err, expected);
    EXPECT_EQ(r.out, "");
  }
  {
    SCOPED_TRACE("study velocity");
    const CliRun r = run_collmap({"study", "velocity", file, "--out", dir.file("out")});
    EXPECT_EQ(r.code, kExitBadInput);
    EXPECT_EQ(r.err, expected);
    EXPECT_EQ(r.out, "");
  }
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

// --- Subcommands that succeed --------------------------------------------------------------------

TEST(CliTest, DemoWritesAValidReportAndPrintsTheSummary) {
  const TempFolder dir("apps_demo");
  const std::string out_dir = dir.file("demo");
  const CliRun r = run_collmap({"demo", "--out", out_dir});
  ASSERT_EQ(r.code, kExitDone) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_THAT(r.out, StartsWith("collmap demo: the paper's simulation (Table 1), built in\n"));
  EXPECT_THAT(r.out, HasSubstr("pair r1 (high) / r2 (low): COLLIDES\n"));
  const std::string report_path = (fs::path(out_dir) / "report.json").string();
  EXPECT_THAT(r.out, HasSubstr("\nreport: " + report_path + "\n"));

  const json report = read_json_file(report_path);
  EXPECT_EQ(schema_errors(report, report_schema()), std::vector<std::string>{});
  ASSERT_EQ(report.at("pairs").size(), 1U);
  EXPECT_EQ(report["pairs"][0].at("collides"), true);
  EXPECT_EQ(report["pairs"][0].at("high"), "r1");
  EXPECT_EQ(report["pairs"][0].at("low"), "r2");

  // The demo also writes the scenario it analysed: the paper's, as in data/scenarios.
  EXPECT_EQ(read_text_file((fs::path(out_dir) / "scenario.yaml").string()),
            read_text_file(scenario_file("paper_table1.yaml")));
  EXPECT_EQ(default_scenario_text(), read_text_file(scenario_file("paper_table1.yaml")));
}

TEST(CliTest, AnalyzeFindsEveryPaperTranslationCollisionFree) {
  const TempFolder dir("apps_cases");
  const json schema = report_schema();
  for (int c = 1; c <= 4; ++c) {
    const std::string name = "paper_table1_case" + std::to_string(c) + ".yaml";
    SCOPED_TRACE(name);
    const std::string out_dir = dir.file("case" + std::to_string(c));
    const CliRun r = run_collmap({"analyze", scenario_file(name), "--out", out_dir});
    ASSERT_EQ(r.code, kExitDone) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_THAT(r.out, HasSubstr("pair r1 (high) / r2 (low): no collision\n"));
    EXPECT_THAT(r.out, Not(HasSubstr("COLLIDES")));

    const json report = read_json_file((fs::path(out_dir) / "report.json").string());
    EXPECT_EQ(schema_errors(report, schema), std::vector<std::string>{});
    EXPECT_EQ(report.at("scenario"), scenario_file(name));
    ASSERT_EQ(report.at("pairs").size(), 1U);
    const json& pair = report["pairs"][0];
    EXPECT_EQ(pair.at("collides"), false);

    // docs/algorithms.md: a pair that does not collide needs no delay, no distance and the
    // translation [0, 0]; its speed reduction is the original timing.
    const json& avoidance = pair.at("avoidance");
    EXPECT_EQ(avoidance["time_delay"]["paper"], 0.0);
    EXPECT_EQ(avoidance["time_delay"]["minimal"], 0.0);
    EXPECT_DOUBLE_EQ(avoidance["time_delay"]["arrival_time"].get<double>(),
                     report["robots"][1]["arrival_time"].get<double>());
    EXPECT_DOUBLE_EQ(avoidance["speed_reduction"]["arrival_time"].get<double>(),
                     report["robots"][1]["arrival_time"].get<double>());
    for (const json& t : avoidance.at("translations")) {
      EXPECT_EQ(t.at("paper_distance"), 0.0) << t.dump();
      EXPECT_EQ(t.at("exact_distance"), 0.0) << t.dump();
    }
    EXPECT_EQ(avoidance["optimal_translation"]["vector"], json::array({0.0, 0.0}));
    EXPECT_EQ(avoidance["optimal_translation"]["distance"], 0.0);
  }
}

TEST(CliTest, EveryDataScenarioGivesAValidReport) {
  const TempFolder dir("apps_all");
  const json schema = report_schema();
  std::size_t count = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(COLLMAP_DATA_DIR "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().filename().string());
    const std::string out_dir = dir.file(e.path().stem().string());
    const CliRun r = run_collmap({"analyze", e.path().string(), "--out", out_dir});
    ASSERT_EQ(r.code, kExitDone) << r.err;
    EXPECT_EQ(schema_errors(read_json_file((fs::path(out_dir) / "report.json").string()), schema),
              std::vector<std::string>{});
    ++count;
  }
  EXPECT_GE(count, 8U);
}

TEST(CliTest, AnalyzeJsonPrintsTheReportItWrites) {
  const TempFolder dir("apps_json");
  const std::string out_dir = dir.file("out");
  const CliRun r =
      run_collmap({"analyze", scenario_file("paper_table1.yaml"), "--json", "--out", out_dir});
  ASSERT_EQ(r.code, kExitDone) << r.err;
  EXPECT_EQ(r.err, "");
  json printed;
  ASSERT_NO_THROW(printed = json::parse(r.out)) << r.out.substr(0, 200);
  EXPECT_EQ(schema_errors(printed, report_schema()), std::vector<std::string>{});
  EXPECT_EQ(printed.at("schema"), "collmap.report/1");
  EXPECT_EQ(printed.at("pairs").at(0).at("collides"), true);
  EXPECT_EQ(r.out, read_text_file((fs::path(out_dir) / "report.json").string()));
}

TEST(CliTest, AnalyzeAndDemoAgreeOnThePaperScenario) {
  const TempFolder dir("apps_agree");
  ASSERT_EQ(run_collmap({"demo", "--out", dir.file("demo")}).code, kExitDone);
  ASSERT_EQ(run_collmap({"areas", scenario_file("paper_table1.yaml"), "--out", dir.file("an")})
                .code,
            kExitDone);
  json demo = read_json_file(dir.file("demo/report.json"));
  json analyzed = read_json_file(dir.file("an/report.json"));
  EXPECT_EQ(demo.at("scenario"), "paper_table1.yaml");
  demo.erase("scenario");
  analyzed.erase("scenario");
  EXPECT_EQ(demo, analyzed);
}

TEST(CliTest, StudyVelocityWritesCsvAndJson) {
  const TempFolder dir("apps_study");
  const std::string out_dir = dir.file("study");
  const CliRun r = run_collmap({"study", "velocity", scenario_file("paper_table1.yaml"),
                                "--factors", "0.9,1,1.1", "--out", out_dir});
  ASSERT_EQ(r.code, kExitDone) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_THAT(r.out, StartsWith("velocity study: r1 (high) scaled by f, r2 (low) unchanged\n"));
  const std::string csv_path = (fs::path(out_dir) / "study.csv").string();
  EXPECT_THAT(r.out, HasSubstr("\nstudy: " + csv_path + "\n"));

  const std::vector<std::string> rows = lines_of(read_text_file(csv_path));
  ASSERT_EQ(rows.size(), 4U);
  EXPECT_EQ(rows[0],
            "factor,collides,t_start,t_end,s_min,s_max,paper_d1,paper_d2,paper_d3,paper_d4,"
            "exact_d1,exact_d2,exact_d3,exact_d4,preferred_case");
  const std::vector<std::string> factors = {"0.9", "1", "1.1"};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::vector<std::string> f = fields_of(rows[i + 1]);
    ASSERT_EQ(f.size(), 15U) << rows[i + 1];
    EXPECT_EQ(f[0], factors[i]);
    EXPECT_TRUE(f[1] == "true" || f[1] == "false") << rows[i + 1];
  }
  // At f = 1 the study is the paper's pair: it collides.
  EXPECT_EQ(fields_of(rows[2])[1], "true");

  const json study = read_json_file((fs::path(out_dir) / "study.json").string());
  EXPECT_EQ(study.at("schema"), "collmap.study/1");
  EXPECT_EQ(study.at("high"), "r1");
  EXPECT_EQ(study.at("low"), "r2");
  ASSERT_EQ(study.at("rows").size(), 3U);
  EXPECT_EQ(study["rows"][0].at("factor"), 0.9);
  EXPECT_EQ(study["rows"][1].at("factor"), 1.0);
  EXPECT_EQ(study["rows"][2].at("factor"), 1.1);
  EXPECT_EQ(study["rows"][1].at("collides"), true);
  EXPECT_EQ(study["rows"][1].at("exact_distances").size(), 4U);
}

TEST(CliTest, StudyVelocityTakesThePairByName) {
  const TempFolder dir("apps_study_pair");
  const CliRun r = run_collmap({"study", "velocity", scenario_file("paper_table1.yaml"),
                                "--factors", "1", "--pair", "r1,r2", "--out", dir.file("s")});
  ASSERT_EQ(r.code, kExitDone) << r.err;
  EXPECT_EQ(lines_of(read_text_file(dir.file("s/study.csv"))).size(), 2U);
}

TEST(CliTest, HelpOnTheCommandAndEverySubcommandExitsZero) {
  const CliRun top = run_collmap({"--help"});
  EXPECT_EQ(top.code, kExitDone);
  EXPECT_EQ(top.err, "");
  EXPECT_THAT(top.out, HasSubstr("Usage: collmap [OPTIONS] SUBCOMMAND"));
  for (const char* sub : {"analyze", "demo", "study", "version"}) {
    EXPECT_THAT(top.out, HasSubstr(std::string("\n  ") + sub + " ")) << sub;
  }

  const CliRun analyze = run_collmap({"analyze", "--help"});
  EXPECT_EQ(analyze.code, kExitDone);
  EXPECT_EQ(analyze.err, "");
  EXPECT_THAT(analyze.out, HasSubstr("Usage: collmap analyze [OPTIONS] scenario"));
  EXPECT_THAT(analyze.out, HasSubstr("--json"));
  EXPECT_THAT(analyze.out, HasSubstr("--out"));

  const CliRun velocity = run_collmap({"study", "velocity", "--help"});
  EXPECT_EQ(velocity.code, kExitDone);
  EXPECT_THAT(velocity.out, HasSubstr("Usage: collmap study velocity [OPTIONS] scenario"));
  EXPECT_THAT(velocity.out, HasSubstr("--factors"));
  EXPECT_THAT(velocity.out, HasSubstr("--pair"));

  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"demo", "--help"}, {"study", "--help"}, {"version", "--help"}, {"-h"}}) {
    const CliRun r = run_collmap(args);
    EXPECT_EQ(r.code, kExitDone) << args[0];
    EXPECT_THAT(r.out, HasSubstr("Usage: collmap")) << args[0];
  }
}

TEST(CliTest, PrintsItsVersion) {
  const CliRun flag = run_collmap({"--version"});
  EXPECT_EQ(flag.code, kExitDone);
  EXPECT_EQ(flag.out, "collmap 0.1.0\n");
  const CliRun sub = run_collmap({"version"});
  EXPECT_EQ(sub.code, kExitDone);
  EXPECT_THAT(sub.out, StartsWith("collmap 0.1.0\n"));
  EXPECT_THAT(sub.out, HasSubstr("FCL "));
}

// --- Scenario errors through the command ---------------------------------------------------------

TEST(CliTest, ValidBaseScenarioIsAccepted) {
  // The error tests below change one line of this scenario.
  const TempFolder dir("apps_base");
  const std::string file = dir.write("ok.yaml", two_robots());
  const CliRun r = run_collmap({"analyze", file, "--out", dir.file("out")});
  EXPECT_EQ(r.code, kExitDone) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(CliTest, RefusesUnknownKey) {
  expect_bad_scenario(two_robots("{type: disc, radus: 0.3}"),
                      ":9: robots[1].shape: unknown key 'radus'");
  expect_bad_scenario(two_robots() + "speed: 3\n", ":12: unknown key 'speed'");
}

TEST(CliTest, RefusesWrongType) {
  expect_bad_scenario(two_robots("{type: disc, radius: 0.3}",
                                 "{type: line, points: [[1, -1], [1, 1]]}",
                                 "{vmax: fast, accel: 0.5}"),
                      ":11: robots[1].profile.vmax: expected a number, got 'fast'");
  expect_bad_scenario(two_robots("{type: disc, radius: \"0.3\"}"),
                      ":9: robots[1].shape.radius: expected a number, got '0.3' (quoted)");
}

TEST(CliTest, RefusesNonPositiveRadius) {
  expect_bad_scenario(two_robots("{type: disc, radius: 0}"),
                      ":9: robots[1].shape.radius: must be a number > 0 m, got 0");
  expect_bad_scenario(two_robots("{type: disc, radius: -0.3}"),
                      ":9: robots[1].shape.radius: must be a number > 0 m, got -0.3");
}

TEST(CliTest, RefusesBadUrdfRobotsWithExitTwoAndNothingElsePrinted) {
  const std::string burger =
      std::string(COLLMAP_DATA_DIR) + "/robots/turtlebot3_description/urdf/turtlebot3_burger.urdf";
  expect_bad_scenario(two_robots("{type: urdf, file: " + burger + ", link: wheel}"),
                      ":9: robots[1].shape.link: URDF file '" + burger +
                          "' has no link 'wheel' (its links: base_footprint, base_link, "
                          "base_scan, caster_back_link, imu_link, wheel_left_link, "
                          "wheel_right_link)");
  // urdfdom's own report of the problem is in the message, not printed by it.
  const TempFolder dir("apps_bad_urdf");
  const std::string joint = dir.write(
      "joint.urdf",
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
      "<joint name=\"j\" type=\"hinge\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>");
  expect_bad_scenario(two_robots("{type: urdf, file: " + joint + "}"),
                      ":9: robots[1].shape.file: URDF file '" + joint +
                          "' is not a valid URDF: Joint [j] has no known type [hinge]; joint xml "
                          "is not initialized correctly");
}

TEST(CliTest, RefusesZeroLengthPath) {
  expect_bad_scenario(two_robots("{type: disc, radius: 0.3}",
                                 "{type: line, points: [[1, 1], [1, 1]]}"),
                      ":10: robots[1].path.points: path has zero length: all points coincide");
}

TEST(CliTest, RefusesNaN) {
  expect_bad_scenario(two_robots("{type: disc, radius: .nan}"),
                      ":9: robots[1].shape.radius: must be a finite number, got nan");
  expect_bad_scenario(two_robots("{type: disc, radius: 0.3}",
                                 "{type: line, points: [[1, -1], [1, .NaN]]}"),
                      ":10: robots[1].path.points[1][1]: must be a finite number, got nan");
}

TEST(CliTest, RefusesABillionSamplesBeforeAttemptingThem) {
  // Both robots take 4 s; a servo period of 4 ns asks for 10^9 + 1 samples.
  std::string yaml = two_robots();
  yaml.replace(yaml.find("servo_period: 0.01"), 18, "servo_period: 4.0e-9");
  expect_bad_scenario(yaml,
                      ":2: servo_period: 4e-09 s over the latest arrival (4 s) makes 1000000001 "
                      "samples; an analysis of 2 robots and 1 pair holds 3 rows per sample (1 per "
                      "robot and disc pair, 25 per other pair of parts, plus 5 per obstacle and 1 "
                      "per 200 mesh triangles): 3000000003 sample rows, over the budget of "
                      "1500000 (what fits in 2 GB and about a minute): lengthen servo_period");
}

TEST(CliTest, RefusesMissingScenarioFile) {
  const TempFolder dir("apps_missing");
  const std::string file = dir.file("no_such_scenario.yaml");
  const std::string expected =
      "collmap: " + file + ": cannot read the scenario file (No such file or directory)\n";
  const CliRun analyze = run_collmap({"analyze", file, "--out", dir.file("out")});
  EXPECT_EQ(analyze.code, kExitBadInput);
  EXPECT_EQ(analyze.err, expected);
  EXPECT_EQ(analyze.out, "");
  const CliRun study = run_collmap({"study", "velocity", file, "--out", dir.file("out")});
  EXPECT_EQ(study.code, kExitBadInput);
  EXPECT_EQ(study.err, expected);
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

// --- Bad arguments -------------------------------------------------------------------------------

TEST(CliTest, RefusesBadFactors) {
  const TempFolder dir("apps_factors");
  const auto study = [&](const std::string& factors) {
    return run_collmap({"study", "velocity", scenario_file("paper_table1.yaml"), "--factors",
                        factors, "--out", dir.file("out")});
  };
  const std::string prefix = "collmap: --factors: expected numbers > 0 separated by commas, got ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"0,1", "'0'"}, {"abc", "'abc'"}, {"1,-2", "'-2'"}, {"1,nan", "'nan'"},
      {"1.5x", "'1.5x'"}, {"1,,2", "''"}, {"1,", "''"}, {",1", "''"}};
  for (const auto& [factors, got] : cases) {
    const CliRun r = study(factors);
    EXPECT_EQ(r.code, kExitBadInput) << factors;
    EXPECT_EQ(r.err, prefix + got + "\n") << factors;
    EXPECT_EQ(r.out, "") << factors;
  }
  const CliRun empty = study("");
  EXPECT_EQ(empty.code, kExitBadInput);
  EXPECT_EQ(empty.err, "collmap: --factors: expected at least one factor\n");
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

TEST(CliTest, RefusesUnknownPairName) {
  const TempFolder dir("apps_pair");
  const std::string file = scenario_file("paper_table1.yaml");
  const auto study = [&](const std::string& pair) {
    return run_collmap({"study", "velocity", file, "--pair", pair, "--out", dir.file("out")});
  };
  const CliRun unknown = study("r1,r9");
  EXPECT_EQ(unknown.code, kExitBadInput);
  EXPECT_EQ(unknown.err, "collmap: --pair: no robot named 'r9' in " + file + "\n");
  const CliRun reversed = study("r2,r1");
  EXPECT_EQ(reversed.code, kExitBadInput);
  EXPECT_EQ(reversed.err,
            "collmap: --pair: 'r2' must come before 'r1' in priority order\n");
  const CliRun one = study("r1");
  EXPECT_EQ(one.code, kExitBadInput);
  EXPECT_EQ(one.err, "collmap: --pair: expected HIGH,LOW (two robot names), got 'r1'\n");
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

TEST(CliTest, StudyNeedsTwoRobots) {
  const TempFolder dir("apps_one_robot");
  const std::string file = dir.write("one.yaml",
                                     "collmap: 1\n"
                                     "robots:\n"
                                     "  - name: r1\n"
                                     "    shape: {type: disc, radius: 0.3}\n"
                                     "    path: {type: line, points: [[0, 0], [1, 0]]}\n"
                                     "    profile: {vmax: 1, accel: 0.5}\n");
  const CliRun r = run_collmap({"study", "velocity", file, "--out", dir.file("out")});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_EQ(r.err, "collmap: " + file + ": robots: a study needs at least 2 robots, got 1\n");
  // A single robot is a valid scenario to analyse: it has no pairs.
  const CliRun a = run_collmap({"analyze", file, "--out", dir.file("out")});
  EXPECT_EQ(a.code, kExitDone) << a.err;
  EXPECT_EQ(read_json_file(dir.file("out/report.json")).at("pairs"), json::array());
}

TEST(CliTest, RefusesUnknownSubcommand) {
  const CliRun top = run_collmap({"frobnicate"});
  EXPECT_EQ(top.code, kExitBadInput);
  EXPECT_EQ(top.err, "collmap: unknown subcommand 'frobnicate'\n" + std::string(kRunWithHelp));
  EXPECT_EQ(top.out, "");
  const CliRun study = run_collmap({"study", "frobnicate"});
  EXPECT_EQ(study.code, kExitBadInput);
  EXPECT_EQ(study.err, "collmap: unknown subcommand 'frobnicate'\n" + std::string(kRunWithHelp));
}

TEST(CliTest, RefusesMissingSubcommandAndPositional) {
  const CliRun none = run_collmap({});
  EXPECT_EQ(none.code, kExitBadInput);
  EXPECT_THAT(none.err, HasSubstr("A subcommand is required"));
  const CliRun study = run_collmap({"study"});
  EXPECT_EQ(study.code, kExitBadInput);
  EXPECT_THAT(study.err, HasSubstr("A subcommand is required"));
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"analyze"}, {"study", "velocity"}}) {
    const CliRun r = run_collmap(args);
    EXPECT_EQ(r.code, kExitBadInput) << args.back();
    EXPECT_THAT(r.err, HasSubstr("scenario is required")) << args.back();
    EXPECT_THAT(r.err, HasSubstr(kRunWithHelp)) << args.back();
    EXPECT_EQ(r.out, "") << args.back();
  }
}

TEST(CliTest, RefusesUnexpectedArguments) {
  const TempFolder dir("apps_extra");
  const CliRun extra = run_collmap({"demo", "--bogus", "--out", dir.file("out")});
  EXPECT_EQ(extra.code, kExitBadInput);
  EXPECT_THAT(extra.err, HasSubstr("--bogus"));
  const CliRun two = run_collmap({"analyze", scenario_file("paper_table1.yaml"), "more.yaml",
                                  "--out", dir.file("out")});
  EXPECT_EQ(two.code, kExitBadInput);
  EXPECT_THAT(two.err, HasSubstr("more.yaml"));
  const CliRun no_value = run_collmap({"analyze", scenario_file("paper_table1.yaml"), "--out"});
  EXPECT_EQ(no_value.code, kExitBadInput);
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

// The samples of a mesh pair's region on two threads: the same report, byte for byte.
TEST(CliTest, AnalyzeOnTwoThreadsWritesTheSameReport) {
  const TempFolder dir("apps_analyze_jobs");
  const std::string scenario = scenario_file("mir100_vs_jackal.yaml");
  const CliRun one = run_collmap({"analyze", scenario, "--out", dir.file("one"), "--quiet"});
  const CliRun two =
      run_collmap({"analyze", scenario, "--out", dir.file("two"), "--jobs", "2", "--quiet"});
  ASSERT_EQ(one.code, kExitDone) << one.err;
  ASSERT_EQ(two.code, kExitDone) << two.err;
  const std::string report = read_text_file(dir.file("one/report.json"));
  EXPECT_GT(report.size(), 1000u);
  EXPECT_EQ(read_text_file(dir.file("two/report.json")), report);
  for (const char* bad : {"0", "257", "two"}) {
    const CliRun r = run_collmap({"analyze", scenario, "--out", dir.file("bad"), "--jobs", bad});
    EXPECT_EQ(r.code, kExitBadInput) << bad;
    EXPECT_THAT(r.err, HasSubstr("--jobs")) << bad;
    EXPECT_FALSE(fs::exists(dir.file("bad"))) << bad;
  }
}

TEST(CliTest, RefusesAnOutputFolderThatIsAFile) {
  const TempFolder dir("apps_out_file");
  const std::string blocker = dir.write("blocker", "not a folder\n");
  const CliRun r = run_collmap({"analyze", scenario_file("paper_table1.yaml"), "--out", blocker});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_THAT(r.err, StartsWith("collmap: " + blocker + ": cannot create the output folder ("));
  EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace collmap::cli

namespace collmap::cli {
namespace {

TEST(CliAreasTest, AreasWritesAValidReportWithCollisionAndFreeAreas) {
  const TempFolder dir("apps_areas");
  const std::string out_dir = dir.file("out");
  const CliRun r = run_collmap({"areas", scenario_file("paper_table1.yaml"), "--out", out_dir});
  ASSERT_EQ(r.code, kExitDone) << r.err;
  EXPECT_NE(r.out.find("collision area"), std::string::npos) << r.out;
  const json report = read_json_file((fs::path(out_dir) / "report.json").string());
  EXPECT_EQ(schema_errors(report, report_schema()), std::vector<std::string>{});
  const json& areas = report.at("pairs").at(0).at("areas");
  EXPECT_EQ(areas.at("frame"), "translation");
  ASSERT_FALSE(areas.at("collision").empty());
  EXPECT_EQ(areas.at("free").size(), 2u);  // the paper's areas B and C
  // The area's optimal translation agrees with the exact disc search (0.565 m) within the
  // area tolerance.
  const json& v = areas.at("optimal_translation");
  const double d = std::hypot(v.at(0).get<double>(), v.at(1).get<double>());
  const double exact = report.at("pairs").at(0).at("avoidance").at("optimal_translation").at(
      "distance").get<double>();
  EXPECT_NEAR(d, exact, 1e-3);
}

// The collision area's size as `collmap areas` prints it ("collision area X m^2").
double printed_collision_size(const std::string& out) {
  const std::size_t at = out.find("collision area ");
  return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 15));
}

TEST(CliAreasTest, ProjectionFootprintIsSmallerThanTheHullForANonConvexMesh) {
  // The Crazyflie's X-shaped mesh (scaled to 0.5 m) beside a tall post: its outline is far from
  // convex, so the default --footprint projection finds a smaller area than --footprint hull.
  const TempFolder dir("apps_areas_footprint");
  const std::string scenario = dir.file("quad.yaml");
  std::ofstream(scenario) << "collmap: 1\nservo_period: 0.01\nrobots:\n"
                             "  - name: quad\n    shape: {type: mesh, file: "
                          << scenario_file("../meshes/cf.obj")
                          << ", scale: 5, offset: [0, 0, 0.1]}\n"
                             "    path: {type: line, points: [[0, 0], [1.5, 0]]}\n"
                             "    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}\n"
                             "  - name: post\n    shape: {type: box, size: [0.04, 0.04, 1.0]}\n"
                             "    path: {type: line, points: [[0.3, 0.1], [1.5, 0.1]]}\n"
                             "    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}\n";
  const CliRun hull = run_collmap({"areas", scenario, "--footprint", "hull", "--out", dir.file("hull")});
  ASSERT_EQ(hull.code, kExitDone) << hull.err;
  const CliRun projection =
      run_collmap({"areas", scenario, "--out", dir.file("projection")});
  ASSERT_EQ(projection.code, kExitDone) << projection.err;
  const double h = printed_collision_size(hull.out), p = printed_collision_size(projection.out);
  EXPECT_GT(p, 0.3) << projection.out;
  EXPECT_LT(p, h - 0.02) << hull.out << projection.out;
  const CliRun bad = run_collmap({"areas", scenario, "--footprint", "convex", "--out", dir.file("bad")});
  EXPECT_EQ(bad.code, kExitBadInput);
  EXPECT_NE(bad.err.find("--footprint: expected hull or projection, got 'convex'"), std::string::npos)
      << bad.err;
}

TEST(CliAreasTest, AreasRefusesABadWindow) {
  const TempFolder dir("apps_areas_bad");
  const CliRun r = run_collmap({"areas", scenario_file("paper_table1.yaml"), "--window", "1,2,3",
                                "--out", dir.file("out")});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("--window"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace collmap::cli
