// SPDX-License-Identifier: MIT
#include "viewer/view_page.hpp"

#include "figures/svg_writer.hpp"
#include "viewer/page_assets.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace collmap::cli {
namespace {

using nlohmann::json;

// Rounded to a micrometre (or a microsecond): enough for a picture, and the page stays small.
double r6(double v) { return std::round(v * 1e6) / 1e6; }

json xy(const Vec2& p) { return json::array({r6(p.x()), r6(p.y())}); }

json points(const std::vector<Vec2>& pts) {
  json out = json::array();
  for (const Vec2& p : pts) out.push_back(xy(p));
  return out;
}

json number_or_null(const std::optional<double>& v) { return v ? json(r6(*v)) : json(nullptr); }

json page_data(const Report& report, std::size_t pair) {
  json robots = json::array();
  for (const ReportRobot& r : report.robots) {
    json trajectory = json::array();
    for (const auto& q : r.trajectory) {
      trajectory.push_back(json::array({r6(q[0]), r6(q[1]), r6(q[2]), r6(q[4])}));
    }
    robots.push_back({{"name", r.name}, {"length", r6(r.length)}, {"duration", r6(r.duration)},
                      {"arrival_time", r6(r.arrival_time)}, {"path", points(r.path)},
                      {"footprint", points(r.footprint)}, {"trajectory", std::move(trajectory)}});
    if (r.padding > 0.0) robots.back()["padding"] = r6(r.padding);
  }
  json obstacles = json::array();
  for (const ReportObstacle& o : report.obstacles) {
    obstacles.push_back({{"name", o.name}, {"footprint", points(o.footprint)}});
    if (o.padding > 0.0) obstacles.back()["padding"] = r6(o.padding);
  }
  json pairs = json::array();
  for (const ReportPair& p : report.pairs) {
    json region = json::array();
    for (const ReportRegionSample& s : p.region) {
      json iv = json::array();
      for (const auto& lohi : s.intervals) iv.push_back(json::array({r6(lohi[0]), r6(lohi[1])}));
      region.push_back(json::array({r6(s.t), std::move(iv)}));
    }
    json tlvstc = json::array();
    for (const auto& q : p.tlvstc) tlvstc.push_back(json::array({r6(q[0]), r6(q[1])}));
    json profile = json::array();
    for (const auto& q : p.speed_profile) profile.push_back(json::array({r6(q[0]), r6(q[1])}));
    json translations = json::array();
    for (const ReportTranslation& t : p.translations) {
      translations.push_back({{"case", t.which}, {"direction", xy(t.direction)},
                              {"paper", r6(t.paper_distance)},
                              {"exact", number_or_null(t.exact_distance)}});
    }
    json box = nullptr;
    if (p.box) {
      box = {{"t_start", r6(p.box->t_start)}, {"t_end", r6(p.box->t_end)},
             {"s_min", r6(p.box->s_min)}, {"s_max", r6(p.box->s_max)}};
    }
    pairs.push_back({{"high", p.high_index},
                     {"low", p.low_index},
                     {"collides", p.collides},
                     {"box", std::move(box)},
                     {"region", std::move(region)},
                     {"tlvstc", std::move(tlvstc)},
                     {"delay", {{"paper", r6(p.paper_delay)},
                                {"minimal", number_or_null(p.minimal_delay)},
                                {"arrival", number_or_null(p.delay_arrival_time)}}},
                     {"speed", {{"arrival", number_or_null(p.speed_arrival_time)},
                                {"profile", std::move(profile)}}},
                     {"translations", std::move(translations)},
                     {"optimal", p.optimal ? xy(*p.optimal) : json(nullptr)}});
  }
  return {{"file", report.file},
          {"scenario", report.scenario},
          {"servo_period", report.servo_period},
          {"robots", std::move(robots)},
          {"obstacles", std::move(obstacles)},
          {"pairs", std::move(pairs)},
          {"pair", report.pairs.empty() ? 0 : pair}};
}

// JSON that is safe inside <script>: '<' only occurs in strings, where \u003c means the same.
std::string script_safe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

const char* view_error_hook() {
  return R"js(
window.collmapErrors = [];
window.addEventListener('error', function (e) {
  window.collmapErrors.push(String(e.message));
  var box = document.getElementById('errors');
  if (box) { box.hidden = false; box.textContent = 'The viewer failed: ' + window.collmapErrors.join('\n'); }
});
)js";
}

std::string view_page(const Report& report, std::size_t pair) {
  const std::string name = report.scenario.empty() ? report.file : report.scenario;
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>collmap viewer: " + xml_escape(name) + "</title>\n";
  html += "<style>\n" + view_page_style() + "</style>\n";
  html += "<script>" + std::string(view_error_hook()) + "</script>\n";
  html += "</head>\n<body>\n";
  html += "<h1>collmap viewer: " + xml_escape(name) + "</h1>\n<p id=\"summary\"></p>\n";
  html += "<pre id=\"errors\" hidden></pre>\n";
  html += R"html(<div id="controls">
  <button id="play" type="button">&#9654; Play</button>
  <label>time <input id="slider" type="range" min="0" max="1" step="any" value="0"></label>
  <output id="time">t = 0.00 s</output>
  <label>speed <select id="speed">
    <option value="0.25">0.25&#215;</option><option value="0.5">0.5&#215;</option>
    <option value="1" selected>1&#215;</option><option value="2">2&#215;</option>
    <option value="4">4&#215;</option></select></label>
  <label>pair <select id="pair"></select></label>
  <label>avoidance <select id="result"></select></label>
</div>
<div id="panels">
  <section class="panel"><h2>Workspace</h2>
    <svg id="workspace" xmlns="http://www.w3.org/2000/svg" role="img" aria-label="robots in the workspace"></svg>
    <div class="legend" id="workspace-legend"></div></section>
  <section class="panel"><h2>Collision map <span id="status"></span></h2>
    <svg id="map" xmlns="http://www.w3.org/2000/svg" role="img" aria-label="collision map"></svg>
    <div id="map-note"></div>
    <div class="legend" id="map-legend"></div></section>
</div>
<section id="tables"><h2>Start, goal, travel time and distance (click a row of the low robot to select it)</h2>
  <table id="robot-table"></table></section>
<output id="state" hidden></output>
<output id="probe-results" hidden></output>
)html";
  html += "<script type=\"application/json\" id=\"collmap-data\">" +
          script_safe(page_data(report, pair).dump()) + "</script>\n";
  html += "<script>\n" + view_page_script() + "</script>\n";
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace collmap::cli
