// SPDX-License-Identifier: MIT
#include <collmap/analysis/regions/general_region.hpp>

#include <collmap/core/error.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include "map/parallel_for_internal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace collmap::analysis {

shapes::Placement placement_at(const paths::Path& path, const paths::Heading& heading, double s) {
  const double lambda = path.lambda_at(s);
  double yaw = heading.yaw;
  if (heading.along_tangent) {
    const Vec3 t = path.tangent(lambda);
    yaw = std::atan2(t.y(), t.x());
  }
  return shapes::placement(path.point(lambda), yaw);
}

HeightRange path_heights(const paths::Path& path) {
  const auto [lo, hi] = path.height_bounds();
  return HeightRange{lo, hi};
}

std::optional<HeightRange> placement_heights(const shapes::Placement& placement) {
  if (!(std::abs(placement.linear()(2, 2) - 1.0) < 1e-12)) return std::nullopt;
  const double z = placement.translation().z();
  return HeightRange{z, z};
}

std::optional<std::pair<shapes::Body, shapes::Body>> parts_that_can_touch(
    const shapes::Body& a, HeightRange a_heights, const shapes::Body& b, HeightRange b_heights) {
  // The band of a's frame that b can reach (within the pair's required clearance), widened to
  // whole millimetres.
  const double reach = a.padding() + b.padding();
  auto band = [reach](const shapes::Body& other, HeightRange other_h, HeightRange own_h) {
    const shapes::Bounds x = other.local_bounds();
    constexpr double kGrain = 1e-3;
    return std::pair{std::floor((x.min.z() + other_h.lo - own_h.hi - reach) / kGrain) * kGrain,
                     std::ceil((x.max.z() + other_h.hi - own_h.lo + reach) / kGrain) * kGrain};
  };
  const auto [alo, ahi] = band(b, b_heights, a_heights);
  std::optional<shapes::Body> pa = a.in_z_band(alo, ahi);
  if (!pa) return std::nullopt;
  const auto [blo, bhi] = band(*pa, a_heights, b_heights);
  std::optional<shapes::Body> pb = b.in_z_band(blo, bhi);
  if (!pb) return std::nullopt;
  return std::pair{std::move(*pa), std::move(*pb)};
}

namespace {

// The largest change(previous tangent, tangent) per unit length between 4096 evenly spaced
// samples of the path's tangent.
template <class Change>
double sampled_tangent_rate(const paths::Path& path, const Change& change) {
  constexpr int kSamples = 4096;
  const double length = path.length();
  double worst = 0.0;
  Vec3 prev = path.tangent_at(0.0);
  for (int i = 1; i <= kSamples; ++i) {
    const Vec3 t = path.tangent_at(length * i / kSamples);
    worst = std::max(worst, change(prev, t) / (length / kSamples));
    prev = t;
  }
  return worst;
}

}  // namespace

double point_speed_per_length(const paths::Path& path, const paths::Heading& heading,
                              const shapes::Body& body) {
  if (!heading.along_tangent) return 1.0;
  // Largest turn rate of the xy tangent per unit length, sampled, with a safety factor. Corners
  // of piecewise-linear paths are handled as breakpoints by the builder, not here.
  const std::vector<Vec3> vertices = path.linear_vertices();
  if (!vertices.empty()) return 1.0;
  const double worst = sampled_tangent_rate(path, [](const Vec3& prev, const Vec3& t) {
    const double a0 = std::atan2(prev.y(), prev.x()), a1 = std::atan2(t.y(), t.x());
    double da = std::abs(a1 - a0);
    if (da > M_PI) da = 2.0 * M_PI - da;
    return da;
  });
  return 1.0 + body.radius_about_z() * 1.5 * worst;
}

namespace {

// A bound on how fast the path's unit tangent turns per unit length (its curvature, 1/m),
// sampled like point_speed_per_length's turn rate and with the same safety factor; 0 for
// piecewise-linear paths, whose segments the builder handles one by one.
double tangent_turn_rate(const paths::Path& path) {
  if (!path.linear_vertices().empty() || !(path.length() > 0.0)) return 0.0;
  return 1.5 * sampled_tangent_rate(
                   path, [](const Vec3& prev, const Vec3& t) { return (t - prev).norm(); });
}

// Solves one sample: the intervals of s where the low body overlaps the high body at `high`.
class SampleSolver {
 public:
  // curvature: tangent_turn_rate() of the low path.
  SampleSolver(shapes::ProximityQuery& query, const PathBody& low, double kappa,
               double curvature, double aging_speed, const GeneralRegionOptions& options,
               bool high_turns_on_spot = false)
      : query_(query),
        low_(low),
        length_(low.path->length()),
        kappa_(kappa),
        curvature_(curvature),
        aging_(aging_speed),
        tol_(options.tolerance),
        step_(options.interior_step),
        hulls_(query.has_hulls()),
        pieces_(query.has_pieces()),
        triangles_(query.has_witnesses()),
        high_turns_on_spot_(high_turns_on_spot) {
    // Under tangent heading the pose jumps at the corners of a piecewise-linear path: proofs of
    // freedom may not reach across them.
    breaks_.push_back(0.0);
    const std::vector<Vec3> v = low.path->linear_vertices();
    if (low.heading.along_tangent) {
      double s = 0.0;
      for (std::size_t i = 1; i + 1 < v.size(); ++i) {
        s += (v[i] - v[i - 1]).norm();
        breaks_.push_back(s);
      }
      for (std::size_t i = 1; i < v.size(); ++i) {
        const Vec3 d = v[i] - v[i - 1];
        piece_yaws_.push_back(std::atan2(d.y(), d.x()));
      }
    }
    breaks_.push_back(length_);
    // On a piecewise-linear path the low body translates along each segment (its yaw is fixed,
    // or the segment's under tangent heading): a separating direction then proves a stretch as
    // long as the gap lasts along the segment.
    if (v.size() >= 2) {
      double s = 0.0;
      segment_starts_.push_back(0.0);
      for (std::size_t i = 1; i < v.size(); ++i) {
        const Vec3 d = v[i] - v[i - 1];
        const double n = d.norm();
        segment_dirs_.push_back(n > 0.0 ? Vec3(d / n) : Vec3(Vec3::Zero()));
        s += n;
        if (i + 1 < v.size()) segment_starts_.push_back(s);
      }
    }
  }

  IntervalSet solve(const shapes::Placement& high, double t) {
    // Proofs age with the high body's bounded motion; a turn on the spot (tangent heading at a
    // polyline corner) has no bound, so it voids them.
    if (!witnesses_.empty() &&
        !high.linear().isApprox(high_.linear(), 1e-12) && high_turns_on_spot_) {
      witnesses_.clear();
    }
    high_ = high;
    t_ = t;
    // The triangles that conflicted at the last sample, by stretch of s: the first guesses here.
    prev_hits_.swap(hits_);
    hits_.clear();
    // Drop proofs that have aged out.
    witnesses_.erase(std::remove_if(witnesses_.begin(), witnesses_.end(),
                                    [&](const Witness& w) { return radius(w) <= 0.0; }),
                     witnesses_.end());
    cover_.clear();
    for (const Witness& w : witnesses_) add_cover(w);
    IntervalSet out;
    double pos = 0.0;
    // A free point less than the tolerance before pos, when the stretch between them is not
    // proven free (pos was reached by a step of the tolerance): an overlap found at pos starts
    // there at the earliest.
    double free_before = -1.0;
    int short_steps = 0;  // consecutive steps shorter than kShortStep * step_
    while (true) {
      const double e = covered_end(pos);
      if (e > pos) {
        pos = e;
        free_before = -1.0;
        if (pos >= length_) break;
        continue;
      }
      const double d = clearance(pos);
      if (d == kNear) {
        // The hulls of meshes touch. A mesh-mesh distance costs up to ~200 boolean queries (the
        // shipped TurtleBot3 against the RB-KAIROS frame), so march with boolean queries until
        // the meshes overlap or the hulls part again: an overlap narrower than the step may be
        // missed here (see GeneralRegionOptions::interior_step).
        pos = march(pos, free_before, 0.0, out);
        free_before = -1.0;
        short_steps = 0;
        if (pos >= length_) break;
        continue;
      }
      if (d == 0.0) {
        // Overlap at pos; free just before it (or pos is the start of the path).
        const double lo = free_before >= 0.0 ? boundary_from_free(free_before, pos) : pos;
        // At least the tolerance further, so that the march always ends.
        const double hi = std::max(interval_end(pos), std::min(length_, pos + tol_));
        out.add(lo, hi);
        pos = hi;
        free_before = -1.0;
        short_steps = 0;
        if (pos >= length_) break;
        continue;
      }
      // How far the proofs now reach from pos (a separating direction may reach farther than
      // the clearance).
      const double r = covered_end(pos) - pos;
      short_steps = r < kShortStep * step_ ? short_steps + 1 : 0;
      if (short_steps > kShortSteps) {
        // Bodies that slide past each other keep the proofs short for good (a contact ahead is
        // reached in fewer steps unless it is approached at a grazing angle): march with boolean
        // queries until they overlap or a proof reaches a quarter step. An overlap narrower than
        // the step may be missed here.
        pos = march(pos, free_before, 0.25 * step_, out);
        free_before = -1.0;
        short_steps = 0;
        if (pos >= length_) break;
        continue;
      }
      if (r < tol_) {
        // Nearly touching: near a contact the proofs shrink as fast as they advance. Step by the
        // tolerance, unproven: an overlap that begins in the step is found at its end and
        // reported from the step's start; only one narrower than the tolerance can fall between
        // two steps.
        if (pos >= length_) break;
        free_before = pos;
        pos = std::min(length_, pos + tol_);
        continue;
      }
      // Free with a proof of at least the tolerance: the next loop jumps to the proof's end.
    }
    // Gaps narrower than the tolerance are within the boundaries' accuracy: close them.
    IntervalSet merged;
    const auto& ivs = out.intervals();
    for (std::size_t i = 0; i < ivs.size(); ++i) {
      double lo = ivs[i].lo, hi = ivs[i].hi;
      while (i + 1 < ivs.size() && ivs[i + 1].lo - hi <= tol_) hi = ivs[++i].hi;
      merged.add(lo, hi);
    }
    return merged;
  }

 private:
  // A proof made at s = x and time t: clearance d, and when the low body translates there, the
  // gap g kept along a separating direction whose dot product with the segment's direction is c.
  struct Witness {
    double x, d, t;
    bool directed = false;
    double g = 0.0, c = 0.0;
  };
  static constexpr double kNear = -1.0;
  // After this many consecutive steps shorter than kShortStep * interior_step, the bodies are
  // taken to slide past each other (a contact approached at more than ~1 degree is reached in
  // fewer), and boolean queries take over.
  static constexpr int kShortSteps = 256;
  static constexpr double kShortStep = 1.0 / 16.0;
  // In a march where the hulls touch, at most this many steps between two hull queries.
  static constexpr long kHullSkip = 7;
  // Rounds of witness refinement of one interval end before the full-query bisection takes over.
  static constexpr int kWitnessRounds = 6;
  // Triangle pairs asked of one full query in a witness refinement.
  static constexpr std::size_t kWitnesses = 64;

  // FCL's distances of curved primitives come from GJK (run to 1e-12 by ProximityQuery): a
  // proof keeps a little in reserve.
  static double proven(double d) { return d - (1e-10 + 1e-9 * d); }

  double radius(const Witness& w) const {
    return (proven(w.d) - aging_ * std::abs(t_ - w.t)) / kappa_;
  }

  // The index i of the piece [breaks_[i], breaks_[i+1]] holding s (a corner starts its piece).
  std::size_t piece_index(double s) const {
    auto it = std::upper_bound(breaks_.begin(), breaks_.end(), s);
    if (it == breaks_.begin()) ++it;
    if (it == breaks_.end()) --it;
    return static_cast<std::size_t>(it - breaks_.begin()) - 1;
  }

  // The piece [breaks_[i], breaks_[i+1]] holding s.
  std::pair<double, double> piece(double s) const {
    const std::size_t i = piece_index(s);
    return {breaks_[i], breaks_[i + 1]};
  }

  // The low body at s. Under tangent heading on a piecewise-linear path it takes the heading of
  // the piece that holds s, the piece whose stretch a proof made at s covers. The path's own
  // lookup goes through lambda = s / length and back, and rounding can put a corner on the
  // segment before it: a proof made there with the old heading would cover the new piece.
  shapes::Placement low_placement(double s) const {
    if (piece_yaws_.empty()) return placement_at(*low_.path, low_.heading, s);
    return shapes::placement(low_.path->point(low_.path->lambda_at(s)),
                             piece_yaws_[piece_index(s)]);
  }

  // The stretch a proof covers at this sample, [x - r, x + r) clipped to its piece: a proof
  // holds inside its piece; past the piece's end the next piece starts at its corner, which is
  // solved on its own (its own proofs cover it or not). A directed proof also covers the stretch
  // of its segment where the gap lasts: moving the low body by delta along the segment changes
  // the gap by delta * c, and the high body's motion since the proof takes at most
  // aging * |t - t_w| of it.
  void add_cover(const Witness& w) {
    const double r = radius(w);
    if (r <= 0.0) return;
    const auto [p0, p1] = piece(w.x);
    add_around(w.x, r, r, p0, p1);
    if (!w.directed) return;
    const double g = proven(w.g) - aging_ * std::abs(t_ - w.t);
    if (!(g > 0.0)) return;
    // Beyond the path's end nothing needs proving: cap the reach there.
    const double far_reach = 2.0 * length_ + 1.0;
    if (segment_dirs_.empty()) {
      // A curve: moving by delta along it, the low body's origin leaves the tangent line by at
      // most curvature * delta^2 / 2, and under tangent heading its points turn about it by at
      // most (kappa - 1) * |delta| (point_speed_per_length), so the gap stays above
      // g + delta * c - (kappa - 1) * |delta| - curvature * delta^2 / 2: reach the root.
      const double turn = kappa_ - 1.0;
      const auto reach = [&](double b) {  // least delta > 0 with curvature/2 d^2 + b d = g
        const double root = b + std::sqrt(b * b + 2.0 * curvature_ * g);
        return root > 0.0 ? std::min(far_reach, 2.0 * g / root) : far_reach;
      };
      add_around(w.x, reach(w.c + turn), reach(turn - w.c), p0, p1);
      return;
    }
    const std::size_t i = segment_index(w.x);
    const double s0 = segment_starts_[i];
    const double s1 = i + 1 < segment_starts_.size() ? segment_starts_[i + 1] : length_;
    const double ahead = w.c < 0.0 ? std::min(far_reach, g / -w.c) : far_reach;
    const double behind = w.c > 0.0 ? std::min(far_reach, g / w.c) : far_reach;
    add_around(w.x, behind, ahead, s0, s1);
  }

  // Adds [x - behind, x + ahead) clipped to [lo, hi], and past hi when hi is the path's end
  // (the scan then ends there).
  void add_around(double x, double behind, double ahead, double lo, double hi) {
    add_stretch(std::max(x - behind, lo), hi >= length_ ? x + ahead : std::min(x + ahead, hi));
  }

  // The segment of a piecewise-linear low path that holds s (a corner starts its segment).
  std::size_t segment_index(double s) const {
    auto it = std::upper_bound(segment_starts_.begin(), segment_starts_.end(), s);
    if (it == segment_starts_.begin()) ++it;
    return static_cast<std::size_t>(it - segment_starts_.begin()) - 1;
  }

  // Adds [lo, hi) to the stretches proven free.
  void add_stretch(double lo, double hi) {
    if (!(hi > lo)) return;
    // Merge with every stretch it overlaps or touches (half-open stretches).
    auto it = cover_.upper_bound(lo);
    if (it != cover_.begin()) {
      auto prev = std::prev(it);
      if (prev->second >= lo) it = prev;
    }
    while (it != cover_.end() && it->first <= hi) {
      lo = std::min(lo, it->first);
      hi = std::max(hi, it->second);
      it = cover_.erase(it);
    }
    cover_.emplace(lo, hi);
  }

  // Largest e >= s with [s, e] proven free (s itself when s is not covered): the end of the
  // merged stretch holding s (stretches that touch chain, as proofs that reach each other do).
  double covered_end(double s) const {
    auto it = cover_.upper_bound(s);
    if (it == cover_.begin()) return s;
    --it;
    return it->first <= s && s < it->second ? it->second : s;
  }

  // Least e <= s with [e, s] proven free (s itself when s is not covered).
  double covered_start(double s) const {
    auto it = cover_.upper_bound(s);
    if (it == cover_.begin()) return s;
    --it;
    return it->first <= s && s < it->second ? it->first : s;
  }

  // Clearance, recorded as a proof when > 0: exact for primitives (0 when they overlap); for
  // meshes the hulls' distance, else the pieces' when it proves a step, else kNear (the meshes
  // may or may not touch: boolean queries decide there).
  // Bisections ask without pieces: within a step of an overlap no proof reaches a step.
  double clearance(double s, bool pieces = true) {
    const shapes::Placement low = low_placement(s);
    Witness w{s, 0.0, t_};
    double d = 0.0;
    {
      // hull_clearance(), which is clearance() for bodies without hulls.
      const shapes::ProximityQuery::Separation sep = query_.hull_separation(high_, low);
      d = sep.clearance;
      if (sep.gap > 0.0) {
        const Vec3 u = segment_dirs_.empty() ? Vec3(low_.path->tangent_at(s).normalized())
                                             : segment_dirs_[segment_index(s)];
        if (u.squaredNorm() > 0.0 && u.allFinite()) {
          w.directed = true;
          w.g = sep.gap;
          w.c = sep.direction.dot(u);
        }
      }
    }
    if (!(d > 0.0) && pieces && pieces_) {
      // The hulls touch: the distance between the meshes' pieces, when it proves at least one
      // step of a march (a robot between the legs of a frame is far from each of them).
      const double useful = kappa_ * step_;
      const double p = query_.piece_clearance(high_, low, useful);
      if (p >= useful) d = p;
    }
    if (d > 0.0) {
      w.d = d;
      witnesses_.push_back(w);
      add_cover(witnesses_.back());
      return d;
    }
    return hulls_ ? kNear : 0.0;
  }

  // True when the bodies conflict at s. Between surface meshes the triangles that conflicted
  // near s (at this sample or the last) are tried first, a triangle test each; a full query
  // decides when none of them still conflicts. Two surface meshes: last_ is then the witness
  // of the conflict.
  bool overlaps(double s) {
    const shapes::Placement low = low_placement(s);
    if (triangles_) {
      const long key = key_of(s);
      for (const auto* hits : {&hits_, &prev_hits_}) {
        for (long k = key - 1; k <= key + 1; ++k) {
          const auto it = hits->find(k);
          if (it == hits->end() || !query_.witness_conflicts(it->second, high_, low)) continue;
          last_ = it->second;
          if (hits != &hits_ || k != key) hits_[key] = last_;
          return true;
        }
      }
    }
    if (!query_.overlaps(high_, low)) return false;
    if (triangles_) record_hit(s, query_.last_witness());
    return true;
  }

  // The stretch of s (one boolean step long) a witness is filed under.
  long key_of(double s) const { return static_cast<long>(std::floor(s / step_)); }

  void record_hit(double s, const shapes::ProximityQuery::Witness& w) {
    last_ = w;
    if (w.valid()) hits_[key_of(s)] = w;
  }

  // Witness refinement of an interval end: `in` conflicts (last_ is its witness) and `out` is
  // free (a query said so). Bisects on the triangle pairs known to conflict near `in` and
  // confirms the free side with one full query; if that finds a conflict, every triangle pair
  // that conflicts there (up to kWitnesses: a wheel tread or a leg meets the other body in many)
  // takes over, for at most kWitnessRounds rounds.
  // Returns the free point within the tolerance of a proven conflict, or nullopt (the caller
  // then bisects with full queries between the points it was given). Only what a triangle test
  // or a full query proves is trusted, so any witnesses will do.
  std::optional<double> refine_on_witness(double in, double out) {
    using TrianglePair = shapes::ProximityQuery::Witness;
    // The first round bisects on the triangle pairs already known to conflict near `in` (the
    // last conflict's, and those filed near it at this sample and the last): most ends are
    // where one of them stops conflicting, and the confirming query names the rest if not.
    std::vector<TrianglePair> set;
    const auto known = [&](const TrianglePair& w) {
      if (!w.valid()) return;
      for (const TrianglePair& x : set) {
        if (x.part == w.part && x.a == w.a && x.b == w.b) return;
      }
      set.push_back(w);
    };
    known(last_);
    const long key = key_of(in);
    for (const auto* hits : {&hits_, &prev_hits_}) {
      for (long k = key - 1; k <= key + 1; ++k) {
        const auto it = hits->find(k);
        if (it != hits->end()) known(it->second);
      }
    }
    if (set.empty()) set = query_.conflict_witnesses(high_, low_placement(in), kWitnesses);
    const double given_out = out;
    // The pair that proved the last conflict is tried first.
    auto any_conflicts = [&](double m) {
      const shapes::Placement low = low_placement(m);
      for (std::size_t i = 0; i < set.size(); ++i) {
        if (!query_.witness_conflicts(set[i], high_, low)) continue;
        if (i > 0) std::swap(set[0], set[i]);
        return true;
      }
      return false;
    };
    for (int round = 0; round < kWitnessRounds && !set.empty(); ++round) {
      double a = in, b = out;  // a conflicts, b is taken as free
      while (std::abs(b - a) > tol_) {
        const double m = 0.5 * (a + b);
        (any_conflicts(m) ? a : b) = m;
      }
      if (b == given_out) return b;
      // Confirm b free with a full query, which names what conflicts there if anything does.
      set = query_.conflict_witnesses(high_, low_placement(b), kWitnesses);
      if (set.empty()) return b;
      record_hit(b, set.front());
      in = b;
    }
    return std::nullopt;
  }

  // March from `from` (free, or overlapping when the hulls touch; free_before as in solve())
  // with boolean queries every step until the bodies overlap (the interval found is added to
  // out) or a clearance proves more than min_proof (m). Returns where the scan goes on.
  double march(double from, double free_before, double min_proof, IntervalSet& out) {
    double a = from;
    double b = from;
    bool hit = hulls_ && overlaps(from);
    if (hit && free_before >= 0.0) a = free_before;
    // Pieces are asked at the first step, then after 1, 2, 4 ... steps while they prove
    // nothing (a body sliding along another's part stays near it); so are the hulls while they
    // touch, up to every kHullSkip + 1 steps (the march then ends that much later at most).
    long skip = 0, wait = 0;
    long hull_skip = 0, hull_wait = 0;
    while (!hit && a < length_) {
      b = std::min(length_, a + step_);
      hit = overlaps(b);
      if (!hit) {
        a = b;
        const bool ask = pieces_ && wait-- <= 0;
        if (!ask && hull_wait-- > 0) continue;
        const double d = clearance(a, ask);
        if (d > 0.0 && std::max(0.0, proven(d)) / kappa_ >= min_proof) break;
        if (ask) wait = skip = std::min<long>(2 * skip + 1, 64);
        if (d == kNear) {
          hull_wait = hull_skip = std::min<long>(2 * hull_skip + 1, kHullSkip);
        } else {
          hull_wait = hull_skip = 0;
        }
      }
    }
    if (!hit) return a;
    const double lo = b > a ? boundary_from_free(a, b) : b;
    const double hi = interval_end(b);
    out.add(lo, hi);
    return hi;
  }

  // a is free, b overlaps: the start of the interval, reported on the free side (the region
  // errs towards collision by less than the tolerance).
  double boundary_from_free(double a, double b) {
    if (triangles_ && last_.valid()) {
      if (const std::optional<double> lo = refine_on_witness(b, a)) return *lo;
    }
    while (b - a > tol_) {
      const double m = 0.5 * (a + b);
      const double d = clearance(m, false);
      if (d > 0.0) {
        // As far as the proofs reach (a proof holds inside its piece only: a corner under
        // tangent heading turns the body on the spot).
        a = std::min({b, std::max(m + std::max(0.0, proven(d)) / kappa_, covered_end(m)),
                      piece(m).second});
        a = std::max(a, m);
      } else if (d == kNear && !overlaps(m)) {
        a = m;
      } else {
        b = m;
      }
    }
    return a;
  }

  // s overlaps: march forward until a free point, then bisect to the end of the interval.
  double interval_end(double s) {
    double inside = s;
    double probe = s;
    while (true) {
      probe = std::min(length_, inside + step_);
      if (probe <= inside) return length_;
      if (!overlaps(probe)) break;
      inside = probe;
      if (inside >= length_) return length_;
    }
    double a = inside, b = probe;  // a overlaps, b is free
    if (triangles_ && last_.valid()) {
      // The conflicts found came with their triangles (last_ names the last one): the
      // refinement asks for those at `inside` itself.
      if (const std::optional<double> hi = refine_on_witness(a, b)) {
        if (*hi == b) clearance(b, false);  // a proof of freedom that starts at the end
        return *hi;
      }
    }
    while (b - a > tol_) {
      const double m = 0.5 * (a + b);
      const double d = clearance(m, false);
      if (d > 0.0) {
        b = std::max({a, std::min(m - std::max(0.0, proven(d)) / kappa_, covered_start(m)),
                      piece(m).first});
        b = std::min(b, m);
      } else if (d == kNear && !overlaps(m)) {
        b = m;
      } else {
        a = m;
      }
    }
    clearance(b, false);  // a proof of freedom that starts at the end of the interval
    return b;
  }

  shapes::ProximityQuery& query_;
  const PathBody& low_;
  double length_, kappa_, curvature_, aging_, tol_, step_;
  bool hulls_;
  bool pieces_;
  bool triangles_;  // two surface meshes: conflicts come with the triangles that prove them
  bool high_turns_on_spot_;
  shapes::ProximityQuery::Witness last_;  // of the last conflict found
  std::unordered_map<long, shapes::ProximityQuery::Witness> hits_, prev_hits_;
  std::vector<double> breaks_;
  std::vector<double> piece_yaws_;  // tangent heading on a piecewise-linear path: per piece, rad
  // A piecewise-linear low path: where each segment starts (m) and its unit direction.
  std::vector<double> segment_starts_;
  std::vector<Vec3> segment_dirs_;
  std::vector<Witness> witnesses_;
  std::map<double, double> cover_;  // stretches proven free at this sample: start -> end
  shapes::Placement high_ = shapes::Placement::Identity();
  double t_ = 0.0;
};

// Boolean checks must be finer than the bodies' thinnest extent: a twentieth of it, at most
// options.interior_step.
GeneralRegionOptions scaled_options(GeneralRegionOptions options, const shapes::Body& a,
                                    const shapes::Body& b) {
  // Of a composite body, its thinnest part (each measured in its own frame).
  auto thinnest = [](const shapes::Body& body) {
    const auto extent = [](const shapes::Body& one) {
      const shapes::Bounds x = one.local_bounds();
      return (x.max - x.min).minCoeff();
    };
    double least = extent(body);
    for (std::size_t i = 0; i < body.part_count(); ++i) {
      const double e = extent(body.part(i));
      if (e > 0.0 && (e < least || !(least > 0.0))) least = e;
    }
    return least;
  };
  const double extent = std::min(thinnest(a), thinnest(b));
  if (extent > 0.0) options.interior_step = std::min(options.interior_step, extent / 20.0);
  return options;
}

void check_low(const PathBody& low) {
  if (!low.path || !low.body) throw InvalidInput("general region: the low path and body are required");
}

void check_jobs(unsigned jobs) {
  if (jobs < 1 || jobs > kMaxRegionJobs) {
    throw InvalidInput("general region: jobs is " + std::to_string(jobs) + "; it must be 1 to " +
                       std::to_string(kMaxRegionJobs));
  }
}

}  // namespace

CollisionRegion build_general_region(const paths::Trajectory& high, const shapes::Body& high_body,
                                     const PathBody& low, const TimeGrid& grid,
                                     const GeneralRegionOptions& options, RegionStats* stats,
                                     const IntervalSet& obstacles) {
  check_low(low);
  check_jobs(options.jobs);
  // Only the parts of the bodies that can reach each other's heights are queried: the same
  // overlaps, cheaper (a deck over a robot that passes under it drops out).
  const auto parts = parts_that_can_touch(high_body, path_heights(*high.path()), *low.body,
                                          path_heights(*low.path));
  if (!parts) {
    std::vector<IntervalSet> samples(grid.size(), obstacles);
    if (stats) {
      stats->samples += grid.size();
      std::vector<long>& per = stats->distance_queries_per_sample;
      per.resize(per.size() + grid.size(), 0);
    }
    return CollisionRegion(grid, low.path->length(), std::move(samples));
  }
  const double kappa = point_speed_per_length(*low.path, low.heading, *low.body);
  const double curvature = tangent_turn_rate(*low.path);
  const double high_speed = high.timing()->max_speed() *
                            point_speed_per_length(*high.path(), high.heading(), high_body);
  const bool corners = high.heading().along_tangent && !high.path()->linear_vertices().empty();
  const GeneralRegionOptions scaled = scaled_options(options, high_body, *low.body);
  std::vector<IntervalSet> samples(grid.size());
  // Blocks of samples, each solved from scratch by one solver: the same answers on any number
  // of threads.
  const std::size_t blocks = (grid.size() + kRegionBlock - 1) / kRegionBlock;
  struct BlockCount {
    long distance = 0, collision = 0;
    std::vector<long> per_sample;
  };
  std::vector<BlockCount> counts(blocks);
  auto solve_block = [&](std::size_t b) {
    shapes::ProximityQuery query(parts->first, parts->second);
    SampleSolver solver(query, low, kappa, curvature, high_speed, scaled, corners);
    BlockCount& c = counts[b];
    const std::size_t end = std::min(grid.size(), (b + 1) * kRegionBlock);
    for (std::size_t k = b * kRegionBlock; k < end; ++k) {
      const double t = grid.time(k);
      const paths::Pose pose = high.pose(t);
      const long before = query.distance_queries();
      samples[k] = solver.solve(shapes::placement(pose.position, pose.yaw), t);
      c.per_sample.push_back(query.distance_queries() - before);
      if (!obstacles.empty()) samples[k].add(obstacles);
    }
    c.distance = query.distance_queries();
    c.collision = query.collision_queries();
  };
  internal::parallel_for(blocks, options.jobs, solve_block);
  if (stats) {
    for (const BlockCount& c : counts) {
      stats->distance_queries += c.distance;
      stats->collision_queries += c.collision;
      stats->distance_queries_per_sample.insert(stats->distance_queries_per_sample.end(),
                                                c.per_sample.begin(), c.per_sample.end());
    }
    stats->samples += grid.size();
  }
  return CollisionRegion(grid, low.path->length(), std::move(samples));
}

IntervalSet static_overlap(const shapes::Body& body, const shapes::Placement& placement,
                           const PathBody& low, const GeneralRegionOptions& options,
                           RegionStats* stats) {
  check_low(low);
  // A placement that only turns about z keeps the body at one height (see build_general_region).
  std::optional<std::pair<shapes::Body, shapes::Body>> parts = std::pair{body, *low.body};
  if (const std::optional<HeightRange> z = placement_heights(placement)) {
    parts = parts_that_can_touch(body, *z, *low.body, path_heights(*low.path));
    if (!parts) {
      if (stats) stats->samples += 1;
      return {};
    }
  }
  shapes::ProximityQuery query(parts->first, parts->second);
  const double kappa = point_speed_per_length(*low.path, low.heading, *low.body);
  SampleSolver solver(query, low, kappa, tangent_turn_rate(*low.path), 0.0,
                      scaled_options(options, body, *low.body));
  IntervalSet out = solver.solve(placement, 0.0);
  if (stats) {
    stats->distance_queries += query.distance_queries();
    stats->collision_queries += query.collision_queries();
    stats->samples += 1;
  }
  return out;
}

}  // namespace collmap::analysis
