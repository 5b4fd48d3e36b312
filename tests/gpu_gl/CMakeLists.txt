# fsot_gl_interop_tests: CUDA-OpenGL interop in a headless EGL context (no window or X server).
# On the GPU machine it checks the device path bit for bit and times it (--bench); elsewhere it
# checks that a GL context off the CUDA device is refused cleanly (the studio's fallback).
add_executable(fsot_gl_interop_tests main.cpp test_gl_interop.cpp interop_bench.cpp)
# Its own main (main.cpp, for --bench): Catch2::Catch2 without a main in either version.
target_link_libraries(fsot_gl_interop_tests PRIVATE fsot_gpu_gl fsot_backend fsot_egl Catch2::Catch2)
if(Catch2_VERSION VERSION_GREATER_EQUAL 3)
  target_compile_definitions(fsot_gl_interop_tests PRIVATE FSOT_CATCH3=1)
endif()
catch_discover_tests(fsot_gl_interop_tests PROPERTIES SKIP_REGULAR_EXPRESSION "${FSOT_GPU_SKIP_LINE}")
