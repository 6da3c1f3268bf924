// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <collmap/analysis/map/collision_region.hpp>
#include <collmap/core/error.hpp>
#include "support/invalid_input.hpp"
#include <string>
#include <utility>
#include <vector>

namespace collmap::analysis {
namespace {

IntervalSet set(std::vector<std::pair<double, double>> ivs) {
  IntervalSet out;
  for (const auto& [lo, hi] : ivs) out.add(lo, hi);
  return out;
}

using test_support::invalid_input_message;

TEST(CollisionRegionTest, HoldsOneSamplePerGridPoint) {
  const TimeGrid grid(0.5, 1.0);  // t = 0, 0.5, 1
  const CollisionRegion region(grid, 4.0, {set({}), set({{1.0, 2.0}}), set({{3.0, 4.0}})});
  EXPECT_EQ(region.size(), 3u);
  EXPECT_DOUBLE_EQ(region.low_length(), 4.0);
  EXPECT_DOUBLE_EQ(region.grid().period(), 0.5);
  EXPECT_TRUE(region.at(0).empty());
  EXPECT_TRUE(region.at(1).contains(1.5));
  EXPECT_FALSE(region.empty());
}

TEST(CollisionRegionTest, SamplesPastTheGridRepeatTheLastOne) {
  const CollisionRegion region(TimeGrid(0.5, 1.0), 4.0,
                               {set({{0.0, 0.5}}), set({}), set({{3.0, 4.0}})});
  for (const std::size_t k : {3u, 4u, 1000u}) {
    ASSERT_EQ(region.at(k).intervals().size(), 1u);
    EXPECT_DOUBLE_EQ(region.at(k).min(), 3.0);
    EXPECT_DOUBLE_EQ(region.at(k).max(), 4.0);
  }
}

TEST(CollisionRegionTest, IsEmptyOnlyWhenNoSampleHoldsAnInterval) {
  EXPECT_TRUE(CollisionRegion(TimeGrid(0.5, 1.0), 1.0, {set({}), set({}), set({})}).empty());
  EXPECT_FALSE(
      CollisionRegion(TimeGrid(0.5, 1.0), 1.0, {set({}), set({}), set({{1.0, 1.0}})}).empty());
}

TEST(CollisionRegionTest, RejectsASampleCountThatDiffersFromTheGrid) {
  EXPECT_EQ(invalid_input_message([] {
              CollisionRegion(TimeGrid(0.5, 1.5), 1.0, {set({}), set({}), set({})});
            }),
            "collision region: 3 samples for a grid of 4");
}

TEST(CollisionRegionTest, RejectsALowPathLengthThatIsNotPositive) {
  for (const double length : {0.0, -1.0}) {
    EXPECT_EQ(
        invalid_input_message([&] { CollisionRegion(TimeGrid(1.0, 0.0), length, {set({})}); }),
        "collision region: low path length must be > 0");
  }
}

}  // namespace
}  // namespace collmap::analysis
