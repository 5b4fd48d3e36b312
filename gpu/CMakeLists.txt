# fsot_gpu: the CUDA backend behind core/optimizer.h, and GPU analysis (power spectra).
# Only gpu/*.h without the .cuh suffix are plain C++ headers for the rest of the project.
find_package(CUDAToolkit REQUIRED)

file(GLOB FSOT_GPU_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cu
                                             ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FSOT_GPU_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/gl_interop.cu)
add_library(fsot_gpu STATIC ${FSOT_GPU_SOURCES})
target_include_directories(fsot_gpu PUBLIC ${PROJECT_SOURCE_DIR})
# CUB ships with the toolkit (CCCL, include/cccl), which nvcc searches by itself.
target_link_libraries(fsot_gpu PUBLIC fsot_core PRIVATE CUDA::cudart CUDA::cublas)
set_target_properties(fsot_gpu PROPERTIES CUDA_SEPARABLE_COMPILATION OFF
                                          CUDA_RESOLVE_DEVICE_SYMBOLS ON)
target_compile_options(fsot_gpu PRIVATE
  $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -lineinfo -Xcompiler=-Wall>)

# fsot_gpu_gl: CUDA-OpenGL interop for the studio (and its GPU test), where OpenGL's headers are;
# the GPU machine has none, the studio's machines do. It calls no GL function itself.
if(OpenGL_FOUND)
  add_library(fsot_gpu_gl STATIC gl_interop.cu)
  target_include_directories(fsot_gpu_gl PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${OPENGL_INCLUDE_DIR})
  target_link_libraries(fsot_gpu_gl PUBLIC fsot_gpu PRIVATE CUDA::cudart)
  target_compile_options(fsot_gpu_gl PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-Wall>)
endif()
