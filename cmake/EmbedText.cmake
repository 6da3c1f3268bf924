# SPDX-License-Identifier: MIT
# cmake -DINPUT=file -DOUTPUT=file.cpp -P EmbedText.cmake: writes default_scenario_text().
file(READ "${INPUT}" content)
set(delim "collmap_embed")
file(WRITE "${OUTPUT}" "// Generated from ${INPUT}; do not edit.\n#include \"cli/default_scenario.hpp\"\n\nnamespace collmap::cli {\n\nconst std::string& default_scenario_text() {\n  static const std::string text = R\"${delim}(${content})${delim}\";\n  return text;\n}\n\n}  // namespace collmap::cli\n")
