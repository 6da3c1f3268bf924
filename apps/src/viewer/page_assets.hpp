// SPDX-License-Identifier: MIT
// apps/viewer: the HTML viewer of a report: the page and its script.
#pragma once

// The viewer page's script and style sheet, embedded at build time from view_page.js and
// view_page.css (cmake/EmbedText.cmake) so that they are edited as what they are.

#include <string>

namespace collmap::cli {

/// The viewer's script (apps/src/viewer/view_page.js), byte for byte.
const std::string& view_page_script();

/// The viewer's style sheet (apps/src/viewer/view_page.css), byte for byte.
const std::string& view_page_style();

/// The fleet viewer's script (apps/src/viewer/fleet_page.js), byte for byte.
const std::string& fleet_page_script();

/// The fleet viewer's style sheet (apps/src/viewer/fleet_page.css), added to view_page.css.
const std::string& fleet_page_style();

}  // namespace collmap::cli
