// SPDX-License-Identifier: MIT
#include "figures/plot_figures.hpp"

#include "figures/figure_kit.hpp"
#include "figures/svg_writer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace collmap::cli {

namespace {

// The robot's outline (or the one given, in its frame) at its pose at time t.
std::vector<Vec2> placed_footprint(const ReportRobot& r, double t,
                                   const std::vector<Vec2>* outline = nullptr) {
  const std::array<double, 3> q = pose_at(r.trajectory, t);
  const double c = std::cos(q[2]), s = std::sin(q[2]);
  std::vector<Vec2> out;
  for (const Vec2& f : outline ? *outline : r.footprint) {
    out.emplace_back(q[0] + c * f.x() - s * f.y(), q[1] + s * f.x() + c * f.y());
  }
  return out;
}

std::vector<Vec2> shifted(const std::vector<Vec2>& pts, const Vec2& by) {
  std::vector<Vec2> out;
  for (const Vec2& p : pts) out.push_back(p + by);
  return out;
}

}  // namespace

std::string paths_figure(const Report& report, std::size_t pair_index) {
  const ReportPair& pair = report.pairs.at(pair_index);
  const ReportRobot& high = report.robots[pair.high_index];
  const ReportRobot& low = report.robots[pair.low_index];

  // The alternatives of the low robot's path that are drawn.
  struct Drawn {
    std::string label, legend, colour, dash, cls;
    Vec2 offset;
  };
  std::vector<Drawn> alternatives;
  const Alternatives translated = translated_alternatives(pair);
  const std::vector<std::string>& missing = translated.missing;
  for (const Alternative& a : translated.shown) {
    if (a.which == 0) {
      alternatives.push_back({a.label,
                              "optimal (" + fmt(a.offset.x(), 3) + ", " + fmt(a.offset.y(), 3) +
                                  ") m, " + fmt(a.distance, 3) + " m",
                              a.colour, "2 4", "translation optimal", a.offset});
    } else {
      alternatives.push_back({a.label, a.name + ", " + fmt(a.distance, 3) + " m", a.colour, "9 5",
                              "translation case-" + a.label, a.offset});
    }
  }

  // Outline times.
  std::vector<double> times;
  if (pair.box) {
    times = {pair.box->t_start, pair.box->t_end};
  } else {
    times = {0.0};
  }

  // Extent of everything drawn, in metres.
  Range xr{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  Range yr = xr;
  auto grow = [&](const Vec2& p) {
    xr.lo = std::min(xr.lo, p.x());
    xr.hi = std::max(xr.hi, p.x());
    yr.lo = std::min(yr.lo, p.y());
    yr.hi = std::max(yr.hi, p.y());
  };
  double reach = 0.0;  // largest footprint radius
  for (const ReportRobot& r : report.robots) {
    for (const Vec2& p : r.path) grow(p);
    for (const Vec2& f : r.footprint) reach = std::max(reach, f.norm());
  }
  for (const Drawn& a : alternatives) {
    for (const Vec2& p : low.path) grow(p + a.offset);
  }
  for (const ReportObstacle& o : report.obstacles) {
    for (const Vec2& p : o.footprint) grow(p);
  }
  for (const ReportRobot* r : {&high, &low}) {
    for (double t : times) {
      for (const Vec2& p : placed_footprint(*r, t)) grow(p);
    }
  }
  const double pad = std::max(reach, 0.04 * std::max(xr.span(), yr.span())) + 0.05;
  xr = {xr.lo - pad, xr.hi + pad};
  yr = {yr.lo - pad, yr.hi + pad};

  double w = 0.0, h = 0.0;
  equal_scale(xr, yr, w, h);

  // Legend entries.
  std::vector<LegendEntry> legend;
  auto line_entry = [](const std::string& colour, const std::string& label, const std::string& dash,
                       double width) {
    LegendEntry e;
    e.kind = KeyKind::Line;
    e.colour = colour;
    e.label = label;
    e.dash = dash;
    e.width = width;
    return e;
  };
  legend.push_back(line_entry(kHighColour, high.name + " (high priority)", "", 3.0));
  legend.push_back(line_entry(kLowColour, low.name + " (low priority)", "", 3.0));
  bool others = false;
  for (std::size_t i = 0; i < report.robots.size(); ++i) {
    others = others || (i != pair.high_index && i != pair.low_index);
  }
  if (others) legend.push_back(line_entry(kOtherColour, "other robots", "", 2.0));
  {
    LegendEntry s;
    s.kind = KeyKind::Marker;
    s.marker = "circle";
    s.colour = kInk;
    s.fill = "none";
    s.label = "start";
    legend.push_back(s);
    LegendEntry g = s;
    g.marker = "square";
    g.fill = "";
    g.label = "goal";
    legend.push_back(g);
  }
  const char* const time_dash[2] = {"", "5 3"};
  for (std::size_t i = 0; i < times.size(); ++i) {
    LegendEntry e;
    e.kind = KeyKind::Patch;
    e.colour = kInk;
    e.fill = "#888888";
    e.fill_opacity = 0.2;
    e.patch_stroke = kInk;
    e.width = 1.5;
    e.dash = time_dash[i];
    const std::string which = !pair.box ? "at t = " : (i == 0 ? "at t_start = " : "at t_end = ");
    e.label = "robots " + which + fmt(times[i], 2) + " s";
    legend.push_back(e);
  }
  for (const Drawn& a : alternatives) {
    legend.push_back(line_entry(a.colour, low.name + " " + a.legend, a.dash, 2.5));
  }
  auto note = [](const std::string& label) {
    LegendEntry e;
    e.kind = KeyKind::Note;
    e.label = label;
    return e;
  };
  if (!pair.collides && alternatives.empty()) legend.push_back(note("no collision: no translation needed"));
  for (const std::string& m : missing) legend.push_back(note(low.name + " " + m));
  if (!report.obstacles.empty()) {
    LegendEntry e;
    e.kind = KeyKind::Patch;
    e.colour = "#BBBBBB";
    e.patch_stroke = "#555555";
    e.width = 1.0;
    e.label = "obstacle";
    legend.push_back(e);
  }

  // Layout.
  const std::string title = "Paths of " + high.name + " (high) and " + low.name + " (low)";
  const std::string subtitle =
      pair.collides ? low.name + "\u2019s path translated so that it does not collide: cases 1\u20134 "
                                  "at their exact distances, and the optimal translation"
                    : "the original paths do not collide";
  Figure fig = start_figure(w, h, xr, yr, legend, title, subtitle);
  const Frame& f = fig.f;
  SvgWriter& svg = fig.svg;
  draw_metric_axes(svg, f);

  LabelPlacer labels({f.left, f.top, f.right(), f.bottom()});

  svg.open("g", {{"class", "workspace"}});
  for (const ReportObstacle& o : report.obstacles) {
    svg.element("polygon", {{"class", "obstacle"}, {"points", svg_points(to_px(f, o.footprint))},
                            {"fill", "#BBBBBB"}, {"stroke", "#555555"}, {"stroke-width", "1"}});
    if (o.padding > 0.0) {
      svg.element("polygon", {{"class", "padding"},
                              {"points", svg_points(to_px(f, padded_outline(o.footprint, o.padding)))},
                              {"fill", "none"}, {"stroke", "#555555"}, {"stroke-width", "1"},
                              {"stroke-dasharray", "3 3"}});
    }
  }
  // Translated alternatives under the originals.
  for (const Drawn& a : alternatives) {
    const std::vector<Vec2> pts = to_px(f, shifted(low.path, a.offset));
    svg.element("polyline", {{"class", a.cls}, {"points", svg_points(pts)}, {"fill", "none"},
                             {"stroke", a.colour}, {"stroke-width", "2.5"},
                             {"stroke-dasharray", a.dash}, {"stroke-linecap", "round"}});
  }
  // Original paths.
  for (std::size_t i = 0; i < report.robots.size(); ++i) {
    const ReportRobot& r = report.robots[i];
    const bool in_pair = i == pair.high_index || i == pair.low_index;
    const std::string colour = i == pair.high_index ? kHighColour
                               : i == pair.low_index ? kLowColour
                                                     : kOtherColour;
    svg.element("polyline", {{"class", "path robot-" + r.name}, {"points", svg_points(to_px(f, r.path))},
                             {"fill", "none"}, {"stroke", colour},
                             {"stroke-width", in_pair ? "3" : "2"}, {"stroke-linejoin", "round"}});
    // Direction of travel, a quarter of the way along (paths often cross at half way).
    const auto [mid, u] = point_and_direction(to_px(f, r.path), 0.25);
    const Vec2 n(-u.y(), u.x());
    svg.element("polygon", {{"class", "direction"},
                            {"points", svg_points({mid + u * 9, mid - u * 6 + n * 6, mid - u * 6 - n * 6})},
                            {"fill", colour}});
  }
  // Robot outlines.
  for (std::size_t k = 0; k < times.size(); ++k) {
    for (const ReportRobot* r : {&high, &low}) {
      if (r->footprint.size() < 3) continue;
      const std::string colour = r == &high ? kHighColour : kLowColour;
      SvgAttributes a{{"class", "outline robot-" + r->name},
                      {"points", svg_points(to_px(f, placed_footprint(*r, times[k])))},
                      {"fill", colour}, {"fill-opacity", "0.2"}, {"stroke", colour},
                      {"stroke-width", "1.5"}};
      if (*time_dash[k]) a.emplace_back("stroke-dasharray", time_dash[k]);
      svg.element("polygon", a);
      if (r->padding > 0.0) {
        // The padded outline the answers keep clear, dashed.
        const std::vector<Vec2> grown = padded_outline(r->footprint, r->padding);
        svg.element("polygon", {{"class", "padding robot-" + r->name},
                                {"points", svg_points(to_px(f, placed_footprint(*r, times[k], &grown)))},
                                {"fill", "none"}, {"stroke", colour}, {"stroke-width", "1"},
                                {"stroke-dasharray", "3 3"}});
      }
    }
  }
  // Start and goal markers; the alternatives' too.
  for (const Drawn& a : alternatives) {
    const Vec2 s = f.px(low.path.front() + a.offset), g = f.px(low.path.back() + a.offset);
    draw_marker(svg, "circle", s, 4.5, a.colour, false, "start " + a.cls);
    draw_marker(svg, "square", g, 4.5, a.colour, true, "goal " + a.cls);
    labels.block_point(s, 6);
    labels.block_point(g, 6);
  }
  for (std::size_t i = 0; i < report.robots.size(); ++i) {
    const ReportRobot& r = report.robots[i];
    const std::string colour = i == pair.high_index ? kHighColour
                               : i == pair.low_index ? kLowColour
                                                     : kOtherColour;
    const Vec2 s = f.px(r.path.front()), g = f.px(r.path.back());
    draw_marker(svg, "circle", s, 5.5, colour, false, "start robot-" + r.name);
    draw_marker(svg, "square", g, 5.5, colour, true, "goal robot-" + r.name);
    labels.block_point(s, 7);
    labels.block_point(g, 7);
  }
  svg.close();

  // Labels: robot names at their starts, then the alternatives' labels at their starts.
  svg.open("g", {{"class", "labels"}});
  for (std::size_t i = 0; i < report.robots.size(); ++i) {
    const ReportRobot& r = report.robots[i];
    const std::string colour = i == pair.high_index ? kHighColour
                               : i == pair.low_index ? kLowColour
                                                     : kOtherColour;
    if (auto at = labels.place(f.px(r.path.front()), r.name, kLegendFont, 9)) {
      halo_text(svg, *at, r.name, colour, "label robot-" + r.name);
    }
  }
  for (const Drawn& a : alternatives) {
    if (auto at = labels.place(f.px(low.path.front() + a.offset), a.label, kLegendFont, 7)) {
      halo_text(svg, *at, a.label, a.colour, "label " + a.cls);
    }
  }
  for (const ReportObstacle& o : report.obstacles) {
    if (o.footprint.empty()) continue;
    Vec2 c = Vec2::Zero();
    for (const Vec2& p : o.footprint) c += p;
    c /= static_cast<double>(o.footprint.size());
    if (auto at = labels.place(f.px(c), o.name, kLegendFont, 0.1)) {
      halo_text(svg, *at, o.name, "#333333", "label obstacle");
    }
  }
  svg.close();

  draw_legend(svg, f.right() + 24, f.top, legend);
  return svg.finish();
}

}  // namespace collmap::cli
