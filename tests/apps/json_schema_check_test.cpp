// SPDX-License-Identifier: MIT
// The test-only JSON Schema subset checker (tests/support/json_schema_check.hpp).
#include "support/json_schema_check.hpp"

#include "support/temp_folder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace collmap::test_support {
namespace {

using nlohmann::json;
using Errors = std::vector<std::string>;
using ::testing::HasSubstr;

TEST(JsonSchemaCheckTest, ChecksTypesIncludingListsOfTypesAndNull) {
  const json number = {{"type", "number"}};
  EXPECT_EQ(schema_errors(json(1.5), number), Errors{});
  EXPECT_EQ(schema_errors(json(2), number), Errors{});
  EXPECT_EQ(schema_errors(json("1.5"), number),
            Errors{"(root): expected type number, got string"});
  EXPECT_EQ(schema_errors(json(nullptr), number), Errors{"(root): expected type number, got null"});

  const json nullable = {{"type", json::array({"number", "null"})}};
  EXPECT_EQ(schema_errors(json(nullptr), nullable), Errors{});
  EXPECT_EQ(schema_errors(json(0.25), nullable), Errors{});
  EXPECT_EQ(schema_errors(json(true), nullable),
            Errors{"(root): expected type number or null, got boolean"});

  const json integer = {{"type", "integer"}};
  EXPECT_EQ(schema_errors(json(3), integer), Errors{});
  EXPECT_EQ(schema_errors(json(3.0), integer), Errors{});
  EXPECT_EQ(schema_errors(json(3.5), integer), Errors{"(root): expected type integer, got number"});

  for (const char* t : {"object", "array", "string", "boolean"}) {
    EXPECT_EQ(schema_errors(json(1), {{"type", t}}).size(), 1U) << t;
  }
  EXPECT_EQ(schema_errors(json::object(), {{"type", "object"}}), Errors{});
  EXPECT_EQ(schema_errors(json::array(), {{"type", "array"}}), Errors{});
  EXPECT_EQ(schema_errors(json("x"), {{"type", "string"}}), Errors{});
  EXPECT_EQ(schema_errors(json(false), {{"type", "boolean"}}), Errors{});
}

TEST(JsonSchemaCheckTest, ChecksRequiredAndPropertiesWithPointers) {
  const json schema = json::parse(R"({
    "type": "object",
    "required": ["a", "b/c"],
    "properties": {
      "a": {"type": "object", "required": ["x"], "properties": {"x": {"type": "string"}}},
      "b/c": {"type": "number"},
      "t~": {"type": "number"}
    }
  })");
  EXPECT_EQ(schema_errors(json::parse(R"({"a": {"x": "ok"}, "b/c": 1, "extra": "allowed"})"),
                          schema),
            Errors{});
  EXPECT_EQ(schema_errors(json::parse(R"({"a": {}})"), schema),
            (Errors{"/a: missing required key 'x'", "(root): missing required key 'b/c'"}));
  EXPECT_EQ(schema_errors(json::parse(R"({"a": {"x": 1}, "b/c": "1", "t~": null})"), schema),
            (Errors{"/a/x: expected type string, got integer",
                    "/b~1c: expected type number, got string",
                    "/t~0: expected type number, got null"}));
  // required and properties say nothing about values that are not objects.
  EXPECT_EQ(schema_errors(json(nullptr), {{"required", {"a"}}}), Errors{});
}

TEST(JsonSchemaCheckTest, ChecksAdditionalProperties) {
  const json closed = json::parse(R"({"properties": {"a": {}}, "additionalProperties": false})");
  EXPECT_EQ(schema_errors(json::parse(R"({"a": 1})"), closed), Errors{});
  EXPECT_EQ(schema_errors(json::parse(R"({"a": 1, "b": 2})"), closed),
            Errors{"/b: no value is allowed here (schema false)"});
  const json typed = json::parse(R"({"additionalProperties": {"type": "number"}})");
  EXPECT_EQ(schema_errors(json::parse(R"({"a": "x"})"), typed),
            Errors{"/a: expected type number, got string"});
}

TEST(JsonSchemaCheckTest, ChecksItemsPrefixItemsAndCounts) {
  const json pair = json::parse(R"({
    "type": "array", "minItems": 2, "maxItems": 2,
    "prefixItems": [{"type": "number"}, {"type": "string"}]
  })");
  EXPECT_EQ(schema_errors(json::parse(R"([1, "a"])"), pair), Errors{});
  EXPECT_EQ(schema_errors(json::parse(R"([1])"), pair),
            Errors{"(root): expected at least 2 items, got 1"});
  EXPECT_EQ(schema_errors(json::parse(R"([1, 2, 3])"), pair),
            (Errors{"(root): expected at most 2 items, got 3",
                    "/1: expected type string, got integer"}));

  const json list = json::parse(
      R"({"type": "array", "items": {"type": "array", "items": {"type": "number"}}})");
  EXPECT_EQ(schema_errors(json::parse(R"([[1, 2], [3, "4"], []])"), list),
            Errors{"/1/1: expected type number, got string"});
  // items covers only the elements after prefixItems.
  const json tail =
      json::parse(R"({"prefixItems": [{"type": "string"}], "items": {"type": "number"}})");
  EXPECT_EQ(schema_errors(json::parse(R"(["a", 1, 2])"), tail), Errors{});
  EXPECT_EQ(schema_errors(json::parse(R"(["a", "b"])"), tail),
            Errors{"/1: expected type number, got string"});
}

TEST(JsonSchemaCheckTest, ChecksEnumConstAndBounds) {
  const json cases = {{"enum", {1, 2, 3, 4}}};
  EXPECT_EQ(schema_errors(json(3), cases), Errors{});
  EXPECT_EQ(schema_errors(json(3.0), cases), Errors{});
  EXPECT_EQ(schema_errors(json(5), cases), Errors{"(root): expected one of [1,2,3,4], got 5"});
  const json with_null = json::parse(R"({"enum": ["a", null]})");
  EXPECT_EQ(schema_errors(json(nullptr), with_null), Errors{});
  EXPECT_EQ(schema_errors(json("b"), with_null).size(), 1U);

  EXPECT_EQ(schema_errors(json("v1"), {{"const", "v1"}}), Errors{});
  EXPECT_EQ(schema_errors(json("v2"), {{"const", "v1"}}),
            Errors{"(root): expected \"v1\", got \"v2\""});

  EXPECT_EQ(schema_errors(json(0.0), {{"minimum", 0}}), Errors{});
  EXPECT_EQ(schema_errors(json(-0.5), {{"minimum", 0}}),
            Errors{"(root): expected a number >= 0, got -0.5"});
  EXPECT_EQ(schema_errors(json(0.0), {{"exclusiveMinimum", 0}}),
            Errors{"(root): expected a number > 0, got 0.0"});
  EXPECT_EQ(schema_errors(json(2), {{"maximum", 1}}),
            Errors{"(root): expected a number <= 1, got 2"});
  EXPECT_EQ(schema_errors(json(1), {{"exclusiveMaximum", 1}}),
            Errors{"(root): expected a number < 1, got 1"});
  // Bounds say nothing about values that are not numbers.
  EXPECT_EQ(schema_errors(json(nullptr), {{"minimum", 0}}), Errors{});
}

TEST(JsonSchemaCheckTest, FollowsLocalRefsAndBooleanSchemas) {
  const json schema = json::parse(R"({
    "type": "array",
    "items": {"$ref": "#/$defs/point"},
    "$defs": {"point": {"type": "array", "prefixItems": [{"type": "number"}, {"type": "number"}]}}
  })");
  EXPECT_EQ(schema_errors(json::parse("[[1, 2], [3, 4]]"), schema), Errors{});
  EXPECT_EQ(schema_errors(json::parse(R"([[1, 2], [3, null]])"), schema),
            Errors{"/1/1: expected type number, got null"});
  EXPECT_THAT(schema_errors(json(1), {{"$ref", "#/$defs/none"}}),
              ::testing::ElementsAre(HasSubstr("does not resolve")));
  EXPECT_THAT(schema_errors(json(1), json::parse(R"({"$ref": "#"})")),
              ::testing::ElementsAre(HasSubstr("nests deeper than")));
  EXPECT_EQ(schema_errors(json(1), json(true)), Errors{});
  EXPECT_EQ(schema_errors(json(1), json(false)),
            Errors{"(root): no value is allowed here (schema false)"});
}

TEST(JsonSchemaCheckTest, ReportsKeywordsItDoesNotSupport) {
  // A keyword it would silently ignore could let an invalid document pass.
  EXPECT_EQ(schema_errors(json("abc"), {{"pattern", "^x"}, {"description", "ignored"}}),
            Errors{"(root): schema keyword 'pattern' at #/pattern is not supported"});
  EXPECT_EQ(schema_errors(json::parse(R"({"a": 1})"),
                          json::parse(R"({"properties": {"a": {"oneOf": []}}})")),
            Errors{"/a: schema keyword 'oneOf' at #/properties/a/oneOf is not supported"});
}

TEST(JsonSchemaCheckTest, ReadsJsonFilesAndNamesTheBadOnes) {
  const TempFolder dir("schema_check");
  EXPECT_EQ(read_json_file(dir.write("ok.json", R"({"a": [1, 2.5, null]})")),
            json::parse(R"({"a": [1, 2.5, null]})"));
  const std::string bad = dir.write("bad.json", "{\"a\": }");
  try {
    read_json_file(bad);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(bad + ": "));
  }
  EXPECT_THROW(read_json_file(dir.file("missing.json")), std::runtime_error);
}

}  // namespace
}  // namespace collmap::test_support
