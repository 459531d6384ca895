# Native GoogleTest suite: every *.cpp here is one test source of a single executable, run through ctest.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB IKPLAY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ikplay_tests ${IKPLAY_TEST_SOURCES})
target_link_libraries(ikplay_tests PRIVATE ikplay_core ikplay_json GTest::gtest_main)
target_compile_definitions(ikplay_tests PRIVATE IKPLAY_ROBOTS_DIR="${CMAKE_SOURCE_DIR}/tests/data/robots"
                                               IKPLAY_BENCH_ROBOTS_DIR="${CMAKE_SOURCE_DIR}/bench/robots")
gtest_discover_tests(ikplay_tests DISCOVERY_TIMEOUT 60)
# The tests' own code is light (the numeric work is in the core, built -O3): -O1 and a precompiled header of the
# libraries every test file includes halve the suite's compile time (robustness_test.cpp: 35 s -> 16 s of CPU), in
# this build and the sanitizer build alike; the suite runs as fast (8-10 s).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(ikplay_tests PRIVATE -O1)
endif()
target_precompile_headers(ikplay_tests PRIVATE <gtest/gtest.h> <Eigen/Dense> <nlohmann/json.hpp> <glm/glm.hpp>)
