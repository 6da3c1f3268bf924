// SPDX-License-Identifier: MIT
// The shipped mesh scenarios analysed end to end (data/scenarios), checked by direct overlap
// queries at every servo sample, and the errors of mesh robots read from scenario files.
#include <collmap/analysis/pair/pair_analysis.hpp>

#include <collmap/analysis/map/tlvstc.hpp>
#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/regions/general_region.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/velocity_profile.hpp>
#include <collmap/paths/translated_path.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include "support/temp_folder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

// The first servo sample t_k = k dt, until both robots rest, where the bodies overlap, by
// direct queries; nullopt when none.
std::optional<double> first_overlap(const shapes::Body& high_body, const paths::Trajectory& high,
                                    const shapes::Body& low_body, const paths::Trajectory& low,
                                    double dt) {
  shapes::ProximityQuery query(high_body, low_body);
  const double t_end = std::max(high.timing()->arrival_time(), low.timing()->arrival_time());
  const auto n = static_cast<std::size_t>(std::ceil(t_end / dt - 1e-9));
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (query.overlaps(at(high, t), at(low, t))) return t;
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// The TurtleBot3 under the RB-KAIROS deck

TEST(MeshScenariosTest, TurtleBotPassesUnderTheRbKairosDeckOnlyWithTheMeshModel) {
  Scenario sc = read_scenario(scenario_file("turtlebot_under_rbkairos.yaml"));
  std::optional<CollisionRegion> mesh_region;
  {
    const std::vector<Robot> robots = make_robots(sc);
    const TimeGrid grid = scenario_grid(sc, robots);
    AnalysisOptions options;
    options.region.tolerance = sc.tolerance;
    const PairAnalysis p = analyze_pair(robots, {}, 0, 1, grid, options);
    EXPECT_FALSE(p.collides);
    EXPECT_TRUE(p.certificate.certified);
    EXPECT_GT(p.certificate.min_clearance, 0.0);
    // The frame's legs still block the TurtleBot's path at other times: the region is not empty.
    ASSERT_TRUE(p.box.has_value());
    EXPECT_FALSE(p.region.empty());
    mesh_region = p.region;
    // Independent: no sample of the two trajectories overlaps.
    EXPECT_FALSE(first_overlap(robots[0].body, robots[0].trajectory(), robots[1].body,
                               robots[1].trajectory(), sc.servo_period));
  }
  // The frame as its convex hull (collision: convex_hull), a solid that covers the space under
  // the deck: the TurtleBot now collides, the region says so and the direct check agrees. (On a
  // 0.1 s grid: inside the hull every sample marches through a long interval with boolean
  // queries, 35 s on the 0.01 s grid; the collision lasts seconds, so 0.1 s sees it.)
  sc.robots[0].shape.convex_hull_model = true;
  sc.servo_period = 0.1;
  const std::vector<Robot> robots = make_robots(sc);
  const TimeGrid grid = scenario_grid(sc, robots);
  GeneralRegionOptions options;
  options.tolerance = sc.tolerance;
  const CollisionRegion region =
      build_general_region(robots[0].trajectory(), robots[0].body,
                           PathBody{robots[1].path.get(), robots[1].heading, &robots[1].body},
                           grid, options);
  EXPECT_TRUE(collides(region, *robots[1].profile));
  const std::optional<double> t = first_overlap(robots[0].body, robots[0].trajectory(),
                                                robots[1].body, robots[1].trajectory(),
                                                sc.servo_period);
  ASSERT_TRUE(t.has_value());
  // The region holds the TurtleBot's position at that sample.
  const std::size_t k = grid.first_at_or_after(*t);
  EXPECT_TRUE(region.at(k).contains(robots[1].profile->position(grid.time(k))));
  // The mesh model's region leaves that same placement out: it is free under the deck.
  const std::size_t k_mesh = mesh_region->grid().first_at_or_after(*t);
  EXPECT_NEAR(mesh_region->grid().time(k_mesh), *t, 1e-9);
  EXPECT_FALSE(mesh_region->at(k_mesh).contains(robots[1].profile->position(*t)));
}

// ---------------------------------------------------------------------------------------------
// MiR100 and Jackal crossing: every avoidance checked by direct queries

TEST(MeshScenariosTest, Mir100AndJackalAvoidancesAreCollisionFreeAtEverySample) {
  const Scenario sc = read_scenario(scenario_file("mir100_vs_jackal.yaml"));
  const std::vector<Robot> robots = make_robots(sc);
  const ScenarioAnalysis a = analyze_scenario(sc);
  ASSERT_EQ(a.pairs.size(), 1u);
  const PairAnalysis& p = a.pairs[0];
  const double dt = sc.servo_period;
  const Robot& h = robots[0];
  const Robot& l = robots[1];
  const paths::Trajectory th = h.trajectory();
  const paths::Trajectory tl = l.trajectory();
  EXPECT_FALSE(p.closed_form);
  EXPECT_TRUE(p.collides);
  const std::optional<double> hit = first_overlap(h.body, th, l.body, tl, dt);
  ASSERT_TRUE(hit.has_value());  // the direct check agrees
  ASSERT_TRUE(p.box.has_value());

  // Minimal delay: free at every sample, and one period less is not.
  ASSERT_TRUE(p.delay.minimal.has_value()) << p.delay.reason;
  const double m = *p.delay.minimal;
  auto delayed = [&](double d) {
    return tl.with_timing(std::make_shared<VelocityProfile>(l.profile->delayed(d)));
  };
  EXPECT_FALSE(first_overlap(h.body, th, l.body, delayed(m), dt)) << "delay " << m;
  ASSERT_GE(m, dt);
  EXPECT_TRUE(first_overlap(h.body, th, l.body, delayed(m - dt), dt)) << "delay " << m - dt;

  // The four exact translations: free at every sample; 0.2 mm shorter is not (ends refined to
  // 1e-4 m).
  auto moved = [&](const Vec2& d) {
    return tl.with_path(paths::translate(l.path, Vec3(d.x(), d.y(), 0.0)));
  };
  int found = 0;
  for (const TranslationAvoidance& t : p.translations) {
    if (!t.exact_distance) continue;
    ++found;
    const double d = *t.exact_distance;
    EXPECT_FALSE(first_overlap(h.body, th, l.body, moved(d * t.direction), dt))
        << "case " << static_cast<int>(t.which) << " at " << d << " m";
    EXPECT_TRUE(first_overlap(h.body, th, l.body, moved((d - 2e-4) * t.direction), dt))
        << "case " << static_cast<int>(t.which) << " at " << d - 2e-4 << " m";
  }
  EXPECT_EQ(found, 4);

  // The optimal translation: free at every sample, no longer than any case's (within 1e-3 m).
  ASSERT_TRUE(p.optimal.found) << p.optimal.reason;
  EXPECT_NEAR(p.optimal.distance, p.optimal.vector.norm(), 1e-12);
  EXPECT_FALSE(first_overlap(h.body, th, l.body, moved(p.optimal.vector), dt));
  for (const TranslationAvoidance& t : p.translations) {
    if (t.exact_distance) {
      EXPECT_LE(p.optimal.distance, *t.exact_distance + 1e-3);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Bad mesh robots in scenario files

// A scenario with a disc robot and a mesh robot (robots[1], its shape on line 9).
std::string mesh_scenario(const std::string& file, const std::string& scale = "1.0",
                          const std::string& points = "[[0, 1], [4, 1]]") {
  return "collmap: 1\n"
         "servo_period: 0.01\n"
         "robots:\n"
         "  - name: a\n"
         "    shape: {type: disc, radius: 0.3}\n"
         "    path: {type: line, points: [[0, 0], [4, 0]]}\n"
         "    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}\n"
         "  - name: b\n"
         "    shape: {type: mesh, file: " + file + ", scale: " + scale + "}\n"
         "    path: {type: polyline, points: " + points + "}\n"
         "    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}\n";
}

// The message of the InvalidInput that reading the scenario file and building its robots
// throws.
std::string build_error(const std::string& scenario_path) {
  try {
    const Scenario sc = read_scenario(scenario_path);
    make_robots(sc);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no InvalidInput)";
}

std::string robot_error(const Scenario& sc) {
  try {
    make_robots(sc);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no InvalidInput)";
}

TEST(MeshScenariosTest, BadMeshFilesAreRefusedWithTheFileLineAndKey) {
  const test_support::TempFolder dir("mesh_scenarios");
  const std::string yaml = dir.file("s.yaml");
  const std::string where = yaml + ":9: robots[1].shape.file: ";

  dir.write("s.yaml", mesh_scenario("missing.stl"));
  EXPECT_EQ(build_error(yaml), where + "mesh file '" + dir.file("missing.stl") + "' does not exist");

  dir.write("empty.stl", "");
  dir.write("s.yaml", mesh_scenario("empty.stl"));
  EXPECT_EQ(build_error(yaml), where + "mesh file '" + dir.file("empty.stl") + "' is empty");

  std::mt19937 rng(808);
  std::string noise(600, '\0');
  for (char& c : noise) c = static_cast<char>(rng() & 0xffU);
  noise[0] = 'X';  // not "solid"
  dir.write("noise.stl", noise);
  dir.write("s.yaml", mesh_scenario("noise.stl"));
  EXPECT_EQ(build_error(yaml), where + "mesh file '" + dir.file("noise.stl") +
                                   "' cannot be read: Failed to determine STL storage "
                                   "representation for " +
                                   dir.file("noise.stl") + ".");

  dir.write("robot.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  dir.write("s.yaml", mesh_scenario("robot.xyz"));
  EXPECT_EQ(build_error(yaml), where + "mesh file '" + dir.file("robot.xyz") +
                                   "' has an unsupported format '.xyz'; collmap reads STL, OBJ, "
                                   "PLY, COLLADA (.dae) and glTF (.gltf, .glb)");

  // The same file names, readable: the scenario builds.
  const std::string jackal = std::string(COLLMAP_DATA_DIR) + "/meshes/jackal_base.stl";
  dir.write("s.yaml", mesh_scenario(jackal));
  EXPECT_EQ(build_error(yaml), "(no InvalidInput)");
}

TEST(MeshScenariosTest, BadScaleAndZeroLengthPathsAreRefused) {
  const test_support::TempFolder dir("mesh_scenarios");
  const std::string yaml = dir.file("s.yaml");
  const std::string jackal = std::string(COLLMAP_DATA_DIR) + "/meshes/jackal_base.stl";

  // In the file: the reader refuses them.
  dir.write("s.yaml", mesh_scenario(jackal, "0"));
  EXPECT_EQ(build_error(yaml), yaml + ":9: robots[1].shape.scale: must be a number > 0, got 0");
  dir.write("s.yaml", mesh_scenario(jackal, "-0.5"));
  EXPECT_EQ(build_error(yaml), yaml + ":9: robots[1].shape.scale: must be a number > 0, got -0.5");
  dir.write("s.yaml", mesh_scenario(jackal, "1.0", "[[2, 1], [2, 1], [2, 1]]"));
  EXPECT_EQ(build_error(yaml),
            yaml + ":10: robots[1].path.points: path has zero length: all points coincide");

  // Built in code (no reader checks): make_robots refuses them, naming where they came from.
  dir.write("s.yaml", mesh_scenario(jackal));
  Scenario sc = read_scenario(yaml);
  ASSERT_EQ(robot_error(sc), "(no InvalidInput)");
  Scenario bad_scale = sc;
  bad_scale.robots[1].shape.scale = -2.0;
  EXPECT_EQ(robot_error(bad_scale),
            yaml + ":9: robots[1].shape.scale: must be a number > 0, got -2");
  Scenario same_points = sc;
  same_points.robots[1].path.points.assign(3, Vec3(2.0, 1.0, 0.0));
  EXPECT_EQ(robot_error(same_points),
            yaml + ":10: robots[1].path.points: path has zero length: all points coincide");
}

}  // namespace
}  // namespace collmap::analysis
