// SPDX-License-Identifier: MIT
#pragma once

// Small mesh files written by the shapes tests, and ShapeSpec builders.

#include <collmap/core/scenario.hpp>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace collmap::shapes::test {

/// The data folder's meshes.
inline std::string data_mesh(const std::string& name) {
  return std::string(COLLMAP_DATA_DIR) + "/meshes/" + name;
}

/// A shape as the reader would give it for robots[1].shape at s.yaml line 7.
inline ShapeSpec spec(ShapeSpec::Type type) {
  ShapeSpec s;
  s.type = type;
  s.where = SourceRef{"s.yaml", 7, "robots[1].shape"};
  return s;
}

inline ShapeSpec mesh_spec(const std::string& file, double scale = 1.0) {
  ShapeSpec s = spec(ShapeSpec::Type::Mesh);
  s.file = file;
  s.scale = scale;
  return s;
}

/// An ASCII PLY box [0, sx] x [0, sy] x [0, sz] with quad faces, outward.
inline std::string ply_box(double sx = 1.0, double sy = 1.0, double sz = 1.0) {
  std::string out =
      "ply\nformat ascii 1.0\ncomment a box\nelement vertex 8\nproperty float x\n"
      "property float y\nproperty float z\nelement face 6\n"
      "property list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < 8; ++i) {
    out += std::to_string((i & 1) != 0 ? sx : 0.0) + " " + std::to_string((i & 2) != 0 ? sy : 0.0) +
           " " + std::to_string((i & 4) != 0 ? sz : 0.0) + "\n";
  }
  out +=
      "4 0 2 3 1\n"   // z = 0
      "4 4 5 7 6\n"   // z = sz
      "4 0 1 5 4\n"   // y = 0
      "4 2 6 7 3\n"   // y = sy
      "4 0 4 6 2\n"   // x = 0
      "4 1 3 7 5\n";  // x = sx
  return out;
}

/// Standard base64 of bytes.
inline std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t b0 = bytes[i];
    const std::uint32_t b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0U;
    const std::uint32_t b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0U;
    const std::uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(triple >> 18) & 63U];
    out += kAlphabet[(triple >> 12) & 63U];
    out += i + 1 < bytes.size() ? kAlphabet[(triple >> 6) & 63U] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[triple & 63U] : '=';
  }
  return out;
}

/// A glTF 2.0 file with one node (translated by `translation`) holding a tetrahedron with
/// corners (0,0,0), (1,0,0), (0,2,0), (0,0,3); its buffer is embedded as a base64 data: URI.
inline std::string gltf_tetrahedron(const std::string& translation = "[0, 0, 0]") {
  const float positions[12] = {0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3};
  const std::uint16_t indices[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  std::vector<std::uint8_t> buffer(sizeof positions + sizeof indices);
  std::memcpy(buffer.data(), positions, sizeof positions);  // little-endian, as glTF wants
  std::memcpy(buffer.data() + sizeof positions, indices, sizeof indices);
  return R"({
  "asset": {"version": "2.0", "generator": "collmap shapes test"},
  "scene": 0,
  "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0, "translation": )" + translation + R"(}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
  "buffers": [{"byteLength": 72, "uri": "data:application/octet-stream;base64,)" +
         base64(buffer) + R"("}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 48, "target": 34962},
    {"buffer": 0, "byteOffset": 48, "byteLength": 24, "target": 34963}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
     "min": [0, 0, 0], "max": [1, 2, 3]},
    {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}]
}
)";
}

/// A COLLADA 1.4.1 file with one triangle whose float_array holds `positions` (text as written).
inline std::string collada_triangle(const std::string& positions) {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="g" name="g">
      <mesh>
        <source id="g-pos">
          <float_array id="g-pos-array" count="9">)" +
         positions + R"(</float_array>
          <technique_common><accessor source="#g-pos-array" count="3" stride="3">
            <param name="X" type="float"/><param name="Y" type="float"/>
            <param name="Z" type="float"/>
          </accessor></technique_common>
        </source>
        <vertices id="g-vtx"><input semantic="POSITION" source="#g-pos"/></vertices>
        <triangles count="1"><input semantic="VERTEX" source="#g-vtx" offset="0"/><p>0 1 2</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
}

}  // namespace collmap::shapes::test
