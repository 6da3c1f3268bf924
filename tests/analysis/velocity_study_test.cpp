// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/velocity_study.hpp>
#include <collmap/core/error.hpp>
#include <limits>
#include <string>
#include <vector>

#include "support/disc_oracle.hpp"
#include "support/pair_fixture.hpp"

namespace collmap::analysis {
namespace {

const std::string kScenarios = COLLMAP_DATA_DIR "/scenarios/";

double best_of(const VelocityStudyRow& row, std::size_t a, std::size_t b) {
  double best = std::numeric_limits<double>::infinity();
  for (const std::size_t i : {a, b}) {
    if (row.exact[i]) best = std::min(best, *row.exact[i]);
  }
  return best;
}

std::vector<VelocityStudyRow> paper_study(const std::vector<double>& factors) {
  const Scenario sc = read_scenario(kScenarios + "paper_table1.yaml");
  const std::vector<Robot> robots = make_robots(sc);
  EXPECT_EQ(robots[0].name, "r1");
  EXPECT_EQ(robots[1].name, "r2");
  return velocity_study(robots, 0, 1, sc.servo_period, factors);
}

TEST(VelocityStudyTest, FasterHighRobotPrefersCasesTwoAndFour) {
  // The paper, Section 3.2.1: robot 1 faster -> translations of cases 2 / 4 need less.
  for (const VelocityStudyRow& row : paper_study({1.1, 1.2})) {
    SCOPED_TRACE("factor " + std::to_string(row.factor));
    ASSERT_TRUE(row.collides);
    const double cases_24 = best_of(row, 1, 3), cases_13 = best_of(row, 0, 2);
    ASSERT_TRUE(std::isfinite(cases_24));
    EXPECT_LT(cases_24, cases_13);
    EXPECT_TRUE(row.preferred_case == 2 || row.preferred_case == 4) << row.preferred_case;
  }
}

TEST(VelocityStudyTest, SlowerHighRobotPrefersCasesOneAndThree) {
  // Section 3.2.2: robot 1 slower -> cases 1 / 3 need less.
  for (const VelocityStudyRow& row : paper_study({0.85, 0.9})) {
    SCOPED_TRACE("factor " + std::to_string(row.factor));
    ASSERT_TRUE(row.collides);
    const double cases_24 = best_of(row, 1, 3), cases_13 = best_of(row, 0, 2);
    ASSERT_TRUE(std::isfinite(cases_13));
    EXPECT_LT(cases_13, cases_24);
    EXPECT_TRUE(row.preferred_case == 1 || row.preferred_case == 3) << row.preferred_case;
  }
}

TEST(VelocityStudyTest, FactorOneReproducesThePairAnalysis) {
  const Scenario sc = read_scenario(kScenarios + "paper_table1.yaml");
  const auto rows = velocity_study(make_robots(sc), 0, 1, sc.servo_period, {1.0});
  ASSERT_EQ(rows.size(), 1u);
  const PairAnalysis p = analyze_scenario(sc).pairs.at(0);
  EXPECT_EQ(rows[0].collides, p.collides);
  ASSERT_TRUE(rows[0].box && p.box);
  EXPECT_DOUBLE_EQ(rows[0].box->t_start, p.box->t_start);
  EXPECT_DOUBLE_EQ(rows[0].box->s_max, p.box->s_max);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(rows[0].paper[i], p.translations[i].paper_distance) << i;
    ASSERT_TRUE(rows[0].exact[i] && p.translations[i].exact_distance);
    EXPECT_DOUBLE_EQ(*rows[0].exact[i], *p.translations[i].exact_distance) << i;
  }
}

TEST(VelocityStudyTest, ScaledRowMatchesTheScenarioWithTheScaledProfile) {
  // faster_r1.yaml is paper_table1.yaml with r1's vmax x 1.1 and accel x 1.21.
  const Scenario sc = read_scenario(kScenarios + "paper_table1.yaml");
  const auto rows = velocity_study(make_robots(sc), 0, 1, sc.servo_period, {1.1});
  const PairAnalysis p =
      analyze_scenario(read_scenario(kScenarios + "faster_r1.yaml")).pairs.at(0);
  ASSERT_TRUE(rows[0].box && p.box);
  EXPECT_DOUBLE_EQ(rows[0].box->t_start, p.box->t_start);
  EXPECT_DOUBLE_EQ(rows[0].box->t_end, p.box->t_end);
  EXPECT_NEAR(rows[0].box->s_min, p.box->s_min, 1e-9);
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_TRUE(rows[0].exact[i] && p.translations[i].exact_distance);
    EXPECT_NEAR(*rows[0].exact[i], *p.translations[i].exact_distance, 1e-6) << i;
  }
}

TEST(VelocityStudyTest, TableOneTranslationsDoNotCollideAndTheOriginalDoes) {
  for (int c = 1; c <= 4; ++c) {
    const std::string file = kScenarios + "paper_table1_case" + std::to_string(c) + ".yaml";
    SCOPED_TRACE(file);
    const Scenario sc = read_scenario(file);
    const test_support::PairFixture f = test_support::make_pair_fixture(sc);
    EXPECT_FALSE(test_support::direct_collides(f.high_positions, f.high_disc(), f.low_positions,
                                               f.low_disc()));
    EXPECT_FALSE(analyze_scenario(sc).pairs.at(0).collides);
  }
  const Scenario sc = read_scenario(kScenarios + "paper_table1.yaml");
  const test_support::PairFixture f = test_support::make_pair_fixture(sc);
  EXPECT_TRUE(test_support::direct_collides(f.high_positions, f.high_disc(), f.low_positions,
                                            f.low_disc()));
  EXPECT_TRUE(analyze_scenario(sc).pairs.at(0).collides);
}

TEST(VelocityStudyTest, NonCollidingRowNeedsNoTranslation) {
  // Slowed down to a tenth, robot 1 reaches the crossing long after robot 2 has passed.
  const auto rows = paper_study({0.1});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_FALSE(rows[0].collides);
  EXPECT_EQ(rows[0].preferred_case, 0);
  for (const auto& e : rows[0].exact) {
    ASSERT_TRUE(e);
    EXPECT_DOUBLE_EQ(*e, 0.0);
  }
}

TEST(VelocityStudyTest, RejectsFactorsThatAreNotPositive) {
  const Scenario sc = read_scenario(kScenarios + "paper_table1.yaml");
  const std::vector<Robot> robots = make_robots(sc);
  for (const double f : {0.0, -1.0}) {
    try {
      velocity_study(robots, 0, 1, sc.servo_period, {1.0, f});
      FAIL() << "no InvalidInput for " << f;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(std::string(e.what()),
                "velocity study: factor must be a number > 0, got " + std::to_string(f));
    }
  }
}

}  // namespace
}  // namespace collmap::analysis
