// SPDX-License-Identifier: MIT
#include <collmap/paths/arc_path.hpp>

#include <collmap/core/error.hpp>

#include "paths/path_properties.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

namespace collmap::paths {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(ArcPathTest, ArcLengthIsRadiusTimesSweep) {
  const ArcPath quarter(Vec3(1, 2, 0), 2.0, 0.0, kPi / 2);
  EXPECT_DOUBLE_EQ(quarter.length(), kPi);
  const ArcPath clockwise(Vec3(0, 0, 0), 0.5, kPi, -kPi / 2);
  EXPECT_DOUBLE_EQ(clockwise.length(), 0.75 * kPi);
  EXPECT_DOUBLE_EQ(clockwise.sweep(), -1.5 * kPi);
  const ArcPath turns(Vec3(0, 0, 0), 1.0, 0.0, 5 * kPi);  // more than one turn
  EXPECT_DOUBLE_EQ(turns.length(), 5 * kPi);
}

TEST(ArcPathTest, ArcLengthMatchesDenseChordSum) {
  // An independent check of the closed form: chords of the circle, extrapolated.
  const ArcPath arc(Vec3(0.5, -1, 2), 1.5, 0.3, 2.2);
  const auto circle = [](long double a) {
    return checks::Vec3L(0.5L + 1.5L * std::cos(a), -1.0L + 1.5L * std::sin(a), 2.0L);
  };
  const auto oracle = checks::chord_length(circle, 0.3L, 2.2L);
  ASSERT_LT(oracle.error, 1e-12 * oracle.value);
  EXPECT_NEAR(arc.length(), oracle.value, 1e-12 * oracle.value);
}

TEST(ArcPathTest, LambdaIsProportionalToAngle) {
  const ArcPath arc(Vec3(1, 2, 0.5), 2.0, 0.0, kPi / 2);
  EXPECT_TRUE(arc.point(0.0).isApprox(Vec3(3, 2, 0.5)));
  EXPECT_TRUE(arc.point(0.5).isApprox(Vec3(1 + std::sqrt(2.0), 2 + std::sqrt(2.0), 0.5)));
  EXPECT_TRUE(arc.point(1.0).isApprox(Vec3(1, 4, 0.5)));
  EXPECT_DOUBLE_EQ(arc.lambda_at(kPi / 4), 0.25);
  EXPECT_DOUBLE_EQ(arc.s_at(0.25), kPi / 4);
  EXPECT_EQ(arc.s_at(1.0), arc.length());
}

TEST(ArcPathTest, TurnsClockwiseWhenEndIsBelowStart) {
  const ArcPath arc(Vec3(0, 0, 0), 1.0, kPi / 2, 0.0);
  EXPECT_TRUE(arc.point(0.5).isApprox(Vec3(std::sqrt(0.5), std::sqrt(0.5), 0)));
  EXPECT_TRUE(arc.tangent(0.0).isApprox(Vec3(1, 0, 0)));  // from (0, 1) towards (1, 0)
  const ArcPath ccw(Vec3(0, 0, 0), 1.0, 0.0, kPi / 2);
  EXPECT_TRUE(ccw.tangent(0.0).isApprox(Vec3(0, 1, 0)));
}

TEST(ArcPathTest, StaysOnTheCircleInThePlaneOfTheCenter) {
  const ArcPath arc(Vec3(1, -1, 3), 2.5, -1.0, 4.0);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Vec3 p = arc.point(unit(rng));
    EXPECT_NEAR((p - arc.center()).norm(), 2.5, 1e-14);
    EXPECT_EQ(p.z(), 3.0);
  }
}

TEST(ArcPathTest, ArcLengthRoundTripsAtRandomPoints) {
  for (const ArcPath& arc :
       {ArcPath(Vec3(0, 0, 0), 3.0, 0.5, 2.0), ArcPath(Vec3(1, 1, 1), 0.2, 1.0, -7.0)}) {
    const auto e = checks::round_trip_errors(arc);
    EXPECT_LE(e.s, 1e-15);
    EXPECT_LE(e.lambda, 1e-15);
  }
}

TEST(ArcPathTest, PointAtMovesAlongTheArcAtUnitSpeed) {
  EXPECT_LE(checks::unit_speed_error(ArcPath(Vec3(0, 0, 0), 3.0, 0.5, 2.0)), 1e-6);
  EXPECT_LE(checks::unit_speed_error(ArcPath(Vec3(1, 1, 1), 0.2, 1.0, -7.0)), 1e-6);
}

TEST(ArcPathTest, TangentIsNormalizedDerivative) {
  EXPECT_LE(checks::tangent_error(ArcPath(Vec3(0, 0, 0), 3.0, 0.5, 2.0)), 1e-6);
  EXPECT_LE(checks::tangent_error(ArcPath(Vec3(1, 1, 1), 0.2, 1.0, -7.0)), 1e-6);
}

TEST(ArcPathTest, TranslatesLikeAnyPath) {
  const auto arc = std::make_shared<ArcPath>(Vec3(1, -1, 0), 2.0, 0.0, 3.0);
  EXPECT_TRUE(arc->linear_vertices().empty());
  checks::expect_translates(arc, Vec3(0.5, 0.5, 1.0));
}

TEST(ArcPathTest, RefusesNonPositiveRadius) {
  try {
    ArcPath arc(Vec3(0, 0, 0), -1.0, 0.0, 1.0);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "arc path: radius must be > 0 m, got -1.000000");
  }
}

TEST(ArcPathTest, RefusesEqualAngles) {
  try {
    ArcPath arc(Vec3(0, 0, 0), 1.0, 0.7, 0.7);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "arc path: start and end angles coincide (zero length)");
  }
}

TEST(ArcPathTest, RefusesNonFiniteValues) {
  try {
    ArcPath arc(Vec3(0, 0, 0), 1.0, 0.0, std::numeric_limits<double>::infinity());
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "arc path: center, radius and angles must be finite");
  }
}

}  // namespace
}  // namespace collmap::paths
