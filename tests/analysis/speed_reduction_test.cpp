// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <collmap/analysis/avoidance/speed_reduction.hpp>
#include <collmap/analysis/avoidance/time_delay.hpp>
#include <collmap/analysis/map/tlvstc.hpp>
#include <collmap/analysis/regions/disc_region.hpp>
#include <collmap/core/servo_timing.hpp>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "support/disc_oracle.hpp"
#include "support/disc_scenarios.hpp"
#include "support/pair_fixture.hpp"

namespace collmap::analysis {
namespace {

using test_support::disc_robot;
using test_support::line_robot;
using test_support::make_scenario;

// ---------------------------------------------------------------------------------------------
// Oracles

// Checks a returned timing against the contract with direct computations: collision-free at
// every sample (positions straight from the trajectory, direct distances), rest to rest from the
// start delay, |s''| <= accel, 0 <= s' <= vmax (finite differences; for a ServoTiming also its
// sample velocities), arriving at `arrival`.
void expect_feasible(const test_support::PairFixture& f, const Timing& timing, double arrival,
                     const std::string& what) {
  SCOPED_TRACE(what);
  const VelocityProfile& original = *f.robots[1].profile;
  const double length = original.length();
  const double accel = original.accel(), vmax = original.vmax();
  const double dt = f.dt();
  EXPECT_NEAR(timing.arrival_time(), arrival, 1e-12);
  EXPECT_NEAR(timing.length(), length, 1e-9);
  // Rest to rest, and not moving before the original start delay.
  EXPECT_DOUBLE_EQ(timing.position(0.0), 0.0);
  EXPECT_DOUBLE_EQ(timing.position(original.start_time()), 0.0);
  EXPECT_NEAR(timing.position(arrival), length, 1e-9);
  EXPECT_NEAR(timing.position(arrival + 5.0), length, 1e-9);
  EXPECT_NEAR(timing.velocity(arrival + 1e-9), 0.0, 1e-6);
  // Collision-free at every sample, until both robots rest.
  const auto low_moved =
      f.low.with_timing(std::shared_ptr<const Timing>(&timing, [](const Timing*) {}));
  const std::vector<Vec3> low_positions =
      test_support::sample_positions(low_moved, dt, test_support::samples_until(arrival, dt) + 1);
  const auto check = test_support::direct_collision(
      f.high_positions, f.high_disc(), {&low_positions, 0, Vec2::Zero()}, f.low_disc());
  EXPECT_FALSE(check.first.has_value()) << "collides at sample " << check.first.value_or(0);
  // Finite differences with h = dt on a grid of dt / 2 (a C1 piecewise quadratic with
  // |s''| <= a has second differences <= a; each s carries a rounding of a few eps L).
  const double h = dt;
  const double round = 16.0 * std::numeric_limits<double>::epsilon() * length;
  double worst_acc = 0.0, min_v = 0.0, max_v = 0.0;
  for (double t = h; t < arrival + 2.0 * h; t += 0.5 * h) {
    const double a =
        (timing.position(t + h) - 2.0 * timing.position(t) + timing.position(t - h)) / (h * h);
    worst_acc = std::max(worst_acc, std::abs(a));
    const double v = (timing.position(t + h) - timing.position(t)) / h;
    min_v = std::min(min_v, v);
    max_v = std::max(max_v, v);
  }
  EXPECT_LE(worst_acc, accel + 1e-9 + round / (h * h)) << worst_acc - accel;
  EXPECT_GE(min_v, -round / h);
  EXPECT_LE(max_v, vmax + 1e-9 + round / h);
  if (const auto* servo = dynamic_cast<const ServoTiming*>(&timing)) {
    const auto& s = servo->positions();
    const auto& v = servo->velocities();
    ASSERT_EQ(s.size(), v.size());
    EXPECT_DOUBLE_EQ(servo->period(), dt);
    EXPECT_DOUBLE_EQ(v.front(), 0.0);
    EXPECT_DOUBLE_EQ(v.back(), 0.0);
    EXPECT_DOUBLE_EQ(s.front(), 0.0);
    EXPECT_NEAR(s.back(), length, 1e-9);
    for (std::size_t k = 0; k + 1 < v.size(); ++k) {
      EXPECT_LE(std::abs(v[k + 1] - v[k]) / dt, accel + 1e-9) << k;
      EXPECT_GE(v[k], 0.0) << k;
      EXPECT_LE(v[k], vmax + 1e-12) << k;
      // Consistent constant-acceleration periods.
      EXPECT_NEAR(s[k + 1] - s[k], 0.5 * (v[k] + v[k + 1]) * dt, 1e-9) << k;
    }
  }
}

// A colliding pair with its region, the brute-force minimal delay and the code's speed
// reduction (given the code's minimally delayed profile as candidate, as analyze_pair does).
struct Case {
  test_support::PairFixture f;
  CollisionRegion region;
  test_support::BruteDelay brute;
  std::shared_ptr<VelocityProfile> delayed;
  SpeedReduction sr;
};

Case make_case(const Scenario& sc, double max_delay = 60.0) {
  test_support::PairFixture f = test_support::make_pair_fixture(sc);
  CollisionRegion region = f.disc_region();
  const auto brute =
      test_support::brute_force_delay(f.high_positions, f.high_disc(), f.low_positions,
                                      f.low_disc(), static_cast<long>(max_delay / f.dt()));
  const MinimalDelay md = minimal_delay(region, *f.robots[1].profile, max_delay);
  std::shared_ptr<VelocityProfile> delayed;
  if (md.delay)
    delayed = std::make_shared<VelocityProfile>(f.robots[1].profile->delayed(*md.delay));
  SpeedReduction sr = reduce_speed(region, *f.robots[1].profile, delayed.get());
  return Case{std::move(f), std::move(region), brute, std::move(delayed), std::move(sr)};
}

double brute_delay_arrival(const Case& c) {
  return c.brute.m
             ? c.f.robots[1].profile->arrival_time() + static_cast<double>(*c.brute.m) * c.f.dt()
             : std::numeric_limits<double>::infinity();
}

// The two-crossing scenario: the high robot runs a U over the low path (x from 0 to 6.03 along
// y = 0), down x = 1.53 late enough for the low robot to pass first, then back over x = 5.61, near
// the low robot's goal, long after the low robot would have arrived. Delaying the low robot until
// the second crossing is clear makes it meet the first one; slowing down lets it pass the first
// crossing on time, advance to just before the second, wait and go.
Scenario advance_wait_go(double servo_period = 0.01) {
  return make_scenario({disc_robot("high", 0.3, 1.0, PathSpec::Type::Polyline,
                                   {Vec3(1.53, -2.1, 0), Vec3(1.53, 1.47, 0), Vec3(5.61, 1.47, 0),
                                    Vec3(5.61, -2.1, 0)},
                                   2.1, 1.9, 1.83),
                        line_robot("low", 0.3, {0.0, 0.0}, {6.03, 0.0}, 1.0, 0.5)},
                       servo_period);
}

// ---------------------------------------------------------------------------------------------
// A piecewise-constant-acceleration timing for the brute-force search of the lower bound:
// rest until t0, +a to v1, cruise to p1, -a to v2, hold v2 for w, +a to v3, cruise, brake with -a
// to rest exactly at L. Continuous time: the switches fall anywhere, not only at samples.

class PiecewiseTiming final : public Timing {
 public:
  struct Piece {
    double t0, s0, v0, a;
  };

  static std::optional<PiecewiseTiming> make(double length, double accel, double t0, double v1,
                                             double p1, double v2, double w, double v3) {
    PiecewiseTiming out;
    out.length_ = length;
    double t = t0, s = 0.0, v = 0.0;
    auto add = [&](double duration, double a) {
      if (duration <= 0.0) return;
      out.pieces_.push_back({t, s, v, a});
      s += v * duration + 0.5 * a * duration * duration;
      v += a * duration;
      t += duration;
    };
    out.pieces_.push_back({0.0, 0.0, 0.0, 0.0});
    add(v1 / accel, accel);
    if (p1 < s || v1 <= 0.0) return std::nullopt;
    add((p1 - s) / v1, 0.0);
    v2 = std::min(v2, v1);
    add((v1 - v2) / accel, -accel);
    add(w, 0.0);
    if (v3 < v2 || v3 <= 0.0) return std::nullopt;
    add((v3 - v2) / accel, accel);
    const double brake_at = length - 0.5 * v3 * v3 / accel;
    if (s > brake_at + 1e-12) return std::nullopt;
    add((brake_at - s) / v3, 0.0);
    add(v3 / accel, -accel);
    out.arrival_ = t;
    out.pieces_.push_back({t, length, 0.0, 0.0});
    out.max_speed_ = std::max(v1, v3);
    return out;
  }

  double position(double t) const override {
    const Piece& p = piece(t);
    const double tau = t - p.t0;
    return std::clamp(p.s0 + p.v0 * tau + 0.5 * p.a * tau * tau, 0.0, length_);
  }
  double velocity(double t) const override {
    const Piece& p = piece(t);
    return p.v0 + p.a * (t - p.t0);
  }
  double time_at(double) const override { return 0.0; }  // not needed by the search
  double start_time() const override { return pieces_.size() > 1 ? pieces_[1].t0 : 0.0; }
  double arrival_time() const override { return arrival_; }
  double length() const override { return length_; }
  double max_speed() const override { return max_speed_; }

 private:
  const Piece& piece(double t) const {
    std::size_t i = 0;
    while (i + 1 < pieces_.size() && pieces_[i + 1].t0 <= t) ++i;
    return pieces_[i];
  }
  std::vector<Piece> pieces_;
  double length_ = 0.0, arrival_ = 0.0, max_speed_ = 0.0;
};

// Best arrival over a random search (then a local refinement) of PiecewiseTiming parameters that
// avoid the high robot at every sample (direct distances); infinity when none is found.
double search_piecewise_timings(const test_support::PairFixture& f, std::mt19937& rng, int samples,
                                int refinements) {
  const VelocityProfile& p = *f.robots[1].profile;
  const double length = p.length(), a = p.accel(), vmax = p.vmax(), dt = f.dt();
  const paths::Path& path = *f.robots[1].path;
  auto arrival_if_free = [&](const std::array<double, 6>& x) {
    const auto timing =
        PiecewiseTiming::make(length, a, p.start_time() + x[0], x[1], x[2], x[3], x[4], x[5]);
    if (!timing) return std::numeric_limits<double>::infinity();
    const std::size_t n = test_support::samples_until(timing->arrival_time(), dt) + 1;
    for (std::size_t k = 0; k < std::max(n, f.high_positions.size()); ++k) {
      const Vec3 pl = path.point_at(timing->position(static_cast<double>(k) * dt));
      if (test_support::discs_overlap(test_support::at_or_last(f.high_positions, k), f.high_disc(),
                                      pl, f.low_disc())) {
        return std::numeric_limits<double>::infinity();
      }
    }
    return timing->arrival_time();
  };
  auto clamp_params = [&](std::array<double, 6>& x) {
    x[0] = std::clamp(x[0], 0.0, 10.0);
    x[1] = std::clamp(x[1], 1e-3, vmax);
    x[2] = std::clamp(x[2], 0.0, length);
    x[3] = std::clamp(x[3], 0.0, x[1]);
    x[4] = std::clamp(x[4], 0.0, 20.0);
    x[5] = std::clamp(x[5], std::max(1e-3, x[3]), vmax);
  };
  double best = std::numeric_limits<double>::infinity();
  std::array<double, 6> best_x{};
  for (int i = 0; i < samples; ++i) {
    std::array<double, 6> x = {
        test_support::chance(rng, 0.3) ? 0.0 : test_support::uniform(rng, 0.0, 4.0),
        test_support::uniform(rng, 0.2, 1.0) * vmax,
        test_support::uniform(rng, 0.0, length),
        test_support::chance(rng, 0.4) ? 0.0 : test_support::uniform(rng, 0.0, 1.0) * vmax,
        test_support::uniform(rng, 0.0, 8.0),
        test_support::uniform(rng, 0.2, 1.0) * vmax};
    clamp_params(x);
    const double t = arrival_if_free(x);
    if (t < best) {
      best = t;
      best_x = x;
    }
  }
  if (!std::isfinite(best)) return best;
  double step = 0.3;
  for (int i = 0; i < refinements; ++i) {
    std::array<double, 6> x = best_x;
    for (double& xi : x) xi += step * test_support::uniform(rng, -1.0, 1.0);
    clamp_params(x);
    const double t = arrival_if_free(x);
    if (t < best) {
      best = t;
      best_x = x;
    } else if (i % 200 == 199) {
      step = std::max(1e-4, 0.7 * step);
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Tests

TEST(SpeedReductionTest, OriginalTimingIsKeptWhenThePairDoesNotCollide) {
  Scenario sc = make_scenario({line_robot("h", 0.3, {2.0, -2.0}, {2.0, 2.0}, 1.0, 0.5, 20.0),
                               line_robot("l", 0.3, {0.0, 0.0}, {4.0, 0.0}, 1.0, 0.5)},
                              0.02);
  const Case c = make_case(sc);
  ASSERT_FALSE(collides(c.region, *c.f.robots[1].profile));
  EXPECT_TRUE(c.sr.found);
  EXPECT_EQ(c.sr.method, SpeedReductionMethod::Original);
  EXPECT_DOUBLE_EQ(c.sr.arrival_time, c.f.robots[1].profile->arrival_time());
  EXPECT_DOUBLE_EQ(c.sr.lower_bound, c.sr.arrival_time);
  ASSERT_TRUE(c.sr.timing);
  expect_feasible(c.f, *c.sr.timing, c.sr.arrival_time, "original");
}

TEST(SpeedReductionTest, ResultIsFeasibleAndNoLaterThanTheMinimalDelayOnRandomScenarios) {
  std::mt19937 rng(4242);
  test_support::PairOptions options;
  options.servo_period = 0.02;
  int checked = 0, servo = 0, attempts = 0;
  while (checked < 40 && attempts < 400) {
    ++attempts;
    const Scenario sc = test_support::random_crossing_pair(rng, options);
    {
      const test_support::PairFixture f = test_support::make_pair_fixture(sc);
      if (!test_support::direct_collides(f.high_positions, f.high_disc(), f.low_positions,
                                         f.low_disc())) {
        continue;
      }
    }
    const Case c = make_case(sc);
    if (c.brute.tie || !c.brute.m) continue;  // a delay exists: the speed reduction must be found
    ++checked;
    SCOPED_TRACE("scenario " + std::to_string(checked));
    ASSERT_TRUE(c.sr.found) << c.sr.reason;
    EXPECT_NE(c.sr.method, SpeedReductionMethod::Original);
    EXPECT_LE(c.sr.arrival_time, brute_delay_arrival(c) + 1e-12);
    EXPECT_LE(c.sr.lower_bound, c.sr.arrival_time);
    // No rest-to-rest timing beats the unconstrained time-optimal profile.
    EXPECT_GE(c.sr.lower_bound, c.f.robots[1].profile->arrival_time() - 1e-12);
    ASSERT_TRUE(c.sr.timing);
    expect_feasible(c.f, *c.sr.timing, c.sr.arrival_time, to_string(c.sr.method));
    if (c.sr.method == SpeedReductionMethod::MinimalDelay) {
      EXPECT_DOUBLE_EQ(c.sr.arrival_time, c.delayed->arrival_time());
    } else {
      ++servo;
    }
  }
  EXPECT_EQ(checked, 40);
  EXPECT_GE(servo, 5);
}

TEST(SpeedReductionTest, ServoTimingIsFoundWithoutADelayCandidate) {
  // Without the delay to fall back on, the servo-rate search alone must produce a feasible
  // timing whenever a delay exists, and it can be no worse than the delay by more than the
  // rounding of its start and arrival to the servo grid.
  std::mt19937 rng(777);
  test_support::PairOptions options;
  options.servo_period = 0.02;
  int checked = 0, attempts = 0;
  while (checked < 25 && attempts < 300) {
    ++attempts;
    const Scenario sc = test_support::random_crossing_pair(rng, options);
    const Case c = make_case(sc);
    if (c.brute.tie || !c.brute.m || *c.brute.m == 0) continue;
    ++checked;
    const SpeedReduction alone = reduce_speed(c.region, *c.f.robots[1].profile, nullptr);
    ASSERT_TRUE(alone.found) << checked << ": " << alone.reason;
    EXPECT_EQ(alone.method, SpeedReductionMethod::ServoOptimal);
    EXPECT_LE(alone.arrival_time, brute_delay_arrival(c) + 2.0 * c.f.dt() + 1e-9) << checked;
    EXPECT_LE(alone.lower_bound, alone.arrival_time);
    expect_feasible(c.f, *alone.timing, alone.arrival_time, "servo alone");
  }
  EXPECT_EQ(checked, 25);
}

TEST(SpeedReductionTest, PaperScenarioIsFeasibleAndNoLaterThanTheMinimalDelay) {
  const Case c = make_case(read_scenario(COLLMAP_DATA_DIR "/scenarios/paper_table1.yaml"));
  ASSERT_TRUE(c.brute.m.has_value());
  ASSERT_TRUE(c.sr.found) << c.sr.reason;
  EXPECT_LE(c.sr.arrival_time, brute_delay_arrival(c) + 1e-12);
  EXPECT_LE(c.sr.lower_bound, c.sr.arrival_time);
  EXPECT_GE(c.sr.lower_bound, c.f.robots[1].profile->arrival_time());
  expect_feasible(c.f, *c.sr.timing, c.sr.arrival_time, "paper");
  // The servo-rate search on its own finds it too.
  const SpeedReduction alone = reduce_speed(c.region, *c.f.robots[1].profile, nullptr);
  ASSERT_TRUE(alone.found) << alone.reason;
  EXPECT_EQ(alone.method, SpeedReductionMethod::ServoOptimal);
  EXPECT_LE(alone.arrival_time, brute_delay_arrival(c) + c.f.dt());
  expect_feasible(c.f, *alone.timing, alone.arrival_time, "paper, servo alone");
}

TEST(SpeedReductionTest, ServoOptimalBeatsTheMinimalDelayWhenTheLowRobotCanAdvanceWaitAndGo) {
  const Case c = make_case(advance_wait_go());
  ASSERT_TRUE(collides(c.region, *c.f.robots[1].profile));
  ASSERT_FALSE(c.brute.tie);
  ASSERT_TRUE(c.brute.m.has_value());
  ASSERT_TRUE(c.sr.found) << c.sr.reason;
  EXPECT_EQ(c.sr.method, SpeedReductionMethod::ServoOptimal);
  // The delay must clear both crossings (arrival 8 + 1.48 s); waiting before the second one
  // arrives about half a second earlier.
  EXPECT_LT(c.sr.arrival_time, brute_delay_arrival(c) - 0.3);
  EXPECT_LE(c.sr.lower_bound, c.sr.arrival_time);
  expect_feasible(c.f, *c.sr.timing, c.sr.arrival_time, "advance, wait and go");
  // The timing really waits: it is slower than the original somewhere before the end, and it
  // passes the first crossing (x = 1.5) before the high robot gets there.
  const auto* servo = dynamic_cast<const ServoTiming*>(c.sr.timing.get());
  ASSERT_NE(servo, nullptr);
  const double passes_first = servo->time_at(2.1);  // 0.6 m past the crossing
  EXPECT_LT(passes_first, c.f.robots[1].profile->time_at(2.1) + 0.5);
}

TEST(SpeedReductionTest, LowerBoundIsNotBeatenByASearchOverPiecewiseConstantAccelerations) {
  // A coarse grid (50 ms) keeps the search cheap. Continuous-time timings with switches
  // anywhere, collision-free at every sample, must not arrive before lower_bound.
  const Case c = make_case(advance_wait_go(0.05));
  ASSERT_TRUE(c.sr.found) << c.sr.reason;
  ASSERT_EQ(c.sr.method, SpeedReductionMethod::ServoOptimal);
  std::mt19937 rng(2024);
  const double best = search_piecewise_timings(c.f, rng, 20000, 4000);
  ASSERT_TRUE(std::isfinite(best)) << "the search found no feasible timing";
  EXPECT_GE(best, c.sr.lower_bound - 1e-9);
  // The search is good enough to matter: it gets within a few periods of the servo optimum.
  EXPECT_LE(best, c.sr.arrival_time + 0.3);
  EXPECT_LE(c.sr.lower_bound, c.sr.arrival_time);
  // And the original (unconstrained optimum) is a lower bound as well.
  EXPECT_GE(c.sr.lower_bound, c.f.robots[1].profile->arrival_time());
}

TEST(SpeedReductionTest, NoTimingWhenTheHighRobotParksOnTheLowRobotsGoal) {
  const Case c = make_case(make_scenario({line_robot("h", 0.3, {4.0, -3.0}, {4.0, 0.0}, 1.0, 0.5),
                                          line_robot("l", 0.3, {0.0, 0.0}, {4.0, 0.0}, 1.0, 0.5)},
                                         0.02));
  EXPECT_FALSE(c.sr.found);
  EXPECT_EQ(c.sr.reason, "the low robot's goal lies inside the high robot's final position");
  EXPECT_FALSE(c.sr.timing);
}

TEST(SpeedReductionTest, NoTimingWhenTheHighRobotParksAcrossTheLowPath) {
  const Case c = make_case(make_scenario({line_robot("h", 0.3, {2.0, -1.0}, {2.0, 0.0}, 1.0, 1.0),
                                          line_robot("l", 0.3, {0.0, 0.0}, {4.0, 0.0}, 1.0, 0.5)},
                                         0.02));
  EXPECT_FALSE(c.sr.found);
  EXPECT_EQ(c.sr.reason,
            "no timing reaches the goal: the high robot rests on the low robot's path");
  EXPECT_TRUE(std::isinf(c.sr.lower_bound));
}

TEST(SpeedReductionTest, NoTimingWhenTheHighRobotReachesTheLowRobotBeforeItCanGetAway) {
  // The high robot starts on top of the low robot's start.
  const Case c = make_case(make_scenario({line_robot("h", 0.3, {0.2, 0.0}, {0.2, 3.0}, 1.0, 0.5),
                                          line_robot("l", 0.3, {0.0, 0.0}, {4.0, 0.0}, 1.0, 0.5)},
                                         0.02));
  EXPECT_FALSE(c.sr.found);
  EXPECT_EQ(c.sr.reason,
            "no timing avoids the collision region (the high robot reaches the low robot before it "
            "can get away)");
}

TEST(SpeedReductionTest, MethodNames) {
  EXPECT_STREQ(to_string(SpeedReductionMethod::Original), "original");
  EXPECT_STREQ(to_string(SpeedReductionMethod::ServoOptimal), "servo_optimal");
  EXPECT_STREQ(to_string(SpeedReductionMethod::MinimalDelay), "minimal_delay");
}

}  // namespace
}  // namespace collmap::analysis
