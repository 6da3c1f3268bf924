// SPDX-License-Identifier: MIT
#include "studies/warehouse_generator.hpp"

#include <collmap/core/error.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

namespace collmap::cli {

namespace {

// splitmix64: small, fast and the same on every platform (std distributions are not).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
  }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t state_;
};

constexpr double kLaneGap = 4.0;      // m between horizontal lanes
constexpr double kAisleGap = 8.0;     // m between vertical aisles
constexpr double kStationOff = 1.2;   // m from the lane to a station
constexpr double kStationGap = 1.0;   // m between stations on one side of a lane
constexpr double kRadius = 0.3;       // m
constexpr double kTrip = 12.0;        // m: the two stations of a robot are this close in x

// The body of a robot of this kind, meshes as in data/scenarios/.
ShapeSpec body_of(RobotKind kind, const std::string& folder) {
  ShapeSpec shape;
  if (kind == RobotKind::Disc) {
    shape.type = ShapeSpec::Type::Disc;
    shape.radius = kRadius;
    shape.height = 1.0;
    return shape;
  }
  shape.type = ShapeSpec::Type::Mesh;
  const char* file = "";
  switch (kind) {
    case RobotKind::Mir100:
      file = "mir100_base_collision.stl";
      shape.offset = Vec3(0.037646, 0.0, 0.0);
      break;
    case RobotKind::Jackal:
      // Y-up mesh: its URDF turns it by rpy (90, 0, 90) deg and lowers it 6.55 cm.
      file = "jackal_base.stl";
      shape.rpy_deg = Vec3(90.0, 0.0, 90.0);
      shape.offset = Vec3(0.0, 0.0, -0.0655);
      break;
    case RobotKind::Turtlebot3:
      file = "turtlebot3_burger_base.stl";  // in millimetres
      shape.scale = 0.001;
      break;
    case RobotKind::Disc: break;
  }
  const std::filesystem::path path = std::filesystem::path(folder) / file;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InvalidInput("--meshes: " + path.string() +
                       " is not a file (give the folder of collmap's shipped meshes, "
                       "data/meshes)");
  }
  shape.file = path.string();
  return shape;
}

}  // namespace

std::vector<RobotKind> parse_robot_mix(const std::string& text) {
  std::vector<RobotKind> out;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    begin = comma + 1;
    if (item == "disc") {
      out.push_back(RobotKind::Disc);
    } else if (item == "mir100") {
      out.push_back(RobotKind::Mir100);
    } else if (item == "jackal") {
      out.push_back(RobotKind::Jackal);
    } else if (item == "turtlebot3") {
      out.push_back(RobotKind::Turtlebot3);
    } else {
      throw InvalidInput("--mix: expected disc, mir100, jackal or turtlebot3 separated by "
                         "commas, got '" + item + "'");
    }
  }
  return out;
}

Scenario generate_warehouse(const WarehouseOptions& options) {
  if (options.robots == 0 || options.robots > 100'000) {
    throw InvalidInput("--robots: expected 1 to 100000 robots, got " +
                       std::to_string(options.robots));
  }
  if (options.mix.empty()) throw InvalidInput("--mix: expected at least one kind of robot");
  std::vector<ShapeSpec> bodies;
  for (const RobotKind kind : options.mix) bodies.push_back(body_of(kind, options.mesh_folder));
  Random rng(options.seed);
  // A square-ish floor with ~8 m of lane per robot and four stations per metre of lane.
  const double lane_length_needed = 8.0 * static_cast<double>(options.robots);
  const std::size_t lanes = std::max<std::size_t>(
      2, static_cast<std::size_t>(std::ceil(std::sqrt(lane_length_needed / kLaneGap))));
  const std::size_t aisles = std::max<std::size_t>(
      2, static_cast<std::size_t>(std::ceil(lane_length_needed / static_cast<double>(lanes) / kAisleGap)) + 1);
  const double width = kAisleGap * static_cast<double>(aisles - 1);
  const std::size_t slots = static_cast<std::size_t>(width / kStationGap) - 1;

  Scenario s;
  s.servo_period = options.servo_period;
  s.source = "warehouse(robots=" + std::to_string(options.robots) +
             ", seed=" + std::to_string(options.seed) + ")";
  WorkspaceSpec ws;
  ws.min = Vec2(-1.0, -kStationOff - 1.0);
  ws.max = Vec2(width + 1.0, kLaneGap * static_cast<double>(lanes - 1) + kStationOff + 1.0);
  s.workspace = ws;
  std::set<std::tuple<std::size_t, int, std::size_t>> used;  // (lane, side, slot)
  // A free station beside `lane`, within kTrip of x_near (x_near < 0: anywhere).
  auto station = [&](std::size_t lane, double x_near) {
    for (;;) {
      const int side = rng.below(2) == 0 ? -1 : 1;
      std::size_t slot = 1 + rng.below(slots);
      if (x_near >= 0.0) {
        const double first = std::max(1.0, x_near - kTrip);
        const double last = std::min(static_cast<double>(slots), x_near + kTrip);
        slot = static_cast<std::size_t>(first) +
               rng.below(static_cast<std::size_t>(last - first) + 1);
      }
      // Not next to an aisle: a parked robot there would block it.
      const double from_aisle = std::fmod(kStationGap * static_cast<double>(slot), kAisleGap);
      if (from_aisle < 1.5 || from_aisle > kAisleGap - 1.5) continue;
      if (used.emplace(lane, side, slot).second) {
        return Vec3(kStationGap * static_cast<double>(slot),
                    kLaneGap * static_cast<double>(lane) + side * kStationOff, 0.0);
      }
    }
  };
  for (std::size_t i = 0; i < options.robots; ++i) {
    RobotSpec r;
    r.name = "r" + std::to_string(i + 1);
    r.shape = bodies[i % bodies.size()];
    const std::size_t lane_a = rng.below(lanes);
    const std::size_t lo = lane_a >= 2 ? lane_a - 2 : 0;
    const std::size_t hi = std::min(lanes - 1, lane_a + 2);
    std::size_t lane_b = lo + rng.below(hi - lo + 1);
    const Vec3 a = station(lane_a, -1.0);
    if (lane_b == lane_a) lane_b = lane_a == 0 ? 1 : lane_a - 1;
    const Vec3 b = station(lane_b, a.x());
    // The aisle nearest to the middle of the two stations.
    const double mid = 0.5 * (a.x() + b.x());
    const double aisle =
        kAisleGap * std::clamp(std::round(mid / kAisleGap), 0.0, static_cast<double>(aisles - 1));
    const double ya = kLaneGap * static_cast<double>(lane_a);
    const double yb = kLaneGap * static_cast<double>(lane_b);
    r.path.type = PathSpec::Type::Polyline;
    r.path.points = {a, Vec3(a.x(), ya, 0), Vec3(aisle, ya, 0), Vec3(aisle, yb, 0),
                     Vec3(b.x(), yb, 0), b};
    // Drop repeated points (a station next to the aisle).
    r.path.points.erase(std::unique(r.path.points.begin(), r.path.points.end()),
                        r.path.points.end());
    r.profile.vmax = rng.uniform(1.0, 1.5);
    r.profile.accel = rng.uniform(0.5, 1.0);
    r.profile.start_delay = std::round(rng.uniform(0.0, 20.0) / options.servo_period) *
                            options.servo_period;
    r.heading.mode = HeadingSpec::Mode::Fixed;
    r.policy = i == 0 ? Policy::Auto : options.policy;
    r.limits.max_translation = 0.5;  // the lanes are narrow
    s.robots.push_back(std::move(r));
  }
  return s;
}

}  // namespace collmap::cli
