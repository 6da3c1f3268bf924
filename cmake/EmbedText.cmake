# SPDX-License-Identifier: MIT
# cmake -DINPUT=file -DOUTPUT=file.cpp -DFUNCTION=name -DHEADER=room/header.hpp -P EmbedText.cmake
# writes OUTPUT, which defines `const std::string& FUNCTION()` in namespace collmap::cli (declared
# in HEADER): the bytes of INPUT, unchanged.
foreach(var IN ITEMS INPUT OUTPUT FUNCTION HEADER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "EmbedText.cmake: -D${var}=... is required")
  endif()
endforeach()
file(READ "${INPUT}" content)
set(delim "collmap_embed")
string(FIND "${content}" ")${delim}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "EmbedText.cmake: ${INPUT} holds the raw-string delimiter )${delim}\"")
endif()
file(WRITE "${OUTPUT}" "// Generated from ${INPUT}; do not edit.\n#include \"${HEADER}\"\n\nnamespace collmap::cli {\n\nconst std::string& ${FUNCTION}() {\n  static const std::string text = R\"${delim}(${content})${delim}\";\n  return text;\n}\n\n}  // namespace collmap::cli\n")
