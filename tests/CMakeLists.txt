# Catch2 2.x (Debian 12) or 3.x (the GPU machine): tests include tests/catch.h, which hides
# the difference.
find_package(Catch2 REQUIRED)
include(CTest)
include(Catch)

file(GLOB FSOT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(fsot_tests ${FSOT_TEST_SOURCES})
target_link_libraries(fsot_tests PRIVATE fsot_backend fsot_render)
if(Catch2_VERSION VERSION_GREATER_EQUAL 3)
  target_link_libraries(fsot_tests PRIVATE Catch2::Catch2WithMain)
  target_compile_definitions(fsot_tests PRIVATE FSOT_CATCH3=1)
else()
  target_sources(fsot_tests PRIVATE catch_main.cpp)
  target_link_libraries(fsot_tests PRIVATE Catch2::Catch2)
endif()
target_compile_definitions(fsot_tests PRIVATE
  FSOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FSOT_CLI="$<TARGET_FILE:fsot>")
if(FSOT_HAVE_OIIO)
  target_compile_definitions(fsot_tests PRIVATE FSOT_HAVE_OIIO=1)
endif()
add_dependencies(fsot_tests fsot)
# A GPU test that finds no device prints "GPU test skipped: ..." (tests/gpu_test_support.h):
# CTest reports it skipped, not passed (Catch2 2 has no skip of its own).
set(FSOT_GPU_SKIP_LINE "GPU test skipped: ")
catch_discover_tests(fsot_tests PROPERTIES SKIP_REGULAR_EXPRESSION "${FSOT_GPU_SKIP_LINE}")

if(FSOT_HAVE_STUDIO)
  add_subdirectory(gui)
endif()

# GPU tests (tests/test_gpu_*.cpp) use the CUDA backend's own header where the build has it; they
# skip with a message at run time where no device is present.
if(FSOT_HAVE_CUDA)
  target_link_libraries(fsot_tests PRIVATE fsot_gpu)
  target_compile_definitions(fsot_tests PRIVATE FSOT_HAVE_CUDA=1)
endif()

# CUDA-OpenGL interop, where the build has it and EGL is there for a headless context.
if(TARGET fsot_gpu_gl AND TARGET fsot_egl)
  add_subdirectory(gpu_gl)
endif()

# Every source as .clang-format writes it (skipped, saying so, without Debian 12's clang-format).
add_test(NAME "format: clang-format" COMMAND ${PROJECT_SOURCE_DIR}/tools/check-format)
set_tests_properties("format: clang-format" PROPERTIES SKIP_RETURN_CODE 77)
