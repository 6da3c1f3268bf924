// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <iosfwd>

namespace CLI {
class App;
}

namespace collmap::cli {

/// Adds `areas SCENARIO [--window xmin,ymin,xmax,ymax] [--tolerance 1e-3] [--out DIR]` to app:
/// every pair's collision and non-collision areas in the translation plane (CGAL), written to
/// DIR/report.json as pairs[].areas, with a summary (sizes in m^2, components, the optimal
/// translation) on out. When the subcommand is parsed, select receives the function that runs it
/// (returning the exit code; it throws collmap::Error for bad input, like the other commands).
void add_areas_command(CLI::App& app, std::function<void(std::function<int()>)> select,
                       std::ostream& out);

}  // namespace collmap::cli
