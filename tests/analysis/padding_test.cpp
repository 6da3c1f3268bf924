// SPDX-License-Identifier: MIT
// A required clearance (the sum of two bodies' paddings) honoured by the regions, the answers and
// the areas, against closed forms and independent distances.
#include <collmap/analysis/areas/collision_area.hpp>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/regions/general_region.hpp>
#include <collmap/core/scenario.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include "support/prism_distance.hpp"
#include "support/prism_oracle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace collmap::analysis {
namespace {

using test_support::placed;
using test_support::prism_distance;
using test_support::prism_of;

std::string two_bodies(const std::string& top, const std::string& shape1,
                       const std::string& extra1, const std::string& shape2,
                       const std::string& extra2) {
  return "collmap: 1\nservo_period: 0.05\n" + top +
         "robots:\n"
         "  - name: r1\n"
         "    shape: " + shape1 + "\n"
         "    path: {type: line, points: [[0, 0], [4, 0]]}\n"
         "    profile: {vmax: 1, accel: 0.5}\n" + extra1 +
         "  - name: r2\n"
         "    shape: " + shape2 + "\n"
         "    path: {type: line, points: [[2, -2], [2.3, 2]]}\n"
         "    profile: {vmax: 1, accel: 0.5}\n" + extra2;
}

// A disc pair with paddings p1, p2 answers as the discs of radii r1 + p1, r2 + p2 (closed form),
// and its certificates' margins are those discs' clearances.
TEST(PaddingTest, DiscPairMatchesDiscsGrownByThePaddings) {
  const Scenario padded = parse_scenario(
      two_bodies("padding: 0.05\n", "{type: disc, radius: 0.25}", "",
                 "{type: disc, radius: 0.2}", "    padding: 0.125\n"),
      "padded.yaml");
  const Scenario grown = parse_scenario(
      two_bodies("", "{type: disc, radius: 0.3}", "", "{type: disc, radius: 0.325}", ""),
      "grown.yaml");
  const ScenarioAnalysis a = analyze_scenario(padded);
  const ScenarioAnalysis b = analyze_scenario(grown);
  const PairAnalysis& p = a.pairs.at(0);
  const PairAnalysis& q = b.pairs.at(0);
  EXPECT_DOUBLE_EQ(p.required_clearance, 0.175);
  EXPECT_DOUBLE_EQ(q.required_clearance, 0.0);
  EXPECT_TRUE(p.closed_form);
  ASSERT_TRUE(p.collides);
  ASSERT_EQ(p.collides, q.collides);
  ASSERT_EQ(p.region.size(), q.region.size());
  for (std::size_t k = 0; k < p.region.size(); ++k) {
    const auto& x = p.region.at(k).intervals();
    const auto& y = q.region.at(k).intervals();
    ASSERT_EQ(x.size(), y.size()) << "sample " << k;
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_NEAR(x[i].lo, y[i].lo, 1e-12);
      EXPECT_NEAR(x[i].hi, y[i].hi, 1e-12);
    }
  }
  EXPECT_DOUBLE_EQ(p.delay.paper, q.delay.paper);
  ASSERT_TRUE(p.delay.minimal && q.delay.minimal);
  EXPECT_DOUBLE_EQ(*p.delay.minimal, *q.delay.minimal);
  EXPECT_NEAR(p.speed_reduction.arrival_time, q.speed_reduction.arrival_time, 1e-9);
  for (std::size_t c = 0; c < 4; ++c) {
    const TranslationAvoidance& s = p.translations[c];
    const TranslationAvoidance& t = q.translations[c];
    EXPECT_NEAR(s.paper_distance, t.paper_distance, 1e-9);
    ASSERT_EQ(s.exact_distance.has_value(), t.exact_distance.has_value());
    if (s.exact_distance) {
      EXPECT_NEAR(*s.exact_distance, *t.exact_distance, 1e-9);
    }
    ASSERT_EQ(s.certified_distance.has_value(), t.certified_distance.has_value());
    if (s.certified_distance) {
      EXPECT_NEAR(*s.certified_distance, *t.certified_distance, 1e-9);
    }
  }
  ASSERT_TRUE(p.optimal.found && q.optimal.found);
  EXPECT_NEAR((p.optimal.vector - q.optimal.vector).norm(), 0.0, 1e-9);
  ASSERT_TRUE(p.optimal.certificate && q.optimal.certificate);
  EXPECT_EQ(p.optimal.certificate->certified, q.optimal.certificate->certified);
  EXPECT_NEAR(p.optimal.certificate->min_clearance, q.optimal.certificate->min_clearance, 1e-9);
  // The distance achieved by the certified optimum: its margin plus the clearance required.
  ASSERT_TRUE(p.optimal.certified_vector && q.optimal.certified_vector);
  EXPECT_NEAR((*p.optimal.certified_vector - *q.optimal.certified_vector).norm(), 0.0, 1e-9);
}

// The low body at s of a line path, fixed heading 0.
Vec3 on_line(const paths::Path& path, double s) { return path.point(s / path.length()); }

// Boxes and polygons: at every sample, every s whose separating-axis distance is below the
// required clearance lies in the region, and every s clearly above it does not.
TEST(PaddingTest, BoxAndPolygonRegionsMatchSeparatingAxisDistances) {
  const std::vector<std::pair<std::string, std::string>> shapes = {
      {"{type: box, size: [0.6, 0.3, 1]}", "{type: box, size: [0.2, 0.5, 1]}"},
      {"{type: polygon, points: [[-0.3, -0.2], [0.3, -0.1], [0.1, 0.3]]}",
       "{type: box, size: [0.3, 0.3, 1]}"},
      {"{type: disc, radius: 0.2}", "{type: polygon, points: [[0, 0], [0.4, 0], [0, 0.4]]}"}};
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> pad(0.0, 0.15);
  for (const auto& [a, b] : shapes) {
    const double p1 = pad(rng), p2 = pad(rng);
    const Scenario s = parse_scenario(
        two_bodies("", a, "    padding: " + std::to_string(p1) + "\n", b,
                   "    padding: " + std::to_string(p2) + "\n"),
        "boxes.yaml");
    const std::vector<Robot> robots = make_robots(s);
    const TimeGrid grid = scenario_grid(s, robots);
    const double required = robots[0].body.padding() + robots[1].body.padding();
    const PathBody low{robots[1].path.get(), robots[1].heading, &robots[1].body};
    const CollisionRegion region =
        build_general_region(robots[0].trajectory(), robots[0].body, low, grid);
    const test_support::Prism ph = *prism_of(s.robots[0].shape);
    const test_support::Prism pl = *prism_of(s.robots[1].shape);
    const paths::Trajectory th = robots[0].trajectory();
    long inside = 0, violations = 0;
    const double length = robots[1].path->length();
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const test_support::Prism h = placed(ph, th.position(grid.time(k)), 0.0);
      for (double x = 0.0; x <= length; x += 1e-3) {
        const double d = prism_distance(h, placed(pl, on_line(*robots[1].path, x), 0.0));
        const bool in = region.at(k).contains(x);
        if (d < required - 1e-5 && !in) ++violations;
        if (d > required + 1e-5 && in) ++violations;
        inside += in ? 1 : 0;
      }
    }
    EXPECT_GT(inside, 0) << a << " / " << b;
    EXPECT_EQ(violations, 0) << a << " / " << b << ", required " << required;
  }
}

// Two meshes, each padded by 5 cm: the region against the meshes' exact FCL distances, densely
// sampled.
TEST(PaddingTest, MeshRegionMatchesDenseFclDistances) {
  const std::string mesh =
      "{type: mesh, file: " COLLMAP_SOURCE_DIR "/data/meshes/jackal_base.stl, "
      "offset: [0, 0, -0.0655], rpy_deg: [90, 0, 90]}";
  const Scenario s = parse_scenario(two_bodies("padding: 0.05\n", mesh, "", mesh, ""), "m.yaml");
  const std::vector<Robot> robots = make_robots(s);
  const TimeGrid grid = scenario_grid(s, robots);
  const PathBody low{robots[1].path.get(), robots[1].heading, &robots[1].body};
  const CollisionRegion region =
      build_general_region(robots[0].trajectory(), robots[0].body, low, grid);
  const double required = robots[0].body.padding() + robots[1].body.padding();
  ASSERT_DOUBLE_EQ(required, 0.1);
  // The oracle: the real (unpadded) bodies' exact distance.
  shapes::ProximityQuery exact(robots[0].body.padded(0.0), robots[1].body.padded(0.0));
  const paths::Trajectory th = robots[0].trajectory();
  const double length = robots[1].path->length();
  long inside = 0, checked = 0, violations = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (region.at(k).empty() && k % 8 != 0) continue;
    const paths::Pose ph = th.pose(grid.time(k));
    const shapes::Placement high = shapes::placement(ph.position, ph.yaw);
    for (double x = 0.0; x <= length; x += 5e-3) {
      const shapes::Placement pl = shapes::placement(on_line(*robots[1].path, x), 0.0);
      const bool in = region.at(k).contains(x);
      // Only near the contact does the exact distance need computing.
      if (exact.hull_clearance(high, pl) > required + 0.05) {
        if (in) ++violations;
        continue;
      }
      const double d = exact.clearance(high, pl);
      ++checked;
      if ((d < required - 1e-5 && !in) || (d > required + 1e-5 && in)) {
        if (++violations <= 5) {
          ADD_FAILURE() << "sample " << k << ", s = " << x << ": distance " << d
                        << (in ? " in" : " not in") << " the region";
        }
      }
      inside += in ? 1 : 0;
    }
  }
  EXPECT_GT(inside, 0);
  EXPECT_GT(checked, inside);
  EXPECT_EQ(violations, 0);
}

// Areas with padding contain every translation under which the bodies come closer than the
// required clearance at a sample, and no translation clearly farther than the tolerance.
TEST(PaddingTest, AreasContainEveryConflictingTranslationAndLieWithinTheTolerance) {
  const Scenario s = parse_scenario(
      two_bodies("padding: 0.04\n", "{type: box, size: [0.6, 0.3, 1]}", "",
                 "{type: polygon, points: [[-0.2, -0.2], [0.2, -0.1], [0.0, 0.25]]}",
                 "    padding: 0.07\n"),
      "areas.yaml");
  const std::vector<Robot> robots = make_robots(s);
  const TimeGrid grid = scenario_grid(s, robots);
  AreaOptions options;
  options.area_tolerance = 1e-3;
  options.free_areas = false;
  const CollisionArea area = compute_collision_area(robots[0], robots[1], grid, options);
  ASSERT_EQ(area.status, AreaStatus::Computed);
  const double required = 0.11;
  const test_support::Prism ph = *prism_of(s.robots[0].shape);
  const test_support::Prism pl = *prism_of(s.robots[1].shape);
  const paths::Trajectory th = robots[0].trajectory(), tl = robots[1].trajectory();
  std::vector<test_support::Prism> highs, lows;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    highs.push_back(placed(ph, th.position(grid.time(k)), 0.0));
    lows.push_back(placed(pl, tl.position(grid.time(k)), 0.0));
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  long conflicting = 0, violations = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec2 delta(u(rng), u(rng));
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < highs.size(); ++k) {
      test_support::Prism moved = lows[k];
      for (Vec2& v : moved.outline) v += delta;
      moved.centre += delta;
      d = std::min(d, prism_distance(highs[k], moved));
    }
    const bool in = area.contains(delta);
    if (d < required && !in) ++violations;
    if (d > required + options.area_tolerance && in) ++violations;
    conflicting += d < required ? 1 : 0;
  }
  EXPECT_GT(conflicting, 100);
  EXPECT_EQ(violations, 0);
}

// The proximity query answers for the padded pair: its overlap test is "distance below the sum of
// the paddings", its distances are the distance minus that sum (convex pairs against the
// separating-axis distance).
TEST(PaddingTest, ProximityQueryAnswersForThePaddedPair) {
  ShapeSpec box;
  box.type = ShapeSpec::Type::Box;
  box.size = Vec3(0.8, 0.1, 1.0);
  ShapeSpec poly;
  poly.type = ShapeSpec::Type::Polygon;
  poly.points = {Vec2(-0.2, -0.2), Vec2(0.3, -0.1), Vec2(0.0, 0.3)};
  const shapes::Body a = shapes::Body::from_spec(box).padded(0.03);
  const shapes::Body b = shapes::Body::from_spec(poly).padded(0.05);
  shapes::ProximityQuery query(a, b);
  EXPECT_DOUBLE_EQ(query.required_clearance(), 0.08);
  const test_support::Prism pa = *prism_of(box), pb = *prism_of(poly);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), yaw(-M_PI, M_PI);
  long near = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 xa(u(rng), u(rng), 0.0), xb(u(rng), u(rng), 0.0);
    const double ya = yaw(rng), yb = yaw(rng);
    const double d = prism_distance(placed(pa, xa, ya), placed(pb, xb, yb));
    const shapes::Placement fa = shapes::placement(xa, ya), fb = shapes::placement(xb, yb);
    if (std::abs(d - 0.08) > 1e-7) {
      EXPECT_EQ(query.overlaps(fa, fb), d < 0.08) << "distance " << d;
    }
    EXPECT_NEAR(query.clearance(fa, fb), std::max(0.0, d - 0.08), 1e-7);
    near += std::abs(d - 0.08) < 0.05 ? 1 : 0;
  }
  EXPECT_GT(near, 100);
}

}  // namespace
}  // namespace collmap::analysis
