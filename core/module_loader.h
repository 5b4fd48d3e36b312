#pragma once
#include <string>

namespace fsot {

// The folder of the running program, with a trailing '/' (empty where /proc is not).
std::string program_folder();

// Loads a module of this project (a shared library built beside the programs, e.g.
// libfsot_image_oiio.so) the first time a feature needs it, so that programs start without the
// libraries behind it. Looks next to the running program first, then in ../lib/fsot from it (an
// installed tree: `cmake --install`), then at `built_path` (where the build put it). Returns the
// handle, or null with `error` saying where it looked and why it failed.
void* load_module(const std::string& file_name, const std::string& built_path, std::string* error);

// The address of `symbol` in a loaded module, or null.
void* module_symbol(void* module, const char* symbol);

}  // namespace fsot
