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
/// - urdf {file, link, package_paths}: a composite body, the union of the collision elements of
///   the link and of every link below it in the URDF file, in the link's frame, placed by the
///   joint origins with every movable joint at position 0 (see from_spec).
/// A composite body (a URDF robot, or union_of) is made of parts, each a body of the kinds above
/// placed in the composite's frame; it works wherever a body does: its distance to another body
/// is the least over its parts, it overlaps where any part does, and its bounds, radius and
/// footprint are those of the union.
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
  /// Largest URDF file read, bytes (4 MiB): larger files are refused before they are parsed.
  static constexpr std::uintmax_t kMaxUrdfFileBytes = std::uintmax_t{4} << 20;
  /// Most links of a URDF file.
  static constexpr std::size_t kMaxUrdfLinks = 1'000;
  /// Most collision elements of the links a URDF body is made of (its parts).
  static constexpr std::size_t kMaxParts = 100;

  /// Builds the body a scenario shape describes. Throws InvalidInput (naming spec.where: file,
  /// line, key and value) for a dimension that is not a finite number > 0 (radius, height, size,
  /// scale), a capsule lower than 2 radius, a polygon that is not convex and counter-clockwise,
  /// a non-finite mesh offset or rpy_deg, and for a mesh file that is missing, empty, corrupted,
  /// in a format assimp cannot read, without triangles (or flat, with convex_hull), larger than
  /// kMaxMeshFileBytes or with more than kMaxMeshTriangles triangles.
  ///
  /// A urdf shape is read with liburdfdom; only collision elements are read (box, cylinder,
  /// sphere and mesh with its scale; visual elements are not, so their meshes need not exist).
  /// A mesh filename `package://NAME/rest` is DIR/NAME/rest for the first DIR, in this order, of
  /// spec.package_paths, the folders of the ROS_PACKAGE_PATH environment variable (separated by
  /// ':') and PREFIX/share for the PREFIX of AMENT_PREFIX_PATH (':') where that file exists;
  /// `file://` names an absolute path; other names are relative to the URDF file's folder.
  /// Throws InvalidInput naming spec.where with key "file" (or "link") and the URDF problem for a
  /// file that is missing, not regular, larger than kMaxUrdfFileBytes, not well-formed XML (with
  /// its line) or not a URDF liburdfdom accepts (with its message), with more than kMaxUrdfLinks
  /// links, an unknown link, no collision element at or below the link, more than kMaxParts of
  /// them, an element size out of range, a mesh file that cannot be resolved (listing the places
  /// looked at) or read, and more than kMaxMeshTriangles mesh triangles in all.
  static Body from_spec(const ShapeSpec& spec);

  /// The composite body made of these bodies, bodies[i] placed at poses[i] in its frame
  /// (composite parts are flattened into their parts). Its type() is ShapeSpec::Type::Urdf.
  /// Throws InvalidInput when the lists differ in length, are empty or longer than kMaxParts, or
  /// a pose is not finite and rigid.
  static Body union_of(const std::vector<Body>& bodies, const std::vector<Placement>& poses);

  /// The kind of shape (ShapeSpec::Type::Urdf for every composite body).
  ShapeSpec::Type type() const;
  /// Number of parts of a composite body; 0 for every other body.
  std::size_t part_count() const;
  /// Part i of a composite body (itself not composite). Throws std::out_of_range for
  /// i >= part_count().
  const Body& part(std::size_t i) const;
  /// Where part i sits in the composite's frame. Throws std::out_of_range for i >= part_count().
  const Placement& part_pose(std::size_t i) const;
  /// Bounds of the body in its own frame, m.
  Bounds local_bounds() const;
  /// Largest distance of a point of the body from the frame's z axis, m (bounds how fast its
  /// points move when the body turns about z).
  double radius_about_z() const;
  /// The body's outline projected on the xy plane of its frame: a counter-clockwise convex hull
  /// (round outlines of discs, cylinders, spheres and capsules as a 64-gon that contains the
  /// circle, its edges tangent to it; a composite body's is the hull of its parts' outlines,
  /// tilted round parts bounded by 64 tangent lines).
  std::vector<Vec2> footprint_hull() const;
  /// The projection on the xy plane of a frame F of the body's convex hull, the body sitting at
  /// `pose` in F: a counter-clockwise convex polygon (m, in F) that contains it and lies within
  /// `tolerance` (m, > 0) of it. Polytopes (boxes, polygons, meshes) give their projected
  /// vertices' hull, exactly; round bodies a polygon of tangent lines, at most 8192 of them
  /// (coarser when the tolerance would need more). Throws InvalidInput for a tolerance that is
  /// not a finite number > 0.
  std::vector<Vec2> convex_outline(const Placement& pose, double tolerance) const;
  /// Triangles of a mesh body as loaded (empty for primitives); of a composite body, those of
  /// its mesh parts in its frame.
  const TriangleMesh& mesh() const;
  /// Triangles of the collision model: the mesh, or its convex hull (outward, counter-clockwise
  /// triangles) when the shape asks for `collision: convex_hull`; empty for primitives; of a
  /// composite body, those of its mesh parts' collision models in its frame.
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
  /// does. A composite body gives the composite of its parts' parts in the band (its mesh parts
  /// sit in its frame unturned, so that their bands are its band). Parts are kept per band (a
  /// few): asking again for the same band is cheap. Throws InvalidInput for a band that is not
  /// finite or has lo > hi.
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
