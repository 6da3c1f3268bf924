// SPDX-License-Identifier: MIT
#include <collmap/paths/bezier_path.hpp>

#include <collmap/core/error.hpp>

#include "paths/path_properties.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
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

/// De Casteljau evaluation in long double: the oracle's own curve, independent of the library.
struct DeCasteljau {
  std::array<Vec3L, 4> p;
  explicit DeCasteljau(const BezierPath& path) {
    for (std::size_t i = 0; i < 4; ++i) p[i] = widen(path.control_points()[i]);
  }
  Vec3L operator()(long double t) const {
    std::array<Vec3L, 4> q = p;
    for (std::size_t level = 3; level > 0; --level) {
      for (std::size_t i = 0; i < level; ++i) q[i] = (1.0L - t) * q[i] + t * q[i + 1];
    }
    return q[0];
  }
};

/// Curves with different character: an S, a 3-D twist, a loop (p0 == p3), a cusp, a flat one.
std::vector<BezierPath> sample_curves() {
  return {
      BezierPath(Vec3(0, 0, 0), Vec3(1, 2, 0), Vec3(3, -1, 0), Vec3(4, 1, 0)),
      BezierPath(Vec3(0, 0, 0), Vec3(1, 0, 2), Vec3(1, 3, -1), Vec3(-2, 1, 4)),
      BezierPath(Vec3(1, 1, 0), Vec3(4, 3, 0), Vec3(-2, 3, 0), Vec3(1, 1, 0)),
      BezierPath(Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(1, 0, 0)),  // cusp at 0.5
      BezierPath(Vec3(0, 0, 0), Vec3(10, 0.01, 0), Vec3(20, -0.01, 0), Vec3(30, 0, 0)),
  };
}

TEST(BezierPathTest, ArcLengthMatchesDenseChordSum) {
  for (const BezierPath& path : sample_curves()) {
    const auto oracle = chord_length(DeCasteljau(path), 0.0L, 1.0L);
    ASSERT_LT(oracle.error, 1e-11 * oracle.value);  // the oracle itself has converged
    EXPECT_NEAR(path.length(), oracle.value, 1e-9 * oracle.value);
    EXPECT_NEAR(path.length(), oracle.value, 1e-12 * oracle.value);  // what the table achieves
  }
}

TEST(BezierPathTest, PartialArcLengthsMatchDenseChordSum) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const BezierPath& path : sample_curves()) {
    for (int i = 0; i < 5; ++i) {
      const double lambda = unit(rng);
      // Split at u = 1/2, where one of the curves has its cusp: the chord-sum error expansion
      // holds on either side of it, not across.
      const long double mid = std::min(0.5L, static_cast<long double>(lambda));
      const auto first = chord_length(DeCasteljau(path), 0.0L, mid, 64, 9);
      const auto second = chord_length(DeCasteljau(path), mid, lambda, 64, 9);
      ASSERT_LT(first.error + second.error, 1e-11 * path.length()) << "lambda " << lambda;
      const double oracle = first.value + second.value;
      EXPECT_NEAR(path.s_at(lambda), oracle, 1e-9 * path.length()) << "lambda " << lambda;
      EXPECT_NEAR(path.s_at(lambda), oracle, 1e-12 * path.length()) << "lambda " << lambda;
    }
  }
}

TEST(BezierPathTest, StraightBezierHasTheChordLength) {
  // Evenly spaced collinear control points give the segment, traced at constant speed.
  const BezierPath path(Vec3(1, 1, 1), Vec3(2, 3, 3), Vec3(3, 5, 5), Vec3(4, 7, 7));
  EXPECT_NEAR(path.length(), std::sqrt(9.0 + 36.0 + 36.0), 1e-14 * path.length());
  EXPECT_NEAR(path.s_at(0.25), 0.25 * path.length(), 1e-14 * path.length());
  EXPECT_NEAR(path.lambda_at(0.7 * path.length()), 0.7, 1e-14);
}

TEST(BezierPathTest, ArcLengthRoundTripsAtRandomPoints) {
  for (const BezierPath& path : sample_curves()) {
    const auto e = checks::round_trip_errors(path);
    EXPECT_LE(e.s, 1e-9);
    EXPECT_LE(e.lambda, 1e-9);
    EXPECT_LE(e.s, 1e-13);  // what the implementation achieves
  }
}

TEST(BezierPathTest, PointAtMovesAlongTheCurveAtUnitSpeed) {
  for (const BezierPath& path : sample_curves()) {
    EXPECT_LE(checks::unit_speed_error(path), 1e-6);
  }
}

TEST(BezierPathTest, TangentIsNormalizedDerivative) {
  for (const BezierPath& path : sample_curves()) {
    EXPECT_LE(checks::tangent_error(path), 1e-6);
  }
}

TEST(BezierPathTest, InterpolatesEndsAndTheirDirections) {
  const BezierPath path(Vec3(0, 0, 0), Vec3(1, 2, 0), Vec3(3, -1, 0), Vec3(4, 1, 0));
  EXPECT_EQ(path.start(), Vec3(0, 0, 0));
  EXPECT_EQ(path.goal(), Vec3(4, 1, 0));
  EXPECT_TRUE(path.tangent(0.0).isApprox(Vec3(1, 2, 0).normalized(), 1e-14));
  EXPECT_TRUE(path.tangent(1.0).isApprox(Vec3(1, 2, 0).normalized(), 1e-14));  // (4,1) - (3,-1)
  EXPECT_EQ(path.s_at(0.0), 0.0);
  EXPECT_EQ(path.s_at(1.0), path.length());
  EXPECT_EQ(path.lambda_at(path.length()), 1.0);
  EXPECT_EQ(path.lambda_at(-1.0), 0.0);  // clamped
  EXPECT_EQ(path.point(2.0), path.goal());
}

TEST(BezierPathTest, HandComputedMidpoint) {
  // B(1/2) = (p0 + 3 p1 + 3 p2 + p3) / 8.
  const BezierPath path(Vec3(0, 0, 0), Vec3(1, 2, 0), Vec3(3, -1, 0), Vec3(4, 1, 0));
  EXPECT_TRUE(path.point(0.5).isApprox(Vec3(2.0, 0.5, 0.0), 1e-15));
}

TEST(BezierPathTest, CoincidentControlPointsFallBackToTheNextDerivative) {
  // p0 == p1: B'(0) = 0, the curve leaves along B''(0) ~ p2 - p0.
  const BezierPath start(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 0, 0));
  EXPECT_TRUE(start.tangent(0.0).isApprox(Vec3(1, 1, 0).normalized(), 1e-12));
  // p2 == p3: the curve arrives along p3 - p1.
  const BezierPath end(Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 0, 0), Vec3(2, 0, 0));
  EXPECT_TRUE(end.tangent(1.0).isApprox(Vec3(1, -1, 0).normalized(), 1e-12));
  EXPECT_LE(checks::tangent_error(start), 1e-6);
  EXPECT_LE(checks::tangent_error(end), 1e-6);
  const auto e = checks::round_trip_errors(end);
  EXPECT_LE(e.s, 1e-9);
  EXPECT_LE(e.lambda, 1e-9);
}

TEST(BezierPathTest, TripleControlPointMatchesClosedForm) {
  // p0 == p1 == p2 = a: B(u) = a + u^3 (p3 - a), so s(u) = u^3 |p3 - a| and B'(0) = B''(0) = 0.
  const Vec3 a(1, 2, 3);
  const Vec3 b(4, 6, 3);  // |b - a| = 5
  const BezierPath path(a, a, a, b);
  EXPECT_NEAR(path.length(), 5.0, 1e-14);
  EXPECT_TRUE(path.tangent(0.0).isApprox(Vec3(0.6, 0.8, 0.0), 1e-14));
  EXPECT_TRUE(path.tangent(1.0).isApprox(Vec3(0.6, 0.8, 0.0), 1e-14));
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const double u = unit(rng);
    EXPECT_NEAR(path.s_at(u), 5.0 * u * u * u, 1e-13);
    const double s = 5.0 * unit(rng);
    EXPECT_NEAR(path.lambda_at(s), std::cbrt(s / 5.0), 1e-9);
  }
}

TEST(BezierPathTest, CuspMatchesClosedForm) {
  // For p = (0,0), (1,1), (0,1), (1,0): B'(u) = 3 w (w, 1) with w = 1 - 2u, a cusp at u = 1/2.
  // |B'| = 3 |w| sqrt(w^2 + 1), so s(u) = ((2^(3/2) - (w^2 + 1)^(3/2)) / 2 before the cusp,
  // L / 2 + ((w^2 + 1)^(3/2) - 1) / 2 after it, and L = 2^(3/2) - 1.
  const BezierPath path(Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(1, 0, 0));
  const double length = std::pow(2.0, 1.5) - 1.0;
  EXPECT_NEAR(path.length(), length, 1e-14);
  const auto s_exact = [&](double u) {
    const double w = 1.0 - 2.0 * u;
    const double q = std::pow(w * w + 1.0, 1.5);
    return u <= 0.5 ? 0.5 * (std::pow(2.0, 1.5) - q) : 0.5 * length + 0.5 * (q - 1.0);
  };
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double u = unit(rng);
    EXPECT_NEAR(path.s_at(u), s_exact(u), 1e-14);
    EXPECT_NEAR(path.lambda_at(s_exact(u)), u, 1e-9);
  }
  // At the cusp the tangent is still a unit vector: the direction of B''(1/2) = (0, -6).
  const Vec3 t = path.tangent(0.5);
  EXPECT_NEAR(t.norm(), 1.0, 1e-15);
  EXPECT_TRUE(t.isApprox(Vec3(0, -1, 0), 1e-12)) << t.transpose();
  EXPECT_NEAR(path.s_at(0.5), 0.5 * length, 1e-14);
  EXPECT_NEAR(path.lambda_at(0.5 * length), 0.5, 1e-7);  // speed vanishes: lambda ill-conditioned
}

TEST(BezierPathTest, TranslatesLikeAnyPath) {
  const auto path =
      std::make_shared<BezierPath>(Vec3(0, 0, 0), Vec3(1, 0, 2), Vec3(1, 3, -1), Vec3(-2, 1, 4));
  EXPECT_TRUE(path->linear_vertices().empty());
  checks::expect_translates(path, Vec3(0.5, -2.0, 1.0));
}

TEST(BezierPathTest, RefusesCoincidentControlPoints) {
  try {
    BezierPath path(Vec3(1, 1, 0), Vec3(1, 1, 0), Vec3(1, 1, 0), Vec3(1, 1, 0));
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "bezier path: all control points coincide (zero length)");
  }
}

TEST(BezierPathTest, RefusesNonFiniteControlPoints) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    BezierPath path(Vec3(0, 0, 0), Vec3(nan, 1, 0), Vec3(1, 1, 0), Vec3(2, 0, 0));
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "bezier path: control points must be finite");
  }
}

}  // namespace
}  // namespace collmap::paths
