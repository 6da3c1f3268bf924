// SPDX-License-Identifier: MIT
// A consumer of the installed collmap package: two disc robots whose straight paths cross at the
// origin at the same time. Analyses the pair and checks what the collision map must tell about it;
// exits with 0 only when every check holds.
#include "crossing_discs.hpp"

#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/planning/space_time_planner.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/scenario.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

using consumer::check;
using consumer::crossing_discs;

int main() {
  return consumer::run_checks([&]() {
    const collmap::Scenario scenario = crossing_discs();
    const collmap::analysis::ScenarioAnalysis result =
        collmap::analysis::analyze_scenario(scenario);
    if (result.pairs.size() != 1) {
      std::printf("expected 1 pair, got %zu\n", result.pairs.size());
      return false;
    }
    const collmap::analysis::PairAnalysis& pair = result.pairs.front();

    std::printf("pair (%s, %s)\n", pair.high_name.c_str(), pair.low_name.c_str());
    std::printf("  collides: %s\n", pair.collides ? "yes" : "no");
    check(pair.collides, "the crossing discs collide");

    check(pair.box.has_value(), "the collision region has a box");
    if (pair.box) {
      const collmap::analysis::CollisionBox& box = *pair.box;
      std::printf("  box: t in [%.3f, %.3f] s, s in [%.6f, %.6f] m\n", box.t_start, box.t_end,
                  box.s_min, box.s_max);
      // r2 overlaps r1 while its centre is within 0.6 m of r1's: s in [2 - 0.6, 2 + 0.6] at the
      // sample t = 2.5 s, when r1 is at the origin.
      check(std::abs(box.s_min - 1.4) < 1e-3 && std::abs(box.s_max - 2.6) < 1e-3,
            "box s range is [1.4, 2.6] m");
      // r1 is within 0.6 m of r2's path from 1.9 s to 3.1 s (boundary samples may go either way).
      check(std::abs(box.t_start - 1.9) < 0.01 + 1e-9 && std::abs(box.t_end - 3.1) < 0.01 + 1e-9,
            "box t range is [1.9, 3.1] s, to one servo period");
    }

    if (pair.delay.minimal) {
      std::printf("  minimal delay: %.3f s (arrival %.3f s)\n", *pair.delay.minimal,
                  pair.delay.arrival_time.value_or(0.0));
    } else {
      std::printf("  minimal delay: none (%s)\n", pair.delay.reason.c_str());
    }
    // Both robots cruise at 1 m/s through the crossing; delayed by d, r2 comes closest to r1 at
    // d / sqrt(2), so d >= 0.6 sqrt(2) = 0.8485 s: the first servo multiple is 0.85 s. r2 takes
    // 5 s (1 s accelerating, 3 s cruising, 1 s braking), so it arrives at 5.85 s.
    check(pair.delay.minimal && std::abs(*pair.delay.minimal - 0.85) < 1e-9,
          "minimal delay is 0.85 s");
    check(pair.delay.arrival_time && std::abs(*pair.delay.arrival_time - 5.85) < 1e-9,
          "arrival with the minimal delay is 5.85 s");

    const collmap::analysis::OptimalTranslation& optimal = pair.optimal;
    if (optimal.found) {
      std::printf("  optimal translation: (%.4f, %.4f) m, |d| = %.4f m\n", optimal.vector.x(),
                  optimal.vector.y(), optimal.distance);
    } else {
      std::printf("  optimal translation: none (%s)\n", optimal.reason.c_str());
    }
    // Moved by (dx, dy), r2 comes closest to r1 at |dx + dy| / sqrt(2) >= 0.6 m: |d| >= 0.6 m.
    check(optimal.found && std::abs(optimal.distance - 0.6) < 1e-3,
          "optimal translation is 0.6 m long");

    // r2 moved by the optimal translation must clear r1: analyse that scenario again.
    if (optimal.found) {
      collmap::Scenario moved = scenario;
      for (collmap::Vec3& p : moved.robots[1].path.points) {
        p.head<2>() += optimal.vector;
      }
      const collmap::analysis::PairAnalysis again =
          collmap::analysis::analyze_scenario(moved).pairs.front();
      std::printf("  translated r2 collides: %s\n", again.collides ? "yes" : "no");
      check(!again.collides, "the optimal translation is collision-free");
    }

    // The OMPL space-time planner links through the installed package (libompl).
    {
      const std::vector<collmap::analysis::Robot> robots = collmap::analysis::make_robots(scenario);
      collmap::analysis::Surroundings around;
      around.higher = {&robots[0]};
      collmap::analysis::SpaceTimePlanOptions options;
      options.time_limit = 5.0;
      const collmap::analysis::SpaceTimePlan plan =
          collmap::analysis::plan_space_time(robots[1], around, options);
      std::printf("  OMPL %s %s: %s\n", collmap::analysis::ompl_version().c_str(),
                  plan.planner.c_str(), plan.found ? "found a trajectory" : plan.reason.c_str());
      check(plan.raw_found, "the space-time planner solves the pair");
    }
    return true;
  });
}
