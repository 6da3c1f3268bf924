// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <collmap/analysis/avoidance/translation.hpp>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/core/velocity_profile.hpp>
#include <collmap/paths/line_path.hpp>
#include <collmap/paths/polyline_path.hpp>
#include <collmap/paths/translated_path.hpp>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "support/disc_oracle.hpp"
#include "support/disc_scenarios.hpp"
#include "support/pair_fixture.hpp"

namespace collmap::analysis {
namespace {

// High: L = 10 m, vmax 2, accel 1: s = t^2/2 on [0, 2], 2 + 2 (t - 2) on [2, 5],
// 10 - (7 - t)^2 / 2 on [5, 7]. Low: L = 4 m, vmax 1, accel 0.5: s = t^2/4 on [0, 2],
// 1 + (t - 2) on [2, 4], 4 - (6 - t)^2 / 4 on [4, 6].
const VelocityProfile kHigh(10.0, 2.0, 1.0);
const VelocityProfile kLow(4.0, 1.0, 0.5);

TEST(TranslationTest, PaperDistancesAreHandComputed) {
  // Box t in [1, 6], s in [0.5, 2.5].
  //  d1: t_L(2.5) = 3.5, dt1 = 2.5, d1 = s_H(3.5) - s_H(1) = 5 - 0.5 = 4.5
  //  d2: t_L(0.5) = sqrt(2), dt2 = 6 - sqrt(2), d2 = s_H(6) - s_H(sqrt(2)) = 9.5 - 1 = 8.5
  //  d3 = 2.5 - s_L(1) = 2.5 - 0.25 = 2.25
  //  d4 = s_L(6) - 0.5 = 3.5
  const auto d = paper_distances(CollisionBox{1.0, 6.0, 0.5, 2.5}, kHigh, kLow);
  EXPECT_NEAR(d[0], 4.5, 1e-12);
  EXPECT_NEAR(d[1], 8.5, 1e-12);
  EXPECT_NEAR(d[2], 2.25, 1e-12);
  EXPECT_NEAR(d[3], 3.5, 1e-12);
}

TEST(TranslationTest, PaperDistancesSplitAcrossProfileSections) {
  // Box t in [4, 4.5], s in [3, 3.2].
  //  d1: t_L(3.2) = 6 - sqrt(3.2), dt1 = 2 - sqrt(3.2), all cruising for H: d1 = 2 dt1
  //  d2: t_L(3) = 4, dt2 = 0.5, d2 = s_H(4.5) - s_H(4) = 1
  //  d3 = 3.2 - s_L(4) = 0.2;  d4 = s_L(4.5) - 3 = 1 - 1.5^2 / 4 = 0.4375
  const auto d = paper_distances(CollisionBox{4.0, 4.5, 3.0, 3.2}, kHigh, kLow);
  EXPECT_NEAR(d[0], 2.0 * (2.0 - std::sqrt(3.2)), 1e-12);
  EXPECT_NEAR(d[1], 1.0, 1e-12);
  EXPECT_NEAR(d[2], 0.2, 1e-12);
  EXPECT_NEAR(d[3], 0.4375, 1e-12);
  // Box t in [1.5, 5.5], s in [0.5, 3]: dt1 = t_L(3) - 1.5 = 2.5 spans H's accelerating and
  // cruising sections: d1 = s_H(4) - s_H(1.5) = 6 - 1.125; dt2 = 5.5 - sqrt(2) spans all three:
  // d2 = s_H(5.5) - s_H(sqrt(2)) = (10 - 1.5^2 / 2) - 1.
  const auto e = paper_distances(CollisionBox{1.5, 5.5, 0.5, 3.0}, kHigh, kLow);
  EXPECT_NEAR(e[0], 6.0 - 1.125, 1e-12);
  EXPECT_NEAR(e[1], 10.0 - 1.125 - 1.0, 1e-12);
}

TEST(TranslationTest, PaperDistancesAreZeroWhenTheBoxIsAlreadyClear) {
  // t_end = 0.5 before the low robot reaches s_min = 2 (t_L = 3): d2 = d4 = 0. s_max = 1 is
  // reached at t_L = 2 before t_start = 5: d1 = 0, and s_L(5) = 3.75 > s_max: d3 = 0.
  const auto d = paper_distances(CollisionBox{0.1, 0.5, 2.0, 2.2}, kHigh, kLow);
  EXPECT_DOUBLE_EQ(d[1], 0.0);
  EXPECT_DOUBLE_EQ(d[3], 0.0);
  const auto e = paper_distances(CollisionBox{5.0, 5.5, 0.5, 1.0}, kHigh, kLow);
  EXPECT_DOUBLE_EQ(e[0], 0.0);
  EXPECT_DOUBLE_EQ(e[2], 0.0);
}

TEST(TranslationTest, PaperDistancesCountTheStartDelays) {
  // High delayed by 0.5 s: s_H(t) = s(t - 0.5).
  //  d1 = s(3) - s(0.5) = 4 - 0.125;  d2 = s(5.5) - s(sqrt(2) - 0.5).
  // Low delayed by 1 s: t_L(2.5) = 4.5, dt1 = 3.5 and s_L(1) = 0 so d3 = s_max = 2.5.
  const VelocityProfile high = kHigh.delayed(0.5);
  const auto d = paper_distances(CollisionBox{1.0, 6.0, 0.5, 2.5}, high, kLow);
  EXPECT_NEAR(d[0], 4.0 - 0.125, 1e-12);
  const double a = std::sqrt(2.0) - 0.5;
  EXPECT_NEAR(d[1], (10.0 - 1.5 * 1.5 / 2.0) - a * a / 2.0, 1e-12);
  const auto e = paper_distances(CollisionBox{1.0, 6.0, 0.5, 2.5}, kHigh, kLow.delayed(1.0));
  EXPECT_NEAR(e[0], kHigh.position(4.5) - kHigh.position(1.0), 1e-12);
  EXPECT_NEAR(e[2], 2.5, 1e-12);
}

TEST(TranslationTest, DirectionsOfStraightPathsAreTheTravelDirections) {
  const auto high_path = std::make_shared<paths::LinePath>(Vec3(0, 0, 0), Vec3(3, 4, 0));
  const paths::Trajectory high(high_path, std::make_shared<VelocityProfile>(5.0, 1.0, 1.0));
  const paths::LinePath low(Vec3(1, 1, 0), Vec3(1, -1, 0));
  const auto dirs = translation_directions(high, low, CollisionBox{1.0, 2.0, 0.5, 1.5});
  const Vec2 expected[] = {{0.6, 0.8}, {-0.6, -0.8}, {0.0, -1.0}, {0.0, 1.0}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR((dirs[i] - expected[i]).norm(), 0.0, 1e-15) << "case " << i + 1;
  }
  // Sloped 3-D paths use their xy projection, normalized.
  const paths::LinePath sloped(Vec3(0, 0, 0), Vec3(3, 4, 12));
  const auto dirs3 = translation_directions(high, sloped, CollisionBox{1.0, 2.0, 0.5, 1.5});
  EXPECT_NEAR((dirs3[2] - Vec2(0.6, 0.8)).norm(), 0.0, 1e-15);
}

TEST(TranslationTest, DirectionsOfPolylinesAreTangentsAtTheBoxPositions) {
  // High: (0,0) -> (2,0) -> (2,2), L = 4, vmax 1, accel 1: s(1) = 0.5 (first segment),
  // s(3) = 2.5 (second).
  const auto high_path = std::make_shared<paths::PolylinePath>(
      std::vector<Vec3>{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 2, 0)});
  const paths::Trajectory high(high_path, std::make_shared<VelocityProfile>(4.0, 1.0, 1.0));
  // Low: (0,0) -> (0,1) -> (1,1); the middle of [s_min, s_max] picks the segment.
  const paths::PolylinePath low({Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)});
  auto a = translation_directions(high, low, CollisionBox{1.0, 2.0, 0.2, 0.6});
  EXPECT_NEAR((a[0] - Vec2(1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((a[2] - Vec2(0, 1)).norm(), 0.0, 1e-15);
  auto b = translation_directions(high, low, CollisionBox{3.0, 4.0, 0.8, 1.6});
  EXPECT_NEAR((b[0] - Vec2(0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((b[1] - Vec2(0, -1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((b[2] - Vec2(1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((b[3] - Vec2(-1, 0)).norm(), 0.0, 1e-15);
}

TEST(TranslationTest, CaseNumbersRunOneToFour) {
  for (int i = 0; i < 4; ++i) EXPECT_EQ(case_number(kTranslationCases[i]), i + 1);
}

// ---------------------------------------------------------------------------------------------
// Exact distances against a brute-force search along each direction

void expect_exact_distances_match(const Scenario& sc, const std::string& name, int& compared) {
  SCOPED_TRACE(name);
  const test_support::PairFixture f = test_support::make_pair_fixture(sc);
  const ScenarioAnalysis a = analyze_scenario(sc);
  ASSERT_EQ(a.pairs.size(), 1u);
  const PairAnalysis& p = a.pairs[0];
  ASSERT_TRUE(p.collides);
  test_support::TranslationChecker check(f.high_positions, f.high_disc(), f.low_positions,
                                         f.low_disc());
  ASSERT_TRUE(check.collides(Vec2::Zero()));
  for (const TranslationAvoidance& t : p.translations) {
    SCOPED_TRACE("case " + std::to_string(case_number(t.which)));
    EXPECT_NEAR(t.direction.norm(), 1.0, 1e-12);
    const auto brute = check.ray_exit(t.direction, 10.0);
    ASSERT_EQ(t.exact_distance.has_value(), brute.has_value()) << t.reason;
    if (!brute) {
      EXPECT_EQ(t.reason, "no collision-free translation up to 10 m");
      continue;
    }
    ++compared;
    const double d = *t.exact_distance;
    EXPECT_NEAR(d, *brute, 1e-4);
    // Collision-free at the exact distance, colliding just before it: rebuild the translated
    // path and sample the translated robot's positions.
    const Vec2 delta = d * t.direction;
    const paths::Trajectory moved =
        f.low.with_path(paths::translate(f.robots[1].path, Vec3(delta.x(), delta.y(), 0.0)));
    const std::vector<Vec3> moved_positions =
        test_support::sample_positions(moved, f.dt(), f.low_positions.size());
    EXPECT_FALSE(test_support::direct_collides(f.high_positions, f.high_disc(), moved_positions,
                                               f.low_disc()));
    if (d > 1e-4) {
      EXPECT_TRUE(check.collides((d - 1e-4) * t.direction));
    }
  }
}

TEST(TranslationTest, ExactDistancesMatchABruteForceSearchOnThePaperScenario) {
  int compared = 0;
  expect_exact_distances_match(read_scenario(COLLMAP_DATA_DIR "/scenarios/paper_table1.yaml"),
                               "paper", compared);
  EXPECT_EQ(compared, 4);
}

TEST(TranslationTest, ExactDistancesCountOnlySamplesWhereTheHeightsMeet) {
  // The high disc (height 0.5) drives along x at z = 0; the low one climbs along y (z = y + 0.3)
  // (1 / sqrt 2 m/s along y when cruising) and meets it at the crossing at t = 5.38 s, just low
  // enough to collide (the high robot starts 1.334 s late to be there then). Moving the low path
  // along x makes them meet later, when the low robot is already above the high one: free, although
  // the discs still overlap in xy.
  Scenario sc = test_support::make_scenario(
      {test_support::disc_robot("high", 0.3, 0.5, PathSpec::Type::Line,
                                {Vec3(-3.0, 0.1, 0.0), Vec3(3.0, 0.1, 0.0)}, 1.0, 0.5, 1.334),
       test_support::disc_robot("low", 0.3, 1.0, PathSpec::Type::Line,
                                {Vec3(0.05, -3.0, -2.7), Vec3(0.05, 3.0, 3.3)}, 1.0, 0.5)},
      0.02);
  int compared = 0;
  expect_exact_distances_match(sc, "climbing", compared);
  EXPECT_EQ(compared, 4);
  // The same pair with the heights ignored (tall discs) needs a longer shift along +u_H.
  const test_support::PairFixture f = test_support::make_pair_fixture(sc);
  const PairAnalysis p = analyze_scenario(sc).pairs.at(0);
  ASSERT_TRUE(p.translations[0].exact_distance);
  test_support::TranslationChecker xy_only(f.high_positions, shapes::Disc{0.3, 100.0},
                                           f.low_positions, shapes::Disc{0.3, 100.0});
  const auto flat = xy_only.ray_exit(p.translations[0].direction, 10.0);
  ASSERT_TRUE(flat);
  EXPECT_LT(*p.translations[0].exact_distance, *flat - 0.05);
}

TEST(TranslationTest, ExactDistancesMatchABruteForceSearchOnRandomScenarios) {
  std::mt19937 rng(8080);
  test_support::PairOptions options;
  options.servo_period = 0.02;
  int scenarios = 0, compared = 0, attempts = 0;
  while (scenarios < 12 && attempts < 200) {
    ++attempts;
    const Scenario sc = test_support::random_crossing_pair(rng, options);
    const test_support::PairFixture f = test_support::make_pair_fixture(sc);
    const auto direct = test_support::direct_collision(
        f.high_positions, f.high_disc(), {&f.low_positions, 0, Vec2::Zero()}, f.low_disc(), false);
    if (!direct.first || direct.min_tie < 1e-9) continue;
    ++scenarios;
    expect_exact_distances_match(sc, "scenario " + std::to_string(scenarios), compared);
  }
  EXPECT_EQ(scenarios, 12);
  EXPECT_GE(compared, 40);
}

}  // namespace
}  // namespace collmap::analysis
