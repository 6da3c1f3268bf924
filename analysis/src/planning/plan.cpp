// SPDX-License-Identifier: MIT
#include <collmap/analysis/pair/work_budget.hpp>
#include <collmap/analysis/planning/plan.hpp>

#include "map/parallel_for_internal.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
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
      // Grown by the padding too: robots closer than their paddings' sum must meet.
      const double margin = r.body.radius_about_z() + r.body.padding() +
                            0.5 * tr.timing()->max_speed() * window / kSteps;
      boxes[i] = grown(box_of(pts), margin);
      ids.push_back(i);
    }
    sweep(boxes, ids, pairs);
  }
  return {pairs.begin(), pairs.end()};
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
  // Grown by the robot's padding too: two robots closer than their paddings' sum have boxes
  // grown by them that meet.
  return grown(box_of(pts), robot.body.radius_about_z() + robot.body.padding() + chord);
}

namespace {

// One robot's resolution, computed against the robots that were final when it started.
struct Attempt {
  Resolution resolution;
  std::vector<std::size_t> avoided;
  std::vector<Box> looked_up;  // the swept boxes whose higher robots it looked for
  std::size_t known = 0;       // robots [0, known) were final when it started
};

// Resolves the robots in priority order. Robot i looks for the higher robots j < i whose final
// swept boxes meet its own (and those of its moved paths). With several threads, robot i may
// start while robots [known, i) are still being resolved: it then ignores them, and when it is
// committed (in order, after all of them) it is kept only if none of their final boxes meets a
// box it looked up, so that it saw exactly what the sequential order shows it; otherwise it is
// resolved again. The plan is the same as with one thread.
class PriorityResolution {
 public:
  PriorityResolution(const Scenario& scenario, const PlanOptions& options,
                   const std::vector<Robot>& robots, const std::vector<Obstacle>& obstacles,
                   Plan& plan)
      : scenario_(scenario), options_(options), robots_(robots), obstacles_(obstacles),
        plan_(plan), final_(robots), final_boxes_(robots.size()) {}

  // The robots' final motions after resolution.
  std::vector<Robot> run() {
    const std::size_t n = robots_.size();
    plan_.robots.reserve(n);
    report(0);
    const unsigned jobs = std::max(1u, std::min<unsigned>(options_.jobs, static_cast<unsigned>(
                                                                            std::max<std::size_t>(n, 1))));
    if (jobs <= 1) {
      for (std::size_t i = 0; i < n; ++i) commit(i, attempt(i, i));
      return std::move(final_);
    }
    std::vector<std::optional<Attempt>> ready(n);
    std::atomic<std::size_t> next{0};
    std::mutex mutex;
    std::exception_ptr error;
    std::vector<std::thread> threads;
    for (unsigned t = 0; t < jobs; ++t) {
      threads.emplace_back([&] {
        for (std::size_t i = next++; i < n; i = next++) {
          try {
            Attempt a = attempt(i, committed_.load(std::memory_order_acquire));
            std::lock_guard<std::mutex> lock(mutex);
            if (error) return;
            ready[i] = std::move(a);
            for (std::size_t c = committed_.load(std::memory_order_relaxed);
                 c < n && ready[c]; ++c) {
              commit(c, std::move(*ready[c]));
              ready[c].reset();
            }
          } catch (...) {
            std::lock_guard<std::mutex> lock(mutex);
            if (!error) error = std::current_exception();
            next = n;
            return;
          }
        }
      });
    }
    for (std::thread& t : threads) t.join();
    if (error) std::rethrow_exception(error);
    return std::move(final_);
  }

 private:
  // Resolves robot i against the final robots among [0, known).
  Attempt attempt(std::size_t i, std::size_t known) const {
    const Robot& low = robots_[i];
    AnalysisOptions analysis = options_.analysis;
    analysis.region.tolerance = scenario_.tolerance;
    const LimitsSpec& limits = scenario_.robots[i].limits;
    analysis.max_delay = limits.max_delay;
    analysis.max_translation = limits.max_translation;
    Attempt a;
    a.known = std::min(known, i);
    auto candidates_for = [&](const paths::Path& path) {
      const Box mine = swept_box(low, path);
      a.looked_up.push_back(mine);
      std::vector<std::size_t> out;
      for (std::size_t j = 0; j < a.known; ++j) {
        if (meet(mine, final_boxes_[j])) out.push_back(j);
      }
      return out;
    };
    std::vector<std::size_t> avoided = candidates_for(*low.path);
    Resolution res;
    // A moved path may reach robots the original could not: resolve again against them too.
    for (int round = 0; round < 4; ++round) {
      Surroundings around;
      for (std::size_t j : avoided) around.higher.push_back(&final_[j]);
      around.obstacles = &obstacles_;
      around.workspace = scenario_.workspace;
      res = resolve_robot(low, around, scenario_.servo_period, scenario_.robots[i].policy, limits,
                          analysis, options_.fallback);
      if (!res.resolved || res.path == low.path) break;
      std::vector<std::size_t> more = candidates_for(*res.path);
      std::vector<std::size_t> joined;
      std::set_union(avoided.begin(), avoided.end(), more.begin(), more.end(),
                     std::back_inserter(joined));
      if (joined == avoided) break;
      avoided = std::move(joined);
    }
    a.resolution = std::move(res);
    a.avoided = std::move(avoided);
    return a;
  }

  // True when a robot in [a.known, i) that a's boxes meet is final now: a missed it.
  bool missed(std::size_t i, const Attempt& a) const {
    for (std::size_t j = a.known; j < i; ++j) {
      for (const Box& b : a.looked_up) {
        if (meet(b, final_boxes_[j])) return true;
      }
    }
    return false;
  }

  // Makes robot i final; every robot above it is.
  void commit(std::size_t i, Attempt a) {
    if (a.known < i && missed(i, a)) a = attempt(i, i);
    Resolution& res = a.resolution;
    plan_.broad_phase_pairs += a.avoided.size();
    if (res.resolved) {
      final_[i].path = res.path;
      final_[i].timing = res.timing;
      write_back(plan_.resolved.robots[i], robots_[i], res);
    }
    final_boxes_[i] = swept_box(final_[i], *final_[i].path);
    plan_.robots.push_back(PlannedRobot{robots_[i].name, std::move(res), std::move(a.avoided)});
    committed_.store(i + 1, std::memory_order_release);
    report(i + 1);
  }

  void report(std::size_t done) const {
    if (options_.progress) options_.progress(Progress{"robots", done, robots_.size()});
  }

  const Scenario& scenario_;
  const PlanOptions& options_;
  const std::vector<Robot>& robots_;
  const std::vector<Obstacle>& obstacles_;
  Plan& plan_;
  std::vector<Robot> final_;
  std::vector<Box> final_boxes_;
  std::atomic<std::size_t> committed_{0};
};

}  // namespace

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
  const std::vector<Robot> final = PriorityResolution(scenario, options, robots, obstacles, plan).run();

  // Final check: every pair of final trajectories that can meet in a time window.
  const auto pairs = meeting_pairs(final, options.window);
  PlanCertificate& cert = plan.certificate;
  const std::size_t n = robots.size();
  cert.pairs_possible = n * (n - 1) / 2;
  cert.pairs_checked = pairs.size();
  std::vector<Certificate> checks(pairs.size());
  AnalysisOptions analysis = options.analysis;
  analysis.region.tolerance = scenario.tolerance;
  std::atomic<std::size_t> certified{0};
  std::mutex progress_mutex;
  std::size_t reported = 0;
  const auto report = [&](std::size_t done) {
    if (!options.progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    if (done < reported) return;  // another thread reported more
    reported = done;
    options.progress(Progress{"final check", done, pairs.size()});
  };
  report(0);
  internal::parallel_for(pairs.size(), options.jobs, [&](std::size_t k) {
    const auto [hi, lo] = pairs[k];
    Surroundings one{{&final[hi]}, nullptr, std::nullopt};
    checks[k] = certify_among(final[lo], final[lo].trajectory(), one, scenario.servo_period, analysis);
    const std::size_t done = ++certified;
    if (done % 64 == 0 || done == pairs.size()) report(done);
  });
  cert.min_clearance = std::numeric_limits<double>::infinity();
  cert.min_margin = std::numeric_limits<double>::infinity();
  bool all = true;
  for (const PlannedRobot& r : plan.robots) all = all && r.resolution.resolved;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (checks[k].certified) {
      ++cert.pairs_certified;
      // The check's clearance is the margin over the pair's required clearance.
      const double required =
          final[pairs[k].first].body.padding() + final[pairs[k].second].body.padding();
      const double achieved =
          required > 0.0 ? checks[k].min_clearance + required : checks[k].min_clearance;
      cert.min_clearance = std::min(cert.min_clearance, achieved);
      cert.min_margin = std::min(cert.min_margin, checks[k].min_clearance);
    } else {
      all = false;
      cert.failures.push_back(final[pairs[k].first].name + "/" + final[pairs[k].second].name);
    }
  }
  if (!std::isfinite(cert.min_clearance)) cert.min_clearance = 0.0;
  if (!std::isfinite(cert.min_margin)) cert.min_margin = 0.0;
  cert.all_certified = all;
  return plan;
}

}  // namespace collmap::analysis
