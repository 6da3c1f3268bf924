// SPDX-License-Identifier: MIT
#include <collmap/analysis/planning/space_time_checker.hpp>

#include <collmap/analysis/regions/general_region.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/piecewise_linear_timing.hpp>
#include <collmap/paths/polyline_path.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace collmap::analysis {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double xy_distance(const SpaceTimePoint& a, const SpaceTimePoint& b) {
  return std::hypot(b.x - a.x, b.y - a.y);
}

SpaceTimePoint lerp(const SpaceTimePoint& a, const SpaceTimePoint& b, double u) {
  return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.t + u * (b.t - a.t)};
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// space_time_trajectory

paths::Trajectory space_time_trajectory(const std::vector<SpaceTimePoint>& points,
                                        const paths::Heading& heading, double z) {
  if (points.size() < 2) {
    throw InvalidInput("space-time polyline: needs at least 2 points, got " +
                       std::to_string(points.size()));
  }
  std::vector<Vec3> vertices;
  std::vector<double> times, lengths;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const SpaceTimePoint& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.t)) {
      throw InvalidInput("space-time polyline: point " + std::to_string(i) + " is not finite");
    }
    const Vec3 v(p.x, p.y, z);
    if (i > 0) {
      const SpaceTimePoint& q = points[i - 1];
      if (p.t < q.t) {
        std::ostringstream os;
        os << "space-time polyline: point " << i << " goes back in time (t = " << p.t
           << " s after " << q.t << " s)";
        throw InvalidInput(os.str());
      }
      const bool moved = v != vertices.back();
      if (p.t == q.t) {
        if (moved) {
          std::ostringstream os;
          os << "space-time polyline: point " << i << " moves in zero time (t = " << p.t << " s)";
          throw InvalidInput(os.str());
        }
        continue;  // a duplicate
      }
      // Same arithmetic as PolylinePath's cumulative lengths, so that the lengths agree.
      lengths.push_back(lengths.back() + (moved ? (v - vertices.back()).norm() : 0.0));
      times.push_back(p.t);
      if (moved) vertices.push_back(v);
    } else {
      vertices.push_back(v);
      times.push_back(p.t);
      lengths.push_back(0.0);
    }
  }
  if (vertices.size() < 2) {
    throw InvalidInput("space-time polyline: all points are at the same position (zero length)");
  }
  auto path = std::make_shared<paths::PolylinePath>(vertices);
  auto timing = std::make_shared<PiecewiseLinearTiming>(std::move(times), std::move(lengths));
  return paths::Trajectory(std::move(path), std::move(timing), heading);
}

// ---------------------------------------------------------------------------------------------
// SpaceTimeChecker

struct SpaceTimeChecker::State {
  struct High {
    const Robot* robot = nullptr;
    paths::Trajectory trajectory;
    double speed = 0.0;  // bound of how fast its points move, m/s
    std::optional<shapes::ProximityQuery> query;  // null for disc pairs
  };
  struct Fixed {
    const Obstacle* obstacle = nullptr;
    shapes::ProximityQuery query;
  };

  std::optional<WorkspaceSpec> workspace;
  shapes::Body body;                 // the body checked (the robot's, or its swept cylinder)
  std::optional<shapes::Disc> disc;  // the checked body as a disc, when it is one
  double z = 0.0;                    // frame height of the checked body, m
  double yaw = 0.0;                  // rad
  std::vector<Vec2> hull;            // footprint of the checked body in its frame
  std::vector<High> highs;
  std::vector<Fixed> fixed;
  double vmax = 0.0, margin = 0.0, horizon = 0.0, high_speed = 0.0;
  long motion_checks = 0, evaluations = 0;

  explicit State(shapes::Body b) : body(std::move(b)) {}

  shapes::Placement low_placement(double x, double y) const {
    return shapes::placement(Vec3(x, y, z), yaw);
  }

  bool inside(double x, double y) const {
    if (!workspace) return true;
    const double c = std::cos(yaw), s = std::sin(yaw);
    for (const Vec2& v : hull) {
      const double wx = x + c * v.x() - s * v.y(), wy = y + s * v.x() + c * v.y();
      if (wx < workspace->min.x() || wy < workspace->min.y() || wx > workspace->max.x() ||
          wy > workspace->max.y()) {
        return false;
      }
    }
    return true;
  }

  double high_clearance(High& h, double x, double y, double t) {
    ++evaluations;
    if (!h.query) {
      return disc_clearance(h.trajectory.position(t), *h.robot->disc, Vec3(x, y, z), *disc);
    }
    const paths::Pose p = h.trajectory.pose(t);
    return h.query->clearance_bound(shapes::placement(p.position, p.yaw), low_placement(x, y));
  }

  double fixed_clearance(Fixed& f, double x, double y) {
    ++evaluations;
    return f.query.clearance_bound(f.obstacle->placement, low_placement(x, y));
  }
};

SpaceTimeChecker::SpaceTimeChecker(const Robot& low, const Surroundings& around,
                                   const SpaceTimeCheckOptions& options) {
  if (!low.profile) throw InvalidInput("space-time checker: robot " + low.name + " has no profile");
  const double vmax = options.vmax > 0.0 ? options.vmax : low.profile->vmax();
  if (!(vmax > 0.0) || !std::isfinite(vmax)) {
    throw InvalidInput("space-time checker: vmax must be a finite number > 0");
  }
  if (!(options.margin >= 0.0) || !std::isfinite(options.margin)) {
    throw InvalidInput("space-time checker: margin must be a finite number >= 0");
  }
  const double z0 = low.path->start().z();
  if (low.heading.along_tangent && !low.disc) {
    // The yaw of a space-time state is unknown: check the upright cylinder about z that holds
    // the body at every yaw.
    const shapes::Bounds b = low.body.local_bounds();
    ShapeSpec spec;
    spec.type = ShapeSpec::Type::Disc;
    spec.radius = std::max(low.body.radius_about_z(), 1e-6);
    spec.height = std::max(b.max.z() - b.min.z(), 1e-6);
    state_ = std::make_unique<State>(shapes::Body::from_spec(spec).padded(low.body.padding()));
    state_->disc = shapes::padded(shapes::Disc{spec.radius, spec.height, 0.0}, low.body.padding());
    state_->z = z0 + b.min.z();
  } else {
    state_ = std::make_unique<State>(low.body);
    state_->disc = low.disc;
    state_->z = z0;
    state_->yaw = low.heading.along_tangent ? 0.0 : low.heading.yaw;
  }
  State& st = *state_;
  st.workspace = around.workspace;
  st.hull = st.body.footprint_hull();
  st.vmax = vmax;
  st.margin = options.margin;
  for (const Robot* h : around.higher) {
    paths::Trajectory trajectory = h->trajectory();
    const double speed =
        trajectory.timing()->max_speed() * point_speed_per_length(*h->path, h->heading, h->body);
    st.horizon = std::max(st.horizon, trajectory.timing()->arrival_time());
    st.high_speed = std::max(st.high_speed, speed);
    st.highs.push_back(State::High{h, std::move(trajectory), speed, std::nullopt});
    if (!(h->disc && st.disc)) st.highs.back().query.emplace(h->body, st.body);
  }
  if (around.obstacles != nullptr) {
    for (const Obstacle& o : *around.obstacles) {
      st.fixed.push_back(State::Fixed{&o, shapes::ProximityQuery(o.body, st.body)});
    }
  }
}

SpaceTimeChecker::~SpaceTimeChecker() = default;
SpaceTimeChecker::SpaceTimeChecker(SpaceTimeChecker&&) noexcept = default;
SpaceTimeChecker& SpaceTimeChecker::operator=(SpaceTimeChecker&&) noexcept = default;

double SpaceTimeChecker::vmax() const { return state_->vmax; }
double SpaceTimeChecker::horizon() const { return state_->horizon; }
long SpaceTimeChecker::motion_checks() const { return state_->motion_checks; }
long SpaceTimeChecker::clearance_evaluations() const { return state_->evaluations; }

bool SpaceTimeChecker::state_valid(const SpaceTimePoint& p) {
  State& st = *state_;
  if (!st.inside(p.x, p.y)) return false;
  const shapes::Placement low = st.low_placement(p.x, p.y);
  for (State::High& h : st.highs) {
    ++st.evaluations;
    if (!h.query) {
      if (disc_clearance(h.trajectory.position(p.t), *h.robot->disc, Vec3(p.x, p.y, st.z),
                         *st.disc) <= 0.0) {
        return false;
      }
      continue;
    }
    const paths::Pose q = h.trajectory.pose(p.t);
    if (h.query->overlaps(shapes::placement(q.position, q.yaw), low)) return false;
  }
  for (State::Fixed& f : st.fixed) {
    ++st.evaluations;
    if (f.query.overlaps(f.obstacle->placement, low)) return false;
  }
  return true;
}

double SpaceTimeChecker::clearance(const SpaceTimePoint& p) {
  State& st = *state_;
  double c = kInf;
  for (State::High& h : st.highs) c = std::min(c, st.high_clearance(h, p.x, p.y, p.t));
  for (State::Fixed& f : st.fixed) c = std::min(c, st.fixed_clearance(f, p.x, p.y));
  return c;
}

bool SpaceTimeChecker::motion_valid(const SpaceTimePoint& a, const SpaceTimePoint& b) {
  double fraction = 0.0;
  return motion_valid(a, b, fraction);
}

bool SpaceTimeChecker::motion_valid(const SpaceTimePoint& a, const SpaceTimePoint& b,
                                    double& last_valid_fraction) {
  State& st = *state_;
  ++st.motion_checks;
  last_valid_fraction = 0.0;
  const double dt = b.t - a.t;
  if (!(dt > 0.0)) return false;
  const double d = xy_distance(a, b);
  if (d > st.vmax * dt * (1.0 + 1e-9)) return false;
  // The footprint translates: it stays inside the (convex) workspace when both ends are.
  if (!st.inside(b.x, b.y)) return false;
  const double v = d / dt;
  const double fastest = v + st.high_speed;
  // Conservative advancement: a clearance c at time tau proves clearance >= margin until
  // tau + (c - margin) / (v + v_i) for each body i; steps are at least margin / (2 fastest),
  // over which no clearance drops more than margin / 2.
  const double floor_step = fastest > 0.0 ? 0.5 * st.margin / fastest : kInf;
  double tau = a.t;
  while (true) {
    const SpaceTimePoint p = lerp(a, b, std::min(1.0, (tau - a.t) / dt));
    double step = kInf;
    for (State::High& h : st.highs) {
      const double c = st.high_clearance(h, p.x, p.y, p.t);
      if (c <= st.margin) return false;
      const double rate = v + (p.t < st.horizon ? h.speed : 0.0);
      if (rate > 0.0) step = std::min(step, (c - st.margin) / rate);
    }
    for (State::Fixed& f : st.fixed) {
      const double c = st.fixed_clearance(f, p.x, p.y);
      if (c <= st.margin) return false;
      if (v > 0.0) step = std::min(step, (c - st.margin) / v);
    }
    last_valid_fraction = std::min(1.0, (tau - a.t) / dt);
    if (tau >= b.t) break;
    tau = std::min(b.t, tau + std::max(step, floor_step));
  }
  // b itself must be a valid state (the advancement proved its clearance above the margin).
  last_valid_fraction = 1.0;
  return true;
}

double SpaceTimeChecker::rest_free_from(double x, double y, double period) {
  State& st = *state_;
  if (!(period > 0.0)) throw InvalidInput("space-time checker: period must be > 0");
  for (State::Fixed& f : st.fixed) {
    if (st.fixed_clearance(f, x, y) <= st.margin) return kInf;
  }
  if (st.highs.empty()) return 0.0;
  const double end = st.horizon;
  for (State::High& h : st.highs) {
    if (st.high_clearance(h, x, y, end) <= st.margin) return kInf;
  }
  const double fine = period / 8.0;
  const double floor_step = st.high_speed > 0.0 ? 0.5 * st.margin / st.high_speed : kInf;
  double last_bad = -1.0;
  double tau = 0.0;
  while (tau < end) {
    double step = kInf;
    bool bad = false;
    for (State::High& h : st.highs) {
      const double c = st.high_clearance(h, x, y, tau);
      if (c <= st.margin) {
        bad = true;
        break;
      }
      if (h.speed > 0.0) step = std::min(step, (c - st.margin) / h.speed);
    }
    if (bad) {
      last_bad = tau;
      step = fine;
    }
    tau += std::max(step, std::min(fine, floor_step));
  }
  return last_bad < 0.0 ? 0.0 : std::min(end, last_bad + fine);
}

}  // namespace collmap::analysis
