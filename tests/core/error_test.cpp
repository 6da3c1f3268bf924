// SPDX-License-Identifier: MIT
#include <collmap/core/error.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

namespace collmap {
namespace {

TEST(SourceRefTest, WithKeyAppendsADottedPart) {
  const SourceRef shape{"s.yaml", 12, "robots[1].shape"};
  const SourceRef radius = shape.with_key("radius");
  EXPECT_EQ(radius.key, "robots[1].shape.radius");
  EXPECT_EQ(radius.file, "s.yaml");
  EXPECT_EQ(radius.line, 12);
  EXPECT_EQ(radius.describe(), "s.yaml:12: robots[1].shape.radius");
  EXPECT_EQ(shape.key, "robots[1].shape");  // unchanged
  EXPECT_EQ(SourceRef{}.with_key("points[3]").key, "points[3]");
  EXPECT_EQ(SourceRef{}.with_key("points[3]").describe(), "points[3]");
}

TEST(NumberTextTest, ShortestTextThatReadsBack) {
  EXPECT_EQ(number_text(0.01), "0.01");
  EXPECT_EQ(number_text(1e-9), "1e-09");
  EXPECT_EQ(number_text(-2.5), "-2.5");
  EXPECT_EQ(number_text(3.0), "3");
  EXPECT_EQ(number_text(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(number_text(-std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(number_text(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity()), "-inf");
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> exponent(-30.0, 30.0), mantissa(-10.0, 10.0);
  for (int i = 0; i < 1000; ++i) {
    const double x = mantissa(rng) * std::pow(10.0, exponent(rng));
    EXPECT_EQ(std::strtod(number_text(x).c_str(), nullptr), x) << number_text(x);
  }
}

}  // namespace
}  // namespace collmap
