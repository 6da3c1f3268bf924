// SPDX-License-Identifier: MIT
#include "cli/plot_command.hpp"

#include "cli/output_files.hpp"
#include "figures/plot_figures.hpp"
#include "report/report_reader.hpp"
#include "viewer/fleet_page.hpp"
#include "viewer/view_page.hpp"

#include <collmap/core/error.hpp>


namespace collmap::cli {

std::string run_plot(const PlotOptions& options) {
  std::string svg;
  if (options.figure == "study") {
    if (!options.pair.empty()) {
      throw InvalidInput(
          "--pair: a study holds one pair; --pair applies to --figure paths, map and areas");
    }
    svg = study_figure(read_study(options.input));
  } else if (options.figure == "paths" || options.figure == "map" || options.figure == "areas") {
    const Report report = read_report(options.input);
    const std::size_t pair = find_pair(report, options.pair);
    if (options.figure == "areas") {
      const ReportPair& p = report.pairs[pair];
      const std::string pointer = "/pairs/" + std::to_string(pair) + "/areas";
      if (!p.areas) {
        const std::string scenario = report.scenario.empty() ? "SCENARIO" : report.scenario;
        throw InvalidInput(report.file + ": " + pointer + ": missing (the areas of " + p.high +
                           " and " + p.low + "); run `collmap areas " + scenario +
                           " --out DIR` and plot DIR/report.json");
      }
      if (p.areas->status != "computed") {
        throw InvalidInput(report.file + ": " + pointer + "/status: \"" + p.areas->status +
                           "\": no areas to draw" +
                           (p.areas->reason.empty() ? std::string() : " (" + p.areas->reason + ")"));
      }
      svg = areas_figure(report, pair);
    } else {
      svg = options.figure == "paths" ? paths_figure(report, pair) : map_figure(report, pair);
    }
  } else {
    throw InvalidInput("--figure: expected paths, map, areas or study, got '" + options.figure +
                       "'");
  }
  const std::string path = options.output.empty() ? options.figure + ".svg" : options.output;
  write_text_file(path, svg);
  return path;
}

std::string run_view(const ViewOptions& options) {
  if (is_plan_report(options.input)) {
    if (!options.pair.empty()) {
      throw InvalidInput("--pair: a plan report is shown as a fleet; pick a robot on the page");
    }
    write_text_file(options.output, fleet_page(options.input));
    return options.output;
  }
  const Report report = read_report(options.input);
  const std::size_t pair = report.pairs.empty() && options.pair.empty()
                               ? 0
                               : find_pair(report, options.pair);
  write_text_file(options.output, view_page(report, pair));
  return options.output;
}

}  // namespace collmap::cli
