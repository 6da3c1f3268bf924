// SPDX-License-Identifier: MIT
#include "cli/progress.hpp"

#include <unistd.h>

#include <iostream>
#include <ostream>

namespace collmap::cli {

bool is_terminal(const std::ostream& err) {
  return &err == &std::cerr && isatty(STDERR_FILENO) != 0;
}

ProgressBar::ProgressBar(std::ostream& err, std::string command, bool terminal, bool quiet)
    : err_(err), command_(std::move(command)), on_(terminal && !quiet) {}

ProgressBar::~ProgressBar() {
  if (open_) err_ << "\n" << std::flush;
}

std::string ProgressBar::line(const std::string& command, const std::string& stage,
                              std::size_t done, std::size_t total) {
  constexpr std::size_t kWidth = 30;
  const std::size_t filled = total == 0 ? kWidth : kWidth * std::min(done, total) / total;
  const std::string count = std::to_string(done) + "/" + std::to_string(total);
  const std::string total_text = std::to_string(total);
  // The count padded to its final width, so that the bar does not move.
  const std::size_t width = 2 * total_text.size() + 1;
  return "collmap " + command + ": " + stage + " " +
         std::string(width > count.size() ? width - count.size() : 0, ' ') + count + " [" +
         std::string(filled, '#') + std::string(kWidth - filled, ' ') + "]";
}

void ProgressBar::update(const std::string& stage, std::size_t done, std::size_t total) {
  if (!on_) return;
  const auto now = std::chrono::steady_clock::now();
  const bool new_stage = stage != stage_;
  const bool last = done >= total;
  if (!new_stage && !open_) return;  // this stage's line is finished
  if (!new_stage && !last && now - last_ < std::chrono::milliseconds(100)) return;
  if (new_stage && open_) err_ << "\n";
  stage_ = stage;
  last_ = now;
  err_ << "\r" << line(command_, stage, done, total);
  open_ = !last;
  if (last) err_ << "\n";
  err_ << std::flush;
}

}  // namespace collmap::cli
