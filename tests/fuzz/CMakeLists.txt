# SPDX-License-Identifier: MIT
# Fuzzing the three readers of user files (scenario YAML, mesh files through assimp, report and
# study JSON). The harness bodies (*_input.cpp) are built twice:
#  - in the test suite, as collmap_fuzz_replay_tests, which runs every seed of corpus/<harness>/
#    and every past finding of regressions/<harness>/ through them (so a fixed crash stays fixed
#    in the ordinary and the sanitizer builds);
#  - with COLLMAP_FUZZ (Clang), as libFuzzer executables collmap_<harness>_fuzzer, which
#    ./build.sh fuzz runs for a fixed time from the seed corpus.
set(COLLMAP_FUZZ_HARNESSES scenario mesh report)

if(COLLMAP_BUILD_TESTS)
  collmap_add_test_suite(collmap_fuzz_replay_tests
    SOURCES
      fuzz_replay_test.cpp
      scenario_input.cpp
      mesh_input.cpp
      report_input.cpp
    LIBS collmap::shapes collmap_cli)
  target_compile_definitions(collmap_fuzz_replay_tests PRIVATE
    COLLMAP_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

if(COLLMAP_FUZZ)
  find_package(nlohmann_json 3 REQUIRED)
  set(_collmap_fuzz_libs_scenario collmap::core)
  set(_collmap_fuzz_libs_mesh collmap::shapes)
  # Only the report reader of the command, not the whole collmap_cli (and CGAL with it).
  set(_collmap_fuzz_libs_report collmap::core nlohmann_json::nlohmann_json)
  set(_collmap_fuzz_extra_report ${PROJECT_SOURCE_DIR}/apps/src/report/report_reader.cpp)
  foreach(harness IN LISTS COLLMAP_FUZZ_HARNESSES)
    set(target collmap_${harness}_fuzzer)
    add_executable(${target} ${harness}_fuzzer.cpp ${harness}_input.cpp
      ${_collmap_fuzz_extra_${harness}})
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests
      ${PROJECT_SOURCE_DIR}/apps/src)
    target_link_libraries(${target} PRIVATE ${_collmap_fuzz_libs_${harness}} collmap_warnings)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
