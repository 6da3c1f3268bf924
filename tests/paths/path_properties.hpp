// SPDX-License-Identifier: MIT
#pragma once

// Property checks and oracles shared by the path tests: arc-length round trips at random points,
// unit speed of point_at(), tangents against numerical derivatives, translation, and an independent
// arc-length oracle (chord sums refined by Richardson extrapolation).

#include <collmap/core/types.hpp>
#include <collmap/paths/path.hpp>
#include <collmap/paths/translated_path.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace collmap::paths::checks {

/// A point in extended precision for the oracles.
using Vec3L = Eigen::Matrix<long double, 3, 1>;

inline Vec3L widen(const Vec3& p) { return p.cast<long double>(); }

/// Largest errors of the two round trips over random points.
struct RoundTripErrors {
  double s = 0.0;       //!< max |s_at(lambda_at(s)) - s| / length
  double lambda = 0.0;  //!< max |lambda_at(s_at(l)) - l|
};

/// Round trips s -> lambda -> s and lambda -> s -> lambda at `count` random points
/// (std::mt19937(42)), and at the ends.
inline RoundTripErrors round_trip_errors(const Path& path, int count = 5000) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double length = path.length();
  RoundTripErrors e;
  for (int i = 0; i < count; ++i) {
    const double s = unit(rng) * length;
    e.s = std::max(e.s, std::abs(path.s_at(path.lambda_at(s)) - s) / length);
    const double l = unit(rng);
    e.lambda = std::max(e.lambda, std::abs(path.lambda_at(path.s_at(l)) - l));
  }
  for (const double l : {0.0, 1.0}) {
    e.lambda = std::max(e.lambda, std::abs(path.lambda_at(path.s_at(l)) - l));
    e.s = std::max(e.s, std::abs(path.s_at(l) - l * length) / length);
  }
  return e;
}

/// Max relative deviation of |point_at(s + ds) - point_at(s)| from ds (ds = 1e-6 length) at
/// random s: point_at() must move along the curve at unit speed.
inline double unit_speed_error(const Path& path, int count = 2000) {
  std::mt19937 rng(42);
  const double length = path.length();
  const double ds = 1e-6 * length;
  std::uniform_real_distribution<double> start(0.0, length - ds);
  double worst = 0.0;
  for (int i = 0; i < count; ++i) {
    const double s = start(rng);
    const double chord = (path.point_at(s + ds) - path.point_at(s)).norm();
    worst = std::max(worst, std::abs(chord - ds) / ds);
  }
  return worst;
}

/// Max angle-like deviation |tangent - normalized central difference of point(lambda)| at random
/// lambda away from the ends (h = 1e-6).
inline double tangent_error(const Path& path, int count = 2000) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> lambda(1e-3, 1.0 - 1e-3);
  const double h = 1e-6;
  double worst = 0.0;
  for (int i = 0; i < count; ++i) {
    const double l = lambda(rng);
    const Vec3 t = path.tangent(l);
    const Vec3 numeric = (path.point(l + h) - path.point(l - h)).normalized();
    worst = std::max(worst, (t - numeric).norm());
    worst = std::max(worst, std::abs(t.norm() - 1.0));
  }
  return worst;
}

/// A translated copy has the base's length, tangents and s <-> lambda map, and its points moved.
inline void expect_translates(const PathPtr& base, const Vec3& offset) {
  const PathPtr moved = translate(base, offset);
  EXPECT_EQ(moved->length(), base->length());
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const double l = unit(rng);
    const double s = unit(rng) * base->length();
    EXPECT_LE((moved->point(l) - (base->point(l) + offset)).norm(), 1e-12 * (1.0 + offset.norm()));
    EXPECT_EQ(moved->tangent(l), base->tangent(l));
    EXPECT_EQ(moved->s_at(l), base->s_at(l));
    EXPECT_EQ(moved->lambda_at(s), base->lambda_at(s));
  }
  std::vector<Vec3> vertices = base->linear_vertices();
  for (Vec3& v : vertices) v += offset;
  EXPECT_EQ(moved->linear_vertices(), vertices);
}

/// Length of a curve by chord sums with n0 * 2^k uniform chords (k = 0 .. levels - 1), refined
/// by Romberg (Richardson) extrapolation: the chord-sum error of a smooth curve is a series in
/// even powers of the chord parameter step.
struct OracleLength {
  double value = 0.0;  //!< extrapolated length, m
  double error = 0.0;  //!< |difference of the last two extrapolations|, m
};

template <class Curve>  // Curve: long double t -> Vec3L
OracleLength chord_length(const Curve& curve, long double a, long double b, int n0 = 64,
                          int levels = 11) {
  std::vector<std::vector<long double>> r(static_cast<std::size_t>(levels));
  for (int k = 0; k < levels; ++k) {
    const long double n = static_cast<long double>(n0) * std::ldexp(1.0L, k);
    long double sum = 0.0L;
    Vec3L previous = curve(a);
    for (long double j = 1.0L; j <= n; j += 1.0L) {
      const Vec3L next = curve(j == n ? b : a + (b - a) * j / n);
      sum += (next - previous).norm();
      previous = next;
    }
    auto& row = r[static_cast<std::size_t>(k)];
    row.push_back(sum);
    for (std::size_t j = 1; j <= static_cast<std::size_t>(k); ++j) {
      const long double factor = std::ldexp(1.0L, 2 * static_cast<int>(j)) - 1.0L;
      const auto& above = r[static_cast<std::size_t>(k) - 1];
      row.push_back(row[j - 1] + (row[j - 1] - above[j - 1]) / factor);
    }
  }
  const auto& last = r.back();
  const auto& before = r[r.size() - 2];
  OracleLength out;
  out.value = static_cast<double>(last.back());
  out.error = static_cast<double>(std::fabs(last.back() - before.back()));
  return out;
}

}  // namespace collmap::paths::checks
