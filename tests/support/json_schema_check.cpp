// SPDX-License-Identifier: MIT
#include "support/json_schema_check.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace collmap::test_support {
namespace {

using nlohmann::json;

constexpr int kMaxRefDepth = 64;

/// One step of a JSON pointer, escaped as RFC 6901 says.
std::string escape(const std::string& token) {
  std::string out;
  for (const char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

bool has_type(const json& value, const std::string& type) {
  if (type == "null") return value.is_null();
  if (type == "boolean") return value.is_boolean();
  if (type == "object") return value.is_object();
  if (type == "array") return value.is_array();
  if (type == "string") return value.is_string();
  if (type == "number") return value.is_number();
  if (type == "integer") {
    if (value.is_number_integer()) return true;
    if (!value.is_number_float()) return false;
    const double x = value.get<double>();
    return std::isfinite(x) && std::floor(x) == x;
  }
  return false;
}

std::string type_name(const json& value) {
  if (value.is_number()) return value.is_number_float() ? "number" : "integer";
  return value.type_name();
}

/// Walks instance and schema together, collecting errors.
class Checker {
 public:
  explicit Checker(const json& root) : root_(root) {}

  void check(const json& value, const json& schema, const std::string& where,
             const std::string& schema_where, int depth) {
    if (schema.is_boolean()) {
      if (!schema.get<bool>()) add(where, "no value is allowed here (schema false)");
      return;
    }
    if (!schema.is_object()) {
      add(where, "schema at " + schema_where + " is neither an object nor a boolean");
      return;
    }
    for (auto it = schema.begin(); it != schema.end(); ++it) {
      const std::string& key = it.key();
      const json& arg = it.value();
      const std::string at = schema_where + "/" + escape(key);
      if (key == "$schema" || key == "$id" || key == "$comment" || key == "$defs" ||
          key == "title" || key == "description" || key == "default" || key == "examples") {
        continue;
      } else if (key == "$ref") {
        check_ref(value, arg, where, at, depth);
      } else if (key == "type") {
        check_type(value, arg, where, at);
      } else if (key == "enum") {
        check_enum(value, arg, where, at);
      } else if (key == "const") {
        if (value != arg) add(where, "expected " + arg.dump() + ", got " + value.dump());
      } else if (key == "required") {
        check_required(value, arg, where, at);
      } else if (key == "properties") {
        check_properties(value, arg, where, at, depth);
      } else if (key == "additionalProperties") {
        check_additional(value, schema, arg, where, at, depth);
      } else if (key == "prefixItems") {
        check_prefix_items(value, arg, where, at, depth);
      } else if (key == "items") {
        check_items(value, schema, arg, where, at, depth);
      } else if (key == "minItems" || key == "maxItems") {
        check_count(value, key, arg, where, at);
      } else if (key == "minimum" || key == "maximum" || key == "exclusiveMinimum" ||
                 key == "exclusiveMaximum") {
        check_bound(value, key, arg, where, at);
      } else {
        add(where, "schema keyword '" + key + "' at " + at + " is not supported");
      }
    }
  }

  std::vector<std::string> take() { return std::move(errors_); }

 private:
  void add(const std::string& where, const std::string& what) {
    errors_.push_back((where.empty() ? std::string("(root)") : where) + ": " + what);
  }

  void check_ref(const json& value, const json& ref, const std::string& where,
                 const std::string& at, int depth) {
    if (!ref.is_string() || ref.get<std::string>().rfind('#', 0) != 0) {
      add(where, "$ref at " + at + " must be a string '#<JSON pointer>'");
      return;
    }
    if (depth >= kMaxRefDepth) {
      add(where, "$ref at " + at + " nests deeper than " + std::to_string(kMaxRefDepth));
      return;
    }
    const std::string pointer = ref.get<std::string>().substr(1);
    try {
      const json& target = root_.at(json::json_pointer(pointer));
      check(value, target, where, "#" + pointer, depth + 1);
    } catch (const json::exception&) {
      add(where, "$ref '" + ref.get<std::string>() + "' at " + at + " does not resolve");
    }
  }

  void check_type(const json& value, const json& type, const std::string& where,
                  const std::string& at) {
    std::vector<std::string> names;
    if (type.is_string()) {
      names.push_back(type.get<std::string>());
    } else if (type.is_array()) {
      for (const json& t : type) {
        if (!t.is_string()) {
          add(where, "type at " + at + " lists a non-string");
          return;
        }
        names.push_back(t.get<std::string>());
      }
    } else {
      add(where, "type at " + at + " must be a string or a list of strings");
      return;
    }
    std::string wanted;
    for (const std::string& n : names) {
      if (has_type(value, n)) return;
      wanted += (wanted.empty() ? "" : " or ") + n;
    }
    add(where, "expected type " + wanted + ", got " + type_name(value));
  }

  void check_enum(const json& value, const json& options, const std::string& where,
                  const std::string& at) {
    if (!options.is_array()) {
      add(where, "enum at " + at + " must be a list");
      return;
    }
    for (const json& o : options) {
      if (value == o) return;
    }
    add(where, "expected one of " + options.dump() + ", got " + value.dump());
  }

  void check_required(const json& value, const json& names, const std::string& where,
                      const std::string& at) {
    if (!names.is_array()) {
      add(where, "required at " + at + " must be a list");
      return;
    }
    if (!value.is_object()) return;
    for (const json& n : names) {
      if (!n.is_string()) {
        add(where, "required at " + at + " lists a non-string");
      } else if (!value.contains(n.get<std::string>())) {
        add(where, "missing required key '" + n.get<std::string>() + "'");
      }
    }
  }

  void check_properties(const json& value, const json& properties, const std::string& where,
                        const std::string& at, int depth) {
    if (!properties.is_object()) {
      add(where, "properties at " + at + " must be an object");
      return;
    }
    if (!value.is_object()) return;
    for (auto it = properties.begin(); it != properties.end(); ++it) {
      const auto found = value.find(it.key());
      if (found == value.end()) continue;
      check(*found, it.value(), where + "/" + escape(it.key()), at + "/" + escape(it.key()),
            depth);
    }
  }

  void check_additional(const json& value, const json& schema, const json& additional,
                        const std::string& where, const std::string& at, int depth) {
    if (!value.is_object()) return;
    const auto properties = schema.find("properties");
    for (auto it = value.begin(); it != value.end(); ++it) {
      const bool listed = properties != schema.end() && properties->is_object() &&
                          properties->contains(it.key());
      if (listed) continue;
      check(it.value(), additional, where + "/" + escape(it.key()), at, depth);
    }
  }

  void check_prefix_items(const json& value, const json& prefix, const std::string& where,
                          const std::string& at, int depth) {
    if (!prefix.is_array()) {
      add(where, "prefixItems at " + at + " must be a list");
      return;
    }
    if (!value.is_array()) return;
    for (std::size_t i = 0; i < prefix.size() && i < value.size(); ++i) {
      check(value[i], prefix[i], where + "/" + std::to_string(i), at + "/" + std::to_string(i),
            depth);
    }
  }

  void check_items(const json& value, const json& schema, const json& items,
                   const std::string& where, const std::string& at, int depth) {
    if (!value.is_array()) return;
    const auto prefix = schema.find("prefixItems");
    const std::size_t first =
        prefix != schema.end() && prefix->is_array() ? prefix->size() : std::size_t{0};
    for (std::size_t i = first; i < value.size(); ++i) {
      check(value[i], items, where + "/" + std::to_string(i), at, depth);
    }
  }

  void check_count(const json& value, const std::string& key, const json& bound,
                   const std::string& where, const std::string& at) {
    if (!bound.is_number_unsigned() && !bound.is_number_integer()) {
      add(where, key + " at " + at + " must be a non-negative integer");
      return;
    }
    if (!value.is_array()) return;
    const auto n = bound.get<long long>();
    const auto size = static_cast<long long>(value.size());
    if (key == "minItems" && size < n) {
      add(where, "expected at least " + std::to_string(n) + " items, got " +
                     std::to_string(size));
    } else if (key == "maxItems" && size > n) {
      add(where, "expected at most " + std::to_string(n) + " items, got " +
                     std::to_string(size));
    }
  }

  void check_bound(const json& value, const std::string& key, const json& bound,
                   const std::string& where, const std::string& at) {
    if (!bound.is_number()) {
      add(where, key + " at " + at + " must be a number");
      return;
    }
    if (!value.is_number()) return;
    const double x = value.get<double>();
    const double b = bound.get<double>();
    const bool ok = key == "minimum"            ? x >= b
                    : key == "maximum"          ? x <= b
                    : key == "exclusiveMinimum" ? x > b
                                                : x < b;
    if (!ok) {
      const char* relation = key == "minimum"            ? ">= "
                             : key == "maximum"          ? "<= "
                             : key == "exclusiveMinimum" ? "> "
                                                         : "< ";
      add(where, "expected a number " + std::string(relation) + bound.dump() + ", got " +
                     value.dump());
    }
  }

  const json& root_;
  std::vector<std::string> errors_;
};

}  // namespace

std::vector<std::string> schema_errors(const nlohmann::json& instance,
                                       const nlohmann::json& schema) {
  Checker checker(schema);
  checker.check(instance, schema, "", "#", 0);
  return checker.take();
}

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open");
  std::ostringstream text;
  text << f.rdbuf();
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace collmap::test_support
