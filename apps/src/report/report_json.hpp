// SPDX-License-Identifier: MIT
// apps/report: the report: report.json written and read back, the text summary.
#pragma once

#include <collmap/analysis/areas/collision_area.hpp>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/velocity_study.hpp>
#include <collmap/core/scenario.hpp>

#include <optional>
#include <string>
#include <vector>

namespace collmap::cli {

/// The report of a scenario analysis as JSON text, schema "collmap.report/1"
/// (data/schema/report.schema.json, docs/report-format.md).
std::string report_json(const Scenario& scenario, const analysis::ScenarioAnalysis& result);

/// The same report with pairs[i].areas from areas[i] (same order as result.pairs; an area of
/// std::nullopt adds no key); low_starts[i] is pair i's low robot's start (xy, m), for the free
/// areas' start_points.
std::string report_json(const Scenario& scenario, const analysis::ScenarioAnalysis& result,
                        const std::vector<std::optional<analysis::CollisionArea>>& areas,
                        const std::vector<Vec2>& low_starts);

/// A velocity study as JSON text (schema "collmap.study/1").
std::string study_json(const Scenario& scenario, const std::string& high, const std::string& low,
                       const std::vector<analysis::VelocityStudyRow>& rows);

/// A velocity study as CSV: factor, collides, box, paper d1..d4, exact d1..d4, preferred case.
std::string study_csv(const std::vector<analysis::VelocityStudyRow>& rows);

}  // namespace collmap::cli
