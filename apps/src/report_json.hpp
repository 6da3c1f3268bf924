// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/analysis/pair_analysis.hpp>
#include <collmap/analysis/velocity_study.hpp>
#include <collmap/core/scenario.hpp>

#include <string>
#include <vector>

namespace collmap::cli {

/// The report of a scenario analysis as JSON text, schema "collmap.report/1" (DESIGN.md).
std::string report_json(const Scenario& scenario, const analysis::ScenarioAnalysis& result);

/// A velocity study as JSON text (schema "collmap.study/1").
std::string study_json(const Scenario& scenario, const std::string& high, const std::string& low,
                       const std::vector<analysis::VelocityStudyRow>& rows);

/// A velocity study as CSV: factor, collides, box, paper d1..d4, exact d1..d4, preferred case.
std::string study_csv(const std::vector<analysis::VelocityStudyRow>& rows);

}  // namespace collmap::cli
