// SPDX-License-Identifier: MIT
#include <collmap/analysis/pair/work_budget.hpp>

#include <collmap/core/error.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

namespace collmap::analysis {
namespace {

/// x to 6 significant digits ("0.01", "1e-06", "100004").
std::string num(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

/// A count held as a double, in digits ("30001203").
std::string count(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.0f", x);
  return buffer;
}

SourceRef child(SourceRef where, const char* key) {
  where.key += std::string(where.key.empty() ? "" : ".") + key;
  return where;
}

/// The value of a robot's timing that makes it arrive late, and what it does.
struct Blame {
  SourceRef where;
  std::string story;
  std::string advice;  // "shorten it", "raise it"
};

Blame blame_arrival(const RobotSpec& spec, const Robot& robot) {
  const ProfileSpec& p = spec.profile;
  const double arrival = robot.motion_timing()->arrival_time();
  const std::string arrives = robot.name + " arrive at " + num(arrival) + " s";
  if (p.type == ProfileSpec::Type::Servo) {
    return {p.where, "the servo profile makes " + arrives, "shorten it"};
  }
  const double length = robot.path->length();
  const double motion = robot.profile->duration();
  if (p.start_delay >= motion) {
    return {child(p.where, "start_delay"), num(p.start_delay) + " s makes " + arrives,
            "shorten it"};
  }
  const std::string takes = " makes " + robot.name + " take " + num(motion) + " s over its " +
                            num(length) + " m path";
  // Trapezoid: length / vmax cruising plus vmax / accel accelerating; triangle: accel alone.
  const bool triangle = length < p.vmax * p.vmax / p.accel;
  if (triangle || p.vmax / p.accel > length / p.vmax) {
    return {child(p.where, "accel"), num(p.accel) + " m/s^2" + takes, "raise it"};
  }
  if (p.vmax < 1e-3) {
    return {child(p.where, "vmax"), num(p.vmax) + " m/s" + takes, "raise it"};
  }
  return {spec.path.where,
          "the path is " + num(length) + " m long: at vmax " + num(p.vmax) + " m/s it takes " +
              num(motion) + " s",
          "shorten it"};
}

const char* const kRowsPerSample =
    "1 per robot and disc pair, 25 per other pair of parts, plus 5 per obstacle and 1 per 200 "
    "mesh triangles";

std::string budget_note(double budget) {
  return "over the budget of " + count(budget) + " (what fits in 2 GB and about a minute)";
}

}  // namespace

std::size_t path_pieces(const PathSpec& path) {
  switch (path.type) {
    case PathSpec::Type::Line:
    case PathSpec::Type::Bezier:
      return 1;
    case PathSpec::Type::Polyline:
    case PathSpec::Type::Spline:
      return path.points.size() > 1 ? path.points.size() - 1 : 1;
    case PathSpec::Type::Arc:
      return static_cast<std::size_t>(
          std::max(1.0, std::ceil(std::abs(path.end_deg - path.start_deg) / 90.0)));
  }
  return 1;
}

double pair_rows(const Robot& high, const Robot& low, std::size_t obstacles) {
  if (high.disc && low.disc && obstacles == 0) return WorkBudget::kDiscPairRows;
  // A composite body is queried part by part: every pair of parts costs a pair's queries.
  const double part_pairs = static_cast<double>(std::max<std::size_t>(1, high.body.part_count()) *
                                                std::max<std::size_t>(1, low.body.part_count()));
  return WorkBudget::kQueryPairRows * part_pairs +
         WorkBudget::kObstacleRows * static_cast<double>(obstacles) +
         static_cast<double>(high.body.triangle_count() + low.body.triangle_count()) /
             WorkBudget::kTrianglesPerRow;
}

std::vector<std::pair<std::size_t, std::size_t>> all_pairs(std::size_t robots) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < robots; ++i) {
    for (std::size_t j = i + 1; j < robots; ++j) out.emplace_back(i, j);
  }
  return out;
}

namespace {

// analysis_work_problem over `pair_count` pairs that for_each_pair(f) hands to f(high, low).
template <class ForEachPair>
std::optional<std::string> work_problem(const Scenario& scenario, const std::vector<Robot>& robots,
                                        std::size_t pair_count, const ForEachPair& for_each_pair) {
  // The grid's size, as TimeGrid counts it (not built: it may be far too large).
  double t_end = 0.0;
  for (const Robot& r : robots) t_end = std::max(t_end, r.motion_timing()->arrival_time());
  const double period = scenario.servo_period;
  const double samples = std::max(0.0, std::ceil(t_end / period - 1e-9)) + 1.0;
  const std::size_t obstacles = scenario.obstacles.size();
  double per_sample = static_cast<double>(robots.size());
  double heaviest = 0.0;  // rows of the heaviest pair
  for_each_pair([&](std::size_t high, std::size_t low) {
    const double w = pair_rows(robots.at(high), robots.at(low), obstacles);
    per_sample += w;
    heaviest = std::max(heaviest, w);
  });
  const bool plan = pair_count == 0 && robots.size() > 1;
  if (plan) {
    // One pair at a time, any of them: the two largest meshes, discs only when all are.
    bool discs = obstacles == 0;
    std::size_t most = 0, next = 0;
    std::size_t parts = 1, next_parts = 1;  // the two most parts (composite bodies)
    for (const Robot& r : robots) {
      discs = discs && r.disc.has_value();
      const std::size_t p = std::max<std::size_t>(1, r.body.part_count());
      if (p > parts) {
        next_parts = parts;
        parts = p;
      } else if (p > next_parts) {
        next_parts = p;
      }
      const std::size_t t = r.body.triangle_count();
      if (t > most) {
        next = most;
        most = t;
      } else if (t > next) {
        next = t;
      }
    }
    heaviest = discs ? WorkBudget::kDiscPairRows
                     : WorkBudget::kQueryPairRows * static_cast<double>(parts * next_parts) +
                           WorkBudget::kObstacleRows * static_cast<double>(obstacles) +
                           static_cast<double>(most + next) / WorkBudget::kTrianglesPerRow;
    per_sample = 2.0 + heaviest;
  }
  const double rows = samples * per_sample;
  const double budget = WorkBudget::kMaxSampleRows;
  const std::size_t n = pair_count;
  const std::string held =
      (plan ? std::string("a plan resolves one pair at a time: up to ")
            : "an analysis of " + std::to_string(robots.size()) + " robot" +
                  (robots.size() == 1 ? "" : "s") + " and " + std::to_string(n) + " pair" +
                  (n == 1 ? "" : "s") + " holds ") +
      count(per_sample) + " rows per sample (" + kRowsPerSample + "): " + count(rows) +
      " sample rows, " + budget_note(budget);
  if (rows > budget) {
    if (!plan && robots.size() > 2 && samples * (2.0 + heaviest) <= budget) {
      // Two robots would fit: there are too many for one analysis.
      SourceRef where = scenario.robots_where;
      if (where.key.empty()) where = SourceRef{scenario.source, 0, "robots"};
      return where.describe() + ": " + std::to_string(robots.size()) + " robots over " +
             count(samples) + " samples: " + held +
             ": analyse fewer robots at once (collmap plan resolves them in priority order) or "
             "lengthen servo_period";
    }
    // The robot that arrives last.
    std::size_t last = 0;
    for (std::size_t i = 1; i < robots.size(); ++i) {
      if (robots[i].motion_timing()->arrival_time() >
          robots[last].motion_timing()->arrival_time()) {
        last = i;
      }
    }
    const double arrival = robots.empty() ? 0.0 : robots[last].motion_timing()->arrival_time();
    const double at_default = (std::ceil(arrival / 0.01) + 1.0) * per_sample;
    SourceRef period_where = scenario.servo_period_where;
    if (period_where.key.empty()) period_where = SourceRef{scenario.source, 0, "servo_period"};
    if (robots.empty() || (at_default <= budget && scenario.servo_period < 0.01)) {
      return period_where.describe() + ": " + num(period) + " s over the latest arrival (" +
             num(arrival) + " s) makes " + count(samples) + " samples; " + held +
             ": lengthen servo_period";
    }
    const Blame b = blame_arrival(scenario.robots.at(last), robots[last]);
    return b.where.describe() + ": " + b.story + "; at servo_period " + num(period) +
           " s that is " + count(samples) + " samples, and " + held + ": " + b.advice +
           " or lengthen servo_period";
  }
  // A plan writes every robot's pose at every sample (trajectories.csv).
  if (plan) {
    const double poses = samples * static_cast<double>(robots.size());
    if (poses > WorkBudget::kMaxTrajectoryRows) {
      SourceRef where = scenario.robots_where;
      if (where.key.empty()) where = SourceRef{scenario.source, 0, "robots"};
      return where.describe() + ": " + std::to_string(robots.size()) + " robots over " +
             count(samples) + " samples make " + count(poses) +
             " trajectory rows (one pose per robot and sample), over the budget of " +
             count(WorkBudget::kMaxTrajectoryRows) + " (about 5 GB of trajectories.csv)" +
             ": plan fewer robots at once or lengthen servo_period";
    }
  }
  // Per pair: the low robot's path pieces at every sample.
  std::vector<bool> low(robots.size(), false);
  for_each_pair([&](std::size_t, std::size_t l) { low.at(l) = true; });
  if (pair_count == 0) std::fill(low.begin() + (low.empty() ? 0 : 1), low.end(), true);  // a plan
  {
    for (std::size_t j = 0; j < robots.size() && j < scenario.robots.size(); ++j) {
      if (!low[j]) continue;
      const double pieces = static_cast<double>(path_pieces(scenario.robots[j].path));
      const double work = pieces * samples;
      if (work > WorkBudget::kMaxPieceSamples) {
        return scenario.robots[j].path.where.describe() + ": " + robots[j].name + "'s " +
               count(pieces) + " path pieces at " + count(samples) + " samples make " +
               count(work) + " piece-samples for each pair it is the low robot of, " +
               budget_note(WorkBudget::kMaxPieceSamples) +
               ": use fewer path points or lengthen servo_period";
      }
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> analysis_work_problem(
    const Scenario& scenario, const std::vector<Robot>& robots,
    const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
  return work_problem(scenario, robots, pairs.size(), [&pairs](const auto& f) {
    for (const auto& [high, low] : pairs) f(high, low);
  });
}

std::optional<std::string> all_pairs_work_problem(const Scenario& scenario,
                                                  const std::vector<Robot>& robots) {
  const std::size_t n = robots.size();
  return work_problem(scenario, robots, n * (n - (n > 0 ? 1 : 0)) / 2, [n](const auto& f) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) f(i, j);
    }
  });
}

void check_analysis_work(const Scenario& scenario, const std::vector<Robot>& robots,
                         const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
  if (const auto why = analysis_work_problem(scenario, robots, pairs)) {
    throw InvalidInput(*why);
  }
}

std::vector<std::string> scenario_warnings(const Scenario& scenario,
                                           const std::vector<Robot>& robots,
                                           const std::vector<Obstacle>& obstacles) {
  std::vector<std::string> out;
  constexpr double kLargeBody = 20.0;    // m
  constexpr double kLongPath = 10'000.0;  // m
  constexpr double kLongPeriod = 1.0;     // s
  double smallest = std::numeric_limits<double>::infinity();
  std::string smallest_name;
  auto size_of = [](const shapes::Body& body) -> Vec3 {
    const shapes::Bounds b = body.local_bounds();
    return b.max - b.min;
  };
  auto note_smallest = [&](const shapes::Body& body, const std::string& name) {
    const Vec3 e = size_of(body);
    for (Eigen::Index i = 0; i < 3; ++i) {
      if (e[i] > 0.0 && e[i] < smallest) {
        smallest = e[i];
        smallest_name = name;
      }
    }
  };
  auto millimetres = [](const ShapeSpec& shape) {
    return shape.type == ShapeSpec::Type::Mesh
               ? std::string("looks like millimetres: set scale: 0.001")
               : std::string("looks like millimetres: lengths are in metres");
  };
  for (std::size_t i = 0; i < robots.size() && i < scenario.robots.size(); ++i) {
    const RobotSpec& spec = scenario.robots[i];
    const Robot& r = robots[i];
    const double largest = size_of(r.body).maxCoeff();
    if (largest > kLargeBody) {
      out.push_back(spec.shape.where.describe() + ": " + r.name + "'s body is " + num(largest) +
                    " m across, larger than " + num(kLargeBody) + " m; " + millimetres(spec.shape));
    }
    if (r.path->length() > kLongPath) {
      out.push_back(spec.path.where.describe() + ": " + r.name + "'s path is " +
                    num(r.path->length()) + " m long, longer than " + num(kLongPath) +
                    " m; looks like millimetres: lengths are in metres");
    }
    note_smallest(r.body, r.name);
  }
  for (std::size_t i = 0; i < obstacles.size() && i < scenario.obstacles.size(); ++i) {
    const ObstacleSpec& spec = scenario.obstacles[i];
    const double largest = size_of(obstacles[i].body).maxCoeff();
    if (spec.shape.type == ShapeSpec::Type::Mesh && largest > kLargeBody) {
      out.push_back(spec.shape.where.describe() + ": " + obstacles[i].name + "'s body is " +
                    num(largest) + " m across, larger than " + num(kLargeBody) + " m; " +
                    millimetres(spec.shape));
    }
    note_smallest(obstacles[i].body, obstacles[i].name);
  }
  if (scenario.tolerance > smallest) {
    SourceRef where = scenario.tolerance_where;
    if (where.key.empty()) where = SourceRef{scenario.source, 0, "tolerance"};
    out.push_back(where.describe() + ": " + num(scenario.tolerance) +
                  " m is larger than the smallest body (" + smallest_name + ", " + num(smallest) +
                  " m): region boundaries may be off by more than that body's size");
  }
  if (scenario.servo_period > kLongPeriod) {
    SourceRef where = scenario.servo_period_where;
    if (where.key.empty()) where = SourceRef{scenario.source, 0, "servo_period"};
    out.push_back(where.describe() + ": " + num(scenario.servo_period) +
                  " s is longer than 1 s; what happens between samples is checked only by the "
                  "certificate");
  }
  return out;
}

}  // namespace collmap::analysis
