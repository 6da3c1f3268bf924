// SPDX-License-Identifier: MIT
#include "cubic_chain_internal.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace collmap::paths::internal {
namespace {

constexpr int kGaussPoints = 16;            // points of the Gauss-Legendre rule
constexpr int kInitialIntervals = 32;       // uniform intervals per segment before refinement
constexpr int kMaxDepth = 40;               // bisections of one initial interval at most
constexpr double kTableTolerance = 1e-14;   // quadrature error allowed, relative to the length
constexpr double kIntervalFloor = 1e-16;    // per-interval error always accepted, relative
constexpr double kNewtonTolerance = 1e-15;  // error in s accepted by lambda_at, relative
constexpr double kEps = std::numeric_limits<double>::epsilon();

/// The positive nodes and their weights of the 16-point Gauss-Legendre rule on [-1, 1].
struct GaussRule {
  std::array<double, kGaussPoints / 2> x{};
  std::array<double, kGaussPoints / 2> w{};
};

/// Roots of the Legendre polynomial P_16 by Newton's method in long double.
GaussRule make_gauss_rule() {
  GaussRule rule;
  constexpr int n = kGaussPoints;
  const long double pi = 3.141592653589793238462643383279502884L;
  for (int i = 0; i < n / 2; ++i) {
    long double x =
        std::cos(pi * (static_cast<long double>(i) + 0.75L) / (static_cast<long double>(n) + 0.5L));
    long double dp = 1.0L;
    for (int iter = 0; iter < 100; ++iter) {
      long double p0 = 1.0L;
      long double p1 = x;
      for (int k = 2; k <= n; ++k) {
        const long double kk = static_cast<long double>(k);
        const long double p2 = ((2.0L * kk - 1.0L) * x * p1 - (kk - 1.0L) * p0) / kk;
        p0 = p1;
        p1 = p2;
      }
      dp = static_cast<long double>(n) * (x * p1 - p0) / (x * x - 1.0L);
      const long double dx = p1 / dp;
      x -= dx;
      if (std::fabs(dx) < 1e-19L) break;
    }
    rule.x[static_cast<std::size_t>(i)] = static_cast<double>(x);
    rule.w[static_cast<std::size_t>(i)] = static_cast<double>(2.0L / ((1.0L - x * x) * dp * dp));
  }
  return rule;
}

const GaussRule& gauss_rule() {
  static const GaussRule rule = make_gauss_rule();
  return rule;
}

inline Vec3 first_derivative(const std::array<Vec3, 3>& d, double u) {
  const double v = 1.0 - u;
  return (v * v) * d[0] + (2.0 * v * u) * d[1] + (u * u) * d[2];
}

inline Vec3 second_derivative(const std::array<Vec3, 3>& d, double u) {
  return 2.0 * ((1.0 - u) * (d[1] - d[0]) + u * (d[2] - d[1]));
}

inline Vec3 third_derivative(const std::array<Vec3, 3>& d) {
  return 2.0 * (d[2] - 2.0 * d[1] + d[0]);
}

}  // namespace

CubicChain::CubicChain(const std::vector<Controls>& segments, const std::vector<double>& breaks)
    : breaks_(breaks) {
  assert(!segments.empty() && breaks.size() == segments.size() + 1);
  assert(breaks.front() == 0.0 && breaks.back() == 1.0);
  segments_.reserve(segments.size());
  for (std::size_t k = 0; k < segments.size(); ++k) {
    Segment seg;
    seg.b = segments[k];
    for (std::size_t i = 0; i < 3; ++i) seg.d[i] = 3.0 * (seg.b[i + 1] - seg.b[i]);
    seg.lambda0 = breaks[k];
    seg.lambda1 = breaks[k + 1];
    assert(seg.lambda1 > seg.lambda0);
    seg.inv_width = 1.0 / (seg.lambda1 - seg.lambda0);
    seg.d_scale = std::max({seg.d[0].norm(), seg.d[1].norm(), seg.d[2].norm()});
    assert(seg.d_scale > 0.0);
    segments_.push_back(seg);
  }

  // A first estimate of the length sets the absolute tolerance of the table.
  double estimate = 0.0;
  for (const Segment& seg : segments_) {
    for (int j = 0; j < kInitialIntervals; ++j) {
      estimate += integrate(seg, static_cast<double>(j) / kInitialIntervals,
                            static_cast<double>(j + 1) / kInitialIntervals);
    }
  }
  lambda_.push_back(0.0);
  s_.push_back(0.0);
  for (std::uint32_t k = 0; k < segments_.size(); ++k) {
    const Segment& seg = segments_[k];
    const double tol_per_u = kTableTolerance * estimate * (seg.lambda1 - seg.lambda0);
    for (int j = 0; j < kInitialIntervals; ++j) {
      const double u_a = static_cast<double>(j) / kInitialIntervals;
      const double u_b = static_cast<double>(j + 1) / kInitialIntervals;
      refine(k, u_a, u_b, integrate(seg, u_a, u_b), tol_per_u, kIntervalFloor * estimate, 0);
    }
  }
  lambda_.back() = 1.0;
  newton_tol_ = kNewtonTolerance * s_.back();
}

void CubicChain::refine(std::uint32_t k, double u_a, double u_b, double coarse, double tol_per_u,
                        double abs_floor, int depth) {
  const Segment& seg = segments_[k];
  const double u_m = 0.5 * (u_a + u_b);
  const double left = integrate(seg, u_a, u_m);
  const double right = integrate(seg, u_m, u_b);
  const double error = std::abs(left + right - coarse);
  const double width_lambda = (u_b - u_a) * (seg.lambda1 - seg.lambda0);
  const bool accept = error <= std::max(tol_per_u * (u_b - u_a), abs_floor) || depth >= kMaxDepth ||
                      width_lambda <= 64.0 * kEps;
  if (!accept) {
    refine(k, u_a, u_m, left, tol_per_u, abs_floor, depth + 1);
    refine(k, u_m, u_b, right, tol_per_u, abs_floor, depth + 1);
    return;
  }
  // Store the two halves, each with its own 16-point value: s_at() then reproduces the knots.
  const double halves[2][3] = {{u_a, u_m, left}, {u_m, u_b, right}};
  for (const auto& h : halves) {
    Interval iv;
    iv.u_a = h[0];
    iv.u_b = h[1];
    iv.segment = k;
    iv.v_a = speed(seg, iv.u_a);
    iv.v_b = speed(seg, iv.u_b);
    const double lambda_a = lambda_.back();
    const double lambda_b =
        iv.u_b >= 1.0 ? seg.lambda1 : seg.lambda0 + iv.u_b * (seg.lambda1 - seg.lambda0);
    iv.du_dlambda = (iv.u_b - iv.u_a) / (lambda_b - lambda_a);
    iv.dlambda_du = (lambda_b - lambda_a) / (iv.u_b - iv.u_a);
    intervals_.push_back(iv);
    lambda_.push_back(lambda_b);
    s_.push_back(s_.back() + h[2]);
  }
}

double CubicChain::speed(const Segment& seg, double u) const {
  return first_derivative(seg.d, u).norm();
}

double CubicChain::integrate(const Segment& seg, double u_a, double u_b) const {
  const GaussRule& rule = gauss_rule();
  const double half = 0.5 * (u_b - u_a);
  const double mid = 0.5 * (u_a + u_b);
  double sum = 0.0;
  for (std::size_t j = 0; j < rule.x.size(); ++j) {
    const double dx = half * rule.x[j];
    sum += rule.w[j] * (speed(seg, mid - dx) + speed(seg, mid + dx));
  }
  return half * sum;
}

std::size_t CubicChain::segment_index(double lambda) const {
  if (segments_.size() == 1) return 0;
  const auto first = breaks_.begin() + 1;
  const auto last = breaks_.end() - 1;
  return static_cast<std::size_t>(std::upper_bound(first, last, lambda) - first);
}

std::size_t CubicChain::interval_by_lambda(double lambda) const {
  const auto first = lambda_.begin() + 1;
  const auto last = lambda_.end() - 1;
  return static_cast<std::size_t>(std::upper_bound(first, last, lambda) - first);
}

std::size_t CubicChain::interval_by_length(double s) const {
  const auto first = s_.begin() + 1;
  const auto last = s_.end() - 1;
  return static_cast<std::size_t>(std::upper_bound(first, last, s) - first);
}

Vec3 CubicChain::point(double lambda) const {
  lambda = std::clamp(lambda, 0.0, 1.0);
  const Segment& seg = segments_[segment_index(lambda)];
  const double u =
      lambda >= seg.lambda1 ? 1.0 : std::clamp((lambda - seg.lambda0) * seg.inv_width, 0.0, 1.0);
  const double v = 1.0 - u;
  return (v * v * v) * seg.b[0] + (3.0 * v * v * u) * seg.b[1] + (3.0 * v * u * u) * seg.b[2] +
         (u * u * u) * seg.b[3];
}

Vec3 CubicChain::tangent(double lambda) const {
  lambda = std::clamp(lambda, 0.0, 1.0);
  const Segment& seg = segments_[segment_index(lambda)];
  const double u =
      lambda >= seg.lambda1 ? 1.0 : std::clamp((lambda - seg.lambda0) * seg.inv_width, 0.0, 1.0);
  const double tiny = 1e-12 * seg.d_scale;
  const Vec3 d1 = first_derivative(seg.d, u);
  const double n1 = d1.norm();
  if (n1 > tiny) return d1 / n1;
  // c'(u + h) ~ c^(k)(u) h^(k-1) / (k-1)!: ahead of u the direction is +c^(k); at the goal the
  // path is left behind, so the direction of arrival is (-1)^(k-1) c^(k).
  const bool at_goal = lambda >= 1.0;
  const Vec3 d2 = second_derivative(seg.d, u);
  const double n2 = d2.norm();
  if (n2 > tiny) return (at_goal ? -1.0 : 1.0) * d2 / n2;
  const Vec3 d3 = third_derivative(seg.d);
  return d3.normalized();
}

double CubicChain::s_at(double lambda) const {
  if (!(lambda > 0.0)) return 0.0;
  if (lambda >= 1.0) return s_.back();
  const std::size_t i = interval_by_lambda(lambda);
  const Interval& iv = intervals_[i];
  const double u = std::clamp(iv.u_a + (lambda - lambda_[i]) * iv.du_dlambda, iv.u_a, iv.u_b);
  return s_[i] + integrate(segments_[iv.segment], iv.u_a, u);
}

double CubicChain::lambda_at(double s) const {
  if (!(s > 0.0)) return 0.0;
  if (s >= s_.back()) return 1.0;
  const std::size_t i = interval_by_length(s);
  const Interval& iv = intervals_[i];
  const Segment& seg = segments_[iv.segment];
  const double ds = s_[i + 1] - s_[i];
  const double du = iv.u_b - iv.u_a;
  if (!(ds > 0.0)) return lambda_[i];

  // Start: invert the cubic Hermite model of s(u) on the interval (values and speeds at its ends).
  const double r = std::clamp((s - s_[i]) / ds, 0.0, 1.0);
  const double m0 = iv.v_a * du / ds;
  const double m1 = iv.v_b * du / ds;
  double t = r;
  {
    double lo = 0.0;
    double hi = 1.0;
    for (int iter = 0; iter < 12; ++iter) {
      const double w = 1.0 - t;
      const double h = t * t * (3.0 - 2.0 * t) + m0 * t * w * w - m1 * t * t * w - r;
      if (h > 0.0) {
        hi = t;
      } else {
        lo = t;
      }
      const double dh = 6.0 * t * w + m0 * w * (1.0 - 3.0 * t) + m1 * t * (3.0 * t - 2.0);
      double next = dh > 0.0 ? t - h / dh : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const double step = next - t;
      t = next;
      if (std::abs(step) < 1e-10) break;
    }
  }

  // Polish: Newton on the exact quadrature, bracketed by the interval. Converged when the residual
  // in s is below newton_tol_ and the lambda correction it implies is below kNewtonTolerance (the
  // second matters where the speed is small).
  double lo = iv.u_a;
  double hi = iv.u_b;
  double u = iv.u_a + t * du;
  const double offset = s_[i] - s;  // exact when s is close to s_[i]
  const double u_tol = kNewtonTolerance * iv.du_dlambda;
  for (int iter = 0; iter < 64; ++iter) {
    const double g = offset + integrate(seg, iv.u_a, u);
    const Vec3 d1 = first_derivative(seg.d, u);
    const double v = d1.norm();
    const double residual = std::abs(g);
    if (residual <= newton_tol_ && residual <= u_tol * v) break;
    if (g > 0.0) {
      hi = u;
    } else {
      lo = u;
    }
    double next = 0.5 * (lo + hi);
    bool done = false;
    if (v > 0.0) {
      const double step = -g / v;
      if (u + step > lo && u + step < hi) {
        next = u + step;
        // A small step leaves a residual of about |v'| step^2 / 2 (v' = c'.c'' / |c'|).
        const double dv = std::abs(d1.dot(second_derivative(seg.d, u))) / v;
        const double left = 0.5 * dv * step * step;
        done = std::abs(step) <= 1e-6 * du && left <= newton_tol_ && left <= u_tol * v;
      }
    }
    if (std::abs(next - u) <= 2.0 * kEps * std::abs(u)) done = true;  // at rounding level
    u = next;
    if (done || hi - lo <= 4.0 * kEps * std::max(1.0, std::abs(u))) break;
  }
  const double lambda = lambda_[i] + (u - iv.u_a) * iv.dlambda_du;
  return std::clamp(lambda, lambda_[i], lambda_[i + 1]);
}

}  // namespace collmap::paths::internal
