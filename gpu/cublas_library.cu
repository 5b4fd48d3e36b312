#include <dlfcn.h>

#include <string>

#include "core/error.h"
#include "gpu/cublas_library.cuh"

namespace fsot::gpu {
namespace {

#define FSOT_STRINGIFY_(x) #x
#define FSOT_STRINGIFY(x) FSOT_STRINGIFY_(x)

struct Loaded {
    CublasLibrary library;
    std::string error;  // empty when loaded
};

Loaded load() {
    Loaded out;
    const std::string soname = "libcublas.so." FSOT_STRINGIFY(CUBLAS_VER_MAJOR);
    void* handle = nullptr;
    std::string tried;
    for (const std::string& name : {soname, std::string(FSOT_CUBLAS_DIR) + "/" + soname}) {
        handle = ::dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (handle) break;
        const char* why = ::dlerror();
        tried += (tried.empty() ? "" : "; ") + std::string(why ? why : name.c_str());
    }
    if (!handle) {
        out.error = "cannot load cuBLAS (" + tried + ")";
        return out;
    }
    CublasLibrary& l = out.library;
    l.create = reinterpret_cast<decltype(l.create)>(::dlsym(handle, "cublasCreate_v2"));
    l.destroy = reinterpret_cast<decltype(l.destroy)>(::dlsym(handle, "cublasDestroy_v2"));
    l.set_stream = reinterpret_cast<decltype(l.set_stream)>(::dlsym(handle, "cublasSetStream_v2"));
    l.zgemm = reinterpret_cast<decltype(l.zgemm)>(::dlsym(handle, "cublasZgemm_v2"));
    if (!l.create || !l.destroy || !l.set_stream || !l.zgemm)
        out.error = soname + " lacks a needed function";
    return out;
}

}  // namespace

const CublasLibrary& cublas_library() {
    static const Loaded loaded = load();
    if (!loaded.error.empty()) throw Error(loaded.error);
    return loaded.library;
}

}  // namespace fsot::gpu
