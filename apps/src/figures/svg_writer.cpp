// SPDX-License-Identifier: MIT
#include "figures/svg_writer.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace collmap::cli {

std::string svg_number(double v, int decimals) {
  if (!std::isfinite(v)) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string svg_points(const std::vector<Vec2>& points, int decimals) {
  std::string out;
  for (const Vec2& p : points) {
    if (!out.empty()) out += ' ';
    out += svg_number(p.x(), decimals) + ',' + svg_number(p.y(), decimals);
  }
  return out;
}

double estimated_text_width(const std::string& text, double font_px) {
  // Average advance widths of DejaVu Sans in ems; UTF-8 continuation bytes add nothing.
  double em = 0.0;
  for (unsigned char c : text) {
    if ((c & 0xC0) == 0x80) continue;
    if (c == ' ') {
      em += 0.32;
    } else if (c == 'i' || c == 'l' || c == 'j' || c == '.' || c == ',' || c == ':' ||
               c == ';' || c == '|' || c == '\'' || c == '!' || c == '(' || c == ')' ||
               c == '[' || c == ']' || c == 'f' || c == 't' || c == 'r') {
      em += 0.36;
    } else if (c == 'm' || c == 'w' || c == 'M' || c == 'W') {
      em += 0.92;
    } else if (c >= 'A' && c <= 'Z') {
      em += 0.72;
    } else {
      em += 0.61;
    }
  }
  return em * font_px;
}

void SvgPathData::move_to(const Vec2& p) {
  if (!d_.empty()) d_ += ' ';
  d_ += 'M' + svg_number(p.x()) + ',' + svg_number(p.y());
}

void SvgPathData::line_to(const Vec2& p) {
  d_ += " L" + svg_number(p.x()) + ',' + svg_number(p.y());
}

void SvgPathData::close() { d_ += " Z"; }

SvgWriter::SvgWriter(double width, double height, const std::string& title) {
  out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  open("svg", {{"xmlns", "http://www.w3.org/2000/svg"},
               {"version", "1.1"},
               {"width", svg_number(width, 0)},
               {"height", svg_number(height, 0)},
               {"viewBox", "0 0 " + svg_number(width, 0) + ' ' + svg_number(height, 0)},
               {"font-family", "DejaVu Sans, Arial, Helvetica, sans-serif"}});
  text_element("title", {}, title);
  element("rect", {{"x", "0"}, {"y", "0"}, {"width", svg_number(width, 0)},
                   {"height", svg_number(height, 0)}, {"fill", "#ffffff"}});
}

void SvgWriter::indent() { out_.append(2 * open_.size(), ' '); }

namespace {
std::string attributes_text(const SvgAttributes& attributes) {
  std::string out;
  for (const auto& [key, value] : attributes) out += ' ' + key + "=\"" + xml_escape(value) + '"';
  return out;
}
}  // namespace

void SvgWriter::open(const std::string& name, const SvgAttributes& attributes) {
  indent();
  out_ += '<' + name + attributes_text(attributes) + ">\n";
  open_.push_back(name);
}

void SvgWriter::close() {
  if (open_.empty()) throw std::logic_error("SvgWriter::close: no element is open");
  const std::string name = open_.back();
  open_.pop_back();
  indent();
  out_ += "</" + name + ">\n";
}

void SvgWriter::element(const std::string& name, const SvgAttributes& attributes) {
  indent();
  out_ += '<' + name + attributes_text(attributes) + "/>\n";
}

void SvgWriter::text_element(const std::string& name, const SvgAttributes& attributes,
                             const std::string& text) {
  indent();
  out_ += '<' + name + attributes_text(attributes) + '>' + xml_escape(text) + "</" + name + ">\n";
}

void SvgWriter::text(double x, double y, const std::string& content, double font_px,
                     const std::string& anchor, const SvgAttributes& more) {
  SvgAttributes a{{"x", svg_number(x, 1)}, {"y", svg_number(y, 1)},
                  {"font-size", svg_number(font_px, 1)}};
  if (anchor != "start") a.emplace_back("text-anchor", anchor);
  a.insert(a.end(), more.begin(), more.end());
  text_element("text", a, content);
}

std::string SvgWriter::finish() {
  while (!open_.empty()) close();
  return out_;
}

}  // namespace collmap::cli
