// SPDX-License-Identifier: MIT
// Reads scenario files (version 1, see docs/scenario-format.md). Every value is checked here, so
// later code can trust a Scenario; every error names the file, line, dotted key and bad value.
#include <collmap/core/scenario.hpp>
#include <collmap/core/spec_checks.hpp>

#include <collmap/core/input_file.hpp>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>
#include <yaml-cpp/exceptions.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

namespace collmap {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxServoSamples = 10'000'000;  // a servo profile's samples

/// The document as a flat tree built from the parser's events: one item per node (maps hold
/// their keys and values alternately, an alias refers to its anchored item). About 80 bytes per
/// value, built in one pass; yaml-cpp's own node graph takes ~500 bytes and ~20 us per value.
class Tree {
 public:
  enum class Kind : std::uint8_t { Null, Scalar, Sequence, Map };
  struct Item {
    Kind kind = Kind::Null;
    int line = 0;                 // 1-based, 0 when the parser gave no mark
    std::uint32_t first_kid = 0;  // into kids
    std::uint32_t kid_count = 0;
    std::string text;             // scalars
    std::string tag;              // as the parser gave it ("?" plain, "!" quoted)
  };
  std::vector<Item> items;
  std::vector<std::uint32_t> kids;
};

/// A node of the Tree: the part of yaml-cpp's Node interface the reader needs.
class Node {
 public:
  Node() = default;
  Node(const Tree* tree, std::uint32_t index) : tree_(tree), index_(index) {}
  bool IsNull() const { return tree_ == nullptr || item().kind == Tree::Kind::Null; }
  bool IsScalar() const { return tree_ != nullptr && item().kind == Tree::Kind::Scalar; }
  bool IsSequence() const { return tree_ != nullptr && item().kind == Tree::Kind::Sequence; }
  bool IsMap() const { return tree_ != nullptr && item().kind == Tree::Kind::Map; }
  const std::string& Scalar() const { return item().text; }
  const std::string& Tag() const { return item().tag; }
  int line() const { return tree_ == nullptr ? 0 : item().line; }
  /// Items of a list; entries (key, value) of a map.
  std::size_t size() const {
    if (tree_ == nullptr) return 0;
    return item().kind == Tree::Kind::Map ? item().kid_count / 2 : item().kid_count;
  }
  /// The k-th child: of a list its k-th item, of a map keys at 2i, values at 2i + 1.
  Node kid(std::size_t k) const {
    return Node(tree_, tree_->kids[item().first_kid + k]);
  }

 private:
  const Tree::Item& item() const { return tree_->items[index_]; }
  const Tree* tree_ = nullptr;
  std::uint32_t index_ = 0;
};

/// A node of the document with the dotted key that leads to it and its 1-based line.
struct Value {
  Node node;
  std::string key;
  int line = 0;
};

/// One entry of a YAML map.
struct Entry {
  std::string name;
  int key_line = 0;
  Value value;
};

int line_of(const Node& node, int fallback) {
  const int line = node.line();
  return line == 0 ? fallback : line;
}

std::string child_key(const std::string& parent, const std::string& name) {
  return parent.empty() ? name : parent + "." + name;
}

/// What a node holds, for "expected ..., got ..." messages.
std::string describe_node(const Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  return "null";
}

bool is_one_of(const std::string& text, std::initializer_list<const char*> spellings) {
  return std::any_of(spellings.begin(), spellings.end(),
                     [&](const char* s) { return text == s; });
}

/// Parses a YAML 1.2 core-schema number (int or float, .inf and .nan included), nothing else.
std::optional<double> parse_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::size_t start = 0;
  bool negative = false;
  if (text[0] == '+' || text[0] == '-') {
    negative = text[0] == '-';
    start = 1;
  }
  const std::string rest = text.substr(start);
  if (is_one_of(rest, {".inf", ".Inf", ".INF"})) return negative ? -kInf : kInf;
  if (start == 0 && is_one_of(rest, {".nan", ".NaN", ".NAN"})) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (rest.empty() || !(rest[0] == '.' || (rest[0] >= '0' && rest[0] <= '9'))) return std::nullopt;
  double value = 0.0;
  const char* const first = rest.data();
  const char* const last = first + rest.size();
  const auto [end, error] = std::from_chars(first, last, value, std::chars_format::general);
  if (end != last) return std::nullopt;
  if (error == std::errc::result_out_of_range) {
    // Too large is infinite; too small (a negative exponent) is zero.
    const auto e = rest.find_first_of("eE");
    const bool tiny = e != std::string::npos && e + 1 < rest.size() && rest[e + 1] == '-';
    value = tiny ? 0.0 : kInf;
  } else if (error != std::errc()) {
    return std::nullopt;
  }
  return negative ? -value : value;
}

/// The text of a number for messages: as written, except that NaN and infinities read "nan",
/// "inf" and "-inf".
std::string number_text(double value, const std::string& written) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value) && written.find_first_of("eE") == std::string::npos) {
    return value > 0 ? "inf" : "-inf";
  }
  return written;
}

/// Thrown by DocumentStarts from inside the parser when a file holds more than the reader takes.
struct TooMuch {
  int line = 0;
  std::string what;
};

/// Builds the Tree of the first document from the parser's events, and notes the 1-based line
/// of the first node of every document (of the document's start when it has none). Counts the
/// values and the nesting on the way, and stops the parse (throws TooMuch) past
/// ScenarioLimits::kMaxYamlValues values or kMaxNesting levels: yaml-cpp refuses deep nesting
/// with the bare message "bad file".
class TreeBuilder : public YAML::EventHandler {
 public:
  std::vector<int> lines;
  Tree tree;

  /// The root of the first document (a null node when there is none).
  Node root() const {
    return tree.items.empty() ? Node() : Node(&tree, root_);
  }

  void OnDocumentStart(const YAML::Mark& mark) override {
    lines.push_back(mark.is_null() ? 0 : mark.line + 1);
    fresh_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    node(mark);
    add(Tree::Kind::Null, mark, anchor, {}, {});
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    node(mark);
    if (!building()) return;
    const auto found = anchors_.find(anchor);
    if (found == anchors_.end()) throw TooMuch{line_of_mark(mark), "an alias of no anchor"};
    attach(found->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    node(mark);
    add(Tree::Kind::Scalar, mark, anchor, tag, value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    node(mark);
    open(mark);
    start(Tree::Kind::Sequence, mark, anchor, tag);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    node(mark);
    open(mark);
    start(Tree::Kind::Map, mark, anchor, tag);
  }
  void OnMapEnd() override { close(); }

 private:
  static int line_of_mark(const YAML::Mark& mark) { return mark.is_null() ? 0 : mark.line + 1; }
  bool building() const { return lines.size() == 1; }
  void node(const YAML::Mark& mark) {
    if (++values_ > ScenarioLimits::kMaxYamlValues) {
      throw TooMuch{line_of_mark(mark),
                    "the file holds more than " + std::to_string(ScenarioLimits::kMaxYamlValues) +
                        " YAML values (numbers, strings, lists and maps), the limit for a "
                        "scenario file"};
    }
    if (!fresh_) return;
    fresh_ = false;
    if (!mark.is_null()) lines.back() = mark.line + 1;
  }
  void open(const YAML::Mark& mark) {
    if (++depth_ > ScenarioLimits::kMaxNesting) {
      throw TooMuch{line_of_mark(mark),
                    "lists and maps are nested more than " +
                        std::to_string(ScenarioLimits::kMaxNesting) +
                        " levels deep (a scenario nests at most 6)"};
    }
  }
  std::uint32_t make(Tree::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor,
                     const std::string& tag, const std::string& text) {
    const auto index = static_cast<std::uint32_t>(tree.items.size());
    Tree::Item item;
    item.kind = kind;
    item.line = line_of_mark(mark);
    item.tag = tag;
    item.text = text;
    tree.items.push_back(std::move(item));
    if (anchor != YAML::NullAnchor) anchors_[anchor] = index;
    return index;
  }
  void attach(std::uint32_t index) {
    if (open_.empty()) {
      root_ = index;
    } else {
      pending_.push_back(index);
    }
  }
  void add(Tree::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor,
           const std::string& tag, const std::string& text) {
    if (building()) attach(make(kind, mark, anchor, tag, text));
  }
  void start(Tree::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor,
             const std::string& tag) {
    if (!building()) return;
    const std::uint32_t index = make(kind, mark, anchor, tag, {});
    open_.push_back({index, pending_.size()});
  }
  void close() {
    --depth_;
    if (!building() || open_.empty()) return;
    const auto [index, from] = open_.back();
    open_.pop_back();
    Tree::Item& item = tree.items[index];
    item.first_kid = static_cast<std::uint32_t>(tree.kids.size());
    item.kid_count = static_cast<std::uint32_t>(pending_.size() - from);
    tree.kids.insert(tree.kids.end(), pending_.begin() + static_cast<std::ptrdiff_t>(from),
                     pending_.end());
    pending_.resize(from);
    attach(index);
  }

  bool fresh_ = false;
  std::size_t values_ = 0;
  std::size_t depth_ = 0;
  std::uint32_t root_ = 0;
  std::vector<std::pair<std::uint32_t, std::size_t>> open_;  // open containers, their first kid
  std::vector<std::uint32_t> pending_;  // finished children of the open containers
  std::unordered_map<YAML::anchor_t, std::uint32_t> anchors_;
};

/// Reads one document; holds the file name for messages and mesh paths.
class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {
    folder_ = std::filesystem::path(name_).parent_path();
  }

  Scenario scenario(const Node& root) const;

 private:
  SourceRef ref(const Value& v) const { return SourceRef{name_, v.line, v.key}; }
  SourceRef ref(int line, const std::string& key) const { return SourceRef{name_, line, key}; }
  [[noreturn]] void fail(const Value& v, const std::string& what) const {
    throw_invalid(ref(v), what);
  }
  /// Where the fields of a spec written as the map v (its entries found) are, for the checks of
  /// spec_checks.hpp: "points[2]" is the line of points' value, key "...points[2]".
  FieldWhere fields(const Value& v, const std::vector<Entry>& found) const;

  // Maps: entries in document order, with unknown and duplicate keys refused.
  std::vector<Entry> entries(const Value& map) const;
  void check_keys(const Value& map, const std::vector<Entry>& found,
                  std::initializer_list<const char*> allowed,
                  std::initializer_list<const char*> known = {},
                  const std::string& owner = {}) const;
  const Entry* find(const std::vector<Entry>& found, const char* name) const;
  const Value& require(const Value& map, const std::vector<Entry>& found,
                       const char* name) const;

  // Scalars.
  std::string text(const Value& v) const;
  double number(const Value& v) const;
  double finite(const Value& v) const;
  double positive(const Value& v, const char* unit) const;
  double non_negative(const Value& v, const char* unit) const;
  /// finite(v) with |x| <= limit; `range` names the range in the message.
  double within(const Value& v, double limit, const char* unit, const char* range) const;
  /// A coordinate of a point or position: |x| <= ScenarioLimits::kMaxCoordinate m.
  double coordinate(const Value& v) const;
  /// A body dimension (radius, edge, height): from kMinBodyExtent to kMaxBodyExtent m.
  double body_length(const Value& v) const;
  /// An angle in degrees: |a| <= kMaxAngleDeg.
  double angle(const Value& v) const;
  /// positive(v) and at most `limit` (unit and what the limit is, for the message).
  double positive_at_most(const Value& v, double limit, const char* unit) const;
  /// non_negative(v) and at most `limit`.
  double at_most_non_negative(const Value& v, double limit, const char* unit) const;
  // A body's padding, m: from 0 to ScenarioLimits::kMaxPadding.
  double padding(const Value& v) const;

  // Lists and points.
  std::vector<Value> list(const Value& v) const;
  /// list(v), refused when it holds more than `limit` items ("<what>").
  std::vector<Value> bounded_list(const Value& v, std::size_t limit, const char* what) const;
  Vec3 point(const Value& v) const;
  /// [x, y], each number read by `check` (coordinate, body_coordinate...).
  Vec2 point2(const Value& v, double (Reader::*check)(const Value&) const) const;
  Vec3 triple(const Value& v, double (Reader::*check)(const Value&) const) const;
  /// A point of a body's own frame (polygon vertex, mesh offset): |x| <= kMaxBodyExtent m.
  double body_coordinate(const Value& v) const;
  std::vector<Vec3> points(const Value& v) const;

  // Sections.
  ShapeSpec shape(const Value& v) const;
  PathSpec path(const Value& v) const;
  ProfileSpec profile(const Value& v) const;
  HeadingSpec heading(const Value& v) const;
  RobotSpec robot(const Value& v) const;
  ObstacleSpec obstacle(const Value& v) const;

  std::string name_;
  std::filesystem::path folder_;
};

std::vector<Entry> Reader::entries(const Value& map) const {
  constexpr std::size_t kScanKeys = 16;
  if (!map.node.IsMap()) fail(map, "expected a map, got " + describe_node(map.node));
  std::vector<Entry> out;
  std::unordered_map<std::string, int> first_line;  // key -> its line: linear in the keys
  out.reserve(map.node.size());
  for (std::size_t i = 0; i < map.node.size(); ++i) {
    const Node key = map.node.kid(2 * i);
    const int key_line = line_of(key, map.line);
    if (!key.IsScalar()) {
      throw_invalid(ref(key_line, map.key), "expected a key name, got " + describe_node(key));
    }
    const std::string& name = key.Scalar();
    // Small maps (every map of a scenario) are checked by a scan, larger ones by a hash: linear.
    std::optional<int> first;
    if (map.node.size() <= kScanKeys) {
      for (const Entry& e : out) {
        if (e.name == name) first = e.key_line;
      }
    } else if (const auto [seen, fresh] = first_line.emplace(name, key_line); !fresh) {
      first = seen->second;
    }
    if (first) {
      throw_invalid(ref(key_line, map.key), "duplicate key '" + name + "' (first at line " +
                                                std::to_string(*first) + ")");
    }
    const Node value = map.node.kid(2 * i + 1);
    // An empty value ("radius:") is marked on the next line; cite the key's line instead.
    const int value_line = value.IsNull() ? key_line : line_of(value, key_line);
    out.push_back(Entry{name, key_line, Value{value, child_key(map.key, name), value_line}});
  }
  return out;
}

void Reader::check_keys(const Value& map, const std::vector<Entry>& found,
                        std::initializer_list<const char*> allowed,
                        std::initializer_list<const char*> known, const std::string& owner) const {
  for (const Entry& e : found) {
    if (is_one_of(e.name, allowed)) continue;
    if (is_one_of(e.name, known)) {
      throw_invalid(ref(e.key_line, map.key),
                    "key '" + e.name + "' does not apply to " + owner);
    }
    throw_invalid(ref(e.key_line, map.key), "unknown key '" + e.name + "'");
  }
}

const Entry* Reader::find(const std::vector<Entry>& found, const char* name) const {
  for (const Entry& e : found) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

const Value& Reader::require(const Value& map, const std::vector<Entry>& found,
                             const char* name) const {
  const Entry* e = find(found, name);
  if (e == nullptr) fail(map, std::string("missing required key '") + name + "'");
  return e->value;
}

std::string Reader::text(const Value& v) const {
  if (!v.node.IsScalar()) fail(v, "expected a string, got " + describe_node(v.node));
  if (v.node.Scalar().empty()) fail(v, "must not be empty");
  return v.node.Scalar();
}

double Reader::number(const Value& v) const {
  if (!v.node.IsScalar()) fail(v, "expected a number, got " + describe_node(v.node));
  const std::string& tag = v.node.Tag();
  const bool plain = tag == "?" || tag == "tag:yaml.org,2002:float" ||
                     tag == "tag:yaml.org,2002:int";
  const std::optional<double> value = plain ? parse_number(v.node.Scalar()) : std::nullopt;
  if (!value) {
    fail(v, "expected a number, got " + describe_node(v.node) + (tag == "!" ? " (quoted)" : ""));
  }
  return *value;
}

double Reader::finite(const Value& v) const {
  const double x = number(v);
  if (!std::isfinite(x)) {
    fail(v, "must be a finite number, got " + number_text(x, v.node.Scalar()));
  }
  return x;
}

double Reader::positive(const Value& v, const char* unit) const {
  const double x = finite(v);
  if (!(x > 0.0)) {
    fail(v, std::string("must be a number > 0") + (*unit != '\0' ? " " : "") + unit + ", got " +
                v.node.Scalar());
  }
  return x;
}

double Reader::non_negative(const Value& v, const char* unit) const {
  const double x = finite(v);
  if (!(x >= 0.0)) {
    fail(v, std::string("must be a number >= 0") + (*unit != '\0' ? " " : "") + unit + ", got " +
                v.node.Scalar());
  }
  return x;
}

double Reader::within(const Value& v, double limit, const char* unit, const char* range) const {
  const double x = finite(v);
  if (!(std::abs(x) <= limit)) {
    fail(v, "must be a number from -" + limit_text(limit) + " to " + limit_text(limit) + " " +
                unit + " (" + range + "), got " + v.node.Scalar());
  }
  return x;
}

double Reader::coordinate(const Value& v) const {
  return within(v, ScenarioLimits::kMaxCoordinate, "m", "the range of coordinates");
}

double Reader::body_coordinate(const Value& v) const {
  return within(v, ScenarioLimits::kMaxBodyExtent, "m", "the size of a body");
}

double Reader::angle(const Value& v) const {
  return within(v, ScenarioLimits::kMaxAngleDeg, "degrees", "ten turns");
}

double Reader::body_length(const Value& v) const {
  const double x = positive(v, "m");
  if (!(x >= ScenarioLimits::kMinBodyExtent && x <= ScenarioLimits::kMaxBodyExtent)) {
    fail(v, "must be a number from " + limit_text(ScenarioLimits::kMinBodyExtent) + " to " +
                limit_text(ScenarioLimits::kMaxBodyExtent) +
                " m (the sizes of bodies collmap takes), got " + v.node.Scalar());
  }
  return x;
}

double Reader::positive_at_most(const Value& v, double limit, const char* unit) const {
  const double x = positive(v, unit);
  if (!(x <= limit)) {
    fail(v, "must be a number > 0 and at most " + limit_text(limit) + " " + unit + ", got " +
                v.node.Scalar());
  }
  return x;
}

double Reader::at_most_non_negative(const Value& v, double limit, const char* unit) const {
  const double x = non_negative(v, unit);
  if (!(x <= limit)) {
    fail(v, "must be a number from 0 to " + limit_text(limit) + " " + unit + ", got " +
                v.node.Scalar());
  }
  return x;
}

double Reader::padding(const Value& v) const {
  return at_most_non_negative(v, ScenarioLimits::kMaxPadding, "m");
}

std::vector<Value> Reader::list(const Value& v) const {
  if (!v.node.IsSequence()) fail(v, "expected a list, got " + describe_node(v.node));
  std::vector<Value> out;
  out.reserve(v.node.size());
  for (std::size_t i = 0; i < v.node.size(); ++i) {
    const Node item = v.node.kid(i);
    out.push_back(Value{item, v.key + "[" + std::to_string(i) + "]", line_of(item, v.line)});
  }
  return out;
}

std::vector<Value> Reader::bounded_list(const Value& v, std::size_t limit, const char* what) const {
  if (v.node.IsSequence() && v.node.size() > limit) {
    fail(v, "holds " + std::to_string(v.node.size()) + " " + what + "; the limit is " +
                std::to_string(limit));
  }
  return list(v);
}

Vec3 Reader::point(const Value& v) const {
  if (!v.node.IsSequence()) {
    fail(v, "expected a point [x, y] or [x, y, z], got " + describe_node(v.node));
  }
  const std::vector<Value> xs = list(v);
  if (xs.size() != 2 && xs.size() != 3) {
    fail(v, "expected a point [x, y] or [x, y, z], got " + std::to_string(xs.size()) +
                " numbers");
  }
  Vec3 p = Vec3::Zero();
  for (std::size_t i = 0; i < xs.size(); ++i) {
    p[static_cast<Eigen::Index>(i)] = coordinate(xs[i]);
  }
  return p;
}

Vec2 Reader::point2(const Value& v, double (Reader::*check)(const Value&) const) const {
  if (!v.node.IsSequence()) fail(v, "expected a point [x, y], got " + describe_node(v.node));
  const std::vector<Value> xs = list(v);
  if (xs.size() != 2) {
    fail(v, "expected a point [x, y], got " + std::to_string(xs.size()) + " numbers");
  }
  return Vec2((this->*check)(xs[0]), (this->*check)(xs[1]));
}

Vec3 Reader::triple(const Value& v, double (Reader::*check)(const Value&) const) const {
  if (!v.node.IsSequence()) fail(v, "expected [x, y, z], got " + describe_node(v.node));
  const std::vector<Value> xs = list(v);
  if (xs.size() != 3) fail(v, "expected [x, y, z], got " + std::to_string(xs.size()) + " numbers");
  return Vec3((this->*check)(xs[0]), (this->*check)(xs[1]), (this->*check)(xs[2]));
}

std::vector<Vec3> Reader::points(const Value& v) const {
  std::vector<Vec3> out;
  for (const Value& item : bounded_list(v, ScenarioLimits::kMaxPathPoints, "points")) {
    out.push_back(point(item));
  }
  return out;
}

FieldWhere Reader::fields(const Value& v, const std::vector<Entry>& found) const {
  return [this, v, found](const std::string& field) {
    const std::string base = field.substr(0, field.find('['));
    for (const Entry& e : found) {
      if (e.name == base) {
        SourceRef at = ref(e.value);
        at.key += field.substr(base.size());
        return at;
      }
    }
    return ref(v).with_key(field);
  };
}

ShapeSpec Reader::shape(const Value& v) const {
  const std::vector<Entry> found = entries(v);
  ShapeSpec s;
  s.where = ref(v);
  const Value& type_value = require(v, found, "type");
  const std::string type = text(type_value);
  const std::initializer_list<const char*> kKnown = {
      "type", "radius", "height", "size", "points", "file", "scale", "offset", "rpy_deg",
      "collision", "link", "package_paths"};
  if (type == "disc") {
    s.type = ShapeSpec::Type::Disc;
    check_keys(v, found, {"type", "radius", "height"}, kKnown, "a disc");
  } else if (type == "box") {
    s.type = ShapeSpec::Type::Box;
    check_keys(v, found, {"type", "size"}, kKnown, "a box");
  } else if (type == "sphere") {
    s.type = ShapeSpec::Type::Sphere;
    check_keys(v, found, {"type", "radius"}, kKnown, "a sphere");
  } else if (type == "cylinder") {
    s.type = ShapeSpec::Type::Cylinder;
    check_keys(v, found, {"type", "radius", "height"}, kKnown, "a cylinder");
  } else if (type == "capsule") {
    s.type = ShapeSpec::Type::Capsule;
    check_keys(v, found, {"type", "radius", "height"}, kKnown, "a capsule");
  } else if (type == "polygon") {
    s.type = ShapeSpec::Type::Polygon;
    check_keys(v, found, {"type", "points", "height"}, kKnown, "a polygon");
  } else if (type == "mesh") {
    s.type = ShapeSpec::Type::Mesh;
    check_keys(v, found, {"type", "file", "scale", "offset", "rpy_deg", "collision"}, kKnown,
               "a mesh");
  } else if (type == "urdf") {
    s.type = ShapeSpec::Type::Urdf;
    check_keys(v, found, {"type", "file", "link", "package_paths"}, kKnown, "a urdf robot");
  } else {
    fail(type_value, "unknown shape type '" + type +
                         "' (expected disc, box, sphere, cylinder, capsule, polygon, mesh or "
                         "urdf)");
  }

  switch (s.type) {
    case ShapeSpec::Type::Disc:
    case ShapeSpec::Type::Sphere:
    case ShapeSpec::Type::Cylinder:
    case ShapeSpec::Type::Capsule:
      s.radius = body_length(require(v, found, "radius"));
      break;
    case ShapeSpec::Type::Box: {
      const Value& size = require(v, found, "size");
      const std::vector<Value> xs = list(size);
      if (xs.size() != 3) {
        fail(size, "expected [x, y, z] edge lengths, got " + std::to_string(xs.size()) +
                       " numbers");
      }
      for (Eigen::Index i = 0; i < 3; ++i) {
        s.size[i] = body_length(xs[static_cast<std::size_t>(i)]);
      }
      break;
    }
    case ShapeSpec::Type::Polygon: {
      const Value& pts = require(v, found, "points");
      for (const Value& item : bounded_list(pts, ScenarioLimits::kMaxPolygonPoints, "points")) {
        s.points.push_back(point2(item, &Reader::body_coordinate));
      }
      break;
    }
    case ShapeSpec::Type::Mesh: {
      const std::filesystem::path file(text(require(v, found, "file")));
      s.file = file.is_absolute() ? file.string() : (folder_ / file).string();
      s.file_absolute = file.is_absolute();
      if (const Entry* e = find(found, "scale")) s.scale = positive(e->value, "");
      if (const Entry* e = find(found, "offset")) {
        s.offset = triple(e->value, &Reader::body_coordinate);
      }
      if (const Entry* e = find(found, "rpy_deg")) s.rpy_deg = triple(e->value, &Reader::angle);
      if (const Entry* e = find(found, "collision")) {
        const std::string model = text(e->value);
        if (model != "mesh" && model != "convex_hull") {
          fail(e->value, "unknown collision model '" + model + "' (expected mesh or convex_hull)");
        }
        s.convex_hull_model = model == "convex_hull";
      }
      break;
    }
    case ShapeSpec::Type::Urdf: {
      const std::filesystem::path file(text(require(v, found, "file")));
      s.file = file.is_absolute() ? file.string() : (folder_ / file).string();
      s.file_absolute = file.is_absolute();
      if (const Entry* e = find(found, "link")) s.link = text(e->value);
      if (const Entry* e = find(found, "package_paths")) {
        for (const Value& item :
             bounded_list(e->value, ScenarioLimits::kMaxPackagePaths, "package_paths")) {
          const std::filesystem::path dir(text(item));
          s.package_paths.push_back(dir.is_absolute() ? dir.string() : (folder_ / dir).string());
        }
      }
      break;
    }
  }
  if (const Entry* e = find(found, "height")) s.height = body_length(e->value);
  check_shape_spec(s, fields(v, found));
  return s;
}

PathSpec Reader::path(const Value& v) const {
  const std::vector<Entry> found = entries(v);
  PathSpec p;
  p.where = ref(v);
  const Value& type_value = require(v, found, "type");
  const std::string type = text(type_value);
  const std::initializer_list<const char*> kKnown = {"type",  "points",    "center",
                                                         "radius", "start_deg", "end_deg"};
  if (type == "line") {
    p.type = PathSpec::Type::Line;
  } else if (type == "polyline") {
    p.type = PathSpec::Type::Polyline;
  } else if (type == "spline") {
    p.type = PathSpec::Type::Spline;
  } else if (type == "bezier") {
    p.type = PathSpec::Type::Bezier;
  } else if (type == "arc") {
    p.type = PathSpec::Type::Arc;
  } else {
    fail(type_value,
         "unknown path type '" + type + "' (expected line, polyline, spline, bezier or arc)");
  }

  if (p.type == PathSpec::Type::Arc) {
    check_keys(v, found, {"type", "center", "radius", "start_deg", "end_deg"}, kKnown, "an arc");
    p.center = point(require(v, found, "center"));
    p.radius = positive_at_most(require(v, found, "radius"), ScenarioLimits::kMaxCoordinate, "m");
    p.start_deg = angle(require(v, found, "start_deg"));
    p.end_deg = angle(require(v, found, "end_deg"));
    check_path_spec(p, fields(v, found));
    return p;
  }

  check_keys(v, found, {"type", "points"}, kKnown, path_phrase(p.type));
  p.points = points(require(v, found, "points"));
  check_path_spec(p, fields(v, found));
  return p;
}

ProfileSpec Reader::profile(const Value& v) const {
  const std::vector<Entry> found = entries(v);
  ProfileSpec p;
  p.where = ref(v);
  if (const Entry* e = find(found, "type")) {
    const std::string type = text(e->value);
    if (type == "servo") {
      p.type = ProfileSpec::Type::Servo;
    } else if (type != "trapezoidal") {
      fail(e->value, "unknown profile type '" + type + "' (expected trapezoidal or servo)");
    }
  }
  if (p.type == ProfileSpec::Type::Trapezoidal) {
    check_keys(v, found, {"type", "vmax", "accel", "start_delay"});
  } else {
    check_keys(v, found, {"type", "vmax", "accel", "start_delay", "period", "s", "v"});
  }
  p.vmax = positive_at_most(require(v, found, "vmax"), ScenarioLimits::kMaxSpeed, "m/s");
  p.accel = positive_at_most(require(v, found, "accel"), ScenarioLimits::kMaxAccel, "m/s^2");
  if (const Entry* e = find(found, "start_delay")) p.start_delay = non_negative(e->value, "s");
  if (p.type == ProfileSpec::Type::Trapezoidal) return p;
  p.period = positive(require(v, found, "period"), "s");
  const Value& s_value = require(v, found, "s");
  const Value& v_value = require(v, found, "v");
  const std::vector<Value> s_items = list(s_value);
  const std::vector<Value> v_items = list(v_value);
  if (s_items.empty()) fail(s_value, "needs at least one sample");
  if (s_items.size() > kMaxServoSamples) {
    fail(s_value, "has " + std::to_string(s_items.size()) + " samples, more than the limit of " +
                      std::to_string(kMaxServoSamples));
  }
  if (v_items.size() != s_items.size()) {
    fail(v_value, "has " + std::to_string(v_items.size()) + " samples but s has " +
                      std::to_string(s_items.size()));
  }
  for (std::size_t i = 0; i < s_items.size(); ++i) {
    p.s.push_back(non_negative(s_items[i], "m"));
    if (i > 0 && p.s[i] < p.s[i - 1]) fail(s_items[i], "must not be smaller than the sample before");
    p.v.push_back(non_negative(v_items[i], "m/s"));
  }
  return p;
}

HeadingSpec Reader::heading(const Value& v) const {
  const std::vector<Entry> found = entries(v);
  HeadingSpec h;
  h.where = ref(v);
  const Value& mode_value = require(v, found, "mode");
  const std::string mode = text(mode_value);
  if (mode == "fixed") {
    h.mode = HeadingSpec::Mode::Fixed;
    check_keys(v, found, {"mode", "yaw_deg"});
    if (const Entry* e = find(found, "yaw_deg")) h.yaw_deg = angle(e->value);
  } else if (mode == "tangent") {
    h.mode = HeadingSpec::Mode::Tangent;
    check_keys(v, found, {"mode"}, {"yaw_deg"}, "mode 'tangent'");
  } else {
    fail(mode_value, "unknown heading mode '" + mode + "' (expected fixed or tangent)");
  }
  return h;
}

RobotSpec Reader::robot(const Value& v) const {
  const std::vector<Entry> found = entries(v);
  check_keys(v, found,
             {"name", "shape", "path", "profile", "heading", "policy", "limits", "padding"});
  RobotSpec r;
  r.where = ref(v);
  r.name = text(require(v, found, "name"));
  r.shape = shape(require(v, found, "shape"));
  r.path = path(require(v, found, "path"));
  r.profile = profile(require(v, found, "profile"));
  if (const Entry* e = find(found, "heading")) {
    r.heading = heading(e->value);
  } else {
    r.heading.where = ref(v.line, child_key(v.key, "heading"));
  }
  if (const Entry* e = find(found, "policy")) {
    const std::string policy = text(e->value);
    if (policy == "auto") {
      r.policy = Policy::Auto;
    } else if (policy == "delay") {
      r.policy = Policy::Delay;
    } else if (policy == "speed") {
      r.policy = Policy::Speed;
    } else if (policy == "translate") {
      r.policy = Policy::Translate;
    } else if (policy == "optimal") {
      r.policy = Policy::Optimal;
    } else {
      fail(e->value,
           "unknown policy '" + policy + "' (expected auto, delay, speed, translate or optimal)");
    }
  }
  r.limits.where = ref(v.line, child_key(v.key, "limits"));
  if (const Entry* e = find(found, "limits")) {
    const std::vector<Entry> limit_entries = entries(e->value);
    check_keys(e->value, limit_entries, {"max_delay", "max_translation"});
    r.limits.where = ref(e->value);
    if (const Entry* d = find(limit_entries, "max_delay")) {
      r.limits.max_delay = at_most_non_negative(d->value, ScenarioLimits::kMaxDelay, "s");
    }
    if (const Entry* d = find(limit_entries, "max_translation")) {
      r.limits.max_translation =
          at_most_non_negative(d->value, ScenarioLimits::kMaxTranslation, "m");
    }
  }
  if (const Entry* e = find(found, "padding")) r.padding = padding(e->value);
  return r;
}

ObstacleSpec Reader::obstacle(const Value& v) const {
  const std::vector<Entry> found = entries(v);
  check_keys(v, found, {"name", "shape", "position", "yaw_deg", "padding"});
  ObstacleSpec o;
  o.where = ref(v);
  if (const Entry* e = find(found, "name")) o.name = text(e->value);
  o.shape = shape(require(v, found, "shape"));
  o.position = point(require(v, found, "position"));
  if (const Entry* e = find(found, "yaw_deg")) o.yaw_deg = angle(e->value);
  if (const Entry* e = find(found, "padding")) o.padding = padding(e->value);
  return o;
}

Scenario Reader::scenario(const Node& root) const {
  const Value top{root, "", line_of(root, 1)};
  const std::vector<Entry> found = entries(top);
  check_keys(top, found,
             {"collmap", "servo_period", "tolerance", "padding", "robots", "obstacles",
              "workspace"});
  Scenario s;
  s.source = name_;

  const Value& version = require(top, found, "collmap");
  const std::optional<double> number_value =
      version.node.IsScalar() ? parse_number(version.node.Scalar()) : std::nullopt;
  if (!number_value || *number_value != 1.0) {
    const std::string got = version.node.IsScalar() ? version.node.Scalar()
                                                    : describe_node(version.node);
    fail(version, "unsupported version " + got + " (this reader reads version 1)");
  }
  s.version = 1;
  s.servo_period_where = ref(top.line, "servo_period");
  if (const Entry* e = find(found, "servo_period")) {
    s.servo_period = positive(e->value, "s");
    s.servo_period_where = ref(e->value);
  }
  s.tolerance_where = ref(top.line, "tolerance");
  if (const Entry* e = find(found, "tolerance")) {
    s.tolerance_where = ref(e->value);
    s.tolerance = positive(e->value, "m");
    if (!(s.tolerance >= ScenarioLimits::kMinTolerance &&
          s.tolerance <= ScenarioLimits::kMaxTolerance)) {
      fail(e->value, "must be a number from " + limit_text(ScenarioLimits::kMinTolerance) +
                         " to " + limit_text(ScenarioLimits::kMaxTolerance) + " m, got " +
                         e->value.node.Scalar());
    }
  }
  if (const Entry* e = find(found, "padding")) s.padding = padding(e->value);
  if (const Entry* e = find(found, "workspace")) {
    const std::vector<Entry> ws = entries(e->value);
    check_keys(e->value, ws, {"min", "max"});
    WorkspaceSpec w;
    w.where = ref(e->value);
    w.min = point2(require(e->value, ws, "min"), &Reader::coordinate);
    const Value& max_value = require(e->value, ws, "max");
    w.max = point2(max_value, &Reader::coordinate);
    if (!(w.max.x() > w.min.x() && w.max.y() > w.min.y())) {
      fail(max_value, "must be larger than min in x and y");
    }
    s.workspace = w;
  }

  // Names identify bodies in reports: unique over robots and obstacles.
  std::map<std::string, std::string> used;  // name -> key of its first use
  const auto claim = [&](const std::string& name, const Value& at, const std::string& owner,
                         const char* what) {
    const auto [it, fresh] = used.emplace(name, owner);
    if (!fresh) fail(at, std::string(what) + " '" + name + "' is already used by " + it->second);
  };

  const Value& robots = require(top, found, "robots");
  s.robots_where = ref(robots);
  const std::vector<Value> robot_values =
      bounded_list(robots, ScenarioLimits::kMaxRobots, "robots");
  if (robot_values.empty()) fail(robots, "needs at least one robot");
  for (const Value& rv : robot_values) {
    s.robots.push_back(robot(rv));
    const std::vector<Entry> robot_entries = entries(rv);
    claim(s.robots.back().name, find(robot_entries, "name")->value, rv.key, "name");
  }

  if (const Entry* e = find(found, "obstacles"); e != nullptr && !e->value.node.IsNull()) {
    const std::vector<Value> obstacle_values =
        bounded_list(e->value, ScenarioLimits::kMaxObstacles, "obstacles");
    for (std::size_t i = 0; i < obstacle_values.size(); ++i) {
      const Value& ov = obstacle_values[i];
      ObstacleSpec o = obstacle(ov);
      const std::vector<Entry> obstacle_entries = entries(ov);
      const Entry* name_entry = find(obstacle_entries, "name");
      if (name_entry != nullptr) {
        claim(o.name, name_entry->value, ov.key, "name");
      } else {
        o.name = "obstacle" + std::to_string(i);
        claim(o.name, ov, ov.key, "default name");
      }
      s.obstacles.push_back(std::move(o));
    }
  }
  return s;
}

}  // namespace

double padding_of(const Scenario& scenario, const RobotSpec& robot) {
  return robot.padding.value_or(scenario.padding);
}

double padding_of(const Scenario& scenario, const ObstacleSpec& obstacle) {
  return obstacle.padding.value_or(scenario.padding);
}

Scenario read_scenario(const std::string& file) {
  const auto io_error = [&](int code) {
    return IoError(file + ": cannot read the scenario file (" +
                   std::generic_category().message(code) + ")");
  };
  // Regular files only, checked before opening: opening a FIFO waits for a writer, a device may
  // never end.
  const InputFile input = InputFile::inspect(file);
  switch (input.kind) {
    case InputFile::Kind::LinkLoop:
      throw IoError(file + ": cannot read the scenario file (a symbolic link loop)");
    case InputFile::Kind::NotRegular:
      throw IoError(file + ": cannot read the scenario file (" + input.detail +
                    ", not a regular file)");
    case InputFile::Kind::Regular:
      if (input.bytes > ScenarioLimits::kMaxFileBytes) {
        throw_invalid(SourceRef{file, 0, ""},
                      "the file is larger than " + std::to_string(ScenarioLimits::kMaxFileBytes) +
                          " bytes, the limit for a scenario file");
      }
      break;
    default:
      break;  // missing or unreadable: fopen says why
  }
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (f == nullptr) throw io_error(errno);
  std::string text;
  char buffer[65536];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) {
    text.append(buffer, n);
    if (text.size() > ScenarioLimits::kMaxFileBytes) {
      std::fclose(f);
      throw_invalid(SourceRef{file, 0, ""},
                    "the file is larger than " + std::to_string(ScenarioLimits::kMaxFileBytes) +
                        " bytes, the limit for a scenario file");
    }
  }
  const int code = std::ferror(f) != 0 ? errno : 0;
  std::fclose(f);
  if (code != 0) throw io_error(code);
  return parse_scenario(text, file);
}

Scenario parse_scenario(const std::string& text, const std::string& name) {
  if (text.size() > ScenarioLimits::kMaxFileBytes) {
    throw_invalid(SourceRef{name, 0, ""},
                  "the file is larger than " + std::to_string(ScenarioLimits::kMaxFileBytes) +
                      " bytes, the limit for a scenario file");
  }
  // One pass of the parser's events builds the first document and counts the documents, up to a
  // bound: yaml-cpp 0.7's LoadAll never returns for some malformed texts (its parser yields empty
  // documents without end; found by the scenario fuzzer,
  // tests/fuzz/regressions/scenario/endless_documents.yaml).
  constexpr std::size_t kMaxDocuments = 100;
  TreeBuilder starts;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (starts.lines.size() <= kMaxDocuments && parser.HandleNextDocument(starts)) {
    }
  } catch (const TooMuch& e) {
    throw_invalid(SourceRef{name, e.line, ""}, e.what);
  } catch (const YAML::Exception& e) {
    throw_invalid(SourceRef{name, e.mark.is_null() ? 0 : e.mark.line + 1, ""},
                  "YAML syntax error: " + e.msg);
  }
  if (starts.lines.size() > 1) {
    throw_invalid(SourceRef{name, starts.lines[1], ""},
                  "the file holds " +
                      (starts.lines.size() > kMaxDocuments
                           ? "more than " + std::to_string(kMaxDocuments)
                           : std::to_string(starts.lines.size())) +
                      " YAML documents; a scenario is one document");
  }
  const Node root = starts.root();
  if (starts.lines.empty() || root.IsNull()) {
    throw_invalid(SourceRef{name, 0, ""}, "the file is empty; a scenario starts with 'collmap: 1'");
  }
  return Reader(name).scenario(root);
}

const char* to_string(ShapeSpec::Type type) {
  switch (type) {
    case ShapeSpec::Type::Disc: return "disc";
    case ShapeSpec::Type::Box: return "box";
    case ShapeSpec::Type::Sphere: return "sphere";
    case ShapeSpec::Type::Cylinder: return "cylinder";
    case ShapeSpec::Type::Capsule: return "capsule";
    case ShapeSpec::Type::Polygon: return "polygon";
    case ShapeSpec::Type::Mesh: return "mesh";
    case ShapeSpec::Type::Urdf: return "urdf";
  }
  return "?";
}

const char* to_string(Policy policy) {
  switch (policy) {
    case Policy::Auto: return "auto";
    case Policy::Delay: return "delay";
    case Policy::Speed: return "speed";
    case Policy::Translate: return "translate";
    case Policy::Optimal: return "optimal";
  }
  return "auto";
}

const char* to_string(PathSpec::Type type) {
  switch (type) {
    case PathSpec::Type::Line: return "line";
    case PathSpec::Type::Polyline: return "polyline";
    case PathSpec::Type::Spline: return "spline";
    case PathSpec::Type::Bezier: return "bezier";
    case PathSpec::Type::Arc: return "arc";
  }
  return "?";
}

}  // namespace collmap
