// SPDX-License-Identifier: MIT
#include "cli/plan_command.hpp"

#include "cli/exit_code.hpp"
#include "cli/output_files.hpp"
#include "cli/padding_option.hpp"
#include "cli/progress.hpp"
#include "report/report_json.hpp"
#include "studies/warehouse_generator.hpp"

#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/work_budget.hpp>
#include <collmap/analysis/planning/space_time_planner.hpp>
#include <collmap/core/error.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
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
  bool padded = plan.resolved.padding > 0.0;
  for (const RobotSpec& r : plan.resolved.robots) padded = padded || r.padding.value_or(0.0) > 0.0;
  if (padded) {
    report["plan"]["min_margin"] = c.pairs_checked > 0 ? json(c.min_margin) : json(nullptr);
  }
  return report.dump(1) + "\n";
}

namespace {

// One robot's rows of trajectories.csv appended to `out`. Numbers as printf's "%.10g" writes
// them, by std::to_chars.
void robot_rows(const analysis::Robot& r, const std::vector<double>& times, std::string& out) {
  const paths::Trajectory tr = r.trajectory();
  char line[256];
  const auto put = [&line](char* at, double v) {
    *at = ',';
    return std::to_chars(at + 1, line + sizeof line, v, std::chars_format::general, 10).ptr;
  };
  out.reserve(out.size() + times.size() * (r.name.size() + 48));
  for (const double t : times) {
    const paths::Pose p = tr.pose(t);
    char* end = put(line, t);
    end = put(end, p.position.x());
    end = put(end, p.position.y());
    end = put(end, p.position.z());
    end = put(end, p.yaw);
    *end++ = '\n';
    out += r.name;
    out.append(line, static_cast<std::size_t>(end - line));
  }
}

// The rows of trajectories.csv, robot by robot, handed to `sink` in order; robots are formed
// on `jobs` threads, a block of robots at a time.
template <class Sink>
void trajectory_rows(const analysis::Plan& plan, unsigned jobs, Sink&& sink) {
  double t_end = 0.0;
  for (const analysis::PlannedRobot& r : plan.robots) {
    t_end = std::max(t_end, r.resolution.timing->arrival_time());
  }
  const TimeGrid grid(plan.resolved.servo_period, t_end);
  std::vector<double> times(grid.size());
  for (std::size_t k = 0; k < grid.size(); ++k) times[k] = grid.time(k);
  sink(std::string("robot,t,x,y,z,yaw\n"));
  const std::vector<analysis::Robot> robots = analysis::make_robots(plan.resolved);
  jobs = std::max(1u, jobs);
  const std::size_t block = 8 * static_cast<std::size_t>(jobs);
  std::vector<std::string> texts(block);
  for (std::size_t first = 0; first < robots.size(); first += block) {
    const std::size_t count = std::min(block, robots.size() - first);
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (std::size_t k = next++; k < count; k = next++) {
        texts[k].clear();
        robot_rows(robots[first + k], times, texts[k]);
      }
    };
    std::vector<std::thread> threads;
    for (unsigned t = 1; t < jobs && t < count; ++t) threads.emplace_back(work);
    work();
    for (std::thread& t : threads) t.join();
    for (std::size_t k = 0; k < count; ++k) sink(texts[k]);
  }
}

}  // namespace

std::string trajectories_csv(const analysis::Plan& plan) {
  std::string out;
  trajectory_rows(plan, 1, [&out](const std::string& block) { out += block; });
  return out;
}

std::string write_trajectories_csv(const analysis::Plan& plan, const std::string& dir,
                                   unsigned jobs) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir + ": cannot create the output folder (" + ec.message() + ")");
  const std::string path = (std::filesystem::path(dir) / "trajectories.csv").string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw IoError(path + ": cannot write (" + std::strerror(errno) + ")");
  bool ok = true;
  try {
    trajectory_rows(plan, jobs, [&](const std::string& block) {
      ok = ok && std::fwrite(block.data(), 1, block.size(), f) == block.size();
    });
  } catch (...) {
    std::fclose(f);
    throw;
  }
  const int code = errno;
  if (std::fclose(f) != 0 || !ok) {
    throw IoError(path + ": cannot write (" + std::strerror(ok ? errno : code) + ")");
  }
  return path;
}

namespace {

struct PlanArgs {
  std::string scenario;
  std::string out = "collmap-plan";
  unsigned jobs = 1;
  std::string padding;
  std::string trajectories = "csv";
  bool quiet = false;
};

struct GenerateArgs {
  std::size_t robots = 100;
  std::uint64_t seed = 1;
  std::string policy = "delay";
  std::string mix = "disc";
  std::string meshes = COLLMAP_MESH_DIR;
  std::string output = "warehouse.yaml";
};

int run_plan(const PlanArgs& a, std::ostream& out, std::ostream& err) {
  Scenario scenario = read_scenario(a.scenario);
  apply_padding(scenario, a.padding);
  analysis::PlanOptions options;
  options.jobs = a.jobs;
  options.fallback = analysis::space_time_fallback();
  ProgressBar bar(err, "plan", is_terminal(err), a.quiet);
  options.progress = [&bar](const analysis::Progress& p) { bar.update(p.stage, p.done, p.total); };
  const auto t0 = std::chrono::steady_clock::now();
  const analysis::Plan plan = analysis::plan_scenario(scenario, options);
  print_warnings(err, plan.warnings);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string yaml_path = (std::filesystem::path(a.out) / "resolved.yaml").string();
  const std::string yaml =
      write_output(a.out, "resolved.yaml", format_scenario_for(plan.resolved, yaml_path));
  const std::string report = write_output(a.out, "report.json", plan_report_json(plan));
  const std::string csv = a.trajectories == "csv" ? write_trajectories_csv(plan, a.out, a.jobs) : "";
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
      << "resolved scenario: " << yaml << "\nreport: " << report << "\n";
  if (!csv.empty()) out << "trajectories: " << csv << "\n";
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
  w.mix = parse_robot_mix(a.mix);
  w.mesh_folder = a.meshes;
  const Scenario s = generate_warehouse(w);
  std::ofstream f(a.output, std::ios::binary);
  f << format_scenario_for(s, a.output);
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
  add_padding_option(*plan, args->padding);
  plan->add_option("--jobs", args->jobs,
                   "Threads: robots that cannot meet the ones still being resolved are resolved "
                   "in parallel (the same plan as with 1), and the final pairwise check")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  plan->add_option("--trajectories", args->trajectories,
                   "csv: write trajectories.csv (every robot's pose at every servo sample); "
                   "none: skip it")
      ->check(CLI::IsMember({"csv", "none"}))
      ->capture_default_str();
  plan->add_flag("--quiet", args->quiet, "No progress on stderr");
  plan->callback([args, select, &out, &err] {
    select([args, &out, &err] { return run_plan(*args, out, err); });
  });

  auto gen = std::make_shared<GenerateArgs>();
  auto* generate = app.add_subcommand("generate", "Write generated scenarios");
  generate->require_subcommand(1);
  auto* warehouse = generate->add_subcommand(
      "warehouse", "Robots (discs or the shipped meshes) on the lanes and aisles of a warehouse, "
      "stations beside the lanes");
  warehouse->add_option("--robots", gen->robots, "Number of robots")->capture_default_str();
  warehouse->add_option("--seed", gen->seed, "Random seed")->capture_default_str();
  warehouse->add_option("--policy", gen->policy,
                        "Policy of every robot but the first: auto, delay, speed, translate, "
                        "optimal")
      ->capture_default_str();
  warehouse->add_option("--mix", gen->mix,
                        "Robot kinds, comma separated, taken in turn: disc, mir100, jackal, "
                        "turtlebot3 (the shipped meshes)")
      ->capture_default_str();
  warehouse->add_option("--meshes", gen->meshes,
                        "Folder of the shipped meshes (mir100_base_collision.stl, "
                        "jackal_base.stl, turtlebot3_burger_base.stl)")
      ->capture_default_str();
  warehouse->add_option("-o,--output", gen->output, "Scenario file to write")->capture_default_str();
  warehouse->callback([gen, select, &out] { select([gen, &out] { return run_generate(*gen, out); }); });
}

}  // namespace collmap::cli
