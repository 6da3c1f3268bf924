// SPDX-License-Identifier: MIT
// A consumer of collmap::map alone: two disc robots whose straight paths cross at the origin at
// the same time. Builds their collision region in closed form, reads the box and the minimal
// delay from it, and runs the pair analysis for the shortest translation; exits with 0 only
// when every value is the one computed by hand.
#include "crossing_discs.hpp"

#include <collmap/analysis/avoidance/time_delay.hpp>
#include <collmap/analysis/map/collision_box.hpp>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/regions/disc_region.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/scenario.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

using consumer::check;

int main() {
  namespace analysis = collmap::analysis;
  return consumer::run_checks([&]() {
    const collmap::Scenario scenario = consumer::crossing_discs();

    const std::vector<analysis::Robot> robots = analysis::make_robots(scenario);
    const collmap::TimeGrid grid = analysis::scenario_grid(scenario, robots);
    const analysis::CollisionRegion region = analysis::build_disc_region(
        robots[0].trajectory(), *robots[0].disc, *robots[1].path, *robots[1].disc, grid);
    const std::optional<analysis::CollisionBox> box = analysis::collision_box(region);
    check(box.has_value(), "the closed-form region has a box");
    if (box) {
      std::printf("  box: t in [%.3f, %.3f] s, s in [%.6f, %.6f] m\n", box->t_start, box->t_end,
                  box->s_min, box->s_max);
      // r2 overlaps r1 while its centre is within 0.6 m of r1's: s in [2 - 0.6, 2 + 0.6] at t =
      // 2.5 s, when r1 is at the origin.
      check(std::abs(box->s_min - 1.4) < 1e-3 && std::abs(box->s_max - 2.6) < 1e-3,
            "box s range is [1.4, 2.6] m");
    }

    // Delayed by d, r2 comes closest to r1 at d / sqrt(2) (both cruise at 1 m/s through the
    // crossing), so d >= 0.6 sqrt(2) = 0.8485 s: the first servo multiple is 0.85 s.
    const analysis::MinimalDelay delay = analysis::minimal_delay(region, *robots[1].profile, 60.0);
    std::printf("  minimal delay: %s\n",
                delay.delay ? std::to_string(*delay.delay).c_str() : delay.reason.c_str());
    check(delay.delay && std::abs(*delay.delay - 0.85) < 1e-9, "minimal delay is 0.85 s");

    // Moved by (dx, dy), r2 comes closest to r1 at |dx + dy| / sqrt(2) >= 0.6 m: |d| >= 0.6 m.
    const analysis::PairAnalysis pair =
        analysis::analyze_pair(robots, {}, 0, 1, grid, analysis::AnalysisOptions{});
    std::printf("  optimal translation: %.4f m (%s)\n", pair.optimal.distance,
                pair.optimal.found ? "found" : pair.optimal.reason.c_str());
    check(pair.optimal.found && std::abs(pair.optimal.distance - 0.6) < 1e-3,
          "optimal translation is 0.6 m long");
    check(pair.delay.minimal && std::abs(*pair.delay.minimal - 0.85) < 1e-9,
          "the pair analysis finds the same minimal delay");
    return true;
  });
}
