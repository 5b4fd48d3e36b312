// The OpenImageIO side of core/image.cpp, built as a module (libfsot_image_oiio.so) that
// read_image() and write_image_8bit() load with dlopen the first time an image needs it.
// Linking OpenImageIO into the programs costs every start-up about 130 MB of resident memory and
// a third of a second in the dynamic linker (its plugins pull in OpenCV, OpenVDB, FFmpeg, ...),
// which runs of scenes without images do not need (docs/bench.md, "Start-up").
// Same compiler and standard library as the program: the entry points take C++ types.
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <string>
#include <vector>

#include "core/image.h"

extern "C" {

// Reads `path` into `image` as floats; false with `error` set when it cannot.
__attribute__((visibility("default"))) bool fsot_oiio_read(const char* path, fsot::Image* image,
                                                           std::string* error) {
    auto input = OIIO::ImageInput::open(path);
    if (!input) {
        *error = OIIO::geterror();
        return false;
    }
    const OIIO::ImageSpec& spec = input->spec();
    image->width = spec.width;
    image->height = spec.height;
    image->channels = spec.nchannels;
    image->pixels.assign(std::size_t(image->width) * image->height * image->channels, 0.0f);
    if (!input->read_image(0, 0, 0, image->channels, OIIO::TypeDesc::FLOAT, image->pixels.data())) {
        *error = input->geterror();
        return false;
    }
    input->close();
    return true;
}

// Writes 8-bit pixels to `path` in the format its extension names; false with `error` set.
__attribute__((visibility("default"))) bool fsot_oiio_write_8bit(const char* path, int width, int height,
                                                                 int channels, const unsigned char* pixels,
                                                                 std::string* error) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        *error = OIIO::geterror();
        return false;
    }
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels) || !out->close()) {
        *error = out->geterror();
        return false;
    }
    return true;
}

}  // extern "C"
