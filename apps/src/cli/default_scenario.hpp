// SPDX-License-Identifier: MIT
// apps/cli: the command line: parsing, one file per subcommand, output files.
#pragma once

#include <string>

namespace collmap::cli {

/// The embedded default scenario (the paper's simulation, data/scenarios/paper_table1.yaml).
const std::string& default_scenario_text();

}  // namespace collmap::cli
