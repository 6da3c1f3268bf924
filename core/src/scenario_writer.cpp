// SPDX-License-Identifier: MIT
#include <collmap/core/scenario.hpp>

namespace collmap {

std::string format_scenario(const Scenario&) { return {}; }

}  // namespace collmap
