// SPDX-License-Identifier: MIT
#include "report/report_json.hpp"

#include <collmap/analysis/areas/region_outline.hpp>
#include <collmap/core/servo_timing.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace collmap::cli {
namespace {

using nlohmann::json;
using namespace collmap::analysis;

json number_or_null(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? json(*v) : json(nullptr);
}

json vec(const Vec2& v) { return json::array({v.x(), v.y()}); }

json ring_json(const std::vector<Vec2>& ring, const Vec2& shift = Vec2::Zero()) {
  json out = json::array();
  for (const Vec2& v : ring) out.push_back(vec(v + shift));
  return out;
}

// {outer: [[x, y], ...], holes: [[[x, y], ...], ...]} of any polygon with holes.
template <class Polygon>
json polygon_json(const Polygon& p) {
  json holes = json::array();
  for (const auto& h : p.holes) holes.push_back(ring_json(h));
  return {{"outer", ring_json(p.outer)}, {"holes", std::move(holes)}};
}

json box_json(const std::optional<CollisionBox>& box) {
  if (!box) return nullptr;
  return {{"t_start", box->t_start}, {"t_end", box->t_end}, {"s_min", box->s_min},
          {"s_max", box->s_max}};
}

void add_certificate(json& j, const std::optional<Certificate>& c) {
  j["certified"] = c ? json(c->certified) : json(false);
  j["min_clearance"] = c ? json(c->min_clearance) : json(nullptr);
}

json region_json(const CollisionRegion& region) {
  json samples = json::array();
  for (std::size_t k = 0; k < region.size(); ++k) {
    const IntervalSet& at = region.at(k);
    if (at.empty()) continue;
    json s = json::array();
    for (const Interval& iv : at.intervals()) s.push_back(json::array({iv.lo, iv.hi}));
    samples.push_back({{"t", region.grid().time(k)}, {"s", std::move(s)}});
  }
  json polygons = json::array();
  for (const RegionPolygon& p : region_outline(region).polygons) polygons.push_back(polygon_json(p));
  return {{"samples", std::move(samples)}, {"polygons", std::move(polygons)}};
}

json profile_json(const Timing& timing, const TimeGrid& grid) {
  json rows = json::array();
  const std::size_t n =
      std::max(grid.size(), grid.first_at_or_after(timing.arrival_time()) + 1);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = grid.time(k);
    rows.push_back(json::array({t, timing.position(t), timing.velocity(t)}));
  }
  return rows;
}

json pair_json(const PairAnalysis& p) {
  json j;
  j["high"] = p.high_name;
  j["low"] = p.low_name;
  j["collides"] = p.collides;
  j["box"] = box_json(p.box);
  j["region"] = region_json(p.region);
  json curve = json::array();
  for (const TlvstcPoint& q : p.tlvstc) curve.push_back(json::array({q.t, q.s}));
  j["tlvstc"] = std::move(curve);

  json delay = {{"paper", p.delay.paper},
                {"minimal", number_or_null(p.delay.minimal)},
                {"arrival_time", number_or_null(p.delay.arrival_time)}};
  if (!p.delay.reason.empty()) delay["reason"] = p.delay.reason;
  add_certificate(delay, p.delay.certificate);

  const SpeedReduction& sr = p.speed_reduction;
  json speed = {{"arrival_time", sr.found ? json(sr.arrival_time) : json(nullptr)},
                {"lower_bound", std::isfinite(sr.lower_bound) ? json(sr.lower_bound) : json(nullptr)},
                {"method", sr.found ? json(to_string(sr.method)) : json(nullptr)},
                {"profile", sr.timing ? profile_json(*sr.timing, p.region.grid()) : json::array()}};
  if (!sr.reason.empty()) speed["reason"] = sr.reason;
  add_certificate(speed, p.speed_reduction_certificate);

  json translations = json::array();
  for (const TranslationAvoidance& t : p.translations) {
    json tj = {{"case", case_number(t.which)},
               {"direction", vec(t.direction)},
               {"paper_distance", t.paper_distance},
               {"exact_distance", number_or_null(t.exact_distance)}};
    if (!t.reason.empty()) tj["reason"] = t.reason;
    add_certificate(tj, t.certificate);
    tj["certified_distance"] = number_or_null(t.certified_distance);
    translations.push_back(std::move(tj));
  }
  json optimal = {{"vector", p.optimal.found ? vec(p.optimal.vector) : json(nullptr)},
                  {"distance", p.optimal.found ? json(p.optimal.distance) : json(nullptr)}};
  if (!p.optimal.reason.empty()) optimal["reason"] = p.optimal.reason;
  add_certificate(optimal, p.optimal.certificate);
  optimal["certified_vector"] = p.optimal.certified_vector ? vec(*p.optimal.certified_vector)
                                                           : json(nullptr);
  optimal["certified_distance"] =
      p.optimal.certified_vector ? json(p.optimal.certified_vector->norm()) : json(nullptr);

  json outcomes = json::array();
  for (const MethodOutcome& o : p.chosen.outcomes) {
    outcomes.push_back({{"method", to_string(o.method)},
                        {"accepted", o.accepted},
                        {"cost", o.accepted ? json(o.cost) : json(nullptr)},
                        {"reason", o.reason}});
  }
  const bool chose = p.chosen.method.has_value();
  json chosen = {{"method", chose ? json(to_string(*p.chosen.method)) : json(nullptr)},
                 {"reason", p.chosen.reason},
                 {"cost", chose ? json(p.chosen.cost) : json(nullptr)},
                 {"outcomes", std::move(outcomes)}};
  if (p.chosen.path && p.chosen.timing) {
    json pts = json::array();
    for (const Vec3& v : p.chosen.path->linear_vertices()) pts.push_back(json::array({v.x(), v.y(), v.z()}));
    chosen["path"] = std::move(pts);
    chosen["arrival_time"] = p.chosen.timing->arrival_time();
    chosen["profile"] = profile_json(*p.chosen.timing, p.region.grid());
    add_certificate(chosen, p.chosen.certificate);
  }
  j["avoidance"] = {{"time_delay", std::move(delay)},
                    {"speed_reduction", std::move(speed)},
                    {"translations", std::move(translations)},
                    {"optimal_translation", std::move(optimal)},
                    {"chosen", std::move(chosen)}};
  j["certified"] = p.certificate.certified;
  j["min_clearance"] = p.certificate.min_clearance;
  return j;
}

json areas_json(const CollisionArea& a, const Vec2& low_start) {
  json j;
  j["frame"] = "translation";
  j["status"] = a.status == AreaStatus::Computed ? "computed" : "not_planar";
  if (a.status != AreaStatus::Computed) j["reason"] = a.reason;
  j["window"] = json::array({a.window[0], a.window[1], a.window[2], a.window[3]});
  j["tolerance"] = a.tolerance;
  json collision = json::array(), free = json::array();
  for (const AreaPolygon& p : a.collision) collision.push_back(polygon_json(p));
  for (const FreeArea& f : a.free) {
    json item = polygon_json(f.polygon);
    item["passes_first"] = to_string(f.passes_first);
    item["sample"] = vec(f.sample);
    item["start_points"] = ring_json(f.polygon.outer, low_start);
    free.push_back(std::move(item));
  }
  j["collision"] = std::move(collision);
  j["free"] = std::move(free);
  j["collision_size"] = a.collision_size();
  j["free_size"] = a.free_size();
  j["optimal_translation"] = vec(a.nearest_free());
  return j;
}

json report(const Scenario& scenario, const ScenarioAnalysis& result);

}  // namespace

std::string report_json(const Scenario& scenario, const ScenarioAnalysis& result) {
  return report(scenario, result).dump(1) + "\n";
}

std::string report_json(const Scenario& scenario, const ScenarioAnalysis& result,
                        const std::vector<std::optional<CollisionArea>>& areas,
                        const std::vector<Vec2>& low_starts) {
  json j = report(scenario, result);
  for (std::size_t i = 0; i < areas.size() && i < j["pairs"].size(); ++i) {
    if (areas[i]) j["pairs"][i]["areas"] = areas_json(*areas[i], low_starts.at(i));
  }
  return j.dump(1) + "\n";
}

namespace {

json report(const Scenario& scenario, const ScenarioAnalysis& result) {
  json j;
  j["schema"] = "collmap.report/1";
  j["scenario"] = scenario.source;
  j["servo_period"] = result.servo_period;
  json robots = json::array();
  for (const RobotSummary& r : result.robots) {
    json path = json::array(), footprint = json::array(), trajectory = json::array();
    for (const Vec3& p : r.path) path.push_back(json::array({p.x(), p.y(), p.z()}));
    for (const Vec2& p : r.footprint) footprint.push_back(vec(p));
    for (const auto& q : r.trajectory) trajectory.push_back(json::array({q[0], q[1], q[2], q[3], q[4]}));
    robots.push_back({{"name", r.name}, {"length", r.length}, {"duration", r.duration},
                      {"arrival_time", r.arrival_time}, {"shape", r.shape},
                      {"path", std::move(path)}, {"footprint", std::move(footprint)},
                      {"trajectory", std::move(trajectory)}});
  }
  j["robots"] = std::move(robots);
  json obstacles = json::array();
  for (const ObstacleSummary& o : result.obstacles) {
    json footprint = json::array();
    for (const Vec2& p : o.footprint) footprint.push_back(vec(p));
    obstacles.push_back({{"name", o.name}, {"footprint", std::move(footprint)}});
  }
  j["obstacles"] = std::move(obstacles);
  json pairs = json::array();
  for (const PairAnalysis& p : result.pairs) pairs.push_back(pair_json(p));
  j["pairs"] = std::move(pairs);
  return j;
}

}  // namespace

std::string study_json(const Scenario& scenario, const std::string& high, const std::string& low,
                       const std::vector<VelocityStudyRow>& rows) {
  json j;
  j["schema"] = "collmap.study/1";
  j["scenario"] = scenario.source;
  j["high"] = high;
  j["low"] = low;
  json out = json::array();
  for (const VelocityStudyRow& r : rows) {
    json paper = json::array(), exact = json::array();
    for (std::size_t i = 0; i < 4; ++i) {
      paper.push_back(r.paper[i]);
      exact.push_back(number_or_null(r.exact[i]));
    }
    out.push_back({{"factor", r.factor},
                   {"collides", r.collides},
                   {"box", box_json(r.box)},
                   {"paper_distances", std::move(paper)},
                   {"exact_distances", std::move(exact)},
                   {"preferred_case", r.preferred_case == 0 ? json(nullptr) : json(r.preferred_case)}});
  }
  j["rows"] = std::move(out);
  return j.dump(1) + "\n";
}

std::string study_csv(const std::vector<VelocityStudyRow>& rows) {
  std::ostringstream os;
  os << std::setprecision(10);
  os << "factor,collides,t_start,t_end,s_min,s_max,paper_d1,paper_d2,paper_d3,paper_d4,"
        "exact_d1,exact_d2,exact_d3,exact_d4,preferred_case\n";
  for (const VelocityStudyRow& r : rows) {
    os << r.factor << ',' << (r.collides ? "true" : "false");
    if (r.box) {
      os << ',' << r.box->t_start << ',' << r.box->t_end << ',' << r.box->s_min << ','
         << r.box->s_max;
    } else {
      os << ",,,,";
    }
    for (double d : r.paper) os << ',' << d;
    for (const auto& d : r.exact) {
      os << ',';
      if (d) os << *d;
    }
    os << ',';
    if (r.preferred_case != 0) os << r.preferred_case;
    os << '\n';
  }
  return os.str();
}

}  // namespace collmap::cli
