// SPDX-License-Identifier: MIT
#include <collmap/core/error.hpp>

#include <charconv>
#include <cmath>
#include <string>

namespace collmap {

std::string SourceRef::describe() const {
  std::string out = file;
  if (line > 0) out += (out.empty() ? "line " : ":") + std::to_string(line);
  if (!key.empty()) out += (out.empty() ? "" : ": ") + key;
  return out;
}

SourceRef SourceRef::with_key(const std::string& sub) const {
  SourceRef out = *this;
  out.key += (out.key.empty() ? "" : ".") + sub;
  return out;
}

std::string number_text(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

std::string limit_text(double limit) {
  const double e = std::round(std::log10(limit));
  if (std::abs(e) >= 4.0 && limit == std::pow(10.0, e)) {
    return "1e" + std::to_string(static_cast<int>(e));
  }
  return number_text(limit);
}

void throw_invalid(const SourceRef& where, const std::string& what) {
  const std::string prefix = where.describe();
  throw InvalidInput(prefix.empty() ? what : prefix + ": " + what);
}

}  // namespace collmap
