// SPDX-License-Identifier: MIT
// `collmap plot` and the figures of `collmap demo`: well-formed SVG (parsed by tinyxml2) with the
// elements each figure promises, the region outline, and the messages for bad inputs.
#include "figures/plot_figures.hpp"

#include "apps/cli_run.hpp"
#include "figures/svg_writer.hpp"
#include "report/report_reader.hpp"
#include "support/temp_folder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace collmap::cli {
namespace {

using nlohmann::json;
using test_support::read_text_file;
using test_support::TempFolder;
using ::testing::HasSubstr;

namespace fs = std::filesystem;
namespace xml = tinyxml2;

/// The outputs of one `collmap demo` run and a small velocity study, made once for the suite.
struct DemoOutputs {
  TempFolder dir{"apps_plot"};
  CliRun demo;
  CliRun study;
  std::string folder() const { return dir.file("demo"); }
  std::string file(const std::string& name) const { return (fs::path(folder()) / name).string(); }
  std::string study_json() const { return dir.file("study/study.json"); }
};

const DemoOutputs& outputs() {
  static const std::unique_ptr<DemoOutputs> o = [] {
    auto d = std::make_unique<DemoOutputs>();
    d->demo = run_collmap({"demo", "--out", d->folder()});
    d->study = run_collmap({"study", "velocity", scenario_file("paper_table1.yaml"), "--factors",
                            "0.9,1,1.1", "--out", d->dir.file("study")});
    return d;
  }();
  return *o;
}

/// A parsed SVG file; fails the test when it is not well-formed XML.
struct SvgFile {
  xml::XMLDocument doc;
  explicit SvgFile(const std::string& path) {
    const std::string text = read_text_file(path);
    EXPECT_EQ(doc.Parse(text.c_str(), text.size()), xml::XML_SUCCESS)
        << path << ": " << doc.ErrorStr();
  }
  const xml::XMLElement* root() const { return doc.RootElement(); }
};

/// Every element under (and including) e, in document order.
void visit(const xml::XMLElement* e, const std::function<void(const xml::XMLElement&)>& f) {
  if (!e) return;
  f(*e);
  for (const xml::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) visit(c, f);
}

/// The elements named name whose class attribute holds the word cls ("" = any).
std::vector<const xml::XMLElement*> find_all(const SvgFile& svg, const std::string& name,
                                             const std::string& cls = "") {
  std::vector<const xml::XMLElement*> out;
  visit(svg.root(), [&](const xml::XMLElement& e) {
    if (name != e.Name()) return;
    if (!cls.empty()) {
      const char* c = e.Attribute("class");
      if (!c) return;
      std::istringstream words(c);
      bool has = false;
      for (std::string w; words >> w;) has = has || w == cls;
      if (!has) return;
    }
    out.push_back(&e);
  });
  return out;
}

std::vector<std::string> texts(const SvgFile& svg) {
  std::vector<std::string> out;
  for (const xml::XMLElement* t : find_all(svg, "text")) out.push_back(t->GetText() ? t->GetText() : "");
  return out;
}

/// Plain SVG: an <svg> root in the SVG namespace with a title, no scripts, no event handlers,
/// no references to other files, every font at least 12 px.
void expect_plain_svg(const SvgFile& svg) {
  ASSERT_NE(svg.root(), nullptr);
  EXPECT_STREQ(svg.root()->Name(), "svg");
  EXPECT_STREQ(svg.root()->Attribute("xmlns"), "http://www.w3.org/2000/svg");
  ASSERT_NE(svg.root()->FirstChildElement("title"), nullptr);
  EXPECT_NE(svg.root()->FirstChildElement("title")->GetText(), nullptr);
  visit(svg.root(), [](const xml::XMLElement& e) {
    EXPECT_STRNE(e.Name(), "script");
    EXPECT_STRNE(e.Name(), "image");
    EXPECT_STRNE(e.Name(), "foreignObject");
    for (const xml::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
      EXPECT_NE(std::string(a->Name()).rfind("on", 0), 0U) << e.Name() << " " << a->Name();
      EXPECT_STRNE(a->Name(), "href");
      EXPECT_STRNE(a->Name(), "xlink:href");
      if (std::string(a->Name()) == "font-size") {
        EXPECT_GE(a->DoubleValue(), 12.0) << e.Name();
      }
    }
  });
}

/// The points of a points="x,y x,y" attribute.
std::vector<Vec2> parse_points(const char* text) {
  std::vector<Vec2> out;
  std::istringstream is(text ? text : "");
  for (std::string item; is >> item;) {
    const auto comma = item.find(',');
    out.emplace_back(std::stod(item.substr(0, comma)), std::stod(item.substr(comma + 1)));
  }
  return out;
}

// --- demo -----------------------------------------------------------------------------------------

TEST(PlotTest, DemoWritesTheFiguresAndTheViewerAndSaysWhere) {
  const DemoOutputs& o = outputs();
  ASSERT_EQ(o.demo.code, kExitDone) << o.demo.err;
  EXPECT_EQ(o.demo.err, "");
  EXPECT_THAT(o.demo.out,
              HasSubstr("\nreport: " + o.file("report.json") + "\npaths figure: " +
                        o.file("paths.svg") + "\ncollision map: " + o.file("map.svg") +
                        "\nareas figure: " + o.file("areas.svg") + "\nvelocity study: " +
                        o.file("study.json") + "\nstudy figure: " + o.file("study.svg") +
                        "\nviewer: " + o.file("view.html") + "\n"));
  // The summary of the areas, as `collmap areas` prints it.
  EXPECT_THAT(o.demo.out, HasSubstr("\nr1 vs r2: collision area "));
  for (const char* name :
       {"report.json", "paths.svg", "map.svg", "areas.svg", "study.json", "study.svg", "view.html"}) {
    EXPECT_TRUE(fs::exists(o.file(name))) << name;
  }
}

TEST(PlotTest, PlotWritesTheSameFiguresAsTheDemo) {
  const DemoOutputs& o = outputs();
  ASSERT_EQ(o.demo.code, kExitDone) << o.demo.err;
  const TempFolder dir("apps_plot_same");
  for (const std::string figure : {"paths", "map"}) {
    const std::string out = dir.file("sub/" + figure + ".svg");
    const CliRun r = run_collmap({"plot", o.file("report.json"), "--figure", figure, "-o", out});
    ASSERT_EQ(r.code, kExitDone) << r.err;
    EXPECT_EQ(r.out, "figure: " + out + "\n");
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(read_text_file(out), read_text_file(o.file(figure + ".svg"))) << figure;
  }
  // --pair names the same (only) pair.
  const std::string out = dir.file("pair.svg");
  ASSERT_EQ(run_collmap({"plot", o.file("report.json"), "--figure", "map", "--pair", "r1,r2", "-o",
                         out}).code,
            kExitDone);
  EXPECT_EQ(read_text_file(out), read_text_file(o.file("map.svg")));
}

TEST(PlotTest, MapFigureDrawsTheRegionBoxAndTheThreeCurves) {
  const DemoOutputs& o = outputs();
  ASSERT_EQ(o.demo.code, kExitDone) << o.demo.err;
  const SvgFile svg(o.file("map.svg"));
  expect_plain_svg(svg);
  const auto region = find_all(svg, "path", "region");
  ASSERT_EQ(region.size(), 1U);
  EXPECT_THAT(region[0]->Attribute("d"), HasSubstr("Z"));
  EXPECT_EQ(find_all(svg, "rect", "box").size(), 1U);
  EXPECT_EQ(find_all(svg, "polyline", "tlvstc").size(), 1U);
  EXPECT_EQ(find_all(svg, "polyline", "tlvstc-delayed").size(), 1U);
  EXPECT_EQ(find_all(svg, "polyline", "tlvstc-speed-reduction").size(), 1U);
  EXPECT_EQ(find_all(svg, "circle", "collision").size(), 1U);
  const std::vector<std::string> t = texts(svg);
  EXPECT_THAT(t, ::testing::Contains("servo time t (s)"));
  EXPECT_THAT(t, ::testing::Contains("traveled length s (m)"));
  EXPECT_THAT(t, ::testing::Contains("Collision map of r2 (low) against r1 (high)"));
  EXPECT_THAT(t, ::testing::Contains(HasSubstr("time delay 0.71 s")));
  EXPECT_THAT(t, ::testing::Contains(HasSubstr("collision box: t 2.88")));

  // The delayed curve is the original one shifted by the minimal delay: compare the x pixel of
  // their last points (both end at L's goal), 0.71 s apart.
  const std::vector<Vec2> original = parse_points(find_all(svg, "polyline", "tlvstc")[0]->Attribute("points"));
  const std::vector<Vec2> delayed =
      parse_points(find_all(svg, "polyline", "tlvstc-delayed")[0]->Attribute("points"));
  ASSERT_FALSE(original.empty());
  ASSERT_FALSE(delayed.empty());
  EXPECT_NEAR(delayed.back().y(), original.back().y(), 0.01);
  EXPECT_GT(delayed.back().x(), original.back().x() + 30.0);
}

TEST(PlotTest, PathsFigureDrawsPathsOutlinesAndTranslationsAtEqualScale) {
  const DemoOutputs& o = outputs();
  ASSERT_EQ(o.demo.code, kExitDone) << o.demo.err;
  const SvgFile svg(o.file("paths.svg"));
  expect_plain_svg(svg);
  const auto r1 = find_all(svg, "polyline", "robot-r1");
  const auto r2 = find_all(svg, "polyline", "robot-r2");
  ASSERT_EQ(r1.size(), 1U);
  ASSERT_EQ(r2.size(), 1U);
  for (int c = 1; c <= 4; ++c) {
    EXPECT_EQ(find_all(svg, "polyline", "case-" + std::to_string(c)).size(), 1U) << c;
  }
  EXPECT_EQ(find_all(svg, "polyline", "optimal").size(), 1U);
  for (const auto* e : find_all(svg, "polyline", "translation")) {
    EXPECT_NE(e->Attribute("stroke-dasharray"), nullptr);
  }
  EXPECT_EQ(find_all(svg, "polygon", "outline").size(), 4U);  // 2 robots x (t_start, t_end)
  EXPECT_EQ(find_all(svg, "circle", "start").size(), 2U + 5U);
  const std::vector<std::string> t = texts(svg);
  EXPECT_THAT(t, ::testing::Contains("x (m)"));
  EXPECT_THAT(t, ::testing::Contains("y (m)"));
  EXPECT_THAT(t, ::testing::Contains(HasSubstr("case 1 (+u_H), 0.781 m")));

  // Metres map to the same number of pixels on both axes (y pointing up).
  const Report report = read_report(o.file("report.json"));
  for (const auto& [e, robot] : {std::pair{r1[0], 0}, std::pair{r2[0], 1}}) {
    const std::vector<Vec2> px = parse_points(e->Attribute("points"));
    const std::vector<Vec2>& m = report.robots[static_cast<std::size_t>(robot)].path;
    ASSERT_EQ(px.size(), m.size());
    const double sx = (px.back().x() - px.front().x()) / (m.back().x() - m.front().x());
    const double sy = -(px.back().y() - px.front().y()) / (m.back().y() - m.front().y());
    EXPECT_GT(sx, 0.0);
    EXPECT_NEAR(sx / sy, 1.0, 0.01) << "robot " << robot;
  }
}

TEST(PlotTest, FigureLabelsDoNotOverlap) {
  const DemoOutputs& o = outputs();
  ASSERT_EQ(o.demo.code, kExitDone) << o.demo.err;
  const SvgFile svg(o.file("paths.svg"));
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> boxes;
  for (const auto* t : find_all(svg, "text", "label")) {
    const double x = t->DoubleAttribute("x"), y = t->DoubleAttribute("y");
    const double size = t->DoubleAttribute("font-size");
    boxes.push_back({x, y - 0.78 * size, x + estimated_text_width(t->GetText(), size), y + 0.24 * size});
  }
  EXPECT_GE(boxes.size(), 4U);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const Box& a = boxes[i];
      const Box& b = boxes[j];
      EXPECT_FALSE(a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1) << i << " " << j;
    }
  }
}

TEST(PlotTest, StudyFigureDrawsExactAndPaperDistancesPerCase) {
  const DemoOutputs& o = outputs();
  ASSERT_EQ(o.study.code, kExitDone) << o.study.err;
  const TempFolder dir("apps_plot_study");
  const std::string out = dir.file("study.svg");
  const CliRun r = run_collmap({"plot", o.study_json(), "--figure", "study", "-o", out});
  ASSERT_EQ(r.code, kExitDone) << r.err;
  const SvgFile svg(out);
  expect_plain_svg(svg);
  for (int c = 1; c <= 4; ++c) {
    const auto exact = find_all(svg, "polyline", "exact");
    const auto paper = find_all(svg, "polyline", "paper");
    const auto exact_c = find_all(svg, "polyline", "case-" + std::to_string(c));
    EXPECT_EQ(exact_c.size(), 2U) << c;  // exact and paper
    EXPECT_EQ(exact.size(), 4U);
    ASSERT_EQ(paper.size(), 4U);
    for (const auto* p : paper) EXPECT_NE(p->Attribute("stroke-dasharray"), nullptr);
    for (const auto* e : exact_c) EXPECT_EQ(parse_points(e->Attribute("points")).size(), 3U);
  }
  const std::vector<std::string> t = texts(svg);
  EXPECT_THAT(t, ::testing::Contains("speed factor f of r1"));
  EXPECT_THAT(t, ::testing::Contains("translation distance (m)"));
}

TEST(PlotTest, FiguresOfEveryDataScenarioAreWellFormed) {
  const TempFolder dir("apps_plot_all");
  std::size_t count = 0;
  // An obstacle, mesh footprints, no collision, curved 3-D paths (turtlebot_under_rbkairos is
  // left out: its analysis alone takes 20 s).
  for (const char* name :
       {"detour_around_box", "mir100_vs_jackal", "no_collision", "crazyflies_3d"}) {
    SCOPED_TRACE(name);
    const std::string out = dir.file(name);
    ASSERT_EQ(run_collmap({"analyze", scenario_file(std::string(name) + ".yaml"), "--out", out}).code,
              kExitDone);
    for (const std::string figure : {"paths", "map"}) {
      const std::string svg_path = out + "/" + figure + ".svg";
      const CliRun r = run_collmap({"plot", out + "/report.json", "--figure", figure, "-o", svg_path});
      ASSERT_EQ(r.code, kExitDone) << r.err;
      const SvgFile svg(svg_path);
      expect_plain_svg(svg);
      ++count;
    }
  }
  EXPECT_EQ(count, 8U);
}

// --- the region outline ---------------------------------------------------------------------------

/// The subpaths of an SVG path's d="M x,y L x,y ... Z M ..." (as SvgPathData writes it).
std::vector<std::vector<Vec2>> parse_subpaths(const char* d) {
  std::vector<std::vector<Vec2>> out;
  std::istringstream is(d ? d : "");
  for (std::string item; is >> item;) {
    if (item == "Z") continue;
    if (item[0] == 'M') out.emplace_back();
    const auto comma = item.find(',');
    out.back().emplace_back(std::stod(item.substr(1, comma - 1)), std::stod(item.substr(comma + 1)));
  }
  return out;
}

// The map draws the report's region polygons: a subpath per ring, as many vertices as the ring
// (one more for a point), and their pixel bounds are the collision box's rectangle (the schema:
// the bounding box of the polygons' vertices is the box, which the library computes from the
// samples, not from the polygons).
TEST(PlotTest, MapFigureDrawsTheReportsRegionPolygonsWithinTheBox) {
  const TempFolder dir("apps_plot_region");
  for (const char* name : {"paper_table1", "detour_around_box", "mir100_vs_jackal"}) {
    SCOPED_TRACE(name);
    const std::string out = dir.file(name);
    ASSERT_EQ(run_collmap({"analyze", scenario_file(std::string(name) + ".yaml"), "--out", out}).code,
              kExitDone);
    const Report report = read_report(out + "/report.json");
    ASSERT_FALSE(report.pairs.empty());
    const ReportPair& pair = report.pairs[0];
    ASSERT_FALSE(pair.region_polygons.empty());
    ASSERT_TRUE(pair.box.has_value());
    const std::string svg_path = out + "/map.svg";
    ASSERT_EQ(run_collmap({"plot", out + "/report.json", "--figure", "map", "-o", svg_path}).code,
              kExitDone);
    const SvgFile svg(svg_path);
    const auto region = find_all(svg, "path", "region");
    ASSERT_EQ(region.size(), 1U);
    const std::vector<std::vector<Vec2>> drawn = parse_subpaths(region[0]->Attribute("d"));
    std::vector<std::size_t> expected;
    for (const ReportPolygon& p : pair.region_polygons) {
      expected.push_back(p.outer.size() == 1 ? 2 : p.outer.size());
      for (const auto& hole : p.holes) expected.push_back(hole.size());
    }
    ASSERT_EQ(drawn.size(), expected.size());
    Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
    for (std::size_t i = 0; i < drawn.size(); ++i) {
      EXPECT_EQ(drawn[i].size(), expected[i]) << "ring " << i;
      for (const Vec2& v : drawn[i]) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
    }
    const auto box = find_all(svg, "rect", "box");
    ASSERT_EQ(box.size(), 1U);
    const double x = box[0]->DoubleAttribute("x"), y = box[0]->DoubleAttribute("y");
    const double w = box[0]->DoubleAttribute("width"), h = box[0]->DoubleAttribute("height");
    // Pixel numbers are written to 0.01 px; the rectangle is at least 1 px wide and high.
    EXPECT_NEAR(lo.x(), x, 0.02);
    EXPECT_NEAR(lo.y(), y, 0.02);
    if (w > 1.0) {
      EXPECT_NEAR(hi.x(), x + w, 0.03);
    }
    if (h > 1.0) {
      EXPECT_NEAR(hi.y(), y + h, 0.03);
    }
  }
}

// --- bad inputs -----------------------------------------------------------------------------------

/// The demo's report as JSON, to be broken by a test.
json demo_report_json() {
  return json::parse(read_text_file(outputs().file("report.json")));
}

/// Writes report, runs `plot --figure map` and `view` on it, and expects exit code 2, nothing on
/// stdout, no output file, and exactly "collmap: <file><message>" on stderr.
void expect_bad_text(const std::string& text, const std::string& message) {
  const TempFolder dir("apps_plot_bad");
  const std::string file = dir.write("report.json", text);
  const std::string expected = "collmap: " + file + message + "\n";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"plot", file, "--figure", "map", "-o", dir.file("out.svg")},
        std::vector<std::string>{"plot", file, "--figure", "paths", "-o", dir.file("out.svg")},
        std::vector<std::string>{"view", file, "-o", dir.file("out.html")}}) {
    SCOPED_TRACE(args[0] + " " + args[2]);
    const CliRun r = run_collmap(args);
    EXPECT_EQ(r.code, kExitBadInput);
    EXPECT_EQ(r.err, expected);
    EXPECT_EQ(r.out, "");
  }
  EXPECT_FALSE(fs::exists(dir.file("out.svg")));
  EXPECT_FALSE(fs::exists(dir.file("out.html")));
}

void expect_bad_report(const json& report, const std::string& message) {
  expect_bad_text(report.dump(1), message);
}

TEST(PlotTest, MissingReportFileIsAnIoError) {
  const TempFolder dir("apps_plot_missing");
  const std::string file = dir.file("nowhere.json");
  const CliRun r = run_collmap({"plot", file, "--figure", "map", "-o", dir.file("out.svg")});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_EQ(r.err, "collmap: " + file + ": cannot read the report file (No such file or directory)\n");
  const CliRun s = run_collmap({"plot", file, "--figure", "study", "-o", dir.file("out.svg")});
  EXPECT_EQ(s.code, kExitBadInput);
  EXPECT_EQ(s.err, "collmap: " + file + ": cannot read the study file (No such file or directory)\n");
  const CliRun v = run_collmap({"view", file, "-o", dir.file("out.html")});
  EXPECT_EQ(v.code, kExitBadInput);
  EXPECT_EQ(v.err, "collmap: " + file + ": cannot read the report file (No such file or directory)\n");
  EXPECT_FALSE(fs::exists(dir.file("out.svg")));
}

TEST(PlotTest, TextThatIsNotJsonNamesLineAndColumn) {
  expect_bad_text("{\n  \"schema\": \"collmap.report/1\",\n  \"robots\": [1, 2,]\n}\n",
                  ":3:19: not valid JSON");
  expect_bad_text("", ":1:1: not valid JSON");
}

TEST(PlotTest, NumberTooLargeForADoubleNamesLineColumnAndNumber) {
  // A report-fuzzer finding (tests/fuzz/regressions/report/number_overflow.json): nlohmann throws
  // out_of_range for such a number, which the reader must turn into InvalidInput.
  expect_bad_text(read_text_file(COLLMAP_SOURCE_DIR
                                 "/tests/fuzz/regressions/report/number_overflow.json"),
                  ":1:1: not valid JSON: the number 8E0505 is out of the range of a double");
  expect_bad_text("{\n  \"schema\": -1e999\n}\n",
                  ":2:13: not valid JSON: the number -1e999 is out of the range of a double");
}

TEST(PlotTest, WrongValuesNameTheirJsonPointerAndValue) {
  {
    json r = demo_report_json();
    r["schema"] = "collmap.study/1";
    expect_bad_report(r, ": /schema: expected \"collmap.report/1\", got \"collmap.study/1\"");
  }
  {
    json r = demo_report_json();
    r["robots"][1].erase("trajectory");
    expect_bad_report(r, ": /robots/1/trajectory: missing");
  }
  {
    json r = demo_report_json();
    r["pairs"][0]["box"]["t_start"] = "2.88";
    expect_bad_report(r, ": /pairs/0/box/t_start: expected a number, got \"2.88\"");
  }
  {
    json r = demo_report_json();
    r["pairs"][0]["region"]["samples"][3]["s"][0] = json::array({2.5, 1.0});
    expect_bad_report(r, ": /pairs/0/region/samples/3/s/0: expected an interval [lo, hi] with lo <= hi, got [2.5,1.0]");
  }
  {
    json r = demo_report_json();
    r["pairs"][0]["low"] = "r9";
    expect_bad_report(r, ": /pairs/0/low: no robot named \"r9\" in /robots");
  }
  {
    json r = demo_report_json();
    r["robots"][0]["trajectory"][5][0] = 0.03;
    expect_bad_report(r, ": /robots/0/trajectory/5/0: expected a time later than the previous sample's 0.04, got 0.03");
  }
  {
    json r = demo_report_json();
    r["servo_period"] = 0;
    expect_bad_report(r, ": /servo_period: expected a number > 0, got 0");
  }
  {
    json r = demo_report_json();
    r["pairs"][0]["avoidance"]["translations"][0]["direction"] = json::array({1.0});
    expect_bad_report(r, ": /pairs/0/avoidance/translations/0/direction: expected an array of 2 items, got [1.0]");
  }
  {
    json r = demo_report_json();
    r["robots"][1]["name"] = "r1";
    expect_bad_report(r, ": /robots/1/name: duplicate robot name \"r1\"");
  }
  expect_bad_report(json::array({1, 2}), ": (root): expected an object, got [1,2]");
}

TEST(PlotTest, BadOptionsAreUsageErrors) {
  const DemoOutputs& o = outputs();
  ASSERT_EQ(o.demo.code, kExitDone) << o.demo.err;
  const TempFolder dir("apps_plot_options");
  const std::string report = o.file("report.json");
  const std::string out = dir.file("out.svg");
  {
    const CliRun r = run_collmap({"plot", report, "--figure", "region", "-o", out});
    EXPECT_EQ(r.code, kExitBadInput);
    EXPECT_THAT(r.err, HasSubstr("--figure"));
  }
  {
    const CliRun r = run_collmap({"plot", report, "--figure", "map", "--pair", "r1,r9", "-o", out});
    EXPECT_EQ(r.code, kExitBadInput);
    EXPECT_EQ(r.err, "collmap: --pair: no robot named 'r9' in " + report + "\n");
  }
  {
    const CliRun r = run_collmap({"plot", report, "--figure", "map", "--pair", "r2,r1", "-o", out});
    EXPECT_EQ(r.code, kExitBadInput);
    EXPECT_EQ(r.err, "collmap: --pair: " + report +
                         " holds no pair with 'r2' as the high robot and 'r1' as the low one\n");
  }
  {
    const CliRun r = run_collmap({"plot", report, "--figure", "map", "--pair", "r1", "-o", out});
    EXPECT_EQ(r.code, kExitBadInput);
    EXPECT_EQ(r.err, "collmap: --pair: expected HIGH,LOW (two robot names), got 'r1'\n");
  }
  {
    // --figure study reads a study, not a report.
    const CliRun r = run_collmap({"plot", report, "--figure", "study", "-o", out});
    EXPECT_EQ(r.code, kExitBadInput);
    EXPECT_EQ(r.err, "collmap: " + report +
                         ": /schema: expected \"collmap.study/1\", got \"collmap.report/1\"\n");
  }
  {
    const CliRun r = run_collmap({"plot", o.study_json(), "--figure", "study", "--pair", "r1,r2", "-o", out});
    EXPECT_EQ(r.code, kExitBadInput);
    EXPECT_EQ(r.err, "collmap: --pair: a study holds one pair; --pair applies to --figure paths, "
                     "map and areas\n");
  }
  {
    // A report without pairs has nothing to plot.
    json r = demo_report_json();
    r["pairs"] = json::array();
    const std::string file = dir.write("nopairs.json", r.dump());
    const CliRun c = run_collmap({"plot", file, "--figure", "map", "-o", out});
    EXPECT_EQ(c.code, kExitBadInput);
    EXPECT_EQ(c.err, "collmap: " + file + ": /pairs: the report holds no pair of robots to plot\n");
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(PlotTest, BadStudyValuesNameTheirJsonPointer) {
  const DemoOutputs& o = outputs();
  ASSERT_EQ(o.study.code, kExitDone) << o.study.err;
  json study = json::parse(read_text_file(o.study_json()));
  study["rows"][1]["exact_distances"][2] = "far";
  const TempFolder dir("apps_plot_bad_study");
  const std::string file = dir.write("study.json", study.dump());
  const CliRun r = run_collmap({"plot", file, "--figure", "study", "-o", dir.file("out.svg")});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_EQ(r.err, "collmap: " + file +
                       ": /rows/1/exact_distances/2: expected a number or null, got \"far\"\n");
}

// --- the areas figure -----------------------------------------------------------------------------

/// The centre of a marker element (circle, or the polygon of a diamond), in pixels.
Vec2 marker_centre(const xml::XMLElement& e) {
  if (std::string(e.Name()) == "circle") return {e.DoubleAttribute("cx"), e.DoubleAttribute("cy")};
  Vec2 c = Vec2::Zero();
  const std::vector<Vec2> pts = parse_points(e.Attribute("points"));
  for (const Vec2& p : pts) c += p;
  return c / static_cast<double>(pts.size());
}

/// The distance from p to the nearest edge of the closed ring.
double ring_distance(const json& ring, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 a(ring[i][0].get<double>(), ring[i][1].get<double>());
    const Vec2 b(ring[(i + 1) % ring.size()][0].get<double>(),
                 ring[(i + 1) % ring.size()][1].get<double>());
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    d = std::min(d, (p - (a + t * (b - a))).norm());
  }
  return d;
}

/// The areas of the demo's pair as JSON.
json demo_areas_json() {
  return json::parse(read_text_file(outputs().file("report.json"))).at("pairs").at(0).at("areas");
}

TEST(PlotTest, AreasFigureDrawsTheAreasLabelledAndTheStartPointsOfTheCases) {
  const DemoOutputs& o = outputs();
  ASSERT_EQ(o.demo.code, kExitDone) << o.demo.err;
  const SvgFile svg(o.file("areas.svg"));
  expect_plain_svg(svg);
  const auto collision = find_all(svg, "path", "collision-area");
  ASSERT_EQ(collision.size(), 1U);
  EXPECT_THAT(collision[0]->Attribute("d"), HasSubstr("Z"));
  EXPECT_EQ(find_all(svg, "path", "free-area").size(), 2U);  // the paper's B and C
  EXPECT_EQ(find_all(svg, "path", "area-B").size(), 1U);
  EXPECT_EQ(find_all(svg, "path", "area-C").size(), 1U);
  const std::vector<std::string> t = texts(svg);
  EXPECT_THAT(t, ::testing::Contains("Collision and non-collision areas of r2\u2019s start point"));
  EXPECT_THAT(t, ::testing::Contains("x (m)"));
  EXPECT_THAT(t, ::testing::Contains("y (m)"));
  EXPECT_THAT(t, ::testing::Contains(HasSubstr("A: collision area, 8.41 m\u00b2")));
  EXPECT_THAT(t, ::testing::Contains(HasSubstr("B: r1 passes first")));
  EXPECT_THAT(t, ::testing::Contains(HasSubstr("C: r2 passes first")));
  EXPECT_THAT(t, ::testing::Contains("start of case 1 (+u_H), 0.781 m"));
  EXPECT_THAT(t, ::testing::Contains("start of optimal, 0.565 m"));
  // The areas' labels in the plot (not only in the legend).
  for (const char* cls : {"area-A", "area-B", "area-C"}) {
    const auto label = find_all(svg, "text", cls);
    ASSERT_EQ(label.size(), 1U) << cls;
    EXPECT_EQ(std::string(label[0]->GetText()).substr(0, 1), std::string(cls).substr(5)) << cls;
  }

  // The start points: the original one and those of cases 1-4 and the optimal translation, at
  // start + exact distance x direction on the same scale on both axes.
  const Report report = read_report(o.file("report.json"));
  const ReportPair& pair = report.pairs[0];
  const auto original = find_all(svg, "circle", "original");
  ASSERT_EQ(original.size(), 1U);
  const Vec2 s0 = marker_centre(*original[0]);
  const auto r2 = find_all(svg, "polyline", "robot-r2");
  ASSERT_EQ(r2.size(), 1U);
  const std::vector<Vec2> px = parse_points(r2[0]->Attribute("points"));
  const std::vector<Vec2>& m = report.robots[1].path;
  ASSERT_EQ(px.size(), m.size());
  EXPECT_NEAR((px.front() - s0).norm(), 0.0, 0.02);  // r2's path starts at the original start
  const double sx = (px.back().x() - px.front().x()) / (m.back().x() - m.front().x());
  const double sy = -(px.back().y() - px.front().y()) / (m.back().y() - m.front().y());
  EXPECT_NEAR(sx / sy, 1.0, 0.01);
  std::vector<const xml::XMLElement*> starts = find_all(svg, "circle", "case-start");
  ASSERT_EQ(starts.size(), 4U);
  const auto optimal = find_all(svg, "polygon", "optimal");
  ASSERT_EQ(optimal.size(), 1U);
  starts.push_back(optimal[0]);
  const json areas = demo_areas_json();
  for (std::size_t c = 0; c < 5; ++c) {
    SCOPED_TRACE(c + 1);
    const Vec2 delta = c < 4 ? Vec2(pair.translations[c].direction *
                                    pair.translations[c].exact_distance.value())
                             : pair.optimal.value();
    if (c < 4) {
      EXPECT_NE(std::string(starts[c]->Attribute("class")).find("case-" + std::to_string(c + 1)),
                std::string::npos);
    }
    const Vec2 at = marker_centre(*starts[c]);
    EXPECT_NEAR(at.x(), s0.x() + sx * delta.x(), 0.05);
    EXPECT_NEAR(at.y(), s0.y() - sx * delta.y(), 0.05);
    // On the boundary of A: the paper's s-type curves.
    EXPECT_LT(ring_distance(areas.at("collision").at(0).at("outer"), delta), 2e-3);
  }
}

TEST(PlotTest, PlotDrawsTheAreasOfTheDemoAndOfCollmapAreas) {
  const DemoOutputs& o = outputs();
  ASSERT_EQ(o.demo.code, kExitDone) << o.demo.err;
  const TempFolder dir("apps_plot_areas");
  const std::string out = dir.file("sub/areas.svg");
  const CliRun r = run_collmap({"plot", o.file("report.json"), "--figure", "areas", "--pair",
                                "r1,r2", "-o", out});
  ASSERT_EQ(r.code, kExitDone) << r.err;
  EXPECT_EQ(r.out, "figure: " + out + "\n");
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(read_text_file(out), read_text_file(o.file("areas.svg")));

  // `collmap areas` writes the same areas for the same scenario.
  ASSERT_EQ(run_collmap({"areas", scenario_file("paper_table1.yaml"), "--out", dir.file("areas")})
                .code,
            kExitDone);
  const std::string from_areas = dir.file("from_areas.svg");
  const CliRun a = run_collmap(
      {"plot", dir.file("areas/report.json"), "--figure", "areas", "-o", from_areas});
  ASSERT_EQ(a.code, kExitDone) << a.err;
  const SvgFile svg(from_areas);
  expect_plain_svg(svg);
  EXPECT_EQ(find_all(svg, "path", "collision-area").size(), 1U);
  EXPECT_EQ(find_all(svg, "path", "free-area").size(), 2U);
}

TEST(PlotTest, AreasFigureWithoutACollisionShowsNoTranslation) {
  const TempFolder dir("apps_plot_areas_free");
  ASSERT_EQ(run_collmap({"areas", scenario_file("no_collision.yaml"), "--out", dir.file("a")}).code,
            kExitDone);
  const std::string out = dir.file("areas.svg");
  const CliRun r = run_collmap({"plot", dir.file("a/report.json"), "--figure", "areas", "-o", out});
  ASSERT_EQ(r.code, kExitDone) << r.err;
  const SvgFile svg(out);
  expect_plain_svg(svg);
  EXPECT_EQ(find_all(svg, "path", "collision-area").size(), 1U);
  EXPECT_EQ(find_all(svg, "path", "free-area").size(), 2U);
  // Every distance is 0: no start points of the cases, and the original start lies in B.
  EXPECT_EQ(find_all(svg, "circle", "case-start").size(), 0U);
  EXPECT_EQ(find_all(svg, "circle", "original").size(), 1U);
  const std::vector<std::string> t = texts(svg);
  EXPECT_THAT(t, ::testing::Contains("original start of r2 (in B)"));
  EXPECT_THAT(t, ::testing::Contains("no collision: no translation needed"));
}

TEST(PlotTest, DemoRunsTheVelocityStudyOfThePaper) {
  const DemoOutputs& o = outputs();
  ASSERT_EQ(o.demo.code, kExitDone) << o.demo.err;
  const Study study = read_study(o.file("study.json"));
  EXPECT_EQ(study.high, "r1");
  EXPECT_EQ(study.low, "r2");
  std::vector<double> factors;
  for (const StudyRow& row : study.rows) factors.push_back(row.factor);
  EXPECT_EQ(factors, (std::vector<double>{0.85, 0.9, 1.0, 1.1, 1.2}));
  const SvgFile svg(o.file("study.svg"));
  expect_plain_svg(svg);
  EXPECT_EQ(find_all(svg, "polyline", "exact").size(), 4U);
  EXPECT_EQ(find_all(svg, "polyline", "paper").size(), 4U);
  // The same figure as `collmap plot --figure study` draws from the demo's study.json.
  const TempFolder dir("apps_plot_demo_study");
  const std::string out = dir.file("study.svg");
  ASSERT_EQ(run_collmap({"plot", o.file("study.json"), "--figure", "study", "-o", out}).code,
            kExitDone);
  EXPECT_EQ(read_text_file(out), read_text_file(o.file("study.svg")));
}

TEST(PlotTest, AreasFigureOfAReportWithoutAreasSaysToRunCollmapAreas) {
  const DemoOutputs& o = outputs();
  ASSERT_EQ(o.demo.code, kExitDone) << o.demo.err;
  const TempFolder dir("apps_plot_no_areas");
  const std::string out = dir.file("out.svg");
  {
    json r = demo_report_json();
    r["pairs"][0].erase("areas");
    const std::string file = dir.write("report.json", r.dump(1));
    const CliRun c = run_collmap({"plot", file, "--figure", "areas", "-o", out});
    EXPECT_EQ(c.code, kExitBadInput);
    EXPECT_EQ(c.out, "");
    EXPECT_EQ(c.err, "collmap: " + file +
                         ": /pairs/0/areas: missing (the areas of r1 and r2); run `collmap areas "
                         "paper_table1.yaml --out DIR` and plot DIR/report.json\n");
    // The other figures do not need the areas.
    EXPECT_EQ(run_collmap({"plot", file, "--figure", "map", "-o", dir.file("map.svg")}).code,
              kExitDone);
  }
  {
    // The report of `collmap analyze` has no areas.
    const std::string an = dir.file("an");
    ASSERT_EQ(run_collmap({"analyze", scenario_file("paper_table1.yaml"), "--out", an}).code,
              kExitDone);
    const std::string file = an + "/report.json";
    const CliRun c = run_collmap({"plot", file, "--figure", "areas", "-o", out});
    EXPECT_EQ(c.code, kExitBadInput);
    EXPECT_EQ(c.err, "collmap: " + file + ": /pairs/0/areas: missing (the areas of r1 and r2); "
                     "run `collmap areas " + scenario_file("paper_table1.yaml") +
                     " --out DIR` and plot DIR/report.json\n");
  }
  {
    // Areas that could not be computed (3-D paths) say why.
    json r = demo_report_json();
    json& a = r["pairs"][0]["areas"];
    a["status"] = "not_planar";
    a["reason"] = "r1's z varies";
    a["collision"] = json::array();
    a["free"] = json::array();
    const std::string file = dir.write("flat.json", r.dump(1));
    const CliRun c = run_collmap({"plot", file, "--figure", "areas", "-o", out});
    EXPECT_EQ(c.code, kExitBadInput);
    EXPECT_EQ(c.err, "collmap: " + file +
                         ": /pairs/0/areas/status: \"not_planar\": no areas to draw (r1's z varies)\n");
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(PlotTest, WrongAreasValuesNameTheirJsonPointer) {
  {
    json r = demo_report_json();
    r["pairs"][0]["areas"]["free"][1]["passes_first"] = "both";
    expect_bad_report(r, ": /pairs/0/areas/free/1/passes_first: expected \"high\", \"low\" or "
                         "\"undecided\", got \"both\"");
  }
  {
    json r = demo_report_json();
    r["pairs"][0]["areas"]["collision"][0]["outer"] = json::array({json::array({0.0, 0.0})});
    expect_bad_report(r, ": /pairs/0/areas/collision/0/outer: expected an array of at least 3 "
                         "items, got [[0.0,0.0]]");
  }
  {
    json r = demo_report_json();
    r["pairs"][0]["areas"]["window"] = json::array({1.0, 0.0, 0.0, 1.0});
    expect_bad_report(r, ": /pairs/0/areas/window: expected [xmin, ymin, xmax, ymax] with xmin < "
                         "xmax and ymin < ymax, got [1.0,0.0,0.0,1.0]");
  }
}

// --- the writer -------------------------------------------------------------------------------------

TEST(SvgWriterTest, EscapesTextAndFormatsNumbers) {
  EXPECT_EQ(xml_escape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  EXPECT_EQ(svg_number(1.5), "1.5");
  EXPECT_EQ(svg_number(2.0), "2");
  EXPECT_EQ(svg_number(-0.001), "0");
  EXPECT_EQ(svg_number(-1.256), "-1.26");
  EXPECT_EQ(svg_number(std::nan("")), "0");
  SvgWriter w(100, 50, "a <title>");
  w.open("g", {{"class", "x\"y"}});
  w.text(1, 2, "r1 & r2", 13);
  std::string doc = w.finish();
  xml::XMLDocument parsed;
  ASSERT_EQ(parsed.Parse(doc.c_str(), doc.size()), xml::XML_SUCCESS) << doc;
  EXPECT_STREQ(parsed.RootElement()->FirstChildElement("title")->GetText(), "a <title>");
  EXPECT_STREQ(parsed.RootElement()->FirstChildElement("g")->Attribute("class"), "x\"y");
  EXPECT_STREQ(parsed.RootElement()->FirstChildElement("g")->FirstChildElement("text")->GetText(),
               "r1 & r2");
  EXPECT_THROW(w.close(), std::logic_error);
}

}  // namespace
}  // namespace collmap::cli
