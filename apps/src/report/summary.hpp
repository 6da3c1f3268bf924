// SPDX-License-Identifier: MIT
// apps/report: the report: report.json written and read back, the text summary.
#pragma once

#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/velocity_study.hpp>
#include <collmap/core/scenario.hpp>

#include <string>
#include <vector>

namespace collmap::cli {

/// The readable summary of an analysis that `collmap analyze` and `collmap demo` print.
std::string summary_text(const Scenario& scenario, const analysis::ScenarioAnalysis& result);

/// The velocity-study table that `collmap study velocity` prints.
std::string study_text(const std::string& high, const std::string& low,
                       const std::vector<analysis::VelocityStudyRow>& rows);

}  // namespace collmap::cli
