// SPDX-License-Identifier: MIT
// `collmap view`: one self-contained HTML page; in headless Chromium (when installed) it runs
// without console errors and draws the robots where the report's trajectories put them.
#include "viewer/view_page.hpp"

#include "apps/cli_run.hpp"
#include "report/report_reader.hpp"
#include "support/temp_folder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <fstream>
#include <set>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace collmap::cli {
namespace {

using nlohmann::json;
using test_support::read_text_file;
using test_support::TempFolder;
using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

/// The demo's report and the viewer `collmap view` writes for it, made once for the suite.
struct ViewOutputs {
  TempFolder dir{"apps_view"};
  CliRun demo;
  CliRun view;
  std::string report() const { return dir.file("demo/report.json"); }
  std::string page() const { return dir.file("page/view.html"); }
};

const ViewOutputs& outputs() {
  static const std::unique_ptr<ViewOutputs> o = [] {
    auto v = std::make_unique<ViewOutputs>();
    v->demo = run_collmap({"demo", "--out", v->dir.file("demo")});
    v->view = run_collmap({"view", v->report(), "-o", v->page()});
    return v;
  }();
  return *o;
}

/// The text between begin (exclusive) and the next end, or none.
std::optional<std::string> between(const std::string& text, const std::string& begin,
                                   const std::string& end) {
  const auto a = text.find(begin);
  if (a == std::string::npos) return std::nullopt;
  const auto b = text.find(end, a + begin.size());
  if (b == std::string::npos) return std::nullopt;
  return text.substr(a + begin.size(), b - a - begin.size());
}

std::string html_unescape(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}}) {
    for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
      s.replace(at, from.size(), to);
    }
  }
  return s;
}

TEST(ViewTest, WritesOneSelfContainedPageAndSaysWhere) {
  const ViewOutputs& o = outputs();
  ASSERT_EQ(o.demo.code, kExitDone) << o.demo.err;
  ASSERT_EQ(o.view.code, kExitDone) << o.view.err;
  EXPECT_EQ(o.view.out, "viewer: " + o.page() + "\n");
  EXPECT_EQ(o.view.err, "");
  const std::string html = read_text_file(o.page());
  EXPECT_THAT(html, ::testing::StartsWith("<!DOCTYPE html>\n"));
  // Nothing loaded from elsewhere: no links, no sources, no URLs but the SVG namespace.
  EXPECT_THAT(html, Not(HasSubstr("<link")));
  EXPECT_THAT(html, Not(HasSubstr(" src=")));
  EXPECT_THAT(html, Not(HasSubstr("https://")));
  std::string rest = html;
  for (auto at = rest.find("http://www.w3.org/2000/svg"); at != std::string::npos;
       at = rest.find("http://www.w3.org/2000/svg")) {
    rest.erase(at, std::strlen("http://www.w3.org/2000/svg"));
  }
  EXPECT_THAT(rest, Not(HasSubstr("http://")));
  EXPECT_THAT(html, Not(HasSubstr("fetch(")));
  EXPECT_THAT(html, Not(HasSubstr("XMLHttpRequest")));
  for (const char* id : {"play", "slider", "speed", "pair", "result", "workspace", "map",
                         "robot-table", "time", "collmap-data"}) {
    EXPECT_THAT(html, HasSubstr(std::string("id=\"") + id + "\"")) << id;
  }

  // The embedded data is JSON with the report's trajectories (to a micrometre).
  const auto data = between(html, "<script type=\"application/json\" id=\"collmap-data\">", "</script>");
  ASSERT_TRUE(data.has_value());
  EXPECT_EQ(data->find('<'), std::string::npos);
  const json page = json::parse(*data);
  const Report report = read_report(o.report());
  ASSERT_EQ(page.at("robots").size(), report.robots.size());
  for (std::size_t i = 0; i < report.robots.size(); ++i) {
    const json& traj = page["robots"][i].at("trajectory");
    ASSERT_EQ(traj.size(), report.robots[i].trajectory.size());
    for (std::size_t k = 0; k < traj.size(); k += 37) {
      EXPECT_NEAR(traj[k][1].get<double>(), report.robots[i].trajectory[k][1], 1e-6);
      EXPECT_NEAR(traj[k][2].get<double>(), report.robots[i].trajectory[k][2], 1e-6);
    }
  }
  EXPECT_EQ(page.at("pairs").size(), 1U);
}

TEST(ViewTest, NamesInTheReportCannotCloseTheScript) {
  const ViewOutputs& o = outputs();
  ASSERT_EQ(o.demo.code, kExitDone) << o.demo.err;
  json r = json::parse(read_text_file(o.report()));
  r["robots"][0]["name"] = "</script><b>r1";
  r["pairs"][0]["high"] = "</script><b>r1";
  const TempFolder dir("apps_view_names");
  const std::string file = dir.write("report.json", r.dump());
  const CliRun v = run_collmap({"view", file, "-o", dir.file("view.html")});
  ASSERT_EQ(v.code, kExitDone) << v.err;
  const std::string html = read_text_file(dir.file("view.html"));
  EXPECT_THAT(html, Not(HasSubstr("</script><b>")));
  EXPECT_THAT(html, HasSubstr("\\u003c/script>\\u003cb>r1"));
}

// --- in the browser -------------------------------------------------------------------------------

/// The chromium executable on PATH, or "".
std::string find_chromium() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');) {
    for (const char* name : {"chromium", "chromium-browser"}) {
      const fs::path p = fs::path(d) / name;
      std::error_code ec;
      if (fs::is_regular_file(p, ec)) return p.string();
    }
  }
  return "";
}

/// Runs headless chromium on url with extra flags; stdout and stderr go to files in dir.
int run_chromium(const std::string& chromium, const TempFolder& dir, const std::string& flags,
                 const std::string& url, const std::string& tag) {
  const std::string profile = dir.file("profile-" + tag);
  fs::create_directories(profile);
  const std::string cmd = "timeout 60 '" + chromium +
                          "' --headless --no-sandbox --disable-gpu --disable-background-networking "
                          "--disable-component-update --no-first-run --disable-sync "
                          "--disable-extensions --user-data-dir='" + profile + "' " + flags +
                          " '" + url + "' > '" + dir.file(tag + ".out") + "' 2> '" +
                          dir.file(tag + ".err") + "'";
  return std::system(cmd.c_str());
}

/// The pose [x, y] of a report trajectory at t: linear between samples, held outside them.
std::array<double, 2> position_at(const std::vector<std::array<double, 5>>& traj, double t) {
  if (t <= traj.front()[0]) return {traj.front()[1], traj.front()[2]};
  if (t >= traj.back()[0]) return {traj.back()[1], traj.back()[2]};
  std::size_t k = 1;
  while (traj[k][0] < t) ++k;
  const auto& a = traj[k - 1];
  const auto& b = traj[k];
  const double w = (t - a[0]) / (b[0] - a[0]);
  return {a[1] + w * (b[1] - a[1]), a[2] + w * (b[2] - a[2])};
}

/// The speed-reduced low robot at t: s from the profile, then the point at s along its path.
std::array<double, 2> speed_reduced_at(const ReportRobot& low,
                                       const std::vector<std::array<double, 3>>& profile, double t) {
  std::size_t k = 1;
  while (k + 1 < profile.size() && profile[k][0] < t) ++k;
  const auto& a = profile[k - 1];
  const auto& b = profile[k];
  const double s = t >= profile.back()[0] ? profile.back()[1]
                                          : a[1] + (t - a[0]) / (b[0] - a[0]) * (b[1] - a[1]);
  // The demo's paths are lines: start + s / length * (goal - start).
  const Vec2 p = low.path.front() + (low.path.back() - low.path.front()) * (s / low.length);
  return {p.x(), p.y()};
}

TEST(ViewTest, InChromiumTheRobotsAreDrawnWhereTheTrajectoriesPutThem) {
  const std::string chromium = find_chromium();
  if (chromium.empty()) {
    GTEST_SKIP() << "chromium is not installed (./build.sh test installs Debian's chromium)";
  }
  const ViewOutputs& o = outputs();
  ASSERT_EQ(o.view.code, kExitDone) << o.view.err;
  const Report report = read_report(o.report());
  const ReportPair& pair = report.pairs.at(0);
  const ReportRobot& high = report.robots[pair.high_index];
  const ReportRobot& low = report.robots[pair.low_index];

  // One page load moves the slider through every state (the page's #probe=...), then settles on
  // t = 3.3 s with case 1 selected (#t=...&result=...).
  const std::vector<std::pair<double, std::string>> probes = {
      {0.0, "original"},  {3.505, "original"}, {6.0, "original"}, {3.505, "delay"},
      {3.505, "speed"},   {3.505, "case1"},    {3.505, "case2"},  {3.505, "case3"},
      {3.505, "case4"},   {3.505, "optimal"}};
  std::string probe;
  for (const auto& [t, id] : probes) {
    std::ostringstream item;
    item << t << '@' << id << ';';
    probe += item.str();
  }
  const std::string url = "file://" + fs::absolute(o.page()).string() + "#probe=" + probe +
                          "&t=3.3&result=case1";
  const TempFolder dir("apps_view_chromium");
  ASSERT_EQ(run_chromium(chromium, dir, "--enable-logging=stderr --dump-dom", url, "dom"), 0)
      << read_text_file(dir.file("dom.err"));
  const std::string dom = read_text_file(dir.file("dom.out"));
  const std::string log = read_text_file(dir.file("dom.err"));

  // The script ran to its end and nothing reached the console (the page writes nothing there;
  // uncaught errors and console.error would show as CONSOLE lines).
  EXPECT_THAT(dom, HasSubstr("data-ready=\"true\""));
  EXPECT_THAT(log, Not(HasSubstr(":CONSOLE"))) << log;
  const auto errors = between(dom, "<pre id=\"errors\" hidden=\"\">", "</pre>");
  ASSERT_TRUE(errors.has_value()) << "the error box is shown";
  EXPECT_EQ(*errors, "");

  const auto records_text = between(dom, "<output id=\"probe-results\" hidden=\"\">", "</output>");
  ASSERT_TRUE(records_text.has_value()) << dom.substr(0, 500);
  const json records = json::parse(html_unescape(*records_text));
  ASSERT_EQ(records.size(), probes.size());

  std::map<int, Vec2> offsets;
  for (const ReportTranslation& t : pair.translations) {
    ASSERT_TRUE(t.exact_distance.has_value());
    offsets[t.which] = t.direction * *t.exact_distance;
  }
  ASSERT_TRUE(pair.optimal.has_value());
  ASSERT_TRUE(pair.minimal_delay.has_value());
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const auto& [t, id] = probes[i];
    SCOPED_TRACE("t = " + std::to_string(t) + ", " + id);
    const json& rec = records[i];
    EXPECT_NEAR(rec.at("t").get<double>(), t, 1e-12);
    EXPECT_EQ(rec.at("result"), id);
    const json& pos = rec.at("positions");
    // The high robot keeps its trajectory.
    const auto h = position_at(high.trajectory, t);
    EXPECT_NEAR(pos.at(high.name)[0].get<double>(), h[0], 1e-3);
    EXPECT_NEAR(pos.at(high.name)[1].get<double>(), h[1], 1e-3);
    std::array<double, 2> l{};
    if (id == "original") {
      l = position_at(low.trajectory, t);
    } else if (id == "delay") {
      l = position_at(low.trajectory, t - *pair.minimal_delay);
    } else if (id == "speed") {
      l = speed_reduced_at(low, pair.speed_profile, t);
    } else {
      const Vec2 off = id == "optimal" ? *pair.optimal : offsets.at(id.back() - '0');
      l = position_at(low.trajectory, t);
      l = {l[0] + off.x(), l[1] + off.y()};
    }
    EXPECT_NEAR(pos.at(low.name)[0].get<double>(), l[0], 1e-3);
    EXPECT_NEAR(pos.at(low.name)[1].get<double>(), l[1], 1e-3);
  }
  // The positions change with time.
  const json& p0 = records[0]["positions"];
  const json& p1 = records[1]["positions"];
  for (const ReportRobot* r : {&high, &low}) {
    const double moved = std::hypot(p1[r->name][0].get<double>() - p0[r->name][0].get<double>(),
                                    p1[r->name][1].get<double>() - p0[r->name][1].get<double>());
    EXPECT_GT(moved, 1.0) << r->name;
  }

  // The URL's #t and #result were honoured after the probes.
  const auto state_text = between(dom, "<output id=\"state\" hidden=\"\">", "</output>");
  ASSERT_TRUE(state_text.has_value());
  const json state = json::parse(html_unescape(*state_text));
  EXPECT_NEAR(state.at("t").get<double>(), 3.3, 1e-12);
  EXPECT_EQ(state.at("result"), "case1");
}

TEST(ViewTest, InChromiumAScreenshotIsWrittenToTheBuildFolder) {
  const std::string chromium = find_chromium();
  if (chromium.empty()) {
    GTEST_SKIP() << "chromium is not installed (./build.sh test installs Debian's chromium)";
  }
  const ViewOutputs& o = outputs();
  ASSERT_EQ(o.view.code, kExitDone) << o.view.err;
  const std::string png = COLLMAP_TEST_OUTPUT_DIR "/view_screenshot.png";
  std::error_code ec;
  fs::remove(png, ec);
  const TempFolder dir("apps_view_screenshot");
  const std::string url = "file://" + fs::absolute(o.page()).string() + "#t=3.3";
  ASSERT_EQ(run_chromium(chromium, dir,
                         "--hide-scrollbars --window-size=1400,1100 --screenshot='" + png + "'",
                         url, "shot"),
            0)
      << read_text_file(dir.file("shot.err"));
  ASSERT_TRUE(fs::exists(png));
  const std::string bytes = read_text_file(png);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(bytes.size(), 20000U);  // a page with two panels and a table, not a blank one
}

// --- the fleet viewer of a plan ------------------------------------------------------------------

/// A plan of 1000 generated robots and its fleet page, made once for the suite.
struct FleetOutputs {
  TempFolder dir{"apps_fleet_view"};
  CliRun generate, plan, view;
  double view_seconds = 0.0;
  std::string page() const { return dir.file("fleet.html"); }
};

const FleetOutputs& fleet() {
  static const std::unique_ptr<FleetOutputs> o = [] {
    auto v = std::make_unique<FleetOutputs>();
    const std::string w = v->dir.file("w.yaml");
    v->generate = run_collmap({"generate", "warehouse", "--robots", "1000", "--seed", "1", "-o", w});
    v->plan = run_collmap({"plan", w, "--out", v->dir.file("plan"), "--jobs", "2"});
    const auto t0 = std::chrono::steady_clock::now();
    v->view = run_collmap({"view", v->dir.file("plan/report.json"), "-o", v->page()});
    v->view_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return v;
  }();
  return *o;
}

TEST(FleetViewTest, APlanReportOfAnySizeIsShownAsAFleet) {
  const FleetOutputs& o = fleet();
  ASSERT_EQ(o.generate.code, kExitDone) << o.generate.err;
  ASSERT_EQ(o.plan.code, kExitDone) << o.plan.err;
  ASSERT_EQ(o.view.code, kExitDone) << o.view.err;
  EXPECT_EQ(o.view.out, "viewer: " + o.page() + "\n");
  const std::string html = read_text_file(o.page());
  EXPECT_THAT(html, HasSubstr("<canvas id=\"floor\""));
  EXPECT_THAT(html, HasSubstr("<canvas id=\"map\""));
  EXPECT_THAT(html, Not(HasSubstr("<script src")));
  EXPECT_THAT(html, Not(HasSubstr("http://")));
  // One pose per robot and frame (0.1 s) as float32: 1000 robots fit in a few MB.
  EXPECT_LT(html.size(), 40u << 20);
  EXPECT_LT(o.view_seconds, 60.0);
}

TEST(FleetViewTest, APlanReportWithoutItsResolvedScenarioIsRefused) {
  const TempFolder dir("apps_fleet_view_missing");
  const std::string w = dir.file("w.yaml");
  ASSERT_EQ(run_collmap({"generate", "warehouse", "--robots", "20", "-o", w}).code, kExitDone);
  ASSERT_EQ(run_collmap({"plan", w, "--out", dir.file("p"), "--trajectories", "none"}).code,
            kExitDone);
  const CliRun pair = run_collmap({"view", dir.file("p/report.json"), "--pair", "r1,r2"});
  EXPECT_EQ(pair.code, kExitBadInput);
  EXPECT_EQ(pair.err, "collmap: --pair: a plan report is shown as a fleet; pick a robot on the "
                      "page\n");
  fs::remove(dir.file("p/resolved.yaml"));
  const CliRun r = run_collmap({"view", dir.file("p/report.json"), "-o", dir.file("v.html")});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_EQ(r.err, "collmap: " + dir.file("p/report.json") +
                       ": a plan report; the resolved scenario beside it (" +
                       dir.file("p/resolved.yaml") +
                       ") is missing: the fleet viewer draws the robots from it\n");
}

TEST(FleetViewTest, InChromiumThe1000RobotsAreDrawnWhereTrajectoriesCsvPutsThem) {
  const std::string chromium = find_chromium();
  if (chromium.empty()) {
    GTEST_SKIP() << "chromium is not installed (./build.sh test installs Debian's chromium)";
  }
  const FleetOutputs& o = fleet();
  ASSERT_EQ(o.view.code, kExitDone) << o.view.err;
  // Probe times on the page's frames (0.1 s), which are servo samples of trajectories.csv.
  const std::vector<double> times = {0.0, 4.0, 9.3, 15.0, 22.7};
  std::string probe;
  for (double t : times) probe += std::to_string(t) + ",";
  const std::string url = "file://" + fs::absolute(o.page()).string() + "#probe=" + probe +
                          "&robot=r2&t=9.3";
  const TempFolder dir("apps_fleet_view_chromium");
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run_chromium(chromium, dir, "--enable-logging=stderr --dump-dom", url, "dom"), 0)
      << read_text_file(dir.file("dom.err"));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string dom = read_text_file(dir.file("dom.out"));
  const std::string log = read_text_file(dir.file("dom.err"));
  EXPECT_THAT(dom, HasSubstr("data-ready=\"true\""));
  EXPECT_THAT(log, Not(HasSubstr(":CONSOLE"))) << log;
  const auto errors = between(dom, "<pre id=\"errors\" hidden=\"\">", "</pre>");
  ASSERT_TRUE(errors.has_value()) << "the error box is shown";
  EXPECT_EQ(*errors, "");
  // Loaded, decoded and drawn (five probes included) within a few seconds, on a shared machine.
  const auto draw_ms = between(dom, "data-draw-ms=\"", "\"");
  ASSERT_TRUE(draw_ms.has_value());
  EXPECT_LT(std::stod(*draw_ms), 5000.0);
  EXPECT_LT(seconds, 30.0);

  const auto records_text = between(dom, "<output id=\"probe-results\" hidden=\"\">", "</output>");
  ASSERT_TRUE(records_text.has_value());
  const json records = json::parse(html_unescape(*records_text));
  ASSERT_EQ(records.size(), times.size());
  // Every 37th robot at every probe time, against the rows of trajectories.csv.
  std::map<std::string, std::map<long, std::array<double, 2>>> expected;  // name -> t in ms -> xy
  std::set<std::string> sampled;
  for (int i = 1; i <= 1000; i += 37) sampled.insert("r" + std::to_string(i));
  std::ifstream csv(o.dir.file("plan/trajectories.csv"));
  ASSERT_TRUE(csv.good());
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    const auto c1 = line.find(',');
    const std::string name = line.substr(0, c1);
    if (sampled.count(name) == 0) continue;
    std::istringstream fields(line.substr(c1 + 1));
    std::array<double, 5> v{};
    char comma = 0;
    fields >> v[0] >> comma >> v[1] >> comma >> v[2];
    const long ms = std::lround(v[0] * 1000.0);
    for (double t : times) {
      if (std::abs(v[0] - t) < 1e-9) expected[name][ms] = {v[1], v[2]};
    }
  }
  ASSERT_EQ(expected.size(), sampled.size());
  std::size_t compared = 0;
  double moved = 0.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    EXPECT_NEAR(records[k].at("t").get<double>(), times[k], 1e-12);
    const json& pos = records[k].at("positions");
    ASSERT_EQ(pos.size(), 1000u);
    for (const std::string& name : sampled) {
      const auto& want = expected.at(name).at(std::lround(times[k] * 1000.0));
      const double x = pos.at(name)[0].get<double>(), y = pos.at(name)[1].get<double>();
      EXPECT_NEAR(x, want[0], 1e-3) << name << " at " << times[k];
      EXPECT_NEAR(y, want[1], 1e-3) << name << " at " << times[k];
      if (k > 0) {
        const json& before = records[k - 1].at("positions").at(name);
        moved += std::hypot(x - before[0].get<double>(), y - before[1].get<double>());
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, times.size() * sampled.size());
  EXPECT_GT(moved, 10.0);  // the robots move between the probes
  // The fragment's robot and time were applied after the probes.
  const auto state_text = between(dom, "<output id=\"state\" hidden=\"\">", "</output>");
  ASSERT_TRUE(state_text.has_value());
  const json state = json::parse(html_unescape(*state_text));
  EXPECT_NEAR(state.at("t").get<double>(), 9.3, 1e-12);
  EXPECT_EQ(state.at("robot"), "r2");
}

TEST(FleetViewTest, InChromiumAScreenshotOfTheFleetIsWritten) {
  const std::string chromium = find_chromium();
  if (chromium.empty()) {
    GTEST_SKIP() << "chromium is not installed (./build.sh test installs Debian's chromium)";
  }
  const FleetOutputs& o = fleet();
  ASSERT_EQ(o.view.code, kExitDone) << o.view.err;
  const std::string png = COLLMAP_TEST_OUTPUT_DIR "/fleet_screenshot.png";
  std::error_code ec;
  fs::remove(png, ec);
  const TempFolder dir("apps_fleet_screenshot");
  // A delayed robot picked, so that the map panel shows its region and curves.
  const json report = json::parse(read_text_file(o.dir.file("plan/report.json")));
  std::string delayed;
  for (const json& r : report.at("robots")) {
    if (r.at("plan").at("chosen").at("method") == "delay") {
      delayed = r.at("name").get<std::string>();
      break;
    }
  }
  ASSERT_FALSE(delayed.empty());
  const std::string url = "file://" + fs::absolute(o.page()).string() + "#robot=" + delayed +
                          "&t=10";
  ASSERT_EQ(run_chromium(chromium, dir,
                         "--hide-scrollbars --window-size=1400,1000 --screenshot='" + png + "'",
                         url, "shot"),
            0)
      << read_text_file(dir.file("shot.err"));
  ASSERT_TRUE(fs::exists(png));
  const std::string bytes = read_text_file(png);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(bytes.size(), 20000U);
}

}  // namespace
}  // namespace collmap::cli
