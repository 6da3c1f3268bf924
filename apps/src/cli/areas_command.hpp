// SPDX-License-Identifier: MIT
// apps/cli: the command line: parsing, one file per subcommand, output files.
#pragma once

#include <collmap/analysis/areas/collision_area.hpp>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/core/scenario.hpp>

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace collmap::cli {

/// The collision and non-collision areas of every pair of an analysed scenario.
struct ScenarioAreas {
  /// areas[i] of result.pairs[i] (compute_collision_area of its high and low robot).
  std::vector<std::optional<analysis::CollisionArea>> areas;
  /// low_starts[i]: the start (xy, m) of pair i's low robot.
  std::vector<Vec2> low_starts;
};

/// The area options of `collmap areas --tolerance T --footprint F --window W` (W "" for the
/// default window, else "xmin,ymin,xmax,ymax"). Throws InvalidInput naming the option
/// ("--tolerance: ...", "--footprint: ...", "--window: ...") for a value it cannot take.
analysis::AreaOptions area_options(double tolerance, const std::string& footprint,
                                   const std::string& window);

/// Refuses (InvalidInput, "--tolerance: ...") an area tolerance (m) too fine for the round bodies
/// of scenario, judged from its shape specs before anything is built: their polygons would need
/// more than analysis::kMaxRoundVertices vertices.
void check_area_tolerance(const Scenario& scenario, double tolerance);

/// Computes the areas of every pair of result (the analysis of scenario, whose robots and
/// obstacles world holds) with options, each with the scenario's static obstacles, which the
/// low robot must also avoid. Throws InvalidInput for bad options (see
/// analysis::compute_collision_area). progress (may be empty) is called with the pairs done.
ScenarioAreas compute_scenario_areas(const Scenario& scenario, const analysis::World& world,
                                     const analysis::ScenarioAnalysis& result,
                                     const analysis::AreaOptions& options = {},
                                     const analysis::ProgressCallback& progress = {});

/// One line per pair: the sizes (m^2) and components of the collision and free areas, which
/// robot passes first in each free area, and the optimal translation; or why there are none.
std::string areas_summary(const analysis::ScenarioAnalysis& result, const ScenarioAreas& areas);

/// The report (schema collmap.report/1) of result with pairs[].areas.
std::string report_json_with_areas(const Scenario& scenario,
                                   const analysis::ScenarioAnalysis& result,
                                   const ScenarioAreas& areas);

/// Adds `areas SCENARIO [--window xmin,ymin,xmax,ymax] [--tolerance 1e-3] [--out DIR]` to app:
/// every pair's collision and non-collision areas in the translation plane (CGAL), written to
/// DIR/report.json as pairs[].areas, with a summary (sizes in m^2, components, the optimal
/// translation) on out, warnings about the scenario on err. When the subcommand is parsed,
/// select receives the function that runs it (returning the exit code; it throws collmap::Error
/// for bad input, like the other commands).
void add_areas_command(CLI::App& app, std::function<void(std::function<int()>)> select,
                       std::ostream& out, std::ostream& err);

}  // namespace collmap::cli
