# The fuzzing tier (scripts/fuzz.sh): libFuzzer over the readers and solve, built with clang in the sanitizer build
# (scripts/sanitize.sh configures it), where the core carries ASan, UBSan and coverage instrumentation.
add_executable(ikplay_fuzz fuzz_inputs.cpp)
target_link_libraries(ikplay_fuzz PRIVATE ikplay_core ikplay_json)
target_compile_options(ikplay_fuzz PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(ikplay_fuzz PRIVATE -fsanitize=fuzzer)
