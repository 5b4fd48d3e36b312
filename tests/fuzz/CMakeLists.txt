# libFuzzer targets (issue 9), built with FSOT_BUILD_FUZZERS=ON by Clang, which then compiles the
# whole build with AddressSanitizer and UBSan (top-level CMakeLists.txt). tools/fuzz builds and
# runs them; corpus/ holds the committed seed inputs; what they found lives on as Catch2 tests
# (tests/test_fuzz_regressions.cpp).
foreach(target fuzz_scene fuzz_points fuzz_image)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE fsot_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
