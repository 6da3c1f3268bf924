// SPDX-License-Identifier: MIT
#include <collmap/core/piecewise_linear_timing.hpp>

#include <collmap/core/error.hpp>

#include "support/invalid_input.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <string>
#include <vector>

namespace collmap {
namespace {

using test_support::invalid_input_message;

// Knots by hand: wait at s = 0 until t = 1, 2 m in 1 s (2 m/s), wait 1 s, 1 m in 2 s (0.5 m/s).
//   t: 0  1  2  3  5
//   s: 0  0  2  2  3
PiecewiseLinearTiming reference() { return {{0, 1, 2, 3, 5}, {0, 0, 2, 2, 3}}; }

TEST(PiecewiseLinearTimingTest, HandComputedPositionsSpeedsAndTimes) {
  const PiecewiseLinearTiming p = reference();
  EXPECT_DOUBLE_EQ(p.length(), 3.0);
  EXPECT_DOUBLE_EQ(p.start_time(), 1.0);
  EXPECT_DOUBLE_EQ(p.arrival_time(), 5.0);
  EXPECT_DOUBLE_EQ(p.max_speed(), 2.0);
  EXPECT_DOUBLE_EQ(p.position(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(p.position(0.5), 0.0);
  EXPECT_DOUBLE_EQ(p.position(1.5), 1.0);
  EXPECT_DOUBLE_EQ(p.position(2.5), 2.0);
  EXPECT_DOUBLE_EQ(p.position(4.0), 2.5);
  EXPECT_DOUBLE_EQ(p.position(9.0), 3.0);
  EXPECT_DOUBLE_EQ(p.velocity(0.5), 0.0);
  EXPECT_DOUBLE_EQ(p.velocity(1.0), 2.0);  // the later piece at a knot
  EXPECT_DOUBLE_EQ(p.velocity(2.5), 0.0);
  EXPECT_DOUBLE_EQ(p.velocity(4.0), 0.5);
  EXPECT_DOUBLE_EQ(p.velocity(5.0), 0.0);
  EXPECT_DOUBLE_EQ(p.time_at(0.0), 1.0);
  EXPECT_DOUBLE_EQ(p.time_at(1.0), 1.5);
  EXPECT_DOUBLE_EQ(p.time_at(2.0), 2.0);  // earliest time at s = 2, not the end of the wait
  EXPECT_DOUBLE_EQ(p.time_at(2.5), 4.0);
  EXPECT_DOUBLE_EQ(p.time_at(3.0), 5.0);
  EXPECT_DOUBLE_EQ(p.time_at(7.0), 5.0);
}

TEST(PiecewiseLinearTimingTest, TimeAtInvertsPositionOnRandomKnots) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> step(0.01, 1.0);
  std::bernoulli_distribution wait(0.3);
  std::vector<double> t{0.0}, s{0.0};
  for (int i = 0; i < 50; ++i) {
    t.push_back(t.back() + step(rng));
    s.push_back(s.back() + (wait(rng) ? 0.0 : step(rng)));
  }
  s.back() += 0.5;
  const PiecewiseLinearTiming p(t, s);
  for (int i = 0; i < 500; ++i) {
    const double q = std::uniform_real_distribution<double>(0.0, p.length())(rng);
    const double tq = p.time_at(q);
    EXPECT_NEAR(p.position(tq), q, 1e-9);
    EXPECT_LT(p.position(tq - 1e-7), q + 1e-12);  // earliest
  }
  // position is nondecreasing and its slope never exceeds max_speed().
  double prev = 0.0;
  for (double x = -1.0; x < t.back() + 1.0; x += 1e-3) {
    const double now = p.position(x);
    EXPECT_GE(now, prev);
    EXPECT_LE(now - prev, p.max_speed() * 1e-3 + 1e-12);
    prev = now;
  }
}

TEST(PiecewiseLinearTimingTest, BadKnotsAreRejectedWithTheirIndex) {
  EXPECT_EQ(invalid_input_message([] { PiecewiseLinearTiming({0.0}, {0.0}); }),
            "piecewise-linear timing: needs as many times as positions (>= 2), got 1 and 1");
  EXPECT_EQ(invalid_input_message([] { PiecewiseLinearTiming({0, 1, 1}, {0, 1, 2}); }),
            "piecewise-linear timing: knot 2 (t = 1 s, s = 2 m): times must increase");
  EXPECT_EQ(invalid_input_message([] { PiecewiseLinearTiming({0, 1, 2}, {0, 2, 1}); }),
            "piecewise-linear timing: knot 2 (t = 2 s, s = 1 m): positions must not decrease");
  EXPECT_EQ(invalid_input_message([] { PiecewiseLinearTiming({0, 1}, {0.5, 1}); }),
            "piecewise-linear timing: knot 0 (t = 0 s, s = 0.5 m): the first position must be 0");
  EXPECT_EQ(invalid_input_message([] { PiecewiseLinearTiming({0, 1}, {0, 0}); }),
            "piecewise-linear timing: knot 1 (t = 1 s, s = 0 m): the length must be > 0");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(invalid_input_message([&] { PiecewiseLinearTiming({0, nan}, {0, 1}); }),
            "piecewise-linear timing: knot 1 (t = nan s, s = 1 m): not finite");
}

}  // namespace
}  // namespace collmap
