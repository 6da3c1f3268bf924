// SPDX-License-Identifier: MIT
// libFuzzer entry point of the report harness (see fuzz_inputs.hpp).
#include "fuzz/fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  collmap::fuzz::report_input(data, size);
  return 0;
}
