// SPDX-License-Identifier: MIT
// apps/cli: the command line: parsing, one file per subcommand, output files.
#pragma once

#include <collmap/core/scenario.hpp>

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace collmap::cli {

/// Adds `--padding P` (m) to a subcommand: it replaces the scenario files' top-level `padding`
/// (bodies with their own padding keep it). The text is kept as given and checked by
/// apply_padding.
void add_padding_option(CLI::App& command, std::string& padding);

/// The value of `--padding`, m (nullopt when it was not given). Throws InvalidInput
/// ("--padding: ...") for a value that is not a number from 0 to ScenarioLimits::kMaxPadding m.
std::optional<double> parse_padding(const std::string& padding);

/// Sets scenario.padding from the text of `--padding` (nothing when it is empty). Throws like
/// parse_padding.
void apply_padding(Scenario& scenario, const std::string& padding);

}  // namespace collmap::cli
