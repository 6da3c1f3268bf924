// SPDX-License-Identifier: MIT
#include "cli/plan_command.hpp"

#include "cli/exit_code.hpp"
#include "cli/output_files.hpp"
#include "report/report_json.hpp"
#include "studies/warehouse_generator.hpp"

#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/work_budget.hpp>
#include <collmap/analysis/planning/space_time_planner.hpp>
#include <collmap/core/error.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

namespace collmap::cli {

namespace {

using nlohmann::json;

json robot_plan_json(const analysis::PlannedRobot& r, const std::vector<RobotSpec>& specs) {
  const analysis::Resolution& res = r.resolution;
  json outcomes = json::array();
  for (const analysis::MethodOutcome& o : res.outcomes) {
    json j = {{"method", analysis::to_string(o.method)}, {"accepted", o.accepted}, {"reason", o.reason}};
    j["cost"] = o.accepted ? json(o.cost) : json(nullptr);
    outcomes.push_back(std::move(j));
  }
  json avoided = json::array();
  for (std::size_t j : r.avoided) avoided.push_back(specs[j].name);
  return {{"collided", res.collided},
          {"resolved", res.resolved},
          {"chosen", {{"method", res.method ? json(analysis::to_string(*res.method)) : json(nullptr)},
                      {"reason", res.reason}}},
          {"cost", res.resolved ? json(res.cost) : json(nullptr)},
          {"delay", res.delay},
          {"translation", json::array({res.translation.x(), res.translation.y()})},
          {"outcomes", std::move(outcomes)},
          {"avoided", std::move(avoided)},
          {"certified", res.certificate.certified},
          {"min_clearance", res.certificate.min_clearance}};
}

}  // namespace

std::string plan_report_json(const analysis::Plan& plan) {
  json report;
  // The pair analyses when there are few robots and they fit the work budget.
  std::optional<std::string> too_much;
  std::optional<analysis::World> world;
  if (plan.resolved.robots.size() <= kPlanPairsLimit) {
    world = analysis::make_world(plan.resolved);
    too_much = analysis::analysis_work_problem(plan.resolved, world->robots,
                                               analysis::all_pairs(world->robots.size()));
  }
  if (world && !too_much) {
    const analysis::ScenarioAnalysis result =
        analysis::analyze_scenario(plan.resolved, *world, {});
    report = json::parse(report_json(plan.resolved, result));
  } else {
    report["schema"] = "collmap.report/1";
    report["servo_period"] = plan.resolved.servo_period;
    json robots = json::array();
    for (std::size_t i = 0; i < plan.robots.size(); ++i) {
      const analysis::Resolution& res = plan.robots[i].resolution;
      const double arrival = res.timing->arrival_time();
      robots.push_back({{"name", plan.robots[i].name},
                        {"length", res.path->length()},
                        {"duration", arrival - res.timing->start_time()},
                        {"arrival_time", arrival}});
    }
    report["robots"] = std::move(robots);
    report["pairs"] = json::array();
    report["pairs_omitted"] =
        too_much ? "the pair analyses exceed the work budget (" + *too_much +
                       "): plan.certificate holds the pairwise check"
                 : "more than " + std::to_string(kPlanPairsLimit) +
                       " robots: plan.certificate holds the pairwise check";
  }
  for (std::size_t i = 0; i < plan.robots.size(); ++i) {
    report["robots"][i]["plan"] = robot_plan_json(plan.robots[i], plan.resolved.robots);
  }
  const analysis::PlanCertificate& c = plan.certificate;
  json failures = json::array();
  for (const std::string& f : c.failures) failures.push_back(f);
  report["plan"] = {{"all_certified", c.all_certified},
                    {"pairs_possible", c.pairs_possible},
                    {"pairs_checked", c.pairs_checked},
                    {"pairs_certified", c.pairs_certified},
                    {"min_clearance", c.pairs_checked > 0 ? json(c.min_clearance) : json(nullptr)},
                    {"failures", std::move(failures)},
                    {"broad_phase_pairs", plan.broad_phase_pairs}};
  return report.dump(1) + "\n";
}

std::string trajectories_csv(const analysis::Plan& plan) {
  double t_end = 0.0;
  for (const analysis::PlannedRobot& r : plan.robots) {
    t_end = std::max(t_end, r.resolution.timing->arrival_time());
  }
  const TimeGrid grid(plan.resolved.servo_period, t_end);
  std::string out = "robot,t,x,y,z,yaw\n";
  const std::vector<analysis::Robot> robots = analysis::make_robots(plan.resolved);
  char line[256];
  for (const analysis::Robot& r : robots) {
    const paths::Trajectory tr = r.trajectory();
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const double t = grid.time(k);
      const paths::Pose p = tr.pose(t);
      const int n = std::snprintf(line, sizeof line, ",%.10g,%.10g,%.10g,%.10g,%.10g\n", t,
                                  p.position.x(), p.position.y(), p.position.z(), p.yaw);
      out += r.name;
      out.append(line, static_cast<std::size_t>(n));
    }
  }
  return out;
}

namespace {

struct PlanArgs {
  std::string scenario;
  std::string out = "collmap-plan";
  unsigned jobs = 1;
};

struct GenerateArgs {
  std::size_t robots = 100;
  std::uint64_t seed = 1;
  std::string policy = "delay";
  std::string output = "warehouse.yaml";
};

int run_plan(const PlanArgs& a, std::ostream& out, std::ostream& err) {
  const Scenario scenario = read_scenario(a.scenario);
  analysis::PlanOptions options;
  options.jobs = a.jobs;
  options.fallback = analysis::space_time_fallback();
  const auto t0 = std::chrono::steady_clock::now();
  const analysis::Plan plan = analysis::plan_scenario(scenario, options);
  print_warnings(err, plan.warnings);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Scenario resolved = plan.resolved;
  const std::string yaml = write_output(a.out, "resolved.yaml", format_scenario(resolved));
  const std::string report = write_output(a.out, "report.json", plan_report_json(plan));
  const std::string csv = write_output(a.out, "trajectories.csv", trajectories_csv(plan));
  std::size_t changed = 0, unresolved = 0;
  for (const analysis::PlannedRobot& r : plan.robots) {
    if (!r.resolution.resolved) {
      ++unresolved;
    } else if (r.resolution.method != analysis::Method::None) {
      ++changed;
    }
  }
  const analysis::PlanCertificate& c = plan.certificate;
  out << "plan of " << plan.robots.size() << " robots in " << seconds << " s: " << changed
      << " changed, " << unresolved << " unresolved\n";
  for (const analysis::PlannedRobot& r : plan.robots) {
    if (plan.robots.size() > 20 && r.resolution.method == analysis::Method::None) continue;
    out << "  " << r.name << ": "
        << (r.resolution.method ? analysis::to_string(*r.resolution.method) : "UNRESOLVED") << " ("
        << r.resolution.reason << ")\n";
  }
  out << "certificate: " << c.pairs_certified << " of " << c.pairs_checked
      << " pairs that can meet certified collision-free (" << c.pairs_possible
      << " pairs in all)";
  if (c.pairs_checked > 0) out << ", min clearance " << c.min_clearance << " m";
  out << (c.all_certified ? "" : "; NOT all certified") << "\n"
      << "resolved scenario: " << yaml << "\nreport: " << report << "\ntrajectories: " << csv
      << "\n";
  return c.all_certified ? kExitDone : kExitFailed;
}

Policy parse_policy(const std::string& text) {
  for (Policy p : {Policy::Auto, Policy::Delay, Policy::Speed, Policy::Translate, Policy::Optimal}) {
    if (text == to_string(p)) return p;
  }
  throw InvalidInput("--policy: expected auto, delay, speed, translate or optimal, got '" + text +
                     "'");
}

int run_generate(const GenerateArgs& a, std::ostream& out) {
  WarehouseOptions w;
  w.robots = a.robots;
  w.seed = a.seed;
  w.policy = parse_policy(a.policy);
  const Scenario s = generate_warehouse(w);
  std::ofstream f(a.output, std::ios::binary);
  f << format_scenario(s);
  f.close();
  if (!f) throw IoError(a.output + ": cannot write");
  out << "warehouse of " << a.robots << " robots (seed " << a.seed << "): " << a.output << "\n";
  return kExitDone;
}

}  // namespace

void add_plan_commands(CLI::App& app, std::function<void(std::function<int()>)> select,
                       std::ostream& out, std::ostream& err) {
  auto args = std::make_shared<PlanArgs>();
  auto* plan = app.add_subcommand(
      "plan", "Resolve every robot against the ones above it in priority order, and certify");
  plan->add_option("scenario", args->scenario, "Scenario file (YAML, collmap: 1)")->required();
  plan->add_option("--out", args->out, "Folder for resolved.yaml, report.json, trajectories.csv")
      ->capture_default_str();
  plan->add_option("--jobs", args->jobs, "Threads for the final pairwise check")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  plan->callback([args, select, &out, &err] {
    select([args, &out, &err] { return run_plan(*args, out, err); });
  });

  auto gen = std::make_shared<GenerateArgs>();
  auto* generate = app.add_subcommand("generate", "Write generated scenarios");
  generate->require_subcommand(1);
  auto* warehouse = generate->add_subcommand(
      "warehouse", "Disc robots on the lanes and aisles of a warehouse, stations beside the lanes");
  warehouse->add_option("--robots", gen->robots, "Number of robots")->capture_default_str();
  warehouse->add_option("--seed", gen->seed, "Random seed")->capture_default_str();
  warehouse->add_option("--policy", gen->policy,
                        "Policy of every robot but the first: auto, delay, speed, translate, "
                        "optimal")
      ->capture_default_str();
  warehouse->add_option("-o,--output", gen->output, "Scenario file to write")->capture_default_str();
  warehouse->callback([gen, select, &out] { select([gen, &out] { return run_generate(*gen, out); }); });
}

}  // namespace collmap::cli
