// SPDX-License-Identifier: MIT
#include <collmap/analysis/areas/collision_area.hpp>

#include "areas/footprint_projection_internal.hpp"
#include "areas/polygon_union_internal.hpp"

#include <collmap/core/error.hpp>
#include <collmap/core/plane_geometry.hpp>
#include <collmap/paths/trajectory.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>

// CGAL stays in this translation unit: exact boolean operations (Polygon_set_2), also for the
// region outlines (internal::polygon_union), and the convex decomposition of non-convex
// footprints. Only convex sums are formed, by hand, so no
// minkowski_sum_2 is instantiated (it costs ~24 s of compile time).
// Exact numbers from Boost.Multiprecision (cgal_begin_internal.hpp).
// (It pushes the diagnostic state; the pop follows the CGAL headers.)
#include "areas/cgal_begin_internal.hpp"
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/convex_hull_2.h>
#pragma GCC diagnostic pop

namespace collmap::analysis {

namespace {

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using ExactPolygon = CGAL::Polygon_2<Epeck>;
using ExactPolygonWithHoles = CGAL::Polygon_with_holes_2<Epeck>;
using ExactSet = CGAL::Polygon_set_2<Epeck>;
using Ring = std::vector<Vec2>;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Counter-clockwise convex hull of points, collinear points dropped; exact predicates.
Ring convex_hull(const std::vector<Vec2>& points) {
  std::vector<Epick::Point_2> in;
  in.reserve(points.size());
  for (const Vec2& p : points) in.emplace_back(p.x(), p.y());
  std::vector<Epick::Point_2> out;
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out));
  Ring ring;
  ring.reserve(out.size());
  for (const auto& p : out) ring.emplace_back(p.x(), p.y());
  return ring;
}

// a (+) b for convex a and b: the hull of all vertex sums.
Ring convex_sum(const Ring& a, const Ring& b) {
  std::vector<Vec2> sums;
  sums.reserve(a.size() * b.size());
  for (const Vec2& p : a) {
    for (const Vec2& q : b) sums.push_back(p + q);
  }
  return convex_hull(sums);
}

Ring rotated(const Ring& ring, double yaw, double sign) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Ring out;
  out.reserve(ring.size());
  for (const Vec2& p : ring) out.emplace_back(sign * (c * p.x() - s * p.y()), sign * (s * p.x() + c * p.y()));
  return out;
}

Ring to_ring(const ExactPolygon& polygon) {
  Ring out;
  out.reserve(polygon.size());
  for (auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v) {
    out.emplace_back(CGAL::to_double(v->x()), CGAL::to_double(v->y()));
  }
  return out;
}

ExactPolygon to_exact(const Ring& ring) {
  ExactPolygon out;
  for (const Vec2& p : ring) out.push_back(Epeck::Point_2(p.x(), p.y()));
  return out;
}

std::vector<AreaPolygon> to_polygons(const ExactSet& set) {
  std::vector<ExactPolygonWithHoles> pwh;
  set.polygons_with_holes(std::back_inserter(pwh));
  std::vector<AreaPolygon> out;
  out.reserve(pwh.size());
  for (const ExactPolygonWithHoles& p : pwh) {
    AreaPolygon a;
    a.outer = to_ring(p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) a.holes.push_back(to_ring(*h));
    out.push_back(std::move(a));
  }
  return out;
}

// A body's footprint in its frame: a circle (radius > 0, pieces = {the origin}) or convex pieces
// whose union contains the body's projection and lies within error (m) of it.
struct Footprint {
  double radius = 0.0;
  std::vector<Ring> pieces;
  double error = 0.0;
};

bool is_round(const shapes::Body& body) {
  const ShapeSpec::Type t = body.type();
  return t == ShapeSpec::Type::Disc || t == ShapeSpec::Type::Cylinder ||
         t == ShapeSpec::Type::Sphere || t == ShapeSpec::Type::Capsule;
}

// The minimal width of a footprint's convex hull (the diameter of a circle), m.
double footprint_width(const shapes::Body& body) {
  if (is_round(body)) return 2.0 * body.radius_about_z();
  return internal::minimal_width(body.footprint_hull());
}

double footprint_width(const Robot& r) {
  return r.disc ? 2.0 * r.disc->radius : footprint_width(r.body);
}

// The mesh's projection (the union of its projected triangles) as convex pieces within budget
// (m) of it: holes narrower than every partner (partner_width, m) filled (exact for the sums),
// then the convex hull when it is within budget, else the outline simplified outwards within
// budget and cut into convex pieces.
Footprint projected_footprint(const shapes::TriangleMesh& mesh, double partner_width, double budget) {
  Footprint f;
  const internal::Rings rings = internal::fill_narrow_holes(internal::project_mesh(mesh), partner_width);
  if (rings.empty()) return f;
  Ring hull = internal::hull_within(rings, budget, &f.error);
  if (!hull.empty()) {
    f.pieces = {std::move(hull)};
    return f;
  }
  for (Ring& piece : internal::convex_pieces(internal::simplify_outward(rings, budget, &f.error))) {
    Ring r = convex_hull(piece);  // drops collinear vertices
    if (r.size() >= 3) f.pieces.push_back(std::move(r));
  }
  return f;
}

Footprint footprint_of(const shapes::Body& body, FootprintModel model, double partner_width,
                       double budget) {
  Footprint f;
  if (is_round(body)) {
    f.radius = body.radius_about_z();
    f.pieces = {Ring{Vec2::Zero()}};
    return f;
  }
  if (model == FootprintModel::MeshProjection && body.part_count() > 0) {
    // A composite body: the union of its parts' footprints, each a convex outline within budget
    // (round parts, upright or tilted, by tangent lines) or a mesh part's projection (mesh parts
    // sit at the identity of the composite's frame).
    for (std::size_t i = 0; i < body.part_count(); ++i) {
      const shapes::Body& part = body.part(i);
      Footprint p;
      if (part.type() == ShapeSpec::Type::Mesh) {
        p = projected_footprint(part.collision_mesh().triangles.empty() ? part.mesh()
                                                                         : part.collision_mesh(),
                                partner_width, budget);
      }
      if (p.pieces.empty()) {
        Ring outline = part.convex_outline(body.part_pose(i), budget);
        if (outline.size() >= 3) p = Footprint{0.0, {std::move(outline)}, budget};
      }
      f.error = std::max(f.error, p.error);
      for (Ring& r : p.pieces) f.pieces.push_back(std::move(r));
    }
    if (!f.pieces.empty()) return f;
    f = Footprint{};
  }
  if (model == FootprintModel::MeshProjection && !body.mesh().triangles.empty()) {
    f = projected_footprint(body.mesh(), partner_width, budget);
  }
  if (f.pieces.empty()) f = Footprint{0.0, {body.footprint_hull()}, 0.0};
  return f;
}

// The robot's own footprint (without its padding: grown_by_padding adds the pair's).
Footprint footprint_of(const Robot& r, FootprintModel model, double partner_width, double budget) {
  if (!r.disc) return footprint_of(r.body, model, partner_width, budget);
  Footprint f;
  const double padding = r.body.padding();
  f.radius = padding > 0.0 ? r.disc->radius - padding : r.disc->radius;
  f.pieces = {Ring{Vec2::Zero()}};
  return f;
}

// Two footprints whose sum is grown by the pair's required clearance P (m): a translation
// conflicts when the bodies come closer than P, i.e. when it lies in F_A (+) disc(P) (+) (-F_L).
// The disc joins a circle's radius when one footprint is a circle, else F_A becomes its pieces
// rounded by P (the sums then take P's circumscribed polygon, within the circles' budget).
void grow_by_padding(Footprint& fa, Footprint& fl, double padding) {
  if (!(padding > 0.0)) return;
  if (fl.radius > 0.0) {
    fl.radius += padding;
  } else {
    fa.radius += padding;
  }
}

// Vertices of the regular n-gon circumscribing the circle of radius r whose distance to the
// circle, r (1 / cos(pi / n) - 1), is at most gap (n grows by a quarter at a time).
int circumscribed_vertices(double r, double gap) {
  int n = 8;
  while (r * (1.0 / std::cos(M_PI / n) - 1.0) > gap && n < (1 << 20)) n = n * 5 / 4 + 1;
  return n;
}

// The regular n-gon circumscribing the circle of radius r whose distance to the circle is at
// most gap; returns that distance in *used.
Ring circumscribed_polygon(double r, double gap, double* used) {
  const int n = circumscribed_vertices(r, gap);
  const double rv = r / std::cos(M_PI / n);  // vertex radius: the edges touch the circle
  Ring out;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    out.emplace_back(rv * std::cos(a), rv * std::sin(a));
  }
  *used = rv - r;
  return out;
}

// One kept sample: relative offset, yaws and the robots' xy positions.
struct Sample {
  Vec2 c, ph, pl;
  double yaw_h = 0.0, yaw_l = 0.0;
  bool meets = true;
};

// How far S (+) [0, d] reaches beyond S u (S + d), per unit |d| / 2, for a convex polygon S and
// |d| <= gap. Take d horizontal and the notch at the top: with v the top vertex, the notch is at
// most as deep as the larger drop of the boundary below v's level at a horizontal distance
// |d| / 2 from v. The boundary's slope there is at most T, the exterior angle at v plus those of
// the vertices within arc length |d| of v on that side, provided T <= 60 deg (then |d| of arc
// covers |d| / 2 horizontally), so the drop is at most (|d| / 2) tan T. Every point of the sweep
// is also within |d| / 2 of a copy: the factor is tan T for T < 45 deg, else 1. (Short edges
// count together: a finely rounded corner swept far notches like a sharp one.)
class NotchFactor {
 public:
  explicit NotchFactor(const Ring& s) {
    const std::size_t n = s.size();
    for (std::size_t i = 0; i < n && n >= 3; ++i) {
      const Vec2 a = s[i] - s[(i + n - 1) % n];
      const Vec2 b = s[(i + 1) % n] - s[i];
      turn_.push_back(std::atan2(std::abs(cross(a, b)), a.dot(b)));
      edge_.push_back(b.norm());
    }
  }
  double operator()(double gap) const {
    const std::size_t n = turn_.size();
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      double forward = turn_[i], backward = turn_[i], arc = 0.0;
      for (std::size_t j = i; j + 1 < i + n && (arc += edge_[j % n]) <= gap; ++j) forward += turn_[(j + 1) % n];
      arc = 0.0;
      for (std::size_t j = i + n; j > i + 1 && (arc += edge_[(j - 1) % n]) <= gap; --j) backward += turn_[(j - 1) % n];
      worst = std::max({worst, forward, backward});
      if (worst >= 0.25 * M_PI) return 1.0;
    }
    return std::tan(worst);
  }

 private:
  std::vector<double> turn_, edge_;
};

// The largest distance of the offsets c[a..b] from the line c_a c_b, m (from c_a when c_b
// coincides with it).
double chain_deviation(const std::vector<Sample>& s, std::size_t a, std::size_t b) {
  const Vec2 axis = s[b].c - s[a].c;
  const double len = axis.norm();
  double w = 0.0;
  for (std::size_t i = a; i <= b; ++i) {
    const Vec2 d = s[i].c - s[a].c;
    w = std::max(w, len < 1e-15 ? d.norm() : std::abs(cross(axis, d)) / len);
  }
  return w;
}

// The largest gap between the sorted projections of the offsets c[a..b] on the unit vector u, m.
double projection_gap(const std::vector<Sample>& s, std::size_t a, std::size_t b, const Vec2& u) {
  std::vector<double> t;
  t.reserve(b - a + 1);
  for (std::size_t i = a; i <= b; ++i) t.push_back((s[i].c - s[a].c).dot(u));
  std::sort(t.begin(), t.end());
  double gap = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) gap = std::max(gap, t[i] - t[i - 1]);
  return gap;
}

// A bound on how far S (+) conv(c[a..b]) reaches beyond the union of the S + c_i: with w the
// largest distance of a c_i from the line c_a c_b and g the largest gap between their sorted
// projections on it, the hull lies within w of the projected centers' segment, those within w of
// the c_i, and the sweep along the line within notch(g) of the copies: notch(g) + 2 w, where
// notch(g) = factor(g) g / 2 for polygons and sqrt(R^2 + g^2 / 4) - R for a circle of radius R
// (radius > 0: S is that circle's circumscribed polygon, already within the circle's budget).
double chain_error(const std::vector<Sample>& s, std::size_t a, std::size_t b,
                   const NotchFactor& factor, double radius) {
  const double w = chain_deviation(s, a, b);
  const Vec2 axis = s[b].c - s[a].c;
  const double len = axis.norm();
  if (len < 1e-15) return 2.0 * w;
  const double gap = projection_gap(s, a, b, axis / len);
  double notch = factor(gap) * 0.5 * gap;
  if (radius > 0.0) notch = std::min(notch, std::sqrt(radius * radius + 0.25 * gap * gap) - radius);
  return notch + 2.0 * w;
}

// Appends convex polygons whose union U' contains U = union over k in [a, b] of M + c_k and
// lies within 2 w + 2e-9 m of it (w = chain_deviation), for a polygon M given by its rings.
// Frame: x along u, the direction c_a -> c_b, y along n (u turned by +90 deg); g the largest gap
// between the sorted projections of the c_k on u. Horizontal lines through M's vertices cut it
// into trapezoids; in one, the horizontal chord at height y is a stretch of M (of a length that
// is linear in y). Where that length is >= g, the copies along the chain overlap: a point q of
// T (+) conv(c_a..c_b), T a trapezoid's part with chords >= g, has q - c_k in T for the c_k whose
// projection falls into the chord's reach (an interval >= g long that meets the projections'
// range, whose gaps are <= g), up to the chain's deviation from its line. Those parts are swept
// as one convex sum each; the thin rest (chords < g, where U is notched between the copies) is
// kept at every c_k, unless its notches stay within slack (m): a thin piece T swept as
// T (+) conv(c_a..c_b) reaches at most notch_T(g) = factor(g) g / 2 beyond the union of its
// copies (see NotchFactor) plus the 2 w already counted.
void add_swept_outline(const internal::Rings& rings, const std::vector<Sample>& samples,
                       std::size_t a, std::size_t b, double slack, std::vector<ExactPolygon>* sums) {
  const Vec2 axis = samples[b].c - samples[a].c;
  const Vec2 u = axis.norm() < 1e-12 ? Vec2(1.0, 0.0) : Vec2(axis.normalized());
  const Vec2 n(-u.y(), u.x());
  const double g = projection_gap(samples, a, b, u);

  struct Edge {
    double x0, y0, x1, y1;  // y0 < y1, frame coordinates
    double x(double y) const {
      if (y == y0) return x0;
      if (y == y1) return x1;
      return x0 + (y - y0) / (y1 - y0) * (x1 - x0);
    }
  };
  std::vector<Edge> edges;
  std::vector<double> ys;
  for (const Ring& r : rings) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2& p = r[i];
      const Vec2& q = r[(i + 1) % r.size()];
      const double py = n.dot(p), qy = n.dot(q);
      ys.push_back(py);
      if (py < qy) edges.push_back({u.dot(p), py, u.dot(q), qy});
      if (qy < py) edges.push_back({u.dot(q), qy, u.dot(p), py});
    }
  }
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());

  std::vector<Vec2> offsets;
  for (std::size_t i = a; i <= b; ++i) offsets.push_back(samples[i].c);
  Ring path = offsets.size() >= 3 ? convex_hull(offsets) : Ring(offsets);
  if (path.empty()) path = {offsets.front()};
  auto world = [&](double x, double y) { return Vec2(x * u + y * n); };
  // Every part is grown by a square of half-side 1e-9 m: parts that touch in exact terms may
  // miss each other by the rounding of their corners (1e-16 m), which would leave slits in A.
  constexpr double overlap = 1e-9;
  const Ring grain{Vec2(-overlap, -overlap), Vec2(overlap, -overlap), Vec2(overlap, overlap), Vec2(-overlap, overlap)};
  auto sweep = [&](const Ring& t) {
    if (t.size() < 3) return;
    const Ring s = convex_sum(convex_sum(t, grain), path);
    if (s.size() >= 3) sums->push_back(to_exact(s));
  };
  auto copies = [&](const Ring& t) {
    if (t.size() < 3) return;
    const Ring grown = convex_sum(t, grain);
    for (const Vec2& c : offsets) {
      Ring placed = grown;
      for (Vec2& p : placed) p += c;
      sums->push_back(to_exact(placed));
    }
  };
  // Parts stacked across the slabs while their union stays convex (a convex M gives one swept
  // band and one cap at either extreme in n): corners in frame coordinates. Kind 0: swept
  // (chords >= g), kind 1: thin (kept at every c_k).
  struct Stack {
    std::vector<Vec2> corners;
    double top_y, top_l, top_r;  // its top edge
    Vec2 below_l, below_r;        // the corners below the top edge's ends
    double bottom_y, bottom_l, bottom_r;  // its bottom edge
    bool cut_below, cut_above;  // its bottom (top) edge is where a swept part ends
  };
  std::array<std::vector<Stack>, 2> open, next;
  auto emit = [&](int kind, const Stack& st) {
    std::vector<Vec2> pts;
    for (const Vec2& c : st.corners) pts.push_back(world(c.x(), c.y()));
    const Ring hull = convex_hull(pts);
    if (kind == 0) {
      sweep(hull);
      return;
    }
    if (hull.size() < 3) return;
    // A thin stack swept over the run reaches beyond its copies by at most its notch bound,
    // and a cap on a swept part, whose corners lie above (below) the edge it shares with it,
    // by at most its height: straight down (up) lies that part's swept edge.
    double bound = NotchFactor(hull)(g) * 0.5 * g;
    auto within = [&](double lo, double hi) {
      return std::all_of(st.corners.begin(), st.corners.end(),
                         [&](const Vec2& c) { return c.x() >= lo - 1e-12 && c.x() <= hi + 1e-12; });
    };
    if (st.cut_below != st.cut_above &&
        (st.cut_below ? within(st.bottom_l, st.bottom_r) : within(st.top_l, st.top_r))) {
      bound = std::min(bound, st.top_y - st.bottom_y);
    }
    if (bound <= slack) {
      sweep(hull);
    } else {
      copies(hull);
    }
  };
  auto add = [&](int kind, const Edge& l, const Edge& r, double ya, double yb, bool cut_a, bool cut_b) {
    const Vec2 bl(l.x(ya), ya), br(r.x(ya), ya), tr(r.x(yb), yb), tl(l.x(yb), yb);
    std::vector<Stack>& from = open[static_cast<std::size_t>(kind)];
    std::vector<Stack>& to = next[static_cast<std::size_t>(kind)];
    for (std::size_t m = 0; m < from.size(); ++m) {
      Stack& st = from[m];
      if (st.top_y != ya || st.top_l != bl.x() || st.top_r != br.x() || !(br.x() > bl.x())) continue;
      // Convex at both ends of the shared edge; points interpolated along one edge of M are
      // collinear up to rounding, so a turn within 1e-12 rad counts as straight (the hull of the
      // stack covers the union either way).
      auto turns_right = [](const Vec2& p, const Vec2& q) {
        return cross(p, q) < -1e-12 * p.norm() * q.norm();
      };
      if (turns_right(bl - tl, st.below_l - bl) || turns_right(br - st.below_r, tr - br)) continue;
      st.corners.push_back(tr);
      st.corners.push_back(tl);
      st.top_y = yb;
      st.top_l = tl.x();
      st.top_r = tr.x();
      st.below_l = bl;
      st.below_r = br;
      st.cut_above = cut_b;
      to.push_back(std::move(st));
      from.erase(from.begin() + static_cast<std::ptrdiff_t>(m));
      return;
    }
    to.push_back(Stack{{bl, br, tr, tl}, yb, tl.x(), tr.x(), bl, br, ya, bl.x(), br.x(), cut_a, cut_b});
  };
  std::vector<const Edge*> across;
  for (std::size_t i = 0; i + 1 < ys.size(); ++i) {
    const double y0 = ys[i], y1 = ys[i + 1], ym = 0.5 * (y0 + y1);
    across.clear();
    for (const Edge& e : edges) {
      if (e.y0 <= y0 && e.y1 >= y1) across.push_back(&e);
    }
    std::sort(across.begin(), across.end(), [&](const Edge* p, const Edge* q) { return p->x(ym) < q->x(ym); });
    for (int kind = 0; kind < 2; ++kind) next[static_cast<std::size_t>(kind)].clear();
    for (std::size_t j = 0; j + 1 < across.size(); j += 2) {
      const Edge& l = *across[j];
      const Edge& r = *across[j + 1];
      const double w0 = r.x(y0) - l.x(y0), w1 = r.x(y1) - l.x(y1);
      if ((w0 >= g) == (w1 >= g)) {
        add(w0 >= g ? 0 : 1, l, r, y0, y1, false, false);
      } else {
        const double ys_ = y0 + (w0 - g) / (w0 - w1) * (y1 - y0);
        add(w0 >= g ? 0 : 1, l, r, y0, ys_, false, w0 < g);
        add(w0 >= g ? 1 : 0, l, r, ys_, y1, w0 >= g, false);
      }
    }
    for (int kind = 0; kind < 2; ++kind) {
      for (const Stack& st : open[static_cast<std::size_t>(kind)]) emit(kind, st);  // not continued
      std::swap(open[static_cast<std::size_t>(kind)], next[static_cast<std::size_t>(kind)]);
    }
  }
  for (int kind = 0; kind < 2; ++kind) {
    for (const Stack& st : open[static_cast<std::size_t>(kind)]) emit(kind, st);
  }
}

// |a - b| as an angle in [0, pi], rad.
double angle_between(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }

double max_norm(const Ring& r) {
  double m = 0.0;
  for (const Vec2& p : r) m = std::max(m, p.norm());
  return m;
}

// A chain of consecutive meeting samples from a as one polygon: the hull of the copies
// S_k + c_k, S_k = R(yaw_h,k) p (+) (-R(yaw_l,k) q) (+) circle, grown while chain_error of the
// first shape (curve_radius: that of a pure circle, else 0) plus 2 delta stays within budget,
// delta = rho_p |dyaw_h| + rho_q |dyaw_l| the reach of the headings' turning (rho the pieces'
// largest vertex distances from their frames' origins). Every S_k lies within delta of S_a and
// S_a of S_k, so the hull contains every copy and lies within that budget of their union.
// Returns the chain's last sample; *hull receives the polygon.
std::size_t hull_chain(const Ring& p, const Ring& q, const Ring& circle, double curve_radius,
                       const std::vector<Sample>& samples, std::size_t a, double budget, Ring* hull) {
  auto body_sum = [&](double yaw_h, double yaw_l) {
    return convex_sum(rotated(p, yaw_h, 1.0), rotated(q, yaw_l, -1.0));
  };
  const Sample& first = samples[a];
  Ring shape = body_sum(first.yaw_h, first.yaw_l);
  if (!circle.empty()) shape = convex_sum(shape, circle);
  const NotchFactor factor(shape);
  const double rho_p = max_norm(p), rho_q = max_norm(q);
  std::size_t b = a;
  double delta = 0.0;
  while (b + 1 < samples.size() && b + 1 - a < 256 && samples[b + 1].meets) {
    const Sample& next = samples[b + 1];
    const double d = std::max(delta, rho_p * angle_between(next.yaw_h, first.yaw_h) +
                                         rho_q * angle_between(next.yaw_l, first.yaw_l));
    if (chain_error(samples, a, b + 1, factor, curve_radius) + 2.0 * d > budget) break;
    delta = d;
    ++b;
  }
  if (delta == 0.0) {
    std::vector<Vec2> offsets;
    for (std::size_t i = a; i <= b; ++i) offsets.push_back(samples[i].c);
    const Ring path = offsets.size() >= 3 ? convex_hull(offsets) : Ring(offsets);
    *hull = convex_sum(shape, path.empty() ? Ring{offsets.front()} : path);
  } else {
    std::vector<Vec2> points;
    for (std::size_t i = a; i <= b; ++i) {
      const Ring at = body_sum(samples[i].yaw_h, samples[i].yaw_l);
      for (const Vec2& v : at) points.push_back(v + samples[i].c);
    }
    *hull = convex_hull(points);
    if (!circle.empty()) *hull = convex_sum(*hull, circle);
  }
  return b;
}

// The rings (outer and holes) of the union over the pieces p of F_A and q of F_L of
// R(yaw_h) p (+) (-R(yaw_l) q) (+) [-grow, grow]^2 (exact; one ring, no CGAL, for one pair).
internal::Rings union_of_pair_sums(const Footprint& fa, const Footprint& fl, double yaw_h, double yaw_l,
                                   double grow) {
  const Ring square{Vec2(-grow, -grow), Vec2(grow, -grow), Vec2(grow, grow), Vec2(-grow, grow)};
  auto pair_sum = [&](const Ring& p, const Ring& q) {
    const Ring m = convex_sum(rotated(p, yaw_h, 1.0), rotated(q, yaw_l, -1.0));
    return grow > 0.0 ? convex_sum(m, square) : m;
  };
  if (fa.pieces.size() * fl.pieces.size() == 1) return {pair_sum(fa.pieces.front(), fl.pieces.front())};
  std::vector<ExactPolygon> pair_sums;
  for (const Ring& p : fa.pieces) {
    for (const Ring& q : fl.pieces) {
      const Ring m = pair_sum(p, q);
      if (m.size() >= 3) pair_sums.push_back(to_exact(m));
    }
  }
  ExactSet set;
  set.join(pair_sums.begin(), pair_sums.end());
  internal::Rings rings;
  for (AreaPolygon& a : to_polygons(set)) {
    rings.push_back(std::move(a.outer));
    for (Ring& h : a.holes) rings.push_back(std::move(h));
  }
  return rings;
}

// Appends to sums convex polygons whose union contains the union over the meeting samples of
//   S_k + c_k,  S_k = R(yaw_h,k) F_A (+) (-R(yaw_l,k) F_L) (+) the circle of both radii,
// F_A the other body's footprint (the high robot's or a static obstacle's), c its position minus
// the low robot's, and lies within tol of it, piece by piece of F_A and F_L. Runs of consecutive
// meeting samples are replaced by the hull of their sums while that stays within the budget of
// their union: with S_a the run's first shape and rho the pieces' largest vertex distances from
// their frames' origins, every S_k lies within delta = max_k (rho_A |yaw_h,k - yaw_h,a| + rho_L
// |yaw_l,k - yaw_l,a|) of S_a and S_a of S_k, so the hull lies within chain_error(S_a) + 2 delta
// of the union (0 when the yaws stay constant).
void add_swept_sums(const Footprint& fa, const Footprint& fl, const std::vector<Sample>& samples,
                    double tol, std::vector<ExactPolygon>* sums, bool merge_pieces = true) {
  // Constant yaws and several pieces: the sum of the bodies M = R F_A (+) (-R F_L) is the same
  // at every sample; it is formed once (an exact union of the piece sums), simplified outwards
  // within tol / 8 and cut into convex pieces again, which are far fewer than the pairs.
  const Sample* first_meeting = nullptr;
  bool constant = true;
  for (const Sample& s : samples) {
    if (!s.meets) continue;
    if (!first_meeting) first_meeting = &s;
    constant = constant && s.yaw_h == first_meeting->yaw_h && s.yaw_l == first_meeting->yaw_l;
  }
  if (!first_meeting) return;
  // No circles: the sum of the bodies M(t_k) = R F_A (+) (-R F_L) is formed once per run of
  // samples (an exact union of the piece sums, simplified outwards within tol / 8) and swept
  // along the run (add_swept_outline: exact for the sample gaps, 2 w for the run's deviation w
  // from a line). While the headings turn by up to delta = rho_A |dyaw_H| + rho_L |dyaw_L| (rho
  // the pieces' largest vertex distances from their frames' origins) over the run, every M(t_k)
  // lies within delta of M(t_a), so M(t_a) (+) [-delta, delta]^2 contains them all and lies
  // within (1 + sqrt 2) delta of each: the run grows while (1 + sqrt 2) delta + 2 w stays
  // within the budget.
  if (fa.radius == 0.0 && fl.radius == 0.0) {
    double rho_a = 0.0, rho_l = 0.0;
    for (const Ring& p : fa.pieces) rho_a = std::max(rho_a, max_norm(p));
    for (const Ring& q : fl.pieces) rho_l = std::max(rho_l, max_norm(q));
    const bool several = fa.pieces.size() * fl.pieces.size() > 1;
    const double simplify = several ? 0.125 * tol : 0.0;
    const double budget = tol - fa.error - fl.error - simplify;
    auto body_sum = [&](double yaw_h, double yaw_l, double delta) {
      if (!several) return union_of_pair_sums(fa, fl, yaw_h, yaw_l, delta);
      double used = 0.0;
      return internal::simplify_outward(union_of_pair_sums(fa, fl, yaw_h, yaw_l, delta), simplify, &used);
    };
    internal::Rings rings;
    bool formed = false;
    double formed_h = 0.0, formed_l = 0.0, formed_delta = 0.0;
    for (std::size_t a = 0; a < samples.size();) {
      if (!samples[a].meets) {
        ++a;
        continue;
      }
      const Sample& first = samples[a];
      std::size_t b = a;
      double delta = 0.0;
      // One convex pair: first the hull of a chain of copies (hull_chain), one polygon for many
      // samples where the outline is smooth and the steps short.
      if (!several) {
        Ring hull;
        const std::size_t last = hull_chain(fa.pieces.front(), fl.pieces.front(), Ring{}, 0.0, samples, a, budget, &hull);
        if (last > a) {
          if (hull.size() >= 3) sums->push_back(to_exact(hull));
          a = last + 1;
          continue;
        }
      }
      // Otherwise a run swept by add_swept_outline.
      double w = 0.0;
      while (b + 1 < samples.size() && b + 1 - a < 1024 && samples[b + 1].meets) {
        const Sample& next = samples[b + 1];
        const double d = std::max(delta, rho_a * angle_between(next.yaw_h, first.yaw_h) +
                                             rho_l * angle_between(next.yaw_l, first.yaw_l));
        const double next_w = chain_deviation(samples, a, b + 1);
        if ((1.0 + M_SQRT2) * d + 2.0 * next_w > budget) break;
        delta = d;
        w = next_w;
        ++b;
      }
      if (!formed || first.yaw_h != formed_h || first.yaw_l != formed_l || delta != formed_delta) {
        rings = body_sum(first.yaw_h, first.yaw_l, delta);
        formed = true;
        formed_h = first.yaw_h;
        formed_l = first.yaw_l;
        formed_delta = delta;
      }
      const double slack = budget - (1.0 + M_SQRT2) * delta - 2.0 * w;
      add_swept_outline(rings, samples, a, b, slack, sums);
      a = b + 1;
    }
    return;
  }
  if (merge_pieces && constant && fa.pieces.size() * fl.pieces.size() > 1) {
    const internal::Rings rings = union_of_pair_sums(fa, fl, first_meeting->yaw_h, first_meeting->yaw_l, 0.0);
    Footprint m;
    double used = 0.0;
    for (Ring& piece : internal::convex_pieces(internal::simplify_outward(rings, 0.125 * tol, &used))) {
      Ring r = convex_hull(piece);
      if (r.size() >= 3) m.pieces.push_back(std::move(r));
    }
    if (!m.pieces.empty()) {
      m.radius = fa.radius;
      m.error = fa.error + fl.error + used;
      Footprint point;
      point.radius = fl.radius;
      point.pieces = {Ring{Vec2::Zero()}};
      std::vector<Sample> turned = samples;
      for (Sample& s : turned) s.yaw_h = s.yaw_l = 0.0;
      add_swept_sums(m, point, turned, tol, sums, false);
      return;
    }
  }
  const double radius = fa.radius + fl.radius;
  double circle_error = 0.0;
  const Ring circle = radius > 0.0 ? circumscribed_polygon(radius, 0.5 * tol, &circle_error) : Ring{};
  const double chain_budget = tol - circle_error - fa.error - fl.error;
  const bool pure_circle = fa.radius > 0.0 && fl.radius > 0.0;
  for (const Ring& p : fa.pieces) {
    for (const Ring& q : fl.pieces) {
      for (std::size_t a = 0; a < samples.size();) {
        if (!samples[a].meets) {
          ++a;
          continue;
        }
        Ring hull;
        a = hull_chain(p, q, circle, pure_circle ? radius : 0.0, samples, a, chain_budget, &hull) + 1;
        if (hull.size() >= 3) sums->push_back(to_exact(hull));
      }
    }
  }
}

// A point strictly inside a polygon with holes: the middle of the widest inside stretch of a
// horizontal line through it that avoids the vertices.
std::optional<Vec2> interior_point(const AreaPolygon& p) {
  std::vector<const Ring*> rings{&p.outer};
  for (const Ring& h : p.holes) rings.push_back(&h);
  std::vector<double> ys;
  for (const Ring* r : rings) {
    for (const Vec2& v : *r) ys.push_back(v.y());
  }
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  if (ys.size() < 2) return std::nullopt;
  // Try the lines halfway between the neighbouring vertex heights with the widest gaps first.
  std::vector<std::size_t> order(ys.size() - 1);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return ys[a + 1] - ys[a] > ys[b + 1] - ys[b]; });
  double best_width = 0.0;
  Vec2 best = Vec2::Zero();
  for (std::size_t n = 0; n < std::min<std::size_t>(order.size(), 16); ++n) {
    const double y = 0.5 * (ys[order[n]] + ys[order[n] + 1]);
    std::vector<double> xs;
    for (const Ring* r : rings) {
      for (std::size_t i = 0; i < r->size(); ++i) {
        const Vec2& a = (*r)[i];
        const Vec2& b = (*r)[(i + 1) % r->size()];
        if ((a.y() < y) != (b.y() < y)) xs.push_back(a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
      }
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2) {
      if (xs[i + 1] - xs[i] > best_width) {
        best_width = xs[i + 1] - xs[i];
        best = Vec2(0.5 * (xs[i] + xs[i + 1]), y);
      }
    }
  }
  if (best_width <= 0.0) return std::nullopt;
  return best;
}

PassOrder pass_order(const std::vector<Sample>& s, const Vec2& delta) {
  double best = std::numeric_limits<double>::infinity();
  PassOrder out = PassOrder::Undecided;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const Vec2 dh = s[i + 1].ph - s[i].ph, dl = s[i + 1].pl - s[i].pl;
    const double nh = dh.norm(), nl = dl.norm();
    if (nh < 1e-12 || nl < 1e-12) continue;
    const Vec2 uh = dh / nh, ul = dl / nl;
    if (std::abs(cross(uh, ul)) < 0.05) continue;
    const Vec2 a = s[i].c, tau = s[i + 1].c - a;
    const double len2 = tau.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((delta - a).dot(tau) / len2, 0.0, 1.0) : 0.0;
    const double dist = (delta - (a + t * tau)).norm();
    if (dist >= best) continue;
    best = dist;
    const double side = cross(tau, delta - a) * cross(tau, uh + ul);
    out = side > 0.0 ? PassOrder::Low : side < 0.0 ? PassOrder::High : PassOrder::Undecided;
  }
  return out;
}

// A thin rectangle of half-width h along the ray from p in unit direction u, length len.
ExactPolygon strip(const Vec2& p, const Vec2& u, double len, double h) {
  const Vec2 n(-u.y(), u.x());
  return to_exact({p - h * n, p + len * u - h * n, p + len * u + h * n, p + h * n});
}

template <class F>
void for_each_edge(const std::vector<AreaPolygon>& polygons, F&& f) {
  for (const AreaPolygon& p : polygons) {
    auto ring = [&](const Ring& r) {
      for (std::size_t i = 0; i < r.size(); ++i) f(r[i], r[(i + 1) % r.size()]);
    };
    ring(p.outer);
    for (const Ring& h : p.holes) ring(h);
  }
}

}  // namespace

namespace internal {

std::vector<PolygonWithHoles> polygon_union(const std::vector<std::vector<Vec2>>& rings) {
  std::vector<ExactPolygon> polygons;
  polygons.reserve(rings.size());
  for (const Ring& r : rings) {
    ExactPolygon p = to_exact(r);
    if (p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
    polygons.push_back(std::move(p));
  }
  ExactSet set;
  set.join(polygons.begin(), polygons.end());
  std::vector<PolygonWithHoles> out;
  for (AreaPolygon& a : to_polygons(set)) out.push_back({std::move(a.outer), std::move(a.holes)});
  return out;
}

}  // namespace internal

const char* to_string(PassOrder order) {
  switch (order) {
    case PassOrder::High: return "high";
    case PassOrder::Low: return "low";
    case PassOrder::Undecided: break;
  }
  return "undecided";
}

double AreaPolygon::size() const { return holed_area(outer, holes); }

bool AreaPolygon::contains(const Vec2& p) const { return holed_contains(outer, holes, p); }

bool CollisionArea::contains(const Vec2& delta) const {
  return std::any_of(collision.begin(), collision.end(),
                     [&](const AreaPolygon& p) { return p.contains(delta); });
}

double CollisionArea::collision_size() const {
  double a = 0.0;
  for (const AreaPolygon& p : collision) a += p.size();
  return a;
}

double CollisionArea::free_size() const {
  double a = 0.0;
  for (const FreeArea& f : free) a += f.polygon.size();
  return a;
}

std::optional<double> CollisionArea::ray_exit(const Vec2& direction, double max_distance) const {
  if (!contains(Vec2::Zero())) return 0.0;
  // Crossings of the ray with every edge, in order; the first one past which the ray is free.
  std::vector<double> ts;
  for_each_edge(collision, [&](const Vec2& a, const Vec2& b) {
    const Vec2 e = b - a;
    const double den = cross(direction, e);
    if (std::abs(den) < 1e-300) return;
    const double t = cross(a, e) / den;       // along the ray
    const double u = cross(a, direction) / den;  // along the edge
    if (t >= 0.0 && u >= -1e-12 && u <= 1.0 + 1e-12) ts.push_back(t);
  });
  std::sort(ts.begin(), ts.end());
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (ts[i] > max_distance) break;
    const double next = i + 1 < ts.size() ? ts[i + 1] : ts[i] + 1.0;
    if (next - ts[i] < 1e-12) continue;
    if (!contains((0.5 * (ts[i] + next)) * direction)) return ts[i] + 1e-9;
  }
  return std::nullopt;
}

Vec2 CollisionArea::nearest_free() const {
  if (!contains(Vec2::Zero())) return Vec2::Zero();
  double best = std::numeric_limits<double>::infinity();
  Vec2 out = Vec2::Zero();
  for_each_edge(collision, [&](const Vec2& a, const Vec2& b) {
    const Vec2 e = b - a;
    const double l2 = e.squaredNorm();
    const double t = l2 > 0.0 ? std::clamp(-a.dot(e) / l2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + t * e;
    if (q.norm() < best) {
      best = q.norm();
      out = q;
    }
  });
  return best > 0.0 ? Vec2(out * (1.0 + 1e-9 / best)) : out;
}

std::size_t round_footprint_vertices(double radius, double area_tolerance) {
  return static_cast<std::size_t>(circumscribed_vertices(radius, 0.5 * area_tolerance));
}

double finest_area_tolerance(double radius) {
  // The largest n below the limit that the growth n -> n * 5 / 4 + 1 reaches, and its gap.
  int n = 8;
  while (n * 5 / 4 + 1 <= static_cast<int>(kMaxRoundVertices)) n = n * 5 / 4 + 1;
  return 2.0 * radius * (1.0 / std::cos(M_PI / n) - 1.0);
}

CollisionArea compute_collision_area(const Robot& high, const Robot& low, const TimeGrid& grid,
                                     const AreaOptions& options) {
  return compute_collision_area(high, low, {}, grid, options);
}

CollisionArea compute_collision_area(const Robot& high, const Robot& low,
                                     const std::vector<Obstacle>& obstacles, const TimeGrid& grid,
                                     const AreaOptions& options) {
  const double tol = options.area_tolerance;
  if (!std::isfinite(tol) || tol <= 0.0) {
    std::ostringstream os;
    os << "area_tolerance: expected a finite number > 0, got " << tol;
    throw InvalidInput(os.str());
  }
  {
    // A round footprint becomes a polygon within tol / 2: too fine a tolerance asks for millions
    // of vertices (3.9 GB for 0.6 m at 1e-12 m).
    const auto round_radius = [](const shapes::Body& b) {
      return is_round(b) ? b.radius_about_z() : 0.0;
    };
    const double rl = low.disc ? low.disc->radius : round_radius(low.body) + low.body.padding();
    double radius = rl + (high.disc ? high.disc->radius
                                    : round_radius(high.body) + high.body.padding());
    for (const Obstacle& o : obstacles) {
      radius = std::max(radius, rl + round_radius(o.body) + o.body.padding());
    }
    if (radius > 0.0 && round_footprint_vertices(radius, tol) > kMaxRoundVertices) {
      std::ostringstream os;
      os << "area_tolerance: " << tol << " m is too fine for round footprints of " << radius
         << " m summed radius: their polygon would need more than " << kMaxRoundVertices
         << " vertices; use at least " << finest_area_tolerance(radius) << " m";
      throw InvalidInput(os.str());
    }
  }
  if (options.window) {
    const auto& w = *options.window;
    if (!(w[0] < w[2]) || !(w[1] < w[3])) {
      std::ostringstream os;
      os << "window: expected xmin < xmax and ymin < ymax, got [" << w[0] << ", " << w[1] << ", "
         << w[2] << ", " << w[3] << "]";
      throw InvalidInput(os.str());
    }
  }
  CollisionArea out;
  out.tolerance = tol;

  // Sample the poses; keep the samples whose relative pose changed.
  const paths::Trajectory th = high.trajectory(), tl = low.trajectory();
  const shapes::Bounds bh = high.body.local_bounds(), bl = low.body.local_bounds();
  std::vector<Sample> samples;
  const double pair_padding = high.body.padding() + low.body.padding();
  double z_h = 0.0, z_l = 0.0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const double t = grid.time(k);
    const paths::Pose ph = th.pose(t), pl = tl.pose(t);
    if (k == 0) {
      z_h = ph.position.z();
      z_l = pl.position.z();
    } else if (ph.position.z() != z_h || pl.position.z() != z_l) {
      out.status = AreaStatus::NotPlanar;
      std::ostringstream os;
      os << "the pair is not planar: " << (ph.position.z() != z_h ? high.name : low.name)
         << " changes height (z) at t = " << t
         << " s; the translation plane's footprint model needs constant heights";
      out.reason = os.str();
      return out;
    }
    Sample s;
    s.ph = ph.position.head<2>();
    s.pl = pl.position.head<2>();
    s.c = s.ph - s.pl;
    s.yaw_h = ph.yaw;
    s.yaw_l = pl.yaw;
    // Heights meet within the pair's required clearance (conservative when they miss by less
    // than it: the area is then grown by all of it).
    s.meets = ph.position.z() + bh.min.z() - pair_padding <= pl.position.z() + bl.max.z() &&
              pl.position.z() + bl.min.z() <= ph.position.z() + bh.max.z() + pair_padding;
    if (!samples.empty()) {
      const Sample& b = samples.back();
      if (b.ph == s.ph && b.pl == s.pl && b.yaw_h == s.yaw_h && b.yaw_l == s.yaw_l) continue;
    }
    samples.push_back(s);
  }

  // The high robot's sums, then each static obstacle's: the low robot's path translated by delta
  // also collides where the low body meets an obstacle, A_o = F_O (+) (-F_L(t_k)) placed at
  // p_O - p_L(t_k) (one pose per distinct low pose; time-invariant while the low robot's heading
  // stays fixed), for the obstacles whose height range meets the low body's.
  // Mesh projections each use at most a sixteenth of the tolerance (outward simplification);
  // circles at most a half; the runs of samples the rest. The low robot's holes are filled where
  // no partner (the high robot, an obstacle it may meet) fits into them.
  const double budget = 0.0625 * tol;
  const double high_width = footprint_width(high), low_width = footprint_width(low);
  std::vector<const Obstacle*> met;
  double partner_width = high_width;
  for (const Obstacle& o : obstacles) {
    const Vec3 po = o.placement.translation();
    const shapes::Bounds bo = o.body.local_bounds();
    const double reach = o.body.padding() + low.body.padding();
    if (!(po.z() + bo.min.z() - reach <= z_l + bl.max.z() &&
          z_l + bl.min.z() <= po.z() + bo.max.z() + reach)) {
      continue;
    }
    met.push_back(&o);
    partner_width = std::min(partner_width, footprint_width(o.body));
  }
  const Footprint fl = footprint_of(low, options.footprint, partner_width, budget);
  std::vector<ExactPolygon> sums;
  {
    Footprint fh = footprint_of(high, options.footprint, low_width, budget), flh = fl;
    grow_by_padding(fh, flh, pair_padding);
    add_swept_sums(fh, flh, samples, tol, &sums);
  }
  for (const Obstacle* op : met) {
    const Obstacle& o = *op;
    const Vec3 po = o.placement.translation();
    const double yaw_o = std::atan2(o.placement.linear()(1, 0), o.placement.linear()(0, 0));
    std::vector<Sample> fixed;
    for (const Sample& s : samples) {
      if (!fixed.empty() && fixed.back().pl == s.pl && fixed.back().yaw_l == s.yaw_l) continue;
      Sample f;
      f.ph = po.head<2>();
      f.pl = s.pl;
      f.c = f.ph - f.pl;
      f.yaw_h = yaw_o;
      f.yaw_l = s.yaw_l;
      fixed.push_back(f);
    }
    Footprint fo = footprint_of(o.body, options.footprint, low_width, budget), flo = fl;
    grow_by_padding(fo, flo, o.body.padding() + low.body.padding());
    add_swept_sums(fo, flo, fixed, tol, &sums);
  }
  out.sums = sums.size();
  ExactSet area;
  area.join(sums.begin(), sums.end());
  out.collision = to_polygons(area);
  if (!options.free_areas) return out;

  // The window and the free areas.
  if (options.window) {
    out.window = *options.window;
  } else {
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    auto grow = [&](const Vec2& p) {
      x0 = std::min(x0, p.x());
      y0 = std::min(y0, p.y());
      x1 = std::max(x1, p.x());
      y1 = std::max(y1, p.y());
    };
    for (const AreaPolygon& p : out.collision) {
      for (const Vec2& v : p.outer) grow(v);
    }
    if (out.collision.empty()) {
      for (const Sample& s : samples) grow(s.c);
    }
    out.window = {x0 - 1.0, y0 - 1.0, x1 + 1.0, y1 + 1.0};
  }
  const auto& w = out.window;
  ExactSet free_set(to_exact({Vec2(w[0], w[1]), Vec2(w[2], w[1]), Vec2(w[2], w[3]), Vec2(w[0], w[3])}));
  free_set.difference(area);
  // Cut along the rays that extend the offset curve beyond its first and last points.
  const double reach = 2.0 * std::hypot(w[2] - w[0], w[3] - w[1]) +
                       (samples.empty() ? 0.0 : samples.front().c.norm() + samples.back().c.norm());
  std::vector<ExactPolygon> cuts;
  for (int end = 0; end < 2 && samples.size() >= 2; ++end) {
    const Vec2 tip = end == 0 ? samples.front().c : samples.back().c;
    for (std::size_t i = 1; i < samples.size(); ++i) {
      const Vec2 next = end == 0 ? samples[i].c : samples[samples.size() - 1 - i].c;
      const Vec2 d = tip - next;
      if (d.norm() > 1e-9) {
        cuts.push_back(strip(tip, d / d.norm(), reach, 1e-6));
        break;
      }
    }
  }
  if (!cuts.empty()) {
    ExactSet cut_set;
    cut_set.join(cuts.begin(), cuts.end());
    free_set.difference(cut_set);
  }
  for (AreaPolygon& p : to_polygons(free_set)) {
    FreeArea f;
    const std::optional<Vec2> inside = interior_point(p);
    if (inside) {
      f.sample = *inside;
      f.passes_first = pass_order(samples, *inside);
    }
    f.polygon = std::move(p);
    out.free.push_back(std::move(f));
  }
  return out;
}

}  // namespace collmap::analysis
