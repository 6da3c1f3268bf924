# SPDX-License-Identifier: MIT
# The embedded default scenario: data/scenarios/paper_table1.yaml as a C++ string.
set(COLLMAP_DEFAULT_SCENARIO ${PROJECT_SOURCE_DIR}/data/scenarios/paper_table1.yaml)
set(COLLMAP_DEFAULT_SCENARIO_CPP ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cpp)
add_custom_command(
  OUTPUT ${COLLMAP_DEFAULT_SCENARIO_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${COLLMAP_DEFAULT_SCENARIO} -DOUTPUT=${COLLMAP_DEFAULT_SCENARIO_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${COLLMAP_DEFAULT_SCENARIO} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the default scenario")

add_library(collmap_cli STATIC
  src/cli/areas_command.cpp
  src/cli/cli.cpp
  src/cli/commands.cpp
  src/cli/compare_command.cpp
  src/cli/output_files.cpp
  src/cli/plan_command.cpp
  src/cli/plot_command.cpp
  src/figures/areas_figure.cpp
  src/figures/figure_kit.cpp
  src/figures/map_figure.cpp
  src/figures/paths_figure.cpp
  src/figures/study_figure.cpp
  src/figures/svg_writer.cpp
  src/report/report_json.cpp
  src/report/report_reader.cpp
  src/report/summary.cpp
  src/studies/compare_scenarios.cpp
  src/studies/compare_study.cpp
  src/studies/warehouse_generator.cpp
  src/viewer/view_page.cpp
  ${COLLMAP_DEFAULT_SCENARIO_CPP}
)
target_include_directories(collmap_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(collmap_cli PUBLIC collmap::collmap
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads collmap_warnings)

add_executable(collmap src/main.cpp)
target_link_libraries(collmap PRIVATE collmap_cli collmap_warnings)

if(COLLMAP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(collmap_bench bench/collmap_bench.cpp)
  target_link_libraries(collmap_bench PRIVATE collmap_cli benchmark::benchmark collmap_warnings)
  target_compile_definitions(collmap_bench PRIVATE COLLMAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()
