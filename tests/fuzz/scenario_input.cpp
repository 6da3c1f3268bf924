// SPDX-License-Identifier: MIT
#include "fuzz/fuzz_inputs.hpp"

#include <collmap/core/error.hpp>
#include <collmap/core/scenario.hpp>

#include <stdexcept>
#include <string>

namespace collmap::fuzz {

void scenario_input(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scenario scenario;
  try {
    scenario = parse_scenario(text, "fuzz/scenario.yaml");
  } catch (const InvalidInput&) {
    return;  // refused cleanly
  }
  // What the reader accepted, the writer must write and the reader read back.
  const Scenario again = parse_scenario(format_scenario(scenario), "fuzz/scenario.yaml");
  if (again.robots.size() != scenario.robots.size() ||
      again.obstacles.size() != scenario.obstacles.size()) {
    throw std::logic_error("format_scenario did not round-trip the robots and obstacles");
  }
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    if (again.robots[i].name != scenario.robots[i].name ||
        again.robots[i].path.points.size() != scenario.robots[i].path.points.size()) {
      throw std::logic_error("format_scenario changed robot " + scenario.robots[i].name);
    }
  }
}

}  // namespace collmap::fuzz
