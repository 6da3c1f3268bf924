// SPDX-License-Identifier: MIT
// Placeholder: the YAML reader is being written (see the scenario-reader work).
#include <collmap/core/scenario.hpp>

namespace collmap {

Scenario read_scenario(const std::string& file) {
  throw IoError(file + ": the scenario reader is not built yet");
}

Scenario parse_scenario(const std::string&, const std::string& name) {
  throw IoError(name + ": the scenario reader is not built yet");
}

const char* to_string(ShapeSpec::Type type) {
  switch (type) {
    case ShapeSpec::Type::Disc: return "disc";
    case ShapeSpec::Type::Box: return "box";
    case ShapeSpec::Type::Sphere: return "sphere";
    case ShapeSpec::Type::Cylinder: return "cylinder";
    case ShapeSpec::Type::Capsule: return "capsule";
    case ShapeSpec::Type::Polygon: return "polygon";
    case ShapeSpec::Type::Mesh: return "mesh";
  }
  return "?";
}

const char* to_string(PathSpec::Type type) {
  switch (type) {
    case PathSpec::Type::Line: return "line";
    case PathSpec::Type::Polyline: return "polyline";
    case PathSpec::Type::Spline: return "spline";
    case PathSpec::Type::Bezier: return "bezier";
    case PathSpec::Type::Arc: return "arc";
  }
  return "?";
}

}  // namespace collmap
