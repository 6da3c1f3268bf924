// SPDX-License-Identifier: MIT
// The checks of path and shape specs: one set, so that a spec written in a file and the same
// spec built in code are refused with the same words.
#include <collmap/core/scenario.hpp>
#include <collmap/core/spec_checks.hpp>

#include "support/invalid_input.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace collmap {
namespace {

using test_support::invalid_input_message;

/// The message of the reader for a one-robot scenario with this shape and path (lines 4, 5).
std::string reader_message(const std::string& shape, const std::string& path) {
  const std::string text = "collmap: 1\nrobots:\n  - name: r1\n    shape: " + shape +
                           "\n    path: " + path + "\n    profile: {vmax: 1, accel: 0.5}\n";
  return invalid_input_message([&] { parse_scenario(text, "x.yaml"); });
}

const char* const kDisc = "{type: disc, radius: 0.3}";
const char* const kLine = "{type: line, points: [[0, 0], [1, 0]]}";

/// What remains of a message after "x.yaml:N: robots[0].<part>": the key and the words.
std::string after_line(const std::string& message) {
  const auto colon = message.find(": ");
  return colon == std::string::npos ? message : message.substr(colon + 2);
}

PathSpec path_in_code(PathSpec::Type type, std::vector<Vec3> points) {
  PathSpec p;
  p.type = type;
  p.points = std::move(points);
  p.where = SourceRef{"x.yaml", 5, "robots[0].path"};
  return p;
}

ShapeSpec polygon_in_code(std::vector<Vec2> points) {
  ShapeSpec s;
  s.type = ShapeSpec::Type::Polygon;
  s.points = std::move(points);
  s.where = SourceRef{"x.yaml", 4, "robots[0].shape"};
  return s;
}

TEST(SpecChecksTest, AFileAndCodeGetTheSameWordsForTheSamePath) {
  struct Case {
    const char* yaml;
    PathSpec spec;
  };
  const Vec3 o(0, 0, 0), a(1, 0, 0), b(2, 0, 0);
  const std::vector<Case> cases = {
      {"{type: line, points: [[0, 0], [1, 0], [2, 0]]}", path_in_code(PathSpec::Type::Line, {o, a, b})},
      {"{type: bezier, points: [[0, 0], [1, 0]]}", path_in_code(PathSpec::Type::Bezier, {o, a})},
      {"{type: polyline, points: [[1, 0], [1, 0]]}", path_in_code(PathSpec::Type::Polyline, {a, a})},
      {"{type: spline, points: [[0, 0], [1, 0], [1, 0]]}",
       path_in_code(PathSpec::Type::Spline, {o, a, a})},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.yaml);
    const std::string from_file = reader_message(kDisc, c.yaml);
    const std::string from_code = invalid_input_message([&] { check_path_spec(c.spec); });
    EXPECT_EQ(after_line(from_file), after_line(from_code));
    EXPECT_EQ(from_file.rfind("x.yaml:5: robots[0].path.points: ", 0), 0U) << from_file;
  }
  EXPECT_EQ(invalid_input_message([&] { check_path_spec(cases[3].spec); }),
            "x.yaml:5: robots[0].path.points: spline points[2] repeats points[1]; a spline needs "
            "distinct consecutive points");
}

TEST(SpecChecksTest, AFileAndCodeGetTheSameWordsForTheSamePolygon) {
  struct Case {
    const char* yaml;
    std::vector<Vec2> points;
    const char* words;
  };
  const std::vector<Case> cases = {
      {"[[0, 0], [1, 0]]", {{0, 0}, {1, 0}}, "a polygon needs at least 3 points, got 2"},
      {"[[0, 0], [0, 1], [1, 0]]", {{0, 0}, {0, 1}, {1, 0}},
       "polygon points are clockwise; list them counter-clockwise"},
      {"[[0, 0], [1, 0], [1, 0], [0, 1]]", {{0, 0}, {1, 0}, {1, 0}, {0, 1}},
       "polygon points[2] repeats points[1]"},
      {"[[0, 0], [2, 0], [1, 0.2], [2, 2], [0, 2]]", {{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}},
       "polygon is not convex at points[2]"},
      {"[[0, 0], [1, 0], [1, 0.0005], [0, 0.0005]]", {{0, 0}, {1, 0}, {1, 0.0005}, {0, 0.0005}},
       "polygon is 0.0005 m wide across points[0]-points[1]; the thinnest body collmap takes is "
       "0.001 m"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.yaml);
    const std::string from_file =
        reader_message(std::string("{type: polygon, points: ") + c.yaml + "}", kLine);
    const std::string from_code =
        invalid_input_message([&] { check_shape_spec(polygon_in_code(c.points)); });
    EXPECT_EQ(from_file, std::string("x.yaml:4: robots[0].shape.points: ") + c.words);
    EXPECT_EQ(from_code, from_file);
  }
}

TEST(SpecChecksTest, CodeBuiltSpecsMeetTheLimitsOfTheFileFormat) {
  PathSpec arc;
  arc.type = PathSpec::Type::Arc;
  arc.radius = 1.0;
  arc.start_deg = 0.0;
  arc.end_deg = 4000.0;
  EXPECT_EQ(invalid_input_message([&] { check_path_spec(arc); }),
            "end_deg: must be a number from -3600 to 3600 degrees, got 4000");
  arc.start_deg = -2000.0;
  arc.end_deg = 2000.0;
  EXPECT_EQ(invalid_input_message([&] { check_path_spec(arc); }),
            "end_deg: the arc sweeps 4000 degrees from start_deg -2000; the limit is 3600 (ten "
            "turns)");
  arc.end_deg = 90.0;
  arc.radius = 2e6;
  EXPECT_EQ(invalid_input_message([&] { check_path_spec(arc); }),
            "radius: must be a number > 0 and at most 1e6 m, got 2e+06");

  PathSpec far = path_in_code(PathSpec::Type::Line, {Vec3(0, 0, 0), Vec3(2e6, 0, 0)});
  EXPECT_EQ(invalid_input_message([&] { check_path_spec(far); }),
            "x.yaml:5: robots[0].path.points[1]: coordinates must be from -1e6 to 1e6 m, got "
            "[2e+06, 0, 0]");
  PathSpec many = path_in_code(PathSpec::Type::Polyline, {});
  for (std::size_t i = 0; i <= ScenarioLimits::kMaxPathPoints; ++i) {
    many.points.emplace_back(static_cast<double>(i), 0.0, 0.0);
  }
  EXPECT_EQ(invalid_input_message([&] { check_path_spec(many); }),
            "x.yaml:5: robots[0].path.points: the path holds 10001 points; the limit is 10000");

  ShapeSpec capsule;
  capsule.type = ShapeSpec::Type::Capsule;
  capsule.radius = 0.5;
  capsule.height = 0.8;
  EXPECT_EQ(invalid_input_message([&] { check_shape_spec(capsule); }),
            "height: a capsule's height includes both caps and must be at least 2 * radius = 1 m, "
            "got 0.8");
  ShapeSpec box;
  box.type = ShapeSpec::Type::Box;
  box.size = Vec3(1.0, 2000.0, 1.0);
  EXPECT_EQ(invalid_input_message([&] { check_shape_spec(box); }),
            "size[1]: must be a number from 0.001 to 1000 m (the sizes of bodies collmap takes), "
            "got 2000");
  ShapeSpec mesh;
  mesh.type = ShapeSpec::Type::Mesh;
  mesh.file = "robot.stl";
  mesh.offset = Vec3(0.0, 0.0, std::numeric_limits<double>::infinity());
  EXPECT_EQ(invalid_input_message([&] { check_shape_spec(mesh); }),
            "offset[2]: must be a finite number, got inf");
  mesh.offset = Vec3::Zero();
  mesh.file.clear();
  EXPECT_EQ(invalid_input_message([&] { check_shape_spec(mesh); }), "file: must name a mesh file");
}

TEST(SpecChecksTest, GoodSpecsPass) {
  EXPECT_NO_THROW(check_path_spec(
      path_in_code(PathSpec::Type::Bezier, {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 1, 0), Vec3(3, 0, 0)})));
  EXPECT_NO_THROW(check_shape_spec(polygon_in_code({{0, 0}, {1, 0}, {1, 1}, {0, 1}})));
  ShapeSpec capsule;
  capsule.type = ShapeSpec::Type::Capsule;
  capsule.radius = 0.5;
  capsule.height = 1.0;  // two caps and nothing between: a sphere
  EXPECT_NO_THROW(check_shape_spec(capsule));
}

}  // namespace
}  // namespace collmap
