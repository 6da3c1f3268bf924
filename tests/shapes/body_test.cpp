// SPDX-License-Identifier: MIT
// Primitive bodies: where each sits in its frame, footprints, radii, and bad dimensions.
#include <collmap/shapes/body.hpp>

#include "shape_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace collmap::shapes {
namespace {

constexpr double kPi = 3.14159265358979323846;

using test::spec;

ShapeSpec round_spec(ShapeSpec::Type type, double radius, double height = 1.0) {
  ShapeSpec s = spec(type);
  s.radius = radius;
  s.height = height;
  return s;
}

ShapeSpec box_spec(const Vec3& size) {
  ShapeSpec s = spec(ShapeSpec::Type::Box);
  s.size = size;
  return s;
}

ShapeSpec polygon_spec(std::vector<Vec2> points, double height = 1.0) {
  ShapeSpec s = spec(ShapeSpec::Type::Polygon);
  s.points = std::move(points);
  s.height = height;
  return s;
}

std::string invalid_message(const ShapeSpec& s) {
  try {
    Body::from_spec(s);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no InvalidInput thrown)";
}

void expect_bounds(const Body& body, const Vec3& min, const Vec3& max) {
  const Bounds b = body.local_bounds();
  for (Eigen::Index i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(b.min[i], min[i]) << "min[" << i << "]";
    EXPECT_DOUBLE_EQ(b.max[i], max[i]) << "max[" << i << "]";
  }
}

/// Twice the signed area of a polygon (> 0 counter-clockwise).
double area2(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - u.y() * v.x();
  }
  return a;
}

/// Every turn of the polygon is a strict left turn.
bool strictly_convex_ccw(const std::vector<Vec2>& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 e1 = p[(i + 1) % p.size()] - p[i];
    const Vec2 e2 = p[(i + 2) % p.size()] - p[(i + 1) % p.size()];
    if (!(e1.x() * e2.y() - e1.y() * e2.x() > 0.0)) return false;
  }
  return true;
}

TEST(BodyTest, DiscStandsOnItsFrameOrigin) {
  const Body d = Body::from_spec(round_spec(ShapeSpec::Type::Disc, 0.3, 0.5));
  EXPECT_EQ(d.type(), ShapeSpec::Type::Disc);
  expect_bounds(d, Vec3(-0.3, -0.3, 0.0), Vec3(0.3, 0.3, 0.5));
  EXPECT_EQ(d.radius_about_z(), 0.3);
  EXPECT_EQ(d.triangle_count(), 0U);
  EXPECT_TRUE(d.mesh().triangles.empty());
  EXPECT_TRUE(d.collision_mesh().triangles.empty());
}

TEST(BodyTest, DiscFootprintIsA64GonTangentToTheCircle) {
  const double r = 0.3;
  const std::vector<Vec2> hull =
      Body::from_spec(round_spec(ShapeSpec::Type::Disc, r)).footprint_hull();
  ASSERT_EQ(hull.size(), 64U);
  EXPECT_TRUE(strictly_convex_ccw(hull));
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2& a = hull[i];
    const Vec2& b = hull[(i + 1) % hull.size()];
    // The distance from the centre to each edge's line is the radius: the circle is inside.
    const Vec2 edge = (b - a).normalized();
    const double to_line = std::abs(a.x() * edge.y() - a.y() * edge.x());
    EXPECT_NEAR(to_line, r, 1e-15);
    EXPECT_NEAR(a.norm(), r / std::cos(kPi / 64), 1e-15);
  }
  // Area just above the circle's.
  EXPECT_GT(0.5 * area2(hull), kPi * r * r);
  EXPECT_LT(0.5 * area2(hull), kPi * r * r * 1.001);
}

TEST(BodyTest, BoxIsCentredInXyAndStandsOnItsFrameOrigin) {
  const Body b = Body::from_spec(box_spec(Vec3(0.8, 0.5, 0.4)));
  expect_bounds(b, Vec3(-0.4, -0.25, 0.0), Vec3(0.4, 0.25, 0.4));
  EXPECT_DOUBLE_EQ(b.radius_about_z(), std::hypot(0.4, 0.25));
  const std::vector<Vec2> hull = b.footprint_hull();
  ASSERT_EQ(hull.size(), 4U);
  EXPECT_EQ(hull[0], Vec2(-0.4, -0.25));
  EXPECT_EQ(hull[1], Vec2(0.4, -0.25));
  EXPECT_EQ(hull[2], Vec2(0.4, 0.25));
  EXPECT_EQ(hull[3], Vec2(-0.4, 0.25));
}

TEST(BodyTest, SphereIsCentredOnItsFrameOrigin) {
  const Body s = Body::from_spec(round_spec(ShapeSpec::Type::Sphere, 0.25));
  expect_bounds(s, Vec3::Constant(-0.25), Vec3::Constant(0.25));
  EXPECT_EQ(s.radius_about_z(), 0.25);
  EXPECT_EQ(s.footprint_hull().size(), 64U);
}

TEST(BodyTest, CylinderAndCapsuleStandOnTheirFrameOrigin) {
  const Body c = Body::from_spec(round_spec(ShapeSpec::Type::Cylinder, 0.2, 1.8));
  expect_bounds(c, Vec3(-0.2, -0.2, 0.0), Vec3(0.2, 0.2, 1.8));
  const Body k = Body::from_spec(round_spec(ShapeSpec::Type::Capsule, 0.15, 1.2));
  expect_bounds(k, Vec3(-0.15, -0.15, 0.0), Vec3(0.15, 0.15, 1.2));  // height includes the caps
  EXPECT_EQ(k.radius_about_z(), 0.15);
  EXPECT_EQ(k.footprint_hull().size(), 64U);
  // A capsule exactly 2 radius high is a sphere resting on the origin.
  const Body ball = Body::from_spec(round_spec(ShapeSpec::Type::Capsule, 0.5, 1.0));
  expect_bounds(ball, Vec3(-0.5, -0.5, 0.0), Vec3(0.5, 0.5, 1.0));
}

TEST(BodyTest, PolygonIsAPrismFromZeroToItsHeight) {
  // A collinear point on the first edge is dropped from the footprint.
  const Body p = Body::from_spec(polygon_spec(
      {Vec2(-0.4, -0.3), Vec2(0.0, -0.3), Vec2(0.4, -0.3), Vec2(0.5, 0.1), Vec2(0, 0.4)}, 0.7));
  expect_bounds(p, Vec3(-0.4, -0.3, 0.0), Vec3(0.5, 0.4, 0.7));
  EXPECT_DOUBLE_EQ(p.radius_about_z(), std::hypot(0.5, 0.1));
  const std::vector<Vec2> hull = p.footprint_hull();
  ASSERT_EQ(hull.size(), 4U);
  EXPECT_EQ(hull[0], Vec2(-0.4, -0.3));
  EXPECT_EQ(hull[1], Vec2(0.4, -0.3));
  EXPECT_EQ(hull[2], Vec2(0.5, 0.1));
  EXPECT_EQ(hull[3], Vec2(0, 0.4));
}

TEST(BodyTest, CopiesShareTheirImplementation) {
  const Body a = Body::from_spec(box_spec(Vec3(1, 1, 1)));
  const Body b = a;  // NOLINT(performance-unnecessary-copy-initialization)
  EXPECT_EQ(&a.impl(), &b.impl());
}

TEST(BodyTest, PlacementTurnsAboutZThenMoves) {
  const Placement p = placement(Vec3(1, 2, 3), kPi / 2);
  const Vec3 x = p * Vec3(1, 0, 0);
  EXPECT_NEAR(x.x(), 1.0, 1e-15);
  EXPECT_NEAR(x.y(), 3.0, 1e-15);
  EXPECT_NEAR(x.z(), 3.0, 1e-15);
  EXPECT_TRUE(p.linear().isApprox(Eigen::Matrix3d(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()))));
}

TEST(BodyTest, RefusesBadDimensions) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(invalid_message(round_spec(ShapeSpec::Type::Disc, -0.3)),
            "s.yaml:7: robots[1].shape.radius: must be a number > 0 m, got -0.3");
  EXPECT_EQ(invalid_message(round_spec(ShapeSpec::Type::Cylinder, 0.3, 0.0)),
            "s.yaml:7: robots[1].shape.height: must be a number > 0 m, got 0");
  EXPECT_EQ(invalid_message(round_spec(ShapeSpec::Type::Sphere, nan)),
            "s.yaml:7: robots[1].shape.radius: must be a number > 0 m, got nan");
  EXPECT_EQ(invalid_message(box_spec(Vec3(1, 0, 1))),
            "s.yaml:7: robots[1].shape.size[1]: must be a number > 0 m, got 0");
  EXPECT_EQ(invalid_message(box_spec(Vec3(1, 1, std::numeric_limits<double>::infinity()))),
            "s.yaml:7: robots[1].shape.size[2]: must be a number > 0 m, got inf");
  EXPECT_EQ(invalid_message(round_spec(ShapeSpec::Type::Capsule, 0.3, 0.5)),
            "s.yaml:7: robots[1].shape.height: a capsule's height includes both caps and must be "
            "at least 2 * radius = 0.6 m, got 0.5");
  EXPECT_EQ(invalid_message(polygon_spec({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1)}, -1.0)),
            "s.yaml:7: robots[1].shape.height: must be a number > 0 m, got -1");
}

TEST(BodyTest, RefusesBadPolygons) {
  EXPECT_EQ(invalid_message(polygon_spec({Vec2(0, 0), Vec2(1, 0)})),
            "s.yaml:7: robots[1].shape.points: a polygon needs at least 3 points, got 2");
  EXPECT_EQ(invalid_message(polygon_spec({Vec2(0, 0), Vec2(1, 1), Vec2(1, 0)})),
            "s.yaml:7: robots[1].shape.points: polygon points are clockwise; list them "
            "counter-clockwise");
  EXPECT_EQ(invalid_message(polygon_spec({Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)})),
            "s.yaml:7: robots[1].shape.points: polygon has zero area");
  EXPECT_EQ(invalid_message(polygon_spec({Vec2(0, 0), Vec2(2, 0), Vec2(1, 0.5), Vec2(1, 2)})),
            "s.yaml:7: robots[1].shape.points: polygon is not convex at points[2]");
  std::vector<Vec2> star;  // a pentagram: every turn to the left, but it winds twice
  for (int i = 0; i < 5; ++i) star.emplace_back(std::cos(0.8 * kPi * i), std::sin(0.8 * kPi * i));
  EXPECT_EQ(invalid_message(polygon_spec(star)),
            "s.yaml:7: robots[1].shape.points: polygon is not simple: its edges cross");
  EXPECT_EQ(invalid_message(polygon_spec(
                {Vec2(0, 0), Vec2(1, 0), Vec2(std::numeric_limits<double>::quiet_NaN(), 1)})),
            "s.yaml:7: robots[1].shape.points[2]: coordinates must be finite numbers");
}

}  // namespace
}  // namespace collmap::shapes
