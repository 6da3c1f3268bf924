// SPDX-License-Identifier: MIT
#include <collmap/shapes/disc.hpp>

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace collmap::shapes {
namespace {

ShapeSpec disc_spec(double radius, double height = 1.0) {
  ShapeSpec s;
  s.type = ShapeSpec::Type::Disc;
  s.radius = radius;
  s.height = height;
  s.where = SourceRef{"s.yaml", 4, "robots[0].shape"};
  return s;
}

std::string invalid_message(const ShapeSpec& spec) {
  try {
    make_disc(spec);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no InvalidInput thrown)";
}

TEST(DiscTest, KeepsRadiusAndHeight) {
  const Disc d = make_disc(disc_spec(0.3, 0.5));
  EXPECT_EQ(d.radius, 0.3);
  EXPECT_EQ(d.height, 0.5);
  EXPECT_EQ(make_disc(disc_spec(0.25)).height, 1.0);
}

TEST(DiscTest, RefusesAnotherShapeType) {
  ShapeSpec box = disc_spec(0.3);
  box.type = ShapeSpec::Type::Box;
  EXPECT_EQ(invalid_message(box),
            "s.yaml:4: robots[0].shape: expected a disc, got shape type 'box'");
}

TEST(DiscTest, RefusesBadDimensions) {
  EXPECT_EQ(invalid_message(disc_spec(0.0)),
            "s.yaml:4: robots[0].shape.radius: must be a number > 0 m, got 0");
  EXPECT_EQ(invalid_message(disc_spec(std::numeric_limits<double>::quiet_NaN())),
            "s.yaml:4: robots[0].shape.radius: must be a number > 0 m, got nan");
  EXPECT_EQ(invalid_message(disc_spec(0.3, -1.0)),
            "s.yaml:4: robots[0].shape.height: must be a number > 0 m, got -1");
}

}  // namespace
}  // namespace collmap::shapes
