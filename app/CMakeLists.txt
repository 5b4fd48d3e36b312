# fsot_backend picks the CPU or CUDA optimizer for a scene; the executables and tests share it.
add_library(fsot_backend STATIC backend.cpp)
target_link_libraries(fsot_backend PUBLIC fsot_core)
if(FSOT_HAVE_CUDA)
  target_link_libraries(fsot_backend PRIVATE fsot_gpu)
  target_compile_definitions(fsot_backend PRIVATE FSOT_HAVE_CUDA=1)
endif()

file(GLOB FSOT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(fsot ${FSOT_CLI_SOURCES})
target_link_libraries(fsot PRIVATE fsot_backend CLI11::CLI11)

if(FSOT_HAVE_APP)
  add_subdirectory(studio)
endif()

# `fsot bench-gpu` and GPU analysis use the CUDA backend's own header.
if(FSOT_HAVE_CUDA)
  target_link_libraries(fsot PRIVATE fsot_gpu)
  target_compile_definitions(fsot PRIVATE FSOT_HAVE_CUDA=1)
endif()
