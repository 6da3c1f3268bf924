// SPDX-License-Identifier: MIT
// apps/cli: the command line: parsing, one file per subcommand, output files.
#pragma once

#include "cli/plot_command.hpp"

#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/pair/velocity_study.hpp>
#include <collmap/core/scenario.hpp>

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace collmap::cli {

/// The indices (high, low) of `study velocity --pair HIGH,LOW` in scenario; "" gives (0, 1).
/// Throws InvalidInput ("--pair: ...") for a scenario of fewer than 2 robots, text that is not
/// two names of the scenario, or names out of priority order.
std::pair<std::size_t, std::size_t> study_pair(const Scenario& scenario, const std::string& pair);

/// The factors of `study velocity --factors`: comma-separated numbers > 0. Throws InvalidInput
/// ("--factors: ...") for an empty text, an empty item or an item that is not such a number.
std::vector<double> study_factors(const std::string& text);

/// The velocity study of the pair (high, low) of scenario (world: its built robots and
/// obstacles) at the speed factors of its high robot, as `study velocity` runs it: the
/// scenario's work budget checked first (InvalidInput naming file, line and key), then
/// analysis::velocity_study with the scenario's obstacles.
std::vector<analysis::VelocityStudyRow> study_rows(const Scenario& scenario,
                                                   const analysis::World& world,
                                                   std::size_t high, std::size_t low,
                                                   const std::vector<double>& factors);

/// The subcommands of collmap: their options, and what runs once parsing is done.
class Commands {
 public:
  /// Output goes to out, diagnostics to err.
  Commands(std::ostream& out, std::ostream& err) : out_(out), err_(err) {}

  /// Adds every subcommand to app.
  void add_to(CLI::App& app);
  /// Runs the subcommand that was parsed; returns the exit code.
  int run_selected();

 private:
  int analyze();
  int demo();
  int plot();
  int view();
  int study_velocity();
  int version();

  std::ostream& out_;
  std::ostream& err_;
  std::function<int()> selected_;
  std::string scenario_;
  std::string padding_;  // --padding of analyze, as given
  std::string analyze_out_ = "collmap-out";
  std::string demo_out_ = "collmap-demo";
  std::string study_out_ = "collmap-out";
  bool json_ = false;
  bool quiet_ = false;
  unsigned jobs_ = 1;  // --jobs of analyze: threads per pair region
  std::string factors_ = "0.5,0.75,1,1.25,1.5";
  std::string pair_;
  PlotOptions plot_;
  ViewOptions view_;
};

}  // namespace collmap::cli
