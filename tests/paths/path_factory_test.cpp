// SPDX-License-Identifier: MIT
#include <collmap/paths/path_factory.hpp>

#include <collmap/core/error.hpp>
#include <collmap/paths/arc_path.hpp>
#include <collmap/paths/bezier_path.hpp>
#include <collmap/paths/line_path.hpp>
#include <collmap/paths/polyline_path.hpp>
#include <collmap/paths/spline_path.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace collmap::paths {
namespace {

constexpr double kPi = 3.14159265358979323846;

PathSpec spec_of(PathSpec::Type type, std::vector<Vec3> points) {
  PathSpec spec;
  spec.type = type;
  spec.points = std::move(points);
  spec.where = SourceRef{"s.yaml", 7, "robots[0].path"};
  return spec;
}

PathSpec arc_spec(double radius, double start_deg, double end_deg) {
  PathSpec spec = spec_of(PathSpec::Type::Arc, {});
  spec.center = Vec3(1, 2, 0);
  spec.radius = radius;
  spec.start_deg = start_deg;
  spec.end_deg = end_deg;
  return spec;
}

/// The message make_path throws for spec ("" when it does not throw).
std::string error_of(const PathSpec& spec) {
  try {
    make_path(spec);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(PathFactoryTest, BuildsEveryType) {
  const std::vector<Vec3> four = {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, -1, 0), Vec3(3, 0, 1)};
  const PathPtr line = make_path(spec_of(PathSpec::Type::Line, {Vec3(0, 0, 0), Vec3(3, 4, 0)}));
  EXPECT_NE(dynamic_cast<const LinePath*>(line.get()), nullptr);
  EXPECT_DOUBLE_EQ(line->length(), 5.0);
  const PathPtr polyline = make_path(spec_of(PathSpec::Type::Polyline, four));
  EXPECT_NE(dynamic_cast<const PolylinePath*>(polyline.get()), nullptr);
  EXPECT_EQ(polyline->linear_vertices(), four);
  const PathPtr spline = make_path(spec_of(PathSpec::Type::Spline, four));
  EXPECT_NE(dynamic_cast<const SplinePath*>(spline.get()), nullptr);
  EXPECT_EQ(spline->goal(), four.back());
  const PathPtr bezier = make_path(spec_of(PathSpec::Type::Bezier, four));
  ASSERT_NE(dynamic_cast<const BezierPath*>(bezier.get()), nullptr);
  EXPECT_EQ(dynamic_cast<const BezierPath&>(*bezier).control_points()[2], four[2]);
}

TEST(PathFactoryTest, ArcAnglesAreInDegrees) {
  const PathPtr arc = make_path(arc_spec(2.0, 0.0, 90.0));
  ASSERT_NE(dynamic_cast<const ArcPath*>(arc.get()), nullptr);
  EXPECT_DOUBLE_EQ(arc->length(), kPi);
  EXPECT_TRUE(arc->goal().isApprox(Vec3(1, 4, 0)));
  EXPECT_DOUBLE_EQ(dynamic_cast<const ArcPath&>(*arc).end_angle(), kPi / 2);
  const PathPtr clockwise = make_path(arc_spec(1.0, 90.0, -90.0));
  EXPECT_TRUE(clockwise->point(0.5).isApprox(Vec3(2, 2, 0)));
}

TEST(PathFactoryTest, NamesTheWrongPointCount) {
  const std::vector<Vec3> three = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 1, 0)};
  EXPECT_EQ(error_of(spec_of(PathSpec::Type::Bezier, three)),
            "s.yaml:7: robots[0].path.points: a bezier needs exactly 4 points, got 3");
  EXPECT_EQ(error_of(spec_of(PathSpec::Type::Line, three)),
            "s.yaml:7: robots[0].path.points: a line needs exactly 2 points, got 3");
  EXPECT_EQ(error_of(spec_of(PathSpec::Type::Polyline, {Vec3(0, 0, 0)})),
            "s.yaml:7: robots[0].path.points: a polyline needs at least 2 points, got 1");
  EXPECT_EQ(error_of(spec_of(PathSpec::Type::Spline, {})),
            "s.yaml:7: robots[0].path.points: a spline needs at least 2 points, got 0");
}

TEST(PathFactoryTest, RefusesZeroLength) {
  const Vec3 p(1, 1, 0);
  for (const auto& [type, count] : {std::pair{PathSpec::Type::Line, 2},
                                    {PathSpec::Type::Polyline, 3},
                                    {PathSpec::Type::Spline, 2},
                                    {PathSpec::Type::Bezier, 4}}) {
    EXPECT_EQ(error_of(spec_of(type, std::vector<Vec3>(static_cast<std::size_t>(count), p))),
              "s.yaml:7: robots[0].path.points: path has zero length: all points coincide")
        << to_string(type);
  }
  EXPECT_EQ(error_of(arc_spec(1.0, 30.0, 30.0)),
            "s.yaml:7: robots[0].path.end_deg: must differ from start_deg, got 30 for both");
}

TEST(PathFactoryTest, NamesTheBadValue) {
  EXPECT_EQ(error_of(arc_spec(0.0, 0.0, 90.0)),
            "s.yaml:7: robots[0].path.radius: must be a number > 0 and at most 1e6 m, got 0");
  EXPECT_EQ(error_of(arc_spec(-1.5, 0.0, 90.0)),
            "s.yaml:7: robots[0].path.radius: must be a number > 0 and at most 1e6 m, got -1.5");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of(arc_spec(1.0, nan, 90.0)),
            "s.yaml:7: robots[0].path.start_deg: must be a finite number, got nan");
  EXPECT_EQ(error_of(spec_of(PathSpec::Type::Polyline, {Vec3(0, 0, 0), Vec3(nan, 0, 0)})),
            "s.yaml:7: robots[0].path.points[1]: coordinates must be finite numbers");
}

TEST(PathFactoryTest, MessagesWithoutASourceNameTheField) {
  PathSpec spec = spec_of(PathSpec::Type::Bezier, {Vec3(0, 0, 0)});
  spec.where = {};
  EXPECT_EQ(error_of(spec), "points: a bezier needs exactly 4 points, got 1");
}

}  // namespace
}  // namespace collmap::paths
