# fsot_core: the scene model, class functions, targets, the CPU optimizer, analysis and
# point-set I/O. Pure C++: no GL, no CUDA.
file(GLOB FSOT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
                                              ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp)
add_library(fsot_core STATIC ${FSOT_CORE_SOURCES})
target_include_directories(fsot_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsot_core PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
if(FSOT_HAVE_OIIO)
  target_link_libraries(fsot_core PRIVATE PkgConfig::OIIO)
  target_compile_definitions(fsot_core PRIVATE FSOT_HAVE_OIIO=1)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(fsot_core PRIVATE -Wall -Wextra)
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
