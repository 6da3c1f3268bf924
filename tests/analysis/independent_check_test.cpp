// SPDX-License-Identifier: MIT
// An independent check of every trajectory collmap calls collision-free, and of every collision
// region it builds, on generated two-robot scenarios (fixed seeds).
//
// 1. Answers. Every "free" answer of analyze_scenario — the original pair, the minimal delay,
//    the speed reduction, the four exact and certified translations, the optimal and certified
//    optimal translation — is re-checked without the region builder: the robots are rebuilt from
//    their specs, each on its own timing (its trapezoid, or the servo samples it was given; a
//    delay shifts that timing), placed at every tenth of a servo period, and FCL's boolean
//    overlap test (ProximityQuery::overlaps) is asked directly.
//      - an overlap at a servo sample is a false "free" of any answer (they are all exact there);
//      - an overlap between samples is a false "free" of an answer collmap calls certified, and
//        expected (counted) for a sample-exact one;
//      - a pair collmap says collides with no overlap at any sample is a false "collides".
//    Paddings: every fourth scenario of every family (index 2 mod 4) is given random paddings
//    (top level, the low robot's own, the obstacles' own; up to 8 cm each). There "overlap" is
//    "the real bodies' FCL distance (ProximityQuery::clearance of unpadded bodies) is below the
//    required clearance", the sum of the two bodies' paddings; their regions are checked against
//    separating-axis distances by padding_test.cpp instead of the brute force below.
// 2. Regions. For pairs of discs, boxes and convex polygons without static obstacles, every
//    sample of the pair's collision region is compared with a brute-force rebuild that uses
//    neither collmap's region builders nor FCL: the low body is placed at s = 0, h, 2h, ... along
//    its path (h = 1 mm, or a quarter of the documented step when that is finer) and each
//    placement is decided with separating axes (support/prism_oracle.hpp), a sample's sign being
//    carried to the next samples only as far as the separation (or the depth) it measured proves.
//      - brute force overlapping where the region is free is a miss: a missed stretch longer than
//        the documented step (GeneralRegionOptions::interior_step, scaled down to a twentieth of
//        the thinnest extent of the two bodies, as the builder does) plus twice the tolerance is
//        a violation;
//      - the region overlapping where brute force is free over a stretch longer than that is a
//        violation too.
//
// Families. "all shapes": every shape (disc, box, polygon, capsule, mesh) and path type (line,
// polyline, arc, Bezier, spline), with and without static obstacles. Then the families that
// found region misses and ignored timings, each with servo periods of 0.02-0.25 s, start delays
// on both robots, polylines of up to 12 corners and, now and then, the others' features:
// "thin box" (1-2.5 m by 2-8 cm, aspect down to 1:50) and "thin polygon" (convex, 0.8-2 m by
// 3-12 cm, off the frame's centre) under tangent heading; "servo" (robots given servo profiles,
// with waits before and between their moves); "lifted" (paths above the floor, climbing or level,
// low bodies, so that heights decide).
//
// Tiers. The default tier (suite IndependentCheckTest) runs 625 all-shapes scenarios (every
// combination of shape and path types once), 200 with obstacles and 75 of each other family
// (under 2 minutes of CPU). The slow tier (suite SlowIndependentCheckTest, CTest label `slow`)
// runs 3000 all-shapes scenarios, 750 with obstacles and 800 more of each other family; its
// tests skip unless COLLMAP_SLOW_TESTS=1:
//     COLLMAP_SLOW_TESTS=1 ctest --test-dir build -L slow -j2 --output-on-failure
// (or configure with -DCOLLMAP_SLOW_TESTS=ON and every `ctest` runs them). Scenario i of a family
// is drawn from its own seed (the family's seed and i), so any one can be rebuilt alone.
// With COLLMAP_ORACLE_FINDINGS=<folder> set, every scenario that fails a check is written there
// as a scenario file, <family>-<seed>-<i>.yaml, headed by comments saying what is wrong.
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/core/servo_timing.hpp>
#include <collmap/core/velocity_profile.hpp>
#include <collmap/paths/path_factory.hpp>
#include <collmap/paths/translated_path.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include "support/prism_oracle.hpp"
#include "support/temp_folder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace collmap::analysis {
namespace {

using test_support::Prism;

constexpr double kPi = 3.14159265358979323846;
constexpr int kSubsteps = 10;  // oracle samples per servo period

// --- Generated scenarios: every shape and path type ----------------------------------------------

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

// --- Generated scenarios: thin bodies, servo profiles, lifted bodies -----------------------------

/// The families that found region misses under tangent heading and ignored servo timings.
enum class Family { ThinBox, ThinPolygon, Servo, Lifted };

const char* family_name(Family f) {
  switch (f) {
    case Family::ThinBox:
      return "thin_box";
    case Family::ThinPolygon:
      return "thin_polygon";
    case Family::Servo:
      return "servo";
    default:
      return "lifted";
  }
}

/// The seed of a family: scenario i is drawn from seed_seq{seed, i}.
std::uint32_t family_seed(Family f) {
  switch (f) {
    case Family::ThinBox:
      return 1601;
    case Family::ThinPolygon:
      return 1602;
    case Family::Servo:
      return 1603;
    default:
      return 1604;
  }
}

/// x rounded to a multiple of 1 / per (so that scenario files print short, exact numbers).
double rounded(double x, double per) { return std::round(x * per) / per; }

/// Two robots crossing near the origin: straight lines or polylines with up to 12 corners, each
/// robot with a start delay (or a servo profile with waits), shapes and heights by family.
class CrossingGenerator {
 public:
  explicit CrossingGenerator(Family family) : family_(family) {}

  Scenario make(std::mt19937& rng) const {
    Scenario s;
    s.servo_period = rounded(std::exp(uniform(rng, std::log(0.02), std::log(0.25))), 1e3);
    const Vec2 crossing(uniform(rng, -0.3, 0.3), uniform(rng, -0.3, 0.3));
    const double heading_h = uniform(rng, 0.0, 2.0 * kPi);
    const double heading_l = heading_h + uniform(rng, 0.5, 2.6) * (coin(rng, 0.5) ? 1.0 : -1.0);
    // Which robots carry the family's feature: the high one, the low one or both.
    const int pick = std::uniform_int_distribution<int>(0, 3)(rng);
    const bool feature[2] = {pick != 1, pick != 0};
    s.robots.push_back(robot(rng, "h", feature[0], crossing, heading_h, s.servo_period));
    s.robots.push_back(robot(rng, "l", feature[1], crossing, heading_l, s.servo_period));
    return s;
  }

 private:
  static double uniform(std::mt19937& rng, double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  }
  static bool coin(std::mt19937& rng, double p) { return uniform(rng, 0.0, 1.0) < p; }
  static int integer(std::mt19937& rng, int a, int b) {
    return std::uniform_int_distribution<int>(a, b)(rng);
  }

  /// A box 1-2.5 m long and 2-8 cm wide (never thinner than 1:50).
  static ShapeSpec thin_box(std::mt19937& rng, double height) {
    ShapeSpec s;
    s.type = ShapeSpec::Type::Box;
    const double length = uniform(rng, 1.0, 2.5);
    const double width = std::max(uniform(rng, 0.02, 0.08), length / 50.0);
    s.size = Vec3(rounded(length, 1e4), rounded(width, 1e4), height);
    return s;
  }

  /// Twice the signed area of the triangle (a, b, c): > 0 when it turns left.
  static double turn(const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  }

  /// A convex polygon of 4-8 vertices on an ellipse 0.8-2 m by 3-12 cm, its centre off the frame's
  /// origin by up to a quarter of its length (so that turning moves it more).
  static ShapeSpec thin_polygon(std::mt19937& rng, double height) {
    ShapeSpec s;
    s.type = ShapeSpec::Type::Polygon;
    s.height = height;
    const double length = uniform(rng, 0.8, 2.0);
    const double width = uniform(rng, std::max(0.03, length / 35.0), 0.12);
    const Vec2 centre(uniform(rng, -0.25, 0.25) * length, uniform(rng, -0.03, 0.03));
    const int n = integer(rng, 4, 8);
    for (;;) {
      s.points.clear();
      const double phase = uniform(rng, 0.0, 2.0 * kPi / n);
      for (int i = 0; i < n; ++i) {
        const double a = phase + 2.0 * kPi * i / n + uniform(rng, -0.3, 0.3) * kPi / n;
        s.points.emplace_back(rounded(centre.x() + length / 2 * std::cos(a), 1e6),
                              rounded(centre.y() + width / 2 * std::sin(a), 1e6));
      }
      // Points on an ellipse in angular order are strictly convex; rounding must keep them so.
      bool convex = true;
      for (int i = 0; i < n; ++i) {
        convex = convex && turn(s.points[i], s.points[(i + 1) % n], s.points[(i + 2) % n]) > 1e-8;
      }
      if (convex) return s;
    }
  }

  /// A disc, box or regular polygon of ordinary size (10-70 cm).
  static ShapeSpec ordinary(std::mt19937& rng, double height) {
    ShapeSpec s;
    switch (integer(rng, 0, 2)) {
      case 0:
        s.type = ShapeSpec::Type::Disc;
        s.radius = rounded(uniform(rng, 0.1, 0.4), 1e4);
        s.height = height;
        break;
      case 1:
        s.type = ShapeSpec::Type::Box;
        s.size = Vec3(rounded(uniform(rng, 0.2, 0.7), 1e4), rounded(uniform(rng, 0.2, 0.7), 1e4),
                      height);
        break;
      default: {
        s.type = ShapeSpec::Type::Polygon;
        s.height = height;
        const int n = integer(rng, 3, 6);
        const double r = uniform(rng, 0.15, 0.4);
        const double phase = uniform(rng, 0.0, 2.0 * kPi);
        for (int i = 0; i < n; ++i) {
          const double a = phase + 2.0 * kPi * i / n;
          s.points.emplace_back(rounded(r * std::cos(a), 1e6), rounded(r * std::sin(a), 1e6));
        }
        break;
      }
    }
    return s;
  }

  /// Heights of the path's points: on the floor, level above it, or climbing and falling.
  struct Lift {
    enum class Kind { Floor, Level, Varying } kind = Kind::Floor;
    double level = 0.0;
    double z(std::mt19937& rng) const {
      if (kind == Kind::Level) return level;
      return kind == Kind::Varying ? rounded(uniform(rng, 0.0, 1.2), 1e4) : 0.0;
    }
  };

  /// A line (no corners) or a polyline through the crossing with `corners` corners: points spread
  /// along the heading, jittered along and across it (so that segments vary in length and turn
  /// by up to about 90 degrees, sometimes more).
  static PathSpec crossing_path(std::mt19937& rng, const Vec2& crossing, double heading,
                                int corners, const Lift& lift) {
    const Vec2 u(std::cos(heading), std::sin(heading)), n(-u.y(), u.x());
    const double before = uniform(rng, 1.2, 2.2), after = uniform(rng, 1.2, 2.2);
    const double spacing = (before + after) / (corners + 1);
    PathSpec p;
    p.type = corners == 0 ? PathSpec::Type::Line : PathSpec::Type::Polyline;
    for (int i = 0; i <= corners + 1; ++i) {
      const bool inner = i > 0 && i <= corners;
      const double shift = inner ? uniform(rng, -0.35, 0.35) * spacing : 0.0;
      const double along = -before + spacing * i + shift;
      const double side = inner ? uniform(rng, -0.35, 0.35) : uniform(rng, -0.1, 0.1);
      const Vec2 q = crossing + along * u + side * n;
      p.points.emplace_back(rounded(q.x(), 1e4), rounded(q.y(), 1e4), lift.z(rng));
    }
    return p;
  }

  /// A servo profile along a path of `length` m: a wait of up to 2.5 s (at rest, or as a start
  /// delay), then 1-3 moves (each ramping linearly up to a cruise speed <= vmax and down to rest,
  /// within accel) separated by waits of 0.2-1.5 s; sampled every `period` s. Each step keeps
  /// s_{k+1} = s_k + (v_k + v_{k+1}) period / 2, as a servo profile must.
  static ProfileSpec servo_profile(std::mt19937& rng, double length, double period) {
    ProfileSpec p;
    p.type = ProfileSpec::Type::Servo;
    p.vmax = rounded(uniform(rng, 0.5, 1.5), 1e3);
    p.accel = rounded(uniform(rng, 0.5, 3.0), 1e3);
    p.period = period;
    p.s = {0.0};
    p.v = {0.0};
    auto step_to = [&](double v) {
      p.s.push_back(p.s.back() + (p.v.back() + v) * period / 2);
      p.v.push_back(v);
    };
    auto wait = [&](double seconds) {
      for (int k = static_cast<int>(seconds / period); k > 0; --k) step_to(0.0);
    };
    // The first wait: rest samples, or a start delay (the samples then start that much later).
    if (coin(rng, 0.5)) {
      wait(uniform(rng, 0.0, 2.5));
    } else {
      p.start_delay = rounded(uniform(rng, 0.0, 2.5), 1e3);
    }
    const int moves = coin(rng, 0.6) ? 1 : (coin(rng, 0.75) ? 2 : 3);
    std::vector<double> cuts{0.0, 1.0};
    for (int i = 1; i < moves; ++i) cuts.push_back(uniform(rng, 0.15, 0.85));
    std::sort(cuts.begin(), cuts.end());
    for (int m = 0; m < moves; ++m) {
      const double d = (cuts[m + 1] - cuts[m]) * length;
      // Ramps of `ramp` periods each and `hold` periods at cruise cover d at vc <= vmax.
      const int ramp = std::max(1, static_cast<int>(std::ceil(p.vmax / (p.accel * period))));
      const int hold = std::max(0, static_cast<int>(std::ceil(d / (p.vmax * period))) - ramp);
      const double vc = d / (period * (ramp + hold));
      for (int i = 1; i <= ramp; ++i) step_to(vc * i / ramp);
      for (int i = 0; i < hold; ++i) step_to(vc);
      for (int i = ramp - 1; i >= 0; --i) step_to(vc * i / ramp);
      if (m + 1 < moves) wait(uniform(rng, 0.2, 1.5));
    }
    // The sum ends at the length up to rounding: end exactly there, never beyond it.
    for (double& x : p.s) x = std::min(x, length);
    p.s.back() = length;
    return p;
  }

  RobotSpec robot(std::mt19937& rng, const std::string& name, bool feature, const Vec2& crossing,
                  double heading, double period) const {
    RobotSpec r;
    r.name = name;
    const bool lifted = family_ == Family::Lifted ? coin(rng, 0.8) : coin(rng, 0.15);
    const double height = rounded(lifted ? uniform(rng, 0.2, 0.8) : uniform(rng, 0.3, 1.2), 1e4);
    // The shape: the family's thin body for a featured robot, any body otherwise.
    const int kind = integer(rng, 0, 3);  // 0-1 ordinary, 2 thin box, 3 thin polygon
    if (feature && family_ == Family::ThinBox) {
      r.shape = thin_box(rng, height);
    } else if (feature && family_ == Family::ThinPolygon) {
      r.shape = thin_polygon(rng, height);
    } else {
      r.shape = kind == 2 ? thin_box(rng, height)
                          : kind == 3 ? thin_polygon(rng, height) : ordinary(rng, height);
    }
    Lift lift;
    if (lifted) {
      lift.kind = coin(rng, 0.5) ? Lift::Kind::Level : Lift::Kind::Varying;
      lift.level = rounded(uniform(rng, 0.1, 1.0), 1e4);
    }
    r.path = crossing_path(rng, crossing, heading, integer(rng, 0, 12), lift);
    // Thin bodies mostly turn with the path; the rest half of the time.
    const bool thin = r.shape.type != ShapeSpec::Type::Disc &&
                      test_support::thinnest_extent(*test_support::prism_of(r.shape)) < 0.15;
    if (coin(rng, thin ? 0.9 : 0.5)) {
      r.heading.mode = HeadingSpec::Mode::Tangent;
    } else {
      r.heading.yaw_deg = rounded(uniform(rng, -180.0, 180.0), 1e2);
    }
    const bool servo = family_ == Family::Servo ? feature : coin(rng, 0.15);
    if (servo) {
      // The profile's own period: the scenario's, or now and then half of it.
      const double own = coin(rng, 0.8) ? period : period / 2;
      r.profile = servo_profile(rng, paths::make_path(r.path)->length(), own);
    } else {
      r.profile.vmax = rounded(uniform(rng, 0.5, 1.5), 1e3);
      r.profile.accel = rounded(uniform(rng, 0.5, 3.0), 1e3);
      r.profile.start_delay = rounded(uniform(rng, 0.0, 2.5), 1e3);
    }
    return r;
  }

  Family family_;
};

/// Scenario i of a family, from its own seed.
Scenario family_scenario(Family family, int i) {
  std::seed_seq seed{family_seed(family), static_cast<std::uint32_t>(i)};
  std::mt19937 rng(seed);
  return CrossingGenerator(family).make(rng);
}

/// A length in millimetres, for messages.
std::string mm(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", metres * 1e3);
  return text;
}

/// x with `digits` decimals, for messages.
std::string fixed(double x, int digits) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, x);
  return text;
}

// --- The answer oracle ---------------------------------------------------------------------------

/// A timing run `delay` s later: what a start delay does to any timing. Written out here, not
/// collmap's DelayedTiming, so that the oracle does not rest on the code it checks.
class ShiftedTiming final : public Timing {
 public:
  ShiftedTiming(std::shared_ptr<const Timing> base, double delay)
      : base_(std::move(base)), delay_(delay) {}
  double position(double t) const override { return base_->position(t - delay_); }
  double velocity(double t) const override { return base_->velocity(t - delay_); }
  double time_at(double s) const override { return base_->time_at(s) + delay_; }
  double start_time() const override { return base_->start_time() + delay_; }
  double arrival_time() const override { return base_->arrival_time() + delay_; }
  double length() const override { return base_->length(); }
  double max_speed() const override { return base_->max_speed(); }

 private:
  std::shared_ptr<const Timing> base_;
  double delay_;
};

/// A robot rebuilt from its spec (collmap's path, timing and body code, not its regions).
struct OracleRobot {
  shapes::Body body;
  paths::PathPtr path;
  std::shared_ptr<const Timing> timing;  //!< what it follows: its trapezoid or servo samples
  paths::Heading heading;
  std::optional<Prism> prism;            //!< the body for separating axes (disc, box, polygon)
  double padding = 0.0;                  //!< m, its padding (the body itself has none)
};

OracleRobot rebuild(const RobotSpec& spec, double padding) {
  OracleRobot r{shapes::Body::from_spec(spec.shape), paths::make_path(spec.path), nullptr, {},
                test_support::prism_of(spec.shape), padding};
  const ProfileSpec& p = spec.profile;
  if (p.type == ProfileSpec::Type::Servo) {
    // Sample k at start_delay + k * period.
    r.timing = std::make_shared<ShiftedTiming>(
        std::make_shared<ServoTiming>(p.period, p.s, p.v, r.path->length()), p.start_delay);
  } else {
    r.timing = std::make_shared<VelocityProfile>(r.path->length(), p.vmax, p.accel, p.start_delay);
  }
  r.heading.along_tangent = spec.heading.mode == HeadingSpec::Mode::Tangent;
  r.heading.yaw = spec.heading.yaw_deg * kPi / 180.0;
  return r;
}

/// The robot's pose with its frame at traveled length s: the path point, and the yaw of the
/// path's xy tangent or the fixed yaw.
paths::Pose pose_at(const OracleRobot& r, double s) {
  paths::Pose p;
  p.position = r.path->point_at(s);
  if (r.heading.along_tangent) {
    const Vec3 t = r.path->tangent_at(s);
    p.yaw = std::atan2(t.y(), t.x());
  } else {
    p.yaw = r.heading.yaw;
  }
  return p;
}

/// A static obstacle rebuilt from its spec.
struct OracleObstacle {
  shapes::Body body;
  shapes::Placement placement;
  double padding = 0.0;  //!< m
};

std::vector<OracleObstacle> rebuild_obstacles(const Scenario& s) {
  std::vector<OracleObstacle> out;
  for (const ObstacleSpec& o : s.obstacles) {
    out.push_back({shapes::Body::from_spec(o.shape),
                   shapes::placement(o.position, o.yaw_deg * kPi / 180.0), padding_of(s, o)});
  }
  return out;
}

/// Whether the real (unpadded) bodies conflict under a required clearance (m): with none, FCL's
/// overlap test; with one, their FCL distance below it (the hulls' distance first: when it is
/// at least the clearance, so is the bodies').
bool conflict(shapes::ProximityQuery& query, const shapes::Placement& a,
              const shapes::Placement& b, double required) {
  if (!(required > 0.0)) return query.overlaps(a, b);
  if (query.hull_clearance(a, b) >= required) return false;
  return query.clearance(a, b) < required;
}

/// What the dense check of one trajectory found.
struct DenseCheck {
  long overlaps_at_samples = 0;  //!< servo samples with an overlap
  long overlaps_between = 0;     //!< oracle samples strictly between servo samples with one
  double first_time = -1.0;      //!< time of the first overlap, s
  bool first_at_sample = false;  //!< whether that first overlap is at a servo sample
  std::string first_with;        //!< what the low robot overlaps first: "h" or an obstacle index
};

/// Places high and the low trajectory at every period / kSubsteps from 0 to both arrivals plus a
/// period, and counts overlaps.
DenseCheck dense_check(const OracleRobot& high, const OracleRobot& low_robot,
                       const paths::Trajectory& low, double period,
                       const std::vector<OracleObstacle>& obstacles = {}) {
  const paths::Trajectory th(high.path, high.timing, high.heading);
  shapes::ProximityQuery query(high.body, low_robot.body);
  std::vector<shapes::ProximityQuery> fixed;
  for (const OracleObstacle& o : obstacles) fixed.emplace_back(o.body, low_robot.body);
  const double t_end = std::max(high.timing->arrival_time(), low.timing()->arrival_time());
  const long steps = static_cast<long>(std::ceil(t_end / period)) * kSubsteps + kSubsteps;
  DenseCheck out;
  for (long j = 0; j <= steps; ++j) {
    const double t = static_cast<double>(j) * period / kSubsteps;
    const paths::Pose ph = th.pose(t);
    const paths::Pose pl = low.pose(t);
    const shapes::Placement at_low = shapes::placement(pl.position, pl.yaw);
    bool hit = conflict(query, shapes::placement(ph.position, ph.yaw), at_low,
                        high.padding + low_robot.padding);
    std::string with = "the high robot";
    for (std::size_t i = 0; i < fixed.size() && !hit; ++i) {
      hit = conflict(fixed[i], obstacles[i].placement, at_low,
                     obstacles[i].padding + low_robot.padding);
      with = "obstacle " + std::to_string(i);
    }
    if (hit) {
      if (out.first_time < 0.0) {
        out.first_time = t;
        out.first_at_sample = j % kSubsteps == 0;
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

/// The separating-axes depth of the two robots at time t (m; < 0 apart), when both are prisms.
std::optional<double> depth_at(const OracleRobot& high, const OracleRobot& low,
                               const paths::Trajectory& low_motion, double t) {
  if (!high.prism || !low.prism) return std::nullopt;
  const paths::Pose ph = paths::Trajectory(high.path, high.timing, high.heading).pose(t);
  const paths::Pose pl = low_motion.pose(t);
  return test_support::signed_overlap(test_support::placed(*high.prism, ph.position, ph.yaw),
                                      test_support::placed(*low.prism, pl.position, pl.yaw));
}

/// One answer collmap calls collision-free, to be checked.
struct FreeClaim {
  std::string what;
  paths::Trajectory low;
  bool certified = false;
};

std::vector<FreeClaim> free_claims(const PairAnalysis& pair, const OracleRobot& low) {
  const paths::Trajectory original(low.path, low.timing, low.heading);
  auto moved = [&](const Vec2& d) {
    return original.with_path(paths::translate(low.path, Vec3(d.x(), d.y(), 0.0)));
  };
  auto is_certified = [](const std::optional<Certificate>& c) { return c && c->certified; };
  std::vector<FreeClaim> out;
  if (!pair.collides) out.push_back({"original", original, pair.certificate.certified});
  if (pair.delay.minimal && *pair.delay.minimal > 0.0) {
    // A delay postpones the robot's own motion, whatever its timing.
    const double d = *pair.delay.minimal;
    out.push_back({"minimal delay " + fixed(d, 3) + " s",
                   original.with_timing(std::make_shared<ShiftedTiming>(low.timing, d)),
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

// --- The region oracle ---------------------------------------------------------------------------

/// How the low body's placement changes along its path, which bounds how far in s the sign of a
/// separating-axes evaluation provably holds: per unit s, how fast its frame origin and its
/// points move, and the s where its yaw jumps (tangent heading at a polyline's corners).
struct PathMotion {
  double origin_speed = 1.0;  //!< bound of |d origin / ds|
  double point_speed = 1.0;   //!< bound of any point's speed per unit s (infinity: none known)
  std::vector<double> jumps;  //!< s of the yaw jumps, increasing
};

PathMotion path_motion(const PathSpec& spec, const OracleRobot& r) {
  PathMotion m;
  const bool turns = r.heading.along_tangent;
  switch (spec.type) {
    case PathSpec::Type::Line:
    case PathSpec::Type::Polyline: {
      // Exact arc length; the yaw is constant along each segment and jumps at inner vertices.
      if (!turns) break;
      const std::vector<Vec3> v = r.path->linear_vertices();
      double s = 0.0;
      for (std::size_t i = 1; i + 1 < v.size(); ++i) {
        s += (v[i] - v[i - 1]).norm();
        m.jumps.push_back(s);
      }
      break;
    }
    case PathSpec::Type::Arc:
      // Exact arc length; the tangent turns by 1 / radius per metre.
      if (turns) m.point_speed = 1.0 + test_support::reach_about_z(*r.prism) / spec.radius;
      break;
    default:
      // Arc length from a table: twice the nominal speed is a safe bound. Under tangent heading
      // the turn rate has no simple bound: every sample is evaluated there.
      m.origin_speed = 2.0;
      m.point_speed = turns ? std::numeric_limits<double>::infinity() : 2.0;
      break;
  }
  return m;
}

/// A stretch of consecutive s samples of one sample time where brute force and the region
/// disagree the same way.
struct Stretch {
  double t = 0.0;               //!< sample time, s
  double from = 0.0, to = 0.0;  //!< first and last s in it, m
  double depth = 0.0;           //!< deepest overlap (miss) or widest gap (false overlap) seen, m
  double at = 0.0;              //!< s where that depth was seen, m
  double length() const { return to - from; }
};

/// What the comparison of one region with brute force found.
struct RegionCheck {
  long samples = 0;         //!< sample times compared
  long points = 0;          //!< placements (t_k, s) decided
  long evaluations = 0;     //!< separating-axes evaluations made to decide them
  long overlap_points = 0;  //!< placements brute force finds overlapping
  long missed_points = 0;   //!< ... of them where the region is free
  long false_points = 0;    //!< placements in the region that brute force finds apart
  Stretch longest_miss;     //!< the longest missed stretch
  Stretch longest_false;    //!< the longest stretch the region covers but is free
  double allowed = 0.0;     //!< m: the longest disagreement the builder's documentation allows
  double spacing = 0.0;     //!< m: the s step of the brute force
  bool misses() const { return longest_miss.length() > allowed; }
  bool overcovers() const { return longest_false.length() > allowed; }
};

/// Builds runs of disagreeing samples and keeps the longest.
class StretchTracker {
 public:
  explicit StretchTracker(Stretch& longest) : longest_(longest) {}
  /// Samples j .. end - 1 (s from `from` to `to`) disagree; `depth` measured among them.
  void add(long j, long end, double t, double from, double to, double depth) {
    if (j != end_) close();
    if (!open_) current_ = Stretch{t, from, to, depth, from};
    open_ = true;
    current_.to = to;
    if (depth > current_.depth) {
      current_.depth = depth;
      current_.at = from;
    }
    end_ = end;
  }
  /// Ends the current run (if any) and keeps it when it is the longest.
  void close() {
    if (open_ && current_.length() >= longest_.length()) longest_ = current_;
    open_ = false;
  }

 private:
  Stretch& longest_;
  Stretch current_;
  bool open_ = false;
  long end_ = -1;
};

/// The low robot at traveled lengths s = 0, h, 2h, ..., length against the high body fixed at
/// `high` (its frame origin at high_origin): the sign of each placement (overlap or apart) and
/// how far in s it provably holds, from the bounding circles about the frame origins (which no
/// turn changes) or from separating axes (signed_overlap: its value bounds how far the low body's
/// points may move before the sign can change).
class SampleScanner {
 public:
  /// high: the high body placed; high_origin, high_reach: its frame origin and its reach about it.
  SampleScanner(const Prism& high, const Vec2& high_origin, double high_reach,
                const OracleRobot& low, const PathMotion& motion, double h)
      : high_(high),
        origin_(high_origin),
        high_reach_(high_reach),
        low_(low),
        low_reach_(test_support::reach_about_z(*low.prism)),
        motion_(motion),
        h_(h),
        length_(low.path->length()),
        last_(static_cast<long>(std::ceil(length_ / h))) {}

  double s_of(long j) const { return std::min(length_, static_cast<double>(j) * h_); }
  long last() const { return last_; }
  /// The first sample index whose s is >= x (last() + 1 when none).
  long first_at_or_after(double x) const {
    if (x > length_) return last_ + 1;
    return std::clamp(static_cast<long>(std::ceil(x / h_ - 1e-12)), 0L, last_ + 1);
  }

  /// The sign at s (+1 overlap, -1 apart, 0 touching within 1e-9 m) and its value when it was
  /// evaluated here (NaN when it was carried from an earlier evaluation); sets proven_until().
  int decide(double s, double& value, long& evaluations) {
    value = std::numeric_limits<double>::quiet_NaN();
    if (s < until_) return sign_;
    const paths::Pose pose = pose_at(low_, s);
    const double circles =
        std::hypot(pose.position.x() - origin_.x(), pose.position.y() - origin_.y()) -
        high_reach_ - low_reach_;
    if (circles > 0.0) {
      value = -circles;
      return carry(-1, s, circles / motion_.origin_speed, std::numeric_limits<double>::infinity());
    }
    value = exact(s, pose);
    ++evaluations;
    if (std::abs(value) <= kTie) return carry(0, s, 0.0, s);
    // Within rounding of a corner the path may give either segment's heading: carry nothing.
    const double radius = near_jump(s) ? 0.0 : std::abs(value) / motion_.point_speed;
    return carry(value > 0.0 ? 1 : -1, s, radius, next_jump(s));
  }
  /// The signed overlap at s, evaluated.
  double exact(double s) const { return exact(s, pose_at(low_, s)); }
  /// s before which the last decision provably holds.
  double proven_until() const { return until_; }

 private:
  static constexpr double kTie = 1e-9;

  double exact(double, const paths::Pose& pose) const {
    return test_support::signed_overlap(
        high_, test_support::placed(*low_.prism, pose.position, pose.yaw));
  }
  bool near_jump(double s) const {
    const auto it = std::lower_bound(motion_.jumps.begin(), motion_.jumps.end(), s - 1e-9);
    return it != motion_.jumps.end() && *it <= s + 1e-9;
  }
  double next_jump(double s) const {
    const auto it = std::upper_bound(motion_.jumps.begin(), motion_.jumps.end(), s);
    return it == motion_.jumps.end() ? std::numeric_limits<double>::infinity() : *it;
  }
  /// Keeps `sign` for s' < min(s + radius, limit), a hair short of it for rounding.
  int carry(int sign, double s, double radius, double limit) {
    sign_ = sign;
    until_ = std::min(limit, s + radius * (1.0 - 1e-9));
    return sign;
  }

  const Prism& high_;
  Vec2 origin_;
  double high_reach_;
  const OracleRobot& low_;
  double low_reach_;
  const PathMotion& motion_;
  double h_, length_;
  long last_;
  double until_ = -1.0;
  int sign_ = 0;
};

/// Compares one sample's intervals with the brute force of `scanner`.
void compare_sample(SampleScanner& scanner, const IntervalSet& region, double t,
                    RegionCheck& out) {
  const std::vector<Interval>& iv = region.intervals();
  std::size_t next = 0;  // the first interval that ends at or after s
  StretchTracker misses(out.longest_miss), wrong(out.longest_false);
  long j = 0;
  while (j <= scanner.last()) {
    const double s = scanner.s_of(j);
    double value = 0.0;
    const int sign = scanner.decide(s, value, out.evaluations);
    while (next < iv.size() && iv[next].hi < s) ++next;
    const bool inside = next < iv.size() && iv[next].lo <= s;
    // Samples j .. end - 1 share both the decision and the region's answer.
    long end = j + 1;
    if (sign != 0) {
      long region_end = scanner.last() + 1;
      if (next < iv.size()) {
        region_end = inside ? scanner.first_at_or_after(std::nextafter(iv[next].hi, 1e300))
                            : scanner.first_at_or_after(iv[next].lo);
      }
      end = std::max(end, std::min(region_end, scanner.first_at_or_after(scanner.proven_until())));
    }
    const long count = end - j;
    out.points += count;
    if (sign > 0) out.overlap_points += count;
    if (sign > 0 && !inside) {
      out.missed_points += count;
      const double depth = std::isnan(value) ? scanner.exact(s) : value;
      misses.add(j, end, t, s, scanner.s_of(end - 1), depth);
    } else if (sign < 0 && inside) {
      out.false_points += count;
      const double gap = std::isnan(value) ? -scanner.exact(s) : -value;
      wrong.add(j, end, t, s, scanner.s_of(end - 1), gap);
    }
    j = end;
  }
  misses.close();
  wrong.close();
}

/// Compares every sample of a pair's region with brute force (both robots prisms, no obstacles).
RegionCheck check_region(const CollisionRegion& region, const OracleRobot& high,
                         const OracleRobot& low, const PathSpec& low_path,
                         const GeneralRegionOptions& options) {
  RegionCheck out;
  // The documented step, scaled as the builder scales it, and what it allows.
  const double thinnest = std::min(test_support::thinnest_extent(*high.prism),
                                   test_support::thinnest_extent(*low.prism));
  const double step = std::min(options.interior_step, thinnest / 20.0);
  out.allowed = step + 2.0 * options.tolerance;
  // 1 mm or a quarter of the step, but never more than 400 000 placements per sample.
  constexpr double kMaxPlacements = 4e5;
  out.spacing = std::max(std::min(1e-3, step / 4.0), low.path->length() / kMaxPlacements);
  const PathMotion motion = path_motion(low_path, low);
  const double high_reach = test_support::reach_about_z(*high.prism);
  const paths::Trajectory th(high.path, high.timing, high.heading);
  for (std::size_t k = 0; k < region.size(); ++k) {
    const double t = region.grid().time(k);
    const paths::Pose ph = th.pose(t);
    const Prism placed_high = test_support::placed(*high.prism, ph.position, ph.yaw);
    SampleScanner scanner(placed_high, Vec2(ph.position.x(), ph.position.y()), high_reach, low,
                          motion, out.spacing);
    compare_sample(scanner, region.at(k), t, out);
    ++out.samples;
  }
  return out;
}

// --- Running and tallying ------------------------------------------------------------------------

struct Tally {
  long scenarios = 0;
  long claims = 0, certified_claims = 0;
  long false_free_at_samples = 0;          // any claim: must stay 0
  long false_free_certified = 0;           // certified claims, between samples: must stay 0
  long sample_exact_touch_between = 0;     // sample-exact claims that touch between samples
  long colliding_pairs = 0, false_collides = 0;
  long regions = 0, region_samples = 0, region_points = 0, region_evaluations = 0;
  long region_overlap_points = 0, missed_points = 0, false_points = 0;
  long regions_missing = 0;       // regions with a missed stretch longer than allowed: must stay 0
  long regions_overcovering = 0;  // ... covering a free stretch longer than allowed: must stay 0
  double longest_miss = 0.0, longest_false = 0.0;  // m
  double cpu_seconds = 0.0;
  long padded_scenarios = 0, padded_claims = 0;  // scenarios with paddings, their free answers
  std::vector<std::string> failures;
};

/// Every fourth scenario (index 2 mod 4) gets random paddings, from a sequence of its own so
/// that the scenarios stay those of their seeds: a top-level one, the low robot's own (half the
/// time) and each obstacle's own (half the time), each up to 8 cm. Returns whether it did.
bool add_paddings(Scenario& s, int i) {
  if (i % 4 != 2) return false;
  std::mt19937 rng(1800 + static_cast<std::uint32_t>(i));
  std::uniform_real_distribution<double> u(0.0, 0.08);
  s.padding = rounded(u(rng), 1e4);
  if (rng() % 2 == 0) s.robots[1].padding = rounded(u(rng), 1e4);
  for (ObstacleSpec& o : s.obstacles) {
    if (rng() % 2 == 0) o.padding = rounded(u(rng), 1e4);
  }
  return true;
}

/// Checks every free answer of one analysed pair; returns what is wrong.
std::vector<std::string> check_answers(const PairAnalysis& pair, const OracleRobot& high,
                                       const OracleRobot& low,
                                       const std::vector<OracleObstacle>& obstacles,
                                       double period, Tally& tally) {
  std::vector<std::string> problems;
  if (pair.collides) {
    ++tally.colliding_pairs;
    const DenseCheck d = dense_check(
        high, low, paths::Trajectory(low.path, low.timing, low.heading), period, obstacles);
    if (d.overlaps_at_samples == 0) ++tally.false_collides;
  }
  for (const FreeClaim& claim : free_claims(pair, low)) {
    ++tally.claims;
    if (claim.certified) ++tally.certified_claims;
    const DenseCheck d = dense_check(high, low, claim.low, period, obstacles);
    if (d.overlaps_at_samples == 0 && (d.overlaps_between == 0 || !claim.certified)) {
      if (d.overlaps_between > 0) ++tally.sample_exact_touch_between;
      continue;
    }
    // The first overlap the answer should not have: at a servo sample, or between samples of a
    // certified answer.
    std::string where = claim.what + (claim.certified ? " (certified)" : "") + " overlaps " +
                        d.first_with + " at t = " + fixed(d.first_time, 3) + " s";
    if (d.overlaps_at_samples > 0) {
      ++tally.false_free_at_samples;
      where += d.first_at_sample ? " (a servo sample)" : " (between samples; also at a sample)";
    } else {
      ++tally.false_free_certified;
      where += " (between samples)";
    }
    where += ", low robot at s = " + fixed(claim.low.timing()->position(d.first_time), 3) + " m";
    if (d.first_with == "the high robot") {
      if (const std::optional<double> depth = depth_at(high, low, claim.low, d.first_time)) {
        where += ", depth " + mm(*depth);
      }
    }
    problems.push_back(where);
  }
  return problems;
}

/// Compares the pair's region with brute force when both bodies are prisms and there are no
/// obstacles; returns what is wrong.
std::vector<std::string> check_pair_region(const PairAnalysis& pair, const OracleRobot& high,
                                           const OracleRobot& low, const Scenario& scenario,
                                           const AnalysisOptions& options, Tally& tally) {
  // Padded pairs: the regions' distances are checked by padding_test.cpp.
  if (!high.prism || !low.prism || !scenario.obstacles.empty()) return {};
  if (high.padding > 0.0 || low.padding > 0.0) return {};
  GeneralRegionOptions region_options = options.region;
  region_options.tolerance = scenario.tolerance;
  const RegionCheck r =
      check_region(pair.region, high, low, scenario.robots[1].path, region_options);
  ++tally.regions;
  tally.region_samples += r.samples;
  tally.region_points += r.points;
  tally.region_evaluations += r.evaluations;
  tally.region_overlap_points += r.overlap_points;
  tally.missed_points += r.missed_points;
  tally.false_points += r.false_points;
  tally.longest_miss = std::max(tally.longest_miss, r.longest_miss.length());
  tally.longest_false = std::max(tally.longest_false, r.longest_false.length());
  std::vector<std::string> problems;
  if (r.misses()) {
    ++tally.regions_missing;
    const Stretch& m = r.longest_miss;
    // FCL's word on the deepest placement: a second opinion on the separating axes.
    const paths::Pose ph = paths::Trajectory(high.path, high.timing, high.heading).pose(m.t);
    const paths::Pose pl = pose_at(low, m.at);
    const bool fcl = shapes::ProximityQuery(high.body, low.body)
                         .overlaps(shapes::placement(ph.position, ph.yaw),
                                   shapes::placement(pl.position, pl.yaw));
    problems.push_back("the region misses an overlap at t = " + fixed(m.t, 3) + " s (sample " +
                       std::to_string(std::lround(m.t / scenario.servo_period)) + ") for s in [" +
                       fixed(m.from, 4) + ", " + fixed(m.to, 4) + "] m (" + mm(m.length()) +
                       " > " + mm(r.allowed) + " allowed), depth " + mm(m.depth) + " at s = " +
                       fixed(m.at, 4) + " m (FCL " + (fcl ? "agrees" : "says apart") + ")");
  }
  if (r.overcovers()) {
    ++tally.regions_overcovering;
    const Stretch& w = r.longest_false;
    problems.push_back("the region holds a free stretch at t = " + fixed(w.t, 3) + " s for s in [" +
                       fixed(w.from, 4) + ", " + fixed(w.to, 4) + "] m (" + mm(w.length()) +
                       " > " + mm(r.allowed) + " allowed), gap up to " + mm(w.depth));
  }
  return problems;
}

/// Where failing scenarios are written (COLLMAP_ORACLE_FINDINGS), or "" for nowhere.
std::string findings_folder() {
  const char* folder = std::getenv("COLLMAP_ORACLE_FINDINGS");
  return folder ? folder : "";
}

/// Writes a failing scenario as a scenario file headed by what is wrong with it, with copies of
/// its mesh files beside it (named after it), so that it stands alone.
void write_finding(const std::string& folder, const std::string& name, Scenario scenario,
                   const std::vector<std::string>& problems) {
  namespace fs = std::filesystem;
  if (folder.empty()) return;
  fs::create_directories(folder);
  auto keep_mesh = [&](ShapeSpec& shape) {
    if (shape.type != ShapeSpec::Type::Mesh) return;
    const std::string copy = name + "-" + fs::path(shape.file).filename().string();
    fs::copy_file(shape.file, fs::path(folder) / copy, fs::copy_options::overwrite_existing);
    shape.file = copy;  // resolved against the scenario file's folder
  };
  for (RobotSpec& r : scenario.robots) keep_mesh(r.shape);
  for (ObstacleSpec& o : scenario.obstacles) keep_mesh(o.shape);
  std::ofstream file(fs::path(folder) / (name + ".yaml"));
  for (const std::string& p : problems) file << "# " << p << "\n";
  file << format_scenario(scenario);
}

/// Analyses one scenario and checks its answers and its region; returns what is wrong (each
/// problem also lands in tally.failures, prefixed by the label).
std::vector<std::string> check_scenario(const Scenario& scenario, const std::string& label,
                                        Tally& tally, const AnalysisOptions& options) {
  const std::clock_t start = std::clock();
  ++tally.scenarios;
  const long claims_before = tally.claims;
  bool padded = scenario.padding > 0.0;
  for (const RobotSpec& r : scenario.robots) padded = padded || r.padding.value_or(0.0) > 0.0;
  for (const ObstacleSpec& o : scenario.obstacles) padded = padded || o.padding.value_or(0.0) > 0.0;
  const ScenarioAnalysis analysis = analyze_scenario(scenario, options);
  std::vector<std::string> problems;
  if (analysis.pairs.size() != 1u) {
    problems.push_back("analyze_scenario returned " + std::to_string(analysis.pairs.size()) +
                       " pairs instead of 1");
  } else {
    const PairAnalysis& pair = analysis.pairs.front();
    const OracleRobot high = rebuild(scenario.robots[0], padding_of(scenario, scenario.robots[0]));
    const OracleRobot low = rebuild(scenario.robots[1], padding_of(scenario, scenario.robots[1]));
    problems = check_answers(pair, high, low, rebuild_obstacles(scenario), scenario.servo_period,
                             tally);
    for (std::string& p : check_pair_region(pair, high, low, scenario, options, tally)) {
      problems.push_back(std::move(p));
    }
  }
  if (padded) {
    ++tally.padded_scenarios;
    tally.padded_claims += tally.claims - claims_before;
  }
  for (const std::string& p : problems) tally.failures.push_back(label + ": " + p);
  tally.cpu_seconds += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  return problems;
}

/// Reports the failures and requires the outcome the oracle promises: no false "free" at the
/// samples, no certified answer overlapping between them, no region missing (or covering) a
/// stretch longer than its documented step; and, so that the check cannot pass vacuously, that
/// the oracle saw collisions and the brute force overlaps.
void expect_clean(const Tally& tally, const std::string& what) {
  for (const std::string& f : tally.failures) ADD_FAILURE() << f;
  EXPECT_EQ(tally.false_free_at_samples, 0) << what;
  EXPECT_EQ(tally.false_free_certified, 0) << what;
  EXPECT_EQ(tally.regions_missing, 0) << what;
  EXPECT_EQ(tally.regions_overcovering, 0) << what;
  EXPECT_GT(tally.colliding_pairs, tally.scenarios / 10) << what;
  // Nearly every pair collmap says collides overlaps at a servo sample (the rest graze within
  // the region tolerance).
  EXPECT_LE(tally.false_collides * 100, tally.colliding_pairs) << what;
  if (tally.regions > 0) {
    EXPECT_GT(tally.region_overlap_points, 0) << what;
  }
  // The padded scenarios' answers were checked against their required clearance.
  if (tally.padded_scenarios > 0) {
    EXPECT_GT(tally.padded_claims, tally.padded_scenarios) << what;
  }
  std::printf(
      "%s: %ld scenarios in %.1f s of CPU; %ld collide (false \"collides\": %ld); %ld "
      "collision-free answers, %ld certified: false \"free\" at samples %ld, between samples %ld "
      "certified / %ld sample-exact (expected for those); %ld regions against brute force "
      "(%ld samples, %ld placements, %ld separating-axes evaluations): %ld placements missed, "
      "longest missed stretch %s, %ld regions missing one longer than the step, %ld covering a "
      "free one (longest %s); %ld scenarios with paddings, %ld of their answers checked against "
      "the required clearance\n",
      what.c_str(), tally.scenarios, tally.cpu_seconds, tally.colliding_pairs,
      tally.false_collides, tally.claims, tally.certified_claims, tally.false_free_at_samples,
      tally.false_free_certified, tally.sample_exact_touch_between, tally.regions,
      tally.region_samples, tally.region_points, tally.region_evaluations, tally.missed_points,
      mm(tally.longest_miss).c_str(), tally.regions_missing, tally.regions_overcovering,
      mm(tally.longest_false).c_str(), tally.padded_scenarios, tally.padded_claims);
  testing::Test::RecordProperty("scenarios", static_cast<int>(tally.scenarios));
  testing::Test::RecordProperty("cpu_seconds", static_cast<int>(tally.cpu_seconds));
  testing::Test::RecordProperty("regions_missing", static_cast<int>(tally.regions_missing));
}

/// The first `count` scenarios of the all-shapes family (one random sequence from its seed; shape
/// and path types cycle with the index), optionally with static obstacles.
Tally run_all_shapes(int count, bool obstacles) {
  const test_support::TempFolder dir(obstacles ? "independent_check_obstacles"
                                               : "independent_check");
  ScenarioGenerator generator(dir);
  std::mt19937 rng(obstacles ? 20261217 : 20260812);
  const AnalysisOptions options;
  Tally tally;
  for (int i = 0; i < count; ++i) {
    // With obstacles, two disc robots in every other one (index a multiple of 25: the closed
    // form where the low path is a line or polyline), every combination of shapes in the rest.
    const int index = !obstacles ? i : (i % 2 == 0 ? 25 * (i / 2 % 40) : i);
    Scenario scenario = generator.make(rng, index);
    // No mesh obstacle with two discs: that pair leaves the closed form for ray scans with FCL
    // queries, 5-25 s a scenario.
    if (obstacles) generator.add_obstacles(rng, scenario, i % 2 == 1);
    add_paddings(scenario, i);
    const std::string label =
        std::string(obstacles ? "all_shapes_obstacles" : "all_shapes") + " scenario " +
        std::to_string(i) + " (" + ScenarioGenerator::shape_name(index % 5) + " on " +
        ScenarioGenerator::path_name(index / 25 % 5) + " vs " +
        ScenarioGenerator::shape_name(index / 5 % 5) + " on " +
        ScenarioGenerator::path_name((index / 125 + index) % 5) + ")";
    const std::vector<std::string> problems = check_scenario(scenario, label, tally, options);
    if (!problems.empty()) {
      const std::string name = std::string(obstacles ? "all_shapes_obstacles" : "all_shapes") +
                               "-" + std::to_string(obstacles ? 20261217 : 20260812) + "-" +
                               std::to_string(i);
      write_finding(findings_folder(), name, scenario, problems);
    }
  }
  return tally;
}

/// Scenarios [first, first + count) of a family, each from its own seed.
Tally run_family(Family family, int first, int count) {
  const AnalysisOptions options;
  Tally tally;
  for (int i = first; i < first + count; ++i) {
    Scenario scenario = family_scenario(family, i);
    add_paddings(scenario, i);
    const std::string name = std::string(family_name(family)) + "-" +
                             std::to_string(family_seed(family)) + "-" + std::to_string(i);
    const std::vector<std::string> problems = check_scenario(scenario, name, tally, options);
    if (!problems.empty()) write_finding(findings_folder(), name, scenario, problems);
  }
  return tally;
}

/// Whether the slow tier runs (COLLMAP_SLOW_TESTS=1).
bool slow_tier() {
  const char* v = std::getenv("COLLMAP_SLOW_TESTS");
  return v && std::string(v) == "1";
}

#define COLLMAP_SLOW_TIER_ONLY()                                                           \
  do {                                                                                     \
    if (!slow_tier()) GTEST_SKIP() << "slow tier: run with COLLMAP_SLOW_TESTS=1";          \
  } while (false)

// --- The oracles' own checks ---------------------------------------------------------------------

Prism square(double half, const Vec2& centre = Vec2::Zero()) {
  Prism p;
  p.outline = {centre + Vec2(-half, -half), centre + Vec2(half, -half),
               centre + Vec2(half, half), centre + Vec2(-half, half)};
  p.z_hi = 1.0;
  return p;
}

Prism circle(double radius, const Vec2& centre) {
  Prism p;
  p.radius = radius;
  p.centre = centre;
  p.z_hi = 1.0;
  return p;
}

// Hand-computed depths and gaps: the value is the separating translation (depth) or the widest
// axis gap, not the overlap of the projections.
TEST(PrismOracleTest, SeparatingAxesGiveHandComputedDepthsAndGaps) {
  using test_support::signed_overlap;
  // Unit squares side by side, 0.5 apart; then overlapping by 0.2 in x (0.9 in y).
  EXPECT_NEAR(signed_overlap(square(0.5), square(0.5, {1.5, 0.0})), -0.5, 1e-12);
  EXPECT_NEAR(signed_overlap(square(0.5), square(0.5, {0.8, 0.1})), 0.2, 1e-12);
  // A disc off a square's corner: the axis to the corner gives the distance, 0.7 sqrt 2 - 0.5.
  EXPECT_NEAR(signed_overlap(square(0.5), circle(0.5, {1.2, 1.2})), 0.5 - 0.7 * std::sqrt(2.0),
              1e-12);
  // A disc 0.1 into a square's side.
  EXPECT_NEAR(signed_overlap(square(0.5), circle(0.5, {0.9, 0.0})), 0.1, 1e-12);
  // Two discs 0.1 apart.
  EXPECT_NEAR(signed_overlap(circle(0.3, {0.0, 0.0}), circle(0.2, {0.6, 0.0})), -0.1, 1e-12);
  // A triangle and a square across its hypotenuse: 0.2 / sqrt 2 apart.
  Prism triangle;
  triangle.outline = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
  triangle.z_hi = 1.0;
  EXPECT_NEAR(signed_overlap(triangle, square(0.5, {1.1, 1.1})), -0.2 / std::sqrt(2.0), 1e-12);
  // Heights: 0.2 apart above, 0.05 into it.
  Prism above = square(0.5);
  above.z_lo = 1.2;
  above.z_hi = 2.0;
  EXPECT_NEAR(signed_overlap(square(0.5), above), -0.2, 1e-12);
  above.z_lo = 0.95;
  EXPECT_NEAR(signed_overlap(square(0.5), above), 0.05, 1e-12);
}

TEST(PrismOracleTest, PlacingTurnsAndLiftsTheBody) {
  using test_support::placed;
  using test_support::signed_overlap;
  ShapeSpec box;
  box.type = ShapeSpec::Type::Box;
  box.size = Vec3(2.0, 0.1, 1.0);
  const Prism local = *test_support::prism_of(box);
  EXPECT_NEAR(test_support::reach_about_z(local), std::hypot(1.0, 0.05), 1e-12);
  EXPECT_NEAR(test_support::thinnest_extent(local), 0.1, 1e-12);
  const Prism disc = circle(0.5, {0.6, 0.0});
  // Along x the disc sits on the box: it must rise 0.55 (its radius and the half width) to leave.
  EXPECT_NEAR(signed_overlap(placed(local, Vec3::Zero(), 0.0), disc), 0.55, 1e-12);
  // Turned a quarter about z the box is 0.05 thick in x: 0.05 from the disc.
  EXPECT_NEAR(signed_overlap(placed(local, Vec3::Zero(), kPi / 2), disc), -0.05, 1e-12);
  // Lifted by 1.2 m, above the 1 m disc.
  EXPECT_NEAR(signed_overlap(placed(local, Vec3(0.0, 0.0, 1.2), 0.0), disc), -0.2, 1e-12);
  ShapeSpec mesh;
  mesh.type = ShapeSpec::Type::Mesh;
  EXPECT_FALSE(test_support::prism_of(mesh));
}

/// Scenario i of a family, analysed, with its robots rebuilt.
struct AnalysedCase {
  Scenario scenario;
  PairAnalysis pair;
  OracleRobot high, low;
};

AnalysedCase analysed(Family family, int i) {
  const Scenario s = family_scenario(family, i);
  ScenarioAnalysis a = analyze_scenario(s);
  return {s, std::move(a.pairs.front()), rebuild(s.robots[0], 0.0), rebuild(s.robots[1], 0.0)};
}

// The scanner carries a decided sign to later samples only as far as its proof reaches: on thin
// boxes turning along polylines, every sample it decides so must agree with evaluating that
// sample alone.
TEST(RegionOracleTest, CarriedSignsAgreeWithEvaluatingEverySample) {
  long carried = 0, compared = 0, overlapping = 0;
  for (int i = 0; i < 12; ++i) {
    const Scenario s = family_scenario(Family::ThinBox, 5000 + i);
    const OracleRobot high = rebuild(s.robots[0], 0.0), low = rebuild(s.robots[1], 0.0);
    const PathMotion motion = path_motion(s.robots[1].path, low);
    const paths::Trajectory th(high.path, high.timing, high.heading);
    const double t_end = std::max(high.timing->arrival_time(), low.timing->arrival_time());
    for (int k = 0; k <= 8; ++k) {
      const paths::Pose ph = th.pose(t_end * k / 8);
      const Prism placed_high = test_support::placed(*high.prism, ph.position, ph.yaw);
      SampleScanner scanner(placed_high, Vec2(ph.position.x(), ph.position.y()),
                            test_support::reach_about_z(*high.prism), low, motion, 2e-3);
      long evaluations = 0;
      for (long j = 0; j <= scanner.last(); ++j) {
        double value = 0.0;
        const double s_j = scanner.s_of(j);
        const int sign = scanner.decide(s_j, value, evaluations);
        const double exact = scanner.exact(s_j);
        if (std::isnan(value)) ++carried;
        if (std::abs(exact) <= 1e-9 || sign == 0) continue;
        ++compared;
        if (exact > 0.0) ++overlapping;
        ASSERT_EQ(sign, exact > 0.0 ? 1 : -1)
            << "thin_box " << 5000 + i << " at t = " << t_end * k / 8 << " s, s = " << s_j;
      }
    }
  }
  EXPECT_GT(carried, compared / 2);  // the carrying is what is under test
  EXPECT_GT(overlapping, 100);
}

// The region check must fail on a region that misses an overlap or covers a free stretch:
// removing one sample's intervals from a colliding pair's region, or adding a free one, is found.
TEST(RegionOracleTest, FindsAStretchTakenFromOrAddedToARegion) {
  for (int i = 0;; ++i) {
    ASSERT_LT(i, 50) << "no colliding disc, box or polygon pair found";
    const AnalysedCase c = analysed(Family::ThinBox, 6000 + i);
    const CollisionRegion& region = c.pair.region;
    std::size_t k = 0;
    while (k < region.size() && region.at(k).measure() < 0.05) ++k;
    if (k == region.size()) continue;
    GeneralRegionOptions options;
    options.tolerance = c.scenario.tolerance;
    const RegionCheck as_built =
        check_region(region, c.high, c.low, c.scenario.robots[1].path, options);
    if (as_built.misses() || as_built.overcovers()) continue;  // its own finding, not this test's

    // A stretch of the path the first sample leaves free, 3 cm long, added to it.
    const Interval gap{0.0, 0.03};
    if (region.at(0).intersects(gap.lo, gap.hi + 0.01)) continue;

    std::vector<IntervalSet> samples = region.samples();
    samples[k] = IntervalSet();
    const RegionCheck taken =
        check_region(CollisionRegion(region.grid(), region.low_length(), samples), c.high, c.low,
                     c.scenario.robots[1].path, options);
    double widest = 0.0;
    for (const Interval& iv : region.at(k).intervals()) widest = std::max(widest, iv.width());
    EXPECT_TRUE(taken.misses());
    EXPECT_NEAR(taken.longest_miss.t, region.grid().time(k), 1e-12);
    EXPECT_NEAR(taken.longest_miss.length(), widest, 0.01);

    samples = region.samples();
    samples[0].add(gap.lo, gap.hi);
    const RegionCheck added =
        check_region(CollisionRegion(region.grid(), region.low_length(), samples), c.high, c.low,
                     c.scenario.robots[1].path, options);
    EXPECT_TRUE(added.overcovers());
    EXPECT_NEAR(added.longest_false.length(), 0.03, 0.002);
    return;
  }
}

// A finding is a scenario file that reads back to the same scenario, its meshes beside it.
TEST(OracleFindingsTest, AFindingStandsAloneWithItsMeshes) {
  const test_support::TempFolder meshes("oracle_finding_meshes"), findings("oracle_findings");
  ScenarioGenerator generator(meshes);
  std::mt19937 rng(7);
  const Scenario scenario = generator.make(rng, 4 + 5 * 4);  // a mesh robot on each side
  ASSERT_EQ(scenario.robots[0].shape.type, ShapeSpec::Type::Mesh);
  write_finding(findings.path().string(), "example-1-2", scenario, {"what is wrong", "and more"});
  const std::string file = findings.file("example-1-2.yaml");
  std::ifstream in(file);
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(first, "# what is wrong");
  EXPECT_EQ(second, "# and more");
  const Scenario back = read_scenario(file);
  ASSERT_EQ(back.robots.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string copy = back.robots[i].shape.file;
    EXPECT_EQ(std::filesystem::path(copy).parent_path(), findings.path());
    EXPECT_EQ(shapes::Body::from_spec(back.robots[i].shape).triangle_count(),
              shapes::Body::from_spec(scenario.robots[i].shape).triangle_count());
    EXPECT_EQ(back.robots[i].path.points, scenario.robots[i].path.points);
  }
}

// --- The default tier ----------------------------------------------------------------------------

// Scenarios of each tier. The slow tier runs the all-shapes sequences further (their first
// scenarios are the default tier's) and 800 scenarios of each other family beyond the default
// tier's.
constexpr int kDefaultAllShapes = 625;  // every combination of shape and path types once
constexpr int kDefaultObstacles = 200;
constexpr int kDefaultFamily = 75;
constexpr int kSlowAllShapes = 3000;
constexpr int kSlowObstacles = 750;
constexpr int kSlowFamily = 800;

// Two of the all-shapes scenarios are hard cases kept as regressions: scenario 11, on which the
// region builder must not apply a proof of freedom across a tangent corner (see
// GeneralRegionTest.ProofsDoNotCrossATangentCorner), and scenario 96, a box turning along a
// Bezier path against a box mesh, where FCL's GJK returns 0.118 m for a 0.004 m hull distance
// (ProximityQuery checks every hull distance by the bodies' separation along a direction).
void expect_all_shapes(const Tally& tally, int scenarios, const std::string& what) {
  expect_clean(tally, what);
  ASSERT_GT(tally.colliding_pairs, scenarios / 5);
  // Both kinds of answers were exercised.
  EXPECT_GT(tally.certified_claims, scenarios);
  EXPECT_GT(tally.claims - tally.certified_claims, scenarios / 10);
}

TEST(IndependentCheckTest, EveryCollisionFreeAnswerIsFreeUnderDenseSampling) {
  expect_all_shapes(run_all_shapes(kDefaultAllShapes, false), kDefaultAllShapes, "all_shapes");
}

// The same check with one or two static obstacles (boxes, cylinders, polygon prisms, a mesh)
// beside the low robot's path, so that its translations must avoid them: disc pairs with prisms
// take the closed form (discs and rounded polygons), the rest the ray searches with queries; the
// oracle asks FCL about the obstacles too.
TEST(IndependentCheckTest, AnswersWithStaticObstaclesAreFreeUnderDenseSampling) {
  const Tally tally = run_all_shapes(kDefaultObstacles, true);
  expect_clean(tally, "all_shapes_obstacles");
  EXPECT_GT(tally.certified_claims, kDefaultObstacles);
}

TEST(IndependentCheckTest, ThinBoxesUnderTangentHeadingAreCheckedFree) {
  expect_clean(run_family(Family::ThinBox, 0, kDefaultFamily), "thin_box");
}

TEST(IndependentCheckTest, ThinPolygonsUnderTangentHeadingAreCheckedFree) {
  expect_clean(run_family(Family::ThinPolygon, 0, kDefaultFamily), "thin_polygon");
}

TEST(IndependentCheckTest, RobotsOnServoProfilesAreCheckedFree) {
  expect_clean(run_family(Family::Servo, 0, kDefaultFamily), "servo");
}

TEST(IndependentCheckTest, BodiesLiftedOffTheFloorAreCheckedFree) {
  expect_clean(run_family(Family::Lifted, 0, kDefaultFamily), "lifted");
}

// Two region misses found by hand: a thin box (1.66 m by 5 cm) turning along a polyline that
// crosses a disc's, overlapping it by 3.6 cm at the sample t = 4.00 s while "no collision" was
// reported; and two boxes on straight lines.
TEST(IndependentCheckTest, HandFoundRegionMissesAreCheckedFree) {
  const char* const kScenarios[] = {"thin_box_polyline_corner", "boxes_gjk_called_apart"};
  Tally tally;
  int i = 0;
  for (const char* file : kScenarios) {
    const std::string name = "hand_found-" + std::to_string(++i);
    check_scenario(read_scenario(std::string(COLLMAP_SOURCE_DIR "/tests/analysis/regressions/") +
                                 file + ".yaml"),
                   name, tally, AnalysisOptions{});
  }
  for (const std::string& f : tally.failures) ADD_FAILURE() << f;
  EXPECT_EQ(tally.regions, 2);
  EXPECT_GT(tally.region_overlap_points, 0);
}

// --- The slow tier (COLLMAP_SLOW_TESTS=1) --------------------------------------------------------

TEST(SlowIndependentCheckTest, EveryCollisionFreeAnswerIsFreeUnderDenseSampling) {
  COLLMAP_SLOW_TIER_ONLY();
  expect_all_shapes(run_all_shapes(kSlowAllShapes, false), kSlowAllShapes, "all_shapes (slow)");
}

TEST(SlowIndependentCheckTest, AnswersWithStaticObstaclesAreFreeUnderDenseSampling) {
  COLLMAP_SLOW_TIER_ONLY();
  const Tally tally = run_all_shapes(kSlowObstacles, true);
  expect_clean(tally, "all_shapes_obstacles (slow)");
  EXPECT_GT(tally.certified_claims, kSlowObstacles);
}

TEST(SlowIndependentCheckTest, ThinBoxesUnderTangentHeadingAreCheckedFree) {
  COLLMAP_SLOW_TIER_ONLY();
  expect_clean(run_family(Family::ThinBox, kDefaultFamily, kSlowFamily), "thin_box (slow)");
}

TEST(SlowIndependentCheckTest, ThinPolygonsUnderTangentHeadingAreCheckedFree) {
  COLLMAP_SLOW_TIER_ONLY();
  expect_clean(run_family(Family::ThinPolygon, kDefaultFamily, kSlowFamily), "thin_polygon (slow)");
}

TEST(SlowIndependentCheckTest, RobotsOnServoProfilesAreCheckedFree) {
  COLLMAP_SLOW_TIER_ONLY();
  expect_clean(run_family(Family::Servo, kDefaultFamily, kSlowFamily), "servo (slow)");
}

TEST(SlowIndependentCheckTest, BodiesLiftedOffTheFloorAreCheckedFree) {
  COLLMAP_SLOW_TIER_ONLY();
  expect_clean(run_family(Family::Lifted, kDefaultFamily, kSlowFamily), "lifted (slow)");
}

}  // namespace
}  // namespace collmap::analysis
