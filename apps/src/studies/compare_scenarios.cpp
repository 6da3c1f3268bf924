// SPDX-License-Identifier: MIT
#include "studies/compare_scenarios.hpp"

#include <collmap/core/error.hpp>
#include <collmap/core/plane_geometry.hpp>
#include <collmap/core/velocity_profile.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace collmap::cli {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Uniform draws made by hand from mt19937's 32-bit outputs (portable across standard libraries).
class Draw {
 public:
  explicit Draw(std::uint32_t seed, std::uint32_t index) {
    std::seed_seq seq{seed, index, 0x636f6c6cU};
    rng_.seed(seq);
  }
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(rng_()) / 4294967296.0;  // [0, 1)
    return lo + u * (hi - lo);
  }
  int integer(int lo, int hi) {  // [lo, hi]
    return lo + static_cast<int>(uniform(0.0, static_cast<double>(hi - lo + 1)));
  }

 private:
  std::mt19937 rng_;
};

RobotSpec disc_robot(const std::string& name, double radius, const Vec2& from, const Vec2& to,
                     double vmax, double accel, double start_delay = 0.0) {
  RobotSpec r;
  r.name = name;
  r.shape.type = ShapeSpec::Type::Disc;
  r.shape.radius = radius;
  r.shape.height = 1.0;
  r.path.type = PathSpec::Type::Line;
  r.path.points = {Vec3(from.x(), from.y(), 0.0), Vec3(to.x(), to.y(), 0.0)};
  r.profile.vmax = vmax;
  r.profile.accel = accel;
  r.profile.start_delay = start_delay;
  return r;
}

double round_to(double v, double step) { return std::round(v / step) * step; }

Scenario make_one(const std::string& family, Draw& d) {
  Scenario s;
  s.servo_period = 0.01;
  const double rh = round_to(d.uniform(0.2, 0.4), 0.01), rl = round_to(d.uniform(0.2, 0.4), 0.01);
  const double vh = round_to(d.uniform(0.5, 1.5), 0.01), ah = round_to(d.uniform(0.5, 1.5), 0.01);
  double vl = round_to(d.uniform(0.5, 1.5), 0.01);
  const double al = round_to(d.uniform(0.5, 1.5), 0.01);
  Vec2 h0, h1, l0, l1;
  if (family == "crossing") {
    h0 = Vec2(-5.0, 0.0);
    h1 = Vec2(5.0, 0.0);
    const double angle = d.uniform(60.0, 120.0) * kPi / 180.0;
    const double cross_x = round_to(d.uniform(-1.5, 1.5), 0.01);
    // Both reach the crossing at about the same time: the low robot's start lies the distance it
    // covers by the high robot's crossing time before the crossing (plus up to +-0.5 m).
    const VelocityProfile high(10.0, vh, ah);
    const double t_cross = high.time_at(cross_x + 5.0);
    const VelocityProfile low(10.0, vl, al);
    const double before = std::clamp(low.position(t_cross) + d.uniform(-0.5, 0.5), 2.0, 8.0);
    const Vec2 u(std::cos(angle), std::sin(angle));
    l0 = Vec2(cross_x, 0.0) - before * u;
    l1 = l0 + 10.0 * u;
  } else if (family == "head-on") {
    const double offset = round_to(d.uniform(-0.3, 0.3), 0.01);
    h0 = Vec2(4.0, 0.0);
    h1 = Vec2(round_to(d.uniform(-3.0, -1.0), 0.01), 0.0);
    l0 = Vec2(-5.0, offset);
    l1 = Vec2(5.0, offset);
  } else {  // overtaking
    const double offset = round_to(d.uniform(-0.3, 0.3), 0.01);
    vl = std::max(vl, vh + 0.3);
    h0 = Vec2(-3.0, 0.0);
    h1 = Vec2(round_to(d.uniform(1.0, 3.0), 0.01), 0.0);
    l0 = Vec2(-5.0, offset);
    l1 = Vec2(5.0, offset);
  }
  auto round2 = [&](Vec2 v) { return Vec2(round_to(v.x(), 0.001), round_to(v.y(), 0.001)); };
  s.robots.push_back(disc_robot("high", rh, round2(h0), round2(h1), vh, ah));
  s.robots.push_back(disc_robot("low", rl, round2(l0), round2(l1), vl, al));
  // Static boxes beside the paths.
  const int boxes = d.integer(0, 2);
  for (int b = 0, attempts = 0; b < boxes && attempts < 50; ++attempts) {
    const double sx = round_to(d.uniform(0.4, 1.2), 0.01), sy = round_to(d.uniform(0.4, 1.2), 0.01);
    const Vec2 c(round_to(d.uniform(-5.0, 5.0), 0.01), round_to(d.uniform(-4.0, 4.0), 0.01));
    const double half = 0.5 * std::hypot(sx, sy);
    const double keep = half + std::max(rh, rl) + 0.3;
    if (segment_distance(c, round2(h0), round2(h1)) < keep ||
        segment_distance(c, round2(l0), round2(l1)) < keep) {
      continue;
    }
    ObstacleSpec o;
    o.name = "box" + std::to_string(b);
    o.shape.type = ShapeSpec::Type::Box;
    o.shape.size = Vec3(sx, sy, 1.0);
    o.position = Vec3(c.x(), c.y(), 0.0);
    s.obstacles.push_back(o);
    ++b;
  }
  return s;
}

}  // namespace

const std::vector<std::string>& scenario_families() {
  static const std::vector<std::string> names{"crossing", "head-on", "overtaking", "mixed"};
  return names;
}

std::vector<StudyScenario> generate_scenarios(const std::string& family, int n,
                                              std::uint32_t seed) {
  const auto& names = scenario_families();
  if (std::find(names.begin(), names.end(), family) == names.end()) {
    throw InvalidInput("--family: expected crossing, head-on, overtaking or mixed, got '" +
                       family + "'");
  }
  if (n < 1) throw InvalidInput("--generate: expected a count >= 1, got " + std::to_string(n));
  std::vector<StudyScenario> out;
  for (int i = 0; i < n; ++i) {
    const std::string f = family == "mixed" ? names[static_cast<std::size_t>(i) % 3] : family;
    Draw d(seed, static_cast<std::uint32_t>(i));
    char name[64];
    std::snprintf(name, sizeof name, "%s_%03d", f.c_str(), i);
    StudyScenario st{name, f, make_one(f, d)};
    st.scenario.source = std::string(name) + ".yaml";
    out.push_back(std::move(st));
  }
  return out;
}

}  // namespace collmap::cli
