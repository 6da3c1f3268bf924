// SPDX-License-Identifier: MIT
// apps/cli: the command line: parsing, one file per subcommand, output files.
#pragma once

#include "cli/exit_code.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace collmap::cli {

/// Runs the collmap command with args (args[0] is the program name); writes results to out and
/// errors to err; returns the exit code. Never calls exit().
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace collmap::cli
