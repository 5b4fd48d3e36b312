# fsot_core: the scene model, class functions, targets, the CPU optimizer, analysis and
# point-set I/O. Pure C++: no GL, no CUDA.
file(GLOB FSOT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
                                              ${CMAKE_CURRENT_SOURCE_DIR}/optimizer/*.cpp
                                              ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp)
add_library(fsot_core STATIC ${FSOT_CORE_SOURCES})
target_include_directories(fsot_core PUBLIC ${PROJECT_SOURCE_DIR})
# the built-in stippling presets read the project's images (FSOT_ASSETS_DIR overrides at run time)
target_compile_definitions(fsot_core PRIVATE FSOT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(fsot_core PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
# Modules are loaded with dlopen when a feature needs them (core/module_loader.h).
target_link_libraries(fsot_core PUBLIC ${CMAKE_DL_LIBS})
if(FSOT_HAVE_OIIO)
  # OpenImageIO in a module of its own, loaded when an image needs it: linked into the programs it
  # costs every start-up ~130 MB resident and ~0.3 s of CPU (core/oiio/image_oiio.cpp).
  find_package(ZLIB REQUIRED)  # OpenImageIO needs it too; here it checks PNG data before libpng sees it
  add_library(fsot_image_oiio MODULE oiio/image_oiio.cpp oiio/png_data_check.cpp png_check.cpp)
  set_target_properties(fsot_image_oiio PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
  target_include_directories(fsot_image_oiio PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fsot_image_oiio PRIVATE PkgConfig::OIIO ZLIB::ZLIB)
  add_dependencies(fsot_core fsot_image_oiio)
  target_compile_definitions(fsot_core PRIVATE FSOT_HAVE_OIIO=1
                             FSOT_OIIO_MODULE="$<TARGET_FILE:fsot_image_oiio>")
endif()

# The power spectrum is one dense matrix product of phasor tables: OpenBLAS when pkg-config finds
# it, otherwise a blocked loop in core/analysis/matrix_product.cpp, so a compiler is enough.
set(FSOT_WITH_BLAS AUTO CACHE STRING "Compute spectra with OpenBLAS (AUTO, ON, OFF)")
if(NOT FSOT_WITH_BLAS STREQUAL "OFF")
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(OPENBLAS QUIET IMPORTED_TARGET openblas)
  endif()
  if(NOT OPENBLAS_FOUND AND FSOT_WITH_BLAS STREQUAL "ON")
    message(FATAL_ERROR "FSOT_WITH_BLAS=ON but pkg-config found no openblas")
  endif()
endif()
if(OPENBLAS_FOUND)
  target_link_libraries(fsot_core PRIVATE PkgConfig::OPENBLAS)
  target_compile_definitions(fsot_core PRIVATE FSOT_HAVE_BLAS=1)
  message(STATUS "fsot: spectra use OpenBLAS ${OPENBLAS_VERSION}")
else()
  message(STATUS "fsot: spectra use the plain C++ matrix product (no OpenBLAS)")
endif()
