// SPDX-License-Identifier: MIT
#include <collmap/analysis/library_versions.hpp>

#include <CGAL/version.h>
#include <ompl/config.h>

namespace collmap::analysis {

std::string analysis_library_versions() {
  return std::string("CGAL ") + CGAL_VERSION_STR + ", OMPL " +
         std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION);
}

}  // namespace collmap::analysis
