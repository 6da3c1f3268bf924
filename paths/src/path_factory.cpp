// SPDX-License-Identifier: MIT
#include <collmap/paths/path_factory.hpp>

#include <collmap/paths/line_path.hpp>

namespace collmap::paths {

PathPtr make_path(const PathSpec& spec) {
  try {
    switch (spec.type) {
      case PathSpec::Type::Line:
        if (spec.points.size() != 2) {
          throw InvalidInput("a line needs exactly 2 points, got " +
                             std::to_string(spec.points.size()));
        }
        return std::make_shared<LinePath>(spec.points[0], spec.points[1]);
      default:
        break;
    }
  } catch (const InvalidInput& e) {
    throw_invalid(spec.where, e.what());
  }
  throw_invalid(spec.where, std::string("path type '") + to_string(spec.type) +
                                "' is not supported yet (supported: line)");
}

}  // namespace collmap::paths
