// SPDX-License-Identifier: MIT
#include <collmap/analysis/robot.hpp>

#include <collmap/core/delayed_timing.hpp>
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
    const ProfileSpec& ps = spec.profile;
    const double length = r.path->length();
    if (ps.type == ProfileSpec::Type::Servo) {
      if (ps.s.front() != 0.0) {
        throw_invalid(ps.where, "a servo profile must start at s = 0 (the path's start), starts at "
                                "s = " + std::to_string(ps.s.front()) + " m");
      }
      if (std::abs(ps.s.back() - length) > 1e-6 * std::max(1.0, length) || ps.v.back() != 0.0) {
        throw_invalid(ps.where, "a servo profile must end at rest at the path's length " +
                                    std::to_string(length) + " m, ends at s = " +
                                    std::to_string(ps.s.back()) + " m, v = " +
                                    std::to_string(ps.v.back()) + " m/s");
      }
      try {
        r.timing = delayed(std::make_shared<ServoTiming>(ps.period, ps.s, ps.v, length),
                           ps.start_delay);
      } catch (const InvalidInput& e) {
        throw_invalid(ps.where, e.what());
      }
    }
    try {
      // A servo robot's profile holds its limits: the fastest motion within them from the
      // servo timing's start.
      const double start = r.timing ? r.timing->start_time() : ps.start_delay;
      r.profile = std::make_shared<VelocityProfile>(length, ps.vmax, ps.accel, start);
    } catch (const InvalidInput& e) {
      throw_invalid(ps.where, e.what());
    }
    r.heading.along_tangent = spec.heading.mode == HeadingSpec::Mode::Tangent;
    r.heading.yaw = spec.heading.yaw_deg * M_PI / 180.0;
    robots.push_back(std::move(r));
  }
  return robots;
}

std::optional<ProfileSpec> profile_spec(const Timing& timing, const ProfileSpec& limits) {
  const DelayedForm form = delayed_form(timing);
  ProfileSpec out = limits;
  out.s.clear();
  out.v.clear();
  out.period = 0.0;
  if (const auto* vp = dynamic_cast<const VelocityProfile*>(form.base)) {
    out.type = ProfileSpec::Type::Trapezoidal;
    out.vmax = vp->vmax();
    out.accel = vp->accel();
    out.start_delay = vp->start_time() + form.delay;
    return out;
  }
  if (const auto* st = dynamic_cast<const ServoTiming*>(form.base)) {
    out.type = ProfileSpec::Type::Servo;
    out.period = st->period();
    out.s = st->positions();
    out.v = st->velocities();
    out.start_delay = form.delay;
    return out;
  }
  return std::nullopt;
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
