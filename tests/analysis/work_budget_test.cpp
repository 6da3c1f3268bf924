// SPDX-License-Identifier: MIT
// The work budget of an analysis and the warnings about values that look like mistakes.
#include <collmap/analysis/pair/work_budget.hpp>

#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/velocity_study.hpp>
#include <collmap/analysis/planning/plan.hpp>
#include <collmap/core/error.hpp>

#include "support/two_robots.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace collmap::analysis {
namespace {

/// test_support::two_robots with the profile and the period first (4 s each at the defaults).
std::string two_robots(const std::string& profile = "{vmax: 1, accel: 0.5}",
                       const std::string& period = "0.01",
                       const std::string& path = "{type: line, points: [[1, -1], [1, 1]]}",
                       const std::string& shape = "{type: disc, radius: 0.3}") {
  return test_support::two_robots(shape, path, profile, period);
}

/// The message of the InvalidInput that analysing the scenario text throws.
std::string analysis_error(const std::string& yaml) {
  try {
    analyze_scenario(parse_scenario(yaml, "x.yaml"));
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no InvalidInput thrown)";
}

/// The message of the InvalidInput that building the scenario's robots throws.
std::string build_error(const std::string& yaml) {
  try {
    make_robots(parse_scenario(yaml, "x.yaml"));
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no InvalidInput thrown)";
}

/// analysis_work_problem of all pairs of the scenario text (nullopt when it fits).
std::optional<std::string> problem(const std::string& yaml, bool pairs = true) {
  const Scenario s = parse_scenario(yaml, "x.yaml");
  const std::vector<Robot> robots = make_robots(s);
  const std::size_t n = robots.size();
  return analysis_work_problem(s, robots, pairs ? all_pairs(n) : decltype(all_pairs(n)){});
}

const std::string kBudget = "over the budget of 1500000 (what fits in 2 GB and about a minute)";
const std::string kRows =
    "(1 per robot and disc pair, 25 per other pair of parts, plus 5 per obstacle and 1 per 200 "
    "mesh triangles)";

TEST(WorkBudgetTest, RefusesAStartDelayThatMakesTenMillionSamples) {
  // 1e7 samples, within the grid's limit of 5e7: uncaught std::bad_alloc at 3.2 GB before.
  EXPECT_EQ(analysis_error(two_robots("{vmax: 1, accel: 0.5, start_delay: 1e5}")),
            "x.yaml:11: robots[1].profile.start_delay: 100000 s makes r2 arrive at 100004 s; at "
            "servo_period 0.01 s that is 10000401 samples, and an analysis of 2 robots and 1 pair "
            "holds 3 rows per sample " +
                kRows + ": 30001203 sample rows, " + kBudget +
                ": shorten it or lengthen servo_period");
}

TEST(WorkBudgetTest, RefusesATinyAccelerationByName) {
  // 2 m from rest to rest at 1e-9 m/s^2: 2 sqrt(2 / 1e-9) = 89442.7 s.
  EXPECT_EQ(analysis_error(two_robots("{vmax: 1, accel: 1e-9}")),
            "x.yaml:11: robots[1].profile.accel: 1e-09 m/s^2 makes r2 take 89442.7 s over its 2 m "
            "path; at servo_period 0.01 s that is 8944273 samples, and an analysis of 2 robots "
            "and 1 pair holds 3 rows per sample " +
                kRows + ": 26832819 sample rows, " + kBudget +
                ": raise it or lengthen servo_period");
}

TEST(WorkBudgetTest, RefusesAServoPeriodOfAMicrosecond) {
  EXPECT_EQ(analysis_error(two_robots("{vmax: 1, accel: 0.5}", "1e-6")),
            "x.yaml:2: servo_period: 1e-06 s over the latest arrival (4 s) makes 4000001 samples; "
            "an analysis of 2 robots and 1 pair holds 3 rows per sample " +
                kRows + ": 12000003 sample rows, " + kBudget + ": lengthen servo_period");
}

TEST(WorkBudgetTest, WeighsPairsCheckedByQueriesMore) {
  // A disc and a box: 2 robot rows + 25 pair rows per sample; 55 555 samples fit, 55 556 do
  // not.
  const std::string box = "{type: box, size: [0.5, 0.3, 1]}";
  const auto boxes = [&](const std::string& delay) {
    return two_robots("{vmax: 1, accel: 0.5, start_delay: " + delay + "}", "0.01",
                      "{type: line, points: [[1, -1], [1, 1]]}", box);
  };
  EXPECT_EQ(problem(boxes("551.54")), std::nullopt);
  EXPECT_EQ(problem(boxes("551.55")),
            "x.yaml:11: robots[1].profile.start_delay: 551.55 s makes r2 arrive at 555.55 s; at "
            "servo_period 0.01 s that is 55556 samples, and an analysis of 2 robots and 1 pair "
            "holds 27 rows per sample " +
                kRows + ": 1500012 sample rows, " + kBudget +
                ": shorten it or lengthen servo_period");
}

TEST(WorkBudgetTest, AcceptsWhatFitsTheBudget) {
  // 499 901 samples x 3 rows = 1 499 703 sample rows: within the budget.
  EXPECT_EQ(problem(two_robots("{vmax: 1, accel: 0.5, start_delay: 4995}")), std::nullopt);
  // 500 001 samples x 3 rows: over it.
  EXPECT_NE(problem(two_robots("{vmax: 1, accel: 0.5, start_delay: 4996}")), std::nullopt);
}

TEST(WorkBudgetTest, CountsThePairsOfAnAnalysisButNotOfAPlan) {
  std::string yaml = "collmap: 1\nrobots:\n";
  for (int i = 0; i < 100; ++i) {
    const std::string x = std::to_string(2 * i);
    yaml += "  - {name: r" + std::to_string(i) +
            ", shape: {type: disc, radius: 0.3}, path: {type: line, points: [[" + x +
            ", 0], [" + x + ", 2]]}, profile: {vmax: 1, accel: 0.5}}\n";
  }
  // 401 samples x (100 robots + 4950 pairs).
  EXPECT_EQ(problem(yaml),
            "x.yaml:3: robots: 100 robots over 401 samples: an analysis of 100 robots and 4950 "
            "pairs holds 5050 rows per sample " +
                kRows + ": 2025050 sample rows, " + kBudget +
                ": analyse fewer robots at once (collmap plan resolves them in priority order) "
                "or lengthen servo_period");
  // A plan holds one pair at a time: 401 samples x (2 robots + 1 disc pair).
  EXPECT_EQ(problem(yaml, false), std::nullopt);
  // Its budget is a pair's: a long start delay is refused for a plan too.
  EXPECT_EQ(problem(two_robots("{vmax: 1, accel: 0.5, start_delay: 1e5}"), false),
            "x.yaml:11: robots[1].profile.start_delay: 100000 s makes r2 arrive at 100004 s; at "
            "servo_period 0.01 s that is 10000401 samples, and a plan resolves one pair at a "
            "time: up to 3 rows per sample " +
                kRows + ": 30001203 sample rows, " + kBudget +
                ": shorten it or lengthen servo_period");
}

TEST(WorkBudgetTest, HoldsAPlanToThePosesItWrites) {
  // 500 robots over 200 002 samples (2000 s at 0.01 s): 1e8 poses and a thousand more.
  std::string yaml = "collmap: 1\nrobots:\n";
  for (int i = 0; i < 500; ++i) {
    const std::string x = std::to_string(2 * i);
    yaml += "  - {name: r" + std::to_string(i) +
            ", shape: {type: disc, radius: 0.3}, path: {type: line, points: [[" + x +
            ", 0], [" + x + ", 2]]}, profile: {vmax: 1, accel: 0.5, start_delay: " +
            (i == 499 ? "1996.01" : "0") + "}}\n";
  }
  EXPECT_EQ(problem(yaml, false),
            "x.yaml:3: robots: 500 robots over 200002 samples make 100001000 trajectory rows "
            "(one pose per robot and sample), over the budget of 100000000 (about 5 GB of "
            "trajectories.csv): plan fewer robots at once or lengthen servo_period");
}

TEST(WorkBudgetTest, RefusesManyPathPiecesAtManySamples) {
  // A zigzag of 10 000 points (9 999 pieces, 14 m) at 1 ms.
  std::string points;
  for (int i = 0; i < 10'000; ++i) {
    points += (i > 0 ? ", [" : "[") + std::to_string(i * 0.001) + ", " +
              std::to_string((i % 2) * 0.001) + "]";
  }
  const std::string yaml =
      two_robots("{vmax: 1, accel: 0.5}", "0.001", "{type: polyline, points: [" + points + "]}");
  const Scenario s = parse_scenario(yaml, "x.yaml");
  const std::vector<Robot> robots = make_robots(s);
  const TimeGrid grid = scenario_grid(s, robots);
  const double samples = static_cast<double>(grid.size());
  ASSERT_GT(samples * 9999, WorkBudget::kMaxPieceSamples);
  ASSERT_LE(samples * 3, WorkBudget::kMaxSampleRows);
  char work[64];
  std::snprintf(work, sizeof work, "%.0f", samples * 9999);
  EXPECT_EQ(analysis_error(yaml),
            "x.yaml:10: robots[1].path: r2's 9999 path pieces at " + std::to_string(grid.size()) +
                " samples make " + work +
                " piece-samples for each pair it is the low robot of, over the budget of 20000000 "
                "(what fits in 2 GB and about a minute): use fewer path points or lengthen "
                "servo_period");
}

TEST(WorkBudgetTest, CountsPathPieces) {
  PathSpec p;
  p.type = PathSpec::Type::Polyline;
  p.points.assign(5, Vec3::Zero());
  EXPECT_EQ(path_pieces(p), 4u);
  p.type = PathSpec::Type::Line;
  EXPECT_EQ(path_pieces(p), 1u);
  p.type = PathSpec::Type::Arc;
  p.start_deg = 10.0;
  p.end_deg = -270.0;  // 280 degrees: four quarter turns, the last one partly
  EXPECT_EQ(path_pieces(p), 4u);
}

TEST(WorkBudgetTest, RefusesAPathLongerThanTheLimit) {
  EXPECT_EQ(build_error(two_robots("{vmax: 1, accel: 0.5}", "0.01",
                                   "{type: polyline, points: [[-1e6, 0], [1e6, 0], [-1e6, 0]]}")),
            "x.yaml:10: robots[1].path: the path is 4e+06 m long; the limit is 1e+06 m");
}

TEST(WorkBudgetTest, RefusesAVelocityStudyFactorThatStretchesTheGrid) {
  const Scenario s = parse_scenario(two_robots(), "x.yaml");
  const std::vector<Robot> robots = make_robots(s);
  try {
    velocity_study(robots, 0, 1, s.servo_period, {1.0, 1e-4});
    FAIL() << "no InvalidInput thrown";
  } catch (const InvalidInput& e) {
    // r1 scaled by 1e-4: vmax 1e-4 m/s, accel 5e-9 m/s^2 (s(t) = s(f t)): 4 s / f = 40000 s.
    EXPECT_EQ(std::string(e.what()),
              "velocity study: factor 0.0001 makes r1 arrive at 40000 s: at servo_period 0.01 s "
              "the pair spans 4000001 samples, 3 rows each (2 robots and their pair): 12000003 "
              "sample rows, over the budget of 1500000 (what fits in 2 GB and about a minute): "
              "use a larger factor");
  }
}

TEST(WorkBudgetTest, RefusesAWorkspaceThatExcludesAStart) {
  const std::string yaml = "collmap: 1\nworkspace: {min: [0, 0], max: [10, 10]}\n" +
                           two_robots().substr(std::string("collmap: 1\n").size());
  // r1's footprint (a 64-gon around its 0.3 m disc, vertices at 0.3 / cos(pi / 64) m) at (0, 0):
  // its 18th vertex, at 17 * 360 / 64 degrees, is the first with x < 0.
  EXPECT_EQ(build_error(yaml),
            "x.yaml:7: robots[0].path.points[0]: r1 starts outside the workspace [0, 0] - [10, "
            "10]: its footprint reaches (-0.0294406, 0.298915) m");
}

TEST(WorkBudgetTest, RobotsWithTheSameMeshShareItsBody) {
  // The meshes' triangles count once per distinct mesh (WorkBudget::kMaxRobotMeshTriangles).
  const std::string mesh = "{type: mesh, file: " COLLMAP_DATA_DIR "/meshes/jackal_base.stl}";
  std::string yaml = "collmap: 1\nrobots:\n";
  for (int i = 0; i < 3; ++i) {
    yaml += "  - {name: j" + std::to_string(i) + ", shape: " +
            (i < 2 ? mesh : "{type: mesh, file: " COLLMAP_DATA_DIR
                            "/meshes/jackal_base.stl, scale: 0.5}") +
            ", path: {type: line, points: [[0, " + std::to_string(3 * i) + "], [2, " +
            std::to_string(3 * i) + "]]}, profile: {vmax: 1, accel: 1}}\n";
  }
  const std::vector<Robot> robots = make_robots(parse_scenario(yaml, "x.yaml"));
  EXPECT_EQ(&robots[0].body.impl(), &robots[1].body.impl());
  EXPECT_NE(&robots[0].body.impl(), &robots[2].body.impl());  // another scale
  EXPECT_GT(robots[0].body.triangle_count(), 0u);
}

// --- Warnings --------------------------------------------------------------------------------

std::vector<std::string> warnings_of(const std::string& yaml) {
  const Scenario s = parse_scenario(yaml, "x.yaml");
  return scenario_warnings(s, make_robots(s), make_obstacles(s));
}

TEST(ScenarioWarningsTest, WarnsOfBodiesAndPathsThatLookLikeMillimetres) {
  EXPECT_EQ(warnings_of(two_robots("{vmax: 1, accel: 0.5}", "0.01",
                                   "{type: line, points: [[1, -1], [1, 1]]}",
                                   "{type: box, size: [25, 0.5, 1]}")),
            std::vector<std::string>{"x.yaml:9: robots[1].shape: r2's body is 25 m across, "
                                     "larger than 20 m; looks like millimetres: lengths are in "
                                     "metres"});
  EXPECT_EQ(warnings_of(two_robots("{vmax: 1, accel: 0.5}", "0.01",
                                   "{type: line, points: [[1, -6000], [1, 6000]]}")),
            std::vector<std::string>{"x.yaml:10: robots[1].path: r2's path is 12000 m long, "
                                     "longer than 10000 m; looks like millimetres: lengths are "
                                     "in metres"});
}

TEST(ScenarioWarningsTest, WarnsOfAToleranceLargerThanTheSmallestBody) {
  const std::string yaml = "collmap: 1\ntolerance: 0.05\n" +
                           two_robots("{vmax: 1, accel: 0.5}", "0.01",
                                      "{type: line, points: [[1, -1], [1, 1]]}",
                                      "{type: box, size: [0.02, 0.5, 1]}")
                               .substr(std::string("collmap: 1\n").size());
  EXPECT_EQ(warnings_of(yaml),
            std::vector<std::string>{"x.yaml:2: tolerance: 0.05 m is larger than the smallest "
                                     "body (r2, 0.02 m): region boundaries may be off by more "
                                     "than that body's size"});
}

TEST(ScenarioWarningsTest, WarnsOfAServoPeriodLongerThanASecond) {
  EXPECT_EQ(warnings_of(two_robots("{vmax: 1, accel: 0.5}", "2")),
            std::vector<std::string>{"x.yaml:2: servo_period: 2 s is longer than 1 s; what "
                                     "happens between samples is checked only by the "
                                     "certificate"});
}

TEST(ScenarioWarningsTest, AnalysesAndPlansCarryTheirWarnings) {
  const Scenario s = parse_scenario(two_robots("{vmax: 1, accel: 0.5}", "2"), "x.yaml");
  EXPECT_EQ(analyze_scenario(s).warnings.size(), 1u);
  EXPECT_EQ(plan_scenario(s).warnings.size(), 1u);
}

TEST(ScenarioWarningsTest, TheShippedScenariosHaveNone) {
  for (const auto& entry : std::filesystem::directory_iterator(COLLMAP_DATA_DIR "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario s = read_scenario(entry.path().string());
    EXPECT_EQ(scenario_warnings(s, make_robots(s), make_obstacles(s)), std::vector<std::string>{});
  }
}

}  // namespace
}  // namespace collmap::analysis
