# SPDX-License-Identifier: MIT
collmap_add_test_suite(collmap_apps_tests
  SOURCES
    cli_test.cpp
    report_schema_test.cpp
    json_schema_check_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/json_schema_check.cpp
  LIBS collmap_cli nlohmann_json::nlohmann_json)
