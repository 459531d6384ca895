# The WebAssembly module: the core plus its bindings (plain `extern "C"` exports, no embind), emitted as an ES module
# and its .wasm into wasm_bindings/dist/, where the package's JS face loads it.
# Emscripten's link step runs acorn from Debian's node modules, which the system Node does not search by itself. Its
# PATH is the system's alone: under `npm test` or `npm start` node_modules/.bin comes first, and there the binaryen npm
# package's tools (wasm-opt, wasm-metadce: version 132, a devDependency for the step below) took the place of Debian's
# 108 in Emscripten's own passes: the glue then expected unminified import and export names from a module that had
# minified ones ("Import #0 module="a" function="F" error: function import requires a callable").
set(CMAKE_CXX_LINKER_LAUNCHER ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs PATH=/usr/bin:/bin)

set(IKPLAY_WASM_OUTPUT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/dist CACHE PATH "Where the module is written (the package loads it from dist/)")
file(GLOB IKPLAY_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ikplay_wasm ${IKPLAY_BINDING_SOURCES})
target_link_libraries(ikplay_wasm PRIVATE ikplay_core ikplay_json)
# Link-time optimisation across the core and the bindings (calls between files inlined, e.g. the solvers' into forward
# kinematics and the Jacobian): lm's median solve in Node 0-20 % faster on the 1,000-target sets (chain40 most), the
# same size.
target_compile_options(ikplay_core PRIVATE -flto)
target_compile_options(ikplay_wasm PRIVATE -flto)
target_link_options(ikplay_wasm PRIVATE -flto)
# The bindings convert and copy once per call: optimised for size like the core's readers (CMakeLists.txt).
# It runs no Eigen product or decomposition of its own (the Jacobian panel's figures are the core's jacobianView):
# under LTO its -Oz copies of those kernels would replace the solvers' (pinv 2 x, dls 1.6 x slower when the figures
# were computed here).
set_property(SOURCE call_error_bindings.cpp scene_bindings.cpp solver_bindings.cpp APPEND PROPERTY COMPILE_OPTIONS -Oz)
set_target_properties(ikplay_wasm PROPERTIES
  OUTPUT_NAME ikplay_core SUFFIX ".mjs"
  RUNTIME_OUTPUT_DIRECTORY ${IKPLAY_WASM_OUTPUT_DIR})
target_link_options(ikplay_wasm PRIVATE
  # WebAssembly exceptions (CMakeLists.txt says why): the bindings catch every C++ exception at the boundary.
  -fwasm-exceptions
  # JSON numbers are read by the JavaScript engine, not musl's float128 strtod (number_reading.cpp says why).
  -Wl,--wrap=strtod
  # No embind (--bind): its runtime (about 6.5 kB gzip of wasm) and its JS in the glue (about 7 kB gzip) cost more
  # than the exports it made, which boundary.mjs now calls directly with numbers and heap addresses. JS writes texts
  # into memory it mallocs and frees.
  -sEXPORTED_FUNCTIONS=_malloc,_free
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createIkplayCore
  # Node gets the .wasm bytes from node.mjs; the glue's own Node paths break under ES modules in 3.1.6.
  -sENVIRONMENT=web,worker
  -sALLOW_MEMORY_GROWTH=1
  -sNODEJS_CATCH_EXIT=0 -sNODEJS_CATCH_REJECTION=0
  -sFILESYSTEM=0
  # No eval or new Function in the glue, so the page runs under a CSP without 'unsafe-eval' (README, "Security
  # headers"): the glue without embind makes none, and this keeps a later option from bringing one back.
  -sDYNAMIC_EXECUTION=0
  # The function names stay in the .wasm for the reordering below, which strips them.
  --profiling-funcs)

# Emscripten's glue without Closure (it needs Java) keeps its local names: esbuild (a devDependency) minifies it, 15
# kB of gzip to 12. It renames only locals, so the module's exports stay as they are.
find_program(IKPLAY_ESBUILD esbuild PATHS ${CMAKE_SOURCE_DIR}/node_modules/.bin NO_DEFAULT_PATH)
if(NOT IKPLAY_ESBUILD)
  message(FATAL_ERROR "esbuild not found in ${CMAKE_SOURCE_DIR}/node_modules/.bin: run npm ci (npm run setup) first")
endif()
add_custom_command(TARGET ikplay_wasm POST_BUILD
  COMMAND ${IKPLAY_ESBUILD} $<TARGET_FILE:ikplay_wasm> --minify --format=esm --log-level=warning --allow-overwrite
          --outfile=$<TARGET_FILE:ikplay_wasm>
  VERBATIM)

# The order of the functions in the code section decides how well gzip compresses it: Emscripten's metadce pass
# (binaryen 108) leaves them in an order of its own; sorted by name (so the instantiations of one template and the
# methods of one class sit together, within gzip's 32 kB window) the module gzips 6.6 kB smaller (201.5 to 194.9 kB on
# 560f12d's source; binaryen's -O2 or -O3 after the sort took off only 0.2 to 0.5 kB more, so none runs): each
# function's code is what Emscripten emitted, only its place and the indices that call it change, so the speed is the
# same. binaryen (a devDependency) is the npm build of wasm-opt; --strip-debug then drops the names that
# --profiling-funcs kept. The features are the ones Emscripten passes its own wasm-opt.
find_program(IKPLAY_WASM_OPT wasm-opt PATHS ${CMAKE_SOURCE_DIR}/node_modules/.bin NO_DEFAULT_PATH)
if(NOT IKPLAY_WASM_OPT)
  message(FATAL_ERROR "wasm-opt (binaryen) not found in ${CMAKE_SOURCE_DIR}/node_modules/.bin: run npm ci (npm run setup) first")
endif()
add_custom_command(TARGET ikplay_wasm POST_BUILD
  COMMAND ${IKPLAY_WASM_OPT} --mvp-features --enable-exception-handling --reorder-functions-by-name --strip-debug
          ${IKPLAY_WASM_OUTPUT_DIR}/ikplay_core.wasm -o ${IKPLAY_WASM_OUTPUT_DIR}/ikplay_core.wasm
  VERBATIM)
