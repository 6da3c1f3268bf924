// SPDX-License-Identifier: MIT
#include "mesh_loader_internal.hpp"

#include <collmap/core/input_file.hpp>
#include <collmap/core/spec_checks.hpp>

#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <assimp/importerdesc.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace collmap::shapes::internal {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxReason = 200;  // characters of assimp's error kept in messages

/// Appends the triangles of `node` and its children, with their transforms, to `out`; stops
/// (returns false) once there are more than max_triangles.
bool collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             std::size_t max_triangles, std::vector<Vec3>& vertices,
             std::vector<std::array<int, 3>>& triangles) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    if (node.mMeshes[k] >= scene.mNumMeshes) continue;
    const aiMesh* mesh = scene.mMeshes[node.mMeshes[k]];
    if (mesh == nullptr || mesh->mVertices == nullptr) continue;
    const int base = static_cast<int>(vertices.size());
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D p = transform * mesh->mVertices[i];
      vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      const unsigned a = face.mIndices[0];
      const unsigned b = face.mIndices[1];
      const unsigned c = face.mIndices[2];
      if (a >= mesh->mNumVertices || b >= mesh->mNumVertices || c >= mesh->mNumVertices) continue;
      if (a == b || b == c || c == a) continue;
      triangles.push_back(
          {base + static_cast<int>(a), base + static_cast<int>(b), base + static_cast<int>(c)});
    }
    if (triangles.size() > max_triangles) return false;
  }
  for (unsigned i = 0; i < node.mNumChildren; ++i) {
    if (node.mChildren[i] != nullptr &&
        !collect(scene, *node.mChildren[i], transform, max_triangles, vertices, triangles)) {
      return false;
    }
  }
  return true;
}

/// False when assimp would guess the file's format from its content: Importer::ReadFile takes the
/// one importer of the extension when there is one; when several share it (".gltf": glTF 1 and
/// 2) it asks each whether it recognizes the file, and when none does it asks every importer.
bool claimed_by_its_extension(const Assimp::Importer& importer, const std::string& file,
                              const std::string& extension) {
  const std::string bare = extension.substr(1);
  std::vector<const Assimp::BaseImporter*> readers;
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
    const aiImporterDesc* info = importer.GetImporterInfo(i);
    const Assimp::BaseImporter* reader = importer.GetImporter(i);
    if (info == nullptr || reader == nullptr || info->mFileExtensions == nullptr) continue;
    std::istringstream list(info->mFileExtensions);
    std::string known;
    bool listed = false;
    while (list >> known) listed = listed || known == bare;
    if (listed) readers.push_back(reader);
  }
  if (readers.size() == 1) return true;
  return std::any_of(readers.begin(), readers.end(), [&](const Assimp::BaseImporter* r) {
    return r->CanRead(file, importer.GetIOHandler(), false);
  });
}

/// The first problem of a PLY file's header, or "" when it is well formed. assimp 5.2's PLY
/// reader does not return on some malformed headers (a property of an unknown type; found by the
/// mesh fuzzer, tests/fuzz/regressions/mesh/), so collmap checks the header before assimp reads it.
std::string ply_header_problem(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  static const char* const kTypes[] = {"char",  "uchar",  "short",  "ushort",  "int",
                                       "uint",  "float",  "double", "int8",    "uint8",
                                       "int16", "uint16", "int32",  "uint32",  "float32",
                                       "float64"};
  const auto is_type = [](const std::string& t) {
    return std::any_of(std::begin(kTypes), std::end(kTypes), [&](const char* k) { return t == k; });
  };
  const auto is_count = [](const std::string& t) {
    return !t.empty() && t.size() <= 10 &&
           std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  std::string line;
  for (int number = 1; number <= 1000 && std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> words;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
      if (j > i) words.push_back(line.substr(i, j - i));
      i = j;
    }
    const std::string where = "PLY header line " + std::to_string(number);
    if (number == 1) {
      if (words.size() != 1 || words[0] != "ply") return where + " is not 'ply'";
      continue;
    }
    if (words.empty()) return where + " is empty";
    const std::string& key = words[0];
    if (key == "end_header") return "";
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format" && words.size() == 3) continue;
    if (key == "element" && words.size() == 3 && is_count(words[2])) continue;
    if (key == "property" && words.size() == 3 && is_type(words[1])) continue;
    if (key == "property" && words.size() == 5 && words[1] == "list" && is_type(words[2]) &&
        is_type(words[3])) {
      continue;
    }
    return where + " is not a valid format, element or property line";
  }
  return "the PLY header has no end_header within 1000 lines";
}

/// Why assimp must not read this COLLADA file, or "" when its index lists are plain: every <p>,
/// <h> and <vcount> element may hold only digits and white space. Found by the mesh fuzzer
/// (tests/fuzz/regressions/mesh/dae_*.dae.bin): any other character there (';', '.', a control
/// byte) sends assimp 5.2's COLLADA reader into a loop that allocates until memory runs out
/// (12 GB in 84 s here).
std::string collada_index_problem(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == ':' || c == '_' || c == '-' ||
           c == '.';
  };
  for (std::size_t i = text.find('<'); i != std::string::npos; i = text.find('<', i + 1)) {
    std::size_t j = i + 1;
    while (j < text.size() && name_char(text[j])) ++j;
    std::string name = text.substr(i + 1, j - i - 1);
    if (const std::size_t colon = name.rfind(':'); colon != std::string::npos) {
      name = name.substr(colon + 1);  // a namespace prefix
    }
    if (name != "p" && name != "h" && name != "vcount") continue;
    const std::size_t close = text.find('>', j);
    if (close == std::string::npos) return "";  // unterminated: assimp's XML parser refuses it
    if (text[close - 1] == '/') continue;     // an empty element
    const std::size_t end = text.find('<', close + 1);
    for (std::size_t k = close + 1; k < (end == std::string::npos ? text.size() : end); ++k) {
      const char c = text[k];
      if ((c >= '0' && c <= '9') || c == ' ' || c == '\t' || c == '\r' || c == '\n') continue;
      const auto line =
          1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(k), '\n');
      std::ostringstream why;
      why << "COLLADA line " << line << ": a <" << name << "> element holds ";
      if (std::isprint(static_cast<unsigned char>(c)) != 0) {
        why << "'" << c << "'";
      } else {
        why << "the byte 0x" << std::hex << std::setw(2) << std::setfill('0')
            << static_cast<int>(static_cast<unsigned char>(c));
      }
      why << "; index lists hold only non-negative integers";
      return why.str();
    }
    i = end == std::string::npos ? text.size() - 1 : end - 1;
  }
  return "";
}

/// How many faces a mesh file declares, counted before assimp reads it (assimp holds every face
/// of a file, ~100 bytes each, before collmap can count them): binary STL from its header, ASCII
/// STL by its "endfacet" words, OBJ by its face lines, PLY from its header's face element.
/// nullopt for the other formats.
std::optional<std::uintmax_t> declared_faces(const std::string& file, const std::string& extension,
                                             std::uintmax_t bytes) {
  std::ifstream in(file, std::ios::binary);
  if (extension == ".stl") {
    char header[84] = {};
    in.read(header, sizeof header);
    if (in.gcount() == sizeof header) {
      std::uint32_t count = 0;
      for (int i = 3; i >= 0; --i) {
        count = (count << 8) | static_cast<unsigned char>(header[80 + i]);
      }
      if (bytes == 84 + 50 * std::uintmax_t{count}) return count;  // binary
    }
    in.clear();
    in.seekg(0);
  } else if (extension == ".ply") {
    std::string line;
    for (int number = 1; number <= 1000 && std::getline(in, line); ++number) {
      std::istringstream words(line);
      std::string key, element;
      std::uintmax_t count = 0;
      if (words >> key >> element >> count && key == "element" && element == "face") return count;
      if (key == "end_header") break;
    }
    return 0;
  } else if (extension != ".obj") {
    return std::nullopt;
  }
  // ASCII STL ("endfacet") or OBJ (lines that start with "f "), read in blocks.
  const std::string word = extension == ".stl" ? "endfacet" : "\nf ";
  std::uintmax_t count = 0;
  std::string carry = "\n";  // the end of the previous block, so that no word is split
  std::vector<char> block(1 << 20);
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const std::string text =
        carry + std::string(block.data(), static_cast<std::size_t>(in.gcount()));
    for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
      if (at + word.size() > carry.size()) ++count;  // not counted with the block before
    }
    carry = text.substr(text.size() - std::min(text.size(), word.size() - 1));
  }
  return count;
}

/// Calls fail(reason) for a face that post-processing cannot take: no indices, or an index
/// beyond its mesh's vertices.
template <typename Fail>
void check_faces(const aiScene& scene, const Fail& fail) {
  for (unsigned m = 0; m < scene.mNumMeshes && scene.mMeshes != nullptr; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    if (mesh == nullptr || mesh->mNumFaces == 0) continue;
    const std::string which = "mesh " + std::to_string(m) + " face ";
    if (mesh->mFaces == nullptr) fail("mesh " + std::to_string(m) + " has no face list");
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices == 0 || face.mIndices == nullptr) {
        fail(which + std::to_string(f) + " has no vertex indices");
      }
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices) {
          fail(which + std::to_string(f) + " uses vertex " + std::to_string(face.mIndices[k]) +
               " of " + std::to_string(mesh->mNumVertices));
        }
      }
    }
  }
}

}  // namespace

TriangleMesh load_mesh(const ShapeSpec& spec, const MeshLimits& limits) {
  check_shape_spec(spec);

  const SourceRef file_ref = spec.where.with_key("file");
  const std::string named = "mesh file '" + spec.file + "'";
  namespace fs = std::filesystem;
  const fs::path path(spec.file);
  // Regular files only, checked before anything opens it (a FIFO would block the read).
  const InputFile input = InputFile::regular(spec.file, file_ref, named);
  const std::uintmax_t bytes = input.bytes;
  if (bytes == 0) throw_invalid(file_ref, named + " is empty");
  if (bytes > limits.max_file_bytes) {
    throw_invalid(file_ref, named + " has " + std::to_string(bytes) + " bytes; the limit is " +
                                std::to_string(limits.max_file_bytes));
  }

  Assimp::Importer importer;
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  // Only the formats collmap documents and tests: assimp's other importers are not hardened
  // (the fuzzer crashed its OFF reader inside ReadFile).
  static const char* const kFormats[] = {".stl", ".obj", ".ply", ".dae", ".gltf", ".glb"};
  const bool known = std::find(std::begin(kFormats), std::end(kFormats), extension) !=
                     std::end(kFormats);
  if (!known || !importer.IsExtensionSupported(extension)) {
    throw_invalid(file_ref, named + " has an unsupported format" +
                                (extension.empty() ? std::string(" (no file extension)")
                                                   : " '" + extension + "'") +
                                "; collmap reads STL, OBJ, PLY, COLLADA (.dae) and glTF (.gltf, "
                                ".glb)");
  }
  // Keep a COLLADA file's own axes (assimp would turn Z-up files to Y-up).
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Only positions matter: drop normals and the like first, so that JoinIdenticalVertices welds
  // by position (STL files give every face its own normal, which would keep the corners apart).
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS |
                                  aiComponent_BONEWEIGHTS);
  const unsigned steps =
      aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices;
  const auto cannot_read = [&](std::string reason) {
    // assimp may quote a whole stretch of the file; keep the message readable.
    if (reason.size() > kMaxReason) reason = reason.substr(0, kMaxReason) + "...";
    throw_invalid(file_ref, named + " cannot be read: " + reason);
  };
  // Import first, check the faces, then post-process: assimp's steps assume faces that its
  // importers do not always give (an OFF face without indices made Triangulate fail an assertion
  // and abort the process, Debian's assimp keeping its assertions on; found by the mesh fuzzer,
  // tests/fuzz/regressions/mesh/).
  // When the importers of a file's extension decline it, assimp guesses the format from the
  // content and hands the file to any other importer, unhardened ones included (a PLY header in
  // a .gltf file hung its PLY reader; tests/fuzz/regressions/mesh/ply_header_in_gltf.gltf.bin).
  // A file is read only by an importer of its own extension.
  if (!claimed_by_its_extension(importer, spec.file, extension)) {
    cannot_read("its content is not that of a '" + extension + "' file");
  }
  if (extension == ".ply") {
    const std::string problem = ply_header_problem(spec.file);
    if (!problem.empty()) cannot_read(problem);
  }
  // Count before assimp holds them all.
  if (const auto faces = declared_faces(spec.file, extension, bytes)) {
    if (*faces > limits.max_triangles) {
      throw_invalid(file_ref, named + " holds " + std::to_string(*faces) +
                                  " faces (counted before reading it); the limit for one mesh is " +
                                  std::to_string(limits.max_triangles) + " triangles");
    }
  }
  // STL spends at least 50 bytes on each triangle; the other formats can spend a few bytes on a
  // face of any size (an OBJ or PLY face of many vertices, glTF's 8-bit indices).
  if (extension != ".stl" && bytes > limits.max_dense_file_bytes) {
    throw_invalid(file_ref, named + " has " + std::to_string(bytes) + " bytes; the limit for a '" +
                                extension + "' file is " +
                                std::to_string(limits.max_dense_file_bytes) +
                                " (a few of its bytes can make a triangle)");
  }
  if (extension == ".dae") {
    const std::string problem = collada_index_problem(spec.file);
    if (!problem.empty()) cannot_read(problem);
  }
  const aiScene* scene = importer.ReadFile(spec.file, 0);
  if (scene == nullptr) cannot_read(importer.GetErrorString());
  check_faces(*scene, cannot_read);
  scene = importer.ApplyPostProcessing(steps);
  if (scene == nullptr) cannot_read(importer.GetErrorString());

  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  if (scene->mRootNode != nullptr &&
      !collect(*scene, *scene->mRootNode, aiMatrix4x4(), limits.max_triangles, vertices,
               triangles)) {
    throw_invalid(file_ref, named + " has more than " + std::to_string(limits.max_triangles) +
                                " triangles, the limit for one mesh");
  }
  if (triangles.empty()) throw_invalid(file_ref, named + " has no triangles");

  const Vec3 rpy = spec.rpy_deg * (kPi / 180.0);
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
       Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
          .toRotationMatrix();
  TriangleMesh out;
  std::vector<int> index(vertices.size(), -1);
  out.triangles.reserve(triangles.size());
  for (const auto& t : triangles) {
    std::array<int, 3> u{};
    for (std::size_t k = 0; k < 3; ++k) {
      int& slot = index[static_cast<std::size_t>(t[k])];
      if (slot < 0) {
        slot = static_cast<int>(out.vertices.size());
        out.vertices.push_back(spec.offset +
                               rotation * (spec.scale * vertices[static_cast<std::size_t>(t[k])]));
      }
      u[k] = slot;
    }
    out.triangles.push_back(u);
  }
  for (const Vec3& v : out.vertices) {
    if (!v.allFinite()) throw_invalid(file_ref, named + " has a vertex that is not finite");
  }
  return out;
}

}  // namespace collmap::shapes::internal
