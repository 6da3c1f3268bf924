// SPDX-License-Identifier: MIT
#include "fuzz/fuzz_inputs.hpp"

#include <collmap/core/error.hpp>
#include <collmap/core/scenario.hpp>
#include <collmap/shapes/body.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace collmap::fuzz {
namespace {

/// A folder of this process under the temporary directory, made on first use and removed at exit.
struct WorkFolder {
  std::filesystem::path path = std::filesystem::temp_directory_path() /
                               ("collmap_fuzz_mesh_" + std::to_string(::getpid()));
  WorkFolder() { std::filesystem::create_directories(path); }
  WorkFolder(const WorkFolder&) = delete;
  WorkFolder& operator=(const WorkFolder&) = delete;
  ~WorkFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

const std::filesystem::path& work_folder() {
  static const WorkFolder folder;
  return folder.path;
}

}  // namespace

const char* mesh_extension(std::uint8_t selector) {
  static const char* const kExtensions[] = {".stl", ".obj", ".ply", ".dae", ".gltf", ".glb", ".off"};
  return kExtensions[(selector & 0x7fu) % (sizeof kExtensions / sizeof kExtensions[0])];
}

void mesh_input(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const std::string file = (work_folder() / (std::string("input") + mesh_extension(data[0]))).string();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    if (!out) throw std::runtime_error(file + ": cannot write the fuzz input");
  }
  ShapeSpec spec;
  spec.type = ShapeSpec::Type::Mesh;
  spec.file = file;
  spec.where = SourceRef{"fuzz/scenario.yaml", 3, "robots[0].shape"};
  spec.convex_hull_model = (data[0] & 0x80u) != 0;
  try {
    const shapes::Body body = shapes::Body::from_spec(spec);
    (void)body;
  } catch (const InvalidInput&) {
    // refused cleanly
  }
}

}  // namespace collmap::fuzz
