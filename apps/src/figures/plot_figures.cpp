// SPDX-License-Identifier: MIT
#include "figures/plot_figures.hpp"

#include "figures/svg_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

namespace collmap::cli {
namespace {

// Okabe-Ito colours (safe for the common colour-vision deficiencies).
const char* const kHighColour = "#0072B2";     // blue
const char* const kLowColour = "#D55E00";      // vermillion
const char* const kOtherColour = "#7F7F7F";    // grey: robots outside the pair
const char* const kCaseColours[4] = {"#E69F00", "#56B4E9", "#009E73", "#CC79A7"};
const char* const kCaseNames[4] = {"+u_H", "\u2212u_H", "+u_L", "\u2212u_L"};
const char* const kOptimalColour = "#000000";
const char* const kDelayColour = "#CC79A7";    // reddish purple
const char* const kSpeedColour = "#009E73";    // bluish green
const char* const kRegionColour = "#A6A6A6";
const char* const kInk = "#222222";
const char* const kGrid = "#E4E4E4";

constexpr double kTickFont = 13.0;
constexpr double kLabelFont = 14.0;
constexpr double kLegendFont = 13.0;
constexpr double kTitleFont = 17.0;
constexpr double kSubtitleFont = 13.0;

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

struct Range {
  double lo = 0.0;
  double hi = 1.0;
  double span() const { return hi - lo; }
};

// Ticks at 1, 2 or 5 times a power of ten, about target of them inside [lo, hi].
std::vector<double> nice_ticks(const Range& r, int target, double* step_out = nullptr) {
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

// Extends r outwards to the nearest ticks.
Range nice_range(Range r, int target) {
  if (!(r.span() > 0.0)) r = {r.lo - 0.5, r.hi + 0.5};
  double step = 0.0;
  nice_ticks(r, target, &step);
  return {std::floor(r.lo / step + 1e-9) * step, std::ceil(r.hi / step - 1e-9) * step};
}

// The plot area in pixels and the data ranges it shows.
struct Frame {
  double left = 0.0, top = 0.0, width = 0.0, height = 0.0;
  Range x, y;
  Vec2 px(double dx, double dy) const {
    return {left + (dx - x.lo) / x.span() * width, top + (y.hi - dy) / y.span() * height};
  }
  Vec2 px(const Vec2& p) const { return px(p.x(), p.y()); }
  double right() const { return left + width; }
  double bottom() const { return top + height; }
};

// Axes with grid lines, ticks, tick labels and axis labels.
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

// How a legend entry draws its key.
enum class KeyKind { Line, Patch, Marker, Note };

struct LegendEntry {
  KeyKind kind = KeyKind::Line;
  std::string colour;
  std::string label;
  std::string dash;          // stroke-dasharray of a line ("" = solid)
  double width = 2.5;        // stroke width of a line or patch outline
  std::string marker;        // marker shape: circle, square, triangle, diamond, ring
  std::string fill;          // patch fill ("" = colour)
  double fill_opacity = 1.0; // patch fill opacity
  std::string patch_stroke;  // patch outline ("" = none)
};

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

void draw_marker(SvgWriter& svg, const std::string& shape, const Vec2& c, double r,
                 const std::string& colour, bool filled, const std::string& cls = "") {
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

// Axes "x (m)" / "y (m)" of an equal-scale plot, with tick counts in proportion to its sides.
void draw_metric_axes(SvgWriter& svg, const Frame& f) {
  const double w = f.width, h = f.height;
  const int ticks = static_cast<int>(std::max(3.0, std::round(std::max(w, h) / 75.0)));
  draw_axes(svg, f, "x (m)", "y (m)",
            static_cast<int>(std::max(3.0, std::round(ticks * w / std::max(w, h)))),
            static_cast<int>(std::max(3.0, std::round(ticks * h / std::max(w, h)))));
}

void draw_title(SvgWriter& svg, double x, double y, const std::string& title,
                const std::string& subtitle) {
  svg.text(x, y, title, kTitleFont, "start",
           {{"font-weight", "bold"}, {"fill", kInk}, {"class", "title"}});
  if (!subtitle.empty()) {
    svg.text(x, y + 20, subtitle, kSubtitleFont, "start", {{"fill", "#555555"}, {"class", "subtitle"}});
  }
}

// A figure's plot frame (w x h pixels at left 78, top 70, ranges xr, yr) and its SVG, sized for
// the plot, the legend to its right and the title line, with the title drawn.
struct Figure {
  Frame f;
  SvgWriter svg;
};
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

// Places labels so that they overlap neither each other nor the boxes blocked.
class LabelPlacer {
 public:
  struct Box {
    double x0, y0, x1, y1;
    bool overlaps(const Box& o) const {
      return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
    }
    bool inside(const Box& o) const {
      return x0 >= o.x0 && y0 >= o.y0 && x1 <= o.x1 && y1 <= o.y1;
    }
  };
  explicit LabelPlacer(const Box& bounds) : bounds_(bounds) {}
  void block(const Box& b) { taken_.push_back(b); }
  void block_point(const Vec2& p, double r) { block({p.x() - r, p.y() - r, p.x() + r, p.y() + r}); }
  // The distance from p to the nearest box taken (infinity when none is).
  double distance_to_taken(const Vec2& p) const {
    double d = std::numeric_limits<double>::infinity();
    for (const Box& t : taken_) {
      const double dx = std::max({t.x0 - p.x(), 0.0, p.x() - t.x1});
      const double dy = std::max({t.y0 - p.y(), 0.0, p.y() - t.y1});
      d = std::min(d, std::hypot(dx, dy));
    }
    return d;
  }
  // Takes b when it lies inside the bounds and overlaps nothing taken; says whether it did.
  bool take_if_free(const Box& b) {
    if (!b.inside(bounds_)) return false;
    for (const Box& t : taken_) {
      if (b.overlaps(t)) return false;
    }
    taken_.push_back(b);
    return true;
  }

  // The start of the baseline of a label of text at font_px near anchor, or none.
  std::optional<Vec2> place(const Vec2& anchor, const std::string& text, double font_px,
                            double gap) {
    const double w = estimated_text_width(text, font_px);
    const double asc = font_px * 0.78, desc = font_px * 0.24;
    for (double g : {gap, gap * 2.0, gap * 3.2}) {
      const Vec2 offsets[8] = {{g, 0},    {g, -g}, {0, -g}, {-g, -g},
                               {-g, 0},   {-g, g}, {0, g},  {g, g}};
      for (const Vec2& o : offsets) {
        // The label's box touches the anchor's side given by the offset direction.
        const double x = o.x() > 0 ? anchor.x() + o.x()
                         : o.x() < 0 ? anchor.x() + o.x() - w
                                     : anchor.x() - w / 2;
        const double base = o.y() < 0 ? anchor.y() + o.y() - desc
                            : o.y() > 0 ? anchor.y() + o.y() + asc
                                        : anchor.y() + (asc - desc) / 2;
        const Box b{x - 2, base - asc - 1, x + w + 2, base + desc + 1};
        if (!b.inside(bounds_)) continue;
        bool free = true;
        for (const Box& t : taken_) free = free && !b.overlaps(t);
        if (!free) continue;
        taken_.push_back(b);
        return Vec2(x, base);
      }
    }
    return std::nullopt;
  }

 private:
  Box bounds_;
  std::vector<Box> taken_;
};

// A label with a white halo so that it stays readable over lines.
void halo_text(SvgWriter& svg, const Vec2& at, const std::string& text, const std::string& colour,
               const std::string& cls) {
  svg.text(at.x(), at.y(), text, kLegendFont, "start",
           {{"fill", colour}, {"stroke", "#ffffff"}, {"stroke-width", "3.5"},
            {"stroke-linejoin", "round"}, {"paint-order", "stroke"}, {"font-weight", "bold"},
            {"class", cls}});
}

std::vector<Vec2> placed_footprint(const ReportRobot& r, double t) {
  const std::array<double, 3> q = pose_at(r.trajectory, t);
  const double c = std::cos(q[2]), s = std::sin(q[2]);
  std::vector<Vec2> out;
  for (const Vec2& f : r.footprint) {
    out.emplace_back(q[0] + c * f.x() - s * f.y(), q[1] + s * f.x() + c * f.y());
  }
  return out;
}

std::vector<Vec2> shifted(const std::vector<Vec2>& pts, const Vec2& by) {
  std::vector<Vec2> out;
  for (const Vec2& p : pts) out.push_back(p + by);
  return out;
}

std::vector<Vec2> to_px(const Frame& f, const std::vector<Vec2>& pts) {
  std::vector<Vec2> out;
  for (const Vec2& p : pts) out.push_back(f.px(p));
  return out;
}

// The point at a fraction of the length of a polyline and the unit direction there.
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

// Equal scale on both axes: the larger side gets 600 pixels, the other at least 300 (its range
// grown about its centre); sets the plot's width w and height h in pixels.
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

}  // namespace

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

std::vector<std::vector<std::array<double, 2>>> region_outlines(
    const std::vector<ReportRegionSample>& region, double servo_period) {
  const double h = servo_period / 2;
  const std::size_t n = region.size();
  // next[c][i]: the interval of column c + 1 that interval i of column c continues into, when
  // the two overlap and neither overlaps anything else across the two columns.
  auto overlap = [](const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return a[0] <= b[1] && b[0] <= a[1];
  };
  std::vector<std::vector<int>> next(n), prev_count(n);
  for (std::size_t c = 0; c < n; ++c) {
    next[c].assign(region[c].intervals.size(), -1);
    prev_count[c].assign(region[c].intervals.size(), 0);
  }
  for (std::size_t c = 0; c + 1 < n; ++c) {
    if (std::abs(region[c + 1].t - region[c].t - servo_period) > h) continue;
    const auto& a = region[c].intervals;
    const auto& b = region[c + 1].intervals;
    std::vector<int> forward(a.size(), 0);
    std::vector<int> target(a.size(), -1);
    for (std::size_t i = 0; i < a.size(); ++i) {
      for (std::size_t j = 0; j < b.size(); ++j) {
        if (!overlap(a[i], b[j])) continue;
        ++forward[i];
        target[i] = static_cast<int>(j);
        ++prev_count[c + 1][j];
      }
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (forward[i] == 1) next[c][i] = target[i];
    }
  }
  std::vector<std::vector<bool>> used(n);
  for (std::size_t c = 0; c < n; ++c) used[c].assign(region[c].intervals.size(), false);
  std::vector<std::vector<std::array<double, 2>>> out;
  for (std::size_t c = 0; c < n; ++c) {
    for (std::size_t i = 0; i < region[c].intervals.size(); ++i) {
      if (used[c][i]) continue;
      // Follow the chain while the links are one-to-one.
      std::vector<std::pair<std::size_t, std::size_t>> chain{{c, i}};
      used[c][i] = true;
      std::size_t cc = c, ii = i;
      while (cc + 1 < n && next[cc][ii] >= 0 &&
             prev_count[cc + 1][static_cast<std::size_t>(next[cc][ii])] == 1) {
        const std::size_t jj = static_cast<std::size_t>(next[cc][ii]);
        ++cc;
        ii = jj;
        used[cc][ii] = true;
        chain.emplace_back(cc, ii);
      }
      std::vector<std::array<double, 2>> poly;
      auto add = [&poly](double t, double s) {
        if (poly.empty() || poly.back()[0] != t || poly.back()[1] != s) poly.push_back({t, s});
      };
      for (const auto& [col, k] : chain) {
        const double t = region[col].t;
        const double lo = region[col].intervals[k][0];
        add(t - h, lo);
        add(t + h, lo);
      }
      for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        const double t = region[it->first].t;
        const double hi = region[it->first].intervals[it->second][1];
        add(t + h, hi);
        add(t - h, hi);
      }
      out.push_back(std::move(poly));
    }
  }
  return out;
}

// --- paths ---------------------------------------------------------------------------------------

// The alternatives of the low robot's path a figure draws: cases 1-4 at their exact distances and
// the optimal translation (those that move it), and lines for the ones that do not exist.
struct Alternative {
  int which = 0;           // 1..4, or 0 for the optimal translation
  std::string label;       // "1".."4" or "opt"
  std::string name;        // "case 1 (+u_H)" or "optimal"
  std::string colour;      // stroke and fill
  Vec2 offset;             // the translation, m
  double distance = 0.0;   // |offset|, m
};

struct Alternatives {
  std::vector<Alternative> shown;
  std::vector<std::string> missing;
};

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

// --- map -----------------------------------------------------------------------------------------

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

  // Region: one path, a subpath per chain; a bar is at least one pixel high so that samples
  // where the robots only touch stay visible.
  std::vector<ReportRegionSample> bars = pair.region;
  const double min_height = yr.span() / h;
  for (ReportRegionSample& sample : bars) {
    for (std::array<double, 2>& iv : sample.intervals) {
      if (iv[1] - iv[0] < min_height) {
        const double c = (iv[0] + iv[1]) / 2;
        iv = {c - min_height / 2, c + min_height / 2};
      }
    }
  }
  SvgPathData region;
  for (const auto& poly : region_outlines(bars, dt)) {
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 p = f.px(poly[i][0], poly[i][1]);
      if (i == 0) {
        region.move_to(p);
      } else {
        region.line_to(p);
      }
    }
    region.close();
  }
  if (!region.empty()) {
    svg.element("path", {{"class", "region"}, {"d", region.str()}, {"fill", kRegionColour},
                         {"fill-rule", "nonzero"}, {"stroke", "none"}});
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

// --- study ---------------------------------------------------------------------------------------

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

// --- areas ---------------------------------------------------------------------------------------

namespace {

const char* const kAreaColour = "#9A9A9A";      // the collision area A
const char* const kAreaEdge = "#4D4D4D";

// Signed area of a ring (counter-clockwise > 0), m^2.
double ring_area(const std::vector<Vec2>& ring) {
  double a = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2& p = ring[i];
    const Vec2& q = ring[(i + 1) % ring.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a / 2;
}

double polygon_size(const ReportPolygon& p) {
  double a = std::abs(ring_area(p.outer));
  for (const auto& h : p.holes) a -= std::abs(ring_area(h));
  return a;
}

bool in_ring(const std::vector<Vec2>& ring, const Vec2& p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

bool in_polygon(const ReportPolygon& poly, const Vec2& p) {
  if (!in_ring(poly.outer, p)) return false;
  for (const auto& h : poly.holes) {
    if (in_ring(h, p)) return false;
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

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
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
