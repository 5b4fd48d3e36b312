// The OpenImageIO side of core/image.cpp, built as a module (libfsot_image_oiio.so) that
// read_image() and write_image_8bit() load with dlopen the first time an image needs it.
// Linking OpenImageIO into the programs costs every start-up about 130 MB of resident memory and
// a third of a second in the dynamic linker (its plugins pull in OpenCV, OpenVDB, FFmpeg, ...),
// which runs of scenes without images do not need (docs/bench.md, "Start-up").
// Same compiler and standard library as the program: the entry points take C++ types.
#include "core/oiio/image_oiio.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.h"
#include "core/image.h"
#include "core/image_orientation.h"
#include "core/oiio/png_data_check.h"
#include "core/png_check.h"

extern "C" {

namespace {

// OpenImageIO's error text, first line only: it stacks the decoder's lines one after another.
std::string first_line(std::string text) {
    auto nl = text.find('\n');
    if (nl != std::string::npos) text.resize(nl);
    return text.empty() ? "unknown error" : text;
}

// `text` without the ` ("path")` that OpenImageIO's decoders append, or the `"path" ` that some
// put first ("\"x.jpg\" is not a JPEG file, ..."): the caller names the file.
std::string without_file_name(std::string text, const std::string& path) {
    const std::string named = " (\"" + path + "\")";
    if (text.size() > named.size() &&
        text.compare(text.size() - named.size(), named.size(), named) == 0)
        text.resize(text.size() - named.size());
    const std::string leading = "\"" + path + "\" ";
    if (text.size() > leading.size() && text.compare(0, leading.size(), leading) == 0)
        text.erase(0, leading.size());
    return text;
}

}  // namespace

// Reads `path` (or, with `data`, the PNG file in memory that `path` names, after checking that
// its data inflates to the scanlines the header promises) into `image` as floats,
// the first four channels at most; false with `error` set (one line) when it cannot. The size in
// the header is checked against core/image.h's limits before any pixel is allocated.
__attribute__((visibility("default"))) bool fsot_oiio_read(const char* path,
                                                           const unsigned char* data,
                                                           std::size_t size, fsot::Image* image,
                                                           std::string* error) {
    std::unique_ptr<OIIO::Filesystem::IOMemReader> memory;
    if (data) {
        try {
            const std::string problem =
                fsot::png_data_problem(data, fsot::check_png(data, size, "PNG"));
            if (!problem.empty()) {
                *error = "corrupt PNG: " + problem;
                return false;
            }
        } catch (const fsot::Error& e) {
            *error = e.what();
            return false;
        }
        memory = std::make_unique<OIIO::Filesystem::IOMemReader>(data, size);
    }
    auto input = memory ? OIIO::ImageInput::open("memory.png", nullptr, memory.get())
                        : OIIO::ImageInput::open(path);
    if (!input) {
        *error = without_file_name(first_line(OIIO::geterror()), path);
        return false;
    }
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.depth > 1) {
        *error = "a volume (depth " + std::to_string(spec.depth) + "); fsot reads 2D images";
        return false;
    }
    const std::string problem = fsot::image_size_problem(std::uint64_t(std::max(spec.width, 0)),
                                                         std::uint64_t(std::max(spec.height, 0)));
    if (!problem.empty() || spec.nchannels < 1) {
        *error = problem.empty() ? "no channels" : "the image " + problem;
        return false;
    }
    image->width = spec.width;
    image->height = spec.height;
    image->channels = std::min(spec.nchannels, 4);  // densities come from the first four
    image->pixels.assign(std::size_t(image->width) * image->height * image->channels, 0.0f);
    if (!input->read_image(0, 0, 0, image->channels, OIIO::TypeDesc::FLOAT, image->pixels.data())) {
        *error = without_file_name(first_line(input->geterror()), path);
        OIIO::geterror();  // clear what the decoder left, so nothing is printed at exit
        return false;
    }
    // A decoder that met the file's end early (a truncated JPEG: "Premature end of JPEG file")
    // fills the missing rows with grey and still succeeds; what it said is the file's fault.
    const std::string late = input->geterror();
    if (!late.empty()) {
        *error = without_file_name(first_line(late), path);
        OIIO::geterror();
        return false;
    }
    // a photograph stored on its side (EXIF orientation 6 or 8: phones' portraits) is stippled
    // as it is shown
    const int orientation = spec.get_int_attribute("Orientation", 1);
    input->close();
    if (orientation != 1) *image = fsot::shown_upright(*image, orientation);
    return true;
}

// Writes 8-bit pixels to `path` in the format its extension names; false with `error` set.
__attribute__((visibility("default"))) bool fsot_oiio_write_8bit(const char* path, int width,
                                                                 int height, int channels,
                                                                 const unsigned char* pixels,
                                                                 std::string* error) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        *error = OIIO::geterror();
        return false;
    }
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels) ||
        !out->close()) {
        *error = out->geterror();
        return false;
    }
    return true;
}

// Writes float pixels to `path`: as 32-bit floats (EXR) or, with `sixteen_bit`, as 16-bit
// integers (PNG; values clamped to [0, 1] by the caller), with `names` as channel names where
// given; false with `error` set.
__attribute__((visibility("default"))) bool fsot_oiio_write_float(
    const char* path, int width, int height, int channels, const float* pixels, bool sixteen_bit,
    const std::vector<std::string>* names, std::string* error) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        *error = OIIO::geterror();
        return false;
    }
    OIIO::ImageSpec spec(width, height, channels,
                         sixteen_bit ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::FLOAT);
    spec.attribute("oiio:ColorSpace", "Linear");
    if (names) {
        spec.channelnames = *names;
        spec.alpha_channel = -1;  // a fourth dimension is data, not coverage
    }
    if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels) ||
        !out->close()) {
        *error = out->geterror();
        return false;
    }
    return true;
}

// The types of the entry points above (core/oiio/image_oiio.h).
__attribute__((visibility("default"))) const char* fsot_oiio_signature() {
    static_assert(std::is_same_v<decltype(&fsot_oiio_read), fsot::OiioReadFunction>);
    static_assert(std::is_same_v<decltype(&fsot_oiio_write_8bit), fsot::OiioWriteFunction>);
    static_assert(std::is_same_v<decltype(&fsot_oiio_write_float), fsot::OiioWriteFloatFunction>);
    static const std::string signature = fsot::oiio_module_signature();
    return signature.c_str();
}

}  // extern "C"
