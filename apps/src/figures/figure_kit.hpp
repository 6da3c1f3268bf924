// SPDX-License-Identifier: MIT
// apps/figures: SVG figures: the drawing kit and one file per figure.
#pragma once

// The figure kit: the palette, axes, legends, label placement and the frames shared by the
// figures (plot_figures.hpp) and the study figures.

#include "figures/svg_writer.hpp"
#include "report/report_reader.hpp"

#include <collmap/core/types.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace collmap::cli {

/// Okabe-Ito colours (safe for the common colour-vision deficiencies).
const char* const kHighColour = "#0072B2";     // blue
const char* const kLowColour = "#D55E00";      // vermillion
const char* const kOtherColour = "#7F7F7F";    // grey: robots outside the pair
const char* const kCaseColours[4] = {"#E69F00", "#56B4E9", "#009E73", "#CC79A7"};
const char* const kCaseNames[4] = {"+u_H", "\u2212u_H", "+u_L", "\u2212u_L"};
const char* const kOptimalColour = "#000000";
const char* const kDelayColour = "#CC79A7";    // reddish purple
const char* const kSpeedColour = "#009E73";    // bluish green
const char* const kRegionColour = "#A6A6A6";
const char* const kInk = "#222222";      // text and axes

/// Font size of legends and of the labels placed in a plot, px.
constexpr double kLegendFont = 13.0;

/// v with exactly `decimals` digits after the point, a negative zero without its sign and a
/// typographic minus ("−1.50") for negative values: for labels and legends.
std::string fmt(double v, int decimals);

/// A closed range [lo, hi] of data values.
struct Range {
  double lo = 0.0;
  double hi = 1.0;
  double span() const { return hi - lo; }
};

/// Ticks at 1, 2 or 5 times a power of ten, about target of them inside [lo, hi].
std::vector<double> nice_ticks(const Range& r, int target, double* step_out = nullptr);

/// Digits after the point that tick labels at this step need (at most 6).
int tick_decimals(double step);

/// Extends r outwards to the nearest ticks.
Range nice_range(Range r, int target);

/// The plot area in pixels and the data ranges it shows.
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

/// Axes with grid lines, ticks, tick labels and axis labels.
void draw_axes(SvgWriter& svg, const Frame& f, const std::string& xlabel,
               const std::string& ylabel, int xticks, int yticks);

/// How a legend entry draws its key.
enum class KeyKind { Line, Patch, Marker, Note };

/// One row of a legend: its key and its label.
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

/// A marker of radius r px centred at c: shape "square", "triangle", "diamond" or a circle
/// (anything else), filled with colour or white, outlined in colour; cls is its class attribute.
void draw_marker(SvgWriter& svg, const std::string& shape, const Vec2& c, double r,
                 const std::string& colour, bool filled, const std::string& cls = "");

/// A framed legend with its top-left corner at (x, y) px, one row per entry.
void draw_legend(SvgWriter& svg, double x, double y, const std::vector<LegendEntry>& entries);

/// Axes "x (m)" / "y (m)" of an equal-scale plot, with tick counts in proportion to its sides.
void draw_metric_axes(SvgWriter& svg, const Frame& f);

/// A figure's plot frame (w x h pixels at left 78, top 70, ranges xr, yr) and its SVG, sized for
/// the plot, the legend to its right and the title line, with the title drawn.
struct Figure {
  Frame f;
  SvgWriter svg;
};

Figure start_figure(double w, double h, const Range& xr, const Range& yr,
                    const std::vector<LegendEntry>& legend, const std::string& title,
                    const std::string& subtitle);

/// Places labels so that they overlap neither each other nor the boxes blocked.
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

/// A label with a white halo so that it stays readable over lines.
void halo_text(SvgWriter& svg, const Vec2& at, const std::string& text, const std::string& colour,
               const std::string& cls);

/// The points in the frame's pixels.
std::vector<Vec2> to_px(const Frame& f, const std::vector<Vec2>& pts);

/// A convex counter-clockwise outline grown by a padding (m): its edges moved out by it, joined
/// by arcs about the corners in steps of at most 15 degrees (the outline a padded body keeps
/// clear). The outline itself for a padding <= 0 or fewer than 3 points.
std::vector<Vec2> padded_outline(const std::vector<Vec2>& outline, double padding);

/// The point at a fraction of the length of a polyline and the unit direction there.
std::pair<Vec2, Vec2> point_and_direction(const std::vector<Vec2>& pts, double fraction);

/// Equal scale on both axes: the larger side gets 600 pixels, the other at least 300 (its range
/// grown about its centre); sets the plot's width w and height h in pixels.
void equal_scale(Range& xr, Range& yr, double& w, double& h);

/// One alternative of the low robot's path a figure draws: a translation case at its exact
/// distance, or the optimal translation.
struct Alternative {
  int which = 0;           // 1..4, or 0 for the optimal translation
  std::string label;       // "1".."4" or "opt"
  std::string name;        // "case 1 (+u_H)" or "optimal"
  std::string colour;      // stroke and fill
  Vec2 offset;             // the translation, m
  double distance = 0.0;   // |offset|, m
};

/// The alternatives of the low robot's path a figure draws: cases 1-4 at their exact distances and
/// the optimal translation (those that move it), and lines for the ones that do not exist.
struct Alternatives {
  std::vector<Alternative> shown;
  std::vector<std::string> missing;
};

/// The alternatives of pair.
Alternatives translated_alternatives(const ReportPair& pair);

}  // namespace collmap::cli
