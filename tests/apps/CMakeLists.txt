# SPDX-License-Identifier: MIT
# tinyxml2 (Debian's libtinyxml2-dev) parses the SVG figures in plot_test only.
find_package(tinyxml2 REQUIRED)

collmap_add_test_suite(collmap_apps_tests
  SOURCES
    cli_test.cpp
    limits_test.cpp
    padding_command_test.cpp
    plan_command_test.cpp
    fleet_test.cpp
    compare_test.cpp
    report_schema_test.cpp
    json_schema_check_test.cpp
    plot_test.cpp
    view_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/json_schema_check.cpp
  LIBS collmap_cli nlohmann_json::nlohmann_json tinyxml2::tinyxml2)
# view_test writes its screenshot of the viewer here.
target_compile_definitions(collmap_apps_tests PRIVATE
  COLLMAP_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
