// SPDX-License-Identifier: MIT
#include <collmap/analysis/pair_analysis.hpp>

#include "pair_geometry_internal.hpp"

#include <collmap/analysis/disc_region.hpp>
#include <collmap/analysis/time_delay.hpp>
#include <collmap/paths/translated_path.hpp>

#include <sstream>

namespace collmap::analysis {

namespace internal {

DiscCollisionArea disc_collision_area(const Robot& high, const Robot& low, const Timing& high_timing,
                                      const TimeGrid& grid, int substeps) {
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
    const bool heights_meet = ph.z() - low.disc.height <= pl.z() && pl.z() <= ph.z() + high.disc.height;
    if (heights_meet || substeps > 1) centers.emplace_back(ph.x() - pl.x(), ph.y() - pl.y());
  }
  // Between two centers the relative position moves at most (v_H + v_L) h.
  const double grow =
      substeps > 1 ? 0.5 * h * (high_timing.max_speed() + low.profile->max_speed()) : 0.0;
  return DiscCollisionArea(std::move(centers), high.disc.radius + low.disc.radius + grow);
}

std::array<std::optional<double>, 4> exact_distances(const DiscCollisionArea& area,
                                                     const std::array<Vec2, 4>& directions,
                                                     double max_translation) {
  std::array<std::optional<double>, 4> out;
  for (std::size_t i = 0; i < 4; ++i) out[i] = area.ray_exit(directions[i], max_translation);
  return out;
}

}  // namespace internal

namespace {

std::string no_translation_reason(double max_translation) {
  std::ostringstream os;
  os << "no collision-free translation up to " << max_translation << " m";
  return os.str();
}

}  // namespace

PairAnalysis analyze_pair(const std::vector<Robot>& robots, std::size_t high, std::size_t low,
                          const TimeGrid& grid, const AnalysisOptions& options) {
  const Robot& h = robots.at(high);
  const Robot& l = robots.at(low);
  const paths::Trajectory th = h.trajectory();
  const paths::Trajectory tl = l.trajectory();
  const double dt = grid.period();
  const double tol = options.certificate_tolerance;

  PairAnalysis out{high,
                   low,
                   h.name,
                   l.name,
                   build_disc_region(th, h.disc, *l.path, l.disc, grid),
                   {},
                   false,
                   std::nullopt,
                   {},
                   {},
                   std::nullopt,
                   {},
                   {},
                   {}};
  out.tlvstc = tlvstc(*l.profile, grid);
  out.collides = collides(out.region, *l.profile);
  out.box = collision_box(out.region);
  out.certificate = certify_discs(th, h.disc, tl, l.disc, dt, tol);

  const CollisionBox box_or_start =
      out.box ? *out.box : CollisionBox{0.0, 0.0, 0.0, l.path->length()};
  const std::array<Vec2, 4> directions = translation_directions(th, *l.path, box_or_start);
  for (std::size_t i = 0; i < 4; ++i) {
    out.translations[i].which = kTranslationCases[i];
    out.translations[i].direction = directions[i];
  }

  if (!out.collides) {
    out.delay.minimal = 0.0;
    out.delay.arrival_time = l.profile->arrival_time();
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
    out.delay.certificate = certify_discs(th, h.disc, tl.with_timing(delayed), l.disc, dt, tol);
  } else {
    out.delay.reason = md.reason;
  }

  // Speed reduction.
  out.speed_reduction = reduce_speed(out.region, *l.profile, delayed.get());
  if (out.speed_reduction.found) {
    out.speed_reduction_certificate =
        certify_discs(th, h.disc, tl.with_timing(out.speed_reduction.timing), l.disc, dt, tol);
  }

  // Translations, from the exact collision area of the disc pair.
  const DiscCollisionArea area = internal::disc_collision_area(h, l, *h.profile, grid);
  const DiscCollisionArea continuous =
      internal::disc_collision_area(h, l, *h.profile, grid, options.certified_substeps);
  auto moved_by = [&](const Vec2& d) {
    return tl.with_path(paths::translate(l.path, Vec3(d.x(), d.y(), 0.0)));
  };
  auto proven_free = [&](const Vec2& d) {
    return certify_discs(th, h.disc, moved_by(d), l.disc, dt, tol).certified;
  };
  const std::array<double, 4> paper = paper_distances(*out.box, *h.profile, *l.profile);
  const auto exact = internal::exact_distances(area, directions, options.max_translation);
  for (std::size_t i = 0; i < 4; ++i) {
    TranslationAvoidance& t = out.translations[i];
    t.paper_distance = paper[i];
    t.exact_distance = exact[i];
    if (!exact[i]) {
      t.reason = no_translation_reason(options.max_translation);
      continue;
    }
    t.certificate = certify_discs(th, h.disc, moved_by(*exact[i] * directions[i]), l.disc, dt, tol);
    const auto safe = continuous.ray_exit(directions[i], options.max_translation);
    if (safe && proven_free(*safe * directions[i])) t.certified_distance = safe;
  }

  // Optimal translation.
  const Vec2 best = area.nearest_free();
  if (best.norm() <= options.max_translation) {
    out.optimal.found = true;
    out.optimal.vector = best;
    out.optimal.distance = best.norm();
    out.optimal.certificate = certify_discs(th, h.disc, moved_by(best), l.disc, dt, tol);
    const Vec2 safe = continuous.nearest_free();
    if (safe.norm() <= options.max_translation && proven_free(safe)) out.optimal.certified_vector = safe;
  } else {
    out.optimal.reason = no_translation_reason(options.max_translation);
  }
  return out;
}

ScenarioAnalysis analyze_scenario(const Scenario& scenario, const AnalysisOptions& options) {
  const std::vector<Robot> robots = make_robots(scenario);
  const TimeGrid grid = scenario_grid(scenario, robots);
  ScenarioAnalysis out;
  out.servo_period = scenario.servo_period;
  for (const Robot& r : robots) {
    out.robots.push_back(
        RobotSummary{r.name, r.path->length(), r.profile->duration(), r.profile->arrival_time()});
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    for (std::size_t j = i + 1; j < robots.size(); ++j) {
      out.pairs.push_back(analyze_pair(robots, i, j, grid, options));
    }
  }
  return out;
}

}  // namespace collmap::analysis
