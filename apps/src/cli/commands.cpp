// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"

#include "cli/areas_command.hpp"
#include "cli/compare_command.hpp"
#include "cli/default_scenario.hpp"
#include "cli/exit_code.hpp"
#include "cli/output_files.hpp"
#include "cli/padding_option.hpp"
#include "cli/plan_command.hpp"
#include "cli/progress.hpp"
#include "figures/plot_figures.hpp"
#include "report/report_json.hpp"
#include "report/report_reader.hpp"
#include "report/summary.hpp"
#include "viewer/view_page.hpp"

#include <collmap/analysis/library_versions.hpp>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/velocity_study.hpp>
#include <collmap/analysis/pair/work_budget.hpp>
#include <collmap/analysis/planning/coordination.hpp>
#include <collmap/analysis/planning/space_time_planner.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/scenario.hpp>
#include <collmap/shapes/library_versions.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

namespace collmap::cli {

std::pair<std::size_t, std::size_t> study_pair(const Scenario& s, const std::string& pair) {
  if (s.robots.size() < 2) {
    throw InvalidInput(s.source + ": robots: a study needs at least 2 robots, got " +
                       std::to_string(s.robots.size()));
  }
  if (pair.empty()) return {0, 1};
  const auto comma = pair.find(',');
  if (comma == std::string::npos) {
    throw InvalidInput("--pair: expected HIGH,LOW (two robot names), got '" + pair + "'");
  }
  const std::string names[2] = {pair.substr(0, comma), pair.substr(comma + 1)};
  std::size_t idx[2];
  for (int i = 0; i < 2; ++i) {
    idx[i] = s.robots.size();
    for (std::size_t r = 0; r < s.robots.size(); ++r) {
      if (s.robots[r].name == names[i]) idx[i] = r;
    }
    if (idx[i] == s.robots.size()) {
      throw InvalidInput("--pair: no robot named '" + names[i] + "' in " + s.source);
    }
  }
  if (idx[0] >= idx[1]) {
    throw InvalidInput("--pair: '" + names[0] + "' must come before '" + names[1] +
                       "' in priority order");
  }
  return {idx[0], idx[1]};
}

std::vector<double> study_factors(const std::string& text) {
  if (text.empty()) throw InvalidInput("--factors: expected at least one factor");
  std::vector<double> out;
  // Every comma separates two items: "1," and "1,,2" hold an empty item, which is refused.
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    begin = comma + 1;
    std::size_t used = 0;
    double f = 0.0;
    try {
      f = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(f) || f <= 0.0) {
      throw InvalidInput("--factors: expected numbers > 0 separated by commas, got '" + item + "'");
    }
    out.push_back(f);
  }
  return out;
}

std::vector<analysis::VelocityStudyRow> study_rows(const Scenario& scenario,
                                                   const analysis::World& world,
                                                   std::size_t high, std::size_t low,
                                                   const std::vector<double>& factors) {
  // The scenario's own work first, so that a servo period or timing that asks for too many
  // samples is refused as `analyze` refuses it, naming file, line and key.
  analysis::check_analysis_work(scenario, world.robots, {{high, low}});
  return analysis::velocity_study(world.robots, high, low, scenario.servo_period, factors, 10.0,
                                  world.obstacles);
}

namespace {

// The speed factors of the demo's velocity study: around the paper's standard situation (f = 1),
// slower and faster, as in its Figs. 10-15.
const std::vector<double> kDemoFactors = {0.85, 0.9, 1.0, 1.1, 1.2};

}  // namespace

void Commands::add_to(CLI::App& app) {
  add_areas_command(app, [this](std::function<int()> f) { selected_ = std::move(f); }, out_,
                    err_);
  add_plan_commands(app, [this](std::function<int()> f) { selected_ = std::move(f); }, out_,
                    err_);
  add_compare_command(app, [this](std::function<int()> f) { selected_ = std::move(f); }, out_,
                      err_);
  auto* analyze = app.add_subcommand("analyze", "Analyse every pair of a scenario file");
  analyze->add_option("scenario", scenario_, "Scenario file (YAML, collmap: 1)")->required();
  analyze->add_option("--out", analyze_out_, "Folder for report.json")->capture_default_str();
  analyze->add_flag("--json", json_, "Print the report as JSON instead of the summary");
  add_padding_option(*analyze, padding_);
  analyze->add_option("--jobs", jobs_,
                      "Threads that solve the samples of each mesh or polygon pair's region (the "
                      "same report as with 1)")
      ->check(CLI::Range(1u, analysis::kMaxRegionJobs))
      ->capture_default_str();
  analyze->add_flag("--quiet", quiet_, "No progress on stderr");
  analyze->callback([this] { selected_ = [this] { return this->analyze(); }; });

  auto* demo = app.add_subcommand("demo", "Analyse the paper's simulation (embedded scenario)");
  demo->add_option("--out", demo_out_, "Folder for the outputs")->capture_default_str();
  demo->callback([this] { selected_ = [this] { return this->demo(); }; });

  auto* study = app.add_subcommand("study", "Parameter studies");
  study->require_subcommand(1);
  auto* velocity = study->add_subcommand(
      "velocity", "Scale the high robot's speed by factors f and compare the four translations");
  velocity->add_option("scenario", scenario_, "Scenario file (YAML, collmap: 1)")->required();
  velocity->add_option("--factors", factors_, "Speed factors f, comma separated")->capture_default_str();
  velocity->add_option("--pair", pair_, "HIGH,LOW robot names (default: the first two)");
  velocity->add_option("--out", study_out_, "Folder for study.csv and study.json")->capture_default_str();
  velocity->callback([this] { selected_ = [this] { return this->study_velocity(); }; });

  auto* plot = app.add_subcommand(
      "plot",
      "Draw a figure of a report (paths, collision map, areas) or of a velocity study as SVG");
  plot->add_option("input", plot_.input,
                   "report.json (paths, map; areas: written by `collmap areas`), or study.json "
                   "of `collmap study velocity` (study)")
      ->required();
  plot->add_option("--figure", plot_.figure,
                   "paths: the robots' paths and the translations of the low robot's path; "
                   "map: the collision map; areas: the collision and non-collision areas of the "
                   "low robot's start point; study: distances against the speed factor")
      ->check(CLI::IsMember({"paths", "map", "areas", "study"}))
      ->capture_default_str();
  plot->add_option("--pair", plot_.pair, "HIGH,LOW robot names (default: the report's first pair)");
  plot->add_option("-o,--output", plot_.output, "The SVG file to write (default: FIGURE.svg)");
  plot->callback([this] { selected_ = [this] { return this->plot(); }; });

  auto* view = app.add_subcommand(
      "view", "Write a self-contained HTML page that animates a report and its avoidance results");
  view->add_option("input", view_.input, "report.json")->required();
  view->add_option("--pair", view_.pair, "HIGH,LOW robot names shown first (default: the first pair)");
  view->add_option("-o,--output", view_.output, "The HTML file to write")->capture_default_str();
  view->callback([this] { selected_ = [this] { return this->view(); }; });

  auto* version = app.add_subcommand("version", "Print the versions of collmap and its libraries");
  version->callback([this] { selected_ = [this] { return this->version(); }; });
}

int Commands::run_selected() { return selected_ ? selected_() : kExitBadInput; }

int Commands::analyze() {
  Scenario scenario = read_scenario(scenario_);
  apply_padding(scenario, padding_);
  const analysis::World world = analysis::make_world(scenario);
  // The OMPL space-time planner is the fallback when no collision-map method is accepted.
  ProgressBar bar(err_, "analyze", is_terminal(err_), quiet_);
  analysis::AnalysisOptions options;
  options.region.jobs = jobs_;
  options.progress = [&bar](const analysis::Progress& p) { bar.update(p.stage, p.done, p.total); };
  const analysis::ScenarioAnalysis result =
      analysis::analyze_scenario(scenario, world, options, analysis::space_time_fallback());
  print_warnings(err_, result.warnings);
  const std::string report = report_json(scenario, result);
  const std::string path = write_output(analyze_out_, "report.json", report);
  if (json_) {
    out_ << report;
  } else {
    out_ << summary_text(scenario, result) << "\nreport: " << path << "\n";
  }
  return kExitDone;
}

int Commands::demo() {
  const Scenario scenario = parse_scenario(default_scenario_text(), "paper_table1.yaml");
  const analysis::World world = analysis::make_world(scenario);
  const analysis::ScenarioAnalysis result = analysis::analyze_scenario(scenario, world, {});
  // The report holds the areas of the pair, as `collmap areas` writes them.
  const ScenarioAreas areas = compute_scenario_areas(scenario, world, result);
  const std::string report_text = report_json_with_areas(scenario, result, areas);
  const std::string path = write_output(demo_out_, "report.json", report_text);
  write_output(demo_out_, "scenario.yaml", default_scenario_text());
  // The velocity study of the pair, as `collmap study velocity` writes it.
  const auto [high, low] = study_pair(scenario, "");
  const std::string study_text_json =
      study_json(scenario, world.robots[high].name, world.robots[low].name,
                 study_rows(scenario, world, high, low, kDemoFactors));
  const std::string study_path = write_output(demo_out_, "study.json", study_text_json);
  // The figures and the viewer draw the report and the study as written (the model that `plot`
  // and `view` read from the files), here from the text in memory.
  const Report report = parse_report(report_text, path);
  const std::string paths = write_output(demo_out_, "paths.svg", paths_figure(report, 0));
  const std::string map = write_output(demo_out_, "map.svg", map_figure(report, 0));
  const std::string areas_svg = write_output(demo_out_, "areas.svg", areas_figure(report, 0));
  const std::string study_svg = write_output(demo_out_, "study.svg",
                                             study_figure(parse_study(study_text_json, study_path)));
  const std::string page = write_output(demo_out_, "view.html", view_page(report, 0));
  out_ << "collmap demo: the paper's simulation (Table 1), built in\n\n"
       << summary_text(scenario, result) << "\n"
       << areas_summary(result, areas) << "\nreport: " << path << "\npaths figure: " << paths
       << "\ncollision map: " << map << "\nareas figure: " << areas_svg
       << "\nvelocity study: " << study_path << "\nstudy figure: " << study_svg
       << "\nviewer: " << page << "\n";
  return kExitDone;
}

int Commands::plot() {
  const std::string path = run_plot(plot_);
  out_ << "figure: " << path << "\n";
  return kExitDone;
}

int Commands::view() {
  const std::string path = run_view(view_);
  out_ << "viewer: " << path << "\n";
  return kExitDone;
}

int Commands::study_velocity() {
  const Scenario scenario = read_scenario(scenario_);
  const std::vector<double> factors = study_factors(factors_);
  const auto [high, low] = study_pair(scenario, pair_);
  const analysis::World world = analysis::make_world(scenario);
  print_warnings(err_, analysis::scenario_warnings(scenario, world.robots, world.obstacles));
  const auto rows = study_rows(scenario, world, high, low, factors);
  const std::string& hn = world.robots[high].name;
  const std::string& ln = world.robots[low].name;
  const std::string csv = write_output(study_out_, "study.csv", study_csv(rows));
  write_output(study_out_, "study.json", study_json(scenario, hn, ln, rows));
  out_ << study_text(hn, ln, rows) << "\nstudy: " << csv << "\n";
  return kExitDone;
}

int Commands::version() {
  out_ << "collmap 0.1.0\n"
       << shapes::geometry_library_versions() << ", " << analysis::analysis_library_versions()
       << "\n";
  return kExitDone;
}

}  // namespace collmap::cli
