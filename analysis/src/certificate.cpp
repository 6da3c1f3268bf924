// SPDX-License-Identifier: MIT
#include <collmap/analysis/certificate.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace collmap::analysis {

Certificate certify_clearance(const std::function<double(double)>& clearance, double lipschitz,
                              double t0, double t1, double step, double tolerance) {
  constexpr long kMaxEvaluations = 2'000'000;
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
  bool exhausted = false;
  while (!stack.empty()) {
    const Span s = stack.back();
    stack.pop_back();
    const double bound = 0.5 * (s.ca + s.cb) - 0.5 * lipschitz * (s.b - s.a);
    if (bound >= out.min_clearance - tolerance) continue;
    if (s.b - s.a < 1e-12) continue;  // below time resolution: the samples are the minimum
    if (out.evaluations >= kMaxEvaluations) {
      exhausted = true;
      break;
    }
    const double m = 0.5 * (s.a + s.b);
    const double cm = clearance(m);
    ++out.evaluations;
    if (cm < out.min_clearance) {
      out.min_clearance = cm;
      out.at_time = m;
    }
    stack.push_back({s.a, m, s.ca, cm});
    stack.push_back({m, s.b, cm, s.cb});
  }
  out.certified = !exhausted && out.min_clearance > tolerance;
  return out;
}

double disc_clearance(const Vec3& p_high, const shapes::Disc& high, const Vec3& p_low,
                      const shapes::Disc& low) {
  const double xy = std::hypot(p_high.x() - p_low.x(), p_high.y() - p_low.y()) -
                    (high.radius + low.radius);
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
