// SPDX-License-Identifier: MIT
#include <collmap/core/error.hpp>

namespace collmap {

std::string SourceRef::describe() const {
  std::string out = file;
  if (line > 0) out += (out.empty() ? "line " : ":") + std::to_string(line);
  if (!key.empty()) out += (out.empty() ? "" : ": ") + key;
  return out;
}

void throw_invalid(const SourceRef& where, const std::string& what) {
  const std::string prefix = where.describe();
  throw InvalidInput(prefix.empty() ? what : prefix + ": " + what);
}

}  // namespace collmap
