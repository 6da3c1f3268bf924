// SPDX-License-Identifier: MIT
#include "figures/plot_figures.hpp"

#include "figures/figure_kit.hpp"
#include "figures/svg_writer.hpp"

#include <collmap/core/plane_geometry.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace collmap::cli {

namespace {

const char* const kAreaColour = "#9A9A9A";      // the collision area A
const char* const kAreaEdge = "#4D4D4D";

double polygon_size(const ReportPolygon& p) {
  double a = std::abs(ring_area(p.outer));
  for (const auto& h : p.holes) a -= std::abs(ring_area(h));
  return a;
}

bool in_polygon(const ReportPolygon& poly, const Vec2& p) {
  if (!ring_contains(poly.outer, p)) return false;
  for (const auto& h : poly.holes) {
    if (ring_contains(h, p)) return false;
  }
  return true;
}

// Calls f(a, b) for every edge of every ring of poly.
template <typename F>
void for_each_edge(const ReportPolygon& poly, F f) {
  auto ring = [&f](const std::vector<Vec2>& r) {
    for (std::size_t i = 0; i < r.size(); ++i) f(r[i], r[(i + 1) % r.size()]);
  };
  ring(poly.outer);
  for (const auto& h : poly.holes) ring(h);
}

// True when the segment [a, b] meets the axis-aligned box [lo, hi] (Liang-Barsky clipping).
bool segment_meets_box(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    const double p0 = a[axis], dp = d[axis];
    if (std::abs(dp) < 1e-15) {
      if (p0 < lo[axis] || p0 > hi[axis]) return false;
      continue;
    }
    double ta = (lo[axis] - p0) / dp, tb = (hi[axis] - p0) / dp;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// A candidate centre of a label inside a polygon.
struct LabelSpot {
  Vec2 p;            // pixels
  bool fits;         // a box of the label's size centred at p lies inside the polygon
  double clearance;  // distance from p to the polygon's boundary, pixels
};

// Candidate centres on a grid over the pixel polygon px, for a label box of half size (hx, hy).
std::vector<LabelSpot> label_spots(const ReportPolygon& px, double hx, double hy) {
  Vec2 lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (const Vec2& p : px.outer) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::vector<LabelSpot> spots;
  constexpr int kSteps = 48;
  for (int i = 1; i < kSteps; ++i) {
    for (int j = 1; j < kSteps; ++j) {
      const Vec2 p(lo.x() + (hi.x() - lo.x()) * i / kSteps, lo.y() + (hi.y() - lo.y()) * j / kSteps);
      if (!in_polygon(px, p)) continue;
      double clearance = std::numeric_limits<double>::infinity();
      bool crosses = false;
      const Vec2 blo(p.x() - hx, p.y() - hy), bhi(p.x() + hx, p.y() + hy);
      for_each_edge(px, [&](const Vec2& a, const Vec2& b) {
        clearance = std::min(clearance, segment_distance(p, a, b));
        crosses = crosses || segment_meets_box(a, b, blo, bhi);
      });
      spots.push_back({p, !crosses, clearance});
    }
  }
  return spots;
}

// A polygon of the translation plane as pixels of the start-point plane (start + delta).
ReportPolygon polygon_px(const Frame& f, const ReportPolygon& p, const Vec2& start) {
  ReportPolygon out;
  for (const Vec2& v : p.outer) out.outer.push_back(f.px(v + start));
  for (const auto& h : p.holes) {
    out.holes.emplace_back();
    for (const Vec2& v : h) out.holes.back().push_back(f.px(v + start));
  }
  return out;
}

// Path data of polygons with holes (draw with fill-rule evenodd).
std::string polygons_path(const std::vector<ReportPolygon>& polys) {
  SvgPathData d;
  auto ring = [&d](const std::vector<Vec2>& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (i == 0) {
        d.move_to(r[i]);
      } else {
        d.line_to(r[i]);
      }
    }
    d.close();
  };
  for (const ReportPolygon& p : polys) {
    ring(p.outer);
    for (const auto& h : p.holes) ring(h);
  }
  return d.str();
}

}  // namespace

std::string areas_figure(const Report& report, std::size_t pair_index) {
  const ReportPair& pair = report.pairs.at(pair_index);
  if (!pair.areas || pair.areas->status != "computed") {
    throw std::invalid_argument("areas_figure: the pair has no computed areas");
  }
  const ReportAreas& areas = *pair.areas;
  const ReportRobot& high = report.robots[pair.high_index];
  const ReportRobot& low = report.robots[pair.low_index];
  const Vec2 start = low.path.front();

  // The kinds of non-collision area: B (the high robot passes first), C (the low one does), and,
  // rarely, areas whose order is undecided.
  struct Kind {
    std::string order, letter, label, colour, cls;
    double size = 0.0;
    bool any = false;
  };
  Kind kinds[3] = {
      {"high", "B", "B: " + high.name + " passes first", kHighColour, "area-B"},
      {"low", "C", "C: " + low.name + " passes first", kLowColour, "area-C"},
      {"undecided", "D", "D: free, order undecided", kOtherColour, "area-D"}};
  auto kind_of = [&kinds](const ReportFreeArea& a) -> Kind& {
    return a.passes_first == "high" ? kinds[0] : a.passes_first == "low" ? kinds[1] : kinds[2];
  };
  for (const ReportFreeArea& a : areas.free) {
    Kind& k = kind_of(a);
    k.any = true;
    k.size += polygon_size(a.polygon);
  }

  // The start points of the alternatives: cases 1-4 at their exact distances, and the optimal
  // translation.
  struct StartPoint {
    std::string label, legend, colour, marker, cls;
    Vec2 at;
  };
  std::vector<StartPoint> points;
  const Alternatives translated = translated_alternatives(pair);
  const std::vector<std::string>& missing = translated.missing;
  for (const Alternative& a : translated.shown) {
    if (a.which == 0) {
      points.push_back({a.label, "optimal, " + fmt(a.distance, 3) + " m", a.colour, "diamond",
                        "case-start optimal", start + a.offset});
    } else {
      points.push_back({a.label, a.name + ", " + fmt(a.distance, 3) + " m", a.colour, "circle",
                        "case-start case-" + a.label, start + a.offset});
    }
  }
  // The area the original start lies in (delta = 0).
  std::string start_in;
  for (const ReportPolygon& p : areas.collision) {
    if (in_polygon(p, Vec2::Zero())) start_in = "A";
  }
  for (const ReportFreeArea& a : areas.free) {
    if (start_in.empty() && in_polygon(a.polygon, Vec2::Zero())) start_in = kind_of(a).letter;
  }

  // Extent: the window of the areas, both paths and every start point.
  const std::array<double, 4>& win = areas.window;
  Range xr{win[0] + start.x(), win[2] + start.x()};
  Range yr{win[1] + start.y(), win[3] + start.y()};
  auto grow = [&](const Vec2& p) {
    xr.lo = std::min(xr.lo, p.x());
    xr.hi = std::max(xr.hi, p.x());
    yr.lo = std::min(yr.lo, p.y());
    yr.hi = std::max(yr.hi, p.y());
  };
  for (const ReportPolygon& p : areas.collision) {
    for (const Vec2& v : p.outer) grow(v + start);
  }
  for (const ReportRobot* r : {&high, &low}) {
    for (const Vec2& p : r->path) grow(p);
  }
  for (const StartPoint& p : points) grow(p.at);
  const double pad = 0.04 * std::max(xr.span(), yr.span()) + 0.05;
  xr = {xr.lo - pad, xr.hi + pad};
  yr = {yr.lo - pad, yr.hi + pad};
  double w = 0.0, h = 0.0;
  equal_scale(xr, yr, w, h);

  // Legend.
  std::vector<LegendEntry> legend;
  auto patch = [](const std::string& colour, double opacity, const std::string& stroke,
                  const std::string& label) {
    LegendEntry e;
    e.kind = KeyKind::Patch;
    e.colour = colour;
    e.fill_opacity = opacity;
    e.patch_stroke = stroke;
    e.width = 1.0;
    e.label = label;
    return e;
  };
  double collision_size = 0.0;
  for (const ReportPolygon& p : areas.collision) collision_size += polygon_size(p);
  legend.push_back(patch(kAreaColour, 1.0, kAreaEdge,
                         "A: collision area, " + fmt(collision_size, 2) + " m\u00b2"));
  for (const Kind& k : kinds) {
    if (k.any) legend.push_back(patch(k.colour, 0.16, "", k.label + ", " + fmt(k.size, 2) + " m\u00b2"));
  }
  {
    LegendEntry e = patch("none", 1.0, "#777777", "window: B and C computed inside");
    e.fill = "none";
    e.dash = "2 3";
    legend.push_back(e);
  }
  auto line_entry = [](const std::string& colour, const std::string& label) {
    LegendEntry e;
    e.kind = KeyKind::Line;
    e.colour = colour;
    e.label = label;
    e.width = 2.0;
    return e;
  };
  legend.push_back(line_entry(kHighColour, "path of " + high.name + " (high)"));
  legend.push_back(line_entry(kLowColour, "path of " + low.name + " (low), original"));
  {
    LegendEntry e;
    e.kind = KeyKind::Marker;
    e.marker = "circle";
    e.colour = kLowColour;
    e.fill = "none";
    e.label = "original start of " + low.name + (start_in.empty() ? "" : " (in " + start_in + ")");
    legend.push_back(e);
  }
  for (const StartPoint& p : points) {
    LegendEntry e;
    e.kind = KeyKind::Marker;
    e.marker = p.marker;
    e.colour = p.colour;
    e.label = "start of " + p.legend;
    legend.push_back(e);
  }
  auto note = [&legend](const std::string& label) {
    LegendEntry e;
    e.kind = KeyKind::Note;
    e.label = label;
    legend.push_back(e);
  };
  if (!pair.collides && points.empty()) note("no collision: no translation needed");
  for (const std::string& m : missing) note(m);
  if (!report.obstacles.empty()) {
    // The exact distances avoid the obstacles too; A does not include them.
    note("static obstacles are not part of A");
  }

  // Layout.
  const std::string title = "Collision and non-collision areas of " + low.name + "\u2019s start point";
  const std::string subtitle =
      low.name + "\u2019s path translated to start in A collides with " + high.name +
      "; started in B or C it does not (timing unchanged)";
  Figure fig = start_figure(w, h, xr, yr, legend, title, subtitle);
  const Frame& f = fig.f;
  SvgWriter& svg = fig.svg;
  draw_metric_axes(svg, f);
  LabelPlacer labels({f.left, f.top, f.right(), f.bottom()});

  svg.open("g", {{"class", "areas"}});
  // Non-collision areas, then A over them.
  std::vector<ReportPolygon> free_px, collision_px;
  for (const ReportFreeArea& a : areas.free) {
    const Kind& k = kind_of(a);
    free_px.push_back(polygon_px(f, a.polygon, start));
    svg.element("path", {{"class", "free-area " + k.cls}, {"d", polygons_path({free_px.back()})},
                         {"fill", k.colour}, {"fill-opacity", "0.16"}, {"fill-rule", "evenodd"},
                         {"stroke", "none"}});
  }
  for (const ReportPolygon& p : areas.collision) collision_px.push_back(polygon_px(f, p, start));
  if (!collision_px.empty()) {
    svg.element("path", {{"class", "collision-area"}, {"d", polygons_path(collision_px)},
                         {"fill", kAreaColour}, {"fill-rule", "evenodd"}, {"stroke", kAreaEdge},
                         {"stroke-width", "1.2"}, {"stroke-linejoin", "round"}});
  }
  {
    const Vec2 a = f.px(win[0] + start.x(), win[3] + start.y());
    const Vec2 b = f.px(win[2] + start.x(), win[1] + start.y());
    svg.element("rect", {{"class", "window"}, {"x", svg_number(a.x())}, {"y", svg_number(a.y())},
                         {"width", svg_number(b.x() - a.x())}, {"height", svg_number(b.y() - a.y())},
                         {"fill", "none"}, {"stroke", "#777777"}, {"stroke-width", "1"},
                         {"stroke-dasharray", "2 3"}});
  }
  svg.close();

  // Both paths, faintly, with their directions of travel.
  svg.open("g", {{"class", "workspace"}, {"opacity", "0.55"}});
  for (const ReportRobot* r : {&high, &low}) {
    const std::string colour = r == &high ? kHighColour : kLowColour;
    const std::vector<Vec2> pts = to_px(f, r->path);
    svg.element("polyline", {{"class", "path robot-" + r->name}, {"points", svg_points(pts)},
                             {"fill", "none"}, {"stroke", colour}, {"stroke-width", "2"},
                             {"stroke-linejoin", "round"}});
    const auto [mid, u] = point_and_direction(pts, 0.25);
    const Vec2 n(-u.y(), u.x());
    svg.element("polygon", {{"class", "direction"},
                            {"points", svg_points({mid + u * 8, mid - u * 5 + n * 5, mid - u * 5 - n * 5})},
                            {"fill", colour}});
    // Labels keep off the paths too.
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const double len = (pts[i] - pts[i - 1]).norm();
      const int steps = std::max(1, static_cast<int>(std::ceil(len / 6.0)));
      for (int k = 0; k <= steps; ++k) {
        labels.block_point(pts[i - 1] + (pts[i] - pts[i - 1]) * k / steps, 2.5);
      }
    }
    const Vec2 g = f.px(r->path.back());
    draw_marker(svg, "square", g, 4.0, colour, true, "goal robot-" + r->name);
    labels.block_point(g, 5);
  }
  svg.close();
  auto name_goals = [&] {
    for (const ReportRobot* r : {&high, &low}) {
      const std::string label = r->name + " goal";
      if (auto at = labels.place(f.px(r->path.back()), label, kLegendFont, 7)) {
        halo_text(svg, *at, label, r == &high ? kHighColour : kLowColour,
                  "label goal robot-" + r->name);
      }
    }
  };

  // The translations from the original start to the start points, and the markers.
  const Vec2 s0 = f.px(start);
  svg.open("g", {{"class", "start-points"}});
  for (const StartPoint& p : points) {
    const Vec2 q = f.px(p.at);
    svg.element("line", {{"class", "translation " + p.cls}, {"x1", svg_number(s0.x())},
                         {"y1", svg_number(s0.y())}, {"x2", svg_number(q.x())},
                         {"y2", svg_number(q.y())}, {"stroke", p.colour}, {"stroke-width", "1.5"},
                         {"stroke-dasharray", "4 3"}});
  }
  draw_marker(svg, "circle", s0, 6.0, kLowColour, false, "start original");
  labels.block_point(s0, 8);
  for (const StartPoint& p : points) {
    const Vec2 q = f.px(p.at);
    draw_marker(svg, p.marker, q, 5.0, p.colour, true, p.cls);
    labels.block_point(q, 6.5);
  }
  svg.close();

  // Labels: the start points first (they sit close together), then the areas' letters and names.
  svg.open("g", {{"class", "labels"}});
  if (auto at = labels.place(s0, "start", kLegendFont, 9)) {
    halo_text(svg, *at, "start", kLowColour, "label start-original");
  }
  for (const StartPoint& p : points) {
    if (auto at = labels.place(f.px(p.at), p.label, kLegendFont, 7)) {
      halo_text(svg, *at, p.label, p.colour, "label " + p.cls);
    }
  }
  // An area's label sits where its box fits inside the area, away from its edges and from the
  // other labels and markers: the full name where it fits (upright, else turned along a tall
  // area), the letter alone otherwise.
  constexpr double kAreaFont = 16.0;
  auto label_area = [&](const ReportPolygon& px, const std::string& full, const std::string& letter,
                        const std::string& colour, const std::string& cls) {
    struct Try {
      const std::string* text;
      bool turned;
    };
    for (const Try& t : {Try{&full, false}, Try{&full, true}, Try{&letter, false}}) {
      const double tw = estimated_text_width(*t.text, kAreaFont);
      const double asc = kAreaFont * 0.78, desc = kAreaFont * 0.24;
      double hx = tw / 2 + 3, hy = (asc + desc) / 2 + 2;
      if (t.turned) std::swap(hx, hy);
      std::vector<LabelSpot> spots = label_spots(px, hx, hy);
      const bool letter_only = t.text == &letter;
      // Best first: room for the label, then (to 4 px) the distance to the nearest edge, label or
      // marker, then the distance to the nearest label or marker.
      std::vector<std::pair<LabelSpot, double>> ranked;
      for (const LabelSpot& sp : spots) ranked.emplace_back(sp, labels.distance_to_taken(sp.p));
      std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
        if (a.first.fits != b.first.fits) return a.first.fits;
        const double ma = std::floor(std::min(a.first.clearance, a.second) / 4.0);
        const double mb = std::floor(std::min(b.first.clearance, b.second) / 4.0);
        if (ma != mb) return ma > mb;
        return a.second > b.second;
      });
      spots.clear();
      for (const auto& r : ranked) spots.push_back(r.first);
      for (const LabelSpot& sp : spots) {
        if (!sp.fits && !letter_only) break;  // no room for the name this way round
        const LabelPlacer::Box b{sp.p.x() - hx, sp.p.y() - hy, sp.p.x() + hx, sp.p.y() + hy};
        if (!labels.take_if_free(b)) continue;
        SvgAttributes a{{"fill", colour}, {"stroke", "#ffffff"}, {"stroke-width", "3.5"},
                        {"stroke-linejoin", "round"}, {"paint-order", "stroke"},
                        {"font-weight", "bold"}, {"class", "label " + cls}};
        if (t.turned) {
          a.emplace_back("transform", "rotate(-90 " + svg_number(sp.p.x()) + " " +
                                          svg_number(sp.p.y()) + ")");
        }
        svg.text(sp.p.x(), sp.p.y() + (asc - desc) / 2, *t.text, kAreaFont, "middle", a);
        return;
      }
    }
  };
  name_goals();
  for (std::size_t i = 0; i < areas.collision.size(); ++i) {
    label_area(collision_px[i], "A: collision", "A", kInk, "area-A");
  }
  for (std::size_t i = 0; i < areas.free.size(); ++i) {
    const Kind& k = kind_of(areas.free[i]);
    label_area(free_px[i], k.label, k.letter, k.colour, k.cls);
  }
  svg.close();

  draw_legend(svg, f.right() + 24, f.top, legend);
  return svg.finish();
}

}  // namespace collmap::cli
