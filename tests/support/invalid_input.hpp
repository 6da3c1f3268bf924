// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/error.hpp>

#include <string>
#include <utility>

namespace collmap::test_support {

/// The message of the InvalidInput that f() throws, or "<no InvalidInput thrown>".
template <typename F>
std::string invalid_input_message(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "<no InvalidInput thrown>";
}

}  // namespace collmap::test_support
