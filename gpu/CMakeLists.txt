# fsot_gpu: the CUDA backend behind core/optimizer.h, and GPU analysis (power spectra).
# Only gpu/*.h without the .cuh suffix are plain C++ headers for the rest of the project.
find_package(CUDAToolkit REQUIRED)

file(GLOB FSOT_GPU_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cu
                                             ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FSOT_GPU_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/gl_interop.cu)
add_library(fsot_gpu STATIC ${FSOT_GPU_SOURCES})
target_include_directories(fsot_gpu PUBLIC ${PROJECT_SOURCE_DIR})
# CUB ships with the toolkit (CCCL, include/cccl), which nvcc searches by itself.
#
# The static CUDA runtime loads the driver (libcuda) only at the first CUDA call, and cuBLAS is
# loaded with dlopen by the spectra that use it (gpu/cublas_library.cuh): a run on the CPU
# backend loads and initialises no CUDA library (docs/bench.md, "Start-up").
target_link_libraries(fsot_gpu PUBLIC fsot_core CUDA::cudart_static)
target_include_directories(fsot_gpu PRIVATE ${CUDAToolkit_INCLUDE_DIRS})
target_compile_definitions(fsot_gpu PRIVATE FSOT_CUBLAS_DIR="${CUDAToolkit_LIBRARY_DIR}")
# The device check names the architectures in its message when a card has no code here.
list(JOIN CMAKE_CUDA_ARCHITECTURES "," fsot_cuda_architectures)
target_compile_definitions(fsot_gpu PRIVATE FSOT_CUDA_ARCHITECTURES="${fsot_cuda_architectures}")
set_target_properties(fsot_gpu PROPERTIES CUDA_SEPARABLE_COMPILATION OFF
                                          CUDA_RESOLVE_DEVICE_SYMBOLS ON)
target_compile_options(fsot_gpu PRIVATE
  $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -lineinfo>)

# fsot_gpu_gl: CUDA-OpenGL interop for the studio (and its GPU test), where OpenGL's headers are;
# the GPU machine has none, the studio's machines do. It calls no GL function itself.
if(OpenGL_FOUND)
  add_library(fsot_gpu_gl STATIC gl_interop.cu)
  target_include_directories(fsot_gpu_gl PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${OPENGL_INCLUDE_DIR})
  target_link_libraries(fsot_gpu_gl PUBLIC fsot_gpu)
endif()
