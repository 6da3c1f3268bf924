// SPDX-License-Identifier: MIT
// python: the collmap Python module (collmap._collmap): the scenario model, the analyses of the
// command line with their reports, and collmap's errors as Python exceptions.
#include "cli/areas_command.hpp"
#include "cli/commands.hpp"
#include "cli/plan_command.hpp"
#include "report/report_json.hpp"

#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/pair/work_budget.hpp>
#include <collmap/analysis/planning/coordination.hpp>
#include <collmap/analysis/planning/plan.hpp>
#include <collmap/analysis/planning/space_time_planner.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/scenario.hpp>
#include <collmap/core/time_grid.hpp>
#include <collmap/paths/trajectory.hpp>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl_bind.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;
using nlohmann::json;

PYBIND11_MAKE_OPAQUE(std::vector<collmap::RobotSpec>)
PYBIND11_MAKE_OPAQUE(std::vector<collmap::ObstacleSpec>)

namespace collmap::python {
namespace {

// ---- The scenario model ------------------------------------------------------------------

// The file name of a scenario built or changed in Python when it is checked (see checked()).
const char* const kCodeName = "<python>";

template <class Enum, std::size_t N>
Enum enum_from(const std::string& text, const std::array<Enum, N>& values, const char* what,
               const char* expected) {
  for (Enum e : values) {
    if (text == to_string(e)) return e;
  }
  throw InvalidInput(std::string(what) + ": unknown " + what + " '" + text + "' (expected " +
                     expected + ")");
}

constexpr std::array<ShapeSpec::Type, 8> kShapeTypes = {
    ShapeSpec::Type::Disc,    ShapeSpec::Type::Box,     ShapeSpec::Type::Sphere,
    ShapeSpec::Type::Cylinder, ShapeSpec::Type::Capsule, ShapeSpec::Type::Polygon,
    ShapeSpec::Type::Mesh,    ShapeSpec::Type::Urdf};
constexpr std::array<PathSpec::Type, 5> kPathTypes = {PathSpec::Type::Line,
                                                      PathSpec::Type::Polyline,
                                                      PathSpec::Type::Spline,
                                                      PathSpec::Type::Bezier, PathSpec::Type::Arc};
constexpr std::array<Policy, 5> kPolicies = {Policy::Auto, Policy::Delay, Policy::Speed,
                                             Policy::Translate, Policy::Optimal};

const char* to_string(ProfileSpec::Type t) {
  return t == ProfileSpec::Type::Servo ? "servo" : "trapezoidal";
}
const char* to_string(HeadingSpec::Mode m) {
  return m == HeadingSpec::Mode::Tangent ? "tangent" : "fixed";
}
using collmap::to_string;

ProfileSpec::Type profile_type(const std::string& text) {
  if (text == "trapezoidal") return ProfileSpec::Type::Trapezoidal;
  if (text == "servo") return ProfileSpec::Type::Servo;
  throw InvalidInput("profile type: unknown profile type '" + text +
                     "' (expected trapezoidal or servo)");
}

HeadingSpec::Mode heading_mode(const std::string& text) {
  if (text == "fixed") return HeadingSpec::Mode::Fixed;
  if (text == "tangent") return HeadingSpec::Mode::Tangent;
  throw InvalidInput("heading mode: unknown heading mode '" + text +
                     "' (expected fixed or tangent)");
}

// Points from Python: any sequence of [x, y] or [x, y, z] (z = 0 when left out).
Vec3 point3(const py::handle& item, const char* what) {
  const auto xs = py::cast<std::vector<double>>(item);
  if (xs.size() != 2 && xs.size() != 3) {
    throw InvalidInput(std::string(what) + ": expected [x, y] or [x, y, z], got " +
                       std::to_string(xs.size()) + " numbers");
  }
  return Vec3(xs[0], xs[1], xs.size() == 3 ? xs[2] : 0.0);
}

Vec2 point2(const py::handle& item, const char* what) {
  const auto xs = py::cast<std::vector<double>>(item);
  if (xs.size() != 2) {
    throw InvalidInput(std::string(what) + ": expected [x, y], got " +
                       std::to_string(xs.size()) + " numbers");
  }
  return Vec2(xs[0], xs[1]);
}

Vec3 triple(const py::handle& item, const char* what) {
  const auto xs = py::cast<std::vector<double>>(item);
  if (xs.size() != 3) {
    throw InvalidInput(std::string(what) + ": expected [x, y, z], got " +
                       std::to_string(xs.size()) + " numbers");
  }
  return Vec3(xs[0], xs[1], xs[2]);
}

std::vector<Vec3> points3(const py::iterable& items, const char* what) {
  std::vector<Vec3> out;
  for (const py::handle item : items) out.push_back(point3(item, what));
  return out;
}

std::vector<Vec2> points2(const py::iterable& items, const char* what) {
  std::vector<Vec2> out;
  for (const py::handle item : items) out.push_back(point2(item, what));
  return out;
}

py::tuple tuple3(const Vec3& v) { return py::make_tuple(v.x(), v.y(), v.z()); }
py::tuple tuple2(const Vec2& v) { return py::make_tuple(v.x(), v.y()); }

template <class Vec, class F>
py::tuple tuples(const std::vector<Vec>& vs, F f) {
  py::tuple out(vs.size());
  for (std::size_t i = 0; i < vs.size(); ++i) out[i] = f(vs[i]);
  return out;
}

// The scenario as the analyses take it: a scenario built or changed in Python is checked by
// reading its YAML text (format_scenario) as a file named "<python>" would be read, so that a bad
// value is refused with the reader's message (its line that of Scenario.to_yaml()). A scenario
// built in code (no source) is analysed as read back, obstacles without a name named as the
// reader names them; one read from a file keeps its own (file, line) references.
Scenario checked(const Scenario& scenario) {
  Scenario named = scenario;
  for (std::size_t i = 0; i < named.obstacles.size(); ++i) {
    if (named.obstacles[i].name.empty()) named.obstacles[i].name = "obstacle" + std::to_string(i);
  }
  Scenario read = parse_scenario(format_scenario(named), kCodeName);
  if (!scenario.source.empty()) return scenario;
  read.source.clear();
  return read;
}

// ---- Reports as Python objects -----------------------------------------------------------

py::object to_python(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return py::none();
    case json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case json::value_t::number_float:
      return py::float_(j.get<double>());
    case json::value_t::string:
      return py::str(j.get_ref<const std::string&>());
    case json::value_t::array: {
      py::list out(j.size());
      for (std::size_t i = 0; i < j.size(); ++i) out[i] = to_python(j[i]);
      return std::move(out);
    }
    case json::value_t::object: {
      py::dict out;
      for (const auto& [key, value] : j.items()) out[py::str(key)] = to_python(value);
      return std::move(out);
    }
    default:
      return py::none();
  }
}

// A JSON document as the command writes it: its text and its parsed value. It is built without
// the GIL (it holds no Python object); its Python views are made with it.
class Document {
 public:
  explicit Document(std::string text) : text_(std::move(text)), value_(json::parse(text_)) {}

  const std::string& text() const { return text_; }
  py::object to_dict() const { return to_python(value_); }

  // The value at a JSON pointer ("/pairs/0/box") as Python objects.
  py::object get(const std::string& pointer) const { return to_python(at(pointer)); }

  // The rows of numbers at `pointer` as a float64 array of shape (rows, columns); null -> NaN.
  // With flatten_intervals the rows are region samples {t, s: [[lo, hi], ...]}, one row
  // [t, lo, hi] per interval.
  py::array_t<double> array(const std::string& pointer, std::size_t columns,
                            bool flatten_intervals) const {
    const json& rows = at(pointer);
    std::vector<double> values;
    const auto number = [](const json& x) {
      return x.is_number() ? x.get<double>() : std::numeric_limits<double>::quiet_NaN();
    };
    for (const json& row : rows) {
      if (flatten_intervals) {
        for (const json& iv : row.at("s")) {
          values.push_back(number(row.at("t")));
          values.push_back(number(iv.at(0)));
          values.push_back(number(iv.at(1)));
        }
      } else {
        if (row.size() != columns) throw py::value_error(pointer + ": a row of another length");
        for (const json& x : row) values.push_back(number(x));
      }
    }
    const auto n = static_cast<py::ssize_t>(columns == 0 ? 0 : values.size() / columns);
    py::array_t<double> out({n, static_cast<py::ssize_t>(columns)});
    std::copy(values.begin(), values.end(), out.mutable_data());
    return out;
  }

 private:
  const json& at(const std::string& pointer) const {
    try {
      return value_.at(json::json_pointer(pointer));
    } catch (const json::exception&) {
      throw py::key_error(pointer);
    }
  }

  std::string text_;
  json value_;
};

// ---- The analyses ----------------------------------------------------------------------------

struct AnalysisOutput {
  std::shared_ptr<Document> report;
  std::vector<std::string> warnings;
};

// Each analysis copies its scenario while it holds the GIL (another Python thread may change the
// Python object once the GIL is released), then computes without the GIL.
AnalysisOutput analyze(const Scenario& input_object, long long jobs) {
  if (jobs < 1 || jobs > static_cast<long long>(analysis::kMaxRegionJobs)) {
    throw InvalidInput("jobs: expected a number from 1 to " +
                       std::to_string(analysis::kMaxRegionJobs) + " (as analyze --jobs), got " +
                       std::to_string(jobs));
  }
  const Scenario input = input_object;
  std::shared_ptr<Document> report;
  std::vector<std::string> warnings;
  {
    py::gil_scoped_release release;
    const Scenario scenario = checked(input);
    // As `collmap analyze`: the OMPL space-time planner is the fallback.
    const analysis::World world = analysis::make_world(scenario);
    analysis::AnalysisOptions options;
    options.region.jobs = static_cast<unsigned>(jobs);
    const analysis::ScenarioAnalysis result =
        analysis::analyze_scenario(scenario, world, options, analysis::space_time_fallback());
    warnings = result.warnings;
    report = std::make_shared<Document>(cli::report_json(scenario, result));
  }
  return {std::move(report), std::move(warnings)};
}

std::string window_text(const std::optional<std::array<double, 4>>& window) {
  if (!window) return "";
  std::string out;
  for (std::size_t i = 0; i < 4; ++i) out += (i ? "," : "") + number_text((*window)[i]);
  return out;
}

AnalysisOutput areas(const Scenario& input_object, double tolerance, const std::string& footprint,
                     const std::optional<std::array<double, 4>>& window) {
  const Scenario input = input_object;
  std::shared_ptr<Document> report;
  std::vector<std::string> warnings;
  {
    py::gil_scoped_release release;
    // As `collmap areas`: options, scenario, tolerance against the round bodies, the analysis
    // (without the fallback) and the areas of every pair.
    const analysis::AreaOptions options = cli::area_options(tolerance, footprint, window_text(window));
    const Scenario scenario = checked(input);
    cli::check_area_tolerance(scenario, tolerance);
    const analysis::World world = analysis::make_world(scenario);
    const analysis::ScenarioAnalysis result = analysis::analyze_scenario(scenario, world, {});
    warnings = result.warnings;
    const cli::ScenarioAreas found =
        cli::compute_scenario_areas(scenario, world, result, options);
    report = std::make_shared<Document>(cli::report_json_with_areas(scenario, result, found));
  }
  return {std::move(report), std::move(warnings)};
}

// One robot's poses in a plan: rows t (s), x, y, z (m), yaw (rad).
struct PlannedTrajectory {
  std::string name;
  std::vector<std::array<double, 5>> samples;
};

// The plan's resolved robots at every servo sample from 0 to the latest arrival of all robots:
// the samples of trajectories.csv (which prints them with 10 significant digits).
std::vector<PlannedTrajectory> plan_trajectories(const analysis::Plan& plan) {
  double t_end = 0.0;
  for (const analysis::PlannedRobot& r : plan.robots) {
    t_end = std::max(t_end, r.resolution.timing->arrival_time());
  }
  const TimeGrid grid(plan.resolved.servo_period, t_end);
  std::vector<PlannedTrajectory> out;
  for (const analysis::Robot& r : analysis::make_robots(plan.resolved)) {
    const paths::Trajectory trajectory = r.trajectory();
    PlannedTrajectory robot{r.name, {}};
    robot.samples.reserve(grid.size());
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const double t = grid.time(k);
      const paths::Pose pose = trajectory.pose(t);
      robot.samples.push_back(
          {t, pose.position.x(), pose.position.y(), pose.position.z(), pose.yaw});
    }
    out.push_back(std::move(robot));
  }
  return out;
}

struct PlanOutput {
  std::shared_ptr<Document> report;
  std::vector<std::string> warnings;
  Scenario resolved;
  std::vector<std::pair<std::string, py::array_t<double>>> trajectories;
  std::string trajectories_csv;
};

PlanOutput plan(const Scenario& input_object, long long jobs) {
  const Scenario input = input_object;
  if (jobs < 1 || jobs > 256) {
    throw InvalidInput("jobs: expected a number from 1 to 256 (as plan --jobs), got " +
                       std::to_string(jobs));
  }
  PlanOutput out;
  std::vector<PlannedTrajectory> trajectories;
  {
    py::gil_scoped_release release;
    const Scenario scenario = checked(input);
    analysis::PlanOptions options;
    options.jobs = static_cast<unsigned>(jobs);
    options.fallback = analysis::space_time_fallback();
    const analysis::Plan p = analysis::plan_scenario(scenario, options);
    out.warnings = p.warnings;
    out.resolved = p.resolved;
    out.report = std::make_shared<Document>(cli::plan_report_json(p));
    trajectories = plan_trajectories(p);
    out.trajectories_csv = cli::trajectories_csv(p);
  }
  for (const PlannedTrajectory& t : trajectories) {
    py::array_t<double> a({static_cast<py::ssize_t>(t.samples.size()), py::ssize_t{5}});
    double* d = a.mutable_data();
    for (const std::array<double, 5>& q : t.samples) d = std::copy(q.begin(), q.end(), d);
    out.trajectories.emplace_back(t.name, std::move(a));
  }
  return out;
}

struct StudyOutput {
  std::shared_ptr<Document> study;
  std::vector<std::string> warnings;
  std::string csv;
};

std::string factors_text(const std::vector<double>& factors) {
  std::string out;
  for (std::size_t i = 0; i < factors.size(); ++i) out += (i ? "," : "") + number_text(factors[i]);
  return out;
}

StudyOutput study_velocity(const Scenario& input_object, const std::vector<double>& factors_in,
                           const std::string& pair) {
  const Scenario input = input_object;
  StudyOutput out;
  {
    py::gil_scoped_release release;
    // As `collmap study velocity --factors ... --pair ...`.
    const Scenario scenario = checked(input);
    const std::vector<double> factors = cli::study_factors(factors_text(factors_in));
    const auto [high, low] = cli::study_pair(scenario, pair);
    const analysis::World world = analysis::make_world(scenario);
    out.warnings = analysis::scenario_warnings(scenario, world.robots, world.obstacles);
    const auto rows = cli::study_rows(scenario, world, high, low, factors);
    out.study = std::make_shared<Document>(
        cli::study_json(scenario, world.robots[high].name, world.robots[low].name, rows));
    out.csv = cli::study_csv(rows);
  }
  return out;
}

// ---- Errors ------------------------------------------------------------------------------------

PyObject* new_exception(py::module_& m, const char* name, PyObject* bases, const char* doc) {
  const std::string full = std::string("collmap.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(full.c_str(), doc, bases, nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(type));
  return type;
}

void bind_errors(py::module_& m) {
  static PyObject* error = new_exception(
      m, "Error", PyExc_RuntimeError, "Base of every error collmap raises (collmap::Error).");
  const py::tuple invalid_bases = py::make_tuple(py::handle(error), py::handle(PyExc_ValueError));
  static PyObject* invalid = new_exception(
      m, "InvalidInput", invalid_bases.ptr(),
      "Bad input (collmap::InvalidInput): the message names the file, line, key and value.");
  const py::tuple io_bases = py::make_tuple(py::handle(error), py::handle(PyExc_OSError));
  static PyObject* io = new_exception(
      m, "IoError", io_bases.ptr(), "A file that cannot be read or written (collmap::IoError).");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidInput& e) {
      PyErr_SetString(invalid, e.what());
    } catch (const IoError& e) {
      PyErr_SetString(io, e.what());
    } catch (const Error& e) {
      PyErr_SetString(error, e.what());
    }
  });
}

// ---- Binding the model -------------------------------------------------------------------------

void bind_model(py::module_& m) {
  py::class_<ShapeSpec>(m, "Shape", "A body as written in a scenario file (`shape:`); metres.")
      .def(py::init([](const std::string& type, double radius, double height,
                       const py::iterable& size, const py::iterable& points,
                       const std::string& file, double scale, const py::iterable& offset,
                       const py::iterable& rpy_deg, const std::string& collision) {
             ShapeSpec s;
             s.type = enum_from(type, kShapeTypes, "shape type",
                                "disc, box, sphere, cylinder, capsule, polygon, mesh or urdf");
             s.radius = radius;
             s.height = height;
             s.size = triple(size, "Shape.size");
             s.points = points2(points, "Shape.points");
             s.file = file;
             s.scale = scale;
             s.offset = triple(offset, "Shape.offset");
             s.rpy_deg = triple(rpy_deg, "Shape.rpy_deg");
             if (collision != "mesh" && collision != "convex_hull") {
               throw InvalidInput("collision: unknown collision model '" + collision +
                                  "' (expected mesh or convex_hull)");
             }
             s.convex_hull_model = collision == "convex_hull";
             return s;
           }),
           py::arg("type") = "disc", py::kw_only(), py::arg("radius") = 0.0,
           py::arg("height") = 1.0, py::arg("size") = py::make_tuple(0.0, 0.0, 0.0),
           py::arg("points") = py::tuple(), py::arg("file") = "", py::arg("scale") = 1.0,
           py::arg("offset") = py::make_tuple(0.0, 0.0, 0.0),
           py::arg("rpy_deg") = py::make_tuple(0.0, 0.0, 0.0), py::arg("collision") = "mesh")
      .def_property(
          "type", [](const ShapeSpec& s) { return std::string(to_string(s.type)); },
          [](ShapeSpec& s, const std::string& t) {
            s.type = enum_from(t, kShapeTypes, "shape type",
                               "disc, box, sphere, cylinder, capsule, polygon, mesh or urdf");
          })
      .def_readwrite("radius", &ShapeSpec::radius)
      .def_readwrite("height", &ShapeSpec::height)
      .def_readwrite("link", &ShapeSpec::link, "urdf: the link the body starts at (\"\": the root)")
      .def_readwrite("package_paths", &ShapeSpec::package_paths,
                     "urdf: folders searched first for package:// files")
      .def_property(
          "size", [](const ShapeSpec& s) { return tuple3(s.size); },
          [](ShapeSpec& s, const py::iterable& v) { s.size = triple(v, "Shape.size"); })
      .def_property(
          "points", [](const ShapeSpec& s) { return tuples(s.points, tuple2); },
          [](ShapeSpec& s, const py::iterable& v) { s.points = points2(v, "Shape.points"); })
      .def_readwrite("file", &ShapeSpec::file)
      .def_readwrite("scale", &ShapeSpec::scale)
      .def_property(
          "offset", [](const ShapeSpec& s) { return tuple3(s.offset); },
          [](ShapeSpec& s, const py::iterable& v) { s.offset = triple(v, "Shape.offset"); })
      .def_property(
          "rpy_deg", [](const ShapeSpec& s) { return tuple3(s.rpy_deg); },
          [](ShapeSpec& s, const py::iterable& v) { s.rpy_deg = triple(v, "Shape.rpy_deg"); })
      .def_property(
          "collision",
          [](const ShapeSpec& s) { return s.convex_hull_model ? "convex_hull" : "mesh"; },
          [](ShapeSpec& s, const std::string& c) {
            if (c != "mesh" && c != "convex_hull") {
              throw InvalidInput("collision: unknown collision model '" + c +
                                 "' (expected mesh or convex_hull)");
            }
            s.convex_hull_model = c == "convex_hull";
          })
      .def("__repr__", [](const ShapeSpec& s) {
        return std::string("collmap.Shape(type='") + to_string(s.type) + "')";
      });

  py::class_<PathSpec>(m, "Path", "A path as written in a scenario file (`path:`); metres.")
      .def(py::init([](const std::string& type, const py::iterable& points,
                       const py::iterable& center, double radius, double start_deg,
                       double end_deg) {
             PathSpec p;
             p.type = enum_from(type, kPathTypes, "path type",
                                "line, polyline, spline, bezier or arc");
             p.points = points3(points, "Path.points");
             p.center = point3(center, "Path.center");
             p.radius = radius;
             p.start_deg = start_deg;
             p.end_deg = end_deg;
             return p;
           }),
           py::arg("type") = "line", py::kw_only(), py::arg("points") = py::tuple(),
           py::arg("center") = py::make_tuple(0.0, 0.0), py::arg("radius") = 0.0,
           py::arg("start_deg") = 0.0, py::arg("end_deg") = 0.0)
      .def_property(
          "type", [](const PathSpec& p) { return std::string(to_string(p.type)); },
          [](PathSpec& p, const std::string& t) {
            p.type = enum_from(t, kPathTypes, "path type", "line, polyline, spline, bezier or arc");
          })
      .def_property(
          "points", [](const PathSpec& p) { return tuples(p.points, tuple3); },
          [](PathSpec& p, const py::iterable& v) { p.points = points3(v, "Path.points"); })
      .def_property(
          "center", [](const PathSpec& p) { return tuple3(p.center); },
          [](PathSpec& p, const py::iterable& v) { p.center = point3(v, "Path.center"); })
      .def_readwrite("radius", &PathSpec::radius)
      .def_readwrite("start_deg", &PathSpec::start_deg)
      .def_readwrite("end_deg", &PathSpec::end_deg)
      .def("__repr__", [](const PathSpec& p) {
        return std::string("collmap.Path(type='") + to_string(p.type) + "')";
      });

  py::class_<ProfileSpec>(m, "Profile",
                          "A velocity profile as written in a scenario file (`profile:`).")
      .def(py::init([](const std::string& type, double vmax, double accel, double start_delay,
                       double period, std::vector<double> s, std::vector<double> v) {
             ProfileSpec p;
             p.type = profile_type(type);
             p.vmax = vmax;
             p.accel = accel;
             p.start_delay = start_delay;
             p.period = period;
             p.s = std::move(s);
             p.v = std::move(v);
             return p;
           }),
           py::arg("type") = "trapezoidal", py::kw_only(), py::arg("vmax") = 1.0,
           py::arg("accel") = 1.0, py::arg("start_delay") = 0.0, py::arg("period") = 0.0,
           py::arg("s") = std::vector<double>(), py::arg("v") = std::vector<double>())
      .def_property(
          "type", [](const ProfileSpec& p) { return std::string(to_string(p.type)); },
          [](ProfileSpec& p, const std::string& t) { p.type = profile_type(t); })
      .def_readwrite("vmax", &ProfileSpec::vmax)
      .def_readwrite("accel", &ProfileSpec::accel)
      .def_readwrite("start_delay", &ProfileSpec::start_delay)
      .def_readwrite("period", &ProfileSpec::period)
      .def_property(
          "s", [](const ProfileSpec& p) { return py::tuple(py::cast(p.s)); },
          [](ProfileSpec& p, std::vector<double> v) { p.s = std::move(v); })
      .def_property(
          "v", [](const ProfileSpec& p) { return py::tuple(py::cast(p.v)); },
          [](ProfileSpec& p, std::vector<double> v) { p.v = std::move(v); });

  py::class_<HeadingSpec>(m, "Heading", "How a body is turned as it moves (`heading:`).")
      .def(py::init([](const std::string& mode, double yaw_deg) {
             HeadingSpec h;
             h.mode = heading_mode(mode);
             h.yaw_deg = yaw_deg;
             return h;
           }),
           py::arg("mode") = "fixed", py::kw_only(), py::arg("yaw_deg") = 0.0)
      .def_property(
          "mode", [](const HeadingSpec& h) { return std::string(to_string(h.mode)); },
          [](HeadingSpec& h, const std::string& t) { h.mode = heading_mode(t); })
      .def_readwrite("yaw_deg", &HeadingSpec::yaw_deg);

  py::class_<LimitsSpec>(m, "Limits", "Limits on a robot's avoidance (`limits:`).")
      .def(py::init([](double max_delay, double max_translation) {
             LimitsSpec l;
             l.max_delay = max_delay;
             l.max_translation = max_translation;
             return l;
           }),
           py::kw_only(), py::arg("max_delay") = LimitsSpec{}.max_delay,
           py::arg("max_translation") = LimitsSpec{}.max_translation)
      .def_readwrite("max_delay", &LimitsSpec::max_delay)
      .def_readwrite("max_translation", &LimitsSpec::max_translation);

  py::class_<WorkspaceSpec>(m, "Workspace", "An axis-aligned workspace boundary (`workspace:`).")
      .def(py::init([](const py::iterable& lo, const py::iterable& hi) {
             WorkspaceSpec w;
             w.min = point2(lo, "Workspace.min");
             w.max = point2(hi, "Workspace.max");
             return w;
           }),
           py::arg("min"), py::arg("max"))
      .def_property(
          "min", [](const WorkspaceSpec& w) { return tuple2(w.min); },
          [](WorkspaceSpec& w, const py::iterable& v) { w.min = point2(v, "Workspace.min"); })
      .def_property(
          "max", [](const WorkspaceSpec& w) { return tuple2(w.max); },
          [](WorkspaceSpec& w, const py::iterable& v) { w.max = point2(v, "Workspace.max"); });

  py::class_<RobotSpec>(m, "Robot", "One robot of a scenario (`robots[i]`).")
      .def(py::init([](const std::string& name, const ShapeSpec& shape, const PathSpec& path,
                       const ProfileSpec& profile, const HeadingSpec& heading,
                       const std::string& policy, const LimitsSpec& limits) {
             RobotSpec r;
             r.name = name;
             r.shape = shape;
             r.path = path;
             r.profile = profile;
             r.heading = heading;
             r.policy = enum_from(policy, kPolicies, "policy",
                                  "auto, delay, speed, translate or optimal");
             r.limits = limits;
             return r;
           }),
           py::arg("name"), py::arg("shape"), py::arg("path"), py::kw_only(),
           py::arg("profile") = ProfileSpec{}, py::arg("heading") = HeadingSpec{},
           py::arg("policy") = "auto", py::arg("limits") = LimitsSpec{})
      .def_readwrite("name", &RobotSpec::name)
      .def_readwrite("shape", &RobotSpec::shape)
      .def_readwrite("path", &RobotSpec::path)
      .def_readwrite("profile", &RobotSpec::profile)
      .def_readwrite("heading", &RobotSpec::heading)
      .def_property(
          "policy", [](const RobotSpec& r) { return std::string(to_string(r.policy)); },
          [](RobotSpec& r, const std::string& p) {
            r.policy = enum_from(p, kPolicies, "policy", "auto, delay, speed, translate or optimal");
          })
      .def_readwrite("limits", &RobotSpec::limits)
      .def("__repr__", [](const RobotSpec& r) { return "collmap.Robot('" + r.name + "')"; });

  py::class_<ObstacleSpec>(m, "Obstacle", "A static obstacle: a shape at a fixed pose.")
      .def(py::init([](const ShapeSpec& shape, const py::iterable& position, double yaw_deg,
                       const std::string& name) {
             ObstacleSpec o;
             o.shape = shape;
             o.position = point3(position, "Obstacle.position");
             o.yaw_deg = yaw_deg;
             o.name = name;
             return o;
           }),
           py::arg("shape"), py::arg("position"), py::kw_only(), py::arg("yaw_deg") = 0.0,
           py::arg("name") = "")
      .def_readwrite("name", &ObstacleSpec::name)
      .def_readwrite("shape", &ObstacleSpec::shape)
      .def_property(
          "position", [](const ObstacleSpec& o) { return tuple3(o.position); },
          [](ObstacleSpec& o, const py::iterable& v) {
            o.position = point3(v, "Obstacle.position");
          })
      .def_readwrite("yaw_deg", &ObstacleSpec::yaw_deg);

  py::bind_vector<std::vector<RobotSpec>>(m, "RobotList");
  py::bind_vector<std::vector<ObstacleSpec>>(m, "ObstacleList");
  py::implicitly_convertible<py::list, std::vector<RobotSpec>>();
  py::implicitly_convertible<py::tuple, std::vector<RobotSpec>>();
  py::implicitly_convertible<py::list, std::vector<ObstacleSpec>>();
  py::implicitly_convertible<py::tuple, std::vector<ObstacleSpec>>();

  py::class_<Scenario>(m, "Scenario", "A whole scenario (a scenario file, collmap: 1).")
      .def(py::init([](std::vector<RobotSpec> robots, std::vector<ObstacleSpec> obstacles,
                       double servo_period, double tolerance,
                       std::optional<WorkspaceSpec> workspace) {
             Scenario s;
             s.robots = std::move(robots);
             s.obstacles = std::move(obstacles);
             s.servo_period = servo_period;
             s.tolerance = tolerance;
             s.workspace = std::move(workspace);
             return s;
           }),
           py::arg("robots") = std::vector<RobotSpec>(), py::kw_only(),
           py::arg("obstacles") = std::vector<ObstacleSpec>(),
           py::arg("servo_period") = Scenario{}.servo_period,
           py::arg("tolerance") = Scenario{}.tolerance, py::arg("workspace") = py::none())
      .def_readwrite("robots", &Scenario::robots)
      .def_readwrite("obstacles", &Scenario::obstacles)
      .def_readwrite("servo_period", &Scenario::servo_period)
      .def_readwrite("tolerance", &Scenario::tolerance)
      .def_readwrite("workspace", &Scenario::workspace)
      .def_property_readonly("source", [](const Scenario& s) { return s.source; })
      .def("to_yaml", &format_scenario)
      .def("check", [](const Scenario& s) { checked(s); })
      .def("__repr__", [](const Scenario& s) {
        return "collmap.Scenario(" + std::to_string(s.robots.size()) + " robots" +
               (s.source.empty() ? std::string() : ", from '" + s.source + "'") + ")";
      });

  m.def("read_scenario", &read_scenario, py::arg("path"), py::call_guard<py::gil_scoped_release>());
  m.def("parse_scenario", &parse_scenario, py::arg("text"), py::arg("name") = "<text>",
        py::call_guard<py::gil_scoped_release>());
}

void bind_analyses(py::module_& m) {
  py::class_<Document, std::shared_ptr<Document>>(m, "Document",
                                                  "A JSON document as the command writes it.")
      .def("to_dict", &Document::to_dict)
      .def("to_json", &Document::text)
      .def("get", &Document::get, py::arg("pointer"))
      .def("array", &Document::array, py::arg("pointer"), py::arg("columns"),
           py::arg("intervals") = false);

  m.def(
      "_analyze",
      [](const Scenario& s, long long jobs) {
        AnalysisOutput out = analyze(s, jobs);
        return py::make_tuple(out.report, out.warnings);
      },
      py::arg("scenario"), py::arg("jobs"));
  m.def(
      "_areas",
      [](const Scenario& s, double tolerance, const std::string& footprint,
         const std::optional<std::array<double, 4>>& window) {
        AnalysisOutput out = areas(s, tolerance, footprint, window);
        return py::make_tuple(out.report, out.warnings);
      },
      py::arg("scenario"), py::arg("tolerance"), py::arg("footprint"), py::arg("window"));
  m.def(
      "_plan",
      [](const Scenario& s, long long jobs) {
        PlanOutput out = plan(s, jobs);
        py::dict trajectories;
        for (auto& [name, a] : out.trajectories) trajectories[py::str(name)] = a;
        return py::make_tuple(out.report, out.warnings, out.resolved, trajectories,
                              out.trajectories_csv);
      },
      py::arg("scenario"), py::arg("jobs"));
  m.def(
      "_study_velocity",
      [](const Scenario& s, const std::vector<double>& factors, const std::string& pair) {
        StudyOutput out = study_velocity(s, factors, pair);
        return py::make_tuple(out.study, out.warnings, out.csv);
      },
      py::arg("scenario"), py::arg("factors"), py::arg("pair"));
}

}  // namespace
}  // namespace collmap::python

PYBIND11_MODULE(_collmap, m) {
  m.doc() = "collmap's C++ core (use the collmap package)";
  collmap::python::bind_errors(m);
  collmap::python::bind_model(m);
  collmap::python::bind_analyses(m);
}
