// SPDX-License-Identifier: MIT
// Loading mesh files with assimp (only here: assimp stays out of every header).
#pragma once

#include <collmap/core/scenario.hpp>
#include <collmap/shapes/body.hpp>

#include <cstddef>
#include <cstdint>

namespace collmap::shapes::internal {

/// How much load_mesh reads at most (Body's limits; tests lower them).
struct MeshLimits {
  std::uintmax_t max_file_bytes = Body::kMaxMeshFileBytes;  //!< bytes of the file
  /// bytes of a mesh file other than STL (a few of their bytes can make a triangle)
  std::uintmax_t max_dense_file_bytes = Body::kMaxDenseMeshFileBytes;
  std::size_t max_triangles = Body::kMaxMeshTriangles;      //!< triangles over all parts
};

/// The triangles of spec.file in the body frame: node transforms applied, then spec.scale, the
/// rotation from spec.rpy_deg (Rz(yaw) * Ry(pitch) * Rx(roll)) and spec.offset. Vertices that no
/// triangle uses and triangles with a repeated vertex are dropped. Throws InvalidInput naming
/// spec.where (key "<shape>.file", "<shape>.scale", ...) when the file is missing, empty,
/// unreadable, in an unknown format or without triangles, over the limits, or a transform value is
/// bad.
TriangleMesh load_mesh(const ShapeSpec& spec, const MeshLimits& limits = {});

}  // namespace collmap::shapes::internal
