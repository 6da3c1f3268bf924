// SPDX-License-Identifier: MIT
#include <collmap/shapes/library_versions.hpp>

#include <assimp/version.h>
#include <fcl/config.h>

namespace collmap::shapes {

std::string geometry_library_versions() {
  return std::string("FCL ") + FCL_VERSION + ", assimp " + std::to_string(aiGetVersionMajor()) +
         "." + std::to_string(aiGetVersionMinor()) + "." + std::to_string(aiGetVersionPatch());
}

}  // namespace collmap::shapes
