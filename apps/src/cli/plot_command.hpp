// SPDX-License-Identifier: MIT
// apps/cli: the command line: parsing, one file per subcommand, output files.
#pragma once

#include <string>

namespace collmap::cli {

/// Options of `collmap plot`.
struct PlotOptions {
  std::string input;            //!< report.json, or study.json for the study figure
  std::string figure = "paths"; //!< "paths", "map", "areas" (needs pairs[].areas) or "study"
  std::string pair;             //!< "HIGH,LOW"; "" = the report's first pair
  std::string output;           //!< the SVG file; "" = "<figure>.svg"
};

/// Runs `collmap plot`: reads the input, draws the figure and writes it. Returns the path written.
/// Throws IoError when a file cannot be read or written and InvalidInput for bad input (for
/// "areas": a pair without pairs[].areas, or areas that were not computed).
std::string run_plot(const PlotOptions& options);

/// Options of `collmap view`.
struct ViewOptions {
  std::string input;               //!< report.json
  std::string pair;                //!< "HIGH,LOW" shown first; "" = the report's first pair
  std::string output = "view.html"; //!< the HTML file
};

/// Runs `collmap view`: writes the self-contained viewer page of a report. Returns the path
/// written. Throws as run_plot.
std::string run_view(const ViewOptions& options);

}  // namespace collmap::cli
