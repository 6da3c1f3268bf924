// SPDX-License-Identifier: MIT
#include <collmap/analysis/avoidance/speed_reduction.hpp>

#include "avoidance/convex_polygon_internal.hpp"

#include <collmap/analysis/map/tlvstc.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/servo_timing.hpp>

#include <algorithm>
#include <cmath>
#include <future>
#include <limits>
#include <string>
#include <vector>

namespace collmap::analysis {

const char* to_string(SpeedReductionMethod method) {
  switch (method) {
    case SpeedReductionMethod::Original: return "original";
    case SpeedReductionMethod::ServoOptimal: return "servo_optimal";
    case SpeedReductionMethod::MinimalDelay: return "minimal_delay";
  }
  return "?";
}

namespace {

using internal::Polygon;

constexpr double kThin = 1e-6;  // m and m/s: how far thinning may move a reachable set
constexpr std::size_t kMaxVertices = 2048;  // per convex piece
using Pieces = std::vector<Polygon>;

// The reachable set of (s, v) at one sample as a union of convex pieces.
struct Chain {
  bool outer = false;  // outer: contains every continuous-time state; inner: servo-rate states
  double dt = 0.0, accel = 0.0, vmax = 0.0, length = 0.0, margin = 0.0;
  std::size_t max_pieces = 64;

  // One servo period of motion, then the box 0 <= s <= L, 0 <= v <= vmax.
  Pieces step(Pieces in) const {
    Pieces out;
    const Vec2 chord(0.5 * accel * dt * dt, accel * dt);  // constant acceleration +-accel
    const Vec2 lens(0.25 * accel * dt * dt, 0.0);          // switching inside the period
    for (Polygon& p : in) {
      internal::shear(p, dt);
      Polygon q = internal::minkowski_segment(p, chord);
      if (outer) q = internal::minkowski_segment(q, lens);
      // The box 0 <= s <= L, 0 <= v <= vmax, clipping only the sides the polygon crosses.
      Vec2 lo = q.front(), hi = q.front();
      for (const Vec2& x : q) {
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
      }
      if (hi.y() > vmax) q = internal::clip(q, Vec2(0, 1), vmax);
      if (!q.empty() && lo.y() < 0.0) q = internal::clip(q, Vec2(0, -1), 0.0);
      if (!q.empty() && hi.x() > length) q = internal::clip(q, Vec2(1, 0), length);
      if (!q.empty() && lo.x() < 0.0) q = internal::clip(q, Vec2(-1, 0), 0.0);
      if (q.empty()) continue;
      // Keep the vertex count small: the inner set may only shrink, the outer one is grown
      // back by what thinning took off, so each stays on its side of the true set.
      double lost = internal::thin(q, kThin);
      // A bound on the work and memory: very fine polygons are thinned harder.
      for (double tol = 10.0 * kThin; q.size() > kMaxVertices && tol < 1e-2; tol *= 10.0) {
        lost = std::max(lost, internal::thin(q, tol));
      }
      if (outer && lost > 0.0) {
        q = internal::minkowski_segment(q, Vec2(lost, 0.0));
        q = internal::minkowski_segment(q, Vec2(0.0, lost));
      }
      out.push_back(std::move(q));
    }
    return out;
  }

  // Keeps the parts of the pieces whose s avoids the region's intervals.
  Pieces avoid(Pieces in, const IntervalSet& region) const {
    if (region.empty()) return in;
    const double eps = outer ? 0.0 : margin;
    const auto& ivs = region.intervals();
    // The intervals are closed and clipped to [0, L]: one that starts at s = 0 (ends at L)
    // leaves no free s before (after) it. The outer chain keeps the closures of the gaps
    // (eps = 0), which would otherwise keep s = 0 (s = L) alive inside the region: the robot
    // resting at its start under the high robot.
    const bool gap_before = ivs.front().lo > 0.0;
    const bool gap_after = ivs.back().hi < length;
    Pieces out;
    for (const Polygon& p : in) {
      double gap_lo = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i <= ivs.size(); ++i) {
        const double gap_hi = i < ivs.size() ? ivs[i].lo - eps : std::numeric_limits<double>::infinity();
        const bool exists = (i > 0 || gap_before) && (i < ivs.size() || gap_after);
        if (exists && gap_lo <= gap_hi) {
          Polygon q = p;
          if (std::isfinite(gap_hi)) q = internal::clip(q, Vec2(1, 0), gap_hi);
          if (!q.empty() && std::isfinite(gap_lo)) q = internal::clip(q, Vec2(-1, 0), -gap_lo);
          if (!q.empty()) out.push_back(std::move(q));
        }
        if (i < ivs.size()) gap_lo = ivs[i].hi + eps;
      }
    }
    if (out.size() > max_pieces) {
      if (outer) {
        std::vector<Vec2> all;
        for (const Polygon& p : out) all.insert(all.end(), p.begin(), p.end());
        out = Pieces{internal::convex_hull(std::move(all))};
      } else {
        std::sort(out.begin(), out.end(), [](const Polygon& a, const Polygon& b) {
          return internal::area(a) > internal::area(b);
        });
        out.resize(max_pieces);
      }
    }
    return out;
  }
};

constexpr double kTol = 1e-10;
// The inner chain accepts (L, 0) only this close to its set: the walk back follows the boundary
// of the sets (a time-optimal timing does) and needs the room up to kTol for rounding.
constexpr double kGoalTol = 1e-12;

bool reaches_goal(const Pieces& pieces, double length, double tol) {
  for (const Polygon& p : pieces) {
    double s_max = -std::numeric_limits<double>::infinity();
    for (const Vec2& v : p) s_max = std::max(s_max, v.x());
    if (s_max < length - tol) continue;
    if (internal::contains(p, Vec2(length, 0.0), tol)) return true;
  }
  return false;
}

// The u in [lo, hi] at which x0 + u w lies deepest in the convex polygon p (>= 3 vertices,
// counter-clockwise), and that depth: the smallest signed distance to an edge's line, negative
// outside. The depth min_i (alpha_i + beta_i u) is concave in u, so a ternary search finds it.
// Points and segments (no depth) give the middle of the range and a depth of -kTol, which ranks
// them below any polygon that holds the point.
double deepest(const Polygon& p, const Vec2& x0, const Vec2& w, double lo, double hi,
               double& best_depth) {
  const double mid = 0.5 * (lo + hi);
  if (p.size() < 3) {
    best_depth = -kTol;
    return mid;
  }
  std::vector<double> alpha, beta;
  alpha.reserve(p.size());
  beta.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 e = p[i + 1 < p.size() ? i + 1 : 0] - p[i];
    const double len = e.norm();
    if (len == 0.0) continue;
    alpha.push_back(internal::cross(e, x0 - p[i]) / len);
    beta.push_back(internal::cross(e, w) / len);
  }
  // Lines that stay above the smallest per-line maximum over [lo, hi] can never be the minimum:
  // drop them (near the boundary only a few lines matter).
  {
    double ceiling = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < alpha.size(); ++i) {
      ceiling = std::min(ceiling, std::max(alpha[i] + beta[i] * lo, alpha[i] + beta[i] * hi));
    }
    std::size_t kept = 0;
    for (std::size_t i = 0; i < alpha.size(); ++i) {
      if (std::min(alpha[i] + beta[i] * lo, alpha[i] + beta[i] * hi) <= ceiling) {
        alpha[kept] = alpha[i];
        beta[kept] = beta[i];
        ++kept;
      }
    }
    alpha.resize(kept);
    beta.resize(kept);
  }
  auto depth = [&](double u) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < alpha.size(); ++i) d = std::min(d, alpha[i] + beta[i] * u);
    return d;
  };
  // Well inside already: the middle will do.
  best_depth = depth(mid);
  if (best_depth >= 1e3 * kTol) return mid;
  const double scale = w.norm();
  // Golden-section search: one depth evaluation per step.
  constexpr double kGolden = 0.6180339887498949;
  double a = hi - kGolden * (hi - lo), b = lo + kGolden * (hi - lo);
  double da = depth(a), db = depth(b);
  for (int i = 0; i < 48 && (hi - lo) * scale > 1e-15; ++i) {
    if (da < db) {
      lo = a;
      a = b;
      da = db;
      b = lo + kGolden * (hi - lo);
      db = depth(b);
    } else {
      hi = b;
      b = a;
      db = da;
      a = hi - kGolden * (hi - lo);
      da = depth(a);
    }
  }
  const double u = 0.5 * (lo + hi);
  const double d = depth(u);
  if (d < best_depth) return mid;
  best_depth = d;
  return u;
}

}  // namespace

SpeedReduction reduce_speed(const CollisionRegion& region, const VelocityProfile& low,
                            const VelocityProfile* delay_candidate,
                            const SpeedReductionOptions& options) {
  return reduce_speed(region, std::make_shared<VelocityProfile>(low), low,
                      delay_candidate ? std::make_shared<VelocityProfile>(*delay_candidate)
                                      : nullptr,
                      options);
}

SpeedReduction reduce_speed(const CollisionRegion& region, const std::shared_ptr<const Timing>& own,
                            const VelocityProfile& limits,
                            const std::shared_ptr<const Timing>& delay_candidate,
                            const SpeedReductionOptions& options) {
  if (!own) throw InvalidInput("speed reduction: no timing");
  if (std::abs(own->length() - limits.length()) > 1e-9 * std::max(1.0, limits.length())) {
    throw InvalidInput("speed reduction: the timing covers " + std::to_string(own->length()) +
                       " m but the limits' profile " + std::to_string(limits.length()) + " m");
  }
  SpeedReduction out;
  const TimeGrid& grid = region.grid();
  const double dt = grid.period();
  const double length = own->length();
  // The fastest motion within the limits from the own timing's start.
  const VelocityProfile low(length, limits.vmax(), limits.accel(), own->start_time());
  out.lower_bound = low.arrival_time();
  if (!collides(region, *own)) {
    out.found = true;
    out.method = SpeedReductionMethod::Original;
    out.arrival_time = own->arrival_time();
    out.lower_bound = std::min(out.lower_bound, out.arrival_time);
    out.timing = own;
    return out;
  }
  // Samples from which the goal stays free of the region.
  std::size_t goal_free_from = 0;
  for (std::size_t k = 0; k < region.size(); ++k) {
    if (region.at(k).contains(length)) goal_free_from = k + 1;
  }
  const std::size_t horizon =
      region.size() + static_cast<std::size_t>(std::ceil((low.duration() + 2.0 * low.vmax() /
                                                          low.accel()) / dt)) + 2;
  if (goal_free_from >= region.size()) {
    out.reason = "the low robot's goal lies inside the high robot's final position";
    return out;
  }

  Chain inner;
  inner.dt = dt;
  inner.accel = low.accel();
  inner.vmax = low.vmax();
  inner.length = length;
  inner.margin = options.margin;
  inner.max_pieces = options.max_pieces;
  // The outer chain moves two periods at a time and checks the region at every other sample:
  // fewer constraints and a longer step keep it a superset, at half the cost.
  constexpr std::size_t kOuterStride = 2;
  Chain outer = inner;
  outer.outer = true;
  outer.dt = static_cast<double>(kOuterStride) * dt;

  // The inner chain may start moving at the first sample at or after the start delay; the outer
  // one from the sample before it (rest until the delay is one continuous-time possibility).
  const std::size_t k_inner = grid.first_at_or_after(low.start_time());
  const std::size_t k_outer = static_cast<std::size_t>(std::floor(low.start_time() / dt + 1e-9));

  // Outer chain (the lower bound) on a second thread while the inner one runs here.
  struct OuterResult {
    bool reached = false;
    bool emptied = false;
    std::size_t sample = 0;
  };
  auto run_outer = [&]() {
    OuterResult res;
    Pieces r{Polygon{Vec2(0, 0)}};
    // Moving from an earlier sample than the start delay allows only adds states.
    const std::size_t k_start = k_outer - k_outer % kOuterStride;
    for (std::size_t k = 0; k <= horizon + kOuterStride; k += kOuterStride) {
      if (k > k_start) r = outer.step(std::move(r));
      r = outer.avoid(std::move(r), region.at(k));
      if (r.empty()) {
        res.emptied = true;
        break;
      }
      if (k >= goal_free_from && reaches_goal(r, length, kTol)) {
        res.reached = true;
        res.sample = k;
        break;
      }
    }
    return res;
  };
  std::future<OuterResult> outer_future = std::async(std::launch::async, run_outer);

  // Inner chain: a feasible servo-rate timing, kept per sample for the backtracking.
  std::vector<Pieces> sets;
  std::size_t arrival = 0;
  {
    Pieces r{Polygon{Vec2(0, 0)}};
    for (std::size_t k = 0; k <= horizon; ++k) {
      if (k > k_inner) r = inner.step(std::move(r));
      r = inner.avoid(std::move(r), region.at(k));
      sets.push_back(r);
      if (r.empty()) break;
      if (k >= goal_free_from && k > k_inner && reaches_goal(r, length, kGoalTol)) {
        arrival = k;
        break;
      }
    }
  }

  const OuterResult outer_result = outer_future.get();
  if (!outer_result.reached) {
    out.reason = outer_result.emptied
                     ? "no timing avoids the collision region (the high robot reaches the low "
                       "robot before it can get away)"
                     : "no timing reaches the goal: the high robot rests on the low robot's path";
    out.lower_bound = std::numeric_limits<double>::infinity();
    return out;
  }
  // A timing that arrives by t_j is at (L, 0) at the next checked sample k >= j, so it arrives
  // after t_{k - stride}.
  out.lower_bound = std::max(
      out.lower_bound, outer_result.sample >= kOuterStride
                           ? grid.time(outer_result.sample - kOuterStride)
                           : 0.0);

  std::shared_ptr<const Timing> servo;
  if (arrival > 0) {
    // Walk back from (L, 0): x_{k-1}(u) = (s_k - v_k dt + u dt^2 / 2, v_k - u dt). A
    // time-optimal timing runs along the boundary of the sets, where the feasible range of u is
    // a sliver: take the u that puts x_{k-1} deepest inside its piece, so that rounding never
    // accumulates past kTol (the middle of the kTol-widened range can lie almost kTol outside,
    // and then the next step has no predecessor at all).
    std::vector<double> s(arrival + 1, 0.0), v(arrival + 1, 0.0);
    s[arrival] = length;
    bool ok = true;
    const Vec2 w(0.5 * dt * dt, -dt);
    for (std::size_t k = arrival; k > k_inner && ok; --k) {
      const Vec2 x0(s[k] - v[k] * dt, v[k]);
      bool found = false;
      double u = 0.0, best_depth = -std::numeric_limits<double>::infinity();
      for (const Polygon& p : sets[k - 1]) {
        double lo, hi;
        if (!internal::segment_range(p, x0, w, -low.accel(), low.accel(), kTol, lo, hi)) continue;
        double d;
        const double candidate = deepest(p, x0, w, lo, hi, d);
        if (!found || d > best_depth) {
          found = true;
          best_depth = d;
          u = candidate;
        }
      }
      if (!found) {
        ok = false;
        break;
      }
      const Vec2 x = x0 + u * w;
      s[k - 1] = std::clamp(x.x(), 0.0, length);
      v[k - 1] = std::clamp(x.y(), 0.0, low.vmax());
    }
    if (ok) {
      for (std::size_t k = 0; k <= k_inner; ++k) s[k] = v[k] = 0.0;
      try {
        auto timing = std::make_shared<ServoTiming>(dt, std::move(s), std::move(v), length);
        if (!collides(region, *timing)) servo = timing;
      } catch (const InvalidInput&) {
        servo = nullptr;  // numerically inconsistent walk: fall back to the delay below
      }
    }
  }

  const double servo_arrival =
      servo ? servo->arrival_time() : std::numeric_limits<double>::infinity();
  const double delay_arrival =
      delay_candidate ? delay_candidate->arrival_time() : std::numeric_limits<double>::infinity();
  if (!servo && !delay_candidate) {
    out.reason = "no servo-rate timing was found and no delay avoids the region";
    return out;
  }
  out.found = true;
  if (delay_arrival <= servo_arrival) {
    out.method = SpeedReductionMethod::MinimalDelay;
    out.arrival_time = delay_arrival;
    out.timing = delay_candidate;
  } else {
    out.method = SpeedReductionMethod::ServoOptimal;
    out.arrival_time = servo_arrival;
    out.timing = servo;
  }
  out.lower_bound = std::min(out.lower_bound, out.arrival_time);
  return out;
}

}  // namespace collmap::analysis
