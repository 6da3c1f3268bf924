// SPDX-License-Identifier: MIT
#include "report/report_reader.hpp"

#include <collmap/core/error.hpp>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

namespace collmap::cli {
namespace {

using nlohmann::json;

const char* const kReportSchema = "collmap.report/1";
const char* const kStudySchema = "collmap.study/1";

std::string pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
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

// v as a short decimal ("0", "0.04").
std::string plain(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// The value as JSON text, cut to a length that fits in one line of an error message.
std::string shown(const json& j) {
  std::string text = j.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

// A value of the document with its JSON pointer, for reading with messages that name both.
class Node {
 public:
  Node(const json& j, std::string pointer, const std::string& file)
      : j_(j), pointer_(std::move(pointer)), file_(file) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InvalidInput(file_ + ": " + (pointer_.empty() ? std::string("(root)") : pointer_) +
                       ": " + what);
  }
  [[noreturn]] void expected(const std::string& what) const {
    fail("expected " + what + ", got " + shown(j_));
  }

  const json& value() const { return j_; }
  bool is_null() const { return j_.is_null(); }

  // The member key of an object; fails when this is not an object or key is missing.
  Node at(const std::string& key) const {
    if (!j_.is_object()) expected("an object");
    const auto it = j_.find(key);
    const std::string p = pointer_ + "/" + pointer_token(key);
    if (it == j_.end()) throw InvalidInput(file_ + ": " + p + ": missing");
    return Node(*it, p, file_);
  }
  bool has(const std::string& key) const {
    if (!j_.is_object()) expected("an object");
    return j_.contains(key);
  }
  // The items of an array of at least min_items (and at most max_items) items.
  std::vector<Node> items(std::size_t min_items = 0,
                          std::size_t max_items = static_cast<std::size_t>(-1)) const {
    if (!j_.is_array()) expected("an array");
    if (j_.size() < min_items || j_.size() > max_items) {
      if (min_items == max_items) {
        expected("an array of " + std::to_string(min_items) + " items");
      }
      if (max_items == static_cast<std::size_t>(-1)) {
        expected("an array of at least " + std::to_string(min_items) + " item" +
                 (min_items == 1 ? "" : "s"));
      }
      expected("an array of " + std::to_string(min_items) + " to " + std::to_string(max_items) +
               " items");
    }
    std::vector<Node> out;
    out.reserve(j_.size());
    for (std::size_t i = 0; i < j_.size(); ++i) {
      out.emplace_back(j_[i], pointer_ + "/" + std::to_string(i), file_);
    }
    return out;
  }

  double number() const {
    if (!j_.is_number()) expected("a number");
    const double v = j_.get<double>();
    if (!std::isfinite(v)) expected("a finite number");
    return v;
  }
  double number_at_least(double min) const {
    const double v = number();
    if (v < min) expected("a number >= " + plain(min));
    return v;
  }
  double positive() const {
    const double v = number();
    if (!(v > 0.0)) expected("a number > 0");
    return v;
  }
  std::optional<double> number_or_null() const {
    if (j_.is_null()) return std::nullopt;
    if (!j_.is_number()) expected("a number or null");
    return number();
  }
  int integer(int lo, int hi) const {
    const bool integral = j_.is_number_integer() ||
                          (j_.is_number_float() && std::floor(j_.get<double>()) == j_.get<double>());
    if (!integral || j_.get<double>() < lo || j_.get<double>() > hi) {
      expected("an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
    }
    return static_cast<int>(j_.get<double>());
  }
  bool boolean() const {
    if (!j_.is_boolean()) expected("true or false");
    return j_.get<bool>();
  }
  std::string string() const {
    if (!j_.is_string()) expected("a string");
    return j_.get<std::string>();
  }
  // [x, y] (or [x, y, z] when allow_z; z is dropped).
  Vec2 point(bool allow_z = false) const {
    const std::vector<Node> c = items(2, allow_z ? 3 : 2);
    return Vec2(c[0].number(), c[1].number());
  }
  std::vector<Vec2> points(std::size_t min_items, bool allow_z = false) const {
    std::vector<Vec2> out;
    for (const Node& n : items(min_items)) out.push_back(n.point(allow_z));
    return out;
  }
  template <std::size_t N>
  std::array<double, N> numbers() const {
    const std::vector<Node> c = items(N, N);
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = c[i].number();
    return out;
  }
  void expect_schema(const char* schema) const {
    const Node s = at("schema");
    if (!s.j_.is_string() || s.j_.get<std::string>() != schema) {
      s.expected(std::string("\"") + schema + "\"");
    }
  }

 private:
  const json& j_;
  std::string pointer_;
  const std::string& file_;
};

// "file:line:column" of byte `at` of text (1-based line and column).
std::string text_position(const std::string& text, std::size_t at, const std::string& file) {
  at = std::min(at, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

json parse_json(const std::string& text, const std::string& file) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // Where parsing stopped.
    throw InvalidInput(text_position(text, e.byte == 0 ? 0 : e.byte - 1, file) +
                       ": not valid JSON");
  } catch (const json::out_of_range& e) {
    // A number too large for a double ("number overflow parsing '1e999'"): nlohmann names the
    // number but not where it is; cite its first occurrence.
    const std::string what = e.what();
    const auto open = what.find('\'');
    const auto close = open == std::string::npos ? open : what.find('\'', open + 1);
    const std::string number =
        close == std::string::npos ? std::string() : what.substr(open + 1, close - open - 1);
    const std::size_t at = number.empty() ? std::string::npos : text.find(number);
    throw InvalidInput((at == std::string::npos ? file : text_position(text, at, file)) +
                       ": not valid JSON: the number " +
                       (number.empty() ? std::string("") : number + " ") +
                       "is out of the range of a double");
  }
}

std::string read_file(const std::string& file, const char* what) {
  std::ifstream f(file, std::ios::binary);
  if (!f) {
    throw IoError(file + ": cannot read the " + what + " file (" + std::strerror(errno) + ")");
  }
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (f.bad()) {
    throw IoError(file + ": cannot read the " + what + " file (" + std::strerror(errno) + ")");
  }
  return text;
}

ReportRobot read_robot(const Node& n) {
  ReportRobot r;
  r.name = n.at("name").string();
  r.length = n.at("length").number_at_least(0.0);
  r.duration = n.at("duration").number_at_least(0.0);
  r.arrival_time = n.at("arrival_time").number_at_least(0.0);
  r.path = n.at("path").points(1, true);
  r.footprint = n.at("footprint").points(0);
  const Node trajectory = n.at("trajectory");
  for (const Node& row : trajectory.items(1)) {
    const std::array<double, 5> q = row.numbers<5>();
    if (!r.trajectory.empty() && !(q[0] > r.trajectory.back()[0])) {
      row.items()[0].fail("expected a time later than the previous sample's " +
                          plain(r.trajectory.back()[0]) + ", got " + shown(row.value()[0]));
    }
    r.trajectory.push_back(q);
  }
  return r;
}

std::size_t robot_index(const Report& report, const Node& name_node) {
  const std::string name = name_node.string();
  for (std::size_t i = 0; i < report.robots.size(); ++i) {
    if (report.robots[i].name == name) return i;
  }
  name_node.fail("no robot named " + shown(json(name)) + " in /robots");
}

std::vector<std::array<double, 2>> read_curve(const Node& n) {
  std::vector<std::array<double, 2>> out;
  for (const Node& p : n.items()) out.push_back(p.numbers<2>());
  return out;
}

ReportPolygon read_polygon(const Node& n) {
  ReportPolygon p;
  p.outer = n.at("outer").points(3);
  for (const Node& hole : n.at("holes").items()) p.holes.push_back(hole.points(3));
  return p;
}

ReportAreas read_areas(const Node& n) {
  ReportAreas a;
  const Node status = n.at("status");
  a.status = status.string();
  if (a.status != "computed" && a.status != "not_planar") {
    status.expected("\"computed\" or \"not_planar\"");
  }
  if (n.has("reason")) a.reason = n.at("reason").string();
  const Node window = n.at("window");
  a.window = window.numbers<4>();
  if (a.status == "computed" && !(a.window[0] < a.window[2] && a.window[1] < a.window[3])) {
    window.expected("[xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax");
  }
  a.tolerance = n.at("tolerance").positive();
  for (const Node& p : n.at("collision").items()) a.collision.push_back(read_polygon(p));
  for (const Node& f : n.at("free").items()) {
    ReportFreeArea area;
    area.polygon = read_polygon(f);
    const Node order = f.at("passes_first");
    area.passes_first = order.string();
    if (area.passes_first != "high" && area.passes_first != "low" &&
        area.passes_first != "undecided") {
      order.expected("\"high\", \"low\" or \"undecided\"");
    }
    area.sample = f.at("sample").point();
    a.free.push_back(std::move(area));
  }
  a.collision_size = n.at("collision_size").number_at_least(0.0);
  a.free_size = n.at("free_size").number_at_least(0.0);
  a.optimal = n.at("optimal_translation").point();
  return a;
}

ReportPair read_pair(const Report& report, const Node& n) {
  ReportPair p;
  const Node high = n.at("high"), low = n.at("low");
  p.high_index = robot_index(report, high);
  p.low_index = robot_index(report, low);
  p.high = report.robots[p.high_index].name;
  p.low = report.robots[p.low_index].name;
  if (p.high_index == p.low_index) low.fail("expected a robot other than the high one, got " +
                                            shown(low.value()));
  p.collides = n.at("collides").boolean();
  const Node box = n.at("box");
  if (!box.is_null()) {
    p.box = ReportBox{box.at("t_start").number(), box.at("t_end").number(),
                      box.at("s_min").number(), box.at("s_max").number()};
  }
  for (const Node& sample : n.at("region").at("samples").items()) {
    ReportRegionSample s;
    s.t = sample.at("t").number();
    for (const Node& iv : sample.at("s").items()) {
      const std::array<double, 2> lohi = iv.numbers<2>();
      if (lohi[0] > lohi[1]) iv.expected("an interval [lo, hi] with lo <= hi");
      s.intervals.push_back(lohi);
    }
    p.region.push_back(std::move(s));
  }
  for (const Node& polygon : n.at("region").at("polygons").items()) {
    ReportPolygon outline;
    outline.outer = polygon.at("outer").points(1);
    for (const Node& hole : polygon.at("holes").items()) outline.holes.push_back(hole.points(3));
    p.region_polygons.push_back(std::move(outline));
  }
  p.tlvstc = read_curve(n.at("tlvstc"));

  const Node avoidance = n.at("avoidance");
  const Node delay = avoidance.at("time_delay");
  p.paper_delay = delay.at("paper").number_at_least(0.0);
  p.minimal_delay = delay.at("minimal").number_or_null();
  if (p.minimal_delay && *p.minimal_delay < 0.0) {
    delay.at("minimal").expected("a number >= 0 or null");
  }
  p.delay_arrival_time = delay.at("arrival_time").number_or_null();
  const Node speed = avoidance.at("speed_reduction");
  p.speed_arrival_time = speed.at("arrival_time").number_or_null();
  for (const Node& row : speed.at("profile").items()) p.speed_profile.push_back(row.numbers<3>());

  const std::vector<Node> translations = avoidance.at("translations").items(4, 4);
  for (std::size_t i = 0; i < translations.size(); ++i) {
    const Node& t = translations[i];
    ReportTranslation out;
    const Node which = t.at("case");
    out.which = which.integer(1, 4);
    if (out.which != static_cast<int>(i) + 1) {
      which.expected("case " + std::to_string(i + 1) + " (cases in order 1..4)");
    }
    out.direction = t.at("direction").point();
    out.paper_distance = t.at("paper_distance").number_at_least(0.0);
    out.exact_distance = t.at("exact_distance").number_or_null();
    if (t.has("certified_distance")) out.certified_distance = t.at("certified_distance").number_or_null();
    p.translations.push_back(out);
  }
  const Node optimal = avoidance.at("optimal_translation");
  const Node vector = optimal.at("vector");
  if (!vector.is_null()) p.optimal = vector.point();
  if (optimal.has("certified_vector")) {
    const Node certified = optimal.at("certified_vector");
    if (!certified.is_null()) p.optimal_certified = certified.point();
  }
  if (n.has("areas")) p.areas = read_areas(n.at("areas"));
  return p;
}

}  // namespace

Report parse_report(const std::string& text, const std::string& file) {
  const json doc = parse_json(text, file);
  const Node root(doc, "", file);
  if (!doc.is_object()) root.expected("an object");
  root.expect_schema(kReportSchema);
  Report report;
  report.file = file;
  if (root.has("scenario")) report.scenario = root.at("scenario").string();
  report.servo_period = root.at("servo_period").positive();
  std::set<std::string> names;
  for (const Node& n : root.at("robots").items(1)) {
    report.robots.push_back(read_robot(n));
    if (!names.insert(report.robots.back().name).second) {
      n.at("name").fail("duplicate robot name " + shown(json(report.robots.back().name)));
    }
  }
  if (root.has("obstacles")) {
    for (const Node& n : root.at("obstacles").items()) {
      report.obstacles.push_back({n.at("name").string(), n.at("footprint").points(0)});
    }
  }
  for (const Node& n : root.at("pairs").items()) report.pairs.push_back(read_pair(report, n));
  return report;
}

Report read_report(const std::string& file) {
  return parse_report(read_file(file, "report"), file);
}

std::size_t find_pair(const Report& report, const std::string& pair) {
  if (report.pairs.empty()) {
    throw InvalidInput(report.file + ": /pairs: the report holds no pair of robots to plot");
  }
  if (pair.empty()) return 0;
  const auto comma = pair.find(',');
  if (comma == std::string::npos) {
    throw InvalidInput("--pair: expected HIGH,LOW (two robot names), got '" + pair + "'");
  }
  const std::string high = pair.substr(0, comma), low = pair.substr(comma + 1);
  for (const std::string& name : {high, low}) {
    bool known = false;
    for (const ReportRobot& r : report.robots) known = known || r.name == name;
    if (!known) throw InvalidInput("--pair: no robot named '" + name + "' in " + report.file);
  }
  for (std::size_t i = 0; i < report.pairs.size(); ++i) {
    if (report.pairs[i].high == high && report.pairs[i].low == low) return i;
  }
  throw InvalidInput("--pair: " + report.file + " holds no pair with '" + high +
                     "' as the high robot and '" + low + "' as the low one");
}

Study parse_study(const std::string& text, const std::string& file) {
  const json doc = parse_json(text, file);
  const Node root(doc, "", file);
  if (!doc.is_object()) root.expected("an object");
  root.expect_schema(kStudySchema);
  Study study;
  study.file = file;
  if (root.has("scenario")) study.scenario = root.at("scenario").string();
  study.high = root.at("high").string();
  study.low = root.at("low").string();
  for (const Node& n : root.at("rows").items(1)) {
    StudyRow row;
    row.factor = n.at("factor").positive();
    row.collides = n.at("collides").boolean();
    const std::vector<Node> paper = n.at("paper_distances").items(4, 4);
    const std::vector<Node> exact = n.at("exact_distances").items(4, 4);
    for (std::size_t i = 0; i < 4; ++i) {
      row.paper[i] = paper[i].number_at_least(0.0);
      row.exact[i] = exact[i].number_or_null();
      if (row.exact[i] && *row.exact[i] < 0.0) exact[i].expected("a number >= 0 or null");
    }
    study.rows.push_back(row);
  }
  return study;
}

Study read_study(const std::string& file) { return parse_study(read_file(file, "study"), file); }

}  // namespace collmap::cli
