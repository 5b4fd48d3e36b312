# fsot-studio. The library holds everything but main() so that tests can drive the pieces
# (scene document, workers) directly.
file(GLOB FSOT_STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FSOT_STUDIO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
if(NOT TARGET fsot_egl)
  list(REMOVE_ITEM FSOT_STUDIO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/egl_offscreen_window.cpp)
endif()
add_library(fsot_studio STATIC ${FSOT_STUDIO_SOURCES})
target_link_libraries(fsot_studio PUBLIC fsot_ui fsot_backend fsot_render glfw CLI11::CLI11 Threads::Threads)
# The example scenes the Presets menu lists.
target_compile_definitions(fsot_studio PRIVATE FSOT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# --offscreen: an EGL framebuffer instead of a window.
if(TARGET fsot_egl)
  target_link_libraries(fsot_studio PUBLIC fsot_egl)
  target_compile_definitions(fsot_studio PRIVATE FSOT_HAVE_EGL=1)
endif()

# With the CUDA backend and OpenGL's headers, points are drawn through CUDA-OpenGL interop.
if(TARGET fsot_gpu_gl)
  target_link_libraries(fsot_studio PUBLIC fsot_gpu_gl)
  target_compile_definitions(fsot_studio PRIVATE FSOT_HAVE_CUDA=1 FSOT_HAVE_CUDA_GL=1)
elseif(FSOT_HAVE_CUDA)
  target_link_libraries(fsot_studio PUBLIC fsot_gpu)
  target_compile_definitions(fsot_studio PRIVATE FSOT_HAVE_CUDA=1)
endif()

add_executable(fsot-studio main.cpp)
target_link_libraries(fsot-studio PRIVATE fsot_studio)

