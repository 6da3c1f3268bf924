// SPDX-License-Identifier: MIT
#include "cli/areas_command.hpp"

#include "cli/exit_code.hpp"
#include "cli/output_files.hpp"
#include "cli/padding_option.hpp"
#include "cli/progress.hpp"
#include "report/report_json.hpp"

#include <collmap/analysis/areas/collision_area.hpp>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/scenario.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace collmap::cli {
namespace {

struct AreasOptions {
  std::string scenario;
  std::string window;
  double tolerance = 1e-3;
  std::string footprint = "projection";
  std::string out = "collmap-out";
  std::string padding;
  bool quiet = false;
};

// "xmin,ymin,xmax,ymax" -> the four numbers.
std::array<double, 4> parse_window(const std::string& text) {
  std::array<double, 4> w{};
  std::size_t begin = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t comma = i < 3 ? text.find(',', begin) : text.size();
    bool ok = comma != std::string::npos;
    if (ok) {
      const std::string item = text.substr(begin, comma - begin);
      std::size_t used = 0;
      try {
        w[i] = std::stod(item, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      ok = used != 0 && used == item.size() && std::isfinite(w[i]);
      begin = comma + 1;
    }
    if (!ok) {
      throw InvalidInput("--window: expected xmin,ymin,xmax,ymax (four numbers), got '" + text + "'");
    }
  }
  if (!(w[0] < w[2]) || !(w[1] < w[3])) {
    throw InvalidInput("--window: expected xmin < xmax and ymin < ymax, got '" + text + "'");
  }
  return w;
}

int run_areas(const AreasOptions& o, std::ostream& out, std::ostream& err) {
  const analysis::AreaOptions options = area_options(o.tolerance, o.footprint, o.window);
  Scenario scenario = read_scenario(o.scenario);
  apply_padding(scenario, o.padding);
  check_area_tolerance(scenario, o.tolerance);
  ProgressBar bar(err, "areas", is_terminal(err), o.quiet);
  analysis::AnalysisOptions analysis_options;
  analysis_options.progress = [&bar](const analysis::Progress& p) {
    bar.update(p.stage, p.done, p.total);
  };
  const analysis::World world = analysis::make_world(scenario);
  const analysis::ScenarioAnalysis result =
      analysis::analyze_scenario(scenario, world, analysis_options);
  print_warnings(err, result.warnings);
  const ScenarioAreas areas = compute_scenario_areas(
      scenario, world, result, options, [&bar](const analysis::Progress& p) {
        bar.update("areas", p.done, p.total);
      });
  out << areas_summary(result, areas);
  const std::string path =
      write_output(o.out, "report.json", report_json_with_areas(scenario, result, areas));
  out << "wrote " << path << "\n";
  return kExitDone;
}

}  // namespace

analysis::AreaOptions area_options(double tolerance, const std::string& footprint,
                                   const std::string& window) {
  if (!std::isfinite(tolerance) || tolerance <= 0.0) {
    throw InvalidInput("--tolerance: expected a number > 0, got " + std::to_string(tolerance));
  }
  analysis::AreaOptions options;
  options.area_tolerance = tolerance;
  if (footprint == "hull") {
    options.footprint = analysis::FootprintModel::ConvexHull;
  } else if (footprint == "projection") {
    options.footprint = analysis::FootprintModel::MeshProjection;
  } else {
    throw InvalidInput("--footprint: expected hull or projection, got '" + footprint + "'");
  }
  if (!window.empty()) options.window = parse_window(window);
  return options;
}

void check_area_tolerance(const Scenario& scenario, double tolerance) {
  // From the shape specs: the two largest robot radii, or the largest robot's and the largest
  // round obstacle's.
  const auto round = [](const ShapeSpec& s) {
    const bool r = s.type == ShapeSpec::Type::Disc || s.type == ShapeSpec::Type::Cylinder ||
                   s.type == ShapeSpec::Type::Sphere || s.type == ShapeSpec::Type::Capsule;
    return r ? s.radius : 0.0;
  };
  double first = 0.0, second = 0.0, obstacle = 0.0;
  for (const RobotSpec& r : scenario.robots) {
    // A padding rounds the footprint by it (a circle of that radius for other shapes).
    const double x = round(r.shape) + padding_of(scenario, r);
    if (x > first) {
      second = first;
      first = x;
    } else if (x > second) {
      second = x;
    }
  }
  for (const ObstacleSpec& ob : scenario.obstacles) {
    obstacle = std::max(obstacle, round(ob.shape) + padding_of(scenario, ob));
  }
  const double radius = std::max(first + second, first + obstacle);
  if (radius > 0.0 &&
      analysis::round_footprint_vertices(radius, tolerance) > analysis::kMaxRoundVertices) {
    std::ostringstream os;
    os << "--tolerance: " << tolerance << " m is too fine for the round bodies of "
       << (scenario.source.empty() ? std::string("the scenario") : scenario.source) << " ("
       << radius << " m summed radius): their polygon would need more than "
       << analysis::kMaxRoundVertices << " vertices; use at least "
       << analysis::finest_area_tolerance(radius) << " m";
    throw InvalidInput(os.str());
  }
}

ScenarioAreas compute_scenario_areas(const Scenario& scenario, const analysis::World& world,
                                     const analysis::ScenarioAnalysis& result,
                                     const analysis::AreaOptions& options,
                                     const analysis::ProgressCallback& progress) {
  const std::vector<analysis::Robot>& robots = world.robots;
  const std::vector<analysis::Obstacle>& obstacles = world.obstacles;
  const TimeGrid grid = analysis::scenario_grid(scenario, robots);
  ScenarioAreas out;
  for (const analysis::PairAnalysis& p : result.pairs) {
    if (progress) progress(analysis::Progress{"areas", out.areas.size(), result.pairs.size()});
    out.areas.push_back(
        analysis::compute_collision_area(robots[p.high], robots[p.low], obstacles, grid, options));
    const Vec3 s = robots[p.low].path->point(0.0);
    out.low_starts.emplace_back(s.x(), s.y());
  }
  if (progress) progress(analysis::Progress{"areas", out.areas.size(), result.pairs.size()});
  return out;
}

std::string areas_summary(const analysis::ScenarioAnalysis& result, const ScenarioAreas& areas) {
  std::ostringstream out;
  for (std::size_t i = 0; i < result.pairs.size() && i < areas.areas.size(); ++i) {
    const analysis::PairAnalysis& p = result.pairs[i];
    out << p.high_name << " vs " << p.low_name << ": ";
    if (!areas.areas[i]) {
      out << "no areas\n";
      continue;
    }
    const analysis::CollisionArea& a = *areas.areas[i];
    if (a.status != analysis::AreaStatus::Computed) {
      out << "no areas (" << a.reason << ")\n";
      continue;
    }
    const Vec2 best = a.nearest_free();
    out << "collision area " << a.collision_size() << " m^2 in " << a.collision.size()
        << " component(s); free " << a.free_size() << " m^2 in " << a.free.size()
        << " component(s) within [" << a.window[0] << ", " << a.window[1] << ", " << a.window[2]
        << ", " << a.window[3] << "]";
    for (const analysis::FreeArea& f : a.free) {
      out << (&f == &a.free.front() ? " (" : ", ") << f.polygon.size() << " m^2 "
          << analysis::to_string(f.passes_first) << " first";
    }
    out << (a.free.empty() ? "" : ")") << "; optimal translation [" << best.x() << ", "
        << best.y() << "] (" << best.norm() << " m)\n";
  }
  return out.str();
}

std::string report_json_with_areas(const Scenario& scenario,
                                   const analysis::ScenarioAnalysis& result,
                                   const ScenarioAreas& areas) {
  return report_json(scenario, result, areas.areas, areas.low_starts);
}

void add_areas_command(CLI::App& app, std::function<void(std::function<int()>)> select,
                       std::ostream& out, std::ostream& err) {
  auto options = std::make_shared<AreasOptions>();
  auto* areas = app.add_subcommand(
      "areas", "Collision and non-collision areas of every pair in the translation plane");
  areas->add_option("scenario", options->scenario, "Scenario file (YAML, collmap: 1)")->required();
  areas->add_option("--window", options->window,
                    "xmin,ymin,xmax,ymax of the non-collision areas, m (default: the collision "
                    "area's bounding box grown by 1 m)");
  areas->add_option("--tolerance", options->tolerance,
                    "Distance (m) within which the polygons approximate the collision area")
      ->capture_default_str();
  areas->add_option("--footprint", options->footprint,
                    "Footprint of mesh bodies: projection (the union of the projected triangles; "
                    "within --tolerance) or hull (their convex hull; conservative for non-convex "
                    "outlines, faster)")
      ->capture_default_str();
  areas->add_option("--out", options->out, "Folder for report.json")->capture_default_str();
  add_padding_option(*areas, options->padding);
  areas->add_flag("--quiet", options->quiet, "No progress on stderr");
  areas->callback([options, select, &out, &err] {
    select([options, &out, &err] { return run_areas(*options, out, err); });
  });
}

}  // namespace collmap::cli
