// SPDX-License-Identifier: MIT
#include <collmap/paths/line_path.hpp>

#include <collmap/core/error.hpp>
#include <collmap/paths/translated_path.hpp>

#include <gtest/gtest.h>

namespace collmap::paths {
namespace {

TEST(LinePathTest, ParameterizesTheSegmentByLambdaAndArcLength) {
  const LinePath line(Vec3(1, 2, 0), Vec3(4, 6, 0));  // a 3-4-5 triangle: length 5
  EXPECT_DOUBLE_EQ(line.length(), 5.0);
  EXPECT_TRUE(line.point(0.5).isApprox(Vec3(2.5, 4, 0)));
  EXPECT_TRUE(line.tangent(0.3).isApprox(Vec3(0.6, 0.8, 0)));
  EXPECT_DOUBLE_EQ(line.lambda_at(2.0), 0.4);
  EXPECT_DOUBLE_EQ(line.s_at(0.4), 2.0);
  EXPECT_TRUE(line.point_at(5.0).isApprox(Vec3(4, 6, 0)));
  EXPECT_TRUE(line.point(-1.0).isApprox(Vec3(1, 2, 0)));  // clamped
}

TEST(LinePathTest, RefusesZeroLength) {
  try {
    LinePath line(Vec3(1, 1, 0), Vec3(1, 1, 0));
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "line path: start and end coincide (zero length)");
  }
}

TEST(TranslatedPathTest, MovesPointsAndKeepsLengthAndTangent) {
  auto line = std::make_shared<LinePath>(Vec3(0, 0, 0), Vec3(2, 0, 0));
  PathPtr moved = translate(translate(line, Vec3(0, 1, 0)), Vec3(0.5, 0, 0));
  EXPECT_TRUE(moved->point(0.5).isApprox(Vec3(1.5, 1, 0)));
  EXPECT_DOUBLE_EQ(moved->length(), 2.0);
  EXPECT_TRUE(moved->tangent(0.1).isApprox(Vec3(1, 0, 0)));
  const auto v = moved->linear_vertices();
  ASSERT_EQ(v.size(), 2u);
  EXPECT_TRUE(v[1].isApprox(Vec3(2.5, 1, 0)));
  // Offsets are folded into one TranslatedPath over the original.
  EXPECT_EQ(dynamic_cast<const TranslatedPath&>(*moved).base(), line);
}

}  // namespace
}  // namespace collmap::paths
