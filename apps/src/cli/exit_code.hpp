// SPDX-License-Identifier: MIT
// apps/cli: the command line: parsing, one file per subcommand, output files.
#pragma once

namespace collmap::cli {

/// Exit codes of the collmap command.
enum ExitCode : int {
  kExitDone = 0,         //!< done
  kExitFailed = 1,       //!< the analysis failed
  kExitBadInput = 2,     //!< bad input or usage
};

}  // namespace collmap::cli
