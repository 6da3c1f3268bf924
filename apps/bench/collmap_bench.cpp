// SPDX-License-Identifier: MIT
// collmap_bench: the figures the README quotes. Names follow DESIGN.md's Benchmarks section.
#include <collmap/analysis/disc_region.hpp>
#include <collmap/analysis/pair_analysis.hpp>
#include <collmap/core/scenario.hpp>

#include <benchmark/benchmark.h>

#include <string>

namespace {

using namespace collmap;

Scenario load(const std::string& name, double servo_period) {
  Scenario s = read_scenario(std::string(COLLMAP_DATA_DIR) + "/scenarios/" + name + ".yaml");
  s.servo_period = servo_period;
  return s;
}

// The floor: evaluating both robots' positions at every sample, nothing else.
void trajectory_floor(benchmark::State& state, const std::string& name, double dt) {
  const Scenario s = load(name, dt);
  const auto robots = analysis::make_robots(s);
  const TimeGrid grid = analysis::scenario_grid(s, robots);
  const auto high = robots[0].trajectory();
  const auto low = robots[1].trajectory();
  for (auto _ : state) {
    double sum = 0.0;
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const double t = grid.time(k);
      sum += high.position(t).x() + low.position(t).x();
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["samples"] = static_cast<double>(grid.size());
}

// The closed-form disc region of the pair.
void region_disc(benchmark::State& state, const std::string& name, double dt) {
  const Scenario s = load(name, dt);
  const auto robots = analysis::make_robots(s);
  const TimeGrid grid = analysis::scenario_grid(s, robots);
  const auto high = robots[0].trajectory();
  for (auto _ : state) {
    auto region = analysis::build_disc_region(high, *robots[0].disc, *robots[1].path,
                                              *robots[1].disc, grid);
    benchmark::DoNotOptimize(region);
  }
  state.counters["samples"] = static_cast<double>(grid.size());
}

// The whole analysis of the scenario (every pair, every avoidance, certificates).
void analyze(benchmark::State& state, const std::string& name, double dt) {
  const Scenario s = load(name, dt);
  for (auto _ : state) {
    auto result = analysis::analyze_scenario(s);
    benchmark::DoNotOptimize(result);
  }
}

}  // namespace

BENCHMARK_CAPTURE(trajectory_floor, paper_table1/1ms, std::string("paper_table1"), 0.001)
    ->Name("trajectory_floor/paper_table1/1ms")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(region_disc, paper_table1/1ms, std::string("paper_table1"), 0.001)
    ->Name("region_disc/paper_table1/1ms")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(analyze, paper_table1/10ms, std::string("paper_table1"), 0.01)
    ->Name("analyze/paper_table1/10ms")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
