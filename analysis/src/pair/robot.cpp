// SPDX-License-Identifier: MIT
#include <collmap/analysis/pair/robot.hpp>

#include <collmap/analysis/pair/work_budget.hpp>
#include <collmap/analysis/regions/general_region.hpp>
#include <collmap/core/delayed_timing.hpp>
#include <collmap/core/servo_timing.hpp>
#include <collmap/paths/path_factory.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>

namespace collmap::analysis {
namespace {

/// Refuses a robot whose footprint at its start leaves the workspace: no method could keep it
/// inside.
void check_start_inside(const RobotSpec& spec, const Robot& r, const WorkspaceSpec& workspace) {
  const shapes::Placement start = placement_at(*r.path, r.heading, 0.0);
  for (const Vec2& v : r.body.footprint_hull()) {
    const Vec3 w = start * Vec3(v.x(), v.y(), 0.0);
    if (w.x() < workspace.min.x() || w.y() < workspace.min.y() || w.x() > workspace.max.x() ||
        w.y() > workspace.max.y()) {
      std::ostringstream os;
      os << r.name << " starts outside the workspace [" << workspace.min.x() << ", "
         << workspace.min.y() << "] - [" << workspace.max.x() << ", " << workspace.max.y()
         << "]: its footprint reaches (" << w.x() << ", " << w.y() << ") m";
      SourceRef where = spec.path.where;
      where.key += ".points[0]";
      if (spec.path.type == PathSpec::Type::Arc) where = spec.path.where;
      throw_invalid(where, os.str());
    }
  }
}

/// Builds the bodies of a list of shapes: meshes of the same file, scale, frame and model are
/// loaded once and shared (a Body is immutable and shares its model), and the triangles of the
/// distinct meshes together are held to `limit` (what is loaded stays below it, plus one mesh).
class BodyBuilder {
 public:
  BodyBuilder(const char* what, double limit) : what_(what), limit_(limit) {}

  shapes::Body build(const ShapeSpec& spec) {
    if (spec.type != ShapeSpec::Type::Mesh) return shapes::Body::from_spec(spec);
    std::ostringstream key;
    key.precision(17);
    key << spec.file << '\n' << spec.scale << ' ' << spec.offset.transpose() << ' '
        << spec.rpy_deg.transpose() << ' ' << spec.convex_hull_model;
    const auto found = meshes_.find(key.str());
    if (found != meshes_.end()) return found->second;
    shapes::Body body = shapes::Body::from_spec(spec);
    triangles_ += body.triangle_count();
    if (static_cast<double>(triangles_) > limit_) {
      std::ostringstream os;
      os << "with this mesh the " << what_ << "' meshes hold " << triangles_
         << " triangles; the limit for all of them together is " << limit_;
      throw_invalid(spec.where, os.str());
    }
    meshes_.emplace(key.str(), body);
    return body;
  }

 private:
  const char* what_;
  double limit_;
  std::map<std::string, shapes::Body> meshes_;
  std::size_t triangles_ = 0;
};

}  // namespace

std::vector<Robot> make_robots(const Scenario& scenario) {
  std::vector<Robot> robots;
  robots.reserve(scenario.robots.size());
  BodyBuilder bodies("robots", WorkBudget::kMaxRobotMeshTriangles);
  for (const RobotSpec& spec : scenario.robots) {
    Robot r{spec.name, std::nullopt, bodies.build(spec.shape), nullptr, nullptr, {}, nullptr};
    if (spec.shape.type == ShapeSpec::Type::Disc) r.disc = shapes::make_disc(spec.shape);
    r.path = paths::make_path(spec.path);
    if (!(r.path->length() <= WorkBudget::kMaxPathLength)) {
      std::ostringstream os;
      os << "the path is " << r.path->length() << " m long; the limit is "
         << WorkBudget::kMaxPathLength << " m";
      throw_invalid(spec.path.where, os.str());
    }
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
    if (scenario.workspace) check_start_inside(spec, r, *scenario.workspace);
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
  BodyBuilder bodies("obstacles", WorkBudget::kMaxObstacleMeshTriangles);
  for (const ObstacleSpec& spec : scenario.obstacles) {
    out.push_back(Obstacle{spec.name, bodies.build(spec.shape),
                           shapes::placement(spec.position, spec.yaw_deg * M_PI / 180.0)});
  }
  return out;
}

World make_world(const Scenario& scenario) {
  World world;
  world.robots = make_robots(scenario);
  world.obstacles = make_obstacles(scenario);
  return world;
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
