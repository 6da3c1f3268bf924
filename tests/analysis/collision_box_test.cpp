// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <collmap/analysis/map/collision_box.hpp>
#include <collmap/analysis/regions/disc_region.hpp>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "support/disc_oracle.hpp"
#include "support/disc_scenarios.hpp"
#include "support/pair_fixture.hpp"

namespace collmap::analysis {
namespace {

IntervalSet set(std::vector<std::pair<double, double>> ivs) {
  IntervalSet out;
  for (const auto& [lo, hi] : ivs) out.add(lo, hi);
  return out;
}

TEST(CollisionBoxTest, SpansFirstToLastNonEmptySampleAndAllIntervalEnds) {
  // t = 0, 0.1, ..., 0.5; samples 1..3 hold intervals (an empty one in between counts as inside).
  const CollisionRegion region(
      TimeGrid(0.1, 0.5), 4.0,
      {set({}), set({{1.0, 2.0}}), set({}), set({{0.5, 0.7}, {3.0, 3.2}}), set({}), set({})});
  const std::optional<CollisionBox> box = collision_box(region);
  ASSERT_TRUE(box.has_value());
  EXPECT_DOUBLE_EQ(box->t_start, 0.1);
  EXPECT_DOUBLE_EQ(box->t_end, 0.30000000000000004);  // 3 * 0.1
  EXPECT_DOUBLE_EQ(box->s_min, 0.5);
  EXPECT_DOUBLE_EQ(box->s_max, 3.2);
}

TEST(CollisionBoxTest, SingleSampleGivesADegenerateBox) {
  const CollisionRegion region(TimeGrid(0.5, 1.0), 2.0, {set({}), set({}), set({{1.25, 1.5}})});
  const auto box = collision_box(region);
  ASSERT_TRUE(box);
  EXPECT_DOUBLE_EQ(box->t_start, 1.0);
  EXPECT_DOUBLE_EQ(box->t_end, 1.0);
  EXPECT_DOUBLE_EQ(box->s_min, 1.25);
  EXPECT_DOUBLE_EQ(box->s_max, 1.5);
}

TEST(CollisionBoxTest, EmptyRegionHasNoBox) {
  const CollisionRegion region(TimeGrid(0.5, 1.0), 2.0, {set({}), set({}), set({})});
  EXPECT_FALSE(collision_box(region).has_value());
}

TEST(CollisionBoxTest, MatchesABruteForceScanOfTheSampledRegion) {
  // The box of the region found by dense sampling of s at every servo sample (direct overlap
  // predicate, boundaries bisected) against collision_box of the closed-form region.
  std::mt19937 rng(99);
  test_support::PairOptions options;
  options.servo_period = 0.1;
  int boxes = 0, empty = 0;
  for (int trial = 0; trial < 60; ++trial) {
    // Every fourth scenario is pushed apart so that some regions are empty.
    Scenario sc = test_support::random_crossing_pair(rng, options);
    if (trial % 4 == 3) {
      for (Vec3& p : sc.robots[1].path.points) p.y() += 10.0;
    }
    const test_support::PairFixture f = test_support::make_pair_fixture(sc);
    const paths::Path& low_path = *f.robots[1].path;
    std::optional<CollisionBox> oracle;
    for (std::size_t k = 0; k < f.grid.size(); ++k) {
      const Vec3 p = f.high.position(f.grid.time(k));
      const auto ivs =
          test_support::dense_overlap_intervals(p, f.high_disc(), low_path, f.low_disc(), 5000);
      if (ivs.empty()) continue;
      const double t = f.grid.time(k);
      if (!oracle) oracle = CollisionBox{t, t, ivs.front().first, ivs.back().second};
      oracle->t_end = t;
      oracle->s_min = std::min(oracle->s_min, ivs.front().first);
      oracle->s_max = std::max(oracle->s_max, ivs.back().second);
    }
    const auto box =
        collision_box(build_disc_region(f.high, f.high_disc(), low_path, f.low_disc(), f.grid));
    ASSERT_EQ(box.has_value(), oracle.has_value()) << trial;
    if (!box) {
      ++empty;
      continue;
    }
    ++boxes;
    EXPECT_DOUBLE_EQ(box->t_start, oracle->t_start) << trial;
    EXPECT_DOUBLE_EQ(box->t_end, oracle->t_end) << trial;
    EXPECT_NEAR(box->s_min, oracle->s_min, 1e-9) << trial;
    EXPECT_NEAR(box->s_max, oracle->s_max, 1e-9) << trial;
  }
  EXPECT_GE(boxes, 35);
  EXPECT_GE(empty, 10);
}

}  // namespace
}  // namespace collmap::analysis
