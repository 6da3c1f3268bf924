// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <collmap/analysis/avoidance/time_delay.hpp>
#include <collmap/analysis/map/tlvstc.hpp>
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

using test_support::line_robot;
using test_support::make_scenario;

IntervalSet set(std::vector<std::pair<double, double>> ivs) {
  IntervalSet out;
  for (const auto& [lo, hi] : ivs) out.add(lo, hi);
  return out;
}

// The brute-force oracle of disc_oracle.hpp on a fixture's sampled positions.
test_support::BruteDelay brute_force_delay(const test_support::PairFixture& f, long m_max) {
  return test_support::brute_force_delay(f.high_positions, f.high_disc(), f.low_positions,
                                         f.low_disc(), m_max);
}

// ---------------------------------------------------------------------------------------------
// Paper delay

TEST(TimeDelayTest, PaperDelayIsTEndMinusTheLowRobotsTimeAtSMin) {
  // Low: L = 4 m, vmax 1, accel 0.5: 2 s accelerating over 1 m, cruising from t = 2 (s = 1).
  const VelocityProfile low(4.0, 1.0, 0.5);
  // s_min = 2.5 (cruising): t_L = 2 + 1.5 / 1 = 3.5 s; t_end = 5 -> 1.5 s.
  EXPECT_NEAR(paper_delay(CollisionBox{1.0, 5.0, 2.5, 3.0}, low), 1.5, 1e-12);
  // s_min = 0.5 (accelerating): t_L = sqrt(2 * 0.5 / 0.5) = sqrt(2) s.
  EXPECT_NEAR(paper_delay(CollisionBox{1.0, 5.0, 0.5, 3.0}, low), 5.0 - std::sqrt(2.0), 1e-12);
  // s_min = 3.5 (braking): t_L = 6 - sqrt(2 * 0.5 / 0.5) s.
  EXPECT_NEAR(paper_delay(CollisionBox{1.0, 5.0, 3.5, 3.9}, low), 5.0 - (6.0 - std::sqrt(2.0)),
              1e-12);
  // The start delay counts: 0.7 s later, 0.7 s less delay.
  EXPECT_NEAR(paper_delay(CollisionBox{1.0, 5.0, 2.5, 3.0}, low.delayed(0.7)), 0.8, 1e-12);
  // A box that ends before the low robot reaches s_min needs no delay.
  EXPECT_DOUBLE_EQ(paper_delay(CollisionBox{1.0, 3.0, 2.5, 3.0}, low), 0.0);
}

// ---------------------------------------------------------------------------------------------
// Minimal delay

TEST(TimeDelayTest, MinimalDelayOnAHandMadeRegion) {
  // L = 10 m, vmax 10, accel 100: s = 50 t^2 until t = 0.1 (0.5 m), then 0.5 + 10 (t - 0.1).
  // Samples t = 0.1 k; the region holds [1, 2] for k = 0..5 and nothing after. The timing is in
  // [1, 2] only at its own sample j = 2 (s = 1.5); delayed by m samples it is there at k = m + 2,
  // which is blocked for m <= 3. Minimal delay: m = 4, 0.4 s. The paper's: 0.5 - t_L(1) = 0.35.
  std::vector<IntervalSet> samples(11);
  for (std::size_t k = 0; k <= 5; ++k) samples[k] = set({{1.0, 2.0}});
  const CollisionRegion region(TimeGrid(0.1, 1.0), 10.0, samples);
  const VelocityProfile low(10.0, 10.0, 100.0);
  ASSERT_TRUE(collides(region, low));
  const MinimalDelay md = minimal_delay(region, low, 10.0);
  ASSERT_TRUE(md.delay.has_value()) << md.reason;
  EXPECT_DOUBLE_EQ(*md.delay, 0.4);
  EXPECT_EQ(md.reason, "");
  const auto box = collision_box(region);
  ASSERT_TRUE(box);
  EXPECT_NEAR(paper_delay(*box, low), 0.35, 1e-12);
}

TEST(TimeDelayTest, NoDelayIsNeededWhenThePairDoesNotCollide) {
  std::vector<IntervalSet> samples(11);
  samples[10] = set({{1.0, 2.0}});  // the high robot arrives where the low one has long passed
  const CollisionRegion region(TimeGrid(0.1, 1.0), 10.0, samples);
  const MinimalDelay md = minimal_delay(region, VelocityProfile(10.0, 10.0, 100.0), 10.0);
  ASSERT_TRUE(md.delay.has_value());
  EXPECT_DOUBLE_EQ(*md.delay, 0.0);
}

TEST(TimeDelayTest, MinimalDelayMatchesBruteForceOnRandomCollidingScenarios) {
  std::mt19937 rng(31337);
  test_support::PairOptions options;
  options.servo_period = 0.02;
  int checked = 0, ties = 0, attempts = 0, solved = 0, unsolved = 0;
  while (checked < 200 && attempts < 1000) {
    ++attempts;
    const Scenario sc = test_support::random_crossing_pair(rng, options);
    const test_support::PairFixture f = test_support::make_pair_fixture(sc);
    if (!test_support::direct_collides(f.high_positions, f.high_disc(), f.low_positions,
                                       f.low_disc())) {
      continue;
    }
    const CollisionRegion region = f.disc_region();
    const double max_delay = 40.0;
    const test_support::BruteDelay brute =
        brute_force_delay(f, static_cast<long>(max_delay / f.dt()));
    if (brute.tie) {
      ++ties;
      continue;
    }
    ++checked;
    const MinimalDelay md = minimal_delay(region, *f.robots[1].profile, max_delay);
    ASSERT_EQ(md.delay.has_value(), brute.m.has_value()) << checked << ": " << md.reason;
    if (!md.delay) {
      ++unsolved;
      EXPECT_FALSE(md.reason.empty());
      continue;
    }
    EXPECT_NEAR(*md.delay, static_cast<double>(*brute.m) * f.dt(), 1e-12) << checked;
    EXPECT_TRUE(md.reason.empty());
    EXPECT_GT(*brute.m, 0);  // the pair collides undelayed
    ++solved;
  }
  EXPECT_EQ(checked, 200);
  EXPECT_GE(solved, 140);
  EXPECT_LE(ties, 5);
  EXPECT_GE(unsolved, 1);  // starts that already overlap, robots parked on the other's path
}

// The pair collides, and neither minimal_delay (for this reason) nor the brute-force search over
// 1000 delays finds a delay that avoids it.
void expect_no_delay(const Scenario& sc, const std::string& reason) {
  const test_support::PairFixture f = test_support::make_pair_fixture(sc);
  const CollisionRegion region = f.disc_region();
  ASSERT_TRUE(collides(region, *f.robots[1].profile));
  const MinimalDelay md = minimal_delay(region, *f.robots[1].profile, 3600.0);
  EXPECT_FALSE(md.delay.has_value());
  EXPECT_EQ(md.reason, reason);
  EXPECT_FALSE(brute_force_delay(f, 1000).m.has_value());
}

TEST(TimeDelayTest, NoDelayWhenTheHighRobotParksOnTheLowRobotsGoal) {
  // The high robot ends at (4, 0), the low robot's goal: every delay collides once the low robot
  // rests there.
  const Scenario sc = make_scenario({line_robot("h", 0.3, {4.0, -3.0}, {4.0, 0.0}, 1.0, 0.5),
                                     line_robot("l", 0.3, {0.0, 0.0}, {4.0, 0.0}, 1.0, 0.5)},
                                    0.02);
  expect_no_delay(sc, "the low robot's goal lies inside the high robot's final position");
}

TEST(TimeDelayTest, NoDelayWhenTheHighRobotParksAcrossTheLowPath) {
  // The high robot drives from (2, -1) onto (2, 0), on the low path, and stays there (it arrives
  // at t = 2 s, before the low robot, which needs 2.4 s to get within 0.6 m of x = 2).
  const Scenario sc = make_scenario({line_robot("h", 0.3, {2.0, -1.0}, {2.0, 0.0}, 1.0, 1.0),
                                     line_robot("l", 0.3, {0.0, 0.0}, {4.0, 0.0}, 1.0, 0.5)},
                                    0.02);
  expect_no_delay(sc, "the high robot rests on the low robot's path after its arrival");
}

TEST(TimeDelayTest, NoDelayUpToTheLimitSaysSo) {
  // A crossing that needs about 1.3 s of delay, searched only up to 0.25 s.
  const Scenario sc = make_scenario({line_robot("h", 0.3, {2.0, -2.0}, {2.0, 2.0}, 1.0, 0.5),
                                     line_robot("l", 0.3, {0.0, 0.0}, {4.0, 0.0}, 1.0, 0.5)},
                                    0.02);
  const test_support::PairFixture f = test_support::make_pair_fixture(sc);
  const CollisionRegion region = f.disc_region();
  const test_support::BruteDelay brute = brute_force_delay(f, 5000);
  ASSERT_TRUE(brute.m.has_value());
  ASSERT_GT(static_cast<double>(*brute.m) * f.dt(), 0.25);
  const MinimalDelay md = minimal_delay(region, *f.robots[1].profile, 0.25);
  EXPECT_FALSE(md.delay.has_value());
  EXPECT_EQ(md.reason, "no delay up to 0.25 s avoids the collision region");
  // With room enough, the search finds the brute-force answer.
  const MinimalDelay full = minimal_delay(region, *f.robots[1].profile, 3600.0);
  ASSERT_TRUE(full.delay.has_value());
  EXPECT_NEAR(*full.delay, static_cast<double>(*brute.m) * f.dt(), 1e-12);
}

}  // namespace
}  // namespace collmap::analysis
