// SPDX-License-Identifier: MIT
// The reproducers of crashes, hangs and memory blow-ups inside the documented limits, run through
// the collmap command: each ends at once with exit code 2 and a message naming the value to
// change (or, for values that are only suspicious, a warning on stderr and a normal run).
#include "cli/cli.hpp"

#include "apps/cli_run.hpp"
#include "support/temp_folder.hpp"
#include "support/two_robots.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/stat.h>

namespace collmap::cli {
namespace {

using test_support::TempFolder;
namespace fs = std::filesystem;

using test_support::two_robots;

/// Runs `collmap <command> FILE --out DIR/out` on the scenario file and expects exit code 2,
/// nothing on stdout, nothing written and exactly "collmap: " + message on stderr.
void expect_refused(const std::string& command, const TempFolder& dir, const std::string& file,
                    const std::string& message) {
  SCOPED_TRACE(command);
  const CliRun r = run_collmap({command, file, "--out", dir.file("out")});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_EQ(r.err, "collmap: " + message + "\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

/// Writes yaml as DIR/s.yaml and expects `analyze` to refuse it with "<file>" + message (and,
/// with all_commands, `areas`, `study velocity` and `compare` too, which names the scenario).
void expect_analyze_refuses(const std::string& yaml, const std::string& message,
                            bool all_commands = false) {
  const TempFolder dir("apps_limits");
  const std::string file = dir.write("s.yaml", yaml);
  expect_refused("analyze", dir, file, file + message);
  if (!all_commands) return;
  expect_refused("areas", dir, file, file + message);
  expect_refused("compare", dir, file, "s: " + file + message);
  SCOPED_TRACE("study velocity");
  const CliRun r = run_collmap({"study", "velocity", file, "--out", dir.file("out")});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_EQ(r.err, "collmap: " + file + message + "\n");
}

const std::string kBudget = "over the budget of 1500000 (what fits in 2 GB and about a minute)";
const std::string kRows =
    "(1 per robot and disc pair, 25 per other pair of parts, plus 5 per obstacle and 1 per 200 "
    "mesh triangles)";

// --- Uncaught std::bad_alloc at 3.2-3.6 GB before ----------------------------------------------

TEST(CliLimitsTest, StartDelayOfTenMillionSamples) {
  expect_analyze_refuses(
      two_robots("{type: disc, radius: 0.3}", "{type: line, points: [[1, -1], [1, 1]]}",
                 "{vmax: 1, accel: 0.5, start_delay: 1e5}"),
      ":11: robots[1].profile.start_delay: 100000 s makes r2 arrive at 100004 s; at servo_period "
      "0.01 s that is 10000401 samples, and an analysis of 2 robots and 1 pair holds 3 rows per "
      "sample " +
          kRows + ": 30001203 sample rows, " + kBudget + ": shorten it or lengthen servo_period",
      true);
}

TEST(CliLimitsTest, TinyAcceleration) {
  expect_analyze_refuses(
      two_robots("{type: disc, radius: 0.3}", "{type: line, points: [[1, -1], [1, 1]]}",
                 "{vmax: 1, accel: 1e-9}"),
      ":11: robots[1].profile.accel: 1e-09 m/s^2 makes r2 take 89442.7 s over its 2 m path; at "
      "servo_period 0.01 s that is 8944273 samples, and an analysis of 2 robots and 1 pair holds "
      "3 rows per sample " +
          kRows + ": 26832819 sample rows, " + kBudget + ": raise it or lengthen servo_period");
}

TEST(CliLimitsTest, TinySpeed) {
  // 2 m at 1e-7 m/s: 2e7 s, 2e9 samples (past the grid's own limit of 5e7).
  expect_analyze_refuses(
      two_robots("{type: disc, radius: 0.3}", "{type: line, points: [[1, -1], [1, 1]]}",
                 "{vmax: 1e-7, accel: 0.5}"),
      ":11: robots[1].profile.vmax: 1e-07 m/s makes r2 take 2e+07 s over its 2 m path; at "
      "servo_period 0.01 s that is 2000000002 samples, and an analysis of 2 robots and 1 pair "
      "holds 3 rows per sample " +
          kRows + ": 6000000006 sample rows, " + kBudget + ": raise it or lengthen servo_period");
}

// --- SIGSEGV inside CGAL, and over 2 GB, in `areas` ---------------------------------------------

TEST(CliLimitsTest, AreasWithHugeBodies) {
  const TempFolder dir("apps_limits");
  const std::string box = dir.write("box.yaml", two_robots("{type: box, size: [1e10, 1e10, 1]}"));
  expect_refused("areas", dir, box,
                 box + ":9: robots[1].shape.size[0]: must be a number from 0.001 to 1000 m (the "
                       "sizes of bodies collmap takes), got 1e10");
  const std::string disc = dir.write("disc.yaml", two_robots("{type: disc, radius: 1e9}"));
  expect_refused("areas", dir, disc,
                 disc + ":9: robots[1].shape.radius: must be a number from 0.001 to 1000 m (the "
                        "sizes of bodies collmap takes), got 1e9");
}

TEST(CliLimitsTest, AreasWithATooFineTolerance) {
  // 3.9 GB and 171 s before, then "analysis failed".
  const TempFolder dir("apps_limits");
  const std::string file = dir.write("s.yaml", two_robots());
  const CliRun r = run_collmap({"areas", file, "--tolerance", "1e-12", "--out", dir.file("out")});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_EQ(r.err, "collmap: --tolerance: 1e-12 m is too fine for the round bodies of " + file +
                       " (0.6 m summed radius): their polygon would need more than 8192 vertices; "
                       "use at least 1.35043e-07 m\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

// --- Hangs of more than a minute before ----------------------------------------------------------

TEST(CliLimitsTest, ThinBodies) {
  expect_analyze_refuses(two_robots("{type: box, size: [1e-12, 1e-12, 1]}"),
                         ":9: robots[1].shape.size[0]: must be a number from 0.001 to 1000 m (the "
                         "sizes of bodies collmap takes), got 1e-12");
  expect_analyze_refuses(two_robots("{type: polygon, points: [[0, 0], [0.5, 0], [0.5, 1e-9]]}"),
                         ":9: robots[1].shape.points: polygon is 1e-09 m wide across "
                         "points[0]-points[1]; the thinnest body collmap takes is 0.001 m");
}

/// A binary STL of the box [0, s]^3 (12 triangles).
std::string stl_box(float s) {
  const std::array<std::array<float, 3>, 8> v = {{{0, 0, 0}, {0, 0, s}, {0, s, 0}, {0, s, s},
                                                  {s, 0, 0}, {s, 0, s}, {s, s, 0}, {s, s, s}}};
  const int faces[12][3] = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                            {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  std::string out(80, '\0');
  const std::uint32_t n = 12;
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& f : faces) {
    const float normal[3] = {0, 0, 0};
    out.append(reinterpret_cast<const char*>(normal), sizeof normal);
    for (int k : f) {
      out.append(reinterpret_cast<const char*>(v[static_cast<std::size_t>(k)].data()), 12);
    }
    out.append(2, '\0');
  }
  return out;
}

TEST(CliLimitsTest, ThinMesh) {
  const TempFolder dir("apps_limits");
  const std::string stl = dir.write("tiny.stl", stl_box(1e-9f));
  const std::string file = dir.write("s.yaml", two_robots("{type: mesh, file: tiny.stl}"));
  expect_refused("analyze", dir, file,
                 file + ":9: robots[1].shape.scale: mesh file '" + stl +
                     "' is 1e-09 m thick in x (scale 1); bodies are at least 0.001 m thick (or "
                     "flat)");
}

TEST(CliLimitsTest, SplinePointFarAway) {
  expect_analyze_refuses(two_robots("{type: disc, radius: 0.3}",
                                    "{type: spline, points: [[1, -1], [1, 0], [1e300, 1]]}"),
                         ":10: robots[1].path.points[2][0]: must be a number from -1e6 to 1e6 m "
                         "(the range of coordinates), got 1e300");
}

TEST(CliLimitsTest, ArcOfAMillionDegrees) {
  expect_analyze_refuses(two_robots("{type: disc, radius: 0.3}",
                                    "{type: arc, center: [1, 0], radius: 1, start_deg: 0, end_deg: "
                                    "1e6}"),
                         ":10: robots[1].path.end_deg: must be a number from -3600 to 3600 degrees "
                         "(ten turns), got 1e6");
}

TEST(CliLimitsTest, ServoPeriodOfAMicrosecond) {
  expect_analyze_refuses(
      two_robots("{type: disc, radius: 0.3}", "{type: line, points: [[1, -1], [1, 1]]}",
                 "{vmax: 1, accel: 0.5}", "1e-6"),
      ":2: servo_period: 1e-06 s over the latest arrival (4 s) makes 4000001 samples; an "
      "analysis of 2 robots and 1 pair holds 3 rows per sample " +
          kRows + ": 12000003 sample rows, " + kBudget + ": lengthen servo_period");
}

TEST(CliLimitsTest, MappingOfAHundredThousandKeys) {
  // The duplicate-key check was quadratic: 13 s for 100 000 keys.
  std::string yaml = two_robots() + "    limits:\n";
  for (int i = 0; i < 100'000; ++i) yaml += "      k" + std::to_string(i) + ": 1\n";
  expect_analyze_refuses(yaml, ":13: robots[1].limits: unknown key 'k0'");
}

TEST(CliLimitsTest, ScenarioThatIsAFifo) {
  // Opening a FIFO blocks until something writes to it.
  const TempFolder dir("apps_limits");
  const std::string file = dir.file("fifo.yaml");
  ASSERT_EQ(mkfifo(file.c_str(), 0600), 0);
  expect_refused("analyze", dir, file,
                 file + ": cannot read the scenario file (a FIFO, not a regular file)");
  expect_refused("plan", dir, file,
                 file + ": cannot read the scenario file (a FIFO, not a regular file)");
}

TEST(CliLimitsTest, MeshFileThatIsAFifo) {
  const TempFolder dir("apps_limits");
  const std::string stl = dir.file("pipe.stl");
  ASSERT_EQ(mkfifo(stl.c_str(), 0600), 0);
  const std::string file = dir.write("s.yaml", two_robots("{type: mesh, file: pipe.stl}"));
  expect_refused("analyze", dir, file,
                 file + ":9: robots[1].shape.file: mesh file '" + stl +
                     "' is a FIFO, not a regular file");
}

// --- Over 2 GB before ----------------------------------------------------------------------------

/// A sparse binary STL whose header declares `triangles` and whose size matches (its bytes are
/// not written: the file is refused before they are read).
std::string sparse_stl(const TempFolder& dir, const std::string& name, std::uint32_t triangles) {
  std::string header(80, '\0');
  header.append(reinterpret_cast<const char*>(&triangles), 4);
  const std::string file = dir.write(name, header);
  fs::resize_file(file, 84 + 50 * std::uintmax_t{triangles});
  return file;
}

TEST(CliLimitsTest, HugeStlFiles) {
  const TempFolder dir("apps_limits");
  // 512 MiB, 10.7 M triangles: over the byte limit.
  const std::string big = sparse_stl(dir, "big.stl", 10'737'417);
  const std::string a = dir.write("a.yaml", two_robots("{type: mesh, file: big.stl}"));
  expect_refused("analyze", dir, a,
                 a + ":9: robots[1].shape.file: mesh file '" + big +
                     "' has 536870934 bytes; the limit is 134217728");
  // 2 M triangles in 100 MB: within the byte limit, counted from the header before reading
  // (a 2 M-triangle mesh took 1.6 GB to build and over 10 minutes to analyse against a disc).
  const std::string many = sparse_stl(dir, "many.stl", 2'000'000);
  const std::string b = dir.write("b.yaml", two_robots("{type: mesh, file: many.stl}"));
  expect_refused("analyze", dir, b,
                 b + ":9: robots[1].shape.file: mesh file '" + many +
                     "' holds 2000000 faces (counted before reading it); the limit for one mesh "
                     "is 500000 triangles");
}

// --- Misleading messages before ------------------------------------------------------------------

TEST(CliLimitsTest, MeshSymlinkLoop) {
  const TempFolder dir("apps_limits");
  const std::string stl = dir.file("loop.stl");
  fs::create_symlink("loop.stl", stl);
  const std::string file = dir.write("s.yaml", two_robots("{type: mesh, file: loop.stl}"));
  expect_refused("analyze", dir, file,
                 file + ":9: robots[1].shape.file: mesh file '" + stl +
                     "' is a symbolic link loop");
}

TEST(CliLimitsTest, NestingAThousandDeep) {
  expect_analyze_refuses("collmap: 1\nrobots: " + std::string(1000, '[') + std::string(1000, ']') +
                             "\n",
                         ":2: lists and maps are nested more than 32 levels deep (a scenario "
                         "nests at most 6)");
}

// --- Warnings: accepted, said on stderr ----------------------------------------------------------

TEST(CliLimitsTest, WarnsOfValuesThatLookLikeMistakesAndRunsOn) {
  const TempFolder dir("apps_limits");
  // r2, a 25 m wall moving far from r1, is analysed as usual.
  const std::string file = dir.write("s.yaml", two_robots("{type: box, size: [0.5, 25, 1]}",
                                                          "{type: line, points: [[100, -1], "
                                                          "[100, 1]]}",
                                                          "{vmax: 1, accel: 0.5}", "2"));
  const CliRun r = run_collmap({"analyze", file, "--out", dir.file("out")});
  EXPECT_EQ(r.code, kExitDone) << r.err;
  EXPECT_EQ(r.err, "collmap: warning: " + file +
                       ":9: robots[1].shape: r2's body is 25 m across, larger than 20 m; looks "
                       "like millimetres: lengths are in metres\n"
                       "collmap: warning: " +
                       file +
                       ":2: servo_period: 2 s is longer than 1 s; what happens between samples "
                       "is checked only by the certificate\n");
  EXPECT_TRUE(fs::exists(dir.file("out/report.json")));
}

TEST(CliLimitsTest, RefusesAWorkspaceThatExcludesAStart) {
  const std::string yaml = "collmap: 1\nworkspace: {min: [0, -5], max: [10, 5]}\n" +
                           two_robots().substr(std::string("collmap: 1\n").size());
  const TempFolder dir("apps_limits");
  const std::string file = dir.write("s.yaml", yaml);
  const CliRun r = run_collmap({"analyze", file, "--out", dir.file("out")});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_EQ(r.err, "collmap: " + file +
                       ":7: robots[0].path.points[0]: r1 starts outside the workspace [0, -5] - "
                       "[10, 5]: its footprint reaches (-0.0294406, 0.298915) m\n");
  EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace collmap::cli
