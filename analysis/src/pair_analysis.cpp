// SPDX-License-Identifier: MIT
#include <collmap/analysis/pair_analysis.hpp>

#include "motion_oracle_internal.hpp"

#include <collmap/analysis/coordination.hpp>
#include <collmap/analysis/disc_collision_area.hpp>
#include <collmap/analysis/disc_region.hpp>
#include <collmap/analysis/general_region.hpp>
#include <collmap/analysis/time_delay.hpp>
#include <collmap/paths/translated_path.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace collmap::analysis {

namespace {

// The translation-plane collision area of a disc pair, with the high robot on high_timing, at
// the grid's samples (substeps = 1). With substeps > 1 it is a superset of the continuous-time
// area: centers every period / substeps, radius grown by how far the relative position can move
// in half a substep; a translation outside it is collision-free at every time.
DiscCollisionArea disc_collision_area(const Robot& high, const Robot& low, const Timing& high_timing,
                                      const TimeGrid& grid, int substeps = 1) {
  std::vector<Vec2> centers;
  const std::size_t n = (grid.size() - 1) * static_cast<std::size_t>(substeps) + 1;
  centers.reserve(n);
  const double h = grid.period() / substeps;
  const paths::Trajectory th(high.path, std::shared_ptr<const Timing>(&high_timing, [](const Timing*) {}),
                             high.heading);
  const paths::Trajectory tl = low.trajectory();
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * h;
    const Vec3 ph = th.position(t);
    const Vec3 pl = tl.position(t);
    const bool heights_meet =
        ph.z() - low.disc->height <= pl.z() && pl.z() <= ph.z() + high.disc->height;
    if (heights_meet || substeps > 1) centers.emplace_back(ph.x() - pl.x(), ph.y() - pl.y());
  }
  // Between two centers the relative position moves at most (v_H + v_L) h.
  const double grow =
      substeps > 1 ? 0.5 * h * (high_timing.max_speed() + low.profile->max_speed()) : 0.0;
  return DiscCollisionArea(std::move(centers), high.disc->radius + low.disc->radius + grow);
}

// ray_exit along each direction.
std::array<std::optional<double>, 4> exact_distances(const DiscCollisionArea& area,
                                                     const std::array<Vec2, 4>& directions,
                                                     double max_translation) {
  std::array<std::optional<double>, 4> out;
  for (std::size_t i = 0; i < 4; ++i) out[i] = area.ray_exit(directions[i], max_translation);
  return out;
}

}  // namespace

namespace {

std::string no_translation_reason(double max_translation) {
  std::ostringstream os;
  os << "no collision-free translation up to " << max_translation << " m";
  return os.str();
}

Vec3 lift(const Vec2& d) { return Vec3(d.x(), d.y(), 0.0); }

// Everything the analysis of one pair needs, built once.
class PairContext {
 public:
  PairContext(const Robot& high, const Robot& low, const std::vector<Obstacle>& obstacles_in,
              const TimeGrid& grid_in, const AnalysisOptions& options_in)
      : h(high),
        l(low),
        obstacles(obstacles_in),
        grid(grid_in),
        options(options_in),
        th(high.trajectory()),
        tl(low.trajectory()),
        discs(high.disc && low.disc && low.path->linear_vertices().size() >= 2),
        high_speed(high.motion_timing()->max_speed() *
                   point_speed_per_length(*high.path, high.heading, high.body)),
        low_kappa(point_speed_per_length(*low.path, low.heading, low.body)) {}

  // Time-invariant intervals of a low path from the obstacles.
  IntervalSet obstacle_intervals(const paths::Path& low_path, RegionStats* stats) const {
    IntervalSet out;
    for (const Obstacle& o : obstacles) {
      out.add(static_overlap(o.body, o.placement, PathBody{&low_path, l.heading, &l.body},
                             options.region, stats));
    }
    return out;
  }

  CollisionRegion region(const paths::Path& low_path, RegionStats* stats) const {
    const IntervalSet fixed = obstacle_intervals(low_path, stats);
    if (discs) {
      CollisionRegion r = build_disc_region(th, *h.disc, low_path, *l.disc, grid);
      if (fixed.empty()) return r;
      std::vector<IntervalSet> samples = r.samples();
      for (IntervalSet& s : samples) s.add(fixed);
      return CollisionRegion(grid, low_path.length(), std::move(samples));
    }
    return build_general_region(th, h.body, PathBody{&low_path, l.heading, &l.body}, grid,
                                options.region, stats, fixed);
  }

  // Continuous-time check of the low trajectory against the high one and the obstacles.
  Certificate certify(const paths::Trajectory& low) const {
    const double dt = grid.period();
    const double tol = options.certificate_tolerance;
    if (discs && obstacles.empty()) return certify_discs(th, *h.disc, low, *l.disc, dt, tol);
    shapes::ProximityQuery pair(h.body, l.body);
    std::vector<shapes::ProximityQuery> fixed;
    for (const Obstacle& o : obstacles) fixed.emplace_back(o.body, l.body);
    const double t1 = std::max(th.timing()->arrival_time(), low.timing()->arrival_time());
    const double lipschitz = high_speed + low.timing()->max_speed() * low_kappa;
    auto place = [](const paths::Trajectory& tr, double t) {
      const paths::Pose p = tr.pose(t);
      return shapes::placement(p.position, p.yaw);
    };
    return certify_clearance(
        [&](double t) {
          const shapes::Placement pl = place(low, t);
          double c = discs ? disc_clearance(th.position(t), *h.disc, low.position(t), *l.disc)
                           : pair.clearance_bound(place(th, t), pl);
          for (std::size_t i = 0; i < fixed.size(); ++i) {
            c = std::min(c, fixed[i].clearance_bound(obstacles[i].placement, pl));
          }
          return c;
        },
        lipschitz, 0.0, t1, dt, discs ? tol : options.query_certificate_tolerance,
        discs ? 2'000'000L : options.query_certificate_evaluations, discs ? -1e300 : 0.0);
  }

  paths::Trajectory moved(const Vec2& d) const { return tl.with_path(paths::translate(l.path, lift(d))); }

  const Robot& h;
  const Robot& l;
  const std::vector<Obstacle>& obstacles;
  const TimeGrid& grid;
  const AnalysisOptions& options;
  const paths::Trajectory th, tl;
  const bool discs;
  const double high_speed, low_kappa;
};

// A distance along dir from `from` on that the certificate proves free: from + 0, 1, 2, 4 ...
// 32 mm.
std::optional<double> certified_along(const PairContext& c, const Vec2& dir, double from) {
  for (int i = 0; i <= 6; ++i) {
    const double d = from + (i == 0 ? 0.0 : 1e-3 * std::pow(2.0, i - 1));
    if (d > c.options.max_translation) break;
    if (c.certify(c.moved(d * dir)).certified) return d;
  }
  return std::nullopt;
}

}  // namespace

PairAnalysis analyze_pair(const std::vector<Robot>& robots, const std::vector<Obstacle>& obstacles,
                          std::size_t high, std::size_t low, const TimeGrid& grid,
                          const AnalysisOptions& options) {
  const PairContext c(robots.at(high), robots.at(low), obstacles, grid, options);
  const Robot& l = c.l;

  RegionStats stats;
  PairAnalysis out{high,        low, c.h.name, l.name, c.region(*l.path, &stats), {}, false,
                   std::nullopt, {},  {},       std::nullopt, {}, {}, {}, c.discs, {}, {}};
  out.region_stats = stats;
  out.tlvstc = tlvstc(*l.motion_timing(), grid);
  out.collides = collides(out.region, *l.motion_timing());
  out.box = collision_box(out.region);
  out.certificate = c.certify(c.tl);

  const CollisionBox box_or_start =
      out.box ? *out.box : CollisionBox{0.0, 0.0, 0.0, l.path->length()};
  const std::array<Vec2, 4> directions = translation_directions(c.th, *l.path, box_or_start);
  for (std::size_t i = 0; i < 4; ++i) {
    out.translations[i].which = kTranslationCases[i];
    out.translations[i].direction = directions[i];
  }

  if (!out.collides) {
    out.delay.minimal = 0.0;
    out.delay.arrival_time = l.motion_timing()->arrival_time();
    out.delay.certificate = out.certificate;
    out.speed_reduction = reduce_speed(out.region, *l.profile, nullptr);
    out.speed_reduction_certificate = out.certificate;
    for (auto& t : out.translations) {
      t.exact_distance = 0.0;
      t.certificate = out.certificate;
      if (out.certificate.certified) t.certified_distance = 0.0;
    }
    out.optimal.found = true;
    out.optimal.certificate = out.certificate;
    if (out.certificate.certified) out.optimal.certified_vector = Vec2::Zero();
    return out;
  }

  // Time delay.
  out.delay.paper = paper_delay(*out.box, *l.profile);
  const MinimalDelay md = minimal_delay(out.region, *l.profile, options.max_delay);
  std::shared_ptr<const VelocityProfile> delayed;
  if (md.delay) {
    delayed = std::make_shared<VelocityProfile>(l.profile->delayed(*md.delay));
    out.delay.minimal = md.delay;
    out.delay.arrival_time = delayed->arrival_time();
    out.delay.certificate = c.certify(c.tl.with_timing(delayed));
  } else {
    out.delay.reason = md.reason;
  }

  // Speed reduction.
  out.speed_reduction = reduce_speed(out.region, *l.profile, delayed.get());
  if (out.speed_reduction.found) {
    out.speed_reduction_certificate = c.certify(c.tl.with_timing(out.speed_reduction.timing));
  }

  // Translations.
  const std::array<double, 4> paper =
      c.h.timing ? paper_distances(*out.box, *c.h.timing, *l.profile)
                 : paper_distances(*out.box, *c.h.profile, *l.profile);
  for (std::size_t i = 0; i < 4; ++i) out.translations[i].paper_distance = paper[i];
  if (c.discs && obstacles.empty()) {
    // Exact, from the union of discs in the translation plane.
    const Timing& high_timing = *c.h.motion_timing();
    const DiscCollisionArea area = disc_collision_area(c.h, l, high_timing, grid);
    const DiscCollisionArea continuous =
        disc_collision_area(c.h, l, high_timing, grid, options.certified_substeps);
    const auto exact = exact_distances(area, directions, options.max_translation);
    for (std::size_t i = 0; i < 4; ++i) {
      TranslationAvoidance& t = out.translations[i];
      t.exact_distance = exact[i];
      if (!exact[i]) {
        t.reason = no_translation_reason(options.max_translation);
        continue;
      }
      t.certificate = c.certify(c.moved(*exact[i] * directions[i]));
      const auto safe = continuous.ray_exit(directions[i], options.max_translation);
      if (safe && c.certify(c.moved(*safe * directions[i])).certified) t.certified_distance = safe;
    }
    const Vec2 best = area.nearest_free();
    if (best.norm() <= options.max_translation) {
      out.optimal.found = true;
      out.optimal.vector = best;
      out.optimal.distance = best.norm();
      out.optimal.certificate = c.certify(c.moved(best));
      // Certified: the optimal direction, pushed out of the continuous-time area's superset.
      const Vec2 dir = best.norm() > 0.0 ? Vec2(best.normalized()) : Vec2(1.0, 0.0);
      const auto safe = continuous.ray_exit(dir, options.max_translation);
      if (safe && c.certify(c.moved(*safe * dir)).certified) out.optimal.certified_vector = *safe * dir;
    } else {
      out.optimal.reason = no_translation_reason(options.max_translation);
    }
    return out;
  }

  // Any shapes: searches along rays with direct queries at the samples.
  const Surroundings around{{&c.h}, &obstacles, std::nullopt};
  internal::MotionOracle oracle(l, around, grid, l.motion_timing());
  const double step = options.translation_step;
  for (std::size_t i = 0; i < 4; ++i) {
    TranslationAvoidance& t = out.translations[i];
    t.exact_distance = oracle.ray_exit(directions[i], options.max_translation, step);
    if (!t.exact_distance) {
      t.reason = no_translation_reason(options.max_translation);
      continue;
    }
    t.certificate = c.certify(c.moved(*t.exact_distance * directions[i]));
    t.certified_distance = t.certificate->certified
                               ? t.exact_distance
                               : certified_along(c, directions[i], *t.exact_distance);
  }
  const auto best = oracle.shortest_exit(options.max_translation, step);
  if (best) {
    const auto [dir, best_d] = *best;
    out.optimal.found = true;
    out.optimal.vector = best_d * dir;
    out.optimal.distance = best_d;
    out.optimal.certificate = c.certify(c.moved(out.optimal.vector));
    const auto safe = out.optimal.certificate->certified ? std::optional<double>(best_d)
                                                          : certified_along(c, dir, best_d);
    if (safe) out.optimal.certified_vector = *safe * dir;
  } else {
    out.optimal.reason = no_translation_reason(options.max_translation);
  }
  return out;
}

ScenarioAnalysis analyze_scenario(const Scenario& scenario, const AnalysisOptions& options) {
  const std::vector<Robot> robots = make_robots(scenario);
  const std::vector<Obstacle> obstacles = make_obstacles(scenario);
  const TimeGrid grid = scenario_grid(scenario, robots);
  AnalysisOptions opts = options;
  opts.region.tolerance = scenario.tolerance;
  ScenarioAnalysis out;
  out.servo_period = scenario.servo_period;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const Robot& r = robots[i];
    RobotSummary summary{r.name, r.path->length(), r.profile->duration(),
                         r.profile->arrival_time(), to_string(scenario.robots[i].shape.type),
                         {}, r.body.footprint_hull(), {}};
    const std::vector<Vec3> vertices = r.path->linear_vertices();
    if (!vertices.empty()) {
      summary.path = vertices;
    } else {
      for (int j = 0; j <= 256; ++j) summary.path.push_back(r.path->point(j / 256.0));
    }
    const paths::Trajectory tr = r.trajectory();
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const double t = grid.time(k);
      const paths::Pose p = tr.pose(t);
      summary.trajectory.push_back({t, p.position.x(), p.position.y(), p.position.z(), p.yaw});
    }
    out.robots.push_back(std::move(summary));
  }
  for (const Obstacle& o : obstacles) {
    ObstacleSummary summary{o.name, {}};
    for (const Vec2& v : o.body.footprint_hull()) {
      const Vec3 w = o.placement * Vec3(v.x(), v.y(), 0.0);
      summary.footprint.emplace_back(w.x(), w.y());
    }
    out.obstacles.push_back(std::move(summary));
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    for (std::size_t j = i + 1; j < robots.size(); ++j) {
      const RobotSpec& low = scenario.robots[j];
      AnalysisOptions pair_options = opts;
      pair_options.max_delay = std::min(opts.max_delay, low.limits.max_delay);
      pair_options.max_translation = std::min(opts.max_translation, low.limits.max_translation);
      PairAnalysis p = analyze_pair(robots, obstacles, i, j, grid, pair_options);
      p.chosen = choose_avoidance(p, robots[j], low.policy, low.limits, scenario.workspace);
      out.pairs.push_back(std::move(p));
    }
  }
  return out;
}

}  // namespace collmap::analysis
