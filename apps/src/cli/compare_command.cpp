// SPDX-License-Identifier: MIT
#include "cli/compare_command.hpp"

#include "cli/exit_code.hpp"
#include "cli/output_files.hpp"
#include "cli/padding_option.hpp"
#include "cli/progress.hpp"
#include "studies/compare_scenarios.hpp"
#include "studies/compare_study.hpp"

#include <collmap/analysis/planning/space_time_planner.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/scenario.hpp>

#include <CLI/CLI.hpp>


#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace collmap::cli {
namespace {

struct CompareArgs {
  std::vector<std::string> files;
  std::string generate;
  std::string seed = "1";
  std::string family = "crossing";
  std::string planners = "RRTConnect,RRT,RRTstar,KPIECE1,SST";
  std::string time_limit = "1";
  std::string jobs = "1";
  std::string shard = "1/1";
  std::string out = "collmap-compare";
  std::string padding;
  bool quiet = false;
};

// A whole-string integer in [lo, hi], else InvalidInput naming the option and the value.
long parse_integer(const std::string& option, const std::string& text, long lo, long hi) {
  std::size_t used = 0;
  long v = 0;
  try {
    v = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || v < lo || v > hi) {
    throw InvalidInput(option + ": expected an integer from " + std::to_string(lo) + " to " +
                       std::to_string(hi) + ", got '" + text + "'");
  }
  return v;
}

double parse_positive(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v) || v <= 0.0) {
    throw InvalidInput(option + ": expected a number > 0, got '" + text + "'");
  }
  return v;
}

std::vector<std::string> parse_planners(const std::string& text) {
  std::vector<std::string> out;
  const auto& known = analysis::space_time_planners();
  std::size_t begin = 0;
  while (begin <= text.size() && !text.empty()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    begin = comma + 1;
    if (std::find(known.begin(), known.end(), item) == known.end()) {
      std::string list;
      for (const std::string& n : known) list += (list.empty() ? "" : ", ") + n;
      throw InvalidInput("--planners: unknown planner '" + item + "' (known: " + list + ")");
    }
    out.push_back(item);
  }
  return out;
}

int run_compare(const CompareArgs& a, std::ostream& out, std::ostream& err) {
  CompareOptions options;
  options.planners = a.planners == "none" ? std::vector<std::string>{} : parse_planners(a.planners);
  options.time_limit = parse_positive("--time-limit", a.time_limit);
  options.jobs = static_cast<int>(parse_integer("--jobs", a.jobs, 1, 256));
  options.seed = static_cast<std::uint32_t>(parse_integer("--seed", a.seed, 0, 4294967295L));
  const std::size_t slash = a.shard.find('/');
  if (slash == std::string::npos) {
    throw InvalidInput("--shard: expected I/N (1 <= I <= N), got '" + a.shard + "'");
  }
  const long shard_n = parse_integer("--shard", a.shard.substr(slash + 1), 1, 1000000);
  const long shard_i = parse_integer("--shard", a.shard.substr(0, slash), 1, shard_n);
  parse_padding(a.padding);  // refused before any scenario is read

  std::vector<StudyScenario> all;
  const bool generated = !a.generate.empty();
  if (generated && !a.files.empty()) {
    throw InvalidInput("compare: give scenario files or --generate N, not both");
  }
  if (generated) {
    const int n = static_cast<int>(parse_integer("--generate", a.generate, 1, 100000));
    all = generate_scenarios(a.family, n, options.seed);
  } else {
    if (a.files.empty()) throw InvalidInput("compare: give scenario files or --generate N");
    for (const std::string& f : a.files) {
      StudyScenario st{std::filesystem::path(f).stem().string(), "file", read_scenario(f)};
      all.push_back(std::move(st));
    }
  }
  // Both sides, collmap's methods and the OMPL planners, under the same required clearance.
  for (StudyScenario& st : all) apply_padding(st.scenario, a.padding);
  std::vector<StudyScenario> mine;
  std::vector<std::size_t> indices;
  // Contiguous blocks: shard i of n holds indices [(i - 1) N / n, i N / n).
  const std::size_t n_all = all.size();
  const std::size_t first = n_all * static_cast<std::size_t>(shard_i - 1) / static_cast<std::size_t>(shard_n);
  const std::size_t last = n_all * static_cast<std::size_t>(shard_i) / static_cast<std::size_t>(shard_n);
  for (std::size_t i = first; i < last; ++i) {
    mine.push_back(all[i]);
    indices.push_back(i);
  }
  if (generated) {
    for (const StudyScenario& st : mine) {
      write_output((std::filesystem::path(a.out) / "scenarios").string(), st.name + ".yaml",
                   format_scenario(st.scenario));
    }
  }
  ProgressBar bar(err, "compare", is_terminal(err), a.quiet);
  auto progress = [&bar](std::size_t done, std::size_t total) {
    bar.update("scenarios", done, total);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<MethodResult> rows = run_study(mine, indices, options, progress);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const std::string csv = write_output(a.out, "results.csv", results_csv(rows, shard_i == 1));
  const std::string log = write_output(
      a.out, "benchmark.log",
      benchmark_log(rows, options, "collmap compare shard " + a.shard, seconds));
  const std::string ct = write_output(a.out, "compute_time.svg", compute_time_figure(rows));
  const std::string at = write_output(a.out, "arrival_time.svg", arrival_time_figure(rows));
  out << compare_summary(rows) << "wrote " << csv << ", " << log << ", " << ct << ", " << at
      << "\n";
  return kExitDone;
}

}  // namespace

void add_compare_command(CLI::App& app, std::function<void(std::function<int()>)> select,
                         std::ostream& out, std::ostream& err) {
  auto args = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand(
      "compare",
      "Compare the collision-map methods with OMPL planners in space-time on generated or given "
      "scenarios (robot 0 high, robot 1 low)");
  cmd->add_option("scenarios", args->files, "Scenario files (instead of --generate)");
  cmd->add_option("--generate", args->generate, "Generate N scenarios");
  cmd->add_option("--seed", args->seed, "Seed of the generator and the planners")
      ->capture_default_str();
  cmd->add_option("--family", args->family,
                  "Generated family: crossing, head-on, overtaking or mixed")
      ->capture_default_str();
  cmd->add_option("--planners", args->planners,
                  "OMPL planners, comma separated (RRTConnect, RRT, RRTstar, KPIECE1, SST, EST), "
                  "or none")
      ->capture_default_str();
  cmd->add_option("--time-limit", args->time_limit,
                  "Seconds per planner and scenario, re-timing its solutions included (the "
                  "robot's own acceleration limits; only certified re-timed arrivals count)")
      ->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "Scenarios run in parallel")->capture_default_str();
  cmd->add_option("--shard", args->shard,
                  "Run shard I of N (the I-th of N contiguous blocks of scenarios); shard 1 "
                  "writes the CSV header, so the shards' CSVs concatenate in shard order")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  add_padding_option(*cmd, args->padding);
  cmd->add_flag("--quiet", args->quiet, "No progress on stderr");
  cmd->callback([args, select, &out, &err] {
    select([args, &out, &err] { return run_compare(*args, out, err); });
  });
}

}  // namespace collmap::cli
