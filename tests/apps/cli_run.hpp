// SPDX-License-Identifier: MIT
#pragma once

#include "cli/cli.hpp"

#include <sstream>
#include <string>
#include <vector>

namespace collmap::cli {

/// What one in-process run of the collmap command produced.
struct CliRun {
  int code = -1;    //!< exit code
  std::string out;  //!< everything written to stdout
  std::string err;  //!< everything written to stderr
};

/// Runs `collmap <args...>` in-process through cli::run.
inline CliRun run_collmap(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"collmap"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::ostringstream out, err;
  CliRun r;
  r.code = run(argv, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

/// The report schema, data/schema/report.schema.json.
inline std::string report_schema_file() { return COLLMAP_DATA_DIR "/schema/report.schema.json"; }

/// A scenario file of data/scenarios.
inline std::string scenario_file(const std::string& name) {
  return COLLMAP_DATA_DIR "/scenarios/" + name;
}

}  // namespace collmap::cli
