// SPDX-License-Identifier: MIT
// Reading URDF robots with liburdfdom (only here: urdfdom and TinyXML stay out of every header).
#pragma once

#include <collmap/core/scenario.hpp>
#include <collmap/shapes/body.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace collmap::shapes::internal {

/// How much load_urdf reads at most (Body's limits; tests lower them).
struct UrdfLimits {
  std::uintmax_t max_file_bytes = Body::kMaxUrdfFileBytes;  //!< bytes of the URDF file
  std::size_t max_links = Body::kMaxUrdfLinks;              //!< links of the file
  std::size_t max_parts = Body::kMaxParts;                  //!< collision elements of the body
  std::size_t max_triangles = Body::kMaxMeshTriangles;      //!< mesh triangles of the body
};

/// The composite body of a urdf shape (see Body::from_spec). Throws InvalidInput as it says.
Body load_urdf(const ShapeSpec& spec, const UrdfLimits& limits = {});

/// The file a URDF mesh filename names (see Body::from_spec for the order), or nullopt; every
/// candidate looked at is appended to *looked, with where it came from ("package_paths",
/// "ROS_PACKAGE_PATH", "AMENT_PREFIX_PATH"). urdf_folder: the URDF file's folder.
std::optional<std::string> resolve_urdf_filename(const std::string& filename,
                                                 const std::string& urdf_folder,
                                                 const std::vector<std::string>& package_paths,
                                                 std::vector<std::string>* looked);

}  // namespace collmap::shapes::internal
