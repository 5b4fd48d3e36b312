# libFuzzer targets, built with FSOT_BUILD_FUZZERS=ON by Clang, which then compiles the
# whole build with AddressSanitizer and UBSan (top-level CMakeLists.txt). tools/fuzz builds and
# runs them; corpus/ holds the committed seed inputs; an input that fails one belongs in a
# Catch2 test of the reader it broke (tests/test_*_file_errors.cpp).
foreach(target fuzz_scene fuzz_points fuzz_image)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE fsot_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
