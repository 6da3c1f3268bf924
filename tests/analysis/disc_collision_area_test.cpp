// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <collmap/analysis/avoidance/disc_collision_area.hpp>
#include <collmap/core/error.hpp>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "support/disc_oracle.hpp"
#include "support/disc_scenarios.hpp"
#include "support/pair_fixture.hpp"

namespace collmap::analysis {
namespace {

// The centers c_k = p_H(t_k) - p_L(t_k) over the samples whose height ranges meet, computed
// here from the sampled positions.
std::vector<Vec2> centers_of(const test_support::PairFixture& f) {
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < std::max(f.high_positions.size(), f.low_positions.size()); ++k) {
    const Vec3& ph = test_support::at_or_last(f.high_positions, k);
    const Vec3& pl = test_support::at_or_last(f.low_positions, k);
    const bool heights =
        pl.z() <= ph.z() + f.high_disc().height && ph.z() <= pl.z() + f.low_disc().height;
    if (heights) out.emplace_back(ph.x() - pl.x(), ph.y() - pl.y());
  }
  return out;
}

// Smallest |delta| of a collision-free translation found by a polar search: rings of radius
// i * h, each sampled every h / radius rad; the first ring holding a free point.
double polar_search(test_support::TranslationChecker& check, double h, double max_radius,
                    Vec2* where = nullptr) {
  if (!check.collides(Vec2::Zero())) return 0.0;
  for (double rho = h; rho <= max_radius; rho += h) {
    const int n = std::max(8, static_cast<int>(std::ceil(2.0 * test_support::kPi * rho / h)));
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * test_support::kPi * i / n;
      const Vec2 d(rho * std::cos(a), rho * std::sin(a));
      if (!check.collides(d)) {
        if (where) *where = d;
        return rho;
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

TEST(DiscCollisionAreaTest, RayExitAndContainsForTwoDiscsByHand) {
  // Discs of radius 0.6 around (0, 0) and (1, 0): along +x the union covers [-0.6, 1.6], along
  // +y only the first disc, up to 0.6; along -x up to 0.6.
  const DiscCollisionArea area({Vec2(0, 0), Vec2(1, 0)}, 0.6);
  EXPECT_DOUBLE_EQ(area.radius(), 0.6);
  EXPECT_EQ(area.centers().size(), 2u);
  auto x = area.ray_exit(Vec2(1, 0), 10.0);
  ASSERT_TRUE(x);
  EXPECT_NEAR(*x, 1.6, 1e-6);
  EXPECT_GT(*x, 1.6);
  auto y = area.ray_exit(Vec2(0, 1), 10.0);
  ASSERT_TRUE(y);
  EXPECT_NEAR(*y, 0.6, 1e-6);
  auto mx = area.ray_exit(Vec2(-1, 0), 10.0);
  ASSERT_TRUE(mx);
  EXPECT_NEAR(*mx, 0.6, 1e-6);
  EXPECT_FALSE(area.contains(*x * Vec2(1, 0)));
  EXPECT_TRUE(area.contains(Vec2(1.6 - 1e-9, 0.0)));
  EXPECT_TRUE(area.contains(Vec2(0.5, 0.3)));
  EXPECT_FALSE(area.contains(Vec2(0.5, 0.34)));  // (0.5, sqrt(0.11) = 0.3317) is the crossing
  // Touching counts: exactly on the first circle.
  EXPECT_TRUE(area.contains(Vec2(0.0, 0.6)));
  // Beyond max_distance: none.
  EXPECT_FALSE(area.ray_exit(Vec2(1, 0), 1.5).has_value());
}

TEST(DiscCollisionAreaTest, RayExitSkipsPastDiscsThatOverlapAlongTheRay) {
  // A chain of discs along +x spaced 1 apart with radius 0.55: overlapping, the ray from the
  // origin leaves at 4 + 0.55. A gap (radius 0.45) lets it out at 0.45.
  std::vector<Vec2> chain;
  for (int i = 0; i <= 4; ++i) chain.emplace_back(i, 0.0);
  auto out = DiscCollisionArea(chain, 0.55).ray_exit(Vec2(1, 0), 10.0);
  ASSERT_TRUE(out);
  EXPECT_NEAR(*out, 4.55, 1e-6);
  out = DiscCollisionArea(chain, 0.45).ray_exit(Vec2(1, 0), 10.0);
  ASSERT_TRUE(out);
  EXPECT_NEAR(*out, 0.45, 1e-6);
}

TEST(DiscCollisionAreaTest, OriginOutsideNeedsNoTranslation) {
  const DiscCollisionArea area({Vec2(2, 0), Vec2(3, 0)}, 0.5);
  EXPECT_FALSE(area.contains(Vec2::Zero()));
  EXPECT_DOUBLE_EQ(*area.ray_exit(Vec2(1, 0), 10.0), 0.0);
  EXPECT_EQ(area.nearest_free(), Vec2::Zero());
  const DiscCollisionArea none({}, 0.5);
  EXPECT_FALSE(none.contains(Vec2::Zero()));
  EXPECT_EQ(none.nearest_free(), Vec2::Zero());
}

TEST(DiscCollisionAreaTest, NearestFreeOfOneDiscIsTheClosestPointOfItsCircle) {
  // Disc of radius 1 around (0.3, 0.4): |c| = 0.5, the nearest free point is c - c / |c| =
  // (-0.3, -0.4), 0.5 away.
  const Vec2 p = DiscCollisionArea({Vec2(0.3, 0.4)}, 1.0).nearest_free();
  EXPECT_NEAR(p.x(), -0.3, 1e-6);
  EXPECT_NEAR(p.y(), -0.4, 1e-6);
  EXPECT_GE(p.norm(), 0.5);
  EXPECT_FALSE(DiscCollisionArea({Vec2(0.3, 0.4)}, 1.0).contains(p));
}

TEST(DiscCollisionAreaTest, NearestFreeOfTwoDiscsIsTheirCrossingWhenThatIsClosest) {
  // Radius 1 around (0.5, +-0.6): each circle's own nearest point to the origin lies inside the
  // other disc. The circles cross on y = 0 at x = 0.5 +- sqrt(1 - 0.36) = 0.5 +- 0.8; the
  // nearest free point is the crossing (-0.3, 0), 0.3 away.
  const DiscCollisionArea area({Vec2(0.5, 0.6), Vec2(0.5, -0.6)}, 1.0);
  const Vec2 p = area.nearest_free();
  EXPECT_NEAR(p.x(), -0.3, 1e-6);
  EXPECT_NEAR(p.y(), 0.0, 1e-6);
  EXPECT_FALSE(area.contains(p));
}

using RoundedPolygon = DiscCollisionArea::RoundedPolygon;

// A rounded square: the square [-1, 1]^2 grown by 0.5, no discs.
TEST(DiscCollisionAreaTest, RoundedSquareByHand) {
  const RoundedPolygon square{{Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)}, 0.5};
  const DiscCollisionArea area({}, 0.1, {square});
  EXPECT_TRUE(area.contains(Vec2(1.4, 0.0)));
  EXPECT_TRUE(area.contains(Vec2(0.0, -1.5)));  // on the boundary: touching counts
  EXPECT_FALSE(area.contains(Vec2(1.6, 0.0)));
  EXPECT_TRUE(area.contains(Vec2(1.3, 1.3)));   // 0.424 m from the corner
  EXPECT_FALSE(area.contains(Vec2(1.4, 1.4)));  // 0.566 m from the corner
  const auto x = area.ray_exit(Vec2(1, 0), 10.0);
  ASSERT_TRUE(x);
  EXPECT_NEAR(*x, 1.5, 1e-6);
  const auto diag = area.ray_exit(Vec2(1, 1).normalized(), 10.0);
  ASSERT_TRUE(diag);
  EXPECT_NEAR(*diag, std::sqrt(2.0) + 0.5, 1e-6);
  EXPECT_FALSE(area.ray_exit(Vec2(1, 0), 1.4));
  const Vec2 best = area.nearest_free();
  EXPECT_NEAR(best.norm(), 1.5, 1e-6);
  EXPECT_FALSE(area.contains(best));
  EXPECT_NEAR(DiscCollisionArea::gap(Vec2(3.0, 0.0), square), 1.5, 1e-15);
  EXPECT_NEAR(DiscCollisionArea::gap(Vec2(0.0, 0.0), square), -0.5, 1e-15);
}

// A segment grown by a radius (a stadium) and one point (a disc) with the union of discs: the
// nearest free point is the crossing of the stadium's edge with a disc's circle, worked out here.
TEST(DiscCollisionAreaTest, StadiumAndDiscCrossingByHand) {
  // Stadium around the segment (-2, 0)-(2, 0) with radius 1: the band |y| <= 1 for |x| <= 2.
  const RoundedPolygon stadium{{Vec2(-2, 0), Vec2(2, 0)}, 1.0};
  // A disc of radius 1.2 at (0, 1) covers the band's top edge for |x| < sqrt(1.44 - 0) ... the
  // nearest points of the union: the stadium's lower edge y = -1 at x = 0 (distance 1).
  const DiscCollisionArea area({Vec2(0.0, 1.0)}, 1.2, {stadium});
  const Vec2 best = area.nearest_free();
  EXPECT_NEAR(best.x(), 0.0, 1e-6);
  EXPECT_NEAR(best.y(), -1.0, 1e-6);
  // A second stadium below pushes the answer to the crossing of the disc's circle with the
  // upper stadium's top edge y = 1: x^2 + 0^2 = 1.44 -> (+-1.2, 1), distance sqrt(2.44).
  const RoundedPolygon below{{Vec2(-3, -1.5), Vec2(3, -1.5)}, 1.0};
  const DiscCollisionArea both({Vec2(0.0, 1.0)}, 1.2, {stadium, below});
  const Vec2 b2 = both.nearest_free();
  EXPECT_NEAR(b2.norm(), std::sqrt(2.44), 1e-6);
  EXPECT_NEAR(std::abs(b2.x()), 1.2, 1e-6);
  EXPECT_NEAR(b2.y(), 1.0, 1e-6);
  EXPECT_FALSE(both.contains(b2));
}

TEST(DiscCollisionAreaTest, RejectsARoundedPolygonWithoutRadiusOrVertices) {
  EXPECT_THROW(DiscCollisionArea({}, 0.1, {RoundedPolygon{{Vec2(0, 0)}, 0.0}}), InvalidInput);
  EXPECT_THROW(DiscCollisionArea({}, 0.1, {RoundedPolygon{{}, 0.3}}), InvalidInput);
}

// Random unions of discs and rounded convex polygons against brute force: membership by direct
// distances, ray exits by dense steps along the ray, the nearest free point by a polar search.
TEST(DiscCollisionAreaTest, DiscsAndRoundedPolygonsMatchBruteForce) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto polygon_distance = [](const Vec2& p, const std::vector<Vec2>& v) {
    // Independent of the library: inside test by winding of a convex polygon, else the nearest
    // edge point.
    if (v.size() == 1) return (p - v[0]).norm();
    double best = std::numeric_limits<double>::infinity();
    bool inside = v.size() >= 3;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Vec2 a = v[i], b = v[(i + 1) % v.size()];
      const Vec2 ab = b - a;
      const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + t * ab - p).norm());
      if (ab.x() * (p - a).y() - ab.y() * (p - a).x() < 0.0) inside = false;
    }
    return inside ? 0.0 : best;
  };
  for (int trial = 0; trial < 12; ++trial) {
    SCOPED_TRACE(trial);
    std::vector<Vec2> centers;
    const int nd = 3 + trial % 5;
    for (int i = 0; i < nd; ++i) centers.emplace_back(0.8 * u(rng), 0.8 * u(rng));
    const double r = 0.3 + 0.2 * (u(rng) + 1.0);
    std::vector<RoundedPolygon> pieces;
    for (int j = 0; j < 1 + trial % 3; ++j) {
      const Vec2 c(1.2 * u(rng), 1.2 * u(rng));
      const int nv = 1 + (trial + j) % 5;  // a point, a segment, triangles ... pentagons
      std::vector<Vec2> v;
      const double a0 = 3.0 * u(rng);
      for (int k = 0; k < nv; ++k) {
        const double a = a0 + 2.0 * test_support::kPi * k / nv;
        const double rad = 0.3 + 0.3 * (u(rng) + 1.0);
        v.push_back(c + rad * Vec2(std::cos(a), std::sin(a)));
      }
      pieces.push_back({v, 0.1 + 0.2 * (u(rng) + 1.0)});
    }
    const DiscCollisionArea area(centers, r, pieces);
    auto inside = [&](const Vec2& p) {
      for (const Vec2& c : centers) {
        if ((c - p).norm() <= r) return true;
      }
      for (const RoundedPolygon& q : pieces) {
        if (polygon_distance(p, q.vertices) <= q.radius) return true;
      }
      return false;
    };
    for (int i = 0; i < 2000; ++i) {
      const Vec2 p(3.0 * u(rng), 3.0 * u(rng));
      ASSERT_EQ(area.contains(p), inside(p)) << p.transpose();
    }
    for (int i = 0; i < 16; ++i) {
      const double a = 2.0 * test_support::kPi * i / 16 + 0.1;
      const Vec2 dir(std::cos(a), std::sin(a));
      const auto exit = area.ray_exit(dir, 10.0);
      ASSERT_TRUE(exit);
      EXPECT_FALSE(inside(*exit * dir));
      for (double d = 0.0; d < *exit - 1e-6; d += 1e-3) ASSERT_TRUE(inside(d * dir)) << d;
    }
    const Vec2 best = area.nearest_free();
    EXPECT_FALSE(inside(best));
    // Polar search: every ring closer than the answer by more than its spacing is covered.
    const double h = 2e-3;
    for (double rho = h; rho < best.norm() - 1e-6; rho += h) {
      const int n = std::max(8, static_cast<int>(std::ceil(2.0 * test_support::kPi * rho / h)));
      for (int i = 0; i < n; ++i) {
        const double a = 2.0 * test_support::kPi * i / n;
        ASSERT_TRUE(inside(rho * Vec2(std::cos(a), std::sin(a)))) << rho << " " << a;
      }
    }
  }
}

TEST(DiscCollisionAreaTest, RejectsARadiusThatIsNotPositive) {
  try {
    DiscCollisionArea({Vec2(0, 0)}, 0.0);
    FAIL() << "no InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "collision area: radius must be > 0");
  }
}

TEST(DiscCollisionAreaTest, ContainsMatchesDirectChecksOfTranslatedTrajectories) {
  std::mt19937 rng(5150);
  test_support::PairOptions options;
  options.servo_period = 0.05;
  options.heights_probability = 0.4;
  int deltas = 0, inside = 0, outside = 0;
  for (int scenario = 0; scenario < 30; ++scenario) {
    const Scenario sc = test_support::random_crossing_pair(rng, options);
    const test_support::PairFixture f = test_support::make_pair_fixture(sc);
    const std::vector<Vec2> centers = centers_of(f);
    const double radius = f.high_disc().radius + f.low_disc().radius;
    const DiscCollisionArea area(centers, radius);
    test_support::TranslationChecker check(f.high_positions, f.high_disc(), f.low_positions,
                                           f.low_disc());
    if (centers.empty()) continue;
    Vec2 lo = centers.front(), hi = centers.front();
    for (const Vec2& c : centers) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
    for (int i = 0; i < 400; ++i) {
      // Around a random center, or anywhere in the bounding box grown by the radius.
      Vec2 d;
      if (i % 2 == 0) {
        d = centers[rng() % centers.size()] +
            Vec2(test_support::uniform(rng, -1.2, 1.2), test_support::uniform(rng, -1.2, 1.2)) *
                radius;
      } else {
        d = Vec2(test_support::uniform(rng, lo.x() - radius, hi.x() + radius),
                 test_support::uniform(rng, lo.y() - radius, hi.y() + radius));
      }
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec2& c : centers) nearest = std::min(nearest, std::abs((c - d).norm() - radius));
      if (nearest < 1e-12) continue;  // on a circle: rounding decides
      const bool direct = check.collides(d);
      EXPECT_EQ(area.contains(d), direct) << "scenario " << scenario << " delta " << d.transpose();
      ++deltas;
      (direct ? inside : outside)++;
    }
  }
  EXPECT_GE(deltas, 10000);
  EXPECT_GE(inside, 2000);
  EXPECT_GE(outside, 2000);
}

TEST(DiscCollisionAreaTest, RayExitMatchesABruteForceSearchAlongRandomDirections) {
  std::mt19937 rng(99);
  test_support::PairOptions options;
  options.servo_period = 0.05;
  int compared = 0;
  for (int scenario = 0; scenario < 15; ++scenario) {
    const Scenario sc = test_support::random_crossing_pair(rng, options);
    const test_support::PairFixture f = test_support::make_pair_fixture(sc);
    const DiscCollisionArea area(centers_of(f), f.high_disc().radius + f.low_disc().radius);
    test_support::TranslationChecker check(f.high_positions, f.high_disc(), f.low_positions,
                                           f.low_disc());
    for (int i = 0; i < 6; ++i) {
      const double a = test_support::uniform(rng, -test_support::kPi, test_support::kPi);
      const Vec2 dir(std::cos(a), std::sin(a));
      const auto code = area.ray_exit(dir, 10.0);
      const auto brute = check.ray_exit(dir, 10.0);
      ASSERT_EQ(code.has_value(), brute.has_value());
      if (!code) continue;
      EXPECT_NEAR(*code, *brute, 1e-4) << "scenario " << scenario;
      EXPECT_FALSE(check.collides(*code * dir));
      EXPECT_FALSE(area.contains(*code * dir));
      ++compared;
    }
  }
  EXPECT_EQ(compared, 90);
}

TEST(DiscCollisionAreaTest, NearestFreeMatchesAPolarSearchOnRandomScenarios) {
  std::mt19937 rng(31);
  test_support::PairOptions options;
  options.servo_period = 0.05;
  int compared = 0, attempts = 0;
  const double h = 2e-3;
  while (compared < 10 && attempts < 100) {
    ++attempts;
    const Scenario sc = test_support::random_crossing_pair(rng, options);
    const test_support::PairFixture f = test_support::make_pair_fixture(sc);
    const DiscCollisionArea area(centers_of(f), f.high_disc().radius + f.low_disc().radius);
    test_support::TranslationChecker check(f.high_positions, f.high_disc(), f.low_positions,
                                           f.low_disc());
    if (!check.collides(Vec2::Zero())) continue;
    ++compared;
    const Vec2 best = area.nearest_free();
    EXPECT_FALSE(check.collides(best)) << compared;
    EXPECT_FALSE(area.contains(best));
    const double grid = polar_search(check, h, 10.0);
    ASSERT_TRUE(std::isfinite(grid));
    // Never worse than the search's free point, never better than the true optimum (the first
    // free ring lies at most about h beyond it).
    EXPECT_LE(best.norm(), grid + 1e-3) << compared;
    EXPECT_GE(best.norm(), grid - 2.0 * h - 1e-3) << compared;
  }
  EXPECT_EQ(compared, 10);
}

}  // namespace
}  // namespace collmap::analysis
