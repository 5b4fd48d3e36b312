cmake_minimum_required(VERSION 3.20)
project(fsot_studio LANGUAGES C CXX VERSION 0.1.0)

# Each optional part is AUTO by default: built when its dependencies are found.
set(FSOT_WITH_CUDA AUTO CACHE STRING "Build the CUDA backend (AUTO, ON, OFF)")
set(FSOT_WITH_STUDIO AUTO CACHE STRING "Build the fsot-studio GUI (AUTO, ON, OFF)")
# The option's former name, read once into FSOT_WITH_STUDIO (the CLI in app/ is always built);
# its default (AUTO, in the caches of older build folders) is dropped without a word.
if(DEFINED FSOT_WITH_APP)
  if(NOT FSOT_WITH_APP STREQUAL "AUTO")
    message(DEPRECATION "FSOT_WITH_APP is deprecated: use FSOT_WITH_STUDIO")
    set(FSOT_WITH_STUDIO "${FSOT_WITH_APP}" CACHE STRING "Build the fsot-studio GUI (AUTO, ON, OFF)" FORCE)
  endif()
  unset(FSOT_WITH_APP CACHE)
endif()
set(FSOT_WITH_OIIO AUTO CACHE STRING "Read images with OpenImageIO (AUTO, ON, OFF)")
set(FSOT_WITH_CAIRO AUTO CACHE STRING "Draw stipples as PNG, SVG and PDF with cairo (AUTO, ON, OFF)")
option(FSOT_BUILD_TESTS "Build the Catch2 tests" ON)
# libFuzzer targets (tests/fuzz, tools/fuzz): Clang only; everything is then built with
# AddressSanitizer and UBSan, so configure a build folder of its own for them.
option(FSOT_BUILD_FUZZERS "Build the libFuzzer targets with ASan and UBSan (Clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Warnings on every target (a clean build has none); the CUDA host code gets them through nvcc.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options("$<$<COMPILE_LANGUAGE:C,CXX>:-Wall;-Wextra>"
                      "$<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-Wall,-Wextra>")
endif()

if(FSOT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FSOT_BUILD_FUZZERS=ON needs Clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Sanitizers for every C and C++ target, e.g. -DFSOT_SANITIZE=address,undefined
# (tools/studio-sanitize builds the studio so and clicks every widget of it).
set(FSOT_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), empty for none")
if(FSOT_SANITIZE)
  add_compile_options("$<$<COMPILE_LANGUAGE:C,CXX>:-fsanitize=${FSOT_SANITIZE};-fno-omit-frame-pointer;-fno-sanitize-recover=all>")
  add_link_options("-fsanitize=${FSOT_SANITIZE}")
endif()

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

# --- cairo: drawn stipples (fsot stipple -o OUT.png/.svg/.pdf) ------------------------
set(FSOT_HAVE_CAIRO OFF)
if(NOT FSOT_WITH_CAIRO STREQUAL "OFF")
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(CAIRO QUIET IMPORTED_TARGET cairo)
  endif()
  if(CAIRO_FOUND)
    set(FSOT_HAVE_CAIRO ON)
  elseif(FSOT_WITH_CAIRO STREQUAL "ON")
    message(FATAL_ERROR "FSOT_WITH_CAIRO=ON but cairo was not found")
  else()
    message(STATUS "cairo not found: stipples are written as point files only")
  endif()
endif()

# --- CUDA ------------------------------------------------------------------------
# Default architectures, when CMAKE_CUDA_ARCHITECTURES is not given (docs/gpu.md, "Which
# cards"): on a machine with NVIDIA GPUs, those GPUs' own (machine code and PTX: one
# architecture builds several times faster than many); elsewhere every card the device check
# accepts (compute capability 7.0 and up, gpu/cuda_device.cu): machine code for each major
# version the compiler can build, and for 8.6 (a card runs the code of an older minor version of
# its own major one: 8.0 code on an A30, 8.6 on 8.7 and 8.9, 10.0 on 10.3, 12.0 on 12.1), and
# PTX of the newest, which the driver compiles for later cards. CUDA 13 builds no 7.0 (Volta)
# code: there the device check finds no image and `backend auto` runs on the CPU.
function(fsot_default_cuda_architectures out)
  execute_process(COMMAND ${CMAKE_CUDA_COMPILER} --list-gpu-code OUTPUT_VARIABLE codes ERROR_QUIET)
  execute_process(COMMAND nvidia-smi --query-gpu=compute_cap --format=csv,noheader
                  OUTPUT_VARIABLE caps RESULT_VARIABLE smi ERROR_QUIET)
  set(present "")
  if(smi EQUAL 0)
    string(REGEX MATCHALL "[0-9]+\\.[0-9]+" caps "${caps}")
    foreach(c ${caps})
      string(REPLACE "." "" a "${c}")
      if(codes MATCHES "sm_${a}([^0-9]|$)")
        list(APPEND present ${a})
      endif()
    endforeach()
    list(REMOVE_DUPLICATES present)
  endif()
  if(present)
    message(STATUS "fsot: CUDA code for this machine's GPUs: ${present}")
    set(${out} "${present}" PARENT_SCOPE)
    return()
  endif()
  set(archs "")
  set(newest "")
  foreach(a 70 75 80 86 90 100 110 120)
    if(codes MATCHES "sm_${a}([^0-9]|$)")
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
set(FSOT_HAVE_STUDIO OFF)
if(NOT FSOT_WITH_STUDIO STREQUAL "OFF")
  find_package(PkgConfig QUIET)
  find_package(glfw3 3.3 QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui stb)
  endif()
  if(glfw3_FOUND AND IMGUI_FOUND AND OpenGL_FOUND)
    set(FSOT_HAVE_STUDIO ON)
  elseif(FSOT_WITH_STUDIO STREQUAL "ON")
    message(FATAL_ERROR "FSOT_WITH_STUDIO=ON but GLFW, OpenGL or ImGui (with stb) was not found")
  else()
    message(STATUS "GLFW/ImGui not found: building without fsot-studio")
  endif()
endif()

message(STATUS "fsot: CUDA=${FSOT_HAVE_CUDA} studio=${FSOT_HAVE_STUDIO} OpenImageIO=${FSOT_HAVE_OIIO} cairo=${FSOT_HAVE_CAIRO}")

add_subdirectory(core)
if(FSOT_HAVE_CUDA AND EXISTS ${PROJECT_SOURCE_DIR}/gpu/CMakeLists.txt)
  add_subdirectory(gpu)
else()
  set(FSOT_HAVE_CUDA OFF)
endif()
if(FSOT_HAVE_STUDIO AND EXISTS ${PROJECT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
else()
  set(FSOT_HAVE_STUDIO OFF)
endif()
add_subdirectory(app)

if(FSOT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FSOT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
