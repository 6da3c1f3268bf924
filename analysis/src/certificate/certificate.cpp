// SPDX-License-Identifier: MIT
#include <collmap/analysis/certificate/certificate.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace collmap::analysis {
namespace {

// clearance(t), counted in out and kept when it is the smallest so far.
double evaluate_into(const std::function<double(double)>& clearance, double t, Certificate& out) {
  const double c = clearance(t);
  ++out.evaluations;
  if (c < out.min_clearance) {
    out.min_clearance = c;
    out.at_time = t;
  }
  return c;
}

// The clearance at look_first and +-step/8, +-step/4, +-step/2 around it (within [t0, t1]);
// true as soon as one is at the floor: the bodies touch there, nothing can be certified.
bool probe_first(const std::function<double(double)>& clearance,
                 const std::optional<double>& look_first, double t0, double t1, double step,
                 double floor, Certificate& out) {
  if (!look_first || !(*look_first >= t0 && *look_first <= t1)) return false;
  for (const double f : {0.0, -0.125, 0.125, -0.25, 0.25, -0.5, 0.5}) {
    evaluate_into(clearance, std::clamp(*look_first + f * step, t0, t1), out);
    if (out.min_clearance <= floor) {
      out.certified = false;
      return true;
    }
  }
  return false;
}

}  // namespace

Certificate certify_clearance(const std::function<double(double)>& clearance, double lipschitz,
                              double t0, double t1, double step, double tolerance,
                              long max_evaluations, double floor,
                              std::optional<double> look_first) {
  const long kMaxEvaluations = max_evaluations;
  Certificate out;
  out.min_clearance = std::numeric_limits<double>::infinity();
  auto evaluate = [&](double t) { return evaluate_into(clearance, t, out); };
  if (probe_first(clearance, look_first, t0, t1, step, floor, out)) return out;
  struct Span {
    double a, b, ca, cb;
  };
  std::vector<Span> stack;
  const double span = std::max(0.0, t1 - t0);
  const long n = std::max(1L, static_cast<long>(std::ceil(span / step - 1e-9)));
  // Samples on the grid of `step`, skipping grid points where the last clearance c keeps the
  // bodies apart for longer: the next sample comes after c / lipschitz, at most kWideSteps
  // steps. Spans the bound does not prove are split below like any other.
  constexpr long kWideSteps = 16;
  double prev_t = t0;
  double prev_c = evaluate(t0);
  for (long i = 0; i < n;) {
    long k = 1;
    if (prev_c > 0.0) {
      const double steps = lipschitz > 0.0 ? prev_c / (lipschitz * step) : double(kWideSteps);
      // NaN and huge values clamp to kWideSteps, before the conversion.
      k = static_cast<long>(std::clamp(std::isnan(steps) ? 1.0 : steps, 1.0, double(kWideSteps)));
    }
    i = std::min(n, i + k);
    const double t = i == n ? t1 : t0 + static_cast<double>(i) * step;
    const double c = evaluate(t);
    stack.push_back({prev_t, t, prev_c, c});
    prev_t = t;
    prev_c = c;
  }
  auto bound_of = [&](const Span& s) {
    return 0.5 * (s.ca + s.cb) - 0.5 * lipschitz * (s.b - s.a);
  };
  auto split = [&](const Span& s, std::vector<Span>& into) {
    const double m = 0.5 * (s.a + s.b);
    const double cm = evaluate(m);
    into.push_back({s.a, m, s.ca, cm});
    into.push_back({m, s.b, cm, s.cb});
  };
  // Coarse to fine first, while the frontier is small: a narrow dip anywhere is seen before any
  // one span is refined down to the tolerance (depth first alone can spend every evaluation on
  // the last span of a flat stretch and never look at the dip).
  constexpr std::size_t kBreadth = std::size_t{1} << 16;
  auto at_floor = [&] { return out.min_clearance <= floor; };
  while (!stack.empty() && stack.size() <= kBreadth && out.evaluations < kMaxEvaluations &&
         !at_floor()) {
    std::vector<Span> next;
    next.reserve(2 * stack.size());
    for (const Span& s : stack) {
      if (bound_of(s) >= out.min_clearance - tolerance || s.b - s.a < 1e-12) continue;
      if (out.evaluations >= kMaxEvaluations) {
        next.push_back(s);
      } else {
        split(s, next);
      }
    }
    stack.swap(next);
  }
  // Pass 1 pins the minimum down to the tolerance. Pass 2 runs only when pass 1 ran out of
  // evaluations: pinning the minimum down needs spans of 2 tolerance / lipschitz wherever the
  // clearance stays near it (robots driving side by side, or both at rest), which can be
  // millions of them, while proving every span above the tolerance needs far fewer. A clearly
  // separated pair must not lose its certificate to that.
  bool exhausted = false;
  for (int pass = 1; pass <= 2; ++pass) {
    const long limit = kMaxEvaluations * pass;
    exhausted = false;
    while (!stack.empty() && !at_floor()) {
      const Span s = stack.back();
      const double bound = bound_of(s);
      const double enough = pass == 1 ? out.min_clearance - tolerance : tolerance;
      // Proven, or below time resolution (the samples are the minimum).
      if (bound >= enough || s.b - s.a < 1e-12) {
        stack.pop_back();
        continue;
      }
      if (pass == 2 && out.min_clearance <= tolerance) break;  // cannot be certified any more
      if (out.evaluations >= limit) {
        exhausted = true;
        break;
      }
      stack.pop_back();
      split(s, stack);
    }
    if (!exhausted || out.min_clearance <= tolerance) break;
  }
  out.certified = !exhausted && stack.empty() && !at_floor() && out.min_clearance > tolerance;
  return out;
}

std::vector<PoseJump> pose_jumps(const paths::Trajectory& trajectory) {
  std::vector<PoseJump> out;
  if (!trajectory.heading().along_tangent) return out;
  const std::vector<Vec3> v = trajectory.path()->linear_vertices();
  if (v.size() < 3) return out;
  const Timing& timing = *trajectory.timing();
  double s = 0.0;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    s += (v[i] - v[i - 1]).norm();
    const Vec3 a = v[i] - v[i - 1], b = v[i + 1] - v[i];
    const double before = std::atan2(a.y(), a.x());
    double turn = std::atan2(b.y(), b.x()) - before;
    while (turn > M_PI) turn -= 2.0 * M_PI;
    while (turn < -M_PI) turn += 2.0 * M_PI;
    if (std::abs(turn) < 1e-12) continue;
    // Arrives at the vertex at time_at(s); leaves it at the first time past it (later when it
    // rests there): the body may turn at either end of the rest.
    const double arrive = timing.time_at(s);
    const double leave = timing.time_at(std::min(timing.length(), s + 1e-9));
    out.push_back({arrive, before, before + turn});
    if (leave - arrive > 1e-6) out.push_back({leave, before, before + turn});
  }
  return out;
}

Certificate certify_motions(
    const std::function<double(const std::vector<paths::Trajectory>&, double)>& clearance,
    const std::vector<paths::Trajectory>& motions, const std::vector<double>& turn_radius,
    double lipschitz, double t0, double t1, double step, double tolerance, long max_evaluations,
    double floor, std::optional<double> look_first) {
  struct Turn {
    std::size_t body;
    PoseJump jump;
  };
  std::vector<Turn> turns;
  for (std::size_t i = 0; i < motions.size(); ++i) {
    if (!(turn_radius.at(i) > 0.0)) continue;
    for (const PoseJump& j : pose_jumps(motions[i])) {
      if (j.time > t0 && j.time < t1) turns.push_back({i, j});
    }
  }
  auto in_time = [&](double t) { return clearance(motions, t); };
  if (turns.empty()) {
    return certify_clearance(in_time, lipschitz, t0, t1, step, tolerance, max_evaluations, floor,
                             look_first);
  }
  std::sort(turns.begin(), turns.end(),
            [](const Turn& a, const Turn& b) { return a.jump.time < b.jump.time; });
  constexpr double kOff = 1e-9;  // s, how far each piece stops short of a cut
  Certificate out;
  out.certified = true;
  out.min_clearance = std::numeric_limits<double>::infinity();
  auto merge = [&](const Certificate& c, double slack) {
    out.certified = out.certified && c.certified && c.min_clearance - slack > tolerance;
    if (c.min_clearance - slack < out.min_clearance) {
      out.min_clearance = c.min_clearance - slack;
      out.at_time = c.at_time;
    }
    out.evaluations += c.evaluations;
  };
  // A touch (a clearance at the floor) anywhere decides the whole.
  auto touched = [&] { return out.min_clearance <= floor; };
  if (probe_first(in_time, look_first, t0, t1, step, floor, out)) return out;
  double from = t0;
  for (const Turn& turn : turns) {
    if (turn.jump.time - kOff > from) {
      merge(certify_clearance(in_time, lipschitz, from, turn.jump.time - kOff, step, tolerance,
                              max_evaluations, floor),
            0.0);
      if (touched()) return out;
    }
    from = std::max(from, turn.jump.time + kOff);
    // The turn: the body at its vertex with a fixed yaw from yaw_before to yaw_after.
    std::vector<paths::Trajectory> turned = motions;
    const paths::Trajectory& m = motions[turn.body];
    const double t = turn.jump.time;
    const double y0 = std::min(turn.jump.yaw_before, turn.jump.yaw_after);
    const double y1 = std::max(turn.jump.yaw_before, turn.jump.yaw_after);
    Certificate c = certify_clearance(
        [&](double yaw) {
          turned[turn.body] = paths::Trajectory(m.path(), m.timing(), paths::Heading{false, yaw});
          return clearance(turned, t);
        },
        turn_radius[turn.body], y0, y1, (y1 - y0) / 8.0, tolerance, max_evaluations, floor);
    c.at_time = t;
    // Within kOff of the turn the bodies move at most lipschitz * kOff more.
    merge(c, lipschitz * kOff);
    if (touched()) return out;
  }
  if (t1 > from) {
    merge(certify_clearance(in_time, lipschitz, from, t1, step, tolerance, max_evaluations, floor),
          0.0);
  }
  return out;
}

double disc_clearance(const Vec3& p_high, const shapes::Disc& high, const Vec3& p_low,
                      const shapes::Disc& low) {
  // sqrt of the sum of squares, not std::hypot: positions are metres (no overflow to guard),
  // and hypot was an eighth of an optimal translation's time.
  const double dx = p_high.x() - p_low.x(), dy = p_high.y() - p_low.y();
  const double xy = std::sqrt(dx * dx + dy * dy) - (high.radius + low.radius);
  const double z = std::max(p_low.z() + low.base - (p_high.z() + high.top()),
                            p_high.z() + high.base - (p_low.z() + low.top()));
  return std::max(xy, z);
}

Certificate certify_discs(const paths::Trajectory& high, const shapes::Disc& high_disc,
                          const paths::Trajectory& low, const shapes::Disc& low_disc,
                          double step, double tolerance) {
  const double t1 = std::max(high.timing()->arrival_time(), low.timing()->arrival_time());
  const double lipschitz = high.timing()->max_speed() + low.timing()->max_speed();
  return certify_clearance(
      [&](double t) {
        return disc_clearance(high.position(t), high_disc, low.position(t), low_disc);
      },
      lipschitz, 0.0, t1, step, tolerance);
}

}  // namespace collmap::analysis
