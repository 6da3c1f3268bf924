// SPDX-License-Identifier: MIT
#include <collmap/analysis/pair/robot.hpp>

#include <collmap/core/servo_timing.hpp>
#include <collmap/paths/path_factory.hpp>

#include <algorithm>
#include <cmath>

namespace collmap::analysis {

std::vector<Robot> make_robots(const Scenario& scenario) {
  std::vector<Robot> robots;
  robots.reserve(scenario.robots.size());
  for (const RobotSpec& spec : scenario.robots) {
    Robot r{spec.name, std::nullopt, shapes::Body::from_spec(spec.shape), nullptr, nullptr, {}, nullptr};
    if (spec.shape.type == ShapeSpec::Type::Disc) r.disc = shapes::make_disc(spec.shape);
    r.path = paths::make_path(spec.path);
    try {
      r.profile = std::make_shared<VelocityProfile>(r.path->length(), spec.profile.vmax,
                                                    spec.profile.accel, spec.profile.start_delay);
    } catch (const InvalidInput& e) {
      throw_invalid(spec.profile.where, e.what());
    }
    if (spec.profile.type == ProfileSpec::Type::Servo) {
      const ProfileSpec& ps = spec.profile;
      const double length = r.path->length();
      if (std::abs(ps.s.back() - length) > 1e-6 * std::max(1.0, length) || ps.v.back() != 0.0) {
        throw_invalid(ps.where, "a servo profile must end at rest at the path's length " +
                                    std::to_string(length) + " m, ends at s = " +
                                    std::to_string(ps.s.back()) + " m, v = " +
                                    std::to_string(ps.v.back()) + " m/s");
      }
      try {
        r.timing = std::make_shared<ServoTiming>(ps.period, ps.s, ps.v, length);
      } catch (const InvalidInput& e) {
        throw_invalid(ps.where, e.what());
      }
    }
    r.heading.along_tangent = spec.heading.mode == HeadingSpec::Mode::Tangent;
    r.heading.yaw = spec.heading.yaw_deg * M_PI / 180.0;
    robots.push_back(std::move(r));
  }
  return robots;
}

std::vector<Obstacle> make_obstacles(const Scenario& scenario) {
  std::vector<Obstacle> out;
  for (const ObstacleSpec& spec : scenario.obstacles) {
    out.push_back(Obstacle{spec.name, shapes::Body::from_spec(spec.shape),
                           shapes::placement(spec.position, spec.yaw_deg * M_PI / 180.0)});
  }
  return out;
}

TimeGrid scenario_grid(const Scenario& scenario, const std::vector<Robot>& robots) {
  double t_end = 0.0;
  for (const Robot& r : robots) t_end = std::max(t_end, r.motion_timing()->arrival_time());
  try {
    return TimeGrid(scenario.servo_period, t_end);
  } catch (const InvalidInput& e) {
    SourceRef where = scenario.servo_period_where;
    if (where.key.empty()) where = SourceRef{scenario.source, 0, "servo_period"};
    throw_invalid(where, e.what());
  }
}

}  // namespace collmap::analysis
