// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/scenario.hpp>
#include <collmap/core/types.hpp>

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace collmap::shapes {

/// A rigid body's placement: rotation and translation of its frame in the world, metres.
using Placement = Eigen::Isometry3d;

/// Placement from a frame origin (m) and a yaw about +z (rad).
Placement placement(const Vec3& position, double yaw);

/// Axis-aligned box, metres.
struct Bounds {
  Vec3 min = Vec3::Zero();  //!< lower corner
  Vec3 max = Vec3::Zero();  //!< upper corner
};

/// A triangle mesh in the body frame (metres, scale/offset/rpy and node transforms applied).
struct TriangleMesh {
  std::vector<Vec3> vertices;                  //!< m
  std::vector<std::array<int, 3>> triangles;   //!< indices into vertices
};

/// A collision body built once from a scenario shape, in its own frame (metres, z up). Where each
/// kind of shape sits in that frame:
/// - disc {radius, height} and cylinder {radius, height}: an upright cylinder about the frame's z
///   axis, standing on the origin: z from 0 to height.
/// - box {size}: centred on the origin in x and y (x in [-size.x/2, size.x/2], likewise y),
///   standing on the origin: z from 0 to size.z.
/// - sphere {radius}: centred on the origin.
/// - capsule {radius, height}: about the z axis, standing on the origin; height is the total
///   height including both hemispherical caps (z from 0 to height, so height >= 2 radius; the
///   cylindrical part spans z in [radius, height - radius]).
/// - polygon {points, height}: the convex polygon (counter-clockwise points in the xy plane)
///   extruded from z = 0 to height.
/// - mesh {file, scale, offset, rpy_deg}: the triangles of the file as assimp reads it (STL, OBJ,
///   PLY, COLLADA, glTF 2.0: .stl, .obj, .ply, .dae, .gltf, .glb), with the transforms of the
///   file's node tree applied, in the file's own axes (a COLLADA up axis is ignored; glTF files
///   are Y-up by convention and are not turned). A file point p becomes offset + R * (scale * p)
///   with R = Rz(yaw) * Ry(pitch) * Rx(roll) from rpy_deg = [roll, pitch, yaw] in degrees.
///   With `collision: convex_hull` (ShapeSpec::convex_hull_model) the collision model is the
///   mesh's convex hull, a solid: unlike a surface mesh it also overlaps a body fully inside it.
/// Its FCL collision object is built at construction and kept behind a private implementation;
/// copies share it. Thread-safe to share; queries go through shapes::ProximityQuery.
class Body {
 public:
  /// Largest mesh file read, bytes (128 MiB): larger files are refused before assimp reads them.
  static constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{128} << 20;
  /// Largest mesh file other than STL read, bytes (32 MiB): in OBJ, PLY, COLLADA and glTF a few
  /// bytes can make a triangle (a face of many vertices, 8-bit indices), in STL 50 bytes do.
  static constexpr std::uintmax_t kMaxDenseMeshFileBytes = std::uintmax_t{32} << 20;
  /// Largest number of triangles of one mesh (over all its parts); STL, OBJ and PLY files are
  /// refused before assimp reads them when they declare more faces.
  static constexpr std::size_t kMaxMeshTriangles = 500'000;

  /// Builds the body a scenario shape describes. Throws InvalidInput (naming spec.where: file,
  /// line, key and value) for a dimension that is not a finite number > 0 (radius, height, size,
  /// scale), a capsule lower than 2 radius, a polygon that is not convex and counter-clockwise,
  /// a non-finite mesh offset or rpy_deg, and for a mesh file that is missing, empty, corrupted,
  /// in a format assimp cannot read, without triangles (or flat, with convex_hull), larger than
  /// kMaxMeshFileBytes or with more than kMaxMeshTriangles triangles.
  static Body from_spec(const ShapeSpec& spec);

  /// The kind of shape.
  ShapeSpec::Type type() const;
  /// Bounds of the body in its own frame, m.
  Bounds local_bounds() const;
  /// Largest distance of a point of the body from the frame's z axis, m (bounds how fast its
  /// points move when the body turns about z).
  double radius_about_z() const;
  /// The body's outline projected on the xy plane of its frame: a counter-clockwise convex hull
  /// (round outlines of discs, cylinders, spheres and capsules as a 64-gon that contains the
  /// circle, its edges tangent to it).
  std::vector<Vec2> footprint_hull() const;
  /// Triangles of a mesh body as loaded (empty for primitives).
  const TriangleMesh& mesh() const;
  /// Triangles of the collision model: the mesh, or its convex hull (outward, counter-clockwise
  /// triangles) when the shape asks for `collision: convex_hull`; empty for primitives.
  const TriangleMesh& collision_mesh() const;
  /// Number of triangles of mesh() (0 for primitives).
  std::size_t triangle_count() const;

  /// The part of a surface mesh that can meet the band lo <= z <= hi of the body frame: its
  /// triangles whose z extent meets [lo, hi]. When the placements of a pair of bodies only turn
  /// them about z and keep their frames within known heights, each triangle can only touch the
  /// other body within a band, and the triangles outside it never touch it: overlap tests
  /// against the part give the same answers as against the whole, cheaper, and its distances
  /// (larger, or equal) still prove freedom for such motions. Primitives and convex-hull models
  /// (solids) come back whole, as does a mesh whose triangles all meet the band; nullopt when none
  /// does. Parts are kept per band (a few): asking again for the same band is cheap. Throws
  /// InvalidInput for a band that is not finite or has lo > hi.
  std::optional<Body> in_z_band(double lo, double hi) const;

  /// The clearance this body keeps from others, m (0 unless set by padded()). Two bodies
  /// *conflict* when their distance is below the sum of their paddings; ProximityQuery answers
  /// for that conflict. The shape, footprint and bounds stay those of the real body.
  double padding() const { return padding_; }
  /// The same body (sharing its model) with this padding, m. Throws InvalidInput for a padding
  /// that is negative or not finite.
  Body padded(double padding) const;

  class Impl;
  /// The private implementation (for collmap's own .cpp files).
  const Impl& impl() const { return *impl_; }

 private:
  explicit Body(std::shared_ptr<const Impl> impl, double padding = 0.0)
      : impl_(std::move(impl)), padding_(padding) {}
  std::shared_ptr<const Impl> impl_;
  double padding_ = 0.0;
};

}  // namespace collmap::shapes
