// SPDX-License-Identifier: MIT
// Every avoidance method starts from the low robot's own timing, whatever its type: a servo
// profile given as input (here one that waits 2 s, then crosses the high robot) is delayed,
// kept on translated paths, replaced by speed reductions and plans that start no earlier, and
// written back as a servo profile. The oracle of this file reads the scenario specs alone: the
// robots' positions come from the profiles' definitions (the trapezoid's sections, the servo
// samples with constant acceleration per period) and straight paths, checked by centre distance.
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/velocity_study.hpp>
#include <collmap/analysis/planning/coordination.hpp>
#include <collmap/analysis/planning/plan.hpp>
#include <collmap/analysis/planning/space_time_planner.hpp>
#include <collmap/core/delayed_timing.hpp>
#include <collmap/core/piecewise_linear_timing.hpp>
#include <collmap/core/servo_timing.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace collmap::analysis {
namespace {

// The high robot passes the crossing (0, 0) at t = 3.5 s at 1 m/s: on its 6 m line with
// vmax 1, accel 2 and start delay 0.25 it cruises from s = 0.25 at t = 0.75, so s = 3 at 3.5.
// The low robot waits until t = 2 s, then runs the same 0.5 s ramps and 2 s cruise on its
// 2.5 m line: at 1 m/s through (0, 0) at t = 3.5 s as well, arriving at 5.0 s (the trapezoid of
// its limits from t = 0 would pass at 1.5 s, 2 m ahead of the high robot, and arrive at 3.0 s).
// Both radii together: 0.45 m.
constexpr const char* kServoLow = R"(collmap: 1
servo_period: 0.1
robots:
  - name: high
    shape: {type: disc, radius: 0.2}
    path: {type: line, points: [[-3, 0], [3, 0]]}
    profile: {type: trapezoidal, vmax: 1, accel: 2, start_delay: 0.25}
    heading: {mode: fixed, yaw_deg: 0}
  - name: low
    shape: {type: disc, radius: 0.25}
    path: {type: line, points: [[0, -1.25], [0, 1.25]]}
    profile: {type: servo, vmax: 1, accel: 2, period: 0.5,
              s: [0, 0, 0, 0, 0, 0.25, 0.75, 1.25, 1.75, 2.25, 2.5],
              v: [0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 0]}
    heading: {mode: fixed, yaw_deg: 0}
)";
constexpr double kReach = 0.45;  // m, r_high + r_low

Scenario servo_low() { return parse_scenario(kServoLow, "servo_low.yaml"); }

// The same low motion as a trapezoidal profile with a start delay of 2 s.
Scenario trapezoid_low() {
  Scenario s = servo_low();
  ProfileSpec& p = s.robots[1].profile;
  p.type = ProfileSpec::Type::Trapezoidal;
  p.start_delay = 2.0;
  p.period = 0.0;
  p.s.clear();
  p.v.clear();
  return s;
}

// ---------------------------------------------------------------------------------------------
// Oracle: positions from the specs' definitions.

// The paper's rest-to-rest profile: s(t) of length L, vmax, accel, start delay.
double trapezoid_s(double length, double vmax, double accel, double delay, double t) {
  const double tau = t - delay;
  if (tau <= 0.0) return 0.0;
  double ta = vmax / accel, peak = vmax, cruise = 0.0;
  if (length >= vmax * vmax / accel) {
    cruise = (length - vmax * ta) / vmax;
  } else {
    ta = std::sqrt(length / accel);
    peak = accel * ta;
  }
  const double total = 2.0 * ta + cruise;
  if (tau >= total) return length;
  if (tau <= ta) return 0.5 * accel * tau * tau;
  if (tau <= ta + cruise) return 0.5 * peak * ta + peak * (tau - ta);
  return length - 0.5 * accel * (total - tau) * (total - tau);
}

// A servo profile: (s_k, v_k) at start_delay + k period, constant acceleration in between.
double servo_s(const ProfileSpec& p, double t) {
  const double tau = t - p.start_delay;
  if (tau <= 0.0) return p.s.front();
  const double k = std::floor(tau / p.period);
  if (k + 1.0 >= static_cast<double>(p.s.size())) return p.s.back();
  const std::size_t i = static_cast<std::size_t>(k);
  const double u = tau - k * p.period;
  return p.s[i] + p.v[i] * u + 0.5 * (p.v[i + 1] - p.v[i]) / p.period * u * u;
}

double length_of(const std::vector<Vec3>& pts) {
  double l = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) l += (pts[i] - pts[i - 1]).norm();
  return l;
}

// Where a robot of a line or polyline path is at time t, from its spec alone.
Vec2 spec_xy(const RobotSpec& r, double t) {
  const std::vector<Vec3>& pts = r.path.points;
  const double length = length_of(pts);
  const ProfileSpec& p = r.profile;
  double s = p.type == ProfileSpec::Type::Servo
                 ? servo_s(p, t)
                 : trapezoid_s(length, p.vmax, p.accel, p.start_delay, t);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double seg = (pts[i] - pts[i - 1]).norm();
    if (s <= seg || i + 1 == pts.size()) {
      const Vec3 q = pts[i - 1] + (pts[i] - pts[i - 1]) * (std::min(s, seg) / seg);
      return Vec2(q.x(), q.y());
    }
    s -= seg;
  }
  return Vec2(pts.back().x(), pts.back().y());
}

// When a spec's motion ends, s (an upper bound: the trapezoid's or the last servo sample's).
double spec_end(const RobotSpec& r) {
  const ProfileSpec& p = r.profile;
  if (p.type == ProfileSpec::Type::Servo) {
    return p.start_delay + p.period * static_cast<double>(p.s.size());
  }
  return p.start_delay + length_of(r.path.points) / p.vmax + p.vmax / p.accel;
}

// Smallest centre distance minus kReach of robots 0 and 1 at t = k h, k = 0, 1, ... until both
// rest (negative or zero: the discs overlap), and when.
struct Gap {
  double gap = std::numeric_limits<double>::infinity();
  double at = 0.0;
};

Gap min_gap(const Scenario& s, double h) {
  const double t_end = std::max(spec_end(s.robots[0]), spec_end(s.robots[1])) + h;
  Gap out;
  for (long k = 0; static_cast<double>(k) * h <= t_end; ++k) {
    const double t = static_cast<double>(k) * h;
    const double g = (spec_xy(s.robots[0], t) - spec_xy(s.robots[1], t)).norm() - kReach;
    if (g < out.gap) out = Gap{g, t};
  }
  return out;
}

// The scenario with the low robot's spec changed.
Scenario with_low(Scenario s, const ProfileSpec& profile, const Vec2& moved = Vec2::Zero()) {
  s.robots[1].profile = profile;
  for (Vec3& p : s.robots[1].path.points) p += Vec3(moved.x(), moved.y(), 0.0);
  return s;
}

// ---------------------------------------------------------------------------------------------

TEST(OwnTimingTest, TheOracleSeesTheServoReproducerAsHandComputed) {
  // The oracle itself, at hand-computed points: the servo motion equals the 2 s delayed
  // trapezoid, both robots meet at the crossing at 3.5 s, the trapezoid from t = 0 does not.
  const Scenario s = servo_low(), t = trapezoid_low();
  for (double x : {0.0, 2.0, 2.3, 2.5, 3.5, 4.6, 5.0, 6.0}) {
    EXPECT_NEAR(servo_s(s.robots[1].profile, x), trapezoid_s(2.5, 1.0, 2.0, 2.0, x), 1e-12) << x;
  }
  EXPECT_NEAR(servo_s(s.robots[1].profile, 2.3), 0.09, 1e-12);  // (t - 2)^2 on the ramp
  EXPECT_NEAR(servo_s(s.robots[1].profile, 3.5), 1.25, 1e-12);
  EXPECT_NEAR((spec_xy(s.robots[0], 3.5) - Vec2(0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(min_gap(s, 0.1).gap, -kReach, 1e-12);
  EXPECT_NEAR(min_gap(t, 0.1).gap, -kReach, 1e-12);
  Scenario from_zero = t;
  from_zero.robots[1].profile.start_delay = 0.0;
  // It passes the crossing at 1.5 s, 2 m ahead of the high robot, and rests at (0, 1.25) when
  // the high robot passes (0, 0) at 3.5 s: 1.25 m apart.
  EXPECT_NEAR(min_gap(from_zero, 0.01).gap, 1.25 - kReach, 1e-9);
}

TEST(OwnTimingTest, AnalysisOfAServoLowRobotMatchesHandComputedAnswers) {
  const ScenarioAnalysis a = analyze_scenario(servo_low());
  // The robot's own timing: arrival 5.0 s after 3.0 s in motion.
  ASSERT_EQ(a.robots.size(), 2u);
  EXPECT_NEAR(a.robots[1].length, 2.5, 1e-12);
  EXPECT_NEAR(a.robots[1].duration, 3.0, 1e-12);
  EXPECT_NEAR(a.robots[1].arrival_time, 5.0, 1e-12);
  const PairAnalysis& p = a.pairs.at(0);
  EXPECT_TRUE(p.collides);
  EXPECT_FALSE(p.certificate.certified);
  // Overlap while |x_H| <= 0.45: samples 3.1 .. 3.9 s; at 3.5 s, s in 1.25 +- 0.45.
  ASSERT_TRUE(p.box);
  EXPECT_NEAR(p.box->t_start, 3.1, 1e-9);
  EXPECT_NEAR(p.box->t_end, 3.9, 1e-9);
  EXPECT_NEAR(p.box->s_min, 0.8, 1e-9);
  EXPECT_NEAR(p.box->s_max, 1.7, 1e-9);
  // Paper delay: t_end - t_L(0.8) = 3.9 - 3.05.
  EXPECT_NEAR(p.delay.paper, 0.85, 1e-9);
  // Delayed by d, the centres are (u, 0) and (0, u - d) at t = 3.5 + u: the smallest distance at
  // the samples u = 0.1 k is 0.5 m for d = 0.7 (u = 0.3, 0.4) and sqrt(0.18) < 0.45 for d = 0.6;
  // in continuous time it is d / sqrt(2).
  ASSERT_TRUE(p.delay.minimal) << p.delay.reason;
  EXPECT_NEAR(*p.delay.minimal, 0.7, 1e-9);
  ASSERT_TRUE(p.delay.arrival_time);
  EXPECT_NEAR(*p.delay.arrival_time, 5.7, 1e-9);
  ASSERT_TRUE(p.delay.certificate);
  EXPECT_TRUE(p.delay.certificate->certified);
  EXPECT_NEAR(p.delay.certificate->min_clearance, 0.7 / std::sqrt(2.0) - kReach, 1e-5);
  // Speed reduction: the own timing is the fastest from its start (the lower bound 5.0 s) and
  // collides, so any other timing arrives later; no later than the delayed one.
  ASSERT_TRUE(p.speed_reduction.found) << p.speed_reduction.reason;
  EXPECT_NE(p.speed_reduction.method, SpeedReductionMethod::Original);
  EXPECT_GE(p.speed_reduction.lower_bound, 5.0 - 1e-9);
  EXPECT_GT(p.speed_reduction.arrival_time, 5.0);
  EXPECT_LE(p.speed_reduction.arrival_time, 5.7 + 1e-9);
  EXPECT_GE(p.speed_reduction.arrival_time, p.speed_reduction.lower_bound);
  // Paper distances, all 0.85 m: d1 = s_H(t_L(1.7) = 3.95) - s_H(3.1), d2 = s_H(3.9) -
  // s_H(3.05), d3 = 1.7 - s_L(3.1) = 1.7 - 0.85, d4 = s_L(3.9) - 0.8 = 1.65 - 0.8.
  // Exact distances: moved by delta along +-u_H or +-u_L, the samples u = -+0.3 need
  // 0.09 + (delta - 0.3)^2 >= 0.45^2, the most of all: delta = 0.3 + sqrt(0.1125).
  const double exact = 0.3 + std::sqrt(0.1125);
  for (const TranslationAvoidance& t : p.translations) {
    SCOPED_TRACE(case_number(t.which));
    EXPECT_NEAR(t.paper_distance, 0.85, 1e-9);
    ASSERT_TRUE(t.exact_distance) << t.reason;
    EXPECT_NEAR(*t.exact_distance, exact, 1e-6);
  }
  // Optimal: the relative positions at the samples are (u, -u); any point 0.45 m from the
  // u = 0 one that the neighbours 0.14 m apart do not cover is the nearest free translation.
  ASSERT_TRUE(p.optimal.found) << p.optimal.reason;
  EXPECT_NEAR(p.optimal.distance, kReach, 1e-6);
  // A method is chosen, and no accepted method costs less than nothing.
  EXPECT_TRUE(p.chosen.method.has_value());
  EXPECT_NE(p.chosen.method, Method::None);
  for (const MethodOutcome& o : p.chosen.outcomes) {
    if (o.accepted) {
      EXPECT_GE(o.cost, 0.0) << o.method;
    }
  }
}

TEST(OwnTimingTest, AServoTimingAndTheEqualTrapezoidGiveTheSameAnalysis) {
  const ScenarioAnalysis s = analyze_scenario(servo_low());
  const ScenarioAnalysis t = analyze_scenario(trapezoid_low());
  const PairAnalysis& a = s.pairs.at(0);
  const PairAnalysis& b = t.pairs.at(0);
  EXPECT_EQ(a.collides, b.collides);
  EXPECT_NEAR(s.robots[1].arrival_time, t.robots[1].arrival_time, 1e-12);
  EXPECT_NEAR(a.delay.paper, b.delay.paper, 1e-9);
  ASSERT_TRUE(a.delay.minimal && b.delay.minimal);
  EXPECT_NEAR(*a.delay.minimal, *b.delay.minimal, 1e-12);
  EXPECT_NEAR(*a.delay.arrival_time, *b.delay.arrival_time, 1e-12);
  EXPECT_EQ(a.speed_reduction.found, b.speed_reduction.found);
  EXPECT_EQ(a.speed_reduction.method, b.speed_reduction.method);
  EXPECT_NEAR(a.speed_reduction.arrival_time, b.speed_reduction.arrival_time, 1e-9);
  EXPECT_NEAR(a.speed_reduction.lower_bound, b.speed_reduction.lower_bound, 1e-9);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(a.translations[i].paper_distance, b.translations[i].paper_distance, 1e-9) << i;
    ASSERT_TRUE(a.translations[i].exact_distance && b.translations[i].exact_distance);
    EXPECT_NEAR(*a.translations[i].exact_distance, *b.translations[i].exact_distance, 1e-9);
  }
  EXPECT_NEAR(a.optimal.distance, b.optimal.distance, 1e-9);
  EXPECT_EQ(a.chosen.method, b.chosen.method);
  EXPECT_NEAR(a.chosen.cost, b.chosen.cost, 1e-6);
}

TEST(OwnTimingTest, EveryMethodOnAServoInputIsFreeAtTheSamplesByTheOracle) {
  const Scenario sc = servo_low();
  const double dt = sc.servo_period;
  const PairAnalysis p = analyze_scenario(sc).pairs.at(0);
  const ProfileSpec& own = sc.robots[1].profile;
  // The minimal delay: the servo profile with that start delay is free at the samples, one
  // period less is not.
  ASSERT_TRUE(p.delay.minimal);
  ProfileSpec later = own;
  later.start_delay = *p.delay.minimal;
  EXPECT_GT(min_gap(with_low(sc, later), dt).gap, 0.0);
  later.start_delay = *p.delay.minimal - dt;
  EXPECT_LE(min_gap(with_low(sc, later), dt).gap, 0.0);
  // Certified: free between the samples too (every millisecond).
  later.start_delay = *p.delay.minimal;
  EXPECT_GT(min_gap(with_low(sc, later), 1e-3).gap, 0.0);
  // The speed reduction, written as a scenario profile: free at the samples, at rest until the
  // own timing starts (t = 2 s), within the limits at its samples.
  ASSERT_TRUE(p.speed_reduction.timing);
  const std::optional<ProfileSpec> sr = profile_spec(*p.speed_reduction.timing, own);
  ASSERT_TRUE(sr);
  const Scenario slowed = with_low(sc, *sr);
  EXPECT_GT(min_gap(slowed, dt).gap, 0.0);
  for (double t = 0.0; t <= 2.0; t += 0.05) EXPECT_EQ(spec_xy(slowed.robots[1], t), Vec2(0, -1.25));
  EXPECT_NEAR(spec_xy(slowed.robots[1], p.speed_reduction.arrival_time).y(), 1.25, 1e-9);
  if (sr->type == ProfileSpec::Type::Servo) {
    for (std::size_t k = 0; k + 1 < sr->v.size(); ++k) {
      EXPECT_LE(sr->v[k], 1.0 + 1e-12) << k;
      EXPECT_LE(std::abs(sr->v[k + 1] - sr->v[k]) / sr->period, 2.0 + 1e-9) << k;
    }
  }
  ASSERT_TRUE(p.speed_reduction_certificate);
  if (p.speed_reduction_certificate->certified) {
    EXPECT_GT(min_gap(slowed, 1e-3).gap, 0.0);
  }
  // The translations keep the servo timing: 1e-6 m beyond the exact distance is free at the
  // samples, 1e-6 m short of it is not; the certified distance is free every millisecond.
  for (const TranslationAvoidance& t : p.translations) {
    SCOPED_TRACE(case_number(t.which));
    ASSERT_TRUE(t.exact_distance);
    EXPECT_GT(min_gap(with_low(sc, own, (*t.exact_distance + 1e-6) * t.direction), dt).gap, 0.0);
    EXPECT_LE(min_gap(with_low(sc, own, (*t.exact_distance - 1e-6) * t.direction), dt).gap, 0.0);
    ASSERT_TRUE(t.certified_distance);
    EXPECT_GT(min_gap(with_low(sc, own, *t.certified_distance * t.direction), 1e-3).gap, 0.0);
  }
  ASSERT_TRUE(p.optimal.found);
  EXPECT_GT(min_gap(with_low(sc, own, p.optimal.vector * (1.0 + 1e-5)), dt).gap, 0.0);
  ASSERT_TRUE(p.optimal.certified_vector);
  EXPECT_GT(min_gap(with_low(sc, own, *p.optimal.certified_vector), 1e-3).gap, 0.0);
}

// Why a plan is not all certified, for failure messages.
std::string why_not(const Plan& plan) {
  std::string out;
  for (const PlannedRobot& r : plan.robots) {
    out += r.name + ": " + (r.resolution.method ? to_string(*r.resolution.method) : "unresolved") + " (" + r.resolution.reason + ");";
    for (const MethodOutcome& o : r.resolution.outcomes) {
      out += std::string(" [") + to_string(o.method) + ": " + o.reason + "]";
    }
    out += "\n";
  }
  return out;
}

TEST(OwnTimingTest, EveryPolicyPlansFromTheServoTimingAndWritesIt) {
  for (Policy policy : {Policy::Auto, Policy::Delay, Policy::Speed, Policy::Translate,
                        Policy::Optimal}) {
    SCOPED_TRACE(to_string(policy));
    Scenario sc = servo_low();
    sc.robots[1].policy = policy;
    const Plan plan = plan_scenario(sc);
    ASSERT_TRUE(plan.certificate.all_certified) << why_not(plan);
    const Resolution& r = plan.robots[1].resolution;
    EXPECT_TRUE(r.collided);
    ASSERT_TRUE(r.resolved) << why_not(plan);
    EXPECT_NE(r.method, Method::None);
    EXPECT_GE(r.cost, 0.0);
    // Never earlier than the own timing: it is the fastest from its start.
    EXPECT_GE(r.timing->arrival_time(), 5.0 - 1e-9);
    const ProfileSpec& out = plan.resolved.robots[1].profile;
    const ProfileSpec& in = sc.robots[1].profile;
    if (policy == Policy::Delay || r.method == Method::Delay) {
      EXPECT_EQ(r.method, Method::Delay);
      ASSERT_EQ(out.type, ProfileSpec::Type::Servo);
      EXPECT_EQ(out.s, in.s);
      EXPECT_EQ(out.v, in.v);
      EXPECT_EQ(out.period, in.period);
      EXPECT_DOUBLE_EQ(out.start_delay, r.delay);
      EXPECT_GE(r.delay, 0.7 - 1e-9);  // the minimal delay at the samples
      EXPECT_NEAR(r.timing->arrival_time(), 5.0 + r.delay, 1e-9);
    } else if (r.method >= Method::TranslationCase1 && r.method <= Method::OptimalTranslation) {
      ASSERT_EQ(out.type, ProfileSpec::Type::Servo);  // the own timing, kept
      EXPECT_EQ(out.s, in.s);
      EXPECT_EQ(out.v, in.v);
      EXPECT_EQ(out.start_delay, 0.0);
      EXPECT_NEAR(r.translation.norm(), r.cost, 1e-12);  // |delta| / vmax, vmax = 1
    } else {
      EXPECT_EQ(r.method, Method::SpeedReduction);
      EXPECT_NEAR(r.cost, r.timing->arrival_time() - 5.0, 1e-9);
    }
    // The resolved scenario as written, read back, is free at every sample and, being
    // certified, every millisecond.
    const Scenario again = parse_scenario(format_scenario(plan.resolved), "resolved.yaml");
    EXPECT_GT(min_gap(again, sc.servo_period).gap, 0.0);
    EXPECT_GT(min_gap(again, 1e-3).gap, 0.0);
  }
}

TEST(OwnTimingTest, PlanningAResolvedScenarioAgainChangesNothing) {
  for (Policy policy : {Policy::Auto, Policy::Delay, Policy::Speed, Policy::Translate}) {
    SCOPED_TRACE(to_string(policy));
    Scenario sc = servo_low();
    sc.robots[1].policy = policy;
    const std::string first = format_scenario(plan_scenario(sc).resolved);
    const Plan again = plan_scenario(parse_scenario(first, "resolved.yaml"));
    for (const PlannedRobot& r : again.robots) EXPECT_EQ(r.resolution.method, Method::None) << r.name;
    EXPECT_EQ(format_scenario(again.resolved), first);
  }
}

TEST(OwnTimingTest, TheSpaceTimeFallbackStartsWhenTheServoTimingStarts) {
  // No translation is allowed: the four cases are rejected and the planner of last resort
  // plans a new path from the own timing's start.
  Scenario sc = servo_low();
  sc.robots[1].policy = Policy::Translate;
  sc.robots[1].limits.max_translation = 0.0;
  PlanOptions options;
  options.fallback = space_time_fallback();
  const Plan plan = plan_scenario(sc, options);
  const Resolution& r = plan.robots[1].resolution;
  ASSERT_TRUE(r.resolved) << why_not(plan);
  EXPECT_EQ(r.method, Method::SpaceTimePlan);
  ASSERT_EQ(r.outcomes.size(), 5u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_FALSE(r.outcomes[i].accepted);
    EXPECT_EQ(r.outcomes[i].reason, "no collision-free translation up to 0 m");
  }
  EXPECT_GE(r.timing->start_time(), 2.0 - 1e-9);
  EXPECT_GE(r.timing->arrival_time(), 5.0);
  for (double t = 0.0; t <= 2.0; t += 0.05) EXPECT_EQ(r.timing->position(t), 0.0) << t;
  // The planned polyline and its timing, checked at every millisecond by centre distance (the
  // high robot from its spec).
  const paths::Trajectory low = make_robots(plan.resolved)[1].trajectory();
  double worst = std::numeric_limits<double>::infinity();
  for (double t = 0.0; t <= low.timing()->arrival_time() + 0.1; t += 1e-3) {
    const Vec3 q = low.position(t);
    worst = std::min(worst, (spec_xy(sc.robots[0], t) - Vec2(q.x(), q.y())).norm() - kReach);
  }
  EXPECT_GT(worst, 0.0);
}

TEST(OwnTimingTest, MethodsThatCannotApplyToATimingAreRejectedWithTheReason) {
  const Scenario sc = servo_low();
  std::vector<Robot> robots = make_robots(sc);
  const Surroundings around{{&robots[0]}, nullptr, std::nullopt};
  LimitsSpec limits;
  {
    // A piecewise-linear own timing (waits 2 s, then 2.5 m in 3 s): its delay is no scenario
    // profile, so the delay is rejected; a speed reduction replaces it by a servo timing.
    Robot low = robots[1];
    low.timing = std::make_shared<PiecewiseLinearTiming>(std::vector<double>{0.0, 2.0, 5.0},
                                                         std::vector<double>{0.0, 0.0, 2.5});
    const Resolution d = resolve_robot(low, around, sc.servo_period, Policy::Delay, limits);
    EXPECT_FALSE(d.resolved);
    ASSERT_EQ(d.outcomes.size(), 2u);
    EXPECT_EQ(d.outcomes[0].method, Method::Delay);
    EXPECT_FALSE(d.outcomes[0].accepted);
    EXPECT_EQ(d.outcomes[0].reason,
              "a scenario cannot hold its timing: only a trapezoidal or a servo profile, each "
              "with a start delay");
    EXPECT_EQ(d.outcomes[1].reason, "no fallback planner configured");
    const Resolution s = resolve_robot(low, around, sc.servo_period, Policy::Speed, limits);
    ASSERT_TRUE(s.resolved) << s.reason;
    EXPECT_EQ(s.method, Method::SpeedReduction);
    EXPECT_TRUE(profile_spec(*s.timing, sc.robots[1].profile).has_value());
    EXPECT_EQ(s.timing->position(2.0), 0.0);
  }
  {
    // A fallback that moves before the own timing starts (the trapezoid of the limits from 0).
    Fallback early = [](const Robot& low, const Surroundings&, double, double, std::string&) {
      return std::optional<FallbackMotion>(FallbackMotion{
          low.path, std::make_shared<VelocityProfile>(2.5, 1.0, 2.0, 0.0), "early"});
    };
    limits.max_translation = 0.0;
    const Resolution r = resolve_robot(robots[1], around, sc.servo_period, Policy::Translate,
                                       limits, {}, early);
    EXPECT_FALSE(r.resolved);
    ASSERT_EQ(r.outcomes.size(), 5u);
    EXPECT_EQ(r.outcomes[4].method, Method::SpaceTimePlan);
    EXPECT_EQ(r.outcomes[4].reason,
              "the planned motion starts at 0 s, before the robot's own timing starts (2 s)");
    // Unresolved: the robot keeps its own timing.
    EXPECT_EQ(r.timing, robots[1].motion_timing());
  }
}

TEST(OwnTimingTest, AServoProfileThatDoesNotStartAtTheStartIsRefused) {
  std::string text = kServoLow;
  const std::string from = "s: [0, 0, 0, 0, 0, 0.25,";
  text.replace(text.find(from), from.size(), "s: [0.25, 0.25, 0.25, 0.25, 0.25, 0.5,");
  try {
    make_robots(parse_scenario(text, "servo_low.yaml"));
    ADD_FAILURE() << "no InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              "servo_low.yaml:12: robots[1].profile: a servo profile must start at s = 0 (the "
              "path's start), starts at s = 0.250000 m");
  }
}

TEST(OwnTimingTest, TheVelocityStudyScalesAServoHighRobotLikeTheEqualTrapezoid) {
  // The servo robot above the other one: scaled by f it is the 2 s trapezoid scaled by f
  // (vmax f, accel f^2, start delay 2 / f).
  auto swapped = [](Scenario s) {
    std::swap(s.robots[0], s.robots[1]);
    return s;
  };
  const std::vector<Robot> servo = make_robots(swapped(servo_low()));
  const std::vector<Robot> trapezoid = make_robots(swapped(trapezoid_low()));
  const std::vector<double> factors{0.5, 1.0, 2.0};
  const auto a = velocity_study(servo, 0, 1, 0.1, factors);
  const auto b = velocity_study(trapezoid, 0, 1, 0.1, factors);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE(factors[i]);
    EXPECT_EQ(a[i].collides, b[i].collides);
    ASSERT_EQ(a[i].box.has_value(), b[i].box.has_value());
    if (a[i].box) {
      EXPECT_NEAR(a[i].box->t_start, b[i].box->t_start, 1e-9);
      EXPECT_NEAR(a[i].box->t_end, b[i].box->t_end, 1e-9);
    }
    for (std::size_t c = 0; c < 4; ++c) EXPECT_NEAR(a[i].paper[c], b[i].paper[c], 1e-9) << c;
  }
  EXPECT_TRUE(a[1].collides);  // f = 1: the reproducer with the roles swapped
  // A high timing that is neither trapezoidal nor servo cannot be scaled.
  std::vector<Robot> other = servo;
  other[0].timing = std::make_shared<PiecewiseLinearTiming>(std::vector<double>{0.0, 2.0, 5.0},
                                                            std::vector<double>{0.0, 0.0, 2.5});
  try {
    velocity_study(other, 0, 1, 0.1, {2.0});
    ADD_FAILURE() << "no InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              "velocity study: the high robot's timing is neither trapezoidal nor servo and "
              "cannot be scaled");
  }
}

}  // namespace
}  // namespace collmap::analysis
