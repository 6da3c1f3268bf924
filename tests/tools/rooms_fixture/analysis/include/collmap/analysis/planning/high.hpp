// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/analysis/map/low.hpp>
