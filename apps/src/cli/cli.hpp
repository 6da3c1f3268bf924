// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace collmap::cli {

/// Exit codes of the collmap command.
enum ExitCode : int {
  kExitDone = 0,         //!< done
  kExitFailed = 1,       //!< the analysis failed
  kExitBadInput = 2,     //!< bad input or usage
};

/// Runs the collmap command with args (args[0] is the program name); writes results to out and
/// errors to err; returns the exit code. Never calls exit().
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// The embedded default scenario (the paper's simulation, data/scenarios/paper_table1.yaml).
const std::string& default_scenario_text();

}  // namespace collmap::cli
