// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/error.hpp>
#include <collmap/core/types.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace collmap {

/// Limits of what one scenario may hold, so that no file makes collmap allocate or work without
/// bound. read_scenario / parse_scenario refuse more with InvalidInput (naming file, line, key and
/// the value) before anything of that size is allocated; the time grid has its own limit
/// (TimeGrid::kMaxSamples), mesh files theirs (shapes::Body), and an analysis its work budget
/// (analysis/work_budget.hpp). docs/limits.md lists them all.
struct ScenarioLimits {
  static constexpr std::size_t kMaxFileBytes = 64u << 20;  //!< bytes of a scenario file (64 MiB)
  /// YAML values (scalars, lists and maps) of a file: the reader keeps ~100 bytes per value
  /// (docs/limits.md has the measured time and memory at this limit).
  static constexpr std::size_t kMaxYamlValues = 8'000'000;
  static constexpr std::size_t kMaxNesting = 32;           //!< lists and maps inside each other
  static constexpr std::size_t kMaxRobots = 100'000;       //!< robots (fleets: see collmap plan)
  static constexpr std::size_t kMaxObstacles = 100'000;    //!< static obstacles
  static constexpr std::size_t kMaxPathPoints = 10'000;    //!< points of one path
  static constexpr std::size_t kMaxPolygonPoints = 1'000;  //!< vertices of one polygon
  static constexpr std::size_t kMaxPackagePaths = 100;     //!< package_paths of one urdf shape
  static constexpr double kMaxCoordinate = 1e6;    //!< m, |x|, |y|, |z| of points and positions
  static constexpr double kMinBodyExtent = 1e-3;   //!< m, thinnest body (any direction)
  static constexpr double kMaxBodyExtent = 1e3;    //!< m, largest body dimension
  static constexpr double kMaxAngleDeg = 3600.0;   //!< degrees, |angle| of yaw, rpy and arcs
  static constexpr double kMaxArcSweepDeg = 3600.0;  //!< degrees, |end_deg - start_deg| (10 turns)
  static constexpr double kMaxSpeed = 1e3;         //!< m/s, vmax
  static constexpr double kMaxAccel = 1e4;         //!< m/s^2, accel
  static constexpr double kMinTolerance = 1e-9;    //!< m, smallest region tolerance
  static constexpr double kMaxTolerance = 0.1;     //!< m, largest region tolerance
  static constexpr double kMaxTranslation = 100.0;  //!< m, limits.max_translation
  static constexpr double kMaxDelay = 1e6;         //!< s, limits.max_delay
  static constexpr double kMaxPadding = 10.0;      //!< m, largest `padding` of a body
};

/// A robot's or obstacle's body as written in a scenario file (version 1). Lengths in metres.
struct ShapeSpec {
  /// Kind of body.
  enum class Type { Disc, Box, Sphere, Cylinder, Capsule, Polygon, Mesh, Urdf };
  Type type = Type::Disc;  //!< kind of body
  double radius = 0.0;     //!< disc, sphere, cylinder, capsule
  double height = 1.0;     //!< disc, cylinder, capsule, polygon prism (default 1 m)
  Vec3 size = Vec3::Zero();           //!< box edge lengths
  std::vector<Vec2> points;           //!< polygon vertices, counter-clockwise
  std::string file;                   //!< mesh or URDF file, resolved against the scenario's folder
  bool file_absolute = false;         //!< the file was written as an absolute path
  double scale = 1.0;                 //!< mesh scale factor
  Vec3 offset = Vec3::Zero();         //!< mesh offset in the body frame, metres
  Vec3 rpy_deg = Vec3::Zero();        //!< mesh roll, pitch, yaw, degrees
  bool convex_hull_model = false;     //!< mesh `collision: convex_hull`: use its convex hull
  std::string link;                   //!< urdf: the link the body starts at ("" = the root link)
  /// urdf: folders that hold ROS packages, searched first for package:// files (resolved
  /// against the scenario's folder)
  std::vector<std::string> package_paths;
  SourceRef where;                    //!< where the shape was written
};

/// A path as written in a scenario file. Points are [x, y] (z = 0) or [x, y, z].
struct PathSpec {
  /// Kind of path.
  enum class Type { Line, Polyline, Spline, Bezier, Arc };
  Type type = Type::Line;   //!< kind of path
  std::vector<Vec3> points; //!< line (2), polyline / spline (>= 2), bezier (4)
  Vec3 center = Vec3::Zero();  //!< arc center
  double radius = 0.0;         //!< arc radius, m
  double start_deg = 0.0;      //!< arc start angle, degrees
  double end_deg = 0.0;        //!< arc end angle, degrees (counter-clockwise when larger)
  SourceRef where;             //!< where the path was written
};

/// A velocity profile as written in a scenario file: trapezoidal (rest to rest with vmax, accel
/// and a start delay), or `servo`: the state (s, v) given at every servo sample
/// t_k = start_delay + k * period (as `collmap plan` writes a speed reduction), with vmax and
/// accel kept as the robot's limits.
struct ProfileSpec {
  /// Kind of profile.
  enum class Type { Trapezoidal, Servo };
  Type type = Type::Trapezoidal;  //!< kind of profile
  double vmax = 1.0;         //!< m/s, > 0
  double accel = 1.0;        //!< m/s^2, > 0
  double start_delay = 0.0;  //!< s, >= 0: when motion starts (trapezoidal), or sample 0 (servo)
  double period = 0.0;       //!< s, > 0 (servo)
  std::vector<double> s;     //!< m, traveled length at every sample (servo)
  std::vector<double> v;     //!< m/s, speed at every sample (servo)
  SourceRef where;           //!< where the profile was written
};

/// How `collmap plan` resolves a robot's collisions with the robots above it.
enum class Policy {
  Auto,       //!< the least-cost method (see analysis/coordination.hpp), OMPL fallback last
  Delay,      //!< the minimal start delay
  Speed,      //!< the speed reduction
  Translate,  //!< the cheapest of the four translations
  Optimal     //!< the optimal translation
};

/// Per-robot limits on avoidance; a method that exceeds them is rejected with the reason.
struct LimitsSpec {
  double max_delay = 3600.0;       //!< s, largest start delay (or lateness of a speed reduction)
  double max_translation = 10.0;   //!< m, largest translation of the path
  SourceRef where;                 //!< where the limits were written
};

/// An axis-aligned workspace boundary (xy); every robot's footprint must stay inside it.
struct WorkspaceSpec {
  Vec2 min = Vec2::Zero();  //!< lower corner, m
  Vec2 max = Vec2::Zero();  //!< upper corner, m
  SourceRef where;          //!< where the workspace was written
};

/// How a robot's body is turned as it moves.
struct HeadingSpec {
  /// Fixed yaw, or the body's x axis along the path tangent.
  enum class Mode { Fixed, Tangent };
  Mode mode = Mode::Fixed;  //!< heading mode
  double yaw_deg = 0.0;     //!< fixed yaw, degrees
  SourceRef where;          //!< where the heading was written
};

/// One robot; robots are listed in priority order (first = highest).
struct RobotSpec {
  std::string name;     //!< unique name
  ShapeSpec shape;      //!< body
  PathSpec path;        //!< path
  ProfileSpec profile;  //!< timing along the path
  HeadingSpec heading;  //!< heading
  Policy policy = Policy::Auto;  //!< how `collmap plan` resolves it
  LimitsSpec limits;    //!< limits on its avoidance
  /// m, the clearance this robot keeps from every other body (its share of a pair's required
  /// clearance); unset: the scenario's top-level `padding`.
  std::optional<double> padding;
  SourceRef where;      //!< where the robot was written
};

/// A static obstacle: a shape at a fixed pose.
struct ObstacleSpec {
  std::string name;                //!< name (defaults to "obstacle<i>")
  ShapeSpec shape;                 //!< body
  Vec3 position = Vec3::Zero();    //!< frame origin, m
  double yaw_deg = 0.0;            //!< yaw, degrees
  /// m, this obstacle's share of the clearance required from it; unset: the top-level `padding`.
  std::optional<double> padding;
  SourceRef where;                 //!< where the obstacle was written
};

/// A whole scenario file (collmap: 1).
struct Scenario {
  int version = 1;                    //!< file format version
  double servo_period = 0.01;         //!< s, > 0
  double tolerance = 1.0e-6;          //!< region boundary tolerance, m, > 0
  /// m, >= 0: every body's padding unless it gives its own. Two bodies conflict when their
  /// distance is below the sum of their paddings (with all paddings 0: when they touch).
  double padding = 0.0;
  std::vector<RobotSpec> robots;      //!< priority order
  std::vector<ObstacleSpec> obstacles;//!< static obstacles
  std::optional<WorkspaceSpec> workspace;  //!< workspace boundary, when given
  std::string source;                 //!< file the scenario was read from ("" when built in code)
  SourceRef servo_period_where;       //!< where servo_period was written (or the file's top)
  SourceRef tolerance_where;          //!< where tolerance was written (or the file's top)
  SourceRef robots_where;             //!< where the robots list was written
};

/// The padding of a robot (its own, else the scenario's), m.
double padding_of(const Scenario& scenario, const RobotSpec& robot);
/// The padding of an obstacle (its own, else the scenario's), m.
double padding_of(const Scenario& scenario, const ObstacleSpec& obstacle);

/// Reads a scenario file. Throws IoError when the file cannot be read and InvalidInput (naming
/// file, line, key and value) for anything that is not a valid version-1 scenario.
Scenario read_scenario(const std::string& file);

/// Parses scenario text; `name` is used in messages and as the folder for relative mesh files
/// (its parent directory). Throws InvalidInput like read_scenario.
Scenario parse_scenario(const std::string& text, const std::string& name);

/// Writes a scenario as version-1 YAML text that parse_scenario reads back to the same values.
/// Mesh files are written as stored (relative to the working directory or absolute).
std::string format_scenario(const Scenario& scenario);

/// format_scenario for the scenario file `file`: mesh files relative to its folder, so that
/// read_scenario(file) finds them from any working directory; absolute when they were written
/// absolute (ShapeSpec::file_absolute). Paths are compared lexically (no symbolic links resolved).
std::string format_scenario_for(const Scenario& scenario, const std::string& file);

/// Name of a shape type as written in files ("disc", "box", ...).
const char* to_string(ShapeSpec::Type type);
/// Name of a path type as written in files ("line", "polyline", ...).
const char* to_string(PathSpec::Type type);
/// Name of a policy as written in files ("auto", "delay", "speed", "translate", "optimal").
const char* to_string(Policy policy);

}  // namespace collmap
