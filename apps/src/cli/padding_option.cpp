// SPDX-License-Identifier: MIT
#include "cli/padding_option.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>

namespace collmap::cli {

void add_padding_option(CLI::App& command, std::string& padding) {
  command.add_option("--padding", padding,
                     "Required clearance of every body, m (replaces the file's top-level "
                     "padding; a body's own padding stays)");
}

std::optional<double> parse_padding(const std::string& padding) {
  if (padding.empty()) return std::nullopt;
  char* end = nullptr;
  const double p = std::strtod(padding.c_str(), &end);
  const bool number = end != padding.c_str() && *end == '\0';
  if (!number || !std::isfinite(p) || p < 0.0 || p > ScenarioLimits::kMaxPadding) {
    throw InvalidInput("--padding: must be a number from 0 to 10 m, got '" + padding + "'");
  }
  return p;
}

void apply_padding(Scenario& scenario, const std::string& padding) {
  if (const std::optional<double> p = parse_padding(padding)) scenario.padding = *p;
}

}  // namespace collmap::cli
