// SPDX-License-Identifier: MIT
#include <collmap/analysis/pair/work_budget.hpp>
#include <collmap/analysis/planning/plan.hpp>


#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <set>
#include <thread>

namespace collmap::analysis {

namespace {

using Box = std::array<double, 4>;

bool meet(const Box& a, const Box& b) {
  return a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3];
}

Box grown(Box b, double m) { return {b[0] - m, b[1] - m, b[2] + m, b[3] + m}; }

Box box_of(const std::vector<Vec3>& points) {
  Box b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Vec3& p : points) {
    b[0] = std::min(b[0], p.x());
    b[1] = std::min(b[1], p.y());
    b[2] = std::max(b[2], p.x());
    b[3] = std::max(b[3], p.y());
  }
  return b;
}

// Index pairs (i < j) whose boxes meet, by sweep and prune on x.
void sweep(const std::vector<Box>& boxes, const std::vector<std::size_t>& ids,
           std::set<std::pair<std::size_t, std::size_t>>& out) {
  std::vector<std::size_t> order(ids);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return boxes[a][0] < boxes[b][0]; });
  std::vector<std::size_t> active;
  for (std::size_t id : order) {
    const Box& b = boxes[id];
    active.erase(std::remove_if(active.begin(), active.end(),
                                [&](std::size_t a) { return boxes[a][2] < b[0]; }),
                 active.end());
    for (std::size_t a : active) {
      if (meet(boxes[a], b)) out.emplace(std::min(a, id), std::max(a, id));
    }
    active.push_back(id);
  }
}

// The pairs of final trajectories whose swept boxes meet in some time window.
std::vector<std::pair<std::size_t, std::size_t>> meeting_pairs(const std::vector<Robot>& robots,
                                                               double window) {
  double t_end = 0.0;
  for (const Robot& r : robots) t_end = std::max(t_end, r.motion_timing()->arrival_time());
  const std::size_t windows = static_cast<std::size_t>(std::ceil(t_end / window)) + 1;
  std::set<std::pair<std::size_t, std::size_t>> pairs;
  constexpr int kSteps = 8;
  std::vector<Box> boxes(robots.size());
  for (std::size_t w = 0; w < windows; ++w) {
    const double t0 = static_cast<double>(w) * window;
    std::vector<std::size_t> ids;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const Robot& r = robots[i];
      const paths::Trajectory tr = r.trajectory();
      std::vector<Vec3> pts;
      for (int k = 0; k <= kSteps; ++k) pts.push_back(tr.position(t0 + window * k / kSteps));
      // Between two of these points the frame moves at most v * window / kSteps.
      const double margin = r.body.radius_about_z() +
                            0.5 * tr.timing()->max_speed() * window / kSteps;
      boxes[i] = grown(box_of(pts), margin);
      ids.push_back(i);
    }
    sweep(boxes, ids, pairs);
  }
  return {pairs.begin(), pairs.end()};
}

// Runs f(i) for i in [0, n) on `jobs` threads.
template <class F>
void parallel_for(std::size_t n, unsigned jobs, const F& f) {
  if (jobs <= 1 || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> threads;
  std::exception_ptr error;
  std::mutex error_mutex;
  for (unsigned t = 0; t < std::min<std::size_t>(jobs, n); ++t) {
    threads.emplace_back([&] {
      for (std::size_t i = next++; i < n; i = next++) {
        try {
          f(i);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

// The robot's final trajectory written into its scenario entry.
void write_back(RobotSpec& spec, const Robot& original, const Resolution& r) {
  if (r.path != original.path) {
    if (r.method == Method::SpaceTimePlan) {
      spec.path = PathSpec{};
      spec.path.type = PathSpec::Type::Polyline;
      spec.path.points = r.path->linear_vertices();
    } else {
      const Vec3 d(r.translation.x(), r.translation.y(), 0.0);
      for (Vec3& p : spec.path.points) p += d;
      spec.path.center += d;
    }
  }
  if (r.timing) {
    // resolve_robot accepts only timings a scenario can hold.
    std::optional<ProfileSpec> p = profile_spec(*r.timing, spec.profile);
    if (!p) throw Error("plan: robot '" + spec.name + "' got a timing that a scenario cannot hold");
    spec.profile = std::move(*p);
  }
}

}  // namespace

Box swept_box(const Robot& robot, const paths::Path& path) {
  std::vector<Vec3> pts = path.linear_vertices();
  double chord = 0.0;
  if (pts.empty()) {
    constexpr int kSamples = 256;
    for (int i = 0; i <= kSamples; ++i) pts.push_back(path.point(static_cast<double>(i) / kSamples));
    // A point of the path is within half the arc length between two samples of one of them.
    chord = 0.5 * path.length() / kSamples;
  }
  return grown(box_of(pts), robot.body.radius_about_z() + chord);
}

Plan plan_scenario(const Scenario& scenario, const PlanOptions& options_in) {
  PlanOptions options = options_in;
  if (options.analysis.certificate_step <= 0.0) options.analysis.certificate_step = 0.25;
  options.analysis.certificate_tolerance = std::max(options.analysis.certificate_tolerance, 1e-4);
  const std::vector<Robot> robots = make_robots(scenario);
  const std::vector<Obstacle> obstacles = make_obstacles(scenario);
  check_analysis_work(scenario, robots, {});
  Plan plan;
  plan.warnings = scenario_warnings(scenario, robots, obstacles);
  plan.resolved = scenario;
  std::vector<Robot> final = robots;
  std::vector<Box> final_boxes(robots.size());

  for (std::size_t i = 0; i < robots.size(); ++i) {
    const Robot& low = robots[i];
    AnalysisOptions analysis = options.analysis;
    analysis.region.tolerance = scenario.tolerance;
    const LimitsSpec& limits = scenario.robots[i].limits;
    analysis.max_delay = limits.max_delay;
    analysis.max_translation = limits.max_translation;

    auto candidates_for = [&](const paths::Path& path) {
      const Box mine = swept_box(low, path);
      std::vector<std::size_t> out;
      for (std::size_t j = 0; j < i; ++j) {
        if (meet(mine, final_boxes[j])) out.push_back(j);
      }
      return out;
    };
    std::vector<std::size_t> avoided = candidates_for(*low.path);
    Resolution res;
    // A moved path may reach robots the original could not: resolve again against them too.
    for (int round = 0; round < 4; ++round) {
      Surroundings around;
      for (std::size_t j : avoided) around.higher.push_back(&final[j]);
      around.obstacles = &obstacles;
      around.workspace = scenario.workspace;
      res = resolve_robot(low, around, scenario.servo_period, scenario.robots[i].policy, limits,
                          analysis, options.fallback);
      if (!res.resolved || res.path == low.path) break;
      std::vector<std::size_t> more = candidates_for(*res.path);
      std::vector<std::size_t> joined;
      std::set_union(avoided.begin(), avoided.end(), more.begin(), more.end(),
                     std::back_inserter(joined));
      if (joined == avoided) break;
      avoided = std::move(joined);
    }
    plan.broad_phase_pairs += avoided.size();
    if (res.resolved) {
      final[i].path = res.path;
      final[i].timing = res.timing;
      write_back(plan.resolved.robots[i], low, res);
    }
    final_boxes[i] = swept_box(final[i], *final[i].path);
    plan.robots.push_back(PlannedRobot{low.name, std::move(res), std::move(avoided)});
  }

  // Final check: every pair of final trajectories that can meet in a time window.
  const auto pairs = meeting_pairs(final, options.window);
  PlanCertificate& cert = plan.certificate;
  const std::size_t n = robots.size();
  cert.pairs_possible = n * (n - 1) / 2;
  cert.pairs_checked = pairs.size();
  std::vector<Certificate> checks(pairs.size());
  AnalysisOptions analysis = options.analysis;
  analysis.region.tolerance = scenario.tolerance;
  parallel_for(pairs.size(), options.jobs, [&](std::size_t k) {
    const auto [hi, lo] = pairs[k];
    Surroundings one{{&final[hi]}, nullptr, std::nullopt};
    checks[k] = certify_among(final[lo], final[lo].trajectory(), one, scenario.servo_period, analysis);
  });
  cert.min_clearance = std::numeric_limits<double>::infinity();
  bool all = true;
  for (const PlannedRobot& r : plan.robots) all = all && r.resolution.resolved;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (checks[k].certified) {
      ++cert.pairs_certified;
      cert.min_clearance = std::min(cert.min_clearance, checks[k].min_clearance);
    } else {
      all = false;
      cert.failures.push_back(final[pairs[k].first].name + "/" + final[pairs[k].second].name);
    }
  }
  if (!std::isfinite(cert.min_clearance)) cert.min_clearance = 0.0;
  cert.all_certified = all;
  return plan;
}

}  // namespace collmap::analysis
