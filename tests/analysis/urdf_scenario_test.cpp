// SPDX-License-Identifier: MIT
// A URDF robot (a composite body) through the analysis: the shipped Burger scenario against
// direct overlap queries at every servo sample, static boxes just inside and just outside its
// footprint, and its collision area against direct queries.
#include <collmap/analysis/areas/collision_area.hpp>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/regions/general_region.hpp>
#include <collmap/core/velocity_profile.hpp>
#include <collmap/paths/path_factory.hpp>
#include <collmap/paths/translated_path.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace collmap::analysis {
namespace {

std::string scenario_file(const std::string& name) {
  return std::string(COLLMAP_DATA_DIR) + "/scenarios/" + name;
}

shapes::Placement at(const paths::Trajectory& trajectory, double t) {
  const paths::Pose p = trajectory.pose(t);
  return shapes::placement(p.position, p.yaw);
}

// Whether the bodies overlap at some servo sample t_k = k dt until both rest (direct queries).
bool overlap_at_some_sample(const shapes::Body& high_body, const paths::Trajectory& high,
                            const shapes::Body& low_body, const paths::Trajectory& low,
                            double dt) {
  shapes::ProximityQuery query(high_body, low_body);
  const double t_end = std::max(high.timing()->arrival_time(), low.timing()->arrival_time());
  const auto n = static_cast<std::size_t>(std::ceil(t_end / dt - 1e-9));
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (query.overlaps(at(high, t), at(low, t))) return true;
  }
  return false;
}

TEST(UrdfScenarioTest, BurgerCrossingAgreesWithDirectQueries) {
  const Scenario sc = read_scenario(scenario_file("burger_urdf_crossing.yaml"));
  const std::vector<Robot> robots = make_robots(sc);
  ASSERT_EQ(robots[1].body.type(), ShapeSpec::Type::Urdf);
  ASSERT_EQ(robots[1].body.part_count(), 5U);
  const ScenarioAnalysis a = analyze_scenario(sc);
  ASSERT_EQ(a.pairs.size(), 1U);
  const PairAnalysis& p = a.pairs[0];
  const Robot& h = robots[0];
  const Robot& l = robots[1];
  const paths::Trajectory th = h.trajectory(), tl = l.trajectory();
  const double dt = sc.servo_period;
  EXPECT_TRUE(p.collides);
  EXPECT_TRUE(overlap_at_some_sample(h.body, th, l.body, tl, dt));
  // The minimal delay is free at every sample; one period less is not.
  ASSERT_TRUE(p.delay.minimal.has_value()) << p.delay.reason;
  const double m = *p.delay.minimal;
  auto delayed = [&](double d) {
    return tl.with_timing(std::make_shared<VelocityProfile>(l.profile->delayed(d)));
  };
  EXPECT_FALSE(overlap_at_some_sample(h.body, th, l.body, delayed(m), dt)) << m;
  ASSERT_GE(m, dt);
  EXPECT_TRUE(overlap_at_some_sample(h.body, th, l.body, delayed(m - dt), dt)) << m - dt;
}

TEST(UrdfScenarioTest, StaticBoxJustInsideOrOutsideTheBurgersSideCollidesOrNot) {
  const Scenario sc = read_scenario(scenario_file("burger_urdf_crossing.yaml"));
  const std::vector<Robot> robots = make_robots(sc);
  const shapes::Body& burger = robots[1].body;
  // Driving along x with a fixed heading: its side is the wheels' rim, y_max from the URDF:
  // 0.08 + 0.009 sin 1.57 + 0.033 cos 1.57.
  const double y_max = 0.08 + 0.009 * std::sin(1.57) + 0.033 * std::cos(1.57);
  ShapeSpec box;
  box.type = ShapeSpec::Type::Box;
  box.size = Vec3(0.2, 0.02, 0.1);
  const shapes::Body crate = shapes::Body::from_spec(box);
  PathSpec line;
  line.type = PathSpec::Type::Line;
  line.points = {Vec3(-1.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0)};
  const paths::PathPtr path = paths::make_path(line);
  const PathBody low{path.get(), paths::Heading{}, &burger};
  GeneralRegionOptions options;
  options.tolerance = 1e-6;
  for (const double gap : {-1e-4, 1e-4}) {
    const shapes::Placement where = shapes::placement(Vec3(0.3, y_max + 0.01 + gap, 0.0), 0.0);
    const IntervalSet hit = static_overlap(crate, where, low, options);
    EXPECT_EQ(hit.empty(), gap > 0.0) << gap;
    if (!hit.empty()) {
      // Around s = 1.3 (the crate at x = 0.3, the wheel at the robot's x = 0): a short stretch,
      // the wheel's chord at that depth plus the crate's length.
      EXPECT_GT(hit.min(), 1.0) << gap;
      EXPECT_LT(hit.max(), 1.6) << gap;
    }
  }
}

TEST(UrdfScenarioTest, CollisionAreaHoldsEveryCollidingTranslationAndNoFreeOne) {
  const Scenario sc = read_scenario(scenario_file("burger_urdf_crossing.yaml"));
  const std::vector<Robot> robots = make_robots(sc);
  const Robot& h = robots[0];
  const Robot& l = robots[1];
  const TimeGrid grid = scenario_grid(sc, robots);
  AreaOptions options;
  options.area_tolerance = 1e-3;
  options.free_areas = false;
  const CollisionArea area = compute_collision_area(h, l, grid, options);
  ASSERT_EQ(area.status, AreaStatus::Computed) << area.reason;
  ASSERT_FALSE(area.collision.empty());
  EXPECT_TRUE(area.contains(Vec2::Zero()));  // the pair collides untranslated
  const paths::Trajectory th = h.trajectory(), tl = l.trajectory();
  // A coarser grid of the direct check keeps this test short: a delta that overlaps at a
  // sample of it is in A; one outside A is free there too.
  const double dt = 0.05;
  std::mt19937 rng(1921);
  std::uniform_real_distribution<double> d(-0.8, 0.8);
  int in = 0, out = 0;
  for (int k = 0; k < 60; ++k) {
    const Vec2 delta(d(rng), d(rng));
    const paths::Trajectory moved =
        tl.with_path(paths::translate(l.path, Vec3(delta.x(), delta.y(), 0.0)));
    const bool hits = overlap_at_some_sample(h.body, th, l.body, moved, dt);
    if (hits) {
      EXPECT_TRUE(area.contains(delta)) << delta.transpose();
      ++in;
    }
    if (!area.contains(delta)) {
      EXPECT_FALSE(hits) << delta.transpose();
      ++out;
    }
  }
  EXPECT_GT(in, 5);
  EXPECT_GT(out, 5);
}

}  // namespace
}  // namespace collmap::analysis
