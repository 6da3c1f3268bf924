// SPDX-License-Identifier: MIT
#include <collmap/analysis/avoidance/disc_collision_area.hpp>

#include <collmap/core/error.hpp>
#include <collmap/core/interval_set.hpp>
#include <collmap/core/plane_geometry.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace collmap::analysis {
namespace {

constexpr double kPush = 1e-7;  // m, how far results are pushed off the boundary of A

using RoundedPolygon = DiscCollisionArea::RoundedPolygon;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Distance from p to a convex counter-clockwise polygon (0 inside; one vertex is a point, two a
// segment).
double polygon_distance(const Vec2& p, const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  if (n == 1) return (p - v[0]).norm();
  bool inside = n >= 3;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    if (cross(b - a, p - a) < 0.0) inside = false;
    best = std::min(best, segment_distance(p, a, b));
  }
  return inside ? 0.0 : best;
}

// One edge of a polygon: from a to b, unit direction e, outward normal n (counter-clockwise
// polygons; the two "edges" of a segment have opposite normals).
struct Edge {
  Vec2 a, b, e, n;
};

std::vector<Edge> edges_of(const std::vector<Vec2>& v) {
  std::vector<Edge> out;
  if (v.size() < 2) return out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    const double len = (b - a).norm();
    if (len == 0.0) continue;
    const Vec2 e = (b - a) / len;
    out.push_back({a, b, e, Vec2(e.y(), -e.x())});
    if (v.size() == 2) break;
  }
  if (v.size() == 2 && !out.empty()) {
    const Edge f = out.front();
    out.push_back({f.b, f.a, -f.e, -f.n});
  }
  return out;
}

// The interval of d with d * u inside { x : n_i . x <= c_i for all i }, into [lo, hi].
bool clip(const Vec2& u, const Vec2& normal, double offset, double& lo, double& hi) {
  const double a = normal.dot(u);
  if (std::abs(a) < 1e-300) return offset >= 0.0;
  const double d = offset / a;
  if (a > 0.0) {
    hi = std::min(hi, d);
  } else {
    lo = std::max(lo, d);
  }
  return lo <= hi;
}

// The parameters d >= ... of the line d * u inside a rounded polygon, added to hits: the polygon
// itself, a band of half-width radius on each edge and a disc at each vertex make it up.
void add_ray_hits(const RoundedPolygon& piece, const Vec2& u, IntervalSet& hits) {
  const double r = piece.radius;
  const double inf = std::numeric_limits<double>::infinity();
  for (const Vec2& c : piece.vertices) {
    const double b = c.dot(u);
    const double disc = b * b - c.squaredNorm() + r * r;
    if (disc >= 0.0) hits.add(b - std::sqrt(disc), b + std::sqrt(disc));
  }
  const std::vector<Edge> edges = edges_of(piece.vertices);
  for (const Edge& e : edges) {
    double lo = -inf, hi = inf;
    if (clip(u, -e.e, -e.e.dot(e.a), lo, hi) && clip(u, e.e, e.e.dot(e.b), lo, hi) &&
        clip(u, e.n, e.n.dot(e.a) + r, lo, hi) && clip(u, -e.n, -e.n.dot(e.a) + r, lo, hi)) {
      hits.add(lo, hi);
    }
  }
  if (piece.vertices.size() >= 3) {
    double lo = -inf, hi = inf;
    bool ok = true;
    for (const Edge& e : edges) ok = ok && clip(u, e.n, e.n.dot(e.a), lo, hi);
    if (ok) hits.add(lo, hi);
  }
}

// Boundary parts of the area for the nearest-point search.
struct Circle {
  Vec2 c;
  double r;
};
struct Segment {
  Vec2 a, b, n;  // n: outward normal
};

template <class F>
void circle_circle(const Circle& p, const Circle& q, F&& emit) {
  const Vec2 d = q.c - p.c;
  const double dist2 = d.squaredNorm();
  if (dist2 == 0.0) return;
  const double dist = std::sqrt(dist2);
  if (dist > p.r + q.r || dist < std::abs(p.r - q.r)) return;
  const double x = 0.5 * (dist2 + p.r * p.r - q.r * q.r) / dist;
  const double h = std::sqrt(std::max(0.0, p.r * p.r - x * x));
  const Vec2 e = d / dist;
  const Vec2 perp(-e.y(), e.x());
  for (double sgn : {-1.0, 1.0}) {
    const Vec2 pt = p.c + x * e + sgn * h * perp;
    emit(pt, Vec2((pt - p.c).normalized() + (pt - q.c).normalized()));
  }
}

template <class F>
void circle_segment(const Circle& c, const Segment& s, F&& emit) {
  const Vec2 ab = s.b - s.a;
  const double a2 = ab.squaredNorm();
  if (a2 == 0.0) return;
  const Vec2 f = s.a - c.c;
  const double b = f.dot(ab);
  const double disc = b * b - a2 * (f.squaredNorm() - c.r * c.r);
  if (disc < 0.0) return;
  for (double sgn : {-1.0, 1.0}) {
    const double t = (-b + sgn * std::sqrt(disc)) / a2;
    if (t < 0.0 || t > 1.0) continue;
    const Vec2 pt = s.a + t * ab;
    emit(pt, Vec2((pt - c.c).normalized() + s.n));
  }
}

template <class F>
void segment_segment(const Segment& p, const Segment& q, F&& emit) {
  const Vec2 r = p.b - p.a, s = q.b - q.a;
  const double den = cross(r, s);
  if (std::abs(den) < 1e-300) return;
  const double t = cross(q.a - p.a, s) / den;
  const double u = cross(q.a - p.a, r) / den;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return;
  emit(Vec2(p.a + t * r), Vec2(p.n + q.n));
}

}  // namespace

DiscCollisionArea::DiscCollisionArea(std::vector<Vec2> centers, double radius,
                                     std::vector<RoundedPolygon> pieces)
    : radius_(radius), pieces_(std::move(pieces)), cell_(2.0 * radius) {
  if (!(radius > 0.0)) throw InvalidInput("collision area: radius must be > 0");
  for (const RoundedPolygon& p : pieces_) {
    if (!(p.radius > 0.0) || p.vertices.empty()) {
      throw InvalidInput("collision area: a rounded polygon needs a radius > 0 and a vertex");
    }
    Vec2 c = Vec2::Zero();
    for (const Vec2& v : p.vertices) c += v;
    c /= static_cast<double>(p.vertices.size());
    double reach = 0.0;
    for (const Vec2& v : p.vertices) reach = std::max(reach, (v - c).norm());
    piece_bounds_.emplace_back(c, reach + p.radius);
  }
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

double DiscCollisionArea::gap(const Vec2& p, const RoundedPolygon& piece) {
  return polygon_distance(p, piece.vertices) - piece.radius;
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
  if (inside) return true;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const auto& [c, reach] = piece_bounds_[i];
    if ((p - c).squaredNorm() > reach * reach) continue;
    if (polygon_distance(p, pieces_[i].vertices) < pieces_[i].radius - slack) return true;
  }
  return false;
}

bool DiscCollisionArea::contains(const Vec2& delta) const {
  const double r2 = radius_ * radius_;
  bool inside = false;
  for_each_near(delta, radius_, [&](std::size_t i) {
    inside = (centers_[i] - delta).squaredNorm() <= r2;
    return inside;
  });
  if (inside) return true;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const auto& [c, reach] = piece_bounds_[i];
    if ((delta - c).squaredNorm() > reach * reach) continue;
    if (polygon_distance(delta, pieces_[i].vertices) <= pieces_[i].radius) return true;
  }
  return false;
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
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const auto& [c, reach] = piece_bounds_[i];
    const double across = cross(direction, c);  // distance of c from the ray's line
    if (across * across <= reach * reach) add_ray_hits(pieces_[i], direction, hits);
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
  constexpr int kRays = 24;
  for (int i = 0; i < kRays; ++i) {
    const double a = 2.0 * M_PI * i / kRays;
    if (const auto d = ray_exit(Vec2(std::cos(a), std::sin(a)), bound)) bound = std::min(bound, *d);
  }
  const double reach = bound + r;
  std::vector<std::size_t> relevant;
  for (std::size_t i = 0; i < centers_.size(); ++i) {
    if (centers_[i].squaredNorm() <= reach * reach) relevant.push_back(i);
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
      if (j <= i || centers_[j].squaredNorm() > reach * reach) return false;
      const Vec2 d = centers_[j] - centers_[i];
      const double dist2 = d.squaredNorm();
      if (dist2 > 4.0 * r * r || dist2 == 0.0) return false;
      const double h = std::sqrt(std::max(0.0, r * r - 0.25 * dist2));
      const Vec2 mid = centers_[i] + 0.5 * d;
      // Both crossings lie h from mid: a center between i and j in time that close to mid holds
      // them strictly inside its disc (the common case along a dense chain), so they are not on
      // the boundary.
      if (j > i + 1) {
        const Vec2& between = centers_[(i + j) / 2];
        const double gap = r - 1e-9 - h;
        if (gap > 0.0 && (between - mid).squaredNorm() < gap * gap) return false;
      }
      const double dist = std::sqrt(dist2);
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
  // The rounded polygons' boundaries: each edge pushed out by the radius, a circle at each vertex
  // (the parts of those circles inside the piece are dropped by the test below); only pieces
  // that reach within the bound.
  struct Boundary {
    std::size_t piece;
    std::vector<Circle> circles;
    std::vector<Segment> segments;
  };
  std::vector<Boundary> boundaries;
  for (std::size_t k = 0; k < pieces_.size(); ++k) {
    const RoundedPolygon& q = pieces_[k];
    if (polygon_distance(Vec2::Zero(), q.vertices) - q.radius > bound) continue;
    Boundary b{k, {}, {}};
    for (const Vec2& v : q.vertices) b.circles.push_back({v, q.radius});
    for (const Edge& e : edges_of(q.vertices)) {
      b.segments.push_back({e.a + q.radius * e.n, e.b + q.radius * e.n, e.n});
    }
    boundaries.push_back(std::move(b));
  }
  std::vector<Circle> circles;
  std::vector<Segment> segments;
  for (const Boundary& b : boundaries) {
    circles.insert(circles.end(), b.circles.begin(), b.circles.end());
    segments.insert(segments.end(), b.segments.begin(), b.segments.end());
  }
  auto emit = [&](const Vec2& p, const Vec2& normal) {
    if (p.norm() > bound) return;
    const double n = normal.norm();
    cands.push_back({p.norm(), p, n > 0.0 ? Vec2(normal / n) : Vec2(1.0, 0.0)});
  };
  for (const Circle& c : circles) {
    const double n = c.c.norm();
    const Vec2 dir = n > 0.0 ? Vec2(-c.c / n) : Vec2(1.0, 0.0);
    emit(c.c + c.r * dir, dir);
  }
  for (const Segment& s : segments) {
    const Vec2 ab = s.b - s.a;
    const double t = std::clamp(-s.a.dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    emit(Vec2(s.a + t * ab), s.n);
  }
  for (std::size_t i = 0; i < circles.size(); ++i) {
    for (std::size_t j = i + 1; j < circles.size(); ++j) circle_circle(circles[i], circles[j], emit);
    for (const Segment& s : segments) circle_segment(circles[i], s, emit);
  }
  for (std::size_t i = 0; i < segments.size(); ++i) {
    for (std::size_t j = i + 1; j < segments.size(); ++j) segment_segment(segments[i], segments[j], emit);
  }
  // Crossings of the discs' circles with the pieces' boundaries (the pieces' bounding circles
  // skip the far discs).
  for (const Boundary& b : boundaries) {
    const RoundedPolygon& q = pieces_[b.piece];
    const auto& [center, piece_reach] = piece_bounds_[b.piece];
    const double near = piece_reach + r;
    for (std::size_t i : relevant) {
      if ((centers_[i] - center).squaredNorm() > near * near) continue;
      if (polygon_distance(centers_[i], q.vertices) > r + q.radius) continue;
      const Circle disc{centers_[i], r};
      for (const Circle& c : b.circles) circle_circle(disc, c, emit);
      for (const Segment& s : b.segments) circle_segment(disc, s, emit);
    }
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
