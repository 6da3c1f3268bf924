// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace collmap::analysis {

/// Versions of the libraries collmap::analysis is linked with, e.g. "CGAL 5.5.1, OMPL 1.5.2".
std::string analysis_library_versions();

}  // namespace collmap::analysis
