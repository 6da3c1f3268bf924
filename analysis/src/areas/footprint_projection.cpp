// SPDX-License-Identifier: MIT
#include "areas/footprint_projection_internal.hpp"

#include <collmap/core/plane_geometry.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <unordered_map>
#include <utility>

// CGAL stays in this translation unit: an arrangement of the outline's edges (exact
// constructions) and a constrained triangulation of the simplified outline. Exact numbers from
// Boost.Multiprecision, as in collision_area.cpp (no GMP/MPFR symbols in the installed library).
// (It pushes the diagnostic state; the pop follows the CGAL headers.)
#include "areas/cgal_begin_internal.hpp"
#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/convex_hull_2.h>
#pragma GCC diagnostic pop

namespace collmap::analysis::internal {

namespace {

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Ring = std::vector<Vec2>;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Exact orientation of (a, b, c): +1 left turn, -1 right turn, 0 collinear.
int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const CGAL::Orientation o = CGAL::orientation(Epick::Point_2(a.x(), a.y()), Epick::Point_2(b.x(), b.y()),
                                                Epick::Point_2(c.x(), c.y()));
  return o == CGAL::LEFT_TURN ? 1 : o == CGAL::RIGHT_TURN ? -1 : 0;
}

double line_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double n = e.norm();
  if (n < 1e-300) return (p - a).norm();
  return std::abs(cross(e, p - a)) / n;
}

// Directed edges keyed by their end points (exact doubles), from the smaller point (x, then y)
// to the larger; the value counts the triangles on its left minus those on its right.
struct EdgeKey {
  double ax, ay, bx, by;
  bool operator==(const EdgeKey& o) const {
    return ax == o.ax && ay == o.ay && bx == o.bx && by == o.by;
  }
};
struct EdgeHash {
  std::size_t operator()(const EdgeKey& k) const {
    std::size_t h = 1469598103934665603ull;
    for (double d : {k.ax, k.ay, k.bx, k.by}) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &d, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return h;
  }
};

struct SumWeights {
  int operator()(int a, int b) const { return a + b; }
};
using SegmentTraits = CGAL::Arr_segment_traits_2<Epeck>;
using WeightedTraits = CGAL::Arr_curve_data_traits_2<SegmentTraits, int, SumWeights>;
using Dcel = CGAL::Arr_face_extended_dcel<WeightedTraits, int>;
using Arrangement = CGAL::Arrangement_2<WeightedTraits, Dcel>;

}  // namespace

Rings project_mesh(const shapes::TriangleMesh& mesh) {
  // Each triangle, turned counter-clockwise in the plane, adds +1 to the winding number inside
  // it; the union is where the sum is >= 1. An edge shared by two triangles on its two sides
  // cancels; only the rest (the silhouette) is arranged.
  std::unordered_map<EdgeKey, int, EdgeHash> edges;
  for (const auto& t : mesh.triangles) {
    Vec2 p[3];
    for (int i = 0; i < 3; ++i) p[i] = mesh.vertices[static_cast<std::size_t>(t[static_cast<std::size_t>(i)])].head<2>();
    const int o = orientation(p[0], p[1], p[2]);
    if (o == 0) continue;  // a vertical wall: no area of its own
    if (o < 0) std::swap(p[1], p[2]);
    for (int i = 0; i < 3; ++i) {
      const Vec2& a = p[i];
      const Vec2& b = p[(i + 1) % 3];
      const bool forward = a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
      const EdgeKey key = forward ? EdgeKey{a.x(), a.y(), b.x(), b.y()} : EdgeKey{b.x(), b.y(), a.x(), a.y()};
      edges[key] += forward ? 1 : -1;
    }
  }
  std::vector<WeightedTraits::Curve_2> curves;
  for (const auto& [k, w] : edges) {
    if (w == 0) continue;
    curves.emplace_back(SegmentTraits::Curve_2(Epeck::Point_2(k.ax, k.ay), Epeck::Point_2(k.bx, k.by)), w);
  }
  Arrangement arr;
  CGAL::insert(arr, curves.begin(), curves.end());

  // Winding numbers by a walk over the faces from the unbounded one (winding 0). A halfedge has
  // its face on its left: winding(left) - winding(right) is its weight when it runs from the
  // smaller end to the larger, minus it otherwise.
  auto step = [](const auto& h) {
    return h->direction() == CGAL::ARR_LEFT_TO_RIGHT ? h->curve().data() : -h->curve().data();
  };
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) f->set_data(std::numeric_limits<int>::min());
  std::deque<Arrangement::Face_handle> queue;
  arr.unbounded_face()->set_data(0);
  queue.push_back(arr.unbounded_face());
  while (!queue.empty()) {
    const Arrangement::Face_handle f = queue.front();
    queue.pop_front();
    auto visit = [&](Arrangement::Ccb_halfedge_circulator c) {
      const Arrangement::Ccb_halfedge_circulator first = c;
      do {
        const Arrangement::Face_handle g = c->twin()->face();
        if (g->data() == std::numeric_limits<int>::min()) {
          g->set_data(f->data() - step(c));
          queue.push_back(g);
        }
      } while (++c != first);
    };
    for (auto o = f->outer_ccbs_begin(); o != f->outer_ccbs_end(); ++o) visit(*o);
    for (auto i = f->inner_ccbs_begin(); i != f->inner_ccbs_end(); ++i) visit(*i);
  }
  auto inside = [](Arrangement::Face_const_handle f) { return f->data() >= 1; };
  auto boundary = [&](Arrangement::Halfedge_const_handle h) {
    return inside(h->face()) && !inside(h->twin()->face());
  };
  // Rings: follow boundary halfedges (region on the left), turning at each vertex through the
  // covered faces to the next boundary halfedge.
  Rings out;
  std::map<const void*, bool> used;
  for (auto e = arr.halfedges_begin(); e != arr.halfedges_end(); ++e) {
    Arrangement::Halfedge_const_handle h = e;
    if (!boundary(h) || used.count(&*h)) continue;
    Ring ring;
    Arrangement::Halfedge_const_handle cur = h;
    do {
      used[&*cur] = true;
      ring.emplace_back(CGAL::to_double(cur->source()->point().x()), CGAL::to_double(cur->source()->point().y()));
      Arrangement::Halfedge_const_handle g = cur->next();
      while (!boundary(g)) g = g->twin()->next();
      cur = g;
    } while (cur != h);
    if (ring.size() >= 3) out.push_back(std::move(ring));
  }
  return out;
}

Rings fill_narrow_holes(const Rings& rings, double width) {
  std::vector<bool> drop(rings.size(), false);
  for (std::size_t i = 0; i < rings.size(); ++i) {
    const Ring& h = rings[i];
    if (ring_area(h) >= 0.0) continue;
    double diameter = 0.0;
    for (const Vec2& a : h) {
      for (const Vec2& b : h) diameter = std::max(diameter, (a - b).norm());
    }
    if (!(diameter < width)) continue;
    drop[i] = true;
    for (std::size_t j = 0; j < rings.size(); ++j) {
      if (j != i && ring_contains(h, rings[j].front())) drop[j] = true;
    }
  }
  Rings out;
  for (std::size_t i = 0; i < rings.size(); ++i) {
    if (!drop[i]) out.push_back(rings[i]);
  }
  return out;
}

Rings simplify_outward(const Rings& rings, double budget, double* used) {
  *used = 0.0;
  // Current vertices per ring as indices into the original ring.
  std::vector<std::vector<std::size_t>> kept(rings.size());
  for (std::size_t r = 0; r < rings.size(); ++r) {
    kept[r].resize(rings[r].size());
    std::iota(kept[r].begin(), kept[r].end(), 0);
  }
  // Bounding boxes of the rings, to skip far ones in the crossing test.
  auto blocked = [&](const Vec2& u, const Vec2& v, const Vec2& w, std::size_t ring, std::size_t iv) {
    const double x0 = std::min({u.x(), v.x(), w.x()}), x1 = std::max({u.x(), v.x(), w.x()});
    const double y0 = std::min({u.y(), v.y(), w.y()}), y1 = std::max({u.y(), v.y(), w.y()});
    for (std::size_t r = 0; r < rings.size(); ++r) {
      for (std::size_t k = 0; k < kept[r].size(); ++k) {
        const Vec2& p = rings[r][kept[r][k]];
        if (p.x() < x0 || p.x() > x1 || p.y() < y0 || p.y() > y1) continue;
        if (r == ring && (k == iv || k == (iv + 1) % kept[r].size() ||
                          k == (iv + kept[r].size() - 1) % kept[r].size())) {
          continue;
        }
        // The closed triangle u v w (clockwise: v is a reflex corner) must hold no other vertex.
        if (orientation(u, v, p) <= 0 && orientation(v, w, p) <= 0 && orientation(w, u, p) <= 0) return true;
      }
    }
    return false;
  };
  for (const double fraction : {0.125, 0.25, 0.5, 1.0}) {
    const double limit = fraction * budget;
    bool changed = true;
    while (changed) {
      changed = false;
      for (std::size_t r = 0; r < rings.size(); ++r) {
        std::vector<std::size_t>& k = kept[r];
        const Ring& orig = rings[r];
        for (std::size_t i = 0; k.size() > 3 && i < k.size();) {
          const std::size_t iu = (i + k.size() - 1) % k.size(), iw = (i + 1) % k.size();
          const Vec2& u = orig[k[iu]];
          const Vec2& v = orig[k[i]];
          const Vec2& w = orig[k[iw]];
          const int o = orientation(u, v, w);
          // A convex corner (cutting it would lose area) or a spike: kept.
          if (o > 0 || (o == 0 && (v - u).dot(w - v) <= 0.0)) {
            ++i;
            continue;
          }
          // Distance of the original vertices from u to w to the new edge u w.
          double err = 0.0;
          for (std::size_t j = k[iu]; j != k[iw]; j = (j + 1) % orig.size()) {
            err = std::max(err, line_distance(orig[j], u, w));
          }
          if (err > limit || (o < 0 && blocked(u, v, w, r, i))) {
            ++i;
            continue;
          }
          *used = std::max(*used, err);
          k.erase(k.begin() + static_cast<std::ptrdiff_t>(i));
          changed = true;
        }
      }
    }
  }
  Rings out;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    Ring ring;
    for (std::size_t i : kept[r]) ring.push_back(rings[r][i]);
    out.push_back(std::move(ring));
  }
  return out;
}

std::vector<Vec2> hull_within(const Rings& rings, double budget, double* used) {
  if (rings.size() != 1 || ring_area(rings[0]) <= 0.0) return {};
  const Ring& r = rings[0];
  // Hull vertices by their index on the ring (counter-clockwise, so in ring order).
  std::vector<Epick::Point_2> in;
  for (const Vec2& p : r) in.emplace_back(p.x(), p.y());
  std::vector<std::size_t> index(r.size());
  std::iota(index.begin(), index.end(), 0);
  std::vector<std::size_t> hull;
  std::vector<Epick::Point_2> out;
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out));
  std::map<std::pair<double, double>, std::size_t> where;
  for (std::size_t i = 0; i < r.size(); ++i) where.emplace(std::make_pair(r[i].x(), r[i].y()), i);
  for (const auto& p : out) hull.push_back(where.at(std::make_pair(p.x(), p.y())));
  // Start at the smallest index, then the hull visits the ring in order.
  std::rotate(hull.begin(), std::min_element(hull.begin(), hull.end()), hull.end());
  if (!std::is_sorted(hull.begin(), hull.end())) return {};
  // A pocket between hull vertices a and b lies within the largest distance of its ring
  // vertices from the line a b of every point of the hull edge.
  double depth = 0.0;
  for (std::size_t h = 0; h < hull.size(); ++h) {
    const std::size_t a = hull[h], b = hull[(h + 1) % hull.size()];
    for (std::size_t j = a; j != b; j = (j + 1) % r.size()) depth = std::max(depth, line_distance(r[j], r[a], r[b]));
  }
  if (depth > budget) return {};
  *used = depth;
  Ring ring;
  for (const auto& p : out) ring.emplace_back(p.x(), p.y());
  return ring;
}

namespace {

struct FaceInfo {
  int nesting = -1;
  bool inside() const { return nesting % 2 == 1; }
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Epick>;
using Fbb = CGAL::Constrained_triangulation_face_base_2<Epick>;
using Fb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Epick, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Epick, Tds, CGAL::Exact_predicates_tag>;

}  // namespace

Rings convex_pieces(const Rings& rings) {
  Cdt cdt;
  for (const Ring& r : rings) {
    std::vector<Cdt::Vertex_handle> v;
    for (const Vec2& p : r) v.push_back(cdt.insert(Cdt::Point(p.x(), p.y())));
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i] != v[(i + 1) % v.size()]) cdt.insert_constraint(v[i], v[(i + 1) % v.size()]);
    }
  }
  // Nesting levels: crossing a constrained edge enters or leaves the region.
  std::deque<std::pair<Cdt::Face_handle, int>> queue{{cdt.infinite_face(), 0}};
  std::deque<Cdt::Face_handle> border;
  while (!queue.empty()) {
    auto [start, level] = queue.front();
    queue.pop_front();
    if (start->info().nesting != -1) continue;
    std::deque<Cdt::Face_handle> same{start};
    start->info().nesting = level;
    while (!same.empty()) {
      const Cdt::Face_handle f = same.front();
      same.pop_front();
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) {
          queue.emplace_back(n, level + 1);
        } else {
          n->info().nesting = level;
          same.push_back(n);
        }
      }
    }
  }
  int id = 0;
  std::vector<Vec2> points;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    v->info() = id++;
    points.emplace_back(v->point().x(), v->point().y());
  }
  // Pieces: the inside triangles, then merged across diagonals (union-find of pieces).
  std::map<Cdt::Face_handle, std::size_t> piece_of;
  std::vector<std::vector<int>> ring;
  std::vector<std::size_t> parent;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->info().inside()) continue;
    piece_of[f] = ring.size();
    parent.push_back(ring.size());
    ring.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  }
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  auto turn = [&](int a, int b, int c) {
    return orientation(points[static_cast<std::size_t>(a)], points[static_cast<std::size_t>(b)],
                       points[static_cast<std::size_t>(c)]);
  };
  // The diagonals in the order of their ends' numbers: CGAL's edge iterator picks each edge's
  // face by address, and the greedy merging depends on the order, so that order would make the
  // pieces differ from run to run.
  struct Diagonal {
    std::pair<int, int> key;
    Cdt::Face_handle f, g;  // f runs a -> b counter-clockwise, g b -> a
    int a, b;
  };
  std::vector<Diagonal> diagonals;
  for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
    const Cdt::Face_handle f = e->first, g = f->neighbor(e->second);
    if (cdt.is_constrained(*e) || !f->info().inside() || !g->info().inside()) continue;
    const int a = f->vertex(Cdt::ccw(e->second))->info(), b = f->vertex(Cdt::cw(e->second))->info();
    if (a < b) {
      diagonals.push_back({{a, b}, f, g, a, b});
    } else {
      diagonals.push_back({{b, a}, g, f, b, a});
    }
  }
  std::sort(diagonals.begin(), diagonals.end(),
            [](const Diagonal& x, const Diagonal& y) { return x.key < y.key; });
  for (const Diagonal& d : diagonals) {
    const std::size_t p = find(piece_of.at(d.f)), q = find(piece_of.at(d.g));
    if (p == q) continue;
    // The diagonal's ends: f runs a -> b (counter-clockwise), g runs b -> a.
    const int a = d.a, b = d.b;
    std::vector<int>& rp = ring[p];
    std::vector<int>& rq = ring[q];
    const auto ia = static_cast<std::size_t>(std::find(rp.begin(), rp.end(), a) - rp.begin());
    const auto jb = static_cast<std::size_t>(std::find(rq.begin(), rq.end(), b) - rq.begin());
    if (ia == rp.size() || jb == rq.size()) continue;
    const std::size_t ib = (ia + 1) % rp.size(), ja = (jb + 1) % rq.size();
    if (rp[ib] != b || rq[ja] != a) continue;
    const int before_a = rp[(ia + rp.size() - 1) % rp.size()], after_a = rq[(ja + 1) % rq.size()];
    const int before_b = rq[(jb + rq.size() - 1) % rq.size()], after_b = rp[(ib + 1) % rp.size()];
    if (turn(before_a, a, after_a) < 0 || turn(before_b, b, after_b) < 0) continue;
    std::vector<int> merged;
    for (std::size_t i = ib;; i = (i + 1) % rp.size()) {
      merged.push_back(rp[i]);
      if (rp[i] == a) break;
    }
    for (std::size_t j = (ja + 1) % rq.size(); rq[j] != b; j = (j + 1) % rq.size()) merged.push_back(rq[j]);
    parent[q] = p;
    rp = std::move(merged);
    rq.clear();
  }
  Rings out;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (find(i) != i) continue;
    Ring r;
    for (int v : ring[i]) {
      const Vec2& p = points[static_cast<std::size_t>(v)];
      if (r.empty() || r.back() != p) r.push_back(p);
    }
    out.push_back(std::move(r));
  }
  return out;
}

double minimal_width(const std::vector<Vec2>& points) {
  std::vector<Epick::Point_2> in;
  for (const Vec2& p : points) in.emplace_back(p.x(), p.y());
  std::vector<Epick::Point_2> h;
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(h));
  if (h.size() < 3) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Vec2 a(h[i].x(), h[i].y()), b(h[(i + 1) % h.size()].x(), h[(i + 1) % h.size()].y());
    double far = 0.0;
    for (const auto& p : h) far = std::max(far, line_distance(Vec2(p.x(), p.y()), a, b));
    best = std::min(best, far);
  }
  return best;
}

}  // namespace collmap::analysis::internal
