#include "core/module_loader.h"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>

namespace fsot {

std::string program_folder() {
    char path[PATH_MAX];
    const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
    if (n <= 0) return {};
    std::string s(path, static_cast<std::size_t>(n));
    return s.substr(0, s.find_last_of('/') + 1);
}

void* load_module(const std::string& file_name, const std::string& built_path, std::string* error) {
    std::string tried;
    const std::string here = program_folder();
    for (const std::string& candidate :
         {here + file_name, here + "../lib/fsot/" + file_name, built_path}) {
        if (candidate.empty() || candidate == file_name) continue;
        if (void* handle = ::dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL)) return handle;
        const char* why = ::dlerror();
        tried += (tried.empty() ? "" : "; ") + std::string(why ? why : candidate.c_str());
    }
    if (error) *error = "cannot load " + file_name + " (" + tried + ")";
    return nullptr;
}

void* module_symbol(void* module, const char* symbol) {
    return module ? ::dlsym(module, symbol) : nullptr;
}

}  // namespace fsot
