# SPDX-License-Identifier: MIT
# The documents as tests:
#  - collmap.docs: check_docs.cmake on the source tree (links, named documents, README length,
#    no development history);
#  - collmap.docs_selftest: check_docs.cmake passes a clean tree and reports a faulty one's faults;
#  - collmap.readme_example: the README's library example, built here from README.md (cmake
#    re-runs when README.md changes), must print the output README.md shows.
add_test(NAME collmap.docs
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.cmake)
add_test(NAME collmap.docs_selftest
  COMMAND ${CMAKE_COMMAND} -DCHECK_SCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/check_docs.cmake
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/docs_selftest
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_docs_selftest.cmake)
set_tests_properties(collmap.docs collmap.docs_selftest PROPERTIES LABELS docs TIMEOUT 120)

set(_collmap_readme ${PROJECT_SOURCE_DIR}/README.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_collmap_readme})
include(${CMAKE_CURRENT_SOURCE_DIR}/readme_example.cmake)
collmap_readme_example(${_collmap_readme} _collmap_readme)
set(_collmap_readme_exe "")
if(_collmap_readme_error)
  # No executable to build: the test reports the README's problem.
  message(WARNING "${_collmap_readme_error}")
else()
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp
    CONTENT "${_collmap_readme_code}" @ONLY)
  add_executable(collmap_readme_example ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp)
  target_link_libraries(collmap_readme_example PRIVATE collmap::collmap collmap_warnings)
  set(_collmap_readme_exe $<TARGET_FILE:collmap_readme_example>)
endif()
add_test(NAME collmap.readme_example
  COMMAND ${CMAKE_COMMAND} -DREADME=${_collmap_readme} "-DEXAMPLE=${_collmap_readme_exe}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_readme_example.cmake)
set_tests_properties(collmap.readme_example PROPERTIES LABELS docs TIMEOUT 120)
