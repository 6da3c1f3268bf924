// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <collmap/analysis/certificate/certificate.hpp>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/surroundings.hpp>
#include <collmap/shapes/proximity_query.hpp>
#include <limits>
#include <string>

#include "support/disc_oracle.hpp"
#include "support/disc_scenarios.hpp"
#include "support/pair_fixture.hpp"

namespace collmap::analysis {
namespace {

using test_support::kPi;
using test_support::line_robot;
using test_support::make_scenario;

// A hat-shaped dip of depth `depth` and half-width w centered at t0 on top of the constant 1.
double dip(double t, double t0, double w, double depth) {
  return 1.0 - depth * std::max(0.0, 1.0 - std::abs(t - t0) / w);
}

// ---------------------------------------------------------------------------------------------
// certify_clearance on functions with known minima

TEST(CertificateTest, AbsSineAboveZeroIsCertifiedWithItsMinimum) {
  // c(t) = |sin t| + 0.5 on [0, 10]: minimum 0.5 at pi, 2 pi, 3 pi; Lipschitz 1. The samples
  // (step 0.37) miss every minimum.
  const Certificate c = certify_clearance([](double t) { return std::abs(std::sin(t)) + 0.5; }, 1.0,
                                          0.0, 10.0, 0.37, 1e-6);
  EXPECT_TRUE(c.certified);
  EXPECT_GE(c.min_clearance, 0.5);
  EXPECT_LE(c.min_clearance, 0.5 + 1e-6);
  const double k = std::round(c.at_time / kPi);
  EXPECT_NEAR(c.at_time, k * kPi, 2e-6);
  EXPECT_GT(c.evaluations, 28);  // more than the 28 samples
}

TEST(CertificateTest, AbsSineThatDipsBelowZeroIsNotCertified) {
  const Certificate c = certify_clearance([](double t) { return std::abs(std::sin(t)) - 0.2; }, 1.0,
                                          0.0, 10.0, 0.37, 1e-6);
  EXPECT_FALSE(c.certified);
  EXPECT_GE(c.min_clearance, -0.2);
  EXPECT_LE(c.min_clearance, -0.2 + 1e-6);
}

TEST(CertificateTest, DipBetweenTwoSamplesIsFound) {
  // Samples every 0.1 s all read 1; a dip of half-width 4 ms centered at 0.0537 s (between the
  // samples at 0 and 0.1) goes down to -0.5. Lipschitz = depth / w = 375.
  const auto f = [](double t) { return dip(t, 0.0537, 0.004, 1.5); };
  for (int k = 0; k <= 10; ++k) ASSERT_DOUBLE_EQ(f(0.1 * k), 1.0);
  const Certificate c = certify_clearance(f, 375.0, 0.0, 1.0, 0.1, 1e-6);
  EXPECT_FALSE(c.certified);
  EXPECT_LE(c.min_clearance, 0.0);
  EXPECT_GE(c.min_clearance, -0.5);
  EXPECT_LE(c.min_clearance, -0.5 + 1e-6);
  EXPECT_NEAR(c.at_time, 0.0537, 1e-6);
}

TEST(CertificateTest, LargeClearancesSkipSamplesAndTheMinimumIsStillPinned) {
  // Two V-shaped valleys of slope 0.5 (the Lipschitz constant) on [0, 20], sampled every 0.01 s:
  // 1 at t = 7.3 and the least, 0.02, at t = 12.3457. Where the clearance is large the samples
  // skip up to 16 servo periods, so far fewer than the 2001 samples are evaluated.
  const auto f = [](double t) {
    return std::min(1.0 + 0.5 * std::abs(t - 7.3), 0.02 + 0.5 * std::abs(t - 12.3457));
  };
  const Certificate c = certify_clearance(f, 0.5, 0.0, 20.0, 0.01, 1e-6);
  EXPECT_TRUE(c.certified);
  EXPECT_GE(c.min_clearance, 0.02);
  EXPECT_LE(c.min_clearance, 0.02 + 1e-6);
  EXPECT_NEAR(c.at_time, 12.3457, 4e-6);
  EXPECT_LT(c.evaluations, 600);
  // The same valley pushed below zero between two samples is not certified.
  const Certificate below = certify_clearance(
      [&](double t) { return std::min(f(t), -0.003 + 0.5 * std::abs(t - 3.14159)); }, 0.5, 0.0,
      20.0, 0.01, 1e-6);
  EXPECT_FALSE(below.certified);
  EXPECT_LE(below.min_clearance, -0.003 + 1e-6);
  EXPECT_NEAR(below.at_time, 3.14159, 4e-6);
}

// look_first: where a neighbouring trajectory touched is evaluated before the samples.
TEST(CertificateTest, LookingFirstWhereANeighbourTouchedFailsAtOnce) {
  // As FCL gives it: 0 while the bodies touch (the dip below 0 is cut), floor 0.
  const auto f = [](double t) { return std::max(0.0, dip(t, 0.0537, 0.004, 1.5)); };
  const Certificate plain = certify_clearance(f, 375.0, 0.0, 1.0, 0.1, 1e-6, 2'000'000, 0.0);
  EXPECT_FALSE(plain.certified);
  EXPECT_GT(plain.evaluations, 11);  // the 11 samples read 1, the touch needs subdivision
  const Certificate at = certify_clearance(f, 375.0, 0.0, 1.0, 0.1, 1e-6, 2'000'000, 0.0, 0.0537);
  EXPECT_FALSE(at.certified);
  EXPECT_EQ(at.evaluations, 1);
  EXPECT_EQ(at.min_clearance, 0.0);
  EXPECT_EQ(at.at_time, 0.0537);
  // One eighth of a step off (12.5 ms, the dip is 8 ms wide): the second probe, 12.5 ms back,
  // is the touch.
  const Certificate near =
      certify_clearance(f, 375.0, 0.0, 1.0, 0.1, 1e-6, 2'000'000, 0.0, 0.0537 + 0.0125);
  EXPECT_FALSE(near.certified);
  EXPECT_EQ(near.evaluations, 2);
  EXPECT_NEAR(near.at_time, 0.0537, 1e-15);
  // Outside [t0, t1] it is not looked at.
  const Certificate outside =
      certify_clearance(f, 375.0, 0.0, 1.0, 0.1, 1e-6, 2'000'000, 0.0, 1.5);
  EXPECT_EQ(outside.evaluations, plain.evaluations);
}

TEST(CertificateTest, LookingFirstWhereNothingTouchesOnlyAddsItsSevenEvaluations) {
  const auto f = [](double t) { return std::abs(std::sin(t)) + 0.5; };
  const Certificate plain = certify_clearance(f, 1.0, 0.0, 10.0, 0.37, 1e-6, 2'000'000, 0.0);
  const Certificate hinted = certify_clearance(f, 1.0, 0.0, 10.0, 0.37, 1e-6, 2'000'000, 0.0, 5.0);
  EXPECT_TRUE(plain.certified);
  EXPECT_TRUE(hinted.certified);
  EXPECT_EQ(hinted.min_clearance, plain.min_clearance);
  EXPECT_EQ(hinted.at_time, plain.at_time);
  EXPECT_EQ(hinted.evaluations, plain.evaluations + 7);
}

TEST(CertificateTest, ShallowDipBetweenSamplesIsBoundedFromBelow) {
  // The same dip down to 0.1 only: certified, with the minimum 0.1 to within the tolerance.
  const auto f = [](double t) { return dip(t, 0.0537, 0.004, 0.9); };
  const Certificate c = certify_clearance(f, 225.0, 0.0, 1.0, 0.1, 1e-6);
  EXPECT_TRUE(c.certified);
  EXPECT_GE(c.min_clearance, 0.1 - 1e-12);
  EXPECT_LE(c.min_clearance, 0.1 + 1e-6);
}

TEST(CertificateTest, ClearanceWithinTheToleranceIsNotCertified) {
  // Certified means min_clearance > tolerance.
  const Certificate c = certify_clearance([](double) { return 5e-7; }, 1.0, 0.0, 1.0, 0.1, 1e-6);
  EXPECT_FALSE(c.certified);
  EXPECT_DOUBLE_EQ(c.min_clearance, 5e-7);
  EXPECT_TRUE(certify_clearance([](double) { return 2e-6; }, 1.0, 0.0, 1.0, 0.1, 1e-6).certified);
}

TEST(CertificateTest, EndsOfTheSpanAreEvaluated) {
  // The minimum at t1 = 1.05, not a multiple of the step.
  const Certificate c = certify_clearance([](double t) { return 2.0 - t; }, 1.0, 0.0, 1.05, 0.1);
  EXPECT_DOUBLE_EQ(c.min_clearance, 2.0 - 1.05);
  EXPECT_DOUBLE_EQ(c.at_time, 1.05);
}

// ---------------------------------------------------------------------------------------------
// Discs

// ---------------------------------------------------------------------------------------------
// Turns on the spot: a 1.0 x 0.2 m box with tangent heading on an L-shaped polyline turns by 90
// degrees about the corner (0, 0). A post of radius 0.05 at (0.35, 0.35) is 0.2 m clear of the
// box on both legs (y gap 0.35 - 0.1 - 0.05 before, x gap after) but 0.445 m from the corner,
// inside the 0.51 m the box's ends reach while it turns: only the turn collides.

Scenario turning_box(const Vec2& post) {
  return parse_scenario(
      "collmap: 1\n"
      "servo_period: 0.05\n"
      "robots:\n"
      "  - name: box\n"
      "    shape: {type: box, size: [1.0, 0.2, 0.5]}\n"
      "    path: {type: polyline, points: [[-2, 0], [0, 0], [0, 2]]}\n"
      "    profile: {type: trapezoidal, vmax: 1.0, accel: 1.0}\n"
      "    heading: {mode: tangent}\n"
      "obstacles:\n"
      "  - name: post\n"
      "    shape: {type: cylinder, radius: 0.05, height: 1}\n"
      "    position: [" + std::to_string(post.x()) + ", " + std::to_string(post.y()) + "]\n",
      "turning_box.yaml");
}

TEST(CertificateTest, PoseJumpsAreTheTurnsAtPolylineCornersUnderTangentHeading) {
  const Scenario sc = turning_box(Vec2(0.35, 0.35));
  const std::vector<Robot> robots = make_robots(sc);
  const paths::Trajectory tr = robots[0].trajectory();
  const std::vector<PoseJump> jumps = pose_jumps(tr);
  ASSERT_EQ(jumps.size(), 1u);
  EXPECT_NEAR(jumps[0].time, tr.timing()->time_at(2.0), 1e-12);
  EXPECT_NEAR(jumps[0].yaw_before, 0.0, 1e-12);
  EXPECT_NEAR(jumps[0].yaw_after, kPi / 2.0, 1e-12);
  // A fixed heading does not jump.
  EXPECT_TRUE(pose_jumps(paths::Trajectory(tr.path(), tr.timing(), paths::Heading{false, 0.3})).empty());
}

TEST(CertificateTest, ATurnOnTheSpotIntoAnObstacleIsNotCertified) {
  for (const bool near : {true, false}) {
    SCOPED_TRACE(near ? "post 0.445 m from the corner" : "post 0.80 m from the corner");
    const Scenario sc = turning_box(near ? Vec2(0.35, 0.35) : Vec2(0.6, 0.6));
    const std::vector<Robot> robots = make_robots(sc);
    const std::vector<Obstacle> obstacles = make_obstacles(sc);
    const Surroundings around{{}, &obstacles, std::nullopt};
    const paths::Trajectory tr = robots[0].trajectory();
    const Certificate c = certify_among(robots[0], tr, around, sc.servo_period, {});
    // Independent: the box at the corner, turned every 0.1 degree, against the post.
    shapes::ProximityQuery q(obstacles[0].body, robots[0].body);
    bool turn_hits = false;
    for (int i = 0; i <= 900; ++i) {
      const double yaw = kPi / 2.0 * i / 900.0;
      turn_hits = turn_hits || q.overlaps(obstacles[0].placement, shapes::placement(Vec3::Zero(), yaw));
    }
    EXPECT_EQ(turn_hits, near);
    EXPECT_EQ(c.certified, !near);
    if (near) {
      EXPECT_LE(c.min_clearance, 0.0);
      EXPECT_NEAR(c.at_time, tr.timing()->time_at(2.0), 1e-6);
    } else {
      EXPECT_GT(c.min_clearance, 0.2);
    }
  }
}

// certify_motions cuts the time at the turns; a touch found where it looks first ends the whole
// check, and one found in any piece ends it too.
TEST(CertificateTest, MotionsWithTurnsStopAtATouchFoundFirst) {
  const Scenario sc = turning_box(Vec2(0.6, 0.6));
  const std::vector<Robot> robots = make_robots(sc);
  const paths::Trajectory tr = robots[0].trajectory();
  const double turn = tr.timing()->time_at(2.0);
  const double touch = 0.5 * turn;  // on the first straight stretch
  const double r = robots[0].body.radius_about_z();
  const double period = sc.servo_period;
  auto clearance = [&](const std::vector<paths::Trajectory>&, double t) {
    return std::max(0.0, dip(t, touch, 0.25 * period, 1.5));  // Lipschitz 1.5 / (period / 4)
  };
  const double lipschitz = 6.0 / period;
  const Certificate plain =
      certify_motions(clearance, {tr}, {r}, lipschitz, 0.0, 2.0 * turn, period, 1e-6, 2'000'000, 0.0);
  EXPECT_FALSE(plain.certified);
  EXPECT_GT(plain.evaluations, 2);
  const Certificate hinted = certify_motions(clearance, {tr}, {r}, lipschitz, 0.0, 2.0 * turn, period,
                                             1e-6, 2'000'000, 0.0, touch);
  EXPECT_FALSE(hinted.certified);
  EXPECT_EQ(hinted.evaluations, 1);
  EXPECT_EQ(hinted.at_time, touch);
  // Nothing to touch: certified with the hint as without it.
  auto apart = [&](const std::vector<paths::Trajectory>&, double t) {
    return 1.0 + std::abs(t - touch);
  };
  const Certificate free_plain =
      certify_motions(apart, {tr}, {r}, 1.0, 0.0, 2.0 * turn, period, 1e-6, 2'000'000, 0.0);
  const Certificate free_hinted = certify_motions(apart, {tr}, {r}, 1.0, 0.0, 2.0 * turn, period,
                                                  1e-6, 2'000'000, 0.0, touch);
  EXPECT_TRUE(free_plain.certified);
  EXPECT_TRUE(free_hinted.certified);
  EXPECT_EQ(free_hinted.evaluations, free_plain.evaluations + 7);
}

TEST(CertificateTest, DiscClearanceIsTheLargerOfTheXyAndVerticalGaps) {
  const shapes::Disc a{0.3, 1.0}, b{0.2, 1.0};
  EXPECT_NEAR(disc_clearance(Vec3(0, 0, 0), a, Vec3(1, 0, 0), b), 0.5, 1e-15);
  EXPECT_NEAR(disc_clearance(Vec3(0, 0, 0), a, Vec3(0.3, 0.4, 0), b), 0.0, 1e-15);  // touching
  EXPECT_NEAR(disc_clearance(Vec3(0, 0, 0), a, Vec3(0.3, 0, 0), b), -0.2, 1e-15);
  // Low disc above the high one (high spans z in [0, 1], low [1.5, 2.5]): the vertical gap.
  EXPECT_NEAR(disc_clearance(Vec3(0, 0, 0), a, Vec3(0.1, 0, 1.5), b), 0.5, 1e-15);
  // Below (low spans [-2, -1]).
  EXPECT_NEAR(disc_clearance(Vec3(0, 0, 0), a, Vec3(0.1, 0, -2.0), b), 1.0, 1e-15);
  // Both gaps positive: the larger one.
  EXPECT_NEAR(disc_clearance(Vec3(0, 0, 0), a, Vec3(2.0, 0, 1.5), b), 1.5, 1e-15);
}

// Two discs of radius 0.045 (R = 0.09): the high one crosses x = 0 along y = 0 at 20 m/s,
// at x = -0.1 at t = 0.05 and x = +0.1 at t = 0.06 (L = 2, accel 2000: 0.1 m accelerating in
// the first 10 ms); the low one barely moves from the origin. At every servo sample the axes are
// at least 0.1 m > R apart, yet at t = 0.055 they nearly coincide.
Scenario between_samples() {
  return make_scenario({line_robot("fast", 0.045, {-1.0, 0.0}, {1.0, 0.0}, 20.0, 2000.0),
                        line_robot("slow", 0.045, {0.0, 0.0}, {0.0, -0.01}, 1.0, 1.0)},
                       0.01);
}

TEST(CertificateTest, DiscsThatTouchOnlyBetweenSamplesAreCaught) {
  const Scenario sc = between_samples();
  const test_support::PairFixture f = test_support::make_pair_fixture(sc);
  // The sampled check says free.
  ASSERT_FALSE(test_support::direct_collides(f.high_positions, f.high_disc(), f.low_positions,
                                             f.low_disc()));
  // The true minimum, by dense sampling of the time: well below zero.
  double true_min = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 200000; ++i) {
    const double t = 0.2 * i / 200000.0;
    true_min = std::min(true_min, disc_clearance(f.high.position(t), f.high_disc(),
                                                 f.low.position(t), f.low_disc()));
  }
  ASSERT_LT(true_min, -0.08);
  const Certificate c = certify_discs(f.high, f.high_disc(), f.low, f.low_disc(), f.dt());
  EXPECT_FALSE(c.certified);
  EXPECT_LE(c.min_clearance, 0.0);
  EXPECT_NEAR(c.min_clearance, true_min, 1e-5);
  EXPECT_GT(c.at_time, 0.05);
  EXPECT_LT(c.at_time, 0.06);
  // The pair analysis reports no collision at the samples, and an uncertified pair.
  const ScenarioAnalysis a = analyze_scenario(sc);
  ASSERT_EQ(a.pairs.size(), 1u);
  EXPECT_FALSE(a.pairs[0].collides);
  EXPECT_FALSE(a.pairs[0].certificate.certified);
  EXPECT_LE(a.pairs[0].certificate.min_clearance, 0.0);
}

TEST(CertificateTest, ClearlySeparatedDiscsAreCertifiedWithTheAnalyticMinimum) {
  // Parallel lanes 2 m apart, opposite directions, radii 0.3: the axes are never closer than
  // 2 m, reached when they pass each other (between two samples: the low robot starts 3 ms
  // late). Minimum clearance 2 - 0.6 = 1.4.
  const Scenario sc = make_scenario({line_robot("a", 0.3, {0.0, 0.0}, {4.0, 0.0}, 1.0, 0.5),
                                     line_robot("b", 0.3, {4.0, 2.0}, {0.0, 2.0}, 1.0, 0.5, 0.003)},
                                    0.01);
  const test_support::PairFixture f = test_support::make_pair_fixture(sc);
  const Certificate c = certify_discs(f.high, f.high_disc(), f.low, f.low_disc(), f.dt());
  EXPECT_TRUE(c.certified);
  EXPECT_GE(c.min_clearance, 1.4 - 1e-12);
  EXPECT_LE(c.min_clearance, 1.4 + 1e-6);
  // They pass where x_H = x_L, i.e. s(t) + s(t - 0.003) = 4 (s the common profile).
  const double t = c.at_time;
  EXPECT_NEAR(f.high.position(t).x(), f.low.position(t).x(), 2e-3);
}

TEST(CertificateTest, DiscsDrivingSideBySideAreCertified) {
  // Parallel lanes 2 m apart, same direction, same profile: the clearance is 1.4 m all the time
  // (and while both wait out their start delay). Pinning a flat minimum down to the tolerance
  // would take more evaluations than allowed; proving it positive takes few.
  for (const double delay : {0.0, 3.0}) {
    SCOPED_TRACE("delay " + std::to_string(delay));
    const Scenario sc =
        make_scenario({line_robot("a", 0.3, {0.0, 0.0}, {4.0, 0.0}, 1.0, 0.5, delay),
                       line_robot("b", 0.3, {0.0, 2.0}, {4.0, 2.0}, 1.0, 0.5, delay)},
                      0.01);
    const test_support::PairFixture f = test_support::make_pair_fixture(sc);
    const Certificate c = certify_discs(f.high, f.high_disc(), f.low, f.low_disc(), f.dt());
    EXPECT_TRUE(c.certified);
    EXPECT_NEAR(c.min_clearance, 1.4, 1e-12);
  }
}

TEST(CertificateTest, FlatClearanceIsCertifiedAndADipAfterItIsStillFound) {
  // Flat at 1 for 10 s with a Lipschitz constant of 375: far too many spans to pin the minimum
  // down everywhere. Without a dip it is certified; with one near the end it is caught.
  const Certificate flat = certify_clearance([](double) { return 1.0; }, 375.0, 0.0, 10.0, 0.1);
  EXPECT_TRUE(flat.certified);
  EXPECT_DOUBLE_EQ(flat.min_clearance, 1.0);
  const Certificate late =
      certify_clearance([](double t) { return dip(t, 9.9537, 0.004, 1.5); }, 375.0, 0.0, 10.0, 0.1);
  EXPECT_FALSE(late.certified);
  EXPECT_LE(late.min_clearance, -0.5 + 1e-6);
  EXPECT_NEAR(late.at_time, 9.9537, 1e-6);
}

}  // namespace
}  // namespace collmap::analysis
