// SPDX-License-Identifier: MIT
#include "figures/figure_kit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace collmap::cli {
namespace {

const char* const kGrid = "#E4E4E4";

constexpr double kTickFont = 13.0;
constexpr double kLabelFont = 14.0;
constexpr double kTitleFont = 17.0;
constexpr double kSubtitleFont = 13.0;

constexpr double kLegendKey = 34.0;
constexpr double kLegendRow = 21.0;
constexpr double kLegendPad = 10.0;

double legend_width(const std::vector<LegendEntry>& entries) {
  double w = 0.0;
  for (const LegendEntry& e : entries) w = std::max(w, estimated_text_width(e.label, kLegendFont));
  return kLegendPad * 2 + kLegendKey + 8 + w;
}

double legend_height(const std::vector<LegendEntry>& entries) {
  return kLegendPad * 2 + kLegendRow * static_cast<double>(entries.size()) - 4;
}

// Width and height of a figure: the plot, the legend to its right, and the title line.
std::pair<double, double> figure_size(double left, double top, double w, double h, double lw,
                                      const std::vector<LegendEntry>& legend,
                                      const std::string& title, const std::string& subtitle) {
  const double width = std::max(left + w + 24 + lw + 20,
                                left + std::max(estimated_text_width(title, kTitleFont),
                                                estimated_text_width(subtitle, kSubtitleFont)) +
                                    20);
  const double height = std::max(top + h + 60, top + legend_height(legend) + 20);
  return {width, height};
}

void draw_title(SvgWriter& svg, double x, double y, const std::string& title,
                const std::string& subtitle) {
  svg.text(x, y, title, kTitleFont, "start",
           {{"font-weight", "bold"}, {"fill", kInk}, {"class", "title"}});
  if (!subtitle.empty()) {
    svg.text(x, y + 20, subtitle, kSubtitleFont, "start", {{"fill", "#555555"}, {"class", "subtitle"}});
  }
}

}  // namespace

std::string fmt(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {
    bool zero = true;
    for (char c : s) zero = zero && (c == '-' || c == '0' || c == '.');
    if (zero) s = s.substr(1);
  }
  // A typographic minus reads better than a hyphen.
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

std::vector<double> nice_ticks(const Range& r, int target, double* step_out) {
  const double raw = r.span() / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  std::vector<double> out;
  for (double v = std::ceil(r.lo / step - 1e-9) * step; v <= r.hi + step * 1e-9; v += step) {
    out.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  }
  if (step_out) *step_out = step;
  return out;
}

int tick_decimals(double step) {
  int d = 0;
  while (d < 6 && std::abs(step * std::pow(10.0, d) - std::round(step * std::pow(10.0, d))) > 1e-6) {
    ++d;
  }
  return d;
}

Range nice_range(Range r, int target) {
  if (!(r.span() > 0.0)) r = {r.lo - 0.5, r.hi + 0.5};
  double step = 0.0;
  nice_ticks(r, target, &step);
  return {std::floor(r.lo / step + 1e-9) * step, std::ceil(r.hi / step - 1e-9) * step};
}

void draw_axes(SvgWriter& svg, const Frame& f, const std::string& xlabel,
               const std::string& ylabel, int xticks, int yticks) {
  double xstep = 0.0, ystep = 0.0;
  const std::vector<double> xs = nice_ticks(f.x, xticks, &xstep);
  const std::vector<double> ys = nice_ticks(f.y, yticks, &ystep);
  svg.open("g", {{"class", "axes"}});
  svg.open("g", {{"class", "grid"}, {"stroke", kGrid}, {"stroke-width", "1"}});
  for (double v : xs) {
    const double x = f.px(v, f.y.lo).x();
    svg.element("line", {{"x1", svg_number(x)}, {"y1", svg_number(f.top)}, {"x2", svg_number(x)},
                         {"y2", svg_number(f.bottom())}});
  }
  for (double v : ys) {
    const double y = f.px(f.x.lo, v).y();
    svg.element("line", {{"x1", svg_number(f.left)}, {"y1", svg_number(y)},
                         {"x2", svg_number(f.right())}, {"y2", svg_number(y)}});
  }
  svg.close();
  svg.element("rect", {{"x", svg_number(f.left)}, {"y", svg_number(f.top)},
                       {"width", svg_number(f.width)}, {"height", svg_number(f.height)},
                       {"fill", "none"}, {"stroke", kInk}, {"stroke-width", "1"}});
  svg.open("g", {{"class", "ticks"}, {"fill", kInk}, {"stroke", kInk}});
  const int xd = tick_decimals(xstep), yd = tick_decimals(ystep);
  for (double v : xs) {
    const double x = f.px(v, f.y.lo).x();
    svg.element("line", {{"x1", svg_number(x)}, {"y1", svg_number(f.bottom())},
                         {"x2", svg_number(x)}, {"y2", svg_number(f.bottom() + 5)}});
    svg.text(x, f.bottom() + 20, fmt(v, xd), kTickFont, "middle", {{"stroke", "none"}});
  }
  for (double v : ys) {
    const double y = f.px(f.x.lo, v).y();
    svg.element("line", {{"x1", svg_number(f.left - 5)}, {"y1", svg_number(y)},
                         {"x2", svg_number(f.left)}, {"y2", svg_number(y)}});
    svg.text(f.left - 9, y + 4.5, fmt(v, yd), kTickFont, "end", {{"stroke", "none"}});
  }
  svg.close();
  // Axis labels: below the x tick labels, left of the widest y tick label.
  double ywidest = 0.0;
  for (double v : ys) ywidest = std::max(ywidest, estimated_text_width(fmt(v, yd), kTickFont));
  svg.text(f.left + f.width / 2, f.bottom() + 42, xlabel, kLabelFont, "middle",
           {{"fill", kInk}, {"class", "axis-label"}});
  const double ylx = f.left - 9 - ywidest - 12;
  const double yly = f.top + f.height / 2;
  svg.text(ylx, yly, ylabel, kLabelFont, "middle",
           {{"fill", kInk}, {"class", "axis-label"},
            {"transform", "rotate(-90 " + svg_number(ylx) + " " + svg_number(yly) + ")"}});
  svg.close();
}

void draw_marker(SvgWriter& svg, const std::string& shape, const Vec2& c, double r,
                 const std::string& colour, bool filled, const std::string& cls) {
  SvgAttributes paint{{"fill", filled ? colour : std::string("#ffffff")},
                      {"stroke", colour},
                      {"stroke-width", "1.8"}};
  if (!cls.empty()) paint.insert(paint.begin(), {"class", cls});
  auto with = [&paint](SvgAttributes a) {
    a.insert(a.end(), paint.begin(), paint.end());
    return a;
  };
  if (shape == "square") {
    svg.element("rect", with({{"x", svg_number(c.x() - r * 0.9)}, {"y", svg_number(c.y() - r * 0.9)},
                              {"width", svg_number(r * 1.8)}, {"height", svg_number(r * 1.8)}}));
  } else if (shape == "triangle") {
    svg.element("polygon", with({{"points", svg_points({{c.x(), c.y() - r * 1.15},
                                                        {c.x() + r * 1.05, c.y() + r * 0.75},
                                                        {c.x() - r * 1.05, c.y() + r * 0.75}})}}));
  } else if (shape == "diamond") {
    svg.element("polygon", with({{"points", svg_points({{c.x(), c.y() - r * 1.2},
                                                        {c.x() + r * 1.05, c.y()},
                                                        {c.x(), c.y() + r * 1.2},
                                                        {c.x() - r * 1.05, c.y()}})}}));
  } else {
    svg.element("circle", with({{"cx", svg_number(c.x())}, {"cy", svg_number(c.y())},
                                {"r", svg_number(r)}}));
  }
}

void draw_legend(SvgWriter& svg, double x, double y, const std::vector<LegendEntry>& entries) {
  svg.open("g", {{"class", "legend"}});
  svg.element("rect", {{"x", svg_number(x)}, {"y", svg_number(y)},
                       {"width", svg_number(legend_width(entries))},
                       {"height", svg_number(legend_height(entries))}, {"fill", "#ffffff"},
                       {"stroke", "#BBBBBB"}, {"stroke-width", "1"}, {"rx", "4"}});
  double row = y + kLegendPad + 8;
  for (const LegendEntry& e : entries) {
    const double kx = x + kLegendPad;
    if (e.kind == KeyKind::Line) {
      SvgAttributes a{{"x1", svg_number(kx)}, {"y1", svg_number(row)},
                      {"x2", svg_number(kx + kLegendKey)}, {"y2", svg_number(row)},
                      {"stroke", e.colour}, {"stroke-width", svg_number(e.width)}};
      if (!e.dash.empty()) a.emplace_back("stroke-dasharray", e.dash);
      svg.element("line", a);
      if (!e.marker.empty()) {
        draw_marker(svg, e.marker, {kx + kLegendKey / 2, row}, 4.5, e.colour, e.dash.empty());
      }
    } else if (e.kind == KeyKind::Patch) {
      SvgAttributes a{{"x", svg_number(kx + 4)}, {"y", svg_number(row - 7)},
                      {"width", svg_number(kLegendKey - 8)}, {"height", "14"},
                      {"fill", e.fill.empty() ? e.colour : e.fill},
                      {"fill-opacity", svg_number(e.fill_opacity)}};
      if (!e.patch_stroke.empty()) {
        a.emplace_back("stroke", e.patch_stroke);
        a.emplace_back("stroke-width", svg_number(e.width));
        if (!e.dash.empty()) a.emplace_back("stroke-dasharray", e.dash);
      }
      svg.element("rect", a);
    } else if (e.kind == KeyKind::Marker) {
      draw_marker(svg, e.marker, {kx + kLegendKey / 2, row}, 5.0, e.colour,
                  e.fill != "none");
    }  // a Note has no key
    svg.text(kx + kLegendKey + 8, row + 4.5, e.label, kLegendFont, "start", {{"fill", kInk}});
    row += kLegendRow;
  }
  svg.close();
}

void draw_metric_axes(SvgWriter& svg, const Frame& f) {
  const double w = f.width, h = f.height;
  const int ticks = static_cast<int>(std::max(3.0, std::round(std::max(w, h) / 75.0)));
  draw_axes(svg, f, "x (m)", "y (m)",
            static_cast<int>(std::max(3.0, std::round(ticks * w / std::max(w, h)))),
            static_cast<int>(std::max(3.0, std::round(ticks * h / std::max(w, h)))));
}

Figure start_figure(double w, double h, const Range& xr, const Range& yr,
                    const std::vector<LegendEntry>& legend, const std::string& title,
                    const std::string& subtitle) {
  const double left = 78, top = 70;
  const auto [width, height] =
      figure_size(left, top, w, h, legend_width(legend), legend, title, subtitle);
  Figure out{Frame{left, top, w, h, xr, yr}, SvgWriter(width, height, title)};
  draw_title(out.svg, left, 28, title, subtitle);
  return out;
}

void halo_text(SvgWriter& svg, const Vec2& at, const std::string& text, const std::string& colour,
               const std::string& cls) {
  svg.text(at.x(), at.y(), text, kLegendFont, "start",
           {{"fill", colour}, {"stroke", "#ffffff"}, {"stroke-width", "3.5"},
            {"stroke-linejoin", "round"}, {"paint-order", "stroke"}, {"font-weight", "bold"},
            {"class", cls}});
}

std::vector<Vec2> to_px(const Frame& f, const std::vector<Vec2>& pts) {
  std::vector<Vec2> out;
  for (const Vec2& p : pts) out.push_back(f.px(p));
  return out;
}

std::pair<Vec2, Vec2> point_and_direction(const std::vector<Vec2>& pts, double fraction) {
  double total = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) total += (pts[i] - pts[i - 1]).norm();
  double left = total * fraction;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double seg = (pts[i] - pts[i - 1]).norm();
    if (seg > 0.0 && left <= seg) {
      const Vec2 u = (pts[i] - pts[i - 1]) / seg;
      return {pts[i - 1] + u * left, u};
    }
    left -= seg;
  }
  return {pts.front(), Vec2(1, 0)};
}

void equal_scale(Range& xr, Range& yr, double& w, double& h) {
  constexpr double kSide = 600.0, kMinSide = 300.0;
  const double scale = kSide / std::max(xr.span(), yr.span());
  w = xr.span() * scale;
  h = yr.span() * scale;
  if (w < kMinSide) {
    const double c = (xr.lo + xr.hi) / 2, half = kMinSide / scale / 2;
    xr = {c - half, c + half};
    w = kMinSide;
  }
  if (h < kMinSide) {
    const double c = (yr.lo + yr.hi) / 2, half = kMinSide / scale / 2;
    yr = {c - half, c + half};
    h = kMinSide;
  }
}

Alternatives translated_alternatives(const ReportPair& pair) {
  constexpr double kNoMove = 1e-9;
  Alternatives out;
  for (const ReportTranslation& t : pair.translations) {
    const std::size_t c = static_cast<std::size_t>(t.which - 1);
    const std::string name = "case " + std::to_string(t.which) + " (" + kCaseNames[c] + ")";
    if (!t.exact_distance) {
      out.missing.push_back(name + ": none found");
      continue;
    }
    if (*t.exact_distance <= kNoMove) continue;
    out.shown.push_back({t.which, std::to_string(t.which), name, kCaseColours[c],
                         t.direction * *t.exact_distance, *t.exact_distance});
  }
  if (pair.optimal && pair.optimal->norm() > kNoMove) {
    out.shown.push_back({0, "opt", "optimal", kOptimalColour, *pair.optimal, pair.optimal->norm()});
  } else if (!pair.optimal) {
    out.missing.push_back("optimal translation: none found");
  }
  return out;
}

std::array<double, 3> pose_at(const std::vector<std::array<double, 5>>& trajectory, double t) {
  const auto& first = trajectory.front();
  const auto& last = trajectory.back();
  if (t <= first[0]) return {first[1], first[2], first[4]};
  if (t >= last[0]) return {last[1], last[2], last[4]};
  const auto it = std::upper_bound(trajectory.begin(), trajectory.end(), t,
                                   [](double v, const std::array<double, 5>& q) { return v < q[0]; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double w = (t - a[0]) / (b[0] - a[0]);
  constexpr double kPi = 3.14159265358979323846;
  double dyaw = std::remainder(b[4] - a[4], 2 * kPi);
  return {a[1] + w * (b[1] - a[1]), a[2] + w * (b[2] - a[2]), a[4] + w * dyaw};
}

std::vector<Vec2> padded_outline(const std::vector<Vec2>& outline, double padding) {
  const std::size_t n = outline.size();
  if (!(padding > 0.0) || n < 3) return outline;
  // The outward normal of edge i (from vertex i to i + 1) of a counter-clockwise outline.
  const auto normal = [&](std::size_t i) {
    const Vec2 d = outline[(i + 1) % n] - outline[i];
    const double len = d.norm();
    return len > 0.0 ? Vec2(d.y() / len, -d.x() / len) : Vec2(0.0, 0.0);
  };
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 before = normal((i + n - 1) % n), after = normal(i);
    const double a0 = std::atan2(before.y(), before.x());
    double a1 = std::atan2(after.y(), after.x());
    while (a1 < a0) a1 += 2.0 * M_PI;
    const int steps = std::max(1, static_cast<int>(std::ceil((a1 - a0) / (M_PI / 12.0))));
    for (int k = 0; k <= steps; ++k) {
      const double a = a0 + (a1 - a0) * k / steps;
      out.push_back(outline[i] + padding * Vec2(std::cos(a), std::sin(a)));
    }
  }
  return out;
}

}  // namespace collmap::cli
