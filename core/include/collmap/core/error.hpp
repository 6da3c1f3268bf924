// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>
#include <string>

namespace collmap {

/// Base of every exception collmap throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad user input: a scenario value out of range, an unknown key, a wrong type, a bad argument.
/// The message names the file, line, key and value where they are known.
class InvalidInput : public Error {
 public:
  using Error::Error;
};

/// A file that cannot be read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

/// Where a value came from in a user's file: used to build error messages.
struct SourceRef {
  std::string file;  //!< file name as the user gave it; empty for values built in code
  int line = 0;      //!< 1-based line; 0 when unknown
  std::string key;   //!< dotted key path, e.g. "robots[1].shape.radius"

  /// "file:line: key" (parts that are unknown are left out).
  std::string describe() const;
  /// This reference with ".sub" appended to its key (sub alone when the key is empty), e.g.
  /// "robots[1].shape" + "radius".
  SourceRef with_key(const std::string& sub) const;
};

/// The shortest text that reads back to x exactly ("0.01", "1e-09"), and "nan", "inf", "-inf"
/// for those: numbers in messages.
std::string number_text(double x);

/// A limit in messages: "1e6", "1e-9" for powers of ten beyond 1e±4, else as number_text
/// ("0.001", "3600").
std::string limit_text(double limit);

/// Throws InvalidInput with "<where>: <what>".
[[noreturn]] void throw_invalid(const SourceRef& where, const std::string& what);

}  // namespace collmap
