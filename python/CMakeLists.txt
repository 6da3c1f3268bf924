# SPDX-License-Identifier: MIT
# The Python package `collmap`: the module collmap._collmap (pybind11) and collmap/__init__.py,
# laid out in the build folder as they are installed (build/python/collmap/), so that
# PYTHONPATH=build/python imports the built package.
find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation and no stripping (the static libraries are not built for
# LTO; a stripped module hides its own crash reports).
pybind11_add_module(collmap_python MODULE NO_EXTRAS collmap_module.cpp)
set_target_properties(collmap_python PROPERTIES
  OUTPUT_NAME _collmap
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/collmap)
target_link_libraries(collmap_python PRIVATE collmap_cli nlohmann_json::nlohmann_json
  collmap_warnings)

set(collmap_python_files collmap/__init__.py)
set(collmap_python_copies "")
foreach(file IN LISTS collmap_python_files)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${file}
            ${CMAKE_CURRENT_BINARY_DIR}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  list(APPEND collmap_python_copies ${CMAKE_CURRENT_BINARY_DIR}/${file})
endforeach()
add_custom_target(collmap_python_files ALL DEPENDS ${collmap_python_copies})
add_dependencies(collmap_python collmap_python_files)

# The install folder below the prefix: Debian's dist-packages (lib/python3/dist-packages) for a
# Debian interpreter, else the interpreter's platlib of the posix_prefix scheme
# (lib/python3.X/site-packages).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
    "import sysconfig; s = 'deb_system' if 'deb_system' in sysconfig.get_scheme_names() else 'posix_prefix'; print(sysconfig.get_path('platlib', s, vars={'base': '', 'platbase': ''}).lstrip('/'))"
  OUTPUT_VARIABLE collmap_python_site OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE collmap_python_site_rc)
if(NOT collmap_python_site_rc EQUAL 0 OR collmap_python_site STREQUAL "")
  set(collmap_python_site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(COLLMAP_PYTHON_INSTALL_DIR "${collmap_python_site}" CACHE STRING
  "Folder below the install prefix for the collmap Python package")
if(COLLMAP_INSTALL)
  install(TARGETS collmap_python LIBRARY DESTINATION ${COLLMAP_PYTHON_INSTALL_DIR}/collmap
    COMPONENT python)
  install(FILES ${collmap_python_files} DESTINATION ${COLLMAP_PYTHON_INSTALL_DIR}/collmap
    COMPONENT python)
endif()

# The tests: pytest on each file of python/tests, with the built package first on the path, the
# built command (the tests compare against its output) and the data folder.
if(COLLMAP_BUILD_TESTS)
  foreach(name model report errors plan study readme)
    add_test(NAME collmap.python.${name}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${name}.py)
    set_tests_properties(collmap.python.${name} PROPERTIES
      ENVIRONMENT
        "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;COLLMAP_EXECUTABLE=$<TARGET_FILE:collmap>;COLLMAP_DATA_DIR=${PROJECT_SOURCE_DIR}/data"
      LABELS python TIMEOUT 900)
  endforeach()
  if(COLLMAP_INSTALL)
    add_test(NAME collmap.python.install
      COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test -DPYTHON=${Python3_EXECUTABLE}
        -DSITE=${COLLMAP_PYTHON_INSTALL_DIR}
        -DSCENARIO=${PROJECT_SOURCE_DIR}/data/scenarios/paper_table1.yaml
        -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
    set_tests_properties(collmap.python.install PROPERTIES LABELS "python;install" TIMEOUT 300)
  endif()
endif()
