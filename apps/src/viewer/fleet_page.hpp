// SPDX-License-Identifier: MIT
// apps/viewer: the HTML viewer of a report: the page and its script.
#pragma once

#include <string>

namespace collmap::cli {

/// True when the report.json at `file` is a plan's report (it has a top-level "plan"). Throws
/// IoError when it cannot be read and InvalidInput when it is not JSON.
bool is_plan_report(const std::string& file);

/// The fleet viewer of a plan (collmap plan's report.json and the resolved.yaml beside it) as
/// one self-contained HTML page: every robot drawn on a canvas and played along its final
/// trajectory (play/pause, time slider, speed), coloured by the method that resolved it (none,
/// delayed, slowed, translated, planned, unresolved); a robot picker (a name, or a click on the
/// floor) that shows the picked robot's collision map against the robots it avoided (on their
/// final trajectories, with the obstacles) with its final s(t), its original s(t) when it was
/// delayed, and its chosen method and reason. Positions are kept every `frame_step` seconds
/// (a multiple of the servo period: the period, at least 0.1 s, coarser when robots x frames
/// would pass 2.5e6), as float32; the page interpolates between frames.
///
/// For tests the page exposes window.collmapFleet (positions(t) returns {name: [x, y]} in
/// metres as drawn, pick(name), frameStep()), and for "#probe=T1,T2,..." writes
/// [{t, positions}] into <output id="probe-results">; "#robot=NAME&t=T" picks a robot and sets
/// the time. Throws IoError or InvalidInput (naming the file and key) when the report or
/// resolved.yaml cannot be read or do not belong together.
std::string fleet_page(const std::string& report_file);

}  // namespace collmap::cli
