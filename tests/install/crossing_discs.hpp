// SPDX-License-Identifier: MIT
// The scenario both consumers of the installed package (main.cpp, map_only/main.cpp) analyse, and
// how they report their checks.
#pragma once

#include <collmap/core/error.hpp>
#include <collmap/core/scenario.hpp>

#include <cstdio>
#include <exception>
#include <string>

namespace consumer {

// A disc robot of radius 0.3 m on the straight line a -> b (m) at vmax 1 m/s, accel 1 m/s^2.
inline collmap::RobotSpec disc_robot(const std::string& name, const collmap::Vec3& a,
                                     const collmap::Vec3& b) {
  collmap::RobotSpec robot;
  robot.name = name;
  robot.shape.type = collmap::ShapeSpec::Type::Disc;
  robot.shape.radius = 0.3;
  robot.path.type = collmap::PathSpec::Type::Line;
  robot.path.points = {a, b};
  robot.profile.vmax = 1.0;
  robot.profile.accel = 1.0;
  return robot;
}

// r1 (high priority) along +x, r2 along +y; both cross the origin at t = 2.5 s.
inline collmap::Scenario crossing_discs() {
  collmap::Scenario scenario;
  scenario.servo_period = 0.01;
  scenario.robots.push_back(disc_robot("r1", {-2.0, 0.0, 0.0}, {2.0, 0.0, 0.0}));
  scenario.robots.push_back(disc_robot("r2", {0.0, -2.0, 0.0}, {0.0, 2.0, 0.0}));
  return scenario;
}

// The checks that failed so far.
inline int failures = 0;

// Prints "[ok] what" or "[FAILED] what", counting the failures.
inline void check(bool ok, const char* what) {
  std::printf("  [%s] %s\n", ok ? "ok" : "FAILED", what);
  if (!ok) ++failures;
}

// Runs checks (a callable that returns false to stop early), catching what it throws; prints the
// tally and returns the exit code: 0 only when it ran to the end and every check held.
template <class Checks>
int run_checks(Checks&& checks) {
  try {
    if (!checks()) return 1;
  } catch (const collmap::Error& e) {
    std::printf("collmap error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::printf("error: %s\n", e.what());
    return 1;
  }
  if (failures != 0) {
    std::printf("%d check(s) FAILED\n", failures);
    return 1;
  }
  std::printf("all checks passed\n");
  return 0;
}

}  // namespace consumer
