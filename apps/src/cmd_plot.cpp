// SPDX-License-Identifier: MIT
#include "cmd_plot.hpp"

#include "plot_figures.hpp"
#include "report_reader.hpp"
#include "view_page.hpp"

#include <collmap/core/error.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace collmap::cli {

void write_text_file(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) {
      throw IoError(parent.string() + ": cannot create the output folder (" + ec.message() + ")");
    }
  }
  std::ofstream f(path, std::ios::binary);
  f << text;
  f.close();
  if (!f) throw IoError(path + ": cannot write (" + std::strerror(errno) + ")");
}

std::string run_plot(const PlotOptions& options) {
  std::string svg;
  if (options.figure == "study") {
    if (!options.pair.empty()) {
      throw InvalidInput("--pair: a study holds one pair; --pair applies to --figure paths and map");
    }
    svg = study_figure(read_study(options.input));
  } else if (options.figure == "paths" || options.figure == "map") {
    const Report report = read_report(options.input);
    const std::size_t pair = find_pair(report, options.pair);
    svg = options.figure == "paths" ? paths_figure(report, pair) : map_figure(report, pair);
  } else {
    throw InvalidInput("--figure: expected paths, map or study, got '" + options.figure + "'");
  }
  const std::string path = options.output.empty() ? options.figure + ".svg" : options.output;
  write_text_file(path, svg);
  return path;
}

std::string run_view(const ViewOptions& options) {
  const Report report = read_report(options.input);
  const std::size_t pair = report.pairs.empty() && options.pair.empty()
                               ? 0
                               : find_pair(report, options.pair);
  write_text_file(options.output, view_page(report, pair));
  return options.output;
}

}  // namespace collmap::cli
