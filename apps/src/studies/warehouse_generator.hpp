// SPDX-License-Identifier: MIT
// apps/studies: studies: generated scenarios, the OMPL comparison and its figures.
#pragma once

#include <collmap/core/scenario.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace collmap::cli {

/// A kind of robot the warehouse generator places: a disc (radius 0.3 m) or one of the shipped
/// meshes, with the frame and scale of data/scenarios/ (mir100_vs_jackal.yaml,
/// turtlebot_under_rbkairos.yaml).
enum class RobotKind { Disc, Mir100, Jackal, Turtlebot3 };

/// The kinds of "disc,mir100,jackal,turtlebot3" (any of them, in any order, repeats allowed).
/// Throws InvalidInput naming `--mix` for an unknown or empty item.
std::vector<RobotKind> parse_robot_mix(const std::string& text);

/// Options of the warehouse generator.
struct WarehouseOptions {
  std::size_t robots = 100;      //!< number of robots (>= 1, <= 100 000)
  std::uint64_t seed = 1;        //!< random seed: same seed, same scenario
  Policy policy = Policy::Delay; //!< policy written for every robot but the first
  double servo_period = 0.01;    //!< s
  /// Kinds of robot, taken in turn (robot i is mix[i % mix.size()]); not empty.
  std::vector<RobotKind> mix{RobotKind::Disc};
  /// Folder of the shipped meshes (data/meshes): mesh files are this folder joined with the
  /// file name, so relative to the working directory when it is relative.
  std::string mesh_folder;
};

/// A warehouse-like scenario: horizontal lanes 4 m apart crossed by vertical aisles 8 m apart,
/// the floor growing with the number of robots (about 8 m^2 of lane length per robot, so the
/// density stays the same). Each robot is a disc (radius 0.3 m) that waits at its own station
/// beside a lane, drives onto the lane, turns into an aisle, changes to a lane at most two lanes
/// away, and parks at another station of its own beside that lane, at most 12 m further along
/// in x (trips stay local, so the work per robot does not grow with the floor): stations are 1.2 m off the
/// lanes, at least 1 m apart and 1.5 m from any aisle, so parked robots never block anyone. Start delays are spread
/// over 20 s; vmax 1.0-1.5 m/s, accel 0.5-1.0 m/s^2. Mesh robots keep a fixed heading (yaw 0)
/// like the discs. Deterministic for a seed (own generator, not std distributions). Throws
/// InvalidInput for robots == 0 or > 100 000, an empty mix, and a mesh of the mix that is not a
/// file in mesh_folder.
Scenario generate_warehouse(const WarehouseOptions& options);

}  // namespace collmap::cli
