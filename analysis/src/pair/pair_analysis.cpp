// SPDX-License-Identifier: MIT
#include <collmap/analysis/pair/pair_analysis.hpp>

#include "avoidance/convex_polygon_internal.hpp"
#include "pair/motion_oracle_internal.hpp"
#include "pair/reason_text_internal.hpp"

#include <collmap/analysis/avoidance/disc_collision_area.hpp>
#include <collmap/analysis/avoidance/time_delay.hpp>
#include <collmap/analysis/pair/work_budget.hpp>
#include <collmap/analysis/regions/disc_region.hpp>
#include <collmap/analysis/regions/general_region.hpp>
#include <collmap/core/delayed_timing.hpp>
#include <collmap/paths/translated_path.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include <algorithm>
#include <cmath>

namespace collmap::analysis {

namespace {

using RoundedPolygon = DiscCollisionArea::RoundedPolygon;

// A static obstacle as a disc robot sees it: an upright prism, its xy outline (a convex
// counter-clockwise polygon, or one point with a radius for cylinders) and its height range.
struct Prism {
  RoundedPolygon outline;  // radius 0 for polygons: the disc's radius is added where used
  double z0 = 0.0, z1 = 0.0;
};

// The obstacles as upright prisms, or nullopt when one is not one (turned out of the vertical,
// or a sphere, capsule or mesh): then the translations fall back to queries.
std::optional<std::vector<Prism>> upright_prisms(const std::vector<Obstacle>& obstacles) {
  std::vector<Prism> out;
  for (const Obstacle& o : obstacles) {
    const Eigen::Matrix3d r = o.placement.linear();
    if (std::abs(r(2, 2) - 1.0) > 1e-12 || std::abs(r(0, 2)) > 1e-12 || std::abs(r(1, 2)) > 1e-12) {
      return std::nullopt;
    }
    const shapes::Bounds b = o.body.local_bounds();
    const Vec3 t = o.placement.translation();
    Prism p;
    p.z0 = t.z() + b.min.z();
    p.z1 = t.z() + b.max.z();
    switch (o.body.type()) {
      case ShapeSpec::Type::Box:
      case ShapeSpec::Type::Polygon:
        for (const Vec2& v : o.body.footprint_hull()) {
          const Vec3 w = o.placement * Vec3(v.x(), v.y(), 0.0);
          p.outline.vertices.emplace_back(w.x(), w.y());
        }
        break;
      case ShapeSpec::Type::Disc:
      case ShapeSpec::Type::Cylinder:
        p.outline.vertices.emplace_back(t.x(), t.y());
        p.outline.radius = b.max.x();
        break;
      default:
        return std::nullopt;
    }
    out.push_back(std::move(p));
  }
  return out;
}

// Whether a disc standing at height z meets the prism's height range (touching counts).
bool heights_meet(const Prism& p, double z, const shapes::Disc& disc) {
  return p.z0 <= z + disc.height && z <= p.z1;
}

// The largest number of rounded polygons the closed form takes (obstacles x path segments);
// beyond it the translations use queries.
constexpr std::size_t kMaxPieces = 4096;

// The obstacles' part of a disc's translation-plane collision area along a planar polyline path:
// per obstacle whose heights meet and per path segment [a, b], hull(Q - a, Q - b) grown by the
// radii. nullopt when the path is not planar or the pieces would be too many.
std::optional<std::vector<RoundedPolygon>> obstacle_pieces(const std::vector<Prism>& prisms,
                                                           const paths::Path& low_path,
                                                           const shapes::Disc& disc) {
  std::vector<RoundedPolygon> out;
  if (prisms.empty()) return out;
  const std::vector<Vec3> v = low_path.linear_vertices();
  if (v.size() < 2) return std::nullopt;
  for (const Vec3& p : v) {
    if (std::abs(p.z() - v.front().z()) > 1e-12) return std::nullopt;
  }
  for (const Prism& q : prisms) {
    if (!heights_meet(q, v.front().z(), disc)) continue;
    for (std::size_t i = 1; i < v.size(); ++i) {
      std::vector<Vec2> pts;
      for (const Vec3* end : {&v[i - 1], &v[i]}) {
        for (const Vec2& c : q.outline.vertices) pts.emplace_back(c.x() - end->x(), c.y() - end->y());
      }
      out.push_back({internal::convex_hull(std::move(pts)), q.outline.radius + disc.radius});
      if (out.size() > kMaxPieces) return std::nullopt;
    }
  }
  return out;
}

// The translation-plane collision area of a disc pair, with the high robot on high_timing, at
// the grid's samples (substeps = 1). With substeps > 1 it is a superset of the continuous-time
// area: centers every period / substeps, radius grown by how far the relative position can move
// in half a substep; a translation outside it is collision-free at every time.
DiscCollisionArea disc_collision_area(const Robot& high, const Robot& low, const Timing& high_timing,
                                      const TimeGrid& grid, std::vector<RoundedPolygon> pieces,
                                      int substeps = 1, const Vec2* near_line = nullptr) {
  std::vector<Vec2> centers;
  const double h = grid.period() / substeps;
  const paths::Trajectory th(high.path, std::shared_ptr<const Timing>(&high_timing, [](const Timing*) {}),
                             high.heading);
  const paths::Trajectory tl = low.trajectory();
  // Between two centers the relative position moves at most (v_H + v_L) h.
  const double speed = high_timing.max_speed() + low.motion_timing()->max_speed();
  const double grow = substeps > 1 ? 0.5 * h * speed : 0.0;
  const double radius = high.disc->radius + low.disc->radius + grow;
  auto center_at = [&](double t, bool any_height) -> std::optional<Vec2> {
    const Vec3 ph = th.position(t);
    const Vec3 pl = tl.position(t);
    const bool heights_meet =
        ph.z() - low.disc->height <= pl.z() && pl.z() <= ph.z() + high.disc->height;
    if (!heights_meet && !any_height) return std::nullopt;
    return Vec2(ph.x() - pl.x(), ph.y() - pl.y());
  };
  if (near_line != nullptr && substeps > 1) {
    // Only the discs that can meet the line through the origin along *near_line (all a ray exit
    // along it sees): the sub-samples of a period lie within half a period's relative motion of
    // one of its ends.
    std::vector<Vec2> coarse;
    coarse.reserve(grid.size());
    for (std::size_t k = 0; k < grid.size(); ++k) coarse.push_back(*center_at(grid.time(k), true));
    const double keep = radius + 0.5 * grid.period() * speed;
    auto near = [&](const Vec2& c) {
      return std::abs(near_line->x() * c.y() - near_line->y() * c.x()) <= keep;
    };
    for (std::size_t k = 0; k + 1 < coarse.size(); ++k) {
      if (!near(coarse[k]) && !near(coarse[k + 1])) continue;
      centers.push_back(coarse[k]);
      for (int m = 1; m < substeps; ++m) {
        centers.push_back(*center_at(static_cast<double>(k * static_cast<std::size_t>(substeps) + static_cast<std::size_t>(m)) * h, true));
      }
      centers.push_back(coarse[k + 1]);
    }
    if (coarse.size() == 1 && near(coarse[0])) centers.push_back(coarse[0]);
    return DiscCollisionArea(std::move(centers), radius, std::move(pieces));
  }
  const std::size_t n = (grid.size() - 1) * static_cast<std::size_t>(substeps) + 1;
  centers.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (const auto c = center_at(static_cast<double>(k) * h, substeps > 1)) centers.push_back(*c);
  }
  return DiscCollisionArea(std::move(centers), radius, std::move(pieces));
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
  return "no collision-free translation up to " + internal::reason_number(max_translation) + " m";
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
        low_kappa(point_speed_per_length(*low.path, low.heading, low.body)) {
    if (discs) {
      prisms = upright_prisms(obstacles);
      if (prisms) pieces = obstacle_pieces(*prisms, *low.path, *low.disc);
    }
  }

  // The translations come from the disc closed form (discs, and obstacles it takes).
  bool closed_form_translations() const { return discs && pieces.has_value(); }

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

  // Continuous-time check of the low trajectory against the high one and the obstacles;
  // look_first: where a nearby trajectory touched (see certify_clearance), for FCL queries.
  Certificate certify(const paths::Trajectory& low,
                      std::optional<double> look_first = std::nullopt) const {
    const double dt = grid.period();
    const double tol = options.certificate_tolerance;
    if (discs && obstacles.empty()) return certify_discs(th, *h.disc, low, *l.disc, dt, tol);
    const double t1 = std::max(th.timing()->arrival_time(), low.timing()->arrival_time());
    const double lipschitz = high_speed + low.timing()->max_speed() * low_kappa;
    if (discs && prisms) {
      // Closed-form clearances: an upright prism's gap to a disc whose heights meet it is the xy
      // gap of the outlines; one whose heights do not meet it is not in the way (translations
      // keep the height).
      struct Near {
        RoundedPolygon outline;  // grown by the low disc's radius
        Vec2 center;             // of a circle around the outline's vertices
        double reach;            // its radius plus the outline's
      };
      std::vector<Near> near;
      const double z = low.position(0.0).z();
      bool planar = true;
      for (const Vec3& p : low.path()->linear_vertices()) planar = planar && std::abs(p.z() - z) <= 1e-12;
      for (const Prism& q : *prisms) {
        if (planar && !heights_meet(q, z, *l.disc)) continue;
        Near n{{q.outline.vertices, q.outline.radius + l.disc->radius}, Vec2::Zero(), 0.0};
        for (const Vec2& v : q.outline.vertices) n.center += v;
        n.center /= static_cast<double>(q.outline.vertices.size());
        for (const Vec2& v : q.outline.vertices) n.reach = std::max(n.reach, (v - n.center).norm());
        n.reach += n.outline.radius;
        near.push_back(std::move(n));
      }
      return certify_clearance(
          [&](double t) {
            const Vec3 pl = low.position(t);
            const Vec2 xy(pl.x(), pl.y());
            double c = disc_clearance(th.position(t), *h.disc, pl, *l.disc);
            for (const Near& q : near) {
              // The gap is at least the distance to the bounding circle: skip the far ones.
              if ((xy - q.center).norm() - q.reach >= c) continue;
              c = std::min(c, DiscCollisionArea::gap(xy, q.outline));
            }
            return c;
          },
          lipschitz, 0.0, t1, dt, tol, 2'000'000L, -1e300);
    }
    shapes::ProximityQuery pair(h.body, l.body);
    std::vector<shapes::ProximityQuery> fixed;
    for (const Obstacle& o : obstacles) fixed.emplace_back(o.body, l.body);
    auto place = [](const paths::Trajectory& tr, double t) {
      const paths::Pose p = tr.pose(t);
      return shapes::placement(p.position, p.yaw);
    };
    // motions: {high, low}; turns on the spot of non-disc bodies are certified over the yaw.
    return certify_motions(
        [&](const std::vector<paths::Trajectory>& m, double t) {
          const shapes::Placement pl = place(m[1], t);
          double c = discs ? disc_clearance(m[0].position(t), *h.disc, m[1].position(t), *l.disc)
                           : pair.clearance_bound(place(m[0], t), pl);
          for (std::size_t i = 0; i < fixed.size(); ++i) {
            c = std::min(c, fixed[i].clearance_bound(obstacles[i].placement, pl));
          }
          return c;
        },
        {th, low}, {h.disc ? 0.0 : h.body.radius_about_z(), l.disc ? 0.0 : l.body.radius_about_z()},
        lipschitz, 0.0, t1, dt, discs ? tol : options.query_certificate_tolerance,
        discs ? 2'000'000L : options.query_certificate_evaluations, discs ? -1e300 : 0.0,
        discs ? std::nullopt : look_first);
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
  std::optional<std::vector<Prism>> prisms;           // the obstacles, when all are upright prisms
  std::optional<std::vector<RoundedPolygon>> pieces;  // their part of the disc collision area
};

// A distance along dir beyond `from` (whose certificate failed already, touching at time
// `touched_at`) that the certificate proves free: from + 1, 2, 4 ... 32 mm. Each try looks first
// where the last one touched: a push that still touches there fails at once.
std::optional<double> certified_beyond(const PairContext& c, const Vec2& dir, double from,
                                       double touched_at) {
  const std::vector<double> pushes = internal::certification_pushes(from, c.options.max_translation);
  for (std::size_t i = 1; i < pushes.size(); ++i) {
    const Certificate k = c.certify(c.moved(pushes[i] * dir), touched_at);
    if (k.certified) return pushes[i];
    touched_at = k.at_time;
  }
  return std::nullopt;
}

// The optimal translation from the disc closed form: the nearest point of the complement of the
// area, certified in continuous time; certified_vector: its direction pushed out of the
// continuous-time superset.
template <class ContinuousExit>
OptimalTranslation closed_form_optimal(const PairContext& c, const DiscCollisionArea& area,
                                       ContinuousExit&& continuous_exit) {
  OptimalTranslation out;
  const Vec2 best = area.nearest_free();
  if (best.norm() > c.options.max_translation) {
    out.reason = no_translation_reason(c.options.max_translation);
    return out;
  }
  out.found = true;
  out.vector = best;
  out.distance = best.norm();
  out.certificate = c.certify(c.moved(best));
  const Vec2 dir = best.norm() > 0.0 ? Vec2(best.normalized()) : Vec2(1.0, 0.0);
  const std::optional<double> safe = continuous_exit(dir);
  if (safe && c.certify(c.moved(*safe * dir)).certified) out.certified_vector = *safe * dir;
  return out;
}

// The optimal translation of any shapes: a scan of ray exits with queries at the samples.
OptimalTranslation query_optimal(const PairContext& c, internal::MotionOracle& oracle) {
  OptimalTranslation out;
  const auto best = oracle.shortest_exit(c.options.max_translation, c.options.translation_step);
  if (!best) {
    out.reason = no_translation_reason(c.options.max_translation);
    return out;
  }
  const auto [dir, best_d] = *best;
  out.found = true;
  out.vector = best_d * dir;
  out.distance = best_d;
  out.certificate = c.certify(c.moved(out.vector));
  const auto safe = out.certificate->certified
                        ? std::optional<double>(best_d)
                        : certified_beyond(c, dir, best_d, out.certificate->at_time);
  if (safe) out.certified_vector = *safe * dir;
  return out;
}

// The optimal translation when the pair does not collide: none needed.
OptimalTranslation no_translation_needed(const Certificate& original) {
  OptimalTranslation out;
  out.found = true;
  out.certificate = original;
  if (original.certified) out.certified_vector = Vec2::Zero();
  return out;
}

}  // namespace

PairAnalysis analyze_pair(const std::vector<Robot>& robots, const std::vector<Obstacle>& obstacles,
                          std::size_t high, std::size_t low, const TimeGrid& grid,
                          const AnalysisOptions& options) {
  const PairContext c(robots.at(high), robots.at(low), obstacles, grid, options);
  const Robot& l = c.l;
  // Every method starts from the low robot's own timing (trapezoidal or servo, delayed or not).
  const std::shared_ptr<const Timing> own = l.motion_timing();

  RegionStats stats;
  PairAnalysis out{high,        low, c.h.name, l.name, c.region(*l.path, &stats), {}, false,
                   std::nullopt, {},  {},       std::nullopt, {}, {}, {}, c.discs, {}, {}};
  out.region_stats = stats;
  out.tlvstc = tlvstc(*own, grid);
  out.collides = collides(out.region, *own);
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
    out.delay.arrival_time = own->arrival_time();
    out.delay.certificate = out.certificate;
    out.speed_reduction = reduce_speed(out.region, own, *l.profile, nullptr);
    out.speed_reduction_certificate = out.certificate;
    for (auto& t : out.translations) {
      t.exact_distance = 0.0;
      t.certificate = out.certificate;
      if (out.certificate.certified) t.certified_distance = 0.0;
    }
    out.optimal = no_translation_needed(out.certificate);
    return out;
  }

  // Time delay.
  out.delay.paper = paper_delay(*out.box, *own);
  const MinimalDelay md = minimal_delay(out.region, *own, options.max_delay);
  std::shared_ptr<const Timing> later;
  if (md.delay) {
    later = delayed(own, *md.delay);
    out.delay.minimal = md.delay;
    out.delay.arrival_time = later->arrival_time();
    out.delay.certificate = c.certify(c.tl.with_timing(later));
  } else {
    out.delay.reason = md.reason;
  }

  // Speed reduction.
  out.speed_reduction = reduce_speed(out.region, own, *l.profile, later);
  if (out.speed_reduction.found) {
    out.speed_reduction_certificate = c.certify(c.tl.with_timing(out.speed_reduction.timing));
  }

  // Translations.
  const Timing& high_own = *c.h.motion_timing();
  const auto* high_profile = dynamic_cast<const VelocityProfile*>(&high_own);
  const std::array<double, 4> paper = high_profile
                                          ? paper_distances(*out.box, *high_profile, *own)
                                          : paper_distances(*out.box, high_own, *own);
  for (std::size_t i = 0; i < 4; ++i) out.translations[i].paper_distance = paper[i];
  if (c.closed_form_translations()) {
    // Exact, from the union of discs (and the obstacles' rounded polygons) in the translation
    // plane.
    const Timing& high_timing = *c.h.motion_timing();
    const DiscCollisionArea area = disc_collision_area(c.h, l, high_timing, grid, *c.pieces);
    const DiscCollisionArea continuous =
        disc_collision_area(c.h, l, high_timing, grid, *c.pieces, options.certified_substeps);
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
    out.optimal = closed_form_optimal(c, area, [&](const Vec2& dir) {
      return continuous.ray_exit(dir, options.max_translation);
    });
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
                               : certified_beyond(c, directions[i], *t.exact_distance,
                                                  t.certificate->at_time);
  }
  out.optimal = query_optimal(c, oracle);
  return out;
}

OptimalTranslation optimal_translation(const std::vector<Robot>& robots,
                                       const std::vector<Obstacle>& obstacles, std::size_t high,
                                       std::size_t low, const TimeGrid& grid,
                                       const AnalysisOptions& options) {
  const PairContext c(robots.at(high), robots.at(low), obstacles, grid, options);
  if (c.closed_form_translations()) {
    const Timing& high_timing = *c.h.motion_timing();
    const DiscCollisionArea area = disc_collision_area(c.h, c.l, high_timing, grid, *c.pieces);
    if (!area.contains(Vec2::Zero())) return no_translation_needed(c.certify(c.tl));
    // The continuous-time superset only near the one line its ray exit needs.
    return closed_form_optimal(c, area, [&](const Vec2& dir) {
      return disc_collision_area(c.h, c.l, high_timing, grid, *c.pieces,
                                 options.certified_substeps, &dir)
          .ray_exit(dir, options.max_translation);
    });
  }
  const Surroundings around{{&c.h}, &obstacles, std::nullopt};
  internal::MotionOracle oracle(c.l, around, grid, c.l.motion_timing());
  if (!oracle.collides(Vec2::Zero())) return no_translation_needed(c.certify(c.tl));
  return query_optimal(c, oracle);
}

ScenarioAnalysis analyze_scenario(const Scenario& scenario, const AnalysisOptions& options) {
  return analyze_scenario(scenario, make_world(scenario), options);
}

ScenarioAnalysis analyze_scenario(const Scenario& scenario, const World& world,
                                  const AnalysisOptions& options) {
  const std::vector<Robot>& robots = world.robots;
  const std::vector<Obstacle>& obstacles = world.obstacles;
  check_analysis_work(scenario, robots, all_pairs(robots.size()));
  const TimeGrid grid = scenario_grid(scenario, robots);
  AnalysisOptions opts = options;
  opts.region.tolerance = scenario.tolerance;
  ScenarioAnalysis out;
  out.servo_period = scenario.servo_period;
  out.warnings = scenario_warnings(scenario, robots, obstacles);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const Robot& r = robots[i];
    const std::shared_ptr<const Timing> own = r.motion_timing();
    RobotSummary summary{r.name, r.path->length(), own->arrival_time() - own->start_time(),
                         own->arrival_time(), to_string(scenario.robots[i].shape.type),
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
