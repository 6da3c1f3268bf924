// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace collmap::test_support {

/// A two-robot scenario text: r1 a disc crossing on a fixed line, r2 with the given shape, path
/// and profile. Robot r2's shape is on line 9, its path on line 10, its profile on line 11 (tests
/// pin messages with those line numbers).
inline std::string two_robots(const std::string& shape = "{type: disc, radius: 0.3}",
                              const std::string& path = "{type: line, points: [[1, -1], [1, 1]]}",
                              const std::string& profile = "{vmax: 1, accel: 0.5}",
                              const std::string& period = "0.01") {
  return "collmap: 1\n"
         "servo_period: " + period + "\n"
         "robots:\n"
         "  - name: r1\n"
         "    shape: {type: disc, radius: 0.3}\n"
         "    path: {type: line, points: [[0, 0], [2, 0]]}\n"
         "    profile: {vmax: 1, accel: 0.5}\n"
         "  - name: r2\n"
         "    shape: " + shape + "\n"
         "    path: " + path + "\n"
         "    profile: " + profile + "\n";
}

}  // namespace collmap::test_support
