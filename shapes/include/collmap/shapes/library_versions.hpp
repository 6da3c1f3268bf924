// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace collmap::shapes {

/// Versions of the geometry libraries collmap::shapes is linked with, e.g. "FCL 0.7.0, assimp 5.2.5".
std::string geometry_library_versions();

}  // namespace collmap::shapes
