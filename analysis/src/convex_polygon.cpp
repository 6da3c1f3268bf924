// SPDX-License-Identifier: MIT
#include "convex_polygon_internal.hpp"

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
  // changes the vertex is emitted twice, which inserts the two edges of length 2g.
  std::vector<int> sign(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = p[(i + 1) % n] - p[i];
    const double c = cross(e, g);
    sign[i] = c < 0.0 ? 1 : (c > 0.0 ? -1 : 0);
  }
  // Edges parallel to g take their predecessor's sign.
  for (std::size_t pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < n; ++i) {
      if (sign[i] == 0) sign[i] = sign[(i + n - 1) % n];
    }
  }
  Polygon out;
  out.reserve(n + 2);
  for (std::size_t i = 0; i < n; ++i) {
    const int in = sign[(i + n - 1) % n];
    const int outs = sign[i];
    if (in == 0 && outs == 0) return convex_hull({p[i] - g, p[i] + g});
    out.push_back(p[i] + static_cast<double>(in) * g);
    if (outs != in) out.push_back(p[i] + static_cast<double>(outs) * g);
  }
  simplify(out);
  return out;
}

Polygon clip(const Polygon& p, const Vec2& n, double c) {
  const std::size_t m = p.size();
  Polygon out;
  if (m == 0) return out;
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
    simplify(out);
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
  simplify(out);
  return out;
}

void simplify(Polygon& p) {
  if (p.size() < 2) return;
  // Repeated vertices.
  Polygon q;
  q.reserve(p.size());
  for (const Vec2& v : p) {
    if (q.empty() || (v - q.back()).squaredNorm() > 0.0) q.push_back(v);
  }
  while (q.size() > 1 && (q.front() - q.back()).squaredNorm() == 0.0) q.pop_back();
  // Collinear vertices.
  bool changed = true;
  while (changed && q.size() > 2) {
    changed = false;
    for (std::size_t i = 0; i < q.size() && q.size() > 2; ++i) {
      const Vec2& a = q[(i + q.size() - 1) % q.size()];
      const Vec2& b = q[i];
      const Vec2& c = q[(i + 1) % q.size()];
      const double scale = (b - a).norm() * (c - b).norm();
      if (std::abs(cross(b - a, c - b)) <= 1e-14 * scale) {
        // Keep b only when it is an end of a degenerate (segment-like) polygon.
        if ((c - a).dot(b - a) >= 0.0 && (a - c).dot(b - c) >= 0.0) {
          q.erase(q.begin() + static_cast<std::ptrdiff_t>(i));
          changed = true;
        }
      }
    }
  }
  if (q.size() == 3) {
    // Three collinear points that survived: keep the two ends.
    if (std::abs(cross(q[1] - q[0], q[2] - q[0])) <=
        1e-14 * (q[1] - q[0]).norm() * (q[2] - q[0]).norm()) {
      q = convex_hull(q);
    }
  }
  p = std::move(q);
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
