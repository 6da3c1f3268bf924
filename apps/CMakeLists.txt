# SPDX-License-Identifier: MIT
# Text files embedded as C++ strings (cmake/EmbedText.cmake): the default scenario
# (data/scenarios/paper_table1.yaml) and the viewer's script and style sheet.
function(collmap_embed_text input function header out_var)
  get_filename_component(name ${input} NAME)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded_${name}.cpp)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DFUNCTION=${function}
            -DHEADER=${header} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${input} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    COMMENT "Embedding ${name}")
  set(${out_var} ${output} PARENT_SCOPE)
endfunction()
collmap_embed_text(${PROJECT_SOURCE_DIR}/data/scenarios/paper_table1.yaml default_scenario_text
  cli/default_scenario.hpp COLLMAP_DEFAULT_SCENARIO_CPP)
collmap_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/src/viewer/view_page.js view_page_script
  viewer/page_assets.hpp COLLMAP_VIEW_SCRIPT_CPP)
collmap_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/src/viewer/view_page.css view_page_style
  viewer/page_assets.hpp COLLMAP_VIEW_STYLE_CPP)
collmap_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/src/viewer/fleet_page.js fleet_page_script
  viewer/page_assets.hpp COLLMAP_FLEET_SCRIPT_CPP)
collmap_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/src/viewer/fleet_page.css fleet_page_style
  viewer/page_assets.hpp COLLMAP_FLEET_STYLE_CPP)

add_library(collmap_cli STATIC
  src/cli/areas_command.cpp
  src/cli/cli.cpp
  src/cli/commands.cpp
  src/cli/compare_command.cpp
  src/cli/output_files.cpp
  src/cli/padding_option.cpp
  src/cli/plan_command.cpp
  src/cli/plot_command.cpp
  src/cli/progress.cpp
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
  src/viewer/fleet_page.cpp
  src/viewer/view_page.cpp
  ${COLLMAP_DEFAULT_SCENARIO_CPP}
  ${COLLMAP_VIEW_SCRIPT_CPP}
  ${COLLMAP_VIEW_STYLE_CPP}
  ${COLLMAP_FLEET_SCRIPT_CPP}
  ${COLLMAP_FLEET_STYLE_CPP}
)
target_include_directories(collmap_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Where `collmap generate warehouse --mix` finds the shipped meshes by default.
set_property(SOURCE src/cli/plan_command.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  COLLMAP_MESH_DIR="${PROJECT_SOURCE_DIR}/data/meshes")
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
