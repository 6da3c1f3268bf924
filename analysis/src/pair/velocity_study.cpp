// SPDX-License-Identifier: MIT
#include <collmap/analysis/pair/velocity_study.hpp>

#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/work_budget.hpp>
#include <collmap/core/delayed_timing.hpp>
#include <collmap/core/servo_timing.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace collmap::analysis {

namespace {

// `timing` run f times as fast: position_f(t) = position(f t), so that a start delay shrinks by f
// as VelocityProfile::scaled's does.
std::shared_ptr<const Timing> faster(const Timing& timing, double f) {
  const DelayedForm form = delayed_form(timing);
  std::shared_ptr<const Timing> base;
  if (const auto* vp = dynamic_cast<const VelocityProfile*>(form.base)) {
    base = std::make_shared<VelocityProfile>(vp->scaled(f));
  } else if (const auto* st = dynamic_cast<const ServoTiming*>(form.base)) {
    std::vector<double> v = st->velocities();
    for (double& x : v) x *= f;
    base = std::make_shared<ServoTiming>(st->period() / f, st->positions(), std::move(v),
                                         st->length());
  } else {
    throw InvalidInput("velocity study: the high robot's timing is neither trapezoidal nor servo "
                       "and cannot be scaled");
  }
  return delayed(base, form.delay / f);
}

}  // namespace

std::vector<VelocityStudyRow> velocity_study(const std::vector<Robot>& robots, std::size_t high,
                                             std::size_t low, double servo_period,
                                             const std::vector<double>& factors,
                                             double max_translation,
                                             const std::vector<Obstacle>& obstacles) {
  // Every factor is checked before any pair is analysed: a slow high robot stretches the grid.
  for (double f : factors) {
    if (!(std::isfinite(f) && f > 0.0)) {
      throw InvalidInput("velocity study: factor must be a number > 0, got " + std::to_string(f));
    }
    const double arrival = std::max(robots.at(high).profile->scaled(f).arrival_time(),
                                    robots.at(low).profile->arrival_time());
    const TimeGrid grid(servo_period, arrival);
    const double per_sample = 2.0 + pair_rows(robots[high], robots[low], obstacles.size());
    const double rows = per_sample * static_cast<double>(grid.size());
    if (rows > WorkBudget::kMaxSampleRows) {
      std::ostringstream os;
      os << "velocity study: factor " << f << " makes " << robots[high].name << " arrive at "
         << arrival << " s: at servo_period " << servo_period << " s the pair spans "
         << grid.size() << " samples, " << per_sample << " rows each (2 robots and their pair): "
         << std::fixed << std::setprecision(0) << rows << " sample rows, over the budget of "
         << WorkBudget::kMaxSampleRows
         << " (what fits in 2 GB and about a minute): use a larger factor";
      throw InvalidInput(os.str());
    }
  }
  std::vector<VelocityStudyRow> rows;
  for (double f : factors) {
    std::vector<Robot> scaled = robots;
    Robot& h = scaled.at(high);
    h.profile = std::make_shared<VelocityProfile>(robots.at(high).profile->scaled(f));
    if (h.timing) h.timing = faster(*h.timing, f);
    const TimeGrid grid(servo_period, std::max(h.motion_timing()->arrival_time(),
                                               scaled.at(low).motion_timing()->arrival_time()));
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
