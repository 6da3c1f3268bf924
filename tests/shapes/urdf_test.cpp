// SPDX-License-Identifier: MIT
// URDF robots and composite bodies: the TurtleBot3 Burger's body against the numbers of its
// URDF, package:// resolution, every URDF error's message, and composite distances and overlaps
// against independent oracles.
#include <collmap/shapes/body.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include "shape_files.hpp"
#include "urdf_loader_internal.hpp"
#include "support/invalid_input.hpp"
#include "support/prism_distance.hpp"
#include "support/prism_oracle.hpp"
#include "support/temp_folder.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace collmap::shapes {
namespace {

namespace fs = std::filesystem;
using test::spec;
using test_support::invalid_input_message;
using test_support::TempFolder;

constexpr double kPi = 3.14159265358979323846;

const std::string kRobots = std::string(COLLMAP_DATA_DIR) + "/robots";
const std::string kBurger = kRobots + "/turtlebot3_description/urdf/turtlebot3_burger.urdf";

ShapeSpec urdf_spec(const std::string& file, const std::string& link = "",
                    std::vector<std::string> package_paths = {}) {
  ShapeSpec s = spec(ShapeSpec::Type::Urdf);
  s.file = file;
  s.link = link;
  s.package_paths = std::move(package_paths);
  return s;
}

ShapeSpec box_spec(const Vec3& size) {
  ShapeSpec s = spec(ShapeSpec::Type::Box);
  s.size = size;
  return s;
}

/// Sets an environment variable for the lifetime of the object, then restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::optional<std::string>& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = std::string(old);
    if (value) {
      ::setenv(name, value->c_str(), 1);
    } else {
      ::unsetenv(name);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

/// No package folders from the environment.
struct NoRosEnv {
  ScopedEnv ros{"ROS_PACKAGE_PATH", std::nullopt};
  ScopedEnv ament{"AMENT_PREFIX_PATH", std::nullopt};
};

// The Burger's numbers, from its URDF: the wheels and the caster hang on joints turned by
// rpy (-1.57, 0, 0), which turns z to (0, sin 1.57, cos 1.57) and y to (0, cos 1.57, -sin 1.57).
// A cylinder of radius r and half length h with axis a reaches h |a_k| + r sqrt(1 - a_k^2)
// along axis k from its centre; a box of half sizes e reaches sum_j e_j |R_kj|.
struct BurgerNumbers {
  double c = std::cos(1.57), s = std::sin(1.57);
  // base_link box: origin (-0.032, 0, 0.070) on base_link at z 0.010, size 0.140 0.140 0.143.
  Vec3 base_lo{-0.032 - 0.070, -0.070, 0.010 + 0.070 - 0.0715};
  Vec3 base_hi{-0.032 + 0.070, 0.070, 0.010 + 0.070 + 0.0715};
  // Wheels: at (0, +-0.08, 0.023) on base_link, radius 0.033, length 0.018.
  double wheel_y = 0.08, wheel_z = 0.033;
  double wheel_reach_y() const { return 0.009 * s + 0.033 * c; }
  double wheel_reach_z() const { return 0.009 * c + 0.033 * s; }
  // Lidar: base_scan at (-0.032, 0, 0.172) on base_link, collision at (0.015, 0, -0.0065),
  // radius 0.055, length 0.0315.
  Vec3 lidar_centre{-0.017, 0.0, 0.010 + 0.172 - 0.0065};
  // Caster: (-0.081, 0, -0.004) on base_link, collision (0, 0.001, 0), box 0.030 0.009 0.020.
  Vec3 caster_centre() const { return Vec3(-0.081, 0.001 * c, 0.006 - 0.001 * s); }
  Vec3 caster_reach() const { return Vec3(0.015, 0.0045 * c + 0.010 * s, 0.0045 * s + 0.010 * c); }
};

TEST(UrdfTest, BurgerBoundsFromItsUrdfNumbers) {
  const NoRosEnv env;
  const Body b = Body::from_spec(urdf_spec(kBurger, "", {kRobots}));
  const BurgerNumbers n;
  EXPECT_EQ(b.type(), ShapeSpec::Type::Urdf);
  EXPECT_EQ(b.part_count(), 5U);  // base box, two wheels, caster, lidar
  EXPECT_EQ(b.triangle_count(), 0U);
  const Bounds bounds = b.local_bounds();
  // x: the base box at both ends (the lidar also reaches 0.038 in front).
  EXPECT_NEAR(bounds.min.x(), n.base_lo.x(), 1e-12);
  EXPECT_NEAR(bounds.max.x(), n.base_hi.x(), 1e-12);
  // y: the wheels' rims.
  EXPECT_NEAR(bounds.max.y(), n.wheel_y + n.wheel_reach_y(), 1e-12);
  EXPECT_NEAR(bounds.min.y(), -n.wheel_y - n.wheel_reach_y(), 1e-12);
  // z: the wheels' bottom (just below the ground: 1.57 is not quite pi / 2) and the lidar top.
  EXPECT_NEAR(bounds.min.z(), n.wheel_z - n.wheel_reach_z(), 1e-12);
  EXPECT_LT(bounds.min.z(), 0.0);
  EXPECT_NEAR(bounds.max.z(), n.lidar_centre.z() + 0.01575, 1e-12);
  // The caster lies inside those bounds, above the ground.
  EXPECT_GT(n.caster_centre().z() - n.caster_reach().z(), 0.0);
  // Radius about z: the farthest point is a base box corner at the back, or a wheel's rim.
  const double corner = std::hypot(0.102, 0.070);
  const double rim = std::hypot(0.033, n.wheel_y + 0.009 * n.s) + 0.033 * n.c;  // an upper bound
  EXPECT_GE(b.radius_about_z(), corner - 1e-12);
  EXPECT_LE(b.radius_about_z(), std::max(corner, rim) * (1.0 + 1e-4));
}

/// Twice the signed area of a polygon.
double area2(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - u.y() * v.x();
  }
  return a;
}

bool contains(const std::vector<Vec2>& convex_ccw, const Vec2& q, double slack) {
  for (std::size_t i = 0; i < convex_ccw.size(); ++i) {
    const Vec2 a = convex_ccw[i], b = convex_ccw[(i + 1) % convex_ccw.size()];
    const Vec2 e = b - a;
    if (e.x() * (q.y() - a.y()) - e.y() * (q.x() - a.x()) < -slack * e.norm()) return false;
  }
  return true;
}

TEST(UrdfTest, BurgerFootprintFromItsUrdfNumbers) {
  const NoRosEnv env;
  const Body b = Body::from_spec(urdf_spec(kBurger, "", {kRobots}));
  const BurgerNumbers n;
  const std::vector<Vec2> hull = b.footprint_hull();
  ASSERT_GE(hull.size(), 8U);
  Vec2 lo = hull[0], hi = hull[0];
  for (const Vec2& v : hull) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_NEAR(lo.x(), -0.102, 1e-12);
  EXPECT_NEAR(hi.x(), 0.038, 1e-12);
  EXPECT_NEAR(hi.y(), n.wheel_y + n.wheel_reach_y(), 1e-12);
  EXPECT_NEAR(lo.y(), -n.wheel_y - n.wheel_reach_y(), 1e-12);
  // By hand: the base box (the lidar and caster lie inside its outline) and, on either side, a
  // trapezoid up to the wheel's rectangle (x within the radius, y to 0.08 + 0.009 sin 1.57) with
  // the wheel's end disc seen edge-on as half an ellipse of height 0.033 cos 1.57 on top.
  // The 64 tangent lines of the footprint hull may flatten that half ellipse up to the
  // rectangle around it, 0.066 m by its height.
  const double top = n.wheel_y + 0.009 * n.s;
  const double cap = 0.033 * n.c;
  const double trapezoids = 0.140 * 0.140 + 2.0 * 0.5 * (0.140 + 0.066) * (top - 0.070);
  const double area = 0.5 * area2(hull);
  EXPECT_GE(area, trapezoids + 2.0 * 0.5 * kPi * 0.033 * cap - 1e-12);
  EXPECT_LE(area, trapezoids + 2.0 * 0.066 * cap * 1.01);
  // The hull holds every part's outline.
  for (std::size_t i = 0; i < b.part_count(); ++i) {
    const std::vector<Vec2> outline = b.part(i).convex_outline(b.part_pose(i), 1e-9);
    for (const Vec2& q : outline) {
      EXPECT_TRUE(contains(hull, q, 1e-12)) << "part " << i << " (" << q.transpose() << ")";
    }
  }
  // A box obstacle just inside / just outside the footprint's front, at mid height.
  for (const double gap : {-1e-4, 1e-4}) {
    const Body obstacle = Body::from_spec(box_spec(Vec3(0.02, 0.02, 0.1)));
    ProximityQuery q(b, obstacle);
    const Placement robot = Placement::Identity();
    const Placement front = placement(Vec3(0.038 + 0.01 + gap, 0.0, 0.0), 0.0);
    EXPECT_EQ(q.overlaps(robot, front), gap < 0.0) << gap;
    EXPECT_NEAR(q.clearance(robot, front), std::max(gap, 0.0), 1e-9) << gap;
    // Beside a wheel: the rim's outermost point, at x = 0.
    const Placement side =
        placement(Vec3(0.0, n.wheel_y + n.wheel_reach_y() + 0.01 + gap, 0.0), 0.0);
    EXPECT_EQ(q.overlaps(robot, side), gap < 0.0) << gap;
    EXPECT_NEAR(q.clearance(robot, side), std::max(gap, 0.0), 1e-9) << gap;
  }
}

TEST(UrdfTest, StartingLinkTakesItsSubtreeOnly) {
  const NoRosEnv env;
  const Body base = Body::from_spec(urdf_spec(kBurger, "base_link", {kRobots}));
  EXPECT_EQ(base.part_count(), 5U);
  // base_link's frame is 0.010 m above base_footprint's.
  EXPECT_NEAR(base.local_bounds().max.z(),
              Body::from_spec(urdf_spec(kBurger, "", {kRobots})).local_bounds().max.z() - 0.010,
              1e-12);
  const Body scan = Body::from_spec(urdf_spec(kBurger, "base_scan", {kRobots}));
  ASSERT_EQ(scan.part_count(), 1U);
  const Bounds b = scan.local_bounds();
  EXPECT_NEAR(b.min.x(), 0.015 - 0.055, 1e-12);
  EXPECT_NEAR(b.max.z(), -0.0065 + 0.01575, 1e-12);
}

/// A URDF file of one link with a mesh collision element whose filename is `mesh`.
std::string mesh_urdf(const std::string& mesh, const std::string& scale = "1 1 1") {
  return "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"base\">\n"
         "    <visual><geometry><mesh filename=\"package://nowhere/visual.stl\"/></geometry>"
         "</visual>\n"
         "    <collision><origin xyz=\"1 0 0\" rpy=\"0 0 0\"/><geometry><mesh filename=\"" +
         mesh + "\" scale=\"" + scale + "\"/></geometry></collision>\n  </link>\n</robot>\n";
}

/// A folder with a ROS package `pkg` holding meshes/cube.ply (the box [0, 1]^3).
struct PackageTree {
  TempFolder dir{"urdf_pkg"};
  std::string root(const std::string& sub) const {
    const fs::path folder = dir.path() / sub / "pkg" / "meshes";
    fs::create_directories(folder);
    const std::string file = (folder / "cube.ply").string();
    std::ofstream(file) << test::ply_box(1.0, 2.0, 3.0);
    return (dir.path() / sub).string();
  }
};

void expect_cube_at_x1(const Body& b, const Vec3& scale = Vec3::Ones()) {
  ASSERT_EQ(b.part_count(), 1U);
  EXPECT_EQ(b.triangle_count(), 12U);
  const Bounds bounds = b.local_bounds();
  EXPECT_NEAR(bounds.min.x(), 1.0, 1e-12);
  EXPECT_NEAR(bounds.max.x(), 1.0 + 1.0 * scale.x(), 1e-12);
  EXPECT_NEAR(bounds.max.y(), 2.0 * scale.y(), 1e-12);
  EXPECT_NEAR(bounds.max.z(), 3.0 * scale.z(), 1e-12);
}

TEST(UrdfTest, PackageFilesResolveThroughPackagePathsFirst) {
  const PackageTree tree;
  const std::string first = tree.root("first");
  const std::string ros = tree.root("ros");
  const ScopedEnv r("ROS_PACKAGE_PATH", ros);
  const ScopedEnv a("AMENT_PREFIX_PATH", std::nullopt);
  const std::string urdf = tree.dir.write("r.urdf", mesh_urdf("package://pkg/meshes/cube.ply"));
  expect_cube_at_x1(Body::from_spec(urdf_spec(urdf, "", {tree.dir.file("none"), first})));
  // Not under package_paths: ROS_PACKAGE_PATH.
  fs::remove_all(fs::path(first) / "pkg");
  expect_cube_at_x1(Body::from_spec(urdf_spec(urdf, "", {first})));
}

TEST(UrdfTest, PackageFilesResolveThroughRosPackagePath) {
  const PackageTree tree;
  const std::string ros = tree.root("ros");
  const ScopedEnv r("ROS_PACKAGE_PATH", tree.dir.file("empty") + ":" + ros);
  const ScopedEnv a("AMENT_PREFIX_PATH", std::nullopt);
  const std::string urdf = tree.dir.write("r.urdf", mesh_urdf("package://pkg/meshes/cube.ply"));
  expect_cube_at_x1(Body::from_spec(urdf_spec(urdf)));
}

TEST(UrdfTest, PackageFilesResolveThroughAmentPrefixPathShare) {
  const PackageTree tree;
  const std::string share = tree.root("prefix/share");
  const ScopedEnv r("ROS_PACKAGE_PATH", std::nullopt);
  const ScopedEnv a("AMENT_PREFIX_PATH", tree.dir.file("other") + ":" + tree.dir.file("prefix"));
  const std::string urdf = tree.dir.write("r.urdf", mesh_urdf("package://pkg/meshes/cube.ply"));
  expect_cube_at_x1(Body::from_spec(urdf_spec(urdf)));
  (void)share;
}

TEST(UrdfTest, FileUrlsAndPlainPathsWithScale) {
  const NoRosEnv env;
  const PackageTree tree;
  const std::string root = tree.root("here");
  const std::string absolute = root + "/pkg/meshes/cube.ply";
  const std::string a = tree.dir.write("a.urdf", mesh_urdf("file://" + absolute, "0.5 1 2"));
  expect_cube_at_x1(Body::from_spec(urdf_spec(a)), Vec3(0.5, 1.0, 2.0));
  // Relative to the URDF file's folder.
  const std::string b = tree.dir.write("b.urdf", mesh_urdf("here/pkg/meshes/cube.ply"));
  expect_cube_at_x1(Body::from_spec(urdf_spec(b)));
}

const char* const kWhere = "s.yaml:7: robots[1].shape.file: ";

TEST(UrdfTest, EveryUrdfErrorNamesTheFileAndTheProblem) {
  const NoRosEnv env;
  const TempFolder dir("urdf_bad");
  const auto message = [&](const ShapeSpec& s) {
    return invalid_input_message([&] { Body::from_spec(s); });
  };
  const std::string missing = dir.file("missing.urdf");
  EXPECT_EQ(message(urdf_spec(missing)),
            kWhere + ("URDF file '" + missing + "' does not exist"));
  EXPECT_EQ(message(urdf_spec(dir.path().string())),
            kWhere + ("URDF file '" + dir.path().string() + "' is a folder, not a regular file"));
  const std::string empty = dir.write("empty.urdf", "");
  EXPECT_EQ(message(urdf_spec(empty)), kWhere + ("URDF file '" + empty + "' is empty"));
  const std::string broken =
      dir.write("broken.urdf", "<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n");
  EXPECT_EQ(message(urdf_spec(broken)),
            kWhere + ("URDF file '" + broken +
                      "' is not well-formed XML: line 3, column 1: Error reading end tag."));
  const std::string not_robot = dir.write("other.urdf", "<model name=\"r\"/>\n");
  EXPECT_EQ(message(urdf_spec(not_robot)),
            kWhere + ("URDF file '" + not_robot +
                      "' is not a URDF: its root element is not <robot>"));
  const std::string bad_joint = dir.write(
      "joint.urdf",
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
      "<joint name=\"j\" type=\"hinge\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>");
  EXPECT_EQ(message(urdf_spec(bad_joint)),
            kWhere + ("URDF file '" + bad_joint +
                      "' is not a valid URDF: Joint [j] has no known type [hinge]; joint xml is "
                      "not initialized correctly"));
  const std::string box0 = dir.write(
      "box0.urdf",
      "<robot name=\"r\"><link name=\"a\"><collision><geometry><box size=\"0.1 0 0.1\"/>"
      "</geometry></collision></link></robot>");
  EXPECT_EQ(message(urdf_spec(box0)),
            kWhere + ("URDF file '" + box0 +
                      "': link 'a' collision 0: box size y must be a number from 0.001 to 1000 "
                      "m, got 0"));
  const std::string visual_only = dir.write(
      "visual.urdf",
      "<robot name=\"r\"><link name=\"a\"><visual><geometry><box size=\"1 1 1\"/></geometry>"
      "</visual></link></robot>");
  EXPECT_EQ(message(urdf_spec(visual_only)),
            kWhere + ("URDF file '" + visual_only +
                      "' has no collision element at or below link 'a'"));
  EXPECT_EQ(message(urdf_spec(kBurger, "wheel", {kRobots})),
            "s.yaml:7: robots[1].shape.link: URDF file '" + kBurger +
                "' has no link 'wheel' (its links: base_footprint, base_link, base_scan, "
                "caster_back_link, imu_link, wheel_left_link, wheel_right_link)");
  // A mesh that cannot be found: every place looked at, in order.
  const std::string lost = dir.write("lost.urdf", mesh_urdf("package://pkg/meshes/cube.ply"));
  {
    const ScopedEnv r("ROS_PACKAGE_PATH", "/ros/a:/ros/b");
    const ScopedEnv a("AMENT_PREFIX_PATH", "/opt/x");
    EXPECT_EQ(message(urdf_spec(lost, "", {"/mine"})),
              kWhere + ("URDF file '" + lost +
                        "': link 'base' collision 0: mesh 'package://pkg/meshes/cube.ply' cannot "
                        "be found; looked at /mine/pkg/meshes/cube.ply (package_paths), "
                        "/ros/a/pkg/meshes/cube.ply (ROS_PACKAGE_PATH), "
                        "/ros/b/pkg/meshes/cube.ply (ROS_PACKAGE_PATH), "
                        "/opt/x/share/pkg/meshes/cube.ply (AMENT_PREFIX_PATH)"));
  }
  EXPECT_EQ(message(urdf_spec(lost)),
            kWhere + ("URDF file '" + lost +
                      "': link 'base' collision 0: mesh 'package://pkg/meshes/cube.ply' cannot "
                      "be found; looked at nowhere: no package_paths, ROS_PACKAGE_PATH or "
                      "AMENT_PREFIX_PATH folder (or not package://NAME/PATH)"));
  const std::string plain = dir.write("plain.urdf", mesh_urdf("meshes/none.stl"));
  EXPECT_EQ(message(urdf_spec(plain)),
            kWhere + ("URDF file '" + plain +
                      "': link 'base' collision 0: mesh 'meshes/none.stl' cannot be found; "
                      "looked at " + (dir.path() / "meshes/none.stl").string()));
  const std::string scale = dir.write("scale.urdf", mesh_urdf("cube.ply", "1 -1 1"));
  EXPECT_EQ(message(urdf_spec(scale)),
            kWhere + ("URDF file '" + scale +
                      "': link 'base' collision 0: mesh scale must be 3 numbers > 0, got 1 -1 1"));
  // A mesh file that is found but cannot be read keeps the mesh loader's message.
  const std::string junk_mesh = dir.write("junk.stl", "not a mesh at all");
  const std::string junk = dir.write("junk.urdf", mesh_urdf("junk.stl"));
  EXPECT_NE(message(urdf_spec(junk)).find(kWhere + ("mesh file '" + junk_mesh + "'")),
            std::string::npos)
      << message(urdf_spec(junk));
}

TEST(UrdfTest, BoundsOnTheWorkAreRefusedBeforeTheWork) {
  const NoRosEnv env;
  const TempFolder dir("urdf_limits");
  const auto message = [&](const ShapeSpec& s) {
    return invalid_input_message([&] { Body::from_spec(s); });
  };
  // More collision elements than a body takes.
  std::string many = "<robot name=\"r\"><link name=\"a\">";
  for (std::size_t i = 0; i <= Body::kMaxParts; ++i) {
    many += "<collision><origin xyz=\"" + std::to_string(i) +
            " 0 0\"/><geometry><sphere radius=\"0.1\"/></geometry></collision>";
  }
  many += "</link></robot>";
  const std::string parts = dir.write("parts.urdf", many);
  EXPECT_EQ(message(urdf_spec(parts)),
            kWhere + ("URDF file '" + parts +
                      "': link 'a' collision 100 is one more than the 100 collision elements "
                      "collmap takes for one body"));
  // A file larger than the limit, before it is read.
  const std::string big = dir.write("big.urdf", std::string(Body::kMaxUrdfFileBytes + 1, ' '));
  EXPECT_EQ(message(urdf_spec(big)),
            kWhere + ("URDF file '" + big + "' has 4194305 bytes; the limit is 4194304"));
  // Mesh elements thinner than the thinnest body, and bodies larger than the largest.
  dir.write("cube.ply", test::ply_box(1.0, 2.0, 3.0));
  const std::string thin = dir.write("thin.urdf", mesh_urdf("cube.ply", "0.0001 1 1"));
  EXPECT_EQ(message(urdf_spec(thin)),
            kWhere + ("URDF file '" + thin +
                      "': link 'base' collision 0: mesh 'cube.ply' is 0.0001 m across in x (scale "
                      "0.0001 1 1); bodies are 0 (flat) or from 0.001 to 1000 m"));
  const std::string wide = dir.write(
      "wide.urdf",
      "<robot name=\"r\"><link name=\"a\"><collision><geometry><sphere radius=\"0.5\"/>"
      "</geometry></collision><collision><origin xyz=\"2000 0 0\"/><geometry><sphere "
      "radius=\"0.5\"/></geometry></collision></link></robot>");
  EXPECT_EQ(message(urdf_spec(wide)),
            kWhere + ("URDF file '" + wide +
                      "': the body is 2001 m across; the largest body collmap takes is 1000 m"));
  // The mesh triangles of all elements together (a mesh used twice counts twice).
  const std::string twice = dir.write(
      "twice.urdf",
      "<robot name=\"r\"><link name=\"a\"><collision><geometry><mesh filename=\"cube.ply\"/>"
      "</geometry></collision><collision><origin xyz=\"0 0 5\"/><geometry><mesh "
      "filename=\"cube.ply\"/></geometry></collision></link></robot>");
  EXPECT_EQ(Body::from_spec(urdf_spec(twice)).triangle_count(), 24U);
  internal::UrdfLimits few;
  few.max_triangles = 20;
  EXPECT_EQ(invalid_input_message([&] { internal::load_urdf(urdf_spec(twice), few); }),
            kWhere + ("URDF file '" + twice +
                      "': link 'a' collision 1: with mesh 'cube.ply' the body has 24 triangles; "
                      "the limit for one body is 20"));
  // More links than a file may hold (counted before urdfdom builds them).
  std::string links = "<robot name=\"r\">";
  for (std::size_t i = 0; i <= Body::kMaxUrdfLinks; ++i) {
    links += "<link name=\"l" + std::to_string(i) + "\"/>";
  }
  links += "</robot>";
  const std::string lots = dir.write("links.urdf", links);
  EXPECT_EQ(message(urdf_spec(lots)),
            kWhere + ("URDF file '" + lots + "' has more than 1000 links, the limit"));
}

// --- Composite bodies against independent oracles ---

/// Three upright parts (two boxes and a disc, turned about z only) at different heights.
struct UprightParts {
  std::vector<ShapeSpec> specs;
  std::vector<Vec3> origins;
  std::vector<double> yaws;
  Body body = Body::from_spec(box_spec(Vec3::Ones()));
  UprightParts() {
    specs.push_back(box_spec(Vec3(0.4, 0.2, 0.3)));
    ShapeSpec disc = spec(ShapeSpec::Type::Disc);
    disc.radius = 0.15;
    disc.height = 0.5;
    specs.push_back(disc);
    specs.push_back(box_spec(Vec3(0.1, 0.6, 0.2)));
    origins = {Vec3(0.3, 0.0, 0.0), Vec3(-0.2, 0.1, 0.2), Vec3(0.0, -0.3, 0.6)};
    yaws = {0.4, 0.0, -0.7};
    std::vector<Body> bodies;
    std::vector<Placement> poses;
    for (std::size_t i = 0; i < specs.size(); ++i) {
      bodies.push_back(Body::from_spec(specs[i]));
      poses.push_back(placement(origins[i], yaws[i]));
    }
    body = Body::union_of(bodies, poses);
  }
  /// The parts as prisms in the world, the composite placed at (origin, yaw).
  std::vector<test_support::Prism> prisms(const Vec3& origin, double yaw) const {
    std::vector<test_support::Prism> out;
    const Placement frame = placement(origin, yaw);
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const Placement at = frame * placement(origins[i], yaws[i]);
      const double part_yaw = std::atan2(at.linear()(1, 0), at.linear()(0, 0));
      out.push_back(test_support::placed(*test_support::prism_of(specs[i]), at.translation(),
                                         part_yaw));
    }
    return out;
  }
};

TEST(CompositeBodyTest, DistanceIsTheLeastOverPartsByThePrismOracle) {
  const UprightParts parts;
  const ShapeSpec other_spec = box_spec(Vec3(0.3, 0.5, 0.4));
  const Body other = Body::from_spec(other_spec);
  ProximityQuery q(parts.body, other);
  std::mt19937 rng(2121);
  std::uniform_real_distribution<double> xy(-1.5, 1.5), z(-0.5, 0.9), yaw(-kPi, kPi);
  int apart = 0, overlapping = 0;
  for (int k = 0; k < 800; ++k) {
    const Vec3 pa(xy(rng) * 0.2, xy(rng) * 0.2, 0.0);
    const double ya = yaw(rng);
    const Vec3 pb(xy(rng), xy(rng), z(rng));
    const double yb = yaw(rng);
    const test_support::Prism ob =
        test_support::placed(*test_support::prism_of(other_spec), pb, yb);
    double oracle = std::numeric_limits<double>::infinity();
    double deepest = -std::numeric_limits<double>::infinity();
    for (const test_support::Prism& p : parts.prisms(pa, ya)) {
      oracle = std::min(oracle, test_support::prism_distance(p, ob));
      deepest = std::max(deepest, test_support::signed_overlap(p, ob));
    }
    if (std::abs(deepest) < 1e-7) continue;  // touching within rounding: either answer
    const Placement a = placement(pa, ya), b = placement(pb, yb);
    EXPECT_EQ(q.overlaps(a, b), deepest > 0.0) << k;
    EXPECT_NEAR(q.clearance(a, b), oracle, 1e-9) << k;
    // Lower bounds stay below.
    EXPECT_LE(q.clearance_bound(a, b), oracle + 1e-9) << k;
    EXPECT_LE(q.hull_clearance(a, b), oracle + 1e-9) << k;
    (deepest > 0.0 ? overlapping : apart) += 1;
  }
  EXPECT_GT(apart, 200);
  EXPECT_GT(overlapping, 50);
}

/// The 8 corners of a box of half sizes h centred at the pose's origin.
std::vector<Vec3> corners(const Placement& pose, const Vec3& h) {
  std::vector<Vec3> out;
  for (int i = 0; i < 8; ++i) {
    out.push_back(pose * Vec3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                              (i & 4) ? h.z() : -h.z()));
  }
  return out;
}

/// The largest gap between two boxes' projections over the 15 separating axes (> 0: apart by at
/// least that; <= 0: they overlap, by separating axes).
double sat_gap(const Placement& a, const Vec3& ha, const Placement& b, const Vec3& hb) {
  std::vector<Vec3> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(a.linear().col(i));
    axes.push_back(b.linear().col(i));
    for (int j = 0; j < 3; ++j) {
      const Vec3 c = a.linear().col(i).cross(b.linear().col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  }
  const std::vector<Vec3> ca = corners(a, ha), cb = corners(b, hb);
  double gap = -std::numeric_limits<double>::infinity();
  for (const Vec3& u : axes) {
    double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
    for (const Vec3& p : ca) {
      a0 = std::min(a0, u.dot(p));
      a1 = std::max(a1, u.dot(p));
    }
    for (const Vec3& p : cb) {
      b0 = std::min(b0, u.dot(p));
      b1 = std::max(b1, u.dot(p));
    }
    gap = std::max(gap, std::max(b0 - a1, a0 - b1));
  }
  return gap;
}

TEST(CompositeBodyTest, TiltedBoxPartsAgainstSeparatingAxesAndSeparateQueries) {
  // Two boxes tilted about x and y (as URDF joints turn parts), as one body.
  const Vec3 size1(0.4, 0.1, 0.2), size2(0.2, 0.3, 0.1);
  const Placement pose1 = Placement(Eigen::Translation3d(0.2, 0.0, 0.3) *
                                    Eigen::AngleAxisd(0.6, Vec3::UnitX()) *
                                    Eigen::Translation3d(0.0, 0.0, -0.1));
  const Placement pose2 = Placement(Eigen::Translation3d(-0.2, 0.1, 0.1) *
                                    Eigen::AngleAxisd(-1.1, Vec3(1, 1, 0).normalized()) *
                                    Eigen::Translation3d(0.0, 0.0, -0.05));
  const Body b1 = Body::from_spec(box_spec(size1)), b2 = Body::from_spec(box_spec(size2));
  const Body composite = Body::union_of({b1, b2}, {pose1, pose2});
  const Vec3 other_size(0.25, 0.25, 0.25);
  const Body other = Body::from_spec(box_spec(other_size));
  ProximityQuery q(composite, other);
  ProximityQuery q1(b1, other), q2(b2, other);
  // Box centres: collmap's box stands on z = 0, its centre is half its height up.
  const auto centred = [](const Placement& p, const Vec3& size) {
    return Placement(p * Eigen::Translation3d(0.0, 0.0, 0.5 * size.z()));
  };
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> xy(-0.8, 0.8), z(-0.3, 0.7), yaw(-kPi, kPi);
  int apart = 0, overlapping = 0;
  for (int k = 0; k < 300; ++k) {
    const Placement a = placement(Vec3(xy(rng) * 0.1, xy(rng) * 0.1, 0.0), yaw(rng));
    const Placement b = placement(Vec3(xy(rng), xy(rng), z(rng)), yaw(rng));
    const double g1 = sat_gap(centred(a * pose1, size1), 0.5 * size1, centred(b, other_size),
                              0.5 * other_size);
    const double g2 = sat_gap(centred(a * pose2, size2), 0.5 * size2, centred(b, other_size),
                              0.5 * other_size);
    const double gap = std::min(g1, g2);
    if (std::abs(gap) < 1e-7) continue;
    EXPECT_EQ(q.overlaps(a, b), gap < 0.0) << k;
    const double d = q.clearance(a, b);
    // Separating axes bound the distance from below; the parts' own queries give it.
    if (gap > 0.0) {
      EXPECT_GE(d, gap - 1e-9) << k;
    }
    EXPECT_NEAR(d, std::min(q1.clearance(a * pose1, b), q2.clearance(a * pose2, b)), 1e-12) << k;
    (gap < 0.0 ? overlapping : apart) += 1;
  }
  EXPECT_GT(apart, 80);
  EXPECT_GT(overlapping, 20);
  // The bounds and outline of the union: each part's reach along the axes, by its corners.
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  for (const Vec3& c : corners(centred(pose1, size1), 0.5 * size1)) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  for (const Vec3& c : corners(centred(pose2, size2), 0.5 * size2)) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  const Bounds bounds = composite.local_bounds();
  for (Eigen::Index i = 0; i < 3; ++i) {
    EXPECT_NEAR(bounds.min[i], lo[i], 1e-12) << i;
    EXPECT_NEAR(bounds.max[i], hi[i], 1e-12) << i;
  }
}

TEST(CompositeBodyTest, UnionOfRefusesBadParts) {
  const Body box = Body::from_spec(box_spec(Vec3::Ones()));
  EXPECT_EQ(invalid_input_message([&] { Body::union_of({}, {}); }),
            "a composite body needs at least one part");
  EXPECT_EQ(invalid_input_message([&] { Body::union_of({box}, {}); }),
            "a composite body needs one pose per part, got 1 parts and 0 poses");
  Placement skew = Placement::Identity();
  skew.linear()(0, 1) = 0.5;
  EXPECT_EQ(invalid_input_message([&] { Body::union_of({box}, {skew}); }),
            "the pose of part 0 is not a finite rigid placement");
  EXPECT_THROW((void)box.part(0), std::out_of_range);
}

}  // namespace
}  // namespace collmap::shapes
