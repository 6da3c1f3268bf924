// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/scenario.hpp>
#include <collmap/paths/path.hpp>

namespace collmap::paths {

/// Builds the path a scenario describes. Throws InvalidInput (naming spec.where) for a path of
/// zero length, too few points or a type that is not supported.
PathPtr make_path(const PathSpec& spec);

}  // namespace collmap::paths
