// SPDX-License-Identifier: MIT
#include <collmap/analysis/areas/region_outline.hpp>

#include "areas/polygon_union_internal.hpp"

#include <collmap/core/plane_geometry.hpp>

#include <algorithm>
#include <cstddef>
#include <utility>

namespace collmap::analysis {

namespace {

using Ring = std::vector<Vec2>;

bool meets(const Interval& a, const Interval& b) { return a.lo <= b.hi && b.lo <= a.hi; }

// The pairs (i, j) of intervals of two sorted disjoint lists that meet, in order.
std::vector<std::pair<std::size_t, std::size_t>> meeting_pairs(const std::vector<Interval>& a,
                                                               const std::vector<Interval>& b) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0, j = 0; i < a.size() && j < b.size();) {
    if (meets(a[i], b[j])) out.emplace_back(i, j);
    // The interval that ends first meets nothing further on.
    if (a[i].hi < b[j].hi) {
      ++i;
    } else {
      ++j;
    }
  }
  return out;
}

// Appends p unless it repeats the last vertex.
void push(Ring& r, const Vec2& p) {
  if (r.empty() || r.back() != p) r.push_back(p);
}

// Drops a last vertex that repeats the first.
void close(Ring& r) {
  if (r.size() > 1 && r.back() == r.front()) r.pop_back();
}

}  // namespace

double RegionPolygon::size() const { return holed_area(outer, holes); }

bool RegionPolygon::contains(double t, double s) const {
  return holed_contains(outer, holes, Vec2(t, s));
}

bool RegionOutline::contains(double t, double s) const {
  return std::any_of(polygons.begin(), polygons.end(),
                     [&](const RegionPolygon& p) { return p.contains(t, s); });
}

std::optional<CollisionBox> RegionOutline::box() const {
  std::optional<CollisionBox> box;
  for (const RegionPolygon& p : polygons) {
    for (const Vec2& v : p.outer) {  // holes lie inside their outer ring
      if (!box) {
        box = CollisionBox{v.x(), v.x(), v.y(), v.y()};
        continue;
      }
      box->t_start = std::min(box->t_start, v.x());
      box->t_end = std::max(box->t_end, v.x());
      box->s_min = std::min(box->s_min, v.y());
      box->s_max = std::max(box->s_max, v.y());
    }
  }
  return box;
}

RegionOutline region_outline(const CollisionRegion& region) {
  const std::size_t n = region.size();
  auto intervals = [&](std::size_t k) -> const std::vector<Interval>& {
    return region.at(k).intervals();
  };
  auto at = [&](std::size_t k, double s) { return Vec2(region.grid().time(k), s); };

  // How many intervals of the neighbouring samples each interval meets.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> links(n > 0 ? n - 1 : 0);
  std::vector<std::vector<int>> forward(n), backward(n);
  for (std::size_t k = 0; k < n; ++k) {
    forward[k].assign(intervals(k).size(), 0);
    backward[k].assign(intervals(k).size(), 0);
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    links[k] = meeting_pairs(intervals(k), intervals(k + 1));
    for (const auto& [i, j] : links[k]) {
      ++forward[k][i];
      ++backward[k + 1][j];
    }
  }

  std::vector<Ring> areas;  // pieces with an area
  RegionOutline out;
  std::vector<RegionPolygon> flat;  // points and segments
  auto add_piece = [&](Ring r) {
    close(r);
    if (r.size() >= 3) {
      areas.push_back(std::move(r));
    } else {
      flat.push_back(RegionPolygon{std::move(r), {}});
    }
  };

  // A link between intervals that meet nothing else continues a ribbon; the other links are
  // quadrilaterals of their own (splits and merges).
  std::vector<std::vector<long>> next(n);
  std::vector<std::vector<bool>> continued(n);
  for (std::size_t k = 0; k < n; ++k) {
    next[k].assign(intervals(k).size(), -1);
    continued[k].assign(intervals(k).size(), false);
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    for (const auto& [i, j] : links[k]) {
      if (forward[k][i] == 1 && backward[k + 1][j] == 1) {
        next[k][i] = static_cast<long>(j);
        continued[k + 1][j] = true;
        continue;
      }
      const Interval& a = intervals(k)[i];
      const Interval& b = intervals(k + 1)[j];
      Ring r;
      push(r, at(k, a.lo));
      push(r, at(k + 1, b.lo));
      push(r, at(k + 1, b.hi));
      push(r, at(k, a.hi));
      add_piece(std::move(r));
    }
  }

  // Ribbons: chains of one-to-one links, ended at single values so that each stays simple (a
  // single value inside would pinch it).
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < intervals(k).size(); ++i) {
      const Interval& first = intervals(k)[i];
      if (forward[k][i] == 0 && backward[k][i] == 0) {
        Ring r;
        push(r, at(k, first.lo));
        push(r, at(k, first.hi));
        flat.push_back(RegionPolygon{std::move(r), {}});
        continue;
      }
      if (next[k][i] < 0 || (continued[k][i] && first.width() > 0.0)) continue;
      std::vector<std::pair<std::size_t, const Interval*>> chain{{k, &first}};
      for (std::size_t kk = k, ii = i; next[kk][ii] >= 0;) {
        ii = static_cast<std::size_t>(next[kk][ii]);
        ++kk;
        chain.emplace_back(kk, &intervals(kk)[ii]);
        if (intervals(kk)[ii].width() <= 0.0) break;
      }
      Ring r;
      for (const auto& [kk, iv] : chain) push(r, at(kk, iv->lo));
      for (auto it = chain.rbegin(); it != chain.rend(); ++it) push(r, at(it->first, it->second->hi));
      add_piece(std::move(r));
    }
  }

  if (areas.size() == 1) {
    out.polygons.push_back(RegionPolygon{std::move(areas.front()), {}});
  } else if (!areas.empty()) {
    for (internal::PolygonWithHoles& p : internal::polygon_union(areas)) {
      out.polygons.push_back(RegionPolygon{std::move(p.outer), std::move(p.holes)});
    }
  }
  for (RegionPolygon& p : flat) out.polygons.push_back(std::move(p));
  return out;
}

}  // namespace collmap::analysis
