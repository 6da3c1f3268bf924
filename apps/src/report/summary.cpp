// SPDX-License-Identifier: MIT
#include "report/summary.hpp"

#include <cstdio>
#include <sstream>

namespace collmap::cli {
namespace {

using namespace collmap::analysis;

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

std::string opt(const std::optional<double>& v, const char* f = "%.3f") {
  return v ? fmt(f, *v) : std::string("none");
}

// What the continuous-time check says of a result that is collision-free at the samples.
std::string check(const std::optional<Certificate>& c) {
  if (!c) return "-";
  if (c->certified) return "certified (clearance " + fmt("%.4f", c->min_clearance) + " m)";
  return "touches between samples (clearance " + fmt("%.2g", c->min_clearance) + " m)";
}

const char* case_label(int c) {
  switch (c) {
    case 1: return "+u_H";
    case 2: return "-u_H";
    case 3: return "+u_L";
    case 4: return "-u_L";
  }
  return "";
}

}  // namespace

std::string summary_text(const Scenario& scenario, const ScenarioAnalysis& result) {
  std::ostringstream os;
  os << "scenario " << (scenario.source.empty() ? "(built in)" : scenario.source) << ": "
     << result.robots.size() << " robots, servo period " << result.servo_period << " s\n";
  for (const RobotSummary& r : result.robots) {
    os << "  " << r.name << ": path " << fmt("%.3f", r.length) << " m, travel time "
       << fmt("%.2f", r.duration) << " s, arrival " << fmt("%.2f", r.arrival_time) << " s\n";
  }
  for (const PairAnalysis& p : result.pairs) {
    os << "\npair " << p.high_name << " (high) / " << p.low_name << " (low): "
       << (p.collides ? "COLLIDES" : "no collision") << "\n";
    if (p.box) {
      os << "  collision box        t " << fmt("%.2f", p.box->t_start) << " .. "
         << fmt("%.2f", p.box->t_end) << " s, s " << fmt("%.3f", p.box->s_min) << " .. "
         << fmt("%.3f", p.box->s_max) << " m\n";
    } else {
      os << "  collision box        none (the region is empty)\n";
    }
    if (!p.collides) {
      os << "  between samples      " << check(p.certificate) << "\n";
      continue;
    }
    os << "  time delay           paper " << fmt("%.2f", p.delay.paper) << " s, minimal "
       << (p.delay.minimal ? fmt("%.2f", *p.delay.minimal) + " s" : std::string("none"));
    if (p.delay.arrival_time) os << " -> arrival " << fmt("%.2f", *p.delay.arrival_time) << " s";
    if (!p.delay.reason.empty()) os << " (" << p.delay.reason << ")";
    if (p.delay.minimal) os << ", " << check(p.delay.certificate);
    os << "\n";
    const SpeedReduction& sr = p.speed_reduction;
    if (sr.found) {
      os << "  speed reduction      arrival " << fmt("%.2f", sr.arrival_time) << " s ("
         << to_string(sr.method) << "; no timing arrives before " << fmt("%.2f", sr.lower_bound)
         << " s), " << check(p.speed_reduction_certificate) << "\n";
    } else {
      os << "  speed reduction      none (" << sr.reason << ")\n";
    }
    os << "  translations         case  direction           paper      exact  certified\n";
    for (const TranslationAvoidance& t : p.translations) {
      const int c = case_number(t.which);
      char line[160];
      auto metres = [](const std::optional<double>& d) { return d ? opt(d) + " m" : std::string("none"); };
      std::snprintf(line, sizeof line, "                       %d %s (%6.3f, %6.3f) %8.3f m %10s %10s\n",
                    c, case_label(c), t.direction.x(), t.direction.y(), t.paper_distance,
                    metres(t.exact_distance).c_str(), metres(t.certified_distance).c_str());
      os << line;
    }
    if (p.optimal.found) {
      os << "  optimal translation  (" << fmt("%.3f", p.optimal.vector.x()) << ", "
         << fmt("%.3f", p.optimal.vector.y()) << ") m, " << fmt("%.3f", p.optimal.distance)
         << " m at the samples";
      if (p.optimal.certified_vector) {
        os << "; (" << fmt("%.3f", p.optimal.certified_vector->x()) << ", "
           << fmt("%.3f", p.optimal.certified_vector->y()) << ") m, "
           << fmt("%.3f", p.optimal.certified_vector->norm()) << " m certified";
      }
      os << "\n";
    } else {
      os << "  optimal translation  none (" << p.optimal.reason << ")\n";
    }
    os << "  chosen               "
       << (p.chosen.method ? to_string(*p.chosen.method) : "nothing") << " ("
       << p.chosen.reason << ")\n";
  }
  return os.str();
}

std::string study_text(const std::string& high, const std::string& low,
                       const std::vector<VelocityStudyRow>& rows) {
  std::ostringstream os;
  os << "velocity study: " << high << " (high) scaled by f, " << low << " (low) unchanged\n";
  os << "     f  collides   t_start   t_end |  paper d1    d2     d3     d4 |  exact d1    d2     "
        "d3     d4 | best\n";
  for (const VelocityStudyRow& r : rows) {
    char line[256];
    std::snprintf(line, sizeof line, "%6.2f  %-8s  %7s  %7s | %6.3f %6.3f %6.3f %6.3f | %6s %6s %6s %6s | %s\n",
                  r.factor, r.collides ? "yes" : "no",
                  r.box ? fmt("%.2f", r.box->t_start).c_str() : "-",
                  r.box ? fmt("%.2f", r.box->t_end).c_str() : "-", r.paper[0], r.paper[1],
                  r.paper[2], r.paper[3], opt(r.exact[0]).c_str(), opt(r.exact[1]).c_str(),
                  opt(r.exact[2]).c_str(), opt(r.exact[3]).c_str(),
                  r.preferred_case ? std::to_string(r.preferred_case).c_str() : "-");
    os << line;
  }
  return os.str();
}

}  // namespace collmap::cli
