// SPDX-License-Identifier: MIT
// Distance and overlap queries against closed forms, FCL's surface-mesh limit and the convex-hull
// model that answers it.
#include <collmap/shapes/proximity_query.hpp>

#include "body_internal.hpp"
#include "shape_files.hpp"
#include "support/prism_distance.hpp"
#include "support/temp_folder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <random>
#include <thread>
#include <utility>
#include <vector>

namespace collmap::shapes {
namespace {

constexpr double kPi = 3.14159265358979323846;

using test::data_mesh;
using test::mesh_spec;
using test::spec;

Body round(ShapeSpec::Type type, double radius, double height = 1.0) {
  ShapeSpec s = spec(type);
  s.radius = radius;
  s.height = height;
  return Body::from_spec(s);
}

Body box(const Vec3& size) {
  ShapeSpec s = spec(ShapeSpec::Type::Box);
  s.size = size;
  return Body::from_spec(s);
}

Placement at(double x, double y, double z, double yaw = 0.0) {
  return placement(Vec3(x, y, z), yaw);
}

TEST(ProximityQueryTest, SphereSphereMatchesTheClosedForm) {
  ProximityQuery q(round(ShapeSpec::Type::Sphere, 0.3), round(ShapeSpec::Type::Sphere, 0.2));
  EXPECT_NEAR(q.clearance(at(0, 0, 0), at(1, 0, 0)), 0.5, 1e-12);
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const Vec3 a(u(rng), u(rng), u(rng));
    const Vec3 b(u(rng), u(rng), u(rng));
    const double gap = (a - b).norm() - 0.5;
    const Placement pa = placement(a, kPi * u(rng));
    const Placement pb = placement(b, kPi * u(rng));
    EXPECT_NEAR(q.clearance(pa, pb), std::max(0.0, gap), 1e-9) << "gap " << gap;
    if (std::abs(gap) > 1e-9) {
      EXPECT_EQ(q.overlaps(pa, pb), gap < 0.0) << "gap " << gap;
    }
  }
  EXPECT_EQ(q.distance_queries(), 501);
  EXPECT_GE(q.collision_queries(), 490);
}

// Two boxes crossing on straight lines under tangent heading, where a region built on FCL's
// distances alone misses decimetres of collision: FCL 0.7's GJK (GST_INDEP) calls some of their
// overlapping placements up to 0.1 m apart. On a 1 cm grid of both robots' positions every clearance must be at most
// the separating-axis distance, 0 where they overlap.
TEST(ProximityQueryTest, BoxesThatGjkCallsApartOverlap) {
  const Vec3 a0(2.7207, -1.2643, 0.0), a1(-2.2228, 0.8448, 0.0);
  const Vec3 b0(-0.8716, 1.3799, 0.0), b1(1.1342, -1.506, 0.0);
  const Vec3 ua = (a1 - a0).normalized(), ub = (b1 - b0).normalized();
  const double yaw_a = std::atan2(ua.y(), ua.x()), yaw_b = std::atan2(ub.y(), ub.x());
  const Vec2 ha(0.44545, 0.1252), hb(0.16265, 0.2207);
  ProximityQuery q(box(Vec3(2.0 * ha.x(), 2.0 * ha.y(), 1.0)),
                   box(Vec3(2.0 * hb.x(), 2.0 * hb.y(), 1.0)));
  auto outline = [](const Vec2& h) {
    return std::vector<Vec2>{{-h.x(), -h.y()}, {h.x(), -h.y()}, {h.x(), h.y()}, {-h.x(), h.y()}};
  };
  long overlapping = 0;
  for (int i = 0; i <= 550; ++i) {
    for (int j = 0; j <= 350; ++j) {
      const Vec3 pa = a0 + 0.01 * i * ua, pb = b0 + 0.01 * j * ub;
      const double truth = test_support::prism_distance(
          test_support::placed(test_support::Prism{outline(ha), Vec2::Zero(), 0.0, 0.0, 1.0}, pa,
                               yaw_a),
          test_support::placed(test_support::Prism{outline(hb), Vec2::Zero(), 0.0, 0.0, 1.0}, pb,
                               yaw_b));
      const double d = q.clearance(placement(pa, yaw_a), placement(pb, yaw_b));
      ASSERT_LE(d, truth + 1e-9) << "s_a = " << 0.01 * i << ", s_b = " << 0.01 * j;
      overlapping += truth == 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(overlapping, 1000);
}

// Every distance of convex bodies is a proof: never above the exact distance of the prisms (the
// separating-axis oracle of tests/support/prism_distance.hpp), and equal to it but where FCL's
// GJK ends off and the proof is a weaker bound. Random boxes as long and thin as 1:50,
// convex polygons and cylinders, at random positions, yaws and heights, from contact to 1 m.
TEST(ProximityQueryTest, ConvexDistancesNeverExceedTheSeparatingAxisDistance) {
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  struct Shape {
    Body body;
    std::vector<Vec2> outline;  // empty: a circle
    double radius, height;
  };
  auto make = [&](int kind) {
    const double height = 0.2 + u(rng);
    if (kind == 0) {
      const double length = 0.5 + 2.0 * u(rng);
      const double width = length / (2.0 + 48.0 * u(rng));
      const Vec2 h(0.5 * length, 0.5 * width);
      return Shape{box(Vec3(length, width, height)),
                   {{-h.x(), -h.y()}, {h.x(), -h.y()}, {h.x(), h.y()}, {-h.x(), h.y()}},
                   0.0,
                   height};
    }
    if (kind == 1) {
      // A thin convex polygon: points on a squashed ellipse, counter-clockwise.
      const int n = 3 + static_cast<int>(6.0 * u(rng));
      const double rx = 0.3 + u(rng), ry = rx / (2.0 + 20.0 * u(rng));
      const double phase = 2.0 * kPi * u(rng);
      std::vector<Vec2> pts;
      for (int i = 0; i < n; ++i) {
        const double t = phase + 2.0 * kPi * i / n;
        pts.emplace_back(rx * std::cos(t), ry * std::sin(t));
      }
      ShapeSpec s = spec(ShapeSpec::Type::Polygon);
      s.points = pts;
      s.height = height;
      return Shape{Body::from_spec(s), pts, 0.0, height};
    }
    const double r = 0.05 + 0.4 * u(rng);
    return Shape{round(ShapeSpec::Type::Cylinder, r, height), {}, r, height};
  };
  int checked = 0, exact = 0, overlaps = 0;
  for (int i = 0; i < 20000; ++i) {
    const Shape a = make(i % 3);
    const Shape b = make((i / 3) % 3);
    const Vec3 pa(0.0, 0.0, 0.0);
    const double ya = 2.0 * kPi * u(rng), yb = 2.0 * kPi * u(rng);
    const double reach = a.body.radius_about_z() + b.body.radius_about_z();
    const double angle = 2.0 * kPi * u(rng);
    const double dist = reach * (0.2 + 0.9 * u(rng));
    const Vec3 pb(dist * std::cos(angle), dist * std::sin(angle), (u(rng) - 0.5) * 0.4);
    const test_support::Prism oa = test_support::placed(
        test_support::Prism{a.outline, Vec2::Zero(), a.radius, 0.0, a.height}, pa, ya);
    const test_support::Prism ob = test_support::placed(
        test_support::Prism{b.outline, Vec2::Zero(), b.radius, 0.0, b.height}, pb, yb);
    const double truth = test_support::prism_distance(oa, ob);
    ProximityQuery q(a.body, b.body);
    const double d = q.clearance(placement(pa, ya), placement(pb, yb));
    ASSERT_LE(d, truth + 1e-9) << "case " << i << ": " << d << " for " << truth;
    // Curved outlines come from GJK to ~1e-11 m, polygons to rounding.
    if (std::abs(d - truth) <= 1e-7) ++exact;
    // Apart by more than GJK's shallow-overlap margin: apart, and proven by at least a third.
    if (truth > 1e-5) {
      EXPECT_GE(d, truth / 3.0) << "case " << i;
    }
    if (truth == 0.0) {
      ++overlaps;
      EXPECT_EQ(d, 0.0) << "case " << i;
    }
    ++checked;
  }
  EXPECT_GT(overlaps, 2000);
  EXPECT_GT(checked - overlaps, 10000);
  // Where GJK ends off (a few in 10 000), the proof is a weaker bound; everywhere else it is the
  // exact distance.
  EXPECT_GE(exact, checked - 10) << "proofs weaker than the exact distance";
}

// hull_separation(): b moved by any translation v keeps at least gap + direction.v beyond the
// required clearance. Checked against FCL's exact distance of the moved bodies (a mesh lies
// inside its hull) and, for boxes, against the separation of their corners along the direction.
TEST(ProximityQueryTest, SeparatingDirectionsBoundTheDistanceOfTranslatedBodies) {
  const Body mir = Body::from_spec(mesh_spec(data_mesh("mir100_base_collision.stl")));
  const Body jackal = Body::from_spec(mesh_spec(data_mesh("jackal_base.stl")));
  const Vec3 size_a(0.8, 0.3, 0.4), size_b(0.2, 0.6, 0.3);
  const Body box_a = box(size_a), box_b = box(size_b);
  const auto corners = [](const Vec3& size, const Placement& p) {
    std::vector<Vec3> out;
    for (int i = 0; i < 8; ++i) {
      const Vec3 c(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
      out.push_back(p * Vec3(c.cwiseProduct(size)));
    }
    return out;
  };
  struct Case {
    const Body* a;
    const Body* b;
    bool boxes;
  };
  std::mt19937 rng(1812);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int directed = 0, checked = 0, beyond_isotropic = 0;
  for (const Case c : {Case{&mir, &jackal, false}, Case{&box_a, &box_b, true}}) {
    for (const double padding : {0.0, 0.03}) {
      ProximityQuery q(c.a->padded(padding), c.b->padded(padding));
      for (int i = 0; i < 200; ++i) {
        const Placement pa = at(0.1 * u(rng), 0.1 * u(rng), 0.0, kPi * u(rng));
        const Placement pb = at(1.2 * u(rng), 1.2 * u(rng), 0.1 * u(rng), kPi * u(rng));
        const ProximityQuery::Separation sep = q.hull_separation(pa, pb);
        EXPECT_EQ(sep.clearance, q.hull_clearance(pa, pb)) << i;
        if (sep.direction.isZero()) {
          EXPECT_EQ(sep.gap, 0.0);
          continue;
        }
        ++directed;
        EXPECT_NEAR(sep.direction.norm(), 1.0, 1e-12) << i;
        EXPECT_GT(sep.gap, 0.0) << i;
        EXPECT_LE(sep.gap, sep.clearance) << i;
        if (c.boxes) {
          double least_b = 1e9, most_a = -1e9;
          for (const Vec3& p : corners(size_b, pb)) least_b = std::min(least_b, sep.direction.dot(p));
          for (const Vec3& p : corners(size_a, pa)) most_a = std::max(most_a, sep.direction.dot(p));
          EXPECT_GE(least_b - most_a - 2.0 * padding, sep.gap - 1e-12) << i;
        }
        for (int k = 0; k < 8; ++k) {
          const Vec3 v(0.5 * u(rng), 0.5 * u(rng), 0.05 * u(rng));
          const double bound = sep.gap + sep.direction.dot(v);
          if (!(bound > 1e-9)) continue;
          Placement moved = pb;
          moved.translation() += v;
          const double exact = q.clearance(pa, moved);
          EXPECT_GE(exact, bound - 1e-9) << "case " << i << " move " << k;
          ++checked;
          if (sep.clearance - v.norm() <= 0.0) ++beyond_isotropic;
        }
      }
    }
  }
  EXPECT_GT(directed, 300);
  EXPECT_GT(checked, 1000);
  // Moves that the clearance alone (clearance - |v|) cannot prove apart.
  EXPECT_GT(beyond_isotropic, 300);
}

TEST(ProximityQueryTest, SpheresThatTouchOverlap) {
  ProximityQuery q(round(ShapeSpec::Type::Sphere, 0.25), round(ShapeSpec::Type::Sphere, 0.25));
  EXPECT_TRUE(q.overlaps(at(0, 0, 0), at(0.5, 0, 0)));
  EXPECT_EQ(q.clearance(at(0, 0, 0), at(0.5, 0, 0)), 0.0);
  EXPECT_FALSE(q.overlaps(at(0, 0, 0), at(0.5 + 1e-9, 0, 0)));
}

TEST(ProximityQueryTest, BoxBoxSeparatedAlongAnAxis) {
  ProximityQuery q(box(Vec3(1, 1, 1)), box(Vec3(0.5, 2, 1)));
  EXPECT_NEAR(q.clearance(at(0, 0, 0), at(2, 0, 0)), 2 - 0.5 - 0.25, 1e-9);
  EXPECT_NEAR(q.clearance(at(0, 0, 0), at(0, -3, 0)), 3 - 0.5 - 1.0, 1e-9);
  // Turned a quarter, the second box is 2 m long in x.
  EXPECT_NEAR(q.clearance(at(0, 0, 0), at(2, 0, 0, kPi / 2)), 2 - 0.5 - 1.0, 1e-9);
  // Both stand on their frame origin: one placed 1.5 m up leaves a 0.5 m gap.
  EXPECT_NEAR(q.clearance(at(0, 0, 0), at(0, 0, 1.5)), 0.5, 1e-9);
  EXPECT_FALSE(q.overlaps(at(0, 0, 0), at(0, 0, 1.5)));
  EXPECT_TRUE(q.overlaps(at(0, 0, 0), at(0, 0, 0.9)));
  // Overlapping: clearance is 0, never FCL's -1.
  EXPECT_EQ(q.clearance(at(0, 0, 0), at(0.6, 0, 0)), 0.0);
  EXPECT_TRUE(q.overlaps(at(0, 0, 0), at(0.6, 0, 0)));
  // Touching faces.
  EXPECT_TRUE(q.overlaps(at(0, 0, 0), at(0.75, 0, 0)));
  EXPECT_EQ(q.clearance(at(0, 0, 0), at(0.75, 0, 0)), 0.0);
}

TEST(ProximityQueryTest, DiscDiscIsTheGapInXy) {
  ProximityQuery q(round(ShapeSpec::Type::Disc, 0.3), round(ShapeSpec::Type::Disc, 0.2, 0.5));
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    const Vec3 b(u(rng), u(rng), u(rng) * 0.2);  // height ranges always meet
    const double gap = b.head<2>().norm() - 0.5;
    const Placement pb = placement(b, u(rng));
    EXPECT_NEAR(q.clearance(at(0, 0, 0), pb), std::max(0.0, gap), 1e-8) << "gap " << gap;
    if (std::abs(gap) > 1e-6) {
      EXPECT_EQ(q.overlaps(at(0, 0, 0), pb), gap < 0.0) << "gap " << gap;
    }
  }
  // Stacked discs: the gap in z (the disc stands on its origin, 1 m high).
  EXPECT_NEAR(q.clearance(at(0, 0, 0), at(0.1, 0, 1.25)), 0.25, 1e-8);
  EXPECT_NEAR(q.clearance(at(0, 0, 0.75), at(0, 0, 0)), 0.25, 1e-8);
  EXPECT_TRUE(q.overlaps(at(0, 0, 0), at(0.1, 0, 0.95)));
}

/// Distance between two upright prisms "xy set x [z0, z1]": the xy distance and the z gap combine.
double product_distance(double xy, double z_gap) { return std::hypot(xy, z_gap); }

double interval_gap(double a0, double a1, double b0, double b1) {
  return std::max({0.0, b0 - a1, a0 - b1});
}

/// Boxes (turned by multiples of 90 degrees) and discs at grid positions: faces meet exactly
/// parallel and aligned, the configurations where FCL 0.7's libccd GJK distance goes wrong.
TEST(ProximityQueryTest, AlignedBoxesAndDiscsOnAGridMatchTheClosedForm) {
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> grid(-8, 8);
  std::uniform_int_distribution<int> quarter(0, 3);
  const Vec3 size_a(0.5, 1.0, 1.0);
  const Vec3 size_b(1.0, 0.5, 0.5);
  ProximityQuery boxes(box(size_a), box(size_b));
  ProximityQuery discs(round(ShapeSpec::Type::Disc, 0.25), round(ShapeSpec::Type::Disc, 0.5, 0.5));
  ProximityQuery mixed(box(size_a), round(ShapeSpec::Type::Disc, 0.5, 0.5));
  for (int i = 0; i < 400; ++i) {
    const Vec3 p(0.25 * grid(rng), 0.25 * grid(rng), 0.25 * (grid(rng) % 4));
    const int turns = quarter(rng);
    const Placement pa = at(0, 0, 0);
    const Placement pb = placement(p, 0.5 * kPi * turns);
    const double z_gap = interval_gap(0.0, 1.0, p.z(), p.z() + 0.5);
    // Boxes: half extents in the world, the second one turned.
    const Vec2 ha = 0.5 * size_a.head<2>();
    const Vec2 hb =
        turns % 2 == 0 ? Vec2(0.5 * size_b.head<2>()) : Vec2(0.5 * size_b.y(), 0.5 * size_b.x());
    const double gx = std::max(0.0, std::abs(p.x()) - ha.x() - hb.x());
    const double gy = std::max(0.0, std::abs(p.y()) - ha.y() - hb.y());
    const double box_gap = product_distance(std::hypot(gx, gy), z_gap);
    const double disc_gap = product_distance(std::max(0.0, p.head<2>().norm() - 0.75), z_gap);
    const Vec2 nearest = p.head<2>().cwiseMax(-ha).cwiseMin(ha);
    const double mixed_gap =
        product_distance(std::max(0.0, (p.head<2>() - nearest).norm() - 0.5), z_gap);
    EXPECT_NEAR(boxes.clearance(pa, pb), box_gap, 1e-9) << p.transpose() << " turns " << turns;
    EXPECT_NEAR(discs.clearance(pa, pb), disc_gap, 1e-8) << p.transpose();
    EXPECT_NEAR(mixed.clearance(pa, pb), mixed_gap, 1e-8) << p.transpose();
    EXPECT_TRUE(box_gap <= 1e-9 || !boxes.overlaps(pa, pb)) << p.transpose();
    EXPECT_TRUE(disc_gap <= 1e-9 || !discs.overlaps(pa, pb)) << p.transpose();
    EXPECT_TRUE(mixed_gap <= 1e-9 || !mixed.overlaps(pa, pb)) << p.transpose();
  }
}

TEST(ProximityQueryTest, MeshBoxAgainstAlignedPrimitivesOnAGrid) {
  const test_support::TempFolder dir("shapes");
  ShapeSpec s = mesh_spec(dir.write("box.ply", test::ply_box(0.5, 1.0, 1.0)));
  s.offset = Vec3(-0.25, -0.5, 0.0);  // as box(0.5, 1, 1): centred in xy, standing on z = 0
  const Body mesh_box = Body::from_spec(s);
  ProximityQuery with_box(mesh_box, box(Vec3(1.0, 0.5, 0.5)));
  ProximityQuery with_disc(mesh_box, round(ShapeSpec::Type::Disc, 0.5, 0.5));
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> grid(-8, 8);
  for (int i = 0; i < 300; ++i) {
    const Vec3 p(0.25 * grid(rng), 0.25 * grid(rng), 0.25 * (grid(rng) % 4));
    const double z_gap = interval_gap(0.0, 1.0, p.z(), p.z() + 0.5);
    const double gx = std::max(0.0, std::abs(p.x()) - 0.25 - 0.5);
    const double gy = std::max(0.0, std::abs(p.y()) - 0.5 - 0.25);
    const double box_gap = product_distance(std::hypot(gx, gy), z_gap);
    const Vec2 nearest = p.head<2>().cwiseMax(Vec2(-0.25, -0.5)).cwiseMin(Vec2(0.25, 0.5));
    const double disc_gap =
        product_distance(std::max(0.0, (p.head<2>() - nearest).norm() - 0.5), z_gap);
    if (box_gap > 0.0) {
      EXPECT_NEAR(with_box.clearance(at(0, 0, 0), placement(p, 0.0)), box_gap, 1e-9)
          << p.transpose();
    }
    if (disc_gap > 0.0) {
      EXPECT_NEAR(with_disc.clearance(at(0, 0, 0), placement(p, 0.0)), disc_gap, 1e-8)
          << p.transpose();
    }
  }
}

TEST(ProximityQueryTest, CapsuleCylinderAndPolygonAgainstASphere) {
  const Body ball = round(ShapeSpec::Type::Sphere, 0.1);
  ProximityQuery capsule(round(ShapeSpec::Type::Capsule, 0.2, 1.0), ball);
  EXPECT_NEAR(capsule.clearance(at(0, 0, 0), at(0, 0, 1.5)), 1.5 - 1.0 - 0.1, 1e-9);
  EXPECT_NEAR(capsule.clearance(at(0, 0, 0), at(1, 0, 0.5)), 1 - 0.2 - 0.1, 1e-9);
  EXPECT_NEAR(capsule.clearance(at(0, 0, 0), at(0, 0, -0.5)), 0.5 - 0.1, 1e-9);
  ProximityQuery cylinder(round(ShapeSpec::Type::Cylinder, 0.2, 1.0), ball);
  EXPECT_NEAR(cylinder.clearance(at(0, 0, 0), at(0, 0, 1.5)), 0.4, 1e-8);
  EXPECT_NEAR(cylinder.clearance(at(0, 0, 0), at(0, 1, 0.5)), 0.7, 1e-8);

  ShapeSpec prism = spec(ShapeSpec::Type::Polygon);
  prism.points = {Vec2(-0.4, -0.3), Vec2(0.4, -0.3), Vec2(0.5, 0.1), Vec2(0, 0.4)};
  prism.height = 0.7;
  ProximityQuery polygon(Body::from_spec(prism), ball);
  EXPECT_NEAR(polygon.clearance(at(0, 0, 0), at(0, -1, 0.35)), 0.7 - 0.1, 1e-8);
  EXPECT_NEAR(polygon.clearance(at(0, 0, 0), at(0, 0, 1.0)), 0.3 - 0.1, 1e-8);
  EXPECT_NEAR(polygon.clearance(at(0, 0, 0), at(-1, -0.3, -0.5)), std::hypot(0.6, 0.5) - 0.1, 1e-8);
  EXPECT_TRUE(polygon.overlaps(at(0, 0, 0), at(0, 0, 0.35)));
  EXPECT_EQ(polygon.clearance(at(0, 0, 0), at(0, 0, 0.35)), 0.0);
  // Turned by a yaw of pi, the slanted edges face -x: the sphere at +x sees the straight edge.
  EXPECT_NEAR(polygon.clearance(at(0, 0, 0, kPi), at(0.0, 1.0, 0.35)), 0.7 - 0.1, 1e-8);
}

TEST(ProximityQueryTest, PrimitiveInsideAnotherOverlaps) {
  ProximityQuery q(box(Vec3(2, 2, 2)), round(ShapeSpec::Type::Sphere, 0.1));
  EXPECT_TRUE(q.overlaps(at(0, 0, 0), at(0, 0, 1)));
  EXPECT_EQ(q.clearance(at(0, 0, 0), at(0, 0, 1)), 0.0);
  ProximityQuery discs(round(ShapeSpec::Type::Disc, 1.0, 2.0), round(ShapeSpec::Type::Disc, 0.1));
  EXPECT_TRUE(discs.overlaps(at(0, 0, 0), at(0.2, 0, 0.5)));
  EXPECT_EQ(discs.clearance(at(0, 0, 0), at(0.2, 0, 0.5)), 0.0);
}

TEST(ProximityQueryTest, MeshCubeAgainstASphere) {
  const test_support::TempFolder dir("shapes");
  ShapeSpec cube = mesh_spec(dir.write("cube.ply", test::ply_box()));
  cube.offset = Vec3(-0.5, -0.5, -0.5);  // centred on its frame origin
  ProximityQuery q(Body::from_spec(cube), round(ShapeSpec::Type::Sphere, 0.2));
  EXPECT_NEAR(q.clearance(at(0, 0, 0), at(1, 0, 0)), 0.3, 1e-9);
  EXPECT_NEAR(q.clearance(at(0, 0, 0), at(1, 1, 1)), std::sqrt(3.0) * 0.5 - 0.2, 1e-9);
  EXPECT_NEAR(q.clearance(at(2, 3, 4, 0.3), at(2, 3, 4 - 1.5)), 0.8, 1e-9);
  EXPECT_FALSE(q.overlaps(at(0, 0, 0), at(1, 0, 0)));
  EXPECT_TRUE(q.overlaps(at(0, 0, 0), at(0.6, 0, 0)));
  EXPECT_EQ(q.clearance(at(0, 0, 0), at(0.6, 0, 0)), 0.0);
  // FCL's surface-mesh limit: a sphere fully inside the cube touches no triangle.
  EXPECT_FALSE(q.overlaps(at(0, 0, 0), at(0, 0, 0)));
  EXPECT_NEAR(q.clearance(at(0, 0, 0), at(0, 0, 0)), 0.3, 1e-9);
  // The convex-hull model is a solid.
  cube.convex_hull_model = true;
  ProximityQuery solid(Body::from_spec(cube), round(ShapeSpec::Type::Sphere, 0.2));
  EXPECT_TRUE(solid.overlaps(at(0, 0, 0), at(0, 0, 0)));
  EXPECT_EQ(solid.clearance(at(0, 0, 0), at(0, 0, 0)), 0.0);
  EXPECT_NEAR(solid.clearance(at(0, 0, 0), at(1, 0, 0)), 0.3, 1e-8);
}

TEST(ProximityQueryTest, MeshCubeAgainstMeshCube) {
  const test_support::TempFolder dir("shapes");
  const Body a = Body::from_spec(mesh_spec(dir.write("a.ply", test::ply_box())));
  const Body b = Body::from_spec(mesh_spec(dir.write("b.ply", test::ply_box(0.5, 2, 1))));
  ProximityQuery q(a, b);
  EXPECT_NEAR(q.clearance(at(0, 0, 0), at(1.25, 0, 0)), 0.25, 1e-9);
  EXPECT_NEAR(q.clearance(at(0, 0, 0), at(0, 0, 1.5)), 0.5, 1e-9);
  EXPECT_NEAR(q.clearance(at(0, 0, 0), at(3, 1, 0, kPi / 2)), 3 - 2 - 1, 1e-9);
  EXPECT_TRUE(q.overlaps(at(0, 0, 0), at(0.9, 0, 0)));
  EXPECT_EQ(q.clearance(at(0, 0, 0), at(0.9, 0, 0)), 0.0);
}

/// The RB-KAIROS frame is an arch: a box under its deck lies inside its bounding box but does not
/// touch it.
TEST(ProximityQueryTest, RbKairosOpenDeckDoesNotHoldABoxButItsConvexHullDoes) {
  const Body deck_box = box(Vec3(0.3, 0.2, 0.1));  // z from 0 to 0.1: centred at (0, 0, 0.05)
  ShapeSpec s = mesh_spec(data_mesh("rbkairos_frames.stl"));
  const Body frame = Body::from_spec(s);
  const Bounds bounds = frame.local_bounds();
  EXPECT_LT(bounds.min.z(), 0.0);
  EXPECT_GT(bounds.max.z(), 0.1);
  ProximityQuery q(frame, deck_box);
  EXPECT_FALSE(q.overlaps(at(0, 0, 0), at(0, 0, 0)));
  EXPECT_NEAR(q.clearance(at(0, 0, 0), at(0, 0, 0)), 0.1125, 1e-4);

  s.convex_hull_model = true;
  const Body hull = Body::from_spec(s);
  EXPECT_EQ(hull.triangle_count(), frame.triangle_count());
  EXPECT_GE(hull.collision_mesh().triangles.size(), 4U);
  EXPECT_LT(hull.collision_mesh().triangles.size(), frame.triangle_count());
  ProximityQuery solid(hull, deck_box);
  EXPECT_TRUE(solid.overlaps(at(0, 0, 0), at(0, 0, 0)));
  EXPECT_EQ(solid.clearance(at(0, 0, 0), at(0, 0, 0)), 0.0);
  // Apart, the hull is no farther than the mesh and no nearer than the bounding box.
  for (const double x : {1.0, 1.5, 3.0}) {
    const double box_gap = x - 0.15 - bounds.max.x();
    const double to_hull = solid.clearance(at(0, 0, 0), at(x, 0, 0));
    EXPECT_LE(to_hull, q.clearance(at(0, 0, 0), at(x, 0, 0)) + 1e-9) << x;
    EXPECT_GE(to_hull, box_gap - 1e-9) << x;
    EXPECT_LE(to_hull, box_gap + 2e-3) << x;
  }
}

TEST(ProximityQueryTest, MeshMeshClearanceIsBetweenBoxGapAndVertexDistance) {
  const Body mir = Body::from_spec(mesh_spec(data_mesh("mir100_base_collision.stl")));
  const Body jackal = Body::from_spec(mesh_spec(data_mesh("jackal_base.stl")));
  ProximityQuery q(mir, jackal);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 20; ++i) {
    const Placement pa = at(0, 0, 0);
    const Placement pb = at(1.2 + 0.5 * u(rng), u(rng), 0.0, kPi * u(rng));
    const double d = q.clearance(pa, pb);
    double vertex_distance = 1e300;
    for (std::size_t k = 0; k < mir.mesh().vertices.size(); k += 7) {
      for (std::size_t m = 0; m < jackal.mesh().vertices.size(); m += 3) {
        vertex_distance = std::min(
            vertex_distance, (pa * mir.mesh().vertices[k] - pb * jackal.mesh().vertices[m]).norm());
      }
    }
    EXPECT_LE(d, vertex_distance + 1e-12);
    // A lower bound: every triangle of each mesh is inside its body's disc about z.
    const double axes = (pb.translation() - pa.translation()).head<2>().norm();
    EXPECT_GE(d, axes - mir.radius_about_z() - jackal.radius_about_z() - 1e-12);
    EXPECT_EQ(d > 0.0, !q.overlaps(pa, pb));
  }
  EXPECT_EQ(q.clearance(at(0, 0, 0), at(0.1, 0, 0)), 0.0);
  EXPECT_TRUE(q.overlaps(at(0, 0, 0), at(0.1, 0, 0)));
}

/// overlaps() between two meshes first re-tests the triangles of its last overlap. Along ray scans
/// out of an overlap (5 mm steps, as MotionOracle makes them), every answer must equal that of a
/// new query object, which has no triangles to re-test and asks FCL alone.
TEST(ProximityQueryTest, MeshOverlapsByTheLastTrianglesAgreeWithFcl) {
  const Body mir = Body::from_spec(mesh_spec(data_mesh("mir100_base_collision.stl")));
  ShapeSpec js = mesh_spec(data_mesh("jackal_base.stl"));
  js.rpy_deg = Vec3(90, 0, 90);
  js.offset = Vec3(0, 0, -0.0655);
  const Body jackal = Body::from_spec(js);
  ProximityQuery q(mir, jackal);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int overlapping = 0, free = 0;
  for (int ray = 0; ray < 12; ++ray) {
    const double heading = kPi * u(rng);
    const double yaw_a = kPi * u(rng), yaw_b = kPi * u(rng);
    const Vec2 start(0.2 * u(rng), 0.2 * u(rng));
    for (int step = 0; step <= 200; ++step) {
      const Vec2 p = start + 0.005 * step * Vec2(std::cos(heading), std::sin(heading));
      const Placement pa = at(0, 0, 0, yaw_a);
      const Placement pb = at(p.x(), p.y(), 0.0, yaw_b);
      const bool hit = q.overlaps(pa, pb);
      ProximityQuery fresh(mir, jackal);
      ASSERT_EQ(hit, fresh.overlaps(pa, pb)) << "ray " << ray << " step " << step;
      EXPECT_EQ(fresh.witness_overlaps(), 0);
      (hit ? overlapping : free) += 1;
    }
  }
  // The rays start inside and end 1 m away: both answers occur, and most overlaps came from
  // the re-tested triangles.
  EXPECT_GT(free, 100);
  EXPECT_GT(overlapping, 100);
  EXPECT_GT(q.witness_overlaps(), overlapping / 2);
  EXPECT_LT(q.witness_overlaps(), overlapping);
  EXPECT_EQ(q.collision_queries(), overlapping + free);
}

/// A witness proves only conflicts that are there: along rays from a conflict, every placement
/// it calls conflicting is one that a fresh full query (a traversal of both trees) calls so,
/// with and without padding.
TEST(ProximityQueryTest, WitnessesProveConflictsOnlyWhileTheirTrianglesConflict) {
  ShapeSpec ms = mesh_spec(data_mesh("mir100_base_collision.stl"));
  ShapeSpec js = mesh_spec(data_mesh("jackal_base.stl"));
  js.rpy_deg = Vec3(90, 0, 90);
  js.offset = Vec3(0, 0, -0.0655);
  for (const double padding : {0.0, 0.03}) {
    const Body mir = Body::from_spec(ms).padded(padding);
    const Body jackal = Body::from_spec(js);
    ProximityQuery q(mir, jackal);
    ASSERT_TRUE(q.has_witnesses());
    EXPECT_FALSE(q.last_witness().valid());
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int proven = 0, unproven = 0;
    for (int ray = 0; ray < 8; ++ray) {
      const double heading = kPi * u(rng);
      const double yaw_b = kPi * u(rng);
      const Vec2 start(0.1 * u(rng), 0.1 * u(rng));
      const Vec2 dir(std::cos(heading), std::sin(heading));
      // The witness of the conflict at the ray's start, tried along the ray.
      ASSERT_TRUE(q.overlaps(at(0, 0, 0), at(start.x(), start.y(), 0.0, yaw_b))) << ray;
      const ProximityQuery::Witness w = q.last_witness();
      ASSERT_TRUE(w.valid()) << ray;
      for (int step = 0; step <= 100; ++step) {
        const Vec2 p = start + 0.01 * step * dir;
        const Placement pb = at(p.x(), p.y(), 0.0, yaw_b);
        const bool says = q.witness_conflicts(w, at(0, 0, 0), pb);
        // Every conflict it proves is one the full query sees.
        if (says) {
          ProximityQuery fresh(mir, jackal);
          EXPECT_TRUE(fresh.overlaps(at(0, 0, 0), pb)) << "ray " << ray << " step " << step;
        }
        (says ? proven : unproven) += 1;
      }
    }
    // Near the start the triangles still conflict; 1 m away they cannot.
    EXPECT_GT(proven, 8) << padding;
    EXPECT_GT(unproven, 400) << padding;
    EXPECT_EQ(q.triangle_tests(), proven + unproven);
    // A witness of another pair's shape, or an invalid one, proves nothing.
    EXPECT_FALSE(q.witness_conflicts(ProximityQuery::Witness{}, at(0, 0, 0), at(0, 0, 0)));
    EXPECT_FALSE(q.witness_conflicts(ProximityQuery::Witness{0, 1 << 30, 0}, at(0, 0, 0),
                                     at(0, 0, 0)));
  }
}

/// clearance_within(cap) is the mesh distance below the cap and at least the cap above it.
TEST(ProximityQueryTest, CappedClearanceIsExactBelowTheCap) {
  ShapeSpec js = mesh_spec(data_mesh("jackal_base.stl"));
  js.rpy_deg = Vec3(90, 0, 90);
  js.offset = Vec3(0, 0, -0.0655);
  const Body mir = Body::from_spec(mesh_spec(data_mesh("mir100_base_collision.stl")));
  const Body jackal = Body::from_spec(js);
  ProximityQuery capped(mir, jackal);
  ProximityQuery exact(mir, jackal);
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double cap = 0.02;
  int below = 0, above = 0, conflicts = 0;
  for (int i = 0; i < 300; ++i) {
    const Placement pa = at(0, 0, 0, kPi * u(rng));
    const Placement pb = at(0.9 * u(rng), 0.9 * u(rng), 0.0, kPi * u(rng));
    const double d = exact.clearance(pa, pb);
    const double c = capped.clearance_within(pa, pb, cap);
    if (d < cap) {
      EXPECT_NEAR(c, d, 1e-12) << i;
      ++(d > 0.0 ? below : conflicts);
      if (d == 0.0) {
        EXPECT_TRUE(capped.witness_conflicts(capped.last_witness(), pa, pb)) << i;
      }
    } else {
      EXPECT_GE(c, cap) << i;
      EXPECT_LE(c, d) << i;
      ++above;
    }
  }
  EXPECT_GT(below, 3);
  EXPECT_GT(above, 50);
  EXPECT_GT(conflicts, 50);
  EXPECT_EQ(capped.distance_queries(), 300);
}

/// Primitives and a mesh against a primitive never take the triangle shortcut.
TEST(ProximityQueryTest, OnlyMeshPairsReTestTriangles) {
  const Body mir = Body::from_spec(mesh_spec(data_mesh("mir100_base_collision.stl")));
  ProximityQuery with_box(mir, box(Vec3(0.3, 0.3, 2.0)));  // through the deck
  ProximityQuery boxes(box(Vec3(1, 1, 1)), box(Vec3(0.3, 0.3, 0.3)));
  for (int i = 0; i < 50; ++i) {
    const Placement pb = at(0.3 + 0.001 * i, 0.0, 0.0);
    EXPECT_TRUE(with_box.overlaps(at(0, 0, 0), pb)) << i;
    EXPECT_TRUE(boxes.overlaps(at(0, 0, 0), pb)) << i;
  }
  EXPECT_EQ(with_box.witness_overlaps(), 0);
  EXPECT_EQ(boxes.witness_overlaps(), 0);
}

TEST(ProximityQueryTest, QueriesOnSharedBodiesFromTwoThreadsAgree) {
  const Body mir = Body::from_spec(mesh_spec(data_mesh("mir100_base_collision.stl")));
  const Body ball = round(ShapeSpec::Type::Sphere, 0.2);
  const auto sweep = [&](std::vector<double>& out) {
    ProximityQuery q(mir, ball);
    for (int i = 0; i < 200; ++i) {
      out.push_back(q.clearance(at(0, 0, 0), at(-1 + 0.01 * i, 0.4, 0.2)));
    }
  };
  std::vector<double> alone;
  sweep(alone);
  std::vector<double> first;
  std::vector<double> second;
  std::thread t1([&] { sweep(first); });
  std::thread t2([&] { sweep(second); });
  t1.join();
  t2.join();
  EXPECT_EQ(first, alone);
  EXPECT_EQ(second, alone);
}

TEST(ProximityQueryTest, MovesKeepTheStateAndTheCounts) {
  ProximityQuery q(round(ShapeSpec::Type::Sphere, 0.5), round(ShapeSpec::Type::Sphere, 0.5));
  EXPECT_NEAR(q.clearance(at(0, 0, 0), at(3, 0, 0)), 2.0, 1e-12);
  ProximityQuery moved(std::move(q));
  EXPECT_EQ(moved.distance_queries(), 1);
  EXPECT_NEAR(moved.clearance(at(0, 0, 0), at(0, 4, 0)), 3.0, 1e-12);
  EXPECT_FALSE(moved.overlaps(at(0, 0, 0), at(0, 4, 0)));
  EXPECT_EQ(moved.distance_queries(), 2);
  EXPECT_EQ(moved.collision_queries(), 1);
}


/// The TurtleBot3 (0.1415 m tall) and the RB-KAIROS frame, whose deck lies above it.
struct UnderDeck {
  Body frame = Body::from_spec(mesh_spec(data_mesh("rbkairos_frames.stl")));
  Body turtlebot = Body::from_spec(mesh_spec(data_mesh("turtlebot3_burger_base.stl"), 0.001));
};

TEST(ProximityQueryTest, AZBandKeepsExactlyTheTrianglesThatMeetIt) {
  const UnderDeck d;
  const double lo = 0.0, hi = d.turtlebot.local_bounds().max.z();
  EXPECT_NEAR(hi, 0.1415, 1e-4);
  const std::optional<Body> part = d.frame.in_z_band(lo, hi);
  ASSERT_TRUE(part.has_value());
  // By hand: a triangle is kept when its z extent meets [lo, hi].
  std::size_t meeting = 0;
  const TriangleMesh& m = d.frame.mesh();
  for (const auto& t : m.triangles) {
    const double z0 = std::min({m.vertices[t[0]].z(), m.vertices[t[1]].z(), m.vertices[t[2]].z()});
    const double z1 = std::max({m.vertices[t[0]].z(), m.vertices[t[1]].z(), m.vertices[t[2]].z()});
    meeting += z1 >= lo && z0 <= hi;
  }
  EXPECT_EQ(part->triangle_count(), meeting);
  EXPECT_LT(part->triangle_count(), d.frame.triangle_count() / 4);  // the deck is most of it
  for (const auto& t : part->mesh().triangles) {
    const auto& v = part->mesh().vertices;
    EXPECT_LE(std::min({v[t[0]].z(), v[t[1]].z(), v[t[2]].z()}), hi);
    EXPECT_GE(std::max({v[t[0]].z(), v[t[1]].z(), v[t[2]].z()}), lo);
  }
  // Its vertices are those its triangles use, no others.
  EXPECT_LE(part->mesh().vertices.size(), 3 * part->triangle_count());
  EXPECT_LE(part->local_bounds().max.z(), d.frame.local_bounds().max.z());
  EXPECT_EQ(part->type(), ShapeSpec::Type::Mesh);
  // Asked again: the same part.
  EXPECT_EQ(&d.frame.in_z_band(lo, hi)->impl(), &part->impl());
  // A band holding everything gives the body itself; one above it nothing.
  const Bounds all = d.frame.local_bounds();
  EXPECT_EQ(&d.frame.in_z_band(all.min.z(), all.max.z())->impl(), &d.frame.impl());
  EXPECT_FALSE(d.frame.in_z_band(all.max.z() + 1e-6, all.max.z() + 1.0).has_value());
  // Solids come back whole.
  const Body b = box(Vec3(1, 1, 1));
  EXPECT_EQ(&b.in_z_band(5.0, 6.0)->impl(), &b.impl());
  ShapeSpec hull = mesh_spec(data_mesh("rbkairos_frames.stl"));
  hull.convex_hull_model = true;
  const Body solid = Body::from_spec(hull);
  EXPECT_EQ(&solid.in_z_band(lo, hi)->impl(), &solid.impl());
  try {
    (void)d.frame.in_z_band(1.0, 0.5);
    ADD_FAILURE() << "no InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("[1, 0.5]"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)d.frame.in_z_band(0.0, std::nan("")), InvalidInput);
}

// Placements that only turn about z keep every triangle at its height: overlap answers against
// the parts are those against the whole bodies, and their distances are no smaller.
TEST(ProximityQueryTest, PartsInTheirZBandsOverlapExactlyAsTheWholeBodies) {
  const UnderDeck d;
  const Body frame_part = *d.frame.in_z_band(0.0, 0.142);
  const Body bot_part = *d.turtlebot.in_z_band(d.frame.local_bounds().min.z(), 0.142);
  ProximityQuery whole(d.frame, d.turtlebot);
  ProximityQuery part(frame_part, bot_part);
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0, misses = 0;
  for (int i = 0; i < 400; ++i) {
    const Placement pa = at(0.1 * u(rng), 0.1 * u(rng), 0.0, 0.2 * u(rng));
    const Placement pb = at(0.6 * u(rng), 0.5 * u(rng), 0.0, kPi * u(rng));
    const bool hit = whole.overlaps(pa, pb);
    EXPECT_EQ(part.overlaps(pa, pb), hit) << i;
    (hit ? hits : misses) += 1;
    if (i % 40 == 0) {
      EXPECT_GE(part.clearance(pa, pb), whole.clearance(pa, pb) - 1e-12) << i;
    }
  }
  EXPECT_GT(hits, 20);
  EXPECT_GT(misses, 20);
  // Under the deck, beside its opening: the whole frame is 5.5 mm above the robot, the part
  // (legs and the frame's lower rails) 0.29 m away.
  EXPECT_NEAR(whole.clearance(at(0, 0, 0), at(0, 0.2, 0)), 0.0055, 5e-4);
  EXPECT_GT(part.clearance(at(0, 0, 0), at(0, 0.2, 0)), 0.25);
}


// White-box: the pieces hold every vertex of the mesh, and every sphere of the tree holds the
// points of the pieces under it.
TEST(ProximityQueryTest, PiecesHoldEveryVertexUnderTheirSpheres) {
  const UnderDeck d;
  for (const Body* body : {&d.frame, &d.turtlebot}) {
    const auto& pieces = *body->impl().pieces;
    ASSERT_FALSE(pieces.nodes.empty());
    std::vector<int> leaves;
    for (std::size_t i = 0; i < pieces.nodes.size(); ++i) {
      const auto& n = pieces.nodes[i];
      if (n.piece >= 0) {
        leaves.push_back(static_cast<int>(i));
        for (const Vec3& p : pieces.points[static_cast<std::size_t>(n.piece)]) {
          EXPECT_LE((p - n.centre).norm(), n.radius + 1e-12);
        }
        continue;
      }
      // Every point of every piece under the node lies in its sphere.
      std::vector<int> below{n.left, n.right};
      while (!below.empty()) {
        const auto& c = pieces.nodes[static_cast<std::size_t>(below.back())];
        below.pop_back();
        if (c.piece < 0) {
          below.push_back(c.left);
          below.push_back(c.right);
          continue;
        }
        for (const Vec3& p : pieces.points[static_cast<std::size_t>(c.piece)]) {
          EXPECT_LE((p - n.centre).norm(), n.radius + 1e-12);
        }
      }
    }
    EXPECT_EQ(leaves.size(), pieces.points.size());
    EXPECT_GE(pieces.points.size(), body->triangle_count() / 256);
    // Every vertex is inside the hull of some piece: within the sphere of a piece whose points'
    // bounding box holds it.
    const auto& vertices = body->mesh().vertices;
    for (std::size_t v = 0; v < vertices.size(); v += 13) {
      bool held = false;
      for (const auto& pts : pieces.points) {
        Vec3 lo = pts[0], hi = pts[0];
        for (const Vec3& p : pts) {
          lo = lo.cwiseMin(p);
          hi = hi.cwiseMax(p);
        }
        if ((vertices[v].array() >= lo.array() - 1e-12).all() &&
            (vertices[v].array() <= hi.array() + 1e-12).all()) {
          held = true;
          break;
        }
      }
      EXPECT_TRUE(held) << "vertex " << v;
    }
  }
}

// The piece bound against FCL's exact mesh distance: never above it, close to it, and > 0 where
// the hulls touch but the bodies are far apart (the robot between the frame's legs).
TEST(ProximityQueryTest, PieceClearanceBoundsTheMeshDistanceFromBelowAndTightly) {
  const UnderDeck d;
  const Body frame_part = *d.frame.in_z_band(0.0, 0.142);
  const Body mir = Body::from_spec(mesh_spec(data_mesh("mir100_base_collision.stl")));
  const Body jackal = Body::from_spec(mesh_spec(data_mesh("jackal_base.stl")));
  struct Case {
    const Body* a;
    const Body* b;
    double spread;
  };
  std::mt19937 rng(913);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> ratios;
  int hulls_touch_pieces_prove = 0;
  for (const Case c : {Case{&frame_part, &d.turtlebot, 0.5}, Case{&mir, &jackal, 1.2}}) {
    ProximityQuery q(*c.a, *c.b);
    ASSERT_TRUE(q.has_pieces());
    long expected_queries = 0;
    for (int i = 0; i < 150; ++i) {
      const Placement pa = at(0.05 * u(rng), 0.05 * u(rng), 0.0, 0.2 * u(rng));
      const Placement pb = at(c.spread * u(rng), c.spread * u(rng), 0.0, kPi * u(rng));
      const double exact = q.clearance(pa, pb);
      const double bound = q.piece_clearance(pa, pb);
      ++expected_queries;
      EXPECT_GE(bound, 0.0);
      EXPECT_LE(bound, exact + 1e-12) << i;
      if (exact > 0.01) ratios.push_back(bound / exact);
      if (exact > 0.05 && q.hull_clearance(pa, pb) == 0.0 && bound > 0.5 * exact) {
        ++hulls_touch_pieces_prove;
      }
      // clearance_bound: the hulls' distance when they are apart, else the exact distance when
      // it is below kExactBelow, and a bound of at least kExactBelow when it is not.
      const double hull = q.hull_clearance(pa, pb);
      const double cb = q.clearance_bound(pa, pb);
      EXPECT_LE(cb, exact + 1e-12) << i;
      if (hull > 0.0) {
        EXPECT_EQ(cb, hull) << i;
      } else if (exact < ProximityQuery::kExactBelow) {
        EXPECT_EQ(cb, exact) << i;
      } else {
        EXPECT_GE(cb, ProximityQuery::kExactBelow) << i;
      }
      // Asked to prove more than it can, it says 0; asked for less, it gives the same bound.
      if (bound > 0.0) {
        EXPECT_EQ(q.piece_clearance(pa, pb, 0.5 * bound), bound) << i;
        EXPECT_EQ(q.piece_clearance(pa, pb, 2.0 * bound + 1e-6), 0.0) << i;
        expected_queries += 2;
      }
    }
    EXPECT_EQ(q.piece_queries(), expected_queries);
  }
  ASSERT_GT(ratios.size(), 100U);
  std::sort(ratios.begin(), ratios.end());
  EXPECT_GT(ratios[ratios.size() / 2], 0.9);  // median
  EXPECT_GT(ratios[ratios.size() / 10], 0.5);
  EXPECT_GT(hulls_touch_pieces_prove, 20);
  // Under the deck's opening-side, where the whole frame's hull holds the robot.
  ProximityQuery q(frame_part, d.turtlebot);
  EXPECT_EQ(q.hull_clearance(at(0, 0, 0), at(0, 0.2, 0)), 0.0);
  EXPECT_GT(q.piece_clearance(at(0, 0, 0), at(0, 0.2, 0)), 0.2);
  // Pairs without pieces on both sides: the hull bound.
  ProximityQuery with_box(frame_part, box(Vec3(0.2, 0.2, 0.1)));
  EXPECT_FALSE(with_box.has_pieces());
  EXPECT_EQ(with_box.piece_clearance(at(0, 0, 0), at(2, 0, 0)),
            with_box.hull_clearance(at(0, 0, 0), at(2, 0, 0)));
  EXPECT_EQ(with_box.piece_queries(), 0);
}

}  // namespace
}  // namespace collmap::shapes
