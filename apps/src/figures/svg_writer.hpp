// SPDX-License-Identifier: MIT
// apps/figures: SVG figures: the drawing kit and one file per figure.
#pragma once

#include <collmap/core/types.hpp>

#include <string>
#include <utility>
#include <vector>

namespace collmap::cli {

/// Attributes of one SVG element, written in the order given; values are escaped by the writer.
using SvgAttributes = std::vector<std::pair<std::string, std::string>>;

/// v in fixed notation with at most `decimals` digits after the point, trailing zeros and a
/// negative zero dropped ("1.5", "-2", "0"); non-finite values give "0".
std::string svg_number(double v, int decimals = 2);

/// text with &, <, >, " and ' replaced by XML entities (for text and attribute values).
std::string xml_escape(const std::string& text);

/// "x1,y1 x2,y2 ..." for the points attribute of <polyline> and <polygon>, in pixels.
std::string svg_points(const std::vector<Vec2>& points, int decimals = 2);

/// A rough width of text in pixels when drawn at font_px in a sans-serif font (DejaVu Sans or
/// Arial): used to lay out legends and labels without measuring.
double estimated_text_width(const std::string& text, double font_px);

/// Path data ("d" attribute) built from moves and lines, in pixels.
class SvgPathData {
 public:
  /// Starts a subpath at p.
  void move_to(const Vec2& p);
  /// A straight line to p.
  void line_to(const Vec2& p);
  /// Closes the current subpath.
  void close();
  /// True when nothing has been added.
  bool empty() const { return d_.empty(); }
  /// The path data.
  const std::string& str() const { return d_; }

 private:
  std::string d_;
};

/// A small writer of standalone SVG 1.1 documents (no scripts, no external references): elements
/// are appended in document order; sizes are in pixels, the y axis points down.
class SvgWriter {
 public:
  /// Starts a document of width x height pixels with a white background and the given title
  /// (the <title> element that viewers show as a tooltip or tab name).
  SvgWriter(double width, double height, const std::string& title);

  /// Opens an element that will hold others (<g>, <defs>, ...); close it with close().
  void open(const std::string& name, const SvgAttributes& attributes = {});
  /// Closes the element opened last; throws std::logic_error when none is open.
  void close();
  /// An empty element <name attributes/>.
  void element(const std::string& name, const SvgAttributes& attributes);
  /// An element holding text: <name attributes>text</name> (text is escaped).
  void text_element(const std::string& name, const SvgAttributes& attributes,
                    const std::string& text);
  /// A <text> element at (x, y) with font_px, anchored "start", "middle" or "end", plus more
  /// attributes (fill, font-weight, transform, class).
  void text(double x, double y, const std::string& content, double font_px,
            const std::string& anchor = "start", const SvgAttributes& more = {});

  /// Closes every open element and returns the document.
  std::string finish();

 private:
  void indent();

  std::string out_;
  std::vector<std::string> open_;
};

}  // namespace collmap::cli
