// SPDX-License-Identifier: MIT
// libFuzzer entry point of the scenario harness (see fuzz_inputs.hpp).
#include "fuzz/fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  collmap::fuzz::scenario_input(data, size);
  return 0;
}
