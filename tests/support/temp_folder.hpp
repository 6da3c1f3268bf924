// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>

namespace collmap::test_support {

/// A fresh, empty folder under the system's temporary directory, removed with everything in it
/// when the object goes out of scope.
class TempFolder {
 public:
  /// Creates <temp>/collmap_<tag>_<random>; throws std::runtime_error when it cannot.
  explicit TempFolder(const std::string& tag = "test") {
    namespace fs = std::filesystem;
    std::random_device entropy;
    for (int attempt = 0; attempt < 100; ++attempt) {
      const fs::path candidate = fs::temp_directory_path() /
                                 ("collmap_" + tag + "_" + std::to_string(entropy()) + "_" +
                                  std::to_string(attempt));
      std::error_code ec;
      if (fs::create_directory(candidate, ec)) {
        path_ = candidate;
        return;
      }
    }
    throw std::runtime_error("cannot create a temporary folder for " + tag);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }

  /// The folder.
  const std::filesystem::path& path() const { return path_; }
  /// The path of name inside the folder, as a string.
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Writes text to name inside the folder; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = file(name);
    std::ofstream f(p, std::ios::binary);
    f << text;
    if (!f) throw std::runtime_error(p + ": cannot write");
    return p;
  }

 private:
  std::filesystem::path path_;
};

/// The whole content of a file; throws std::runtime_error when it cannot be read.
inline std::string read_text_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open");
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

}  // namespace collmap::test_support
