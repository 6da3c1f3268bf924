// SPDX-License-Identifier: MIT
#include <collmap/analysis/pair/velocity_study.hpp>

#include <collmap/analysis/pair/pair_analysis.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace collmap::analysis {

std::vector<VelocityStudyRow> velocity_study(const std::vector<Robot>& robots, std::size_t high,
                                             std::size_t low, double servo_period,
                                             const std::vector<double>& factors,
                                             double max_translation,
                                             const std::vector<Obstacle>& obstacles) {
  std::vector<VelocityStudyRow> rows;
  for (double f : factors) {
    if (!(std::isfinite(f) && f > 0.0)) {
      throw InvalidInput("velocity study: factor must be a number > 0, got " + std::to_string(f));
    }
    std::vector<Robot> scaled = robots;
    scaled.at(high).profile = std::make_shared<VelocityProfile>(robots.at(high).profile->scaled(f));
    const TimeGrid grid(servo_period, std::max(scaled[high].profile->arrival_time(),
                                               scaled.at(low).profile->arrival_time()));
    AnalysisOptions options;
    options.max_translation = max_translation;
    const PairAnalysis pair = analyze_pair(scaled, obstacles, high, low, grid, options);
    VelocityStudyRow row;
    row.factor = f;
    row.box = pair.box;
    row.collides = pair.collides;
    double best = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      row.paper[i] = pair.translations[i].paper_distance;
      row.exact[i] = pair.translations[i].exact_distance;
      if (row.collides && row.exact[i] && (row.preferred_case == 0 || *row.exact[i] < best)) {
        best = *row.exact[i];
        row.preferred_case = static_cast<int>(i) + 1;
      }
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace collmap::analysis
