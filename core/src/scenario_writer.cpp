// SPDX-License-Identifier: MIT
// Writes scenarios as version-1 YAML. Numbers are written in their shortest form that reads back
// to the same double (never more than max_digits10 significant digits), so
// parse_scenario(format_scenario(s)) gives back s.
#include <collmap/core/scenario.hpp>

#include <cmath>
#include <cstdio>
#include <optional>
#include <filesystem>
#include <string>
#include <system_error>

namespace collmap {
namespace {

/// A double in the shortest text that reads back to it exactly; always with a '.' or an
/// exponent marked "1.0e-06" style, so that YAML 1.1 readers also see a float.
std::string number(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  std::string out = number_text(x);
  const auto e = out.find('e');
  if (e != std::string::npos && out.find('.') == std::string::npos) out.insert(e, ".0");
  return out;
}

bool plain_safe_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.' || c == '/';
}

bool looks_like_number(const std::string& s) {
  std::size_t i = (s[0] == '+' || s[0] == '-') ? 1 : 0;
  if (i < s.size() && s[i] == '.') ++i;
  return i < s.size() && s[i] >= '0' && s[i] <= '9';
}

/// A string as a YAML scalar: plain when that reads back as the same string in any YAML reader,
/// double-quoted otherwise.
std::string quoted(const std::string& s) {
  bool plain = !s.empty() && s[0] != '-' && !looks_like_number(s);
  for (char c : s) plain = plain && plain_safe_char(c);
  if (plain) {
    std::string lower;
    for (char c : s) lower += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    for (const char* word : {"null", "true", "false", "yes", "no", "on", "off", "y", "n"}) {
      if (lower == word) plain = false;
    }
    if (lower.find(".inf") != std::string::npos || lower.find(".nan") != std::string::npos) {
      plain = false;
    }
  }
  if (plain) return s;
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned>(u));
      out += hex;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string xy(const Vec2& p) { return "[" + number(p.x()) + ", " + number(p.y()) + "]"; }

std::string xyz(const Vec3& p) {
  return "[" + number(p.x()) + ", " + number(p.y()) + ", " + number(p.z()) + "]";
}

/// [x, y] when z is +0, [x, y, z] otherwise.
std::string point(const Vec3& p) {
  if (p.z() == 0.0 && !std::signbit(p.z())) return xy(Vec2(p.x(), p.y()));
  return xyz(p);
}

/// A path as written into a file in `folder`: relative to that folder, unless it was written as
/// an absolute path or no folder is given (then as stored).
std::string relative_path(const std::string& path, bool absolute,
                          const std::optional<std::filesystem::path>& folder) {
  namespace fs = std::filesystem;
  if (!folder || absolute) return path;
  const fs::path file = fs::absolute(fs::path(path)).lexically_normal();
  const fs::path rel = file.lexically_relative(fs::absolute(*folder).lexically_normal());
  return rel.empty() ? file.string() : rel.generic_string();
}

/// The mesh or URDF file of s as written into a file in `folder` (see relative_path).
std::string mesh_file(const ShapeSpec& s, const std::optional<std::filesystem::path>& folder) {
  return relative_path(s.file, s.file_absolute, folder);
}

std::string shape(const ShapeSpec& s, const std::optional<std::filesystem::path>& folder) {
  std::string out = std::string("{type: ") + to_string(s.type);
  const std::string height = ", height: " + number(s.height);
  switch (s.type) {
    case ShapeSpec::Type::Disc:
    case ShapeSpec::Type::Cylinder:
    case ShapeSpec::Type::Capsule:
      out += ", radius: " + number(s.radius) + height;
      break;
    case ShapeSpec::Type::Sphere:
      out += ", radius: " + number(s.radius);
      break;
    case ShapeSpec::Type::Box:
      out += ", size: " + xyz(s.size);
      break;
    case ShapeSpec::Type::Polygon: {
      out += ", points: [";
      for (std::size_t i = 0; i < s.points.size(); ++i) {
        out += (i > 0 ? ", " : "") + xy(s.points[i]);
      }
      out += "]" + height;
      break;
    }
    case ShapeSpec::Type::Mesh:
      out += ", file: " + quoted(mesh_file(s, folder)) + ", scale: " + number(s.scale) +
             ", offset: " + xyz(s.offset) + ", rpy_deg: " + xyz(s.rpy_deg);
      if (s.convex_hull_model) out += ", collision: convex_hull";
      break;
    case ShapeSpec::Type::Urdf:
      out += ", file: " + quoted(mesh_file(s, folder));
      if (!s.link.empty()) out += ", link: " + quoted(s.link);
      if (!s.package_paths.empty()) {
        out += ", package_paths: [";
        for (std::size_t i = 0; i < s.package_paths.size(); ++i) {
          const std::string& dir = s.package_paths[i];
          // Relative to the folder as the file is, unless the file was written absolute.
          out += (i > 0 ? ", " : "") + quoted(relative_path(dir, s.file_absolute, folder));
        }
        out += "]";
      }
      break;
  }
  return out + "}";
}

std::string path(const PathSpec& p) {
  std::string out = std::string("{type: ") + to_string(p.type);
  if (p.type == PathSpec::Type::Arc) {
    out += ", center: " + point(p.center) + ", radius: " + number(p.radius) +
           ", start_deg: " + number(p.start_deg) + ", end_deg: " + number(p.end_deg);
  } else {
    out += ", points: [";
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      out += (i > 0 ? ", " : "") + point(p.points[i]);
    }
    out += "]";
  }
  return out + "}";
}

std::string numbers(const std::vector<double>& xs) {
  std::string out = "[";
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i > 0 ? ", " : "") + number(xs[i]);
  return out + "]";
}

std::string profile(const ProfileSpec& p) {
  if (p.type == ProfileSpec::Type::Servo) {
    const std::string delay =
        p.start_delay != 0.0 ? ", start_delay: " + number(p.start_delay) : std::string();
    return "{type: servo, vmax: " + number(p.vmax) + ", accel: " + number(p.accel) + delay +
           ", period: " + number(p.period) + ",\n      s: " + numbers(p.s) + ",\n      v: " +
           numbers(p.v) + "}";
  }
  return "{type: trapezoidal, vmax: " + number(p.vmax) + ", accel: " + number(p.accel) +
         ", start_delay: " + number(p.start_delay) + "}";
}

std::string heading(const HeadingSpec& h) {
  if (h.mode == HeadingSpec::Mode::Tangent) return "{mode: tangent}";
  return "{mode: fixed, yaw_deg: " + number(h.yaw_deg) + "}";
}

}  // namespace

namespace {

// The scenario's text, mesh files relative to `folder` (see mesh_file).
std::string scenario_text(const Scenario& scenario,
                          const std::optional<std::filesystem::path>& folder) {
  std::string out;
  out.reserve(400 * scenario.robots.size() + 200 * scenario.obstacles.size() + 200);
  out += "collmap: 1\n";
  out += "servo_period: " + number(scenario.servo_period) + "\n";
  out += "tolerance: " + number(scenario.tolerance) + "\n";
  if (scenario.padding != 0.0) out += "padding: " + number(scenario.padding) + "\n";
  if (scenario.workspace) {
    out += "workspace: {min: [" + number(scenario.workspace->min.x()) + ", " +
           number(scenario.workspace->min.y()) + "], max: [" + number(scenario.workspace->max.x()) +
           ", " + number(scenario.workspace->max.y()) + "]}\n";
  }
  out += scenario.robots.empty() ? "robots: []\n"
                                 : "robots:  # priority order: first = highest\n";
  for (const RobotSpec& r : scenario.robots) {
    out += "  - name: " + quoted(r.name) + "\n";
    out += "    shape: " + shape(r.shape, folder) + "\n";
    out += "    path: " + path(r.path) + "\n";
    out += "    profile: " + profile(r.profile) + "\n";
    out += "    heading: " + heading(r.heading) + "\n";
    if (r.policy != Policy::Auto) out += std::string("    policy: ") + to_string(r.policy) + "\n";
    const LimitsSpec defaults;
    if (r.limits.max_delay != defaults.max_delay ||
        r.limits.max_translation != defaults.max_translation) {
      out += "    limits: {max_delay: " + number(r.limits.max_delay) +
             ", max_translation: " + number(r.limits.max_translation) + "}\n";
    }
    if (r.padding) out += "    padding: " + number(*r.padding) + "\n";
  }
  if (scenario.obstacles.empty()) {
    out += "obstacles: []\n";
  } else {
    out += "obstacles:\n";
    for (const ObstacleSpec& o : scenario.obstacles) {
      out += "  - name: " + quoted(o.name) + "\n";
      out += "    shape: " + shape(o.shape, folder) + "\n";
      out += "    position: " + point(o.position) + "\n";
      out += "    yaw_deg: " + number(o.yaw_deg) + "\n";
      if (o.padding) out += "    padding: " + number(*o.padding) + "\n";
    }
  }
  return out;
}

}  // namespace

std::string format_scenario(const Scenario& scenario) {
  return scenario_text(scenario, std::nullopt);
}

std::string format_scenario_for(const Scenario& scenario, const std::string& file) {
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  return scenario_text(scenario, folder.empty() ? std::filesystem::path(".") : folder);
}

}  // namespace collmap
