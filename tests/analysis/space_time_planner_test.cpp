// SPDX-License-Identifier: MIT
#include <collmap/analysis/planning/space_time_planner.hpp>

#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/surroundings.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/piecewise_linear_timing.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace collmap::analysis {
namespace {

// A closed room: a corridor 0.9 m wide (walls at y = -0.45 and 0.45, so a disc of radius 0.3
// has 0.15 m on each side) from x = -0.5 to 10.5, with a passing bay x in [2, 4], y up to 1.4.
// The walls are 3.5 m thick, so no translation up to 3 m gets the path out of the room either.
// The high robot h drives head-on from (10, 0) to (0, 0), slowly; the low robot l must go from
// (0, 0) to (10, 0). Every translation of l's straight path either leaves the corridor's line
// (|dy| > 0.15: a wall) or meets h head-on, no delay helps (h ends on l's start) and neither
// does a speed reduction; only dodging into the bay while h passes does.
std::string room(bool with_bay) {
  std::string text = R"(collmap: 1
servo_period: 0.01
robots:
  - name: h
    shape: {type: disc, radius: 0.3}
    path: {type: line, points: [[10, 0], [0, 0]]}
    profile: {type: trapezoidal, vmax: 0.5, accel: 0.5}
  - name: l
    shape: {type: disc, radius: 0.3}
    path: {type: line, points: [[0, 0], [10, 0]]}
    profile: {type: trapezoidal, vmax: 1.0, accel: 1.0}
obstacles:
  - name: floor_wall
    shape: {type: box, size: [18, 3.55, 1]}
    position: [5, -2.225]
  - name: left_end
    shape: {type: box, size: [3.5, 8, 1]}
    position: [-2.25, 0]
  - name: right_end
    shape: {type: box, size: [3.5, 8, 1]}
    position: [12.25, 0]
  - name: upper_left
    shape: {type: box, size: [2.5, 3.55, 1]}
    position: [0.75, 2.225]
  - name: upper_right
    shape: {type: box, size: [6.5, 3.55, 1]}
    position: [7.25, 2.225]
)";
  text += with_bay ? R"(  - name: bay_roof
    shape: {type: box, size: [2, 2.6, 1]}
    position: [3, 2.7]
)"
                   : R"(  - name: no_bay
    shape: {type: box, size: [2, 3.55, 1]}
    position: [3, 2.225]
)";
  return text;
}

struct Room {
  Scenario scenario;
  std::vector<Robot> robots;
  std::vector<Obstacle> obstacles;
  Surroundings around;
};

Room make_room(bool with_bay) {
  Room r{parse_scenario(room(with_bay), "room.yaml"), {}, {}, {}};
  r.robots = make_robots(r.scenario);
  r.obstacles = make_obstacles(r.scenario);
  r.around.higher = {&r.robots[0]};
  r.around.obstacles = &r.obstacles;
  return r;
}

// Plans inside the room only (its interior box), as a workspace would say.
SpaceTimePlanOptions room_options() {
  SpaceTimePlanOptions options;
  options.bounds_min = Vec2(-0.5, -0.45);
  options.bounds_max = Vec2(10.5, 1.4);
  return options;
}

// Independent check: the low robot's motion against h and every obstacle every period / 10
// with the boolean overlap query, from 0 until both rest.
bool dense_collision_free(const Room& r, const paths::Trajectory& low, double period) {
  shapes::ProximityQuery hq(r.robots[0].body, r.robots[1].body);
  std::vector<shapes::ProximityQuery> oq;
  for (const Obstacle& o : r.obstacles) oq.emplace_back(o.body, r.robots[1].body);
  const paths::Trajectory high = r.robots[0].trajectory();
  const double end = std::max(low.timing()->arrival_time(), high.timing()->arrival_time()) + 1.0;
  const double step = period / 10.0;
  const long n = static_cast<long>(std::ceil(end / step));
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * step;
    const paths::Pose pl = low.pose(t), ph = high.pose(t);
    const shapes::Placement l = shapes::placement(pl.position, pl.yaw);
    if (hq.overlaps(shapes::placement(ph.position, ph.yaw), l)) return false;
    for (std::size_t i = 0; i < oq.size(); ++i) {
      if (oq[i].overlaps(r.obstacles[i].placement, l)) return false;
    }
  }
  return true;
}

TEST(SpaceTimePlannerTest, RoomBlocksEveryTranslationAndTheDelay) {
  // The premise of the fallback test, checked with the collision map itself.
  const Room r = make_room(true);
  AnalysisOptions options;
  options.max_delay = 5.0;
  options.max_translation = 3.0;
  const TimeGrid grid = scenario_grid(r.scenario, r.robots);
  const PairAnalysis pa = analyze_pair(r.robots, r.obstacles, 0, 1, grid, options);
  ASSERT_TRUE(pa.collides);
  EXPECT_FALSE(pa.delay.minimal.has_value());
  EXPECT_FALSE(pa.speed_reduction.found);
  for (const TranslationAvoidance& t : pa.translations) {
    EXPECT_FALSE(t.exact_distance.has_value()) << static_cast<int>(t.which);
  }
  EXPECT_FALSE(pa.optimal.found);
}

TEST(SpaceTimePlannerTest, FallbackFindsACertifiedTrajectoryThroughTheBay) {
  const Room r = make_room(true);
  SpaceTimePlanOptions options = room_options();
  options.planner = "RRTConnect";
  options.seed = 1;
  options.time_limit = 10.0;  // a bound, not a measurement: the run ends at its first solution
  const SpaceTimePlan plan = plan_space_time(r.robots[1], r.around, options);
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_TRUE(plan.raw_found);
  EXPECT_EQ(plan.planner, "RRTConnect");
  EXPECT_TRUE(plan.certificate.certified) << plan.certificate.min_clearance;
  EXPECT_GT(plan.certificate.min_clearance, 0.0);
  ASSERT_TRUE(plan.time_to_first_solution.has_value());
  EXPECT_GE(plan.compute_time, *plan.time_to_first_solution);

  // The trajectory goes from l's start to l's goal and arrives when the timing says.
  const paths::Trajectory tr(plan.path, plan.timing, r.robots[1].heading);
  EXPECT_LT((tr.position(0.0) - Vec3(0, 0, 0)).norm(), 1e-9);
  EXPECT_LT((tr.position(plan.arrival_time) - Vec3(10, 0, 0)).norm(), 1e-6);
  EXPECT_DOUBLE_EQ(plan.arrival_time, plan.timing->arrival_time());
  EXPECT_GE(plan.arrival_time, plan.earliest_arrival);
  EXPECT_LE(plan.timing->max_speed(), r.robots[1].profile->vmax() + 1e-9);
  // It leaves the corridor's line: somewhere it is in the bay (y well above 0.15).
  double y_max = 0.0;
  for (double s = 0.0; s <= plan.path->length(); s += 0.01) {
    y_max = std::max(y_max, plan.path->point_at(s).y());
  }
  EXPECT_GT(y_max, 0.5);
  EXPECT_TRUE(dense_collision_free(r, tr, r.scenario.servo_period));

  // The raw OMPL solution moves forward in time, never faster than vmax, from start to goal,
  // and collmap's certificate and the dense check confirm it too.
  ASSERT_GE(plan.raw_waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(plan.raw_waypoints.front().x, 0.0);
  EXPECT_DOUBLE_EQ(plan.raw_waypoints.back().x, 10.0);
  EXPECT_DOUBLE_EQ(plan.raw_waypoints.back().y, 0.0);
  EXPECT_DOUBLE_EQ(plan.raw_arrival_time, plan.raw_waypoints.back().t);
  for (std::size_t i = 1; i < plan.raw_waypoints.size(); ++i) {
    const SpaceTimePoint& a = plan.raw_waypoints[i - 1];
    const SpaceTimePoint& b = plan.raw_waypoints[i];
    EXPECT_GT(b.t, a.t);
    EXPECT_LE(std::hypot(b.x - a.x, b.y - a.y), (b.t - a.t) * 1.0 * (1 + 1e-9));
  }
  const paths::Trajectory raw = space_time_trajectory(plan.raw_waypoints, r.robots[1].heading);
  const Certificate rc = certify_among(r.robots[1], raw, r.around, r.scenario.servo_period);
  EXPECT_TRUE(rc.certified) << rc.min_clearance << " at " << rc.at_time;
  EXPECT_TRUE(dense_collision_free(r, raw, r.scenario.servo_period));
}

TEST(SpaceTimePlannerTest, MotionValidatorRefusesBackwardTimeOverSpeedAndWalls) {
  Room r = make_room(true);
  SpaceTimeChecker checker(r.robots[1], r.around);
  EXPECT_DOUBLE_EQ(checker.vmax(), 1.0);
  EXPECT_GT(checker.horizon(), 20.0);
  // Early in the corridor, h is far away (it starts at x = 10).
  const SpaceTimePoint a{0.0, 0.0, 0.0};
  EXPECT_TRUE(checker.state_valid(a));
  EXPECT_TRUE(checker.motion_valid(a, {1.0, 0.0, 1.0}));         // exactly vmax
  EXPECT_TRUE(checker.motion_valid(a, {0.0, 0.0, 2.0}));         // waiting
  EXPECT_FALSE(checker.motion_valid(a, {1.0, 0.0, 0.99}));       // faster than vmax
  EXPECT_FALSE(checker.motion_valid({1.0, 0.0, 1.0}, {0.5, 0.0, 0.5}));  // backward in time
  EXPECT_FALSE(checker.motion_valid(a, a));                      // zero duration
  EXPECT_FALSE(checker.motion_valid(a, {1.0, 0.3, 2.0}));        // ends in the upper wall
  EXPECT_FALSE(checker.state_valid({1.0, 0.3, 2.0}));
  EXPECT_TRUE(checker.motion_valid({2.5, 0.9, 0.0}, {3.5, 0.9, 1.0}));  // inside the bay
  // From the bay into the upper left wall (it ends at x = 2: contact at x = 2.3, 0.2 m of
  // the 3 m): refused, with the part proven free reported.
  double fraction = 1.0;
  EXPECT_FALSE(checker.motion_valid({2.5, 0.9, 0.0}, {-0.5, 0.9, 3.0}, fraction));
  EXPECT_GT(fraction, 0.0);
  EXPECT_LE(fraction, 0.2 / 3.0);
  // Head-on: standing at x = 3 while h passes (at t = 1 + 6.75 / 0.5 = 14.5 s) is not valid;
  // waiting in the bay is.
  EXPECT_FALSE(checker.motion_valid({3.0, 0.0, 12.0}, {3.0, 0.0, 17.0}));
  EXPECT_TRUE(checker.motion_valid({3.0, 0.9, 12.0}, {3.0, 0.9, 17.0}));
  EXPECT_GT(checker.motion_checks(), 0);
  // Resting at l's start is never free for good: h ends there.
  EXPECT_EQ(checker.rest_free_from(0.0, 0.0, 0.01), std::numeric_limits<double>::infinity());
  // Resting at l's goal is free once h is 0.6 m + the 1 mm margin away: s_h(t) = 0.25 t^2
  // until t = 1 s, then 0.25 + 0.5 (t - 1), so at t = 1.702 s (within period / 8 later).
  const double free_from = checker.rest_free_from(10.0, 0.0, 0.01);
  EXPECT_GE(free_from, 1.702 - 1e-6);
  EXPECT_LE(free_from, 1.702 + 0.01 / 8 + 1e-6);
}

TEST(SpaceTimePlannerTest, NoSolutionWithinTheTimeLimitIsAValue) {
  const Room r = make_room(false);  // no bay: nowhere to let h pass
  SpaceTimePlanOptions options = room_options();
  options.planner = "RRT";
  options.time_limit = 0.2;
  const SpaceTimePlan plan = plan_space_time(r.robots[1], r.around, options);
  EXPECT_FALSE(plan.found);
  EXPECT_FALSE(plan.raw_found);
  EXPECT_EQ(plan.path, nullptr);
  EXPECT_EQ(plan.timing, nullptr);
  EXPECT_NE(plan.reason.find("RRT found no solution within the time limit of 0.2 s"),
            std::string::npos)
      << plan.reason;
  EXPECT_GE(plan.planning_time, 0.2);
}

TEST(SpaceTimePlannerTest, ImpossibleBoundsAndBadOptionsAreReported) {
  const Room r = make_room(true);
  SpaceTimePlanOptions options = room_options();
  options.time_bound = 5.0;  // 10 m at 1 m/s takes at least 10 s
  const SpaceTimePlan plan = plan_space_time(r.robots[1], r.around, options);
  EXPECT_FALSE(plan.found);
  EXPECT_EQ(plan.reason,
            "the time bound 5 s is earlier than the earliest possible arrival 10 s");
  options = room_options();
  options.planner = "Dijkstra";
  try {
    plan_space_time(r.robots[1], r.around, options);
    FAIL() << "no InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(),
                 "space-time planner: unknown planner 'Dijkstra' (known: RRTConnect, RRT, "
                 "RRTstar, KPIECE1, SST, EST)");
  }
  options = room_options();
  options.time_limit = 0.0;
  EXPECT_THROW(plan_space_time(r.robots[1], r.around, options), InvalidInput);
}

TEST(SpaceTimePlannerTest, SameSeedSameResultOtherSeedOtherResult) {
  const Room r = make_room(true);
  SpaceTimePlanOptions options = room_options();
  options.planner = "RRT";
  options.time_limit = 20.0;
  options.restart_after = 20.0;  // no restart: a wall-clock cut would make the runs differ
  options.seed = 11;
  const SpaceTimePlan a = plan_space_time(r.robots[1], r.around, options);
  const SpaceTimePlan b = plan_space_time(r.robots[1], r.around, options);
  options.seed = 12;
  const SpaceTimePlan c = plan_space_time(r.robots[1], r.around, options);
  ASSERT_TRUE(a.raw_found && b.raw_found && c.raw_found) << a.reason << b.reason << c.reason;
  // The condition of reproducibility: the first round found its solution (no restart cut it).
  EXPECT_EQ(a.rounds, 1) << *a.time_to_first_solution;
  EXPECT_EQ(b.rounds, 1) << *b.time_to_first_solution;
  ASSERT_EQ(a.raw_waypoints.size(), b.raw_waypoints.size());
  for (std::size_t i = 0; i < a.raw_waypoints.size(); ++i) {
    EXPECT_EQ(a.raw_waypoints[i].x, b.raw_waypoints[i].x);
    EXPECT_EQ(a.raw_waypoints[i].y, b.raw_waypoints[i].y);
    EXPECT_EQ(a.raw_waypoints[i].t, b.raw_waypoints[i].t);
  }
  EXPECT_EQ(a.arrival_time, b.arrival_time);
  EXPECT_NE(a.raw_arrival_time, c.raw_arrival_time);
}

TEST(SpaceTimePlannerTest, EveryPlannerSolvesTheRoom) {
  const Room r = make_room(true);
  for (const std::string& name : space_time_planners()) {
    SpaceTimePlanOptions options = room_options();
    options.planner = name;
    options.time_limit = 10.0;
    options.seed = 1;
    const SpaceTimePlan plan = plan_space_time(r.robots[1], r.around, options);
    EXPECT_TRUE(plan.raw_found) << name << ": " << plan.reason;
    if (!plan.raw_found) continue;
    const paths::Trajectory raw = space_time_trajectory(plan.raw_waypoints, r.robots[1].heading);
    EXPECT_TRUE(dense_collision_free(r, raw, r.scenario.servo_period)) << name;
  }
}

// RRT with seed 1 in the room: the two anytime tests start from its first solution.
SpaceTimePlanOptions rrt_room_options() {
  SpaceTimePlanOptions options = room_options();
  options.planner = "RRT";
  options.seed = 1;
  options.time_limit = 10.0;  // a bound: the first run ends at its first solution
  return options;
}

TEST(SpaceTimePlannerTest, AnytimeLowersTheArrivalUntilItMatchesTheTarget) {
  const Room r = make_room(true);
  SpaceTimePlanOptions options = rrt_room_options();
  const SpaceTimePlan first = plan_space_time(r.robots[1], r.around, options);
  ASSERT_TRUE(first.raw_found);
  options.anytime = true;
  options.target_arrival = 0.8 * first.raw_arrival_time + 0.2 * first.earliest_arrival;
  const SpaceTimePlan any = plan_space_time(r.robots[1], r.around, options);
  ASSERT_TRUE(any.raw_found) << any.reason;
  ASSERT_TRUE(any.time_to_match.has_value()) << any.raw_arrival_time;
  EXPECT_LE(any.raw_arrival_time, *options.target_arrival * 1.02);
  EXPECT_GE(any.rounds, 2);
  ASSERT_GE(any.solutions.size(), 2u);
  for (std::size_t i = 1; i < any.solutions.size(); ++i) {
    EXPECT_LT(any.solutions[i].arrival_time, any.solutions[i - 1].arrival_time);
    EXPECT_GE(any.solutions[i].found_after, any.solutions[i - 1].found_after);
  }
  EXPECT_DOUBLE_EQ(*any.time_to_match, any.solutions.back().found_after);
  EXPECT_DOUBLE_EQ(*any.time_to_first_solution, any.solutions.front().found_after);
}

TEST(SpaceTimePlannerTest, MatchRetimedJudgesTheExecutableArrivalNotTheRawOne) {
  // A raw OMPL arrival and the robot's re-timed one differ both ways: the raw solution may wait
  // where the shortcut path need not, and it has no acceleration limit. With match_retimed the
  // match is judged on the re-timed, certified trajectory.
  const Room r = make_room(true);
  SpaceTimePlanOptions options = rrt_room_options();
  const SpaceTimePlan first = plan_space_time(r.robots[1], r.around, options);
  ASSERT_TRUE(first.found) << first.reason;
  ASSERT_TRUE(first.certificate.certified);
  // Starting and stopping at 1 m/s^2 costs the re-timed trajectory at least vmax / accel = 1 s
  // over the path at vmax (closed form of the trapezoid, the path being longer than 1 m).
  const double length = first.path->length();
  ASSERT_GT(length, 1.0);
  EXPECT_GE(first.arrival_time, length / 1.0 + 1.0 - 1e-9);
  // The premise: this first raw solution waits, its re-timed path does not need to.
  ASSERT_GT(first.raw_arrival_time, first.arrival_time * 1.02);

  options.anytime = true;
  options.target_arrival = first.arrival_time;  // what the first solution gives when re-timed
  options.match_retimed = true;
  const SpaceTimePlan exe = plan_space_time(r.robots[1], r.around, options);
  ASSERT_TRUE(exe.found) << exe.reason;
  ASSERT_EQ(exe.solutions.size(), 1u);  // matched at once
  EXPECT_DOUBLE_EQ(exe.solutions.front().arrival_time, first.raw_arrival_time);  // same seed
  ASSERT_TRUE(exe.solutions.front().retimed_arrival.has_value());
  EXPECT_DOUBLE_EQ(*exe.solutions.front().retimed_arrival, first.arrival_time);
  ASSERT_TRUE(exe.time_to_match.has_value());
  ASSERT_TRUE(exe.solutions.front().retimed_after.has_value());
  EXPECT_DOUBLE_EQ(*exe.time_to_match, *exe.solutions.front().retimed_after);
  EXPECT_GT(*exe.solutions.front().retimed_after, exe.solutions.front().found_after);
  EXPECT_TRUE(exe.certificate.certified);
  EXPECT_DOUBLE_EQ(exe.arrival_time, first.arrival_time);
  EXPECT_TRUE(dense_collision_free(r, paths::Trajectory(exe.path, exe.timing, r.robots[1].heading),
                                   r.scenario.servo_period));

  // The raw rule does not count that first solution: it plans on, lowering the raw arrival.
  SpaceTimePlanOptions raw_rule = options;
  raw_rule.match_retimed = false;
  raw_rule.time_limit = 2.0;
  const SpaceTimePlan raw = plan_space_time(r.robots[1], r.around, raw_rule);
  ASSERT_TRUE(raw.raw_found);
  EXPECT_GE(raw.solutions.size(), 2u);
  for (const SpaceTimeSolution& sol : raw.solutions) {
    EXPECT_FALSE(sol.retimed_arrival.has_value());
    EXPECT_FALSE(sol.retimed_after.has_value());
  }
  if (raw.time_to_match) {
    EXPECT_LE(raw.solutions.back().arrival_time, *options.target_arrival * 1.02);
  }
  // A target below what any solution reaches when re-timed is never matched, and the result is
  // the earliest certified re-timed solution.
  // Any path from (0, 0) to (10, 0) is at least 10 m long: no trajectory arrives before 11 s.
  options.target_arrival = 10.5;
  options.time_limit = 1.0;
  const SpaceTimePlan never = plan_space_time(r.robots[1], r.around, options);
  ASSERT_TRUE(never.found) << never.reason;
  EXPECT_FALSE(never.time_to_match.has_value());
  double earliest = std::numeric_limits<double>::infinity();
  for (const SpaceTimeSolution& sol : never.solutions) {
    if (sol.retimed_arrival) earliest = std::min(earliest, *sol.retimed_arrival);
  }
  EXPECT_TRUE(never.certificate.certified);
  EXPECT_DOUBLE_EQ(never.arrival_time, earliest);
}

TEST(SpaceTimeTrajectoryTest, PolylineAndPiecewiseLinearTimingByHand) {
  // (0,0) at t=1, (3,4) at t=6 (1 m/s), wait until t=8, (3,5) at t=9.
  const paths::Trajectory tr = space_time_trajectory(
      {{0, 0, 1}, {3, 4, 6}, {3, 4, 8}, {3, 4, 8}, {3, 5, 9}}, paths::Heading{}, 0.5);
  EXPECT_DOUBLE_EQ(tr.path()->length(), 6.0);
  EXPECT_DOUBLE_EQ(tr.timing()->start_time(), 1.0);
  EXPECT_DOUBLE_EQ(tr.timing()->arrival_time(), 9.0);
  EXPECT_LT((tr.position(0.0) - Vec3(0, 0, 0.5)).norm(), 1e-12);
  EXPECT_LT((tr.position(3.5) - Vec3(1.5, 2.0, 0.5)).norm(), 1e-12);
  EXPECT_LT((tr.position(7.0) - Vec3(3, 4, 0.5)).norm(), 1e-12);
  EXPECT_LT((tr.position(8.5) - Vec3(3, 4.5, 0.5)).norm(), 1e-12);
  EXPECT_LT((tr.position(20.0) - Vec3(3, 5, 0.5)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(tr.timing()->max_speed(), 1.0);
  EXPECT_NE(dynamic_cast<const PiecewiseLinearTiming*>(tr.timing().get()), nullptr);

  auto message = [](const std::vector<SpaceTimePoint>& pts) {
    try {
      space_time_trajectory(pts, paths::Heading{});
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("<no InvalidInput>");
  };
  EXPECT_EQ(message({{0, 0, 0}}), "space-time polyline: needs at least 2 points, got 1");
  EXPECT_EQ(message({{0, 0, 1}, {1, 0, 0.5}}),
            "space-time polyline: point 1 goes back in time (t = 0.5 s after 1 s)");
  EXPECT_EQ(message({{0, 0, 1}, {1, 0, 1}}),
            "space-time polyline: point 1 moves in zero time (t = 1 s)");
  EXPECT_EQ(message({{2, 2, 0}, {2, 2, 1}}),
            "space-time polyline: all points are at the same position (zero length)");
}

}  // namespace
}  // namespace collmap::analysis
