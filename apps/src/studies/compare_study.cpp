// SPDX-License-Identifier: MIT
#include "studies/compare_study.hpp"

#include "figures/figure_kit.hpp"
#include "figures/svg_writer.hpp"

#include <collmap/analysis/avoidance/speed_reduction.hpp>
#include <collmap/analysis/avoidance/time_delay.hpp>
#include <collmap/analysis/map/tlvstc.hpp>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/surroundings.hpp>
#include <collmap/analysis/pair/work_budget.hpp>
#include <collmap/analysis/planning/space_time_planner.hpp>
#include <collmap/core/delayed_timing.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/plane_geometry.hpp>
#include <collmap/paths/translated_path.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

namespace collmap::cli {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The path as an xy polyline: its vertices when it is piecewise linear, else 513 samples.
std::vector<Vec2> xy_polyline(const paths::Path& path) {
  std::vector<Vec2> out;
  std::vector<Vec3> v = path.linear_vertices();
  if (v.empty()) {
    for (int i = 0; i <= 512; ++i) v.push_back(path.point(i / 512.0));
  }
  for (const Vec3& p : v) out.emplace_back(p.x(), p.y());
  return out;
}

double distance_to(const Vec2& p, const std::vector<Vec2>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < line.size(); ++i) best = std::min(best, segment_distance(p, line[i - 1], line[i]));
  return best;
}

// Largest distance of the polyline `points` from `original`, checked every 1 cm along it.
double max_deviation(const std::vector<Vec2>& points, const std::vector<Vec2>& original) {
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    worst = std::max(worst, distance_to(points[i], original));
    if (i + 1 == points.size()) break;
    const double len = (points[i + 1] - points[i]).norm();
    const int n = static_cast<int>(std::ceil(len / 0.01));
    for (int k = 1; k < n; ++k) {
      worst = std::max(worst, distance_to(points[i] + (points[i + 1] - points[i]) * (k / static_cast<double>(n)), original));
    }
  }
  return worst;
}

std::uint32_t run_seed(std::uint32_t seed, std::size_t index) {
  return static_cast<std::uint32_t>((static_cast<std::uint64_t>(seed) * 1000003ULL + index) & 0xFFFFFFFFULL);
}

}  // namespace

std::vector<MethodResult> compare_scenario(const StudyScenario& st, std::size_t index,
                                           const CompareOptions& options) {
  const Scenario& sc = st.scenario;
  if (sc.robots.size() < 2) {
    throw InvalidInput(sc.source + ": robots: a comparison needs at least 2 robots, got " +
                       std::to_string(sc.robots.size()));
  }
  const std::vector<analysis::Robot> robots = analysis::make_robots(sc);
  analysis::check_analysis_work(sc, robots, {{0, 1}});
  const std::vector<analysis::Obstacle> obstacles = analysis::make_obstacles(sc);
  const TimeGrid grid = analysis::scenario_grid(sc, robots);
  const analysis::Robot& low = robots[1];
  analysis::Surroundings around;
  around.higher = {&robots[0]};
  around.obstacles = &obstacles;
  const double period = sc.servo_period;
  const analysis::AnalysisOptions aopt;

  Clock::time_point t0 = Clock::now();
  const analysis::PairAnalysis pa = analysis::analyze_pair(robots, obstacles, 0, 1, grid, aopt);
  const double t_pair = seconds_since(t0);
  // The delay and speed-reduction steps timed on their own.
  t0 = Clock::now();
  const analysis::CollisionRegion region = analysis::region_among(low, *low.path, around, grid, aopt);
  const double t_region = seconds_since(t0);
  t0 = Clock::now();
  const std::shared_ptr<const Timing> own = low.motion_timing();
  const analysis::MinimalDelay md = analysis::minimal_delay(region, *own, aopt.max_delay);
  const double t_delay = seconds_since(t0);
  t0 = Clock::now();
  const std::shared_ptr<const Timing> later = md.delay ? delayed(own, *md.delay) : nullptr;
  (void)analysis::reduce_speed(region, own, *low.profile, later);
  const double t_speed = seconds_since(t0);
  // The optimal translation timed on its own (the same computation as in the pair analysis).
  t0 = Clock::now();
  const analysis::OptimalTranslation optimal =
      analysis::optimal_translation(robots, obstacles, 0, 1, grid, aopt);
  const double t_optimal = seconds_since(t0);

  const double length = low.path->length();
  const double original_arrival = own->arrival_time();
  std::vector<MethodResult> rows;
  auto row = [&](const std::string& method) {
    MethodResult r;
    r.scenario = st.name;
    r.method = method;
    r.family = "collmap";
    return r;
  };
  auto certify = [&](const paths::Trajectory& tr) {
    return analysis::certify_among(low, tr, around, period, aopt);
  };

  {  // Paper delay: checked at the samples and in continuous time.
    MethodResult r = row("paper_delay");
    const double d = pa.collides ? pa.delay.paper : 0.0;
    const std::shared_ptr<const Timing> profile = delayed(own, d);
    r.success = !analysis::collides(region, *profile);
    r.certified = r.success && certify(low.trajectory().with_timing(profile)).certified;
    r.compute_time = t_region;
    if (r.success) {
      r.arrival_time = profile->arrival_time();
      r.path_length = length;
      r.max_deviation = 0.0;
    }
    rows.push_back(r);
  }
  {
    MethodResult r = row("minimal_delay");
    r.success = pa.delay.minimal.has_value();
    r.certified = r.success && pa.delay.certificate && pa.delay.certificate->certified;
    r.compute_time = t_region + t_delay;
    if (r.success) {
      r.arrival_time = pa.delay.arrival_time;
      r.path_length = length;
      r.max_deviation = 0.0;
    }
    rows.push_back(r);
  }
  {
    MethodResult r = row("speed_reduction");
    r.success = pa.speed_reduction.found;
    r.certified = r.success && pa.speed_reduction_certificate && pa.speed_reduction_certificate->certified;
    r.compute_time = t_region + t_delay + t_speed;
    if (r.success) {
      r.arrival_time = pa.speed_reduction.arrival_time;
      r.path_length = length;
      r.max_deviation = 0.0;
    }
    rows.push_back(r);
  }
  for (std::size_t i = 0; i < 4; ++i) {
    const analysis::TranslationAvoidance& t = pa.translations[i];
    const std::string name = "translation_" + std::to_string(i + 1);
    {  // The paper's distance, checked by collmap.
      MethodResult r = row(name + "_paper");
      const double d = pa.collides ? t.paper_distance : 0.0;
      const Vec3 offset(d * t.direction.x(), d * t.direction.y(), 0.0);
      const auto moved = std::make_shared<paths::TranslatedPath>(low.path, offset);
      const analysis::Certificate c = certify(low.trajectory().with_path(moved));
      r.success = c.min_clearance > 0.0;
      r.certified = c.certified;
      r.compute_time = t_pair;
      if (r.success) {
        r.arrival_time = original_arrival;
        r.path_length = length;
        r.max_deviation = d;
      }
      rows.push_back(r);
    }
    MethodResult r = row(name + "_exact");
    r.success = t.exact_distance.has_value();
    r.certified = r.success && t.certificate && t.certificate->certified;
    r.compute_time = t_pair;
    if (r.success) {
      r.arrival_time = original_arrival;
      r.path_length = length;
      r.max_deviation = *t.exact_distance;
    }
    rows.push_back(r);
  }
  {
    MethodResult r = row("optimal_translation");
    r.success = optimal.found;
    r.certified = r.success && optimal.certificate && optimal.certificate->certified;
    r.compute_time = t_optimal;
    if (r.success) {
      r.arrival_time = original_arrival;
      r.path_length = length;
      r.max_deviation = optimal.distance;
    }
    rows.push_back(r);
  }
  {  // The optimal direction pushed out until free in continuous time (the same computation).
    MethodResult r = row("optimal_translation_certified");
    r.success = optimal.certified_vector.has_value();
    r.certified = r.success;
    r.compute_time = t_optimal;
    if (r.success) {
      r.arrival_time = original_arrival;
      r.path_length = length;
      r.max_deviation = optimal.certified_vector->norm();
    }
    rows.push_back(r);
  }

  // The planners aim at collmap's best certified arrival.
  std::optional<double> best;
  for (const MethodResult& r : rows) {
    if (r.success && r.certified && r.arrival_time && (!best || *r.arrival_time < *best)) {
      best = r.arrival_time;
    }
  }
  const std::vector<Vec2> original = xy_polyline(*low.path);
  for (const std::string& planner : options.planners) {
    analysis::SpaceTimePlanOptions po;
    po.planner = planner;
    po.time_limit = options.time_limit;
    po.seed = run_seed(options.seed, index);
    po.anytime = true;
    po.target_arrival = best;
    po.match_tolerance = options.match_tolerance;
    po.period = period;
    // Like with like: an OMPL answer counts once the robot can execute it, i.e. shortcut,
    // re-timed along its path with the robot's own acceleration limits and certified, as the
    // collmap rows are; the re-timing counts against the planner's time.
    po.retime = true;
    po.match_retimed = true;
    po.analysis = aopt;
    const analysis::SpaceTimePlan plan = analysis::plan_space_time(low, around, po);
    MethodResult r;
    r.scenario = st.name;
    r.method = planner;
    r.family = "ompl";
    r.compute_time = plan.compute_time;
    r.rounds = plan.rounds;
    r.time_to_first_solution = plan.time_to_first_solution;
    for (const analysis::SpaceTimeSolution& sol : plan.solutions) {
      if (sol.retimed_arrival) {
        r.time_to_first_certified = sol.retimed_after;
        break;
      }
    }
    // Never matched: the time limit, or the time the rounds really took when re-timing the last
    // solution ran past it (mesh regions can take seconds).
    r.matched = plan.time_to_match.has_value();
    r.time_to_match = r.matched ? *plan.time_to_match
                                : std::max(options.time_limit, plan.planning_time);
    if (plan.raw_found) r.raw_arrival_time = plan.raw_arrival_time;
    r.success = plan.found;
    if (plan.found) {
      r.certified = plan.certificate.certified;
      r.arrival_time = plan.arrival_time;
      r.path_length = plan.path->length();
      std::vector<Vec2> pts;
      for (const analysis::SpaceTimePoint& p : plan.simplified_waypoints) pts.emplace_back(p.x, p.y);
      r.max_deviation = max_deviation(pts, original);
    }
    rows.push_back(r);
  }
  return rows;
}

std::vector<MethodResult> run_study(const std::vector<StudyScenario>& scenarios,
                                    const std::vector<std::size_t>& indices,
                                    const CompareOptions& options,
                                    const std::function<void(std::size_t, std::size_t)>& progress) {
  if (indices.size() != scenarios.size()) {
    throw InvalidInput("compare: one index per scenario is needed");
  }
  std::vector<std::vector<MethodResult>> per(scenarios.size());
  std::vector<std::string> errors(scenarios.size());
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex m;
  auto worker = [&] {
    for (std::size_t i = next++; i < scenarios.size(); i = next++) {
      try {
        per[i] = compare_scenario(scenarios[i], indices[i], options);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
      std::lock_guard<std::mutex> lock(m);
      ++done;
      if (progress) progress(done, scenarios.size());
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(scenarios.size())));
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < errors.size(); ++i) {
    if (!errors[i].empty()) throw InvalidInput(scenarios[i].name + ": " + errors[i]);
  }
  std::vector<MethodResult> out;
  for (auto& rows : per) out.insert(out.end(), rows.begin(), rows.end());
  return out;
}

const char* results_csv_header() {
  return "scenario,method,family,success,certified,compute_time_s,arrival_time_s,path_length_m,"
         "max_deviation_m,time_to_match_s";
}

namespace {

std::string number(double v) {
  std::ostringstream os;
  os << std::setprecision(9) << v;
  return os.str();
}
std::string number(const std::optional<double>& v) { return v ? number(*v) : std::string(); }

}  // namespace

std::string results_csv(const std::vector<MethodResult>& rows, bool header) {
  std::ostringstream os;
  if (header) os << results_csv_header() << "\n";
  for (const MethodResult& r : rows) {
    os << r.scenario << ',' << r.method << ',' << r.family << ',' << (r.success ? "true" : "false")
       << ',' << (r.certified ? "true" : "false") << ',' << number(r.compute_time) << ','
       << number(r.arrival_time) << ',' << number(r.path_length) << ',' << number(r.max_deviation)
       << ',' << number(r.time_to_match) << "\n";
  }
  return os.str();
}

namespace {

// Methods in the order they first appear.
std::vector<std::string> method_order(const std::vector<MethodResult>& rows) {
  std::vector<std::string> out;
  for (const MethodResult& r : rows) {
    if (std::find(out.begin(), out.end(), r.method) == out.end()) out.push_back(r.method);
  }
  return out;
}

std::string log_name(const MethodResult& r) {
  return r.family == "collmap" ? "collmap_" + r.method : r.method;
}

}  // namespace

std::string benchmark_log(const std::vector<MethodResult>& rows, const CompareOptions& options,
                          const std::string& experiment, double total_seconds) {
  std::ostringstream os;
  os << "OMPL version " << analysis::ompl_version() << "\n";
  os << "Experiment " << experiment << "\n";
  os << "0 experiment properties\n";
  os << "Running on collmap\n";
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  os << "Starting at " << std::put_time(&tm, "%Y-%b-%d %H:%M:%S") << "\n";
  os << "<<<|\ncollmap compare: collision-map methods and OMPL planners in (x, y) x time; "
        "collmap methods are listed as planners named collmap_<method>\n|>>>\n";
  os << "<<<|\n|>>>\n";
  os << options.seed << " is the random seed\n";
  os << number(options.time_limit) << " seconds per run\n";
  os << "0 MB per run\n";
  std::set<std::string> scenarios;
  for (const MethodResult& r : rows) scenarios.insert(r.scenario);
  os << scenarios.size() << " runs per planner\n";
  os << number(total_seconds) << " seconds spent to collect the data\n";
  os << "1 enum type\nstatus|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|"
        "Timeout|Approximate solution|Exact solution|Crash|Abort|Infeasible\n";
  const std::vector<std::string> methods = method_order(rows);
  os << methods.size() << " planners\n";
  for (const std::string& m : methods) {
    std::vector<const MethodResult*> runs;
    for (const MethodResult& r : rows) {
      if (r.method == m) runs.push_back(&r);
    }
    os << log_name(*runs.front()) << "\n";
    os << "1 common properties\nfamily = " << runs.front()->family << "\n";
    os << "12 properties for each run\n"
          "arrival_time REAL\ncertified BOOLEAN\nmax_deviation REAL\nraw_arrival_time REAL\n"
          "rounds INTEGER\nsolution_length REAL\nsolved BOOLEAN\nstatus ENUM\ntime REAL\n"
          "time_to_first_certified REAL\ntime_to_first_solution REAL\ntime_to_match REAL\n";
    os << runs.size() << " runs\n";
    for (const MethodResult* r : runs) {
      // status: 6 = exact solution, 4 = timeout (OMPL's PlannerStatus order).
      os << number(r->arrival_time) << "; " << (r->certified ? 1 : 0) << "; "
         << number(r->max_deviation) << "; " << number(r->raw_arrival_time) << "; " << r->rounds
         << "; " << number(r->path_length) << "; "
         << (r->success ? 1 : 0) << "; " << (r->success ? 6 : 4) << "; " << number(r->compute_time)
         << "; " << number(r->time_to_first_certified) << "; "
         << number(r->time_to_first_solution) << "; " << number(r->time_to_match)
         << "; \n";
    }
    os << ".\n";
  }
  return os.str();
}

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct ScenarioBest {
  std::optional<double> collmap_arrival, collmap_time, ompl_arrival;
  std::optional<double> collmap_first;  // s: the fastest certified collmap method, any arrival
};

std::map<std::string, ScenarioBest> bests(const std::vector<MethodResult>& rows) {
  std::map<std::string, ScenarioBest> out;
  for (const MethodResult& r : rows) {
    // Like with like: only results certified free in continuous time count, on both sides.
    if (!r.success || !r.certified || !r.arrival_time) continue;
    ScenarioBest& b = out[r.scenario];
    if (r.family == "collmap") {
      if (!b.collmap_first || r.compute_time < *b.collmap_first) b.collmap_first = r.compute_time;
      // Earliest arrival; among equal arrivals the fastest method.
      if (!b.collmap_arrival || *r.arrival_time < *b.collmap_arrival - 1e-12 ||
          (std::abs(*r.arrival_time - *b.collmap_arrival) <= 1e-12 && r.compute_time < *b.collmap_time)) {
        b.collmap_arrival = r.arrival_time;
        b.collmap_time = r.compute_time;
      }
    } else if (!b.ompl_arrival || *r.arrival_time < *b.ompl_arrival) {
      b.ompl_arrival = r.arrival_time;
    }
  }
  return out;
}

}  // namespace

std::string compare_summary(const std::vector<MethodResult>& rows) {
  std::ostringstream os;
  os << std::setprecision(4);
  const auto best = bests(rows);
  std::set<std::string> scenarios;
  for (const MethodResult& r : rows) scenarios.insert(r.scenario);
  os << scenarios.size() << " scenarios\n";
  os << "method                 success certified median_compute_s median_arrival_s\n";
  for (const std::string& m : method_order(rows)) {
    int n = 0, ok = 0, cert = 0;
    std::vector<double> times, arrivals;
    for (const MethodResult& r : rows) {
      if (r.method != m) continue;
      ++n;
      ok += r.success;
      cert += r.certified;
      times.push_back(r.compute_time);
      if (r.success && r.arrival_time) arrivals.push_back(*r.arrival_time);
    }
    os << std::left << std::setw(22) << m << " " << std::right << std::setw(3) << ok << "/"
       << std::left << std::setw(3) << n << " " << std::setw(9) << cert << std::setw(17)
       << median(times) << median(arrivals) << "\n";
  }
  std::vector<double> quality, collmap_times, collmap_firsts;
  for (const auto& [name, b] : best) {
    if (b.collmap_arrival && b.ompl_arrival) quality.push_back(*b.ompl_arrival / *b.collmap_arrival);
    if (b.collmap_time) collmap_times.push_back(*b.collmap_time);
    if (b.collmap_first) collmap_firsts.push_back(*b.collmap_first);
  }
  os << "quality: median of OMPL's best certified arrival / collmap's best certified arrival = " << median(quality)
     << " (" << quality.size() << " scenarios where both succeed)\n";
  os << "collmap: median compute time of its best certified method = " << median(collmap_times)
     << " s, of its fastest certified method (a first solution, any arrival) = "
     << median(collmap_firsts) << " s\n";
  std::vector<double> all_ratios;
  for (const std::string& m : method_order(rows)) {
    std::vector<double> ratios, firsts, certified_firsts;
    bool ompl = false;
    int runs = 0, matched = 0;
    for (const MethodResult& r : rows) {
      if (r.method != m || r.family != "ompl") continue;
      ompl = true;
      ++runs;
      matched += r.matched;
      if (r.time_to_first_solution) firsts.push_back(*r.time_to_first_solution);
      if (r.time_to_first_certified) certified_firsts.push_back(*r.time_to_first_certified);
      const auto it = best.find(r.scenario);
      if (it == best.end() || !it->second.collmap_time || !r.time_to_match) continue;
      const double ratio = *r.time_to_match / std::max(*it->second.collmap_time, 1e-9);
      ratios.push_back(ratio);
      all_ratios.push_back(ratio);
    }
    if (!ompl) continue;
    os << m << ": median time to match / collmap compute time = " << median(ratios) << " ("
       << matched << " of " << runs << " runs matched)"
       << ", median time to first solution = " << median(firsts) << " s (" << firsts.size()
       << " solved), to the first certified re-timed one = " << median(certified_firsts) << " s ("
       << certified_firsts.size() << ")\n";
  }
  os << "all planners: median time to match / collmap compute time = " << median(all_ratios) << "\n";
  return os.str();
}

namespace {

// Per method: median and range of values (log scale when asked), one row each.
std::string range_figure(const std::vector<MethodResult>& rows, const std::string& title,
                         const std::string& unit, bool log_scale, bool arrival) {
  const std::vector<std::string> methods = method_order(rows);
  struct Stat {
    double lo, med, hi;
    bool any;
  };
  std::vector<Stat> stats;
  double vmin = std::numeric_limits<double>::infinity(), vmax = -vmin;
  for (const std::string& m : methods) {
    std::vector<double> v;
    for (const MethodResult& r : rows) {
      if (r.method != m) continue;
      if (arrival) {
        if (r.success && r.arrival_time) v.push_back(*r.arrival_time);
      } else {
        v.push_back(std::max(r.compute_time, 1e-6));
      }
    }
    if (v.empty()) {
      stats.push_back({0, 0, 0, false});
      continue;
    }
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    stats.push_back({*lo, median(v), *hi, true});
    vmin = std::min(vmin, *lo);
    vmax = std::max(vmax, *hi);
  }
  if (!std::isfinite(vmin)) {
    vmin = 1.0;
    vmax = 10.0;
  }
  double a = vmin, b = vmax;
  if (log_scale) {
    a = std::pow(10.0, std::floor(std::log10(vmin)));
    b = std::pow(10.0, std::ceil(std::log10(vmax)));
    if (b <= a) b = a * 10.0;
  }
  // Linear: from 0 to the round tick at or after the largest value (nice_range, about six ticks).
  if (!log_scale) {
    const Range range = nice_range({0.0, vmax > 0 ? vmax * 1.02 : 1.0}, 6);
    a = range.lo;
    b = range.hi;
  }
  const double left = 190, right = 30, top = 40, row_h = 22, width = 760;
  const double height = top + row_h * static_cast<double>(methods.size()) + 50;
  const double plot_w = width - left - right;
  auto x_of = [&](double v) {
    const double u = log_scale ? (std::log10(v) - std::log10(a)) / (std::log10(b) - std::log10(a))
                               : (v - a) / (b - a);
    return left + u * plot_w;
  };
  SvgWriter svg(width, height, title);
  svg.text(width / 2, 22, title, 15, "middle", {{"font-weight", "bold"}});
  // Key: the two families' colours.
  const char* const kCollmapColour = "#1f5fa8";
  const char* const kOmplColour = "#c0392b";
  svg.element("circle", {{"cx", svg_number(width - 150)}, {"cy", "18"}, {"r", "5"},
                         {"fill", kCollmapColour}});
  svg.text(width - 141, 22, "collmap", 12, "start");
  svg.element("circle", {{"cx", svg_number(width - 80)}, {"cy", "18"}, {"r", "5"},
                         {"fill", kOmplColour}});
  svg.text(width - 71, 22, "OMPL", 12, "start");
  const double axis_y = top + row_h * static_cast<double>(methods.size()) + 5;
  // Ticks: decades (log) or the round step (linear).
  std::vector<double> ticks;
  if (log_scale) {
    for (double t = a; t <= b * 1.0001; t *= 10.0) ticks.push_back(t);
  } else {
    ticks = nice_ticks({a, b}, 6);
  }
  for (double t : ticks) {
    const double x = x_of(t);
    svg.element("line", {{"x1", svg_number(x)}, {"y1", svg_number(top - 5)}, {"x2", svg_number(x)},
                         {"y2", svg_number(axis_y)}, {"stroke", "#dddddd"}});
    std::ostringstream label;
    label << std::setprecision(3) << t;
    svg.text(x, axis_y + 16, label.str(), 11, "middle");
  }
  svg.text(left + plot_w / 2, axis_y + 36,
           unit + (log_scale ? " (log scale)" : "") + ": median (dot) and range (bar)", 12, "middle");
  for (std::size_t i = 0; i < methods.size(); ++i) {
    const double y = top + row_h * (static_cast<double>(i) + 0.5);
    const bool ompl = std::any_of(rows.begin(), rows.end(), [&](const MethodResult& r) {
      return r.method == methods[i] && r.family == "ompl";
    });
    svg.text(left - 8, y + 4, methods[i], 12, "end");
    if (!stats[i].any) {
      svg.text(left + 4, y + 4, "no successful run", 11, "start", {{"fill", "#888888"}});
      continue;
    }
    const std::string colour = ompl ? kOmplColour : kCollmapColour;
    svg.element("line", {{"x1", svg_number(x_of(stats[i].lo))}, {"y1", svg_number(y)},
                         {"x2", svg_number(x_of(stats[i].hi))}, {"y2", svg_number(y)},
                         {"stroke", colour}, {"stroke-width", "3"}});
    svg.element("circle", {{"cx", svg_number(x_of(stats[i].med))}, {"cy", svg_number(y)},
                           {"r", "5"}, {"fill", colour}});
  }
  return svg.finish();
}

}  // namespace

std::string compute_time_figure(const std::vector<MethodResult>& rows) {
  return range_figure(rows, "Compute time per method", "compute time, s", true, false);
}

std::string arrival_time_figure(const std::vector<MethodResult>& rows) {
  return range_figure(rows, "Arrival time per method (successful runs)", "arrival time, s", false, true);
}

}  // namespace collmap::cli
