// SPDX-License-Identifier: MIT
// apps/cli: the command line: parsing, one file per subcommand, output files.
#pragma once

#include <collmap/analysis/planning/plan.hpp>
#include <collmap/core/scenario.hpp>

#include <functional>
#include <ostream>
#include <string>

namespace CLI {
class App;
}

namespace collmap::cli {

/// report.json of a plan: schema collmap.report/1 with robots[] (plus each robot's `plan`:
/// method, reason, cost, outcomes, certificate) and a top-level `plan` (the final pairwise
/// check). `pairs` holds the full pair analyses of the resolved scenario when it has at most
/// kPlanPairsLimit robots and is empty (with `pairs_omitted` saying why) otherwise.
std::string plan_report_json(const analysis::Plan& plan);

/// trajectories.csv of a plan: `robot,t,x,y,z,yaw` at every servo sample of every robot from 0 to
/// the latest arrival (s, m, rad).
std::string trajectories_csv(const analysis::Plan& plan);

/// Robots up to which a plan's report holds full pair analyses.
constexpr std::size_t kPlanPairsLimit = 12;

/// Adds `plan SCENARIO [--out DIR] [--jobs N]` and `generate warehouse --robots N --seed S
/// [--policy P] [-o FILE]` to app (select receives the function that runs the parsed one).
void add_plan_commands(CLI::App& app, std::function<void(std::function<int()>)> select,
                       std::ostream& out, std::ostream& err);

}  // namespace collmap::cli
