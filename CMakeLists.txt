# One build for both targets: natively (g++) the core, its tests and the KDL benchmark peer; under emcmake the
# WebAssembly module that the npm package ships.
cmake_minimum_required(VERSION 3.21)
project(ikplay LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Header-only dependencies. Under Emscripten /usr/include must never reach em++ (it shadows the wasm libc), so each
# library is exposed through a folder in the build tree that holds only a symlink to it.
function(ikplay_header_library target link_name link_target)
  set(dir ${CMAKE_BINARY_DIR}/deps/${target})
  file(MAKE_DIRECTORY ${dir})
  file(CREATE_LINK ${link_target} ${dir}/${link_name} SYMBOLIC)
  add_library(${target} INTERFACE)
  target_include_directories(${target} SYSTEM INTERFACE ${dir})
endfunction()
ikplay_header_library(ikplay_glm glm /usr/include/glm)
ikplay_header_library(ikplay_eigen Eigen /usr/include/eigen3/Eigen)
ikplay_header_library(ikplay_json nlohmann /usr/include/nlohmann)
target_compile_definitions(ikplay_glm INTERFACE GLM_ENABLE_EXPERIMENTAL)

file(GLOB_RECURSE IKPLAY_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cpp/*.cpp)
add_library(ikplay_core STATIC ${IKPLAY_CORE_SOURCES})
target_include_directories(ikplay_core PUBLIC ${CMAKE_SOURCE_DIR}/cpp)
target_link_libraries(ikplay_core PUBLIC ikplay_glm ikplay_eigen PRIVATE ikplay_json)
target_compile_options(ikplay_core PRIVATE -Wall -Wextra -Wpedantic)
if(EMSCRIPTEN)
  # C++ exceptions as WebAssembly's own (the exception-handling proposal: Node 17+, Chromium 95+, Firefox 100+, Safari
  # 15.2+; in 3.1.6's cache its runtime is libc++abi-except.a, the emulation's is libc++abi.a). A throw costs nothing
  # until it happens, so every file is built with it and a throw runs the destructors of every frame it leaves.
  # Emscripten's JS emulation (-fexceptions) routed every call that may unwind through a JS trampoline: confined to
  # the readers, it made a 10,000-link scene's load take 700 ms a thousand links in Node and a throw through the
  # numeric code skip its destructors (3.4 MB stayed allocated after a heap filled to failure). PUBLIC: the bindings
  # are built with it too.
  target_compile_options(ikplay_core PUBLIC -fwasm-exceptions)
  # No WebAssembly SIMD: measured at 2a56ade (Node 20, n = 200, two runs of 5 interleaved rounds in one process, load
  # 4-5), it does not pay for its bytes. -msimd128 (LLVM's autovectorisation only) left the medians within noise (ur5
  # lm 16.3 -> 15.9 us, iiwa14 pinv 43.4 -> 47.4) at +14 kB gzip (191.7 -> 205.6 kB). -msimd128 -msse2 (Eigen's SSE2
  # packets through Emscripten's SSE-to-SIMD headers) moved the lm and pinv medians -6 % to +9 % (iiwa14 lm +21 % in
  # one run, -3 % in the other) at +27 kB (218.5 kB), and Eigen 3.4.0 builds it only with two workarounds: an empty
  # <mmintrin.h> (Emscripten has no MMX header) and a faked __GNUC_MINOR__ (clang says GCC 4.2, so Eigen takes its
  # pre-GCC-6.3 inline x86 asm for pmin and pmax). Chromium 156 showed no clearer difference within its noise.
  # The package's size (README, "Package size"): the code that reads, checks, builds and describes (run once per
  # document, scene or call) is optimised for size; the numeric code that runs per iteration (forward kinematics and
  # the joint registry's motions, Jacobians, the solvers' steps, Eigen's decompositions) keeps -O3. Under LTO one copy
  # of each shared template survives, with the attributes of the file it came from, so no file here runs Eigen's
  # products or decompositions (task_space, reach_evidence and manipulability_ellipsoid do, and stay at -O3): their
  # kernels would otherwise be the size-optimised copies.
  set_property(SOURCE
    cpp/ikplay/scene.cpp cpp/ikplay/json_reader.cpp cpp/ikplay/goals_json.cpp cpp/ikplay/benchmark_set.cpp
    cpp/ikplay/model.cpp cpp/ikplay/dh.cpp cpp/ikplay/pose.cpp cpp/ikplay/workspace.cpp cpp/ikplay/arc_transforms.cpp
    cpp/ikplay/chain_analysis.cpp cpp/ikplay/depth_first_traversal.cpp cpp/ikplay/two_link_solution_count.cpp
    cpp/ikplay/solvers/solver_methods.cpp cpp/ikplay/solvers/solver_parameters.cpp
    cpp/ikplay/solvers/solver_problem.cpp cpp/ikplay/solvers/batch_solve.cpp
    APPEND PROPERTY COMPILE_OPTIONS -Oz)
endif()

if(EMSCRIPTEN)
  add_subdirectory(wasm_bindings)
else()
  enable_testing()
  add_subdirectory(tests/native)
  add_subdirectory(bench)
  # The sanitizer build (scripts/sanitize.sh: clang with ASan and UBSan) adds the fuzz target, and libFuzzer's
  # coverage instrumentation to the core and the fuzz target only: the fuzzer never links the test files, which need
  # no coverage counters (they compile a few per cent faster and run without them).
  option(IKPLAY_FUZZ "Build the libFuzzer target tests/fuzz" OFF)
  if(IKPLAY_FUZZ)
    target_compile_options(ikplay_core PRIVATE -fsanitize=fuzzer-no-link)
    add_subdirectory(tests/fuzz)
  endif()
endif()
