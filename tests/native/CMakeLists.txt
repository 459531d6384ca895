# Native GoogleTest suite: every *.cpp here is one test source of a single executable, run through ctest.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB IKPLAY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The selection that the sanitized tier of `npm test` runs (scripts/sanitize.sh tests): the files whose code paths are
# where ASan and UBSan find something, i.e. untrusted input and memory that changes hands. The readers and every bad
# input (json_reader, scene, goals_json: nesting caps, numbers beyond a double or an int, field-path errors thrown
# while a half-built model is owned), refusals that must change nothing (reliability_limits), mutated documents and
# solver stress (robustness), builders and multi-DOF joints (model), index maps of coupled joints (mimic_joint), and
# the solvers' loops and buffers on small models (solvers, sweep_solvers, batch_solve). The other files check numbers
# against oracles on valid inputs (forward kinematics, Jacobians, decompositions, workspace, reference robots) through
# the same core code; they run natively in every `npm test`, and under the sanitizers with the whole suite on demand
# (`npm run sanitize`, scripts/sanitize.sh tests all).
set(IKPLAY_SANITIZED_SELECTION
    json_reader_test.cpp scene_test.cpp goals_json_test.cpp reliability_limits_test.cpp robustness_test.cpp
    model_test.cpp mimic_joint_test.cpp solvers_test.cpp sweep_solvers_test.cpp batch_solve_test.cpp)
list(TRANSFORM IKPLAY_SANITIZED_SELECTION PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(IKPLAY_TEST_REST ${IKPLAY_TEST_SOURCES})
list(REMOVE_ITEM IKPLAY_TEST_REST ${IKPLAY_SANITIZED_SELECTION})

# The selection's objects are compiled once and linked into both executables (the suite and the selection).
add_library(ikplay_tests_selected OBJECT ${IKPLAY_SANITIZED_SELECTION})
add_executable(ikplay_tests ${IKPLAY_TEST_REST})
add_executable(ikplay_tests_selection EXCLUDE_FROM_ALL $<TARGET_OBJECTS:ikplay_tests_selected>)
foreach(target ikplay_tests_selected ikplay_tests ikplay_tests_selection)
  target_link_libraries(${target} PRIVATE ikplay_core ikplay_json GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE IKPLAY_ROBOTS_DIR="${CMAKE_SOURCE_DIR}/tests/data/robots"
                                               IKPLAY_BENCH_ROBOTS_DIR="${CMAKE_SOURCE_DIR}/bench/robots")
  # The tests' own code is light (the numeric work is in the core, built -O3): -O1 and a precompiled header of the
  # libraries every test file includes halve the suite's compile time (robustness_test.cpp: 35 s -> 16 s of CPU), in
  # this build and the sanitizer build alike; the suite runs as fast (8-10 s).
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${target} PRIVATE -O1)
  endif()
endforeach()
target_link_libraries(ikplay_tests PRIVATE ikplay_tests_selected)
target_precompile_headers(ikplay_tests_selected PRIVATE <gtest/gtest.h> <Eigen/Dense> <nlohmann/json.hpp>
                          <glm/glm.hpp>)
target_precompile_headers(ikplay_tests REUSE_FROM ikplay_tests_selected)
gtest_discover_tests(ikplay_tests DISCOVERY_TIMEOUT 60)
