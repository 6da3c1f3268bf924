// SPDX-License-Identifier: MIT
// The fuzz harnesses' bodies, one function per reader, shared by the libFuzzer executables
// (tests/fuzz/*_fuzzer.cpp, ./build.sh fuzz) and the corpus replay test (fuzz_replay_test.cpp),
// which runs every seed and every past finding through them in the ordinary test suite.
//
// Each takes one input and returns normally when the reader either accepts it or refuses it with
// collmap::InvalidInput; anything else (another exception, a crash, a sanitizer report) escapes
// and is a finding.
#pragma once

#include <cstddef>
#include <cstdint>

namespace collmap::fuzz {

/// Scenario text through parse_scenario; an accepted scenario must also survive
/// format_scenario and read back with the same robots.
void scenario_input(const std::uint8_t* data, std::size_t size);

/// A mesh file through Body::from_spec (assimp loading, hull, BVH). The first byte picks the
/// file extension (its low 7 bits: STL, OBJ, PLY, COLLADA, glTF, GLB, OFF) and the collision
/// model (its high bit: convex hull); the rest is the file.
void mesh_input(const std::uint8_t* data, std::size_t size);

/// Report text through parse_report and, when its first byte is odd, study text through
/// parse_study (the readers of `collmap plot` and `collmap view`).
void report_input(const std::uint8_t* data, std::size_t size);

/// The extension mesh_input gives a file whose first byte is `selector` (".stl", ...).
const char* mesh_extension(std::uint8_t selector);

}  // namespace collmap::fuzz
