// SPDX-License-Identifier: MIT
#include <collmap/core/velocity_profile.hpp>

#include <collmap/core/error.hpp>

#include "support/invalid_input.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace collmap {
namespace {

constexpr double kEps = 1e-12;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

using test_support::invalid_input_message;

// Trapezoidal reference: length 10 m, vmax 2 m/s, accel 1 m/s^2.
//   vmax^2 / accel = 4 m <= 10 m            -> trapezoidal
//   accelerating: k_v = vmax / accel = 2 s, covering 0.5 * 1 * 2^2 = 2 m   (t in [0, 2])
//   cruising:     (10 - 2 * 2) / 2 = 3 s at 2 m/s, covering 6 m            (t in [2, 5])
//   decelerating: 2 s, covering 2 m                                       (t in [5, 7])
//   duration = 2 + 3 + 2 = 7 s
VelocityProfile trapezoid(double start_delay = 0.0) {
  return VelocityProfile(10.0, 2.0, 1.0, start_delay);
}

// Triangular reference: length 4 m, vmax 3 m/s, accel 1 m/s^2.
//   vmax^2 / accel = 9 m > 4 m              -> triangular
//   k_v = sqrt(4 / 1) = 2 s, peak speed 1 * 2 = 2 m/s, 2 m accelerating, 2 m decelerating
//   duration = 4 s
VelocityProfile triangle(double start_delay = 0.0) {
  return VelocityProfile(4.0, 3.0, 1.0, start_delay);
}

// ---------------------------------------------------------------------------------------------
// Shape and section lengths

TEST(VelocityProfileTest, TrapezoidalSectionsAreHandComputed) {
  const VelocityProfile p = trapezoid();
  EXPECT_EQ(p.shape(), VelocityProfile::Shape::Trapezoidal);
  EXPECT_DOUBLE_EQ(p.accel_time(), 2.0);
  EXPECT_DOUBLE_EQ(p.cruise_time(), 3.0);
  EXPECT_DOUBLE_EQ(p.duration(), 7.0);
  EXPECT_DOUBLE_EQ(p.peak_speed(), 2.0);
  EXPECT_DOUBLE_EQ(p.max_speed(), 2.0);
  EXPECT_DOUBLE_EQ(p.length(), 10.0);
  EXPECT_DOUBLE_EQ(p.vmax(), 2.0);
  EXPECT_DOUBLE_EQ(p.accel(), 1.0);
  EXPECT_DOUBLE_EQ(p.start_time(), 0.0);
  EXPECT_DOUBLE_EQ(p.arrival_time(), 7.0);
}

TEST(VelocityProfileTest, TriangularSectionsAreHandComputed) {
  const VelocityProfile p = triangle();
  EXPECT_EQ(p.shape(), VelocityProfile::Shape::Triangular);
  EXPECT_DOUBLE_EQ(p.accel_time(), 2.0);
  EXPECT_DOUBLE_EQ(p.cruise_time(), 0.0);
  EXPECT_DOUBLE_EQ(p.duration(), 4.0);
  EXPECT_DOUBLE_EQ(p.peak_speed(), 2.0);
  EXPECT_DOUBLE_EQ(p.arrival_time(), 4.0);
}

// The paper's Table 1, robot 1: 4.36 m at vmax 1.5 m/s, accel 0.4 m/s^2.
//   vmax^2 / accel = 5.625 m > 4.36 m       -> triangular
//   k_v = sqrt(4.36 / 0.4) = sqrt(10.9) = 3.30151480 s
//   duration = 2 * sqrt(10.9) = 6.60302961 s (the table rounds up to 6.62 s on its grid)
//   peak speed = 0.4 * sqrt(10.9) = 1.32060592 m/s < vmax
TEST(VelocityProfileTest, PaperTable1Robot1IsTriangular) {
  const VelocityProfile p(4.36, 1.5, 0.4);
  const double kv = std::sqrt(4.36 / 0.4);
  EXPECT_EQ(p.shape(), VelocityProfile::Shape::Triangular);
  EXPECT_NEAR(p.accel_time(), 3.3015148038438356, kEps);
  EXPECT_NEAR(p.duration(), 2.0 * kv, kEps);
  EXPECT_NEAR(p.duration(), 6.603029607687671, kEps);
  EXPECT_DOUBLE_EQ(p.cruise_time(), 0.0);
  EXPECT_NEAR(p.peak_speed(), 1.3206059215375343, kEps);
  // s(1) = 0.5 * 0.4 * 1^2 = 0.2 m; s(2) = 0.5 * 0.4 * 4 = 0.8 m; s(k_v) = 4.36 / 2 = 2.18 m;
  // s(5) = 4.36 - 0.5 * 0.4 * (6.60302961 - 5)^2 = 3.84605922 m.
  EXPECT_NEAR(p.position(1.0), 0.2, kEps);
  EXPECT_NEAR(p.position(2.0), 0.8, kEps);
  EXPECT_NEAR(p.position(kv), 2.18, kEps);
  EXPECT_NEAR(p.position(5.0), 3.846059215375343, 1e-11);
  EXPECT_NEAR(p.position(p.duration()), 4.36, kEps);
}

// Triangular when the path is *shorter* than vmax^2 / accel: 4 m at vmax 2, accel 1 is exactly the
// limit, so it is trapezoidal with no cruise; 3.99 m is triangular.
TEST(VelocityProfileTest, PathOfExactlyVmaxSquaredOverAccelIsTrapezoidalWithoutCruise) {
  const VelocityProfile at_limit(4.0, 2.0, 1.0);
  EXPECT_EQ(at_limit.shape(), VelocityProfile::Shape::Trapezoidal);
  EXPECT_DOUBLE_EQ(at_limit.cruise_time(), 0.0);
  EXPECT_DOUBLE_EQ(at_limit.duration(), 4.0);
  EXPECT_DOUBLE_EQ(at_limit.peak_speed(), 2.0);

  const VelocityProfile below(3.99, 2.0, 1.0);
  EXPECT_EQ(below.shape(), VelocityProfile::Shape::Triangular);
  EXPECT_NEAR(below.peak_speed(), std::sqrt(3.99), kEps);
  EXPECT_LT(below.peak_speed(), 2.0);

  // The paper's robots at the limit: 1.5^2 / 0.4 = 5.625 m -> k_v = 3.75 s, duration 7.5 s.
  const VelocityProfile paper_limit(5.625, 1.5, 0.4);
  EXPECT_EQ(paper_limit.shape(), VelocityProfile::Shape::Trapezoidal);
  EXPECT_DOUBLE_EQ(paper_limit.cruise_time(), 0.0);
  EXPECT_NEAR(paper_limit.duration(), 7.5, kEps);
}

// 0.7^2 / 0.3 computed in double lands where (L - 2 * accel length) / vmax rounds to -3e-16 s:
// the cruise must not be negative, or the cruising section would end before it begins.
TEST(VelocityProfileTest, CruiseTimeIsNeverNegativeAtTheTriangularLimit) {
  std::vector<std::pair<double, double>> limits = {{0.7, 0.3}, {0.7, 0.6}, {1.3, 0.3}, {1.1, 2.7}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> param(0.1, 5.0);
  for (int i = 0; i < 2000; ++i) limits.emplace_back(param(rng), param(rng));
  for (const auto& [vmax, accel] : limits) {
    const VelocityProfile p(vmax * vmax / accel, vmax, accel);
    ASSERT_EQ(p.shape(), VelocityProfile::Shape::Trapezoidal) << vmax << " " << accel;
    ASSERT_GE(p.cruise_time(), 0.0) << "vmax " << vmax << ", accel " << accel;
    ASSERT_GE(p.duration(), 2.0 * p.accel_time()) << "vmax " << vmax << ", accel " << accel;
    ASSERT_NEAR(p.distance(p.start_time(), p.arrival_time()), p.length(), 1e-12 * p.length());
  }
}

TEST(VelocityProfileTest, ZeroLengthArrivesAtItsStartDelay) {
  const VelocityProfile p(0.0, 1.5, 0.4, 2.0);
  EXPECT_DOUBLE_EQ(p.duration(), 0.0);
  EXPECT_DOUBLE_EQ(p.start_time(), 2.0);
  EXPECT_DOUBLE_EQ(p.arrival_time(), 2.0);
  for (double t : {-1.0, 0.0, 2.0, 3.0}) {
    EXPECT_DOUBLE_EQ(p.position(t), 0.0) << t;
    EXPECT_DOUBLE_EQ(p.velocity(t), 0.0) << t;
  }
  EXPECT_DOUBLE_EQ(p.time_at(0.0), 2.0);
  EXPECT_DOUBLE_EQ(p.time_at(1.0), 2.0);
  EXPECT_DOUBLE_EQ(p.distance(0.0, 10.0), 0.0);
}

// ---------------------------------------------------------------------------------------------
// position, velocity, time_at

TEST(VelocityProfileTest, TrapezoidalPositionsAtChosenTimes) {
  const VelocityProfile p = trapezoid();
  EXPECT_DOUBLE_EQ(p.position(-1.0), 0.0);  // before the start: at the start
  EXPECT_DOUBLE_EQ(p.position(0.0), 0.0);
  EXPECT_DOUBLE_EQ(p.position(1.0), 0.5);   // 0.5 * 1 * 1^2
  EXPECT_DOUBLE_EQ(p.position(2.0), 2.0);   // end of accelerating
  EXPECT_DOUBLE_EQ(p.position(3.5), 5.0);   // 2 + 2 * 1.5
  EXPECT_DOUBLE_EQ(p.position(5.0), 8.0);   // end of cruising: 2 + 2 * 3
  EXPECT_DOUBLE_EQ(p.position(6.0), 9.5);   // 10 - 0.5 * 1 * (7 - 6)^2
  EXPECT_DOUBLE_EQ(p.position(7.0), 10.0);  // arrival
  EXPECT_DOUBLE_EQ(p.position(8.0), 10.0);  // after arrival: at the goal
  EXPECT_DOUBLE_EQ(p.position(kInf), 10.0);
}

TEST(VelocityProfileTest, TriangularPositionsAtChosenTimes) {
  const VelocityProfile p = triangle();
  EXPECT_DOUBLE_EQ(p.position(-0.5), 0.0);
  EXPECT_DOUBLE_EQ(p.position(1.0), 0.5);   // 0.5 * 1 * 1^2
  EXPECT_DOUBLE_EQ(p.position(2.0), 2.0);   // apex: half the length
  EXPECT_DOUBLE_EQ(p.position(3.0), 3.5);   // 4 - 0.5 * 1 * (4 - 3)^2
  EXPECT_DOUBLE_EQ(p.position(4.0), 4.0);
  EXPECT_DOUBLE_EQ(p.position(9.0), 4.0);
}

TEST(VelocityProfileTest, TrapezoidalVelocityAtSectionBoundaries) {
  const VelocityProfile p = trapezoid();
  EXPECT_DOUBLE_EQ(p.velocity(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(p.velocity(0.0), 0.0);   // start of accelerating
  EXPECT_DOUBLE_EQ(p.velocity(0.5), 0.5);   // a * t
  EXPECT_DOUBLE_EQ(p.velocity(2.0), 2.0);   // k_v: vmax reached
  EXPECT_DOUBLE_EQ(p.velocity(3.5), 2.0);   // cruising
  EXPECT_DOUBLE_EQ(p.velocity(5.0), 2.0);   // end of cruising
  EXPECT_DOUBLE_EQ(p.velocity(6.0), 1.0);   // a * (7 - 6)
  EXPECT_DOUBLE_EQ(p.velocity(7.0), 0.0);   // arrival
  EXPECT_DOUBLE_EQ(p.velocity(8.0), 0.0);
  // Continuous across each boundary.
  for (double b : {0.0, 2.0, 5.0, 7.0}) {
    EXPECT_NEAR(p.velocity(b - 1e-9), p.velocity(b + 1e-9), 1e-8) << "boundary " << b;
  }
}

TEST(VelocityProfileTest, TriangularVelocityAtSectionBoundaries) {
  const VelocityProfile p = triangle();
  EXPECT_DOUBLE_EQ(p.velocity(0.0), 0.0);
  EXPECT_DOUBLE_EQ(p.velocity(1.0), 1.0);
  EXPECT_DOUBLE_EQ(p.velocity(2.0), 2.0);  // apex = peak speed, below vmax = 3
  EXPECT_DOUBLE_EQ(p.velocity(3.0), 1.0);
  EXPECT_DOUBLE_EQ(p.velocity(4.0), 0.0);
  for (double b : {0.0, 2.0, 4.0}) {
    EXPECT_NEAR(p.velocity(b - 1e-9), p.velocity(b + 1e-9), 1e-8) << "boundary " << b;
  }
}

TEST(VelocityProfileTest, VelocityIsTheDerivativeOfPosition) {
  std::mt19937 rng(7);
  for (const VelocityProfile& p :
       {trapezoid(0.3), triangle(1.2), VelocityProfile(4.36, 1.5, 0.4)}) {
    std::uniform_real_distribution<double> time(p.start_time() - 1.0, p.arrival_time() + 1.0);
    for (int i = 0; i < 500; ++i) {
      const double t = time(rng);
      const double h = 1e-6;
      const double slope = (p.position(t + h) - p.position(t - h)) / (2.0 * h);
      ASSERT_NEAR(p.velocity(t), slope, 1e-5) << "t = " << t;
      ASSERT_GE(p.velocity(t), 0.0);
      ASSERT_LE(p.velocity(t), p.max_speed());
    }
  }
}

TEST(VelocityProfileTest, TimeAtInvertsHandComputedPositions) {
  const VelocityProfile p = trapezoid();
  EXPECT_DOUBLE_EQ(p.time_at(-1.0), 0.0);  // s <= 0: start time
  EXPECT_DOUBLE_EQ(p.time_at(0.0), 0.0);
  EXPECT_DOUBLE_EQ(p.time_at(0.5), 1.0);
  EXPECT_DOUBLE_EQ(p.time_at(2.0), 2.0);
  EXPECT_DOUBLE_EQ(p.time_at(5.0), 3.5);
  EXPECT_DOUBLE_EQ(p.time_at(8.0), 5.0);
  EXPECT_DOUBLE_EQ(p.time_at(9.5), 6.0);
  EXPECT_DOUBLE_EQ(p.time_at(10.0), 7.0);  // s >= length: arrival time
  EXPECT_DOUBLE_EQ(p.time_at(11.0), 7.0);

  const VelocityProfile q = triangle();
  EXPECT_DOUBLE_EQ(q.time_at(0.5), 1.0);
  EXPECT_DOUBLE_EQ(q.time_at(2.0), 2.0);
  EXPECT_DOUBLE_EQ(q.time_at(3.5), 3.0);
  EXPECT_DOUBLE_EQ(q.time_at(4.0), 4.0);
}

TEST(VelocityProfileTest, TimeAtIsTheInverseOfPositionAtRandomPoints) {
  std::mt19937 rng(7);
  for (const VelocityProfile& p :
       {trapezoid(0.8), triangle(0.8), VelocityProfile(4.36, 1.5, 0.4, 0.25)}) {
    std::uniform_real_distribution<double> time(p.start_time(), p.arrival_time());
    std::uniform_real_distribution<double> length(0.0, p.length());
    for (int i = 0; i < 1000; ++i) {
      const double t = time(rng);
      ASSERT_NEAR(p.time_at(p.position(t)), t, 1e-9) << "t = " << t;
      const double s = length(rng);
      ASSERT_NEAR(p.position(p.time_at(s)), s, 1e-12 * p.length()) << "s = " << s;
    }
  }
}

TEST(VelocityProfileTest, StartDelayShiftsPositionVelocityAndTimeAt) {
  const double delay = 1.5;
  const VelocityProfile p = trapezoid();
  const VelocityProfile q = trapezoid(delay);
  EXPECT_DOUBLE_EQ(q.start_time(), 1.5);
  EXPECT_DOUBLE_EQ(q.arrival_time(), 8.5);
  EXPECT_DOUBLE_EQ(q.duration(), 7.0);
  EXPECT_DOUBLE_EQ(q.position(1.0), 0.0);  // still waiting at the start
  EXPECT_DOUBLE_EQ(q.position(2.5), 0.5);  // one second into the motion
  EXPECT_DOUBLE_EQ(q.time_at(0.0), 1.5);
  EXPECT_DOUBLE_EQ(q.time_at(5.0), 5.0);   // 3.5 + 1.5
  for (double t = -1.0; t <= 10.0; t += 0.125) {
    EXPECT_DOUBLE_EQ(q.position(t + delay), p.position(t)) << t;
    EXPECT_DOUBLE_EQ(q.velocity(t + delay), p.velocity(t)) << t;
  }
  for (double s = 0.0; s <= 10.0; s += 0.25) {
    EXPECT_NEAR(q.time_at(s), p.time_at(s) + delay, kEps) << s;
  }
}

// ---------------------------------------------------------------------------------------------
// distance(t1, t2): eqs. (5)-(7) of the paper, trapezoid k_v = 2, end of cruise 5, k_f = 7.

TEST(VelocityProfileTest, DistanceInTheAcceleratingSectionMatchesEquation5) {
  // D_A = 0.5 * a * (k2^2 - k1^2) = 0.5 * 1 * (1.5^2 - 0.5^2) = 1 m.
  EXPECT_NEAR(trapezoid().distance(0.5, 1.5), 1.0, kEps);
  // From rest to k_v: 0.5 * 1 * (2^2 - 0) = 2 m.
  EXPECT_NEAR(trapezoid().distance(0.0, 2.0), 2.0, kEps);
}

TEST(VelocityProfileTest, DistanceInTheCruisingSectionMatchesEquation6) {
  // D_B = vmax * (k2 - k1) = a * k_v * (k2 - k1) = 2 * (4 - 2.5) = 3 m.
  EXPECT_NEAR(trapezoid().distance(2.5, 4.0), 3.0, kEps);
  EXPECT_NEAR(trapezoid().distance(2.0, 5.0), 6.0, kEps);
}

TEST(VelocityProfileTest, DistanceInTheDeceleratingSectionMatchesEquation7) {
  // D_C = 0.5 * a * (k2 - k1) * ((k_f - k1) + (k_f - k2))
  //     = 0.5 * 1 * (6.5 - 5.5) * ((7 - 5.5) + (7 - 6.5)) = 0.5 * 1 * 2 = 1 m.
  EXPECT_NEAR(trapezoid().distance(5.5, 6.5), 1.0, kEps);
  // The whole section: 0.5 * 1 * 2 * (2 + 0) = 2 m.
  EXPECT_NEAR(trapezoid().distance(5.0, 7.0), 2.0, kEps);
  // Triangular: decelerating from k_v = 2 to k_f = 4; [2.5, 3.5]:
  // 0.5 * 1 * 1 * ((4 - 2.5) + (4 - 3.5)) = 1 m.
  EXPECT_NEAR(triangle().distance(2.5, 3.5), 1.0, kEps);
}

TEST(VelocityProfileTest, DistanceAcrossTwoSectionsSumsEquations) {
  // Accelerating + cruising, [1, 3]: D_A(1, 2) = 0.5 * (4 - 1) = 1.5; D_B(2, 3) = 2 * 1 = 2.
  EXPECT_NEAR(trapezoid().distance(1.0, 3.0), 3.5, kEps);
  // Cruising + decelerating, [4, 6]: D_B(4, 5) = 2; D_C(5, 6) = 0.5 * 1 * 1 * (2 + 1) = 1.5.
  EXPECT_NEAR(trapezoid().distance(4.0, 6.0), 3.5, kEps);
  // Triangular, accelerating + decelerating, [1, 3]: D_A(1, 2) = 1.5; D_C(2, 3) = 0.5 * (2 + 1).
  EXPECT_NEAR(triangle().distance(1.0, 3.0), 3.0, kEps);
}

TEST(VelocityProfileTest, DistanceAcrossAllThreeSectionsMatchesEquations5To7) {
  // [1, 6]: D_A(1, 2) = 1.5, D_B(2, 5) = 2 * 3 = 6, D_C(5, 6) = 1.5 -> 9 m.
  EXPECT_NEAR(trapezoid().distance(1.0, 6.0), 9.0, kEps);
  // The whole motion covers the length.
  EXPECT_NEAR(trapezoid().distance(0.0, 7.0), 10.0, kEps);
}

TEST(VelocityProfileTest, DistanceOutsideTheMotionIsClippedToIt) {
  const VelocityProfile p = trapezoid(1.5);  // moves during [1.5, 8.5]
  EXPECT_NEAR(p.distance(-5.0, 100.0), 10.0, kEps);
  EXPECT_DOUBLE_EQ(p.distance(0.0, 1.5), 0.0);    // waiting at the start
  EXPECT_DOUBLE_EQ(p.distance(8.5, 20.0), 0.0);   // parked at the goal
  EXPECT_NEAR(p.distance(0.0, 2.5), 0.5, kEps);   // same as distance(0, 1) undelayed
  EXPECT_NEAR(p.distance(2.5, 7.5), 9.0, kEps);   // same as distance(1, 6) undelayed
  EXPECT_DOUBLE_EQ(p.distance(3.0, 3.0), 0.0);
}

TEST(VelocityProfileTest, DistanceEqualsPositionDifferenceOnRandomPairs) {
  std::mt19937 rng(7);
  for (const VelocityProfile& p : {trapezoid(0.4), triangle(0.4), VelocityProfile(4.36, 1.5, 0.4),
                                   VelocityProfile(20.0, 1.5, 0.4, 3.0)}) {
    std::uniform_real_distribution<double> time(p.start_time() - 1.0, p.arrival_time() + 1.0);
    for (int i = 0; i < 1000; ++i) {
      double t1 = time(rng);
      double t2 = time(rng);
      if (t1 > t2) std::swap(t1, t2);
      ASSERT_NEAR(p.distance(t1, t2), p.position(t2) - p.position(t1), 1e-12 * p.length())
          << "t1 = " << t1 << ", t2 = " << t2;
    }
  }
}

TEST(VelocityProfileTest, DistanceWithReversedTimesThrowsNamingBoth) {
  const VelocityProfile p = trapezoid();
  EXPECT_EQ(invalid_input_message([&] { (void)p.distance(3.0, 2.0); }),
            "velocity profile: distance needs t1 <= t2, got t1 = 3 s, t2 = 2 s");
  EXPECT_EQ(invalid_input_message([&] { (void)p.distance(0.25, 0.1); }),
            "velocity profile: distance needs t1 <= t2, got t1 = 0.25 s, t2 = 0.1 s");
}

TEST(VelocityProfileTest, DistanceWithNaNTimeThrows) {
  const VelocityProfile p = trapezoid();
  EXPECT_EQ(invalid_input_message([&] { (void)p.distance(kNaN, 2.0); }),
            "velocity profile: distance needs t1 <= t2, got t1 = nan s, t2 = 2 s");
  EXPECT_EQ(invalid_input_message([&] { (void)p.distance(1.0, kNaN); }),
            "velocity profile: distance needs t1 <= t2, got t1 = 1 s, t2 = nan s");
}

// ---------------------------------------------------------------------------------------------
// Constructor errors

TEST(VelocityProfileTest, ZeroVmaxThrowsWithPinnedMessage) {
  EXPECT_EQ(invalid_input_message([] { (void)VelocityProfile(10.0, 0.0, 1.0); }),
            "velocity profile: vmax must be a finite number > 0 m/s, got 0");
}

TEST(VelocityProfileTest, NegativeAccelThrowsWithPinnedMessage) {
  EXPECT_EQ(invalid_input_message([] { (void)VelocityProfile(10.0, 2.0, -1.0); }),
            "velocity profile: accel must be a finite number > 0 m/s^2, got -1");
  // A small value is printed as itself, not rounded to six decimals.
  EXPECT_EQ(invalid_input_message([] { (void)VelocityProfile(10.0, 2.0, -1e-7); }),
            "velocity profile: accel must be a finite number > 0 m/s^2, got -1e-07");
}

TEST(VelocityProfileTest, NaNLengthThrowsWithPinnedMessage) {
  EXPECT_EQ(invalid_input_message([] { (void)VelocityProfile(kNaN, 2.0, 1.0); }),
            "velocity profile: length must be a finite number >= 0 m, got nan");
  EXPECT_EQ(invalid_input_message([] { (void)VelocityProfile(-1.0, 2.0, 1.0); }),
            "velocity profile: length must be a finite number >= 0 m, got -1");
}

TEST(VelocityProfileTest, NegativeStartDelayThrowsWithPinnedMessage) {
  EXPECT_EQ(invalid_input_message([] { (void)VelocityProfile(10.0, 2.0, 1.0, -0.5); }),
            "velocity profile: start_delay must be a finite number >= 0 s, got -0.5");
}

TEST(VelocityProfileTest, InfiniteParametersThrowWithPinnedMessages) {
  EXPECT_EQ(invalid_input_message([] { (void)VelocityProfile(kInf, 2.0, 1.0); }),
            "velocity profile: length must be a finite number >= 0 m, got inf");
  EXPECT_EQ(invalid_input_message([] { (void)VelocityProfile(10.0, kInf, 1.0); }),
            "velocity profile: vmax must be a finite number > 0 m/s, got inf");
  EXPECT_EQ(invalid_input_message([] { (void)VelocityProfile(10.0, 2.0, kNaN); }),
            "velocity profile: accel must be a finite number > 0 m/s^2, got nan");
  EXPECT_EQ(invalid_input_message([] { (void)VelocityProfile(10.0, 2.0, 1.0, kInf); }),
            "velocity profile: start_delay must be a finite number >= 0 s, got inf");
}

// ---------------------------------------------------------------------------------------------
// delayed() and scaled()

TEST(VelocityProfileTest, DelayedAddsToTheStartDelay) {
  const VelocityProfile p = triangle(0.5);
  const VelocityProfile q = p.delayed(2.0);
  EXPECT_DOUBLE_EQ(q.start_time(), 2.5);
  EXPECT_DOUBLE_EQ(q.arrival_time(), 6.5);
  EXPECT_DOUBLE_EQ(q.duration(), p.duration());
  EXPECT_EQ(q.shape(), p.shape());
  for (double t = -1.0; t <= 8.0; t += 0.1) {
    EXPECT_NEAR(q.position(t + 2.0), p.position(t), kEps) << t;
  }
  EXPECT_DOUBLE_EQ(p.delayed(0.0).start_time(), 0.5);
}

TEST(VelocityProfileTest, DelayedRejectsNegativeDelay) {
  EXPECT_EQ(invalid_input_message([] { (void)trapezoid().delayed(-1.0); }),
            "velocity profile: delay must be a finite number >= 0 s, got -1");
  EXPECT_EQ(invalid_input_message([] { (void)trapezoid().delayed(kNaN); }),
            "velocity profile: delay must be a finite number >= 0 s, got nan");
}

TEST(VelocityProfileTest, ScaledPositionIsPositionAtScaledTime) {
  for (const VelocityProfile& p :
       {trapezoid(0.6), triangle(0.6), VelocityProfile(4.36, 1.5, 0.4)}) {
    for (double f : {0.5, 1.5}) {
      const VelocityProfile q = p.scaled(f);
      EXPECT_EQ(q.shape(), p.shape()) << "f = " << f;
      EXPECT_NEAR(q.vmax(), p.vmax() * f, kEps);
      EXPECT_NEAR(q.accel(), p.accel() * f * f, kEps);
      EXPECT_NEAR(q.duration(), p.duration() / f, 1e-12);
      EXPECT_NEAR(q.start_time(), p.start_time() / f, 1e-12);
      EXPECT_NEAR(q.arrival_time(), p.arrival_time() / f, 1e-12);
      EXPECT_NEAR(q.max_speed(), p.max_speed() * f, 1e-12);
      for (double t = -1.0; t <= q.arrival_time() + 1.0; t += 0.05) {
        ASSERT_NEAR(q.position(t), p.position(f * t), 1e-12) << "f = " << f << ", t = " << t;
        ASSERT_NEAR(q.velocity(t), f * p.velocity(f * t), 1e-12) << "f = " << f << ", t = " << t;
      }
      for (double s = 0.0; s <= p.length(); s += 0.1) {
        ASSERT_NEAR(q.time_at(s), p.time_at(s) / f, 1e-12) << "f = " << f << ", s = " << s;
      }
    }
  }
}

TEST(VelocityProfileTest, ScaledHandComputedTrapezoid) {
  // f = 0.5: vmax 1, accel 0.25 -> k_v = 4 s covering 2 m; cruise 6 m at 1 m/s = 6 s; 14 s.
  const VelocityProfile q = trapezoid().scaled(0.5);
  EXPECT_DOUBLE_EQ(q.accel_time(), 4.0);
  EXPECT_DOUBLE_EQ(q.cruise_time(), 6.0);
  EXPECT_DOUBLE_EQ(q.duration(), 14.0);
  EXPECT_DOUBLE_EQ(q.position(7.0), 5.0);  // = position(3.5) of the original
}

TEST(VelocityProfileTest, ScaledRejectsNonPositiveFactor) {
  EXPECT_EQ(invalid_input_message([] { (void)trapezoid().scaled(0.0); }),
            "velocity profile: speed factor must be a finite number > 0, got 0");
  EXPECT_EQ(invalid_input_message([] { (void)trapezoid().scaled(-2.0); }),
            "velocity profile: speed factor must be a finite number > 0, got -2");
}

// ---------------------------------------------------------------------------------------------
// max_speed() / peak_speed()

TEST(VelocityProfileTest, TriangularPeakSpeedIsAccelTimesSqrtLengthOverAccel) {
  struct Case {
    double length, vmax, accel;
  };
  for (const Case& c : {Case{4.36, 1.5, 0.4}, Case{4.0, 3.0, 1.0}, Case{0.5, 2.0, 0.7}}) {
    const VelocityProfile p(c.length, c.vmax, c.accel);
    ASSERT_EQ(p.shape(), VelocityProfile::Shape::Triangular);
    const double expected = c.accel * std::sqrt(c.length / c.accel);
    EXPECT_NEAR(p.peak_speed(), expected, kEps) << c.length;
    EXPECT_NEAR(p.max_speed(), expected, kEps) << c.length;
    EXPECT_LT(p.max_speed(), c.vmax);
    EXPECT_NEAR(p.velocity(p.accel_time()), expected, kEps);
  }
  // Table 1 robot 1: 0.4 * sqrt(4.36 / 0.4) = 1.32060592 m/s.
  EXPECT_NEAR(VelocityProfile(4.36, 1.5, 0.4).max_speed(), 1.3206059215375343, kEps);
}

TEST(VelocityProfileTest, TrapezoidalMaxSpeedIsVmax) {
  const VelocityProfile p(20.0, 1.5, 0.4);
  EXPECT_EQ(p.shape(), VelocityProfile::Shape::Trapezoidal);
  EXPECT_DOUBLE_EQ(p.max_speed(), 1.5);
  EXPECT_DOUBLE_EQ(p.peak_speed(), 1.5);
}

}  // namespace
}  // namespace collmap
