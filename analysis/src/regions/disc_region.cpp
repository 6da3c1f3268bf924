// SPDX-License-Identifier: MIT
#include <collmap/analysis/regions/disc_region.hpp>

#include <collmap/core/error.hpp>

#include <algorithm>
#include <cmath>

namespace collmap::analysis {
namespace {

// Roots of q(x) = A x^2 - 2 B x + C <= 0 with A > 0, as [lo, hi]; false when none.
bool quadratic_interval(double a, double b, double c, double& lo, double& hi) {
  const double disc = b * b - a * c;
  if (disc < 0.0) return false;
  const double root = std::sqrt(disc);
  // Stable: the larger-magnitude root first, the other from the product of the roots.
  const double big = b >= 0.0 ? (b + root) / a : (b - root) / a;
  const double other = big != 0.0 ? (c / a) / big : 0.0;
  lo = std::min(big, other);
  hi = std::max(big, other);
  return true;
}

void overlap_on_vertices(const Vec3& p, const shapes::Disc& high_disc, const std::vector<Vec3>& v,
                         double length, const shapes::Disc& low_disc, IntervalSet& out) {
  const double r = high_disc.radius + low_disc.radius;
  double s0 = 0.0;
  for (std::size_t j = 0; j + 1 < v.size(); ++j) {
    const Vec3 d = v[j + 1] - v[j];
    const double len = d.norm();
    if (len <= 0.0) continue;
    const Vec3 e = d / len;  // unit direction; sigma in [0, len] is the arc length on the segment
    double lo = 0.0, hi = len;
    // Heights: zH + bH - topL <= zL(sigma) <= zH + topH - bL with zL(sigma) = v_z + sigma e_z
    // (b the bases, top the tops).
    const double zlo = p.z() + high_disc.base - low_disc.top() - v[j].z();
    const double zhi = p.z() + high_disc.top() - low_disc.base - v[j].z();
    if (e.z() == 0.0) {
      if (!(zlo <= 0.0 && 0.0 <= zhi)) {
        s0 += len;
        continue;
      }
    } else {
      double a = zlo / e.z(), b = zhi / e.z();
      if (a > b) std::swap(a, b);
      lo = std::max(lo, a);
      hi = std::min(hi, b);
    }
    // xy: |w - sigma e_xy|^2 <= r^2, w = p - v_j.
    const double wx = p.x() - v[j].x(), wy = p.y() - v[j].y();
    const double ex = e.x(), ey = e.y();
    const double aa = ex * ex + ey * ey;
    const double cc = wx * wx + wy * wy - r * r;
    if (aa <= 1e-300) {
      if (cc > 0.0) lo = hi + 1.0;  // vertical segment out of reach: nothing
    } else {
      double qlo, qhi;
      if (quadratic_interval(aa, wx * ex + wy * ey, cc, qlo, qhi)) {
        lo = std::max(lo, qlo);
        hi = std::min(hi, qhi);
      } else {
        lo = hi + 1.0;
      }
    }
    if (lo <= hi) out.add(std::max(0.0, s0 + lo), std::min(length, s0 + hi));
    s0 += len;
  }
}

}  // namespace

IntervalSet disc_overlap_intervals(const Vec3& p, const shapes::Disc& high_disc,
                                   const paths::Path& low_path, const shapes::Disc& low_disc) {
  IntervalSet out;
  overlap_on_vertices(p, high_disc, low_path.linear_vertices(), low_path.length(), low_disc, out);
  return out;
}

void add_disc_overlap(const Vec3& p, const shapes::Disc& high_disc,
                      const std::vector<Vec3>& low_vertices, double low_length,
                      const shapes::Disc& low_disc, IntervalSet& out) {
  overlap_on_vertices(p, high_disc, low_vertices, low_length, low_disc, out);
}

CollisionRegion build_disc_region(const paths::Trajectory& high, const shapes::Disc& high_disc,
                                  const paths::Path& low_path, const shapes::Disc& low_disc,
                                  const TimeGrid& grid) {
  const std::vector<Vec3> vertices = low_path.linear_vertices();
  if (vertices.size() < 2) {
    throw InvalidInput(
        "disc region: the closed form needs a piecewise-linear low path (line or polyline)");
  }
  const double length = low_path.length();
  std::vector<IntervalSet> samples(grid.size());
  for (std::size_t k = 0; k < grid.size(); ++k) {
    overlap_on_vertices(high.position(grid.time(k)), high_disc, vertices, length, low_disc,
                        samples[k]);
  }
  return CollisionRegion(grid, low_path.length(), std::move(samples));
}

}  // namespace collmap::analysis
