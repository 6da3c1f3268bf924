// SPDX-License-Identifier: MIT
// apps/cli: the command line: parsing, one file per subcommand, output files.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace collmap::cli {

/// Writes text to the file path, creating its folder; throws IoError on failure.
void write_text_file(const std::string& path, const std::string& text);

/// Writes text to dir/name (creating dir); throws IoError on failure. Returns the path written.
std::string write_output(const std::string& dir, const std::string& name, const std::string& text);

/// Writes each warning to err as "collmap: warning: <warning>" (one line each).
void print_warnings(std::ostream& err, const std::vector<std::string>& warnings);

}  // namespace collmap::cli
