// SPDX-License-Identifier: MIT
#include "viewer/fleet_page.hpp"

#include "figures/svg_writer.hpp"
#include "viewer/page_assets.hpp"
#include "viewer/view_page.hpp"

#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/pair/surroundings.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/input_file.hpp>
#include <collmap/core/scenario.hpp>
#include <collmap/core/time_grid.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace collmap::cli {
namespace {

using nlohmann::json;

constexpr double kMaxFramePoints = 2.5e6;  // robots x frames kept for the page
constexpr double kFrameStep = 0.1;         // s, the finest frame step kept

std::string read_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(file + ": cannot read the report");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

json parse_json(const std::string& file) {
  try {
    return json::parse(read_text(file));
  } catch (const json::parse_error& e) {
    throw InvalidInput(file + ": not JSON (" + std::string(e.what()) + ")");
  }
}

// Rounded to a millimetre: enough for the map's picture.
double r3(double v) { return std::round(v * 1e3) / 1e3; }

// Little-endian float32 values as base64.
std::string base64_floats(const std::vector<float>& values) {
  static const char* const kDigits =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> bytes(values.size() * 4);
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::uint32_t u = 0;
    std::memcpy(&u, &values[i], 4);
    for (int b = 0; b < 4; ++b) bytes[4 * i + static_cast<std::size_t>(b)] =
        static_cast<unsigned char>((u >> (8 * b)) & 0xffu);
  }
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t a = bytes[i];
    const std::uint32_t b = i + 1 < bytes.size() ? bytes[i + 1] : 0u;
    const std::uint32_t c = i + 2 < bytes.size() ? bytes[i + 2] : 0u;
    const std::uint32_t w = (a << 16) | (b << 8) | c;
    out += kDigits[(w >> 18) & 63u];
    out += kDigits[(w >> 12) & 63u];
    out += i + 1 < bytes.size() ? kDigits[(w >> 6) & 63u] : '=';
    out += i + 2 < bytes.size() ? kDigits[w & 63u] : '=';
  }
  return out;
}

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

// The method's colour class on the page.
std::string kind_of(const json& plan) {
  if (!plan.value("resolved", false)) return "unresolved";
  const json& m = plan.at("chosen").at("method");
  const std::string method = m.is_string() ? m.get<std::string>() : "";
  if (method == "none") return "none";
  if (method == "delay") return "delayed";
  if (method == "speed_reduction") return "slowed";
  if (method == "space_time_plan") return "planned";
  return "translated";
}

std::vector<Vec2> outline(const analysis::Robot& r) {
  if (r.disc) return {};
  return r.body.footprint_hull();
}

// What the page is drawn from: the report and the resolved scenario beside it.
struct PlanOutputs {
  json report;
  std::string resolved_file;
  Scenario scenario;
  std::vector<analysis::Robot> robots;
  std::vector<analysis::Obstacle> obstacles;
};

PlanOutputs read_plan_outputs(const std::string& report_file) {
  PlanOutputs o;
  o.report = parse_json(report_file);
  const json& report = o.report;
  if (!report.is_object() || !report.contains("plan") || !report.contains("robots") ||
      !report.at("robots").is_array()) {
    throw InvalidInput(report_file + ": /plan: missing (not a report of collmap plan)");
  }
  const std::string resolved_file =
      (std::filesystem::path(report_file).parent_path() / "resolved.yaml").string();
  if (InputFile::inspect(resolved_file).kind != InputFile::Kind::Regular) {
    throw InvalidInput(report_file + ": a plan report; the resolved scenario beside it (" +
                       resolved_file +
                       ") is missing: the fleet viewer draws the robots from it");
  }
  o.resolved_file = resolved_file;
  o.scenario = read_scenario(resolved_file);
  if (report.at("robots").size() != o.scenario.robots.size()) {
    throw InvalidInput(report_file + ": /robots: " + std::to_string(report.at("robots").size()) +
                       " robots, but " + resolved_file + " holds " +
                       std::to_string(o.scenario.robots.size()));
  }
  o.robots = analysis::make_robots(o.scenario);
  o.obstacles = analysis::make_obstacles(o.scenario);
  return o;
}

json page_data(const std::string& report_file, const PlanOutputs& o) {
  const json& report = o.report;
  const std::string& resolved_file = o.resolved_file;
  const Scenario& scenario = o.scenario;
  const std::vector<analysis::Robot>& robots = o.robots;
  const std::vector<analysis::Obstacle>& obstacles = o.obstacles;
  const json& rows = report.at("robots");
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < robots.size(); ++i) index[robots[i].name] = i;

  double t_end = 0.0;
  for (const analysis::Robot& r : robots) {
    t_end = std::max(t_end, r.motion_timing()->arrival_time());
  }
  const double period = scenario.servo_period;
  const TimeGrid grid(period, t_end);
  // Frames every m servo samples.
  const double n = static_cast<double>(robots.size());
  std::size_t m = static_cast<std::size_t>(std::max(1.0, std::round(kFrameStep / period)));
  const auto frames_of = [&](std::size_t step) { return (grid.size() - 1) / step + 1; };
  while (n * static_cast<double>(frames_of(m)) > kMaxFramePoints) m *= 2;
  const std::size_t frames = frames_of(m);

  std::vector<float> poses(robots.size() * frames * 3);
  json names = json::array(), kinds = json::array(), radii = json::array(),
       shapes = json::array(), paths = json::array(), methods = json::array(),
       reasons = json::array(), avoided = json::array(), delays = json::array();
  double xmin = 1e300, ymin = 1e300, xmax = -1e300, ymax = -1e300;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const analysis::Robot& r = robots[i];
    const json& row = rows.at(i);
    if (row.value("name", std::string()) != r.name) {
      throw InvalidInput(report_file + ": /robots/" + std::to_string(i) + "/name: \"" +
                         row.value("name", std::string()) + "\", but robot " +
                         std::to_string(i) + " of " + resolved_file + " is " + r.name);
    }
    if (!row.contains("plan")) {
      throw InvalidInput(report_file + ": /robots/" + std::to_string(i) + "/plan: missing");
    }
    const json& plan = row.at("plan");
    names.push_back(r.name);
    kinds.push_back(kind_of(plan));
    radii.push_back(r3(r.body.radius_about_z()));
    json shape = json::array();
    for (const Vec2& v : outline(r)) shape.push_back(json::array({r3(v.x()), r3(v.y())}));
    shapes.push_back(std::move(shape));
    std::vector<Vec3> pts = r.path->linear_vertices();
    if (pts.empty()) {
      for (int k = 0; k <= 64; ++k) pts.push_back(r.path->point(k / 64.0));
    }
    json path = json::array();
    for (const Vec3& p : pts) {
      path.push_back(r3(p.x()));
      path.push_back(r3(p.y()));
      xmin = std::min(xmin, p.x());
      ymin = std::min(ymin, p.y());
      xmax = std::max(xmax, p.x());
      ymax = std::max(ymax, p.y());
    }
    paths.push_back(std::move(path));
    const json& method = plan.at("chosen").at("method");
    methods.push_back(method.is_string() ? method.get<std::string>() : "unresolved");
    reasons.push_back(plan.at("chosen").value("reason", std::string()));
    delays.push_back(plan.value("delay", 0.0));
    json av = json::array();
    for (const json& a : plan.value("avoided", json::array())) {
      const auto found = index.find(a.get<std::string>());
      if (found != index.end()) av.push_back(found->second);
    }
    avoided.push_back(std::move(av));
    const paths::Trajectory tr = r.trajectory();
    for (std::size_t f = 0; f < frames; ++f) {
      const paths::Pose p = tr.pose(grid.time(f * m));
      float* at = &poses[(f * robots.size() + i) * 3];
      at[0] = static_cast<float>(p.position.x());
      at[1] = static_cast<float>(p.position.y());
      at[2] = static_cast<float>(p.yaw);
    }
  }
  json obstacle_shapes = json::array();
  for (const analysis::Obstacle& ob : obstacles) {
    json shape = json::array();
    for (const Vec2& v : ob.body.footprint_hull()) {
      const Vec3 w = ob.placement * Vec3(v.x(), v.y(), 0.0);
      shape.push_back(json::array({r3(w.x()), r3(w.y())}));
      xmin = std::min(xmin, w.x());
      ymin = std::min(ymin, w.y());
      xmax = std::max(xmax, w.x());
      ymax = std::max(ymax, w.y());
    }
    obstacle_shapes.push_back(std::move(shape));
  }
  if (scenario.workspace) {
    xmin = std::min(xmin, scenario.workspace->min.x());
    ymin = std::min(ymin, scenario.workspace->min.y());
    xmax = std::max(xmax, scenario.workspace->max.x());
    ymax = std::max(ymax, scenario.workspace->max.y());
  }
  const json& summary = report.at("plan");
  return {{"file", report_file},
          {"servo_period", period},
          {"frame_step", period * static_cast<double>(m)},
          {"frames", frames},
          {"t_end", t_end},
          {"bounds", json::array({xmin, ymin, xmax, ymax})},
          {"names", std::move(names)},
          {"kinds", std::move(kinds)},
          {"methods", std::move(methods)},
          {"reasons", std::move(reasons)},
          {"delays", std::move(delays)},
          {"radii", std::move(radii)},
          {"shapes", std::move(shapes)},
          {"paths", std::move(paths)},
          {"avoided", std::move(avoided)},
          {"obstacles", std::move(obstacle_shapes)},
          {"all_certified", summary.value("all_certified", false)},
          {"pairs_checked", summary.value("pairs_checked", 0)},
          {"pairs_certified", summary.value("pairs_certified", 0)},
          {"poses", base64_floats(poses)}};
}

// The collision maps of the robots that avoided others: region intervals per frame
// [frame, lo, hi, ...] and s(t) per frame of the final timing.
json collision_maps(const PlanOutputs& o, const json& data) {
  const Scenario& scenario = o.scenario;
  const std::vector<analysis::Robot>& robots = o.robots;
  const std::vector<analysis::Obstacle>& obstacles = o.obstacles;
  const double period = scenario.servo_period;
  const TimeGrid grid(period, data.at("t_end").get<double>());
  const auto m = static_cast<std::size_t>(
      std::llround(data.at("frame_step").get<double>() / period));
  const std::size_t frames = data.at("frames").get<std::size_t>();
  json maps = json::object();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const json& av = data.at("avoided").at(i);
    if (av.empty() && obstacles.empty()) continue;
    analysis::Surroundings around;
    for (const json& j : av) around.higher.push_back(&robots[j.get<std::size_t>()]);
    around.obstacles = &obstacles;
    analysis::AnalysisOptions options;
    options.region.tolerance = scenario.tolerance;
    const analysis::CollisionRegion region =
        analysis::region_among(robots[i], *robots[i].path, around, grid, options);
    json cells = json::array();
    for (std::size_t f = 0; f < frames; ++f) {
      for (const Interval& iv : region.at(f * m).intervals()) {
        cells.push_back(f);
        cells.push_back(r3(iv.lo));
        cells.push_back(r3(iv.hi));
      }
    }
    if (cells.empty() && av.empty()) continue;
    const std::shared_ptr<const Timing> timing = robots[i].motion_timing();
    json s = json::array();
    for (std::size_t f = 0; f < frames; ++f) s.push_back(r3(timing->position(grid.time(f * m))));
    maps[std::to_string(i)] = {{"length", r3(robots[i].path->length())},
                               {"cells", std::move(cells)},
                               {"s", std::move(s)}};
  }
  return maps;
}

}  // namespace

bool is_plan_report(const std::string& file) {
  // A file that cannot be read or is not JSON is no plan report: read_report then says why,
  // naming the line and column.
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  const json report = json::parse(in, nullptr, false);
  return report.is_object() && report.contains("plan") && report.at("plan").is_object();
}

std::string fleet_page(const std::string& report_file) {
  const PlanOutputs outputs = read_plan_outputs(report_file);
  json data = page_data(report_file, outputs);
  data["maps"] = collision_maps(outputs, data);
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>collmap fleet viewer: " + xml_escape(report_file) + "</title>\n";
  html += "<style>\n" + view_page_style() + fleet_page_style() + "</style>\n";
  html += "<script>" + std::string(view_error_hook()) + "</script>\n";
  html += "</head>\n<body>\n";
  html += "<h1>collmap fleet viewer: " + xml_escape(report_file) + "</h1>\n<p id=\"summary\"></p>\n";
  html += "<pre id=\"errors\" hidden></pre>\n";
  html += R"html(<div id="controls">
  <button id="play" type="button">&#9654; Play</button>
  <label>time <input id="slider" type="range" min="0" max="1" step="any" value="0"></label>
  <output id="time">t = 0.00 s</output>
  <label>speed <select id="speed">
    <option value="1">1&#215;</option><option value="2">2&#215;</option>
    <option value="4" selected>4&#215;</option><option value="8">8&#215;</option>
    <option value="16">16&#215;</option></select></label>
  <label>robot <input id="robot" list="robot-names" size="12" placeholder="name or click"></label>
  <datalist id="robot-names"></datalist>
</div>
<div id="panels">
  <section class="panel"><h2>Floor</h2>
    <canvas id="floor" width="720" height="560" aria-label="robots on the floor"></canvas>
    <div class="legend" id="floor-legend"></div></section>
  <section class="panel"><h2>Collision map <span id="picked"></span></h2>
    <canvas id="map" width="560" height="400" aria-label="collision map of the picked robot"></canvas>
    <div id="map-note"></div></section>
</div>
<output id="state" hidden></output>
<output id="probe-results" hidden></output>
)html";
  html += "<script type=\"application/json\" id=\"collmap-data\">" + script_safe(data.dump()) +
          "</script>\n";
  html += "<script>\n" + fleet_page_script() + "</script>\n";
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace collmap::cli
