// SPDX-License-Identifier: MIT
#include "fuzz/fuzz_inputs.hpp"

#include "report/report_reader.hpp"

#include <collmap/core/error.hpp>

#include <string>

namespace collmap::fuzz {

void report_input(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const cli::Report report = cli::parse_report(text, "fuzz/report.json");
    // Pair lookup by names is what `plot --pair` does with a report that was read.
    if (!report.pairs.empty()) {
      (void)cli::find_pair(report, report.pairs.front().high + "," + report.pairs.front().low);
    }
  } catch (const InvalidInput&) {
  }
  if (size > 0 && (data[0] & 1) != 0) {
    try {
      (void)cli::parse_study(text, "fuzz/study.json");
    } catch (const InvalidInput&) {
    }
  }
}

}  // namespace collmap::fuzz
