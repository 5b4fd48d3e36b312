cmake_minimum_required(VERSION 3.20)
project(fsot_studio LANGUAGES C CXX VERSION 0.1.0)

# Each optional part is AUTO by default: built when its dependencies are found.
set(FSOT_WITH_CUDA AUTO CACHE STRING "Build the CUDA backend (AUTO, ON, OFF)")
set(FSOT_WITH_APP  AUTO CACHE STRING "Build the fsot-studio GUI (AUTO, ON, OFF)")
set(FSOT_WITH_OIIO AUTO CACHE STRING "Read images with OpenImageIO (AUTO, ON, OFF)")
option(FSOT_BUILD_TESTS "Build the Catch2 tests" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 QUIET CONFIG)
if(NOT CLI11_FOUND)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()

# --- OpenImageIO ---------------------------------------------------------------
set(FSOT_HAVE_OIIO OFF)
if(NOT FSOT_WITH_OIIO STREQUAL "OFF")
  # pkg-config rather than OpenImageIO's CMake config: Debian 12's config fails unless the
  # openimageio-tools and python3-imath packages are installed too.
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(OIIO QUIET IMPORTED_TARGET OpenImageIO)
  endif()
  if(OIIO_FOUND)
    set(FSOT_HAVE_OIIO ON)
  elseif(FSOT_WITH_OIIO STREQUAL "ON")
    message(FATAL_ERROR "FSOT_WITH_OIIO=ON but OpenImageIO was not found")
  else()
    message(STATUS "OpenImageIO not found: only PGM/PPM/PFM images can be read")
  endif()
endif()

# --- CUDA ------------------------------------------------------------------------
# Default architectures: every card the device check accepts (compute capability 7.0 and up,
# gpu/cuda_device.cu). Machine code for each major version the compiler can build, and for 8.6
# (a card runs the code of an older minor version of its own major one: 8.0 code on an A30,
# 8.6 on 8.7 and 8.9, 10.0 on 10.3, 12.0 on 12.1), and PTX of the newest, which the driver
# compiles for later cards. CUDA 13 builds no 7.0 (Volta) code: its device check finds no image
# there and `backend auto` runs on the CPU. -DCMAKE_CUDA_ARCHITECTURES=90
# (or native) builds for one card only, several times faster.
function(fsot_default_cuda_architectures out)
  execute_process(COMMAND ${CMAKE_CUDA_COMPILER} --list-gpu-code OUTPUT_VARIABLE codes ERROR_QUIET)
  set(archs "")
  set(newest "")
  foreach(a 70 75 80 86 90 100 110 120)
    if(codes MATCHES "sm_${a}[^0-9]")
      list(APPEND archs ${a}-real)
      set(newest ${a})
    endif()
  endforeach()
  if(newest STREQUAL "")
    set(${out} 90 PARENT_SCOPE)  # a compiler that cannot list its targets
    return()
  endif()
  list(APPEND archs ${newest}-virtual)
  set(${out} "${archs}" PARENT_SCOPE)
endfunction()
set(FSOT_HAVE_CUDA OFF)
if(NOT FSOT_WITH_CUDA STREQUAL "OFF")
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      fsot_default_cuda_architectures(CMAKE_CUDA_ARCHITECTURES)
    endif()
    enable_language(CUDA)
    set(CMAKE_CUDA_STANDARD 17)
    set(FSOT_HAVE_CUDA ON)
  elseif(FSOT_WITH_CUDA STREQUAL "ON")
    message(FATAL_ERROR "FSOT_WITH_CUDA=ON but no CUDA compiler was found")
  else()
    message(STATUS "No CUDA compiler: CPU backend only")
  endif()
endif()

# --- OpenGL: the studio, CUDA-OpenGL interop (gpu/), headless EGL contexts (app/) ----------
find_package(OpenGL QUIET OPTIONAL_COMPONENTS EGL)

# --- GUI -----------------------------------------------------------------------------
set(FSOT_HAVE_APP OFF)
if(NOT FSOT_WITH_APP STREQUAL "OFF")
  find_package(PkgConfig QUIET)
  find_package(glfw3 3.3 QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui stb)
  endif()
  if(glfw3_FOUND AND IMGUI_FOUND AND OpenGL_FOUND)
    set(FSOT_HAVE_APP ON)
  elseif(FSOT_WITH_APP STREQUAL "ON")
    message(FATAL_ERROR "FSOT_WITH_APP=ON but GLFW, OpenGL or ImGui (with stb) was not found")
  else()
    message(STATUS "GLFW/ImGui not found: building without fsot-studio")
  endif()
endif()

message(STATUS "fsot: CUDA=${FSOT_HAVE_CUDA} app=${FSOT_HAVE_APP} OpenImageIO=${FSOT_HAVE_OIIO}")

add_subdirectory(core)
if(FSOT_HAVE_CUDA AND EXISTS ${PROJECT_SOURCE_DIR}/gpu/CMakeLists.txt)
  add_subdirectory(gpu)
else()
  set(FSOT_HAVE_CUDA OFF)
endif()
if(FSOT_HAVE_APP AND EXISTS ${PROJECT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
else()
  set(FSOT_HAVE_APP OFF)
endif()
add_subdirectory(app)

if(FSOT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
