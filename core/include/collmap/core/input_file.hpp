// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/error.hpp>

#include <cstdint>
#include <string>

namespace collmap {

/// What a file name given as input points to, found without opening it (opening a FIFO waits for
/// a writer; a device may never end), so that only regular files are read.
struct InputFile {
  /// Kind of what the name points to.
  enum class Kind {
    Regular,     //!< a regular file (through symbolic links): `bytes` holds its size
    Missing,     //!< nothing (or a dangling symbolic link)
    LinkLoop,    //!< symbolic links that lead to each other
    NotRegular,  //!< a folder, FIFO, device or socket: `detail` says which ("a FIFO")
    Unreadable,  //!< its status cannot be read: `detail` holds the system's reason
  };
  Kind kind = Kind::Missing;  //!< what it is
  std::string detail;         //!< see Kind
  std::uintmax_t bytes = 0;   //!< size of a regular file, bytes

  /// Looks at `file` (following symbolic links). Never throws.
  static InputFile inspect(const std::string& file);

  /// inspect(file), refusing anything but a regular file: throws InvalidInput at `where`,
  /// "<named> does not exist" (is a symbolic link loop, is a FIFO, not a regular file, cannot
  /// be read (reason)).
  static InputFile regular(const std::string& file, const SourceRef& where,
                           const std::string& named);
};

}  // namespace collmap
