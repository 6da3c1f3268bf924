// SPDX-License-Identifier: MIT
// analysis/map: the collision map: a pair's region in (t, s), its box and the low robot's TLVSTC.
#pragma once

#include <collmap/analysis/planning/high.hpp>
#include <collmap/core/types.hpp>
#include <vector>
