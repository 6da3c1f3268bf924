// SPDX-License-Identifier: MIT
#include "cli/cli.hpp"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  return collmap::cli::run(args, std::cout, std::cerr);
}
