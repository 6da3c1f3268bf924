// SPDX-License-Identifier: MIT
#include "studies/compare_scenarios.hpp"
#include "studies/compare_study.hpp"

#include "cli_run.hpp"
#include "support/temp_folder.hpp"

#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/core/scenario.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace collmap::cli {
namespace {

using test_support::read_text_file;
using test_support::TempFolder;
using ::testing::HasSubstr;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream is(text);
  for (std::string line; std::getline(is, line);) out.push_back(line);
  return out;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    out.push_back(line.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return out;
}

// The collmap rows of a results.csv without their measured compute_time_s (column 6).
std::vector<std::string> collmap_rows(const std::string& csv) {
  std::vector<std::string> out;
  for (const std::string& line : lines_of(csv)) {
    std::vector<std::string> f = fields_of(line);
    if (f.size() != 10 || f[2] != "collmap") continue;
    f[5] = "";
    std::string joined;
    for (const std::string& x : f) joined += x + ",";
    out.push_back(joined);
  }
  return out;
}

TEST(CompareScenariosTest, SameSeedSameScenariosOtherSeedOthers) {
  for (const char* family : {"crossing", "head-on", "overtaking", "mixed"}) {
    const auto a = generate_scenarios(family, 5, 3);
    const auto b = generate_scenarios(family, 5, 3);
    const auto c = generate_scenarios(family, 5, 4);
    ASSERT_EQ(a.size(), 5u);
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(format_scenario(a[i].scenario), format_scenario(b[i].scenario));
      EXPECT_NE(format_scenario(a[i].scenario), format_scenario(c[i].scenario));
      EXPECT_EQ(a[i].scenario.robots.size(), 2u);
      EXPECT_LE(a[i].scenario.obstacles.size(), 2u);
      // The text reads back to the same scenario.
      const Scenario back = parse_scenario(format_scenario(a[i].scenario), a[i].name + ".yaml");
      EXPECT_EQ(format_scenario(back), format_scenario(a[i].scenario));
    }
  }
  const auto mixed = generate_scenarios("mixed", 3, 1);
  EXPECT_EQ(mixed[0].family, "crossing");
  EXPECT_EQ(mixed[1].family, "head-on");
  EXPECT_EQ(mixed[2].family, "overtaking");
  EXPECT_EQ(mixed[1].name, "head-on_001");
}

TEST(CompareScenariosTest, MostGeneratedCrossingsCollide) {
  int colliding = 0;
  for (const StudyScenario& st : generate_scenarios("crossing", 10, 1)) {
    const auto robots = analysis::make_robots(st.scenario);
    const auto grid = analysis::scenario_grid(st.scenario, robots);
    analysis::AnalysisOptions fast;
    const auto pa = analysis::analyze_pair(robots, {}, 0, 1, grid, fast);
    colliding += pa.collides;
  }
  EXPECT_GE(colliding, 7);
}

TEST(CompareStudyTest, SummaryRatiosByHand) {
  // One scenario: collmap's delay (certified, arrives at 10 s, 1 ms) and translation (certified,
  // 9 s, 10 ms), an uncertified method that would arrive first, and two planners.
  auto row = [](const std::string& method, const std::string& family, bool certified,
                double arrival, double time) {
    MethodResult r;
    r.scenario = "s";
    r.method = method;
    r.family = family;
    r.success = true;
    r.certified = certified;
    r.arrival_time = arrival;
    r.compute_time = time;
    return r;
  };
  std::vector<MethodResult> rows{row("minimal_delay", "collmap", true, 10.0, 0.001),
                                 row("optimal_translation", "collmap", true, 9.0, 0.01),
                                 row("translation_1_exact", "collmap", false, 8.0, 0.0001)};
  MethodResult a = row("RRT", "ompl", true, 9.1, 2.0);
  a.matched = true;
  a.time_to_match = 1.5;
  a.time_to_first_solution = 0.002;
  a.time_to_first_certified = 0.05;
  MethodResult b = row("SST", "ompl", true, 9.9, 4.0);
  b.time_to_match = 3.0;  // the limit: never matched
  b.time_to_first_solution = 0.004;
  b.time_to_first_certified = 0.07;
  rows.push_back(a);
  rows.push_back(b);
  const std::string text = compare_summary(rows);
  // Best certified: 9 s by the translation (10 ms); the fastest certified method took 1 ms;
  // OMPL's best certified arrival 9.1 s: quality 9.1 / 9 = 1.011.
  EXPECT_THAT(text, HasSubstr("collmap's best certified arrival = 1.011 (1 scenarios"));
  EXPECT_THAT(text, HasSubstr("best certified method = 0.01 s, of its fastest certified method "
                              "(a first solution, any arrival) = 0.001 s"));
  EXPECT_THAT(text, HasSubstr("RRT: median time to match / collmap compute time = 150 (1 of 1 "
                              "runs matched), median time to first solution = 0.002 s (1 solved), "
                              "to the first certified re-timed one = 0.05 s (1)"));
  EXPECT_THAT(text, HasSubstr("SST: median time to match / collmap compute time = 300 (0 of 1"));
  EXPECT_THAT(text, HasSubstr("all planners: median time to match / collmap compute time = 225"));
}

TEST(CompareStudyTest, EveryOmplSuccessIsCertifiedAndRowsAreComplete) {
  const auto scenarios = generate_scenarios("mixed", 3, 2);
  CompareOptions options;
  options.planners = {"RRTConnect", "KPIECE1"};
  options.time_limit = 0.3;
  const std::vector<MethodResult> rows = run_study(scenarios, {0, 1, 2}, options);
  ASSERT_EQ(rows.size(), 3u * (13u + 2u));
  int ompl_successes = 0;
  for (const MethodResult& r : rows) {
    if (r.family == "ompl") {
      ASSERT_TRUE(r.time_to_match.has_value());
      // A match within the run, else the limit (or the run, when re-timing overran it).
      if (r.matched) {
        EXPECT_LE(*r.time_to_match, r.compute_time);
      } else {
        EXPECT_GE(*r.time_to_match, options.time_limit);
      }
      if (r.success) {
        ++ompl_successes;
        EXPECT_TRUE(r.certified) << r.scenario << " " << r.method;
        // OMPL's raw solution first, then its certified re-timing.
        ASSERT_TRUE(r.time_to_first_solution && r.time_to_first_certified);
        EXPECT_GT(*r.time_to_first_certified, *r.time_to_first_solution);
        ASSERT_TRUE(r.raw_arrival_time.has_value());
        EXPECT_TRUE(r.arrival_time && r.path_length && r.max_deviation);
      }
    } else {
      EXPECT_EQ(r.family, "collmap");
      EXPECT_FALSE(r.time_to_match.has_value());
      EXPECT_EQ(r.success, r.arrival_time.has_value()) << r.method;
    }
  }
  EXPECT_GT(ompl_successes, 0);
  // The certified optimal translation: never shorter than the exact one, always certified.
  std::map<std::string, const MethodResult*> exact;
  for (const MethodResult& r : rows) {
    if (r.method == "optimal_translation") exact[r.scenario] = &r;
  }
  int certified_rows = 0;
  for (const MethodResult& r : rows) {
    if (r.method != "optimal_translation_certified" || !r.success) continue;
    ++certified_rows;
    EXPECT_TRUE(r.certified);
    const MethodResult* e = exact.at(r.scenario);
    ASSERT_TRUE(e->success);
    EXPECT_GE(*r.max_deviation, *e->max_deviation - 1e-12) << r.scenario;
    EXPECT_LE(*r.max_deviation, *e->max_deviation + 0.05) << r.scenario;
  }
  EXPECT_EQ(certified_rows, 3);
}

TEST(CompareCliTest, WritesCsvLogFiguresAndScenarioFiles) {
  TempFolder dir("compare");
  const CliRun r = run_collmap({"compare", "--generate", "2", "--seed", "7", "--family", "mixed",
                                "--planners", "RRTConnect,RRT", "--time-limit", "0.2", "--out",
                                dir.path().string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> lines = lines_of(read_text_file(dir.file("results.csv")));
  ASSERT_EQ(lines.size(), 1u + 2u * 15u);
  EXPECT_EQ(lines[0],
            "scenario,method,family,success,certified,compute_time_s,arrival_time_s,"
            "path_length_m,max_deviation_m,time_to_match_s");
  EXPECT_EQ(fields_of(lines[1])[0], "crossing_000");
  EXPECT_EQ(fields_of(lines[1])[1], "paper_delay");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto f = fields_of(lines[i]);
    ASSERT_EQ(f.size(), 10u) << lines[i];
    EXPECT_EQ(f[9].empty(), f[2] == "collmap") << lines[i];
  }
  EXPECT_TRUE(std::filesystem::exists(dir.file("scenarios/crossing_000.yaml")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("scenarios/head-on_001.yaml")));
  read_scenario(dir.file("scenarios/head-on_001.yaml"));
  EXPECT_NE(read_text_file(dir.file("compute_time.svg")).find("<svg"), std::string::npos);
  EXPECT_NE(read_text_file(dir.file("arrival_time.svg")).find("RRTConnect"), std::string::npos);
  EXPECT_NE(r.out.find("quality: median of OMPL's best certified arrival"), std::string::npos);
  EXPECT_TRUE(r.err.empty()) << r.err;  // no progress bar: stderr is not a terminal here

  // OMPL's own tool turns the log into a Planner Arena database with every method and run.
  const std::string db = dir.file("benchmark.db");
  const std::string convert = "ompl_benchmark_statistics " + dir.file("benchmark.log") + " -d " +
                              db + " > " + dir.file("statistics.txt") + " 2>&1";
  ASSERT_EQ(std::system(convert.c_str()), 0)
      << "ompl_benchmark_statistics (Debian package ompl-demos) failed:\n"
      << read_text_file(dir.file("statistics.txt"));
  const std::string query =
      "python3 -c \"import sqlite3,sys; c=sqlite3.connect(sys.argv[1]); "
      "print(','.join(r[0] for r in c.execute('SELECT name FROM plannerConfigs ORDER BY id'))); "
      "print(c.execute('SELECT COUNT(*) FROM runs').fetchone()[0]); "
      "print(c.execute('SELECT COUNT(*) FROM runs WHERE time IS NOT NULL AND solved IS NOT "
      "NULL').fetchone()[0]); "
      "q='SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id WHERE "
      "r.raw_arrival_time IS NOT NULL AND p.name '; "
      "print(c.execute(q + 'LIKE \\'collmap_%\\'').fetchone()[0], "
      "c.execute(q + 'NOT LIKE \\'collmap_%\\'').fetchone()[0] > 0)\" " +
      db + " > " + dir.file("query.txt");
  ASSERT_EQ(std::system(query.c_str()), 0);
  const std::vector<std::string> q = lines_of(read_text_file(dir.file("query.txt")));
  ASSERT_EQ(q.size(), 4u);
  EXPECT_EQ(q[0],
            "collmap_paper_delay,collmap_minimal_delay,collmap_speed_reduction,"
            "collmap_translation_1_paper,collmap_translation_1_exact,collmap_translation_2_paper,"
            "collmap_translation_2_exact,collmap_translation_3_paper,collmap_translation_3_exact,"
            "collmap_translation_4_paper,collmap_translation_4_exact,collmap_optimal_translation,"
            "collmap_optimal_translation_certified,RRTConnect,RRT");
  EXPECT_EQ(q[1], "30");
  EXPECT_EQ(q[2], "30");
  // OMPL's own raw arrival is kept next to the re-timed one; collmap rows have none.
  EXPECT_EQ(q[3], "0 True");
}

TEST(CompareCliTest, ShardsConcatenateJobsAndSeedDoNotChangeCollmapRows) {
  TempFolder dir("compare_shards");
  auto run = [&](const std::string& out, const std::vector<std::string>& more) {
    std::vector<std::string> args{"compare", "--generate", "5", "--seed", "9", "--family",
                                  "mixed", "--planners", "none", "--out", dir.file(out)};
    args.insert(args.end(), more.begin(), more.end());
    const CliRun r = run_collmap(args);
    EXPECT_EQ(r.code, 0) << r.err;
    return read_text_file(dir.file(out + "/results.csv"));
  };
  const std::string whole = run("whole", {});
  const std::string s1 = run("s1", {"--shard", "1/2"});
  const std::string s2 = run("s2", {"--shard", "2/2"});
  const std::string jobs = run("jobs", {"--jobs", "2"});
  const std::string again = run("again", {});
  EXPECT_EQ(lines_of(whole).size(), 1u + 5u * 13u);
  EXPECT_EQ(lines_of(s1)[0], results_csv_header());
  EXPECT_NE(lines_of(s2)[0], results_csv_header());  // header only in shard 1
  EXPECT_EQ(collmap_rows(s1 + s2), collmap_rows(whole));
  EXPECT_EQ(lines_of(s1 + s2).size(), lines_of(whole).size());
  EXPECT_EQ(collmap_rows(jobs), collmap_rows(whole));
  EXPECT_EQ(collmap_rows(again), collmap_rows(whole));
  // The same seed writes the same scenario files.
  for (const char* name : {"crossing_000", "head-on_001", "overtaking_002", "crossing_003"}) {
    EXPECT_EQ(read_text_file(dir.file(std::string("whole/scenarios/") + name + ".yaml")),
              read_text_file(dir.file(std::string("again/scenarios/") + name + ".yaml")));
  }
  EXPECT_TRUE(std::filesystem::exists(dir.file("s2/scenarios/overtaking_002.yaml")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("s2/scenarios/crossing_000.yaml")));
}

TEST(CompareCliTest, BadValuesExitTwoNamingTheOptionAndValue) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--generate", "2", "--time-limit", "-1"}, "--time-limit: expected a number > 0, got '-1'"},
      {{"--generate", "2", "--jobs", "0"}, "--jobs: expected an integer from 1 to 256, got '0'"},
      {{"--generate", "2", "--shard", "3/2"}, "--shard: expected an integer from 1 to 2, got '3'"},
      {{"--generate", "2", "--shard", "x"}, "--shard: expected I/N (1 <= I <= N), got 'x'"},
      {{"--generate", "0"}, "--generate: expected an integer from 1 to 100000, got '0'"},
      {{"--generate", "2", "--family", "zigzag"},
       "--family: expected crossing, head-on, overtaking or mixed, got 'zigzag'"},
      {{"--generate", "2", "--planners", "RRT,Foo"}, "--planners: unknown planner 'Foo'"},
      {{}, "compare: give scenario files or --generate N"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args{"compare"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const CliRun r = run_collmap(args);
    EXPECT_EQ(r.code, 2) << c.message;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
  const CliRun help = run_collmap({"compare", "--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--shard"), std::string::npos);
  EXPECT_NE(help.out.find("--time-limit"), std::string::npos);
}

}  // namespace
}  // namespace collmap::cli
