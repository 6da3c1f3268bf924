// SPDX-License-Identifier: MIT
#include "figures/plot_figures.hpp"

#include "figures/figure_kit.hpp"
#include "figures/svg_writer.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace collmap::cli {

namespace {

// The first servo sample where the TLVSTC lies in the region: [t, s].
std::optional<std::array<double, 2>> first_collision(const ReportPair& p, double dt) {
  std::map<long long, const ReportRegionSample*> by_sample;
  for (const ReportRegionSample& s : p.region) by_sample[std::llround(s.t / dt)] = &s;
  for (const std::array<double, 2>& q : p.tlvstc) {
    const auto it = by_sample.find(std::llround(q[0] / dt));
    if (it == by_sample.end()) continue;
    for (const std::array<double, 2>& iv : it->second->intervals) {
      if (q[1] >= iv[0] && q[1] <= iv[1]) return q;
    }
  }
  return std::nullopt;
}

std::string polyline_points(const Frame& f, const std::vector<std::array<double, 2>>& curve) {
  std::vector<Vec2> pts;
  for (const std::array<double, 2>& q : curve) {
    const Vec2 p = f.px(q[0], q[1]);
    // Drop points that land on the previous pixel: the curve has one point per servo sample.
    if (!pts.empty() && (p - pts.back()).norm() < 0.35) continue;
    pts.push_back(p);
  }
  if (!curve.empty()) {
    const Vec2 last = f.px(curve.back()[0], curve.back()[1]);
    if ((last - pts.back()).norm() > 0.0) pts.push_back(last);
  }
  return svg_points(pts);
}

// The largest |s_a(t) - s_b(t)| over the points of curve a, s_b linear between its points and held
// beyond them; both curves are [t, s] with t rising.
double max_gap(const std::vector<std::array<double, 2>>& a,
               const std::vector<std::array<double, 2>>& b) {
  double gap = 0.0;
  for (const std::array<double, 2>& q : a) {
    const auto it = std::upper_bound(b.begin(), b.end(), q[0],
                                     [](double t, const std::array<double, 2>& p) { return t < p[0]; });
    double s = 0.0;
    if (it == b.begin()) {
      s = b.front()[1];
    } else if (it == b.end()) {
      s = b.back()[1];
    } else {
      const auto& p0 = *(it - 1);
      const auto& p1 = *it;
      s = p0[1] + (q[0] - p0[0]) / (p1[0] - p0[0]) * (p1[1] - p0[1]);
    }
    gap = std::max(gap, std::abs(q[1] - s));
  }
  return gap;
}

}  // namespace

std::string map_figure(const Report& report, std::size_t pair_index) {
  const ReportPair& pair = report.pairs.at(pair_index);
  const ReportRobot& high = report.robots[pair.high_index];
  const ReportRobot& low = report.robots[pair.low_index];
  const double dt = report.servo_period;

  // Curves.
  std::vector<std::array<double, 2>> delayed, speed;
  const bool show_delay = pair.collides && pair.minimal_delay && *pair.minimal_delay > 0.0 &&
                          !pair.tlvstc.empty();
  if (show_delay) {
    delayed.push_back({0.0, pair.tlvstc.front()[1]});
    for (const auto& q : pair.tlvstc) delayed.push_back({q[0] + *pair.minimal_delay, q[1]});
  }
  const bool show_speed = pair.collides && !pair.speed_profile.empty();
  if (show_speed) {
    for (const auto& q : pair.speed_profile) speed.push_back({q[0], q[1]});
  }
  const std::optional<std::array<double, 2>> hit = first_collision(pair, dt);

  // Ranges.
  double t_max = 0.0, s_max = low.length;
  using Curve = std::vector<std::array<double, 2>>;
  const Curve* const curves[3] = {&pair.tlvstc, &delayed, &speed};
  for (const Curve* curve : curves) {
    for (const auto& q : *curve) {
      t_max = std::max(t_max, q[0]);
      s_max = std::max(s_max, q[1]);
    }
  }
  for (const ReportRegionSample& s : pair.region) {
    t_max = std::max(t_max, s.t + dt);
    for (const auto& iv : s.intervals) s_max = std::max(s_max, iv[1]);
  }
  const Range xr = nice_range({0.0, std::max(t_max, dt)}, 10);
  const Range yr = nice_range({0.0, std::max(s_max, 1e-3)}, 6);
  const double w = 640, h = 400;

  // Legend.
  std::vector<LegendEntry> legend;
  {
    LegendEntry e;
    e.kind = KeyKind::Patch;
    e.colour = kRegionColour;
    e.label = "collision region";
    legend.push_back(e);
  }
  if (pair.box) {
    LegendEntry e;
    e.kind = KeyKind::Patch;
    e.colour = kInk;
    e.fill = "none";
    e.patch_stroke = kInk;
    e.width = 1.5;
    e.dash = "6 4";
    e.label = "collision box: t " + fmt(pair.box->t_start, 2) + "\u2013" + fmt(pair.box->t_end, 2) +
              " s, s " + fmt(pair.box->s_min, 2) + "\u2013" + fmt(pair.box->s_max, 2) + " m";
    legend.push_back(e);
  }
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
  legend.push_back(line_entry(kLowColour, "TLVSTC of " + low.name + " (original)", "", 2.5));
  if (show_delay) {
    legend.push_back(line_entry(kDelayColour,
                                "time delay " + fmt(*pair.minimal_delay, 2) + " s (arrival " +
                                    fmt(pair.delay_arrival_time.value_or(0.0), 2) + " s)",
                                "8 4", 3.0));
  } else if (pair.collides && !pair.minimal_delay) {
    LegendEntry e;
    e.kind = KeyKind::Note;
    e.label = "time delay: none found";
    legend.push_back(e);
  }
  if (show_speed) {
    // Say so when the two curves cannot be told apart (within a pixel): the servo-optimal speed
    // reduction is often the minimally delayed timing.
    bool same_as_delay = show_delay;
    if (show_delay) {
      same_as_delay = max_gap(speed, delayed) < yr.span() / h;
    }
    legend.push_back(line_entry(kSpeedColour,
                                "speed reduction (arrival " +
                                    fmt(pair.speed_arrival_time.value_or(speed.back()[0]), 2) + " s)" +
                                    (same_as_delay ? ", on the delayed curve" : ""),
                                "", 3.0));
  } else if (pair.collides) {
    LegendEntry e;
    e.kind = KeyKind::Note;
    e.label = "speed reduction: none found";
    legend.push_back(e);
  }
  if (hit) {
    LegendEntry e;
    e.kind = KeyKind::Marker;
    e.marker = "circle";
    e.colour = kInk;
    e.fill = "none";
    e.label = "first collision, t = " + fmt((*hit)[0], 2) + " s";
    legend.push_back(e);
  }

  const std::string title = "Collision map of " + low.name + " (low) against " + high.name + " (high)";
  const std::string subtitle =
      pair.collides ? "the TLVSTC meets the collision region: the robots collide"
      : pair.region.empty() ? "empty collision region: the paths never come close"
                            : "the TLVSTC misses the collision region: no collision";
  Figure fig = start_figure(w, h, xr, yr, legend, title, subtitle);
  const Frame& f = fig.f;
  SvgWriter& svg = fig.svg;
  draw_axes(svg, f, "servo time t (s)", "traveled length s (m)", 10, 6);
  svg.open("g", {{"class", "map"}});

  // Region: the report's outline, one path with a subpath per ring (holes by the even-odd
  // rule). Its stroke, one pixel in the fill colour, keeps the parts where the robots only touch
  // visible: segments (2 vertices) and points (1 vertex, a square cap) as well as slivers.
  SvgPathData region;
  const auto ring = [&](const std::vector<Vec2>& points, bool closed) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec2 p = f.px(points[i].x(), points[i].y());
      if (i == 0) {
        region.move_to(p);
      } else {
        region.line_to(p);
      }
    }
    if (points.size() == 1) region.line_to(f.px(points[0].x(), points[0].y()));
    if (closed) region.close();
  };
  for (const ReportPolygon& polygon : pair.region_polygons) {
    const bool closed = polygon.outer.size() >= 3;
    ring(polygon.outer, closed);
    for (const std::vector<Vec2>& hole : polygon.holes) ring(hole, true);
  }
  if (!region.empty()) {
    svg.element("path", {{"class", "region"}, {"d", region.str()}, {"fill", kRegionColour},
                         {"fill-rule", "evenodd"}, {"stroke", kRegionColour},
                         {"stroke-width", "1"}, {"stroke-linecap", "square"},
                         {"stroke-linejoin", "round"}});
  }
  if (pair.box) {
    const Vec2 a = f.px(pair.box->t_start, pair.box->s_max);
    const Vec2 b = f.px(pair.box->t_end, pair.box->s_min);
    svg.element("rect", {{"class", "box"}, {"x", svg_number(a.x())}, {"y", svg_number(a.y())},
                         {"width", svg_number(std::max(b.x() - a.x(), 1.0))},
                         {"height", svg_number(std::max(b.y() - a.y(), 1.0))}, {"fill", "none"},
                         {"stroke", kInk}, {"stroke-width", "1.5"}, {"stroke-dasharray", "6 4"}});
  }
  if (show_speed) {
    svg.element("polyline", {{"class", "tlvstc-speed-reduction"}, {"points", polyline_points(f, speed)},
                             {"fill", "none"}, {"stroke", kSpeedColour}, {"stroke-width", "3"},
                             {"stroke-linejoin", "round"}});
  }
  if (show_delay) {
    svg.element("polyline", {{"class", "tlvstc-delayed"}, {"points", polyline_points(f, delayed)},
                             {"fill", "none"}, {"stroke", kDelayColour}, {"stroke-width", "3"},
                             {"stroke-dasharray", "8 4"}, {"stroke-linejoin", "round"}});
  }
  if (!pair.tlvstc.empty()) {
    svg.element("polyline", {{"class", "tlvstc"}, {"points", polyline_points(f, pair.tlvstc)},
                             {"fill", "none"}, {"stroke", kLowColour}, {"stroke-width", "2.5"},
                             {"stroke-linejoin", "round"}});
  }
  if (hit) {
    const Vec2 c = f.px((*hit)[0], (*hit)[1]);
    svg.element("circle", {{"class", "collision"}, {"cx", svg_number(c.x())},
                           {"cy", svg_number(c.y())}, {"r", "6"}, {"fill", "none"},
                           {"stroke", kInk}, {"stroke-width", "2"}});
  }
  svg.close();
  draw_legend(svg, f.right() + 24, f.top, legend);
  return svg.finish();
}

}  // namespace collmap::cli
