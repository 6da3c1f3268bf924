// SPDX-License-Identifier: MIT
#include "urdf_loader_internal.hpp"

#include "body_internal.hpp"
#include "mesh_loader_internal.hpp"

#include <collmap/core/input_file.hpp>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace collmap::shapes::internal {
namespace {

constexpr std::size_t kMaxReason = 300;  // characters of urdfdom's messages kept
constexpr std::size_t kListedLinks = 10; // link names listed for an unknown link

namespace fs = std::filesystem;

/// urdfdom reports through console_bridge, which prints by default: while a file is parsed,
/// its messages are collected here instead (under a lock: the handler is process-wide).
class Collected final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*file*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

std::mutex& console_mutex() {
  static std::mutex mutex;
  return mutex;
}

/// Parses URDF text with urdfdom; null with *errors set when urdfdom refuses it.
urdf::ModelInterfaceSharedPtr parse(const std::string& text, std::vector<std::string>* errors) {
  const std::lock_guard<std::mutex> lock(console_mutex());
  Collected collected;
  console_bridge::useOutputHandler(&collected);
  struct Restore {
    ~Restore() { console_bridge::restorePreviousOutputHandler(); }
  } restore;
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    collected.errors.emplace_back(e.what());
    model.reset();
  }
  *errors = std::move(collected.errors);
  return model;
}

Placement to_placement(const urdf::Pose& pose) {
  Placement out = Placement::Identity();
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Quaterniond q(w, x, y, z);
  if (q.norm() > 0.0) q.normalize();
  out.linear() = q.toRotationMatrix();
  out.translation() = Vec3(pose.position.x, pose.position.y, pose.position.z);
  return out;
}

std::string shortened(std::string text) {
  if (text.size() > kMaxReason) text = text.substr(0, kMaxReason) + "...";
  return text;
}

/// The folders of a ':'-separated environment variable (empty entries skipped).
std::vector<std::string> env_folders(const char* name) {
  std::vector<std::string> out;
  const char* value = std::getenv(name);
  if (value == nullptr) return out;
  std::string item;
  std::istringstream in(value);
  while (std::getline(in, item, ':')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

bool exists(const std::string& file) {
  std::error_code ec;
  return fs::exists(fs::path(file), ec);
}

}  // namespace

std::optional<std::string> resolve_urdf_filename(const std::string& filename,
                                                 const std::string& urdf_folder,
                                                 const std::vector<std::string>& package_paths,
                                                 std::vector<std::string>* looked) {
  const std::string package = "package://";
  const std::string file = "file://";
  const auto candidate = [&](const std::string& path, const std::string& from) {
    looked->push_back(path + (from.empty() ? "" : " (" + from + ")"));
    return exists(path);
  };
  if (filename.compare(0, package.size(), package) == 0) {
    const std::string rest = filename.substr(package.size());
    const std::size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size()) return std::nullopt;
    const std::string name = rest.substr(0, slash);
    const std::string inside = rest.substr(slash + 1);
    for (const std::string& dir : package_paths) {
      const std::string path = (fs::path(dir) / name / inside).string();
      if (candidate(path, "package_paths")) return path;
    }
    for (const std::string& dir : env_folders("ROS_PACKAGE_PATH")) {
      const std::string path = (fs::path(dir) / name / inside).string();
      if (candidate(path, "ROS_PACKAGE_PATH")) return path;
    }
    for (const std::string& prefix : env_folders("AMENT_PREFIX_PATH")) {
      const std::string path = (fs::path(prefix) / "share" / name / inside).string();
      if (candidate(path, "AMENT_PREFIX_PATH")) return path;
    }
    return std::nullopt;
  }
  std::string plain = filename;
  if (filename.compare(0, file.size(), file) == 0) plain = filename.substr(file.size());
  const fs::path p(plain);
  const std::string path = p.is_absolute() ? p.string() : (fs::path(urdf_folder) / p).string();
  if (candidate(path, "")) return path;
  return std::nullopt;
}

Body load_urdf(const ShapeSpec& spec, const UrdfLimits& limits) {
  const SourceRef file_ref = spec.where.with_key("file");
  const std::string named = "URDF file '" + spec.file + "'";
  const InputFile input = InputFile::regular(spec.file, file_ref, named);
  if (input.bytes == 0) throw_invalid(file_ref, named + " is empty");
  if (input.bytes > limits.max_file_bytes) {
    throw_invalid(file_ref, named + " has " + std::to_string(input.bytes) +
                                " bytes; the limit is " + std::to_string(limits.max_file_bytes));
  }
  std::string text;
  {
    std::ifstream in(spec.file, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (!in && !in.eof()) throw_invalid(file_ref, named + " cannot be read");
  }

  // Well-formed XML first, with TinyXML (urdfdom's parser) for the line of the problem, and
  // the links counted before urdfdom builds them.
  {
    TiXmlDocument doc;
    doc.Parse(text.c_str());
    if (doc.Error()) {
      std::ostringstream os;
      os << named << " is not well-formed XML: line " << doc.ErrorRow() << ", column "
         << doc.ErrorCol() << ": " << shortened(doc.ErrorDesc());
      throw_invalid(file_ref, os.str());
    }
    const TiXmlElement* robot = doc.RootElement();
    if (robot == nullptr || std::string(robot->Value()) != "robot") {
      throw_invalid(file_ref, named + " is not a URDF: its root element is not <robot>");
    }
    std::size_t links = 0;
    for (const TiXmlElement* e = robot->FirstChildElement("link"); e != nullptr;
         e = e->NextSiblingElement("link")) {
      if (++links > limits.max_links) {
        throw_invalid(file_ref, named + " has more than " + std::to_string(limits.max_links) +
                                    " links, the limit");
      }
    }
  }

  std::vector<std::string> errors;
  const urdf::ModelInterfaceSharedPtr model = parse(text, &errors);
  if (!model) {
    std::string why;
    for (const std::string& e : errors) why += (why.empty() ? "" : "; ") + e;
    if (why.empty()) why = "urdfdom gave no reason";
    throw_invalid(file_ref, named + " is not a valid URDF: " + shortened(why));
  }

  // The link the body starts at.
  urdf::LinkConstSharedPtr start = model->getRoot();
  if (!spec.link.empty()) {
    start = model->getLink(spec.link);
    if (!start) {
      std::vector<urdf::LinkSharedPtr> all;
      model->getLinks(all);
      std::string names;
      for (std::size_t i = 0; i < all.size() && i < kListedLinks; ++i) {
        names += (i > 0 ? ", " : "") + all[i]->name;
      }
      if (all.size() > kListedLinks) names += ", ...";
      throw_invalid(spec.where.with_key("link"),
                    named + " has no link '" + spec.link + "' (its links: " + names + ")");
    }
  }
  if (!start) throw_invalid(file_ref, named + " has no root link");

  const std::string urdf_folder = fs::path(spec.file).parent_path().string();
  std::vector<Body> bodies;
  std::vector<Placement> poses;
  std::map<std::string, TriangleMesh> loaded;  // mesh files by resolved path, as read
  std::size_t triangles = 0;

  struct Todo {
    urdf::LinkConstSharedPtr link;
    Placement pose;  // the link's frame in the body frame
  };
  std::vector<Todo> todo{{start, Placement::Identity()}};
  while (!todo.empty()) {
    const Todo at = todo.back();
    todo.pop_back();
    const urdf::Link& link = *at.link;
    for (std::size_t c = 0; c < link.collision_array.size(); ++c) {
      const urdf::CollisionSharedPtr& collision = link.collision_array[c];
      if (!collision || !collision->geometry) continue;
      const std::string element =
          named + ": link '" + link.name + "' collision " + std::to_string(c);
      if (bodies.size() == limits.max_parts) {
        throw_invalid(file_ref, element + " is one more than the " +
                                    std::to_string(limits.max_parts) +
                                    " collision elements collmap takes for one body");
      }
      const Placement pose = at.pose * to_placement(collision->origin);
      if (!pose.matrix().allFinite()) {
        throw_invalid(file_ref, element + ": its pose is not finite");
      }
      // Element sizes within the bodies collmap takes.
      const auto length = [&](const std::string& what, double value) {
        if (!(value >= ScenarioLimits::kMinBodyExtent && value <= ScenarioLimits::kMaxBodyExtent)) {
          throw_invalid(file_ref, element + ": " + what + " must be a number from " +
                                      number_text(ScenarioLimits::kMinBodyExtent) + " to " +
                                      number_text(ScenarioLimits::kMaxBodyExtent) + " m, got " +
                                      number_text(value));
        }
        return value;
      };
      ShapeSpec part;
      part.where = file_ref;
      switch (collision->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(*collision->geometry);
          part.type = ShapeSpec::Type::Box;
          part.size = Vec3(length("box size x", box.dim.x), length("box size y", box.dim.y),
                           length("box size z", box.dim.z));
          // collmap's box stands on z = 0; URDF's is centred on its origin.
          bodies.push_back(Body::from_spec(part));
          poses.push_back(pose * Eigen::Translation3d(0.0, 0.0, -0.5 * part.size.z()));
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cylinder = static_cast<const urdf::Cylinder&>(*collision->geometry);
          part.type = ShapeSpec::Type::Cylinder;
          part.radius = length("cylinder radius", cylinder.radius);
          part.height = length("cylinder length", cylinder.length);
          bodies.push_back(Body::from_spec(part));
          poses.push_back(pose * Eigen::Translation3d(0.0, 0.0, -0.5 * part.height));
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& sphere = static_cast<const urdf::Sphere&>(*collision->geometry);
          part.type = ShapeSpec::Type::Sphere;
          part.radius = length("sphere radius", sphere.radius);
          bodies.push_back(Body::from_spec(part));
          poses.push_back(pose);
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& mesh = static_cast<const urdf::Mesh&>(*collision->geometry);
          const Vec3 scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
          if (!(scale.allFinite() && scale.minCoeff() > 0.0)) {
            throw_invalid(file_ref, element + ": mesh scale must be 3 numbers > 0, got " +
                                        number_text(scale.x()) + " " + number_text(scale.y()) +
                                        " " + number_text(scale.z()));
          }
          std::vector<std::string> looked;
          const std::optional<std::string> path =
              resolve_urdf_filename(mesh.filename, urdf_folder, spec.package_paths, &looked);
          if (!path) {
            std::string where;
            for (const std::string& l : looked) where += (where.empty() ? "" : ", ") + l;
            if (where.empty()) {
              where = "nowhere: no package_paths, ROS_PACKAGE_PATH or AMENT_PREFIX_PATH folder "
                      "(or not package://NAME/PATH)";
            }
            throw_invalid(file_ref, element + ": mesh '" + mesh.filename +
                                        "' cannot be found; looked at " + where);
          }
          auto found = loaded.find(*path);
          if (found == loaded.end()) {
            ShapeSpec file_spec;
            file_spec.type = ShapeSpec::Type::Mesh;
            file_spec.file = *path;
            file_spec.where = spec.where;  // its messages name the key "file"
            MeshLimits mesh_limits;
            mesh_limits.max_triangles =
                std::min(mesh_limits.max_triangles, limits.max_triangles - triangles);
            found = loaded.emplace(*path, load_mesh(file_spec, mesh_limits)).first;
          }
          TriangleMesh placed = found->second;
          triangles += placed.triangles.size();
          if (triangles > limits.max_triangles) {
            throw_invalid(file_ref, element + ": with mesh '" + mesh.filename + "' the body has " +
                                        std::to_string(triangles) +
                                        " triangles; the limit for one body is " +
                                        std::to_string(limits.max_triangles));
          }
          Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
          for (Vec3& v : placed.vertices) {
            v = pose * Vec3(scale.cwiseProduct(v));
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
          }
          const Vec3 extent = hi - lo;
          for (Eigen::Index k = 0; k < 3; ++k) {
            if (extent[k] > ScenarioLimits::kMaxBodyExtent ||
                (extent[k] > 0.0 && extent[k] < ScenarioLimits::kMinBodyExtent)) {
              std::ostringstream os;
              os << element << ": mesh '" << mesh.filename << "' is " << extent[k]
                 << " m across in " << "xyz"[k] << " (scale " << scale.x() << " " << scale.y()
                 << " " << scale.z()
                 << "); bodies are 0 (flat) or from "
                 << number_text(ScenarioLimits::kMinBodyExtent) << " to "
                 << number_text(ScenarioLimits::kMaxBodyExtent) << " m";
              throw_invalid(file_ref, os.str());
            }
          }
          bodies.push_back(mesh_body(std::move(placed), false, file_ref));
          poses.push_back(Placement::Identity());
          break;
        }
      }
    }
    for (const urdf::JointSharedPtr& joint : link.child_joints) {
      if (!joint) continue;
      const urdf::LinkConstSharedPtr child = model->getLink(joint->child_link_name);
      if (!child) continue;
      // Every movable joint at position 0: the child's frame is the joint's origin.
      todo.push_back({child, at.pose * to_placement(joint->parent_to_joint_origin_transform)});
    }
  }
  if (bodies.empty()) {
    throw_invalid(spec.link.empty() ? file_ref : spec.where.with_key("link"),
                  named + " has no collision element at or below link '" + start->name + "'");
  }
  Body body = make_composite(bodies, poses, file_ref);
  const Bounds b = body.local_bounds();
  const double largest = (b.max - b.min).maxCoeff();
  if (largest > ScenarioLimits::kMaxBodyExtent) {
    throw_invalid(file_ref, named + ": the body is " + number_text(largest) +
                                " m across; the largest body collmap takes is " +
                                number_text(ScenarioLimits::kMaxBodyExtent) + " m");
  }
  return body;
}

}  // namespace collmap::shapes::internal
