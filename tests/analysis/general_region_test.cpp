// SPDX-License-Identifier: MIT
// The general region builder (analysis/general_region.hpp) against independent oracles: the disc
// closed form, a hand-written closed form for axis-aligned boxes, dense sampling with direct
// overlap queries on the shipped meshes, static obstacles, and the continuous-time certificate.
#include <collmap/analysis/regions/general_region.hpp>

#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/regions/disc_region.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/velocity_profile.hpp>
#include <collmap/paths/arc_path.hpp>
#include <collmap/paths/bezier_path.hpp>
#include <collmap/paths/line_path.hpp>
#include <collmap/paths/polyline_path.hpp>
#include <collmap/paths/spline_path.hpp>
#include <collmap/paths/translated_path.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include "support/disc_scenarios.hpp"
#include "support/prism_distance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace collmap::analysis {
namespace {

using test_support::chance;
using test_support::kPi;
using test_support::uniform;

constexpr double kTolerance = 1e-6;  // GeneralRegionOptions{}.tolerance

std::string describe(const IntervalSet& set) {
  std::string out;
  char buf[80];
  for (const Interval& iv : set.intervals()) {
    std::snprintf(buf, sizeof buf, " [%.9f, %.9f]", iv.lo, iv.hi);
    out += buf;
  }
  return out.empty() ? " (empty)" : out;
}

// Empty when both sets have the same number of intervals and every end agrees within tol;
// otherwise what differs.
std::string compare_sets(const IntervalSet& got, const IntervalSet& expected, double tol) {
  const auto& a = got.intervals();
  const auto& b = expected.intervals();
  bool same = a.size() == b.size();
  for (std::size_t i = 0; same && i < a.size(); ++i) {
    same = std::abs(a[i].lo - b[i].lo) <= tol && std::abs(a[i].hi - b[i].hi) <= tol;
  }
  if (same) return "";
  return "got" + describe(got) + " expected" + describe(expected);
}

shapes::Placement pose_placement(const paths::Pose& p) {
  return shapes::placement(p.position, p.yaw);
}

ShapeSpec box_spec(const Vec3& size) {
  ShapeSpec s;
  s.type = ShapeSpec::Type::Box;
  s.size = size;
  return s;
}

ShapeSpec mesh_spec(const std::string& name, const Vec3& offset = Vec3::Zero(),
                    const Vec3& rpy_deg = Vec3::Zero(), double scale = 1.0) {
  ShapeSpec s;
  s.type = ShapeSpec::Type::Mesh;
  s.file = std::string(COLLMAP_DATA_DIR) + "/meshes/" + name;
  s.offset = offset;
  s.rpy_deg = rpy_deg;
  s.scale = scale;
  return s;
}

// ---------------------------------------------------------------------------------------------
// Disc pairs: the general builder (FCL cylinders) equals the closed form (eq. 4)

TEST(GeneralRegionTest, DiscPairsMatchTheClosedFormWithinTheTolerance) {
  std::mt19937 rng(41017);
  test_support::PairOptions options;
  options.servo_period = 0.05;
  options.polyline_probability = 0.5;
  options.heights_probability = 0.3;
  // FCL's cylinders are exact (GJK run to 1e-12 m): the builder's ends lie within the tolerance
  // of the closed form's, plus rounding.
  const double tol = kTolerance + 1e-9;
  int tangent = 0, polylines = 0;
  std::size_t intervals = 0;
  for (int n = 0; n < 32; ++n) {
    Scenario sc = test_support::random_crossing_pair(rng, options);
    for (RobotSpec& r : sc.robots) {
      if (chance(rng, 0.5)) {
        r.heading.mode = HeadingSpec::Mode::Tangent;
      } else {
        r.heading.yaw_deg = uniform(rng, -180.0, 180.0);
      }
    }
    const std::vector<Robot> robots = make_robots(sc);
    const TimeGrid grid = scenario_grid(sc, robots);
    const Robot& h = robots[0];
    const Robot& l = robots[1];
    tangent += l.heading.along_tangent ? 1 : 0;
    polylines += l.path->linear_vertices().size() > 2 ? 1 : 0;
    const CollisionRegion closed = build_disc_region(h.trajectory(), *h.disc, *l.path, *l.disc, grid);
    const CollisionRegion general =
        build_general_region(h.trajectory(), h.body, PathBody{l.path.get(), l.heading, &l.body}, grid);
    ASSERT_EQ(general.size(), closed.size());
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const std::string diff = compare_sets(general.at(k), closed.at(k), tol);
      EXPECT_TRUE(diff.empty()) << "scenario " << n << " sample " << k << ": " << diff;
      intervals += closed.at(k).intervals().size();
    }
  }
  // The scenarios exercise what they should: many intervals, both headings, polylines.
  EXPECT_GT(intervals, 500u);
  EXPECT_GE(tangent, 8);
  EXPECT_GE(polylines, 8);
}

// ---------------------------------------------------------------------------------------------
// Axis-aligned boxes: overlap iff the x, y and z extents overlap

// The s in [0, length] with lo <= c + k s <= hi, as [first, second]; nullopt when none.
std::optional<std::pair<double, double>> linear_window(double c, double k, double lo, double hi,
                                                       double length) {
  double a = 0.0, b = length;
  if (k == 0.0) {
    if (c < lo || c > hi) return std::nullopt;
  } else {
    double s1 = (lo - c) / k, s2 = (hi - c) / k;
    if (s1 > s2) std::swap(s1, s2);
    a = std::max(a, s1);
    b = std::min(b, s2);
  }
  if (a > b) return std::nullopt;
  return std::make_pair(a, b);
}

// Closed form: the s where a box of size `low` (yaw 0, standing on its frame) at p0 + s u
// overlaps a box of size `high` at frame origin q (yaw 0).
IntervalSet box_overlap(const Vec3& q, const Vec3& high, const Vec3& p0, const Vec3& u,
                        double length, const Vec3& low) {
  double a = 0.0, b = length;
  for (int i = 0; i < 2; ++i) {
    const double half = 0.5 * (high[i] + low[i]);
    const auto w = linear_window(p0[i] - q[i], u[i], -half, half, length);
    if (!w) return {};
    a = std::max(a, w->first);
    b = std::min(b, w->second);
  }
  // Heights: p_z <= q_z + high_z and q_z <= p_z + low_z.
  const auto w = linear_window(p0.z() - q.z(), u.z(), -low.z(), high.z(), length);
  if (!w) return {};
  a = std::max(a, w->first);
  b = std::min(b, w->second);
  IntervalSet out;
  if (a <= b) out.add(a, b);
  return out;
}

TEST(GeneralRegionTest, AxisAlignedBoxesMatchTheExtentsClosedForm) {
  std::mt19937 rng(52021);
  test_support::PairOptions options;
  options.servo_period = 0.05;
  options.polyline_probability = 0.0;  // the low box on a straight line
  options.heights_probability = 0.3;
  const double tol = kTolerance + 1e-9;
  std::size_t intervals = 0;
  for (int n = 0; n < 32; ++n) {
    Scenario sc = test_support::random_crossing_pair(rng, options);
    const Vec3 hs(uniform(rng, 0.1, 0.9), uniform(rng, 0.1, 0.9), uniform(rng, 0.2, 1.2));
    const Vec3 ls(uniform(rng, 0.1, 0.9), uniform(rng, 0.1, 0.9), uniform(rng, 0.2, 1.2));
    sc.robots[0].shape = box_spec(hs);
    sc.robots[1].shape = box_spec(ls);
    for (RobotSpec& r : sc.robots) r.heading = HeadingSpec{};  // fixed, yaw 0
    const std::vector<Robot> robots = make_robots(sc);
    const TimeGrid grid = scenario_grid(sc, robots);
    const Robot& h = robots[0];
    const Robot& l = robots[1];
    const std::vector<Vec3> v = l.path->linear_vertices();
    ASSERT_EQ(v.size(), 2u);
    const double length = (v[1] - v[0]).norm();
    const Vec3 u = (v[1] - v[0]) / length;
    const paths::Trajectory th = h.trajectory();
    const CollisionRegion general =
        build_general_region(th, h.body, PathBody{l.path.get(), l.heading, &l.body}, grid);
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const IntervalSet expected =
          box_overlap(th.position(grid.time(k)), hs, v[0], u, length, ls);
      const std::string diff = compare_sets(general.at(k), expected, tol);
      EXPECT_TRUE(diff.empty()) << "scenario " << n << " sample " << k << ": " << diff;
      intervals += expected.intervals().size();
    }
  }
  EXPECT_GT(intervals, 500u);
}

// Boxes side by side, their faces parallel and a hair apart: the proofs' clearance stays as
// short as the gap along the whole stretch they pass each other. The builder must still answer,
// with few queries.
TEST(GeneralRegionTest, BoxesSlidingPastEachOtherAtAHairsBreadthAreSolvedWithFewQueries) {
  const paths::LinePath path(Vec3(0, 0, 0), Vec3(2, 0, 0));
  const shapes::Body low_body = shapes::Body::from_spec(box_spec(Vec3(0.04, 0.2, 0.5)));
  const shapes::Body wall = shapes::Body::from_spec(box_spec(Vec3(0.06, 0.2, 0.5)));
  const PathBody low{&path, paths::Heading{}, &low_body};
  for (double gap : {0.0, 1e-12, 1e-8, 3e-7, 2e-6, 4e-5}) {
    // The low box's side is at y = 0.1, the wall's at y = 0.1 + gap, side by side for
    // |x - 1| <= 0.05.
    RegionStats stats;
    const IntervalSet got =
        static_overlap(wall, shapes::placement(Vec3(1.0, 0.2 + gap, 0.0), 0.0), low, {}, &stats);
    IntervalSet expected;
    if (gap == 0.0) expected.add(0.95, 1.05);  // touching counts
    EXPECT_EQ(compare_sets(got, expected, kTolerance + 1e-9), "") << "gap " << gap;
    EXPECT_LT(stats.distance_queries + stats.collision_queries, 1000) << "gap " << gap;
    // On a straight line the low box translates: a gap the proofs can keep in reserve proves
    // the whole line along the separating direction (here across the motion) in a few queries.
    if (gap >= 1e-8) {
      EXPECT_LE(stats.distance_queries + stats.collision_queries, 4) << "gap " << gap;
    }
  }
}

// A separating direction proves a stretch only along its own segment: on an L-shaped path with
// fixed heading the box passes the wall a hand's breadth aside on the first segment (a proof
// across the motion lasts to the corner) and runs into it on the second. Closed form: the boxes
// overlap while |x - 1.5| <= 0.05 and |y - 0.35| <= 0.2, so on the second segment, where
// y = s - 1.5, for s in [1.65, 2.05].
TEST(GeneralRegionTest, SeparatingDirectionsDoNotProveAcrossASegmentCorner) {
  const paths::PolylinePath path({Vec3(0, 0, 0), Vec3(1.5, 0, 0), Vec3(1.5, 1.0, 0)});
  const shapes::Body low_body = shapes::Body::from_spec(box_spec(Vec3(0.04, 0.2, 0.5)));
  const shapes::Body wall = shapes::Body::from_spec(box_spec(Vec3(0.06, 0.2, 0.5)));
  const PathBody low{&path, paths::Heading{}, &low_body};
  for (const double x : {1.5, 1.51, 1.549}) {
    const IntervalSet got =
        static_overlap(wall, shapes::placement(Vec3(x, 0.35, 0.0), 0.0), low, {});
    IntervalSet expected;
    expected.add(1.65, 2.05);
    EXPECT_EQ(compare_sets(got, expected, kTolerance + 1e-9), "") << "wall at x = " << x;
  }
}

// On a curve a separating direction proves less than along the tangent: a box starts under a
// long wall, its tangent parallel to the wall's face (along the tangent the gap would last
// forever), and the arc (radius 5 m, fixed heading) lifts it into the wall. Closed form: the
// boxes overlap while |x - 1| <= 1.05 and |y - 0.25| <= 0.1, with x = 5 sin(s / 5) and
// y = 5 (1 - cos(s / 5)): from y = 0.15 to y = 0.35.
TEST(GeneralRegionTest, SeparatingDirectionsOnACurveKeepItsBend) {
  constexpr double kR = 5.0;
  const paths::ArcPath arc(Vec3(0, kR, 0), kR, -kPi / 2.0, -kPi / 2.0 + 0.6);
  const shapes::Body low_body = shapes::Body::from_spec(box_spec(Vec3(0.1, 0.1, 0.5)));
  const shapes::Body wall = shapes::Body::from_spec(box_spec(Vec3(2.0, 0.1, 0.5)));
  const PathBody low{&arc, paths::Heading{}, &low_body};
  const double from = kR * std::acos(1.0 - 0.15 / kR), to = kR * std::acos(1.0 - 0.35 / kR);
  ASSERT_LT(kR * std::sin(to / kR), 2.05);  // the box leaves the wall through its top
  RegionStats stats;
  const IntervalSet got =
      static_overlap(wall, shapes::placement(Vec3(1.0, 0.25, 0.0), 0.0), low, {}, &stats);
  IntervalSet expected;
  expected.add(from, to);
  EXPECT_EQ(compare_sets(got, expected, kTolerance + 1e-9), "");
  EXPECT_LT(stats.distance_queries + stats.collision_queries, 2000);
}

// ---------------------------------------------------------------------------------------------
// Meshes: regions against dense sampling with direct overlap queries

// A random pair of mesh bodies: the high one sweeps along a short line through a point X of the
// low one's path (a line or an arc), so that they meet at some samples.
struct MeshCase {
  paths::PathPtr high_path, low_path;
  paths::Heading high_heading, low_heading;
  std::shared_ptr<const VelocityProfile> high_profile;
};

paths::Heading random_heading(std::mt19937& rng) {
  paths::Heading h;
  if (chance(rng, 0.5)) {
    h.along_tangent = true;
  } else {
    h.yaw = uniform(rng, -kPi, kPi);
  }
  return h;
}

// size: the bodies' scale (m); z_spread: how far the paths leave the plane z = 0 (m).
MeshCase random_mesh_case(std::mt19937& rng, double size, double z_spread) {
  MeshCase c;
  const double zx = uniform(rng, -z_spread, z_spread);
  const Vec3 x(uniform(rng, -1.0, 1.0), uniform(rng, -1.0, 1.0), zx);
  // Low path through X.
  const double low_length = uniform(rng, 3.0, 5.0) * size;
  if (chance(rng, 0.5)) {
    const double a = uniform(rng, -kPi, kPi);
    const Vec3 u(std::cos(a), std::sin(a), 0.0);
    const double before = uniform(rng, 0.3, 0.7) * low_length;
    const Vec3 lift(0.0, 0.0, uniform(rng, -0.5, 0.5) * z_spread);
    c.low_path = std::make_shared<paths::LinePath>(x - before * u - lift,
                                                   x + (low_length - before) * u + lift);
  } else {
    const double radius = uniform(rng, 0.8, 3.0) * size;
    const double a = uniform(rng, -kPi, kPi);  // X's angle on the circle
    const double span = std::min(low_length / radius, 1.8 * kPi);
    const double before = uniform(rng, 0.3, 0.7) * span;
    const double dir = chance(rng, 0.5) ? 1.0 : -1.0;
    const Vec3 center = x - radius * Vec3(std::cos(a), std::sin(a), 0.0);
    c.low_path = std::make_shared<paths::ArcPath>(center, radius, a - dir * before,
                                                  a + dir * (span - before));
  }
  // High path: a line through X (shifted a little off it), crossing at a random angle.
  const double b = uniform(rng, -kPi, kPi);
  const Vec3 v(std::cos(b), std::sin(b), 0.0);
  const Vec3 miss(uniform(rng, -0.3, 0.3) * size, uniform(rng, -0.3, 0.3) * size,
                  uniform(rng, -0.3, 0.3) * z_spread);
  const double half = 1.5 * size;
  c.high_path = std::make_shared<paths::LinePath>(x + miss - half * v, x + miss + half * v);
  c.high_heading = random_heading(rng);
  c.low_heading = random_heading(rng);
  c.high_profile = std::make_shared<VelocityProfile>(c.high_path->length(), 0.5, 1.0);
  return c;
}

struct DenseTally {
  long overlapping = 0;       // dense samples where the bodies overlap
  long free_in_interval = 0;  // free dense samples inside an interval (allowed ones)
  long missed_runs = 0;       // overlaps narrower than the boolean step that the region misses
  long intervals = 0;
};

// The boolean step the header promises where distances say nothing: interior_step, at most a
// twentieth of the thinnest extent of the two bodies.
double boolean_step(const GeneralRegionOptions& options, const shapes::Body& a,
                    const shapes::Body& b) {
  const shapes::Bounds x = a.local_bounds(), y = b.local_bounds();
  const double thinnest = std::min((x.max - x.min).minCoeff(), (y.max - y.min).minCoeff());
  return std::min(options.interior_step, thinnest / 20.0);
}

// Checks one sample's intervals against overlap queries every `h` m along the low path. What
// general_region.hpp promises: ends within the tolerance; where distances say nothing (inside an
// interval, or where mesh hulls touch) a free gap or an overlap narrower than `step` may be
// missed. So: every overlapping s lies in an interval, but for runs of overlapping samples that
// span less than `step`; every free s inside an interval lies next to an end (tolerance +
// sampling step) or in a free gap narrower than `step` between two overlapping samples of it.
// With a window [from, to], only the s in it are sampled (a free run that reaches the window's
// edge is not bounded by overlapping samples: pass windows that end in free stretches).
void check_dense(shapes::ProximityQuery& oracle, const shapes::Placement& high, const PathBody& low,
                 const IntervalSet& region, const GeneralRegionOptions& options, double step,
                 double h, const std::string& where, DenseTally& tally, double from = 0.0,
                 double to = -1.0) {
  const double length = to >= 0.0 ? std::min(to, low.path->length()) : low.path->length();
  from = std::max(0.0, from);
  const long n = static_cast<long>(std::floor((length - from) / h));
  std::vector<double> s;
  std::vector<bool> hit;
  for (long j = 0; j <= n + 1; ++j) {
    const double x = std::min(length, from + static_cast<double>(j) * h);
    if (j == n + 1 && x <= s.back()) break;
    s.push_back(x);
    hit.push_back(oracle.overlaps(high, placement_at(*low.path, low.heading, x)));
  }
  const double tol = options.tolerance + 1e-9;
  tally.intervals += static_cast<long>(region.intervals().size());
  auto covered = [&](std::size_t j) { return region.intersects(s[j] - tol, s[j] + tol); };
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (!hit[j]) continue;
    ++tally.overlapping;
    if (covered(j)) continue;
    // A run of overlapping samples outside the region.
    std::size_t e = j;
    while (e + 1 < s.size() && hit[e + 1] && !covered(e + 1)) ++e;
    EXPECT_LT(s[e] - s[j], step) << where << ": overlap from s = " << s[j] << " to " << s[e]
                                 << " is outside the region" << describe(region);
    ++tally.missed_runs;
    tally.overlapping += static_cast<long>(e - j);
    j = e;
  }
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (hit[j]) continue;
    const Interval* iv = region.find(s[j]);
    if (iv == nullptr) continue;
    ++tally.free_in_interval;
    if (s[j] - iv->lo <= tol + h || iv->hi - s[j] <= tol + h) continue;
    std::size_t a = j, b = j;
    while (a > 0 && !hit[a]) --a;
    while (b + 1 < s.size() && !hit[b]) ++b;
    const bool bounded = hit[a] && hit[b] && iv->contains(s[a]) && iv->contains(s[b]);
    EXPECT_TRUE(bounded && s[b] - s[a] < step + 2.0 * h)
        << where << ": free at s = " << s[j] << " inside [" << iv->lo << ", " << iv->hi
        << "], free run from " << s[a] << " to " << s[b];
  }
}

void check_mesh_pairs(const ShapeSpec& high_spec, const ShapeSpec& low_spec, double size,
                      double z_spread, unsigned seed, int cases, DenseTally& tally) {
  const shapes::Body high_body = shapes::Body::from_spec(high_spec);
  const shapes::Body low_body = shapes::Body::from_spec(low_spec);
  shapes::ProximityQuery oracle(high_body, low_body);
  std::mt19937 rng(seed);
  const GeneralRegionOptions options;
  const double step = boolean_step(options, high_body, low_body);
  for (int n = 0; n < cases; ++n) {
    const MeshCase c = random_mesh_case(rng, size, z_spread);
    const paths::Trajectory high(c.high_path, c.high_profile, c.high_heading);
    const TimeGrid grid(c.high_profile->arrival_time() / 10.0, c.high_profile->arrival_time());
    const PathBody low{c.low_path.get(), c.low_heading, &low_body};
    const CollisionRegion region = build_general_region(high, high_body, low, grid, options);
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const shapes::Placement at = pose_placement(high.pose(grid.time(k)));
      check_dense(oracle, at, low, region.at(k), options, step, 1e-3,
                  "seed " + std::to_string(seed) + " case " + std::to_string(n) + " sample " +
                      std::to_string(k),
                  tally);
    }
  }
}

TEST(GeneralRegionTest, MeshRegionsMatchDenseSamplingJackalAndMir100) {
  DenseTally tally;
  const ShapeSpec mir = mesh_spec("mir100_base_collision.stl", Vec3(0.037646, 0, 0));
  const ShapeSpec jackal = mesh_spec("jackal_base.stl", Vec3(0, 0, -0.0655), Vec3(90, 0, 90));
  check_mesh_pairs(mir, jackal, 0.6, 0.05, 3031, 4, tally);
  check_mesh_pairs(jackal, mir, 0.6, 0.05, 3032, 4, tally);
  EXPECT_GT(tally.overlapping, 2000);
  EXPECT_GT(tally.intervals, 20);
}

// The shipped mesh scenarios against dense sampling: at every tenth sample that meets an
// interval, overlap queries every 0.1 mm within 2 mm of each interval end (the ends lie within
// the tolerance on the free side) and, at a few of those samples, every 1 mm along the whole low
// path (no interval missed).
TEST(GeneralRegionTest, ShippedMeshScenariosMatchDenseSampling) {
  for (const char* name : {"mir100_vs_jackal", "turtlebot_under_rbkairos", "crazyflies_3d",
                           "mir100_vs_jackal_padded", "burger_urdf_crossing"}) {
    SCOPED_TRACE(name);
    const Scenario sc =
        read_scenario(std::string(COLLMAP_DATA_DIR) + "/scenarios/" + name + ".yaml");
    const std::vector<Robot> robots = make_robots(sc);
    const TimeGrid grid = scenario_grid(sc, robots);
    const paths::Trajectory high = robots[0].trajectory();
    const PathBody low{robots[1].path.get(), robots[1].heading, &robots[1].body};
    GeneralRegionOptions options;
    options.tolerance = sc.tolerance;
    const CollisionRegion region = build_general_region(high, robots[0].body, low, grid, options);
    shapes::ProximityQuery oracle(robots[0].body, robots[1].body);
    const double step = boolean_step(options, robots[0].body, robots[1].body);
    DenseTally tally;
    int ends = 0, whole = 0, met = 0;
    for (std::size_t k = 0; k < grid.size(); ++k) {
      if (region.at(k).empty()) continue;
      if (met++ % 10 != 0) continue;
      const shapes::Placement at = pose_placement(high.pose(grid.time(k)));
      const std::string where = std::string(name) + " sample " + std::to_string(k);
      for (const Interval& iv : region.at(k).intervals()) {
        for (const double e : {iv.lo, iv.hi}) {
          check_dense(oracle, at, low, region.at(k), options, step, 1e-4, where, tally, e - 2e-3,
                      e + 2e-3);
          ++ends;
        }
      }
      if (whole < 3 && met % 30 == 1) {
        check_dense(oracle, at, low, region.at(k), options, step, 1e-3, where, tally);
        ++whole;
      }
    }
    if (met == 0) {
      // The quadrotors never meet: dense sampling agrees at the start, middle and end.
      for (const std::size_t k : {std::size_t{0}, grid.size() / 2, grid.size() - 1}) {
        check_dense(oracle, pose_placement(high.pose(grid.time(k))), low, region.at(k), options,
                    step, 1e-3, std::string(name) + " sample " + std::to_string(k), tally);
      }
      EXPECT_EQ(tally.overlapping, 0);
      continue;
    }
    EXPECT_GT(ends, 4);
    EXPECT_GT(whole, 0);
    EXPECT_GT(tally.overlapping, 10);
    EXPECT_EQ(tally.missed_runs, 0);
  }
}

// Blocks of samples are solved from scratch whatever the number of threads: the same region, to
// the last bit, and the same counts, on 1, 2 and 3 threads (a grid that is not a whole number of
// blocks, so that the last block is short).
TEST(GeneralRegionTest, RegionsAreTheSameOnAnyNumberOfThreads) {
  const shapes::Body mir = shapes::Body::from_spec(
      mesh_spec("mir100_base_collision.stl", Vec3(0.037646, 0, 0)));
  const shapes::Body jackal = shapes::Body::from_spec(
      mesh_spec("jackal_base.stl", Vec3(0, 0, -0.0655), Vec3(90, 0, 90)));
  std::mt19937 rng(3051);
  int compared = 0;
  for (int n = 0; n < 3; ++n) {
    const MeshCase c = random_mesh_case(rng, 0.6, 0.05);
    const paths::Trajectory high(c.high_path, c.high_profile, c.high_heading);
    const TimeGrid grid(c.high_profile->arrival_time() / 150.0, c.high_profile->arrival_time());
    ASSERT_NE(grid.size() % kRegionBlock, 0u);
    ASSERT_GT(grid.size(), 2 * kRegionBlock);
    const PathBody low{c.low_path.get(), c.low_heading, &jackal};
    std::optional<CollisionRegion> first;
    RegionStats first_stats;
    for (unsigned jobs : {1u, 2u, 3u}) {
      GeneralRegionOptions options;
      options.jobs = jobs;
      RegionStats stats;
      const CollisionRegion region = build_general_region(high, mir, low, grid, options, &stats);
      if (!first) {
        first = region;
        first_stats = stats;
        continue;
      }
      ASSERT_EQ(region.size(), first->size());
      for (std::size_t k = 0; k < grid.size(); ++k) {
        const auto& a = region.at(k).intervals();
        const auto& b = first->at(k).intervals();
        ASSERT_EQ(a.size(), b.size()) << "case " << n << " sample " << k << " jobs " << jobs;
        for (std::size_t i = 0; i < a.size(); ++i) {
          EXPECT_EQ(a[i].lo, b[i].lo) << "case " << n << " sample " << k << " jobs " << jobs;
          EXPECT_EQ(a[i].hi, b[i].hi) << "case " << n << " sample " << k << " jobs " << jobs;
          ++compared;
        }
      }
      EXPECT_EQ(stats.distance_queries, first_stats.distance_queries);
      EXPECT_EQ(stats.collision_queries, first_stats.collision_queries);
      EXPECT_EQ(stats.distance_queries_per_sample, first_stats.distance_queries_per_sample);
    }
  }
  EXPECT_GT(compared, 100);
}

TEST(GeneralRegionTest, ThreadCountsOutsideTheBoundAreRefused) {
  const shapes::Body box = shapes::Body::from_spec(box_spec(Vec3(0.2, 0.2, 0.2)));
  const paths::LinePath path(Vec3(0, 0, 0), Vec3(1, 0, 0));
  const auto profile = std::make_shared<VelocityProfile>(1.0, 0.5, 1.0);
  const paths::Trajectory high(std::make_shared<paths::LinePath>(path), profile, paths::Heading{});
  const PathBody low{&path, paths::Heading{}, &box};
  const TimeGrid grid(0.1, 1.0);
  for (unsigned jobs : {0u, kMaxRegionJobs + 1}) {
    GeneralRegionOptions options;
    options.jobs = jobs;
    try {
      build_general_region(high, box, low, grid, options);
      ADD_FAILURE() << "jobs " << jobs << " accepted";
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("jobs is " + std::to_string(jobs)), std::string::npos)
          << e.what();
    }
  }
}

TEST(GeneralRegionTest, MeshRegionsMatchDenseSamplingCrazyflies) {
  DenseTally tally;
  const ShapeSpec dae = mesh_spec("crazyflie_cf2_assembly.dae");
  const ShapeSpec obj = mesh_spec("cf.obj");
  check_mesh_pairs(dae, obj, 0.1, 0.02, 3041, 6, tally);
  check_mesh_pairs(obj, dae, 0.1, 0.02, 3042, 6, tally);
  EXPECT_GT(tally.overlapping, 300);
  EXPECT_GT(tally.intervals, 20);
  // Where the hulls touch the builder marches with boolean queries (a mesh-mesh distance costs
  // ~200 of them): two propeller-blade contacts that only one 1 mm sample sees (seed 3041 case
  // 2 sample 7 at s = 0.300 m, seed 3042 case 4 sample 7 at s = 0.248 m) fall between its
  // 1.355 mm steps (a twentieth of the Crazyflie's 27.1 mm height), as the header allows. More
  // would mean the march got coarser.
  EXPECT_LE(tally.missed_runs, 2);
}

// ---------------------------------------------------------------------------------------------
// Heights: only the parts of meshes that can reach each other are queried

TEST(GeneralRegionTest, PathHeightsAreExactForLinesAndBoundCurves) {
  const paths::LinePath line(Vec3(0, 0, 0.2), Vec3(1, 1, 0.5));
  const HeightRange l = path_heights(line);
  EXPECT_DOUBLE_EQ(l.lo, 0.2);
  EXPECT_DOUBLE_EQ(l.hi, 0.5);
  // A spline that climbs past its points: dense samples stay inside, within two spacings.
  const paths::SplinePath spline({Vec3(0, 0, 0), Vec3(1, 0, 0.4), Vec3(2, 0, 0.4), Vec3(3, 0, 0)});
  const HeightRange c = path_heights(spline);
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i <= 200000; ++i) {
    const double z = spline.point_at(spline.length() * i / 200000.0).z();
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  EXPECT_GT(hi, 0.4);  // it overshoots between the two high points
  EXPECT_LE(c.lo, lo);
  EXPECT_GE(c.hi, hi);
  const double spacing = spline.length() / 1024.0;
  EXPECT_LE(hi - c.hi, 0.0);
  EXPECT_LE(c.hi - hi, 2.5 * spacing);
  EXPECT_LE(lo - c.lo, 2.5 * spacing);
  // Exact without sampling: a planar spline, an arc, a Bezier curve (its control points' range,
  // which holds the curve), and each moved by a translation.
  const paths::PathPtr flat = std::make_shared<paths::SplinePath>(
      std::vector<Vec3>{Vec3(0, 0, 0.3), Vec3(1, 1, 0.3), Vec3(2, 0, 0.3)});
  EXPECT_EQ(path_heights(*flat).lo, 0.3);
  EXPECT_EQ(path_heights(*flat).hi, 0.3);
  const paths::ArcPath arc(Vec3(1, 2, -0.25), 1.0, 0.0, kPi);
  EXPECT_EQ(path_heights(arc).lo, -0.25);
  EXPECT_EQ(path_heights(arc).hi, -0.25);
  const paths::BezierPath bezier(Vec3(0, 0, 0), Vec3(1, 0, 1), Vec3(2, 0, -0.5), Vec3(3, 0, 0.2));
  EXPECT_EQ(path_heights(bezier).lo, -0.5);
  EXPECT_EQ(path_heights(bezier).hi, 1.0);
  for (int i = 0; i <= 1000; ++i) {
    const double z = bezier.point(i / 1000.0).z();
    EXPECT_TRUE(z >= -0.5 && z <= 1.0) << z;
  }
  const paths::PathPtr moved = paths::translate(flat, Vec3(5, 0, 0.1));
  EXPECT_NEAR(path_heights(*moved).lo, 0.4, 1e-15);
  EXPECT_NEAR(path_heights(*moved).hi, 0.4, 1e-15);
}

TEST(GeneralRegionTest, PartsThatCanTouchFollowTheHeightsTheFramesReach) {
  const shapes::Body frame = shapes::Body::from_spec(mesh_spec("rbkairos_frames.stl"));
  const shapes::Body bot = shapes::Body::from_spec(
      mesh_spec("turtlebot3_burger_base.stl", Vec3::Zero(), Vec3::Zero(), 0.001));
  // Both on the floor: the frame loses its deck (above the robot's 0.1415 m), the robot keeps
  // everything (the frame's legs reach higher than the robot).
  const auto floor = parts_that_can_touch(frame, {0, 0}, bot, {0, 0});
  ASSERT_TRUE(floor.has_value());
  EXPECT_LT(floor->first.triangle_count(), frame.triangle_count() / 4);
  EXPECT_EQ(floor->second.triangle_count(), bot.triangle_count());
  // The band is widened to whole millimetres: the robot 0.4 mm higher gets the same part.
  const auto higher = parts_that_can_touch(frame, {0, 0}, bot, {0.0004, 0.0004});
  ASSERT_TRUE(higher.has_value());
  EXPECT_EQ(&higher->first.impl(), &floor->first.impl());
  // The robot lifted 10 cm reaches the deck: more of the frame.
  const auto lifted = parts_that_can_touch(frame, {0, 0}, bot, {0.0, 0.1});
  ASSERT_TRUE(lifted.has_value());
  EXPECT_GT(lifted->first.triangle_count(), floor->first.triangle_count());
  // A robot flying 1 m above everything never touches the frame.
  const double top = frame.local_bounds().max.z();
  EXPECT_FALSE(parts_that_can_touch(frame, {0, 0}, bot, {top + 0.01, top + 1.0}).has_value());
}

// A box flying over the RB-KAIROS frame crosses its footprint but never comes down to it: the
// region is empty and built without a query; lowered onto the frame's height it is not.
TEST(GeneralRegionTest, BodiesThatNeverReachEachOthersHeightsHaveAnEmptyRegion) {
  const shapes::Body frame = shapes::Body::from_spec(mesh_spec("rbkairos_frames.stl"));
  const shapes::Body box = shapes::Body::from_spec(box_spec(Vec3(0.3, 0.3, 0.2)));
  const double top = frame.local_bounds().max.z();
  auto region_at = [&](double z, RegionStats& stats) {
    const paths::PathPtr high_path =
        std::make_shared<paths::LinePath>(Vec3(-1, 0, 0), Vec3(1, 0, 0));
    const paths::Trajectory high(high_path, std::make_shared<VelocityProfile>(2.0, 0.5, 1.0));
    const paths::LinePath low_path(Vec3(0, -2, z), Vec3(0, 2, z));
    const PathBody low{&low_path, paths::Heading{}, &box};
    return build_general_region(high, frame, low, TimeGrid(0.1, 4.0), {}, &stats);
  };
  RegionStats above, onto;
  const CollisionRegion over = region_at(top + 0.001, above);
  for (std::size_t k = 0; k < over.size(); ++k) EXPECT_TRUE(over.at(k).empty()) << k;
  EXPECT_EQ(above.distance_queries + above.collision_queries, 0);
  EXPECT_EQ(above.samples, over.size());
  const CollisionRegion low = region_at(top - 0.05, onto);
  std::size_t hit = 0;
  for (std::size_t k = 0; k < low.size(); ++k) hit += low.at(k).empty() ? 0 : 1;
  EXPECT_GT(hit, low.size() / 2);
  EXPECT_GT(onto.collision_queries, 0);
}

// ---------------------------------------------------------------------------------------------
// Static obstacles: time-invariant intervals

// A box robot (yaw 0) on a line, a box obstacle (yaw 0) and a box crossing robot of higher
// priority; the obstacle's intervals come from the extents closed form.
TEST(GeneralRegionTest, StaticObstaclesAddTheSameIntervalsAtEverySample) {
  std::mt19937 rng(61043);
  const double tol = kTolerance + 1e-9;
  int non_empty = 0;
  for (int n = 0; n < 12; ++n) {
    // Low: a box along a random line through the origin.
    const double a = uniform(rng, -kPi, kPi);
    const Vec3 u(std::cos(a), std::sin(a), 0.0);
    const Vec3 p0 = -2.0 * u;
    const paths::PathPtr low_path = std::make_shared<paths::LinePath>(p0, 2.0 * u);
    const Vec3 ls(uniform(rng, 0.2, 0.6), uniform(rng, 0.2, 0.6), 0.5);
    const shapes::Body low_body = shapes::Body::from_spec(box_spec(ls));
    const PathBody low{low_path.get(), paths::Heading{}, &low_body};
    // The obstacle: a box near the line.
    const Vec3 os(uniform(rng, 0.2, 1.0), uniform(rng, 0.2, 1.0), uniform(rng, 0.2, 1.0));
    const Vec3 op(uniform(rng, -1.5, 1.5) * u.x() + uniform(rng, -0.4, 0.4),
                  uniform(rng, -1.5, 1.5) * u.y() + uniform(rng, -0.4, 0.4), uniform(rng, -0.3, 0.3));
    const shapes::Body obstacle = shapes::Body::from_spec(box_spec(os));
    const IntervalSet fixed = static_overlap(obstacle, shapes::placement(op, 0.0), low);
    const IntervalSet expected = box_overlap(op, os, p0, u, 4.0, ls);
    EXPECT_EQ(compare_sets(fixed, expected, tol), "") << "case " << n;
    non_empty += fixed.empty() ? 0 : 1;

    // A high box that stays far from the low path: every sample is the obstacle's intervals.
    const shapes::Body high_body = shapes::Body::from_spec(box_spec(Vec3(0.4, 0.4, 0.5)));
    const Vec3 side(-u.y(), u.x(), 0.0);
    auto high_on = [&](const Vec3& from, const Vec3& to) {
      const paths::PathPtr path = std::make_shared<paths::LinePath>(from, to);
      return paths::Trajectory(path, std::make_shared<VelocityProfile>(path->length(), 1.0, 1.0));
    };
    const paths::Trajectory far = high_on(5.0 * side - 2.0 * u, 5.0 * side + 2.0 * u);
    const TimeGrid grid(0.05, far.timing()->arrival_time());
    const CollisionRegion alone = build_general_region(far, high_body, low, grid, {}, nullptr, fixed);
    for (std::size_t k = 0; k < grid.size(); ++k) {
      EXPECT_TRUE(alone.at(k) == fixed) << "case " << n << " sample " << k << ":"
                                        << describe(alone.at(k)) << " vs" << describe(fixed);
    }
    // A high box crossing the low path: every sample is its own intervals joined by the
    // obstacle's, and holds the obstacle's.
    const paths::Trajectory crossing = high_on(-3.0 * side, 3.0 * side);
    const TimeGrid grid2(0.05, crossing.timing()->arrival_time());
    const CollisionRegion own = build_general_region(crossing, high_body, low, grid2);
    const CollisionRegion joined =
        build_general_region(crossing, high_body, low, grid2, {}, nullptr, fixed);
    bool crossed = false;
    for (std::size_t k = 0; k < grid2.size(); ++k) {
      IntervalSet both = own.at(k);
      both.add(fixed);
      EXPECT_TRUE(joined.at(k) == both) << "case " << n << " sample " << k;
      for (const Interval& iv : fixed.intervals()) {
        EXPECT_TRUE(joined.at(k).find(iv.lo) != nullptr && joined.at(k).find(iv.hi) != nullptr);
      }
      crossed = crossed || !own.at(k).empty();
    }
    EXPECT_TRUE(crossed) << "case " << n;
  }
  EXPECT_GE(non_empty, 6);
}

// ---------------------------------------------------------------------------------------------
// The certificate sees a contact between two samples

// A box robot waiting at the origin (low) and a fast box (high) that passes over it between two
// servo samples.
Scenario flyby(double y_offset) {
  RobotSpec high;
  high.name = "fast";
  high.shape = box_spec(Vec3(0.04, 0.04, 0.5));
  // 10 m/s after 0.1 s of 100 m/s^2: x(t_k) = -1.55 + 0.1 k - 0.5 = -0.05 at k = 20 and 0.05 at
  // k = 21, while the boxes overlap only for |x| <= 0.04 (at t = 0.205 s, x = 0).
  high.path.type = PathSpec::Type::Line;
  high.path.points = {Vec3(-1.55, y_offset, 0.0), Vec3(6.45, y_offset, 0.0)};
  high.profile.vmax = 10.0;
  high.profile.accel = 100.0;
  RobotSpec low;
  low.name = "waiting";
  low.shape = box_spec(Vec3(0.04, 0.04, 0.5));
  low.path.type = PathSpec::Type::Line;
  low.path.points = {Vec3(0.0, 0.0, 0.0), Vec3(0.0, -1.0, 0.0)};
  low.profile.vmax = 0.5;
  low.profile.accel = 1.0;
  low.profile.start_delay = 1.5;
  return test_support::make_scenario({high, low}, 0.01);
}

TEST(GeneralRegionTest, CertificateCatchesAContactBetweenTwoSamples) {
  const Scenario sc = flyby(0.0);
  const std::vector<Robot> robots = make_robots(sc);
  const TimeGrid grid = scenario_grid(sc, robots);
  const paths::Trajectory th = robots[0].trajectory();
  const paths::Trajectory tl = robots[1].trajectory();
  // Independent check: apart at every sample, overlapping in between.
  shapes::ProximityQuery direct(robots[0].body, robots[1].body);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const double t = grid.time(k);
    EXPECT_FALSE(direct.overlaps(pose_placement(th.pose(t)), pose_placement(tl.pose(t))))
        << "t = " << t;
  }
  EXPECT_NEAR(th.position(0.205).x(), 0.0, 1e-9);
  EXPECT_TRUE(direct.overlaps(pose_placement(th.pose(0.205)), pose_placement(tl.pose(0.205))));

  const PairAnalysis p = analyze_pair(robots, {}, 0, 1, grid);
  EXPECT_FALSE(p.closed_form);
  EXPECT_FALSE(p.collides);  // at the samples
  EXPECT_FALSE(p.certificate.certified);
  EXPECT_LE(p.certificate.min_clearance, AnalysisOptions{}.query_certificate_tolerance);
  EXPECT_NEAR(p.certificate.at_time, 0.205, 0.004 + 1e-9);  // where |x| <= 0.04

  // Control: 0.2 m to the side the boxes never touch; the certificate proves it, with the
  // clearance 0.2 - 0.02 - 0.02 = 0.16 m as they pass.
  const Scenario side = flyby(0.2);
  const std::vector<Robot> apart = make_robots(side);
  const PairAnalysis q = analyze_pair(apart, {}, 0, 1, scenario_grid(side, apart));
  EXPECT_FALSE(q.collides);
  EXPECT_TRUE(q.certificate.certified);
  EXPECT_NEAR(q.certificate.min_clearance, 0.16, AnalysisOptions{}.query_certificate_tolerance);
}

}  // namespace

// Regression case from the independent check: under tangent heading the body turns on the spot
// at a polyline corner, so a proof of freedom taken just past the corner must not be applied
// across it (an interval end would collapse onto an overlapping point and the builder would not
// finish). The region must finish and agree with direct overlap queries every 2 mm, away from
// its ends.
TEST(GeneralRegionTest, ProofsDoNotCrossATangentCorner) {
  const Scenario s = read_scenario(COLLMAP_SOURCE_DIR "/tests/analysis/general_region_slow_box_polygon.yaml");
  const std::vector<Robot> robots = make_robots(s);
  const TimeGrid grid = scenario_grid(s, robots);
  const PathBody low{robots[1].path.get(), robots[1].heading, &robots[1].body};
  const CollisionRegion region =
      build_general_region(robots[0].trajectory(), robots[0].body, low, grid);
  shapes::ProximityQuery q(robots[0].body, robots[1].body);
  const paths::Trajectory high = robots[0].trajectory();
  std::size_t checked = 0, inside = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const paths::Pose ph = high.pose(grid.time(k));
    const shapes::Placement hp = shapes::placement(ph.position, ph.yaw);
    const IntervalSet& at = region.at(k);
    for (double sl = 0.0; sl <= robots[1].path->length(); sl += 2e-3) {
      bool near_end = false;
      for (const Interval& i : at.intervals()) {
        near_end = near_end || std::abs(sl - i.lo) < 6e-3 || std::abs(sl - i.hi) < 6e-3;
      }
      if (near_end) continue;
      const bool hit = q.overlaps(hp, placement_at(*robots[1].path, robots[1].heading, sl));
      EXPECT_EQ(at.contains(sl), hit) << "t = " << grid.time(k) << ", s = " << sl;
      ++checked;
      inside += hit ? 1 : 0;
    }
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_GT(inside, 10u);  // the pair's region is not empty
}

// Regression cases from an adversarial separating-axis check: long thin boxes under tangent
// heading, where a region can miss decimetres of collision. On the polyline, s -> lambda -> s
// rounding can put a corner on the segment before it, and a proof of freedom made there with
// that segment's heading must not cover the segment after it; on the straight lines, FCL's GJK
// calls overlapping boxes 6 cm apart, which must not count as a proof. Every sample's intervals
// are compared with the prisms' exact distance (separating axes) every millimetre.
namespace {

struct BruteForceMisses {
  long checked = 0, colliding = 0, missed = 0;
  double longest_miss = 0.0;  // m, the longest run of missed samples
  std::string first;
};

BruteForceMisses region_misses(const std::string& name) {
  const Scenario sc = read_scenario(COLLMAP_SOURCE_DIR "/tests/analysis/regressions/" + name);
  const std::vector<Robot> robots = make_robots(sc);
  const TimeGrid grid = scenario_grid(sc, robots);
  const PathBody low{robots[1].path.get(), robots[1].heading, &robots[1].body};
  const CollisionRegion region =
      build_general_region(robots[0].trajectory(), robots[0].body, low, grid);
  const test_support::Prism high_body = *test_support::prism_of(sc.robots[0].shape);
  const test_support::Prism low_body = *test_support::prism_of(sc.robots[1].shape);
  const paths::Trajectory high = robots[0].trajectory();
  BruteForceMisses out;
  const double length = robots[1].path->length();
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const paths::Pose ph = high.pose(grid.time(k));
    const test_support::Prism a = test_support::placed(high_body, ph.position, ph.yaw);
    double run = 0.0;
    for (double sl = 0.0; sl <= length; sl += 1e-3) {
      const shapes::Placement pl = placement_at(*robots[1].path, robots[1].heading, sl);
      const double yaw = std::atan2(pl.linear()(1, 0), pl.linear()(0, 0));
      const test_support::Prism b = test_support::placed(low_body, pl.translation(), yaw);
      ++out.checked;
      const bool hit = test_support::prism_distance(a, b) == 0.0;
      const bool in_region = region.at(k).contains(sl);
      out.colliding += hit ? 1 : 0;
      if (hit && !in_region) {
        ++out.missed;
        run += 1e-3;
        out.longest_miss = std::max(out.longest_miss, run);
        if (out.first.empty()) {
          out.first = "t = " + std::to_string(grid.time(k)) + " s, s = " + std::to_string(sl) +
                      " m, region" + describe(region.at(k));
        }
      } else {
        run = 0.0;
      }
    }
  }
  return out;
}

}  // namespace

TEST(GeneralRegionTest, ThinBoxOnAPolylineCornerIsNotMissed) {
  const BruteForceMisses m = region_misses("thin_box_polyline_corner.yaml");
  EXPECT_GT(m.colliding, 5000);
  // A miss can only be within the tolerance (1e-6 m) of an interval end: never a whole 1 mm step.
  EXPECT_EQ(m.missed, 0) << m.first << "; longest " << m.longest_miss << " m";
}

TEST(GeneralRegionTest, BoxesThatGjkCallsApartOnStraightLinesAreNotMissed) {
  const BruteForceMisses m = region_misses("boxes_gjk_called_apart.yaml");
  EXPECT_GT(m.colliding, 50000);
  EXPECT_EQ(m.missed, 0) << m.first << "; longest " << m.longest_miss << " m";
}

}  // namespace collmap::analysis
