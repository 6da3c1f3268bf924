// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <collmap/analysis/pair_analysis.hpp>
#include <limits>
#include <string>

#include "support/disc_oracle.hpp"
#include "support/disc_scenarios.hpp"
#include "support/pair_fixture.hpp"

namespace collmap::analysis {
namespace {

using test_support::line_robot;
using test_support::make_scenario;

TEST(PairAnalysisTest, ThreeRobotsGiveEveryPairInPriorityOrder) {
  const Scenario sc = make_scenario({line_robot("a", 0.3, {0.0, 0.0}, {4.0, 0.0}, 1.0, 0.5),
                                     line_robot("b", 0.3, {2.0, -2.0}, {2.0, 2.0}, 1.0, 0.5),
                                     line_robot("c", 0.3, {0.0, 3.0}, {4.0, -1.0}, 1.0, 0.5, 0.4)},
                                    0.02);
  const ScenarioAnalysis a = analyze_scenario(sc);
  ASSERT_EQ(a.pairs.size(), 3u);
  const std::size_t expected[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  const char* names[3][2] = {{"a", "b"}, {"a", "c"}, {"b", "c"}};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.pairs[i].high, expected[i][0]);
    EXPECT_EQ(a.pairs[i].low, expected[i][1]);
    EXPECT_EQ(a.pairs[i].high_name, names[i][0]);
    EXPECT_EQ(a.pairs[i].low_name, names[i][1]);
  }
  EXPECT_DOUBLE_EQ(a.servo_period, 0.02);
  ASSERT_EQ(a.robots.size(), 3u);
  EXPECT_EQ(a.robots[2].name, "c");
  EXPECT_NEAR(a.robots[2].length, std::hypot(4.0, 4.0), 1e-12);
  EXPECT_NEAR(a.robots[2].arrival_time, 0.4 + a.robots[2].duration, 1e-12);
  // Every pair's region spans the scenario's grid (the latest arrival of all robots).
  const double t_end =
      std::max({a.robots[0].arrival_time, a.robots[1].arrival_time, a.robots[2].arrival_time});
  for (const PairAnalysis& p : a.pairs) {
    EXPECT_EQ(p.region.size(), test_support::samples_until(t_end, 0.02));
    EXPECT_EQ(p.tlvstc.size(), p.region.size());
  }
}

TEST(PairAnalysisTest, PairThatDoesNotCollideNeedsNoAvoidance) {
  // The high robot crosses long after the low robot has passed: the region is not empty, the
  // box is reported, every delay and distance is 0.
  const Scenario sc = make_scenario({line_robot("h", 0.3, {2.0, -2.0}, {2.0, 2.0}, 1.0, 0.5, 10.0),
                                     line_robot("l", 0.3, {0.0, 0.0}, {4.0, 0.0}, 1.0, 0.5)},
                                    0.02);
  const PairAnalysis p = analyze_scenario(sc).pairs.at(0);
  EXPECT_FALSE(p.collides);
  ASSERT_TRUE(p.box.has_value());
  EXPECT_DOUBLE_EQ(p.delay.paper, 0.0);
  ASSERT_TRUE(p.delay.minimal);
  EXPECT_DOUBLE_EQ(*p.delay.minimal, 0.0);
  EXPECT_EQ(p.speed_reduction.method, SpeedReductionMethod::Original);
  for (const TranslationAvoidance& t : p.translations) {
    EXPECT_DOUBLE_EQ(t.paper_distance, 0.0);
    ASSERT_TRUE(t.exact_distance);
    EXPECT_DOUBLE_EQ(*t.exact_distance, 0.0);
  }
  EXPECT_TRUE(p.optimal.found);
  EXPECT_EQ(p.optimal.vector, Vec2::Zero());
  EXPECT_TRUE(p.certificate.certified);
}

// The optimal translation of the analysis: collision-free by direct checks, and no free delta
// of a polar search (rings h apart) is shorter by more than the tolerances.
void expect_optimal_translation(const Scenario& sc, const std::string& name) {
  SCOPED_TRACE(name);
  const test_support::PairFixture f = test_support::make_pair_fixture(sc);
  const PairAnalysis p = analyze_scenario(sc).pairs.at(0);
  ASSERT_TRUE(p.collides);
  ASSERT_TRUE(p.optimal.found) << p.optimal.reason;
  EXPECT_NEAR(p.optimal.distance, p.optimal.vector.norm(), 1e-15);
  test_support::TranslationChecker check(f.high_positions, f.high_disc(), f.low_positions,
                                         f.low_disc());
  EXPECT_FALSE(check.collides(p.optimal.vector));
  const double h = 2e-3;
  double found = std::numeric_limits<double>::infinity();
  for (double rho = h; rho <= 10.0 && !std::isfinite(found); rho += h) {
    const int n = std::max(8, static_cast<int>(std::ceil(2.0 * test_support::kPi * rho / h)));
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * test_support::kPi * i / n;
      if (!check.collides(Vec2(rho * std::cos(a), rho * std::sin(a)))) {
        found = rho;
        break;
      }
    }
  }
  ASSERT_TRUE(std::isfinite(found));
  EXPECT_LE(p.optimal.distance, found + 1e-3);
  EXPECT_GE(p.optimal.distance, found - 2.0 * h - 1e-3);
  // No case of the four translations is shorter than the optimum.
  for (const TranslationAvoidance& t : p.translations) {
    if (t.exact_distance) {
      EXPECT_LE(p.optimal.distance, *t.exact_distance + 1e-6);
    }
  }
}

TEST(PairAnalysisTest, OptimalTranslationMatchesAPolarSearchOnThePaperScenario) {
  expect_optimal_translation(read_scenario(COLLMAP_DATA_DIR "/scenarios/paper_table1.yaml"),
                             "paper");
}

TEST(PairAnalysisTest, OptimalTranslationMatchesAPolarSearchOnRandomScenarios) {
  std::mt19937 rng(6060);
  test_support::PairOptions options;
  options.servo_period = 0.02;
  int done = 0, attempts = 0;
  while (done < 6 && attempts < 100) {
    ++attempts;
    const Scenario sc = test_support::random_crossing_pair(rng, options);
    const test_support::PairFixture f = test_support::make_pair_fixture(sc);
    if (!test_support::direct_collides(f.high_positions, f.high_disc(), f.low_positions,
                                       f.low_disc())) {
      continue;
    }
    ++done;
    expect_optimal_translation(sc, "scenario " + std::to_string(done));
  }
  EXPECT_EQ(done, 6);
}

TEST(PairAnalysisTest, DelayAndSpeedReductionOfThePaperScenario) {
  const Scenario sc = read_scenario(COLLMAP_DATA_DIR "/scenarios/paper_table1.yaml");
  const test_support::PairFixture f = test_support::make_pair_fixture(sc);
  const PairAnalysis p = analyze_scenario(sc).pairs.at(0);
  const auto brute = test_support::brute_force_delay(f.high_positions, f.high_disc(),
                                                     f.low_positions, f.low_disc(), 2000);
  ASSERT_TRUE(brute.m);
  ASSERT_TRUE(p.delay.minimal);
  EXPECT_NEAR(*p.delay.minimal, static_cast<double>(*brute.m) * f.dt(), 1e-12);
  ASSERT_TRUE(p.delay.arrival_time);
  EXPECT_NEAR(*p.delay.arrival_time, f.robots[1].profile->arrival_time() + *p.delay.minimal, 1e-12);
  ASSERT_TRUE(p.box);
  EXPECT_NEAR(p.delay.paper,
              std::max(0.0, p.box->t_end - f.robots[1].profile->time_at(p.box->s_min)), 1e-12);
  ASSERT_TRUE(p.speed_reduction.found);
  EXPECT_LE(p.speed_reduction.arrival_time, *p.delay.arrival_time);
  ASSERT_TRUE(p.speed_reduction_certificate);
}

}  // namespace
}  // namespace collmap::analysis
