// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <limits>
#include <random>
#include <string>

#include "support/disc_oracle.hpp"
#include "support/disc_scenarios.hpp"
#include "support/pair_fixture.hpp"

namespace collmap::analysis {
namespace {

using test_support::line_robot;
using test_support::make_scenario;

TEST(PairAnalysisTest, ThreeRobotsGiveEveryPairInPriorityOrder) {
  const Scenario sc = make_scenario({line_robot("a", 0.3, {0.0, 0.0}, {4.0, 0.0}, 1.0, 0.5),
                                     line_robot("b", 0.3, {2.0, -2.0}, {2.0, 2.0}, 1.0, 0.5),
                                     line_robot("c", 0.3, {0.0, 3.0}, {4.0, -1.0}, 1.0, 0.5, 0.4)},
                                    0.02);
  const ScenarioAnalysis a = analyze_scenario(sc);
  ASSERT_EQ(a.pairs.size(), 3u);
  const std::size_t expected[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  const char* names[3][2] = {{"a", "b"}, {"a", "c"}, {"b", "c"}};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.pairs[i].high, expected[i][0]);
    EXPECT_EQ(a.pairs[i].low, expected[i][1]);
    EXPECT_EQ(a.pairs[i].high_name, names[i][0]);
    EXPECT_EQ(a.pairs[i].low_name, names[i][1]);
  }
  EXPECT_DOUBLE_EQ(a.servo_period, 0.02);
  ASSERT_EQ(a.robots.size(), 3u);
  EXPECT_EQ(a.robots[2].name, "c");
  EXPECT_NEAR(a.robots[2].length, std::hypot(4.0, 4.0), 1e-12);
  EXPECT_NEAR(a.robots[2].arrival_time, 0.4 + a.robots[2].duration, 1e-12);
  // Every pair's region spans the scenario's grid (the latest arrival of all robots).
  const double t_end =
      std::max({a.robots[0].arrival_time, a.robots[1].arrival_time, a.robots[2].arrival_time});
  for (const PairAnalysis& p : a.pairs) {
    EXPECT_EQ(p.region.size(), test_support::samples_until(t_end, 0.02));
    EXPECT_EQ(p.tlvstc.size(), p.region.size());
  }
}

TEST(PairAnalysisTest, PairThatDoesNotCollideNeedsNoAvoidance) {
  // The high robot crosses long after the low robot has passed: the region is not empty, the
  // box is reported, every delay and distance is 0.
  const Scenario sc = make_scenario({line_robot("h", 0.3, {2.0, -2.0}, {2.0, 2.0}, 1.0, 0.5, 10.0),
                                     line_robot("l", 0.3, {0.0, 0.0}, {4.0, 0.0}, 1.0, 0.5)},
                                    0.02);
  const PairAnalysis p = analyze_scenario(sc).pairs.at(0);
  EXPECT_FALSE(p.collides);
  ASSERT_TRUE(p.box.has_value());
  EXPECT_DOUBLE_EQ(p.delay.paper, 0.0);
  ASSERT_TRUE(p.delay.minimal);
  EXPECT_DOUBLE_EQ(*p.delay.minimal, 0.0);
  EXPECT_EQ(p.speed_reduction.method, SpeedReductionMethod::Original);
  for (const TranslationAvoidance& t : p.translations) {
    EXPECT_DOUBLE_EQ(t.paper_distance, 0.0);
    ASSERT_TRUE(t.exact_distance);
    EXPECT_DOUBLE_EQ(*t.exact_distance, 0.0);
  }
  EXPECT_TRUE(p.optimal.found);
  EXPECT_EQ(p.optimal.vector, Vec2::Zero());
  EXPECT_TRUE(p.certificate.certified);
}

// The optimal translation of the analysis: collision-free by direct checks, and no free delta
// of a polar search (rings h apart) is shorter by more than the tolerances.
void expect_optimal_translation(const Scenario& sc, const std::string& name) {
  SCOPED_TRACE(name);
  const test_support::PairFixture f = test_support::make_pair_fixture(sc);
  const PairAnalysis p = analyze_scenario(sc).pairs.at(0);
  ASSERT_TRUE(p.collides);
  ASSERT_TRUE(p.optimal.found) << p.optimal.reason;
  EXPECT_NEAR(p.optimal.distance, p.optimal.vector.norm(), 1e-15);
  test_support::TranslationChecker check(f.high_positions, f.high_disc(), f.low_positions,
                                         f.low_disc());
  EXPECT_FALSE(check.collides(p.optimal.vector));
  const double h = 2e-3;
  double found = std::numeric_limits<double>::infinity();
  for (double rho = h; rho <= 10.0 && !std::isfinite(found); rho += h) {
    const int n = std::max(8, static_cast<int>(std::ceil(2.0 * test_support::kPi * rho / h)));
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * test_support::kPi * i / n;
      if (!check.collides(Vec2(rho * std::cos(a), rho * std::sin(a)))) {
        found = rho;
        break;
      }
    }
  }
  ASSERT_TRUE(std::isfinite(found));
  EXPECT_LE(p.optimal.distance, found + 1e-3);
  EXPECT_GE(p.optimal.distance, found - 2.0 * h - 1e-3);
  // No case of the four translations is shorter than the optimum.
  for (const TranslationAvoidance& t : p.translations) {
    if (t.exact_distance) {
      EXPECT_LE(p.optimal.distance, *t.exact_distance + 1e-6);
    }
  }
}

TEST(PairAnalysisTest, OptimalTranslationMatchesAPolarSearchOnThePaperScenario) {
  expect_optimal_translation(read_scenario(COLLMAP_DATA_DIR "/scenarios/paper_table1.yaml"),
                             "paper");
}

TEST(PairAnalysisTest, OptimalTranslationMatchesAPolarSearchOnRandomScenarios) {
  std::mt19937 rng(6060);
  test_support::PairOptions options;
  options.servo_period = 0.02;
  int done = 0, attempts = 0;
  while (done < 6 && attempts < 100) {
    ++attempts;
    const Scenario sc = test_support::random_crossing_pair(rng, options);
    const test_support::PairFixture f = test_support::make_pair_fixture(sc);
    if (!test_support::direct_collides(f.high_positions, f.high_disc(), f.low_positions,
                                       f.low_disc())) {
      continue;
    }
    ++done;
    expect_optimal_translation(sc, "scenario " + std::to_string(done));
  }
  EXPECT_EQ(done, 6);
}

// Static obstacles of a disc pair: boxes (any yaw) and upright cylinders, each checked here by
// its own closed form (independent of the library's rounded polygons).
struct TestObstacle {
  bool box = true;
  Vec2 center = Vec2::Zero();
  double hx = 0.0, hy = 0.0, yaw = 0.0;  // box half sizes, yaw
  double radius = 0.0;                   // cylinder
};

Vec2 to_box_frame(const TestObstacle& o, const Vec2& p) {
  const Vec2 d = p - o.center;
  const double c = std::cos(o.yaw), s = std::sin(o.yaw);
  return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
}

// Distance from the segment [p, q] to the obstacle (0 when they meet).
double segment_obstacle_distance(const Vec2& p, const Vec2& q, const TestObstacle& o) {
  auto seg_point = [](const Vec2& a, const Vec2& b, const Vec2& x) {
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - x).norm();
  };
  if (!o.box) return std::max(0.0, seg_point(p, q, o.center) - o.radius);
  const Vec2 a = to_box_frame(o, p), b = to_box_frame(o, q);
  // Liang-Barsky: does the segment cross the rectangle?
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  bool meets = true;
  const double pk[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double qk[4] = {a.x() + o.hx, o.hx - a.x(), a.y() + o.hy, o.hy - a.y()};
  for (int k = 0; k < 4 && meets; ++k) {
    if (pk[k] == 0.0) {
      meets = qk[k] >= 0.0;
    } else {
      const double t = qk[k] / pk[k];
      if (pk[k] < 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      meets = t0 <= t1;
    }
  }
  if (meets) return 0.0;
  auto point_box = [&](const Vec2& x) {
    return Vec2(std::max(0.0, std::abs(x.x()) - o.hx), std::max(0.0, std::abs(x.y()) - o.hy)).norm();
  };
  double best = std::min(point_box(a), point_box(b));
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) best = std::min(best, seg_point(a, b, Vec2(sx * o.hx, sy * o.hy)));
  }
  return best;
}

// The translated low path hits an obstacle (touching counts) or the pair overlaps at a sample.
class ObstacleChecker {
 public:
  ObstacleChecker(const test_support::PairFixture& f, std::vector<TestObstacle> obstacles)
      : pair_(f.high_positions, f.high_disc(), f.low_positions, f.low_disc()),
        obstacles_(std::move(obstacles)),
        r_(f.low_disc().radius) {
    for (const Vec3& v : f.robots[1].path->linear_vertices()) path_.emplace_back(v.x(), v.y());
  }
  bool collides(const Vec2& delta) {
    for (const TestObstacle& o : obstacles_) {
      for (std::size_t i = 1; i < path_.size(); ++i) {
        if (segment_obstacle_distance(path_[i - 1] + delta, path_[i] + delta, o) <= r_) return true;
      }
    }
    return pair_.collides(delta);
  }

 private:
  test_support::TranslationChecker pair_;
  std::vector<TestObstacle> obstacles_;
  std::vector<Vec2> path_;
  double r_;
};

// The disc pair's translations with boxes and cylinders beside the low path: the closed form
// (discs and rounded polygons) against a polar search and ray searches with the checks above;
// the optimal translation computed alone equals the analysis's; the certified vector is free at
// ten times the servo rate.
TEST(PairAnalysisTest, TranslationsWithStaticObstaclesMatchBruteForce) {
  std::mt19937 rng(9191);
  test_support::PairOptions options;
  options.servo_period = 0.02;
  options.heights_probability = 0.0;
  int done = 0, attempts = 0, moved_by_obstacles = 0;
  while (done < 6 && attempts < 200) {
    ++attempts;
    Scenario sc = test_support::random_crossing_pair(rng, options);
    const test_support::PairFixture bare = test_support::make_pair_fixture(sc);
    if (!test_support::direct_collides(bare.high_positions, bare.high_disc(), bare.low_positions,
                                       bare.low_disc())) {
      continue;
    }
    const PairAnalysis free_space = analyze_scenario(sc).pairs.at(0);
    ASSERT_TRUE(free_space.optimal.found);
    // Obstacles near where the free-space optimum would move the low path.
    const std::vector<Vec3> lv = bare.robots[1].path->linear_vertices();
    const Vec2 mid(0.5 * (lv.front().x() + lv.back().x()), 0.5 * (lv.front().y() + lv.back().y()));
    const Vec2 v0 = free_space.optimal.vector;
    const Vec2 away = v0.norm() > 0.0 ? Vec2(v0.normalized()) : Vec2(1.0, 0.0);
    std::vector<TestObstacle> obstacles;
    const int count = 1 + static_cast<int>(rng() % 2);
    for (int j = 0; j < count; ++j) {
      TestObstacle o;
      o.box = j == 0 || test_support::chance(rng, 0.5);
      o.center = mid + (v0.norm() + test_support::uniform(rng, 0.6, 1.4)) * away +
                 test_support::uniform(rng, -1.0, 1.0) * Vec2(-away.y(), away.x());
      ObstacleSpec spec;
      spec.name = "o" + std::to_string(j);
      spec.position = Vec3(o.center.x(), o.center.y(), 0.0);
      if (o.box) {
        o.hx = test_support::uniform(rng, 0.1, 0.5);
        o.hy = test_support::uniform(rng, 0.1, 0.5);
        spec.yaw_deg = test_support::uniform(rng, -90.0, 90.0);
        o.yaw = spec.yaw_deg * test_support::kPi / 180.0;
        spec.shape.type = ShapeSpec::Type::Box;
        spec.shape.size = Vec3(2.0 * o.hx, 2.0 * o.hy, 1.0);
      } else {
        o.radius = test_support::uniform(rng, 0.1, 0.4);
        spec.shape.type = ShapeSpec::Type::Cylinder;
        spec.shape.radius = o.radius;
        spec.shape.height = 1.0;
      }
      obstacles.push_back(o);
      sc.obstacles.push_back(spec);
    }
    ++done;
    SCOPED_TRACE("scenario " + std::to_string(done));
    const test_support::PairFixture f = test_support::make_pair_fixture(sc);
    const std::vector<Obstacle> built = make_obstacles(sc);
    const PairAnalysis p = analyze_scenario(sc).pairs.at(0);
    ASSERT_TRUE(p.collides);
    ObstacleChecker check(f, obstacles);
    ASSERT_TRUE(p.optimal.found) << p.optimal.reason;
    EXPECT_FALSE(check.collides(p.optimal.vector));
    if (p.optimal.distance > free_space.optimal.distance + 1e-3) ++moved_by_obstacles;
    // No free translation of a polar search is shorter by more than its ring spacing.
    const double h = 3e-3;
    for (double rho = h; rho < p.optimal.distance - 1e-6; rho += h) {
      const int n = std::max(8, static_cast<int>(std::ceil(2.0 * test_support::kPi * rho / h)));
      for (int i = 0; i < n; ++i) {
        const double a = 2.0 * test_support::kPi * i / n;
        ASSERT_TRUE(check.collides(rho * Vec2(std::cos(a), std::sin(a)))) << rho << " " << a;
      }
    }
    // The four cases: the first free step of 1 mm along each direction.
    for (const TranslationAvoidance& t : p.translations) {
      ASSERT_TRUE(t.exact_distance) << t.reason;
      EXPECT_FALSE(check.collides(*t.exact_distance * t.direction));
      double d = 0.0;
      while (d < 10.0 && check.collides(d * t.direction)) d += 1e-3;
      EXPECT_LE(*t.exact_distance, d + 1e-6);
      EXPECT_GE(*t.exact_distance, d - 1e-3 - 1e-6);
    }
    // Alone: the same result.
    const OptimalTranslation alone = optimal_translation(f.robots, built, 0, 1, f.grid);
    EXPECT_EQ(alone.found, p.optimal.found);
    EXPECT_LE((alone.vector - p.optimal.vector).norm(), 1e-12);
    ASSERT_TRUE(alone.certificate && p.optimal.certificate);
    EXPECT_EQ(alone.certificate->certified, p.optimal.certificate->certified);
    ASSERT_EQ(alone.certified_vector.has_value(), p.optimal.certified_vector.has_value());
    if (alone.certified_vector) {
      EXPECT_LE((*alone.certified_vector - *p.optimal.certified_vector).norm(), 1e-12);
    }
    // The certified vector: free at ten times the servo rate, pair and obstacles.
    ASSERT_TRUE(p.optimal.certified_vector);
    const Vec2 cv = *p.optimal.certified_vector;
    const double end = std::max(f.high.timing()->arrival_time(), f.low.timing()->arrival_time());
    const double rsum = f.high_disc().radius + f.low_disc().radius;
    for (double t = 0.0; t <= end; t += f.dt() / 10.0) {
      const Vec3 ph = f.high.position(t), pl = f.low.position(t);
      const Vec2 l(pl.x() + cv.x(), pl.y() + cv.y());
      ASSERT_GT((Vec2(ph.x(), ph.y()) - l).norm(), rsum) << t;
      for (const TestObstacle& o : obstacles) {
        ASSERT_GT(segment_obstacle_distance(l, l, o), f.low_disc().radius) << t;
      }
    }
  }
  EXPECT_EQ(done, 6);
  EXPECT_GE(moved_by_obstacles, 2);  // the obstacles change the answer: the test sees them
}

// The optimal translation alone equals the analysis's also for shapes other than discs (the ray
// scan with queries).
TEST(PairAnalysisTest, OptimalTranslationAloneEqualsTheAnalysisForBoxes) {
  Scenario sc = make_scenario({line_robot("h", 0.3, {0.0, -2.0}, {0.0, 2.0}, 1.0, 0.5),
                               line_robot("l", 0.3, {-2.0, 0.0}, {2.0, 0.0}, 1.0, 0.5)},
                              0.02);
  for (RobotSpec& r : sc.robots) {
    r.shape.type = ShapeSpec::Type::Box;
    r.shape.size = Vec3(0.5, 0.4, 1.0);
  }
  const std::vector<Robot> robots = make_robots(sc);
  const TimeGrid grid = scenario_grid(sc, robots);
  const PairAnalysis p = analyze_pair(robots, {}, 0, 1, grid);
  ASSERT_TRUE(p.collides);
  ASSERT_TRUE(p.optimal.found);
  const OptimalTranslation alone = optimal_translation(robots, {}, 0, 1, grid);
  EXPECT_TRUE(alone.found);
  EXPECT_LE((alone.vector - p.optimal.vector).norm(), 1e-12);
  EXPECT_GT(alone.distance, 0.1);
}

TEST(PairAnalysisTest, DelayAndSpeedReductionOfThePaperScenario) {
  const Scenario sc = read_scenario(COLLMAP_DATA_DIR "/scenarios/paper_table1.yaml");
  const test_support::PairFixture f = test_support::make_pair_fixture(sc);
  const PairAnalysis p = analyze_scenario(sc).pairs.at(0);
  const auto brute = test_support::brute_force_delay(f.high_positions, f.high_disc(),
                                                     f.low_positions, f.low_disc(), 2000);
  ASSERT_TRUE(brute.m);
  ASSERT_TRUE(p.delay.minimal);
  EXPECT_NEAR(*p.delay.minimal, static_cast<double>(*brute.m) * f.dt(), 1e-12);
  ASSERT_TRUE(p.delay.arrival_time);
  EXPECT_NEAR(*p.delay.arrival_time, f.robots[1].profile->arrival_time() + *p.delay.minimal, 1e-12);
  ASSERT_TRUE(p.box);
  EXPECT_NEAR(p.delay.paper,
              std::max(0.0, p.box->t_end - f.robots[1].profile->time_at(p.box->s_min)), 1e-12);
  ASSERT_TRUE(p.speed_reduction.found);
  EXPECT_LE(p.speed_reduction.arrival_time, *p.delay.arrival_time);
  ASSERT_TRUE(p.speed_reduction_certificate);
}

}  // namespace
}  // namespace collmap::analysis
