// SPDX-License-Identifier: MIT
#include <collmap/core/scenario.hpp>

#include "support/temp_folder.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace collmap {
namespace {

const std::string kDir = COLLMAP_SOURCE_DIR "/tests/core/scenarios/";

/// The bytes of a file.
std::string read_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// The message of the InvalidInput that parsing `text` as "tests/x.yaml" throws.
std::string invalid_message(const std::string& text) {
  try {
    parse_scenario(text, "tests/x.yaml");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no InvalidInput thrown)";
}

/// The message of the InvalidInput that reading the fixture `file` throws.
std::string invalid_file_message(const std::string& file) {
  try {
    read_scenario(kDir + file);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no InvalidInput thrown)";
}

/// A scenario whose only robot is `robot` (YAML lines of one list item); the robot starts on
/// line 3.
std::string with_robot(const std::string& robot) { return "collmap: 1\nrobots:\n" + robot; }

/// A valid robot item (lines 3 to 6) with one line replaced by the caller's.
std::string robot_lines(const std::string& shape = "{type: disc, radius: 0.3}",
                        const std::string& path = "{type: line, points: [[0, 0], [1, 0]]}",
                        const std::string& profile = "{vmax: 1, accel: 0.5}") {
  return "  - name: r1\n"
         "    shape: " + shape + "\n"
         "    path: " + path + "\n"
         "    profile: " + profile + "\n";
}

/// A scenario whose only robot has the given shape (line 4), path (line 5), profile (line 6) or
/// heading (line 7).
std::string with_shape(const std::string& shape) { return with_robot(robot_lines(shape)); }
std::string with_path(const std::string& path) {
  return with_robot(robot_lines("{type: disc, radius: 0.3}", path));
}
std::string with_profile(const std::string& profile) {
  return with_robot(robot_lines("{type: disc, radius: 0.3}",
                                "{type: line, points: [[0, 0], [1, 0]]}", profile));
}
std::string with_heading(const std::string& heading) {
  return with_robot(robot_lines() + "    heading: " + heading + "\n");
}

void expect_same(const ShapeSpec& a, const ShapeSpec& b) {
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.size, b.size);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]);
  EXPECT_EQ(a.file, b.file);
  EXPECT_EQ(a.scale, b.scale);
  EXPECT_EQ(a.offset, b.offset);
  EXPECT_EQ(a.rpy_deg, b.rpy_deg);
  EXPECT_EQ(a.convex_hull_model, b.convex_hull_model);
}

/// Every value of two scenarios is the same (where a value was written is not compared).
void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.servo_period, b.servo_period);
  EXPECT_EQ(a.tolerance, b.tolerance);
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    SCOPED_TRACE("robot " + std::to_string(i));
    const RobotSpec& ra = a.robots[i];
    const RobotSpec& rb = b.robots[i];
    EXPECT_EQ(ra.name, rb.name);
    expect_same(ra.shape, rb.shape);
    EXPECT_EQ(ra.path.type, rb.path.type);
    ASSERT_EQ(ra.path.points.size(), rb.path.points.size());
    for (std::size_t k = 0; k < ra.path.points.size(); ++k) {
      EXPECT_EQ(ra.path.points[k], rb.path.points[k]);
    }
    EXPECT_EQ(ra.path.center, rb.path.center);
    EXPECT_EQ(ra.path.radius, rb.path.radius);
    EXPECT_EQ(ra.path.start_deg, rb.path.start_deg);
    EXPECT_EQ(ra.path.end_deg, rb.path.end_deg);
    EXPECT_EQ(ra.profile.vmax, rb.profile.vmax);
    EXPECT_EQ(ra.profile.accel, rb.profile.accel);
    EXPECT_EQ(ra.profile.start_delay, rb.profile.start_delay);
    EXPECT_EQ(ra.profile.type, rb.profile.type);
    EXPECT_EQ(ra.profile.period, rb.profile.period);
    EXPECT_EQ(ra.profile.s, rb.profile.s);
    EXPECT_EQ(ra.profile.v, rb.profile.v);
    EXPECT_EQ(ra.policy, rb.policy);
    EXPECT_EQ(ra.limits.max_delay, rb.limits.max_delay);
    EXPECT_EQ(ra.limits.max_translation, rb.limits.max_translation);
    EXPECT_EQ(ra.heading.mode, rb.heading.mode);
    EXPECT_EQ(ra.heading.yaw_deg, rb.heading.yaw_deg);
  }
  ASSERT_EQ(a.workspace.has_value(), b.workspace.has_value());
  if (a.workspace) {
    EXPECT_EQ(a.workspace->min, b.workspace->min);
    EXPECT_EQ(a.workspace->max, b.workspace->max);
  }
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    SCOPED_TRACE("obstacle " + std::to_string(i));
    EXPECT_EQ(a.obstacles[i].name, b.obstacles[i].name);
    expect_same(a.obstacles[i].shape, b.obstacles[i].shape);
    EXPECT_EQ(a.obstacles[i].position, b.obstacles[i].position);
    EXPECT_EQ(a.obstacles[i].yaw_deg, b.obstacles[i].yaw_deg);
  }
}

// --- Valid files ---------------------------------------------------------------------------------

TEST(ScenarioTest, ReadsEveryShapeAndPathType) {
  const Scenario s = read_scenario(kDir + "every_shape_and_path.yaml");
  EXPECT_EQ(s.version, 1);
  EXPECT_EQ(s.source, kDir + "every_shape_and_path.yaml");
  EXPECT_EQ(s.servo_period, 0.005);
  EXPECT_EQ(s.tolerance, 1.0e-5);
  ASSERT_EQ(s.robots.size(), 7U);

  const RobotSpec& r0 = s.robots[0];
  EXPECT_EQ(r0.name, "disc_line");
  EXPECT_EQ(r0.shape.type, ShapeSpec::Type::Disc);
  EXPECT_EQ(r0.shape.radius, 0.3);
  EXPECT_EQ(r0.shape.height, 0.5);
  EXPECT_EQ(r0.path.type, PathSpec::Type::Line);
  ASSERT_EQ(r0.path.points.size(), 2U);
  EXPECT_EQ(r0.path.points[0], Vec3(2.04, 1.21, 0.0));
  EXPECT_EQ(r0.path.points[1], Vec3(5.21, 4.21, 0.0));
  EXPECT_EQ(r0.profile.vmax, 1.5);
  EXPECT_EQ(r0.profile.accel, 0.4);
  EXPECT_EQ(r0.profile.start_delay, 0.25);
  EXPECT_EQ(r0.heading.mode, HeadingSpec::Mode::Fixed);
  EXPECT_EQ(r0.heading.yaw_deg, 30.0);

  const RobotSpec& r1 = s.robots[1];
  EXPECT_EQ(r1.shape.type, ShapeSpec::Type::Box);
  EXPECT_EQ(r1.shape.size, Vec3(0.8, 0.5, 0.4));
  EXPECT_EQ(r1.path.type, PathSpec::Type::Polyline);
  ASSERT_EQ(r1.path.points.size(), 4U);
  EXPECT_EQ(r1.path.points[0], Vec3(0, 0, 0));
  EXPECT_EQ(r1.path.points[1], Vec3(2, 1, 0.5));
  EXPECT_EQ(r1.path.points[2], Vec3(2, 1, 0.5));
  EXPECT_EQ(r1.path.points[3], Vec3(4, 0, 0));
  EXPECT_EQ(r1.profile.vmax, 1.0);
  EXPECT_EQ(r1.profile.accel, 0.5);
  EXPECT_EQ(r1.heading.mode, HeadingSpec::Mode::Tangent);

  const RobotSpec& r2 = s.robots[2];
  EXPECT_EQ(r2.shape.type, ShapeSpec::Type::Sphere);
  EXPECT_EQ(r2.shape.radius, 0.25);
  EXPECT_EQ(r2.path.type, PathSpec::Type::Spline);
  ASSERT_EQ(r2.path.points.size(), 3U);
  EXPECT_EQ(r2.path.points[0], Vec3(0, 3, 1));
  EXPECT_EQ(r2.path.points[1], Vec3(1, 4, 1.5));
  EXPECT_EQ(r2.path.points[2], Vec3(3, 3.5, 2));

  const RobotSpec& r3 = s.robots[3];
  EXPECT_EQ(r3.shape.type, ShapeSpec::Type::Cylinder);
  EXPECT_EQ(r3.shape.radius, 0.2);
  EXPECT_EQ(r3.shape.height, 1.8);
  EXPECT_EQ(r3.path.type, PathSpec::Type::Bezier);
  ASSERT_EQ(r3.path.points.size(), 4U);
  EXPECT_EQ(r3.path.points[1], Vec3(1, 2, 0));
  EXPECT_EQ(r3.path.points[3], Vec3(4, 0, 0));
  EXPECT_EQ(r3.profile.start_delay, 1.0);

  const RobotSpec& r4 = s.robots[4];
  EXPECT_EQ(r4.shape.type, ShapeSpec::Type::Capsule);
  EXPECT_EQ(r4.shape.radius, 0.15);
  EXPECT_EQ(r4.shape.height, 1.2);
  EXPECT_EQ(r4.path.type, PathSpec::Type::Arc);
  EXPECT_TRUE(r4.path.points.empty());
  EXPECT_EQ(r4.path.center, Vec3(1, -1, 0));
  EXPECT_EQ(r4.path.radius, 2.5);
  EXPECT_EQ(r4.path.start_deg, 90.0);
  EXPECT_EQ(r4.path.end_deg, -45.0);
  EXPECT_EQ(r4.heading.yaw_deg, -12.5);

  const RobotSpec& r5 = s.robots[5];
  EXPECT_EQ(r5.shape.type, ShapeSpec::Type::Polygon);
  ASSERT_EQ(r5.shape.points.size(), 4U);
  EXPECT_EQ(r5.shape.points[0], Vec2(-0.4, -0.3));
  EXPECT_EQ(r5.shape.points[2], Vec2(0.5, 0.1));
  EXPECT_EQ(r5.shape.height, 0.7);
  EXPECT_EQ(r5.path.center, Vec3(0, 0, 2));
  EXPECT_EQ(r5.path.end_deg, 270.0);

  const RobotSpec& r6 = s.robots[6];
  EXPECT_EQ(r6.shape.type, ShapeSpec::Type::Mesh);
  EXPECT_EQ(r6.shape.file, kDir + "meshes/jackal_base.stl");
  EXPECT_EQ(r6.shape.scale, 0.001);
  EXPECT_EQ(r6.shape.offset, Vec3(0.1, 0, -0.05));
  EXPECT_EQ(r6.shape.rpy_deg, Vec3(90, 0, 180));

  ASSERT_EQ(s.obstacles.size(), 2U);
  EXPECT_EQ(s.obstacles[0].name, "pillar");
  EXPECT_EQ(s.obstacles[0].shape.type, ShapeSpec::Type::Mesh);
  EXPECT_EQ(s.obstacles[0].shape.file, "/opt/collmap/meshes/pillar.obj");
  EXPECT_EQ(s.obstacles[0].shape.scale, 1.0);
  EXPECT_EQ(s.obstacles[0].position, Vec3(3, 3, 0));
  EXPECT_EQ(s.obstacles[0].yaw_deg, 0.0);
  EXPECT_EQ(s.obstacles[1].name, "obstacle1");
  EXPECT_EQ(s.obstacles[1].shape.size, Vec3(1, 2, 3));
  EXPECT_EQ(s.obstacles[1].position, Vec3(-2, 0.5, 0.25));
  EXPECT_EQ(s.obstacles[1].yaw_deg, 45.0);
}

TEST(ScenarioTest, RecordsWhereEachSectionWasWritten) {
  const std::string file = kDir + "every_shape_and_path.yaml";
  const Scenario s = read_scenario(file);
  const RobotSpec& r1 = s.robots[1];
  EXPECT_EQ(r1.where.describe(), file + ":11: robots[1]");
  EXPECT_EQ(r1.shape.where.describe(), file + ":12: robots[1].shape");
  EXPECT_EQ(r1.path.where.describe(), file + ":13: robots[1].path");
  EXPECT_EQ(r1.profile.where.describe(), file + ":14: robots[1].profile");
  EXPECT_EQ(r1.heading.where.describe(), file + ":15: robots[1].heading");
  // A block map starts at its first key.
  EXPECT_EQ(s.robots[2].path.where.describe(), file + ":19: robots[2].path");
  // A robot without a heading cites the robot for its default heading.
  EXPECT_EQ(s.robots[2].heading.where.describe(), file + ":16: robots[2].heading");
  EXPECT_EQ(s.obstacles[1].where.describe(), file + ":46: obstacles[1]");
  EXPECT_EQ(s.obstacles[1].shape.where.describe(), file + ":46: obstacles[1].shape");
}

TEST(ScenarioTest, AppliesDefaults) {
  const Scenario s = read_scenario(kDir + "minimal.yaml");
  EXPECT_EQ(s.servo_period, 0.01);
  EXPECT_EQ(s.tolerance, 1.0e-6);
  EXPECT_TRUE(s.obstacles.empty());
  ASSERT_EQ(s.robots.size(), 1U);
  const RobotSpec& r = s.robots[0];
  EXPECT_EQ(r.shape.height, 1.0);
  EXPECT_EQ(r.profile.start_delay, 0.0);
  EXPECT_EQ(r.heading.mode, HeadingSpec::Mode::Fixed);
  EXPECT_EQ(r.heading.yaw_deg, 0.0);

  const Scenario m = parse_scenario(
      with_shape("{type: mesh, file: a.stl}") + "obstacles:\n", "x.yaml");
  EXPECT_EQ(m.robots[0].shape.scale, 1.0);
  EXPECT_EQ(m.robots[0].shape.offset, Vec3::Zero());
  EXPECT_EQ(m.robots[0].shape.rpy_deg, Vec3::Zero());
  EXPECT_TRUE(m.obstacles.empty());
}

TEST(ScenarioTest, ResolvesRelativeMeshFilesAgainstTheScenarioFolder) {
  const auto mesh_file = [](const std::string& file, const std::string& name) {
    return parse_scenario(with_robot(robot_lines("{type: mesh, file: " + file + "}")), name)
        .robots[0]
        .shape.file;
  };
  EXPECT_EQ(mesh_file("../meshes/a.stl", "data/scenarios/x.yaml"),
            "data/scenarios/../meshes/a.stl");
  EXPECT_EQ(mesh_file("a.stl", "/home/u/x.yaml"), "/home/u/a.stl");
  EXPECT_EQ(mesh_file("meshes/a.stl", "x.yaml"), "meshes/a.stl");
  EXPECT_EQ(mesh_file("/abs/a.stl", "data/scenarios/x.yaml"), "/abs/a.stl");
}

TEST(ScenarioTest, ReadsAndWritesTheMeshCollisionModel) {
  const auto parse = [](const std::string& shape) {
    return parse_scenario(with_shape(shape), "x.yaml");
  };
  EXPECT_FALSE(parse("{type: mesh, file: a.stl}").robots[0].shape.convex_hull_model);
  EXPECT_FALSE(
      parse("{type: mesh, file: a.stl, collision: mesh}").robots[0].shape.convex_hull_model);
  const Scenario hull = parse("{type: mesh, file: a.stl, collision: convex_hull}");
  EXPECT_TRUE(hull.robots[0].shape.convex_hull_model);
  const std::string text = format_scenario(hull);
  EXPECT_NE(text.find("rpy_deg: [0, 0, 0], collision: convex_hull}"), std::string::npos) << text;
  EXPECT_TRUE(parse_scenario(text, "x.yaml").robots[0].shape.convex_hull_model);
  EXPECT_EQ(format_scenario(parse("{type: mesh, file: a.stl}")).find("collision"),
            std::string::npos);
  EXPECT_EQ(invalid_message(with_shape("{type: mesh, file: a.stl, collision: hull}")),
            "tests/x.yaml:4: robots[0].shape.collision: unknown collision model 'hull' "
            "(expected mesh or convex_hull)");
  EXPECT_EQ(invalid_message(with_shape("{type: box, size: [1, 1, 1], collision: mesh}")),
            "tests/x.yaml:4: robots[0].shape: key 'collision' does not apply to a box");
}

TEST(ScenarioTest, ReadsAndWritesUrdfShapes) {
  const auto parse = [](const std::string& shape) {
    return parse_scenario(with_shape(shape), "data/scenarios/x.yaml").robots[0].shape;
  };
  const ShapeSpec plain = parse("{type: urdf, file: ../robots/r.urdf}");
  EXPECT_EQ(plain.type, ShapeSpec::Type::Urdf);
  EXPECT_EQ(plain.file, "data/scenarios/../robots/r.urdf");
  EXPECT_EQ(plain.link, "");  // the root link
  EXPECT_TRUE(plain.package_paths.empty());
  const ShapeSpec full = parse(
      "{type: urdf, file: /abs/r.urdf, link: base_link, package_paths: [../robots, /opt/ros]}");
  EXPECT_EQ(full.file, "/abs/r.urdf");
  EXPECT_EQ(full.link, "base_link");
  EXPECT_EQ(full.package_paths,
            (std::vector<std::string>{"data/scenarios/../robots", "/opt/ros"}));
  // Written back as read (the paths as resolved), and read back to the same values.
  Scenario s = parse_scenario(with_shape("{type: urdf, file: /abs/r.urdf, link: base_link, "
                                         "package_paths: [/p, /q]}"),
                              "x.yaml");
  const std::string text = format_scenario(s);
  EXPECT_NE(text.find("{type: urdf, file: /abs/r.urdf, link: base_link, package_paths: [/p, /q]}"),
            std::string::npos)
      << text;
  const ShapeSpec back = parse_scenario(text, "x.yaml").robots[0].shape;
  EXPECT_EQ(back.link, "base_link");
  EXPECT_EQ(back.package_paths, (std::vector<std::string>{"/p", "/q"}));
  EXPECT_EQ(invalid_message(with_shape("{type: urdf, file: r.urdf, scale: 2}")),
            "tests/x.yaml:4: robots[0].shape: key 'scale' does not apply to a urdf robot");
  EXPECT_EQ(invalid_message(with_shape("{type: urdf, link: a}")),
            "tests/x.yaml:4: robots[0].shape: missing required key 'file'");
  EXPECT_EQ(invalid_message(with_shape("{type: urdf, file: r.urdf, link: ''}")),
            "tests/x.yaml:4: robots[0].shape.link: must not be empty");
  EXPECT_EQ(invalid_message(with_shape("{type: urdf, file: r.urdf, package_paths: [a, '']}")),
            "tests/x.yaml:4: robots[0].shape.package_paths[1]: must not be empty");
}

TEST(ScenarioTest, AcceptsPolylineRepeatsWhenTheLengthIsPositive) {
  const Scenario s = parse_scenario(
      with_path("{type: polyline, points: [[0, 0], [0, 0], [1, 0]]}"),
      "x.yaml");
  EXPECT_EQ(s.robots[0].path.points.size(), 3U);
}

// --- Round trip ----------------------------------------------------------------------------------

TEST(ScenarioTest, FormatThenParseGivesBackTheFixture) {
  const Scenario s = read_scenario(kDir + "every_shape_and_path.yaml");
  const std::string text = format_scenario(s);
  const Scenario back = parse_scenario(text, "elsewhere/resolved.yaml");
  expect_same(back, s);
  EXPECT_EQ(format_scenario(back), text);
}

TEST(ScenarioTest, FormatThenParseKeepsEveryBitOfAwkwardValues) {
  Scenario s;
  s.servo_period = 0.1 + 0.2;
  s.tolerance = std::nextafter(1e-9, 1.0);  // the smallest tolerance, one bit more
  RobotSpec a;
  a.name = "robot: one";
  a.shape.type = ShapeSpec::Type::Capsule;
  a.shape.radius = 1.0 / 3.0;
  a.shape.height = 987.654321012345678;
  a.path.type = PathSpec::Type::Polyline;
  a.path.points = {Vec3(std::nextafter(1.0, 2.0), -0.0, 0.0),
                   Vec3(987654.32109876543, 2.5e-8, -0.0),
                   Vec3(-7.0, 5e-324, 3.0)};
  a.profile.vmax = 2.0 / 3.0;
  a.profile.accel = std::nextafter(1e4, 0.0);  // the largest, one bit less
  a.profile.start_delay = 0.7;
  a.heading.mode = HeadingSpec::Mode::Fixed;
  a.heading.yaw_deg = -179.99999999999997;
  s.robots.push_back(a);
  RobotSpec b;
  b.name = "yes";
  b.shape.type = ShapeSpec::Type::Mesh;
  b.shape.file = "my meshes/\"quoted\"\\robot #1.stl";
  b.shape.scale = 0.0254;
  b.shape.offset = Vec3(0.1, 0.2, 0.3);
  b.shape.rpy_deg = Vec3(-90, 45.5, 1e-5);
  b.path.type = PathSpec::Type::Arc;
  b.path.center = Vec3(0.1, 0.2, 0.3);
  b.path.radius = 1.1;
  b.path.start_deg = -0.1;
  b.path.end_deg = 359.9;
  b.heading.mode = HeadingSpec::Mode::Tangent;
  s.robots.push_back(b);
  RobotSpec c;
  c.name = "1.5";
  c.shape.type = ShapeSpec::Type::Polygon;
  c.shape.points = {Vec2(0, 0), Vec2(0.1, 0), Vec2(0.1, 0.3)};
  c.shape.height = 0.01;
  c.path.type = PathSpec::Type::Bezier;
  c.path.points = {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 0, 0)};
  s.robots.push_back(c);
  ObstacleSpec o;
  o.name = "null";
  o.shape.type = ShapeSpec::Type::Box;
  o.shape.size = Vec3(0.3, 0.7, 1.9);
  o.position = Vec3(1, 2, 0);
  o.yaw_deg = 1e-17;
  s.obstacles.push_back(o);

  const std::string text = format_scenario(s);
  expect_same(parse_scenario(text, "x.yaml"), s);
  EXPECT_EQ(format_scenario(parse_scenario(text, "x.yaml")), text);
}

TEST(ScenarioTest, FormatWritesShortNumbers) {
  const Scenario s = read_scenario(kDir + "minimal.yaml");
  EXPECT_EQ(format_scenario(s),
            "collmap: 1\n"
            "servo_period: 0.01\n"
            "tolerance: 1.0e-06\n"
            "robots:  # priority order: first = highest\n"
            "  - name: only\n"
            "    shape: {type: disc, radius: 0.3, height: 1}\n"
            "    path: {type: line, points: [[0, 0], [1, 0]]}\n"
            "    profile: {type: trapezoidal, vmax: 1, accel: 0.5, start_delay: 0}\n"
            "    heading: {mode: fixed, yaw_deg: 0}\n"
            "obstacles: []\n");
}

// --- Errors, with their messages -----------------------------------------------------------------

TEST(ScenarioTest, RefusesUnknownKey) {
  EXPECT_EQ(invalid_file_message("bad_unknown_key.yaml"),
            kDir + "bad_unknown_key.yaml:6: robots[0].shape: unknown key 'radus'");
  EXPECT_EQ(invalid_message("collmap: 1\nservo: 0.01\n"), "tests/x.yaml:2: unknown key 'servo'");
  EXPECT_EQ(invalid_message(with_robot(robot_lines() + "    speed: 3\n")),
            "tests/x.yaml:7: robots[0]: unknown key 'speed'");
}

TEST(ScenarioTest, RefusesKeyOfAnotherType) {
  EXPECT_EQ(invalid_message(with_shape("{type: disc, radius: 0.3, size: [1, 1, 1]}")),
            "tests/x.yaml:4: robots[0].shape: key 'size' does not apply to a disc");
  EXPECT_EQ(invalid_message(with_path("{type: line, points: [[0, 0], [1, 0]], radius: 1}")),
            "tests/x.yaml:5: robots[0].path: key 'radius' does not apply to a line");
  EXPECT_EQ(invalid_message(with_heading("{mode: tangent, yaw_deg: 3}")),
            "tests/x.yaml:7: robots[0].heading: key 'yaw_deg' does not apply to mode 'tangent'");
}

TEST(ScenarioTest, RefusesDuplicateKey) {
  EXPECT_EQ(invalid_message(with_shape("{type: disc, radius: 0.3, radius: 0.4}")),
            "tests/x.yaml:4: robots[0].shape: duplicate key 'radius' (first at line 4)");
}

TEST(ScenarioTest, RefusesWrongType) {
  EXPECT_EQ(invalid_message(with_profile("{vmax: fast, accel: 0.5}")),
            "tests/x.yaml:6: robots[0].profile.vmax: expected a number, got 'fast'");
  EXPECT_EQ(invalid_message(with_shape("{type: disc, radius: \"0.3\"}")),
            "tests/x.yaml:4: robots[0].shape.radius: expected a number, got '0.3' (quoted)");
  EXPECT_EQ(invalid_message(with_shape("[disc, 0.3]")),
            "tests/x.yaml:4: robots[0].shape: expected a map, got a list");
  EXPECT_EQ(invalid_message("collmap: 1\nrobots: {name: r1}\n"),
            "tests/x.yaml:2: robots: expected a list, got a map");
  EXPECT_EQ(invalid_message(with_robot("  - name:\n    shape: {type: disc, radius: 1}\n")),
            "tests/x.yaml:3: robots[0].name: expected a string, got null");
  EXPECT_EQ(invalid_message(with_path("{type: line, points: [[0, 0], 5]}")),
            "tests/x.yaml:5: robots[0].path.points[1]: expected a point [x, y] or [x, y, z], "
            "got '5'");
  EXPECT_EQ(invalid_message(with_path("{type: line, points: [[0, 0], [1, 2, 3, 4]]}")),
            "tests/x.yaml:5: robots[0].path.points[1]: expected a point [x, y] or [x, y, z], "
            "got 4 numbers");
}

TEST(ScenarioTest, RefusesNonPositiveRadius) {
  EXPECT_EQ(invalid_message(with_shape("{type: disc, radius: -0.3}")),
            "tests/x.yaml:4: robots[0].shape.radius: must be a number > 0 m, got -0.3");
  EXPECT_EQ(invalid_message(with_shape("{type: sphere, radius: 0}")),
            "tests/x.yaml:4: robots[0].shape.radius: must be a number > 0 m, got 0");
  EXPECT_EQ(invalid_message(with_shape("{type: box, size: [1, 0, 1]}")),
            "tests/x.yaml:4: robots[0].shape.size[1]: must be a number > 0 m, got 0");
  EXPECT_EQ(invalid_message(with_shape("{type: mesh, file: a.stl, scale: -2}")),
            "tests/x.yaml:4: robots[0].shape.scale: must be a number > 0, got -2");
}

TEST(ScenarioTest, RefusesOutOfRangeProfileAndTiming) {
  EXPECT_EQ(invalid_message(with_profile("{vmax: 0, accel: 0.5}")),
            "tests/x.yaml:6: robots[0].profile.vmax: must be a number > 0 m/s, got 0");
  EXPECT_EQ(invalid_message(with_profile("{vmax: 1, accel: 1, start_delay: -1}")),
            "tests/x.yaml:6: robots[0].profile.start_delay: must be a number >= 0 s, got -1");
  EXPECT_EQ(invalid_message(with_profile("{type: scurve, vmax: 1, accel: 1}")),
            "tests/x.yaml:6: robots[0].profile.type: unknown profile type 'scurve' "
            "(expected trapezoidal or servo)");
  EXPECT_EQ(invalid_message("collmap: 1\nservo_period: -0.01\n"),
            "tests/x.yaml:2: servo_period: must be a number > 0 s, got -0.01");
}

TEST(ScenarioTest, ReadsAndWritesPlanningKeys) {
  const std::string text =
      "collmap: 1\nworkspace: {min: [-1, -2], max: [5, 6]}\nrobots:\n" +
      robot_lines("{type: disc, radius: 0.3}", "{type: line, points: [[0, 0], [1, 0]]}",
                  "{type: servo, vmax: 1, accel: 1, period: 0.5, s: [0, 0.25, 0.75, 1], "
                  "v: [0, 1, 1, 0]}") +
      "    policy: speed\n    limits: {max_delay: 2.5, max_translation: 0.75}\n";
  const Scenario s = parse_scenario(text, "tests/x.yaml");
  ASSERT_TRUE(s.workspace);
  EXPECT_EQ(s.workspace->min, Vec2(-1, -2));
  EXPECT_EQ(s.workspace->max, Vec2(5, 6));
  const RobotSpec& r = s.robots[0];
  EXPECT_EQ(r.profile.type, ProfileSpec::Type::Servo);
  EXPECT_EQ(r.profile.period, 0.5);
  EXPECT_EQ(r.profile.s, (std::vector<double>{0, 0.25, 0.75, 1}));
  EXPECT_EQ(r.profile.v, (std::vector<double>{0, 1, 1, 0}));
  EXPECT_EQ(r.policy, Policy::Speed);
  EXPECT_EQ(r.limits.max_delay, 2.5);
  EXPECT_EQ(r.limits.max_translation, 0.75);
  expect_same(s, parse_scenario(format_scenario(s), "again.yaml"));
  // Defaults.
  const Scenario d = parse_scenario(with_robot(robot_lines()), "tests/x.yaml");
  EXPECT_FALSE(d.workspace);
  EXPECT_EQ(d.robots[0].policy, Policy::Auto);
  EXPECT_EQ(d.robots[0].limits.max_delay, 3600.0);
  EXPECT_EQ(d.robots[0].limits.max_translation, 10.0);
}

TEST(ScenarioTest, RefusesBadPlanningKeys) {
  EXPECT_EQ(invalid_message(with_robot(robot_lines() + "    policy: fastest\n")),
            "tests/x.yaml:7: robots[0].policy: unknown policy 'fastest' (expected auto, delay, "
            "speed, translate or optimal)");
  EXPECT_EQ(invalid_message(with_robot(robot_lines() + "    limits: {max_delay: -1}\n")),
            "tests/x.yaml:7: robots[0].limits.max_delay: must be a number >= 0 s, got -1");
  EXPECT_EQ(invalid_message(with_robot(robot_lines() + "    limits: {delay: 1}\n")),
            "tests/x.yaml:7: robots[0].limits: unknown key 'delay'");
  EXPECT_EQ(invalid_message("collmap: 1\nworkspace: {min: [0, 0], max: [1, -1]}\n"),
            "tests/x.yaml:2: workspace.max: must be larger than min in x and y");
  EXPECT_EQ(invalid_message(with_profile("{type: servo, vmax: 1, accel: 1, period: 0.1, "
                                         "s: [0, 1], v: [0]}")),
            "tests/x.yaml:6: robots[0].profile.v: has 1 samples but s has 2");
  EXPECT_EQ(invalid_message(with_profile("{type: servo, vmax: 1, accel: 1, period: 0.1, "
                                         "s: [0, 1, 0.5], v: [0, 0, 0]}")),
            "tests/x.yaml:6: robots[0].profile.s[2]: must not be smaller than the sample before");
  EXPECT_EQ(invalid_message(with_profile("{type: servo, vmax: 1, accel: 1, duration: 1, "
                                         "period: 0.1, s: [0], v: [0]}")),
            "tests/x.yaml:6: robots[0].profile: unknown key 'duration'");
  EXPECT_EQ(invalid_message(with_profile("{type: servo, vmax: 1, accel: 1, start_delay: -1, "
                                         "period: 0.1, s: [0], v: [0]}")),
            "tests/x.yaml:6: robots[0].profile.start_delay: must be a number >= 0 s, got -1");
}

TEST(ScenarioTest, ReadsAndWritesAServoProfileWithAStartDelay) {
  // The samples are at start_delay + k * period; written back only when it is not 0.
  const std::string text =
      "collmap: 1\nrobots:\n" +
      robot_lines("{type: disc, radius: 0.3}", "{type: line, points: [[0, 0], [1, 0]]}",
                  "{type: servo, vmax: 1, accel: 1, start_delay: 0.7, period: 0.5, "
                  "s: [0, 0.25, 0.75, 1], v: [0, 1, 1, 0]}");
  const Scenario s = parse_scenario(text, "tests/x.yaml");
  EXPECT_EQ(s.robots[0].profile.type, ProfileSpec::Type::Servo);
  EXPECT_EQ(s.robots[0].profile.start_delay, 0.7);
  const std::string written = format_scenario(s);
  EXPECT_NE(written.find("{type: servo, vmax: 1, accel: 1, start_delay: 0.7, period: 0.5,"),
            std::string::npos)
      << written;
  expect_same(s, parse_scenario(written, "again.yaml"));
  Scenario none = s;
  none.robots[0].profile.start_delay = 0.0;
  EXPECT_EQ(format_scenario(none).find("start_delay"), std::string::npos);
}

TEST(ScenarioTest, RefusesZeroLengthPath) {
  EXPECT_EQ(invalid_message(with_path("{type: line, points: [[1, 1], [1, 1, 0]]}")),
            "tests/x.yaml:5: robots[0].path.points: path has zero length: all points coincide");
  EXPECT_EQ(invalid_message(with_path("{type: polyline, points: [[2, 1], [2, 1], [2, 1]]}")),
            "tests/x.yaml:5: robots[0].path.points: path has zero length: all points coincide");
}

TEST(ScenarioTest, RefusesNaN) {
  EXPECT_EQ(invalid_message(with_shape("{type: disc, radius: .nan}")),
            "tests/x.yaml:4: robots[0].shape.radius: must be a finite number, got nan");
  EXPECT_EQ(invalid_message(with_path("{type: line, points: [[0, 0], [.NaN, 0]]}")),
            "tests/x.yaml:5: robots[0].path.points[1][0]: must be a finite number, got nan");
  EXPECT_EQ(invalid_message(with_shape("{type: disc, radius: -.inf}")),
            "tests/x.yaml:4: robots[0].shape.radius: must be a finite number, got -inf");
}

TEST(ScenarioTest, RefusesMissingFile) {
  const std::string file = kDir + "no_such_scenario.yaml";
  try {
    read_scenario(file);
    FAIL() << "no IoError thrown";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ": cannot read the scenario file (No such file or directory)");
  }
  try {
    read_scenario(kDir);
    FAIL() << "no IoError thrown";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              kDir + ": cannot read the scenario file (a folder, not a regular file)");
  }
}

TEST(ScenarioTest, RefusesAFifoBeforeOpeningIt) {
  // Opening a FIFO for reading waits for a writer: read_scenario looks at the type first.
  const test_support::TempFolder dir("scenario_fifo");
  const std::string file = dir.file("scenario.yaml");
  ASSERT_EQ(mkfifo(file.c_str(), 0600), 0);
  try {
    read_scenario(file);
    FAIL() << "no IoError thrown";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ": cannot read the scenario file (a FIFO, not a regular file)");
  }
}

TEST(ScenarioTest, NamesASymbolicLinkLoop) {
  const test_support::TempFolder dir("scenario_loop");
  const std::string file = dir.file("loop.yaml");
  std::filesystem::create_symlink("loop.yaml", file);
  try {
    read_scenario(file);
    FAIL() << "no IoError thrown";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ": cannot read the scenario file (a symbolic link loop)");
  }
}

TEST(ScenarioTest, RefusesAFileLargerThanTheLimitBeforeReadingIt) {
  // A sparse file: its size is known without reading (or writing) its bytes.
  const test_support::TempFolder dir("scenario_big");
  const std::string file = dir.write("big.yaml", "collmap: 1\n");
  std::filesystem::resize_file(file, ScenarioLimits::kMaxFileBytes + 1);
  try {
    read_scenario(file);
    FAIL() << "no InvalidInput thrown";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ": the file is larger than 67108864 bytes, the limit for a scenario file");
  }
}

TEST(ScenarioTest, RefusesWrongVersion) {
  EXPECT_EQ(invalid_message("collmap: 2\nrobots: []\n"),
            "tests/x.yaml:1: collmap: unsupported version 2 (this reader reads version 1)");
  EXPECT_EQ(invalid_message("collmap: one\n"),
            "tests/x.yaml:1: collmap: unsupported version one (this reader reads version 1)");
}

TEST(ScenarioTest, RefusesMissingRequiredKey) {
  EXPECT_EQ(invalid_message("servo_period: 0.01\nrobots: []\n"),
            "tests/x.yaml:1: missing required key 'collmap'");
  EXPECT_EQ(invalid_message("collmap: 1\n"), "tests/x.yaml:1: missing required key 'robots'");
  EXPECT_EQ(invalid_message(with_profile("{vmax: 1}")),
            "tests/x.yaml:6: robots[0].profile: missing required key 'accel'");
  EXPECT_EQ(invalid_message(with_robot("  - shape: {type: disc, radius: 1}\n")),
            "tests/x.yaml:3: robots[0]: missing required key 'name'");
  EXPECT_EQ(invalid_message(with_shape("{radius: 0.3}")),
            "tests/x.yaml:4: robots[0].shape: missing required key 'type'");
  EXPECT_EQ(invalid_message("collmap: 1\nrobots: []\n"),
            "tests/x.yaml:2: robots: needs at least one robot");
}

TEST(ScenarioTest, RefusesDuplicateRobotName) {
  EXPECT_EQ(invalid_file_message("bad_duplicate_name.yaml"),
            kDir + "bad_duplicate_name.yaml:7: robots[1].name: name 'r1' is already used by "
                   "robots[0]");
  // Obstacles share the names' space; a default name that clashes is named as such.
  EXPECT_EQ(invalid_message(with_robot(robot_lines()) +
                            "obstacles:\n"
                            "  - {name: r1, shape: {type: sphere, radius: 1}, position: [0, 0]}\n"),
            "tests/x.yaml:8: obstacles[0].name: name 'r1' is already used by robots[0]");
  EXPECT_EQ(invalid_message(with_robot(robot_lines()) +
                            "obstacles:\n"
                            "  - {name: obstacle1, shape: {type: sphere, radius: 1}, "
                            "position: [0, 0]}\n"
                            "  - {shape: {type: sphere, radius: 1}, position: [0, 0]}\n"),
            "tests/x.yaml:9: obstacles[1]: default name 'obstacle1' is already used by "
            "obstacles[0]");
}

TEST(ScenarioTest, RefusesYamlSyntaxErrorWithItsLine) {
  EXPECT_EQ(invalid_file_message("bad_syntax.yaml"),
            kDir + "bad_syntax.yaml:5: YAML syntax error: end of map flow not found");
  EXPECT_EQ(invalid_message("collmap: 1\n---\ncollmap: 1\n"),
            "tests/x.yaml:3: the file holds 2 YAML documents; a scenario is one document");
  EXPECT_EQ(invalid_message("# nothing\n"),
            "tests/x.yaml: the file is empty; a scenario starts with 'collmap: 1'");
  EXPECT_EQ(invalid_message("- collmap: 1\n"), "tests/x.yaml:1: expected a map, got a list");
}

TEST(ScenarioTest, RefusesTextsWithEndlessDocumentsInsteadOfHanging) {
  // A scenario-fuzzer finding: yaml-cpp's parser yields empty documents without end after this
  // text, so LoadAll would never return; the reader counts the documents first.
  EXPECT_EQ(invalid_message(read_text(COLLMAP_SOURCE_DIR
                                      "/tests/fuzz/regressions/scenario/endless_documents.yaml")),
            "tests/x.yaml:4: the file holds more than 100 YAML documents; a scenario is one "
            "document");
  std::string many = "collmap: 1\n";
  for (int i = 0; i < 150; ++i) many += "---\ncollmap: 1\n";
  EXPECT_EQ(invalid_message(many),
            "tests/x.yaml:3: the file holds more than 100 YAML documents; a scenario is one "
            "document");
}

TEST(ScenarioTest, RefusesBezierWithThreePoints) {
  EXPECT_EQ(invalid_file_message("bad_bezier_three_points.yaml"),
            kDir + "bad_bezier_three_points.yaml:7: robots[0].path.points: a bezier needs "
                   "exactly 4 points, got 3");
}

TEST(ScenarioTest, RefusesBadPathPointCounts) {
  EXPECT_EQ(invalid_message(with_path("{type: line, points: [[0, 0], [1, 0], [2, 0]]}")),
            "tests/x.yaml:5: robots[0].path.points: a line needs exactly 2 points, got 3");
  EXPECT_EQ(invalid_message(
                with_path("{type: spline, points: [[0, 0]]}")),
            "tests/x.yaml:5: robots[0].path.points: a spline needs at least 2 points, got 1");
  EXPECT_EQ(invalid_message(with_path("{type: spline, points: [[0, 0], [1, 0], [1, 0]]}")),
            "tests/x.yaml:5: robots[0].path.points: spline points[2] repeats points[1]; a spline "
            "needs distinct consecutive points");
  EXPECT_EQ(invalid_message(with_path("{type: circle, points: [[0, 0], [1, 0]]}")),
            "tests/x.yaml:5: robots[0].path.type: unknown path type 'circle' (expected line, "
            "polyline, spline, bezier or arc)");
}

TEST(ScenarioTest, RefusesBadArc) {
  EXPECT_EQ(invalid_message(
                with_path("{type: arc, center: [0, 0], radius: 1, start_deg: 30, end_deg: 30.0}")),
            "tests/x.yaml:5: robots[0].path.end_deg: must differ from start_deg, got 30 for "
            "both");
  EXPECT_EQ(invalid_message(with_path("{type: arc, center: [0, 0], radius: 1, start_deg: 30}")),
            "tests/x.yaml:5: robots[0].path: missing required key 'end_deg'");
}

TEST(ScenarioTest, RefusesBadPolygon) {
  EXPECT_EQ(invalid_message(with_shape("{type: polygon, points: [[0, 0], [1, 0]]}")),
            "tests/x.yaml:4: robots[0].shape.points: a polygon needs at least 3 points, got 2");
  EXPECT_EQ(invalid_message(with_shape("{type: polygon, points: [[0, 0], [0, 1], [1, 0]]}")),
            "tests/x.yaml:4: robots[0].shape.points: polygon points are clockwise; list them "
            "counter-clockwise");
  EXPECT_EQ(invalid_message(
                with_shape("{type: polygon, points: [[0, 0], [2, 0], [1, 0.2], [1, 1]]}")),
            "tests/x.yaml:4: robots[0].shape.points: polygon is not convex at points[2]");
  EXPECT_EQ(invalid_message(with_shape("{type: polygon, points: [[0, 0], [1, 0], [2, 0]]}")),
            "tests/x.yaml:4: robots[0].shape.points: polygon has zero area");
  // A pentagram turns left at every corner but winds twice.
  EXPECT_EQ(invalid_message(with_shape(
                "{type: polygon, points: [[0, 1], [-0.588, -0.809], [0.951, 0.309], "
                "[-0.951, 0.309], [0.588, -0.809]]}")),
            "tests/x.yaml:4: robots[0].shape.points: polygon is not simple: its edges cross");
  EXPECT_EQ(invalid_message(with_shape("{type: polygon, points: [[0, 0], [1, 0, 0], [0, 1]]}")),
            "tests/x.yaml:4: robots[0].shape.points[1]: expected a point [x, y], got 3 numbers");
}

TEST(ScenarioTest, RefusesUnknownShapeTypeAndHeadingMode) {
  EXPECT_EQ(invalid_message(with_shape("{type: circle, radius: 0.3}")),
            "tests/x.yaml:4: robots[0].shape.type: unknown shape type 'circle' (expected disc, "
            "box, sphere, cylinder, capsule, polygon, mesh or urdf)");
  EXPECT_EQ(invalid_message(with_heading("{mode: spin}")),
            "tests/x.yaml:7: robots[0].heading.mode: unknown heading mode 'spin' (expected fixed "
            "or tangent)");
}

// --- Limits: no file makes the reader (or what follows it) work or allocate without bound -------
/// A YAML flow list of n copies of item.
std::string repeated(const std::string& item, std::size_t n) {
  std::string out = "[";
  for (std::size_t i = 0; i < n; ++i) out += (i > 0 ? ", " : "") + item;
  return out + "]";
}

TEST(ScenarioTest, RefusesMoreRobotsThanTheLimit) {
  std::string robots;
  for (std::size_t i = 0; i <= ScenarioLimits::kMaxRobots; ++i) {
    robots += "  - {name: r" + std::to_string(i) +
              ", shape: {type: disc, radius: 0.3}, path: {type: line, points: [[0, 0], [1, 0]]}, "
              "profile: {vmax: 1, accel: 1}}\n";
  }
  EXPECT_EQ(invalid_message("collmap: 1\nrobots:\n" + robots),
            "tests/x.yaml:3: robots: holds 100001 robots; the limit is 100000");
  // At the limit the file is read.
  const std::size_t at_limit = robots.rfind("  - ");
  EXPECT_EQ(parse_scenario("collmap: 1\nrobots:\n" + robots.substr(0, at_limit), "x.yaml")
                .robots.size(),
            ScenarioLimits::kMaxRobots);
}

TEST(ScenarioTest, RefusesMoreObstaclesThanTheLimit) {
  const std::string obstacle = "{shape: {type: sphere, radius: 0.1}, position: [5, 5]}";
  EXPECT_EQ(invalid_message(with_robot(robot_lines()) + "obstacles: " +
                            repeated(obstacle, ScenarioLimits::kMaxObstacles + 1) + "\n"),
            "tests/x.yaml:7: obstacles: holds 100001 obstacles; the limit is 100000");
  EXPECT_EQ(parse_scenario(with_robot(robot_lines()) + "obstacles: " +
                               repeated(obstacle, ScenarioLimits::kMaxObstacles) + "\n",
                           "x.yaml")
                .obstacles.size(),
            ScenarioLimits::kMaxObstacles);
}

TEST(ScenarioTest, RefusesPathsAndPolygonsWithMorePointsThanTheLimit) {
  std::string points;
  for (std::size_t i = 0; i <= ScenarioLimits::kMaxPathPoints; ++i) {
    points += (i > 0 ? ", [" : "[") + std::to_string(i) + ", 0]";
  }
  EXPECT_EQ(invalid_message(with_path("{type: polyline, points: [" + points + "]}")),
            "tests/x.yaml:5: robots[0].path.points: holds 10001 points; the limit is 10000");
  EXPECT_EQ(invalid_message(with_shape("{type: polygon, points: " +
                                       repeated("[0, 0]", ScenarioLimits::kMaxPolygonPoints + 1) +
                                       "}")),
            "tests/x.yaml:4: robots[0].shape.points: holds 1001 points; the limit is 1000");
}

TEST(ScenarioTest, RefusesATextLargerThanTheFileLimit) {
  const std::string text = "collmap: 1\n#" + std::string(ScenarioLimits::kMaxFileBytes, 'x');
  EXPECT_EQ(invalid_message(text),
            "tests/x.yaml: the file is larger than 67108864 bytes, the limit for a scenario file");
}

TEST(ScenarioTest, RefusesMoreYamlValuesThanTheLimitBeforeBuildingThem) {
  // The values are counted from the parser's events as the tree is built: a file of "0," stops
  // at the limit, whatever its size.
  std::string many = "collmap: 1\nrobots: [";
  many.reserve(2 * ScenarioLimits::kMaxYamlValues + 40);
  for (std::size_t i = 0; i < ScenarioLimits::kMaxYamlValues; ++i) many += "0,";
  many += "0]\n";
  EXPECT_EQ(invalid_message(many),
            "tests/x.yaml:2: the file holds more than 8000000 YAML values (numbers, strings, "
            "lists and maps), the limit for a scenario file");
}

TEST(ScenarioTest, RefusesDeepNestingWithItsOwnMessage) {
  // yaml-cpp alone says "bad file" past 500 levels.
  const std::string deep =
      "collmap: 1\nrobots: " + std::string(1000, '[') + std::string(1000, ']') + "\n";
  EXPECT_EQ(invalid_message(deep),
            "tests/x.yaml:2: lists and maps are nested more than 32 levels deep (a scenario nests "
            "at most 6)");
  // 32 levels are read (and refused for what they hold, not for their depth).
  const std::string ok =
      "collmap: 1\nrobots: " + std::string(31, '[') + std::string(31, ']') + "\n";
  EXPECT_EQ(invalid_message(ok),
            "tests/x.yaml:2: robots[0]: expected a map, got a list");
}

TEST(ScenarioTest, FindsADuplicateAmongManyKeysInLinearTime) {
  // 100 000 keys: a quadratic check took 13 s here.
  std::string text = "collmap: 1\nrobots:\n" + robot_lines() + "    limits:\n";
  for (int i = 0; i < 100'000; ++i) text += "      k" + std::to_string(i) + ": 1\n";
  text += "      k0: 2\n";
  EXPECT_EQ(invalid_message(text),
            "tests/x.yaml:100008: robots[0].limits: duplicate key 'k0' (first at line 8)");
}

TEST(ScenarioTest, RefusesCoordinatesOutsideTheirRange) {
  EXPECT_EQ(invalid_message(with_path("{type: spline, points: [[0, 0], [1, 0], [1e300, 1]]}")),
            "tests/x.yaml:5: robots[0].path.points[2][0]: must be a number from -1e6 to 1e6 m (the "
            "range of coordinates), got 1e300");
  EXPECT_EQ(invalid_message(with_path("{type: arc, center: [0, 2e6], radius: 1, start_deg: 0, "
                                      "end_deg: 90}")),
            "tests/x.yaml:5: robots[0].path.center[1]: must be a number from -1e6 to 1e6 m (the "
            "range of coordinates), got 2e6");
  EXPECT_EQ(invalid_message(with_robot(robot_lines()) +
                            "obstacles: [{shape: {type: sphere, radius: 1}, position: [0, "
                            "-1e7]}]\n"),
            "tests/x.yaml:7: obstacles[0].position[1]: must be a number from -1e6 to 1e6 m (the "
            "range of coordinates), got -1e7");
  EXPECT_EQ(invalid_message("collmap: 1\nworkspace: {min: [-1e9, 0], max: [1, 1]}\nrobots:\n" +
                            robot_lines()),
            "tests/x.yaml:2: workspace.min[0]: must be a number from -1e6 to 1e6 m (the range of "
            "coordinates), got -1e9");
  // At the limit the file is read.
  EXPECT_EQ(parse_scenario(with_path("{type: line, points: [[-1e6, 0], [1e6, 0]]}"), "x.yaml")
                .robots[0].path.points[1].x(), 1e6);
}

TEST(ScenarioTest, RefusesBodiesThinnerOrLargerThanTheLimits) {
  EXPECT_EQ(invalid_message(with_shape("{type: box, size: [1e-12, 1e-12, 1]}")),
            "tests/x.yaml:4: robots[0].shape.size[0]: must be a number from 0.001 to 1000 m (the "
            "sizes of bodies collmap takes), got 1e-12");
  EXPECT_EQ(invalid_message(with_shape("{type: box, size: [1e10, 1e10, 1]}")),
            "tests/x.yaml:4: robots[0].shape.size[0]: must be a number from 0.001 to 1000 m (the "
            "sizes of bodies collmap takes), got 1e10");
  EXPECT_EQ(invalid_message(with_shape("{type: disc, radius: 1e9}")),
            "tests/x.yaml:4: robots[0].shape.radius: must be a number from 0.001 to 1000 m (the "
            "sizes of bodies collmap takes), got 1e9");
  EXPECT_EQ(invalid_message(with_shape("{type: disc, radius: 0.3, height: 0.0001}")),
            "tests/x.yaml:4: robots[0].shape.height: must be a number from 0.001 to 1000 m (the "
            "sizes of bodies collmap takes), got 0.0001");
  // A sliver: its bounding box or its width across an edge.
  EXPECT_EQ(invalid_message(with_shape("{type: polygon, points: [[0, 0], [0.5, 0], [0.5, 1e-9]]}")),
            "tests/x.yaml:4: robots[0].shape.points: polygon is 1e-09 m wide across "
            "points[0]-points[1]; the thinnest body collmap takes is 0.001 m");
  EXPECT_EQ(invalid_message(
                with_shape("{type: polygon, points: [[0, 0], [1, 1], [0.9999, 1.0001]]}")),
            "tests/x.yaml:4: robots[0].shape.points: polygon is 0.000141421 m wide across "
            "points[2]-points[0]; the thinnest body collmap takes is 0.001 m");
  EXPECT_EQ(invalid_message(with_shape("{type: polygon, points: [[0, 0], [2000, 0], [0, 1]]}")),
            "tests/x.yaml:4: robots[0].shape.points[1][0]: must be a number from -1000 to 1000 m "
            "(the size of a body), got 2000");
  // At the limits the bodies are read.
  EXPECT_EQ(parse_scenario(with_shape("{type: box, size: [0.001, 1000, 1]}"), "x.yaml")
                .robots[0].shape.size.y(), 1000.0);
}

TEST(ScenarioTest, RefusesAnglesArcsSpeedsAndTolerancesOutOfRange) {
  EXPECT_EQ(invalid_message(with_path("{type: arc, center: [0, 0], radius: 1, start_deg: 0, "
                                      "end_deg: 1e6}")),
            "tests/x.yaml:5: robots[0].path.end_deg: must be a number from -3600 to 3600 degrees "
            "(ten turns), got 1e6");
  EXPECT_EQ(invalid_message(with_path("{type: arc, center: [0, 0], radius: 1, start_deg: -3000, "
                                      "end_deg: 3000}")),
            "tests/x.yaml:5: robots[0].path.end_deg: the arc sweeps 6000 degrees from start_deg "
            "-3000; the limit is 3600 (ten turns)");
  EXPECT_EQ(invalid_message(with_heading("{mode: fixed, yaw_deg: 1e5}")),
            "tests/x.yaml:7: robots[0].heading.yaw_deg: must be a number from -3600 to 3600 "
            "degrees (ten turns), got 1e5");
  EXPECT_EQ(invalid_message(with_profile("{vmax: 1e9, accel: 1}")),
            "tests/x.yaml:6: robots[0].profile.vmax: must be a number > 0 and at most 1000 m/s, "
            "got 1e9");
  EXPECT_EQ(invalid_message(with_profile("{vmax: 1, accel: 1e5}")),
            "tests/x.yaml:6: robots[0].profile.accel: must be a number > 0 and at most 1e4 m/s^2, "
            "got 1e5");
  EXPECT_EQ(invalid_message("collmap: 1\ntolerance: 1e-12\nrobots:\n" + robot_lines()),
            "tests/x.yaml:2: tolerance: must be a number from 1e-9 to 0.1 m, got 1e-12");
  EXPECT_EQ(invalid_message(with_robot(robot_lines() + "    limits: {max_translation: 1e4}\n")),
            "tests/x.yaml:7: robots[0].limits.max_translation: must be a number from 0 to 100 m, "
            "got 1e4");
  EXPECT_EQ(invalid_message(with_robot(robot_lines() + "    limits: {max_delay: 1e9}\n")),
            "tests/x.yaml:7: robots[0].limits.max_delay: must be a number from 0 to 1e6 s, got "
            "1e9");
}

TEST(ScenarioTest, RecordsWhereTheServoPeriodWasWritten) {
  const Scenario s = parse_scenario("collmap: 1\nservo_period: 0.02\nrobots:\n" + robot_lines(),
                                    "tests/x.yaml");
  EXPECT_EQ(s.servo_period_where.describe(), "tests/x.yaml:2: servo_period");
  // Not written: the default is cited at the top of the file.
  EXPECT_EQ(parse_scenario(with_robot(robot_lines()), "tests/x.yaml").servo_period_where.describe(),
            "tests/x.yaml:1: servo_period");
}

}  // namespace
}  // namespace collmap

namespace collmap {
namespace {

const char* kPadded =
    "collmap: 1\n"
    "padding: 0.05\n"
    "robots:\n"
    "  - name: r1\n"
    "    shape: {type: disc, radius: 0.3}\n"
    "    path: {type: line, points: [[0, 0], [2, 0]]}\n"
    "    profile: {vmax: 1, accel: 0.5}\n"
    "  - name: r2\n"
    "    shape: {type: box, size: [0.4, 0.3, 1]}\n"
    "    path: {type: line, points: [[1, -1], [1, 1]]}\n"
    "    profile: {vmax: 1, accel: 0.5}\n"
    "    padding: 0.1\n"
    "obstacles:\n"
    "  - {shape: {type: box, size: [1, 1, 1]}, position: [3, 3], padding: 0}\n"
    "  - {shape: {type: box, size: [1, 1, 1]}, position: [5, 3]}\n";

TEST(ScenarioPaddingTest, ReadsTopLevelAndPerBodyPaddings) {
  const Scenario s = parse_scenario(kPadded, "tests/x.yaml");
  EXPECT_EQ(s.padding, 0.05);
  EXPECT_FALSE(s.robots[0].padding.has_value());
  EXPECT_EQ(padding_of(s, s.robots[0]), 0.05);
  EXPECT_EQ(padding_of(s, s.robots[1]), 0.1);
  EXPECT_EQ(padding_of(s, s.obstacles[0]), 0.0);  // its own 0 overrides the top level
  EXPECT_EQ(padding_of(s, s.obstacles[1]), 0.05);
}

TEST(ScenarioPaddingTest, DefaultsToZero) {
  const Scenario s = parse_scenario(
      "collmap: 1\nrobots:\n  - name: r1\n    shape: {type: disc, radius: 0.3}\n"
      "    path: {type: line, points: [[0, 0], [2, 0]]}\n    profile: {vmax: 1, accel: 0.5}\n",
      "tests/x.yaml");
  EXPECT_EQ(s.padding, 0.0);
  EXPECT_EQ(padding_of(s, s.robots[0]), 0.0);
  // And the writer adds no key for it.
  EXPECT_EQ(format_scenario(s).find("padding"), std::string::npos);
}

TEST(ScenarioPaddingTest, WriterKeepsEveryPadding) {
  const Scenario s = parse_scenario(kPadded, "tests/x.yaml");
  const Scenario back = parse_scenario(format_scenario(s), "tests/y.yaml");
  EXPECT_EQ(back.padding, 0.05);
  EXPECT_FALSE(back.robots[0].padding.has_value());
  ASSERT_TRUE(back.robots[1].padding.has_value());
  EXPECT_EQ(*back.robots[1].padding, 0.1);
  ASSERT_TRUE(back.obstacles[0].padding.has_value());
  EXPECT_EQ(*back.obstacles[0].padding, 0.0);
  EXPECT_FALSE(back.obstacles[1].padding.has_value());
}

TEST(ScenarioPaddingTest, RefusesBadPaddingsWithFileLineKeyAndValue) {
  const auto with = [](const std::string& top, const std::string& robot,
                       const std::string& obstacle) {
    return "collmap: 1\n" + top +
           "robots:\n"
           "  - name: r1\n"
           "    shape: {type: disc, radius: 0.3}\n"
           "    path: {type: line, points: [[0, 0], [2, 0]]}\n"
           "    profile: {vmax: 1, accel: 0.5}\n" +
           robot + "obstacles:\n  - {shape: {type: box, size: [1, 1, 1]}, position: [3, 3]" +
           obstacle + "}\n";
  };
  EXPECT_EQ(invalid_message(with("padding: -0.1\n", "", "")),
            "tests/x.yaml:2: padding: must be a number >= 0 m, got -0.1");
  EXPECT_EQ(invalid_message(with("padding: .nan\n", "", "")),
            "tests/x.yaml:2: padding: must be a finite number, got nan");
  EXPECT_EQ(invalid_message(with("padding: .inf\n", "", "")),
            "tests/x.yaml:2: padding: must be a finite number, got inf");
  EXPECT_EQ(invalid_message(with("padding: 20\n", "", "")),
            "tests/x.yaml:2: padding: must be a number from 0 to 10 m, got 20");
  EXPECT_EQ(invalid_message(with("padding: '0.1'\n", "", "")),
            "tests/x.yaml:2: padding: expected a number, got '0.1' (quoted)");
  EXPECT_EQ(invalid_message(with("", "    padding: -1\n", "")),
            "tests/x.yaml:7: robots[0].padding: must be a number >= 0 m, got -1");
  EXPECT_EQ(invalid_message(with("", "", ", padding: 11")),
            "tests/x.yaml:8: obstacles[0].padding: must be a number from 0 to 10 m, got 11");
}

// A resolved scenario written into another folder keeps pointing at the same URDF file and
// package folders: they are written relative to the new file's folder.
TEST(ScenarioTest, UrdfPathsAreWrittenRelativeToTheFileTheyGoInto) {
  namespace fs = std::filesystem;
  const test_support::TempFolder dir("scenario_urdf_paths");
  const std::string text = with_shape("{type: urdf, file: robots/r.urdf, package_paths: [pkgs]}");
  const Scenario s = parse_scenario(text, dir.file("in/s.yaml"));
  const std::string out_file = dir.file("out/deeper/resolved.yaml");
  const std::string written = format_scenario_for(s, out_file);
  EXPECT_NE(written.find("file: ../../in/robots/r.urdf,"), std::string::npos) << written;
  EXPECT_NE(written.find("package_paths: [../../in/pkgs]"), std::string::npos) << written;
  const Scenario back = parse_scenario(written, out_file);
  const auto same = [](const std::string& a, const std::string& b) {
    return fs::absolute(a).lexically_normal() == fs::absolute(b).lexically_normal();
  };
  EXPECT_TRUE(same(back.robots[0].shape.file, s.robots[0].shape.file))
      << back.robots[0].shape.file << " vs " << s.robots[0].shape.file;
  ASSERT_EQ(back.robots[0].shape.package_paths.size(), 1U);
  EXPECT_TRUE(same(back.robots[0].shape.package_paths[0], s.robots[0].shape.package_paths[0]));
  // Written absolute, kept absolute.
  const Scenario abs = parse_scenario(with_shape("{type: urdf, file: /opt/r.urdf}"),
                                      dir.file("in/s.yaml"));
  EXPECT_NE(format_scenario_for(abs, out_file).find("file: /opt/r.urdf}"), std::string::npos);
}

}  // namespace
}  // namespace collmap
