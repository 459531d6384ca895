# Native benchmark: our solvers beside Orocos KDL's ChainIkSolverPos_LMA and ChainIkSolverPos_NR_JL on the same
# target sets, and the writer of those sets for `ikplay bench`.
find_package(orocos_kdl QUIET)
if(NOT orocos_kdl_FOUND)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(orocos_kdl REQUIRED IMPORTED_TARGET orocos-kdl)
  set(orocos_kdl_LIBRARIES PkgConfig::orocos_kdl)
endif()
add_executable(ikplay_bench native_bench.cpp)
target_include_directories(ikplay_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(ikplay_bench PRIVATE ikplay_core ikplay_json ${orocos_kdl_LIBRARIES})
target_compile_definitions(ikplay_bench PRIVATE IKPLAY_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
