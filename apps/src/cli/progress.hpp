// SPDX-License-Identifier: MIT
// apps/cli: the command line: parsing, one file per subcommand, output files.
#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace collmap::cli {

/// True when `err` is the process's stderr and that is a terminal.
bool is_terminal(const std::ostream& err);

/// The progress of a long command on stderr: one line per stage, redrawn in place ("\r") with
/// a bar and a count when stderr is a terminal; nothing otherwise, or when quiet. Results on
/// stdout are never touched.
class ProgressBar {
 public:
  /// Draws to `err` when `terminal` and not `quiet`; `command` starts the line ("plan").
  ProgressBar(std::ostream& err, std::string command, bool terminal, bool quiet);
  /// Ends an unfinished line.
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// `done` of `total` steps of `stage`; redrawn at most every 0.1 s, and at every stage's
  /// first and last step.
  void update(const std::string& stage, std::size_t done, std::size_t total);

  /// The line drawn for a stage: "collmap plan: robots  523/1000 [#########           ]".
  static std::string line(const std::string& command, const std::string& stage, std::size_t done,
                          std::size_t total);

 private:
  std::ostream& err_;
  std::string command_;
  bool on_ = false;
  bool open_ = false;  // a line is drawn and not ended
  std::string stage_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace collmap::cli
