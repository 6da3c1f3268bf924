// SPDX-License-Identifier: MIT
#include "figures/plot_figures.hpp"

#include "figures/figure_kit.hpp"
#include "figures/svg_writer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace collmap::cli {

std::string study_figure(const Study& study) {
  const char* const markers[4] = {"circle", "square", "triangle", "diamond"};
  double fmin = std::numeric_limits<double>::infinity(), fmax = -fmin, dmax = 0.0;
  for (const StudyRow& r : study.rows) {
    fmin = std::min(fmin, r.factor);
    fmax = std::max(fmax, r.factor);
    for (std::size_t i = 0; i < 4; ++i) {
      dmax = std::max(dmax, r.paper[i]);
      if (r.exact[i]) dmax = std::max(dmax, *r.exact[i]);
    }
  }
  const double fpad = fmax > fmin ? 0.06 * (fmax - fmin) : 0.25;
  const Range xr{fmin - fpad, fmax + fpad};
  const Range yr = nice_range({0.0, std::max(dmax * 1.05, 0.1)}, 6);
  const double w = 600, h = 380;

  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < 4; ++i) {
    LegendEntry e;
    e.kind = KeyKind::Line;
    e.colour = kCaseColours[i];
    e.marker = markers[i];
    e.label = "case " + std::to_string(i + 1) + " (" + kCaseNames[i] + ")";
    legend.push_back(e);
  }
  {
    LegendEntry e;
    e.kind = KeyKind::Line;
    e.colour = kInk;
    e.width = 2.0;
    e.label = "exact distance (solid)";
    legend.push_back(e);
    e.dash = "7 4";
    e.label = "paper distance (dashed)";
    legend.push_back(e);
  }
  bool any_free = false;
  for (const StudyRow& r : study.rows) any_free = any_free || !r.collides;
  if (any_free) {
    LegendEntry e;
    e.kind = KeyKind::Patch;
    e.colour = "#EDEDED";
    e.label = "no collision at this f";
    legend.push_back(e);
  }

  const std::string title = "Velocity study: " + study.high + " (high) at speed \u00d7 f";
  const std::string subtitle = "translation distances of " + study.low +
                               " (low), four cases; the paper predicts: faster " + study.high +
                               " \u2192 cases 2/4 need less, slower \u2192 cases 1/3";
  Figure fig = start_figure(w, h, xr, yr, legend, title, subtitle);
  const Frame& f = fig.f;
  SvgWriter& svg = fig.svg;
  // Bands for the factors without a collision, under the grid lines' ink.
  std::vector<StudyRow> rows = study.rows;
  std::stable_sort(rows.begin(), rows.end(),
                   [](const StudyRow& a, const StudyRow& b) { return a.factor < b.factor; });
  svg.open("g", {{"class", "no-collision"}});
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].collides) continue;
    const double lo = i == 0 ? xr.lo : (rows[i - 1].factor + rows[i].factor) / 2;
    const double hi = i + 1 == rows.size() ? xr.hi : (rows[i].factor + rows[i + 1].factor) / 2;
    const Vec2 a = f.px(lo, yr.hi), b = f.px(hi, yr.lo);
    svg.element("rect", {{"x", svg_number(a.x())}, {"y", svg_number(a.y())},
                         {"width", svg_number(b.x() - a.x())}, {"height", svg_number(b.y() - a.y())},
                         {"fill", "#EDEDED"}});
  }
  svg.close();
  draw_axes(svg, f, "speed factor f of " + study.high, "translation distance (m)", 8, 6);

  svg.open("g", {{"class", "study"}});
  for (int paper = 1; paper >= 0; --paper) {
    for (std::size_t c = 0; c < 4; ++c) {
      const std::string cls = std::string(paper ? "paper" : "exact") + " case-" + std::to_string(c + 1);
      // Runs of rows with a value; a missing exact distance breaks the line.
      std::vector<std::vector<Vec2>> runs(1);
      for (const StudyRow& r : rows) {
        const std::optional<double> d = paper ? std::optional<double>(r.paper[c]) : r.exact[c];
        if (!d) {
          if (!runs.back().empty()) runs.emplace_back();
          continue;
        }
        runs.back().push_back(f.px(r.factor, *d));
      }
      for (const std::vector<Vec2>& run : runs) {
        if (run.size() >= 2) {
          SvgAttributes a{{"class", cls}, {"points", svg_points(run)}, {"fill", "none"},
                          {"stroke", kCaseColours[c]}, {"stroke-width", "2.5"},
                          {"stroke-linejoin", "round"}};
          if (paper) a.emplace_back("stroke-dasharray", "7 4");
          svg.element("polyline", a);
        }
        for (const Vec2& p : run) draw_marker(svg, markers[c], p, 4.5, kCaseColours[c], !paper, cls);
      }
    }
  }
  svg.close();
  draw_legend(svg, f.right() + 24, f.top, legend);
  return svg.finish();
}

}  // namespace collmap::cli
