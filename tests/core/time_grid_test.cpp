// SPDX-License-Identifier: MIT
#include <collmap/core/time_grid.hpp>

#include <collmap/core/error.hpp>

#include "support/invalid_input.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <string>
#include <utility>

namespace collmap {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kNoSample = std::numeric_limits<std::size_t>::max();

using test_support::invalid_input_message;

// ---------------------------------------------------------------------------------------------
// K = ceil(T_end / dt - 1e-9)

TEST(TimeGridTest, EndTimeOnTheGridGivesThatSampleAsLast) {
  // 6.62 / 0.01 = 662 (the paper's Table 1 travel time on the default servo period).
  const TimeGrid grid(0.01, 6.62);
  EXPECT_EQ(grid.last(), 662u);
  EXPECT_EQ(grid.size(), 663u);
  EXPECT_DOUBLE_EQ(grid.period(), 0.01);
  EXPECT_NEAR(grid.end_time(), 6.62, 1e-12);
}

TEST(TimeGridTest, QuotientJustBelowAnIntegerIsNotRoundedDown) {
  // 0.3 / 0.1 = 2.9999999999999996 in double: K = 3, not 2.
  ASSERT_LT(0.3 / 0.1, 3.0);
  EXPECT_EQ(TimeGrid(0.1, 0.3).last(), 3u);
  // 0.7 / 0.1 = 6.9999999999999991: K = 7.
  ASSERT_LT(0.7 / 0.1, 7.0);
  EXPECT_EQ(TimeGrid(0.1, 0.7).last(), 7u);
}

TEST(TimeGridTest, QuotientJustAboveAnIntegerIsNotRoundedUp) {
  // 3 * 0.1 = 0.30000000000000004 and 0.30000000000000004 / 0.1 = 3.0000000000000004:
  // a plain ceil would add a fourth sample; the 1e-9 tolerance keeps K = 3.
  ASSERT_GT((3.0 * 0.1) / 0.1, 3.0);
  EXPECT_EQ(TimeGrid(0.1, 3.0 * 0.1).last(), 3u);
  // 0.07 / 0.01 = 7.000000000000001: K = 7.
  ASSERT_GT(0.07 / 0.01, 7.0);
  EXPECT_EQ(TimeGrid(0.01, 0.07).last(), 7u);
  // 2.22 / 0.01 = 222.00000000000003: K = 222.
  ASSERT_GT(2.22 / 0.01, 222.0);
  EXPECT_EQ(TimeGrid(0.01, 2.22).last(), 222u);
}

TEST(TimeGridTest, EndTimeBetweenSamplesRoundsUpSoTheGridCoversIt) {
  // Table 1 robot 1's exact travel time 2 * sqrt(10.9) = 6.6030 s -> 660.30 -> K = 661.
  const double arrival = 2.0 * std::sqrt(4.36 / 0.4);
  const TimeGrid grid(0.01, arrival);
  EXPECT_EQ(grid.last(), 661u);
  EXPECT_GE(grid.end_time(), arrival);
  EXPECT_LT(grid.time(grid.last() - 1), arrival);
  // 0.25 / 0.1 = 2.5 -> K = 3.
  EXPECT_EQ(TimeGrid(0.1, 0.25).last(), 3u);
}

TEST(TimeGridTest, ToleranceIsOneBillionthOfAPeriod) {
  // 2 + 1e-10 is within 1e-9 periods of t_2: K = 2. 2 + 1e-8 is not: K = 3.
  EXPECT_EQ(TimeGrid(1.0, 2.0 + 1e-10).last(), 2u);
  EXPECT_EQ(TimeGrid(1.0, 2.0 + 1e-8).last(), 3u);
  EXPECT_EQ(TimeGrid(0.1, 0.3 + 1e-6).last(), 4u);
}

TEST(TimeGridTest, ZeroEndTimeHoldsOnlyTheFirstSample) {
  const TimeGrid grid(0.01, 0.0);
  EXPECT_EQ(grid.last(), 0u);
  EXPECT_EQ(grid.size(), 1u);
  EXPECT_DOUBLE_EQ(grid.time(0), 0.0);
  EXPECT_DOUBLE_EQ(grid.end_time(), 0.0);
  // An end time far below one period still needs a sample to cover it.
  EXPECT_EQ(TimeGrid(0.01, 1e-6).last(), 1u);
}

TEST(TimeGridTest, SampleTimesAreIndexTimesPeriod) {
  const TimeGrid grid(0.01, 1.0);
  EXPECT_EQ(grid.last(), 100u);
  for (std::size_t k = 0; k <= grid.last(); ++k) {
    ASSERT_DOUBLE_EQ(grid.time(k), static_cast<double>(k) * 0.01) << k;
  }
  EXPECT_DOUBLE_EQ(grid.time(5), 0.05);
  EXPECT_DOUBLE_EQ(grid.end_time(), 1.0);
}

TEST(TimeGridTest, LastSampleCoversEndTimeOnRandomGrids) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> period(0.001, 0.5);
  std::uniform_real_distribution<double> end(0.0, 50.0);
  for (int i = 0; i < 500; ++i) {
    const double dt = period(rng);
    const double t_end = end(rng);
    const TimeGrid grid(dt, t_end);
    // The oracle: the smallest K with K * dt >= t_end - 1e-9 * dt, found by counting up.
    std::size_t k = 0;
    while (static_cast<double>(k) * dt < t_end - 1e-9 * dt) ++k;
    ASSERT_EQ(grid.last(), k) << "dt = " << dt << ", t_end = " << t_end;
  }
}

// ---------------------------------------------------------------------------------------------
// first_at_or_after

TEST(TimeGridTest, FirstAtOrAfterHandComputed) {
  const TimeGrid grid(0.1, 1.0);
  EXPECT_EQ(grid.first_at_or_after(-1.0), 0u);
  EXPECT_EQ(grid.first_at_or_after(0.0), 0u);
  EXPECT_EQ(grid.first_at_or_after(-kInf), 0u);
  EXPECT_EQ(grid.first_at_or_after(0.05), 1u);
  EXPECT_EQ(grid.first_at_or_after(0.1), 1u);           // on a sample: that sample
  EXPECT_EQ(grid.first_at_or_after(0.1 + 1e-12), 1u);   // within 1e-9 periods of it
  EXPECT_EQ(grid.first_at_or_after(0.1 + 1e-6), 2u);
  EXPECT_EQ(grid.first_at_or_after(0.3), 3u);           // 0.3 / 0.1 = 2.9999999999999996
  EXPECT_EQ(grid.first_at_or_after(3.0 * 0.1), 3u);     // 0.30000000000000004
  EXPECT_EQ(grid.first_at_or_after(0.35), 4u);
  EXPECT_EQ(grid.first_at_or_after(1.0), 10u);
  // Beyond the end: the index the sample would have.
  EXPECT_EQ(grid.first_at_or_after(2.05), 21u);
}

TEST(TimeGridTest, FirstAtOrAfterOfASampleTimeIsThatSample) {
  const TimeGrid grid(0.01, 6.62);
  for (std::size_t k = 0; k <= grid.last(); ++k) {
    ASSERT_EQ(grid.first_at_or_after(grid.time(k)), k) << k;
  }
}

TEST(TimeGridTest, FirstAtOrAfterMatchesLinearSearchAtRandomTimes) {
  std::mt19937 rng(7);
  const TimeGrid grid(0.01, 10.0);
  std::uniform_real_distribution<double> time(-1.0, 11.0);
  for (int i = 0; i < 5000; ++i) {
    const double t = time(rng);
    std::size_t k = 0;
    while (grid.time(k) < t - 1e-9 * grid.period()) ++k;
    ASSERT_EQ(grid.first_at_or_after(t), k) << "t = " << t;
  }
}

TEST(TimeGridTest, FirstAtOrAfterWithoutARepresentableIndexIsPastEveryGrid) {
  const TimeGrid grid(0.01, 1.0);
  EXPECT_EQ(grid.first_at_or_after(kInf), kNoSample);
  EXPECT_EQ(grid.first_at_or_after(1e300), kNoSample);
  EXPECT_EQ(grid.first_at_or_after(kNaN), kNoSample);
  EXPECT_GT(grid.first_at_or_after(1e300), grid.last());
}

// ---------------------------------------------------------------------------------------------
// Errors

TEST(TimeGridTest, ZeroPeriodThrowsWithPinnedMessage) {
  EXPECT_EQ(invalid_input_message([] { (void)TimeGrid(0.0, 1.0); }),
            "servo_period must be a finite number > 0 s, got 0");
  EXPECT_EQ(invalid_input_message([] { (void)TimeGrid(-0.01, 1.0); }),
            "servo_period must be a finite number > 0 s, got -0.01");
}

TEST(TimeGridTest, NaNOrInfinitePeriodThrowsWithPinnedMessage) {
  EXPECT_EQ(invalid_input_message([] { (void)TimeGrid(kNaN, 1.0); }),
            "servo_period must be a finite number > 0 s, got nan");
  EXPECT_EQ(invalid_input_message([] { (void)TimeGrid(kInf, 1.0); }),
            "servo_period must be a finite number > 0 s, got inf");
}

TEST(TimeGridTest, NegativeOrNaNEndTimeThrowsWithPinnedMessage) {
  EXPECT_EQ(invalid_input_message([] { (void)TimeGrid(0.01, -1.0); }),
            "end time must be a finite number >= 0 s, got -1");
  EXPECT_EQ(invalid_input_message([] { (void)TimeGrid(0.01, kNaN); }),
            "end time must be a finite number >= 0 s, got nan");
  EXPECT_EQ(invalid_input_message([] { (void)TimeGrid(0.01, kInf); }),
            "end time must be a finite number >= 0 s, got inf");
}

TEST(TimeGridTest, TooManySamplesThrowsInsteadOfAllocating) {
  // 1e3 s at 1e-9 s would be 1e12 + 1 samples.
  EXPECT_EQ(invalid_input_message([] { (void)TimeGrid(1e-9, 1e3); }),
            "the time grid would hold 1000000000001 samples (servo_period 1e-09 s over 1000 s); "
            "the limit is 50000000");
  // Quotients that overflow to infinity are refused too.
  EXPECT_THROW((void)TimeGrid(1e-300, 1e300), InvalidInput);
}

TEST(TimeGridTest, SampleLimitIsInclusive) {
  // K + 1 = 50'000'000 samples is allowed, one more is not.
  const TimeGrid at_limit(1.0, 49'999'999.0);
  EXPECT_EQ(at_limit.size(), TimeGrid::kMaxSamples);
  EXPECT_EQ(invalid_input_message([] { (void)TimeGrid(1.0, 50'000'000.0); }),
            "the time grid would hold 50000001 samples (servo_period 1 s over 5e+07 s); "
            "the limit is 50000000");
}

}  // namespace
}  // namespace collmap
