// SPDX-License-Identifier: MIT
#include "avoidance/convex_polygon_internal.hpp"

#include <algorithm>
#include <cmath>

namespace collmap::analysis::internal {

Polygon convex_hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() <= 2) return pts;
  Polygon hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 1] - hull[k - 2], pts[i - 1] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

void shear(Polygon& p, double dt) {
  for (Vec2& v : p) v.x() += v.y() * dt;
}

Polygon minkowski_segment(const Polygon& p, const Vec2& g) {
  const std::size_t n = p.size();
  if (n <= 2) {
    std::vector<Vec2> pts;
    for (const Vec2& v : p) {
      pts.push_back(v - g);
      pts.push_back(v + g);
    }
    return convex_hull(std::move(pts));
  }
  // Edges whose outward normal points along g move by +g, the others by -g; where the sign
  // changes the vertex is emitted twice, which inserts the two edges of length 2g. Edges parallel
  // to g take their predecessor's sign.
  auto edge_sign = [&](std::size_t i) {
    const Vec2 e = p[i + 1 < n ? i + 1 : 0] - p[i];
    const double c = cross(e, g);
    return c < 0.0 ? 1 : (c > 0.0 ? -1 : 0);
  };
  std::size_t first = 0;
  int sign = edge_sign(0);
  while (sign == 0 && first + 1 < n) sign = edge_sign(++first);
  if (sign == 0) return convex_hull({p[0] - g, p[0] + g, p[n - 1] - g, p[n - 1] + g});
  Polygon out;
  out.reserve(n + 2);
  // Walk the vertices starting after the first edge with a sign.
  int in = sign;
  for (std::size_t step = 1, i = first + 1; step <= n; ++step, ++i) {
    if (i == n) i = 0;
    int outs = edge_sign(i);
    if (outs == 0) outs = in;
    const Vec2 a = p[i] + static_cast<double>(in) * g;
    if (out.empty() || (a - out.back()).squaredNorm() > 0.0) out.push_back(a);
    if (outs != in) out.push_back(p[i] + static_cast<double>(outs) * g);
    in = outs;
  }
  simplify(out);
  return out;
}

Polygon clip(const Polygon& p, const Vec2& n, double c) {
  const std::size_t m = p.size();
  Polygon out;
  if (m == 0) return out;
  bool all_inside = true;
  for (const Vec2& v : p) {
    if (n.dot(v) > c) {
      all_inside = false;
      break;
    }
  }
  if (all_inside) return p;
  if (m == 1) {
    if (n.dot(p[0]) <= c) out.push_back(p[0]);
    return out;
  }
  out.reserve(m + 1);
  const std::size_t edges = m == 2 ? 1 : m;
  if (m == 2) {
    const double da = n.dot(p[0]) - c, db = n.dot(p[1]) - c;
    if (da <= 0.0) out.push_back(p[0]);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
      out.push_back(p[0] + (p[1] - p[0]) * (da / (da - db)));
    }
    if (db <= 0.0) out.push_back(p[1]);
    return out;
  }
  for (std::size_t i = 0; i < edges; ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % m];
    const double da = n.dot(a) - c, db = n.dot(b) - c;
    if (da <= 0.0) out.push_back(a);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
      out.push_back(a + (b - a) * (da / (da - db)));
    }
  }
  // Repeated vertices (a vertex on the line) are harmless here: the next Minkowski sum
  // simplifies.
  return out;
}

void simplify(Polygon& p) {
  if (p.size() < 2) return;
  // Repeated vertices, compacted in place.
  std::size_t m = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (m == 0 || (p[i] - p[m - 1]).squaredNorm() > 0.0) p[m++] = p[i];
  }
  while (m > 1 && (p[0] - p[m - 1]).squaredNorm() == 0.0) --m;
  p.resize(m);
  if (m < 3) return;
  // Collinear vertices, in one pass over the ring (a vertex between its neighbours on a line
  // adds nothing to a convex polygon).
  // In place: p[k - 1] is the last kept vertex, p[i] and p[i + 1] are not yet overwritten.
  std::size_t k = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 a = k == 0 ? p[m - 1] : p[k - 1];
    const Vec2 b = p[i];
    const Vec2 c = p[i + 1 < m ? i + 1 : 0];
    const double x = cross(b - a, c - b);
    const bool collinear = x * x <= 1e-28 * (b - a).squaredNorm() * (c - b).squaredNorm();
    if (collinear && (c - a).dot(b - a) >= 0.0 && (a - c).dot(b - c) >= 0.0) continue;
    p[k++] = b;
  }
  p.resize(k);
}

double thin(Polygon& p, double tol) {
  const std::size_t n = p.size();
  if (n <= 4) return 0.0;
  Polygon out;
  out.reserve(n);
  out.push_back(p[0]);
  double worst = 0.0;
  std::size_t run_start = 0;  // index of the last kept vertex
  for (std::size_t i = 1; i < n; ++i) {
    const std::size_t next = i + 1 < n ? i + 1 : 0;
    // Would dropping p[i] keep every vertex dropped since the last kept one within tol of the
    // chord from the last kept vertex to p[next]?
    const Vec2& a = p[run_start];
    const Vec2& c = p[next];
    const Vec2 ac = c - a;
    const double len2 = ac.squaredNorm();
    bool ok = len2 > 0.0 && i - run_start < 16;
    double run_worst = 0.0;
    for (std::size_t j = run_start + 1; ok && j <= i; ++j) {
      const double x = cross(ac, p[j] - a);
      const double d2 = x * x / len2;
      if (d2 > tol * tol) ok = false;
      run_worst = std::max(run_worst, d2);
    }
    if (ok && next != 0) {
      worst = std::max(worst, std::sqrt(run_worst));
      continue;
    }
    out.push_back(p[i]);
    run_start = i;
  }
  if (out.size() >= 3) p = std::move(out);
  return worst;
}

namespace {

// Tightens [lo, hi] with alpha + beta u >= 0.
bool tighten(double alpha, double beta, double& lo, double& hi) {
  if (beta == 0.0) return alpha >= 0.0;
  const double u = -alpha / beta;
  if (beta > 0.0) {
    lo = std::max(lo, u);
  } else {
    hi = std::min(hi, u);
  }
  return lo <= hi;
}

}  // namespace

bool segment_range(const Polygon& p, const Vec2& x0, const Vec2& w, double u_min, double u_max,
                   double tol, double& lo, double& hi) {
  lo = u_min;
  hi = u_max;
  const std::size_t m = p.size();
  if (m == 0) return false;
  if (m == 1) {
    // |x0 + u w - p| <= tol in each coordinate.
    for (int d = 0; d < 2; ++d) {
      const double off = x0[d] - p[0][d];
      if (!tighten(tol - off, -w[d], lo, hi)) return false;
      if (!tighten(tol + off, w[d], lo, hi)) return false;
    }
    return lo <= hi;
  }
  if (m == 2) {
    const Vec2 e = p[1] - p[0];
    const double len = e.norm();
    const Vec2 t = e / len;
    const Vec2 nrm(-t.y(), t.x());
    const Vec2 r = x0 - p[0];
    // Across: |n . (x - p0)| <= tol; along: -tol <= t . (x - p0) <= len + tol.
    if (!tighten(tol - nrm.dot(r), -nrm.dot(w), lo, hi)) return false;
    if (!tighten(tol + nrm.dot(r), nrm.dot(w), lo, hi)) return false;
    if (!tighten(tol + t.dot(r), t.dot(w), lo, hi)) return false;
    if (!tighten(len + tol - t.dot(r), -t.dot(w), lo, hi)) return false;
    return lo <= hi;
  }
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2& a = p[i];
    const Vec2 e = p[(i + 1) % m] - a;
    const double len = e.norm();
    if (len == 0.0) continue;
    // Inside is to the left: cross(e, x - a) / |e| >= -tol.
    const double alpha = cross(e, x0 - a) / len + tol;
    const double beta = cross(e, w) / len;
    if (!tighten(alpha, beta, lo, hi)) return false;
  }
  return lo <= hi;
}

bool contains(const Polygon& p, const Vec2& x, double tol) {
  double lo, hi;
  return segment_range(p, x, Vec2::Zero(), 0.0, 0.0, tol, lo, hi);
}

double area(const Polygon& p) {
  double a = 0.0;
  if (p.size() < 3) return 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

}  // namespace collmap::analysis::internal
