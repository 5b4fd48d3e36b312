#include "core/image.h"

#include <cstdio>
#include <cstring>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"

#include "core/module_loader.h"

namespace fsot {
namespace {

bool ends_with(const std::string& s, const std::string& e) {
    if (s.size() < e.size()) return false;
    for (std::size_t i = 0; i < e.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(s[s.size() - e.size() + i])) != e[i]) return false;
    return true;
}

// Binary Netpbm (P5 grey, P6 RGB, 8 or 16 bit) and PFM (Pf grey, PF RGB, bottom row first).
Image read_netpbm(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot read image '" + path + "'");
    std::string magic;
    in >> magic;
    auto next_number = [&](const char* what) {
        in >> std::ws;
        while (in.peek() == '#') { std::string skip; std::getline(in, skip); in >> std::ws; }
        double v;
        if (!(in >> v)) throw Error("image '" + path + "': bad header (" + what + ")");
        return v;
    };
    Image img;
    bool pfm = magic == "Pf" || magic == "PF";
    if (magic != "P5" && magic != "P6" && !pfm) throw Error("image '" + path + "': not a binary PGM/PPM/PFM file");
    img.channels = (magic == "P5" || magic == "Pf") ? 1 : 3;
    img.width = static_cast<int>(next_number("width"));
    img.height = static_cast<int>(next_number("height"));
    double maxval = next_number("maximum value");
    in.get();
    if (img.width <= 0 || img.height <= 0) throw Error("image '" + path + "': bad size");
    std::size_t count = std::size_t(img.width) * img.height * img.channels;
    img.pixels.resize(count);
    if (pfm) {
        std::vector<float> raw(count);
        if (!in.read(reinterpret_cast<char*>(raw.data()), std::streamsize(count * 4)))
            throw Error("image '" + path + "': truncated");
        if (maxval > 0) throw Error("image '" + path + "': big-endian PFM is not supported");
        std::size_t row = std::size_t(img.width) * img.channels;
        for (int y = 0; y < img.height; ++y)
            std::memcpy(&img.pixels[y * row], &raw[(img.height - 1 - y) * row], row * 4);
        return img;
    }
    bool wide = maxval > 255;
    std::vector<unsigned char> raw(count * (wide ? 2 : 1));
    if (!in.read(reinterpret_cast<char*>(raw.data()), std::streamsize(raw.size())))
        throw Error("image '" + path + "': truncated");
    for (std::size_t i = 0; i < count; ++i)
        img.pixels[i] = static_cast<float>((wide ? (raw[2 * i] << 8 | raw[2 * i + 1]) : raw[i]) / maxval);
    return img;
}

#ifdef FSOT_HAVE_OIIO
// OpenImageIO lives in a module loaded on first use (core/oiio/image_oiio.cpp says why).
struct OiioModule {
    bool (*read)(const char*, Image*, std::string*) = nullptr;
    bool (*write_8bit)(const char*, int, int, int, const unsigned char*, std::string*) = nullptr;
    std::string error;
};

const OiioModule& oiio_module() {
    static const OiioModule module = [] {
        OiioModule m;
        void* handle = load_module("libfsot_image_oiio.so", FSOT_OIIO_MODULE, &m.error);
        m.read = reinterpret_cast<decltype(m.read)>(module_symbol(handle, "fsot_oiio_read"));
        m.write_8bit = reinterpret_cast<decltype(m.write_8bit)>(module_symbol(handle, "fsot_oiio_write_8bit"));
        if (handle && (!m.read || !m.write_8bit)) m.error = "libfsot_image_oiio.so lacks its entry points";
        return m;
    }();
    return module;
}
#endif

}  // namespace

Image read_image(const std::string& path) {
    {
        std::ifstream probe(path);
        if (!probe) throw Error("cannot read image '" + path + "' (missing or unreadable)");
    }
    if (ends_with(path, ".pgm") || ends_with(path, ".ppm") || ends_with(path, ".pfm")) return read_netpbm(path);
#ifdef FSOT_HAVE_OIIO
    const OiioModule& oiio = oiio_module();
    if (!oiio.read) throw Error("cannot read image '" + path + "': " + oiio.error);
    Image img;
    std::string error;
    if (!oiio.read(path.c_str(), &img, &error)) throw Error("cannot read image '" + path + "': " + error);
    return img;
#else
    throw Error("cannot read image '" + path + "': this build has no OpenImageIO (use .pgm, .ppm or .pfm)");
#endif
}

void write_image_8bit(const std::string& path, int width, int height, int channels,
                      const std::vector<unsigned char>& pixels) {
    if (ends_with(path, ".pgm") || ends_with(path, ".ppm")) {
        if (channels != (ends_with(path, ".pgm") ? 1 : 3))
            throw Error("'" + path + "': .pgm needs 1 channel and .ppm 3");
        write_file_atomically(path, [&](std::ostream& out) {
            out << (channels == 1 ? "P5\n" : "P6\n") << width << " " << height << "\n255\n";
            out.write(reinterpret_cast<const char*>(pixels.data()), std::streamsize(pixels.size()));
        }, true);
        return;
    }
#ifdef FSOT_HAVE_OIIO
    const OiioModule& oiio = oiio_module();
    if (!oiio.write_8bit) throw Error("cannot write image '" + path + "': " + oiio.error);
    // write to a temporary name with the same extension, then rename into place
    std::string tmp_path = path.substr(0, path.find_last_of('.')) + ".partial" + path.substr(path.find_last_of('.'));
    std::string error;
    if (!oiio.write_8bit(tmp_path.c_str(), width, height, channels, pixels.data(), &error)) {
        std::remove(tmp_path.c_str());
        throw Error("cannot write image '" + path + "': " + error);
    }
    if (std::rename(tmp_path.c_str(), path.c_str()) != 0) {
        std::remove(tmp_path.c_str());
        throw Error("cannot write image '" + path + "' (rename failed)");
    }
#else
    throw Error("cannot write '" + path + "': this build has no OpenImageIO (use .pgm or .ppm)");
#endif
}

}  // namespace fsot
