// SPDX-License-Identifier: MIT
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace collmap::test_support {

/// Validates instance against schema with a small subset of JSON Schema draft 2020-12, enough for
/// the project's schemas (data/schema/*.schema.json):
/// - type (a name or a list of names: null, boolean, object, array, string, number, integer),
///   enum, const;
/// - objects: required, properties, additionalProperties (boolean or schema);
/// - arrays: prefixItems, items (for the elements after prefixItems), minItems, maxItems;
/// - numbers: minimum, maximum, exclusiveMinimum, exclusiveMaximum;
/// - $ref to a JSON pointer inside schema ("#/$defs/name"); boolean schemas.
/// Annotations ($schema, $id, $comment, $defs, title, description, default, examples) are
/// ignored. Any other keyword is reported as an error, so a schema never passes by being
/// misunderstood. Returns one message per violation, "<JSON pointer into instance>: <what>"
/// ("(root)" for the whole document); empty when instance is valid.
std::vector<std::string> schema_errors(const nlohmann::json& instance,
                                       const nlohmann::json& schema);

/// Parses the JSON file at path; throws std::runtime_error naming the file when it cannot be read
/// or parsed.
nlohmann::json read_json_file(const std::string& path);

}  // namespace collmap::test_support
