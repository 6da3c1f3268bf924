// SPDX-License-Identifier: MIT
#include <collmap/analysis/planning/plan.hpp>

#include <collmap/analysis/pair/surroundings.hpp>
#include <collmap/analysis/planning/space_time_planner.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include "../support/disc_scenarios.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace collmap::analysis {
namespace {

using test_support::line_robot;
using test_support::make_scenario;
using test_support::uniform;

// Independent check of a whole scenario: every pair of robots (and robot vs obstacle) at every
// tenth of a servo period from 0 to the latest arrival, by direct geometry (discs: axis distance
// and height ranges; other shapes: FCL overlap queries). Returns the first contact found, as
// "name/name at t", or "" when there is none.
std::string first_contact(const Scenario& scenario) {
  const std::vector<Robot> robots = make_robots(scenario);
  const std::vector<Obstacle> obstacles = make_obstacles(scenario);
  double t_end = 0.0;
  for (const Robot& r : robots) t_end = std::max(t_end, r.motion_timing()->arrival_time());
  const double h = scenario.servo_period / 10.0;
  const long n = static_cast<long>(std::ceil(t_end / h));
  for (std::size_t i = 0; i < robots.size(); ++i) {
    for (std::size_t j = i + 1; j < robots.size(); ++j) {
      const paths::Trajectory a = robots[i].trajectory();
      const paths::Trajectory b = robots[j].trajectory();
      shapes::ProximityQuery q(robots[i].body, robots[j].body);
      for (long k = 0; k <= n; ++k) {
        const double t = std::min(t_end, static_cast<double>(k) * h);
        bool hit = false;
        if (robots[i].disc && robots[j].disc) {
          const Vec3 p = a.position(t), r = b.position(t);
          const double d = std::hypot(p.x() - r.x(), p.y() - r.y());
          hit = d <= robots[i].disc->radius + robots[j].disc->radius &&
                r.z() <= p.z() + robots[i].disc->height && p.z() <= r.z() + robots[j].disc->height;
        } else {
          const paths::Pose pa = a.pose(t), pb = b.pose(t);
          hit = q.overlaps(shapes::placement(pa.position, pa.yaw),
                           shapes::placement(pb.position, pb.yaw));
        }
        if (hit) return robots[i].name + "/" + robots[j].name + " at " + std::to_string(t);
      }
    }
    for (const Obstacle& o : obstacles) {
      const paths::Trajectory a = robots[i].trajectory();
      shapes::ProximityQuery q(o.body, robots[i].body);
      for (long k = 0; k <= n; ++k) {
        const double t = std::min(t_end, static_cast<double>(k) * h);
        const paths::Pose pa = a.pose(t);
        if (q.overlaps(o.placement, shapes::placement(pa.position, pa.yaw))) {
          return robots[i].name + "/" + o.name + " at " + std::to_string(t);
        }
      }
    }
  }
  return "";
}

// Why a plan is not all certified, for failure messages.
std::string why_not(const Plan& plan) {
  std::string out;
  for (const PlannedRobot& r : plan.robots) {
    if (r.resolution.resolved) continue;
    out += r.name + ": " + r.resolution.reason + ";";
    for (const MethodOutcome& o : r.resolution.outcomes) out += std::string(" [") + to_string(o.method) + ": " + o.reason + "]";
    out += "\n";
  }
  for (const std::string& f : plan.certificate.failures) out += "pair " + f + " not certified\n";
  return out;
}

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double u = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + u * ab - p).norm();
}

// n disc robots crossing a 6 m square in random directions, all near its centre at about the
// same time (many conflicts). No robot waits or parks on another's path (its start and end are
// clear of every other path), so that a delay alone can always resolve it.
Scenario crowded(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<RobotSpec> robots;
  std::vector<std::pair<Vec2, Vec2>> lines;
  std::vector<double> radii;
  while (robots.size() < n) {
    const std::size_t i = robots.size();
    const double a = uniform(rng, 0.0, 2.0 * test_support::kPi);
    const Vec2 c(uniform(rng, -0.5, 0.5), uniform(rng, -0.5, 0.5));
    const Vec2 u(std::cos(a), std::sin(a));
    const double radius = uniform(rng, 0.15, 0.3);
    const Vec2 from = c - (3.0 + 0.4 * static_cast<double>(i)) * u, to = c + 4.0 * u;
    const double vmax = uniform(rng, 0.8, 1.5), accel = uniform(rng, 0.5, 1.0);
    const double delay = uniform(rng, 0.0, 1.0);
    bool clear = true;
    for (std::size_t j = 0; j < lines.size(); ++j) {
      const double gap = radius + radii[j] + 0.05;
      clear = clear && segment_distance(from, lines[j].first, lines[j].second) > gap &&
              segment_distance(to, lines[j].first, lines[j].second) > gap &&
              segment_distance(lines[j].first, from, to) > gap &&
              segment_distance(lines[j].second, from, to) > gap;
    }
    if (!clear) continue;
    lines.emplace_back(from, to);
    radii.push_back(radius);
    robots.push_back(line_robot("r" + std::to_string(i + 1), radius, from, to, vmax, accel, delay));
  }
  return make_scenario(std::move(robots), 0.01);
}

TEST(PlanTest, CrowdedScenariosAreResolvedAndFreeByAnIndependentCheck) {
  for (std::size_t n : {3u, 5u, 8u, 10u}) {
    for (unsigned seed : {1u, 2u}) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", seed " + std::to_string(seed));
      const Scenario s = crowded(n, seed);
      ASSERT_FALSE(first_contact(s).empty()) << "the test scenario should have conflicts";
      const Plan plan = plan_scenario(s);
      EXPECT_TRUE(plan.certificate.all_certified) << why_not(plan);
      for (const PlannedRobot& r : plan.robots) {
        EXPECT_TRUE(r.resolution.resolved) << r.name << ": " << r.resolution.reason;
      }
      // The resolved scenario as written, read back: a valid scenario and free of contacts.
      const Scenario again = parse_scenario(format_scenario(plan.resolved), "resolved.yaml");
      EXPECT_EQ(first_contact(again), "");
      // Every robot still ends where its (possibly translated) path ends.
      const std::vector<Robot> robots = make_robots(again);
      for (std::size_t i = 0; i < robots.size(); ++i) {
        const Vec3 end = robots[i].trajectory().position(1e6);
        const Vec3 goal = plan.robots[i].resolution.path->point(1.0);
        EXPECT_LT((end - goal).norm(), 1e-9) << robots[i].name;
      }
    }
  }
}

TEST(PlanTest, EveryPolicyGivesItsMethodAndAnIndependentlyFreeResult) {
  const Scenario base = crowded(6, 7);
  for (Policy p : {Policy::Auto, Policy::Delay, Policy::Speed, Policy::Translate, Policy::Optimal}) {
    SCOPED_TRACE(to_string(p));
    Scenario s = base;
    for (RobotSpec& r : s.robots) r.policy = p;
    const Plan plan = plan_scenario(s);
    ASSERT_TRUE(plan.certificate.all_certified) << why_not(plan);
    std::size_t changed = 0;
    for (const PlannedRobot& r : plan.robots) {
      ASSERT_TRUE(r.resolution.method.has_value()) << r.name;
      const Method m = *r.resolution.method;
      if (m == Method::None) continue;
      ++changed;
      if (p == Policy::Delay) {
        EXPECT_EQ(m, Method::Delay);
      } else if (p == Policy::Speed) {
        EXPECT_EQ(m, Method::SpeedReduction);
      } else if (p == Policy::Translate) {
        EXPECT_TRUE(m >= Method::TranslationCase1 && m <= Method::TranslationCase4) << m;
      } else if (p == Policy::Optimal) {
        EXPECT_EQ(m, Method::OptimalTranslation);
      } else {
        // Least cost among the accepted outcomes.
        for (const MethodOutcome& o : r.resolution.outcomes) {
          if (o.accepted) {
            EXPECT_LE(r.resolution.cost, o.cost + 1e-12) << o.method;
          }
        }
      }
    }
    EXPECT_GE(changed, 2u);
    EXPECT_EQ(first_contact(parse_scenario(format_scenario(plan.resolved), "r.yaml")), "");
  }
}

// r3 crosses r1's path and, a little later, r2's: the delay that lets r1 pass puts r3 into r2,
// so r3 must be resolved against both at once.
Scenario two_at_once() {
  std::vector<RobotSpec> robots;
  robots.push_back(line_robot("r1", 0.3, Vec2(2.0, -3.0), Vec2(2.0, 4.0), 1.0, 1.0, 0.0));
  robots.push_back(line_robot("r2", 0.3, Vec2(4.0, -4.0), Vec2(4.0, 5.0), 1.0, 1.0, 1.9));
  robots.push_back(line_robot("r3", 0.3, Vec2(-1.0, 0.0), Vec2(7.0, 0.0), 1.0, 1.0, 0.0));
  Scenario s = make_scenario(std::move(robots), 0.01);
  s.robots[2].policy = Policy::Delay;
  return s;
}

TEST(PlanTest, ALowRobotAvoidsTwoHigherRobotsAtOnce) {
  const Scenario s = two_at_once();
  const Plan plan = plan_scenario(s);
  const Resolution& r3 = plan.robots[2].resolution;
  ASSERT_TRUE(r3.resolved) << r3.reason;
  EXPECT_EQ(r3.method, Method::Delay);
  EXPECT_EQ(plan.robots[2].avoided, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(first_contact(plan.resolved), "");
  // Against r1 alone its delay is smaller and meets r2: both had to be in the one map.
  Scenario only_r1 = s;
  only_r1.robots.erase(only_r1.robots.begin() + 1);
  const Plan alone = plan_scenario(only_r1);
  ASSERT_TRUE(alone.robots[1].resolution.resolved);
  EXPECT_LT(alone.robots[1].resolution.delay, r3.delay);
  Scenario mixed = s;
  mixed.robots[2] = alone.resolved.robots[1];
  EXPECT_NE(first_contact(mixed), "");
}

TEST(PlanTest, LimitsRejectMethodsWithReasons) {
  Scenario s = two_at_once();
  s.robots[2].limits.max_delay = 0.5;
  s.robots[2].limits.max_translation = 0.0;
  s.robots[2].policy = Policy::Auto;
  const Plan plan = plan_scenario(s);
  const Resolution& r3 = plan.robots[2].resolution;
  EXPECT_FALSE(r3.resolved);
  EXPECT_FALSE(plan.certificate.all_certified);
  EXPECT_EQ(r3.reason, "no method was accepted");
  ASSERT_FALSE(r3.outcomes.empty());
  for (const MethodOutcome& o : r3.outcomes) EXPECT_FALSE(o.accepted) << o.method;
  EXPECT_EQ(r3.outcomes.front().method, Method::Delay);
  EXPECT_NE(r3.outcomes.front().reason.find("0.5"), std::string::npos) << r3.outcomes.front().reason;
  EXPECT_EQ(r3.outcomes.back().method, Method::SpaceTimePlan);
  EXPECT_EQ(r3.outcomes.back().reason, "no fallback planner configured");
}

TEST(PlanTest, TranslationsThatLeaveTheWorkspaceAreRejected) {
  Scenario s = two_at_once();
  s.robots[2].policy = Policy::Translate;
  WorkspaceSpec w;
  w.min = Vec2(-2.0, -4.35);  // holds every robot's start (r2's disc reaches y = -4.3)
  w.max = Vec2(8.0, 0.35);    // r3's disc (0.3 m) has 5 cm of room in +y
  s.workspace = w;
  const Plan plan = plan_scenario(s);
  for (const MethodOutcome& o : plan.robots[2].resolution.outcomes) {
    if (o.accepted) {
      // Only translations that keep r3's footprint inside are accepted.
      const Robot r = make_robots(plan.resolved)[2];
      EXPECT_FALSE(workspace_violation(r, *r.path, w).has_value());
    } else if (o.reason.find("workspace") != std::string::npos) {
      EXPECT_NE(o.reason.find("leaves the workspace"), std::string::npos);
    }
  }
  bool some_rejected_by_workspace = false;
  for (const MethodOutcome& o : plan.robots[2].resolution.outcomes) {
    some_rejected_by_workspace =
        some_rejected_by_workspace || o.reason.find("leaves the workspace") != std::string::npos;
  }
  EXPECT_TRUE(some_rejected_by_workspace);
}

TEST(PlanTest, MixedShapesAndObstaclesAreResolvedAndFree) {
  Scenario s = crowded(3, 11);
  s.robots[1].shape = ShapeSpec{};
  s.robots[1].shape.type = ShapeSpec::Type::Box;
  s.robots[1].shape.size = Vec3(0.5, 0.3, 1.0);
  s.robots[2].shape = ShapeSpec{};
  s.robots[2].shape.type = ShapeSpec::Type::Polygon;
  s.robots[2].shape.points = {Vec2(-0.2, -0.2), Vec2(0.3, -0.1), Vec2(0.2, 0.2), Vec2(-0.2, 0.15)};
  ObstacleSpec o;
  o.name = "pillar";
  o.shape.type = ShapeSpec::Type::Cylinder;
  o.shape.radius = 0.2;
  o.shape.height = 2.0;
  o.position = Vec3(0.0, 3.0, 0.0);
  s.obstacles.push_back(o);
  const Plan plan = plan_scenario(s);
  EXPECT_TRUE(plan.certificate.all_certified);
  for (const PlannedRobot& r : plan.robots) EXPECT_TRUE(r.resolution.resolved) << r.resolution.reason;
  EXPECT_EQ(first_contact(parse_scenario(format_scenario(plan.resolved), "r.yaml")), "");
}

TEST(MultiRobotTest, RegionAmongIsTheUnionOfThePairRegions) {
  const Scenario s = crowded(4, 3);
  const std::vector<Robot> robots = make_robots(s);
  const TimeGrid grid = scenario_grid(s, robots);
  Surroundings around{{&robots[0], &robots[1], &robots[2]}, nullptr, std::nullopt};
  const CollisionRegion all = region_among(robots[3], *robots[3].path, around, grid);
  std::mt19937 rng(5);
  for (std::size_t k = 0; k < grid.size(); k += 7) {
    for (int trial = 0; trial < 20; ++trial) {
      const double sl = uniform(rng, 0.0, robots[3].path->length());
      bool in_any = false;
      for (std::size_t h = 0; h < 3; ++h) {
        const Vec3 p = robots[h].trajectory().position(grid.time(k));
        const Vec3 q = robots[3].path->point_at(sl);
        in_any = in_any || std::hypot(p.x() - q.x(), p.y() - q.y()) <=
                               robots[h].disc->radius + robots[3].disc->radius;
      }
      EXPECT_EQ(all.at(k).contains(sl), in_any) << "t = " << grid.time(k) << ", s = " << sl;
    }
  }
}

}  // namespace
}  // namespace collmap::analysis

namespace collmap::analysis {
namespace {

TEST(ChooseAvoidanceTest, PaperPairTakesTheCheapestCertifiedMethodWithinItsLimits) {
  Scenario s = read_scenario(COLLMAP_DATA_DIR "/scenarios/paper_table1.yaml");
  {
    const ScenarioAnalysis a = analyze_scenario(s);
    const ChosenAvoidance& c = a.pairs[0].chosen;
    // Costs: minimal delay 0.71 s; optimal translation 0.566 m / 1.5 m/s = 0.377 s.
    EXPECT_EQ(c.method, Method::OptimalTranslation);
    ASSERT_EQ(c.outcomes.size(), 7u);
    for (const MethodOutcome& o : c.outcomes) {
      if (o.accepted) {
        EXPECT_LE(c.cost, o.cost) << o.method;
      }
    }
    EXPECT_NEAR(c.cost, a.pairs[0].optimal.certified_vector->norm() / 1.5, 1e-12);
  }
  s.robots[1].limits.max_translation = 0.5;  // every translation needs more
  {
    const ScenarioAnalysis a = analyze_scenario(s);
    EXPECT_EQ(a.pairs[0].chosen.method, Method::Delay);
    for (const MethodOutcome& o : a.pairs[0].chosen.outcomes) {
      if (o.method >= Method::TranslationCase1 && o.method <= Method::OptimalTranslation) {
        EXPECT_FALSE(o.accepted) << to_string(o.method);
        EXPECT_EQ(o.reason, "no collision-free translation up to 0.5 m");
      }
    }
  }
  s.robots[1].limits.max_delay = 0.5;  // and the delay needs 0.71 s
  {
    const ScenarioAnalysis a = analyze_scenario(s);
    const ChosenAvoidance& c = a.pairs[0].chosen;
    EXPECT_FALSE(c.method.has_value());
    EXPECT_EQ(c.reason, "no collision-map method was accepted");
    EXPECT_FALSE(c.outcomes[0].accepted);
  }
  s.robots[1].limits = LimitsSpec{};
  s.robots[1].policy = Policy::Delay;
  EXPECT_EQ(analyze_scenario(s).pairs[0].chosen.method, Method::Delay);
}

}  // namespace
}  // namespace collmap::analysis

namespace collmap::analysis {
namespace {

TEST(PlanTest, TheSpaceTimeFallbackResolvesTheCorridorAndIsIndependentlyFree) {
  const Scenario s = read_scenario(COLLMAP_DATA_DIR "/scenarios/corridor_bay.yaml");
  ASSERT_NE(first_contact(s), "");
  PlanOptions options;
  options.fallback = space_time_fallback();
  const Plan plan = plan_scenario(s, options);
  const Resolution& l = plan.robots[1].resolution;
  ASSERT_TRUE(l.resolved) << why_not(plan);
  EXPECT_EQ(l.method, Method::SpaceTimePlan);
  // Every collision-map method was tried first and rejected with its reason.
  ASSERT_EQ(l.outcomes.size(), 8u);
  for (std::size_t i = 0; i + 1 < l.outcomes.size(); ++i) {
    EXPECT_FALSE(l.outcomes[i].accepted) << l.outcomes[i].method;
    EXPECT_FALSE(l.outcomes[i].reason.empty());
  }
  EXPECT_TRUE(plan.certificate.all_certified);
  // The resolved file (a polyline, re-timed by the speed reduction) read back is free by the
  // dense check,
  // stays in the workspace and ends at the goal.
  const Scenario again = parse_scenario(format_scenario(plan.resolved), "resolved.yaml");
  EXPECT_EQ(again.robots[1].path.type, PathSpec::Type::Polyline);
  EXPECT_EQ(first_contact(again), "");
  const Robot r = make_robots(again)[1];
  EXPECT_FALSE(workspace_violation(r, *r.path, *again.workspace).has_value());
  EXPECT_LT((r.trajectory().position(1e6) - Vec3(10, 0, 0)).norm(), 1e-9);
  // analyze chooses the same fallback for the pair.
  const ScenarioAnalysis a = analyze_scenario(s, {}, space_time_fallback());
  EXPECT_EQ(a.pairs[0].chosen.method, Method::SpaceTimePlan);
  ASSERT_TRUE(a.pairs[0].chosen.certificate);
  EXPECT_TRUE(a.pairs[0].chosen.certificate->certified);
}

}  // namespace
}  // namespace collmap::analysis
