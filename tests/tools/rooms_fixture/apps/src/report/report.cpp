// SPDX-License-Identifier: MIT
#include "cli/command.hpp"
#include "plain.hpp"
#include <collmap/analysis/planning/high.hpp>
