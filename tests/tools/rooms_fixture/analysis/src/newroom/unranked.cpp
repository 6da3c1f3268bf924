// SPDX-License-Identifier: MIT
#include <collmap/analysis/map/low.hpp>
