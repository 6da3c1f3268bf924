// SPDX-License-Identifier: MIT
#include <collmap/core/input_file.hpp>

#include <filesystem>
#include <system_error>

namespace collmap {
namespace {

const char* kind_text(std::filesystem::file_type type) {
  namespace fs = std::filesystem;
  switch (type) {
    case fs::file_type::directory: return "a folder";
    case fs::file_type::block: return "a block device";
    case fs::file_type::character: return "a character device";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

}  // namespace

InputFile InputFile::inspect(const std::string& file) {
  namespace fs = std::filesystem;
  InputFile out;
  std::error_code error;
  const fs::file_status status = fs::status(file, error);
  if (error == std::errc::too_many_symbolic_link_levels) {
    out.kind = Kind::LinkLoop;
    return out;
  }
  if (status.type() == fs::file_type::not_found || file.empty()) {
    out.kind = Kind::Missing;
    return out;
  }
  if (error) {
    out.kind = Kind::Unreadable;
    out.detail = error.message();
    return out;
  }
  if (!fs::is_regular_file(status)) {
    out.kind = Kind::NotRegular;
    out.detail = kind_text(status.type());
    return out;
  }
  out.kind = Kind::Regular;
  const std::uintmax_t bytes = fs::file_size(file, error);
  out.bytes = error ? 0 : bytes;
  return out;
}

InputFile InputFile::regular(const std::string& file, const SourceRef& where,
                             const std::string& named) {
  InputFile input = inspect(file);
  switch (input.kind) {
    case Kind::Missing: throw_invalid(where, named + " does not exist");
    case Kind::LinkLoop: throw_invalid(where, named + " is a symbolic link loop");
    case Kind::NotRegular:
      throw_invalid(where, named + " is " + input.detail + ", not a regular file");
    case Kind::Unreadable: throw_invalid(where, named + " cannot be read (" + input.detail + ")");
    case Kind::Regular: break;
  }
  return input;
}

}  // namespace collmap
