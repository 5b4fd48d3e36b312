#include "core/tile_export.h"

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/dimension.h"
#include "core/error.h"
#include "core/error_tile_scene.h"
#include "core/image.h"

namespace fsot {
namespace {

constexpr char kMagic[8] = {'F', 'S', 'O', 'T', 'T', 'I', 'L', 'E'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHeaderBytes = 24;

std::string lower_extension(const std::string& path) {
    const auto dot = path.find_last_of('.'), slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string e = path.substr(dot + 1);
    for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

// "out/error-tile-64.h" -> "error_tile_64"; a leading digit gets a "tile_" prefix.
std::string namespace_name(const std::string& path) {
    const auto slash = path.find_last_of('/');
    std::string stem = path.substr(slash == std::string::npos ? 0 : slash + 1);
    stem = stem.substr(0, stem.find_last_of('.'));
    std::string name;
    for (char c : stem) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) name = "tile_" + name;
    return name;
}

void put_u32(std::ostream& out, std::uint32_t v) {
    const char b[4] = {char(v & 0xff), char((v >> 8) & 0xff), char((v >> 16) & 0xff),
                       char(v >> 24)};
    out.write(b, 4);
}

std::uint32_t get_u32(const unsigned char* b) {
    return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
           std::uint32_t(b[3]) << 24;
}

void write_header_file(std::ostream& out, const PointSet& p, const Scene& s,
                       const std::string& path) {
    const int T = s.points.tile, spp = s.points.spp, d = p.dim;
    const std::string ns = namespace_name(path);
    std::string guard = "FSOT_TILE_" + ns + "_H";
    for (char& c : guard) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    out << "// Blue-noise error tile made by fsot from scene \"" << s.name << "\" (seed "
        << s.optimizer.seed << ", " << s.optimizer.iterations << " iterations).\n"
        << "// " << T << " x " << T << " pixels, " << spp << " sample(s) per pixel, " << d
        << " dimension(s); values in [0, 1], 17 significant digits (exact doubles).\n"
        << "// sample(pixel_i, pixel_j, sample_index, dimension): pixel_i is the column, pixel_j "
           "the row, both\n"
        << "// wrap (the tile repeats over the image); 0 <= sample_index < " << spp
        << ", 0 <= dimension < " << d
        << ".\n// Layout: docs/formats.md of fsot-studio, \"Error tiles\".\n"
        << "#ifndef " << guard << "\n#define " << guard << "\n\n#include <cassert>\n\nnamespace "
        << ns << " {\n\n"
        << "static const int tile_size = " << T << ";\n"
        << "static const int samples_per_pixel = " << spp << ";\n"
        << "static const int dimensions = " << d << ";\n\n"
        << "// value ((j * tile_size + i) * samples_per_pixel + s) * dimensions + k\n"
        << "static const double values[" << p.coords.size() << "] = {\n";
    char buf[32];
    for (std::size_t i = 0; i < p.size(); ++i) {
        out << "   ";
        for (int k = 0; k < d; ++k) {
            std::snprintf(buf, sizeof buf, " %.17g,", p.at(i, k));
            out << buf;
        }
        out << '\n';
    }
    out << "};\n\n"
        << "inline double sample(int pixel_i, int pixel_j, int sample_index, int dimension) {\n"
        << "    assert(sample_index >= 0 && sample_index < samples_per_pixel);\n"
        << "    assert(dimension >= 0 && dimension < dimensions);\n"
        << "    const int i = (pixel_i % tile_size + tile_size) % tile_size;\n"
        << "    const int j = (pixel_j % tile_size + tile_size) % tile_size;\n"
        << "    return values[((j * tile_size + i) * samples_per_pixel + sample_index) * "
           "dimensions + dimension];\n"
        << "}\n\n}  // namespace " << ns << "\n\n#endif  // " << guard << "\n";
}

void write_binary(std::ostream& out, const PointSet& p, const Scene& s) {
    out.write(kMagic, sizeof kMagic);
    put_u32(out, kVersion);
    put_u32(out, static_cast<std::uint32_t>(s.points.tile));
    put_u32(out, static_cast<std::uint32_t>(s.points.spp));
    put_u32(out, static_cast<std::uint32_t>(p.dim));
    std::vector<unsigned char> bytes(p.coords.size() * 8);
    for (std::size_t i = 0; i < p.coords.size(); ++i) {
        std::uint64_t bits;
        std::memcpy(&bits, &p.coords[i], 8);
        for (int b = 0; b < 8; ++b) bytes[i * 8 + b] = static_cast<unsigned char>(bits >> (8 * b));
    }
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
}

// Channel names: R, G, B, A, then d4, d5, ... (OpenEXR keeps R, G, B, A first when reading).
std::vector<std::string> exr_channel_names(int dim) {
    static const char* rgba[] = {"R", "G", "B", "A"};
    std::vector<std::string> names;
    for (int k = 0; k < dim; ++k) names.push_back(k < 4 ? rgba[k] : "d" + std::to_string(k));
    return names;
}

void write_exr(std::ostream& out, const PointSet& p, const Scene& s) {
    const int T = s.points.tile, spp = s.points.spp;
    // Pixel (i * spp + s, j) of the texture is sample s of tile pixel (i, j): the point order.
    std::vector<float> pixels(p.coords.begin(), p.coords.end());
    static std::atomic<int> counter{0};
    const std::string temp =
        (std::filesystem::temp_directory_path() /
         ("fsot_tile_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".exr"))
            .string();
    write_image_float(temp, T * spp, T, p.dim, pixels, exr_channel_names(p.dim));
    std::ifstream in(temp, std::ios::binary);
    out << in.rdbuf();
    in.close();
    std::remove(temp.c_str());
}

}  // namespace

std::optional<TileFormat> tile_format_from_path(const std::string& path) {
    const std::string e = lower_extension(path);
    if (e == "h" || e == "hpp") return TileFormat::Header;
    if (e == "tile") return TileFormat::Binary;
    if (e == "exr") return TileFormat::Exr;
    return std::nullopt;
}

void check_tile_output(const std::string& path, const Scene& scene) {
    const auto format = tile_format_from_path(path);
    if (!format) throw Error(path + ": not a tile file (known: .h, .hpp, .tile, .exr)");
    if (!is_error_tile(scene))
        throw Error(path + ": only pixel-coordinate scenes (error tiles) can be written as ." +
                    lower_extension(path) + "; use .txt, .csv, .npy or .bin");
    if (*format == TileFormat::Exr && !float_images_supported())
        throw Error(path + ": this build has no OpenImageIO to write EXR (use .tile or .h)");
}

void write_tile_to(std::ostream& out, TileFormat format, const PointSet& points, const Scene& scene,
                   const std::string& path) {
    if (points.size() != scene.points.count)
        throw Error(path + ": the points do not match the scene's tile");
    switch (format) {
    case TileFormat::Header: write_header_file(out, points, scene, path); break;
    case TileFormat::Binary: write_binary(out, points, scene); break;
    case TileFormat::Exr: write_exr(out, points, scene); break;
    }
}

void write_tile(const std::string& path, const PointSet& points, const Scene& scene) {
    check_tile_output(path, scene);
    const TileFormat format = *tile_format_from_path(path);
    write_file_atomically(
        path, [&](std::ostream& out) { write_tile_to(out, format, points, scene, path); },
        format != TileFormat::Header);
}

TileFile read_tile_binary(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot read tile file '" + path + "'");
    unsigned char header[kHeaderBytes];
    if (!in.read(reinterpret_cast<char*>(header), kHeaderBytes))
        throw Error(path + ": truncated tile header (needs 24 bytes)");
    if (std::memcmp(header, kMagic, sizeof kMagic) != 0)
        throw Error(path + ": not an fsot tile (no FSOTTILE magic)");
    if (get_u32(header + 8) != kVersion)
        throw Error(path + ": tile version " + std::to_string(get_u32(header + 8)) +
                    " (this fsot reads 1)");
    TileFile t;
    const std::uint32_t T = get_u32(header + 12), spp = get_u32(header + 16),
                        dim = get_u32(header + 20);
    if (T < 1 || T > 4096 || spp < 1 || spp > (1u << 16) || dim < 1 ||
        dim > std::uint32_t(kMaxDimension))
        throw Error(path + ": tile header out of range (tile 1..4096, spp 1..65536, dimension 1.." +
                    std::to_string(kMaxDimension) + ")");
    t.tile = static_cast<int>(T);
    t.spp = static_cast<int>(spp);
    t.dim = static_cast<int>(dim);
    const std::size_t count = std::size_t(T) * T * spp;
    t.points = PointSet(count, t.dim);
    std::vector<unsigned char> bytes(t.points.coords.size() * 8);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
        throw Error(path + ": truncated: the header promises " + std::to_string(bytes.size()) +
                    " bytes of values");
    if (in.peek() != std::char_traits<char>::eof())
        throw Error(path + ": trailing bytes after the tile's values");
    for (std::size_t i = 0; i < t.points.coords.size(); ++i) {
        std::uint64_t bits = 0;
        for (int b = 0; b < 8; ++b) bits |= std::uint64_t(bytes[i * 8 + b]) << (8 * b);
        double v;
        std::memcpy(&v, &bits, 8);
        if (!(v >= 0.0 && v <= 1.0))
            throw Error(path + ": value " + std::to_string(i) + " is " +
                        (std::isnan(v) ? "NaN" : "outside [0, 1]"));
        t.points.coords[i] = v;
    }
    return t;
}

}  // namespace fsot
