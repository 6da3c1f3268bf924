// SPDX-License-Identifier: MIT
#include "cli/output_files.hpp"

#include <collmap/core/error.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>

namespace collmap::cli {

void write_text_file(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) {
      throw IoError(parent.string() + ": cannot create the output folder (" + ec.message() + ")");
    }
  }
  std::ofstream f(path, std::ios::binary);
  f << text;
  f.close();
  if (!f) throw IoError(path + ": cannot write (" + std::strerror(errno) + ")");
}

std::string write_output(const std::string& dir, const std::string& name, const std::string& text) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir + ": cannot create the output folder (" + ec.message() + ")");
  const std::string path = (std::filesystem::path(dir) / name).string();
  write_text_file(path, text);
  return path;
}

void print_warnings(std::ostream& err, const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) err << "collmap: warning: " << w << "\n";
}

}  // namespace collmap::cli
