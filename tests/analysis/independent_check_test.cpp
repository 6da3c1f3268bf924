// SPDX-License-Identifier: MIT
// An independent check of every trajectory collmap calls collision-free: on generated two-robot
// scenarios (fixed seed) over every shape type (disc, box, polygon, capsule, mesh) and path type
// (line, polyline, arc, bezier, spline), each "free" answer of analyze_scenario — the original
// pair, the minimal delay, the speed reduction, the four exact and certified translations, the
// optimal and certified optimal translation — is re-checked without the region builder: the
// robots are rebuilt from their specs and placed at every tenth of a servo period, and FCL's
// boolean overlap test (ProximityQuery::overlaps) is asked directly.
//   - an overlap at a servo sample is a false "free" of any answer (they are all exact there);
//   - an overlap between samples is a false "free" of an answer collmap calls certified, and
//     expected (counted) for a sample-exact one;
//   - a pair collmap says collides with no overlap at any sample is a false "collides".
#include <collmap/analysis/pair_analysis.hpp>
#include <collmap/core/velocity_profile.hpp>
#include <collmap/paths/path_factory.hpp>
#include <collmap/paths/translated_path.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include "support/temp_folder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace collmap::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSubsteps = 10;  // oracle samples per servo period

// --- Generated scenarios --------------------------------------------------------------------------

/// Writes an ASCII STL of the closed triangle mesh (v, f) and returns its path.
std::string write_stl(const test_support::TempFolder& dir, const std::string& name,
                      const std::vector<Vec3>& v, const std::vector<std::array<int, 3>>& f) {
  std::string text = "solid " + name + "\n";
  char line[160];
  for (const auto& t : f) {
    text += " facet normal 0 0 0\n  outer loop\n";
    for (int i : t) {
      const Vec3& p = v[static_cast<std::size_t>(i)];
      std::snprintf(line, sizeof line, "   vertex %.9g %.9g %.9g\n", p.x(), p.y(), p.z());
      text += line;
    }
    text += "  endloop\n endfacet\n";
  }
  text += "endsolid " + name + "\n";
  return dir.write(name + ".stl", text);
}

/// A prism over the polygon outline (counter-clockwise), z in [0, height], as a closed mesh.
std::string write_prism(const test_support::TempFolder& dir, const std::string& name,
                        const std::vector<Vec2>& outline, double height) {
  const int n = static_cast<int>(outline.size());
  std::vector<Vec3> v;
  for (const Vec2& p : outline) v.emplace_back(p.x(), p.y(), 0.0);
  for (const Vec2& p : outline) v.emplace_back(p.x(), p.y(), height);
  // Caps as fans from vertex 0: valid for the star-shaped outlines used here.
  std::vector<std::array<int, 3>> f;
  for (int i = 1; i + 1 < n; ++i) {
    f.push_back({0, i + 1, i});
    f.push_back({n, n + i, n + i + 1});
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    f.push_back({i, j, n + j});
    f.push_back({i, n + j, n + i});
  }
  return write_stl(dir, name, v, f);
}

class ScenarioGenerator {
 public:
  explicit ScenarioGenerator(const test_support::TempFolder& dir) : dir_(dir) {
    // Two meshes: a box and a non-convex "L" prism (its hull differs from the mesh).
    box_mesh_ = write_prism(dir_, "box", {{-0.2, -0.15}, {0.2, -0.15}, {0.2, 0.15}, {-0.2, 0.15}},
                            0.5);
    ell_mesh_ = write_prism(dir_, "ell",
                            {{-0.25, -0.25}, {0.25, -0.25}, {0.25, -0.05}, {-0.05, -0.05},
                             {-0.05, 0.25}, {-0.25, 0.25}},
                            0.6);
  }

  Scenario make(std::mt19937& rng, int index) {
    Scenario s;
    s.servo_period = 0.05;
    const Vec3 crossing(uniform(rng, -0.3, 0.3), uniform(rng, -0.3, 0.3), 0.0);
    const double heading_h = uniform(rng, 0.0, 2.0 * kPi);
    const double heading_l = heading_h + uniform(rng, 0.6, 2.5) * (coin(rng) ? 1.0 : -1.0);
    // Shape and path types cycle through every combination; the rest is random.
    const int shape_h = index % 5;
    const int shape_l = (index / 5) % 5;
    const int path_h = (index / 25) % 5;
    const int path_l = (index / 125 + index) % 5;
    s.robots.push_back(robot(rng, "h", shape_h, path_h, crossing, heading_h));
    s.robots.push_back(robot(rng, "l", shape_l, path_l, crossing, heading_l));
    return s;
  }

  /// One or two static obstacles beside the low robot's path near the crossing (a box turned
  /// about z, an upright cylinder, a polygon prism or the box mesh), 0.3 to 1.0 m off the path,
  /// where the translations of the low robot must avoid them (the mesh only with mesh_obstacles).
  void add_obstacles(std::mt19937& rng, Scenario& s, bool mesh_obstacles) {
    const paths::PathPtr low = paths::make_path(s.robots[1].path);
    const int count = std::uniform_int_distribution<int>(1, 2)(rng);
    for (int i = 0; i < count; ++i) {
      const double lambda = uniform(rng, 0.3, 0.7);
      const Vec3 at = low->point(lambda);
      const Vec3 ahead = low->point(std::min(1.0, lambda + 0.01)) - low->point(std::max(0.0, lambda - 0.01));
      Vec2 side(-ahead.y(), ahead.x());
      side = side.norm() > 0.0 ? Vec2(side.normalized()) : Vec2(1.0, 0.0);
      if (coin(rng)) side = -side;
      ObstacleSpec o;
      o.name = "o" + std::to_string(i);
      const int type = std::uniform_int_distribution<int>(0, mesh_obstacles ? 3 : 2)(rng);
      double half = 0.0;  // the obstacle's reach from its origin in xy
      switch (type) {
        case 0:
          o.shape.type = ShapeSpec::Type::Box;
          o.shape.size = Vec3(uniform(rng, 0.2, 0.6), uniform(rng, 0.2, 0.6), uniform(rng, 0.5, 1.5));
          o.yaw_deg = uniform(rng, -90.0, 90.0);
          half = 0.5 * std::hypot(o.shape.size.x(), o.shape.size.y());
          break;
        case 1:
          o.shape.type = ShapeSpec::Type::Cylinder;
          o.shape.radius = uniform(rng, 0.1, 0.3);
          o.shape.height = uniform(rng, 0.5, 1.5);
          half = o.shape.radius;
          break;
        case 2: {
          o.shape.type = ShapeSpec::Type::Polygon;
          const double r = uniform(rng, 0.15, 0.3);
          for (int k = 0; k < 5; ++k) {
            const double a = 2.0 * kPi * k / 5;
            o.shape.points.emplace_back(r * std::cos(a), r * std::sin(a));
          }
          o.shape.height = uniform(rng, 0.5, 1.5);
          half = r;
          break;
        }
        default:
          o.shape.type = ShapeSpec::Type::Mesh;
          o.shape.file = box_mesh_;
          o.shape.convex_hull_model = true;  // a solid box (surface-mesh distances are slow)
          o.yaw_deg = uniform(rng, -90.0, 90.0);
          half = 0.25;
          break;
      }
      const double off = half + uniform(rng, 0.3, 1.0);
      o.position = Vec3(at.x() + off * side.x(), at.y() + off * side.y(), 0.0);
      s.obstacles.push_back(o);
    }
  }

  static std::string shape_name(int i) {
    static const char* const kNames[] = {"disc", "box", "polygon", "capsule", "mesh"};
    return kNames[i];
  }
  static std::string path_name(int i) {
    static const char* const kNames[] = {"line", "polyline", "arc", "bezier", "spline"};
    return kNames[i];
  }

 private:
  static double uniform(std::mt19937& rng, double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  }
  static bool coin(std::mt19937& rng) { return std::uniform_int_distribution<int>(0, 1)(rng) == 1; }

  ShapeSpec shape(std::mt19937& rng, int type) {
    ShapeSpec s;
    switch (type) {
      case 0:
        s.type = ShapeSpec::Type::Disc;
        s.radius = uniform(rng, 0.1, 0.4);
        break;
      case 1:
        s.type = ShapeSpec::Type::Box;
        s.size = Vec3(uniform(rng, 0.2, 0.7), uniform(rng, 0.2, 0.7), uniform(rng, 0.3, 1.0));
        break;
      case 2: {
        s.type = ShapeSpec::Type::Polygon;
        const int n = std::uniform_int_distribution<int>(3, 6)(rng);
        const double r = uniform(rng, 0.15, 0.4);
        const double phase = uniform(rng, 0.0, 2.0 * kPi);
        for (int i = 0; i < n; ++i) {
          const double a = phase + 2.0 * kPi * i / n;
          s.points.emplace_back(r * std::cos(a), r * std::sin(a));
        }
        s.height = uniform(rng, 0.3, 1.0);
        break;
      }
      case 3:
        s.type = ShapeSpec::Type::Capsule;
        s.radius = uniform(rng, 0.1, 0.3);
        s.height = uniform(rng, 0.7, 1.2);
        break;
      default:
        s.type = ShapeSpec::Type::Mesh;
        s.file = coin(rng) ? box_mesh_ : ell_mesh_;
        s.scale = uniform(rng, 0.8, 1.3);
        s.convex_hull_model = std::uniform_int_distribution<int>(0, 3)(rng) == 0;
        break;
    }
    return s;
  }

  PathSpec path(std::mt19937& rng, int type, const Vec3& c, double heading) {
    const Vec3 u(std::cos(heading), std::sin(heading), 0.0);
    const Vec3 n(-u.y(), u.x(), 0.0);
    const double before = uniform(rng, 1.0, 2.0);
    const double after = uniform(rng, 1.0, 2.0);
    auto jitter = [&] { return uniform(rng, -0.3, 0.3); };
    PathSpec p;
    switch (type) {
      case 0:
        p.type = PathSpec::Type::Line;
        p.points = {c - before * u, c + after * u};
        break;
      case 1:
        p.type = PathSpec::Type::Polyline;
        p.points = {c - before * u + jitter() * n, c + jitter() * n, c + after * u + jitter() * n};
        break;
      case 2: {
        p.type = PathSpec::Type::Arc;
        const double radius = uniform(rng, 1.5, 3.0);
        const double side = coin(rng) ? 1.0 : -1.0;
        p.center = c + side * radius * n;
        const Vec3 r = c - p.center;
        const double at = std::atan2(r.y(), r.x()) * 180.0 / kPi;
        const double sweep = (before + after) / radius * 180.0 / kPi;
        // Counter-clockwise when end > start: travel along +u where the arc turns left (side +1).
        p.radius = radius;
        p.start_deg = side > 0 ? at - sweep / 2 : at + sweep / 2;
        p.end_deg = side > 0 ? at + sweep / 2 : at - sweep / 2;
        break;
      }
      case 3:
        p.type = PathSpec::Type::Bezier;
        p.points = {c - before * u, c - before / 3 * u + jitter() * n,
                    c + after / 3 * u + jitter() * n, c + after * u};
        break;
      default:
        p.type = PathSpec::Type::Spline;
        p.points = {c - before * u, c - before / 2 * u + jitter() * n, c + jitter() * n,
                    c + after * u};
        break;
    }
    return p;
  }

  RobotSpec robot(std::mt19937& rng, const std::string& name, int shape_type, int path_type,
                  const Vec3& crossing, double heading) {
    RobotSpec r;
    r.name = name;
    r.shape = shape(rng, shape_type);
    r.path = path(rng, path_type, crossing, heading);
    r.profile.vmax = uniform(rng, 0.6, 1.5);
    r.profile.accel = uniform(rng, 0.5, 1.5);
    r.profile.start_delay = uniform(rng, 0.0, 1.2);
    if (coin(rng)) {
      r.heading.mode = HeadingSpec::Mode::Tangent;
    } else {
      r.heading.yaw_deg = uniform(rng, -180.0, 180.0);
    }
    return r;
  }

  const test_support::TempFolder& dir_;
  std::string box_mesh_, ell_mesh_;
};

// --- The oracle -----------------------------------------------------------------------------------

/// A robot rebuilt from its spec (collmap's path, profile and body code, not its regions).
struct OracleRobot {
  shapes::Body body;
  paths::PathPtr path;
  std::shared_ptr<const VelocityProfile> profile;
  paths::Heading heading;
};

OracleRobot rebuild(const RobotSpec& spec) {
  OracleRobot r{shapes::Body::from_spec(spec.shape), paths::make_path(spec.path), nullptr, {}};
  r.profile = std::make_shared<VelocityProfile>(r.path->length(), spec.profile.vmax,
                                                spec.profile.accel, spec.profile.start_delay);
  r.heading.along_tangent = spec.heading.mode == HeadingSpec::Mode::Tangent;
  r.heading.yaw = spec.heading.yaw_deg * kPi / 180.0;
  return r;
}

/// A static obstacle rebuilt from its spec.
struct OracleObstacle {
  shapes::Body body;
  shapes::Placement placement;
};

std::vector<OracleObstacle> rebuild_obstacles(const Scenario& s) {
  std::vector<OracleObstacle> out;
  for (const ObstacleSpec& o : s.obstacles) {
    out.push_back({shapes::Body::from_spec(o.shape), shapes::placement(o.position, o.yaw_deg * kPi / 180.0)});
  }
  return out;
}

/// What the dense check of one trajectory found.
struct DenseCheck {
  long overlaps_at_samples = 0;  //!< servo samples with an overlap
  long overlaps_between = 0;     //!< oracle samples strictly between servo samples with one
  double first_time = -1.0;      //!< time of the first overlap, s
  std::string first_with;        //!< what the low robot overlaps first: "h" or an obstacle index
};

/// Places high and the low trajectory at every period / kSubsteps from 0 to both arrivals plus a
/// period, and counts overlaps.
DenseCheck dense_check(const OracleRobot& high, const OracleRobot& low_robot,
                       const paths::Trajectory& low, double period,
                       const std::vector<OracleObstacle>& obstacles = {}) {
  const paths::Trajectory th(high.path, high.profile, high.heading);
  shapes::ProximityQuery query(high.body, low_robot.body);
  std::vector<shapes::ProximityQuery> fixed;
  for (const OracleObstacle& o : obstacles) fixed.emplace_back(o.body, low_robot.body);
  const double t_end = std::max(high.profile->arrival_time(), low.timing()->arrival_time());
  const long steps = static_cast<long>(std::ceil(t_end / period)) * kSubsteps + kSubsteps;
  DenseCheck out;
  for (long j = 0; j <= steps; ++j) {
    const double t = static_cast<double>(j) * period / kSubsteps;
    const paths::Pose ph = th.pose(t);
    const paths::Pose pl = low.pose(t);
    const shapes::Placement at_low = shapes::placement(pl.position, pl.yaw);
    bool hit = query.overlaps(shapes::placement(ph.position, ph.yaw), at_low);
    std::string with = "the high robot";
    for (std::size_t i = 0; i < fixed.size() && !hit; ++i) {
      hit = fixed[i].overlaps(obstacles[i].placement, at_low);
      with = "obstacle " + std::to_string(i);
    }
    if (hit) {
      if (out.first_time < 0.0) {
        out.first_time = t;
        out.first_with = with;
      }
      if (j % kSubsteps == 0) {
        ++out.overlaps_at_samples;
      } else {
        ++out.overlaps_between;
      }
    }
  }
  return out;
}

/// One answer collmap calls collision-free, to be checked.
struct FreeClaim {
  std::string what;
  paths::Trajectory low;
  bool certified = false;
};

struct Tally {
  long claims = 0, certified_claims = 0;
  long false_free_at_samples = 0;          // any claim: must stay 0
  long false_free_certified = 0;           // certified claims, between samples: must stay 0
  long sample_exact_touch_between = 0;     // sample-exact claims that touch between samples
  long colliding_pairs = 0, false_collides = 0;
  std::map<std::string, long> per_combination;
  std::vector<std::string> failures;
};

std::vector<FreeClaim> free_claims(const PairAnalysis& pair, const OracleRobot& low) {
  const paths::Trajectory original(low.path, low.profile, low.heading);
  auto moved = [&](const Vec2& d) {
    return original.with_path(paths::translate(low.path, Vec3(d.x(), d.y(), 0.0)));
  };
  auto is_certified = [](const std::optional<Certificate>& c) { return c && c->certified; };
  std::vector<FreeClaim> out;
  if (!pair.collides) out.push_back({"original", original, pair.certificate.certified});
  if (pair.delay.minimal && *pair.delay.minimal > 0.0) {
    auto delayed = std::make_shared<VelocityProfile>(low.profile->delayed(*pair.delay.minimal));
    out.push_back({"minimal delay", original.with_timing(delayed),
                   is_certified(pair.delay.certificate)});
  }
  if (pair.collides && pair.speed_reduction.found && pair.speed_reduction.timing) {
    out.push_back({"speed reduction", original.with_timing(pair.speed_reduction.timing),
                   is_certified(pair.speed_reduction_certificate)});
  }
  for (const TranslationAvoidance& t : pair.translations) {
    const std::string name = "translation case " + std::to_string(static_cast<int>(t.which));
    if (t.exact_distance && *t.exact_distance > 0.0) {
      out.push_back({name + " exact", moved(*t.exact_distance * t.direction),
                     is_certified(t.certificate)});
    }
    if (t.certified_distance && *t.certified_distance > 0.0) {
      out.push_back({name + " certified", moved(*t.certified_distance * t.direction), true});
    }
  }
  if (pair.optimal.found && pair.optimal.distance > 0.0) {
    out.push_back({"optimal translation", moved(pair.optimal.vector),
                   is_certified(pair.optimal.certificate)});
  }
  if (pair.optimal.certified_vector && pair.optimal.certified_vector->norm() > 0.0) {
    out.push_back({"certified optimal translation", moved(*pair.optimal.certified_vector), true});
  }
  return out;
}

void check_scenario(const Scenario& scenario, const std::string& label, Tally& tally,
                    const AnalysisOptions& options) {
  const ScenarioAnalysis analysis = analyze_scenario(scenario, options);
  ASSERT_EQ(analysis.pairs.size(), 1u);
  const PairAnalysis& pair = analysis.pairs.front();
  const OracleRobot high = rebuild(scenario.robots[0]);
  const OracleRobot low = rebuild(scenario.robots[1]);
  const std::vector<OracleObstacle> obstacles = rebuild_obstacles(scenario);
  const double period = scenario.servo_period;

  if (pair.collides) {
    ++tally.colliding_pairs;
    const DenseCheck d =
        dense_check(high, low, paths::Trajectory(low.path, low.profile, low.heading), period,
                    obstacles);
    if (d.overlaps_at_samples == 0) ++tally.false_collides;
  }
  for (const FreeClaim& claim : free_claims(pair, low)) {
    ++tally.claims;
    if (claim.certified) ++tally.certified_claims;
    const DenseCheck d = dense_check(high, low, claim.low, period, obstacles);
    const std::string where = label + ": " + claim.what + (claim.certified ? " (certified)" : "") +
                              " overlaps " + d.first_with + " at t = " +
                              std::to_string(d.first_time) + " s";
    if (d.overlaps_at_samples > 0) {
      ++tally.false_free_at_samples;
      tally.failures.push_back(where + " (at a servo sample)");
    } else if (d.overlaps_between > 0) {
      if (claim.certified) {
        ++tally.false_free_certified;
        tally.failures.push_back(where + " (between samples)");
      } else {
        ++tally.sample_exact_touch_between;
      }
    }
  }
}

// Two of its scenarios are hard cases kept as regressions: scenario 11, on which the region
// builder must not apply a proof of freedom across a tangent corner (see
// GeneralRegionTest.ProofsDoNotCrossATangentCorner), and scenario 96, a box turning along a
// Bezier path against a box mesh, where FCL's GJK returns 0.118 m for a 0.004 m hull distance
// (ProximityQuery checks every hull distance by the bodies' separation along a direction).
TEST(IndependentCheckTest, EveryCollisionFreeAnswerIsFreeUnderDenseSampling) {
  const test_support::TempFolder dir("independent_check");
  ScenarioGenerator generator(dir);
  std::mt19937 rng(20260812);
  AnalysisOptions options;
  Tally tally;
  constexpr int kScenarios = 1000;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kScenarios; ++i) {
    const Scenario scenario = generator.make(rng, i);
    const std::string label =
        "scenario " + std::to_string(i) + " (" +
        ScenarioGenerator::shape_name(i % 5) + " on " + ScenarioGenerator::path_name(i / 25 % 5) +
        " vs " + ScenarioGenerator::shape_name(i / 5 % 5) + " on " +
        ScenarioGenerator::path_name((i / 125 + i) % 5) + ")";
    SCOPED_TRACE(label);
    ++tally.per_combination[ScenarioGenerator::shape_name(i % 5) + "/" +
                            ScenarioGenerator::shape_name(i / 5 % 5)];
    check_scenario(scenario, label, tally, options);
    if (HasFatalFailure()) return;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  for (const std::string& f : tally.failures) ADD_FAILURE() << f;
  EXPECT_EQ(tally.false_free_at_samples, 0);
  EXPECT_EQ(tally.false_free_certified, 0);
  // The oracle itself must see collisions: nearly every pair collmap says collides overlaps at a
  // servo sample (the rest graze within the region tolerance).
  ASSERT_GT(tally.colliding_pairs, kScenarios / 5);
  EXPECT_LE(tally.false_collides * 100, tally.colliding_pairs);
  // Both kinds of answers were exercised.
  EXPECT_GT(tally.certified_claims, kScenarios);
  EXPECT_GT(tally.claims - tally.certified_claims, 100);

  std::printf(
      "independent check: %d scenarios in %.1f s; %ld collide (false \"collides\": %ld, %.2f %%); "
      "%ld collision-free answers, %ld certified: false \"free\" at samples %ld, between samples "
      "%ld certified / %ld sample-exact (expected for those)\n",
      kScenarios, seconds, tally.colliding_pairs, tally.false_collides,
      100.0 * static_cast<double>(tally.false_collides) /
          static_cast<double>(std::max(1L, tally.colliding_pairs)),
      tally.claims, tally.certified_claims, tally.false_free_at_samples,
      tally.false_free_certified, tally.sample_exact_touch_between);
  RecordProperty("scenarios", kScenarios);
  RecordProperty("false_collides", static_cast<int>(tally.false_collides));
  RecordProperty("sample_exact_touch_between", static_cast<int>(tally.sample_exact_touch_between));
}

// The same check with one or two static obstacles (boxes, cylinders, polygon prisms, a mesh)
// beside the low robot's path, so that its translations must avoid them: disc pairs with prisms
// take the closed form (discs and rounded polygons), the rest the ray searches with queries; the
// oracle asks FCL about the obstacles too.
TEST(IndependentCheckTest, AnswersWithStaticObstaclesAreFreeUnderDenseSampling) {
  const test_support::TempFolder dir("independent_check_obstacles");
  ScenarioGenerator generator(dir);
  std::mt19937 rng(20261217);
  AnalysisOptions options;
  Tally tally;
  constexpr int kScenarios = 250;
  for (int i = 0; i < kScenarios; ++i) {
    // Two disc robots in every other one (index a multiple of 25: the closed form where the low
    // path is a line or polyline), every combination of shapes in the rest.
    const int index = i % 2 == 0 ? 25 * (i / 2 % 40) : i;
    Scenario scenario = generator.make(rng, index);
    // No mesh obstacle with two discs: that pair leaves the closed form for ray scans with FCL
    // queries, 5-25 s a scenario.
    generator.add_obstacles(rng, scenario, i % 2 == 1);
    const std::string label = "scenario " + std::to_string(i);
    SCOPED_TRACE(label);
    check_scenario(scenario, label, tally, options);
    if (HasFatalFailure()) return;
  }
  for (const std::string& f : tally.failures) ADD_FAILURE() << f;
  EXPECT_EQ(tally.false_free_at_samples, 0);
  EXPECT_EQ(tally.false_free_certified, 0);
  ASSERT_GT(tally.colliding_pairs, kScenarios / 5);
  EXPECT_LE(tally.false_collides * 100, tally.colliding_pairs);
  EXPECT_GT(tally.certified_claims, kScenarios);
  std::printf(
      "independent check with obstacles: %d scenarios; %ld collide (false \"collides\": %ld); %ld "
      "collision-free answers, %ld certified: false \"free\" at samples %ld, between samples %ld "
      "certified / %ld sample-exact\n",
      kScenarios, tally.colliding_pairs, tally.false_collides, tally.claims,
      tally.certified_claims, tally.false_free_at_samples, tally.false_free_certified,
      tally.sample_exact_touch_between);
}

}  // namespace
}  // namespace collmap::analysis
