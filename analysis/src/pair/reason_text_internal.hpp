// SPDX-License-Identifier: MIT
// analysis/pair: a low robot against those above it: pair analysis and the choice of avoidance.
#pragma once

// Numbers in the reasons given for an avoidance that is taken or rejected (MethodOutcome::reason,
// Resolution::reason and the reasons of the avoidance results).

#include <sstream>
#include <string>

namespace collmap::analysis::internal {

/// x as a stream writes it by default, six significant digits: "0.71", "0.566327", "1e-05".
inline std::string reason_number(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

}  // namespace collmap::analysis::internal
