// SPDX-License-Identifier: MIT
#pragma once

// Independent oracles for the disc-pair analysis tests: the overlap predicate written out from
// the definition (xy distance <= r_high + r_low and the height ranges meet), positions sampled on
// the servo grid straight from the trajectories, and direct sample-by-sample collision checks of
// two motions (delayed or translated). Nothing here calls collmap::analysis.

#include <algorithm>
#include <array>
#include <cmath>
#include <collmap/core/types.hpp>
#include <collmap/paths/path.hpp>
#include <collmap/paths/trajectory.hpp>
#include <collmap/shapes/disc.hpp>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace collmap::test_support {

/// True when the upright cylinders `high` at ph and `low` at pl overlap (touching counts).
inline bool discs_overlap(const Vec3& ph, const shapes::Disc& high, const Vec3& pl,
                          const shapes::Disc& low) {
  const double dx = ph.x() - pl.x();
  const double dy = ph.y() - pl.y();
  const double r = high.radius + low.radius;
  const bool xy = std::sqrt(dx * dx + dy * dy) <= r;
  const bool heights = pl.z() <= ph.z() + high.height && ph.z() <= pl.z() + low.height;
  return xy && heights;
}

/// How far the pair is from flipping the predicate: the smallest of |xy gap| and the two height
/// gaps (m). Cases closer than ~1e-9 are ties whose outcome rounding may decide either way.
inline double tie_margin(const Vec3& ph, const shapes::Disc& high, const Vec3& pl,
                         const shapes::Disc& low) {
  const double xy = std::hypot(ph.x() - pl.x(), ph.y() - pl.y()) - (high.radius + low.radius);
  const double z1 = pl.z() - (ph.z() + high.height);
  const double z2 = ph.z() - (pl.z() + low.height);
  return std::min({std::abs(xy), std::abs(z1), std::abs(z2)});
}

/// Number of samples t_k = k * dt needed until time t is covered: K + 1 with K = ceil(t/dt - 1e-9).
inline std::size_t samples_until(double t, double dt) {
  const double k = std::ceil(std::max(0.0, t) / dt - 1e-9);
  return static_cast<std::size_t>(std::max(0.0, k)) + 1;
}

/// Positions of a trajectory at t_k = k * dt, k = 0 .. n - 1.
inline std::vector<Vec3> sample_positions(const paths::Trajectory& trajectory, double dt,
                                          std::size_t n) {
  std::vector<Vec3> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = trajectory.position(static_cast<double>(k) * dt);
  return out;
}

/// Element i of positions, or the last one past the end (the robot rests at its goal).
inline const Vec3& at_or_last(const std::vector<Vec3>& positions, std::size_t i) {
  return positions[std::min(i, positions.size() - 1)];
}

/// A motion sampled on the grid, optionally delayed by whole samples and translated in xy.
struct SampledMotion {
  const std::vector<Vec3>* positions = nullptr;  //!< undelayed, untranslated samples
  long delay_samples = 0;                        //!< m: position at k is the original at k - m
  Vec2 offset = Vec2::Zero();                    //!< xy translation, m

  /// Position at sample k.
  Vec3 at(std::size_t k) const {
    const long j = static_cast<long>(k) - delay_samples;
    Vec3 p = j <= 0 ? positions->front() : at_or_last(*positions, static_cast<std::size_t>(j));
    p.x() += offset.x();
    p.y() += offset.y();
    return p;
  }
  /// Samples until this motion has come to rest for good.
  std::size_t extent() const {
    return positions->size() + static_cast<std::size_t>(std::max(0L, delay_samples));
  }
};

/// Result of a direct sample-by-sample check.
struct DirectCheck {
  std::optional<std::size_t> first;                          //!< first colliding sample
  double min_tie = std::numeric_limits<double>::infinity();  //!< smallest tie_margin seen
};

/// Checks every sample until both motions rest: first k where the discs overlap.
inline DirectCheck direct_collision(const std::vector<Vec3>& high, const shapes::Disc& high_disc,
                                    const SampledMotion& low, const shapes::Disc& low_disc,
                                    bool stop_at_first = true) {
  DirectCheck out;
  const std::size_t n = std::max(high.size(), low.extent()) + 1;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& ph = at_or_last(high, k);
    const Vec3 pl = low.at(k);
    out.min_tie = std::min(out.min_tie, tie_margin(ph, high_disc, pl, low_disc));
    if (discs_overlap(ph, high_disc, pl, low_disc)) {
      if (!out.first) out.first = k;
      if (stop_at_first) return out;
    }
  }
  return out;
}

/// The brute-force minimal delay: the smallest m for which the low robot delayed by m samples
/// does not collide at any sample (direct distances, past the grid until both rest); nullopt
/// when none up to m_max. `tie` is set when a decision rested on a margin below 1e-9 m.
struct BruteDelay {
  std::optional<long> m;  //!< delay in samples
  bool tie = false;       //!< a decision was within rounding of the other outcome
};

inline BruteDelay brute_force_delay(const std::vector<Vec3>& high, const shapes::Disc& high_disc,
                                    const std::vector<Vec3>& low, const shapes::Disc& low_disc,
                                    long m_max) {
  BruteDelay out;
  for (long m = 0; m <= m_max; ++m) {
    const SampledMotion moved{&low, m, Vec2::Zero()};
    const DirectCheck check = direct_collision(high, high_disc, moved, low_disc, true);
    if (check.first) {
      const Vec3& ph = at_or_last(high, *check.first);
      if (tie_margin(ph, high_disc, moved.at(*check.first), low_disc) < 1e-9) out.tie = true;
      continue;
    }
    if (check.min_tie < 1e-9) out.tie = true;
    out.m = m;
    return out;
  }
  return out;
}

/// Direct collision checks of the low robot with its path translated by delta (timing
/// unchanged) against the high robot, at every sample until both rest. Remembers the samples that
/// collided recently and tries them first (consecutive queries are usually nearby deltas).
class TranslationChecker {
 public:
  TranslationChecker(const std::vector<Vec3>& high, const shapes::Disc& high_disc,
                     const std::vector<Vec3>& low, const shapes::Disc& low_disc)
      : high_(high),
        low_(low),
        high_disc_(high_disc),
        low_disc_(low_disc),
        n_(std::max(high.size(), low.size())) {}

  /// True when the translated pair overlaps at some sample.
  bool collides(const Vec2& delta) {
    auto hit = [&](std::size_t k) {
      Vec3 pl = at_or_last(low_, k);
      pl.x() += delta.x();
      pl.y() += delta.y();
      return discs_overlap(at_or_last(high_, k), high_disc_, pl, low_disc_);
    };
    for (const std::size_t k : recent_) {
      if (hit(k)) return true;
    }
    for (std::size_t k = 0; k < n_; ++k) {
      if (hit(k)) {
        recent_[next_] = k;
        next_ = (next_ + 1) % recent_.size();
        return true;
      }
    }
    return false;
  }

  /// Smallest d >= 0 with d * direction collision-free: steps of `step` from 0, the first free
  /// step refined by bisection to 1e-9 m. nullopt when none up to max_distance.
  std::optional<double> ray_exit(const Vec2& direction, double max_distance, double step = 1e-4) {
    if (!collides(Vec2::Zero())) return 0.0;
    for (long i = 1;; ++i) {
      const double d = static_cast<double>(i) * step;
      if (d > max_distance) return std::nullopt;
      if (!collides(d * direction)) {
        double a = d - step, b = d;
        while (b - a > 1e-9) {
          const double m = 0.5 * (a + b);
          (collides(m * direction) ? a : b) = m;
        }
        return b;
      }
    }
  }

 private:
  const std::vector<Vec3>& high_;
  const std::vector<Vec3>& low_;
  shapes::Disc high_disc_, low_disc_;
  std::size_t n_;
  std::array<std::size_t, 8> recent_{};
  std::size_t next_ = 0;
};

/// Convenience: does the undelayed, untranslated pair collide at some sample?
inline bool direct_collides(const std::vector<Vec3>& high, const shapes::Disc& high_disc,
                            const std::vector<Vec3>& low, const shapes::Disc& low_disc) {
  return direct_collision(high, high_disc, SampledMotion{&low, 0, Vec2::Zero()}, low_disc)
      .first.has_value();
}

/// The intervals [lo, hi] of s in [0, L] where a disc at p overlaps low_disc placed at s on
/// low_path, found by sampling s at n + 1 points, locating every change of the predicate and
/// bisecting it to 1e-12 m.
inline std::vector<std::pair<double, double>> dense_overlap_intervals(const Vec3& p,
                                                                      const shapes::Disc& high_disc,
                                                                      const paths::Path& low_path,
                                                                      const shapes::Disc& low_disc,
                                                                      int n = 20000) {
  const double length = low_path.length();
  auto in = [&](double s) { return discs_overlap(p, high_disc, low_path.point_at(s), low_disc); };
  auto s_of = [&](int i) { return i == n ? length : length * static_cast<double>(i) / n; };
  // Boundary between s_a (value va) and s_b (value !va): bisect to 1e-12.
  auto refine = [&](double a, double b, bool va) {
    while (b - a > 1e-12) {
      const double m = 0.5 * (a + b);
      if (m <= a || m >= b) break;
      (in(m) == va ? a : b) = m;
    }
    return va ? a : b;  // the last point inside
  };
  std::vector<std::pair<double, double>> out;
  bool prev = in(0.0);
  double lo = 0.0;
  double s_prev = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double s = s_of(i);
    const bool cur = in(s);
    if (cur != prev) {
      if (cur) {
        lo = refine(s_prev, s, false);
      } else {
        out.emplace_back(lo, refine(s_prev, s, true));
      }
    }
    prev = cur;
    s_prev = s;
  }
  if (prev) out.emplace_back(lo, length);
  return out;
}

}  // namespace collmap::test_support
