// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <collmap/analysis/map/tlvstc.hpp>
#include <collmap/analysis/regions/disc_region.hpp>
#include <collmap/core/velocity_profile.hpp>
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

TEST(TlvstcTest, IsTheTimingsPositionAtEverySample) {
  // L = 4 m, vmax 1, accel 0.5: s = t^2 / 4 for t <= 2, 1 + (t - 2) until 4, 4 - (6 - t)^2 / 4.
  const VelocityProfile p(4.0, 1.0, 0.5);
  const TimeGrid grid(0.5, 7.0);
  const auto curve = tlvstc(p, grid);
  ASSERT_EQ(curve.size(), grid.size());
  const double expected[] = {0.0, 0.0625, 0.25, 0.5625, 1.0, 1.5, 2.0, 2.5,
                             3.0, 3.4375, 3.75, 3.9375, 4.0, 4.0, 4.0};
  for (std::size_t k = 0; k < curve.size(); ++k) {
    EXPECT_DOUBLE_EQ(curve[k].t, 0.5 * static_cast<double>(k));
    EXPECT_NEAR(curve[k].s, expected[k], 1e-12) << k;
  }
}

TEST(TlvstcTest, SamplesToCheckExtendPastTheGridUntilArrival) {
  const CollisionRegion region(TimeGrid(0.1, 1.0), 4.0, std::vector<IntervalSet>(11));
  EXPECT_EQ(samples_to_check(region, VelocityProfile(0.1, 1.0, 1.0)), 11u);  // arrives early
  // L = 4, vmax 1, accel 0.5, delay 0.05: 2 s accelerating, 2 s cruising, 2 s braking; arrival
  // at 6.05 s, first sample at or after it k = 61, so 62 samples.
  EXPECT_EQ(samples_to_check(region, VelocityProfile(4.0, 1.0, 0.5, 0.05)), 62u);
}

TEST(TlvstcTest, FirstCollisionFindsTheFirstSampleInsideTheRegion) {
  // s(t) = t^2 / 4 over the first 2 s (L = 4 m, vmax 1, accel 0.5). Sample k = 3 (t = 0.3) holds
  // [0.02, 0.03]: s = 0.0225. Sample 2 (t = 0.2, s = 0.01) holds [0.011, 1] and is missed.
  std::vector<IntervalSet> samples(11);
  samples[2] = set({{0.011, 1.0}});
  samples[3] = set({{0.02, 0.03}});
  samples[5] = set({{0.0, 4.0}});
  const CollisionRegion region(TimeGrid(0.1, 1.0), 4.0, samples);
  const VelocityProfile p(4.0, 1.0, 0.5);
  ASSERT_TRUE(first_collision(region, p).has_value());
  EXPECT_EQ(*first_collision(region, p), 3u);
  EXPECT_TRUE(collides(region, p));
}

TEST(TlvstcTest, RegionAtTheLastSampleBlocksTheRestOfTheTiming) {
  // Only the last grid sample (t = 1) holds [3.9, 4]: the timing (arrival 6 s) reaches s = 3.9
  // at t = 6 - sqrt(2 * 0.1 / 0.5) = 5.3675 s, after the grid ends; the first colliding sample
  // is the first k with t_k >= that time, k = 54.
  std::vector<IntervalSet> samples(11);
  samples[10] = set({{3.9, 4.0}});
  const CollisionRegion region(TimeGrid(0.1, 1.0), 4.0, samples);
  const VelocityProfile p(4.0, 1.0, 0.5);
  const auto k = first_collision(region, p);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, static_cast<std::size_t>(std::ceil((6.0 - std::sqrt(0.4)) / 0.1)));
  // A region that stops before the goal does not block a timing that has passed it.
  samples[10] = set({{3.0, 3.5}});
  EXPECT_FALSE(collides(CollisionRegion(TimeGrid(0.1, 1.0), 4.0, samples),
                        VelocityProfile(4.0, 10.0, 100.0)));
}

TEST(TlvstcTest, CollidesAgreesWithADirectDistanceCheckOnRandomScenarios) {
  std::mt19937 rng(1234);
  test_support::PairOptions options;
  options.servo_period = 0.02;
  options.meet_spread = 2.0;
  int checked = 0, colliding = 0, free = 0, ties = 0, delayed_checked = 0;
  while (checked < 250) {
    const Scenario sc = test_support::random_crossing_pair(rng, options);
    const test_support::PairFixture f = test_support::make_pair_fixture(sc);
    const CollisionRegion region = f.disc_region();
    const test_support::DirectCheck direct = test_support::direct_collision(
        f.high_positions, f.high_disc(), {&f.low_positions, 0, Vec2::Zero()}, f.low_disc(), false);
    if (direct.min_tie < 1e-9) {
      ++ties;
      continue;
    }
    ++checked;
    const auto code = first_collision(region, *f.robots[1].profile);
    ASSERT_EQ(code.has_value(), direct.first.has_value()) << checked;
    EXPECT_EQ(collides(region, *f.robots[1].profile), direct.first.has_value());
    if (code) {
      ++colliding;
      EXPECT_EQ(*code, *direct.first) << checked;
    } else {
      ++free;
    }
    // The same region against the low robot delayed by a random (non-servo-multiple) time,
    // which runs past the grid: positions straight from the delayed trajectory.
    const double delay = test_support::uniform(rng, 0.0, 4.0);
    const auto delayed = std::make_shared<VelocityProfile>(f.robots[1].profile->delayed(delay));
    const paths::Trajectory low_d = f.low.with_timing(delayed);
    const std::vector<Vec3> low_positions = test_support::sample_positions(
        low_d, f.dt(), test_support::samples_until(delayed->arrival_time(), f.dt()));
    const auto direct_d = test_support::direct_collision(
        f.high_positions, f.high_disc(), {&low_positions, 0, Vec2::Zero()}, f.low_disc(), false);
    if (direct_d.min_tie < 1e-9) continue;
    ++delayed_checked;
    const auto code_d = first_collision(region, *delayed);
    ASSERT_EQ(code_d.has_value(), direct_d.first.has_value()) << checked << " delay " << delay;
    if (code_d) {
      EXPECT_EQ(*code_d, *direct_d.first);
    }
  }
  EXPECT_GE(colliding, 60);
  EXPECT_GE(free, 60);
  EXPECT_GE(delayed_checked, 240);
  EXPECT_LE(ties, 5);
}

}  // namespace
}  // namespace collmap::analysis
