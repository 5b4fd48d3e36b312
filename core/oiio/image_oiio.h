#pragma once
// The entry points of the OpenImageIO module (core/oiio/image_oiio.cpp), as core/image.cpp calls
// them. A program and a module of different builds must not meet: the module reports the types
// of its entry points as the compiler names them (mangled: every parameter type is in the name)
// and the program refuses a module whose types are not its own.
#include <cstddef>
#include <string>
#include <typeinfo>
#include <vector>

#include "core/image.h"

namespace fsot {

using OiioReadFunction = bool (*)(const char* path, const unsigned char* data, std::size_t size,
                                  Image* image, std::string* error);
using OiioWriteFunction = bool (*)(const char* path, int width, int height, int channels,
                                   const unsigned char* pixels, std::string* error);
using OiioWriteFloatFunction = bool (*)(const char* path, int width, int height, int channels,
                                        const float* pixels, bool sixteen_bit,
                                        const std::vector<std::string>* channel_names,
                                        std::string* error);

inline std::string oiio_module_signature() {
    return std::string(typeid(OiioReadFunction).name()) + ";" + typeid(OiioWriteFunction).name() +
           ";" + typeid(OiioWriteFloatFunction).name();
}

}  // namespace fsot
