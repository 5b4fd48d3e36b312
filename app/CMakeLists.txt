# fsot_backend picks the CPU or CUDA optimizer for a scene; the executables and tests share it.
add_library(fsot_backend STATIC backend/backend.cpp)
target_link_libraries(fsot_backend PUBLIC fsot_core)
if(FSOT_HAVE_CUDA)
  target_link_libraries(fsot_backend PRIVATE fsot_gpu)
  target_compile_definitions(fsot_backend PRIVATE FSOT_HAVE_CUDA=1)
endif()

# fsot_egl: a headless OpenGL context (EGL), for the studio's offscreen mode and the interop
# tests; where EGL and OpenGL's headers are.
if(TARGET OpenGL::EGL AND TARGET OpenGL::OpenGL)
  add_library(fsot_egl STATIC egl/egl_context.cpp)
  target_include_directories(fsot_egl PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(fsot_egl PUBLIC OpenGL::OpenGL OpenGL::EGL)
endif()

# fsot_render draws stipples (cairo when found; otherwise drawing is refused with a message).
if(FSOT_HAVE_CAIRO)
  add_library(fsot_render STATIC render/stipple_drawing.cpp render/placement_drawing.cpp render/scene_drawing.cpp render/stipple_render.cpp)
  target_link_libraries(fsot_render PRIVATE PkgConfig::CAIRO)
else()
  add_library(fsot_render STATIC render/stipple_drawing.cpp render/placement_drawing.cpp render/scene_drawing.cpp render/stipple_render_none.cpp)
endif()
target_link_libraries(fsot_render PUBLIC fsot_core)

file(GLOB FSOT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(fsot ${FSOT_CLI_SOURCES})
target_link_libraries(fsot PRIVATE fsot_backend fsot_render CLI11::CLI11)
# `fsot bench` finds assets/scenes and tools/plot_bench.py here when not run from the source tree.
target_compile_definitions(fsot PRIVATE FSOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(FSOT_HAVE_STUDIO)
  add_subdirectory(studio)
endif()

# `fsot bench` and GPU analysis use the CUDA backend's own header.
if(FSOT_HAVE_CUDA)
  target_link_libraries(fsot PRIVATE fsot_gpu)
  target_compile_definitions(fsot PRIVATE FSOT_HAVE_CUDA=1)
endif()
