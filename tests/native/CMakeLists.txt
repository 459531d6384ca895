# Native GoogleTest suite: every *.cpp here is one test source of a single executable, run through ctest.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB IKPLAY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ikplay_tests ${IKPLAY_TEST_SOURCES})
target_link_libraries(ikplay_tests PRIVATE ikplay_core ikplay_json GTest::gtest_main)
target_compile_definitions(ikplay_tests PRIVATE IKPLAY_ROBOTS_DIR="${CMAKE_SOURCE_DIR}/tests/data/robots"
                                               IKPLAY_BENCH_ROBOTS_DIR="${CMAKE_SOURCE_DIR}/bench/robots")
gtest_discover_tests(ikplay_tests DISCOVERY_TIMEOUT 60)
