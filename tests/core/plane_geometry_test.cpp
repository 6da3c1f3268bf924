// SPDX-License-Identifier: MIT
#include <collmap/core/plane_geometry.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace collmap {
namespace {

using Ring = std::vector<Vec2>;

const Ring kSquare{{0, 0}, {2, 0}, {2, 2}, {0, 2}};  // counter-clockwise, area 4
const Ring kHole{{0.5, 0.5}, {0.5, 1.5}, {1.5, 1.5}, {1.5, 0.5}};  // clockwise, area -1

TEST(PlaneGeometryTest, SegmentDistanceToTheFootOrTheNearerEnd) {
  // Foot of the perpendicular inside the segment: (1, 0) for p = (1, 3).
  EXPECT_DOUBLE_EQ(segment_distance({1, 3}, {0, 0}, {4, 0}), 3.0);
  // Beyond b: the distance to b, |(7, 4) - (4, 0)| = 5.
  EXPECT_DOUBLE_EQ(segment_distance({7, 4}, {0, 0}, {4, 0}), 5.0);
  // Before a: |(-3, -4)| = 5.
  EXPECT_DOUBLE_EQ(segment_distance({-3, -4}, {0, 0}, {4, 0}), 5.0);
  // A segment of one point is that point.
  EXPECT_DOUBLE_EQ(segment_distance({3, 4}, {0, 0}, {0, 0}), 5.0);
  // Diagonal segment: p = (0, 2) is sqrt(2) from the line y = x, foot (1, 1) inside.
  EXPECT_DOUBLE_EQ(segment_distance({0, 2}, {0, 0}, {2, 2}), std::sqrt(2.0));
}

TEST(PlaneGeometryTest, SegmentDistanceMatchesDenseSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 p(u(rng), u(rng)), a(u(rng), u(rng)), b(u(rng), u(rng));
    double sampled = std::numeric_limits<double>::infinity();
    constexpr int kSamples = 20000;
    for (int i = 0; i <= kSamples; ++i) {
      const double t = static_cast<double>(i) / kSamples;
      sampled = std::min(sampled, (p - (a + t * (b - a))).norm());
    }
    const double d = segment_distance(p, a, b);
    // The sampled minimum is an upper bound within half a sample spacing of the true one.
    EXPECT_LE(d, sampled + 1e-12);
    EXPECT_GE(d, sampled - 0.5 * (b - a).norm() / kSamples - 1e-12);
  }
}

TEST(PlaneGeometryTest, RingAreaIsSignedByOrientation) {
  EXPECT_DOUBLE_EQ(ring_area(kSquare), 4.0);
  EXPECT_DOUBLE_EQ(ring_area(kHole), -1.0);
  // Triangle (0,0), (4,0), (0,3): 6, clockwise -6.
  EXPECT_DOUBLE_EQ(ring_area({{0, 0}, {4, 0}, {0, 3}}), 6.0);
  EXPECT_DOUBLE_EQ(ring_area({{0, 0}, {0, 3}, {4, 0}}), -6.0);
  EXPECT_DOUBLE_EQ(ring_area({{0, 0}, {1, 1}}), 0.0);
  EXPECT_DOUBLE_EQ(holed_area(kSquare, {kHole}), 3.0);
}

TEST(PlaneGeometryTest, RingContainsAndItsBoundary) {
  EXPECT_TRUE(ring_contains(kSquare, {1, 1}));
  EXPECT_FALSE(ring_contains(kSquare, {3, 1}));
  EXPECT_FALSE(ring_contains(kSquare, {1, -0.5}));
  bool boundary = false;
  ring_contains(kSquare, {1, 1}, &boundary);
  EXPECT_FALSE(boundary);
  ring_contains(kSquare, {2, 1}, &boundary);  // on the right edge
  EXPECT_TRUE(boundary);
  boundary = false;
  ring_contains(kSquare, {2 + 1e-9, 1}, &boundary);  // farther than 1e-12
  EXPECT_FALSE(boundary);
}

TEST(PlaneGeometryTest, HoledContainsKeepsBothBoundaries) {
  const std::vector<Ring> holes{kHole};
  EXPECT_TRUE(holed_contains(kSquare, holes, {0.25, 0.25}));  // between outer ring and hole
  EXPECT_FALSE(holed_contains(kSquare, holes, {1, 1}));       // strictly inside the hole
  EXPECT_TRUE(holed_contains(kSquare, holes, {0.5, 1}));      // on the hole's boundary
  EXPECT_TRUE(holed_contains(kSquare, holes, {0, 1}));        // on the outer ring
  EXPECT_FALSE(holed_contains(kSquare, holes, {-0.1, 1}));    // outside
}

}  // namespace
}  // namespace collmap
