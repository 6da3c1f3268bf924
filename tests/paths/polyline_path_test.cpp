// SPDX-License-Identifier: MIT
#include <collmap/paths/polyline_path.hpp>

#include <collmap/core/error.hpp>

#include "paths/path_properties.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

namespace collmap::paths {
namespace {

// Segments of length 5 (3-4-5), 13 (5-12-13) and 3 (along z): 21 m in all.
const std::vector<Vec3> kPoints = {Vec3(0, 0, 0), Vec3(3, 4, 0), Vec3(8, 16, 0), Vec3(8, 16, 3)};

TEST(PolylinePathTest, ArcLengthIsTheSumOfSegmentLengths) {
  const PolylinePath path(kPoints);
  EXPECT_DOUBLE_EQ(path.length(), 21.0);
  ASSERT_EQ(path.vertex_lengths().size(), 4u);
  EXPECT_DOUBLE_EQ(path.vertex_lengths()[1], 5.0);
  EXPECT_DOUBLE_EQ(path.vertex_lengths()[2], 18.0);
  // A random polyline against the closed form computed here.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> coord(-10.0, 10.0);
  std::vector<Vec3> points;
  long double expected = 0.0L;
  for (int i = 0; i < 50; ++i) {
    points.emplace_back(coord(rng), coord(rng), coord(rng));
    if (i > 0)
      expected += checks::widen(points[points.size() - 1] - points[points.size() - 2]).norm();
  }
  EXPECT_NEAR(PolylinePath(points).length(), static_cast<double>(expected), 1e-13 * 50 * 20);
}

TEST(PolylinePathTest, LambdaIsProportionalToArcLength) {
  const PolylinePath path(kPoints);
  EXPECT_DOUBLE_EQ(path.lambda_at(5.0), 5.0 / 21.0);
  EXPECT_DOUBLE_EQ(path.s_at(0.5), 10.5);
  EXPECT_TRUE(path.point(5.0 / 21.0).isApprox(Vec3(3, 4, 0), 1e-15));
  EXPECT_TRUE(path.point_at(5.0 + 6.5).isApprox(Vec3(5.5, 10, 0), 1e-15));  // half of segment 2
  EXPECT_TRUE(path.point_at(19.5).isApprox(Vec3(8, 16, 1.5), 1e-15));
  EXPECT_EQ(path.start(), kPoints.front());
  EXPECT_EQ(path.goal(), kPoints.back());
  EXPECT_EQ(path.point(-0.5), kPoints.front());  // clamped
  EXPECT_EQ(path.lambda_at(30.0), 1.0);
}

TEST(PolylinePathTest, ArcLengthRoundTripsAtRandomPoints) {
  const auto e = checks::round_trip_errors(PolylinePath(kPoints));
  EXPECT_LE(e.s, 1e-15);
  EXPECT_LE(e.lambda, 1e-15);
}

TEST(PolylinePathTest, PointAtMovesAlongThePathAtUnitSpeed) {
  // Chords across a corner are shorter than ds; those are the only misses allowed.
  const PolylinePath path(kPoints);
  EXPECT_LE(checks::unit_speed_error(path), 1e-6);
}

TEST(PolylinePathTest, TangentIsTheSegmentDirection) {
  const PolylinePath path(kPoints);
  EXPECT_LE(checks::tangent_error(path), 1e-9);
  EXPECT_TRUE(path.tangent(0.0).isApprox(Vec3(0.6, 0.8, 0)));
  EXPECT_TRUE(path.tangent_at(5.0).isApprox(Vec3(5, 12, 0) / 13.0));  // the segment that starts
  EXPECT_TRUE(path.tangent(1.0).isApprox(Vec3(0, 0, 1)));
}

TEST(PolylinePathTest, LinearVerticesSkipConsecutiveDuplicates) {
  const PolylinePath path(
      {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(1, 2, 0), Vec3(0, 0, 0)});
  const std::vector<Vec3> expected = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 2, 0), Vec3(0, 0, 0)};
  EXPECT_EQ(path.linear_vertices(), expected);
  EXPECT_EQ(path.vertices(), expected);
  EXPECT_DOUBLE_EQ(path.length(), 3.0 + std::sqrt(5.0));
}

TEST(PolylinePathTest, TranslatesLikeAnyPath) {
  checks::expect_translates(std::make_shared<PolylinePath>(kPoints), Vec3(1.0, -2.0, 0.5));
}

TEST(PolylinePathTest, RefusesTooFewPoints) {
  try {
    PolylinePath path({Vec3(1, 1, 0)});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "polyline path: needs at least 2 points, got 1");
  }
}

TEST(PolylinePathTest, RefusesCoincidentPoints) {
  try {
    PolylinePath path({Vec3(1, 1, 0), Vec3(1, 1, 0)});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "polyline path: all points coincide (zero length)");
  }
}

TEST(PolylinePathTest, RefusesNonFinitePoints) {
  try {
    PolylinePath path({Vec3(0, 0, 0), Vec3(1, std::numeric_limits<double>::quiet_NaN(), 0)});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "polyline path: points must be finite");
  }
}

}  // namespace
}  // namespace collmap::paths
