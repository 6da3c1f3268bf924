// SPDX-License-Identifier: MIT
// apps/cli: the command line: parsing, one file per subcommand, output files.
#pragma once

#include "cli/plot_command.hpp"

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace collmap::cli {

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
  std::string factors_ = "0.5,0.75,1,1.25,1.5";
  std::string pair_;
  PlotOptions plot_;
  ViewOptions view_;
};

}  // namespace collmap::cli
