# fsot_ui: the studio's ImGui panels and widgets and its OpenGL drawing. It knows the scene
# model (core/) but neither GLFW nor the worker threads: panels read plain data and push
# commands that the app carries out (ui/commands.h).
file(GLOB FSOT_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB FSOT_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
                                              ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(FSOT_SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
string(REPLACE ";" "|" FSOT_SHADER_LIST "${FSOT_SHADER_FILES}")
add_custom_command(
  OUTPUT ${FSOT_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${FSOT_SHADER_CPP} -DINPUTS=${FSOT_SHADER_LIST}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${FSOT_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

add_library(fsot_ui STATIC ${FSOT_UI_SOURCES} ${FSOT_SHADER_CPP})
target_link_libraries(fsot_ui PUBLIC fsot_core PkgConfig::IMGUI OpenGL::GL)
