# SPDX-License-Identifier: MIT
# Checks the documents of a source tree (CTest: collmap.docs):
#   1. README.md has at most MAX_README_LINES lines (default 220);
#   2. every relative link [text](target) of every Markdown file resolves to an existing file or
#      folder (relative to the Markdown file; a target starting with / is relative to the root;
#      URLs and #anchors are not checked);
#   3. every path of a .md file named anywhere in the tree's text files (docs, source comments,
#      scripts, scenario files) resolves, relative to the root or to the naming file's folder;
#   4. no text file tells development history: no "session N" or "issue N" (any case).
# Every problem is printed as FILE:LINE: what; the script fails when there is any.
# Usage: cmake -DROOT=<source tree> [-DMAX_README_LINES=220] -P check_docs.cmake
cmake_minimum_required(VERSION 3.21)

if(NOT DEFINED ROOT)
  message(FATAL_ERROR "check_docs.cmake: -DROOT=<source tree> is required")
endif()
if(NOT DEFINED MAX_README_LINES)
  set(MAX_README_LINES 220)
endif()
get_filename_component(ROOT "${ROOT}" ABSOLUTE)

set(problems "")
# Appends "file:line: what" to the problems.
macro(problem file line what)
  file(RELATIVE_PATH _rel "${ROOT}" "${file}")
  string(APPEND problems "  ${_rel}:${line}: ${what}\n")
endmacro()

# The tree's files, without the git folder and what builds and runs write into it (the folders
# .gitignore lists: build/, build-*/, collmap-*/).
file(GLOB_RECURSE all_files LIST_DIRECTORIES false "${ROOT}/*")
set(text_files "")
set(markdown_files "")
foreach(file IN LISTS all_files)
  file(RELATIVE_PATH rel "${ROOT}" "${file}")
  if(rel MATCHES "^(\\.git|build|build-[^/]*|collmap-[^/]*)/" OR rel STREQUAL ".git")
    continue()
  endif()
  get_filename_component(name "${file}" NAME)
  # Text files: sources, scripts, documents and data written by hand; not meshes or fuzz inputs
  # in binary form.
  if(name MATCHES "\\.(cpp|hpp|h|c|cmake|txt|in|sh|md|yaml|yml|json|js|html|py|svg)$"
     OR NOT name MATCHES "\\.")
    list(APPEND text_files "${file}")
  endif()
  if(name MATCHES "\\.md$")
    list(APPEND markdown_files "${file}")
  endif()
endforeach()

# True (in ${out}) when `target` names an existing file or folder, relative to `base` (or to
# the root when it starts with /).
function(resolves out base target)
  if(target MATCHES "^/")
    set(candidate "${ROOT}${target}")
  else()
    set(candidate "${base}/${target}")
  endif()
  if(EXISTS "${candidate}")
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

# The lines of a text as a list. CMake lists split at semicolons except inside square brackets,
# so brackets and semicolons are masked first; unmask_line restores them in one line.
string(ASCII 1 lb_mark)
string(ASCII 2 rb_mark)
string(ASCII 3 semi_mark)
function(split_lines out text)
  string(REPLACE "[" "${lb_mark}" text "${text}")
  string(REPLACE "]" "${rb_mark}" text "${text}")
  string(REPLACE ";" "${semi_mark}" text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  set(${out} "${lines}" PARENT_SCOPE)
endfunction()
function(unmask_line out line)
  string(REPLACE "${lb_mark}" "[" line "${line}")
  string(REPLACE "${rb_mark}" "]" line "${line}")
  string(REPLACE "${semi_mark}" ";" line "${line}")
  set(${out} "${line}" PARENT_SCOPE)
endfunction()

# 1. The README's length.
if(EXISTS "${ROOT}/README.md")
  file(STRINGS "${ROOT}/README.md" readme_lines)
  file(READ "${ROOT}/README.md" readme_text)
  string(REGEX MATCHALL "\n" newlines "${readme_text}")
  list(LENGTH newlines readme_count)
  if(readme_count GREATER MAX_README_LINES)
    problem("${ROOT}/README.md" ${readme_count}
            "README.md has ${readme_count} lines, more than ${MAX_README_LINES}")
  endif()
else()
  problem("${ROOT}/README.md" 0 "there is no README.md")
endif()

# History: the words session(s) or issue(s), in any case, followed by a number (or #number).
set(history_re
    "(^|[^A-Za-z])([Ss][Ee][Ss][Ss][Ii][Oo][Nn][Ss]?|[Ii][Ss][Ss][Uu][Ee][Ss]?)[ \t]+#?[0-9]")
# A path of a .md file: letters, digits, _ . / - before ".md", not followed by a name character.
set(md_path_re "[A-Za-z0-9_./-]*[A-Za-z0-9_-]\\.md([^A-Za-z0-9_]|$)")
# On masked lines (see split_lines): "](target".
set(link_re "${rb_mark}\\([^) \t]+")

foreach(file IN LISTS text_files)
  get_filename_component(dir "${file}" DIRECTORY)
  get_filename_component(name "${file}" NAME)
  file(READ "${file}" text)
  set(is_markdown FALSE)
  if(name MATCHES "\\.md$")
    set(is_markdown TRUE)
  endif()
  # Only files with a candidate are read line by line (for the line numbers).
  if(NOT text MATCHES "${history_re}" AND NOT text MATCHES "\\.md" AND
     NOT (is_markdown AND text MATCHES "${link_re}"))
    continue()
  endif()
  split_lines(lines "${text}")
  set(number 0)
  foreach(masked IN LISTS lines)
    math(EXPR number "${number} + 1")
    if(masked STREQUAL "")
      continue()
    endif()
    # Matches are taken from the masked line, so that no list item holds a bracket.
    unmask_line(line "${masked}")

    # 4. Development history.
    if(line MATCHES "${history_re}")
      string(REGEX REPLACE "^[^A-Za-z]" "" what "${CMAKE_MATCH_0}")
      problem("${file}" ${number} "development history ('${what}'); it belongs in git")
    endif()

    # 2. Relative Markdown links.
    if(is_markdown AND masked MATCHES "${link_re}")
      string(REGEX MATCHALL "${link_re}" links "${masked}")
      foreach(link IN LISTS links)
        string(SUBSTRING "${link}" 2 -1 target)
        unmask_line(target "${target}")
        if(target MATCHES "^[A-Za-z][A-Za-z0-9+.-]*:" OR target MATCHES "^#")
          continue()  # a URL or an anchor of this page
        endif()
        string(REGEX REPLACE "#.*$" "" path "${target}")
        resolves(ok "${dir}" "${path}")
        if(NOT ok)
          problem("${file}" ${number} "link to a missing file: ${target}")
        endif()
      endforeach()
    endif()

    # 3. Every named .md file.
    # The text of a Markdown link names its target, which rule 2 checks: only the target counts.
    set(named "${masked}")
    if(is_markdown)
      string(REGEX REPLACE "${lb_mark}[^${lb_mark}${rb_mark}]*${rb_mark}\\(" "(" named "${named}")
    endif()
    if(named MATCHES "${md_path_re}")
      string(REGEX MATCHALL "${md_path_re}" mentions "${named}")
      foreach(mention IN LISTS mentions)
        string(REGEX REPLACE "[^A-Za-z0-9_]$" "" mention "${mention}")
        if(mention MATCHES "^//")
          continue()  # the path of a URL
        endif()
        resolves(in_dir "${dir}" "${mention}")
        resolves(in_root "${ROOT}" "${mention}")
        if(NOT in_dir AND NOT in_root)
          problem("${file}" ${number} "names a missing document: ${mention}")
        endif()
      endforeach()
    endif()
  endforeach()
endforeach()

list(LENGTH text_files text_count)
list(LENGTH markdown_files markdown_count)
if(problems)
  message("${problems}")
  message(FATAL_ERROR "check_docs: the documents of ${ROOT} have the problems above")
endif()
message(STATUS "check_docs: ${markdown_count} Markdown files and ${text_count} text files "
               "checked; README.md has ${readme_count} lines")
