// SPDX-License-Identifier: MIT
// The planar and spatial convex hulls (white-box: shapes/src/convex_hull_internal.hpp), against
// their defining properties and brute-force oracles, with fixed seeds.
#include "convex_hull_internal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace collmap::shapes::internal {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Checks that `hull` is a closed, consistently oriented, convex triangle mesh that contains
/// every point, built from input points; returns its volume.
double check_hull(const TriangleMesh& hull, const std::vector<Vec3>& points) {
  EXPECT_FALSE(hull.triangles.empty());
  // Every directed edge once, and its reverse once: closed and consistently oriented.
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : hull.triangles) {
    for (int k = 0; k < 3; ++k) {
      ++edges[{t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]}];
    }
  }
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1) << edge.first << "->" << edge.second;
    EXPECT_EQ(edges.count({edge.second, edge.first}), 1U) << edge.first << "->" << edge.second;
  }
  // Euler: V - E + F = 2 for a sphere-like surface.
  const long v = static_cast<long>(hull.vertices.size());
  const long e = static_cast<long>(edges.size()) / 2;
  const long f = static_cast<long>(hull.triangles.size());
  EXPECT_EQ(v - e + f, 2);
  // Vertices are input points.
  for (const Vec3& p : hull.vertices) {
    EXPECT_NE(std::find(points.begin(), points.end(), p), points.end());
  }
  // Every point is inside or on every face's plane (outward normals).
  double extent = 0.0;
  for (const Vec3& p : points) extent = std::max(extent, p.cwiseAbs().maxCoeff());
  const double tolerance = 1e-9 * std::max(1.0, extent);
  double volume = 0.0;
  for (const auto& t : hull.triangles) {
    const Vec3& a = hull.vertices[static_cast<std::size_t>(t[0])];
    const Vec3& b = hull.vertices[static_cast<std::size_t>(t[1])];
    const Vec3& c = hull.vertices[static_cast<std::size_t>(t[2])];
    const Vec3 n = (b - a).cross(c - a);
    EXPECT_GT(n.norm(), 0.0);
    const Vec3 unit = n.normalized();
    double worst = -1.0;
    for (const Vec3& p : points) worst = std::max(worst, unit.dot(p - a));
    EXPECT_LE(worst, tolerance);
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

TEST(ConvexHull3dTest, CubeWithInsideAndFacePointsHasEightCorners) {
  std::vector<Vec3> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 200; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  for (int i = 0; i < 50; ++i) points.emplace_back(u(rng), u(rng), 1.0);  // on the top face
  for (int i = 0; i < 50; ++i) points.emplace_back(0.0, u(rng), 0.5);     // on a side face
  const TriangleMesh hull = convex_hull_3d(points);
  EXPECT_EQ(hull.vertices.size(), 8U);
  EXPECT_EQ(hull.triangles.size(), 12U);
  EXPECT_NEAR(check_hull(hull, points), 1.0, 1e-12);
}

TEST(ConvexHull3dTest, GridPointsWithManyCoplanarOnes) {
  std::vector<Vec3> points;
  for (int x = 0; x < 5; ++x) {
    for (int y = 0; y < 5; ++y) {
      for (int z = 0; z < 5; ++z) points.emplace_back(0.1 * x, 0.2 * y, 0.3 * z);
    }
  }
  const TriangleMesh hull = convex_hull_3d(points);
  EXPECT_EQ(hull.vertices.size(), 8U);
  EXPECT_NEAR(check_hull(hull, points), 0.4 * 0.8 * 1.2, 1e-12);
}

TEST(ConvexHull3dTest, RandomBallPointsMatchABruteForceOfExtremePoints) {
  std::mt19937 rng(42);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> points;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 dir = Vec3(g(rng), g(rng), g(rng)).normalized();
    points.push_back(Vec3(0.3, -2.0, 5.0) + std::cbrt(u(rng)) * 1.7 * dir);
  }
  const TriangleMesh hull = convex_hull_3d(points);
  check_hull(hull, points);
  // The farthest point in any direction is a hull vertex.
  for (int k = 0; k < 500; ++k) {
    const Vec3 dir(g(rng), g(rng), g(rng));
    const auto best =
        std::max_element(points.begin(), points.end(),
                         [&](const Vec3& a, const Vec3& b) { return dir.dot(a) < dir.dot(b); });
    EXPECT_NE(std::find(hull.vertices.begin(), hull.vertices.end(), *best), hull.vertices.end());
  }
}

TEST(ConvexHull3dTest, PointsOnASphereAreAllVertices) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> points;
  for (int i = 0; i < 1000; ++i) points.push_back(Vec3(g(rng), g(rng), g(rng)).normalized());
  const TriangleMesh hull = convex_hull_3d(points);
  EXPECT_EQ(hull.vertices.size(), points.size());
  const double volume = check_hull(hull, points);
  EXPECT_LT(volume, 4.0 / 3.0 * kPi);
  EXPECT_GT(volume, 0.98 * 4.0 / 3.0 * kPi);
}

TEST(ConvexHull3dTest, RepeatedPointsAndATinyScale) {
  std::vector<Vec3> points;
  for (int rep = 0; rep < 3; ++rep) {
    points.emplace_back(0, 0, 0);
    points.emplace_back(1e-3, 0, 0);
    points.emplace_back(0, 1e-3, 0);
    points.emplace_back(0, 0, 1e-3);
  }
  const TriangleMesh hull = convex_hull_3d(points);
  EXPECT_EQ(hull.vertices.size(), 4U);
  EXPECT_NEAR(check_hull(hull, points), 1e-9 / 6.0, 1e-20);
}

TEST(ConvexHull3dTest, FlatOrTooFewPointsGiveNoHull) {
  EXPECT_TRUE(convex_hull_3d({}).triangles.empty());
  EXPECT_TRUE(convex_hull_3d({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}).triangles.empty());
  std::vector<Vec3> plane;
  for (int i = 0; i < 20; ++i) plane.emplace_back(std::cos(i), std::sin(i), 2.0);
  EXPECT_TRUE(convex_hull_3d(plane).triangles.empty());
  std::vector<Vec3> line;
  for (int i = 0; i < 20; ++i) line.emplace_back(i, 2.0 * i, -i);
  EXPECT_TRUE(convex_hull_3d(line).triangles.empty());
  EXPECT_TRUE(convex_hull_3d(std::vector<Vec3>(10, Vec3(1, 2, 3))).triangles.empty());
}

TEST(ConvexHull2dTest, DropsInsideCollinearAndRepeatedPoints) {
  const std::vector<Vec2> hull =
      convex_hull_2d({Vec2(1, 1), Vec2(0, 0), Vec2(2, 0), Vec2(1, 0), Vec2(2, 2), Vec2(0, 2),
                      Vec2(0, 2), Vec2(0.5, 1.5), Vec2(2, 1)});
  ASSERT_EQ(hull.size(), 4U);
  EXPECT_EQ(hull[0], Vec2(0, 0));
  EXPECT_EQ(hull[1], Vec2(2, 0));
  EXPECT_EQ(hull[2], Vec2(2, 2));
  EXPECT_EQ(hull[3], Vec2(0, 2));
}

TEST(ConvexHull2dTest, RandomPointsAreInsideTheCounterClockwiseHull) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec2> points;
  for (int i = 0; i < 2000; ++i) points.emplace_back(g(rng), 0.3 * g(rng));
  const std::vector<Vec2> hull = convex_hull_2d(points);
  ASSERT_GE(hull.size(), 3U);
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2& a = hull[i];
    const Vec2& b = hull[(i + 1) % hull.size()];
    const Vec2& c = hull[(i + 2) % hull.size()];
    EXPECT_GT((b - a).x() * (c - b).y() - (b - a).y() * (c - b).x(), 0.0);  // strict left turn
    for (const Vec2& p : points) {
      EXPECT_GE((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x(), -1e-12);
    }
  }
}

TEST(ConvexHull2dTest, DegenerateInputs) {
  EXPECT_TRUE(convex_hull_2d({}).empty());
  EXPECT_EQ(convex_hull_2d({Vec2(1, 1), Vec2(1, 1)}).size(), 1U);
  const std::vector<Vec2> line = convex_hull_2d({Vec2(0, 0), Vec2(2, 2), Vec2(1, 1)});
  ASSERT_EQ(line.size(), 2U);
  EXPECT_EQ(line[0], Vec2(0, 0));
  EXPECT_EQ(line[1], Vec2(2, 2));
}

}  // namespace
}  // namespace collmap::shapes::internal
