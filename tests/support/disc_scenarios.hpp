// SPDX-License-Identifier: MIT
#pragma once

// Random two-robot disc scenarios for the analysis tests (fixed seeds are the caller's: pass a
// std::mt19937). The high robot runs on a straight line through a crossing point X; the low robot
// on a line or a polyline through X; start delays are set so that both reach X at about the same
// time, which makes collisions likely (callers filter with the direct oracle when they need one).

#include <cmath>
#include <collmap/core/scenario.hpp>
#include <collmap/core/types.hpp>
#include <collmap/core/velocity_profile.hpp>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace collmap::test_support {

inline constexpr double kPi = 3.14159265358979323846;

/// Uniform double in [lo, hi).
inline double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// True with probability p.
inline bool chance(std::mt19937& rng, double p) { return uniform(rng, 0.0, 1.0) < p; }

/// A disc robot spec.
inline RobotSpec disc_robot(const std::string& name, double radius, double height,
                            PathSpec::Type type, std::vector<Vec3> points, double vmax,
                            double accel, double start_delay = 0.0) {
  RobotSpec r;
  r.name = name;
  r.shape.type = ShapeSpec::Type::Disc;
  r.shape.radius = radius;
  r.shape.height = height;
  r.path.type = type;
  r.path.points = std::move(points);
  r.profile.vmax = vmax;
  r.profile.accel = accel;
  r.profile.start_delay = start_delay;
  return r;
}

/// A straight-line disc robot in the plane z = 0 with height 1 m.
inline RobotSpec line_robot(const std::string& name, double radius, const Vec2& a, const Vec2& b,
                            double vmax, double accel, double start_delay = 0.0) {
  return disc_robot(name, radius, 1.0, PathSpec::Type::Line,
                    {Vec3(a.x(), a.y(), 0.0), Vec3(b.x(), b.y(), 0.0)}, vmax, accel, start_delay);
}

/// A scenario of the given robots (priority order).
inline Scenario make_scenario(std::vector<RobotSpec> robots, double servo_period = 0.01) {
  Scenario s;
  s.servo_period = servo_period;
  s.robots = std::move(robots);
  return s;
}

/// Knobs of random_crossing_pair.
struct PairOptions {
  double servo_period = 0.02;         //!< s
  double polyline_probability = 0.5;  //!< low path as a polyline of 2..4 segments
  double heights_probability = 0.3;   //!< 3-D paths (random z) and random disc heights
  double meet_spread = 0.8;           //!< s, random offset between the two arrivals at X
  double min_angle = 0.25;            //!< rad, smallest angle between the paths at X
};

namespace detail {

inline Vec2 unit(double angle) { return Vec2(std::cos(angle), std::sin(angle)); }

inline Vec3 lift(const Vec2& p, double z) { return Vec3(p.x(), p.y(), z); }

inline double path_length(const std::vector<Vec3>& v) {
  double l = 0.0;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) l += (v[i + 1] - v[i]).norm();
  return l;
}

}  // namespace detail

/// A random high/low pair of discs whose paths cross at a random point X and that reach X at
/// about the same time.
inline Scenario random_crossing_pair(std::mt19937& rng, const PairOptions& o = {}) {
  using detail::lift;
  using detail::unit;
  const bool heights = chance(rng, o.heights_probability);
  auto z = [&]() { return heights ? uniform(rng, -0.6, 0.6) : 0.0; };
  const Vec2 x(uniform(rng, -1.0, 1.0), uniform(rng, -1.0, 1.0));

  // High robot: a line through X.
  const double th = uniform(rng, -kPi, kPi);
  const double ah = uniform(rng, 1.0, 4.0), bh = uniform(rng, 0.5, 4.0);
  std::vector<Vec3> hp = {lift(x - ah * unit(th), z()), lift(x + bh * unit(th), z())};
  const double sx_h = ah * (hp[1] - hp[0]).norm() / (ah + bh);  // arc length at X (3-D)

  // Low robot: a line or polyline, one of whose segments passes X.
  const double sign = chance(rng, 0.5) ? 1.0 : -1.0;
  const double tl = th + sign * uniform(rng, o.min_angle, kPi - o.min_angle);
  const double al = uniform(rng, 0.8, 3.5), bl = uniform(rng, 0.5, 3.5);
  std::vector<Vec3> lp;
  const bool polyline = chance(rng, o.polyline_probability);
  if (polyline && chance(rng, 0.5)) {
    const double c = uniform(rng, 0.3, 2.0);
    const Vec2 a = x - al * unit(tl);
    lp.push_back(lift(a - c * unit(tl + uniform(rng, -1.2, 1.2)), z()));
  }
  lp.push_back(lift(x - al * unit(tl), z()));
  const std::size_t before_x = lp.size() - 1;
  lp.push_back(lift(x + bl * unit(tl), z()));
  if (polyline) {
    const int extra = 1 + static_cast<int>(rng() % 2);
    double heading = tl;
    for (int i = 0; i < extra; ++i) {
      heading += uniform(rng, -1.5, 1.5);
      const Vec3& last = lp.back();
      lp.push_back(lift(Vec2(last.x(), last.y()) + uniform(rng, 0.3, 2.0) * unit(heading), z()));
    }
  }
  std::vector<Vec3> prefix(lp.begin(), lp.begin() + static_cast<long>(before_x) + 1);
  const double seg = (lp[before_x + 1] - lp[before_x]).norm();
  const double sx_l = detail::path_length(prefix) + seg * al / (al + bl);

  const double rh = uniform(rng, 0.1, 0.5), rl = uniform(rng, 0.1, 0.5);
  const double hh = heights ? uniform(rng, 0.3, 1.5) : 1.0;
  const double hl = heights ? uniform(rng, 0.3, 1.5) : 1.0;
  const double vh = uniform(rng, 0.4, 2.0), ach = uniform(rng, 0.2, 1.5);
  const double vl = uniform(rng, 0.4, 2.0), acl = uniform(rng, 0.2, 1.5);

  // Start delays so that the robots reach X within meet_spread of each other.
  const double t_h = VelocityProfile(detail::path_length(hp), vh, ach).time_at(sx_h);
  const double t_l = VelocityProfile(detail::path_length(lp), vl, acl).time_at(sx_l);
  const double shift = t_l - t_h + uniform(rng, -o.meet_spread, o.meet_spread);
  const double dh = shift > 0.0 ? shift : 0.0;
  const double dl = shift > 0.0 ? 0.0 : -shift;

  const PathSpec::Type low_type =
      lp.size() == 2 && chance(rng, 0.5) ? PathSpec::Type::Line : PathSpec::Type::Polyline;
  return make_scenario({disc_robot("high", rh, hh, PathSpec::Type::Line, hp, vh, ach, dh),
                        disc_robot("low", rl, hl, low_type, lp, vl, acl, dl)},
                       o.servo_period);
}

}  // namespace collmap::test_support
