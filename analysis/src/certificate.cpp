// SPDX-License-Identifier: MIT
#include <collmap/analysis/certificate.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace collmap::analysis {

Certificate certify_clearance(const std::function<double(double)>& clearance, double lipschitz,
                              double t0, double t1, double step, double tolerance,
                              long max_evaluations, double floor) {
  const long kMaxEvaluations = max_evaluations;
  Certificate out;
  struct Span {
    double a, b, ca, cb;
  };
  std::vector<Span> stack;
  const double span = std::max(0.0, t1 - t0);
  const long n = std::max(1L, static_cast<long>(std::ceil(span / step - 1e-9)));
  double prev_t = t0;
  double prev_c = clearance(t0);
  out.evaluations = 1;
  out.min_clearance = prev_c;
  out.at_time = t0;
  for (long i = 1; i <= n; ++i) {
    const double t = i == n ? t1 : t0 + static_cast<double>(i) * step;
    const double c = clearance(t);
    ++out.evaluations;
    if (c < out.min_clearance) {
      out.min_clearance = c;
      out.at_time = t;
    }
    stack.push_back({prev_t, t, prev_c, c});
    prev_t = t;
    prev_c = c;
  }
  auto bound_of = [&](const Span& s) {
    return 0.5 * (s.ca + s.cb) - 0.5 * lipschitz * (s.b - s.a);
  };
  auto split = [&](const Span& s, std::vector<Span>& into) {
    const double m = 0.5 * (s.a + s.b);
    const double cm = clearance(m);
    ++out.evaluations;
    if (cm < out.min_clearance) {
      out.min_clearance = cm;
      out.at_time = m;
    }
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

double disc_clearance(const Vec3& p_high, const shapes::Disc& high, const Vec3& p_low,
                      const shapes::Disc& low) {
  // sqrt of the sum of squares, not std::hypot: positions are metres (no overflow to guard),
  // and hypot was an eighth of an optimal translation's time.
  const double dx = p_high.x() - p_low.x(), dy = p_high.y() - p_low.y();
  const double xy = std::sqrt(dx * dx + dy * dy) - (high.radius + low.radius);
  const double z = std::max(p_low.z() - (p_high.z() + high.height),
                            p_high.z() - (p_low.z() + low.height));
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
