// SPDX-License-Identifier: MIT
#include <collmap/analysis/velocity_study.hpp>

#include "pair_geometry_internal.hpp"

#include <collmap/analysis/disc_region.hpp>
#include <collmap/analysis/tlvstc.hpp>
#include <collmap/analysis/translation.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace collmap::analysis {

std::vector<VelocityStudyRow> velocity_study(const std::vector<Robot>& robots, std::size_t high,
                                             std::size_t low, double servo_period,
                                             const std::vector<double>& factors,
                                             double max_translation) {
  const Robot& h = robots.at(high);
  const Robot& l = robots.at(low);
  std::vector<VelocityStudyRow> rows;
  for (double f : factors) {
    if (!(std::isfinite(f) && f > 0.0)) {
      throw InvalidInput("velocity study: factor must be a number > 0, got " + std::to_string(f));
    }
    const auto scaled = std::make_shared<VelocityProfile>(h.profile->scaled(f));
    const TimeGrid grid(servo_period, std::max(scaled->arrival_time(), l.profile->arrival_time()));
    const paths::Trajectory th(h.path, scaled, h.heading);
    const CollisionRegion region = build_disc_region(th, h.disc, *l.path, l.disc, grid);
    VelocityStudyRow row;
    row.factor = f;
    row.box = collision_box(region);
    row.collides = collides(region, *l.profile);
    if (!row.collides) {
      for (auto& e : row.exact) e = 0.0;
      rows.push_back(row);
      continue;
    }
    row.paper = paper_distances(*row.box, *scaled, *l.profile);
    const auto directions = translation_directions(th, *l.path, *row.box);
    const DiscCollisionArea area = internal::disc_collision_area(h, l, *scaled, grid);
    row.exact = internal::exact_distances(area, directions, max_translation);
    double best = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      if (row.exact[i] && (row.preferred_case == 0 || *row.exact[i] < best)) {
        best = *row.exact[i];
        row.preferred_case = static_cast<int>(i) + 1;
      }
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace collmap::analysis
