// SPDX-License-Identifier: MIT
// `--padding` and the padding keys through the collmap command: the report's required and
// achieved clearances, the refusals, and plan's resolved.yaml.
#include "apps/cli_run.hpp"
#include "cli/exit_code.hpp"
#include "support/json_schema_check.hpp"
#include "support/temp_folder.hpp"
#include "support/two_robots.hpp"

#include <collmap/core/scenario.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace collmap::cli {
namespace {

using nlohmann::json;
using test_support::read_json_file;
using test_support::read_text_file;
using test_support::schema_errors;
using test_support::TempFolder;
using test_support::two_robots;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

/// A copy of the schema in which every object schema with properties refuses other keys.
json closed(json s) {
  if (s.is_object()) {
    if (s.contains("properties")) s["additionalProperties"] = false;
    for (auto& [key, value] : s.items()) value = closed(value);
  } else if (s.is_array()) {
    for (auto& value : s) value = closed(value);
  }
  return s;
}

// Every certified answer's min_clearance of a report pair, with where it is.
std::vector<std::pair<std::string, double>> certified_clearances(const json& pair) {
  std::vector<std::pair<std::string, double>> out;
  const auto add = [&](const std::string& where, const json& j) {
    if (j.contains("certified") && j["certified"] == true) {
      out.emplace_back(where, j["min_clearance"].get<double>());
    }
  };
  add("pair", pair);
  const json& a = pair["avoidance"];
  add("time_delay", a["time_delay"]);
  add("speed_reduction", a["speed_reduction"]);
  for (const json& t : a["translations"]) add("translation " + t["case"].dump(), t);
  add("optimal_translation", a["optimal_translation"]);
  return out;
}

TEST(PaddingCommandTest, AnalyzeReportsTheRequiredAndTheAchievedClearance) {
  const TempFolder dir("apps_padding");
  const std::string file = dir.write("s.yaml", two_robots());
  const CliRun r = run_collmap({"analyze", file, "--padding", "0.05", "--out", dir.file("out")});
  ASSERT_EQ(r.code, kExitDone) << r.err;
  EXPECT_THAT(r.out, HasSubstr("COLLIDES (required clearance 0.1000 m)"));
  EXPECT_THAT(r.out, HasSubstr("m, required 0.1000 m)"));
  const json report = read_json_file(dir.file("out/report.json"));
  EXPECT_EQ(schema_errors(report, closed(read_json_file(report_schema_file()))),
            std::vector<std::string>{});
  EXPECT_DOUBLE_EQ(report["robots"][0]["padding"].get<double>(), 0.05);
  const json& pair = report["pairs"][0];
  EXPECT_DOUBLE_EQ(pair["required_clearance"].get<double>(), 0.1);
  const auto certified = certified_clearances(pair);
  EXPECT_GE(certified.size(), 2u);  // the delay and the speed reduction here
  for (const auto& [where, c] : certified) {
    // Certified: the distance achieved is at least the one required (to the 1e-6 m tolerance).
    EXPECT_GE(c, 0.1 - 1e-6) << where;
  }
  // Without padding the same report has none of the padding keys.
  const CliRun plain = run_collmap({"analyze", file, "--out", dir.file("plain")});
  ASSERT_EQ(plain.code, kExitDone) << plain.err;
  const json unpadded = read_json_file(dir.file("plain/report.json"));
  EXPECT_FALSE(unpadded["pairs"][0].contains("required_clearance"));
  EXPECT_FALSE(unpadded["robots"][0].contains("padding"));
  EXPECT_THAT(plain.out, ::testing::Not(HasSubstr("required")));
}

TEST(PaddingCommandTest, TheFigureAndTheViewerDrawThePaddedOutline) {
  const TempFolder dir("apps_padding_draw");
  const std::string file = dir.write("s.yaml", two_robots("{type: box, size: [0.4, 0.3, 1]}"));
  for (const std::string padding : {"0", "0.05"}) {
    SCOPED_TRACE("padding " + padding);
    const std::string out = dir.file("out" + padding);
    ASSERT_EQ(run_collmap({"analyze", file, "--padding", padding, "--out", out}).code, kExitDone);
    const std::string report = out + "/report.json";
    ASSERT_EQ(run_collmap({"plot", report, "--figure", "paths", "-o", out + "/paths.svg"}).code,
              kExitDone);
    ASSERT_EQ(run_collmap({"view", report, "-o", out + "/view.html"}).code, kExitDone);
    const std::string svg = read_text_file(out + "/paths.svg");
    const std::string html = read_text_file(out + "/view.html");
    // A dashed outline per robot and drawn pose with padding; none without.
    if (padding == "0") {
      EXPECT_EQ(svg.find("class=\"padding"), std::string::npos);
      EXPECT_EQ(html.find("\"padding\":"), std::string::npos);
    } else {
      EXPECT_THAT(svg, HasSubstr("class=\"padding robot-r1\""));
      EXPECT_THAT(svg, HasSubstr("class=\"padding robot-r2\""));
      EXPECT_THAT(html, HasSubstr("\"padding\":0.05"));
    }
  }
}

TEST(PaddingCommandTest, BadPaddingOptionsAreRefused) {
  const TempFolder dir("apps_padding_bad");
  const std::string file = dir.write("s.yaml", two_robots());
  for (const std::string command : {"analyze", "areas", "plan", "compare"}) {
    for (const std::string value : {"-0.1", "nan", "inf", "11", "5cm"}) {
      SCOPED_TRACE(command + " --padding " + value);
      const CliRun r =
          run_collmap({command, file, "--padding", value, "--out", dir.file("out")});
      EXPECT_EQ(r.code, kExitBadInput);
      EXPECT_EQ(r.err, "collmap: --padding: must be a number from 0 to 10 m, got '" + value +
                           "'\n");
      EXPECT_FALSE(fs::exists(dir.file("out")));
    }
  }
}

TEST(PaddingCommandTest, PlanKeepsThePaddingsAndPlanningResolvedYamlChangesNothing) {
  const TempFolder dir("apps_padding_plan");
  const std::string file = dir.write(
      "s.yaml", two_robots("{type: box, size: [0.4, 0.3, 1]}") + "    padding: 0.08\n");
  const CliRun r = run_collmap({"plan", file, "--padding", "0.03", "--out", dir.file("a")});
  ASSERT_EQ(r.code, kExitDone) << r.err << r.out;
  const Scenario resolved = read_scenario(dir.file("a/resolved.yaml"));
  EXPECT_DOUBLE_EQ(resolved.padding, 0.03);
  ASSERT_TRUE(resolved.robots[1].padding.has_value());
  EXPECT_DOUBLE_EQ(*resolved.robots[1].padding, 0.08);
  const json report = read_json_file(dir.file("a/report.json"));
  EXPECT_EQ(report["plan"]["all_certified"], true);
  // Certified for 0.03 + 0.08 m: the distance achieved is at least that.
  EXPECT_GE(report["plan"]["min_clearance"].get<double>(), 0.11 - 1e-4);
  EXPECT_GE(report["plan"]["min_margin"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(report["pairs"][0]["required_clearance"].get<double>(), 0.11);
  EXPECT_EQ(report["pairs"][0]["collides"], false);
  const CliRun again = run_collmap({"plan", dir.file("a/resolved.yaml"), "--out", dir.file("b")});
  ASSERT_EQ(again.code, kExitDone) << again.err;
  EXPECT_EQ(read_text_file(dir.file("b/resolved.yaml")), read_text_file(dir.file("a/resolved.yaml")));
}

}  // namespace
}  // namespace collmap::cli
