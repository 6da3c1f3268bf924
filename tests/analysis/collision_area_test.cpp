// SPDX-License-Identifier: MIT
#include <collmap/analysis/areas/collision_area.hpp>

#include <gtest/gtest.h>

#include <collmap/analysis/avoidance/disc_collision_area.hpp>
#include <collmap/analysis/map/tlvstc.hpp>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/regions/disc_region.hpp>
#include <collmap/analysis/regions/general_region.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/scenario.hpp>
#include <collmap/paths/translated_path.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/temp_folder.hpp"

namespace collmap::analysis {
namespace {

struct Built {
  std::vector<Robot> robots;
  TimeGrid grid;
};

Built build(const Scenario& s) {
  std::vector<Robot> robots = make_robots(s);
  const TimeGrid grid = scenario_grid(s, robots);
  return Built{std::move(robots), grid};
}

Built build_file(const std::string& name) {
  return build(read_scenario(std::string(COLLMAP_DATA_DIR) + "/scenarios/" + name));
}

AreaOptions with_tolerance(double tol) {
  AreaOptions o;
  o.area_tolerance = tol;
  return o;
}

// Distance from p to the boundary of the collision polygons, m.
double boundary_distance(const CollisionArea& a, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  auto ring = [&](const std::vector<Vec2>& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2 e = r[(i + 1) % r.size()] - r[i];
      const double t = std::clamp((p - r[i]).dot(e) / e.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (p - (r[i] + t * e)).norm());
    }
  };
  for (const AreaPolygon& poly : a.collision) {
    ring(poly.outer);
    for (const auto& h : poly.holes) ring(h);
  }
  return best;
}

// The disc centers c_k = p_H(t_k) - p_L(t_k) on the grid.
std::vector<Vec2> centers(const Built& b) {
  const paths::Trajectory th = b.robots[0].trajectory(), tl = b.robots[1].trajectory();
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < b.grid.size(); ++k) {
    const Vec3 d = th.position(b.grid.time(k)) - tl.position(b.grid.time(k));
    out.emplace_back(d.x(), d.y());
  }
  return out;
}

// Region-based test: the low path translated by delta, its region and TLVSTC.
bool disc_pair_collides(const Built& b, const Vec2& delta) {
  const Robot& h = b.robots[0];
  const Robot& l = b.robots[1];
  const paths::PathPtr moved = paths::translate(l.path, Vec3(delta.x(), delta.y(), 0.0));
  const CollisionRegion r = build_disc_region(h.trajectory(), *h.disc, *moved, *l.disc, b.grid);
  return collides(r, *l.profile);
}

void expect_rings_oriented(const CollisionArea& a) {
  auto signed_area = [](const std::vector<Vec2>& r) {
    double s = 0.0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2& p = r[i];
      const Vec2& q = r[(i + 1) % r.size()];
      s += p.x() * q.y() - p.y() * q.x();
    }
    return 0.5 * s;
  };
  for (const AreaPolygon& p : a.collision) {
    EXPECT_GT(signed_area(p.outer), 0.0);
    for (const auto& h : p.holes) EXPECT_LT(signed_area(h), 0.0);
  }
  for (const FreeArea& f : a.free) {
    EXPECT_GT(signed_area(f.polygon.outer), 0.0);
    for (const auto& h : f.polygon.holes) EXPECT_LT(signed_area(h), 0.0);
  }
}

TEST(CollisionAreaTest, DiscPairIsTheUnionOfDiscsUpToTheTolerance) {
  const Built b = build_file("paper_table1.yaml");
  const double tol = 1e-3;
  const CollisionArea area = compute_collision_area(b.robots[0], b.robots[1], b.grid, with_tolerance(tol));
  ASSERT_EQ(area.status, AreaStatus::Computed);
  ASSERT_EQ(area.collision.size(), 1u);
  expect_rings_oriented(area);
  const double r = b.robots[0].disc->radius + b.robots[1].disc->radius;
  const DiscCollisionArea exact(centers(b), r);
  const DiscCollisionArea grown(centers(b), r + tol);
  // Every vertex is within the tolerance of the union of discs; every center's disc is inside.
  for (const AreaPolygon& p : area.collision) {
    for (const Vec2& v : p.outer) EXPECT_TRUE(grown.contains(v)) << v.transpose();
  }
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> ux(area.window[0], area.window[2]);
  std::uniform_real_distribution<double> uy(area.window[1], area.window[3]);
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 p(ux(rng), uy(rng));
    const bool in = area.contains(p);
    if (exact.contains(p)) {
      EXPECT_TRUE(in) << p.transpose();
    }
    if (in) {
      EXPECT_TRUE(grown.contains(p)) << p.transpose();
    }
    inside += in;
  }
  EXPECT_GT(inside, 1000);
  // The size lies between the union's and the grown union's (estimated on a fine grid).
  double exact_size = 0.0, grown_size = 0.0;
  const double h = 0.01;
  for (double x = area.window[0]; x < area.window[2]; x += h) {
    for (double y = area.window[1]; y < area.window[3]; y += h) {
      exact_size += exact.contains(Vec2(x, y)) ? h * h : 0.0;
      grown_size += grown.contains(Vec2(x, y)) ? h * h : 0.0;
    }
  }
  EXPECT_NEAR(area.collision_size(), exact_size, 0.02 * exact_size);
  EXPECT_LE(area.collision_size(), grown_size + 0.02 * exact_size);
}

TEST(CollisionAreaTest, MembershipAgreesWithTheRegionBasedCollisionTest) {
  const Built b = build_file("paper_table1.yaml");
  const double tol = 1e-3;
  const CollisionArea area = compute_collision_area(b.robots[0], b.robots[1], b.grid, with_tolerance(tol));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(area.window[0], area.window[2]);
  std::uniform_real_distribution<double> uy(area.window[1], area.window[3]);
  int checked = 0, collide = 0;
  for (int i = 0; i < 10000; ++i) {
    const Vec2 p(ux(rng), uy(rng));
    if (boundary_distance(area, p) <= tol) continue;
    const bool c = disc_pair_collides(b, p);
    EXPECT_EQ(area.contains(p), c) << p.transpose();
    ++checked;
    collide += c;
  }
  EXPECT_GT(checked, 9500);
  EXPECT_GT(collide, 500);
}

TEST(CollisionAreaTest, TranslationsAgreeWithThePairAnalysisAndAreConfirmedFree) {
  const Built b = build_file("paper_table1.yaml");
  const double tol = 1e-3;
  const CollisionArea area = compute_collision_area(b.robots[0], b.robots[1], b.grid, with_tolerance(tol));
  const PairAnalysis pa = analyze_pair(b.robots, {}, 0, 1, b.grid);
  ASSERT_TRUE(pa.collides);
  ASSERT_TRUE(area.contains(Vec2::Zero()));
  for (const TranslationAvoidance& t : pa.translations) {
    const auto d = area.ray_exit(t.direction, 10.0);
    ASSERT_TRUE(d && t.exact_distance) << case_number(t.which);
    // A contains the exact area and lies within tol of it; the region search refines to 1e-4.
    EXPECT_GE(*d, *t.exact_distance - 1e-4) << case_number(t.which);
    EXPECT_LE(*d, *t.exact_distance + tol + 1e-4) << case_number(t.which);
    EXPECT_FALSE(disc_pair_collides(b, *d * t.direction)) << case_number(t.which);
  }
  const Vec2 best = area.nearest_free();
  ASSERT_TRUE(pa.optimal.found);
  EXPECT_GE(best.norm(), pa.optimal.distance - 1e-4);
  EXPECT_LE(best.norm(), pa.optimal.distance + tol);
  EXPECT_FALSE(disc_pair_collides(b, best));

  // Brute force: the smallest |delta| of a free point on a 2 mm grid around the origin.
  const DiscCollisionArea exact(centers(b), b.robots[0].disc->radius + b.robots[1].disc->radius);
  double brute = std::numeric_limits<double>::infinity();
  const double h = 2e-3, reach = best.norm() + 0.01;
  for (double x = -reach; x <= reach; x += h) {
    for (double y = -reach; y <= reach; y += h) {
      const Vec2 p(x, y);
      if (p.norm() < brute && !exact.contains(p)) brute = p.norm();
    }
  }
  EXPECT_GE(best.norm(), brute - h);
  EXPECT_LE(best.norm(), brute + tol);
}

TEST(CollisionAreaTest, FreeAreasAreTheComplementInTheWindowAndLabelledByPassingOrder) {
  const Built b = build_file("paper_table1.yaml");
  const CollisionArea area = compute_collision_area(b.robots[0], b.robots[1], b.grid);
  const auto& w = area.window;
  const double window = (w[2] - w[0]) * (w[3] - w[1]);
  // The cuts remove strips 2e-6 m wide.
  EXPECT_NEAR(area.collision_size() + area.free_size(), window, 1e-4);
  ASSERT_EQ(area.free.size(), 2u);
  EXPECT_NE(area.free[0].passes_first, area.free[1].passes_first);
  const Robot& h = b.robots[0];
  const Robot& l = b.robots[1];
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(w[0], w[2]), uy(w[1], w[3]);
  for (const FreeArea& f : area.free) {
    ASSERT_TRUE(f.polygon.contains(f.sample));
    ASSERT_FALSE(area.contains(f.sample));
    ASSERT_NE(f.passes_first, PassOrder::Undecided);
    // Free points of the component whose translated paths still meet the high robot's: the
    // TLVSTC passes below the region (high first) or above it (low first).
    int checked = 0;
    for (int i = 0; i < 200000 && checked < 20; ++i) {
      const Vec2 p(ux(rng), uy(rng));
      if (!f.polygon.contains(p) || boundary_distance(area, p) > 0.2) continue;
      const paths::PathPtr moved = paths::translate(l.path, Vec3(p.x(), p.y(), 0.0));
      const CollisionRegion r = build_disc_region(h.trajectory(), *h.disc, *moved, *l.disc, b.grid);
      if (r.empty()) continue;
      int below = 0, above = 0;
      for (std::size_t k = 0; k < r.samples().size(); ++k) {
        const IntervalSet& s = r.samples()[k];
        if (s.empty()) continue;
        const double sl = l.profile->position(b.grid.time(k));
        below += sl < s.intervals().front().lo;
        above += sl > s.intervals().back().hi;
      }
      ASSERT_GT(below + above, 0) << p.transpose();
      EXPECT_EQ(f.passes_first, below > above ? PassOrder::High : PassOrder::Low)
          << p.transpose() << " below " << below << " above " << above;
      ++checked;
    }
    EXPECT_EQ(checked, 20) << to_string(f.passes_first);
  }
}

// A box crossing a box robot's path (the low one turned by 30 degrees), with three obstacles:
// a crate turned by 20 degrees, a post (cylinder), and a sign hung at 2 m, above the low robot.
Scenario obstacle_scenario() {
  const std::string text = R"(collmap: 1
servo_period: 0.05
robots:
  - name: crosser
    shape: {type: box, size: [0.6, 0.4, 0.5]}
    path: {type: line, points: [[3.0, -3.0], [3.0, 3.0]]}
    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}
    heading: {mode: tangent}
  - name: cart
    shape: {type: box, size: [0.5, 0.3, 0.6]}
    path: {type: line, points: [[0, 0], [6, 0.5]]}
    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}
    heading: {mode: fixed, yaw_deg: 30}
obstacles:
  - name: crate
    shape: {type: box, size: [1.0, 0.6, 1.0]}
    position: [2.0, -1.2]
    yaw_deg: 20
  - name: post
    shape: {type: cylinder, radius: 0.15, height: 1.5}
    position: [4.5, 1.4]
  - name: sign
    shape: {type: box, size: [1.5, 1.5, 0.2]}
    position: [1.0, 1.0, 2.0]
)";
  return parse_scenario(text, "obstacles.yaml");
}

// "Does the low robot, its path translated by delta, overlap the high robot or an obstacle at a
// servo sample?" by FCL overlap queries at every sample.
class DirectOracle {
 public:
  DirectOracle(const Built& b, const std::vector<Obstacle>& obstacles)
      : obstacles_(obstacles), pair_(b.robots[0].body, b.robots[1].body) {
    for (const Obstacle& o : obstacles) fixed_.emplace_back(o.body, b.robots[1].body);
    const paths::Trajectory th = b.robots[0].trajectory(), tl = b.robots[1].trajectory();
    for (std::size_t k = 0; k < b.grid.size(); ++k) {
      const paths::Pose ph = th.pose(b.grid.time(k)), pl = tl.pose(b.grid.time(k));
      high_.push_back(shapes::placement(ph.position, ph.yaw));
      low_.push_back(shapes::placement(pl.position, pl.yaw));
    }
  }
  // Which body the translated low robot hits first: 0 none, 1 the high robot, 2 an obstacle.
  int hit(const Vec2& delta) {
    for (std::size_t k = 0; k < low_.size(); ++k) {
      shapes::Placement pl = low_[k];
      pl.translation() += Vec3(delta.x(), delta.y(), 0.0);
      if (pair_.overlaps(high_[k], pl)) return 1;
    }
    for (std::size_t i = 0; i < fixed_.size(); ++i) {
      for (std::size_t k = 0; k < low_.size(); ++k) {
        shapes::Placement pl = low_[k];
        pl.translation() += Vec3(delta.x(), delta.y(), 0.0);
        if (fixed_[i].overlaps(obstacles_[i].placement, pl)) return 2;
      }
    }
    return 0;
  }

 private:
  const std::vector<Obstacle>& obstacles_;
  shapes::ProximityQuery pair_;
  std::vector<shapes::ProximityQuery> fixed_;
  std::vector<shapes::Placement> high_, low_;
};

TEST(CollisionAreaTest, StaticObstaclesJoinTheAreaAndMatchDirectOverlapQueries) {
  const Scenario sc = obstacle_scenario();
  const Built b = build(sc);
  const std::vector<Obstacle> obstacles = make_obstacles(sc);
  const double tol = 1e-3;
  const CollisionArea area =
      compute_collision_area(b.robots[0], b.robots[1], obstacles, b.grid, with_tolerance(tol));
  const CollisionArea pair_only =
      compute_collision_area(b.robots[0], b.robots[1], b.grid, with_tolerance(tol));
  ASSERT_EQ(area.status, AreaStatus::Computed);
  expect_rings_oriented(area);
  EXPECT_GT(area.collision_size(), pair_only.collision_size() + 1.0);
  DirectOracle oracle(b, obstacles);
  std::mt19937 rng(20240613);
  std::uniform_real_distribution<double> ux(area.window[0], area.window[2]);
  std::uniform_real_distribution<double> uy(area.window[1], area.window[3]);
  int checked = 0, by_obstacle = 0, free = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec2 p(ux(rng), uy(rng));
    if (boundary_distance(area, p) <= tol) continue;
    const int hit = oracle.hit(p);
    ASSERT_EQ(area.contains(p), hit != 0) << p.transpose() << " hit " << hit;
    // The obstacle-free area holds exactly the deltas that hit the high robot.
    if (boundary_distance(pair_only, p) > tol) {
      EXPECT_EQ(pair_only.contains(p), hit == 1) << p.transpose();
    }
    ++checked;
    by_obstacle += hit == 2;
    free += hit == 0;
  }
  EXPECT_GT(checked, 2800);
  EXPECT_GT(by_obstacle, 300);
  EXPECT_GT(free, 300);
  // The sign hangs above the cart and adds nothing; lowered to the floor it adds its sum.
  Scenario lowered = sc;
  lowered.obstacles[2].position.z() = 0.0;
  const CollisionArea with_sign = compute_collision_area(b.robots[0], b.robots[1],
                                                         make_obstacles(lowered), b.grid, with_tolerance(tol));
  EXPECT_GT(with_sign.collision_size(), area.collision_size() + 1.0);
}

TEST(CollisionAreaTest, ObstacleTranslationsAgreeWithThePairAnalysis) {
  // detour_around_box: a disc on a detour around a crate, crossed by a box robot. The region-based
  // searches (5 mm steps, refined to 1e-4 m) and the area's ray exits must agree.
  const Scenario sc = read_scenario(std::string(COLLMAP_DATA_DIR) + "/scenarios/detour_around_box.yaml");
  const Built b = build(sc);
  const std::vector<Obstacle> obstacles = make_obstacles(sc);
  const double tol = 1e-3;
  const CollisionArea area =
      compute_collision_area(b.robots[0], b.robots[1], obstacles, b.grid, with_tolerance(tol));
  const PairAnalysis pa = analyze_pair(b.robots, obstacles, 0, 1, b.grid);
  ASSERT_TRUE(pa.collides);
  ASSERT_TRUE(area.contains(Vec2::Zero()));
  int found = 0;
  for (const TranslationAvoidance& t : pa.translations) {
    const auto d = area.ray_exit(t.direction, 10.0);
    ASSERT_EQ(d.has_value(), t.exact_distance.has_value()) << case_number(t.which);
    if (!d) continue;
    ++found;
    EXPECT_GE(*d, *t.exact_distance - 1e-4) << case_number(t.which);
    EXPECT_LE(*d, *t.exact_distance + tol + 1e-4) << case_number(t.which);
  }
  EXPECT_GE(found, 2);
  const Vec2 best = area.nearest_free();
  ASSERT_TRUE(pa.optimal.found);
  EXPECT_LE(best.norm(), pa.optimal.distance + tol);
  // The optimal translation from A is confirmed free by the region builder with the obstacles.
  const Robot& h = b.robots[0];
  const Robot& l = b.robots[1];
  const paths::PathPtr moved = paths::translate(l.path, Vec3(best.x(), best.y(), 0.0));
  const PathBody body{moved.get(), l.heading, &l.body};
  IntervalSet fixed;
  for (const Obstacle& o : obstacles) fixed.add(static_overlap(o.body, o.placement, body));
  const CollisionRegion r = build_general_region(h.trajectory(), h.body, body, b.grid, {}, nullptr, fixed);
  EXPECT_FALSE(collides(r, *l.profile)) << best.transpose();
}

// An L-shaped prism (the square [0, 1]^2 without [0.5, 1]^2), 0.5 m high, as an OBJ mesh.
std::string write_l_shape(const std::string& dir) {
  const std::vector<Vec2> outline = {{0, 0}, {1, 0}, {1, 0.5}, {0.5, 0.5}, {0.5, 1}, {0, 1}};
  std::ofstream f(dir + "/l_shape.obj");
  for (double z : {0.0, 0.5}) {
    for (const Vec2& p : outline) f << "v " << p.x() - 0.5 << " " << p.y() - 0.5 << " " << z << "\n";
  }
  // Bottom and top as fans around vertex 0 (the outline is star-shaped from (0, 0)), walls.
  for (int i = 1; i + 1 < 6; ++i) {
    f << "f 1 " << i + 2 << " " << i + 1 << "\n";
    f << "f 7 " << i + 7 << " " << i + 8 << "\n";
  }
  for (int i = 0; i < 6; ++i) {
    const int a = i + 1, c = (i + 1) % 6 + 1;
    f << "f " << a << " " << c << " " << c + 6 << "\n";
    f << "f " << a << " " << c + 6 << " " << a + 6 << "\n";
  }
  return dir + "/l_shape.obj";
}

Scenario l_shape_scenario(const std::string& dir) {
  write_l_shape(dir);
  const std::string text = R"(collmap: 1
servo_period: 0.01
robots:
  - name: ell
    shape: {type: mesh, file: l_shape.obj}
    path: {type: line, points: [[0, 0], [4, 0]]}
    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}
  - name: puck
    shape: {type: disc, radius: 0.1}
    path: {type: line, points: [[0, 3], [4, 3]]}
    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}
)";
  return parse_scenario(text, dir + "/l.yaml");
}

// Distance from p to the L shape (frame of the shape, centred at (0.5, 0.5) of the outline).
double l_distance(const Vec2& p) {
  auto box = [&](double x0, double y0, double x1, double y1) {
    const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
    const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
    return std::hypot(dx, dy);
  };
  return std::min(box(-0.5, -0.5, 0.5, 0.0), box(-0.5, -0.5, 0.0, 0.5));
}

TEST(CollisionAreaTest, NonConvexFootprintFromTheMeshProjection) {
  test_support::TempFolder dir("collision_area");
  const Built b = build(l_shape_scenario(dir.path().string()));
  const double tol = 1e-3;
  AreaOptions options;
  options.area_tolerance = tol;
  options.footprint = FootprintModel::MeshProjection;
  const CollisionArea area = compute_collision_area(b.robots[0], b.robots[1], b.grid, options);
  ASSERT_EQ(area.status, AreaStatus::Computed);
  options.footprint = FootprintModel::ConvexHull;
  const CollisionArea hull = compute_collision_area(b.robots[0], b.robots[1], b.grid, options);
  EXPECT_LT(area.collision_size(), hull.collision_size() - 0.01);
  // Both move side by side with the same timing: A is the L (+) the disc, whose notch stays free.
  // Oracle: the disc (radius 0.1) meets the L at sample k when its center is within 0.1.
  const paths::Trajectory th = b.robots[0].trajectory(), tl = b.robots[1].trajectory();
  std::vector<Vec2> rel;  // p_L(t_k) - p_H(t_k), the heading fixed at yaw 0
  for (std::size_t k = 0; k < b.grid.size(); ++k) {
    const Vec3 d = tl.position(b.grid.time(k)) - th.position(b.grid.time(k));
    rel.emplace_back(d.x(), d.y());
  }
  auto distance = [&](const Vec2& delta) {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec2& r : rel) best = std::min(best, l_distance(r + delta));
    return best;
  };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(area.window[0], area.window[2]);
  std::uniform_real_distribution<double> uy(area.window[1], area.window[3]);
  int checked = 0, in_notch = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec2 p(ux(rng), uy(rng));
    const double d = distance(p) - 0.1;  // <= 0: collides
    if (std::abs(d) <= tol) continue;
    EXPECT_EQ(area.contains(p), d < 0.0) << p.transpose() << " d " << d;
    in_notch += d > 0.0 && hull.contains(p);
    ++checked;
  }
  EXPECT_GT(checked, 3800);
  EXPECT_GT(in_notch, 10);  // free points that the convex hull model wrongly calls colliding
}

// Under AddressSanitizer (./build.sh sanitize) the heaviest oracles check fewer cases: there the
// point is memory errors, and the Release suite checks them all.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

// Counts of compare_with_overlap_queries.
struct OracleCounts {
  int checked = 0;     // deltas farther than the tolerance from A's boundary
  int collide = 0;     // of them, colliding at a sample
  int other_only = 0;  // free ones that the other area (if given) calls colliding, beyond tol
};

// Oracle for A of robots 0 and 1 without obstacles: FCL overlap of the bodies at every servo
// sample (bounding circles skip the samples where they are far apart), for `count` random deltas
// (seed) in A's (or the other area's) bounding box grown by 5 cm; asserts agreement with
// area.contains outside the tolerance band around A's boundary.
OracleCounts compare_with_overlap_queries(const Built& b, const CollisionArea& area,
                                          const CollisionArea* other, double tol, int count,
                                          unsigned seed) {
  shapes::ProximityQuery query(b.robots[0].body, b.robots[1].body);
  const paths::Trajectory th = b.robots[0].trajectory(), tl = b.robots[1].trajectory();
  std::vector<shapes::Placement> high, low;
  for (std::size_t k = 0; k < b.grid.size(); ++k) {
    const paths::Pose ph = th.pose(b.grid.time(k)), pl = tl.pose(b.grid.time(k));
    high.push_back(shapes::placement(ph.position, ph.yaw));
    low.push_back(shapes::placement(pl.position, pl.yaw));
  }
  const double reach = b.robots[0].body.radius_about_z() + b.robots[1].body.radius_about_z();
  auto collides_at_a_sample = [&](const Vec2& delta) {
    for (std::size_t k = 0; k < low.size(); ++k) {
      shapes::Placement pl = low[k];
      pl.translation() += Vec3(delta.x(), delta.y(), 0.0);
      if ((pl.translation() - high[k].translation()).head<2>().norm() > reach) continue;
      if (query.overlaps(high[k], pl)) return true;
    }
    return false;
  };
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const AreaPolygon& poly : (other ? other : &area)->collision) {
    for (const Vec2& v : poly.outer) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(lo.x() - 0.05, hi.x() + 0.05);
  std::uniform_real_distribution<double> uy(lo.y() - 0.05, hi.y() + 0.05);
  OracleCounts n;
  for (int i = 0; i < count; ++i) {
    const Vec2 p(ux(rng), uy(rng));
    if (boundary_distance(area, p) <= tol) continue;
    const bool c = collides_at_a_sample(p), inside = area.contains(p);
    EXPECT_EQ(inside, c) << p.transpose();
    if (inside != c) return n;
    ++n.checked;
    n.collide += c;
    n.other_only += other && !c && other->contains(p) && boundary_distance(*other, p) > tol;
  }
  return n;
}

// The Crazyflie's mesh (an X of four arms, scaled 5x to 0.5 m and raised to z >= 0) drives along x
// as a ground robot; a tall post (a box taller than it, so that the two meet exactly where their
// outlines overlap) drives beside it and stops earlier. (The RB-KAIROS frame and the Jackal would
// show little: the frame is hollow in 3-D but its outline is convex but for bolt holes narrower
// than any partner, the Jackal's outline is convex within a few mm.)
Scenario quad_and_post_scenario() {
  const std::string text = std::string(R"(collmap: 1
servo_period: 0.01
robots:
  - name: quad
    shape: {type: mesh, file: )") + COLLMAP_DATA_DIR + R"(/meshes/cf.obj, scale: 5, offset: [0, 0, 0.1]}
    path: {type: line, points: [[0, 0], [3, 0]]}
    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}
  - name: post
    shape: {type: box, size: [0.04, 0.04, 1.0]}
    path: {type: line, points: [[0.3, 0.1], [3.0, 0.1]]}
    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}
)";
  return parse_scenario(text, "quad_and_post.yaml");
}

TEST(CollisionAreaTest, NonConvexMeshFootprintMatchesDirectOverlapQueries) {
  const Built b = build(quad_and_post_scenario());
  const double tol = 1e-3;
  AreaOptions options;
  options.area_tolerance = tol;
  options.footprint = FootprintModel::MeshProjection;
  const CollisionArea area = compute_collision_area(b.robots[0], b.robots[1], b.grid, options);
  ASSERT_EQ(area.status, AreaStatus::Computed);
  expect_rings_oriented(area);
  options.footprint = FootprintModel::ConvexHull;
  const CollisionArea hull = compute_collision_area(b.robots[0], b.robots[1], b.grid, options);
  // The X's outline is not convex: its hull model calls more translations colliding.
  EXPECT_GT(hull.collision_size(), area.collision_size() + 0.01)
      << hull.collision_size() << " vs " << area.collision_size();
  const OracleCounts n = compare_with_overlap_queries(b, area, &hull, tol, 10000, 20240615);
  EXPECT_GT(n.checked, 9700);
  EXPECT_GT(n.collide, 3000);
  EXPECT_GT(n.other_only, 200);  // free translations that the hull model wrongly calls colliding
}

// The projection model cuts the meshes' outlines into convex pieces by a greedy merge of a
// triangulation's triangles. CGAL hands the triangulation's edges over in an order that depends
// on the faces' addresses; the pieces, and so the polygons, must not.
TEST(CollisionAreaTest, ProjectionAreaIsTheSameOnEveryRun) {
  Scenario s = read_scenario(std::string(COLLMAP_DATA_DIR) + "/scenarios/mir100_vs_jackal.yaml");
  s.servo_period = 0.25;  // few samples: the footprints' pieces are what is under test
  const Built b = build(s);
  AreaOptions options;
  options.footprint = FootprintModel::MeshProjection;
  options.free_areas = false;
  const CollisionArea first = compute_collision_area(b.robots[0], b.robots[1], b.grid, options);
  ASSERT_FALSE(first.collision.empty());
  std::vector<std::vector<double>> clutter;  // moves the later runs' allocations elsewhere
  for (int run = 0; run < (kSanitized ? 1 : 6); ++run) {
    clutter.emplace_back(static_cast<std::size_t>(1000 * (run + 1) * (run + 3)), 1.0);
    const CollisionArea again = compute_collision_area(b.robots[0], b.robots[1], b.grid, options);
    EXPECT_EQ(again.sums, first.sums) << "run " << run;
    ASSERT_EQ(again.collision.size(), first.collision.size()) << "run " << run;
    for (std::size_t i = 0; i < first.collision.size(); ++i) {
      EXPECT_EQ(again.collision[i].outer, first.collision[i].outer) << "run " << run << ", polygon " << i;
      EXPECT_EQ(again.collision[i].holes, first.collision[i].holes) << "run " << run << ", polygon " << i;
    }
  }
}

// Coarse samples (5 cm of relative motion between them) notch A deeply between the copies of
// the bodies' sum, far beyond the tolerance: the swept parts and the copies of the thin ones
// must keep those notches. Two boxes on slanted lines, one accelerating faster (the offset
// curve bends), and an L-shaped prism (non-convex); on a line and on a spline (turning).
TEST(CollisionAreaTest, NotchesBetweenCoarseSamplesMatchDirectOverlapQueries) {
  test_support::TempFolder dir("collision_area_notches");
  {
    std::ofstream obj(dir.path() / "l_shape.obj");
    obj << "v 0 0 0\nv 0.4 0 0\nv 0.4 0.15 0\nv 0.15 0.15 0\nv 0.15 0.5 0\nv 0 0.5 0\n"
           "v 0 0 0.5\nv 0.4 0 0.5\nv 0.4 0.15 0.5\nv 0.15 0.15 0.5\nv 0.15 0.5 0.5\nv 0 0.5 0.5\n"
           "f 1 3 2\nf 1 4 3\nf 1 6 4\nf 4 6 5\nf 7 8 9\nf 7 9 10\nf 7 10 12\nf 10 11 12\n"
           "f 1 2 8\nf 1 8 7\nf 2 3 9\nf 2 9 8\nf 3 4 10\nf 3 10 9\nf 4 5 11\nf 4 11 10\n"
           "f 5 6 12\nf 5 12 11\nf 6 1 7\nf 6 7 12\n";
  }
  const std::vector<std::pair<std::string, std::string>> lows = {
      {"{type: box, size: [0.3, 0.5, 0.5]}", "{type: line, points: [[2.2, -1.5], [1.0, 2.0]]}"},
      {"{type: mesh, file: l_shape.obj}", "{type: line, points: [[2.2, -1.5], [1.0, 2.0]]}"},
      // Turning under tangent heading: the sums rotate from sample to sample.
      {"{type: box, size: [0.3, 0.5, 0.5]}", "{type: spline, points: [[2.2, -1.5], [1.4, 0.0], [1.6, 1.0], [1.0, 2.0]]}"},
      {"{type: mesh, file: l_shape.obj}", "{type: spline, points: [[2.2, -1.5], [1.4, 0.0], [1.6, 1.0], [1.0, 2.0]]}"},
  };
  for (const auto& [low_shape, low_path] : lows) {
    std::ofstream(dir.path() / "s.yaml") << R"(collmap: 1
servo_period: 0.05
robots:
  - name: high
    shape: {type: box, size: [0.6, 0.4, 0.5]}
    path: {type: line, points: [[0, 0], [3, 1.7]]}
    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}
    heading: {mode: tangent}
  - name: low
    shape: )" << low_shape << R"(
    path: )" << low_path << R"(
    profile: {type: trapezoidal, vmax: 0.8, accel: 1.5}
    heading: {mode: tangent}
)";
    const Built b = build(read_scenario((dir.path() / "s.yaml").string()));
    const double tol = 1e-3;
    AreaOptions options;
    options.area_tolerance = tol;
    options.footprint = FootprintModel::MeshProjection;
    options.free_areas = false;
    const CollisionArea area = compute_collision_area(b.robots[0], b.robots[1], b.grid, options);
    ASSERT_EQ(area.status, AreaStatus::Computed);
    expect_rings_oriented(area);
    const int count = kSanitized ? 1000 : 10000;
    const OracleCounts n = compare_with_overlap_queries(b, area, nullptr, tol, count, 7);
    EXPECT_GT(n.checked, 0.95 * count) << low_shape << " on " << low_path;
    EXPECT_GT(n.collide, 0.1 * count) << low_shape << " on " << low_path;
    // The notches are there: the hull of each pair of neighbouring copies would cover free
    // deltas. Dense deltas along the band's side find free ones inside the swept hull.
    int notched = 0;
    const paths::Trajectory th = b.robots[0].trajectory(), tl = b.robots[1].trajectory();
    for (std::size_t k = 0; k + 1 < b.grid.size(); ++k) {
      const Vec3 c0 = th.position(b.grid.time(k)) - tl.position(b.grid.time(k));
      const Vec3 c1 = th.position(b.grid.time(k + 1)) - tl.position(b.grid.time(k + 1));
      const Vec2 mid = 0.5 * (c0 + c1).head<2>();
      const Vec2 along = (c1 - c0).head<2>();
      if (along.norm() < 0.04) continue;
      const Vec2 side = Vec2(-along.y(), along.x()).normalized();
      // Walk outwards from the middle of the two copies to A's edge; count a notch where the
      // edge there lies deeper than at the copies' own offsets.
      auto edge = [&](const Vec2& from) {  // 1 cm steps, then bisected to 2.4 um
        double d = 0.0;
        while (d < 2.0 && area.contains(from + d * side)) d += 1e-2;
        double in = std::max(0.0, d - 1e-2), out = d;
        for (int i = 0; i < 12; ++i) {
          const double m = 0.5 * (in + out);
          (area.contains(from + m * side) ? in : out) = m;
        }
        return out;
      };
      if (edge(mid) + 5e-3 < std::min(edge(c0.head<2>()), edge(c1.head<2>()))) ++notched;
    }
    EXPECT_GT(notched, 5) << low_shape << " on " << low_path;
  }
}

TEST(CollisionAreaTest, MeshPairAgreesWithTheRegionSearches) {
  const Built b = build_file("mir100_vs_jackal.yaml");
  const CollisionArea area = compute_collision_area(b.robots[0], b.robots[1], b.grid);
  ASSERT_EQ(area.status, AreaStatus::Computed);
  const PairAnalysis pa = analyze_pair(b.robots, {}, 0, 1, b.grid);
  ASSERT_TRUE(pa.collides);
  // The footprints (the meshes' projections, the default model) contain the meshes' outlines:
  // exits are never shorter than the direct searches' (step 5 mm, refined to 1e-4 m). The
  // footprint model is conservative for these meshes (their 3-D shapes meet less than their
  // outlines): within 12 cm.
  for (const TranslationAvoidance& t : pa.translations) {
    const auto d = area.ray_exit(t.direction, 10.0);
    ASSERT_TRUE(d && t.exact_distance) << case_number(t.which);
    EXPECT_GE(*d, *t.exact_distance - 1e-4) << case_number(t.which);
    EXPECT_LE(*d, *t.exact_distance + 0.12) << case_number(t.which);
  }
  const Vec2 best = area.nearest_free();
  EXPECT_GE(best.norm(), pa.optimal.distance - 1e-3);
  EXPECT_LE(best.norm(), pa.optimal.distance + 0.12);
  // The general region builder confirms the optimal translation collision-free.
  const Robot& l = b.robots[1];
  const paths::PathPtr moved = paths::translate(l.path, Vec3(best.x(), best.y(), 0.0));
  const CollisionRegion r = build_general_region(b.robots[0].trajectory(), b.robots[0].body,
                                                 PathBody{moved.get(), l.heading, &l.body}, b.grid);
  EXPECT_FALSE(collides(r, *l.profile));
}

TEST(CollisionAreaTest, ThreeDimensionalPairIsReportedNotPlanar) {
  const Built b = build_file("crazyflies_3d.yaml");
  const CollisionArea area = compute_collision_area(b.robots[0], b.robots[1], b.grid);
  EXPECT_EQ(area.status, AreaStatus::NotPlanar);
  EXPECT_TRUE(area.collision.empty());
  EXPECT_TRUE(area.free.empty());
  EXPECT_NE(area.reason.find("the pair is not planar"), std::string::npos) << area.reason;
}

TEST(CollisionAreaTest, BadOptionsAreRefusedWithTheirValue) {
  const Built b = build_file("paper_table1.yaml");
  AreaOptions o;
  o.area_tolerance = 0.0;
  try {
    compute_collision_area(b.robots[0], b.robots[1], b.grid, o);
    FAIL() << "no throw";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "area_tolerance: expected a finite number > 0, got 0");
  }
  o = AreaOptions{};
  o.window = std::array<double, 4>{1, 0, 1, 2};
  try {
    compute_collision_area(b.robots[0], b.robots[1], b.grid, o);
    FAIL() << "no throw";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "window: expected xmin < xmax and ymin < ymax, got [1, 0, 1, 2]");
  }
}

TEST(CollisionAreaTest, PaperPairIsFast) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "a time limit means nothing under AddressSanitizer (./build.sh sanitize); the "
                  "Release suite checks it";
#endif
  const Built b = build_file("paper_table1.yaml");
  const auto t0 = std::chrono::steady_clock::now();
  const CollisionArea area = compute_collision_area(b.robots[0], b.robots[1], b.grid);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(area.collision.empty());
  // 100 ms on the reference machine; generous for loaded CI machines.
  EXPECT_LT(s, 1.0) << s << " s, " << area.sums << " sums";
}

TEST(CollisionAreaTest, RefusesAToleranceTooFineForTheRoundFootprints) {
  // 0.6 m of summed radius at 1e-12 m took 3.9 GB and 171 s before (a polygon of 2^20 vertices
  // per sample).
  const Built b = build_file("paper_table1.yaml");
  const double radius = b.robots[0].disc->radius + b.robots[1].disc->radius;
  try {
    compute_collision_area(b.robots[0], b.robots[1], b.grid, with_tolerance(1e-12));
    FAIL() << "no InvalidInput thrown";
  } catch (const InvalidInput& e) {
    std::ostringstream expected;
    expected << "area_tolerance: 1e-12 m is too fine for round footprints of " << radius
             << " m summed radius: their polygon would need more than 8192 vertices; use at "
                "least "
             << finest_area_tolerance(radius) << " m";
    EXPECT_EQ(std::string(e.what()), expected.str());
  }
  // The finest tolerance is the edge: at it the polygon fits, a little finer it does not.
  for (double r : {0.01, 0.6, 2000.0}) {
    SCOPED_TRACE(r);
    const double finest = finest_area_tolerance(r);
    EXPECT_LE(round_footprint_vertices(r, finest), kMaxRoundVertices);
    EXPECT_GT(round_footprint_vertices(r, 0.999 * finest), kMaxRoundVertices);
    // r (1 / cos(pi / n) - 1) ~ r pi^2 / (2 n^2) <= tol / 2 with n close to the limit.
    EXPECT_NEAR(finest, r * M_PI * M_PI / (8192.0 * 8192.0), 0.5 * finest);
  }
  // The default tolerance takes the largest bodies (1000 m each).
  EXPECT_LT(finest_area_tolerance(2000.0), 1e-3);
}

}  // namespace
}  // namespace collmap::analysis
