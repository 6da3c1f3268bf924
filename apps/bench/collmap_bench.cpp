// SPDX-License-Identifier: MIT
// collmap_bench: the figures of docs/performance.md, which names the command of each row.
#include <collmap/analysis/areas/collision_area.hpp>
#include <collmap/analysis/areas/region_outline.hpp>
#include <collmap/analysis/regions/disc_region.hpp>
#include <collmap/analysis/regions/general_region.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include <algorithm>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/planning/plan.hpp>

#include "studies/compare_scenarios.hpp"
#include "studies/warehouse_generator.hpp"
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

// The general (FCL) region builder on a mesh scenario, with every body padded by `padding` (m),
// on `jobs` threads; counters per servo sample (queries: FCL traversals, boolean + distance).
void region_mesh(benchmark::State& state, const std::string& name, double padding,
                 unsigned jobs = 1) {
  Scenario s = load(name, 0.01);
  s.padding = padding;
  const auto robots = analysis::make_robots(s);
  const TimeGrid grid = analysis::scenario_grid(s, robots);
  const auto high = robots[0].trajectory();
  const analysis::PathBody low{robots[1].path.get(), robots[1].heading, &robots[1].body};
  analysis::RegionStats stats;
  analysis::GeneralRegionOptions options;
  options.jobs = jobs;
  for (auto _ : state) {
    stats = analysis::RegionStats{};
    auto region = analysis::build_general_region(high, robots[0].body, low, grid, options, &stats);
    benchmark::DoNotOptimize(region);
  }
  std::vector<long> q = stats.distance_queries_per_sample;
  std::sort(q.begin(), q.end());
  const double n = static_cast<double>(stats.samples);
  state.counters["queries_per_sample"] = static_cast<double>(q[q.size() / 2]);
  state.counters["queries_per_sample_p90"] = static_cast<double>(q[q.size() * 9 / 10]);
  state.counters["distance_queries_mean"] = static_cast<double>(stats.distance_queries) / n;
  state.counters["collision_queries_mean"] = static_cast<double>(stats.collision_queries) / n;
  state.counters["fcl_queries_mean"] =
      static_cast<double>(stats.distance_queries + stats.collision_queries) / n;
  state.counters["samples"] = n;
  state.counters["us_per_sample"] = benchmark::Counter(
      n * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The baseline: boolean FCL queries at every 1 mm of s, on every 10th sample.
void region_dense(benchmark::State& state, const std::string& name) {
  const Scenario s = load(name, 0.01);
  const auto robots = analysis::make_robots(s);
  const TimeGrid grid = analysis::scenario_grid(s, robots);
  const auto high = robots[0].trajectory();
  shapes::ProximityQuery query(robots[0].body, robots[1].body);
  const double length = robots[1].path->length();
  std::size_t samples = 0;
  for (auto _ : state) {
    samples = 0;
    long hits = 0;
    for (std::size_t k = 0; k < grid.size(); k += 10, ++samples) {
      const paths::Pose p = high.pose(grid.time(k));
      const shapes::Placement ph = shapes::placement(p.position, p.yaw);
      for (double x = 0.0; x <= length; x += 1e-3) {
        hits += query.overlaps(ph, analysis::placement_at(*robots[1].path, robots[1].heading, x));
      }
    }
    benchmark::DoNotOptimize(hits);
  }
  const double n = static_cast<double>(samples);
  state.counters["queries_per_sample"] = std::floor(length / 1e-3) + 1.0;
  state.counters["us_per_sample"] = benchmark::Counter(
      n * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK_CAPTURE(trajectory_floor, paper_table1/1ms, std::string("paper_table1"), 0.001)
    ->Name("trajectory_floor/paper_table1/1ms")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(region_disc, paper_table1/1ms, std::string("paper_table1"), 0.001)
    ->Name("region_disc/paper_table1/1ms")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(analyze, paper_table1/10ms, std::string("paper_table1"), 0.01)
    ->Name("analyze/paper_table1/10ms")->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(region_mesh, mir100_vs_jackal, std::string("mir100_vs_jackal"), 0.0)
    ->Name("region_mesh/mir100_vs_jackal")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(region_dense, mir100_vs_jackal, std::string("mir100_vs_jackal"))
    ->Name("region_dense/mir100_vs_jackal")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(region_mesh, turtlebot_under_rbkairos, std::string("turtlebot_under_rbkairos"), 0.0)
    ->Name("region_mesh/turtlebot_under_rbkairos")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(region_dense, turtlebot_under_rbkairos, std::string("turtlebot_under_rbkairos"))
    ->Name("region_dense/turtlebot_under_rbkairos")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(region_mesh, crazyflies_3d, std::string("crazyflies_3d"), 0.0)
    ->Name("region_mesh/crazyflies_3d")->Unit(benchmark::kMillisecond)->Iterations(3);
// One pair's samples on two threads (wall time is what counts: UseRealTime).
BENCHMARK_CAPTURE(region_mesh, mir100_vs_jackal_jobs2, std::string("mir100_vs_jackal"), 0.0, 2u)
    ->Name("region_mesh/mir100_vs_jackal/jobs_2")->Unit(benchmark::kMillisecond)->Iterations(3)
    ->UseRealTime();
BENCHMARK_CAPTURE(region_mesh, turtlebot_under_rbkairos_jobs2,
                  std::string("turtlebot_under_rbkairos"), 0.0, 2u)
    ->Name("region_mesh/turtlebot_under_rbkairos/jobs_2")->Unit(benchmark::kMillisecond)
    ->Iterations(3)->UseRealTime();
BENCHMARK_CAPTURE(region_dense, crazyflies_3d, std::string("crazyflies_3d"))
    ->Name("region_dense/crazyflies_3d")->Unit(benchmark::kMillisecond)->Iterations(1);
// The cost of a required clearance: every body padded by 5 cm (0.1 m per pair).
BENCHMARK_CAPTURE(region_mesh, mir100_vs_jackal_padded, std::string("mir100_vs_jackal"), 0.05)
    ->Name("region_mesh/mir100_vs_jackal/padding_0.05")->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(region_mesh, turtlebot_under_rbkairos_padded,
                  std::string("turtlebot_under_rbkairos"), 0.05)
    ->Name("region_mesh/turtlebot_under_rbkairos/padding_0.05")->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(region_mesh, crazyflies_3d_padded, std::string("crazyflies_3d"), 0.05)
    ->Name("region_mesh/crazyflies_3d/padding_0.05")->Unit(benchmark::kMillisecond)
    ->Iterations(3);

namespace {

// The collision and non-collision areas of robots 0 and 1 (CGAL), area_tolerance 1e-3 m, with
// the given model of mesh footprints.
void areas(benchmark::State& state, const std::string& name, double dt,
           analysis::FootprintModel footprint) {
  const Scenario s = load(name, dt);
  const std::vector<analysis::Robot> robots = analysis::make_robots(s);
  const TimeGrid grid = analysis::scenario_grid(s, robots);
  analysis::AreaOptions options;
  options.footprint = footprint;
  std::size_t sums = 0;
  for (auto _ : state) {
    auto area = analysis::compute_collision_area(robots[0], robots[1], grid, options);
    sums = area.sums;
    benchmark::DoNotOptimize(area);
  }
  state.counters["sums"] = static_cast<double>(sums);
}

// The outline of the pair's sampled region (report key region.polygons); the region is built
// once, outside the timing. Counters: polygons, vertices, and the samples with an interval.
void region_outline(benchmark::State& state, const std::string& name, double dt) {
  const Scenario s = load(name, dt);
  const auto robots = analysis::make_robots(s);
  const TimeGrid grid = analysis::scenario_grid(s, robots);
  const auto high = robots[0].trajectory();
  const analysis::CollisionRegion region =
      robots[0].disc && robots[1].disc
          ? analysis::build_disc_region(high, *robots[0].disc, *robots[1].path, *robots[1].disc, grid)
          : analysis::build_general_region(
                high, robots[0].body,
                analysis::PathBody{robots[1].path.get(), robots[1].heading, &robots[1].body}, grid);
  analysis::RegionOutline outline;
  for (auto _ : state) {
    outline = analysis::region_outline(region);
    benchmark::DoNotOptimize(outline);
  }
  double vertices = 0.0, samples = 0.0;
  for (const auto& p : outline.polygons) {
    vertices += static_cast<double>(p.outer.size());
    for (const auto& h : p.holes) vertices += static_cast<double>(h.size());
  }
  for (const IntervalSet& at : region.samples()) samples += at.empty() ? 0.0 : 1.0;
  state.counters["polygons"] = static_cast<double>(outline.polygons.size());
  state.counters["vertices"] = vertices;
  state.counters["region_samples"] = samples;
}

}  // namespace

BENCHMARK_CAPTURE(region_outline, paper_table1/10ms, std::string("paper_table1"), 0.01)
    ->Name("region_outline/paper_table1/10ms")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(region_outline, paper_table1/1ms, std::string("paper_table1"), 0.001)
    ->Name("region_outline/paper_table1/1ms")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(region_outline, mir100_vs_jackal/10ms, std::string("mir100_vs_jackal"), 0.01)
    ->Name("region_outline/mir100_vs_jackal/10ms")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(region_outline, turtlebot_under_rbkairos/10ms, std::string("turtlebot_under_rbkairos"), 0.01)
    ->Name("region_outline/turtlebot_under_rbkairos/10ms")->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(areas, paper_table1, std::string("paper_table1"), 0.01,
                  analysis::FootprintModel::MeshProjection)
    ->Name("areas/paper_table1")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(areas, mir100_vs_jackal, std::string("mir100_vs_jackal"), 0.01,
                  analysis::FootprintModel::MeshProjection)
    ->Name("areas/mir100_vs_jackal")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(areas, mir100_vs_jackal_hull, std::string("mir100_vs_jackal"), 0.01,
                  analysis::FootprintModel::ConvexHull)
    ->Name("areas/mir100_vs_jackal/hull")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(areas, turtlebot_under_rbkairos, std::string("turtlebot_under_rbkairos"), 0.01,
                  analysis::FootprintModel::MeshProjection)
    ->Name("areas/turtlebot_under_rbkairos")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(areas, turtlebot_under_rbkairos_hull, std::string("turtlebot_under_rbkairos"), 0.01,
                  analysis::FootprintModel::ConvexHull)
    ->Name("areas/turtlebot_under_rbkairos/hull")->Unit(benchmark::kMillisecond);

// The optimal translation alone (analysis::optimal_translation, with its certificates) on the
// generated crossings of `collmap compare --generate N --seed 1 --family crossing`: disc pairs
// with 0 to 2 static boxes. Time per scenario.
void optimal_translation_crossing(benchmark::State& state) {
  const auto scenarios = collmap::cli::generate_scenarios("crossing", 20, 1);
  std::vector<std::vector<analysis::Robot>> robots;
  std::vector<std::vector<analysis::Obstacle>> obstacles;
  std::vector<TimeGrid> grids;
  for (const auto& st : scenarios) {
    robots.push_back(analysis::make_robots(st.scenario));
    obstacles.push_back(analysis::make_obstacles(st.scenario));
    grids.push_back(analysis::scenario_grid(st.scenario, robots.back()));
  }
  int certified = 0;
  for (auto _ : state) {
    certified = 0;
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      const auto o = analysis::optimal_translation(robots[i], obstacles[i], 0, 1, grids[i]);
      certified += o.certified_vector ? 1 : 0;
    }
  }
  state.counters["certified"] = certified;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * scenarios.size()));
}
BENCHMARK(optimal_translation_crossing)->Name("optimal_translation/crossing20")
    ->Unit(benchmark::kMillisecond);

// The optimal translation of a mesh pair (ray scans with FCL queries at the samples, then the
// certificates), as `collmap compare` times its optimal_translation rows.
void optimal_translation_mesh(benchmark::State& state, const std::string& name, double padding) {
  Scenario s = load(name, 0.01);
  s.padding = padding;
  const auto robots = analysis::make_robots(s);
  const auto obstacles = analysis::make_obstacles(s);
  const TimeGrid grid = analysis::scenario_grid(s, robots);
  bool certified = false;
  for (auto _ : state) {
    const auto o = analysis::optimal_translation(robots, obstacles, 0, 1, grid);
    certified = o.certified_vector.has_value();
  }
  state.counters["certified"] = certified ? 1.0 : 0.0;
}
BENCHMARK_CAPTURE(optimal_translation_mesh, mir100_vs_jackal, std::string("mir100_vs_jackal"), 0.0)
    ->Name("optimal_translation/mir100_vs_jackal")->Unit(benchmark::kMillisecond)->Iterations(3);
// A pair that does not collide: the answer is the certificate of the original trajectories, where
// the TurtleBot drives under the RB-KAIROS deck (the hulls overlap there).
BENCHMARK_CAPTURE(optimal_translation_mesh, turtlebot_under_rbkairos,
                  std::string("turtlebot_under_rbkairos"), 0.0)
    ->Name("optimal_translation/turtlebot_under_rbkairos")->Unit(benchmark::kMillisecond)
    ->Iterations(1);
// The same optima with every body padded by 5 cm.
BENCHMARK_CAPTURE(optimal_translation_mesh, mir100_vs_jackal_padded,
                  std::string("mir100_vs_jackal"), 0.05)
    ->Name("optimal_translation/mir100_vs_jackal/padding_0.05")->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(optimal_translation_mesh, turtlebot_under_rbkairos_padded,
                  std::string("turtlebot_under_rbkairos"), 0.05)
    ->Name("optimal_translation/turtlebot_under_rbkairos/padding_0.05")
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// Prioritized planning of a generated warehouse (collmap generate warehouse --robots N --seed 1,
// policy delay): resolution of every robot and the final pairwise certificate, no files.
void plan_warehouse(benchmark::State& state) {
  collmap::cli::WarehouseOptions w;
  w.robots = static_cast<std::size_t>(state.range(0));
  w.seed = 1;
  const collmap::Scenario s = collmap::cli::generate_warehouse(w);
  collmap::analysis::PlanOptions options;
  options.jobs = 2;
  std::size_t checked = 0, changed = 0;
  bool all = true;
  for (auto _ : state) {
    const collmap::analysis::Plan plan = collmap::analysis::plan_scenario(s, options);
    checked = plan.certificate.pairs_checked;
    all = plan.certificate.all_certified;
    changed = 0;
    for (const auto& r : plan.robots) changed += r.resolution.method != analysis::Method::None ? 1 : 0;
  }
  state.counters["pairs_checked"] = static_cast<double>(checked);
  state.counters["robots_changed"] = static_cast<double>(changed);
  state.counters["all_certified"] = all ? 1.0 : 0.0;
}
BENCHMARK(plan_warehouse)->Name("plan/warehouse")->Arg(100)->Arg(300)->Arg(1000)->Arg(10000)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();

// A mixed fleet of the shipped meshes (collmap generate warehouse --robots N --seed 1 --mix
// mir100,jackal,turtlebot3): resolution and the final certificate with FCL queries.
void plan_mesh_fleet(benchmark::State& state) {
  collmap::cli::WarehouseOptions w;
  w.robots = static_cast<std::size_t>(state.range(0));
  w.seed = 1;
  w.mix = {collmap::cli::RobotKind::Mir100, collmap::cli::RobotKind::Jackal,
           collmap::cli::RobotKind::Turtlebot3};
  w.mesh_folder = COLLMAP_DATA_DIR "/meshes";
  const collmap::Scenario s = collmap::cli::generate_warehouse(w);
  collmap::analysis::PlanOptions options;
  options.jobs = 2;
  std::size_t checked = 0, changed = 0, unresolved = 0;
  bool all = true;
  for (auto _ : state) {
    const collmap::analysis::Plan plan = collmap::analysis::plan_scenario(s, options);
    checked = plan.certificate.pairs_checked;
    all = plan.certificate.all_certified;
    changed = unresolved = 0;
    for (const auto& r : plan.robots) {
      changed += r.resolution.method != collmap::analysis::Method::None ? 1 : 0;
      unresolved += r.resolution.resolved ? 0 : 1;
    }
  }
  state.counters["pairs_checked"] = static_cast<double>(checked);
  state.counters["robots_changed"] = static_cast<double>(changed);
  state.counters["unresolved"] = static_cast<double>(unresolved);
  state.counters["all_certified"] = all ? 1.0 : 0.0;
}
BENCHMARK(plan_mesh_fleet)->Name("plan/mesh_fleet")->Arg(100)->Unit(benchmark::kMillisecond)
    ->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();

// Reading a generated warehouse file (format_scenario of collmap generate warehouse --robots N):
// parsing, validation, the scenario model.
void read_warehouse(benchmark::State& state) {
  collmap::cli::WarehouseOptions w;
  w.robots = static_cast<std::size_t>(state.range(0));
  const std::string text = collmap::format_scenario(collmap::cli::generate_warehouse(w));
  for (auto _ : state) {
    benchmark::DoNotOptimize(collmap::parse_scenario(text, "warehouse.yaml"));
  }
  state.counters["bytes"] = static_cast<double>(text.size());
}
BENCHMARK(read_warehouse)->Name("read/warehouse")->Arg(1000)->Arg(10000)->Arg(100000)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
