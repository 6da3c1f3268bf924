// SPDX-License-Identifier: MIT
// Every seed of tests/fuzz/corpus/<harness>/ and every past finding of
// tests/fuzz/regressions/<harness>/ through the fuzz harnesses' bodies: each must be accepted or
// refused with InvalidInput, without a crash (under ./build.sh sanitize: without a report).
#include "fuzz/fuzz_inputs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace collmap::fuzz {
namespace {

namespace fs = std::filesystem;

/// The files of tests/fuzz/<folder>/<harness>, sorted (none when the folder does not exist).
std::vector<fs::path> inputs(const std::string& folder, const std::string& harness) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(COLLMAP_FUZZ_DIR) / folder / harness;
  if (!fs::is_directory(dir)) return out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file()) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::uint8_t> bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in),
                                   std::istreambuf_iterator<char>());
}

/// Runs every input of the harness; returns how many there were.
template <typename Harness>
std::size_t replay(const std::string& folder, const std::string& harness, Harness run) {
  const std::vector<fs::path> files = inputs(folder, harness);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::vector<std::uint8_t> data = bytes_of(file);
    EXPECT_NO_THROW(run(data.data(), data.size()));
  }
  return files.size();
}

TEST(FuzzReplayTest, ScenarioSeedsAndFindingsAreReadOrRefused) {
  EXPECT_GE(replay("corpus", "scenario", scenario_input), 10u);
  replay("regressions", "scenario", scenario_input);
}

TEST(FuzzReplayTest, MeshSeedsAndFindingsAreLoadedOrRefused) {
  EXPECT_GE(replay("corpus", "mesh", mesh_input), 5u);
  replay("regressions", "mesh", mesh_input);
}

TEST(FuzzReplayTest, ReportSeedsAndFindingsAreReadOrRefused) {
  EXPECT_GE(replay("corpus", "report", report_input), 2u);
  replay("regressions", "report", report_input);
}

TEST(FuzzReplayTest, MeshSelectorCoversTheDocumentedFormats) {
  // The seed files start with the selector byte of their format; pin the mapping they rely on.
  EXPECT_STREQ(mesh_extension(0), ".stl");
  EXPECT_STREQ(mesh_extension(1), ".obj");
  EXPECT_STREQ(mesh_extension(2), ".ply");
  EXPECT_STREQ(mesh_extension(3), ".dae");
  EXPECT_STREQ(mesh_extension(4), ".gltf");
  EXPECT_STREQ(mesh_extension(5), ".glb");
  EXPECT_STREQ(mesh_extension(6), ".off");
  EXPECT_STREQ(mesh_extension(7), ".stl");
  EXPECT_STREQ(mesh_extension(0x80), ".stl");  // the high bit picks the convex hull model
  EXPECT_STREQ(mesh_extension(0x81), ".obj");
}

}  // namespace
}  // namespace collmap::fuzz
