#include "core/image.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/module_loader.h"
#include "core/oiio/image_oiio.h"
#include "core/png_check.h"
#include "core/read_file.h"

namespace fsot {
namespace {

bool ends_with(const std::string& s, const std::string& e) {
    if (s.size() < e.size()) return false;
    for (std::size_t i = 0; i < e.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(s[s.size() - e.size() + i])) != e[i])
            return false;
    return true;
}

void check_pixel_count(std::uint64_t width, std::uint64_t height, std::uint64_t channels,
                       const std::string& name) {
    const std::string problem = image_size_problem(width, height);
    if (!problem.empty()) throw Error("image '" + name + "' " + problem);
    if (channels < 1) throw Error("image '" + name + "' has no channels");
}

// A Netpbm header's fields: numbers separated by white space and # comments.
class NetpbmHeader {
  public:
    NetpbmHeader(const std::string& bytes, const std::string& name)
        : b_(bytes), name_(name), at_(2) {}

    std::uint64_t integer(const char* what) {
        skip();
        std::uint64_t v = 0;
        std::size_t digits = 0;
        while (at_ < b_.size() && std::isdigit(static_cast<unsigned char>(b_[at_]))) {
            if (++digits > 9) fail(std::string(what) + " is out of range");
            v = v * 10 + static_cast<std::uint64_t>(b_[at_++] - '0');
        }
        if (digits == 0) fail(std::string("expected the ") + what);
        return v;
    }
    double real(const char* what) {
        skip();
        std::size_t end = at_;
        while (end < b_.size() && end - at_ < 32 &&
               !std::isspace(static_cast<unsigned char>(b_[end])))
            ++end;
        const std::string token = b_.substr(at_, end - at_);
        char* stop = nullptr;
        double v = std::strtod(token.c_str(), &stop);
        if (token.empty() || stop != token.c_str() + token.size() || !std::isfinite(v))
            fail(std::string("expected the ") + what);
        at_ = end;
        return v;
    }
    // The single white-space byte that ends the header; returns where the pixels start.
    std::size_t end_of_header() {
        if (at_ >= b_.size() || !std::isspace(static_cast<unsigned char>(b_[at_])))
            fail("no white space before the pixels");
        return at_ + 1;
    }
    [[noreturn]] void fail(const std::string& what) const {
        throw Error("image '" + name_ + "': bad header: " + what);
    }

  private:
    void skip() {
        for (;;) {
            while (at_ < b_.size() && std::isspace(static_cast<unsigned char>(b_[at_]))) ++at_;
            if (at_ >= b_.size() || b_[at_] != '#') return;
            while (at_ < b_.size() && b_[at_] != '\n') ++at_;
        }
    }
    const std::string& b_;
    const std::string& name_;
    std::size_t at_;
};

bool is_netpbm(const std::string& b) {
    return b.size() >= 2 && b[0] == 'P' &&
           (b[1] == '5' || b[1] == '6' || b[1] == 'f' || b[1] == 'F');
}

// Binary Netpbm (P5 grey, P6 RGB, 8 or 16 bit, values up to maxval) and PFM (Pf grey, PF RGB,
// bottom row first; the scale's sign gives the byte order). Sizes are checked before allocating.
Image read_netpbm(const std::string& bytes, const std::string& name) {
    if (!is_netpbm(bytes)) throw Error("image '" + name + "': not a binary PGM/PPM/PFM file");
    const bool pfm = bytes[1] == 'f' || bytes[1] == 'F';
    NetpbmHeader h(bytes, name);
    Image img;
    img.channels = (bytes[1] == '5' || bytes[1] == 'f') ? 1 : 3;
    const std::uint64_t width = h.integer("width"), height = h.integer("height");
    if (width == 0 || height == 0) h.fail("the size is 0");
    check_pixel_count(width, height, img.channels, name);
    img.width = static_cast<int>(width);
    img.height = static_cast<int>(height);
    double scale = 0;
    std::uint64_t maxval = 0;
    if (pfm) {
        scale = h.real("scale");
        if (scale == 0) h.fail("the PFM scale is 0");
    } else {
        maxval = h.integer("maximum value");
        if (maxval < 1 || maxval > 65535)
            h.fail("maximum value " + std::to_string(maxval) + " is not 1 to 65535");
    }
    const std::size_t start = h.end_of_header();
    const std::size_t count = std::size_t(width) * height * img.channels;
    const std::size_t sample = pfm ? 4 : maxval > 255 ? 2 : 1;
    if (bytes.size() - start < count * sample)
        throw Error("image '" + name + "': truncated (" + std::to_string(count * sample) +
                    " bytes of pixels expected, " + std::to_string(bytes.size() - start) +
                    " present)");
    const unsigned char* raw = reinterpret_cast<const unsigned char*>(bytes.data()) + start;
    img.pixels.resize(count);
    auto where = [&](std::size_t i) {
        std::size_t pixel = i / img.channels;
        return "pixel (" + std::to_string(pixel % width) + ", " + std::to_string(pixel / width) +
               ")";
    };
    if (pfm) {
        const bool little = scale < 0;
        const std::size_t row = std::size_t(width) * img.channels;
        for (std::size_t i = 0; i < count; ++i) {
            const unsigned char* q = raw + 4 * i;
            std::uint32_t u = little ? (std::uint32_t(q[0]) | std::uint32_t(q[1]) << 8 |
                                        std::uint32_t(q[2]) << 16 | std::uint32_t(q[3]) << 24)
                                     : (std::uint32_t(q[3]) | std::uint32_t(q[2]) << 8 |
                                        std::uint32_t(q[1]) << 16 | std::uint32_t(q[0]) << 24);
            float v;
            std::memcpy(&v, &u, 4);
            const std::size_t y = i / row, rest = i % row;  // file row y is image row height-1-y
            const std::size_t out = (height - 1 - y) * row + rest;
            if (!std::isfinite(v))
                throw Error("image '" + name + "': " + where(out) + " is not a finite number");
            img.pixels[out] = v;
        }
        return img;
    }
    for (std::size_t i = 0; i < count; ++i) {
        const unsigned v = sample == 2 ? (unsigned(raw[2 * i]) << 8 | raw[2 * i + 1]) : raw[i];
        if (v > maxval)
            throw Error("image '" + name + "': " + where(i) + " has value " + std::to_string(v) +
                        ", above the maximum value " + std::to_string(maxval));
        img.pixels[i] = static_cast<float>(double(v) / double(maxval));
    }
    return img;
}

#ifdef FSOT_HAVE_OIIO
// OpenImageIO lives in a module loaded on first use (core/oiio/image_oiio.cpp says why).
struct OiioModule {
    OiioReadFunction read = nullptr;
    OiioWriteFunction write_8bit = nullptr;
    OiioWriteFloatFunction write_float = nullptr;
    std::string error;
};

const OiioModule& oiio_module() {
    static const OiioModule module = [] {
        OiioModule m;
        void* handle = load_module("libfsot_image_oiio.so", FSOT_OIIO_MODULE, &m.error);
        if (!handle) return m;
        auto signature =
            reinterpret_cast<const char* (*)()>(module_symbol(handle, "fsot_oiio_signature"));
        if (!signature || oiio_module_signature() != signature()) {
            m.error = "libfsot_image_oiio.so is from another build of fsot (rebuild both)";
            return m;
        }
        m.read = reinterpret_cast<OiioReadFunction>(module_symbol(handle, "fsot_oiio_read"));
        m.write_8bit =
            reinterpret_cast<OiioWriteFunction>(module_symbol(handle, "fsot_oiio_write_8bit"));
        m.write_float = reinterpret_cast<OiioWriteFloatFunction>(
            module_symbol(handle, "fsot_oiio_write_float"));
        if (!m.read || !m.write_8bit || !m.write_float) {
            m.read = nullptr, m.write_8bit = nullptr, m.write_float = nullptr;
            m.error = "libfsot_image_oiio.so lacks its entry points";
        }
        return m;
    }();
    return module;
}

Image read_with_oiio(const std::string& path, const std::string& bytes, const std::string& name) {
    // PNG files are checked here and decoded from memory; other formats are opened by path.
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const bool png = looks_like_png(data, bytes.size());
    if (png) {
        PngLayout layout = check_png(data, bytes.size(), "image '" + name + "'");
        check_pixel_count(layout.width, layout.height, layout.channels, name);
    }
    const OiioModule& oiio = oiio_module();
    if (!oiio.read) throw Error("cannot read image '" + name + "': " + oiio.error);
    Image img;
    std::string error;
    if (!oiio.read(path.c_str(), png ? data : nullptr, png ? bytes.size() : 0, &img, &error))
        throw Error("cannot read image '" + name + "': " + error);
    for (std::size_t i = 0; i < img.pixels.size(); ++i)
        if (!std::isfinite(img.pixels[i])) {
            std::size_t pixel = i / img.channels;
            throw Error("image '" + name + "': pixel (" + std::to_string(pixel % img.width) + ", " +
                        std::to_string(pixel / img.width) + ") is not a finite number");
        }
    return img;
}

// Writes through OpenImageIO, which picks the format by the extension, to a temporary name with
// the same extension, then renames it into place; `write(tmp_path, &error)` returns false with
// error set.
template <class Write>
void write_with_oiio(const std::string& path, Write write) {
    const std::string tmp_path =
        path.substr(0, path.find_last_of('.')) + ".partial" + path.substr(path.find_last_of('.'));
    std::string error;
    if (!write(tmp_path.c_str(), &error)) {
        std::remove(tmp_path.c_str());
        throw Error("cannot write image '" + path + "': " + error);
    }
    if (std::rename(tmp_path.c_str(), path.c_str()) != 0) {
        std::remove(tmp_path.c_str());
        throw Error("cannot write image '" + path + "' (rename failed)");
    }
}
#endif

}  // namespace

Image decode_image(const std::string& bytes, const std::string& name, const std::string& path) {
    // said as it is (the decoders said 'Not a PNG file' or 'magic number doesn't match')
    if (bytes.empty()) throw Error("cannot read image '" + name + "': the file is empty (0 bytes)");
    if (is_netpbm(bytes)) return read_netpbm(bytes, name);
    if (ends_with(name, ".pgm") || ends_with(name, ".ppm") || ends_with(name, ".pfm"))
        throw Error("image '" + name + "': not a binary PGM/PPM/PFM file");
#ifdef FSOT_HAVE_OIIO
    return read_with_oiio(path.empty() ? name : path, bytes, name);
#else
    (void)path;
    throw Error("cannot read image '" + name +
                "': this build has no OpenImageIO (use .pgm, .ppm or .pfm)");
#endif
}

Image read_image(const std::string& path) {
    return decode_image(read_text_file(path, "image", kMaxImageFileBytes), path, path);
}

void write_image_8bit(const std::string& path, int width, int height, int channels,
                      const std::vector<unsigned char>& pixels) {
    if (pixels.size() != std::size_t(width) * height * channels)
        throw Error("cannot write image '" + path + "': the pixel count does not match the size");
    if (ends_with(path, ".pgm") || ends_with(path, ".ppm")) {
        if (channels != (ends_with(path, ".pgm") ? 1 : 3))
            throw Error("'" + path + "': .pgm needs 1 channel and .ppm 3");
        write_file_atomically(
            path,
            [&](std::ostream& out) {
                out << (channels == 1 ? "P5\n" : "P6\n") << width << " " << height << "\n255\n";
                out.write(reinterpret_cast<const char*>(pixels.data()),
                          std::streamsize(pixels.size()));
            },
            true);
        return;
    }
#ifdef FSOT_HAVE_OIIO
    const OiioModule& oiio = oiio_module();
    if (!oiio.write_8bit) throw Error("cannot write image '" + path + "': " + oiio.error);
    write_with_oiio(path, [&](const char* tmp_path, std::string* error) {
        return oiio.write_8bit(tmp_path, width, height, channels, pixels.data(), error);
    });
#else
    throw Error("cannot write '" + path + "': this build has no OpenImageIO (use .pgm or .ppm)");
#endif
}

void write_image_float(const std::string& path, int width, int height, int channels,
                       const std::vector<float>& pixels,
                       const std::vector<std::string>& channel_names) {
    if (pixels.size() != std::size_t(width) * height * channels ||
        (!channel_names.empty() && channel_names.size() != std::size_t(channels)))
        throw Error("cannot write image '" + path +
                    "': pixel or channel-name count does not match the size");
    if (ends_with(path, ".pfm")) {
        if (channels != 1 && channels != 3)
            throw Error("'" + path + "': .pfm holds 1 or 3 channels");
        write_file_atomically(
            path,
            [&](std::ostream& out) {
                out << (channels == 1 ? "Pf\n" : "PF\n") << width << " " << height
                    << "\n-1\n";  // -1: little-endian
                const std::size_t row = std::size_t(width) * channels;
                for (int y = height - 1; y >= 0; --y)  // PFM stores the bottom row first
                    out.write(reinterpret_cast<const char*>(&pixels[std::size_t(y) * row]),
                              std::streamsize(row * 4));
            },
            true);
        return;
    }
    const bool exr = ends_with(path, ".exr"), png = ends_with(path, ".png");
    if (!exr && !png)
        throw Error("'" + path + "': unknown image extension (known: .pfm, .exr, .png)");
#ifdef FSOT_HAVE_OIIO
    const OiioModule& oiio = oiio_module();
    if (!oiio.write_float) throw Error("cannot write image '" + path + "': " + oiio.error);
    std::vector<float> clamped = pixels;
    if (png)
        for (float& v : clamped) v = v < 0 ? 0.0f : v > 1 ? 1.0f : v;
    write_with_oiio(path, [&](const char* tmp_path, std::string* error) {
        return oiio.write_float(tmp_path, width, height, channels, clamped.data(), png,
                                channel_names.empty() ? nullptr : &channel_names, error);
    });
#else
    throw Error("cannot write '" + path + "': this build has no OpenImageIO (use .pfm)");
#endif
}

bool float_images_supported() {
#ifdef FSOT_HAVE_OIIO
    return true;
#else
    return false;
#endif
}

}  // namespace fsot
