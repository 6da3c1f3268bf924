// SPDX-License-Identifier: MIT
// apps/viewer: the HTML viewer of a report: the page and its script.
#pragma once

#include "report/report_reader.hpp"

#include <cstddef>
#include <string>

namespace collmap::cli {

/// The viewer of a report as one self-contained HTML page (inline style and script, the report's
/// data embedded as JSON, nothing loaded from elsewhere): the robots moving along their
/// trajectories (play/pause, time slider, speed), the collision map of a pair with a cursor at the
/// current time, a selector of the avoidance result (original, time delay, speed reduction,
/// cases 1-4, optimal translation) that changes both panels, and a table of start, goal, travel
/// time and travel distance per robot and result. pair is the pair shown first (ignored when the
/// report has none).
///
/// The page honours a URL fragment "#t=3.5&result=delay&pair=0" (result: original, delay, speed,
/// case1..case4, optimal). For tests it exposes window.collmapView (positions() returns the drawn
/// robot positions {name: [x, y]} in metres), keeps the current state as JSON in
/// <output id="state">, and, for "#probe=3.5@original;3.5@delay", sets slider and selector to
/// each state in turn and writes the positions drawn into <output id="probe-results">.
std::string view_page(const Report& report, std::size_t pair);

/// A script, installed before a viewer's main script, that shows the page's uncaught errors in
/// its <pre id="errors"> (and collects them in window.collmapErrors), not only in the console.
const char* view_error_hook();

}  // namespace collmap::cli
