// SPDX-License-Identifier: MIT
// Fleets: mesh fleets from `collmap generate warehouse --mix`, resolved scenarios that plan again
// from any folder, parallel resolution equal to sequential, trajectories.csv, progress on stderr.
#include "cli/plan_command.hpp"

#include "apps/cli_run.hpp"
#include "cli/progress.hpp"
#include "studies/warehouse_generator.hpp"
#include "support/temp_folder.hpp"

#include <collmap/analysis/planning/plan.hpp>
#include <collmap/core/error.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace collmap::cli {
namespace {

using test_support::read_text_file;
using test_support::TempFolder;
using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

const std::string kMeshes = COLLMAP_DATA_DIR "/meshes";

/// Runs the test body in another working directory, and goes back.
class InFolder {
 public:
  explicit InFolder(const fs::path& dir) : back_(fs::current_path()) { fs::current_path(dir); }
  ~InFolder() { fs::current_path(back_); }
  InFolder(const InFolder&) = delete;
  InFolder& operator=(const InFolder&) = delete;

 private:
  fs::path back_;
};

/// The `file:` values of a scenario text, in order (plain or double-quoted, ended by `,`, `"` or
/// `}` as the generator writes them). A plain scan: std::regex trips GCC 12's
/// -Wmaybe-uninitialized under the sanitizers.
std::vector<std::string> mesh_files(const std::string& yaml) {
  std::vector<std::string> out;
  const std::string key = "file: ";
  for (std::size_t at = yaml.find(key); at != std::string::npos; at = yaml.find(key, at + 1)) {
    const bool word_start =
        at == 0 || !(std::isalnum(static_cast<unsigned char>(yaml[at - 1])) || yaml[at - 1] == '_');
    if (!word_start) continue;
    std::size_t begin = at + key.size();
    const bool quoted = begin < yaml.size() && yaml[begin] == '"';
    if (quoted) ++begin;
    const std::size_t end = yaml.find_first_of(quoted ? "\"" : ",\"}\n", begin);
    out.push_back(yaml.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
  }
  return out;
}

TEST(FleetTest, GeneratedMeshFleetPlansAndPlansAgainFromAnotherFolder) {
  const TempFolder dir("apps_fleet_round_trip");
  fs::create_directories(dir.file("in"));
  fs::create_directories(dir.file("elsewhere/deeper"));
  const std::string scenario = dir.file("in/w.yaml");
  const CliRun g = run_collmap({"generate", "warehouse", "--robots", "5", "--seed", "3", "--mix",
                                "mir100,jackal,turtlebot3", "--meshes", kMeshes, "-o", scenario});
  ASSERT_EQ(g.code, kExitDone) << g.err;
  // The mesh files are written relative to the generated file, and are found from it.
  const std::string text = read_text_file(scenario);
  const std::vector<std::string> files = mesh_files(text);
  ASSERT_EQ(files.size(), 5u) << text;
  for (const std::string& f : files) {
    EXPECT_FALSE(fs::path(f).is_absolute()) << f;
    EXPECT_TRUE(fs::is_regular_file(fs::path(dir.file("in")) / f)) << f;
  }
  // Frames and scales as in data/scenarios/: robot i is mix[i % 3].
  const Scenario s = read_scenario(scenario);
  ASSERT_EQ(s.robots.size(), 5u);
  EXPECT_EQ(fs::path(s.robots[0].shape.file).filename(), "mir100_base_collision.stl");
  EXPECT_EQ(s.robots[0].shape.offset, Vec3(0.037646, 0, 0));
  EXPECT_EQ(fs::path(s.robots[1].shape.file).filename(), "jackal_base.stl");
  EXPECT_EQ(s.robots[1].shape.rpy_deg, Vec3(90, 0, 90));
  EXPECT_EQ(s.robots[1].shape.offset, Vec3(0, 0, -0.0655));
  EXPECT_EQ(fs::path(s.robots[2].shape.file).filename(), "turtlebot3_burger_base.stl");
  EXPECT_EQ(s.robots[2].shape.scale, 0.001);
  EXPECT_EQ(fs::path(s.robots[3].shape.file).filename(), "mir100_base_collision.stl");

  // Generated into the working folder, by a bare file name: the same text.
  {
    const InFolder here(dir.file("in"));
    const CliRun bare = run_collmap({"generate", "warehouse", "--robots", "5", "--seed", "3",
                                     "--mix", "mir100,jackal,turtlebot3", "--meshes", kMeshes,
                                     "-o", "bare.yaml"});
    ASSERT_EQ(bare.code, kExitDone) << bare.err;
    EXPECT_EQ(read_text_file("bare.yaml"), text);
  }
  // Plan it from inside "in" with a relative output folder two levels away.
  std::string first_yaml;
  {
    const InFolder here(dir.file("in"));
    const CliRun p = run_collmap({"plan", "w.yaml", "--out", "../plan", "--jobs", "2", "--quiet"});
    ASSERT_EQ(p.code, kExitDone) << p.err << p.out;
    first_yaml = read_text_file("../plan/resolved.yaml");
  }
  for (const std::string& f : mesh_files(first_yaml)) {
    EXPECT_FALSE(fs::path(f).is_absolute()) << f;
    EXPECT_EQ(f.rfind("../meshes", 0), std::string::npos) << "relative to the working folder: " << f;
    EXPECT_TRUE(fs::is_regular_file(fs::path(dir.file("plan")) / f)) << f;
  }
  // Plan the resolved scenario again from another folder: nothing changes, and the resolved
  // scenario written to a folder beside the first is the same text.
  const InFolder here(dir.file("elsewhere/deeper"));
  const CliRun again = run_collmap({"plan", "../../plan/resolved.yaml", "--out", "../../again"});
  ASSERT_EQ(again.code, kExitDone) << again.err << again.out;
  EXPECT_THAT(again.out, HasSubstr("plan of 5 robots in "));
  EXPECT_THAT(again.out, HasSubstr(": 0 changed, 0 unresolved\n"));
  EXPECT_EQ(read_text_file("../../again/resolved.yaml"), first_yaml);
}

TEST(FleetTest, AbsoluteMeshFilesStayAbsolute) {
  const TempFolder dir("apps_fleet_absolute");
  const std::string mesh = fs::absolute(kMeshes + "/jackal_base.stl").lexically_normal().string();
  const std::string file = dir.write(
      "s.yaml", "collmap: 1\nrobots:\n  - name: j\n    shape: {type: mesh, file: " + mesh +
                    ", rpy_deg: [90, 0, 90]}\n    path: {type: line, points: [[0, 0], [2, 0]]}\n"
                    "    profile: {vmax: 1, accel: 1}\n");
  const CliRun p = run_collmap({"plan", file, "--out", dir.file("out"), "--trajectories", "none"});
  ASSERT_EQ(p.code, kExitDone) << p.err;
  EXPECT_EQ(mesh_files(read_text_file(dir.file("out/resolved.yaml"))),
            std::vector<std::string>{mesh});
  // --trajectories none writes no trajectories.csv and does not name one.
  EXPECT_FALSE(fs::exists(dir.file("out/trajectories.csv")));
  EXPECT_THAT(p.out, Not(HasSubstr("trajectories:")));
}

TEST(FleetTest, GenerateRefusesAnUnknownKindAndAMissingMeshFolder) {
  const TempFolder dir("apps_fleet_generate_errors");
  const CliRun bad = run_collmap({"generate", "warehouse", "--mix", "disc,husky", "-o",
                                  dir.file("w.yaml")});
  EXPECT_EQ(bad.code, kExitBadInput);
  EXPECT_EQ(bad.err, "collmap: --mix: expected disc, mir100, jackal or turtlebot3 separated by "
                     "commas, got 'husky'\n");
  const CliRun none = run_collmap({"generate", "warehouse", "--mix", "jackal", "--meshes",
                                   dir.file("nowhere"), "-o", dir.file("w.yaml")});
  EXPECT_EQ(none.code, kExitBadInput);
  EXPECT_EQ(none.err, "collmap: --meshes: " + dir.file("nowhere") +
                          "/jackal_base.stl is not a file (give the folder of collmap's shipped "
                          "meshes, data/meshes)\n");
  // Discs only need no meshes.
  const CliRun discs = run_collmap({"generate", "warehouse", "--robots", "3", "--mix", "disc",
                                    "--meshes", dir.file("nowhere"), "-o", dir.file("w.yaml")});
  EXPECT_EQ(discs.code, kExitDone) << discs.err;
}

/// Robots that all cross one point: every robot's box meets every other, so with several threads
/// nearly every robot starts before the robots above it are final and must be resolved again.
Scenario star(std::size_t n, Policy policy) {
  Scenario s;
  for (std::size_t i = 0; i < n; ++i) {
    RobotSpec r;
    r.name = "s" + std::to_string(i);
    r.shape.radius = 0.3;
    const double a = 3.14159265358979 * static_cast<double>(i) / static_cast<double>(n);
    r.path.type = PathSpec::Type::Line;
    r.path.points = {Vec3(-5 * std::cos(a), -5 * std::sin(a), 0),
                     Vec3(5 * std::cos(a), 5 * std::sin(a), 0)};
    r.profile.vmax = 1.0;
    r.profile.accel = 0.5;
    r.policy = i == 0 ? Policy::Auto : policy;
    s.robots.push_back(r);
  }
  return s;
}

/// Everything a plan decides, as text: the resolved scenario and each robot's method, reason,
/// cost and the robots it avoided.
std::string plan_text(const analysis::Plan& plan) {
  std::ostringstream out;
  out << format_scenario(plan.resolved);
  for (const analysis::PlannedRobot& r : plan.robots) {
    out << r.name << " "
        << (r.resolution.method ? analysis::to_string(*r.resolution.method) : "unresolved") << " "
        << r.resolution.reason << " "
        << r.resolution.cost << " " << r.resolution.certificate.min_clearance << " [";
    for (std::size_t j : r.avoided) out << j << " ";
    out << "]\n";
  }
  out << plan.broad_phase_pairs << " " << plan.certificate.pairs_checked << " "
      << plan.certificate.pairs_certified << "\n";
  return out.str();
}

TEST(FleetTest, ParallelResolutionGivesTheSequentialPlan) {
  for (const Policy policy : {Policy::Delay, Policy::Auto}) {
    SCOPED_TRACE(to_string(policy));
    const Scenario s = star(8, policy);
    analysis::PlanOptions one;
    const std::string sequential = plan_text(analysis::plan_scenario(s, one));
    for (unsigned jobs : {2u, 3u, 8u}) {
      analysis::PlanOptions many;
      many.jobs = jobs;
      EXPECT_EQ(plan_text(analysis::plan_scenario(s, many)), sequential) << jobs << " jobs";
    }
  }
  // A warehouse where most robots meet no one still being resolved.
  WarehouseOptions w;
  w.robots = 150;
  w.seed = 4;
  w.policy = Policy::Auto;
  const Scenario s = generate_warehouse(w);
  const std::string sequential = plan_text(analysis::plan_scenario(s, {}));
  analysis::PlanOptions many;
  many.jobs = 3;
  EXPECT_EQ(plan_text(analysis::plan_scenario(s, many)), sequential);
}

TEST(FleetTest, PlanWithJobsWritesTheSameFilesByteForByte) {
  const TempFolder dir("apps_fleet_jobs");
  const std::string scenario = dir.file("w.yaml");
  ASSERT_EQ(run_collmap({"generate", "warehouse", "--robots", "300", "--seed", "5", "-o",
                         scenario}).code,
            kExitDone);
  const CliRun a = run_collmap({"plan", scenario, "--out", dir.file("one"), "--jobs", "1"});
  const CliRun b = run_collmap({"plan", scenario, "--out", dir.file("four"), "--jobs", "4"});
  ASSERT_EQ(a.code, kExitDone) << a.err;
  ASSERT_EQ(b.code, kExitDone) << b.err;
  for (const char* name : {"resolved.yaml", "report.json", "trajectories.csv"}) {
    const std::string x = read_text_file(dir.file(std::string("one/") + name));
    EXPECT_GT(x.size(), 1000u) << name;
    EXPECT_TRUE(x == read_text_file(dir.file(std::string("four/") + name))) << name;
  }
  // stderr holds no progress when it is not a terminal.
  EXPECT_EQ(a.err, "");
  EXPECT_EQ(b.err, "");
}

TEST(FleetTest, TrajectoriesAreWrittenAsPrintfWouldWriteThem) {
  const TempFolder dir("apps_fleet_csv");
  const std::string file = dir.write("s.yaml",
                                     "collmap: 1\nservo_period: 0.25\nrobots:\n"
                                     "  - name: a\n    shape: {type: disc, radius: 0.3}\n"
                                     "    path: {type: line, points: [[1.5, -2], [1.5, 1]]}\n"
                                     "    profile: {vmax: 1, accel: 1}\n"
                                     "    heading: {mode: tangent}\n");
  const CliRun p = run_collmap({"plan", file, "--out", dir.file("out")});
  ASSERT_EQ(p.code, kExitDone) << p.err;
  // Trapezoidal: 1 s up to 1 m/s (0.5 m), 2 m at full speed, 1 s down; 4 s for 3 m.
  std::istringstream lines(read_text_file(dir.file("out/trajectories.csv")));
  std::vector<std::string> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 1u + 17u);
  EXPECT_EQ(rows[0], "robot,t,x,y,z,yaw");
  // Heading along the path: yaw = pi / 2, to 10 significant digits.
  EXPECT_EQ(rows[1], "a,0,1.5,-2,0,1.570796327");
  EXPECT_EQ(rows[3], "a,0.5,1.5,-1.875,0,1.570796327");  // s = t^2 / 2
  EXPECT_EQ(rows[5], "a,1,1.5,-1.5,0,1.570796327");      // s = 0.5
  EXPECT_EQ(rows[7], "a,1.5,1.5,-1,0,1.570796327");      // s = 1
  EXPECT_EQ(rows[17], "a,4,1.5,1,0,1.570796327");
}

TEST(ProgressBarTest, DrawsACountingLineOnATerminalOnly) {
  EXPECT_EQ(ProgressBar::line("plan", "robots", 0, 1000),
            "collmap plan: robots    0/1000 [                              ]");
  EXPECT_EQ(ProgressBar::line("plan", "robots", 500, 1000),
            "collmap plan: robots  500/1000 [###############               ]");
  EXPECT_EQ(ProgressBar::line("plan", "final check", 7, 7),
            "collmap plan: final check 7/7 [##############################]");
  {
    std::ostringstream err;
    {
      ProgressBar bar(err, "plan", true, false);
      bar.update("robots", 0, 4);
      bar.update("robots", 1, 4);  // within 0.1 s of the last: not drawn
      bar.update("robots", 4, 4);  // the last step always is
      bar.update("robots", 4, 4);  // and only once
      bar.update("final check", 0, 2);
    }  // an unfinished line is ended
    EXPECT_EQ(err.str(),
              "\rcollmap plan: robots 0/4 [                              ]"
              "\rcollmap plan: robots 4/4 [##############################]\n"
              "\rcollmap plan: final check 0/2 [                              ]\n");
  }
  for (const auto& [terminal, quiet] : {std::pair{false, false}, std::pair{true, true}}) {
    std::ostringstream err;
    {
      ProgressBar bar(err, "plan", terminal, quiet);
      bar.update("robots", 0, 4);
      bar.update("robots", 4, 4);
    }
    EXPECT_EQ(err.str(), "") << terminal << quiet;
  }
  // A string stream is never a terminal.
  std::ostringstream s;
  EXPECT_FALSE(is_terminal(s));
}

TEST(FleetTest, PlanReportsProgressThroughItsCallback) {
  const Scenario s = star(5, Policy::Delay);
  analysis::PlanOptions options;
  options.jobs = 2;
  std::vector<std::string> seen;
  options.progress = [&seen](const analysis::Progress& p) {
    seen.push_back(p.stage + " " + std::to_string(p.done) + "/" + std::to_string(p.total));
  };
  const analysis::Plan plan = analysis::plan_scenario(s, options);
  ASSERT_GE(seen.size(), 8u);
  // Robots one by one, in order, then the final check from 0 to its end.
  EXPECT_EQ(std::vector<std::string>(seen.begin(), seen.begin() + 6),
            (std::vector<std::string>{"robots 0/5", "robots 1/5", "robots 2/5", "robots 3/5",
                                      "robots 4/5", "robots 5/5"}));
  const std::string checked = std::to_string(plan.certificate.pairs_checked);
  EXPECT_EQ(seen[6], "final check 0/" + checked);
  EXPECT_EQ(seen.back(), "final check " + checked + "/" + checked);
}

}  // namespace
}  // namespace collmap::cli
