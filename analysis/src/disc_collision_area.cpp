// SPDX-License-Identifier: MIT
#include <collmap/analysis/disc_collision_area.hpp>

#include <collmap/core/error.hpp>
#include <collmap/core/interval_set.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace collmap::analysis {
namespace {

constexpr double kPush = 1e-7;  // m, how far results are pushed off the boundary of A

}  // namespace

DiscCollisionArea::DiscCollisionArea(std::vector<Vec2> centers, double radius)
    : radius_(radius), cell_(2.0 * radius) {
  if (!(radius > 0.0)) throw InvalidInput("collision area: radius must be > 0");
  // Consecutive samples at rest repeat the same center: keep one.
  for (const Vec2& c : centers) {
    if (centers_.empty() || (c - centers_.back()).squaredNorm() > 1e-24) centers_.push_back(c);
  }
  if (centers_.empty()) return;
  Vec2 lo = centers_.front(), hi = centers_.front();
  for (const Vec2& c : centers_) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  origin_ = lo;
  nx_ = static_cast<long>(std::floor((hi.x() - lo.x()) / cell_)) + 1;
  ny_ = static_cast<long>(std::floor((hi.y() - lo.y()) / cell_)) + 1;
  cells_.assign(static_cast<std::size_t>(nx_ * ny_), {});
  for (std::size_t i = 0; i < centers_.size(); ++i) {
    const long cx = static_cast<long>(std::floor((centers_[i].x() - lo.x()) / cell_));
    const long cy = static_cast<long>(std::floor((centers_[i].y() - lo.y()) / cell_));
    cells_[static_cast<std::size_t>(cy * nx_ + cx)].push_back(i);
  }
}

template <class F>
void DiscCollisionArea::for_each_near(const Vec2& p, double reach, F&& f) const {
  if (centers_.empty()) return;
  const long x0 = static_cast<long>(std::floor((p.x() - reach - origin_.x()) / cell_));
  const long x1 = static_cast<long>(std::floor((p.x() + reach - origin_.x()) / cell_));
  const long y0 = static_cast<long>(std::floor((p.y() - reach - origin_.y()) / cell_));
  const long y1 = static_cast<long>(std::floor((p.y() + reach - origin_.y()) / cell_));
  for (long y = std::max(0L, y0); y <= std::min(ny_ - 1, y1); ++y) {
    for (long x = std::max(0L, x0); x <= std::min(nx_ - 1, x1); ++x) {
      for (std::size_t i : cells_[static_cast<std::size_t>(y * nx_ + x)]) {
        if (f(i)) return;
      }
    }
  }
}

bool DiscCollisionArea::strictly_inside_any(const Vec2& p, double slack) const {
  const double r = radius_ - slack;
  bool inside = false;
  for_each_near(p, radius_, [&](std::size_t i) {
    inside = (centers_[i] - p).squaredNorm() < r * r;
    return inside;
  });
  return inside;
}

bool DiscCollisionArea::contains(const Vec2& delta) const {
  const double r2 = radius_ * radius_;
  bool inside = false;
  for_each_near(delta, radius_, [&](std::size_t i) {
    inside = (centers_[i] - delta).squaredNorm() <= r2;
    return inside;
  });
  return inside;
}

std::optional<double> DiscCollisionArea::ray_exit(const Vec2& direction, double max_distance) const {
  IntervalSet hits;
  for (const Vec2& c : centers_) {
    // |c - d e|^2 <= r^2  <=>  d^2 - 2 d (c.e) + |c|^2 - r^2 <= 0.
    const double b = c.dot(direction);
    const double disc = b * b - c.squaredNorm() + radius_ * radius_;
    if (disc < 0.0) continue;
    const double root = std::sqrt(disc);
    hits.add(b - root, b + root);
  }
  const Interval* at_origin = hits.find(0.0);
  if (!at_origin) return 0.0;
  double d = at_origin->hi + kPush;
  // The push must not land in the next disc interval.
  while (const Interval* next = hits.find(d)) d = next->hi + kPush;
  if (d > max_distance) return std::nullopt;
  return d;
}

Vec2 DiscCollisionArea::nearest_free() const {
  if (!contains(Vec2::Zero())) return Vec2::Zero();
  const double r = radius_;
  // Candidates: each circle's point nearest the origin, and every crossing of two circles.
  struct Candidate {
    double norm;
    Vec2 p;
    Vec2 normal;  // outward direction off the boundary at p
  };
  // An upper bound from exits along many rays: only circles within bound + r of the origin can
  // carry the answer.
  double bound = std::numeric_limits<double>::infinity();
  constexpr int kRays = 64;
  for (int i = 0; i < kRays; ++i) {
    const double a = 2.0 * M_PI * i / kRays;
    if (const auto d = ray_exit(Vec2(std::cos(a), std::sin(a)), bound)) bound = std::min(bound, *d);
  }
  const double reach = bound + r;
  std::vector<std::size_t> relevant;
  for (std::size_t i = 0; i < centers_.size(); ++i) {
    if (centers_[i].norm() <= reach) relevant.push_back(i);
  }
  // The centers are in time order and neighbours in time overlap heavily: most candidates lie
  // strictly inside the circle of a center next to theirs in time. Dropping those here (the test
  // below would drop them too, at the cost of a search of the grid) keeps dense areas (slow
  // relative motion, fine sub-sampling) from producing millions of candidates to sort and test.
  const double inner2 = (r - 1e-9) * (r - 1e-9);
  auto inside_a_neighbour = [&](const Vec2& p, std::size_t i, std::size_t j) {
    for (const std::size_t a : {i, j}) {
      for (const std::size_t k : {a - 1, a + 1}) {  // a - 1 wraps for a = 0: out of range
        if (k < centers_.size() && k != i && k != j && (centers_[k] - p).squaredNorm() < inner2) {
          return true;
        }
      }
    }
    return false;
  };
  std::vector<Candidate> cands;
  for (std::size_t i : relevant) {
    const Vec2& c = centers_[i];
    const double n = c.norm();
    const Vec2 dir = n > 0.0 ? Vec2(-c / n) : Vec2(1.0, 0.0);
    const Vec2 p = c + r * dir;
    if (p.norm() <= bound && !inside_a_neighbour(p, i, i)) cands.push_back({p.norm(), p, dir});
  }
  for (std::size_t i : relevant) {
    for_each_near(centers_[i], 2.0 * r, [&](std::size_t j) {
      if (j <= i || centers_[j].norm() > reach) return false;
      const Vec2 d = centers_[j] - centers_[i];
      const double dist2 = d.squaredNorm();
      if (dist2 > 4.0 * r * r || dist2 == 0.0) return false;
      const double dist = std::sqrt(dist2);
      const double h = std::sqrt(std::max(0.0, r * r - 0.25 * dist2));
      const Vec2 mid = centers_[i] + 0.5 * d;
      const Vec2 perp(-d.y() / dist, d.x() / dist);
      for (double sgn : {-1.0, 1.0}) {
        const Vec2 p = mid + sgn * h * perp;
        Vec2 normal = (p - centers_[i]).normalized() + (p - centers_[j]).normalized();
        normal = normal.norm() > 0.0 ? Vec2(normal.normalized()) : Vec2(sgn * perp);
        if (p.norm() <= bound && !inside_a_neighbour(p, i, j)) {
          cands.push_back({p.norm(), p, normal});
        }
      }
      return false;
    });
  }
  std::sort(cands.begin(), cands.end(),
            [](const Candidate& a, const Candidate& b) { return a.norm < b.norm; });
  for (const Candidate& c : cands) {
    if (strictly_inside_any(c.p, 1e-9)) continue;
    const Vec2 pushed = c.p + kPush * c.normal;
    if (!contains(pushed)) return pushed;
  }
  // Every candidate is covered: cannot happen for a finite union, but stay safe.
  return cands.empty() ? Vec2::Zero() : cands.back().p;
}

}  // namespace collmap::analysis
