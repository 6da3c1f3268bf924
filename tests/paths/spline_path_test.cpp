// SPDX-License-Identifier: MIT
#include <collmap/paths/spline_path.hpp>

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

using checks::chord_length;
using checks::Vec3L;
using checks::widen;

/// One centripetal Catmull-Rom segment evaluated by the Barry-Goldman pyramid in long double, in
/// its own knot parameter t in [t1, t2]: the oracle, independent of the library's Bezier form.
struct BarryGoldman {
  Vec3L p0, p1, p2, p3;
  long double t0 = 0.0L, t1 = 0.0L, t2 = 0.0L, t3 = 0.0L;
  BarryGoldman(const Vec3L& a, const Vec3L& b, const Vec3L& c, const Vec3L& d)
      : p0(a), p1(b), p2(c), p3(d) {
    t1 = t0 + std::sqrt((p1 - p0).norm());
    t2 = t1 + std::sqrt((p2 - p1).norm());
    t3 = t2 + std::sqrt((p3 - p2).norm());
  }
  Vec3L operator()(long double t) const {
    const Vec3L a1 = (t1 - t) / (t1 - t0) * p0 + (t - t0) / (t1 - t0) * p1;
    const Vec3L a2 = (t2 - t) / (t2 - t1) * p1 + (t - t1) / (t2 - t1) * p2;
    const Vec3L a3 = (t3 - t) / (t3 - t2) * p2 + (t - t2) / (t3 - t2) * p3;
    const Vec3L b1 = (t2 - t) / (t2 - t0) * a1 + (t - t0) / (t2 - t0) * a2;
    const Vec3L b2 = (t3 - t) / (t3 - t1) * a2 + (t - t1) / (t3 - t1) * a3;
    return (t2 - t) / (t2 - t1) * b1 + (t - t1) / (t2 - t1) * b2;
  }
};

/// The oracle segments of a spline through `points` (no consecutive duplicates), with the
/// documented mirrored phantom points at the ends.
std::vector<BarryGoldman> oracle_segments(const std::vector<Vec3>& points) {
  std::vector<Vec3L> p;
  for (const Vec3& q : points) p.push_back(widen(q));
  const std::size_t n = p.size();
  std::vector<BarryGoldman> out;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec3L before = i == 0 ? Vec3L(2.0L * p[0] - p[1]) : p[i - 1];
    const Vec3L after = i + 2 == n ? Vec3L(2.0L * p[n - 1] - p[n - 2]) : p[i + 2];
    out.emplace_back(before, p[i], p[i + 1], after);
  }
  return out;
}

std::vector<std::vector<Vec3>> sample_point_sets() {
  return {
      {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 0, 0), Vec3(4, 2, 0), Vec3(5, 0, 0)},
      {Vec3(0, 0, 0), Vec3(1, 0, 1), Vec3(1, 2, 2), Vec3(-1, 1, 0.5), Vec3(0, -1, 3)},  // 3-D
      {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10.1, 0.1, 0), Vec3(10.1, 5, 0)},  // uneven spacing
      {Vec3(0, 0, 0), Vec3(1, 2, 0), Vec3(0, 0, 0)},                          // goes there and back
      {Vec3(-1, 2, 0), Vec3(3, 5, 0)},
  };
}

TEST(SplinePathTest, ArcLengthMatchesDenseChordSum) {
  for (const auto& points : sample_point_sets()) {
    const SplinePath path(points);
    const auto segments = oracle_segments(points);
    double total = 0.0;
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const auto oracle = chord_length(segments[i], segments[i].t1, segments[i].t2);
      ASSERT_LT(oracle.error, 1e-11 * oracle.value);
      const double s0 = path.s_at(path.point_lambdas()[i]);
      const double s1 = path.s_at(path.point_lambdas()[i + 1]);
      EXPECT_NEAR(s1 - s0, oracle.value, 1e-9 * oracle.value) << "segment " << i;
      EXPECT_NEAR(s1 - s0, oracle.value, 1e-12 * path.length()) << "segment " << i;
      total += oracle.value;
    }
    EXPECT_NEAR(path.length(), total, 1e-9 * total);
  }
}

TEST(SplinePathTest, MatchesTheBarryGoldmanPyramid) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& points : sample_point_sets()) {
    const SplinePath path(points);
    const auto segments = oracle_segments(points);
    const auto& knots = path.point_lambdas();
    for (int k = 0; k < 200; ++k) {
      const double lambda = unit(rng);
      std::size_t i = 0;
      while (i + 2 < knots.size() && lambda >= knots[i + 1]) ++i;
      const long double u = (lambda - knots[i]) / (knots[i + 1] - knots[i]);
      const auto& seg = segments[i];
      const Vec3 expected = seg(seg.t1 + u * (seg.t2 - seg.t1)).cast<double>();
      EXPECT_LE((path.point(lambda) - expected).norm(), 1e-12 * path.length()) << lambda;
    }
  }
}

TEST(SplinePathTest, PassesThroughItsPointsAtChordProportionalLambdas) {
  // Chords 5 (3-4-5) and 10 (6-8-10): lambda 0, 1/3, 1.
  const std::vector<Vec3> points = {Vec3(0, 0, 0), Vec3(3, 4, 0), Vec3(9, 12, 0)};
  const SplinePath path(points);
  ASSERT_EQ(path.point_lambdas().size(), 3u);
  EXPECT_EQ(path.point_lambdas()[0], 0.0);
  EXPECT_DOUBLE_EQ(path.point_lambdas()[1], 1.0 / 3.0);
  EXPECT_EQ(path.point_lambdas()[2], 1.0);
  for (const auto& set : sample_point_sets()) {
    const SplinePath p(set);
    for (std::size_t i = 0; i < set.size(); ++i) {
      EXPECT_LE((p.point(p.point_lambdas()[i]) - set[i]).norm(), 1e-14 * p.length());
    }
    EXPECT_EQ(p.start(), set.front());
    EXPECT_EQ(p.goal(), set.back());
  }
}

TEST(SplinePathTest, TwoPointsGiveTheStraightSegment) {
  const Vec3 a(-1, 2, 0.5);
  const Vec3 b(3, 5, 0.5);
  const SplinePath path({a, b});
  EXPECT_NEAR(path.length(), 5.0, 1e-14);
  for (const double l : {0.0, 0.1, 0.25, 0.5, 0.8, 1.0}) {
    EXPECT_LE((path.point(l) - (a + l * (b - a))).norm(), 1e-14);
    EXPECT_NEAR(path.s_at(l), 5.0 * l, 1e-14);
    EXPECT_TRUE(path.tangent(l).isApprox(Vec3(0.8, 0.6, 0.0), 1e-14));
  }
}

TEST(SplinePathTest, ArcLengthRoundTripsAtRandomPoints) {
  for (const auto& points : sample_point_sets()) {
    const SplinePath path(points);
    const auto e = checks::round_trip_errors(path);
    EXPECT_LE(e.s, 1e-9);
    EXPECT_LE(e.lambda, 1e-9);
    EXPECT_LE(e.s, 1e-13);  // what the implementation achieves
  }
}

TEST(SplinePathTest, PointAtMovesAlongTheCurveAtUnitSpeed) {
  for (const auto& points : sample_point_sets()) {
    EXPECT_LE(checks::unit_speed_error(SplinePath(points)), 1e-6);
  }
}

TEST(SplinePathTest, TangentIsNormalizedDerivative) {
  for (const auto& points : sample_point_sets()) {
    EXPECT_LE(checks::tangent_error(SplinePath(points)), 1e-6);
  }
}

TEST(SplinePathTest, TangentIsContinuousAcrossPoints) {
  // Centripetal Catmull-Rom is C1 in its knot parameter: the direction does not jump at p_i.
  const SplinePath path(sample_point_sets()[1]);
  for (std::size_t i = 1; i + 1 < path.points().size(); ++i) {
    const double l = path.point_lambdas()[i];
    EXPECT_LE((path.tangent(l - 1e-9) - path.tangent(l)).norm(), 1e-6) << "point " << i;
  }
}

TEST(SplinePathTest, SkipsConsecutiveDuplicates) {
  const SplinePath path(
      {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(1, 1, 0), Vec3(2, 0, 0)});
  ASSERT_EQ(path.points().size(), 3u);
  const SplinePath clean({Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 0, 0)});
  EXPECT_DOUBLE_EQ(path.length(), clean.length());
  EXPECT_EQ(path.point(0.3), clean.point(0.3));
}

TEST(SplinePathTest, TranslatesLikeAnyPath) {
  const auto path = std::make_shared<SplinePath>(sample_point_sets()[1]);
  EXPECT_TRUE(path->linear_vertices().empty());
  checks::expect_translates(path, Vec3(-3.0, 0.25, 2.0));
}

TEST(SplinePathTest, RefusesTooFewPoints) {
  try {
    SplinePath path({Vec3(1, 1, 0)});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "spline path: needs at least 2 points, got 1");
  }
}

TEST(SplinePathTest, RefusesCoincidentPoints) {
  try {
    SplinePath path({Vec3(1, 1, 0), Vec3(1, 1, 0), Vec3(1, 1, 0)});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "spline path: all points coincide (zero length)");
  }
}

TEST(SplinePathTest, RefusesNonFinitePoints) {
  try {
    SplinePath path({Vec3(0, 0, 0), Vec3(std::numeric_limits<double>::infinity(), 1, 0)});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "spline path: points must be finite");
  }
}

}  // namespace
}  // namespace collmap::paths
