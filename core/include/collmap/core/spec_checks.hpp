// SPDX-License-Identifier: MIT
// core: the checks of a path or shape spec, shared by the scenario reader and the factories.
#pragma once

#include <collmap/core/error.hpp>
#include <collmap/core/scenario.hpp>

#include <functional>
#include <string>

namespace collmap {

/// Where a field of a spec was written, e.g. "points", "points[2]", "radius", "size[1]". The
/// scenario reader names the line of each field's value; when empty, the checks name the spec's
/// `where` with the field's key.
using FieldWhere = std::function<SourceRef(const std::string& field)>;

/// A path type in messages: "a line", "a polyline", "a spline", "a bezier", "an arc".
const char* path_phrase(PathSpec::Type type);

/// Throws InvalidInput naming the field unless the spec is a path collmap takes: the number of
/// points of its type (line 2, bezier 4, polyline and spline at least 2 and at most
/// ScenarioLimits::kMaxPathPoints), finite coordinates within kMaxCoordinate, not all points the
/// same, a spline's consecutive points distinct; an arc's center within kMaxCoordinate, radius in
/// (0, kMaxCoordinate], finite angles within kMaxAngleDeg, end_deg != start_deg and a sweep of at
/// most kMaxArcSweepDeg.
void check_path_spec(const PathSpec& spec, const FieldWhere& where = {});

/// Throws InvalidInput naming the field unless the spec is a body collmap takes: radius, height
/// and box edges from kMinBodyExtent to kMaxBodyExtent, a capsule at least 2 * radius high; a
/// polygon of 3 to kMaxPolygonPoints distinct points, counter-clockwise, convex and simple, at
/// least kMinBodyExtent wide and within kMaxBodyExtent of its frame; a mesh with a file name,
/// a finite scale > 0, offset within kMaxBodyExtent and finite angles within kMaxAngleDeg. What
/// needs the mesh file (its size, its triangles) is checked when it is loaded.
void check_shape_spec(const ShapeSpec& spec, const FieldWhere& where = {});

}  // namespace collmap
