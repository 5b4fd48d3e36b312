#pragma once
// cuBLAS, loaded with dlopen the first time a GPU spectrum needs it. Linked into the programs it
// made every start-up map ~216 MB of resident memory (libcublas and libcublasLt), runs on the
// CPU backend included (docs/bench.md, "Start-up"); only spectra use it.
#include <cublas_v2.h>

namespace fsot::gpu {

struct CublasLibrary {
    decltype(&cublasCreate_v2) create = nullptr;
    decltype(&cublasDestroy_v2) destroy = nullptr;
    decltype(&cublasSetStream_v2) set_stream = nullptr;
    decltype(&cublasZgemm_v2) zgemm = nullptr;
};

// The loaded library (libcublas.so.<major> of the toolkit this was built with, found as the
// dynamic linker finds libraries, else in the toolkit's folder at build time). Throws an Error
// naming the library when it cannot be loaded.
const CublasLibrary& cublas_library();

}  // namespace fsot::gpu
