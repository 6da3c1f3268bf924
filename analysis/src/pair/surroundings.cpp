// SPDX-License-Identifier: MIT
#include <collmap/analysis/pair/surroundings.hpp>

#include <collmap/analysis/regions/disc_region.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace collmap::analysis {

namespace {

bool disc_pair(const Robot& high, const Robot& low, const paths::Path& low_path) {
  return high.disc && low.disc && low_path.linear_vertices().size() >= 2;
}

}  // namespace

CollisionRegion region_among(const Robot& low, const paths::Path& low_path,
                             const Surroundings& around, const TimeGrid& grid,
                             const AnalysisOptions& options, RegionStats* stats) {
  const PathBody body{&low_path, low.heading, &low.body};
  IntervalSet fixed;
  if (around.obstacles != nullptr) {
    for (const Obstacle& o : *around.obstacles) {
      fixed.add(static_overlap(o.body, o.placement, body, options.region, stats));
    }
  }
  std::vector<IntervalSet> samples(grid.size(), fixed);
  const std::vector<Vec3> vertices = low_path.linear_vertices();
  // xy box of the low path's vertices (discs: the closed form is only needed near it).
  Vec2 lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (const Vec3& v : vertices) {
    lo = lo.cwiseMin(Vec2(v.x(), v.y()));
    hi = hi.cwiseMax(Vec2(v.x(), v.y()));
  }
  for (const Robot* high : around.higher) {
    const paths::Trajectory th = high->trajectory();
    if (disc_pair(*high, low, low_path)) {
      const double reach = high->disc->radius + low.disc->radius;
      for (std::size_t k = 0; k < samples.size(); ++k) {
        const Vec3 p = th.position(grid.time(k));
        if (p.x() < lo.x() - reach || p.x() > hi.x() + reach || p.y() < lo.y() - reach ||
            p.y() > hi.y() + reach) {
          continue;
        }
        add_disc_overlap(p, *high->disc, vertices, low_path.length(), *low.disc, samples[k]);
      }
      continue;
    }
    const CollisionRegion r = build_general_region(th, high->body, body, grid, options.region, stats);
    for (std::size_t k = 0; k < samples.size() && k < r.size(); ++k) samples[k].add(r.at(k));
  }
  return CollisionRegion(grid, low_path.length(), std::move(samples));
}

Certificate certify_among(const Robot& low, const paths::Trajectory& motion,
                          const Surroundings& around, double period,
                          const AnalysisOptions& options, std::optional<double> look_first) {
  const bool no_obstacles = around.obstacles == nullptr || around.obstacles->empty();
  bool all_discs = no_obstacles && low.disc.has_value();
  double t1 = motion.timing()->arrival_time();
  double high_speed = 0.0;
  std::vector<paths::Trajectory> highs;
  std::vector<std::optional<shapes::ProximityQuery>> queries;
  for (const Robot* h : around.higher) {
    highs.push_back(h->trajectory());
    t1 = std::max(t1, highs.back().timing()->arrival_time());
    high_speed = std::max(high_speed, highs.back().timing()->max_speed() *
                                          point_speed_per_length(*h->path, h->heading, h->body));
    const bool discs = h->disc && low.disc;
    all_discs = all_discs && discs;
    if (discs) {
      queries.emplace_back(std::nullopt);
    } else {
      queries.emplace_back(std::in_place, h->body, low.body);
    }
  }
  std::vector<shapes::ProximityQuery> fixed;
  if (!no_obstacles) {
    for (const Obstacle& o : *around.obstacles) fixed.emplace_back(o.body, low.body);
  }
  const double lipschitz =
      high_speed + motion.timing()->max_speed() *
                       point_speed_per_length(*motion.path(), motion.heading(), low.body);
  auto place = [](const paths::Trajectory& tr, double t) {
    const paths::Pose p = tr.pose(t);
    return shapes::placement(p.position, p.yaw);
  };
  const double tolerance =
      all_discs ? options.certificate_tolerance : options.query_certificate_tolerance;
  const long budget = all_discs ? 2'000'000L : options.query_certificate_evaluations;
  // motions: the low robot's first, then the higher robots'; turns on the spot of non-disc
  // bodies are certified over the yaw.
  std::vector<paths::Trajectory> motions{motion};
  std::vector<double> turn_radius{low.disc ? 0.0 : low.body.radius_about_z()};
  for (std::size_t i = 0; i < highs.size(); ++i) {
    motions.push_back(highs[i]);
    turn_radius.push_back(around.higher[i]->disc ? 0.0 : around.higher[i]->body.radius_about_z());
  }
  // A disc pair's clearance is the distance of the two discs: it changes at most at the sum of
  // their speeds. Along the time (not over the yaw of a turn, where the motions passed differ
  // from `motions`), a disc pair whose last clearance, less that speed times the time since,
  // is still above the least clearance found at this time cannot be the least: it is skipped,
  // and the value is the same as with every pair evaluated.
  const bool any_query = !fixed.empty() ||
                         std::any_of(queries.begin(), queries.end(),
                                     [](const auto& q) { return q.has_value(); });
  const double low_speed =
      motion.timing()->max_speed() * point_speed_per_length(*motion.path(), motion.heading(), low.body);
  std::vector<double> pair_speed(highs.size());
  for (std::size_t i = 0; i < highs.size(); ++i) {
    pair_speed[i] = highs[i].timing()->max_speed() * point_speed_per_length(*around.higher[i]->path,
                                                                            around.higher[i]->heading,
                                                                            around.higher[i]->body) +
                    low_speed;
  }
  std::vector<double> last_t(highs.size(), 0.0);
  std::vector<double> last_c(highs.size(), -std::numeric_limits<double>::infinity());
  std::size_t nearest = 0;  // the pair that gave the least clearance last time
  return certify_motions(
      [&](const std::vector<paths::Trajectory>& m, double t) {
        const bool in_time = &m == &motions;
        const shapes::Placement pl = any_query ? place(m[0], t) : shapes::Placement::Identity();
        const Vec3 low_position = m[0].position(t);
        double c = std::numeric_limits<double>::infinity();
        const auto pair_clearance = [&](std::size_t i) {
          if (queries[i]) return queries[i]->clearance_bound(place(m[i + 1], t), pl);
          const double d = disc_clearance(m[i + 1].position(t), *around.higher[i]->disc,
                                          low_position, *low.disc);
          if (in_time) {
            last_t[i] = t;
            last_c[i] = d;
          }
          return d;
        };
        const auto bound_above = [&](std::size_t i) {
          if (!in_time || queries[i]) return false;
          const double lower = last_c[i] - pair_speed[i] * std::abs(t - last_t[i]);
          return lower - 1e-9 * (1.0 + std::abs(lower)) > c;
        };
        if (nearest < highs.size()) c = std::min(c, pair_clearance(nearest));
        for (std::size_t i = 0; i < highs.size(); ++i) {
          if (i == nearest || bound_above(i)) continue;
          const double d = pair_clearance(i);
          if (d < c) {
            c = d;
            if (in_time) nearest = i;
          }
        }
        for (std::size_t i = 0; i < fixed.size(); ++i) {
          c = std::min(c, fixed[i].clearance_bound((*around.obstacles)[i].placement, pl));
        }
        return c;
      },
      motions, turn_radius, lipschitz, 0.0, t1, options.certificate_step > 0.0 ? options.certificate_step : period,
      tolerance, budget, all_discs ? -1e300 : 0.0, all_discs ? std::nullopt : look_first);
}

std::optional<std::string> workspace_violation(const Robot& low, const paths::Path& path,
                                               const WorkspaceSpec& workspace) {
  const std::vector<Vec2> hull = low.body.footprint_hull();
  auto outside = [&](double s, double margin) -> std::optional<std::string> {
    const shapes::Placement p = placement_at(path, low.heading, s);
    for (const Vec2& v : hull) {
      const Vec3 w = p * Vec3(v.x(), v.y(), 0.0);
      if (w.x() - margin < workspace.min.x() || w.y() - margin < workspace.min.y() ||
          w.x() + margin > workspace.max.x() || w.y() + margin > workspace.max.y()) {
        std::ostringstream os;
        os << "the footprint leaves the workspace [" << workspace.min.x() << ", "
           << workspace.min.y() << "] - [" << workspace.max.x() << ", " << workspace.max.y()
           << "] at (" << w.x() << ", " << w.y() << ") m, s = " << s << " m";
        return os.str();
      }
    }
    return std::nullopt;
  };
  const std::vector<Vec3> vertices = path.linear_vertices();
  if (!vertices.empty() && !low.heading.along_tangent) {
    // The footprint translates along straight segments: its extreme points are at vertices.
    double s = 0.0;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      if (i > 0) s = std::min(path.length(), s + (vertices[i] - vertices[i - 1]).norm());
      if (auto why = outside(s, 0.0)) return why;
    }
    return std::nullopt;
  }
  // Curved paths or turning bodies: between checks h apart no footprint point moves more than
  // h * kappa (kappa from point_speed_per_length), so half of that is the margin.
  const double kappa = point_speed_per_length(path, low.heading, low.body);
  const int n = static_cast<int>(std::clamp(std::ceil(path.length() / 5e-3), 1.0, 200000.0));
  const double h = path.length() / n;
  for (int i = 0; i <= n; ++i) {
    if (auto why = outside(i * h, 0.5 * h * kappa)) return why;
  }
  return std::nullopt;
}

}  // namespace collmap::analysis
